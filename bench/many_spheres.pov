// bench/many_spheres.pov: N x N spheres made by nested #for loops (N = 300: 90,000 spheres),
// on a plane, lit by a point light, seen from above at an angle. Run by bench/many_spheres.
#version 3.7;
#ifndef (N) #declare N = 300; #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.55, -0.75> look_at <0, 0, 0.05> angle 60 }
light_source { <-2, 4, -3> rgb 1 }
background { rgb <0.6, 0.7, 0.9> }
plane { y, 0 pigment { rgb 0.8 } }
#declare Step = 1 / N;
#declare R = seed(7);
#for (I, 0, N - 1)
  #for (J, 0, N - 1)
    sphere { <(I + 0.5) * Step - 0.5, 0, (J + 0.5) * Step - 0.5>, Step * (0.2 + 0.25 * rand(R))
      pigment { rgb <rand(R), rand(R), rand(R)> } }
  #end
#end
