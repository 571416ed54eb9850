// When directives and macro calls run: POV-Ray runs them as its tokenizer meets them, except
// right after a declared value (a '#' there ends the value, unrun), so a declaration is
// complete before what follows it runs.
#version 3.7;
#debug "@@begin\n"
#macro Show(A) #debug concat(A, "\n") #end
#declare S = "a string with no semicolon"
Show(S)
#declare Arr = array[2] {"first", "second"}
#declare Copy = Arr
Show(Copy[1])
#declare T1 = texture { pigment { rgb 1 } }
#declare T2 = texture { T1 }
#declare T3 = texture { T2 }
Show("texture chain: parsed")
#macro Half(V) #if (V < 0.5) (0.0) #else (V * 2 - 1) #end #end
#declare Vec = <Half(0.3), Half(0.75), Half(1)>;
#debug concat("directives inside a vector: ", vstr(3, Vec, ",", 0, 2), "\n")
#declare P = (#if (1) 2 #else 3 #end);
#debug concat("inside parentheses: ", str(P, 0, 0), "\n")
#declare Q = #if (0) 2; #else 3; #end
#debug concat("a conditional around the value: ", str(Q, 0, 0), "\n")
#declare Ball = sphere { 0, 1 #if (1) translate x #end }
#debug concat("a conditional inside an object: ", str(max_extent(Ball).x, 0, 0), "\n")
#declare N = 0;
#declare U = union {
  #while (N < 3) sphere { N*x, 0.5 } #declare N = N + 1; #end
}
#debug concat("a loop inside a union: ", str(max_extent(U).x, 0, 1), "\n")
#macro Trans() translate <1, 2, 3> #end
#declare B2 = box { 0, 1 Trans() }
#debug concat("a macro among modifiers: ", vstr(3, max_extent(B2), ",", 0, 0), "\n")
#debug "@@end\n"
