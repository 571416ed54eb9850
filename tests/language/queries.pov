// trace(), inside(), min_extent() and max_extent() of the objects nullray renders.
#version 3.7;
#debug "@@begin\n"
#declare S = sphere { <1,2,3>, 2 scale 2 }
#declare B = box { -1, 1 rotate 45*y }
#declare P = plane { y, 1 }
#declare U = union { object { S } object { B } }
#declare C = cylinder { 0, 2*y, 0.5 translate x }
#macro V(L, A) #debug concat(L, " ", vstr(3, A, ",", 0, 4), "\n") #end
V("minS", min_extent(S)) V("maxS", max_extent(S))
V("minB", min_extent(B)) V("maxB", max_extent(B))
V("minP", min_extent(P)) V("maxP", max_extent(P))
V("minU", min_extent(U)) V("maxU", max_extent(U))
V("minC", min_extent(C)) V("maxC", max_extent(C))
#declare N = <9,9,9>;
V("trS", trace(S, <2,4,-20>, z, N)) V("nS", N)
V("trmiss", trace(S, <20,4,-20>, z, N)) V("nmiss", N)
V("trP", trace(P, <0,5,0>, -y, N)) V("nP", N)
V("trB", trace(B, <0,0,-5>, z))
V("trC", trace(C, <1,1,-5>, z, N)) V("nC", N + <1, 1, 1>) // POV-Ray's y is a tiny negative
#debug concat("in ", str(inside(S, <2,4,6>),0,0), str(inside(S, <20,4,6>),0,0), str(inside(P, <0,0,0>),0,0), str(inside(P, <0,2,0>),0,0), str(inside(U, <0,0,0>),0,0), "\n")
#debug "@@end\n"
