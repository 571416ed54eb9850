/* csg.c: inside tests, surface conditions and the walk over CSG trees (see csg.h). The rules
 * follow POV-Ray 3.7's csg.cpp: a member's hit counts when it is inside (intersection) or
 * outside (merge) every other member, tested with the others' own inside rules. Never traces a
 * ray; allocates only the walk's condition stack. */
#include "config.h"

#include "csg.h"

#include <math.h>
#include <stdlib.h>

#include "shape.h"

static bool csg_inside_raw(const Object *o, Vec3 p)
{
    switch (o->kind) {
    case OBJECT_UNION:
    case OBJECT_MERGE:
        for (int i = 0; i < o->n_children; i++)
            if (object_inside(&o->children[i], p))
                return true;
        return false;
    case OBJECT_INTERSECTION:
        for (int i = 0; i < o->n_children; i++)
            if (!object_inside(&o->children[i], p))
                return false;
        return o->n_children > 0;
    case OBJECT_DIFFERENCE:
        if (o->n_children == 0 || !object_inside(&o->children[0], p))
            return false;
        for (int i = 1; i < o->n_children; i++)
            if (object_inside(&o->children[i], p))
                return false;
        return true;
    default: {
        const ShapeOps *ops = shape_ops(o->kind);
        return ops && ops->inside(o, affine_point(&o->xform.inv, p));
    }
    }
}

bool object_inside(const Object *o, Vec3 p)
{
    for (int i = 0; i < o->n_clip; i++) /* POV-Ray's Inside_Object: the clip first */
        if (!object_inside(&o->clip[i], p))
            return false;
    return csg_inside_raw(o, p) != o->inverse;
}

double object_pattern_value(const void *object, Vec3 q)
{
    return object_inside(object, q) ? 1.0 : 0.0;
}

bool conditions_hold(const Condition *c, int n, Vec3 p)
{
    for (int k = 0; k < n; k++) {
        const Object *node = c[k].node;
        if (c[k].kind == CONDITION_INSIDE_CLIP) {
            for (int i = 0; i < node->n_clip; i++)
                if (!object_inside(&node->clip[i], p))
                    return false;
            continue;
        }
        bool want = c[k].kind == CONDITION_INSIDE_OTHERS;
        for (int i = 0; i < node->n_children; i++) {
            if (i == c[k].except)
                continue;
            bool in =
                object_inside(&node->children[i], p) != (i == 0 ? c[k].flip_first : c[k].flip_rest);
            if (in != want)
                return false;
        }
    }
    return true;
}

static void box_meet(Vec3 *lo, Vec3 *hi, Vec3 a, Vec3 b)
{
    *lo = v3(fmax(lo->x, a.x), fmax(lo->y, a.y), fmax(lo->z, a.z));
    *hi = v3(fmin(hi->x, b.x), fmin(hi->y, b.y), fmin(hi->z, b.z));
}

static void box_join(Vec3 *lo, Vec3 *hi, Vec3 a, Vec3 b)
{
    *lo = v3(fmin(lo->x, a.x), fmin(lo->y, a.y), fmin(lo->z, a.z));
    *hi = v3(fmax(hi->x, b.x), fmax(hi->y, b.y), fmax(hi->z, b.z));
}

/* An axis-aligned plane's inside is a half-space: a box infinite on five sides, which an
 * intersection's other members close. */
bool plane_half_space(const Object *o, Vec3 *lo, Vec3 *hi)
{
    if (o->kind != OBJECT_PLANE || o->inverse || o->n_clip > 0)
        return false;
    /* world normal: inverse transpose; a world point on the plane: the transformed foot */
    const Affine *m = &o->xform.inv;
    Vec3 n = o->shape.plane.normal;
    Vec3 nw = v3_normalize(v3(m->m[0][0] * n.x + m->m[1][0] * n.y + m->m[2][0] * n.z,
                              m->m[0][1] * n.x + m->m[1][1] * n.y + m->m[2][1] * n.z,
                              m->m[0][2] * n.x + m->m[1][2] * n.y + m->m[2][2] * n.z));
    double d = v3_dot(nw, affine_point(&o->xform.fwd, v3_scale(n, o->shape.plane.offset)));
    const double c[3] = {nw.x, nw.y, nw.z}, eps = 1e-12;
    double l[3] = {-INFINITY, -INFINITY, -INFINITY}, h[3] = {INFINITY, INFINITY, INFINITY};
    for (int axis = 0; axis < 3; axis++) {
        if (fabs(c[(axis + 1) % 3]) > eps || fabs(c[(axis + 2) % 3]) > eps)
            continue;
        if (c[axis] > 0)
            h[axis] = d;
        else
            l[axis] = -d;
        *lo = v3(l[0], l[1], l[2]);
        *hi = v3(h[0], h[1], h[2]);
        return true;
    }
    return false;
}

