/* bvh.h: a bounding volume hierarchy over boxes (SAH-built, binned, flattened depth first),
 * for the scene's objects now and a mesh's triangles later.
 *
 * It knows boxes and item numbers only: what an item is, and how a ray meets it, belong to
 * the caller's callback. Built once; read-only afterwards, so threads share it. */
#ifndef NR_BVH_H
#define NR_BVH_H

#include <stdbool.h>

#include "vecmath.h"

typedef struct BvhNode {
    Vec3 lo, hi;
    int index; /* leaf: first item in Bvh.items; interior: the second child (the first is next) */
    int count; /* leaf: how many items; 0 for an interior node */
} BvhNode;

typedef struct Bvh {
    BvhNode *nodes;
    int n_nodes;
    int *items; /* the caller's item numbers, leaf by leaf */
    int n_items;
} Bvh;

/* Builds over n boxes; item i is reported as ids[i] (or i when ids is NULL). False when out of
 * memory (then b is empty). */
bool bvh_build(Bvh *b, const Vec3 *lo, const Vec3 *hi, const int *ids, int n);
void bvh_free(Bvh *b);

/* Called for each item whose box the ray may meet within (t_min, t_max), nearer boxes first:
 * it returns the new t_max (its nearest hit so far), which prunes the rest. */
typedef double (*BvhRayFn)(void *ctx, int item, double t_max);
void bvh_trace(const Bvh *b, Vec3 o, Vec3 d, double t_min, double t_max, BvhRayFn fn, void *ctx);

/* Called for each item whose box holds p; stop when it returns true. Returns whether one did. */
typedef bool (*BvhPointFn)(void *ctx, int item);
bool bvh_point(const Bvh *b, Vec3 p, BvhPointFn fn, void *ctx);

#endif
