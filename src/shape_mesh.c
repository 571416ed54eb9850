/* shape_mesh.c: rays against a triangle mesh (scene.h's Mesh), through its own BVH (bvh.h)
 * and a watertight ray-triangle test (Woop, Benthin and Wald 2013): a ray through a shared
 * edge or corner meets at least one of the triangles there, so neither a surface nor a
 * container leaks. A mesh with an inside_vector is inside where a ray along it crosses the
 * triangles an odd number of times (POV-Ray's Mesh::Inside). Object space only; never
 * allocates. */
#include "config.h"

#include <math.h>

#include "shape.h"

static double axis_of(Vec3 v, int k)
{
    return k == 0 ? v.x : k == 1 ? v.y : v.z;
}

/* The ray sheared so that it runs along +z from the origin: the per-ray part of the test. */
typedef struct Sheared {
    Vec3 o;
    int kx, ky, kz;
    double sx, sy, sz;
} Sheared;

static Sheared shear(Vec3 ro, Vec3 rd)
{
    Sheared r = {.o = ro};
    double ax = fabs(rd.x), ay = fabs(rd.y), az = fabs(rd.z);
    r.kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    r.kx = (r.kz + 1) % 3;
    r.ky = (r.kx + 1) % 3;
    double dz = axis_of(rd, r.kz);
    if (dz < 0) { /* keep the winding: the sheared frame stays right-handed */
        int k = r.kx;
        r.kx = r.ky;
        r.ky = k;
    }
    r.sx = axis_of(rd, r.kx) / dz;
    r.sy = axis_of(rd, r.ky) / dz;
    r.sz = 1.0 / dz;
    return r;
}

/* Triangle a b c against the sheared ray: t in (t_min, t_max) and the corners' weights. The
 * edge functions are exact in sign where they are zero only after a higher-precision retry,
 * as the paper asks: an edge the ray grazes then counts for the triangles on both sides. */
static bool watertight(const Sheared *r, Vec3 a, Vec3 b, Vec3 c, double t_min, double t_max,
                       double *t, double w[3])
{
    Vec3 A = v3_sub(a, r->o), B = v3_sub(b, r->o), C = v3_sub(c, r->o);
    double az = axis_of(A, r->kz), bz = axis_of(B, r->kz), cz = axis_of(C, r->kz);
    double ax = axis_of(A, r->kx) - r->sx * az, ay = axis_of(A, r->ky) - r->sy * az;
    double bx = axis_of(B, r->kx) - r->sx * bz, by = axis_of(B, r->ky) - r->sy * bz;
    double cx = axis_of(C, r->kx) - r->sx * cz, cy = axis_of(C, r->ky) - r->sy * cz;
    double U = cx * by - cy * bx, V = ax * cy - ay * cx, W = bx * ay - by * ax;
    if (U == 0 || V == 0 || W == 0) {
        long double lU = (long double)cx * by - (long double)cy * bx;
        long double lV = (long double)ax * cy - (long double)ay * cx;
        long double lW = (long double)bx * ay - (long double)by * ax;
        U = (double)lU, V = (double)lV, W = (double)lW;
    }
    if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0))
        return false;
    double det = U + V + W;
    if (det == 0 || !isfinite(det))
        return false;
    double tt = r->sz * (U * az + V * bz + W * cz) / det;
    if (!(tt > t_min && tt < t_max))
        return false;
    *t = tt;
    w[0] = U / det, w[1] = V / det, w[2] = W / det;
    return true;
}

static Vec3 corner(const Mesh *m, int tri, int k)
{
    return m->vertices[m->tri[3 * tri + k]];
}

Vec3 mesh_triangle_normal(const Mesh *m, int tri)
{
    Vec3 a = corner(m, tri, 0);
    Vec3 n = v3_cross(v3_sub(corner(m, tri, 2), a), v3_sub(corner(m, tri, 1), a));
    return m->outward && m->outward[tri] < 0 ? v3_scale(n, -1) : n;
}

typedef struct MeshTrace {
    const Mesh *m;
    Sheared r;
    double t_min;
    int best;    /* nearest triangle so far, -1 none */
    double t;    /* its distance */
    double w[3]; /* its corners' weights */
    int crossings;
} MeshTrace;

