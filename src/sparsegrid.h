/* sparsegrid.h: a sparse grid of float voxels in bricks of 8 x 8 x 8, the storage of densities
 * read from OpenVDB files (shim_vdb.h). Only the VDB tree's leaf nodes are stored; its tiles
 * and the background are one number each in the brick directory, so a cloud costs its
 * detailed voxels, never a dense copy of its box. Each directory entry keeps the least and
 * largest value under it: the majorant bounds come from those, as the tree's own per-node
 * ranges.
 *
 * Sampling is trilinear between voxel centres, which sit at integer index coordinates
 * (OpenVDB's BoxSampler convention). Built once; read-only afterwards, so threads share it. */
#ifndef NR_SPARSEGRID_H
#define NR_SPARSEGRID_H

#include <stddef.h>
#include <stdint.h>

#include "vecmath.h"

enum { BRICK_LOG2 = 3, BRICK = 1 << BRICK_LOG2, BRICK_VOXELS = BRICK * BRICK * BRICK };

typedef struct SparseGrid {
    Affine to_index; /* the grid's own (world) space to index space */
    Affine to_space; /* index space to the grid's space */
    int b0[3];       /* the directory's first brick, in brick units (index >> 3) */
    int nb[3];       /* the directory's size in bricks */
    /* per brick of the directory (x fastest): >= 0, its voxels at bricks[512 * e]; < 0, the
     * constant constants[-1 - e] throughout */
    int32_t *dir;
    float (*range)[2]; /* per directory entry: least and largest value under it */
    float *bricks;     /* voxel (i, j, k) of a brick at (i << 6) | (j << 3) | k (OpenVDB's) */
    float *constants;  /* constants[0] is the background, the value outside the directory */
    int n_bricks, n_constants;
    float min, max;       /* over everything, the background included */
    size_t bytes;         /* memory the grid holds */
    size_t active_voxels; /* the VDB's, for --dump-scene */
    const char *name;     /* the grid's name in its file */
} SparseGrid;

/* The trilinear value at a point of the grid's space. */
double sparse_grid_sample(const SparseGrid *g, Vec3 p);
/* The least and largest values any sample in the box (grid space) can take. */
void sparse_grid_range(const SparseGrid *g, Vec3 lo, Vec3 hi, double *min, double *max);

#endif
