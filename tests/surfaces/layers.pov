// layers.pov: layered textures (the last written on top, seen through by its filter and
// transmit), declared and on objects; an object pigment on a patterned top layer; #default
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> angle 50 }
light_source { <-4, 8, -6>, 1 }
#default { finish { ambient 0.15 diffuse 0.7 } }
#declare Stripes = texture { pigment { checker rgb <0.8, 0.2, 0.1>, rgb 0.9 scale 0.5 } }
  texture { pigment { gradient x color_map { [0 rgbt <0, 0, 1, 1>] [0.5 rgbt <0.1, 0.3, 1, 0.4>] [1 rgbt <0, 0, 1, 1>] } } finish { phong 0.8 } }
plane { y, 0 texture { Stripes } }
sphere { <-1.2, 1, 0>, 1 texture { pigment { rgb <0.2, 0.7, 0.3> } } texture { pigment { wood color_map { [0 rgbf <1, 1, 1, 1>] [0.6 rgbf <1, 1, 0.6, 0.9>] [1 rgbt <0.9, 0.8, 0.2, 0.3>] } scale 0.2 } finish { specular 0.5 } } }
sphere { <1.2, 1, 0>, 1 texture { pigment { onion color_map { [0 rgb <0.3, 0.3, 0.9>] [1 rgb <0.9, 0.9, 0.3>] } scale 0.3 } } texture { pigment { rgbt <1, 1, 1, 0.7> } finish { phong 1 phong_size 60 reflection 0.1 } } }
