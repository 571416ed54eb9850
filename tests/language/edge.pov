// Corners of the token stream that a review found: a function named by the last token of a
// macro's body, called with arguments that end that macro; #break in an included file; a
// loop of macro calls with locals.
#version 3.7;
#debug "@@begin\n"
#macro Outer() #local f = function(x) { x * 2 }; f #end
#macro Mk() #local T = 3; T #end
#declare V = 1 + Outer()(Mk());
#debug concat("function from a macro's last token: ", str(V, 0, 0), "\n")
#macro Sp() #local S = spline { 0, <0, 0, 0> 1, <1, 2, 3> } S #end
#declare W = <0, 0, 0> + Sp()(Mk() / 6);
#debug concat("spline from a macro's last token: ", vstr(3, W, ",", 0, 2), "\n")
#declare K = 0; #declare Count = 0;
#while (K < 5) #include "break_lib.inc" #declare K = K + 1; #end
#debug concat("#break in an include: K ", str(K, 0, 0), " included ", str(Count, 0, 0), "\n")
#macro Twice(A) #local B = A * 2; B #end
#declare Sum = 0;
#for (I, 1, 1000) #declare Sum = Sum + Twice(I); #end
#debug concat("a thousand calls: ", str(Sum, 0, 0), "\n")
#debug "@@end\n"
