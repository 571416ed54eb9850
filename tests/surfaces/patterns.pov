// patterns.pov: nine of POV-Ray's patterns on emitting tiles (no light: the pigment is the
// picture), through colour maps, waves, frequency and phase, seen by an orthographic camera
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 6 * x up 4.5 * y }
#declare Glow = finish { ambient 0 diffuse 0 emission 1 }
#declare Map = color_map { [0 rgb <0.1, 0.2, 0.6>] [0.5 rgb <0.9, 0.8, 0.3>] [0.7 rgb <0.8, 0.2, 0.1>] [1 rgb <0.2, 0.7, 0.3>] }
#macro Tile(X, Y, P)
  box { <-0.95, -0.7, 0>, <0.95, 0.7, 1> translate <X * 2, Y * 1.5, 0> pigment { P } finish { Glow } }
#end
Tile(-1, 1, pigment { checker rgb <0.9, 0.3, 0.2>, rgb <0.2, 0.5, 0.9> scale 0.3 })
Tile(0, 1, pigment { hexagon rgb <0.9, 0.9, 0.2>, rgb <0.1, 0.6, 0.3>, rgb <0.7, 0.2, 0.7> rotate -90 * x scale 0.25 })
Tile(1, 1, pigment { brick rgb 0.8, rgb <0.6, 0.2, 0.1> brick_size <0.5, 0.2, 0.3> mortar 0.03 })
Tile(-1, 0, pigment { gradient x color_map { Map } sine_wave frequency 2 scale 0.7 translate <-2, 0, 0> })
Tile(0, 0, pigment { onion color_map { Map } scale 0.4 })
Tile(1, 0, pigment { radial color_map { Map } frequency 6 rotate -90 * x translate <2, 0, 0> })
Tile(-1, -1, pigment { spiral1 3 color_map { Map } scale 0.5 translate <-2, -1.5, 0> })
Tile(0, -1, pigment { leopard color_map { Map } scale 0.08 translate <0, -1.5, 0> })
Tile(1, -1, pigment { wood color_map { Map } ramp_wave phase 0.2 scale 0.3 translate <2, -1.5, 0> })