static bool csg_bounds_raw(const Object *o, Vec3 *lo, Vec3 *hi)
{
    Vec3 a, b;
    switch (o->kind) {
    case OBJECT_UNION:
    case OBJECT_MERGE:
        *lo = v3(INFINITY, INFINITY, INFINITY);
        *hi = v3(-INFINITY, -INFINITY, -INFINITY);
        for (int i = 0; i < o->n_children; i++) {
            if (!object_bounds(&o->children[i], &a, &b))
                return false;
            box_join(lo, hi, a, b);
        }
        return true;
    case OBJECT_INTERSECTION: {
        bool any = false;
        *lo = v3(-INFINITY, -INFINITY, -INFINITY);
        *hi = v3(INFINITY, INFINITY, INFINITY);
        for (int i = 0; i < o->n_children; i++)
            if (object_bounds(&o->children[i], &a, &b) ||
                plane_half_space(&o->children[i], &a, &b)) {
                box_meet(lo, hi, a, b);
                any = true;
            }
        return any && isfinite(lo->x + lo->y + lo->z + hi->x + hi->y + hi->z);
    }
    case OBJECT_DIFFERENCE:
        return o->n_children > 0 && object_bounds(&o->children[0], lo, hi);
    default:
        return shape_world_bounds(o, lo, hi);
    }
}

bool object_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    if (o->inverse)
        return false;
    bool bounded = csg_bounds_raw(o, lo, hi);
    Vec3 a, b;
    for (int i = 0; i < o->n_clip; i++)
        if (object_bounds(&o->clip[i], &a, &b)) {
            if (!bounded) {
                *lo = a, *hi = b;
                bounded = true;
            } else {
                box_meet(lo, hi, a, b);
            }
        }
    if (bounded && !(lo->x <= hi->x && lo->y <= hi->y && lo->z <= hi->z))
        *lo = *hi = v3(0, 0, 0); /* an empty meet: nothing there, a point box for it */
    return bounded;
}

typedef struct Walk {
    void (*visit)(void *ctx, const CsgVisit *v);
    void *ctx;
    Condition *stack;
    int n, cap;
    bool failed;
} Walk;

static bool push(Walk *w, Condition c)
{
    if (w->n == w->cap) {
        int cap = w->cap ? 2 * w->cap : 16;
        Condition *grown = realloc(w->stack, (size_t)cap * sizeof *grown);
        if (!grown) {
            w->failed = true;
            return false;
        }
        w->stack = grown;
        w->cap = cap;
    }
    w->stack[w->n++] = c;
    return true;
}

/* The members' rule under the node's parity (POV-Ray's Invert: an inverted union is an
 * intersection of inverted members, an inverted intersection a merge of them). */
static void member_rule(ObjectKind kind, bool flip, bool *any_rule, ConditionKind *rule,
                        bool *flip_first, bool *flip_rest)
{
    *any_rule = true;
    switch (kind) {
    case OBJECT_UNION:
        *any_rule = flip; /* a plain union keeps all surfaces */
        *rule = CONDITION_INSIDE_OTHERS;
        *flip_first = *flip_rest = flip;
        break;
    case OBJECT_MERGE:
        *rule = flip ? CONDITION_INSIDE_OTHERS : CONDITION_OUTSIDE_OTHERS;
        *flip_first = *flip_rest = flip;
        break;
    case OBJECT_INTERSECTION:
        *rule = flip ? CONDITION_OUTSIDE_OTHERS : CONDITION_INSIDE_OTHERS;
        *flip_first = *flip_rest = flip;
        break;
    default: /* OBJECT_DIFFERENCE: A and not B ...; inverted, not A or B ... */
        *rule = flip ? CONDITION_OUTSIDE_OTHERS : CONDITION_INSIDE_OTHERS;
        *flip_first = flip;
        *flip_rest = !flip;
        break;
    }
}

static void walk(Walk *w, const Object *o, int depth, bool flip, bool bounded, Vec3 lo, Vec3 hi)
{
    if (w->failed)
        return;
    flip = flip != o->inverse;
    int mark = w->n;
    if (o->n_clip > 0 && !push(w, (Condition){o, -1, CONDITION_INSIDE_CLIP, false, false}))
        return;
    Vec3 a, b;
    if (object_bounds(o, &a, &b)) {
        if (bounded)
            box_meet(&lo, &hi, a, b);
        else
            lo = a, hi = b;
        bounded = true;
    }
    w->visit(w->ctx, &(CsgVisit){o, depth, flip, w->stack, w->n, bounded, lo, hi});
    if (object_is_csg(o->kind)) {
        bool any_rule, flip_first, flip_rest;
        ConditionKind rule;
        member_rule(o->kind, flip, &any_rule, &rule, &flip_first, &flip_rest);
        for (int i = 0; i < o->n_children && !w->failed; i++) {
            int before = w->n;
            if (any_rule && o->n_children > 1 &&
                !push(w, (Condition){o, i, rule, flip_first, flip_rest}))
                return;
            walk(w, &o->children[i], depth + 1, i == 0 ? flip_first : flip_rest, bounded, lo, hi);
            w->n = before;
        }
    }
    w->n = mark;
}

bool csg_walk(const Object *o, void (*visit)(void *ctx, const CsgVisit *v), void *ctx)
{
    Walk w = {visit, ctx, NULL, 0, 0, false};
    Vec3 zero = v3(0, 0, 0);
    walk(&w, o, 0, false, false, zero, zero);
    free(w.stack);
    return !w.failed;
}
