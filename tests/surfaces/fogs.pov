// fogs.pov: POV-Ray's fogs as it computes them per ray: two ground fogs adding their colours
// (each dimmed only by itself) and a constant fog whose colour filters and transmits (fog
// turbulence is left out: its noise is nullray's own, not POV-Ray's)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1, 0> angle 60 }
light_source { <-5, 9, -6>, 1 }
background { rgb <0.2, 0.35, 0.7> }
fog { fog_type 2 distance 6 color rgb <0.1, 0.2, 0.9> fog_offset 0 fog_alt 0.4 }
fog { fog_type 2 distance 12 color rgb <0.6, 0.35, 0.1> fog_offset 0.3 fog_alt 1.2 }
fog { distance 40 color rgbft <0.5, 0.6, 0.4, 0.4, 0.15> }
plane { y, 0 pigment { checker rgb 0.8, rgb <0.3, 0.4, 0.3> scale 2 } }
sphere { <-1.5, 1.2, 2>, 1.2 pigment { rgb <0.8, 0.3, 0.2> } finish { phong 0.5 } }
box { <1, 0, -1>, <2.5, 2.5, 0.5> pigment { rgb <0.3, 0.7, 0.4> } rotate 20 * y }
