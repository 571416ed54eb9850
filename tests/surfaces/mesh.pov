// mesh.pov: POV-Ray's triangle meshes. Left, a mesh2 square of four triangles, three with
// textures of their own from its texture_list and one in the mesh's; right, a smooth mesh2
// dome (normal_vectors through normal_indices, one face left flat; its faces written as
// expressions, the copy as mesh2 { Dome ... }) and a mesh of flat and
// smooth triangles with a declared texture; front, a closed mesh2 cube with an
// inside_vector, a sphere cut out of it (CSG needs its inside); all moved after they were
// made, their textures with them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -6> look_at <0, 0.4, 0> angle 46 }
light_source { <-4, 8, -6> rgb 1 }
light_source { <5, 3, -3> rgb 0.4 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -0.6 pigment { checker rgb 0.8 rgb 0.55 scale 0.7 } }

mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 0.4, 0> }
  texture_list { 3,
    texture { pigment { rgb <0.9, 0.2, 0.1> } }
    texture { pigment { rgb <0.1, 0.8, 0.2> } finish { specular 0.6 roughness 0.02 } }
    texture { pigment { checker rgb <0.2, 0.3, 0.9> rgb 1 scale 0.25 } } }
  face_indices { 4, <0, 1, 4>, 0, <1, 2, 4>, 1, <2, 3, 4>, 2, <3, 0, 4> }
  pigment { rgb <0.9, 0.8, 0.3> }
  rotate y * 20 translate <-1.7, 0, 0.6>
}

#declare Dome = mesh2 {
  vertex_vectors { 7, <0, 1, 0>, <1, 0, 0>, <0.5, 0, 0.866>, <-0.5, 0, 0.866>, <-1, 0, 0>,
    <-0.5, 0, -0.866>, <0.5, 0, -0.866> }
  normal_vectors { 7, <0, 1, 0>, <1, 0.5, 0>, <0.5, 0.5, 0.866>, <-0.5, 0.5, 0.866>,
    <-1, 0.5, 0>, <-0.5, 0.5, -0.866>, <0.5, 0.5, -0.866> }
  // faces as expressions, as shapes.inc writes them: F + <0, k, k> is a face, not a texture
  #local F = <0, 1, 2>;
  face_indices { 6, F, F + <0, 1, 1>, F + 2 * <0, 1, 1>, F + 3 * <0, 1, 1>, F + <0, 4, 4>, <0, 6, 1> }
  normal_indices { 5, <0, 1, 2>, <0, 2, 3>, <0, 3, 4>, <0, 4, 5>, <0, 5, 6> }
  pigment { rgb <0.85, 0.85, 0.9> }
  finish { specular 0.5 roughness 0.03 }
}
mesh2 { Dome scale 0.9 rotate y * 15 translate <1.6, -0.1, 1.2> } // POV-Ray's mesh2 { ID ... }

#declare T_Blue = texture { pigment { rgb <0.2, 0.4, 1> } }
mesh {
  triangle { <0, 0, 0>, <1, 0, 0>, <0.5, 1, 0> texture { T_Blue } }
  smooth_triangle { <1, 0, 0>, <0.3, 0.2, -1>, <1, 0, 1>, <1, 0.2, 0>, <0.5, 1, 0>, <0, 1, -0.3> }
  triangle { <0, 0, 0>, <0.5, 1, 0>, <0, 0, 1> uv_vectors <0, 0>, <1, 0>, <0, 1> }
  pigment { rgb <1, 0.6, 0.2> }
  scale 0.9 translate <0.3, -0.6, 1.4>
}

difference {
  mesh2 {
    vertex_vectors { 8, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0>, <0, 0, 1>, <1, 0, 1>,
      <1, 1, 1>, <0, 1, 1> }
    // written with no care for the winding: POV-Ray's inside is the ray parity alone
    face_indices { 12, <0, 1, 2>, <0, 2, 3>, <4, 6, 5>, <4, 7, 6>, <0, 4, 5>, <0, 5, 1>,
      <1, 5, 6>, <1, 2, 6>, <2, 6, 7>, <2, 3, 7>, <3, 7, 4>, <3, 0, 4> }
    inside_vector <0, 0, 1>
    translate -0.5
  }
  sphere { <-0.5, 0.5, -0.5>, 0.6 }
  pigment { rgb <0.6, 0.9, 0.7> }
  scale 1.1 rotate y * -25 translate <-0.1, -0.05, -1.3>
}
