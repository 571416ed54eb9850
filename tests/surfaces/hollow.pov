// hollow.pov: POV-Ray's hollow rule. Media and fog exist only where every object around is
// hollow: a clear non-hollow sphere inside emitting media is a dark hole in them (left), one in
// fog holds no fog (middle); a hollow container lets the fog in beside its own absorbing media
// (right). POV-Ray 3.7 shows all three so (povray-media-facts 6).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -10> look_at 0 angle 50 }
plane { z, 6 pigment { checker rgb 0.8, rgb 0.3 } finish { ambient 1 diffuse 0 } hollow }
fog { distance 20 color rgb <0.2, 0.3, 0.5> }
sphere { <-3, 0, 0>, 1.4 pigment { rgbt 1 } hollow interior { media { emission <0.5, 0.3, 0.1> } } }
sphere { <-3, 0, 0>, 0.8 pigment { rgbt 1 } }
sphere { 0, 1.4 pigment { rgbt 1 } }
sphere { <3, 0, 0>, 1.4 pigment { rgbt 1 } hollow interior { media { absorption 0.8 } } }
