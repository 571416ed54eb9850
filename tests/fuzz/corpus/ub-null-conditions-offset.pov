// lathe (every spline kind) and sor as POV-Ray 3.7 traces them: hits, normals, inside(),
// extents, transformed and in CSG. The vase has POV-Ray's sturm: without it POV-Ray's
// solver misses its wall between y = 0.5 and 1.1 (trace() gives <0, 0, 0>), with it the
// wall at y = 1.5; nullray finds every one (tests/language/README: where POV-Ray fails).
#version 3.7;
#debug "@@begin\n"
#macro Z(F) (abs(F) < 5e-5 ? 0 : F) #end
#macro V(L, A) #debug concat(L, " ", vstr(3, <Z(A.x), Z(A.y), Z(A.z)>, ",", 0, 4), "\n") #end
#macro I(L, O, P) #debug concat(L, " ", str(inside(O, P), 0, 0), "\n") #end
#declare N = <9, 9, 9>;
#declare Cup = lathe { linear_spline 5, <0, 0>, <1, 0>, <1.2, 1>, <1.1, 1>, <0, 0.1> }
#declare Vase = lathe { quadratic_spline 6, <0, -0.1>, <0, 0>, <0.8, 0.3>, <0.5, 1>, <0.7, 1.5>, <0.6, 1.6> sturm }
#declare Bell = lathe { cubic_spline 6, <0, -0.2>, <0, 0>, <1, 0.2>, <0.6, 1>, <0.1, 1.5>, <0, 1.6> rotate 30*z translate x }
#declare Bulb = lathe { bezier_spline 8, <0, 0>, <0.8, 0>, <1, 0.5>, <0.5, 1>, <0.5, 1>, <0.3, 1.3>, <0.3, 1.6>, <0, 1.6> }
#declare Pot = sor { 7, <0, 0>, <0.5, 0.1>, <0.8, 0.5>, <0.6, 1>, <0.5, 1.3>, <0.7, 1.6>, <0.9, 1.8> }
#declare PotOpen = sor { 7, <0, 0>, <0.5, 0.1>, <0.8, 0.5>, <0.6, 1>, <0.5, 1.3>, <0.7, 1.6>, <0.9, 1.8> open }
#declare Cut = difference { object { Vase } box { <0, -1, -1>, <2, 2, 2> } }
V("cup_side", trace(Cup, <-5, 0.5, 0.1>, x, N)) V("n", N)
V("cup_top", trace(Cup, <0.3, 5, 0.2>, -y, N)) V("n", N)
V("cup_rim", trace(Cup, <1.15, 5, 0>, -y, N)) V("n", N)
V("vase", trace(Vase, <-5, 0.6, 0.1>, x, N)) V("n", N)
V("vase_level", trace(Vase, <-5, 1.2, 0>, x, N)) V("n", N)
V("vase_axis", trace(Vase, <0, 5, 0>, -y, N)) V("n", N)
V("bell", trace(Bell, <1, 5, 0.1>, -y, N)) V("n", N)
V("bulb", trace(Bulb, <0.2, 0.6, -5>, z, N)) V("n", N)
V("bulb_slant", trace(Bulb, <-3, 3, 0.1>, <1, -1, 0>, N)) V("n", N)
V("pot", trace(Pot, <-5, 0.7, 0.1>, x, N)) V("n", N)
V("pot_top", trace(Pot, <0.2, 5, 0.1>, -y, N)) V("n", N)
V("pot_open", trace(PotOpen, <0.2, 5, 0.1>, -y, N)) V("n", N)
V("pot_bottom", trace(Pot, <0.2, -5, 0.1>, y, N)) V("n", N)
V("cut", trace(Cut, <5, 0.6, 0.1>, -x, N)) V("n", N)
I("in_cup", Cup, <1.0, 0.5, 0>) I("out_cup", Cup, <0.5, 0.8, 0>) I("in_vase", Vase, <0.3, 0.5, 0.1>)
I("in_pot", Pot, <0.3, 1, 0.2>) I("out_pot", Pot, <0.75, 1, 0>)
V("min_cup", min_extent(Cup)) V("max_cup", max_extent(Cup))
V("min_vase", min_extent(Vase)) V("max_vase", max_extent(Vase))
V("min_bulb", min_extent(Bulb)) V("max_bulb", max_extent(Bulb))
V("min_pot", min_extent(Pot)) V("max_pot", max_extent(Pot))
#debug "@@end\n"
