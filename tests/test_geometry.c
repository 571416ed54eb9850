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

#include "solid.h"

static void cone_volume_and_silhouettes(void **state)
{
    (void)state;
    Scene *s = parse_ok("cone { <0, -1, 0>, 1, <0, 1, 0>, 0.4 }\n");
    Solid pr = solid_of(&s->objects[0]);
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
    solid_free(&pr);
    scene_free(s);
}

static void pointed_cone_and_open_cone(void **state)
{
    (void)state;
    /* a point at the cap: the side alone, its apex normal finite */
    Scene *s = parse_ok("cone { <0, 0, 0>, 0.5, <0, 0, 2>, 0 }\n");
    Solid pr = solid_of(&s->objects[0]);
    expect_volume(&pr, v3(-0.5, -0.5, 0), v3(0.5, 0.5, 2), M_PI * 2 * 0.25 / 3, 1, 12);
    expect_area(silhouette(&pr, v3(0, 0, 1), v3(1, 0, 0), 2.2, true), 0.5 * 2, 2 + 2 * sqrt(4.25),
                2.2);
    solid_free(&pr);
    scene_free(s);
    /* open: seen along the axis from the wide end, rays through the missing discs pass
     * straight through (within the narrow radius) or meet the side from inside: an annulus */
    s = parse_ok("cone { <0, 0, 0>, 1, <0, 2, 0>, 0.5 open }\n");
    Solid open = solid_of(&s->objects[0]);
    assert_true(open.o->shape.cone.open);
    double cell = 2.4 / GRID, area = 0;
    for (int i = 0; i < GRID; i++)
        for (int j = 0; j < GRID; j++) {
            Ray ray = {v3((i + 0.5) * cell - 1.2, -10, (j + 0.5) * cell - 1.2), v3(0, 1, 0)};
            Hit hit;
            if (geometry_intersect(&open.g, &ray, 0, INFINITY, &hit)) {
                area += cell * cell;
                assert_true(hit.p.y > 0 && hit.p.y <= 2 + 1e-9); /* the side, not a cap */
            }
        }
    expect_area(area, M_PI * (1.0 - 0.25), 2 * M_PI * 1.5, 2.4);
    solid_free(&open);
    scene_free(s);
}

static void disc_with_a_hole(void **state)
{
    (void)state;
    /* seen face on: the ring's area; edge on: nothing; a disc has no inside (POV-Ray) */
    Scene *s = parse_ok("disc { <0.1, 0, 0>, <1, 1, 0>, 1, 0.4 }\n");
    Solid pr = solid_of(&s->objects[0]);
    Vec3 n = v3_normalize(v3(1, 1, 0));
    double ring = M_PI * (1 - 0.16);
    expect_area(silhouette(&pr, v3(0.1, 0, 0), n, 2.4, false), ring, 2 * M_PI * 1.4, 2.4);
    expect_area(silhouette(&pr, v3(0.1, 0, 0), v3_scale(n, -1), 2.4, false), ring, 2 * M_PI * 1.4,
                2.4);
    assert_true(silhouette(&pr, v3(0.1, 0, 0), v3(0, 0, 1), 2.4, false) < 2.4 * 2.4 / GRID);
    assert_false(object_inside(pr.o, v3(0.1, 0, 0)));
    Vec3 on_ring = v3(0.1, 0, 0.7); /* 0.7 from the centre, within the plane */
    Ray ray = {v3_add(on_ring, v3_scale(n, 5)), v3_scale(n, -1)};
    Hit hit;
    assert_true(geometry_intersect(&pr.g, &ray, 0, INFINITY, &hit));
    assert_true(fabs(hit.t - 5) < 1e-12);
    assert_true(v3_dot(hit.n, ray.d) < 0); /* facing the ray, the side it comes from */
    ray.o = v3_add(v3(0.1, 0, 0), v3_scale(n, 5));
    assert_false(geometry_intersect(&pr.g, &ray, 0, INFINITY, &hit)); /* the hole */
    solid_free(&pr);
    scene_free(s);
}

static void triangles(void **state)
{
    (void)state;
    /* seen along its normal, from either side: half the cross product of two edges */
    Scene *s = parse_ok("triangle { <0, 0, 0>, <1.5, 0.2, 0>, <0.3, 1.1, 0.4> }\n"
                        "smooth_triangle { <0, 0, 0>, <0, 0, -1>, <1, 0, 0>, <0, 0, -1>,\n"
                        "                  <0, 1, 0>, <0.6, 0, -0.8> }\n");
    Solid flat = solid_of(&s->objects[0]);
    const Vec3 *v = flat.o->shape.triangle.v;
    Vec3 c = v3_cross(v3_sub(v[1], v[0]), v3_sub(v[2], v[0]));
    double area = v3_length(c) / 2, perimeter = v3_length(v3_sub(v[1], v[0])) +
                                                v3_length(v3_sub(v[2], v[1])) +
                                                v3_length(v3_sub(v[0], v[2]));
    Vec3 mid = v3_scale(v3_add(v[0], v3_add(v[1], v[2])), 1.0 / 3);
    expect_area(silhouette(&flat, mid, c, 3, false), area, perimeter, 3);
    expect_area(silhouette(&flat, mid, v3_scale(c, -1), 3, false), area, perimeter, 3);
    assert_false(object_inside(flat.o, mid));
    /* smooth: at a corner the normal is that corner's own; between them, their blend */
    Solid smooth = solid_of(&s->objects[1]);
    Hit hit;
    Ray at_corner = {v3(0.999, 0.0005, -5), v3(0, 0, 1)};
    assert_true(geometry_intersect(&smooth.g, &at_corner, 0, INFINITY, &hit));
    assert_true(v3_length(v3_sub(hit.n, v3(0, 0, -1))) < 1e-2);
    Ray near_top = {v3(0.0005, 0.999, -5), v3(0, 0, 1)};
    assert_true(geometry_intersect(&smooth.g, &near_top, 0, INFINITY, &hit));
    assert_true(v3_length(v3_sub(hit.n, v3(0.6, 0, -0.8))) < 1e-2);
    solid_free(&flat);
    solid_free(&smooth);
    scene_free(s);
}

static void transformed_cone(void **state)
{
    (void)state;
    /* scale <2, 1, 1> then rotate: the volume scales by 2, wherever the cone turns */
    Scene *s = parse_ok("cone { 0, 1, y, 0.5 scale <2, 1, 1> rotate <30, 0, 45> }\n");
    Solid pr = solid_of(&s->objects[0]);
    Vec3 lo, hi;
    assert_true(object_bounds(pr.o, &lo, &hi));
    expect_volume(&pr, lo, hi, 2 * M_PI * 1 * (1 + 0.5 + 0.25) / 3, 1, 13);
    solid_free(&pr);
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
