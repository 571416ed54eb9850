/* shape_sweep.c: POV-Ray's prism, a 2-D region swept along y: straight (linear_sweep) or
 * towards the origin (conic_sweep, the outline scaled by y). The outline is a list of cubic
 * segments in (x, z) whatever spline the scene used (scene.h's Segment2), the region read
 * even-odd so an inner loop is a hole.
 *
 * A ray meets a segment's wall where c0 + c1 u(t) + c2 v(t) = 0, a cubic in the segment's t
 * (for both sweeps: the conic one's terms in u v cancel), solved by shape_real_roots; the end
 * caps are planes tested against the region. Normals are POV-Ray's (its Prism::Normal), so
 * trace() agrees: on a wall (v'(t), 0, -u'(t)) whichever way the outline winds, negated for
 * Bezier outlines (POV-Ray 3.7 reports them so). Object
 * space only; never allocates. */
#include "config.h"

#include <math.h>

#include "shape.h"

static void seg_at(const Segment2 *s, double t, double *u, double *v)
{
    *u = ((s->a[0] * t + s->b[0]) * t + s->c[0]) * t + s->d[0];
    *v = ((s->a[1] * t + s->b[1]) * t + s->c[1]) * t + s->d[1];
}

static void seg_slope(const Segment2 *s, double t, double *du, double *dv)
{
    *du = (3 * s->a[0] * t + 2 * s->b[0]) * t + s->c[0];
    *dv = (3 * s->a[1] * t + 2 * s->b[1]) * t + s->c[1];
}

bool shape_segment_crosses(const Segment2 *s, double u, double v)
{
    bool odd = false;
    {
        double c[4] = {s->d[1] - v, s->c[1], s->b[1], s->a[1]}, t[3];
        int n = shape_real_roots(c, 3, -1e-12, 1 - 1e-12, t);
        for (int k = 0; k < n; k++) {
            double su, sv;
            seg_at(s, t[k], &su, &sv);
            if (su > u)
                odd = !odd;
        }
    }
    return odd;
}

/* The outline's k-th piece (a text's glyph; a prism is one piece, unbounded). */
static SweepPiece piece(const Object *o, int k)
{
    if (o->shape.sweep.n_pieces == 0)
        return (SweepPiece){0, o->shape.sweep.n_segments, -INFINITY, INFINITY, -INFINITY, INFINITY};
    return o->shape.sweep.pieces[k];
}

static int n_pieces(const Object *o)
{
    return o->shape.sweep.n_pieces ? o->shape.sweep.n_pieces : 1;
}

/* Whether (u, v) is in the region: crossings of the ray from it towards +u, even-odd. Each
 * segment counts its crossings in [0, 1), so a shared end is counted once. */
static bool in_region(const Object *o, double u, double v)
{
    bool in = false;
    for (int k = 0; k < n_pieces(o); k++) {
        SweepPiece pc = piece(o, k);
        if (v < pc.vmin || v > pc.vmax || u > pc.umax)
            continue; /* no crossing towards +u can come from this piece */
        for (int i = pc.first; i < pc.first + pc.n; i++)
            in = in != shape_segment_crosses(&o->shape.sweep.segments[i], u, v);
    }
    return in;
}

/* The region test at height y: for a conic sweep the outline is scaled by y. */
static bool in_section(const Object *o, double x, double y, double z)
{
    if (o->shape.sweep.conic) {
        if (!(y > 0))
            return false;
        return in_region(o, x / y, z / y);
    }
    return in_region(o, x, z);
}

/* The wall of one segment: its nearest hit in (t_min, *best), which it then becomes. */
static bool wall_hit(const Object *o, const Segment2 *s, Vec3 ro, Vec3 rd, double c0, double c1,
                     double c2, double t_min, double *best, Vec3 *n)
{
    bool conic = o->shape.sweep.conic, found = false;
    double c[4] = {c0 + c1 * s->d[0] + c2 * s->d[1], c1 * s->c[0] + c2 * s->c[1],
                   c1 * s->b[0] + c2 * s->b[1], c1 * s->a[0] + c2 * s->a[1]};
    double roots[3];
    int k = shape_real_roots(c, 3, -1e-12, 1 + 1e-12, roots);
    for (int j = 0; j < k; j++) {
        double u, v, th;
        seg_at(s, roots[j], &u, &v);
        if (conic) { /* on the line from the origin through (u, 1, v) */
            double den_x = rd.x - u * rd.y, den_z = rd.z - v * rd.y;
            th = fabs(den_x) >= fabs(den_z) ? (u * ro.y - ro.x) / den_x : (v * ro.y - ro.z) / den_z;
        } else {
            th = fabs(rd.x) >= fabs(rd.z) ? (u - ro.x) / rd.x : (v - ro.z) / rd.z;
        }
        double y = ro.y + th * rd.y;
        if (!(th > t_min && th < *best) || y < o->shape.sweep.h1 || y > o->shape.sweep.h2)
            continue;
        double du, dv;
        seg_slope(s, roots[j], &du, &dv);
        /* POV-Ray's sign, which is the opposite for Bezier outlines */
        Vec3 nn = o->shape.sweep.spline == SWEEP_BEZIER ? v3(-dv, 0, du) : v3(dv, 0, -du);
        if (conic) {
            Vec3 q = v3_add(ro, v3_scale(rd, th));
            nn.y = fabs(q.y) > 1e-10 ? -(q.x * nn.x + q.z * nn.z) / q.y : 0;
        }
        *best = th;
        *n = nn;
        found = true;
    }
    return found;
}

