// #while and #for: counts, float steps, negative steps, empty loops, nesting, #break.
#version 3.7;
#debug "@@begin\n"
#declare I = 0; #declare Sum = 0;
#while (I < 10) #declare Sum = Sum + I; #declare I = I + 1; #end
#debug concat("while sum: ", str(Sum, 0, 0), " I after: ", str(I, 0, 0), "\n")
#declare I = 0;
#while (1e-11) #declare I = 1; #break #end
#debug concat("1e-11 is false: ", str(I, 0, 0), "\n")
#for (J, 0, 0.3, 0.1) #debug concat(" ", str(J, 0, 17)) #end
#debug "\n"
#for (J, 0, 1, 0.25) #end
#debug concat("for leaves: ", str(J, 0, 2), "\n")
#for (K, 5, 1, -2) #debug concat(" k=", str(K, 0, 0)) #end
#debug "\n"
#for (E, 3, 1) #debug "never\n" #end
#debug concat("empty for leaves start: ", str(E, 0, 0), "\n")
#declare N = 0;
#for (A, 1, 4)
  #for (B, 1, A) #declare N = N + 1; #end
#end
#debug concat("nested: ", str(N, 0, 0), "\n")
#declare I = 0;
#while (1)
  #declare I = I + 1;
  #if (I >= 7) #break #end
#end
#debug concat("break from while: ", str(I, 0, 0), "\n")
#for (Q, 1, 10)
  #switch (Q)
    #case (2) #debug " two" #break
    #case (3) #debug " three" #break
  #end
  #if (Q = 4) #break #end
#end
#debug concat(" | break in a case ends the switch only; loop left at ", str(Q, 0, 0), "\n")
#declare C = 0;
#for (I, 1, 3) #declare I = I + 0.5; #declare C = C + 1; #end
#debug concat("body changes the variable: ", str(C, 0, 0), " runs\n")
#declare R = 0;
#while (R < 3)
  #declare R = R + 1;
  #if (R = 2)
    #debug " (two)"
  #else
    #debug " (other)"
  #end
#end
#debug "\n"
#debug "@@end\n"
