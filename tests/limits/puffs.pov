// limits.sh: 350 smoke puffs, each a heterogeneous medium, so that their majorant grids at 32
// cells along the longest axis (32^3 cells of 48 bytes, 1.5 MiB each) would take more than
// the 512 MiB all grids may share: nullray gives them all 31 cells, and says so.
camera { location <0, 0, -30> look_at 0 }
light_source { <10, 20, -20> rgb 1 }
#declare I = 0;
#while (I < 350)
  sphere { <mod(I, 10) - 4.5, mod(div(I, 10), 10) - 4.5, div(I, 100)> * 2, 0.9
    hollow pigment { rgbt 1 }
    interior { media { scattering { 1, <1, 1, 1> }
      density { function { 1 - sqrt(x * x + y * y + z * z) } } } } }
  #declare I = I + 1;
#end
