// A quadratic-spline lathe: POV-Ray's default solver (no sturm) misses its wall between
// y = 0.5 and 1.1 and its sturm solver misses it at y = 1.5 (trace() gives <0, 0, 0>);
// nullray's root isolation finds all eight. tests/isosurface.sh checks each of nullray's
// hits against the spline itself: its radius at the hit's height.
#version 3.7;
#declare N = <9, 9, 9>;
#declare Vase = lathe { quadratic_spline 6, <0, -0.1>, <0, 0>, <0.8, 0.3>, <0.5, 1>, <0.7, 1.5>, <0.6, 1.6> }
#for (Y, 0.1, 1.5, 0.2)
  #declare P = trace(Vase, <-5, Y, 0.1>, x, N);
  #debug concat("vase ", vstr(3, P, ",", 0, 7), "\n")
#end
