// Macros: recursion, arguments by reference and by value, scopes, returned values,
// macros from an include file, optional commas, #break.
#version 3.7;
#include "macro_lib.inc"
#debug "@@begin\n"
#macro Fact(N)
  #if (N <= 1) #local R = 1; #else #local R = N * Fact(N - 1); #end
  R
#end
#debug concat("fact 5: ", str(Fact(5), 0, 0), " fact 10: ", str(Fact(10), 0, 0), "\n")
#macro Set(V, X) #declare V = X; #end
#macro SetLocal(V, X) #local V = X; #end
#declare F = 1;
Set(F, 7)
#debug concat("float by reference: ", str(F, 0, 3), "\n")
SetLocal(F, 8)
#debug concat("#local of a parameter: ", str(F, 0, 3), "\n")
#declare A = array[3] {1, 2, 3}
Set(A[1], 20)
#debug concat("array element: ", str(A[1], 0, 0), "\n")
#declare Vec = <1, 2, 3>;
Set(Vec, <4, 5, 6>)
#debug concat("vector: ", vstr(3, Vec, ",", 0, 0), "\n")
#declare S = "old";
Set(S, "new")
#debug concat("string: ", S, "\n")
Set(F, "now a string")
#debug concat("type changed: ", F, "\n")
#declare G = 1;
Set(G + 0, 5)
#debug concat("expression by value: ", str(G, 0, 0), "\n")
#macro Square(X) X * X #end
#debug concat("value, not text: ", str(Square(1 + 2), 0, 0), "\n")
#declare L = 100;
#macro Locals()
  #local L = 1;
  #declare L = 2;
  L
#end
#declare Got = Locals();
#debug concat("local inside: ", str(Got, 0, 0), " global after: ", str(L, 0, 0), "\n")
#macro Inner() #declare Y = 5; #end
#macro Outer() #local Y = 1; Inner() Y #end
#declare Y = 0;
#declare OY = Outer();
#debug concat("callee's #declare reaches the caller's local: ", str(OY, 0, 0), " ", str(Y, 0, 0), "\n")
#macro Two(P, Q) P * 10 + Q #end
#debug concat("no commas: ", str(Two(1 2), 0, 0), " trailing comma: ", str(Two(3, 4,), 0, 0), "\n")
#macro Early(N)
  #if (N > 2) #debug "  early return\n" #break #end
  #debug "  full body\n"
#end
Early(1)
Early(3)
#macro Three() 3 #end
#debug concat("macro in an expression: ", str(Three() * Three() + 1, 0, 0), "\n")
#macro Plus() 1 + #end
#declare U = Plus() 2;
#debug concat("unbalanced body: ", str(U, 0, 0), "\n")
#debug concat("from an include: ", str(LibTriple(4), 0, 0), " ", LibName(), "\n")
#macro Count(N) #if (N > 0) Count(N - 1) #end #declare Calls = Calls + 1; #end
#declare Calls = 0;
Count(40)
#debug concat("nested calls: ", str(Calls, 0, 0), "\n")
#macro Mv() translate <1, 2, 3> #end
#declare Ball = sphere { 0, 1 Mv() }
#debug "macro as a modifier: parsed\n"
#macro Redefined() 1 #end
#macro Redefined() 2 #end
#debug concat("redefined: ", str(Redefined(), 0, 0), "\n")
#macro Inside() #macro Made() 42 #end #end
Inside()
#debug concat("macro defined by a macro: ", str(Made(), 0, 0), "\n")
#debug "@@end\n"
