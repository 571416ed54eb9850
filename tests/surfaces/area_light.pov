// area_light.pov: the soft shadow of a box under a 17 x 17 area light (POV-Ray's full
// subdivision is the trapezoidal rule over the rectangle, which nullray samples
// continuously) beside a circular one; shading from the light's centre, POV-Ray's way
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -5> look_at <0, 0, 0.5> angle 50 }
light_source { <-2, 5, 1>, rgb <0.7, 0.65, 0.6> area_light <3, 0, 0>, <0, 0, 2>, 17, 17 adaptive 100 }
light_source { <3, 4, -1>, rgb <0.2, 0.25, 0.35> area_light <1.5, 0, 0>, <0, 1.5, 0>, 17, 17 adaptive 100 circular }
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0.05 diffuse 0.8 } }
box { <-0.6, 0, -0.6>, <0.6, 1.4, 0.6> rotate 30 * y pigment { rgb <0.8, 0.3, 0.2> } finish { diffuse 0.7 phong 0.5 } }
sphere { <1.6, 0.5, 1.3>, 0.5 pigment { rgb <0.2, 0.5, 0.8> } finish { specular 0.6 } }
