// prism as POV-Ray 3.7 traces it: every spline kind, linear and conic sweeps, holes,
// open prisms, in CSG; hits, normals (POV-Ray's, by the outline's winding), inside(),
// extents. (No point exactly level with an outline's vertex: POV-Ray's inside() counts such
// a vertex twice, once for each segment, and calls the point outside; nullray counts it once.)
#version 3.7;
#debug "@@begin\n"
#macro V(L, A) #debug concat(L, " ", vstr(3, A, ",", 0, 4), "\n") #end
#macro I(L, O, P) #debug concat(L, " ", str(inside(O, P), 0, 0), "\n") #end
#declare N = <9, 9, 9>;
#declare Lin = prism { linear_sweep linear_spline 0, 1, 10,
  <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>, <-0.5, -0.5>, <-0.5, 0.5>, <0.5, 0.5>, <0.5, -0.5>, <-0.5, -0.5> }
#declare Quad = prism { quadratic_spline -0.5, 0.5, 6, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0> }
#declare Cub = prism { cubic_spline 0, 2, 7, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0>, <0, 1> rotate 20*y }
#declare Bez = prism { bezier_spline 0, 1, 8, <-1, 0>, <-1, 1>, <1, 1>, <1, 0>, <1, 0>, <1, -0.5>, <-1, -0.5>, <-1, 0> }
#declare Cone = prism { conic_sweep linear_spline 0.2, 1, 5, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1> translate -y scale <1, -1, 1> }
#declare Open = prism { linear_spline 0, 1, 4, <-1, -1>, <1, -1>, <0, 1>, <-1, -1> open }
#declare Cut = difference { object { Lin } box { <0, -1, -2>, <2, 2, 2> } }
V("lin_top", trace(Lin, <0.8, 5, 0.1>, -y, N)) V("n", N)
V("lin_hole", trace(Lin, <0, 5, 0.1>, -y, N)) V("n", N)
V("lin_side", trace(Lin, <-5, 0.5, 0.1>, x, N)) V("n", N)
V("lin_inner", trace(Lin, <0, 0.5, 0>, x, N)) V("n", N)
V("quad", trace(Quad, <-5, 0.1, 0.3>, x, N)) V("n", N)
V("quad_top", trace(Quad, <0.2, 5, 0.3>, -y, N)) V("n", N)
V("cub", trace(Cub, <-5, 1, 0.2>, x, N)) V("n", N)
V("bez", trace(Bez, <0.3, 0.5, -5>, z, N)) V("n", N)
V("bez_top", trace(Bez, <0.3, 5, 0.5>, -y, N)) V("n", N)
V("cone", trace(Cone, <-5, 0.5, 0.1>, x, N)) V("n", N)
V("cone_bottom", trace(Cone, <0.1, -5, 0.1>, y, N)) V("n", N)
V("open", trace(Open, <0, 5, 0>, -y, N)) V("n", N)
V("open_side", trace(Open, <0, 0.5, -5>, z, N)) V("n", N)
V("cut", trace(Cut, <5, 0.5, 0.8>, -x, N)) V("n", N)
I("in_lin", Lin, <0.8, 0.5, 0>) I("in_lin_hole", Lin, <0, 0.5, 0>) I("in_quad", Quad, <0.5, 0, 0.1>)
I("in_bez", Bez, <0, 0.5, 0.2>) I("in_cone", Cone, <0, 0.5, 0>) I("out_cone", Cone, <0.9, 0.5, 0>)
V("min_lin", min_extent(Lin)) V("max_lin", max_extent(Lin))
V("min_quad", min_extent(Quad)) V("max_quad", max_extent(Quad))
V("min_bez", min_extent(Bez)) V("max_bez", max_extent(Bez))
#debug "@@end\n"
