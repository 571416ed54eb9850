/* shape_basic.c: the quadratic and flat primitives POV-Ray scenes use most: sphere, box,
 * plane, cylinder, cone, disc, triangle and smooth_triangle (see shape.h). Object space only;
 * never allocates. */
#include "config.h"

#include "shape.h"

#include <float.h>
#include <math.h>

/* Roots of a t^2 + 2 b t + c = 0 in ascending order; false if none. */
bool solve_quadratic(double a, double b, double c, double *t0, double *t1)
{
    double disc = b * b - a * c;
    if (disc < 0 || a == 0)
        return false;
    double s = sqrt(disc);
    /* the stable form: no cancellation between -b and s */
    double q = b > 0 ? -(b + s) : -(b - s);
    double r0 = q / a, r1 = q != 0 ? c / q : r0;
    *t0 = fmin(r0, r1);
    *t1 = fmax(r0, r1);
    return true;
}

/* A cone's frame: its unit axis, length, and radius r0 + k h at height h along the axis. */
typedef struct ConeFrame {
    Vec3 a;
    double len, r0, k;
} ConeFrame;

static ConeFrame cone_frame(const Object *o)
{
    Vec3 axis = v3_sub(o->shape.cone.cap, o->shape.cone.base);
    double len = v3_length(axis);
    return (ConeFrame){v3_scale(axis, 1.0 / len), len, o->shape.cone.base_radius,
                       (o->shape.cone.cap_radius - o->shape.cone.base_radius) / len};
}

/* The side where |q - (q.a) a| = r0 + k (q.a), 0 <= q.a <= len, and the end discs unless
 * open: the smallest t in (t_min, best). The normal is the side's gradient. */
static bool cone_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double *best, Vec3 *n)
{
    ConeFrame f = cone_frame(o);
    Vec3 oc = v3_sub(ro, o->shape.cone.base);
    double h0 = v3_dot(oc, f.a), hd = v3_dot(rd, f.a);
    Vec3 op = v3_sub(oc, v3_scale(f.a, h0)), dp = v3_sub(rd, v3_scale(f.a, hd));
    double r_at0 = f.r0 + f.k * h0; /* the side's radius at the ray origin's height */
    double t0, t1;
    bool found = false;
    if (solve_quadratic(v3_dot(dp, dp) - f.k * f.k * hd * hd, v3_dot(op, dp) - r_at0 * f.k * hd,
                        v3_dot(op, op) - r_at0 * r_at0, &t0, &t1)) {
        double ts[2] = {t0, t1};
        for (int i = 0; i < 2; i++) {
            double h = h0 + ts[i] * hd;
            /* the other nappe of the double cone lies where r0 + k h < 0: not this cone */
            if (ts[i] > t_min && ts[i] < *best && h >= 0 && h <= f.len && f.r0 + f.k * h >= 0) {
                *best = ts[i];
                Vec3 q = v3_add(op, v3_scale(dp, ts[i]));
                double ql = v3_length(q);
                *n = ql > 0 ? v3_sub(v3_scale(q, 1.0 / ql), v3_scale(f.a, f.k)) : f.a;
                found = true;
                break;
            }
        }
    }
    if (!o->shape.cone.open && hd != 0) {
        for (int cap = 0; cap < 2; cap++) {
            double r = cap ? o->shape.cone.cap_radius : f.r0;
            double t = ((cap ? f.len : 0) - h0) / hd;
            if (r <= 0 || !(t > t_min && t < *best))
                continue;
            Vec3 q = v3_add(op, v3_scale(dp, t));
            if (v3_dot(q, q) <= r * r) {
                *best = t;
                *n = cap ? f.a : v3_scale(f.a, -1);
                found = true;
            }
        }
    }
    return found;
}

