// normals.pov: POV-Ray's normal patterns under a light: bumps, dents, wrinkles, ripples,
// waves, quilted, and the slope of plain patterns (gradient, leopard, marble) taken over a
// tetrahedron; phong highlights show the perturbed normal
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 6 * x up 4.5 * y }
light_source { <-5, 6, -10>, 1 }
#declare F = finish { ambient 0.05 diffuse 0.7 phong 0.6 phong_size 30 }
#macro Tile(X, Y, N)
  box { <-0.95, -0.7, 0>, <0.95, 0.7, 1> translate <X * 2, Y * 1.5, 0> pigment { rgb <0.8, 0.75, 0.7> } normal { N } finish { F } }
#end
Tile(-1, 1, normal { quilted 0.8 control0 0.5 control1 0.8 scale 0.3 })
Tile(0, 1, normal { gradient x, 0.6 scale 0.2 })
Tile(1, 1, normal { leopard 1.5 scale 0.05 })
Tile(-1, 0, normal { marble 0.6 scale 0.3 })
Tile(0, 0, normal { onion 0.8 scale 0.25 })
Tile(1, 0, normal { radial 0.7 frequency 10 rotate -90 * x translate <2, 0, 0> })
Tile(-1, -1, normal { spiral1 3, 0.5 scale 0.5 translate <-2, -1.5, 0> })
Tile(0, -1, normal { wood 0.8 scale 0.2 translate <0, -1.5, 0> })
Tile(1, -1, normal { brick 0.5 brick_size <0.5, 0.2, 0.3> mortar 0.03 })
