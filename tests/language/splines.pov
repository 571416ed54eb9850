// Splines: the four kinds POV-Ray 3.7 has, inside and outside their knots, a kind given at
// the call, a copy with points added, and a spline function.
#version 3.7;
#debug "@@begin\n"
#declare Points = spline {
  0.0, <0, 0, 0>
  1.0, <1, 2, 0>
  2.5, <3, 1, 1>
  3.0, <4, -1, 2>
  4.5, <2, 0, 5>
}
#debug "linear"
#for (T, -0.5, 5, 0.75) #debug concat(" ", str(T, 0, 2), " ", vstr(3, Points(T, linear_spline) + <1, 1, 1>, ",", 0, 4), "\n") #end
#debug "\n"
#debug "quadratic"
#for (T, -0.5, 5, 0.75) #debug concat(" ", str(T, 0, 2), " ", vstr(3, Points(T, quadratic_spline) + <1, 1, 1>, ",", 0, 4), "\n") #end
#debug "\n"
#debug "natural"
#for (T, -0.5, 5, 0.75) #debug concat(" ", str(T, 0, 2), " ", vstr(3, Points(T, natural_spline) + <1, 1, 1>, ",", 0, 4), "\n") #end
#debug "\n"
#debug "cubic"
#for (T, -0.5, 5, 0.75) #debug concat(" ", str(T, 0, 2), " ", vstr(3, Points(T, cubic_spline) + <1, 1, 1>, ",", 0, 4), "\n") #end
#debug "\n"
#declare At = Points(1.25);
#debug concat("a declared value: ", vstr(3, At, ",", 0, 4), "\n")
#debug concat("at knots: ", vstr(3, Points(2.5), ",", 0, 4), " ", vstr(3, Points(2.5, cubic_spline), ",", 0, 4), "\n")
#declare Two = spline { cubic_spline 0, <1, 1> 1, <3, 5> }
#debug concat("cubic of two points: ", vstr(2, Two(0.3), ",", 0, 4), "\n")
#declare More = spline { Points natural_spline 6, <0, 0, 0> 1.0, <9, 9, 9> }
#debug concat("a copy with points: ", vstr(3, More(0.8) + <1, 1, 1>, ",", 0, 4), " ",
              vstr(3, More(5.5) + <1, 1, 1>, ",", 0, 4), "\n")
#declare F = function { spline { Points quadratic_spline } }
#debug concat("spline function: ", vstr(3, F(1.7) + <1, 1, 1>, ",", 0, 4), "\n")
#debug "@@end\n"
