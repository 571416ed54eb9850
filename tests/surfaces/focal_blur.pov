// focal_blur.pov: POV-Ray's focal blur: sharp at focal_point (the checkered sphere), blurred
// nearer and farther; POV-Ray samples its lens disc up to 200 times a pixel, nullray integrates it
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.8, 0> angle 50
  aperture 0.8 focal_point <0, 0.8, 0> blur_samples 200 confidence 0.999 variance 1/100000 }
light_source { <-4, 8, -6>, 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.2 scale 0.5 } }
sphere { <-1.6, 0.6, -2.5>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
sphere { <0, 0.8, 0>, 0.8 pigment { checker rgb <0.2, 0.5, 0.9>, rgb 1 scale 0.25 } }
sphere { <1.8, 0.8, 4>, 0.8 pigment { rgb <0.3, 0.8, 0.3> } }
