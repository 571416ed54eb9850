/* sparsegrid.c: sampling and bounding a sparse brick grid (see sparsegrid.h). */
#include "config.h"

#include "sparsegrid.h"

#include <math.h>
#include <stdbool.h>

/* The brick holding voxel index i (a floor division: indices may be negative). */
static int brick_of(int i)
{
    return (i - (i & (BRICK - 1))) / BRICK;
}

static float voxel(const SparseGrid *g, int i, int j, int k)
{
    int b[3] = {brick_of(i) - g->b0[0], brick_of(j) - g->b0[1], brick_of(k) - g->b0[2]};
    for (int a = 0; a < 3; a++)
        if (b[a] < 0 || b[a] >= g->nb[a])
            return g->constants[0];
    int32_t e = g->dir[((size_t)b[2] * g->nb[1] + b[1]) * g->nb[0] + b[0]];
    if (e < 0)
        return g->constants[-1 - e];
    return g
        ->bricks[(size_t)e * BRICK_VOXELS + ((i & (BRICK - 1)) << (2 * BRICK_LOG2) |
                                             (j & (BRICK - 1)) << BRICK_LOG2 | (k & (BRICK - 1)))];
}

/* Far outside every brick (or not a number): the background, without integer overflow. */
static bool far_off(Vec3 q)
{
    return !(fabs(q.x) < 1e9 && fabs(q.y) < 1e9 && fabs(q.z) < 1e9);
}

double sparse_grid_sample(const SparseGrid *g, Vec3 p)
{
    Vec3 q = affine_point(&g->to_index, p);
    if (far_off(q))
        return g->constants[0];
    double fx = floor(q.x), fy = floor(q.y), fz = floor(q.z);
    int i = (int)fx, j = (int)fy, k = (int)fz;
    double a = q.x - fx, b = q.y - fy, c = q.z - fz;
    double c00 = voxel(g, i, j, k) * (1 - a) + voxel(g, i + 1, j, k) * a;
    double c10 = voxel(g, i, j + 1, k) * (1 - a) + voxel(g, i + 1, j + 1, k) * a;
    double c01 = voxel(g, i, j, k + 1) * (1 - a) + voxel(g, i + 1, j, k + 1) * a;
    double c11 = voxel(g, i, j + 1, k + 1) * (1 - a) + voxel(g, i + 1, j + 1, k + 1) * a;
    return (c00 * (1 - b) + c10 * b) * (1 - c) + (c01 * (1 - b) + c11 * b) * c;
}

void sparse_grid_range(const SparseGrid *g, Vec3 lo, Vec3 hi, double *min, double *max)
{
    /* the box in index space: its corners' box */
    Vec3 a = v3(INFINITY, INFINITY, INFINITY), b = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int c = 0; c < 8; c++) {
        Vec3 q = affine_point(&g->to_index,
                              v3(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z));
        a = v3(fmin(a.x, q.x), fmin(a.y, q.y), fmin(a.z, q.z));
        b = v3(fmax(b.x, q.x), fmax(b.y, q.y), fmax(b.z, q.z));
    }
    *min = g->min, *max = g->max;
    if (far_off(a) || far_off(b))
        return;
    /* a sample at q reads voxels floor(q) and floor(q) + 1 */
    double qa[3] = {a.x, a.y, a.z}, qb[3] = {b.x, b.y, b.z};
    int first[3], last[3];
    bool outside = false;
    size_t entries = 1;
    for (int t = 0; t < 3; t++) {
        first[t] = brick_of((int)floor(qa[t])) - g->b0[t];
        last[t] = brick_of((int)floor(qb[t]) + 1) - g->b0[t];
        if (first[t] < 0 || last[t] >= g->nb[t])
            outside = true;
        first[t] = first[t] < 0 ? 0 : first[t];
        last[t] = last[t] >= g->nb[t] ? g->nb[t] - 1 : last[t];
        if (first[t] > last[t]) { /* entirely outside the directory */
            *min = *max = g->constants[0];
            return;
        }
        entries *= (size_t)(last[t] - first[t] + 1);
    }
    if (entries > (size_t)1 << 22) /* a box this big is bounded by everything at once */
        return;
    double lo_v = outside ? g->constants[0] : INFINITY;
    double hi_v = outside ? g->constants[0] : -INFINITY;
    for (int z = first[2]; z <= last[2]; z++)
        for (int y = first[1]; y <= last[1]; y++) {
            size_t row = ((size_t)z * g->nb[1] + y) * g->nb[0];
            for (int x = first[0]; x <= last[0]; x++) {
                lo_v = fmin(lo_v, g->range[row + x][0]);
                hi_v = fmax(hi_v, g->range[row + x][1]);
            }
        }
    *min = lo_v, *max = hi_v;
}
