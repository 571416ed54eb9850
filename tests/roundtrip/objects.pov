// Every object kind nullray reads, flat white on black (emission only: no light, so the
// export's rescaled finishes cannot change the picture): tests/roundtrip.sh renders this file
// and nullray's --to-pov of it with POV-Ray, and the two pictures must agree.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 8, -12> look_at <0, 0, 1.5> angle 62 }
background { rgb 0 }
#default { texture { pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } } }
#macro At(X, Z) translate <X * 3 - 7.5, 0, Z * 3 - 4> #end
sphere { 0, 1 scale <1, 0.6, 1.2> rotate 20*y At(0, 0) }
box { -0.8, 0.8 rotate <10, 30, 0> At(1, 0) }
cylinder { -y, y, 0.7 open rotate 40*x At(2, 0) }
cone { -y, 0.9, y, 0.2 At(3, 0) }
disc { 0, <0, 1, 0.3>, 1, 0.4 At(4, 0) }
triangle { <-1, 0, 0>, <1, 0, -0.5>, <0, 1, 1> At(5, 0) }
smooth_triangle { <-1, 0, 0>, y, <1, 0, 0>, y, <0, 0, 1>, y At(0, 1) }
torus { 0.8, 0.3 rotate 60*x At(1, 1) }
quadric { <1, 1, 1>, 0, 0, -0.8 clipped_by { box { -1, 1 } } At(2, 1) }
poly { 4, <1,0,0,0,0,0,0,0,0,-0.7,0,0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,1,0,0,0,-0.5> At(3, 1) }
polygon { 5, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1> rotate 50*x At(4, 1) }
isosurface { function { x*x + y*y*2 + z*z - 0.6 } max_gradient 4 At(5, 1) }
difference { sphere { 0, 1 } cylinder { -2*z, 2*z, 0.5 } At(0, 2) }
intersection { box { -1, 1 } sphere { 0, 1.3 } rotate 30*y At(1, 2) }
merge { sphere { -0.4*x, 0.6 } sphere { 0.4*x, 0.6 } At(2, 2) }
superellipsoid { <0.3, 0.6> At(3, 2) }
blob { threshold 0.5 sphere { -0.5*x, 1, 1 } sphere { 0.5*x, 1, 1 } At(4, 2) }
prism { bezier_spline -0.5, 0.5, 8, <-1, 0>, <-1, 1>, <1, 1>, <1, 0>, <1, 0>, <1, -1>, <-1, -1>, <-1, 0> At(5, 2) }
lathe { cubic_spline 6, <0, -1>, <0, -0.8>, <0.9, -0.4>, <0.4, 0.5>, <0.6, 0.9>, <0, 1> At(0, 3) }
sor { 6, <0, -1>, <0.5, -0.8>, <0.9, -0.2>, <0.4, 0.4>, <0.6, 0.8>, <0.7, 1> At(1, 3) }
text { ttf "timrom.ttf" "Ab" 0.3, 0 scale 1.2 translate <-0.7, -0.4, 0> At(2, 3) }
height_field { function 24, 24 { 0.3 + 0.3 * sin(5 * x) * cos(4 * y) } smooth translate -0.5 scale 2 At(3, 3) }
sphere_sweep { linear_spline 3, <-1, 0, 0>, 0.3, <0, 0.5, 0>, 0.5, <1, 0, 0>, 0.2 At(4, 3) }
ovus { 0.8, 0.5 At(5, 3) }
object { torus { 0.6, 0.2 } inverse clipped_by { box { -2, 2 } } At(0, 4) }
parametric { function { cos(u) * 0.6 } function { v } function { sin(u) * 0.6 } <0, -0.8>, <2 * pi, 0.8>
  contained_by { box { -1, 1 } } accuracy 0.0001 At(1, 4) }
