// Strings: every string function, comparisons, escapes.
#version 3.7;
#debug "@@begin\n"
#debug concat("str: [", str(3.14159, -8, 2), "] [", str(-3.14159, -8, 2), "] [",
              str(3.14159, 8, 2), "] [", str(3.14159, 0, -1), "] [", str(2.5, 0, 0), "] [",
              str(3.5, 0, 0), "] [", str(1e300, 0, 2), "]\n")
#debug concat("vstr: [", vstr(3, <1, 2, 3>, ", ", 0, 1), "] [", vstr(3, 5, ",", 0, 0), "] [",
              vstr(2, <1, 2, 3>, "/", 4, 2), "] [", vstr(7, <1, 2, 3, 4, 5>, " ", 0, 0), "]\n")
#debug concat("substr ", substr("Hello", 2, 3), " strupr ", strupr("abc"), " strlwr ",
              strlwr("ABC"), " chr ", chr(65), chr(97), "\n")
#debug concat("strlen ", str(strlen("hello"), 0, 0), " asc ", str(asc("A"), 0, 0), " ",
              str(asc(""), 0, 0), " val ", str(val("3.5e2xyz"), 0, 0), " ", str(val("abc"), 0, 0),
              "\n")
#debug concat("strcmp ", str(strcmp("abc", "ab"), 0, 0), " ", str(strcmp("a", "z"), 0, 0),
              " ", str(strcmp("same", "same"), 0, 0), "\n")
#declare S = "a";
#if (S = "a") #debug "S = \"a\"\n" #end
#if ("abc" < "abd") #debug "abc < abd\n" #end
#if ("b" != "a") #debug "b != a\n" #end
#if ("b" >= "b") #debug "b >= b\n" #end
#debug concat("escapes: [", "tab\there", "] [quote \" backslash \\ apostrophe \']\n")
#declare Long = "";
#for (I, 1, 30) #declare Long = concat(Long, "0123456789"); #end
#debug concat("concat past 255 characters: ", str(strlen(Long), 0, 0), "\n")
#debug concat("file_exists: ", str(file_exists("strings.pov"), 0, 0),
              str(file_exists("no such file.inc"), 0, 0), "\n")
#debug concat("datetime: ", datetime(0), " ", datetime(366.5, "%Y-%m-%d %H"), "\n")
#declare Name = concat("str", "ings");
#debug concat("a string identifier: ", Name, "\n")
#debug "@@end\n"
