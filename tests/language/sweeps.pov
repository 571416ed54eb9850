// sphere_sweep (linear: exact) and bicubic_patch (type 1, meshed 2^u_steps x 2^v_steps as
// POV-Ray meshes it) as POV-Ray 3.7 traces them. Curved sphere_sweeps are left out: nullray
// follows them through straight pieces (within 1e-3 here, not to 4 decimals).
#version 3.7;
#debug "@@begin\n"
#macro Z(F) (abs(F) < 5e-5 ? 0 : F) #end
#macro V(L, A) #debug concat(L, " ", vstr(3, <Z(A.x), Z(A.y), Z(A.z)>, ",", 0, 4), "\n") #end
#macro I(L, O, P) #debug concat(L, " ", str(inside(O, P), 0, 0), "\n") #end
#declare N = <9, 9, 9>;
#declare S = sphere_sweep { linear_spline 3, <-1, 0, 0>, 0.5, <1, 0, 0>, 0.2, <1, 1, 0>, 0.3 }
#declare S2 = sphere_sweep { linear_spline 4, <0, 0, 0>, 0.1, <0, 1, 0>, 0.4, <1, 1, 1>, 0.2, <1, 0, 1>, 0.2 rotate 10*x }
#declare P = bicubic_patch { type 1 u_steps 4 v_steps 4
  <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <3, 0, 0>,
  <0, 1, 1>, <1, 1, 2>, <2, 1, 2>, <3, 1, 1>,
  <0, 2, 1>, <1, 2, 2>, <2, 2, 2>, <3, 2, 1>,
  <0, 3, 0>, <1, 3, 0>, <2, 3, 0>, <3, 3, 0> }
V("s1", trace(S, <0, 5, 0.1>, -y, N)) V("n", N)
V("s2", trace(S, <0.3, 0, -5>, z, N)) V("n", N)
V("s3", trace(S, <1, 0.5, -5>, z, N)) V("n", N)
V("s4", trace(S, <-5, 0.05, 0>, x, N)) V("n", N)
V("t1", trace(S2, <0.5, 5, 0.5>, -y, N)) V("n", N)
V("t2", trace(S2, <-5, 0.5, 0.05>, x, N)) V("n", N)
V("p1", trace(P, <1.5, 1.5, -5>, z, N)) V("n", N)
V("p2", trace(P, <0.4, 0.3, -5>, z, N)) V("n", N)
V("p3", trace(P, <2.7, 2.1, 5>, -z, N)) V("n", N)
I("in_s", S, <0, 0, 0>) I("out_s", S, <0, 0.45, 0>) I("in_t", S2, <0, 0.5, 0>)
#debug "@@end\n"
