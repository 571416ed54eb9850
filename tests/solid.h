/* solid.h: shared by the geometry and CSG tests: an object built as the renderer builds it,
 * the share of random points inside it (its volume), and its silhouette from a grid of
 * parallel rays (its projected area), each checked hit on the way. */
#ifndef NR_TEST_SOLID_H
#define NR_TEST_SOLID_H

#include <math.h>
#include <stdint.h>

#include "geometry.h"
#include "stats.h"
#include "support.h"

enum { VOLUME_POINTS = 400000, GRID = 800 };

/* An object as the renderer sees it: its leaves (with their CSG conditions) and their BVH. */
typedef struct Solid {
    const Object *o;
    PrimList leaves;
    Geometry g;
} Solid;

static Solid solid_of(const Object *o)
{
    Solid sh = {.o = o};
    assert_true(prim_list_of_objects(&sh.leaves, o, 1));
    assert_true(geometry_build(&sh.g, sh.leaves.prims, sh.leaves.n));
    return sh;
}

static void solid_free(Solid *sh)
{
    geometry_free(&sh->g);
    prim_list_free(&sh->leaves);
}

/* xorshift64*: a fixed stream per test (NR_SEED moves it) */
static double uniform(uint64_t *s)
{
    *s ^= *s >> 12, *s ^= *s << 25, *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ull) >> 11) * 0x1.0p-53;
}

/* The share of random points of [lo, hi] inside the primitive, against want, with its
 * binomial standard error; one comparison of `family` in the test. */
static void expect_volume(const Solid *pr, Vec3 lo, Vec3 hi, double want_volume, int family,
                          uint64_t seed)
{
    uint64_t s = test_seed(seed) | 1;
    long in = 0;
    for (int i = 0; i < VOLUME_POINTS; i++) {
        Vec3 p = v3(lo.x + (hi.x - lo.x) * uniform(&s), lo.y + (hi.y - lo.y) * uniform(&s),
                    lo.z + (hi.z - lo.z) * uniform(&s));
        in += object_inside(pr->o, p);
    }
    double box = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
    double share = (double)in / VOLUME_POINTS, want = want_volume / box;
    double se = sqrt(want * (1 - want) / VOLUME_POINTS);
    if (!within_family(share, want, se, INFINITY, family, 0))
        fail_msg("inside share %.6f, volume says %.6f (se %.2g)", share, want, se);
}

/* Rays along -dir through a square grid of side `size` around `centre`, perpendicular to
 * dir; returns the hit area and checks every hit on the way. */
static double silhouette(const Solid *pr, Vec3 centre, Vec3 dir, double size, bool solid)
{
    Vec3 d = v3_normalize(dir);
    Vec3 u = v3_normalize(v3_cross(fabs(d.y) < 0.9 ? v3(0, 1, 0) : v3(1, 0, 0), d));
    Vec3 w = v3_cross(d, u);
    double cell = size / GRID, area = 0;
    for (int i = 0; i < GRID; i++)
        for (int j = 0; j < GRID; j++) {
            Vec3 o = v3_add(
                centre, v3_add(v3_scale(d, 100), v3_add(v3_scale(u, (i + 0.5) * cell - size / 2),
                                                        v3_scale(w, (j + 0.5) * cell - size / 2))));
            Ray ray = {o, v3_scale(d, -1)};
            Hit hit;
            if (!geometry_intersect(&pr->g, &ray, 0, INFINITY, 0, &hit))
                continue;
            area += cell * cell;
            /* just outside along the normal is outside, just inside is inside */
            Vec3 out = v3_add(hit.p, v3_scale(hit.n, 1e-6)),
                 in = v3_sub(hit.p, v3_scale(hit.n, 1e-6));
            if (solid && (object_inside(pr->o, out) || !object_inside(pr->o, in)))
                fail_msg("the hit at <%g, %g, %g> has its normal <%g, %g, %g> the wrong way",
                         hit.p.x, hit.p.y, hit.p.z, hit.n.x, hit.n.y, hit.n.z);
            if (solid && v3_dot(hit.n, ray.d) > 1e-12)
                fail_msg("a front hit whose normal faces away from the ray");
        }
    return area;
}

static void expect_area(double got, double want, double perimeter, double size)
{
    double slack = perimeter * size / GRID; /* the cells the silhouette's edge crosses */
    if (fabs(got - want) > slack)
        fail_msg("silhouette area %.6f, expected %.6f (+- %.4f)", got, want, slack);
}

#endif
