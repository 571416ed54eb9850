// diffuse.pov: a white plane, diffuse 0.6, under a POV-Ray light of colour 1 straight above:
// POV-Ray shows 0.6 times cos (no 1/r^2), whatever the distance; brilliance 1
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, 0> look_at 0 angle 50 right x up z }
light_source { <0, 1000, 0>, 1 }
plane { y, 0 pigment { rgb 1 } finish { diffuse 0.6 ambient 0 } }