bool shape_ray_triangle(Vec3 ro, Vec3 rd, Vec3 a, Vec3 b, Vec3 c, double t_min, double t_max,
                        double *t, double *u, double *w)
{
    /* Moller-Trumbore */
    Vec3 e1 = v3_sub(b, a), e2 = v3_sub(c, a), pv = v3_cross(rd, e2);
    double det = v3_dot(e1, pv);
    if (det == 0 || !isfinite(det))
        return false;
    Vec3 tv = v3_sub(ro, a);
    *u = v3_dot(tv, pv) / det;
    if (*u < -TRIANGLE_SLACK || *u > 1 + TRIANGLE_SLACK)
        return false;
    Vec3 qv = v3_cross(tv, e1);
    *w = v3_dot(rd, qv) / det;
    if (*w < -TRIANGLE_SLACK || *u + *w > 1 + TRIANGLE_SLACK)
        return false;
    *t = v3_dot(e2, qv) / det;
    return *t > t_min && *t < t_max;
}

static bool basic_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t_out,
                      Vec3 *n_out)
{
    double best = t_max;
    Vec3 n = {0, 0, 0};
    switch (o->kind) {
    case OBJECT_SPHERE: {
        Vec3 oc = v3_sub(ro, o->shape.sphere.center);
        double r = o->shape.sphere.radius, t0, t1;
        if (!solve_quadratic(v3_dot(rd, rd), v3_dot(oc, rd), v3_dot(oc, oc) - r * r, &t0, &t1))
            return false;
        double t = t0 > t_min ? t0 : t1;
        if (!(t > t_min && t < best))
            return false;
        best = t;
        n = v3_sub(v3_add(ro, v3_scale(rd, t)), o->shape.sphere.center);
    } break;
    case OBJECT_BOX: {
        const double lo[3] = {o->shape.box.lo.x, o->shape.box.lo.y, o->shape.box.lo.z};
        const double hi[3] = {o->shape.box.hi.x, o->shape.box.hi.y, o->shape.box.hi.z};
        const double org[3] = {ro.x, ro.y, ro.z}, dir[3] = {rd.x, rd.y, rd.z};
        double t_near = -INFINITY, t_far = INFINITY;
        int axis_near = 0, axis_far = 0;
        for (int i = 0; i < 3; i++) {
            if (dir[i] == 0) {
                if (org[i] < lo[i] || org[i] > hi[i])
                    return false;
                continue;
            }
            double ta = (lo[i] - org[i]) / dir[i], tb = (hi[i] - org[i]) / dir[i];
            if (ta > tb) {
                double tmp = ta;
                ta = tb;
                tb = tmp;
            }
            if (ta > t_near)
                t_near = ta, axis_near = i;
            if (tb < t_far)
                t_far = tb, axis_far = i;
        }
        if (t_near > t_far)
            return false;
        int axis;
        double t;
        if (t_near > t_min)
            t = t_near, axis = axis_near;
        else
            t = t_far, axis = axis_far;
        if (!(t > t_min && t < best))
            return false;
        best = t;
        double c[3] = {0, 0, 0};
        double pa = (axis == 0 ? ro.x : axis == 1 ? ro.y : ro.z) + t * dir[axis];
        c[axis] = fabs(pa - hi[axis]) < fabs(pa - lo[axis]) ? 1 : -1;
        n = v3(c[0], c[1], c[2]);
    } break;
    case OBJECT_PLANE: {
        Vec3 pn = o->shape.plane.normal;
        double denom = v3_dot(pn, rd);
        if (denom == 0)
            return false;
        double t = (o->shape.plane.offset - v3_dot(pn, ro)) / denom;
        if (!(t > t_min && t < best))
            return false;
        best = t;
        n = pn;
    } break;
    case OBJECT_CYLINDER: {
        Vec3 base = o->shape.cylinder.base, axis = v3_sub(o->shape.cylinder.cap, base);
        double len = v3_length(axis), r = o->shape.cylinder.radius;
        Vec3 a = v3_scale(axis, 1.0 / len);
        Vec3 oc = v3_sub(ro, base);
        /* side: components perpendicular to the axis */
        Vec3 dp = v3_sub(rd, v3_scale(a, v3_dot(rd, a)));
        Vec3 op = v3_sub(oc, v3_scale(a, v3_dot(oc, a)));
        double t0, t1;
        bool found = false;
        if (solve_quadratic(v3_dot(dp, dp), v3_dot(op, dp), v3_dot(op, op) - r * r, &t0, &t1)) {
            double ts[2] = {t0, t1};
            for (int i = 0; i < 2; i++) {
                double h = v3_dot(oc, a) + ts[i] * v3_dot(rd, a);
                if (ts[i] > t_min && ts[i] < best && h >= 0 && h <= len) {
                    best = ts[i];
                    n = v3_add(op, v3_scale(dp, ts[i]));
                    found = true;
                    break;
                }
            }
        }
        if (!o->shape.cylinder.open) {
            double da = v3_dot(rd, a);
            if (da != 0) {
                for (int cap = 0; cap < 2; cap++) {
                    double t = ((cap ? len : 0) - v3_dot(oc, a)) / da;
                    if (!(t > t_min && t < best))
                        continue;
                    Vec3 q = v3_add(oc, v3_scale(rd, t));
                    Vec3 qp = v3_sub(q, v3_scale(a, v3_dot(q, a)));
                    if (v3_dot(qp, qp) <= r * r) {
                        best = t;
                        n = cap ? a : v3_scale(a, -1);
                        found = true;
                    }
                }
            }
        }
        if (!found)
            return false;
    } break;
    case OBJECT_CONE:
        if (!cone_hit(o, ro, rd, t_min, &best, &n))
            return false;
        break;
    case OBJECT_TRIANGLE: {
        const Vec3 *v = o->shape.triangle.v;
        Vec3 e1 = v3_sub(v[1], v[0]), e2 = v3_sub(v[2], v[0]);
        double t, u, w;
        if (!shape_ray_triangle(ro, rd, v[0], v[1], v[2], t_min, best, &t, &u, &w))
            return false;
        best = t;
        n = v3_cross(e2, e1);           /* POV-Ray's side: fixed, whichever way the ray comes */
        if (o->shape.triangle.smooth) { /* the vertex normals interpolated, as given */
            const Vec3 *vn = o->shape.triangle.n;
            Vec3 s =
                v3_add(v3_scale(vn[0], 1 - u - w), v3_add(v3_scale(vn[1], u), v3_scale(vn[2], w)));
            if (v3_dot(s, s) > 0)
                n = s;
        }
    } break;
    case OBJECT_DISC: {
        Vec3 dn = o->shape.disc.normal;
        double denom = v3_dot(dn, rd);
        if (denom == 0)
            return false;
        double t = v3_dot(dn, v3_sub(o->shape.disc.center, ro)) / denom;
        if (!(t > t_min && t < best))
            return false;
        Vec3 q = v3_sub(v3_add(ro, v3_scale(rd, t)), o->shape.disc.center);
        double r2 = v3_dot(q, q);
        if (r2 > o->shape.disc.radius * o->shape.disc.radius ||
            r2 < o->shape.disc.hole * o->shape.disc.hole)
            return false;
        best = t;
        n = dn; /* as given, whichever way the ray comes (POV-Ray's trace() says so too) */
    } break;
    default:
        return false;
    }
    *t_out = best;
    *n_out = n;
    return true;
}

