// CSG as POV-Ray computes it: trace() hits and normals, inside(), min/max_extent() of
// difference, intersection, merge, union, inverse and clipped_by, nested.
#version 3.7;
#debug "@@begin\n"
#macro V(L, A) #debug concat(L, " ", vstr(3, A, ",", 0, 4), "\n") #end
#macro I(L, O, P) #debug concat(L, " ", str(inside(O, P), 0, 0), "\n") #end
#declare Shell = difference { sphere { 0, 1 } sphere { 0, 0.6 } }
#declare Bite = difference { sphere { 0, 1 } sphere { <0.5, 0, -0.5>, 0.7 } }
#declare Lens = intersection { sphere { -0.5*x, 1 } sphere { 0.5*x, 1 } }
#declare Cut = intersection { sphere { 0, 1 } box { -0.5, 2 } }
#declare Blob = merge { sphere { 0, 1 } sphere { x, 1 } }
#declare Pair = union { sphere { 0, 1 } sphere { x, 1 } }
#declare Hollowed = sphere { 0, 1 inverse }
#declare Clipped = sphere { 0, 1 clipped_by { plane { x, 0.3 } } }
#declare HalfSpace = intersection { plane { y, 0 } box { -1, 1 } rotate 30*z translate <0.2, 0, 0> }
#declare Nested = difference { object { Cut } union { cylinder { -2*z, 2*z, 0.2 } cylinder { -2*x, 2*x, 0.2 } } scale 2 }
#declare NotPair = union { sphere { 0, 1 } sphere { x, 1 } inverse }
#declare NotLens = intersection { sphere { -0.5*x, 1 } sphere { 0.5*x, 1 } inverse }
#declare Moved = difference { box { -1, 1 } cylinder { -2*y, 2*y, 0.5 } rotate 90*x translate y }
#declare N = <9, 9, 9>;
V("shell_out", trace(Shell, <0.1, 0.1, -5>, z, N)) V("n", N)
V("shell_in", trace(Shell, <0, 0, 0>, x, N)) V("n", N)
V("bite", trace(Bite, <0.5, 0, -5>, z, N)) V("n", N)
V("bite_side", trace(Bite, <-5, 0, -0.5>, x, N)) V("n", N)
V("lens", trace(Lens, <-5, 0.1, 0>, x, N)) V("n", N)
V("lens_miss", trace(Lens, <-5, 0.95, 0>, x, N)) V("n", N)
V("cut", trace(Cut, <0.2, 0.2, -5>, z, N)) V("n", N)
V("cut_side", trace(Cut, <-5, 0, 0>, x, N)) V("n", N)
V("merge", trace(Blob, <0.5, 0, 0>, x, N)) V("n", N)
V("union", trace(Pair, <0.5, 0, 0>, x, N)) V("n", N)
V("inverse", trace(Hollowed, <0, 0, -5>, z, N)) V("n", N)
V("inverse_in", trace(Hollowed, <0, 0, 0>, z, N)) V("n", N)
V("clipped", trace(Clipped, <0.5, 0, -5>, z, N)) V("n", N)
V("clipped_in", trace(Clipped, <0, 0.1, -5>, z, N)) V("n", N)
V("clipped_back", trace(Clipped, <5, 0.1, 0>, -x, N)) V("n", N)
V("halfspace", trace(HalfSpace, <0, 5, 0>, -y, N)) V("n", N)
V("nested", trace(Nested, <0, 0.1, -5>, z, N)) V("n", N)
V("nested2", trace(Nested, <0.3, 0.3, -5>, z, N)) V("n", N)
V("notpair", trace(NotPair, <-5, 0, 0>, x, N)) V("n", N)
V("notpair_in", trace(NotPair, <0.5, 0, 0>, x, N)) V("n", N)
V("notlens", trace(NotLens, <0, 0, 0>, x, N)) V("n", N)
V("moved", trace(Moved, <0, 1, -5>, z, N)) V("n", N)
V("moved2", trace(Moved, <0.7, 1.2, -5>, z, N)) V("n", N)
I("in_shell_wall", Shell, <0.8, 0, 0>) I("in_shell_hole", Shell, <0.3, 0, 0>)
I("in_bite", Bite, <0.5, 0, -0.5>) I("in_bite_rest", Bite, <-0.5, 0, 0>)
I("in_lens", Lens, <0, 0.5, 0>) I("in_lens_out", Lens, <0.9, 0, 0>)
I("in_merge", Blob, <1.8, 0, 0>) I("in_inverse", Hollowed, <2, 0, 0>)
I("in_clipped", Clipped, <0.5, 0, 0>) I("in_clipped2", Clipped, <0, 0.5, 0>)
I("in_halfspace", HalfSpace, <0, -0.5, 0>) I("in_nested", Nested, <0, 0, 0>)
I("in_nested2", Nested, <0.6, 0.6, 0>) I("in_notpair", NotPair, <3, 0, 0>)
I("in_notlens", NotLens, <0, 0, 0>) I("in_moved", Moved, <0, 1, 0>) I("in_moved2", Moved, <0.8, 1.5, 0.9>)
V("min_shell", min_extent(Shell)) V("max_shell", max_extent(Shell))
V("min_lens", min_extent(Lens)) V("max_lens", max_extent(Lens))
V("min_cut", min_extent(Cut)) V("max_cut", max_extent(Cut))
V("min_merge", min_extent(Blob)) V("max_merge", max_extent(Blob))
V("min_half", min_extent(HalfSpace)) V("max_half", max_extent(HalfSpace))
V("min_nested", min_extent(Nested)) V("max_nested", max_extent(Nested))
V("min_clipped", min_extent(Clipped)) V("max_clipped", max_extent(Clipped))
V("min_moved", min_extent(Moved)) V("max_moved", max_extent(Moved))
#debug "@@end\n"
