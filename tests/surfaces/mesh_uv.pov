// mesh_uv.pov: POV-Ray's uv_mapping on meshes: each pigment is evaluated at the surface's
// (u, v, 0), interpolated from the corners' uv_vectors, through its own transforms only, so
// moving the mesh moves its picture with it. Left, a mesh2 square with uv_indices and a
// uv-mapped image_map; middle, a mesh2 pyramid whose uvs follow its vertices, a
// texture-level uv_mapping with a transform in the texture; right, a mesh of triangles with
// their own uv_vectors and an object-level uv_mapping before the texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -5.5> look_at <0, 0.2, 0> angle 45 }
light_source { <-3, 6, -5> rgb 1 }
light_source { <4, 3, -3> rgb 0.35 }
background { rgb <0.1, 0.12, 0.2> }
plane { y, -0.5 pigment { rgb 0.5 } }

mesh2 {
  vertex_vectors { 4, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <0, 1, 2>, <0, 2, 3> }
  pigment { uv_mapping image_map { png "image.png" } }
  finish { ambient 0.1 diffuse 0.8 }
  rotate <-40, 25, 0> translate <-2.1, 0.4, 0.3>
}

mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.2, 0> }
  uv_vectors { 5, <0, 0>, <1, 0>, <0, 1>, <1, 1>, <0.5, 0.5> }
  face_indices { 4, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4> }
  texture { uv_mapping pigment { checker rgb <0.9, 0.3, 0.1> rgb 0.95 scale 0.125 } rotate z * 30 }
  scale 0.8 rotate y * 20 translate <0, -0.5, 0.6>
}

mesh {
  triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> uv_vectors <0, 0>, <1, 0>, <0, 1> }
  triangle { <1, 0, 0>, <1, 1, 0>, <0, 1, 0> uv_vectors <1, 0>, <1, 1>, <0, 1> }
  uv_mapping
  texture { pigment { gradient x color_map { [0 rgb <0.1, 0.3, 0.9>] [1 rgb <0.9, 0.9, 0.2>] } } }
  translate <-0.5, -0.5, 0> scale 1.4 rotate <10, -30, 0> translate <1.9, 0.5, 0.5>
}
