// glass.pov: glass with Fresnel reflection (conserve_energy) and a green fade in front of an
// emitting checkered wall, beside a filtering and a transmitting sphere; the floor sees their
// shadows, which POV-Ray's lights cast straight through the glass. The big sphere's glass is
// a declared material; the small one's material texture is a layer over its own pigment
// (POV-Ray's rule: the layer's default pigment is opaque black).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 48 }
light_source { <3, 8, -6>, 1 }
plane { -z, -3 pigment { checker rgb <1, 0.6, 0.2>, rgb <0.2, 0.4, 1> scale 0.75 } finish { ambient 0 diffuse 0 emission 1 } }
plane { y, 0 pigment { rgb 0.7 } finish { ambient 0.1 diffuse 0.6 } }
#declare M_Glass = material {
  texture { pigment { rgbf <0.95, 1, 0.95, 0.95> } finish { ambient 0 diffuse 0 phong 0.8 reflection { 0, 1 fresnel } conserve_energy } }
  interior { ior 1.5 fade_distance 1.5 fade_power 1001 fade_color <0.6, 0.9, 0.7> }
}
sphere { <-0.3, 1.2, 0>, 1.1 material { M_Glass } }
sphere { <1.9, 0.6, -0.8>, 0.6 pigment { rgbf <1, 0.5, 0.3, 0.8> } material { texture { finish { ambient 0.1 diffuse 0.3 } } interior { ior 1.33 } } }
sphere { <-2.1, 0.5, -1>, 0.5 pigment { rgbt <0.3, 0.8, 0.4, 0.6> } finish { ambient 0.1 diffuse 0.5 specular 0.6 } }
