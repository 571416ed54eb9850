/* shape_poly.c: the algebraic surfaces: torus, quadric, and poly / cubic / quartic (orders 2
 * to 7), each the set where a polynomial in x, y, z is zero, inside where it is negative.
 *
 * Along a ray the polynomial becomes one in t, found exactly by expansion; its real roots are
 * isolated by the roots of its derivative (recursively: between two neighbouring critical
 * points a polynomial is monotonic, so a sign change there holds exactly one root) and
 * polished by safeguarded Newton steps. No root is lost to a bad initial guess, which is the
 * failure of the closed-form quartic formulas; a double root (a ray grazing the surface) is
 * found when it lands on a critical point. To keep the coefficients well conditioned the
 * ray's origin is first moved to where it enters the shape's box, or to where it passes
 * closest to the object's origin when there is no box. Object space only; never allocates. */
#include "config.h"

#include <math.h>

#include "shape.h"

enum { MAX_ORDER = 7 };

/* An unbounded surface (a poly, a quadric) is searched this far along the ray, world units. */
#define SEARCH_CAP 1e6

/* c[0..n], c[k] the coefficient of t^k: Horner. */
static double eval(const double *c, int n, double t)
{
    double v = c[n];
    for (int k = n - 1; k >= 0; k--)
        v = v * t + c[k];
    return v;
}

/* The root of c in (lo, hi), where c changes sign: Newton steps kept inside the bracket,
 * bisection where a step would leave it or stall. */
static double polish(const double *c, int n, double lo, double hi)
{
    double flo = eval(c, n, lo);
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 200; it++) {
        double f = c[n], df = 0;
        for (int k = n - 1; k >= 0; k--) {
            df = df * x + f;
            f = f * x + c[k];
        }
        if (f == 0)
            return x;
        if ((f < 0) == (flo < 0))
            lo = x, flo = f;
        else
            hi = x;
        double next = df != 0 ? x - f / df : lo;
        if (!(next > lo && next < hi) || fabs(next - x) > 0.5 * (hi - lo))
            next = 0.5 * (lo + hi);
        if (next == x || next == lo || next == hi)
            return next;
        x = next;
    }
    return x;
}

int shape_real_roots(const double *c, int n, double a, double b, double *out)
{
    double scale = 0;
    for (int k = 0; k <= n; k++)
        scale = fmax(scale, fabs(c[k]));
    while (n > 0 && fabs(c[n]) <= 1e-300 * (scale > 0 ? scale : 1))
        n--; /* a lower order along this ray (a quadric met along its axis ...) */
    if (n == 0)
        return 0;
    if (n == 1) {
        double r = -c[0] / c[1];
        if (r > a && r < b) {
            out[0] = r;
            return 1;
        }
        return 0;
    }
    double d[MAX_ORDER + 1], crit[MAX_ORDER + 1];
    for (int k = 1; k <= n; k++)
        d[k - 1] = k * c[k];
    int m = shape_real_roots(d, n - 1, a, b, crit);
    double pts[MAX_ORDER + 3];
    pts[0] = a;
    for (int i = 0; i < m; i++)
        pts[i + 1] = crit[i];
    pts[m + 1] = b;
    int count = 0;
    for (int i = 0; i <= m; i++) {
        double lo = pts[i], hi = pts[i + 1];
        double flo = eval(c, n, lo), fhi = eval(c, n, hi);
        if (i > 0 && flo == 0) { /* a root at a critical point: a double root */
            out[count++] = lo;
            continue;
        }
        if ((flo < 0 && fhi > 0) || (flo > 0 && fhi < 0))
            out[count++] = polish(c, n, lo, hi);
    }
    return count;
}

/* The first root in (t_min, t_max) of the polynomial c (in s = t - shift), as a t. */
static bool first_root(const double *c, int n, double shift, double t_min, double t_max, double *t)
{
    double roots[MAX_ORDER + 1];
    int k = shape_real_roots(c, n, t_min - shift, t_max - shift, roots);
    for (int i = 0; i < k; i++) {
        double r = roots[i] + shift;
        if (r > t_min && r < t_max) {
            *t = r;
            return true;
        }
    }
    return false;
}

