/* shape_polygon.c: POV-Ray's polygon, flat sub-polygons in one plane read by the even-odd
 * rule (a point is on the polygon when a ray from it within the plane crosses its edges an
 * odd number of times), so that a sub-polygon inside another is a hole. Object space only;
 * never allocates. */
#include "config.h"

#include <math.h>

#include "shape.h"

/* The two coordinates a point keeps when the plane drops the normal's largest axis. */
static void flatten_point(Vec3 p, int axis, double *u, double *v)
{
    *u = axis == 0 ? p.y : p.x;
    *v = axis == 2 ? p.y : p.z;
}

static bool same_point(Vec3 a, Vec3 b)
{
    return a.x == b.x && a.y == b.y && a.z == b.z;
}

/* Even-odd over every edge; each sub-polygon ends where its first point comes again (the
 * parser closes any it finds open). */
static bool on_polygon(const Object *o, Vec3 q)
{
    const Vec3 *v = o->shape.polygon.v;
    int n = o->shape.polygon.n, axis = o->shape.polygon.axis;
    double qu, qv;
    flatten_point(q, axis, &qu, &qv);
    bool in = false;
    int start = 0;
    for (int i = 0; i + 1 < n; i++) {
        if (i > start && same_point(v[i], v[start])) {
            start = i + 1; /* the closing point: the next one starts a new sub-polygon */
            continue;
        }
        double au, av, bu, bv;
        flatten_point(v[i], axis, &au, &av);
        flatten_point(v[i + 1], axis, &bu, &bv);
        if ((av > qv) != (bv > qv) && qu < au + (qv - av) * (bu - au) / (bv - av))
            in = !in;
    }
    return in;
}

static bool polygon_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                        Vec3 *n)
{
    Vec3 pn = o->shape.polygon.normal;
    double denom = v3_dot(pn, rd);
    if (denom == 0 || o->shape.polygon.n < 3)
        return false;
    double th = v3_dot(pn, v3_sub(o->shape.polygon.v[0], ro)) / denom;
    if (!(th > t_min && th < t_max) || !on_polygon(o, v3_add(ro, v3_scale(rd, th))))
        return false;
    *t = th;
    *n = pn; /* fixed, whichever way the ray comes, as POV-Ray's */
    return true;
}

static bool polygon_inside(const Object *o, Vec3 p)
{
    (void)o, (void)p;
    return false;
}

static bool polygon_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int i = 0; i < o->shape.polygon.n; i++) {
        Vec3 p = o->shape.polygon.v[i];
        *lo = v3(fmin(lo->x, p.x), fmin(lo->y, p.y), fmin(lo->z, p.z));
        *hi = v3(fmax(hi->x, p.x), fmax(hi->y, p.y), fmax(hi->z, p.z));
    }
    /* POV-Ray pads a polygon's box by 0.001 across its plane (min_extent shows it) */
    Vec3 nn = o->shape.polygon.normal,
         pad = v3(0.001 * fabs(nn.x), 0.001 * fabs(nn.y), 0.001 * fabs(nn.z));
    *lo = v3_sub(*lo, pad);
    *hi = v3_add(*hi, pad);
    return o->shape.polygon.n > 0;
}

const ShapeOps shape_polygon_ops = {polygon_hit, polygon_inside, polygon_bounds};
