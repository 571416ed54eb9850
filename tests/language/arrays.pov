// Arrays: dimensions, initializers, elements of each kind, defined(), copies, arrays of
// arrays.
#version 3.7;
#debug "@@begin\n"
#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} }
#debug concat("A[1][2] = ", str(A[1][2], 0, 0), " dimensions ", str(dimensions(A), 0, 0),
              " sizes ", str(dimension_size(A, 1), 0, 0), " ", str(dimension_size(A, 2), 0, 0),
              " outside ", str(dimension_size(A, 3), 0, 0), "\n")
#debug concat("A[1.7][1.99999999999] = ", str(A[1.7][1.99999999999], 0, 0), "\n")
#declare B = array[4];
#declare B[2] = "two";
#debug concat("defined ", str(defined(B[0]), 0, 0), str(defined(B[2]), 0, 0), " ", B[2], "\n")
#ifdef (B[2]) #debug "#ifdef of an element\n" #end
#ifndef (B[3]) #debug "#ifndef of an unset element\n" #end
#declare V = array[2] {<1, 2, 3>, <4, 5, 6>}
#debug concat("vector element ", vstr(3, V[1], ",", 0, 0), " component ", str(V[0].y, 0, 0), "\n")
#declare C = A;
#declare C[0][0] = 100;
#debug concat("copies are deep: ", str(A[0][0], 0, 0), " ", str(C[0][0], 0, 0), "\n")
#declare D = array[2];
#declare D[0] = array[2] {10, 20}
#declare D[1] = array[3] {30, 40, 50}
#debug concat("arrays of arrays: ", str(D[1][2], 0, 0), " ", str(dimension_size(D[1], 1), 0, 0), "\n")
#declare E = array[2][2][2][2][2];
#declare E[1][0][1][0][1] = 7;
#debug concat("five dimensions: ", str(E[1][0][1][0][1], 0, 0), "\n")
#declare S = array[3] {"a", "b", "c",}
#declare T = "";
#for (I, 0, 2) #declare T = concat(T, S[I]); #end
#debug concat("strings, trailing comma: ", T, "\n")
#declare W = array[3] {1 2 3}
#debug concat("no commas: ", str(W[0] + W[1] + W[2], 0, 0), "\n")
#declare O = array[2] {sphere {0, 1}, box {0, 1}}
#debug "objects: parsed\n"
#declare N = array[3];
#for (I, 0, 2) #declare N[I] = I * I; #end
#debug concat("filled by a loop: ", str(N[2], 0, 0), "\n")
#debug "@@end\n"
