// slope.pov: POV-Ray's slope pattern, which reads the surface's normal: emitting spheres (no
// light: the pigment is the picture) coloured by their slope to y, to a point, and by slope
// and altitude together, and a patterned texture picking by slope (snow on the level parts)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 6 * x up 4.5 * y }
#declare Glow = finish { ambient 0 diffuse 0 emission 1 }
#declare Map = color_map { [0 rgb <0.1, 0.2, 0.6>] [0.5 rgb <0.9, 0.8, 0.3>] [0.7 rgb <0.8, 0.2, 0.1>] [1 rgb <0.2, 0.7, 0.3>] }
sphere { <-2, 1.1, 0>, 0.95 pigment { slope y color_map { Map } } finish { Glow } }
sphere { <0, 1.1, 0>, 0.95 pigment { slope { <1, 1, -1>, 0.3, 0.9 } color_map { Map } } finish { Glow } }
sphere { <2, 1.1, 0>, 0.95 pigment { slope { point_at <4, 4, -6> } color_map { Map } frequency 2 } finish { Glow } }
sphere { <-1, -1.1, 0>, 0.95 pigment { slope { y, 0, 1 altitude y * 0.5, -2, 0 } color_map { Map } } finish { Glow } }
sphere { <1, -1.1, 0>, 0.95
  texture { slope y texture_map {
    [0.6 pigment { rgb <0.3, 0.25, 0.2> } finish { Glow }]
    [0.6 pigment { rgb 0.95 } finish { Glow }] } } }
