// superellipsoid and blob as POV-Ray 3.7 traces them: hits, normals, inside(); nullray
// finds them through its isosurface search refined to 1e-6, POV-Ray by its own solvers.
#version 3.7;
#debug "@@begin\n"
#macro V(L, A) #debug concat(L, " ", vstr(3, A, ",", 0, 3), "\n") #end
#macro I(L, O, P) #debug concat(L, " ", str(inside(O, P), 0, 0), "\n") #end
#declare N = <9, 9, 9>;
#declare Rounded = superellipsoid { <0.25, 0.25> }
#declare Pillow = superellipsoid { <1, 0.3> scale <2, 1, 1> rotate 20*y }
#declare Star = superellipsoid { <2.5, 2.5> }
V("rounded", trace(Rounded, <0.3, 0.2, -5>, z, N)) V("n", N)
V("rounded_edge", trace(Rounded, <0.98, 0.98, -5>, z, N)) V("n", N)
V("pillow", trace(Pillow, <0.5, 0.1, -5>, z, N)) V("n", N)
V("star", trace(Star, <0.2, 0.1, -5>, z, N)) V("n", N)
I("in_rounded", Rounded, <0.9, 0.9, 0.5>) I("out_star", Star, <0.5, 0.5, 0.5>)
#declare B1 = blob { threshold 0.6 sphere { 0, 1, 1 } sphere { <0.8, 0, 0>, 1, 1 } }
#declare B2 = blob { threshold 0.5
  sphere { <-0.5, 0, 0>, 1, 1 scale <1, 2, 1> }
  cylinder { <0.3, -1, 0>, <0.3, 1, 0>, 0.6, 2 }
  sphere { <0, 0.5, 0>, 0.5, -3 }
  rotate 30*z }
#declare B3 = blob { component 1, 1, <0, 0, 0> component 1, 1, <0, 0.9, 0> threshold 0.3 }
V("blob1", trace(B1, <-5, 0.1, 0.05>, x, N)) V("n", N)
V("blob1_waist", trace(B1, <0.4, 5, 0>, -y, N)) V("n", N)
V("blob2", trace(B2, <0.2, 0.1, -5>, z, N)) V("n", N)
V("blob2_top", trace(B2, <0.1, 5, 0.05>, -y, N)) V("n", N)
V("blob3", trace(B3, <0.1, 5, 0.1>, -y, N)) V("n", N)
I("in_blob1", B1, <0.4, 0, 0>) I("out_blob1", B1, <0.4, 0.9, 0>) I("in_blob2", B2, <0.3, 0, 0>)
#debug "@@end\n"
