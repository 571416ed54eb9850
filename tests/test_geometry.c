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
 * product. A torus: V = 2 pi^2 R r^2, an annulus 4 pi R r along its axis; x^6 + y^6 + z^6 < 1:
 * V = 8 Gamma(7/6)^3 / Gamma(3/2), its silhouette 4 Gamma(7/6)^2 / Gamma(4/3); an ellipsoid
 * quadric 4/3 pi a b c; a polygon with a square hole its area along its normal; an isosurface
 * octahedron |x| + |y| + |z| < a cut by its box, 4/3 a^3 less the six cut tips; prisms: area
 * times height, a conic sweep's frustum, a Bezier circle's area; a lathe's frustum; the volume
 * under a height field. */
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
            if (geometry_intersect(&open.g, &ray, 0, INFINITY, 0, &hit)) {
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
    assert_true(geometry_intersect(&pr.g, &ray, 0, INFINITY, 0, &hit));
    assert_true(fabs(hit.t - 5) < 1e-12);
    assert_true(v3_length(v3_sub(hit.n, n)) < 1e-12); /* its own normal, as POV-Ray's trace() */
    ray.o = v3_add(v3(0.1, 0, 0), v3_scale(n, 5));
    assert_false(geometry_intersect(&pr.g, &ray, 0, INFINITY, 0, &hit)); /* the hole */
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
    assert_true(geometry_intersect(&smooth.g, &at_corner, 0, INFINITY, 0, &hit));
    assert_true(v3_length(v3_sub(hit.n, v3(0, 0, -1))) < 1e-2);
    Ray near_top = {v3(0.0005, 0.999, -5), v3(0, 0, 1)};
    assert_true(geometry_intersect(&smooth.g, &near_top, 0, INFINITY, 0, &hit));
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

static void torus_volume_and_silhouettes(void **state)
{
    (void)state;
    /* V = 2 pi^2 R r^2; along its axis an annulus 4 pi R r; edge on a stadium 4 R r + pi r^2 */
    Scene *s = parse_ok("torus { 1, 0.3 rotate 90*x translate <0.2, 0, 0> }\n");
    Solid pr = solid_of(&s->objects[0]);
    double R = 1, r = 0.3;
    expect_volume(&pr, v3(-1.1, -1.3, -0.3), v3(1.5, 1.3, 0.3), 2 * M_PI * M_PI * R * r * r, 1, 14);
    /* rotated 90 about x: its axis is now z, so along z it is the annulus */
    expect_area(silhouette(&pr, v3(0.2, 0, 0), v3(0, 0, 1), 2.8, true), 4 * M_PI * R * r,
                2 * M_PI * (R + r) + 2 * M_PI * (R - r), 2.8);
    /* edge on: the tube's circles 2 R apart, swept: a stadium */
    expect_area(silhouette(&pr, v3(0.2, 0, 0), v3(0, 1, 0), 2.8, true),
                2 * R * 2 * r + M_PI * r * r, 4 * (R + r) + 4 * r, 2.8);
    solid_free(&pr);
    scene_free(s);
}

static void algebraic_volumes(void **state)
{
    (void)state;
    /* x^6 + y^6 + z^6 < 1: 8 Gamma(7/6)^3 / Gamma(3/2); an ellipsoid quadric 4/3 pi a b c */
    static char text[2048];
    int len = snprintf(text, sizeof text, "poly { 6, <");
    for (int i = 0; i < 84; i++)
        len += snprintf(text + len, sizeof text - (size_t)len, "%s%d", i ? "," : "",
                        i == 0 || i == 56 || i == 77 ? 1
                        : i == 83                    ? -1
                                                     : 0);
    snprintf(text + len, sizeof text - (size_t)len,
             "> }\nquadric { <0.25, 1, 4>, 0, 0, -1 rotate <10, 20, 30> }\n");
    Scene *s = parse_ok(text);
    Solid sextic = solid_of(&s->objects[0]), ellipsoid = solid_of(&s->objects[1]);
    double want = 8 * pow(tgamma(7.0 / 6), 3) / tgamma(1.5);
    expect_volume(&sextic, v3(-1, -1, -1), v3(1, 1, 1), want, 3, 15);
    expect_area(silhouette(&sextic, v3(0, 0, 0), v3(0, 0, 1), 2.2, true),
                4 * pow(tgamma(7.0 / 6), 2) / tgamma(4.0 / 3), 8, 2.2);
    expect_volume(&ellipsoid, v3(-2, -2, -2), v3(2, 2, 2), 4.0 / 3 * M_PI * 2 * 1 * 0.5, 3, 16);
    solid_free(&sextic);
    solid_free(&ellipsoid);
    scene_free(s);
}

static void polygon_with_a_hole(void **state)
{
    (void)state;
    /* a 2 x 2 square less a 1 x 1 square, tilted: area 3 seen along its normal */
    Scene *s = parse_ok("polygon { 10, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>,\n"
                        "  <-0.5, -0.5>, <0.5, -0.5>, <0.5, 0.5>, <-0.5, 0.5>, <-0.5, -0.5>\n"
                        "  rotate <30, 40, 0> }\n");
    Solid pr = solid_of(&s->objects[0]);
    Vec3 n = v3_normalize(affine_vector(&pr.o->xform.fwd, v3(0, 0, 1)));
    expect_area(silhouette(&pr, v3(0, 0, 0), n, 3, false), 3, 12, 3);
    expect_area(silhouette(&pr, v3(0, 0, 0), v3_scale(n, -1), 3, false), 3, 12, 3);
    solid_free(&pr);
    scene_free(s);
}

static void isosurface_octahedron(void **state)
{
    (void)state;
    /* |x| + |y| + |z| < a: V = 4/3 a^3, its silhouette along an axis a square of area 2 a^2;
     * closed by its box where the box cuts it (a = 0.9, box 0.8: the six tips cut off, each a
     * pyramid of height 0.1 and base 2 * 0.1^2) */
    Scene *s = parse_ok("isosurface { function { abs(x) + abs(y) + abs(z) } threshold 0.9\n"
                        "  contained_by { box { -0.8, 0.8 } } max_gradient 1.8 }\n");
    Solid pr = solid_of(&s->objects[0]);
    double a = 0.9, tip = 0.1;
    expect_volume(&pr, v3(-0.8, -0.8, -0.8), v3(0.8, 0.8, 0.8),
                  4.0 / 3 * a * a * a - 6 * (2 * tip * tip) * tip / 3, 1, 17);
    expect_area(silhouette(&pr, v3(0, 0, 0), v3(0, 0, 1), 2, true), 2 * a * a - 4 * tip * tip,
                8 * a, 2);
    solid_free(&pr);
    scene_free(s);
}

static void prism_volumes(void **state)
{
    (void)state;
    /* a 2 x 2 square with a 1 x 1 hole swept 1.5 high: 4.5; a conic sweep of the 2 x 2 square
     * from y = 0.2 to 1 (the section 2y wide): 4/3 (1 - 0.2^3); a Bezier outline's silhouette
     * from above: a unit circle of four Bezier quarters, area pi within the curves' error
     * (the standard 0.5523 handles: 2.7e-4 of the radius) */
    Scene *s = parse_ok(
        "prism { linear_spline 0, 1.5, 10, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>,\n"
        "  <-0.5, -0.5>, <-0.5, 0.5>, <0.5, 0.5>, <0.5, -0.5>, <-0.5, -0.5> }\n"
        "prism { conic_sweep linear_spline 0.2, 1, 5, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1> "
        "}\n"
        "#declare K = 0.5523;\n"
        "prism { bezier_spline 0, 1, 16, <1, 0>, <1, K>, <K, 1>, <0, 1>, <0, 1>, <-K, 1>, <-1, "
        "K>,\n"
        "  <-1, 0>, <-1, 0>, <-1, -K>, <-K, -1>, <0, -1>, <0, -1>, <K, -1>, <1, -K>, <1, 0> }\n");
    Solid holed = solid_of(&s->objects[0]), conic = solid_of(&s->objects[1]),
          round = solid_of(&s->objects[2]);
    expect_volume(&holed, v3(-1, 0, -1), v3(1, 1.5, 1), 4.5, 2, 18);
    expect_volume(&conic, v3(-1, 0.2, -1), v3(1, 1, 1), 4.0 / 3 * (1 - 0.008), 2, 19);
    double got = silhouette(&round, v3(0, 0.5, 0), v3(0, 1, 0), 2.2, true);
    if (fabs(got - M_PI) > 2 * M_PI * 2.7e-4 * 2 + 2 * M_PI * 2.2 / GRID)
        fail_msg("a Bezier circle's area %.5f, expected pi", got);
    solid_free(&holed);
    solid_free(&conic);
    solid_free(&round);
    scene_free(s);
}

static void lathe_volume(void **state)
{
    (void)state;
    /* a linear lathe of a frustum, radii 1 and 0.5, height 1, tilted: pi h (r0^2 + r0 r1 +
     * r1^2) / 3; its silhouette along its axis a disc of radius 1 */
    Scene *s =
        parse_ok("lathe { linear_spline 4, <0, 0>, <1, 0>, <0.5, 1>, <0, 1> rotate 20*x }\n");
    Solid pr = solid_of(&s->objects[0]);
    expect_volume(&pr, v3(-1, -1, -1), v3(1, 1.5, 1.5), M_PI * (1 + 0.5 + 0.25) / 3, 1, 20);
    Vec3 axis = affine_vector(&pr.o->xform.fwd, v3(0, -1, 0));
    expect_area(silhouette(&pr, affine_point(&pr.o->xform.fwd, v3(0, 0.5, 0)), axis, 2.4, true),
                M_PI, 2 * M_PI, 2.4);
    solid_free(&pr);
    scene_free(s);
}

static void height_field_volume(void **state)
{
    (void)state;
    /* under a plane 0.25 + 0.5 x (its triangles lie on it): volume 0.5 over the unit square,
     * less POV-Ray's truncation of heights to 16 bits (under 1 / 65536); seen from above,
     * the whole square */
    Scene *s = parse_ok("height_field { function 17, 9 { 0.25 + 0.5 * x } scale <2, 1, 1> }\n");
    Solid pr = solid_of(&s->objects[0]);
    expect_volume(&pr, v3(0, 0, 0), v3(2, 1, 1), 2 * 0.5, 1, 21);
    expect_area(silhouette(&pr, v3(1, 0.5, 0.5), v3(0, 1, 0), 2.4, true), 2, 6, 2.4);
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
        cmocka_unit_test(torus_volume_and_silhouettes),
        cmocka_unit_test(algebraic_volumes),
        cmocka_unit_test(polygon_with_a_hole),
        cmocka_unit_test(isosurface_octahedron),
        cmocka_unit_test(prism_volumes),
        cmocka_unit_test(lathe_volume),
        cmocka_unit_test(height_field_volume),
    };
    return run_test_group("geometry", tests);
}
