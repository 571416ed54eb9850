// bump_map.pov: POV-Ray's bump_map (the picture's grey numbers, undecoded, as heights): planar
// and bilinear on the floor, spherical on a ball, once on a box's face (bump_size negative:
// dents); moderate bumps (nullray keeps a normal on the viewer's side, POV-Ray lets it turn)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.5, 0> angle 55 }
light_source { <-6, 4, 3>, 1 }
plane { y, 0 pigment { rgb 0.8 } normal { bump_map { png "image.png" interpolate 2 } bump_size 0.4 rotate 90 * x scale 0.5 } finish { phong 0.4 } }
sphere { <1.2, 0.8, 0.5>, 0.8 pigment { rgb <0.9, 0.5, 0.3> } normal { bump_map { png "image_alpha.png" map_type 1 bump_size 2 } } finish { specular 0.5 } }
box { <-2.2, 0, -0.8>, <-0.6, 1.2, 0.8> pigment { rgb <0.4, 0.6, 0.9> } normal { bump_map { ppm "image.ppm" once interpolate 2 } bump_size -1 scale 1.3 translate <-2.2, 0, 0> } rotate -25 * y }
