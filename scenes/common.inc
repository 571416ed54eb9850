// common.inc: what the example scenes share: a camera and a floor. Included by
// spotlight_haze.nsc, and found through the including scene's folder.
#ifndef (Common_Inc)
#declare Common_Inc = 1;

#declare Floor_Colour = rgb 0.5;

#macro Unused_Macro(A)
  // macros are skipped when an include defines them; calling one is an error
  A * 2
#end

camera { location <0, 2, -7> look_at <0, 1, 0> right x * image_width / image_height angle 55 }

plane { y, 0 pigment { Floor_Colour } finish { ambient 0 diffuse 0.7 } }
#end
