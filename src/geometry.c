/* geometry.c: the nearest hit among the scene's primitives (see geometry.h): the BVH walk, the
 * transform into each shape's space, the CSG conditions on a member's successive hits, the
 * normal back in world space. Never shades; allocates only when building. */
#include "config.h"

#include "geometry.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shape.h"

/* A member's hits along one ray that fail its CSG conditions before one passes: a quartic has
 * four, a box two; more than this many is a degenerate case, reported as a miss. */
enum { MAX_MEMBER_HITS = 64 };

static bool reserve(void **p, int *cap, int need, size_t elem)
{
    if (need <= *cap)
        return true;
    int ncap = *cap ? *cap : 16;
    while (ncap < need)
        ncap *= 2;
    void *q = realloc(*p, (size_t)ncap * elem);
    if (!q)
        return false;
    *p = q;
    *cap = ncap;
    return true;
}

int prim_list_keep_conditions(PrimList *l, const CsgVisit *v)
{
    if (!reserve((void **)&l->conditions, &l->cap_conditions, l->n_conditions + v->n_conditions,
                 sizeof(Condition))) {
        l->failed = true;
        return -1;
    }
    int first = l->n_conditions;
    if (v->n_conditions > 0) /* conditions may be NULL then, and NULL + 0 is undefined */
        memcpy(l->conditions + first, v->conditions, (size_t)v->n_conditions * sizeof(Condition));
    l->n_conditions += v->n_conditions;
    return first;
}

int prim_list_add(PrimList *l, const CsgVisit *v)
{
    int cap = l->cap; /* offset grows in step with prims, from the same capacity */
    if (!reserve((void **)&l->prims, &l->cap, l->n + 1, sizeof(Prim)) ||
        !reserve((void **)&l->offset, &cap, l->n + 1, sizeof(int))) {
        l->failed = true;
        return -1;
    }
    int first = prim_list_keep_conditions(l, v);
    if (first < 0)
        return -1;
    Prim *p = &l->prims[l->n];
    memset(p, 0, sizeof *p);
    p->object = v->object;
    p->container = p->light = -1;
    p->flip = v->flip;
    p->n_conditions = v->n_conditions;
    p->bounded = v->bounded;
    p->lo = v->lo;
    p->hi = v->hi;
    l->offset[l->n] = first;
    return l->n++;
}

bool prim_list_finish(PrimList *l)
{
    for (int i = 0; i < l->n; i++) /* no conditions at all: the list may be NULL */
        l->prims[i].conditions = l->conditions ? l->conditions + l->offset[i] : NULL;
    return !l->failed;
}

void prim_list_free(PrimList *l)
{
    free(l->prims);
    free(l->conditions);
    free(l->offset);
    memset(l, 0, sizeof *l);
}

static void add_leaf(void *ctx, const CsgVisit *v)
{
    if (!object_is_csg(v->object->kind))
        prim_list_add(ctx, v);
}

bool prim_list_of_objects(PrimList *l, const Object *objects, int n)
{
    memset(l, 0, sizeof *l);
    for (int i = 0; i < n; i++)
        if (!csg_walk(&objects[i], add_leaf, l))
            l->failed = true;
    return prim_list_finish(l);
}

bool geometry_build(Geometry *g, const Prim *prims, int n_prims)
{
    memset(g, 0, sizeof *g);
    g->prims = prims;
    g->n_prims = n_prims;
    int n_bounded = 0;
    for (int i = 0; i < n_prims; i++)
        n_bounded += prims[i].bounded;
    Vec3 *lo = malloc((size_t)(n_bounded + 1) * sizeof *lo);
    Vec3 *hi = malloc((size_t)(n_bounded + 1) * sizeof *hi);
    int *ids = malloc((size_t)(n_bounded + 1) * sizeof *ids);
    g->unbounded = malloc((size_t)(n_prims - n_bounded + 1) * sizeof *g->unbounded);
    bool ok = lo && hi && ids && g->unbounded;
    if (ok) {
        int k = 0;
        for (int i = 0; i < n_prims; i++) {
            if (prims[i].bounded) {
                lo[k] = prims[i].lo, hi[k] = prims[i].hi, ids[k++] = i;
            } else {
                g->unbounded[g->n_unbounded++] = i;
            }
        }
        ok = bvh_build(&g->bvh, lo, hi, ids, n_bounded);
    }
    free(lo);
    free(hi);
    free(ids);
    if (!ok)
        geometry_free(g);
    return ok;
}

