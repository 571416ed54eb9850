/* shape_isosurface.c: POV-Ray's isosurface, where a function of x, y, z equals its threshold,
 * inside its container (a box or a sphere) and, unless open, closed by the container's faces.
 *
 * POV-Ray steps along the ray by the user's max_gradient and misses the surface where the
 * function is steeper than that. nullray bounds the function over each piece of the ray by
 * interval arithmetic on its compiled program (expr.h): a piece whose bound excludes the
 * threshold cannot hold the surface and is skipped whole; the rest is halved until a piece is
 * as short as the isosurface's accuracy, where the sign at its ends decides, and the crossing
 * is refined by bisection. So the first crossing longer than the accuracy is always found,
 * whatever max_gradient says; max_gradient, evaluate and max_trace are kept only for
 * --to-pov. Object space only; never allocates. */
#include "config.h"

#include <math.h>

#include "shape.h"

enum {
    MAX_DEPTH = 48,       /* halvings of the span: 2^-48 of it is far below any accuracy */
    MAX_PIECES = 1 << 16, /* pieces examined on one ray before giving up on it (a miss) */
    REFINE_STEPS = 64
};

/* The signed value whose negative side is the inside: f - threshold. NaN (outside the
 * function's domain) counts as outside. */
static double iso_value(const Object *o, Vec3 p)
{
    double args[3] = {p.x, p.y, p.z};
    return program_eval(o->shape.iso.function, args) - o->shape.iso.threshold;
}

static bool is_inside_value(double g)
{
    return g < 0; /* false for NaN */
}

/* Whether the value may cross zero on the segment ro + [a, b] rd (and if not, on which side
 * it stays). */
static bool may_cross(const Object *o, Vec3 ro, Vec3 rd, double a, double b, bool *inside)
{
    const double org[3] = {ro.x, ro.y, ro.z}, dir[3] = {rd.x, rd.y, rd.z};
    Interval args[3];
    for (int i = 0; i < 3; i++) {
        double u = org[i] + a * dir[i], v = org[i] + b * dir[i];
        args[i] = (Interval){fmin(u, v), fmax(u, v), false};
    }
    Interval f = program_bound(o->shape.iso.function, args);
    double lo = f.lo - o->shape.iso.threshold, hi = f.hi - o->shape.iso.threshold;
    if (f.nan || !(lo > 0 || hi < 0))
        return true;
    *inside = hi < 0;
    return false;
}

/* Between a (value on the inside or not, as `inside` says) and b (the other side). */
static double refine(const Object *o, Vec3 ro, Vec3 rd, double a, double b, bool inside)
{
    for (int i = 0; i < REFINE_STEPS; i++) {
        double m = 0.5 * (a + b);
        if (m == a || m == b)
            break;
        if (is_inside_value(iso_value(o, v3_add(ro, v3_scale(rd, m)))) == inside)
            a = m;
        else
            b = m;
    }
    return 0.5 * (a + b);
}

/* The first t in (a, b) where the inside changes, starting from `inside` at a. */
static bool first_crossing(const Object *o, Vec3 ro, Vec3 rd, double a, double b, bool inside,
                           double leaf, double *t)
{
    typedef struct Piece {
        double a, b;
        int depth;
    } Piece;
    Piece stack[MAX_DEPTH + 2];
    int top = 0, examined = 0;
    stack[top++] = (Piece){a, b, 0};
    while (top > 0 && examined++ < MAX_PIECES) {
        Piece pc = stack[--top];
        bool side;
        if (!may_cross(o, ro, rd, pc.a, pc.b, &side)) {
            if (side != inside) { /* it changed exactly at the piece's start */
                *t = pc.a;
                return pc.a > a;
            }
            continue;
        }
        if (pc.b - pc.a <= leaf || pc.depth >= MAX_DEPTH) {
            bool at_end = is_inside_value(iso_value(o, v3_add(ro, v3_scale(rd, pc.b))));
            if (at_end != inside) {
                *t = refine(o, ro, rd, pc.a, pc.b, inside);
                return true;
            }
            continue;
        }
        double m = 0.5 * (pc.a + pc.b);
        stack[top++] = (Piece){m, pc.b, pc.depth + 1}; /* the far half waits */
        stack[top++] = (Piece){pc.a, m, pc.depth + 1};
    }
    return false;
}

