// sky.pov: a gradient sky_sphere of two layers (the upper one partly transparent, emission
// 0.9) seen directly and in a mirror; POV-Ray wraps gradient y below the horizon (1 + y).
// The sky is declared and used with a transform; the red sky_sphere before it is replaced.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 1.2, 0> angle 70 }
light_source { <-5, 8, -6>, 1 }
sky_sphere { pigment { rgb <1, 0, 0> } }
#declare Sky = sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.9, 0.8, 0.7>] [0.4 rgb <0.3, 0.5, 0.9>] [1 rgb <0.05, 0.1, 0.4>] } }
  pigment { radial frequency 8 color_map { [0 rgbt <1, 1, 1, 1>] [0.6 rgbt <1, 1, 1, 1>] [0.8 rgbt <1, 0.9, 0.8, 0.3>] [1 rgbt <1, 1, 1, 0.2>] } }
  emission 0.9
}
sky_sphere { Sky rotate 10 * x }
plane { y, 0 pigment { rgb <0.5, 0.45, 0.4> } finish { diffuse 0.7 ambient 0.1 } }
sphere { <0.8, 1.1, 0.5>, 1 pigment { rgb 1 } finish { ambient 0 diffuse 0 reflection 0.9 } }
