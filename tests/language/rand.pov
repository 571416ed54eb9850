// seed() and rand(): POV-Ray 3.7's stream, value for value.
#version 3.7;
#debug "@@begin\n"
#macro Five(S)
  #local R = seed(S);
  #debug concat("seed ", str(S, 0, 1), ":")
  #for (I, 1, 5) #debug concat(" ", str(rand(R), 0, 8)) #end
  #debug "\n"
#end
Five(0)
Five(1)
Five(42)
Five(-1)
Five(7.9)
Five(-7.9)
Five(123456789)
#declare A = seed(5);
#declare B = A;
#debug concat("copied handles share a stream: ", str(rand(A), 0, 8), " ", str(rand(B), 0, 8), "\n")
#declare C = seed(5);
#declare D = seed(5);
#debug concat("equal seeds, separate streams: ", str(rand(C), 0, 8), " ", str(rand(D), 0, 8), "\n")
#declare Sum = 0;
#declare R = seed(2024);
#for (I, 1, 10000) #declare Sum = Sum + rand(R); #end
#debug concat("10000 draws sum to ", str(Sum, 0, 6), "\n")
#debug "@@end\n"
