// image_map.pov: POV-Ray's image_map on emitting surfaces: planar (repeated, nearest texel),
// bilinear and bicubic, once over a background, spherical and cylindrical; an 8-bit PNG
// without gAMA (sRGB-decoded), one with gAMA 1 (linear, its type found from the file), one
// with alpha (transmit), a PPM (linear) with filter all, a palette PNG (tRNS) whose indices 1
// and 2 filter and transmit.
// The pictures (8x6) are made by tests/surfaces/pictures.py.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> angle 60 }
background { rgb <0.1, 0.3, 0.1> }
#declare F = finish { ambient 0 diffuse 0 emission 1 }
plane { z, 2 pigment { image_map { png "image.png" } scale <6.4, 4.8, 1> } finish { F } }
box { <-3.6, 0.3, -0.1>, <-1.4, 2.3, 0> pigment { image_map { png "image.png" interpolate 2 } scale 2 translate <-3.6, 0.3, 0> } finish { F } }
box { <-1.1, 0.3, -0.1>, <1.1, 2.3, 0> pigment { image_map { "image_linear.png" interpolate 3 } scale 2 translate <-1.1, 0.3, 0> } finish { F } }
box { <1.4, 0.3, -0.1>, <3.6, 2.3, 0> pigment { image_map { png "image_alpha.png" once } scale 1.6 translate <1.6, 0.5, 0> } finish { F } }
sphere { <-2.3, -1.4, 0>, 1 pigment { image_map { png "image.png" map_type 1 interpolate 2 } translate <-2.3, -1.4, 0> } finish { F } }
cylinder { <0, -2.4, 0>, <0, -0.4, 0>, 0.9 pigment { image_map { ppm "image.ppm" map_type 2 filter all 0.4 } scale <1, 2, 1> translate <0, -2.4, 0> } finish { F } }
sphere { <2.3, -1.4, 0>, 1 pigment { image_map { png "image_alpha.png" gamma 2.2 map_type 1 transmit all 0.1 } rotate 40 * y translate <2.3, -1.4, 0> } finish { F } }
box { <-0.6, -0.5, -0.3>, <0.6, 0.1, -0.2> pigment { image_map { png "image_palette.png" filter 1, 0.7 transmit 2, 0.5 } scale <1.2, 0.6, 1> translate <-0.6, -0.5, 0> } finish { F } }
