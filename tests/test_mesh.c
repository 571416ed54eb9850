/* test_mesh.c: triangle meshes (mesh, mesh2, and files read through OpenMesh) as the parser
 * builds them and the renderer traces them:
 *   - a latitude-longitude sphere in mesh2, half its triangles wound the other way: its
 *     inside (volume by random points) against the polyhedron's exact volume (the sum of its
 *     triangles' signed tetrahedra), its silhouette along the pole against the equator's
 *     polygon, every hit's normal pointing out (the orientation mesh.c works out);
 *   - the mesh's BVH against brute force over every triangle on random rays (the same
 *     nearest t and the same hits, on the sphere and on a soup of random triangles);
 *   - watertightness: rays aimed exactly at every vertex and edge midpoint of the closed
 *     sphere all hit it;
 *   - a declared mesh used twice shares one Mesh (no copy), and a file read through OpenMesh
 *     (an OBJ with a quad and a PLY) has the triangles it should, its edges counted. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "mesh.h"
#include "shape.h"
#include "solid.h"

enum { LAT = 24, LON = 48 };

static Vec3 sphere_point(int i, int j)
{
    double th = M_PI * i / LAT, ph = 2 * M_PI * j / LON;
    if (i == 0 || i == LAT) /* exactly: the poles' triangles are then exactly degenerate */
        return v3(0, i == 0 ? 1 : -1, 0);
    return v3(sin(th) * cos(ph), cos(th), sin(th) * sin(ph));
}

/* The sphere as mesh2 text with smooth normals; odd triangles wound backwards when flip.
 * Its volume, from the triangles as wound consistently, in *volume. */
static char *sphere_mesh2(bool flip, double *volume, int *n_tri)
{
    size_t cap = 1 << 20, len = 0;
    char *s = malloc(cap);
    int nv = (LAT + 1) * LON;
    len += (size_t)snprintf(s + len, cap - len, "mesh2 { vertex_vectors { %d", nv);
    for (int i = 0; i <= LAT; i++)
        for (int j = 0; j < LON; j++) {
            Vec3 p = sphere_point(i, j);
            len += (size_t)snprintf(s + len, cap - len, ", <%.17g, %.17g, %.17g>", p.x, p.y, p.z);
        }
    len += (size_t)snprintf(s + len, cap - len, " } normal_vectors { %d", nv);
    for (int i = 0; i <= LAT; i++)
        for (int j = 0; j < LON; j++) {
            Vec3 p = sphere_point(i, j);
            len += (size_t)snprintf(s + len, cap - len, ", <%.17g, %.17g, %.17g>", p.x, p.y, p.z);
        }
    /* quads between rings, two triangles each; the pole rows' degenerate ones are dropped */
    int n = 0;
    char *faces = malloc(cap);
    size_t fl = 0;
    *volume = 0;
    for (int i = 0; i < LAT; i++)
        for (int j = 0; j < LON; j++) {
            int a = i * LON + j, b = i * LON + (j + 1) % LON, c = (i + 1) * LON + j,
                d = (i + 1) * LON + (j + 1) % LON;
            int t[2][3] = {{a, b, d}, {a, d, c}};
            for (int k = 0; k < 2; k++) {
                Vec3 p = sphere_point(t[k][0] / LON, t[k][0] % LON),
                     q = sphere_point(t[k][1] / LON, t[k][1] % LON),
                     r = sphere_point(t[k][2] / LON, t[k][2] % LON);
                if (mesh_degenerate(p, q, r))
                    continue;
                *volume += v3_dot(p, v3_cross(q, r)) / 6;
                bool back = flip && n % 2;
                fl += (size_t)snprintf(faces + fl, cap - fl, ", <%d, %d, %d>", t[k][0],
                                       back ? t[k][2] : t[k][1], back ? t[k][1] : t[k][2]);
                n++;
            }
        }
    *volume = fabs(*volume);
    len += (size_t)snprintf(s + len, cap - len,
                            " } face_indices { %d%s } inside_vector <0.3, 1, 0.2> }\n", n, faces);
    free(faces);
    *n_tri = n;
    return s;
}

/* The sphere parsed (odd triangles flipped when flip). */
static Scene *parsed_sphere(bool flip, double *volume, int *n_tri)
{
    char *text = sphere_mesh2(flip, volume, n_tri);
    Scene *s = parse_ok(text);
    free(text);
    return s;
}

