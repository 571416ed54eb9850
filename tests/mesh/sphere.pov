// sphere.pov: a smooth mesh2 sphere of 16 256 triangles (clock 1) against the analytic sphere
// it approximates (clock 0), lit the same: tests/mesh.sh renders both and compares them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -4> look_at 0 angle 36 }
light_source { <-4, 6, -5> rgb 1 }
light_source { <4, 1, -2> rgb 0.3 }
background { rgb <0.1, 0.12, 0.2> }
plane { y, -1 pigment { rgb 0.6 } }
#declare Look = texture { pigment { rgb <0.9, 0.5, 0.3> } finish { specular 0.4 roughness 0.05 } }
#if (clock < 0.5)
  sphere { 0, 1 texture { Look } }
#else
  #declare Lat = 64;
  #declare Lon = 128;
  #macro P(I, J)
    #local Th = pi * I / Lat;
    #local Ph = 2 * pi * J / Lon;
    <sin(Th) * cos(Ph), cos(Th), sin(Th) * sin(Ph)>
  #end
  mesh2 {
    vertex_vectors { (Lat + 1) * Lon
      #for (I, 0, Lat) #for (J, 0, Lon - 1) , P(I, J) #end #end }
    normal_vectors { (Lat + 1) * Lon
      #for (I, 0, Lat) #for (J, 0, Lon - 1) , P(I, J) #end #end }
    face_indices { 2 * Lat * Lon
      #for (I, 0, Lat - 1) #for (J, 0, Lon - 1)
        #local A = I * Lon + J; #local B = I * Lon + mod(J + 1, Lon);
        , <A, B, B + Lon>, <A, B + Lon, A + Lon>
      #end #end }
    inside_vector y
    texture { Look }
  }
#end
