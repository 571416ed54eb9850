/* shim_vdb.h: OpenVDB files behind a C interface (shim_vdb.cc): a float grid read into a
 * SparseGrid (its leaf nodes as bricks, its tiles as constants, never a dense copy), and a
 * dense block of voxels written as a VDB fog volume (nullray bake-vdb). No C++ exception
 * crosses it. Reads and writes files only; knows nothing of scenes. */
#ifndef NR_SHIM_VDB_H
#define NR_SHIM_VDB_H

#include <stdbool.h>
#include <stddef.h>

#include "sparsegrid.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Zeroed memory of size bytes, or NULL; the grid's arrays come from it (the scene's arena). */
typedef void *(*ShimAlloc)(void *ctx, size_t size);

/* Reads the float grid called name (NULL: "density", else the file's first float grid) into
 * g. False, with what is wrong in err (without the file's name), when it cannot. */
bool shim_vdb_read(const char *path, const char *name, ShimAlloc alloc, void *alloc_ctx,
                   SparseGrid *g, char *err, size_t err_size);

/* Writes nx * ny * nz voxels (x fastest) as the float grid "density" of a fog volume, voxel
 * (i, j, k)'s centre at origin + voxel * (i, j, k); zero voxels stay inactive background.
 * The file appears whole or not at all (written beside it, then renamed). */
bool shim_vdb_write(const char *path, const float *values, int nx, int ny, int nz,
                    const double origin[3], double voxel, char *err, size_t err_size);

#ifdef __cplusplus
}
#endif

#endif
