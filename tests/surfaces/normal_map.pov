// normal_map.pov: POV-Ray's normal_map: the perturbed normals of its entries blended by the
// pattern's value (spherical over a ball, gradient over the floor, a sharp switch at 0.5 on
// a box); entries whose slopes are continuous (at a gradient's wrap inside a normal_map
// POV-Ray's finite differences draw wider lines than nullray's: not understood yet)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.6, 0> angle 55 }
light_source { <-5, 6, -3>, 1 }
#declare N_Ramp = normal { cylindrical 0.5 scale 0.9 }
plane { y, 0 pigment { rgb 0.8 } finish { phong 0.5 }
  normal { gradient x normal_map { [0.3 spherical 0.6 scale 1.2] [0.7 N_Ramp] } scale 3 } }
sphere { <0.9, 0.8, 0.3>, 0.8 pigment { rgb <0.9, 0.5, 0.3> } finish { specular 0.6 }
  normal { spherical normal_map { [0 gradient y 0.8 scale 0.2] [1 radial 0.6 frequency 12] } scale 0.8 translate <0.9, 0.8, 0.3> } }
box { <-2.2, 0, -0.8>, <-0.6, 1.2, 0.8> pigment { rgb <0.4, 0.6, 0.9> }
  normal { gradient y normal_map { [0.5 gradient x 0.6 scale 0.5] [0.5 gradient y 0.5 scale 0.3] } scale 0.4 } rotate -25 * y }
