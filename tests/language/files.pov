// #fopen, #write, #read, #fclose: a file written and read back.
#version 3.7;
#debug "@@begin\n"
#fopen Out "language_data.txt" write
#write (Out, "\"hello\",", 1.5, ",", <1, 2, 3>, ",", -4, "\n")
#fclose Out
#ifndef (Out) #debug "closed file is undefined\n" #end
#fopen In "language_data.txt" read
#read (In, S, F, V, N)
#debug concat("read: ", S, " ", str(F, 0, 2), " ", vstr(3, V, ",", 0, 0), " ", str(N, 0, 0), "\n")
#fclose In
#fopen Out "language_data.txt" write
#write (Out, "1, 2, 3,")
#fclose Out
#fopen In "language_data.txt" read
#declare Sum = 0; #declare Runs = 0;
#while (defined(In))
  #read (In, X)
  #declare Sum = Sum + X; #declare Runs = Runs + 1;
#end
#debug concat("read to the end: ", str(Runs, 0, 0), " runs, sum ", str(Sum, 0, 0), "\n")
#fopen Out "language_data.txt" append
#write (Out, " 4")
#fclose Out
#fopen In "language_data.txt" read
#read (In, A, B, C, D)
#debug concat("appended: ", str(D, 0, 0), "\n")
#fclose In
#debug "@@end\n"
