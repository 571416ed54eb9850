// #switch: #case, #range, #else, fall-through, #break, nesting.
#version 3.7;
#debug "@@begin\n"
#macro Show(V)
  #switch (V)
    #case (1) #debug " c1" #break
    #case (2) #debug " c2"
    #case (3) #debug " c3" #break
    #range (4, 5) #debug " r45"
    #else #debug " else"
  #end
#end
#for (V, 0, 6) #debug concat(" [", str(V, 0, 0), "]") Show(V) #end
#debug "\n"
#switch (5.0000000001)
  #range (3, 5) #debug "in range\n"
  #else #debug "not in range: #range is exact\n"
#end
#switch (1 + 1e-11)
  #case (1) #debug "#case has the 1e-10 tolerance\n" #break
  #else #debug "no tolerance\n"
#end
#switch (2)
  #case (1)
    #switch (9) #case (9) #debug "wrong\n" #end
  #break
  #case (2)
    #switch (8) #case (8) #debug "nested switch\n" #break #end
    #debug "after the nested switch\n"
  #break
#end
#debug "@@end\n"
