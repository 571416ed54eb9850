// fractals.pov: POV-Ray's fractal patterns on emitting tiles (no light: the pigment is the
// picture) seen by an orthographic camera: mandel with exponents 2 and 3, julia with 2 and 4,
// magnet 1 and 2 in both forms, with interior and exterior types and their factors
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 6 * x up 4.5 * y }
#declare Glow = finish { ambient 0 diffuse 0 emission 1 }
#declare Map = color_map { [0 rgb <0.1, 0.2, 0.6>] [0.3 rgb <0.9, 0.8, 0.3>] [0.6 rgb <0.8, 0.2, 0.1>] [1 rgb <0.2, 0.7, 0.3>] }
#macro Tile(X, Y, P)
  box { <-0.95, -0.7, 0>, <0.95, 0.7, 1> translate <X * 2, Y * 1.5, 0> pigment { P } finish { Glow } }
#end
Tile(-1, 1, pigment { mandel 8 color_map { Map } scale 1.5 translate <-0.875, 1.35, 0> })
Tile(0, 1, pigment { mandel 6 exponent 3 interior 1, 1 exterior 6, 0.2 color_map { Map } scale 1.5 translate <-0.6, 0.9, 0> })
Tile(1, 1, pigment { julia <0.3, 0.44>, 8 interior 1, 1 color_map { Map } scale 2 translate <1, 0.9, 0> })
Tile(-1, 0, pigment { julia <-0.5, 0.5> 6 exponent 4 exterior 2, 0.5 color_map { Map } scale 1.75 translate <-3.05, -0.35, 0> })
Tile(0, 0, pigment { magnet 1 mandel 8 interior 1, 0.5 color_map { Map } scale 1.25 translate <-2.25, -0.625, 0> })
Tile(1, 0, pigment { magnet 2 julia <0.4, 0.3>, 8 exterior 7, 5 color_map { Map } scale 1.25 translate <2, 0, 0> })
Tile(-1, -1, pigment { magnet 1 julia <1.1, 0.2> 8 exterior 8, 4 color_map { Map } scale 1.5 translate <-3.2, -2.1, 0> })
Tile(0, -1, pigment { magnet 2 mandel 6 interior 6, 0.5 color_map { Map } scale 1.25 translate <0.5, -1.5, 0> })
Tile(1, -1, pigment { mandel 6 exponent 5 interior 5, 2 exterior 4, 0.1 scale 1.75 translate <2, -1.5, 0> })
