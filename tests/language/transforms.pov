// Transforms: transform blocks and identifiers, inverse, transform functions, and the
// macros of POV-Ray's transforms.inc built on them.
#version 3.7;
#include "transforms.inc"
#debug "@@begin\n"
#macro V(L, A) #debug concat(L, " ", vstr(3, A + <1, 1, 1>, ",", 0, 5), "\n") #end
#declare T = transform { rotate 30*y translate <1, 2, 3> scale 2 }
#declare Ti = transform { T inverse }
V("vtransform", vtransform(<1, 2, 3>, T))
V("vinv_transform", vinv_transform(<1, 2, 3>, T))
V("inverse block", vtransform(vtransform(<1, 2, 3>, T), Ti))
#declare F = function { transform { T translate -x } }
V("transform function", F(0.5, -1, 2))
#declare S = sphere { 0, 1 transform T }
V("sphere moved", min_extent(S))
#declare S2 = object { S transform { translate 10*x } }
V("object transform", max_extent(S2))
V("Reorient_Trans", vtransform(x, Reorient_Trans(x, <1, 1, 0>)))
V("Axis_Rotate_Trans", vtransform(<1, 2, 3>, Axis_Rotate_Trans(<1, 1, 1>, 45)))
V("Shear_Trans", vtransform(<1, 2, 3>, Shear_Trans(x, <0.5, 1, 0>, z)))
V("Matrix_Trans", vtransform(<1, 2, 3>, Matrix_Trans(x, y, z, <1, 1, 1>)))
#debug "@@end\n"
