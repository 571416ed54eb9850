// An orthographic camera (POV-Ray's: right and up scaled to the distance to look_at when
// neither is given), flat white objects on black: tests/roundtrip.sh renders it and its export.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2, 3, -8> look_at <0, 0.5, 0> }
background { rgb 0 }
#default { texture { pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } } }
sphere { <-1.5, 0.5, 0>, 1 }
box { <0.5, 0, -0.5>, <2, 1.5, 1> rotate 20*y }
torus { 0.7, 0.2 rotate 70*x translate <0, 2, 1> }
