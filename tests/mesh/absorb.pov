// absorb.pov: a purely absorbing medium (absorption 0.7) in a closed mesh2 cube seen face on
// by an orthographic camera framing exactly its front face, against a white background:
// every pixel sees it through one unit of the medium, exp(-0.7) = 0.496585.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> look_at 0 right 0.999 * x up 0.999 * y }
background { rgb 1 }
mesh2 {
  vertex_vectors { 8, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0>, <0, 0, 1>, <1, 0, 1>,
    <1, 1, 1>, <0, 1, 1> }
  face_indices { 12, <0, 1, 2>, <0, 2, 3>, <4, 6, 5>, <4, 7, 6>, <0, 4, 5>, <0, 5, 1>,
    <1, 5, 6>, <1, 2, 6>, <2, 6, 7>, <2, 3, 7>, <3, 7, 4>, <3, 0, 4> }
  inside_vector <0.1, 0.2, 1>
  translate -0.5
  pigment { rgbt 1 } hollow interior { media { absorption 0.7 } }
}