/* The slab test against an object-space box: the entry and exit t of the ray. */
static bool box_span(Vec3 lo, Vec3 hi, Vec3 ro, Vec3 rd, double *t0, double *t1)
{
    const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
    const double o[3] = {ro.x, ro.y, ro.z}, d[3] = {rd.x, rd.y, rd.z};
    double a = -INFINITY, b = INFINITY;
    for (int i = 0; i < 3; i++) {
        if (d[i] == 0) {
            if (o[i] < l[i] || o[i] > h[i])
                return false;
            continue;
        }
        double u = (l[i] - o[i]) / d[i], v = (h[i] - o[i]) / d[i];
        a = fmax(a, fmin(u, v));
        b = fmin(b, fmax(u, v));
    }
    *t0 = a;
    *t1 = b;
    return a <= b;
}

/* ---- torus: (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) ---- */

static bool torus_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    double R = o->shape.torus.major, r = o->shape.torus.minor;
    *lo = v3(-R - r, -r, -R - r);
    *hi = v3(R + r, r, R + r);
    return true;
}

static bool torus_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                      Vec3 *n)
{
    Vec3 lo, hi;
    torus_bounds(o, &lo, &hi);
    double t0, t1;
    if (!box_span(lo, hi, ro, rd, &t0, &t1) || t1 <= t_min || t0 >= t_max)
        return false;
    double shift = fmax(0, t0); /* from t_min's value alone would move with it: not that */
    Vec3 p = v3_add(ro, v3_scale(rd, shift));
    double R2 = o->shape.torus.major * o->shape.torus.major,
           r2 = o->shape.torus.minor * o->shape.torus.minor;
    /* S(s) = |p + s d|^2 + R^2 - r^2 and Q(s) = x^2 + z^2, each a quadratic */
    double s2 = v3_dot(rd, rd), s1 = 2 * v3_dot(p, rd), s0 = v3_dot(p, p) + R2 - r2;
    double q2 = rd.x * rd.x + rd.z * rd.z, q1 = 2 * (p.x * rd.x + p.z * rd.z),
           q0 = p.x * p.x + p.z * p.z;
    double c[5] = {s0 * s0 - 4 * R2 * q0, 2 * s0 * s1 - 4 * R2 * q1,
                   s1 * s1 + 2 * s0 * s2 - 4 * R2 * q2, 2 * s1 * s2, s2 * s2};
    if (!first_root(c, 4, shift, fmax(t_min, t0), fmin(t_max, t1 + 1e-9 * (1 + fabs(t1))), t))
        return false;
    if (*t <= t_min || *t >= t_max)
        return false;
    Vec3 q = v3_add(ro, v3_scale(rd, *t));
    double S = v3_dot(q, q) + R2 - r2;
    *n = v3(4 * S * q.x - 8 * R2 * q.x, 4 * S * q.y, 4 * S * q.z - 8 * R2 * q.z);
    return true;
}

static bool torus_inside(const Object *o, Vec3 p)
{
    double R = o->shape.torus.major, r = o->shape.torus.minor;
    double ring = sqrt(p.x * p.x + p.z * p.z) - R; /* distance from the tube's centre line */
    return ring * ring + p.y * p.y < r * r;
}

/* ---- ovus: two spheres joined by a spindle torus's lemon (POV-Ray's ovus.cpp) ---- */

static bool ovus_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    double rb = o->shape.ovus.bottom, rt = o->shape.ovus.top, r = fmax(rb, rt);
    *lo = v3(-r, -rb, -r);
    *hi = v3(r, rb + rt, r);
    return true;
}

