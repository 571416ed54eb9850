// Pigment functions of the pigments nullray renders: function { pigment { } } and
// functions.inc's eval_pigment.
#version 3.7;
#include "functions.inc"
#debug "@@begin\n"
#declare Solid = pigment { rgbft <0.2, 0.4, 0.6, 0.1, 0.3> }
#declare Check = pigment { checker rgb <1, 0, 0>, rgb <0, 0, 1> scale 0.5 translate 0.1 }
#declare F = function { pigment { Check } }
#macro C(L, V) #debug concat(L, " ", vstr(5, V, ",", 0, 3), "\n") #end
C("solid", eval_pigment(Solid, <3, 2, 1>))
C("checker a", eval_pigment(Check, <0.2, 0.2, 0.2>))
C("checker b", eval_pigment(Check, <0.7, 0.2, 0.2>))
C("checker c", eval_pigment(Check, <-0.2, 0.3, 1.35>))
#debug concat("component: ", str(F(0.7, 0.2, 0.2).blue, 0, 3), " ", str(F(0.2, 0.2, 0.2).red, 0, 3), "\n")
#debug "@@end\n"
