// A sphere of radius 0.5 written as an isosurface whose function is 100 times steeper than
// its max_gradient says (|grad| = 100, max_gradient 1): POV-Ray's stepping skips over the
// thin shell where f changes sign and misses the surface; nullray's interval search finds it.
#version 3.7;
#declare F = function { 100 * (sqrt(x*x + y*y + z*z) - 0.5) * (sqrt(x*x + y*y + z*z) - 0.52) }
#declare Shell = isosurface { function { F(x, y, z) } contained_by { box { -1, 1 } }
  max_gradient 1 accuracy 0.001 }
#declare N = <9, 9, 9>;
#macro V(L, A) #debug concat(L, " ", vstr(3, A, ",", 0, 7), "\n") #end
#debug "@@begin\n"
V("shell", trace(Shell, <0.1, 0.2, -5>, z, N)) V("n", N)
V("shell_side", trace(Shell, <-5, 0.3, 0.1>, x, N)) V("n", N)
#debug "@@end\n"
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3> look_at 0 angle 40 }
light_source { <-3, 3, -3> rgb 1 }
object { Shell pigment { rgb 1 } }
