/* test_csg.c: CSG, inverse and clipped_by against closed forms, through the code the renderer
 * uses (solid.h builds each object as world.c does), and the object BVH against brute force:
 *   - volumes by the share of random points inside (binomial error, family-wise tolerance):
 *     a shell 4/3 pi (R^3 - r^3); the lens of two unit spheres a unit apart 5 pi / 12; a box
 *     less a ball 8 - 4/3 pi r^3, written as a difference and as an intersection with an
 *     inverted ball; two spheres' union 8/3 pi - 5 pi / 12 through De Morgan's inverse; a
 *     clipped ball 4/3 pi - pi h^2 (3 - h) / 3 (the cap of height h cut off);
 *   - silhouettes: the lens seen along its axis is a disc of radius sqrt(3)/2;
 *   - the surfaces a ray meets, in order: a merge has none inside it, a union all of them, a
 *     difference's hole faces into the hole;
 *   - a medium in a shell: transmittance exp(-sigma (chord_R - chord_r)), quadrant by quadrant;
 *   - the BVH: nearest hits on 3000 random spheres equal a brute-force loop's; rays along an
 *     axis through boxes' faces and edges hit. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "frame.h"
#include "solid.h"

/* Volumes of one test are one family: 2 comparisons in most, 3 in the inverse test. */
static void expect_volume_of(const char *text, Vec3 lo, Vec3 hi, double want, int family,
                             uint64_t seed)
{
    Scene *s = parse_ok(text);
    Solid sh = solid_of(&s->objects[0]);
    expect_volume(&sh, lo, hi, want, family, seed);
    solid_free(&sh);
    scene_free(s);
}

static void shell_is_a_difference(void **state)
{
    (void)state;
    Scene *s = parse_ok("difference { sphere { 0, 1 } sphere { 0, 0.6 } }\n");
    Solid sh = solid_of(&s->objects[0]);
    expect_volume(&sh, v3(-1, -1, -1), v3(1, 1, 1), 4.0 / 3 * M_PI * (1 - 0.216), 1, 21);
    /* from outside: the outer sphere's disc, every hit's normal pointing out of the shell */
    expect_area(silhouette(&sh, v3(0, 0, 0), v3(0, 0, 1), 2.4, true), M_PI, 2 * M_PI, 2.4);
    /* through the centre: out at 4, into the hole at 4.4 (facing the hole), 5.6, 6 */
    Ray ray = {v3(0, 0, -5), v3(0, 0, 1)};
    const double want[4] = {4, 4.4, 5.6, 6}, facing[4] = {-1, 1, -1, 1};
    double t = 0;
    for (int i = 0; i < 4; i++) {
        Hit hit;
        assert_true(geometry_intersect(&sh.g, &ray, t, INFINITY, 0, &hit));
        assert_true(fabs(hit.t - want[i]) < 1e-12);
        assert_true(fabs(hit.n.z - facing[i]) < 1e-12);
        t = hit.t;
    }
    Hit hit;
    assert_false(geometry_intersect(&sh.g, &ray, t, INFINITY, 0, &hit));
    solid_free(&sh);
    scene_free(s);
}

static void lens_is_an_intersection(void **state)
{
    (void)state;
    Scene *s = parse_ok("intersection { sphere { -0.5*x, 1 } sphere { 0.5*x, 1 } }\n");
    Solid sh = solid_of(&s->objects[0]);
    expect_volume(&sh, v3(-0.5, -1, -1), v3(0.5, 1, 1), 5 * M_PI / 12, 2, 22);
    double r = sqrt(0.75);
    expect_area(silhouette(&sh, v3(0, 0, 0), v3(1, 0, 0), 2.0, true), M_PI * r * r, 2 * M_PI * r,
                2.0);
    /* its box is the meet of the spheres' boxes: the BVH needs no more */
    Vec3 lo, hi;
    assert_true(object_bounds(sh.o, &lo, &hi));
    assert_true(fabs(lo.x + 0.5) < 1e-12 && fabs(hi.x - 0.5) < 1e-12);
    solid_free(&sh);
    scene_free(s);
}

/* The x values where a ray along x from -5 meets the object's surfaces. */
static int hits_along_x(const Solid *sh, double *x, int max)
{
    Ray ray = {v3(-5, 0.1, 0), v3(1, 0, 0)};
    double t = 0;
    int n = 0;
    Hit hit;
    while (n < max && geometry_intersect(&sh->g, &ray, t, INFINITY, 0, &hit)) {
        x[n++] = hit.p.x;
        t = hit.t;
    }
    return n;
}

