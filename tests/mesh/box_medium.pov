// box_medium.pov: a scattering and absorbing medium in a closed mesh2 cube (clock 1, its
// triangles wound every which way) against the same medium in a box (clock 0), lit from
// above, seen through; tests/mesh.sh compares the two images.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.4, -3.2> look_at 0 angle 36 }
light_source { <-2, 6, -3> rgb 1.5 }
background { rgb <0.3, 0.5, 0.9> }
plane { y, -0.9 pigment { checker rgb 0.9 rgb 0.3 scale 0.5 } }
#declare Med = interior { media { absorption 0.6 scattering { 1, 1.4 } } }
#if (clock < 0.5)
  box { -0.5, 0.5 pigment { rgbt 1 } hollow interior { Med } rotate <20, 35, 0> }
#else
  mesh2 {
    vertex_vectors { 8, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0>, <0, 0, 1>, <1, 0, 1>,
      <1, 1, 1>, <0, 1, 1> }
    face_indices { 12, <0, 1, 2>, <0, 2, 3>, <4, 6, 5>, <4, 7, 6>, <0, 4, 5>, <0, 5, 1>,
      <1, 5, 6>, <1, 2, 6>, <2, 6, 7>, <2, 3, 7>, <3, 7, 4>, <3, 0, 4> }
    inside_vector <0, 0, 1>
    translate -0.5
    pigment { rgbt 1 } hollow interior { Med } rotate <20, 35, 0>
  }
#end
