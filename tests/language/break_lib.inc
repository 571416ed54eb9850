// break_lib.inc: a #break inside an included file leaves the loop that includes it
// (edge.pov).
#declare Count = Count + 1;
#if (K = 2) #break #end
