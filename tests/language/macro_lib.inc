// macro_lib.inc: macros defined in one file and called from another (macros.pov).
#macro LibTriple(X) #local T = 3 * X; T #end
#macro LibName() "macro_lib" #end
