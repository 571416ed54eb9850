// camera_normal.pov: POV-Ray's camera normal: every camera ray's direction is perturbed by a
// normal pattern at its image point (x0, y0, 0), as if the lens were a rippled sheet of glass;
// an emitting checkered wall seen through an onion pattern
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 angle 45 normal { onion 0.6 scale 0.15 } }
plane { -z, -1 pigment { checker rgb <1, 0.9, 0.5>, rgb <0.1, 0.2, 0.4> scale 1 } finish { ambient 0 diffuse 0 emission 1 } }
