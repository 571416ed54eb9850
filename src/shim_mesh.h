/* shim_mesh.h: triangle meshes read from OBJ, PLY, OFF and STL files through OpenMesh
 * (shim_mesh.cc), behind a C interface. No C++ exception crosses it, and a file whose header
 * claims more elements than its size can hold is refused before OpenMesh allocates for them.
 * Reads files only; knows nothing of scenes. */
#ifndef NR_SHIM_MESH_H
#define NR_SHIM_MESH_H

#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ShimMesh {
    int n_vertices, n_triangles;
    double *vertices; /* x, y, z per vertex */
    double *normals;  /* x, y, z per vertex, or NULL when the file gives none */
    int *triangles;   /* 3 vertex indices per triangle (polygons fanned into triangles) */
} ShimMesh;

/* Reads the file (its format by its extension). False, with what is wrong in err (without
 * the file's name), when it cannot; then m holds nothing. */
bool shim_mesh_read(const char *path, ShimMesh *m, char *err, size_t err_size);
void shim_mesh_free(ShimMesh *m);

#ifdef __cplusplus
}
#endif

#endif