static double nearest_triangle(void *ctx, int tri, double t_max)
{
    MeshTrace *s = ctx;
    double t, w[3];
    if (!watertight(&s->r, corner(s->m, tri, 0), corner(s->m, tri, 1), corner(s->m, tri, 2),
                    s->t_min, t_max, &t, w))
        return t_max;
    s->best = tri;
    s->t = t;
    s->w[0] = w[0], s->w[1] = w[1], s->w[2] = w[2];
    return t;
}

bool mesh_hit(const Mesh *m, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t, Vec3 *n,
              int *tri, double *w)
{
    MeshTrace s = {.m = m, .r = shear(ro, rd), .t_min = t_min, .best = -1};
    bvh_trace(&m->bvh, ro, rd, t_min, t_max, nearest_triangle, &s);
    if (s.best < 0)
        return false;
    *t = s.t;
    Vec3 ng = mesh_triangle_normal(m, s.best);
    Vec3 out = ng;
    const int *ni = m->tri_normals ? &m->tri_normals[3 * s.best] : NULL;
    if (ni && ni[0] >= 0) { /* smooth: the corners' normals interpolated */
        Vec3 sn =
            v3_add(v3_add(v3_scale(m->normals[ni[0]], s.w[0]), v3_scale(m->normals[ni[1]], s.w[1])),
                   v3_scale(m->normals[ni[2]], s.w[2]));
        if (m->outward && v3_dot(sn, ng) < 0) /* vertex normals written inwards */
            sn = v3_scale(sn, -1);
        /* never on the other side of the ray than the surface itself: which side a ray
         * arrives from (entering or leaving) is the triangle's to say */
        if (v3_dot(sn, sn) > 0 && (v3_dot(sn, rd) < 0) == (v3_dot(ng, rd) < 0))
            out = sn;
    }
    *n = out;
    *tri = s.best;
    if (w)
        w[0] = s.w[0], w[1] = s.w[1], w[2] = s.w[2];
    return true;
}

bool mesh_uv(const Mesh *m, int tri, const double w[3], double *u, double *v)
{
    if (tri < 0 || tri >= m->n_triangles)
        return false;
    *u = *v = 0; /* POV-Ray's (0, 0) where no uv_vectors were given */
    if (!m->tri_uvs)
        return true;
    for (int k = 0; k < 3; k++) {
        const double *c = &m->uvs[2 * m->tri_uvs[3 * tri + k]];
        *u += w[k] * c[0];
        *v += w[k] * c[1];
    }
    return true;
}

static double count_crossing(void *ctx, int tri, double t_max)
{
    MeshTrace *s = ctx;
    double t, w[3];
    if (watertight(&s->r, corner(s->m, tri, 0), corner(s->m, tri, 1), corner(s->m, tri, 2), 0,
                   INFINITY, &t, w))
        s->crossings++;
    return t_max;
}

bool mesh_inside(const Mesh *m, Vec3 p)
{
    if (!m->has_inside)
        return false;
    bool closed = !m->open_edges && !m->nonmanifold_edges;
    if (closed && !(p.x >= m->lo.x && p.x <= m->hi.x && p.y >= m->lo.y && p.y <= m->hi.y &&
                    p.z >= m->lo.z && p.z <= m->hi.z))
        return false; /* outside a closed surface's box: no ray from there crosses it oddly */
    MeshTrace s = {.m = m, .r = shear(p, m->inside_vector)};
    bvh_trace(&m->bvh, p, m->inside_vector, 0, INFINITY, count_crossing, &s);
    return s.crossings & 1;
}

static bool ops_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                    Vec3 *n)
{
    int tri;
    return mesh_hit(o->shape.mesh, ro, rd, t_min, t_max, t, n, &tri, NULL);
}

static bool ops_inside(const Object *o, Vec3 p)
{
    return mesh_inside(o->shape.mesh, p);
}

static bool ops_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    *lo = o->shape.mesh->lo;
    *hi = o->shape.mesh->hi;
    return true;
}

const ShapeOps shape_mesh_ops = {ops_hit, ops_inside, ops_bounds};
