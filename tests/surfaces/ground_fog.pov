// ground_fog.pov: POV-Ray's ground fog (fog_type 2) over a floor and in front of the sky:
// densest below fog_offset, thinning as 1 / (1 + h^2) above it in units of fog_alt, with
// the sky seen through it (POV-Ray integrates a sky ray to 2e10, nullray to 1e7: both are
// converged); both compute it per ray in closed form
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -6> look_at <0, 1, 0> angle 60 }
light_source { <-4, 9, -5>, 1 }
background { rgb <0.2, 0.35, 0.7> }
fog { fog_type 2 distance 3 color rgb <0.9, 0.85, 0.8> fog_offset 0.5 fog_alt 0.7 up <0, 1, 0> }
plane { y, 0 pigment { checker rgb 0.8, rgb <0.3, 0.4, 0.3> scale 2 } finish { ambient 0.2 diffuse 0.6 } }
sphere { <1, 1.5, 3>, 1.5 pigment { rgb <0.8, 0.3, 0.2> } finish { ambient 0.2 diffuse 0.6 } }
