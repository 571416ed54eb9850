/* shape_revolve.c: POV-Ray's surfaces of revolution about y: lathe (any outline spline in
 * (r, y), as prism's segments) and sor (r^2 a cubic in y on each segment, closed by discs).
 *
 * A lathe segment meets the ray where x^2 + z^2 = r(s)^2 at y = y(s): with t = (y(s) -
 * o.y) / d.y that is a polynomial of order 6 in s, multiplied through by d.y^2 so that
 * nearly level rays stay well conditioned; a level ray solves y(s) = o.y first. A sor segment
 * is a cubic in the ray's t directly. Roots by shape_real_roots; normals are POV-Ray's
 * (its Lathe::Normal and Sor::Normal), so trace() agrees. Object space only; never
 * allocates. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "shape.h"

/* c = a * b for polynomials of orders na, nb (coefficients ascending). */
static void poly_mul(const double *a, int na, const double *b, int nb, double *c)
{
    for (int k = 0; k <= na + nb; k++)
        c[k] = 0;
    for (int i = 0; i <= na; i++)
        for (int j = 0; j <= nb; j++)
            c[i + j] += a[i] * b[j];
}

static double cubic_at(const double *c, double s)
{
    return ((c[3] * s + c[2]) * s + c[1]) * s + c[0];
}

static double cubic_slope(const double *c, double s)
{
    return (3 * c[3] * s + 2 * c[2]) * s + c[1];
}

/* ---- lathe ---- */

static bool lathe_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                      Vec3 *n)
{
    bool found = false;
    double best = t_max, oo = ro.x * ro.x + ro.z * ro.z, od = ro.x * rd.x + ro.z * rd.z,
           dd = rd.x * rd.x + rd.z * rd.z;
    bool level = fabs(rd.y) < 1e-9 * sqrt(dd + rd.y * rd.y);
    for (int i = 0; i < o->shape.revolve.n_segments; i++) {
        const Segment2 *g = &o->shape.revolve.segments[i];
        const double R[4] = {g->d[0], g->c[0], g->b[0], g->a[0]};
        const double Y[4] = {g->d[1], g->c[1], g->b[1], g->a[1]};
        double roots[8];
        int k;
        if (!level) {
            /* G(s) = d.y^2 (|o|^2 - r^2) + 2 d.y (o.d) (y - o.y) + |d|^2 (y - o.y)^2 */
            double Yo[4] = {Y[0] - ro.y, Y[1], Y[2], Y[3]}, R2[7], Y2[7], G[7];
            poly_mul(R, 3, R, 3, R2);
            poly_mul(Yo, 3, Yo, 3, Y2);
            for (int j = 0; j <= 6; j++)
                G[j] = -rd.y * rd.y * R2[j] + dd * Y2[j] + (j <= 3 ? 2 * rd.y * od * Yo[j] : 0);
            G[0] += rd.y * rd.y * oo;
            k = shape_real_roots(G, 6, -1e-12, 1 + 1e-12, roots);
        } else { /* level: y(s) = o.y */
            double Yo[4] = {Y[0] - ro.y, Y[1], Y[2], Y[3]};
            k = shape_real_roots(Yo, 3, -1e-12, 1 + 1e-12, roots);
        }
        for (int j = 0; j < k; j++) {
            double s = roots[j], r = cubic_at(R, s);
            double ts[2];
            int m = 0;
            if (!level) {
                ts[m++] = (cubic_at(Y, s) - ro.y) / rd.y;
            } else if (dd > 0) { /* |o + t d|^2 = r^2 in x, z */
                double t0, t1;
                if (solve_quadratic(dd, od, oo - r * r, &t0, &t1))
                    ts[m++] = t0, ts[m++] = t1;
            }
            for (int q = 0; q < m; q++) {
                if (!(ts[q] > t_min && ts[q] < best))
                    continue;
                Vec3 p = v3_add(ro, v3_scale(rd, ts[q]));
                double rp = sqrt(p.x * p.x + p.z * p.z);
                double dr = cubic_slope(R, s), dy = cubic_slope(Y, s);
                best = ts[q];
                *n = rp > 1e-10 ? v3(dy * p.x, -dr * rp, dy * p.z) : v3(0, 1, 0);
                found = true;
            }
        }
    }
    if (found)
        *t = best;
    return found;
}