void geometry_free(Geometry *g)
{
    bvh_free(&g->bvh);
    free(g->unbounded);
    g->unbounded = NULL;
    g->n_unbounded = 0;
}

typedef struct Nearest {
    const Geometry *g;
    const Ray *ray;
    double t_min;
    unsigned hidden;
    bool found;
    Hit *hit;
} Nearest;

/* The shape's hit, and for a mesh which triangle (part) it is on. */
static bool shape_hit(const ShapeOps *ops, const Object *o, Vec3 ro, Vec3 rd, double t_min,
                      double t_max, double *t, Vec3 *n, int *part, double *w)
{
    *part = -1;
    if (o->kind == OBJECT_MESH)
        return mesh_hit(o->shape.mesh, ro, rd, t_min, t_max, t, n, part, w);
    return ops->hit(o, ro, rd, t_min, t_max, t, n);
}

/* The prim's first hit in (t_min, t_max) that its CSG conditions keep. */
static bool prim_hit(const Prim *pr, const Ray *ray, double t_min, double t_max, double *t, Vec3 *n,
                     int *part, double *w)
{
    const Object *o = pr->object;
    const ShapeOps *ops = shape_ops(o->kind);
    if (!ops)
        return false;
    Vec3 ro = affine_point(&o->xform.inv, ray->o);
    Vec3 rd = affine_vector(&o->xform.inv, ray->d);
    double from = t_min;
    for (int k = 0; k < MAX_MEMBER_HITS; k++) {
        if (!shape_hit(ops, o, ro, rd, from, t_max, t, n, part, w))
            return false;
        if (!(*t > from)) /* never the same hit twice: the walk must move on */
            return false;
        if (pr->n_conditions == 0 ||
            conditions_hold(pr->conditions, pr->n_conditions, v3_add(ray->o, v3_scale(ray->d, *t))))
            return true;
        /* past it by a hair: a root polished from the other side must not come back */
        from = *t + 1e-12 * (1 + fabs(*t));
    }
    return false;
}

static double try_prim(void *ctx, int i, double t_max)
{
    Nearest *s = ctx;
    const Prim *pr = &s->g->prims[i];
    double t;
    Vec3 n;
    int part;
    double w[3];
    if ((pr->hidden & s->hidden) || !prim_hit(pr, s->ray, s->t_min, t_max, &t, &n, &part, w))
        return t_max;
    s->found = true;
    s->hit->t = t;
    s->hit->prim = i;
    s->hit->part = part;
    if (part >= 0)
        s->hit->w[0] = w[0], s->hit->w[1] = w[1], s->hit->w[2] = w[2];
    /* normals transform with the inverse transpose */
    const Affine *m = &pr->object->xform.inv;
    Vec3 nw = v3(m->m[0][0] * n.x + m->m[1][0] * n.y + m->m[2][0] * n.z,
                 m->m[0][1] * n.x + m->m[1][1] * n.y + m->m[2][1] * n.z,
                 m->m[0][2] * n.x + m->m[1][2] * n.y + m->m[2][2] * n.z);
    nw = v3_normalize(nw);
    s->hit->n = pr->flip ? v3_scale(nw, -1) : nw;
    return t;
}

bool geometry_intersect(const Geometry *g, const Ray *ray, double t_min, double t_max,
                        unsigned hidden, Hit *hit)
{
    Nearest s = {g, ray, t_min, hidden, false, hit};
    for (int i = 0; i < g->n_unbounded; i++)
        t_max = try_prim(&s, g->unbounded[i], t_max);
    bvh_trace(&g->bvh, ray->o, ray->d, t_min, t_max, try_prim, &s);
    if (s.found)
        hit->p = v3_add(ray->o, v3_scale(ray->d, hit->t));
    return s.found;
}

bool geometry_hit_uv(const Geometry *g, const Hit *hit, double *u, double *v)
{
    const Object *o = g->prims[hit->prim].object;
    return o->kind == OBJECT_MESH && hit->part >= 0 &&
           mesh_uv(o->shape.mesh, hit->part, hit->w, u, v);
}
