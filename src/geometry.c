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

const ShapeOps *shape_ops(ObjectKind kind)
{
    switch (kind) {
    case OBJECT_SPHERE:
    case OBJECT_BOX:
    case OBJECT_PLANE:
    case OBJECT_CYLINDER:
    case OBJECT_CONE:
    case OBJECT_DISC:
    case OBJECT_TRIANGLE:
        return &shape_basic_ops;
    case OBJECT_TORUS:
        return &shape_torus_ops;
    case OBJECT_OVUS:
        return &shape_ovus_ops;
    case OBJECT_QUADRIC:
    case OBJECT_POLY:
        return &shape_poly_ops;
    case OBJECT_POLYGON:
        return &shape_polygon_ops;
    case OBJECT_ISOSURFACE:
        return &shape_isosurface_ops;
    case OBJECT_PRISM:
    case OBJECT_TEXT:
        return &shape_sweep_ops;
    case OBJECT_LATHE:
        return &shape_lathe_ops;
    case OBJECT_SOR:
        return &shape_sor_ops;
    case OBJECT_HEIGHT_FIELD:
        return &shape_heightfield_ops;
    case OBJECT_PARAMETRIC:
        return &shape_parametric_ops;
    default:
        return NULL;
    }
}

bool geometry_world_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    const ShapeOps *ops = shape_ops(o->kind);
    Vec3 a, b;
    if (!ops || !ops->bounds(o, &a, &b))
        return false;
    /* the object-space box through the transform: the bounding box of its corners */
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int c = 0; c < 8; c++) {
        Vec3 p = affine_point(&o->xform.fwd,
                              v3(c & 1 ? b.x : a.x, c & 2 ? b.y : a.y, c & 4 ? b.z : a.z));
        *lo = v3(fmin(lo->x, p.x), fmin(lo->y, p.y), fmin(lo->z, p.z));
        *hi = v3(fmax(hi->x, p.x), fmax(hi->y, p.y), fmax(hi->z, p.z));
    }
    return true;
}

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
    for (int i = 0; i < l->n; i++)
        l->prims[i].conditions = l->conditions + l->offset[i];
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

/* The prim's first hit in (t_min, t_max) that its CSG conditions keep. */
static bool prim_hit(const Prim *pr, const Ray *ray, double t_min, double t_max, double *t, Vec3 *n)
{
    const Object *o = pr->object;
    const ShapeOps *ops = shape_ops(o->kind);
    if (!ops)
        return false;
    Vec3 ro = affine_point(&o->xform.inv, ray->o);
    Vec3 rd = affine_vector(&o->xform.inv, ray->d);
    double from = t_min;
    for (int k = 0; k < MAX_MEMBER_HITS; k++) {
        if (!ops->hit(o, ro, rd, from, t_max, t, n))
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
    if ((pr->hidden & s->hidden) || !prim_hit(pr, s->ray, s->t_min, t_max, &t, &n))
        return t_max;
    s->found = true;
    s->hit->t = t;
    s->hit->prim = i;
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
