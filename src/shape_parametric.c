/* shape_parametric.c: POV-Ray's parametric surface, the points (f0, f1, f2)(u, v) over a
 * rectangle of (u, v), found by the same interval arithmetic as the isosurface: each piece of
 * the rectangle is bounded by the three functions' interval bounds (expr.h), a box the ray
 * either misses (the piece is dropped) or enters at some t. Pieces are taken nearest entry
 * first and halved both ways until they are as small as the accuracy, where Newton's method
 * on (u, v, t) finds the crossing; the search stops when no piece left can be nearer than the
 * best crossing. So no part of the surface is missed for a wrong max_gradient (POV-Ray's
 * guess); max_gradient is kept only for --to-pov. Object space only; never allocates. */
#include "config.h"

#include <math.h>

#include "shape.h"

enum {
    HEAP = 4096,        /* pieces waiting; beyond that the farthest are not kept */
    MAX_PIECES = 20000, /* pieces examined on one ray before giving up on it */
    NEWTON_STEPS = 12
};

typedef struct Piece {
    double ua, ub, va, vb, t; /* t: where the ray enters the piece's box */
    int depth;
} Piece;

static Vec3 surface_at(const Object *o, double u, double v)
{
    double args[3] = {u, v, 0};
    return v3(program_eval(o->shape.param.f[0], args), program_eval(o->shape.param.f[1], args),
              program_eval(o->shape.param.f[2], args));
}

/* The ray's entry into the box of the piece's surface (within the container), or INFINITY. */
static double piece_entry(const Object *o, Vec3 ro, Vec3 rd, double ua, double ub, double va,
                          double vb, double t_min, double t_max)
{
    Interval args[3] = {{ua, ub, false}, {va, vb, false}, {0, 0, false}};
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) {
        Interval b = program_bound(o->shape.param.f[k], args);
        if (b.nan || !isfinite(b.lo) || !isfinite(b.hi))
            b.lo = -INFINITY, b.hi = INFINITY;
        lo[k] = b.lo, hi[k] = b.hi;
    }
    const double cl[3] = {o->shape.param.lo.x, o->shape.param.lo.y, o->shape.param.lo.z};
    const double ch[3] = {o->shape.param.hi.x, o->shape.param.hi.y, o->shape.param.hi.z};
    const double org[3] = {ro.x, ro.y, ro.z}, dir[3] = {rd.x, rd.y, rd.z};
    double t0 = t_min, t1 = t_max;
    for (int k = 0; k < 3; k++) {
        double a = fmax(lo[k], cl[k]), b = fmin(hi[k], ch[k]);
        if (a > b)
            return INFINITY;
        double pad = 1e-9 * (1 + fabs(a) + fabs(b)); /* rounding at a flat piece's box */
        a -= pad, b += pad;
        if (dir[k] == 0) {
            if (org[k] < a || org[k] > b)
                return INFINITY;
            continue;
        }
        double u = (a - org[k]) / dir[k], w = (b - org[k]) / dir[k];
        t0 = fmax(t0, fmin(u, w));
        t1 = fmin(t1, fmax(u, w));
    }
    return t0 <= t1 ? t0 : INFINITY;
}

/* Newton's method on S(u, v) - (ro + t rd) = 0 from the piece's middle; true with (u, v, t)
 * when it converges inside the piece (a little slack) and the container. */
static bool newton(const Object *o, Vec3 ro, Vec3 rd, const Piece *pc, double *u, double *v,
                   double *t)
{
    double su = pc->ub - pc->ua, sv = pc->vb - pc->va;
    double hu = 1e-7 * (1 + fabs(o->shape.param.u1 - o->shape.param.u0)),
           hv = 1e-7 * (1 + fabs(o->shape.param.v1 - o->shape.param.v0));
    double uu = 0.5 * (pc->ua + pc->ub), vv = 0.5 * (pc->va + pc->vb), tt = pc->t;
    for (int it = 0; it < NEWTON_STEPS; it++) {
        Vec3 s = surface_at(o, uu, vv);
        Vec3 f = v3_sub(s, v3_add(ro, v3_scale(rd, tt)));
        double err = v3_length(f);
        Vec3 du =
            v3_scale(v3_sub(surface_at(o, uu + hu, vv), surface_at(o, uu - hu, vv)), 0.5 / hu);
        Vec3 dv =
            v3_scale(v3_sub(surface_at(o, uu, vv + hv), surface_at(o, uu, vv - hv)), 0.5 / hv);
        /* [du dv -rd] (du, dv, dt) = -f by Cramer's rule */
        Vec3 mr = v3_scale(rd, -1);
        double det = v3_dot(du, v3_cross(dv, mr));
        if (!(fabs(det) > 1e-300) || !isfinite(det))
            return false;
        Vec3 nf = v3_scale(f, -1);
        double ddu = v3_dot(nf, v3_cross(dv, mr)) / det, ddv = v3_dot(du, v3_cross(nf, mr)) / det,
               ddt = v3_dot(du, v3_cross(dv, nf)) / det;
        uu += ddu, vv += ddv, tt += ddt;
        if (err < 1e-10 * (1 + fabs(tt)) && fabs(ddt) < 1e-9 * (1 + fabs(tt)))
            break;
        if (it == NEWTON_STEPS - 1)
            return false;
    }
    double slack = 1e-6;
    if (uu < pc->ua - slack * su - 1e-12 || uu > pc->ub + slack * su + 1e-12 ||
        vv < pc->va - slack * sv - 1e-12 || vv > pc->vb + slack * sv + 1e-12)
        return false; /* a crossing of another piece: that piece finds it */
    Vec3 p = surface_at(o, uu, vv);
    if (p.x < o->shape.param.lo.x || p.x > o->shape.param.hi.x || p.y < o->shape.param.lo.y ||
        p.y > o->shape.param.hi.y || p.z < o->shape.param.lo.z || p.z > o->shape.param.hi.z)
        return false;
    *u = uu, *v = vv, *t = tt;
    return true;
}

