// A cylinder 3 angle 160 camera (POV-Ray's mapping, povray-surface-facts 10), flat white objects on black:
// tests/roundtrip.sh renders it and its export.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 3 angle 160 location <0.5, 1.5, -4> look_at <0, 0.8, 0> }
background { rgb 0 }
#default { texture { pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } } }
sphere { <-1.5, 0.5, 0>, 1 }
box { <0.5, 0, -0.5>, <2, 1.5, 1> rotate 20*y }
torus { 0.7, 0.2 rotate 70*x translate <0, 2.2, 1> }
cylinder { <-4, 0, 3>, <-4, 3, 3>, 0.5 }
cone { <4, 0, 2>, 1, <4, 2.5, 2>, 0.2 }
