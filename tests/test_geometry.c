/* test_geometry.c: the primitives against closed forms, through geometry.h as the renderer
 * uses them and as the parser builds them from scene text:
 *   - volume: the share of uniform random points of a box that geometry_inside counts, against
 *     the solid's volume over the box's (binomial standard error, family-wise tolerance);
 *   - silhouette: a grid of parallel rays, the hit cells' area against the projected area
 *     (the grid's edge cells bound the error: perimeter times cell size);
 *   - surface: every hit point lies on the surface, its normal points out of the solid.
 * A cone is a frustum: V = pi h (r0^2 + r0 r1 + r1^2) / 3; seen side on, a trapezoid of area
 * (r0 + r1) h; along its axis, a disc of the larger radius. A disc with a hole is a ring of
 * area pi (R^2 - r^2) seen face on, from either side; a triangle, half its edges' cross
 * product. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "geometry.h"
#include "stats.h"
#include "support.h"

enum { VOLUME_POINTS = 400000, GRID = 800 };

/* The scene's first object, which must be a primitive. */
static Prim first_prim(const Scene *s)
{
    assert_true(s->n_objects >= 1);
    return (Prim){.object = &s->objects[0], .texture = NULL, .container = -1, .light = -1};
}

/* xorshift64*: a fixed stream per test (NR_SEED moves it) */
static double uniform(uint64_t *s)
{
    *s ^= *s >> 12, *s ^= *s << 25, *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ull) >> 11) * 0x1.0p-53;
}

/* The share of random points of [lo, hi] inside the primitive, against want, with its
 * binomial standard error; one comparison of `family` in the test. */
static void expect_volume(const Prim *pr, Vec3 lo, Vec3 hi, double want_volume, int family,
                          uint64_t seed)
{
    uint64_t s = test_seed(seed) | 1;
    long in = 0;
    for (int i = 0; i < VOLUME_POINTS; i++) {
        Vec3 p = v3(lo.x + (hi.x - lo.x) * uniform(&s), lo.y + (hi.y - lo.y) * uniform(&s),
                    lo.z + (hi.z - lo.z) * uniform(&s));
        in += geometry_inside(pr, p);
    }
    double box = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
    double share = (double)in / VOLUME_POINTS, want = want_volume / box;
    double se = sqrt(want * (1 - want) / VOLUME_POINTS);
    if (!within_family(share, want, se, INFINITY, family, 0))
        fail_msg("inside share %.6f, volume says %.6f (se %.2g)", share, want, se);
}

/* Rays along -dir through a square grid of side `size` around `centre`, perpendicular to
 * dir; returns the hit area and checks every hit on the way. */
static double silhouette(const Prim *pr, Vec3 centre, Vec3 dir, double size, bool solid)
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
            if (!geometry_intersect(pr, 1, &ray, 0, INFINITY, &hit))
                continue;
            area += cell * cell;
            /* just outside along the normal is outside, just inside is inside */
            Vec3 out = v3_add(hit.p, v3_scale(hit.n, 1e-6)),
                 in = v3_sub(hit.p, v3_scale(hit.n, 1e-6));
            if (solid && (geometry_inside(pr, out) || !geometry_inside(pr, in)))
                fail_msg("the hit at <%g, %g, %g> has its normal <%g, %g, %g> the wrong way",
                         hit.p.x, hit.p.y, hit.p.z, hit.n.x, hit.n.y, hit.n.z);
            if (v3_dot(hit.n, ray.d) > 1e-12)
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

static void cone_volume_and_silhouettes(void **state)
{
    (void)state;
    Scene *s = parse_ok("cone { <0, -1, 0>, 1, <0, 1, 0>, 0.4 }\n");
    Prim pr = first_prim(s);
    double r0 = 1, r1 = 0.4, h = 2;
    expect_volume(&pr, v3(-1, -1, -1), v3(1, 1, 1), M_PI * h * (r0 * r0 + r0 * r1 + r1 * r1) / 3, 1,
                  11);
    double side = silhouette(&pr, v3(0, 0, 0), v3(0, 0, 1), 2.4, true);
    double slant = sqrt(h * h + (r0 - r1) * (r0 - r1));
    expect_area(side, (r0 + r1) * h, 2 * (r0 + r1) + 2 * slant, 2.4);
    double axial = silhouette(&pr, v3(0, 0, 0), v3(0, 1, 0), 2.4, true); /* from the narrow end */
    expect_area(axial, M_PI * r0 * r0, 2 * M_PI * r0, 2.4);
    double below = silhouette(&pr, v3(0, 0, 0), v3(0, -1, 0), 2.4, true); /* the base disc */
    expect_area(below, M_PI * r0 * r0, 2 * M_PI * r0, 2.4);
    scene_free(s);
}

static void pointed_cone_and_open_cone(void **state)
{
    (void)state;
    /* a point at the cap: the side alone, its apex normal finite */
    Scene *s = parse_ok("cone { <0, 0, 0>, 0.5, <0, 0, 2>, 0 }\n");
    Prim pr = first_prim(s);
    expect_volume(&pr, v3(-0.5, -0.5, 0), v3(0.5, 0.5, 2), M_PI * 2 * 0.25 / 3, 1, 12);
    expect_area(silhouette(&pr, v3(0, 0, 1), v3(1, 0, 0), 2.2, true), 0.5 * 2, 2 + 2 * sqrt(4.25),
                2.2);
    scene_free(s);
    /* open: seen along the axis from the wide end, rays through the missing discs pass
     * straight through (within the narrow radius) or meet the side from inside: an annulus */
    s = parse_ok("cone { <0, 0, 0>, 1, <0, 2, 0>, 0.5 open }\n");
    Prim open = first_prim(s);
    assert_true(open.object->shape.cone.open);
    double cell = 2.4 / GRID, area = 0;
    for (int i = 0; i < GRID; i++)
        for (int j = 0; j < GRID; j++) {
            Ray ray = {v3((i + 0.5) * cell - 1.2, -10, (j + 0.5) * cell - 1.2), v3(0, 1, 0)};
            Hit hit;
            if (geometry_intersect(&open, 1, &ray, 0, INFINITY, &hit)) {
                area += cell * cell;
                assert_true(hit.p.y > 0 && hit.p.y <= 2 + 1e-9); /* the side, not a cap */
            }
        }
    expect_area(area, M_PI * (1.0 - 0.25), 2 * M_PI * 1.5, 2.4);
    scene_free(s);
}

