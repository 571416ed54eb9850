// height_field as POV-Ray 3.7 traces it: from a PNG (plasma3.png comes with
// povray-includes), from a float or a pigment function, smooth, with a water level,
// transformed:
// hits, normals, inside(), extents.
#version 3.7;
#debug "@@begin\n"
#macro Z(F) (abs(F) < 5e-5 ? 0 : F) #end
#macro V(L, A) #debug concat(L, " ", vstr(3, <Z(A.x), Z(A.y), Z(A.z)>, ",", 0, 4), "\n") #end
#macro I(L, O, P) #debug concat(L, " ", str(inside(O, P), 0, 0), "\n") #end
#declare N = <9, 9, 9>;
#declare Hill = height_field { function 33, 17 { 0.5 + 0.4 * sin(6 * x) * cos(5 * y) } }
#declare Smooth = height_field { function 33, 17 { 0.5 + 0.4 * sin(6 * x) * cos(5 * y) } smooth }
#declare Lake = height_field { function 21, 21 { x * y } water_level 0.3 scale <4, 1, 4> translate <-2, 0, -2> }
#declare Checks = height_field { function 17, 17 { pigment { checker rgb <0.2, 0.3, 0.1>, rgb 0.8 scale 0.25 } } }
#declare Pic = height_field { png "plasma3.png" smooth scale <10, 2, 10> rotate 30*y }
V("hill", trace(Hill, <0.3, 5, 0.4>, -y, N)) V("n", N)
V("hill2", trace(Hill, <0.71, 5, 0.13>, -y, N)) V("n", N)
V("hill_side", trace(Hill, <-5, 0.45, 0.5>, x, N)) V("n", N)
V("hill_slant", trace(Hill, <-2, 3, 0.3>, <1, -1.2, 0.1>, N)) V("n", N)
V("smooth", trace(Smooth, <0.3, 5, 0.4>, -y, N)) V("n", N)
V("smooth2", trace(Smooth, <0.71, 5, 0.13>, -y, N)) V("n", N)
V("lake_deep", trace(Lake, <1.5, 5, 1.5>, -y, N)) V("n", N)
V("lake_shallow", trace(Lake, <-1.5, 5, -1.5>, -y, N)) V("n", N)
V("pic", trace(Pic, <2, 10, 3>, -y, N)) V("n", N)
V("pic2", trace(Pic, <-1, 10, 6>, -y, N)) V("n", N)
V("checks", trace(Checks, <0.1, 5, 0.1>, -y, N)) V("n", N)
V("checks2", trace(Checks, <0.37, 5, 0.1>, -y, N)) V("n", N)
I("in_hill", Hill, <0.3, 0.1, 0.4>) I("out_hill", Hill, <0.3, 0.95, 0.4>) I("in_lake", Lake, <-1.5, 0.2, -1.5>)
V("min_hill", min_extent(Hill)) V("max_hill", max_extent(Hill))
#debug "@@end\n"