static bool ovus_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                     Vec3 *n)
{
    double best = t_max;
    bool found = false;
    /* the spheres, each where the other parts do not take over */
    for (int s = 0; s < 2; s++) {
        Vec3 c = v3(0, s ? o->shape.ovus.bottom : 0, 0);
        double r = s ? o->shape.ovus.top : o->shape.ovus.bottom, t0, t1;
        Vec3 oc = v3_sub(ro, c);
        if (!solve_quadratic(v3_dot(rd, rd), v3_dot(oc, rd), v3_dot(oc, oc) - r * r, &t0, &t1))
            continue;
        const double ts[2] = {t0, t1};
        for (int k = 0; k < 2; k++) {
            double y = ro.y + ts[k] * rd.y;
            bool keep = s ? y > o->shape.ovus.top_y : y < o->shape.ovus.bottom_y;
            if (keep && ts[k] > t_min && ts[k] < best) {
                best = ts[k];
                *n = v3_sub(v3_add(ro, v3_scale(rd, ts[k])), c);
                found = true;
            }
        }
    }
    /* the lemon: roots of the spindle torus's quartic on its far circle */
    double R = o->shape.ovus.h, rr = o->shape.ovus.ring, V = o->shape.ovus.v;
    Vec3 p = v3(ro.x, ro.y - V, ro.z);
    double R2 = R * R, r2 = rr * rr;
    double s2 = v3_dot(rd, rd), s1 = 2 * v3_dot(p, rd), s0 = v3_dot(p, p) + R2 - r2;
    double q2 = rd.x * rd.x + rd.z * rd.z, q1 = 2 * (p.x * rd.x + p.z * rd.z),
           q0 = p.x * p.x + p.z * p.z;
    double c[5] = {s0 * s0 - 4 * R2 * q0, 2 * s0 * s1 - 4 * R2 * q1,
                   s1 * s1 + 2 * s0 * s2 - 4 * R2 * q2, 2 * s1 * s2, s2 * s2};
    double roots[4], lo_t, hi_t;
    Vec3 blo, bhi;
    ovus_bounds(o, &blo, &bhi);
    int k = 0;
    if (box_span(blo, bhi, ro, rd, &lo_t, &hi_t)) /* a finite span for the root search */
        k = shape_real_roots(c, 4, fmax(t_min, lo_t - 1e-9), fmin(best, hi_t + 1e-9), roots);
    for (int i = 0; i < k; i++) {
        Vec3 q = v3_add(ro, v3_scale(rd, roots[i]));
        double hz = sqrt(q.x * q.x + q.z * q.z), dy = q.y - V;
        /* the far circle (centre at r = -h), not the near one: the lemon, not the apple */
        if (q.y <= o->shape.ovus.bottom_y || q.y >= o->shape.ovus.top_y ||
            fabs((hz + R) * (hz + R) + dy * dy - r2) > fabs((hz - R) * (hz - R) + dy * dy - r2))
            continue;
        best = roots[i];
        double f = hz > 0 ? 1 + R / hz : 1;
        *n = v3(q.x * f, dy, q.z * f);
        found = true;
        break;
    }
    if (found)
        *t = best;
    return found;
}

static bool ovus_inside(const Object *o, Vec3 p)
{
    if (p.y < o->shape.ovus.bottom_y)
        return v3_dot(p, p) < o->shape.ovus.bottom * o->shape.ovus.bottom;
    if (p.y > o->shape.ovus.top_y) {
        Vec3 d = v3(p.x, p.y - o->shape.ovus.bottom, p.z);
        return v3_dot(d, d) < o->shape.ovus.top * o->shape.ovus.top;
    }
    double hz = sqrt(p.x * p.x + p.z * p.z) + o->shape.ovus.h, dy = p.y - o->shape.ovus.v;
    return hz * hz + dy * dy < o->shape.ovus.ring * o->shape.ovus.ring;
}

/* ---- polynomials of order 2 to 7 (poly, cubic, quartic, quadric) ---- */

int shape_poly_terms(int order)
{
    return (order + 1) * (order + 2) * (order + 3) / 6;
}