static bool sweep_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                      Vec3 *n)
{
    double h1 = o->shape.sweep.h1, h2 = o->shape.sweep.h2;
    bool conic = o->shape.sweep.conic, found = false;
    double best = t_max;
    /* the walls */
    double c0 = ro.z * rd.x - ro.x * rd.z, c1, c2;
    if (conic) {
        c1 = ro.y * rd.z - ro.z * rd.y;
        c2 = ro.x * rd.y - ro.y * rd.x;
    } else {
        c1 = rd.z;
        c2 = -rd.x;
    }
    bool walls = conic || rd.x != 0 || rd.z != 0;
    /* a linear sweep's ray is within the heights for t in [ta, tb]: where it can meet a wall */
    double ta = -INFINITY, tb = INFINITY;
    if (!conic && rd.y != 0) {
        ta = fmin((h1 - ro.y) / rd.y, (h2 - ro.y) / rd.y);
        tb = fmax((h1 - ro.y) / rd.y, (h2 - ro.y) / rd.y);
    }
    ta = fmax(ta, t_min);
    tb = fmin(tb, t_max);
    for (int k = 0; walls && k < n_pieces(o); k++) {
        SweepPiece pc = piece(o, k);
        if (!conic && o->shape.sweep.n_pieces > 0) { /* the ray's (u, v) over [ta, tb] */
            if (!(ta <= tb))
                break;
            double u0 = ro.x + ta * rd.x, u1 = ro.x + tb * rd.x;
            double v0 = ro.z + ta * rd.z, v1 = ro.z + tb * rd.z;
            if (fmax(u0, u1) < pc.umin || fmin(u0, u1) > pc.umax || fmax(v0, v1) < pc.vmin ||
                fmin(v0, v1) > pc.vmax)
                continue;
        }
        for (int i = pc.first; i < pc.first + pc.n; i++)
            if (wall_hit(o, &o->shape.sweep.segments[i], ro, rd, c0, c1, c2, t_min, &best, n))
                found = true;
    }
    /* the caps, base down and top up */
    if (!o->shape.sweep.open && rd.y != 0) {
        for (int cap = 0; cap < 2; cap++) {
            double th = ((cap ? h2 : h1) - ro.y) / rd.y;
            if (!(th > t_min && th < best))
                continue;
            Vec3 q = v3_add(ro, v3_scale(rd, th));
            if (in_section(o, q.x, cap ? h2 : h1, q.z)) {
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

static bool sweep_inside(const Object *o, Vec3 p)
{
    return p.y > o->shape.sweep.h1 && p.y < o->shape.sweep.h2 && in_section(o, p.x, p.y, p.z);
}

static bool sweep_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    /* each segment within the hull of its Bezier control points */
    double umin = INFINITY, umax = -INFINITY, vmin = INFINITY, vmax = -INFINITY;
    for (int i = 0; i < o->shape.sweep.n_segments; i++) {
        const Segment2 *s = &o->shape.sweep.segments[i];
        for (int k = 0; k < 2; k++) {
            double p0 = s->d[k], p1 = s->d[k] + s->c[k] / 3,
                   p2 = s->d[k] + 2 * s->c[k] / 3 + s->b[k] / 3,
                   p3 = s->a[k] + s->b[k] + s->c[k] + s->d[k];
            double lo_k = fmin(fmin(p0, p1), fmin(p2, p3)), hi_k = fmax(fmax(p0, p1), fmax(p2, p3));
            if (k == 0)
                umin = fmin(umin, lo_k), umax = fmax(umax, hi_k);
            else
                vmin = fmin(vmin, lo_k), vmax = fmax(vmax, hi_k);
        }
    }
    if (!(umin <= umax))
        return false;
    double h1 = o->shape.sweep.h1, h2 = o->shape.sweep.h2;
    if (o->shape.sweep.conic) { /* the outline scaled by y, for y from h1 to h2 */
        double s[2] = {h1, h2};
        double a = INFINITY, b = -INFINITY, c = INFINITY, d = -INFINITY;
        for (int k = 0; k < 2; k++) {
            a = fmin(a, fmin(umin * s[k], umax * s[k]));
            b = fmax(b, fmax(umin * s[k], umax * s[k]));
            c = fmin(c, fmin(vmin * s[k], vmax * s[k]));
            d = fmax(d, fmax(vmin * s[k], vmax * s[k]));
        }
        umin = a, umax = b, vmin = c, vmax = d;
    }
    *lo = v3(umin, h1, vmin);
    *hi = v3(umax, h2, vmax);
    return true;
}

const ShapeOps shape_sweep_ops = {sweep_hit, sweep_inside, sweep_bounds};
