// gamma.pov: a scene in POV-Ray's working gamma 2.2 (assumed_gamma 2.2, as 57 of POV-Ray's
// examples are): its colour numbers are linear values to the power 1/2.2, lit as they are, and
// written back to linear; the image map is decoded, then encoded into the working gamma.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 0, -3> look_at 0 angle 40 }
light_source { <-3, 5, -6> rgb 0.8 }
plane { -z, -1 pigment { checker rgb <0.8, 0.5, 0.2>, rgb 0.3 } finish { ambient 0.1 diffuse 0.7 } }
sphere { <0.9, -0.5, -0.3>, 0.35 pigment { rgb <0.2, 0.4, 0.9> } finish { phong 0.8 } }
box { <-0.6, -0.6, -0.1>, <0.6, 0.6, 0>
  pigment { image_map { png "image.png" } translate -0.5 scale 1.2 } finish { ambient 1 diffuse 0 } }
