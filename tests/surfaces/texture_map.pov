// texture_map.pov: patterned textures: a gradient texture_map (entries: a declared texture,
// one with a radial normal, a checker pigment; blended between), checker with two textures,
// and POV-Ray's old tiles holding the map again, scaled; the map's transforms move its entries.
// Last, average textures and pigments.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -5> look_at <0, 0.6, 0> angle 60 }
light_source { <-4, 8, -6>, 1 }
#declare T_Red = texture { pigment { rgb <0.8, 0.2, 0.1> } finish { phong 0.6 phong_size 30 } }
#declare T_Map = texture {
  gradient x
  texture_map {
    [0.2 T_Red]
    [0.5 pigment { rgb <0.1, 0.3, 0.9> } finish { diffuse 0.9 } normal { radial 0.5 frequency 12 }]
    [0.8 pigment { checker rgb 1 rgb 0.2 scale 0.1 } ]
  }
  scale 1.5 rotate 20 * y
}
plane { y, 0 texture { checker texture { T_Red } texture { pigment { rgb <0.9, 0.9, 0.6> } finish { diffuse 0.8 } } scale 0.5 } }
sphere { <-0.9, 0.8, 0>, 0.8 texture { T_Map } }
box { <0.2, 0, -0.6>, <1.6, 1.4, 0.8> texture { tiles { texture { pigment { rgb <0.2, 0.7, 0.3> } } tile2 texture { T_Map scale 0.3 } } scale 0.35 } rotate -15 * y }
// POV-Ray's average, of textures (an entry chosen by weight) and of pigments
box { <-2.3, 0, -2.2>, <-1.3, 0.6, -1.6> texture { average texture_map { [1 T_Red] [2 pigment { rgb <0.1, 0.3, 0.9> } finish { diffuse 0.9 }] } } }
sphere { <1.7, 0.35, -2>, 0.35 pigment { average pigment_map { [1 gradient x] [1 gradient y color_map { [0 rgb <1, 1, 0>] [1 rgb <0, 0, 1>] }] [2 rgb <1, 0.5, 0>] } scale 0.3 } }
