// highlights.pov: phong, specular, metallic, brilliance, ambient and back diffuse under two
// coloured lights, seen through an orthographic camera
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 0.8 }
camera { orthographic location <0, 0, -10> look_at 0 right 6.4 * x up 4.8 * y }
light_source { <-6, 8, -10>, rgb <1, 0.9, 0.8> }
light_source { <8, -2, -6>, rgb <0.2, 0.3, 0.5> }
sphere { <-2, 1, 0>, 1 pigment { rgb <0.8, 0.3, 0.2> } finish { ambient 0.1 diffuse 0.6 phong 0.9 phong_size 30 } }
sphere { <0.2, 1, 0>, 1 pigment { rgb <0.3, 0.7, 0.3> } finish { ambient 0.05 diffuse 0.5 specular 0.8 roughness 0.02 metallic } }
sphere { <2.3, 1, 0>, 1 pigment { rgb <0.9, 0.8, 0.3> } finish { ambient 0 diffuse albedo 0.7 brilliance 3 phong albedo 0.5 phong_size 12 metallic 0.6 } }
disc { <-1, -1.4, 0>, <0.3, 0.2, -1>, 1.2 pigment { rgb <0.6, 0.6, 0.9> } finish { ambient 0.2 diffuse 0.6, 0.3 specular 0.3 roughness 0.1 } }
box { <1, -2.2, -0.5>, <2.6, -0.6, 0.5> rotate <20, 30, 0> pigment { rgb <0.9, 0.5, 0.9> } finish { diffuse 0.7 ambient 0 phong 1 phong_size 5 } }