static void heap_push(Piece *h, int *n, Piece p)
{
    if (*n == HEAP)
        return; /* full: this far piece is not kept (the ray may miss a part of it) */
    int i = (*n)++;
    while (i > 0 && h[(i - 1) / 2].t > p.t) {
        h[i] = h[(i - 1) / 2];
        i = (i - 1) / 2;
    }
    h[i] = p;
}

static Piece heap_pop(Piece *h, int *n)
{
    Piece top = h[0], last = h[--*n];
    int i = 0;
    for (;;) {
        int c = 2 * i + 1;
        if (c >= *n)
            break;
        if (c + 1 < *n && h[c + 1].t < h[c].t)
            c++;
        if (h[c].t >= last.t)
            break;
        h[i] = h[c];
        i = c;
    }
    if (*n > 0)
        h[i] = last;
    return top;
}

static bool param_hit(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t,
                      Vec3 *n)
{
    Piece heap[HEAP];
    int count = 0, examined = 0;
    double best = t_max, bu = 0, bv = 0;
    bool found = false;
    double u0 = o->shape.param.u0, u1 = o->shape.param.u1, v0 = o->shape.param.v0,
           v1 = o->shape.param.v1;
    double te = piece_entry(o, ro, rd, u0, u1, v0, v1, t_min, best);
    if (te != INFINITY)
        heap_push(heap, &count, (Piece){u0, u1, v0, v1, te, 0});
    double size = sqrt(v3_dot(rd, rd)); /* accuracy is in object units; t in world ones */
    while (count > 0 && examined++ < MAX_PIECES) {
        Piece pc = heap_pop(heap, &count);
        if (pc.t >= best)
            break; /* every piece left starts farther than the crossing found */
        Vec3 a = surface_at(o, pc.ua, pc.va), b = surface_at(o, pc.ub, pc.vb);
        double extent = v3_length(v3_sub(a, b));
        bool small = extent * size < o->shape.param.accuracy || pc.depth >= 40;
        double uu, vv, tt;
        if ((small || pc.depth >= 8) && newton(o, ro, rd, &pc, &uu, &vv, &tt) && tt > t_min &&
            tt < best) {
            best = tt, bu = uu, bv = vv;
            found = true;
        }
        if (small)
            continue; /* else halve on: a nearer crossing in this piece would be in a half */
        double um = 0.5 * (pc.ua + pc.ub), vm = 0.5 * (pc.va + pc.vb);
        const double us[3] = {pc.ua, um, pc.ub}, vs[3] = {pc.va, vm, pc.vb};
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++) {
                double e = piece_entry(o, ro, rd, us[i], us[i + 1], vs[j], vs[j + 1], t_min, best);
                if (e != INFINITY)
                    heap_push(heap, &count,
                              (Piece){us[i], us[i + 1], vs[j], vs[j + 1], e, pc.depth + 1});
            }
    }
    if (!found)
        return false;
    double hu = 1e-7 * (1 + fabs(u1 - u0)), hv = 1e-7 * (1 + fabs(v1 - v0));
    Vec3 du = v3_sub(surface_at(o, bu + hu, bv), surface_at(o, bu - hu, bv));
    Vec3 dv = v3_sub(surface_at(o, bu, bv + hv), surface_at(o, bu, bv - hv));
    *n = v3_cross(du, dv);
    if (!(v3_dot(*n, *n) > 0))
        *n = v3_scale(rd, -1); /* a singular point: face the ray */
    *t = best;
    return true;
}

static bool param_inside(const Object *o, Vec3 p)
{
    (void)o, (void)p;
    return false; /* a surface, not a solid (POV-Ray's) */
}

static bool param_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    *lo = o->shape.param.lo;
    *hi = o->shape.param.hi;
    return true;
}

const ShapeOps shape_parametric_ops = {param_hit, param_inside, param_bounds};
