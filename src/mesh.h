/* mesh.h: a Mesh (scene.h) finished from the arrays its maker filled: the parser's mesh and
 * mesh2, and a file read through OpenMesh (shim_mesh.h). Finishing drops degenerate
 * triangles, computes the box and the triangle BVH, counts the edges that are not shared by
 * exactly two triangles, and for a mesh with an inside works out which side of each triangle
 * faces out. Never traces a scene ray; never parses. */
#ifndef NR_MESH_H
#define NR_MESH_H

#include <stdbool.h>

#include "arena.h"
#include "scene.h"

/* Finishes m. Its arrays (tri, tri_normals, tri_uvs, tri_texture) must be the caller's own
 * writable memory, allocated in a (the scene's): the degenerate triangles are taken out of
 * them in place. The BVH and the outward table go into a too. False when out of memory. */
bool mesh_finish(Mesh *m, Arena *a);

/* Whether a triangle is degenerate (POV-Ray's test: its corners' cross product is zero, or
 * not a number). */
bool mesh_degenerate(Vec3 a, Vec3 b, Vec3 c);

#endif
