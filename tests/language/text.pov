// text as POV-Ray 3.7 lays it out and traces it (timrom.ttf, cyrvetic.ttf and crystal.ttf
// come with povray-includes): extents, the glyphs' faces and walls, holes, kerning and the
// offset between characters, transformed and in CSG. Three decimals: POV-Ray pads each
// glyph's box by 1e-6 and takes it from the font's glyph header.
#version 3.7;
#debug "@@begin\n"
// (values within 5e-4 of 0 print as 0: POV-Ray's paddings of its boxes and the round-off in
// its glyph normals would print as -0.000)
#macro Z(F) (abs(F) < 5e-4 ? 0 : F) #end
#macro V(L, A) #debug concat(L, " ", vstr(3, <Z(A.x), Z(A.y), Z(A.z)>, ",", 0, 3), "\n") #end
#macro I(L, O, P) #debug concat(L, " ", str(inside(O, P), 0, 0), "\n") #end
#declare N = <9, 9, 9>;
#declare T = text { ttf "timrom.ttf" "POV-Ray" 0.25, 0 }
#declare T2 = text { ttf "cyrvetic.ttf" "AVA Wo" 1, <0.1, 0, 0> rotate 20*y }
#declare T3 = text { ttf "crystal.ttf" "To be" 0.5, <0, 0.05, 0> scale 2 translate <1, 0, 0> }
#declare T4 = difference { text { ttf "timrom.ttf" "Oo" 1, 0 } box { <0.3, -1, -1>, <2, 2, 2> } }
V("min", min_extent(T)) V("max", max_extent(T))
V("min2", min_extent(T2)) V("max2", max_extent(T2))
V("min3", min_extent(T3)) V("max3", max_extent(T3))
V("hitP", trace(T, <0.1, 0.3, -5>, z, N)) V("n", N)
V("hitO", trace(T, <0.95, 0.35, -5>, z, N)) V("n", N)
V("hitO_rim", trace(T, <0.75, 0.35, -5>, z, N)) V("n", N)
V("side", trace(T, <-5, 0.3, 0.1>, x, N)) V("n", N)
V("back", trace(T, <0.1, 0.3, 5>, -z, N)) V("n", N)
V("across", trace(T, <-5, 0.45, 0.1>, x, N)) V("n", N)
V("hit2", trace(T2, <1, 0.3, -5>, z, N)) V("n", N)
V("hit2b", trace(T2, <3, 0.2, -5>, z, N)) V("n", N)
V("hit3", trace(T3, <2, 0.5, -5>, z, N)) V("n", N)
V("hit3_side", trace(T3, <-5, 0.6, 0.5>, x, N)) V("n", N)
V("cut", trace(T4, <5, 0.35, 0.5>, -x, N)) V("n", N)
I("in_P", T, <0.1, 0.3, 0.1>) I("out_O_hole", T, <0.95, 0.35, 0.1>) I("in_2", T2, <1, 0.3, 0.3>)
#debug "@@end\n"