static void sphere_volume_silhouette_and_normals(void **state)
{
    (void)state;
    double volume;
    int n_tri;
    Scene *s = parsed_sphere(true, &volume, &n_tri);
    const Mesh *m = s->objects[0].shape.mesh;
    assert_int_equal(s->objects[0].kind, OBJECT_MESH);
    assert_int_equal(m->n_triangles, n_tri);
    assert_int_equal(m->open_edges, 0);
    assert_int_equal(m->nonmanifold_edges, 0);
    Solid pr = solid_of(&s->objects[0]);
    expect_volume(&pr, v3(-1, -1, -1), v3(1, 1, 1), volume, 1, 31);
    /* along the pole: the equator ring's regular polygon */
    double area = 0.5 * LON * sin(2 * M_PI / LON);
    expect_area(silhouette(&pr, v3(0, 0, 0), v3(0, 1, 0), 2.2, true), area, 2 * M_PI, 2.2);
    expect_area(silhouette(&pr, v3(0, 0, 0), v3(0, -1, 0), 2.2, true), area, 2 * M_PI, 2.2);
    /* every triangle's normal out of the sphere, whichever way it was written */
    for (int i = 0; i < m->n_triangles; i++) {
        Vec3 c = v3_add(m->vertices[m->tri[3 * i]],
                        v3_add(m->vertices[m->tri[3 * i + 1]], m->vertices[m->tri[3 * i + 2]]));
        if (!(v3_dot(mesh_triangle_normal(m, i), c) > 0))
            fail_msg("triangle %d faces into the sphere", i);
    }
    solid_free(&pr);
    scene_free(s);
}

/* Brute force: every triangle with Moller-Trumbore (shape.h's own test). */
static bool brute_force(const Mesh *m, Vec3 o, Vec3 d, double *t_best)
{
    bool found = false;
    *t_best = INFINITY;
    for (int i = 0; i < m->n_triangles; i++) {
        double t, u, w;
        const int *v = &m->tri[3 * i];
        if (shape_ray_triangle(o, d, m->vertices[v[0]], m->vertices[v[1]], m->vertices[v[2]], 0,
                               *t_best, &t, &u, &w)) {
            *t_best = t;
            found = true;
        }
    }
    return found;
}

static void against_brute_force(const Mesh *m, uint64_t seed, int rays)
{
    uint64_t s = test_seed(seed) | 1;
    int hits = 0;
    for (int k = 0; k < rays; k++) {
        Vec3 o = v3(4 * uniform(&s) - 2, 4 * uniform(&s) - 2, 4 * uniform(&s) - 2);
        Vec3 to = v3(uniform(&s) - 0.5, uniform(&s) - 0.5, uniform(&s) - 0.5);
        Vec3 d = v3_normalize(v3_sub(to, o));
        double t_bvh, t_all;
        Vec3 n;
        int tri;
        bool a = mesh_hit(m, o, d, 0, INFINITY, &t_bvh, &n, &tri, NULL);
        bool b = brute_force(m, o, d, &t_all);
        if (a != b)
            fail_msg("ray %d: the BVH says %s, brute force %s", k, a ? "hit" : "miss",
                     b ? "hit" : "miss");
        if (a && fabs(t_bvh - t_all) > 1e-9 * (1 + t_all))
            fail_msg("ray %d: the BVH's nearest t %.17g, brute force's %.17g", k, t_bvh, t_all);
        hits += a;
    }
    assert_true(hits > rays / 10); /* the rays do test something */
}

static void bvh_against_brute_force(void **state)
{
    (void)state;
    double volume;
    int n_tri;
    Scene *s = parsed_sphere(false, &volume, &n_tri);
    against_brute_force(s->objects[0].shape.mesh, 32, 20000);
    scene_free(s);
    /* a soup of 2000 random triangles, open and overlapping */
    size_t cap = 1 << 20, len = 0;
    char *soup = malloc(cap);
    uint64_t r = test_seed(33) | 1;
    len += (size_t)snprintf(soup + len, cap - len, "mesh {\n");
    for (int i = 0; i < 2000; i++) {
        Vec3 c = v3(2 * uniform(&r) - 1, 2 * uniform(&r) - 1, 2 * uniform(&r) - 1);
        len += (size_t)snprintf(soup + len, cap - len, "triangle {");
        for (int k = 0; k < 3; k++)
            len += (size_t)snprintf(soup + len, cap - len, " <%.17g, %.17g, %.17g>",
                                    c.x + 0.3 * uniform(&r), c.y + 0.3 * uniform(&r),
                                    c.z + 0.3 * uniform(&r));
        len += (size_t)snprintf(soup + len, cap - len, " }\n");
    }
    snprintf(soup + len, cap - len, "}\n");
    s = parse_ok(soup);
    free(soup);
    assert_int_equal(s->objects[0].shape.mesh->n_triangles, 2000);
    against_brute_force(s->objects[0].shape.mesh, 34, 20000);
    scene_free(s);
}

