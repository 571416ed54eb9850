/* parse_expand.c: POV-Ray objects nullray builds out of others while reading them.
 *
 * sphere_sweep: spheres of varying radius swept along a spline. Between two of its spheres
 * the swept solid is their convex hull: both spheres and the cone tangent to them; a linear
 * sweep is exactly that, a cubic (Catmull-Rom) or B-spline sweep is followed through
 * SWEEP_PIECES straight pieces a segment (a warning says so). The pieces are a merge, so no
 * surface shows inside the sweep, as in POV-Ray.
 * bicubic_patch: a Bezier patch drawn as a grid of smooth triangles, 2^u_steps by 2^v_steps
 * (at least 8 by 8), their normals the patch's own, as POV-Ray's type 1 patches are meshed.
 * Never renders. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "parse_int.h"

enum { SWEEP_PIECES = 16, MAX_SWEEP_SPHERES = 100000 };

typedef struct Ball {
    Vec3 c;
    double r;
} Ball;

/* The hull of two balls: the cone tangent to both, as POV-Ray's cone object (its ends where
 * it touches them); false when one ball holds the other (no cone between). */
static bool tangent_cone(Ball a, Ball b, Object *o)
{
    Vec3 axis = v3_sub(b.c, a.c);
    double len = v3_length(axis);
    if (!(len > fabs(a.r - b.r) + 1e-12 * (1 + len)))
        return false;
    Vec3 u = v3_scale(axis, 1 / len);
    double s = (a.r - b.r) / len, c = sqrt(fmax(0, 1 - s * s));
    object_init(o, OBJECT_CONE);
    o->shape.cone.base = v3_add(a.c, v3_scale(u, a.r * s));
    o->shape.cone.cap = v3_add(b.c, v3_scale(u, b.r * s));
    o->shape.cone.base_radius = a.r * c;
    o->shape.cone.cap_radius = b.r * c;
    o->shape.cone.open = true; /* the balls close it */
    return v3_length(v3_sub(o->shape.cone.cap, o->shape.cone.base)) > 1e-12;
}

static void ball_object(Ball b, Object *o)
{
    object_init(o, OBJECT_SPHERE);
    o->shape.sphere.center = b.c;
    o->shape.sphere.radius = b.r;
}

/* The point at t in [0, 1] of a spline segment through four balls (centre and radius alike). */
static Ball spline_ball(const Ball *p, double t, bool b_spline)
{
    double w[4];
    double t2 = t * t, t3 = t2 * t;
    if (b_spline) { /* uniform cubic B-spline */
        w[0] = (1 - 3 * t + 3 * t2 - t3) / 6;
        w[1] = (4 - 6 * t2 + 3 * t3) / 6;
        w[2] = (1 + 3 * t + 3 * t2 - 3 * t3) / 6;
        w[3] = t3 / 6;
    } else { /* Catmull-Rom: through p[1] and p[2] */
        w[0] = 0.5 * (-t + 2 * t2 - t3);
        w[1] = 0.5 * (2 - 5 * t2 + 3 * t3);
        w[2] = 0.5 * (t + 4 * t2 - 3 * t3);
        w[3] = 0.5 * (-t2 + t3);
    }
    Ball q = {{0, 0, 0}, 0};
    for (int k = 0; k < 4; k++) {
        q.c = v3_add(q.c, v3_scale(p[k].c, w[k]));
        q.r += w[k] * p[k].r;
    }
    return q;
}

/* sphere_sweep -> 'sphere_sweep' '{' ('linear_spline' | 'cubic_spline' | 'b_spline') int
 *                 {[','] vector [','] float} ['tolerance' float] object_mods */
void parse_sphere_sweep(Parser *p, Object *o, const Token *open)
{
    Token k = *next(p);
    int kind = k.kind == TK_KEYWORD && k.kw == KW_LINEAR_SPLINE  ? 0
               : k.kind == TK_KEYWORD && k.kw == KW_CUBIC_SPLINE ? 1
               : k.kind == TK_KEYWORD && k.kw == KW_B_SPLINE     ? 2
                                                                 : -1;
    if (kind < 0)
        perr(p, &k, "linear_spline, cubic_spline or b_spline expected in a sphere_sweep, found %s",
             describe(p, &k));
    Token at = *peek(p);
    int n = parse_int(p, "the number of spheres");
    if (n < (kind ? 4 : 2) || n > MAX_SWEEP_SPHERES)
        perr(p, &at, "a sphere_sweep with %s needs at least %d spheres (and at most %d), found %d",
             kind ? "a curved spline" : "linear_spline", kind ? 4 : 2, MAX_SWEEP_SPHERES, n);
    Ball *ball = tmp_alloc(p, (size_t)n * sizeof *ball);
    for (int i = 0; i < n; i++) {
        accept(p, TK_COMMA);
        ball[i].c = parse_vector(p);
        accept(p, TK_COMMA);
        Token rt = *peek(p);
        ball[i].r = parse_float(p);
        if (!(ball[i].r >= 0))
            perr(p, &rt, "a sphere_sweep's radius must not be negative, found %.6g", ball[i].r);
    }
    if (accept_kw(p, KW_TOLERANCE))
        parse_float(p); /* POV-Ray's root finding tolerance: nullray's solids are exact */
    if (kind)
        feature_warning(p, &k, "curved sphere_sweeps",
                        "a sphere_sweep along a %s is drawn through %d straight pieces a segment",
                        kind == 1 ? "cubic_spline" : "b_spline", SWEEP_PIECES);
    /* the chain of balls the solid passes through */
    int segments = kind ? n - 3 : n - 1, per = kind ? SWEEP_PIECES : 1;
    int n_balls = segments * per + 1;
    Ball *chain = tmp_alloc(p, (size_t)n_balls * sizeof *chain);
    for (int s = 0, m = 0; s < segments; s++)
        for (int j = 0; j < per || (s == segments - 1 && j == per); j++)
            chain[m++] = kind ? spline_ball(&ball[s], (double)j / per, kind == 2) : ball[s + j];
    List parts = {.size = sizeof(Object)};
    for (int i = 0; i < n_balls; i++) {
        if (chain[i].r > 0)
            ball_object(chain[i], list_push(p, &parts, &at));
        if (i + 1 < n_balls) {
            Object cone;
            if (tangent_cone(chain[i], chain[i + 1], &cone))
                *(Object *)list_push(p, &parts, &at) = cone;
        }
    }
    object_init(o, OBJECT_MERGE);
    o->n_children = parts.n;
    o->children = list_keep(p, &parts);
    parse_object_mods(p, o, open, "sphere_sweep");
}

