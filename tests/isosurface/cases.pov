// Isosurfaces and parametric surfaces POV-Ray finds (max_gradient large enough): nullray's
// hits must agree with its within the accuracy (0.001; tests/isosurface.sh allows 2e-3,
// normals 2e-2). u and v in a function are its x and y, as in POV-Ray.
#version 3.7;
#include "functions.inc"
#declare N = <9, 9, 9>;
#macro V(L, A) #debug concat(L, " ", vstr(3, A, ",", 0, 4), "\n") #end
#macro I(L, O, P) #debug concat(L, " ", str(inside(O, P), 0, 0), "\n") #end
#declare Ball = isosurface { function { f_sphere(x, y, z, 0.8) } }
#declare Ring = isosurface { function { f_torus(x, y, z, 0.6, 0.2) } contained_by { box { -1, 1 } } }
#declare Cut = isosurface { function { x*x + y*y + z*z - 0.8 } contained_by { box { -0.7, 0.7 } } }
#declare CutOpen = isosurface { function { x*x + y*y + z*z - 0.8 } contained_by { box { -0.7, 0.7 } } open }
#declare Wavy = isosurface { function { y - 0.2 * sin(4 * x) * cos(3 * z) } contained_by { sphere { 0, 1 } } max_gradient 2 }
#declare Thresh = isosurface { function { abs(x) + abs(y) + abs(z) } threshold 0.9 max_gradient 1.8 }
#declare Moved = isosurface { function { f_sphere(x, y, z, 0.5) } scale <2, 1, 1> rotate 30*z translate <0.3, 0, 0> }
#declare Minus = difference { box { -0.9, 0.9 } isosurface { function { f_sphere(x, y, z, 0.6) } } }
V("ball", trace(Ball, <0.1, 0.2, -5>, z, N)) V("n", N)
V("ring", trace(Ring, <0.6, 5, 0.05>, -y, N)) V("n", N)
V("ring_hole", trace(Ring, <0, 5, 0>, -y, N)) V("n", N)
V("cut_face", trace(Cut, <0.1, 0.2, -5>, z, N)) V("n", N)
V("cut_corner", trace(Cut, <0.65, 0.65, -5>, z, N)) V("n", N)
V("open_face", trace(CutOpen, <0.1, 0.2, -5>, z, N)) V("n", N)
V("wavy", trace(Wavy, <0.3, 5, 0.1>, -y, N)) V("n", N)
V("thresh", trace(Thresh, <0.1, 0.2, -5>, z, N)) V("n", N)
V("moved", trace(Moved, <-5, 0.1, 0>, x, N)) V("n", N)
V("minus", trace(Minus, <0.1, 0.1, -5>, z, N)) V("n", N)
V("minus_hole", trace(Minus, <0, 0, 0>, x, N)) V("n", N)
#declare Tube = parametric { function { cos(u) * 0.5 } function { v } function { sin(u) * 0.5 }
  <0, -1>, <2*pi, 1> contained_by { box { -1, 1 } } max_gradient 2 accuracy 0.0001 }
#declare Wave = parametric { function { u } function { 0.3 * sin(3 * u) * cos(2 * v) } function { v }
  <-1, -1>, <1, 1> contained_by { box { <-1, -1, -1>, <1, 1, 1> } } accuracy 0.0001 }
V("tube", trace(Tube, <-5, 0.2, 0.1>, x, N)) V("n", N)
V("tube_in", trace(Tube, <0, 0.3, 0>, z, N)) V("n", N)
V("wave", trace(Wave, <0.3, 5, 0.2>, -y, N)) V("n", N)
V("wave_side", trace(Wave, <-5, 0.05, 0.3>, x, N)) V("n", N)
#declare F = function { u * 10 + v }
V("uv", <F(1, 2, 3), 0, 0>)
I("in_ball", Ball, <0.5, 0, 0>) I("out_ball", Ball, <0.9, 0, 0>)
I("in_ring", Ring, <0.6, 0.1, 0>) I("out_ring", Ring, <0, 0, 0>)
I("in_cut", Cut, <0.6, 0.6, 0>) I("out_thresh", Thresh, <0.5, 0.5, 0>)
V("min_ball", min_extent(Ball)) V("max_ball", max_extent(Ball))
V("min_wavy", min_extent(Wavy)) V("max_wavy", max_extent(Wavy))