static void merge_drops_the_surfaces_inside(void **state)
{
    (void)state;
    Scene *s = parse_ok("merge { sphere { 0, 1 } sphere { x, 1 } }\n"
                        "union { sphere { 0, 1 } sphere { x, 1 } }\n");
    Solid merge = solid_of(&s->objects[0]), uni = solid_of(&s->objects[1]);
    double x[8], c = sqrt(1 - 0.01);
    assert_int_equal(hits_along_x(&merge, x, 8), 2);
    assert_true(fabs(x[0] + c) < 1e-12 && fabs(x[1] - 1 - c) < 1e-12);
    assert_int_equal(hits_along_x(&uni, x, 8), 4);
    assert_true(fabs(x[1] - 1 + c) < 1e-12 && fabs(x[2] - c) < 1e-12);
    /* both have the same inside */
    expect_volume(&merge, v3(-1, -1, -1), v3(2, 1, 1), 8 * M_PI / 3 - 5 * M_PI / 12, 2, 23);
    expect_volume(&uni, v3(-1, -1, -1), v3(2, 1, 1), 8 * M_PI / 3 - 5 * M_PI / 12, 2, 24);
    solid_free(&merge);
    solid_free(&uni);
    scene_free(s);
}

static void inverse_and_de_morgan(void **state)
{
    (void)state;
    double ball = 4.0 / 3 * M_PI * 0.125;
    expect_volume_of("difference { box { -1, 1 } sphere { 0, 0.5 } }\n", v3(-1, -1, -1),
                     v3(1, 1, 1), 8 - ball, 4, 25);
    expect_volume_of("intersection { box { -1, 1 } sphere { 0, 0.5 inverse } }\n", v3(-1, -1, -1),
                     v3(1, 1, 1), 8 - ball, 4, 26);
    /* an inverted union is everything outside both: inside a box, the box less their union */
    expect_volume_of("intersection { box { <-1, -1, -1>, <2, 1, 1> }\n"
                     "  union { sphere { 0, 1 } sphere { x, 1 } inverse } }\n",
                     v3(-1, -1, -1), v3(2, 1, 1), 12 - (8 * M_PI / 3 - 5 * M_PI / 12), 4, 27);
    /* and an inverted difference is the hole plus the outside: the ball again, inverted twice */
    expect_volume_of("intersection { box { -1, 1 }\n"
                     "  difference { box { -1, 1 } sphere { 0, 0.5 } inverse } }\n",
                     v3(-1, -1, -1), v3(1, 1, 1), ball, 4, 28);
}

static void clipped_by_cuts_without_closing(void **state)
{
    (void)state;
    double h = 0.7, cap = M_PI * h * h * (3 - h) / 3;
    const char *text = "sphere { 0, 1 clipped_by { plane { x, 0.3 } } translate y }\n";
    expect_volume_of(text, v3(-1, 0, -1), v3(1, 2, 1), 4.0 / 3 * M_PI - cap, 1, 29);
    /* open where it is cut: a ray along -x through the cut meets the far side only */
    Scene *s = parse_ok(text);
    Solid sh = solid_of(&s->objects[0]);
    Ray ray = {v3(5, 1, 0), v3(-1, 0, 0)};
    Hit hit;
    assert_true(geometry_intersect(&sh.g, &ray, 0, INFINITY, 0, &hit));
    assert_true(fabs(hit.p.x + 1) < 1e-12);
    solid_free(&sh);
    scene_free(s);
}

/* A camera looks through a shell of absorbing medium (outer radius 1, hole 0.5) at a white
 * background: a ray sees exp(-sigma (chord_1 - chord_0.5)). Each quadrant's mean, against the
 * same mean over a 96 x 96 grid of rays per quadrant, within z standard errors (12
 * comparisons) plus what the grid leaves of the integral (2e-3). */
static void medium_fills_a_shell(void **state)
{
    (void)state;
    const char *camera = "camera { location <0, 0, -3> look_at <0.1, 0.05, 0> angle 45 }\n";
    char text[512];
    snprintf(text, sizeof text,
             "%sbackground { rgb 1 }\n"
             "difference { sphere { 0, 1 } sphere { 0, 0.5 } pigment { rgbt 1 } hollow\n"
             "  interior { media { absorption <0.5, 1, 2> } } }\n",
             camera);
    Frame f = render_frame(text, &(RenderOptions){.width = 24,
                                                  .height = 24,
                                                  .spp = 64,
                                                  .integrator = INTEGRATOR_MIS,
                                                  .max_depth = 4,
                                                  .seed = test_seed(30),
                                                  .threads = 2});
    Scene *s = parse_ok(camera);
    const Camera *c = &s->camera;
    const double sigma[3] = {0.5, 1, 2};
    enum { GRID_RAYS = 96 };
    for (int q = 0; q < 4; q++) {
        int qx = q & 1, qy = q >> 1;
        double want[3] = {0, 0, 0};
        for (int j = 0; j < GRID_RAYS; j++)
            for (int i = 0; i < GRID_RAYS; i++) {
                double u = (qx + (i + 0.5) / GRID_RAYS) / 2 - 0.5,
                       v = 0.5 - (qy + (j + 0.5) / GRID_RAYS) / 2;
                Vec3 d = v3_normalize(
                    v3_add(c->direction, v3_add(v3_scale(c->right, u), v3_scale(c->up, v))));
                double b = v3_dot(c->location, d), cc = v3_dot(c->location, c->location);
                double chord[2];
                for (int k = 0; k < 2; k++) {
                    double r = k ? 0.5 : 1, disc = b * b - (cc - r * r);
                    chord[k] = disc > 0 ? 2 * sqrt(disc) : 0;
                }
                for (int k = 0; k < 3; k++)
                    want[k] += exp(-sigma[k] * (chord[0] - chord[1])) / (GRID_RAYS * GRID_RAYS);
            }
        for (int k = 0; k < 3; k++) {
            Mean m = region_est(&f, qx * 12, qy * 12, qx * 12 + 12, qy * 12 + 12, k);
            if (!within_family(m.value, want[k], m.se, m.dof, 12, 2e-3))
                fail_msg("quadrant %d channel %d: %.5f, expected %.5f (se %.2g)", q, k, m.value,
                         want[k], m.se);
        }
    }
    scene_free(s);
    frame_free(&f);
}