static bool basic_inside(const Object *o, Vec3 p)
{
    switch (o->kind) {
    case OBJECT_SPHERE: {
        Vec3 d = v3_sub(p, o->shape.sphere.center);
        return v3_dot(d, d) < o->shape.sphere.radius * o->shape.sphere.radius;
    }
    case OBJECT_BOX:
        return p.x > o->shape.box.lo.x && p.x < o->shape.box.hi.x && p.y > o->shape.box.lo.y &&
               p.y < o->shape.box.hi.y && p.z > o->shape.box.lo.z && p.z < o->shape.box.hi.z;
    case OBJECT_PLANE:
        return v3_dot(o->shape.plane.normal, p) < o->shape.plane.offset;
    case OBJECT_CYLINDER: {
        Vec3 axis = v3_sub(o->shape.cylinder.cap, o->shape.cylinder.base);
        double len = v3_length(axis);
        Vec3 a = v3_scale(axis, 1.0 / len), q = v3_sub(p, o->shape.cylinder.base);
        double h = v3_dot(q, a);
        Vec3 qp = v3_sub(q, v3_scale(a, h));
        return h > 0 && h < len &&
               v3_dot(qp, qp) < o->shape.cylinder.radius * o->shape.cylinder.radius;
    }
    case OBJECT_DISC: /* flat: nothing is inside them */
    case OBJECT_TRIANGLE:
        return false;
    case OBJECT_CONE: {
        ConeFrame f = cone_frame(o);
        Vec3 q = v3_sub(p, o->shape.cone.base);
        double h = v3_dot(q, f.a), r = f.r0 + f.k * h;
        Vec3 qp = v3_sub(q, v3_scale(f.a, h));
        return h > 0 && h < f.len && r > 0 && v3_dot(qp, qp) < r * r;
    }
    default:
        return false;
    }
    return false;
}