static void disc_with_a_hole(void **state)
{
    (void)state;
    /* seen face on: the ring's area; edge on: nothing; a disc has no inside (POV-Ray) */
    Scene *s = parse_ok("disc { <0.1, 0, 0>, <1, 1, 0>, 1, 0.4 }\n");
    Prim pr = first_prim(s);
    Vec3 n = v3_normalize(v3(1, 1, 0));
    double ring = M_PI * (1 - 0.16);
    expect_area(silhouette(&pr, v3(0.1, 0, 0), n, 2.4, false), ring, 2 * M_PI * 1.4, 2.4);
    expect_area(silhouette(&pr, v3(0.1, 0, 0), v3_scale(n, -1), 2.4, false), ring, 2 * M_PI * 1.4,
                2.4);
    assert_true(silhouette(&pr, v3(0.1, 0, 0), v3(0, 0, 1), 2.4, false) < 2.4 * 2.4 / GRID);
    assert_false(geometry_inside(&pr, v3(0.1, 0, 0)));
    Vec3 on_ring = v3(0.1, 0, 0.7); /* 0.7 from the centre, within the plane */
    Ray ray = {v3_add(on_ring, v3_scale(n, 5)), v3_scale(n, -1)};
    Hit hit;
    assert_true(geometry_intersect(&pr, 1, &ray, 0, INFINITY, &hit));
    assert_true(fabs(hit.t - 5) < 1e-12);
    assert_true(v3_dot(hit.n, ray.d) < 0); /* facing the ray, the side it comes from */
    ray.o = v3_add(v3(0.1, 0, 0), v3_scale(n, 5));
    assert_false(geometry_intersect(&pr, 1, &ray, 0, INFINITY, &hit)); /* the hole */
    scene_free(s);
}

static void triangles(void **state)
{
    (void)state;
    /* seen along its normal, from either side: half the cross product of two edges */
    Scene *s = parse_ok("triangle { <0, 0, 0>, <1.5, 0.2, 0>, <0.3, 1.1, 0.4> }\n"
                        "smooth_triangle { <0, 0, 0>, <0, 0, -1>, <1, 0, 0>, <0, 0, -1>,\n"
                        "                  <0, 1, 0>, <0.6, 0, -0.8> }\n");
    Prim flat = first_prim(s);
    const Vec3 *v = flat.object->shape.triangle.v;
    Vec3 c = v3_cross(v3_sub(v[1], v[0]), v3_sub(v[2], v[0]));
    double area = v3_length(c) / 2, perimeter = v3_length(v3_sub(v[1], v[0])) +
                                                v3_length(v3_sub(v[2], v[1])) +
                                                v3_length(v3_sub(v[0], v[2]));
    Vec3 mid = v3_scale(v3_add(v[0], v3_add(v[1], v[2])), 1.0 / 3);
    expect_area(silhouette(&flat, mid, c, 3, false), area, perimeter, 3);
    expect_area(silhouette(&flat, mid, v3_scale(c, -1), 3, false), area, perimeter, 3);
    assert_false(geometry_inside(&flat, mid));
    /* smooth: at a corner the normal is that corner's own; between them, their blend */
    Prim smooth = {.object = &s->objects[1], .texture = NULL, .container = -1, .light = -1};
    Hit hit;
    Ray at_corner = {v3(0.999, 0.0005, -5), v3(0, 0, 1)};
    assert_true(geometry_intersect(&smooth, 1, &at_corner, 0, INFINITY, &hit));
    assert_true(v3_length(v3_sub(hit.n, v3(0, 0, -1))) < 1e-2);
    Ray near_top = {v3(0.0005, 0.999, -5), v3(0, 0, 1)};
    assert_true(geometry_intersect(&smooth, 1, &near_top, 0, INFINITY, &hit));
    assert_true(v3_length(v3_sub(hit.n, v3(0.6, 0, -0.8))) < 1e-2);
    scene_free(s);
}

static void transformed_cone(void **state)
{
    (void)state;
    /* scale <2, 1, 1> then rotate: the volume scales by 2, wherever the cone turns */
    Scene *s = parse_ok("cone { 0, 1, y, 0.5 scale <2, 1, 1> rotate <30, 0, 45> }\n");
    Prim pr = first_prim(s);
    Vec3 lo, hi;
    assert_true(geometry_bounds(&pr, &lo, &hi));
    expect_volume(&pr, lo, hi, 2 * M_PI * 1 * (1 + 0.5 + 0.25) / 3, 1, 13);
    scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cone_volume_and_silhouettes),
        cmocka_unit_test(pointed_cone_and_open_cone),
        cmocka_unit_test(disc_with_a_hole),
        cmocka_unit_test(triangles),
        cmocka_unit_test(transformed_cone),
    };
    return run_test_group("geometry", tests);
}