/* The Bernstein weights of a cubic at t, and their derivatives. */
static void bernstein(double t, double b[4], double d[4])
{
    double s = 1 - t;
    b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
    d[0] = -3 * s * s, d[1] = 3 * s * s - 6 * t * s, d[2] = 6 * t * s - 3 * t * t, d[3] = 3 * t * t;
}

/* The patch's point and normal (dv x du, POV-Ray's side) at (u, v); rows of the control grid
 * go along v. */
static void patch_at(const Vec3 cp[4][4], double u, double v, Vec3 *pt, Vec3 *n)
{
    double bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    Vec3 p = {0, 0, 0}, pu = {0, 0, 0}, pv = {0, 0, 0};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            p = v3_add(p, v3_scale(cp[i][j], bv[i] * bu[j]));
            pu = v3_add(pu, v3_scale(cp[i][j], bv[i] * du[j]));
            pv = v3_add(pv, v3_scale(cp[i][j], dv[i] * bu[j]));
        }
    *pt = p;
    *n = v3_cross(pv, pu);
}

/* bicubic_patch -> 'bicubic_patch' '{' {'type' int | 'flatness' float | 'u_steps' int
 *                  | 'v_steps' int | 'accuracy' float | 'uv_vectors' vector [','] vector [',']
 *                  vector [','] vector} vector {[','] vector} object_mods   (16 points) */
void parse_bicubic_patch(Parser *p, Object *o, const Token *open)
{
    int u_steps = 3, v_steps = 3;
    for (;;) {
        Token *k = next(p);
        if (k->kind != TK_KEYWORD) {
            unget(p);
            break;
        }
        if (k->kw == KW_TYPE || k->kw == KW_FLATNESS || k->kw == KW_ACCURACY) {
            parse_float(p); /* the mesh below serves both of POV-Ray's types */
        } else if (k->kw == KW_U_STEPS) {
            u_steps = parse_int(p, "u_steps");
        } else if (k->kw == KW_V_STEPS) {
            v_steps = parse_int(p, "v_steps");
        } else if (k->kw == KW_UV_VECTORS) {
            for (int i = 0; i < 4; i++) {
                accept(p, TK_COMMA);
                parse_value(p); /* texture coordinates: no uv mapping in nullray yet */
            }
        } else {
            unget(p);
            break;
        }
    }
    Vec3 cp[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            accept(p, TK_COMMA);
            cp[i][j] = parse_vector(p);
        }
    /* 2^steps cells each way: at least 8 (smooth triangles follow the patch well at that),
     * at most 64 */
    int nu = 1 << (u_steps < 3 ? 3 : u_steps > 6 ? 6 : u_steps);
    int nv = 1 << (v_steps < 3 ? 3 : v_steps > 6 ? 6 : v_steps);
    Vec3 *pt = tmp_alloc(p, (size_t)(nu + 1) * (nv + 1) * sizeof *pt);
    Vec3 *nm = tmp_alloc(p, (size_t)(nu + 1) * (nv + 1) * sizeof *nm);
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i <= nu; i++)
            patch_at(cp, (double)i / nu, (double)j / nv, &pt[j * (nu + 1) + i],
                     &nm[j * (nu + 1) + i]);
    List tris = {.size = sizeof(Object)};
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            int c[4] = {j * (nu + 1) + i, j * (nu + 1) + i + 1, (j + 1) * (nu + 1) + i + 1,
                        (j + 1) * (nu + 1) + i};
            static const int split[2][3] = {{0, 1, 2}, {0, 2, 3}};
            for (int t = 0; t < 2; t++) {
                const int *s = split[t];
                Vec3 a = pt[c[s[0]]], b = pt[c[s[1]]], d = pt[c[s[2]]];
                if (!(v3_length(v3_cross(v3_sub(b, a), v3_sub(d, a))) > 0))
                    continue; /* a collapsed corner (a patch pinched to a point) */
                Object *tri = list_push(p, &tris, open);
                object_init(tri, OBJECT_TRIANGLE);
                tri->shape.triangle.smooth = true;
                for (int k = 0; k < 3; k++) {
                    tri->shape.triangle.v[k] = pt[c[s[k]]];
                    Vec3 nn = nm[c[s[k]]];
                    /* a pinched edge has no normal of its own: the flat one stands in */
                    tri->shape.triangle.n[k] =
                        v3_length(nn) > 0 ? v3_normalize(nn)
                                          : v3_normalize(v3_cross(v3_sub(d, a), v3_sub(b, a)));
                }
            }
        }
    object_init(o, OBJECT_UNION);
    o->n_children = tris.n;
    o->children = list_keep(p, &tris);
    parse_object_mods(p, o, open, "bicubic_patch");
}
