// looks_like.pov: lights that look like objects: a declared light whose glowing, half-filtering
// sphere moves with it, and a light inside a box; both cast no shadow of their own (POV-Ray);
// last, lights inside a union
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> angle 55 }
#declare Bulb = light_source { <0, 0, 0>, rgb <1, 0.9, 0.8>
  looks_like { sphere { 0, 0.3 pigment { rgbf <1, 1, 0.9, 0.5> } finish { ambient 0 diffuse 0 emission 1 } } }
}
light_source { Bulb translate <-1, 2.2, -0.5> }
light_source { <2, 1.5, -1>, rgb 0.5 looks_like { box { -0.2, 0.2 pigment { rgb <0.3, 0.6, 1> } finish { ambient 1 diffuse 0 } rotate 30 * y } } }
plane { y, 0 pigment { checker rgb 0.8, rgb 0.4 } }
sphere { <0.3, 0.7, 0.8>, 0.7 pigment { rgb <0.8, 0.3, 0.2> } finish { phong 0.5 } }
// lights inside objects are lights, moved with them (POV-Ray's): a spotlight as a union's
// member and a declared one as an object, both carried by the union's transforms
#declare Spot = light_source { <0, 0, 0>, rgb <1.2, 1.6, 2> spotlight point_at <0, -1, 0> radius 12 falloff 18 }
union {
  light_source { <0, 0, 0>, rgb <2, 1.4, 0.8> spotlight point_at <0, -1, 0> radius 10 falloff 15 translate <1.5, 0, 0> }
  object { Spot rotate 10 * z }
  translate <-0.5, 3, 1.5>
}
