// torus, quadric, cubic, quartic, poly, polygon and ovus as POV-Ray 3.7 traces them: hits,
// normals, inside(), min/max_extent(); the quartics of shapesq.inc and quadrics of
// shapes.inc among them, alone and in CSG. (A tilted polygon's extent is left out: POV-Ray
// bounds it in its own plane's frame, nullray by its points.)
#version 3.7;
#include "shapes.inc"
#include "shapesq.inc"
#debug "@@begin\n"
#macro V(L, A) #debug concat(L, " ", vstr(3, A, ",", 0, 4), "\n") #end
#macro I(L, O, P) #debug concat(L, " ", str(inside(O, P), 0, 0), "\n") #end
#declare N = <9, 9, 9>;
#declare Ring = torus { 2, 0.5 }
#declare Tilted = torus { 1, 0.25 rotate 60*x translate <0.5, 0, 0> sturm }
V("torus_out", trace(Ring, <-5, 0.1, 0>, x, N)) V("n", N)
V("torus_hole", trace(Ring, <0, 5, 0>, -y, N)) V("n", N)
V("torus_tube", trace(Ring, <2.2, 5, 0.1>, -y, N)) V("n", N)
V("torus_graze", trace(Ring, <-5, 0.49, 0>, x, N)) V("n", N)
V("torus_far", trace(Ring, <-500, 0.2, 0.3>, x, N)) V("n", N)
V("tilted", trace(Tilted, <0.5, 5, 0.1>, -y, N)) V("n", N)
I("in_torus", Ring, <2.3, 0, 0>) I("out_torus", Ring, <0, 0, 0>) I("in_tilted", Tilted, <1.5, 0, 0>)
V("min_torus", min_extent(Ring)) V("max_torus", max_extent(Ring))
V("min_tilted", min_extent(Tilted)) V("max_tilted", max_extent(Tilted))
#declare E = object { Ellipsoid scale <2, 1, 0.5> }
#declare Q = quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -1 } // a hyperboloid of one sheet
V("ellipsoid", trace(E, <-5, 0.3, 0.1>, x, N)) V("n", N)
V("hyperboloid", trace(Q, <0, 0, 0>, <1, 0.3, 0.2>, N)) V("n", N)
V("hyperboloid_axis", trace(Q, <0, -5, 0>, y, N)) V("n", N)
V("cyl_x", trace(Cylinder_X, <0.2, 5, 0.3>, -y, N)) V("n", N)
#declare QC = intersection { object { QCone_Y } box { -2, 2 } }
V("cone_y", trace(QC, <0.5, 5, 0>, -y, N)) V("n", N)
I("in_ellipsoid", E, <1.9, 0, 0>) I("out_ellipsoid", E, <0, 0, 0.6>) I("in_q", Q, <0.5, 3, 0>)
V("piriform", trace(Piriform, <-5, 0.05, 0.02>, x, N)) V("n", N)
V("torus_40_12", trace(Torus_40_12, <-5, 0.01, 0.1>, x, N)) V("n", N)
#declare L2 = object { Lemniscate scale 2 }
V("lemniscate", trace(L2, <-5, 0.1, 0.05>, x, N)) V("n", N)
#declare St = intersection { object { Steiner_Surface } sphere { 0, 1.5 } }
V("steiner", trace(St, <-5, 0.2, 0.1>, x, N)) V("n", N)
V("glob", trace(Glob_5, <-5, 0.15, 0.1>, x, N)) V("n", N)
#declare Mk = intersection { object { Monkey_Saddle } box { -1, 1 } }
V("monkey", trace(Mk, <0.3, 5, 0.2>, -y, N)) V("n", N)
#declare C3 = cubic { <0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, -0.5> } // x^2 + y^3 = 0.5
V("cubic", trace(C3, <-5, 0.2, 0>, x, N)) V("n", N)
#declare P6 = poly { 6, <1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,-1> } // x^6 + y^6 + z^6 = 1
V("poly6", trace(P6, <-5, 0.3, 0.2>, x, N)) V("n", N)
I("in_poly6", P6, <0.5, 0.5, 0.5>) I("out_poly6", P6, <1.2, 0, 0>)
#declare Square = polygon { 10, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>, <-0.5, -0.5>, <0.5, -0.5>, <0.5, 0.5>, <-0.5, 0.5>, <-0.5, -0.5> }
#declare Tri = polygon { 4, <0, 0, 0>, <1, 0, 1>, <0, 1, 1>, <0, 0, 0> rotate 20*y }
V("square", trace(Square, <0.8, 0.2, -5>, z, N)) V("n", N)
V("square_hole", trace(Square, <0.1, 0.2, -5>, z, N)) V("n", N)
V("square_back", trace(Square, <0.8, 0.2, 5>, -z, N)) V("n", N)
V("tri", trace(Tri, <0.2, 0.3, -5>, z, N)) V("n", N)
I("in_square", Square, <0.8, 0.2, 0>)
V("min_square", min_extent(Square)) V("max_square", max_extent(Square))
#declare Donut = difference { torus { 1, 0.4 } box { <0, -1, -2>, <2, 1, 2> } }
V("cut_torus", trace(Donut, <0.5, 5, 0.95>, -y, N)) V("n", N)
V("cut_torus_face", trace(Donut, <5, 0, 0.95>, -x, N)) V("n", N)
#declare Egg = ovus { 1, 0.6 }
#declare Egg2 = ovus { 0.6, 1 rotate 20*z }
#for (Y, -0.8, 1.6, 0.6)
V(concat("egg_", str(Y, 0, 1)), trace(Egg, <-5, Y, 0.1>, x, N)) V("n", N)
V(concat("egg2_", str(Y, 0, 1)), trace(Egg2, <-5, Y, 0.1>, x, N)) V("n", N)
#end
I("in_egg", Egg, <0, 1.2, 0>) I("out_egg", Egg, <0.9, 1.2, 0>)
#debug "@@end\n"
