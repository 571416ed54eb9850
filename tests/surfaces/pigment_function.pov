// pigment_function.pov: pigment functions called inside functions (P(x, y, z).red, .gray):
// a function pattern on the floor, an isosurface whose height is a pigment's grey (nullray bounds
// a pigment call by its colours, not by the point: an isosurface over one solves slowly), and a
// pigment function declared as a macro's #local (as POV-Ray's woods do)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> angle 55 }
light_source { <-4, 8, -5>, 1 }
#declare P = function { pigment { gradient x color_map { [0 rgb <1, 0.2, 0>] [0.5 rgb <0.2, 1, 0.3>] [1 rgb <0, 0.2, 1>] } scale 2 } }
#declare Q = function { pigment { spherical color_map { [0 rgb 0.1] [1 rgb 1] } scale 1.2 } }
#macro Warmer(Pig)
  #local F = function { pigment { Pig } }
  pigment { function { min(1, F(x, y, z).red * 1.4) } color_map { [0 rgb 0] [1 rgb <1, 0.6, 0.3>] } }
#end
plane { y, 0 pigment { function { 0.5 * P(x, y, z).red + 0.5 * P(z, y, x).blue } color_map { [0 rgb <0.1, 0.1, 0.3>] [1 rgb <0.9, 0.9, 0.6>] } } }
isosurface { function { y - 0.2 - 0.5 * Q(x, 0, z).gray } contained_by { box { <-1, 0, -1>, <1, 1, 1> } } max_gradient 3
  pigment { rgb <0.8, 0.4, 0.3> } translate <-1.2, 0, 0.5> }
sphere { <1.3, 0.7, 0.3>, 0.7 Warmer(pigment { radial frequency 6 color_map { [0 rgb <0.2, 0.3, 0.9>] [1 rgb <0.8, 0.1, 0.1>] } }) }
// a pattern function (POV-Ray's function { pattern { ... } }) raising a box's top
#declare W = function { pattern { wood frequency 2 scale 0.4 } }
isosurface { function { y - 0.3 - 0.25 * W(x, 0, z) } contained_by { box { <-0.6, 0, -0.6>, <0.6, 0.7, 0.6> } } max_gradient 4
  pigment { rgb <0.3, 0.7, 0.5> } translate <0.2, 0, -1.4> }