static bool lathe_inside(const Object *o, Vec3 p)
{
    double r = sqrt(p.x * p.x + p.z * p.z);
    bool in = false;
    for (int i = 0; i < o->shape.revolve.n_segments; i++)
        in = in != shape_segment_crosses(&o->shape.revolve.segments[i], r, p.y);
    return in;
}

static bool revolve_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    double r = o->shape.revolve.rmax;
    *lo = v3(-r, o->shape.revolve.ymin, -r);
    *hi = v3(r, o->shape.revolve.ymax, r);
    return true;
}

/* ---- sor ---- */

static bool sor_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                    Vec3 *n)
{
    bool found = false;
    double best = t_max, oo = ro.x * ro.x + ro.z * ro.z, od = ro.x * rd.x + ro.z * rd.z,
           dd = rd.x * rd.x + rd.z * rd.z;
    for (int i = 0; i < o->shape.revolve.n_segments; i++) {
        const double *e = &o->shape.revolve.sor[6 * i];
        double y0 = e[4], y1 = e[5];
        /* t's range with y in [y0, y1] */
        double ta = t_min, tb = best;
        if (rd.y != 0) {
            double u = (y0 - ro.y) / rd.y, v = (y1 - ro.y) / rd.y;
            ta = fmax(ta, fmin(u, v));
            tb = fmin(tb, fmax(u, v));
        } else if (ro.y < y0 || ro.y > y1) {
            continue;
        }
        if (!(ta < tb))
            continue;
        /* x^2 + z^2 - P(o.y + t d.y) as a cubic in t */
        const double Y[2] = {ro.y, rd.y};
        double Y2[3], Y3[4];
        poly_mul(Y, 1, Y, 1, Y2);
        poly_mul(Y2, 2, Y, 1, Y3);
        double c[4] = {oo - e[3], 2 * od, dd, 0};
        for (int j = 0; j <= 3; j++)
            c[j] -= e[0] * Y3[j] + (j <= 2 ? e[1] * Y2[j] : 0) + (j <= 1 ? e[2] * Y[j] : 0);
        double roots[3];
        int k = shape_real_roots(c, 3, ta - 1e-12 * (1 + fabs(ta)), tb, roots);
        for (int j = 0; j < k; j++) {
            if (!(roots[j] > t_min && roots[j] < best))
                continue;
            Vec3 p = v3_add(ro, v3_scale(rd, roots[j]));
            if (p.y < y0 || p.y > y1)
                continue;
            double slope = 0.5 * (p.y * (3 * e[0] * p.y + 2 * e[1]) + e[2]);
            best = roots[j];
            *n = v3(p.x, -slope, p.z);
            found = true;
        }
    }
    if (!o->shape.revolve.open && rd.y != 0) { /* the base and cap discs */
        for (int cap = 0; cap < 2; cap++) {
            double r2 = cap ? o->shape.revolve.cap_r2 : o->shape.revolve.base_r2;
            double y = cap ? o->shape.revolve.ymax : o->shape.revolve.ymin;
            double th = (y - ro.y) / rd.y;
            if (!(r2 > 0) || !(th > t_min && th < best))
                continue;
            Vec3 p = v3_add(ro, v3_scale(rd, th));
            if (p.x * p.x + p.z * p.z <= r2) {
                best = th;
                *n = v3(0, cap ? 1 : -1, 0);
                found = true;
            }
        }
    }
    if (found)
        *t = best;
    return found;
}

static bool sor_inside(const Object *o, Vec3 p)
{
    if (p.y < o->shape.revolve.ymin || p.y > o->shape.revolve.ymax)
        return false;
    for (int i = 0; i < o->shape.revolve.n_segments; i++) {
        const double *e = &o->shape.revolve.sor[6 * i];
        if (p.y >= e[4] && p.y <= e[5])
            return p.x * p.x + p.z * p.z <= ((e[0] * p.y + e[1]) * p.y + e[2]) * p.y + e[3];
    }
    return false;
}

const ShapeOps shape_lathe_ops = {lathe_hit, lathe_inside, revolve_bounds};
const ShapeOps shape_sor_ops = {sor_hit, sor_inside, revolve_bounds};
