// warps.pov: POV-Ray's mapping and repeat warps, pigment_pattern, the object pattern and list
// patterns whose entries are pigments, on emitting tiles (no light: the pigment is the picture)
// seen by an orthographic camera
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 6 * x up 4.5 * y }
#declare Glow = finish { ambient 0 diffuse 0 emission 1 }
#declare Map = color_map { [0 rgb <0.1, 0.2, 0.6>] [0.5 rgb <0.9, 0.8, 0.3>] [0.7 rgb <0.8, 0.2, 0.1>] [1 rgb <0.2, 0.7, 0.3>] }
#declare Ring = torus { 0.5, 0.2 rotate 90 * x }
#macro Tile(X, Y, P)
  box { <-0.95, -0.7, 0>, <0.95, 0.7, 1> translate <X * 2, Y * 1.5, 0> pigment { P } finish { Glow } }
#end
// repeat with offset and flip
Tile(-1, 1, pigment { gradient y color_map { Map } scale 0.5 warp { repeat 0.4 * x offset <0, 0.1, 0> flip y } translate <-2, 1.5, 0> })
// cylindrical and spherical mapping
Tile(0, 1, pigment { checker rgb <0.9, 0.3, 0.2>, rgb <0.2, 0.5, 0.9> scale <0.125, 0.2, 0.2> warp { cylindrical orientation y dist_exp 0 } rotate 80 * x translate <0, 1.5, 0> })
Tile(1, 1, pigment { gradient x color_map { Map } frequency 3 warp { spherical orientation y dist_exp 0.5 } translate <2, 1.5, 0> })
// toroidal and planar
Tile(-1, 0, pigment { checker rgb 0.9, rgb <0.1, 0.4, 0.2> scale 0.25 warp { toroidal major_radius 0.6 dist_exp 1 } rotate 70 * x translate <-2, 0, 0> })
Tile(0, 0, pigment { onion color_map { Map } scale 0.3 warp { planar <0, 1, 0>, 0.25 } translate <0.2, 0, 0> })
// pigment_pattern: the grey of a checker picks from a colour map
Tile(1, 0, pigment { pigment_pattern { checker rgb 0.2, rgb 0.9 scale 0.3 } color_map { [0 rgb <0.6, 0.1, 0.1>] [1 rgb <0.9, 0.9, 0.6>] } translate <2, 0, 0> })
// the object pattern with colours, and with pigments
Tile(-1, -1, pigment { object { Ring rgb <0.1, 0.1, 0.3>, rgb <1, 0.6, 0.1> } translate <-2, -1.5, 0> })
Tile(0, -1, pigment { object { Ring pigment { gradient x color_map { Map } }, pigment { rgb 0.9 } } translate <0, -1.5, 0> })
// a list pattern whose entries are pigments
Tile(1, -1, pigment { checker pigment { gradient y color_map { Map } scale 0.3 }, pigment { rgb <0.3, 0.8, 0.4> } scale 0.35 translate <2, -1.5, 0> })