/* Every term in POV-Ray's order (shape.h): its exponents i, j, k, its index `term`. */
#define FOR_EACH_TERM(order, i, j, k, term)                                                        \
    for (int i = (order), term = 0; i >= 0; i--)                                                   \
        for (int j = (order)-i; j >= 0; j--)                                                       \
            for (int k = (order)-i - j; k >= 0; k--, term++)

/* (o + s d)^e for e = 0..order, each as coefficients in s. */
static void powers_in_s(double o, double d, int order, double pw[MAX_ORDER + 1][MAX_ORDER + 1])
{
    for (int e = 0; e <= order; e++)
        for (int k = 0; k <= order; k++)
            pw[e][k] = 0;
    pw[0][0] = 1;
    for (int e = 1; e <= order; e++)
        for (int k = 0; k <= e; k++)
            pw[e][k] = o * pw[e - 1][k] + (k > 0 ? d * pw[e - 1][k - 1] : 0);
}

static double poly_value(const Object *o, Vec3 p, Vec3 *grad)
{
    int order = o->shape.poly.order;
    double px[MAX_ORDER + 1], py[MAX_ORDER + 1], pz[MAX_ORDER + 1];
    px[0] = py[0] = pz[0] = 1;
    for (int e = 1; e <= order; e++)
        px[e] = px[e - 1] * p.x, py[e] = py[e - 1] * p.y, pz[e] = pz[e - 1] * p.z;
    double v = 0;
    Vec3 g = {0, 0, 0};
    FOR_EACH_TERM(order, i, j, k, t)
    {
        double c = o->shape.poly.coef[t];
        if (c == 0)
            continue;
        v += c * px[i] * py[j] * pz[k];
        if (grad) {
            g.x += i ? c * i * px[i - 1] * py[j] * pz[k] : 0;
            g.y += j ? c * j * px[i] * py[j - 1] * pz[k] : 0;
            g.z += k ? c * k * px[i] * py[j] * pz[k - 1] : 0;
        }
    }
    if (grad)
        *grad = g;
    return v;
}

static bool poly_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                     Vec3 *n)
{
    int order = o->shape.poly.order;
    /* closest approach to the object's origin: where the coefficients are smallest */
    double shift = fmax(0, -v3_dot(ro, rd) / v3_dot(rd, rd));
    double hi = fmin(t_max, shift + SEARCH_CAP);
    if (!(hi > t_min))
        return false;
    Vec3 p = v3_add(ro, v3_scale(rd, shift));
    double X[MAX_ORDER + 1][MAX_ORDER + 1], Y[MAX_ORDER + 1][MAX_ORDER + 1],
        Z[MAX_ORDER + 1][MAX_ORDER + 1];
    powers_in_s(p.x, rd.x, order, X);
    powers_in_s(p.y, rd.y, order, Y);
    powers_in_s(p.z, rd.z, order, Z);
    double c[MAX_ORDER + 1] = {0};
    FOR_EACH_TERM(order, i, j, k, term)
    {
        double a = o->shape.poly.coef[term];
        if (a == 0)
            continue;
        double xy[MAX_ORDER + 1] = {0};
        for (int u = 0; u <= i; u++)
            for (int w = 0; w <= j; w++)
                xy[u + w] += X[i][u] * Y[j][w];
        for (int u = 0; u <= i + j; u++)
            for (int w = 0; w <= k; w++)
                c[u + w] += a * xy[u] * Z[k][w];
    }
    if (!first_root(c, order, shift, t_min, hi, t))
        return false;
    poly_value(o, v3_add(ro, v3_scale(rd, *t)), n);
    return true;
}

static bool poly_inside(const Object *o, Vec3 p)
{
    return poly_value(o, p, NULL) < 0;
}

static bool no_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    (void)o, (void)lo, (void)hi;
    return false;
}

const ShapeOps shape_torus_ops = {torus_hit, torus_inside, torus_bounds};
const ShapeOps shape_ovus_ops = {ovus_hit, ovus_inside, ovus_bounds};
const ShapeOps shape_poly_ops = {poly_hit, poly_inside, no_bounds};