/* Rays at exactly a vertex or an edge's midpoint pass between triangles unless the test is
 * watertight; from outside, along any direction towards the sphere, each must hit. */
static void watertight_at_vertices_and_edges(void **state)
{
    (void)state;
    double volume;
    int n_tri;
    Scene *s = parsed_sphere(true, &volume, &n_tri);
    const Mesh *m = s->objects[0].shape.mesh;
    uint64_t r = test_seed(35) | 1;
    int aimed = 0;
    for (int i = 0; i < m->n_triangles; i++)
        for (int k = 0; k < 3; k++) {
            Vec3 a = m->vertices[m->tri[3 * i + k]], b = m->vertices[m->tri[3 * i + (k + 1) % 3]];
            Vec3 targets[2] = {a, v3_scale(v3_add(a, b), 0.5)};
            for (int j = 0; j < 2; j++) {
                /* from a random point on a sphere of radius 3, on the target's side */
                Vec3 q = v3(uniform(&r) - 0.5, uniform(&r) - 0.5, uniform(&r) - 0.5);
                Vec3 o = v3_add(v3_scale(v3_normalize(targets[j]), 3), q);
                Vec3 d = v3_normalize(v3_sub(targets[j], o));
                double t;
                Vec3 n;
                int tri;
                if (!mesh_hit(m, o, d, 0, INFINITY, &t, &n, &tri, NULL))
                    fail_msg("a ray at <%.17g, %.17g, %.17g> slips through the mesh", targets[j].x,
                             targets[j].y, targets[j].z);
                aimed++;
            }
        }
    assert_int_equal(aimed, 6 * m->n_triangles);
    scene_free(s);
}

static void declared_mesh_is_shared(void **state)
{
    (void)state;
    Scene *s = parse_ok("#declare M = mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
                        "  face_indices { 1, <0, 1, 2> } }\n"
                        "object { M }\nobject { M translate x scale 2 }\n"
                        "union { object { M } object { M rotate y * 90 } }\n");
    assert_int_equal(s->n_objects, 3);
    const Mesh *m = s->objects[0].shape.mesh;
    assert_ptr_equal(s->objects[1].shape.mesh, m);
    assert_ptr_equal(s->objects[2].children[0].shape.mesh, m);
    assert_ptr_equal(s->objects[2].children[1].shape.mesh, m);
    assert_int_equal(m->open_edges, 3);
    scene_free(s);
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void files_through_openmesh(void **state)
{
    (void)state;
    char dir[TEMP_DIR_CAP], obj[TEMP_DIR_CAP + 16], ply[TEMP_DIR_CAP + 16], text[1024];
    temp_dir(dir, "nullray-mesh");
    snprintf(obj, sizeof obj, "%s/cube.obj", dir);
    snprintf(ply, sizeof ply, "%s/tet.ply", dir);
    /* a unit cube of six quads: twelve triangles, closed */
    write_file(obj, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
    write_file(ply, "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 3\nproperty list uchar int vertex_indices\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n");
    snprintf(text, sizeof text,
             "mesh { import \"%s\" inside_vector <0, 0, 1> }\nmesh { import \"%s\" }\n", obj, ply);
    Scene *s = parse_ok(text);
    const Mesh *cube = s->objects[0].shape.mesh, *tet = s->objects[1].shape.mesh;
    assert_int_equal(cube->n_triangles, 12);
    assert_int_equal(cube->open_edges, 0);
    assert_true(cube->has_inside);
    assert_int_equal(tet->n_triangles, 3);
    assert_int_equal(tet->open_edges, 3); /* one face missing: its three edges */
    Solid pr = solid_of(&s->objects[0]);
    expect_volume(&pr, v3(-0.5, -0.5, -0.5), v3(1.5, 1.5, 1.5), 1, 1, 36);
    solid_free(&pr);
    scene_free(s);
    unlink(obj);
    unlink(ply);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sphere_volume_silhouette_and_normals),
        cmocka_unit_test(bvh_against_brute_force),
        cmocka_unit_test(watertight_at_vertices_and_edges),
        cmocka_unit_test(declared_mesh_is_shared),
        cmocka_unit_test(files_through_openmesh),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
