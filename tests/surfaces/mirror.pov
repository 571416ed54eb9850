// mirror.pov: reflection with min, max, falloff and metallic, a plain mirror and a fresnel
// one over a checkered floor under a coloured background
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 2.2, -6> look_at <0, 0.9, 0> angle 52 }
light_source { <-4, 7, -5>, 1 }
background { rgb <0.25, 0.35, 0.6> }
plane { y, 0 pigment { checker rgb <0.8, 0.25, 0.1>, rgb 0.85 scale 1.5 } finish { diffuse 0.8 ambient 0.05 } }
sphere { <-1.6, 1, 0>, 1 pigment { rgb <0.9, 0.75, 0.4> } finish { ambient 0 diffuse 0.1 reflection { 0.15, 0.9 falloff 2 metallic 0.7 } } }
sphere { <0.6, 0.8, 0.4>, 0.8 pigment { rgb 0.1 } finish { ambient 0 diffuse 0.2 reflection 0.85 phong 0.6 } }
sphere { <2.2, 0.9, -0.3>, 0.9 pigment { rgb <0.2, 0.3, 0.8> } finish { ambient 0.05 diffuse 0.5 reflection { 0, 1 fresnel } } interior { ior 2 } }
