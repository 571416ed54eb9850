/* mesh.c: finishing a Mesh once its maker has filled its arrays (see mesh.h). */
#include "config.h"

#include "mesh.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "shape.h"

bool mesh_degenerate(Vec3 a, Vec3 b, Vec3 c)
{
    Vec3 n = v3_cross(v3_sub(a, b), v3_sub(c, b));
    double l = v3_length(n);
    return !(l > 0) || !isfinite(l);
}

/* Takes the degenerate triangles out of the per-triangle arrays, keeping the order. */
static void drop_degenerate(Mesh *m)
{
    /* the caller's own memory (mesh.h): writable until the mesh is finished */
    int *tri = (int *)m->tri, *tn = (int *)m->tri_normals, *tu = (int *)m->tri_uvs;
    int *tt = (int *)m->tri_texture;
    int k = 0;
    for (int i = 0; i < m->n_triangles; i++) {
        const int *v = &tri[3 * i];
        if (mesh_degenerate(m->vertices[v[0]], m->vertices[v[1]], m->vertices[v[2]]))
            continue;
        for (int j = 0; j < 3; j++) {
            tri[3 * k + j] = tri[3 * i + j];
            if (tn)
                tn[3 * k + j] = tn[3 * i + j];
            if (tu)
                tu[3 * k + j] = tu[3 * i + j];
        }
        if (tt)
            tt[k] = tt[i];
        k++;
    }
    m->dropped = m->n_triangles - k;
    m->n_triangles = k;
}

static Vec3 vmin(Vec3 a, Vec3 b)
{
    return v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
}

static Vec3 vmax(Vec3 a, Vec3 b)
{
    return v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
}

/* The BVH over the triangles' boxes, each grown by a hair: a triangle in an axis plane has a
 * flat box, which the slab test's rounding could otherwise miss at its edge. */
static bool build_bvh(Mesh *m, Arena *a)
{
    int n = m->n_triangles;
    Vec3 *lo = malloc((size_t)n * sizeof *lo), *hi = malloc((size_t)n * sizeof *hi);
    bool ok = lo && hi;
    double pad = 1e-9 * v3_length(v3_sub(m->hi, m->lo));
    Vec3 grow = v3(pad, pad, pad);
    for (int i = 0; ok && i < n; i++) {
        const int *v = &m->tri[3 * i];
        Vec3 p = m->vertices[v[0]], q = m->vertices[v[1]], r = m->vertices[v[2]];
        lo[i] = v3_sub(vmin(p, vmin(q, r)), grow);
        hi[i] = v3_add(vmax(p, vmax(q, r)), grow);
    }
    Bvh b;
    ok = ok && bvh_build(&b, lo, hi, NULL, n);
    free(lo);
    free(hi);
    if (!ok)
        return false;
    m->bvh = b;
    m->bvh.nodes = arena_memdup(a, b.nodes, (size_t)b.n_nodes * sizeof *b.nodes);
    m->bvh.items = arena_memdup(a, b.items, (size_t)b.n_items * sizeof *b.items);
    bvh_free(&b);
    return m->bvh.nodes && m->bvh.items;
}

typedef struct Placed {
    Vec3 p;
    int index;
} Placed;

static int by_position(const void *pa, const void *pb)
{
    Vec3 a = ((const Placed *)pa)->p, b = ((const Placed *)pb)->p;
    if (a.x != b.x)
        return a.x < b.x ? -1 : 1;
    if (a.y != b.y)
        return a.y < b.y ? -1 : 1;
    if (a.z != b.z)
        return a.z < b.z ? -1 : 1;
    return 0;
}

static int by_key(const void *pa, const void *pb)
{
    uint64_t a = *(const uint64_t *)pa, b = *(const uint64_t *)pb;
    return a < b ? -1 : a > b;
}

/* Counts the edges not shared by exactly two triangles, vertices at one position taken as
 * one (a file may repeat them): open ones (one triangle) and non-manifold ones (more). */
static bool count_edges(Mesh *m, int *open, int *nonmanifold)
{
    int nv = m->n_vertices, nt = m->n_triangles;
    Placed *order = malloc((size_t)nv * sizeof *order);
    int *same = malloc((size_t)nv * sizeof *same);
    uint64_t *key = malloc((size_t)nt * 3 * sizeof *key);
    bool ok = order && same && key;
    if (ok) {
        for (int i = 0; i < nv; i++)
            order[i] = (Placed){m->vertices[i], i};
        qsort(order, (size_t)nv, sizeof *order, by_position);
        for (int i = 0; i < nv; i++)
            same[order[i].index] = i > 0 && by_position(&order[i], &order[i - 1]) == 0
                                       ? same[order[i - 1].index]
                                       : order[i].index;
        for (int i = 0; i < nt; i++)
            for (int j = 0; j < 3; j++) {
                uint64_t a = (uint32_t)same[m->tri[3 * i + j]];
                uint64_t b = (uint32_t)same[m->tri[3 * i + (j + 1) % 3]];
                key[3 * i + j] = a < b ? a << 32 | b : b << 32 | a;
            }
        qsort(key, (size_t)nt * 3, sizeof *key, by_key);
        *open = *nonmanifold = 0;
        for (size_t i = 0, n = (size_t)nt * 3; i < n;) {
            size_t j = i;
            while (j < n && key[j] == key[i])
                j++;
            *open += j - i == 1;
            *nonmanifold += j - i > 2;
            i = j;
        }
    }
    free(order);
    free(same);
    free(key);
    return ok;
}

/* Which way each triangle faces: a point just off its centre along its normal is outside
 * when the normal points out. The probe is a ten-thousandth of the triangle's size away. */
static bool orient(Mesh *m, Arena *a)
{
    signed char *out = arena_alloc(a, (size_t)m->n_triangles);
    if (!out)
        return false;
    m->outward = NULL; /* mesh_triangle_normal: as written, while this runs */
    for (int i = 0; i < m->n_triangles; i++) {
        const int *v = &m->tri[3 * i];
        Vec3 c = v3_scale(v3_add(m->vertices[v[0]], v3_add(m->vertices[v[1]], m->vertices[v[2]])),
                          1.0 / 3);
        Vec3 n = mesh_triangle_normal(m, i);
        double size = sqrt(v3_length(n));
        Vec3 probe = v3_add(c, v3_scale(v3_normalize(n), 1e-4 * size));
        out[i] = mesh_inside(m, probe) ? -1 : 1;
    }
    m->outward = out;
    return true;
}

bool mesh_finish(Mesh *m, Arena *a)
{
    drop_degenerate(m);
    m->lo = v3(INFINITY, INFINITY, INFINITY);
    m->hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int i = 0; i < 3 * m->n_triangles; i++) {
        m->lo = vmin(m->lo, m->vertices[m->tri[i]]);
        m->hi = vmax(m->hi, m->vertices[m->tri[i]]);
    }
    if (m->n_triangles == 0) {
        m->lo = m->hi = v3(0, 0, 0);
        return true;
    }
    if (!build_bvh(m, a) || !count_edges(m, &m->open_edges, &m->nonmanifold_edges))
        return false;
    if (m->has_inside) {
        m->inside_vector = v3_normalize(m->inside_vector);
        return orient(m, a);
    }
    return true;
}