/* xorshift64*, as in solid.h, for the sphere field */
static double next_uniform(uint64_t *s)
{
    *s ^= *s >> 12, *s ^= *s << 25, *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ull) >> 11) * 0x1.0p-53;
}

/* The BVH finds the same nearest hit as trying every primitive, for rays from everywhere. */
static void bvh_agrees_with_brute_force(void **state)
{
    (void)state;
    enum { SPHERES = 3000, RAYS = 20000 };
    size_t cap = (size_t)SPHERES * 64 + 64;
    char *text = malloc(cap);
    size_t len = 0;
    uint64_t rng = test_seed(31) | 1;
    for (int i = 0; i < SPHERES; i++)
        len += (size_t)snprintf(text + len, cap - len, "sphere { <%.6f, %.6f, %.6f>, %.6f }\n",
                                20 * next_uniform(&rng) - 10, 20 * next_uniform(&rng) - 10,
                                20 * next_uniform(&rng) - 10, 0.05 + 0.3 * next_uniform(&rng));
    len += (size_t)snprintf(text + len, cap - len, "plane { y, -9.5 }\n");
    Scene *s = parse_ok(text);
    free(text);
    PrimList l;
    Geometry g;
    assert_true(prim_list_of_objects(&l, s->objects, s->n_objects));
    assert_true(geometry_build(&g, l.prims, l.n));
    assert_true(g.n_unbounded == 1 && g.bvh.n_items == SPHERES);
    int mismatches = 0, hits = 0;
    for (int r = 0; r < RAYS; r++) {
        Vec3 o = v3(30 * next_uniform(&rng) - 15, 30 * next_uniform(&rng) - 15,
                    30 * next_uniform(&rng) - 15);
        Vec3 d = v3_normalize(
            v3(next_uniform(&rng) - 0.5, next_uniform(&rng) - 0.5, next_uniform(&rng) - 0.5));
        Ray ray = {o, d};
        Hit fast, one, slow = {.t = INFINITY, .prim = -1};
        bool found = geometry_intersect(&g, &ray, 0, INFINITY, 0, &fast);
        for (int i = 0; i < l.n; i++) {
            Geometry single = {.prims = &l.prims[i], .n_prims = 1};
            int only = 0;
            single.unbounded = &only, single.n_unbounded = 1;
            if (geometry_intersect(&single, &ray, 0, slow.t, 0, &one))
                slow = one, slow.prim = i;
        }
        hits += found;
        if (found != (slow.prim >= 0) || (found && (fast.prim != slow.prim || fast.t != slow.t)))
            mismatches++;
    }
    assert_int_equal(mismatches, 0);
    assert_true(hits > RAYS / 4); /* the field is dense enough that the test means something */
    geometry_free(&g);
    prim_list_free(&l);
    scene_free(s);
}

/* A ray parallel to an axis whose origin lies exactly on a box's face (there 0 * inf is NaN
 * in the slab test): ten unit boxes in a row, rays along z on their shared faces, all hit. */
static void bvh_rays_along_box_faces(void **state)
{
    (void)state;
    Scene *s = parse_ok("#for (I, 0, 9) box { <I, 0, 0>, <I + 1, 1, 1> } #end\n");
    PrimList l;
    Geometry g;
    assert_true(prim_list_of_objects(&l, s->objects, s->n_objects));
    assert_true(geometry_build(&g, l.prims, l.n));
    for (int i = 0; i <= 10; i++) {
        Ray ray = {v3(i, 0.5, -5), v3(0, 0, 1)};
        Hit hit;
        assert_true(geometry_intersect(&g, &ray, 0, INFINITY, 0, &hit));
        assert_true(fabs(hit.t - 5) < 1e-12);
        Ray down = {v3(i, 5, 0), v3(0, -1, 0)}; /* on the boxes' edges */
        assert_true(geometry_intersect(&g, &down, 0, INFINITY, 0, &hit));
    }
    geometry_free(&g);
    prim_list_free(&l);
    scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(shell_is_a_difference),
        cmocka_unit_test(lens_is_an_intersection),
        cmocka_unit_test(merge_drops_the_surfaces_inside),
        cmocka_unit_test(inverse_and_de_morgan),
        cmocka_unit_test(clipped_by_cuts_without_closing),
        cmocka_unit_test(medium_fills_a_shell),
        cmocka_unit_test(bvh_agrees_with_brute_force),
        cmocka_unit_test(bvh_rays_along_box_faces),
    };
    return run_test_group("csg", tests);
}
