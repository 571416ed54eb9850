// medium_glass.pov: an emitting, absorbing medium inside a refracting glass container (ior
// 1.33) in front of an emitting checkered wall (whose inside is behind it: POV-Ray shows media
// only where every object around the ray is hollow): the camera rays bend into the medium
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 0, -5> look_at 0 angle 45 }
plane { -z, -2 pigment { checker rgb <1, 0.9, 0.5>, rgb <0.1, 0.2, 0.4> scale 0.6 } finish { ambient 0 diffuse 0 emission 1 } }
sphere { 0, 1.2 pigment { rgbt <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } hollow
  interior { ior 1.33 media { emission <0.5, 0.25, 0.1> absorption <0.2, 0.4, 0.6>
    method 2 jitter 0 intervals 100 samples 4, 4 } } }