/* The ray's span inside the container, and the container's outward normal at each end. */
static bool container_span(const Object *o, Vec3 ro, Vec3 rd, double *t0, double *t1, Vec3 *n0,
                           Vec3 *n1)
{
    if (o->shape.iso.sphere) {
        Vec3 oc = v3_sub(ro, o->shape.iso.center);
        double r = o->shape.iso.radius;
        if (!solve_quadratic(v3_dot(rd, rd), v3_dot(oc, rd), v3_dot(oc, oc) - r * r, t0, t1))
            return false;
        *n0 = v3_add(oc, v3_scale(rd, *t0));
        *n1 = v3_add(oc, v3_scale(rd, *t1));
        return true;
    }
    const double lo[3] = {o->shape.iso.lo.x, o->shape.iso.lo.y, o->shape.iso.lo.z};
    const double hi[3] = {o->shape.iso.hi.x, o->shape.iso.hi.y, o->shape.iso.hi.z};
    const double org[3] = {ro.x, ro.y, ro.z}, dir[3] = {rd.x, rd.y, rd.z};
    double a = -INFINITY, b = INFINITY;
    int axis_a = 0, axis_b = 0;
    double sign_a = -1, sign_b = 1;
    for (int i = 0; i < 3; i++) {
        if (dir[i] == 0) {
            if (org[i] < lo[i] || org[i] > hi[i])
                return false;
            continue;
        }
        double u = (lo[i] - org[i]) / dir[i], v = (hi[i] - org[i]) / dir[i];
        double near = fmin(u, v), far = fmax(u, v);
        if (near > a)
            a = near, axis_a = i, sign_a = dir[i] > 0 ? -1 : 1;
        if (far < b)
            b = far, axis_b = i, sign_b = dir[i] > 0 ? 1 : -1;
    }
    if (!(a <= b))
        return false;
    double e0[3] = {0, 0, 0}, e1[3] = {0, 0, 0};
    e0[axis_a] = sign_a;
    e1[axis_b] = sign_b;
    *t0 = a, *t1 = b;
    *n0 = v3(e0[0], e0[1], e0[2]);
    *n1 = v3(e1[0], e1[1], e1[2]);
    return true;
}

static Vec3 iso_gradient(const Object *o, Vec3 p)
{
    double h = 1e-6 * (1 + fmax(fabs(p.x), fmax(fabs(p.y), fabs(p.z))));
    Vec3 g = v3((iso_value(o, v3(p.x + h, p.y, p.z)) - iso_value(o, v3(p.x - h, p.y, p.z))),
                (iso_value(o, v3(p.x, p.y + h, p.z)) - iso_value(o, v3(p.x, p.y - h, p.z))),
                (iso_value(o, v3(p.x, p.y, p.z + h)) - iso_value(o, v3(p.x, p.y, p.z - h))));
    if (!(v3_dot(g, g) > 0) || !isfinite(v3_dot(g, g)))
        return v3(0, 1, 0); /* flat or undefined there: any normal is as good */
    return g;
}

static bool iso_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                    Vec3 *n)
{
    double t0, t1;
    Vec3 n0, n1;
    if (!container_span(o, ro, rd, &t0, &t1, &n0, &n1) || t1 <= t_min || t0 >= t_max)
        return false;
    bool closed = !o->shape.iso.open;
    double start = fmax(t0, t_min);
    bool inside = is_inside_value(iso_value(o, v3_add(ro, v3_scale(rd, start))));
    if (closed && t0 > t_min && inside) { /* the container's face closes the solid */
        *t = t0;
        *n = n0;
        return t0 < t_max;
    }
    double end = fmin(t1, t_max);
    double leaf = fmax(o->shape.iso.accuracy, 1e-9) / sqrt(v3_dot(rd, rd));
    if (first_crossing(o, ro, rd, start, end, inside, leaf, t) && *t > t_min && *t < t_max) {
        *n = iso_gradient(o, v3_add(ro, v3_scale(rd, *t)));
        return true;
    }
    if (closed && t1 < t_max && t1 > t_min &&
        is_inside_value(iso_value(o, v3_add(ro, v3_scale(rd, t1))))) {
        *t = t1; /* leaving the solid through the container's face */
        *n = n1;
        return true;
    }
    return false;
}

static bool iso_inside(const Object *o, Vec3 p)
{
    if (o->shape.iso.sphere) {
        Vec3 d = v3_sub(p, o->shape.iso.center);
        if (!(v3_dot(d, d) < o->shape.iso.radius * o->shape.iso.radius))
            return false;
    } else if (!(p.x > o->shape.iso.lo.x && p.x < o->shape.iso.hi.x && p.y > o->shape.iso.lo.y &&
                 p.y < o->shape.iso.hi.y && p.z > o->shape.iso.lo.z && p.z < o->shape.iso.hi.z)) {
        return false;
    }
    return is_inside_value(iso_value(o, p));
}

static bool iso_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    if (o->shape.iso.sphere) {
        double r = o->shape.iso.radius;
        *lo = v3_sub(o->shape.iso.center, v3(r, r, r));
        *hi = v3_add(o->shape.iso.center, v3(r, r, r));
    } else {
        *lo = o->shape.iso.lo;
        *hi = o->shape.iso.hi;
    }
    return true;
}

const ShapeOps shape_isosurface_ops = {iso_hit, iso_inside, iso_bounds};