/* The box of two parallel discs (a cylinder's or cone's ends, radii r0 and r1): exact along
 * the axes, as POV-Ray bounds them (a disc of radius r normal to unit a reaches r sqrt(1 -
 * a_i^2) along axis i). */
static void end_discs_box(Vec3 p, double r0, Vec3 q, double r1, Vec3 *lo, Vec3 *hi)
{
    Vec3 a = v3_normalize(v3_sub(q, p));
    Vec3 e = v3(sqrt(fmax(0, 1 - a.x * a.x)), sqrt(fmax(0, 1 - a.y * a.y)),
                sqrt(fmax(0, 1 - a.z * a.z)));
    *lo = v3(fmin(p.x - r0 * e.x, q.x - r1 * e.x), fmin(p.y - r0 * e.y, q.y - r1 * e.y),
             fmin(p.z - r0 * e.z, q.z - r1 * e.z));
    *hi = v3(fmax(p.x + r0 * e.x, q.x + r1 * e.x), fmax(p.y + r0 * e.y, q.y + r1 * e.y),
             fmax(p.z + r0 * e.z, q.z + r1 * e.z));
}

static bool basic_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    Vec3 a, b;
    switch (o->kind) {
    case OBJECT_SPHERE: {
        double r = o->shape.sphere.radius;
        a = v3_sub(o->shape.sphere.center, v3(r, r, r));
        b = v3_add(o->shape.sphere.center, v3(r, r, r));
    } break;
    case OBJECT_BOX:
        a = o->shape.box.lo;
        b = o->shape.box.hi;
        break;
    case OBJECT_CYLINDER:
        end_discs_box(o->shape.cylinder.base, o->shape.cylinder.radius, o->shape.cylinder.cap,
                      o->shape.cylinder.radius, &a, &b);
        break;
    case OBJECT_TRIANGLE: {
        const Vec3 *v = o->shape.triangle.v;
        a = v3(fmin(v[0].x, fmin(v[1].x, v[2].x)), fmin(v[0].y, fmin(v[1].y, v[2].y)),
               fmin(v[0].z, fmin(v[1].z, v[2].z)));
        b = v3(fmax(v[0].x, fmax(v[1].x, v[2].x)), fmax(v[0].y, fmax(v[1].y, v[2].y)),
               fmax(v[0].z, fmax(v[1].z, v[2].z)));
    } break;
    case OBJECT_DISC: {
        Vec3 c = o->shape.disc.center, nn = o->shape.disc.normal;
        double r = o->shape.disc.radius; /* per axis: r sqrt(1 - n_i^2) */
        Vec3 e = v3(r * sqrt(fmax(0, 1 - nn.x * nn.x)), r * sqrt(fmax(0, 1 - nn.y * nn.y)),
                    r * sqrt(fmax(0, 1 - nn.z * nn.z)));
        a = v3_sub(c, e);
        b = v3_add(c, e);
    } break;
    case OBJECT_CONE:
        end_discs_box(o->shape.cone.base, o->shape.cone.base_radius, o->shape.cone.cap,
                      o->shape.cone.cap_radius, &a, &b);
        break;
    default:
        return false;
    }
    *lo = a;
    *hi = b;
    return true;
}

const ShapeOps shape_basic_ops = {basic_hit, basic_inside, basic_bounds};
