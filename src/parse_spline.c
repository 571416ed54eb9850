/* parse_spline.c: POV-Ray's splines, `spline { ... }`, evaluated while parsing: a declared
 * spline S gives S(t), and `function { spline { S } }` is the vector function of t they
 * make. The four kinds POV-Ray 3.7 has, with its rules at the ends:
 *   linear_spline      straight segments; outside the knots, the first or last point;
 *   quadratic_spline   each segment on the parabola through its end and the point before
 *                      it (the first segment: through the next one); 2 points: linear;
 *   natural_spline     the natural cubic (second derivative 0 at both ends);
 *   cubic_spline       Catmull-Rom with tangents averaged from the neighbouring secants;
 *                      it runs from the second point to the next-to-last one, is held at
 *                      those outside, and is the average of 2 points.
 * Knots are kept sorted; a knot given twice takes the later point. Never renders; never
 * allocates image memory. */
#include "config.h"

#include <string.h>

#include "parse_int.h"

enum { MAX_SPLINE_KNOTS = 1 << 16 };

static void insert_knot(Parser *p, Spline *s, const Token *at, double t, const Val *v)
{
    int i = 0;
    while (i < s->n && s->t[i] < t)
        i++;
    if (i < s->n && s->t[i] == t) {
        memcpy(s->v[i], v->v, sizeof s->v[i]);
        return;
    }
    if (s->n == s->cap) {
        if (s->cap >= MAX_SPLINE_KNOTS)
            perr(p, at, "a spline has at most %d points", MAX_SPLINE_KNOTS);
        int cap = s->cap ? 2 * s->cap : 8;
        double *t2 = tmp_alloc(p, (size_t)cap * sizeof *t2);
        double(*v2)[5] = tmp_alloc(p, (size_t)cap * sizeof *v2);
        if (s->n) {
            memcpy(t2, s->t, (size_t)s->n * sizeof *t2);
            memcpy(v2, s->v, (size_t)s->n * sizeof *v2);
        }
        s->t = t2;
        s->v = v2;
        s->cap = cap;
    }
    memmove(&s->t[i + 1], &s->t[i], (size_t)(s->n - i) * sizeof *s->t);
    memmove(&s->v[i + 1], &s->v[i], (size_t)(s->n - i) * sizeof *s->v);
    s->t[i] = t;
    memset(s->v[i], 0, sizeof s->v[i]);
    memcpy(s->v[i], v->v, sizeof s->v[i]);
    s->n++;
    s->second = NULL; /* the natural spline's coefficients are stale */
}

static Spline *copy_spline(Parser *p, const Spline *src)
{
    Spline *s = tmp_alloc(p, sizeof *s);
    *s = *src;
    s->cap = s->n;
    s->t = tmp_alloc(p, (size_t)(s->n ? s->n : 1) * sizeof *s->t);
    s->v = tmp_alloc(p, (size_t)(s->n ? s->n : 1) * sizeof *s->v);
    memcpy(s->t, src->t, (size_t)s->n * sizeof *s->t);
    memcpy(s->v, src->v, (size_t)s->n * sizeof *s->v);
    s->second = NULL;
    return s;
}

static SplineKind spline_kind(Keyword kw)
{
    switch (kw) {
    case KW_LINEAR_SPLINE:
        return SPLINE_LINEAR;
    case KW_QUADRATIC_SPLINE:
        return SPLINE_QUADRATIC;
    case KW_CUBIC_SPLINE:
        return SPLINE_CUBIC;
    case KW_NATURAL_SPLINE:
        return SPLINE_NATURAL;
    default:
        return SPLINE_NONE;
    }
}

SplineKind parse_spline_kind(Parser *p)
{
    Token *t = lookahead(p);
    SplineKind k = t->kind == TK_KEYWORD ? spline_kind(t->kw) : SPLINE_NONE;
    if (k != SPLINE_NONE)
        next(p);
    return k;
}

/* spline -> 'spline' '{' [SPLINE_ID] {spline_kind | float [','] expr [',']} '}'
 * spline_kind -> 'linear_spline' | 'quadratic_spline' | 'cubic_spline' | 'natural_spline' */
Spline *parse_spline(Parser *p)
{
    Token open = open_block(p, "spline");
    enter_level(p);
    Spline *s;
    Symbol *id = ident_of_kind(p, SYM_SPLINE);
    if (id) {
        s = copy_spline(p, id->u.spline);
    } else {
        s = tmp_alloc(p, sizeof *s);
        s->kind = SPLINE_LINEAR;
        s->terms = 1;
    }
    for (;;) {
        Token at = *next(p);
        if (at.kind == TK_RBRACE)
            break;
        SplineKind k = at.kind == TK_KEYWORD ? spline_kind(at.kw) : SPLINE_NONE;
        if (k != SPLINE_NONE) {
            s->kind = k;
            continue;
        }
        if (!starts_expression(p, &at)) {
            if (at.kind == TK_EOF)
                unclosed(p, &open, "spline");
            perr(p, &at,
                 "a point of the spline (a number, then a vector) or '}' expected, found %s",
                 describe(p, &at));
        }
        push_token(p, &at);
        double t = parse_float(p);
        accept(p, TK_COMMA);
        Token vt = *peek(p);
        Val v = parse_value(p);
        if (v.dim == 0)
            perr(p, &vt, "a spline's point is a number or a vector, not a string");
        if (v.dim > s->terms)
            s->terms = v.dim;
        insert_knot(p, s, &at, t, &v);
        accept(p, TK_COMMA);
    }
    if (s->n == 0)
        perr(p, &open, "a spline needs at least one point");
    leave_level(p);
    return s;
}

/* The natural cubic's second derivatives at the knots, per component (0 at both ends). */
static void natural_coefficients(Parser *p, Spline *s)
{
    int n = s->n;
    double(*m)[5] = tmp_alloc(p, (size_t)n * sizeof *m);
    double *h = tmp_alloc(p, (size_t)n * sizeof *h), *b = tmp_alloc(p, (size_t)n * sizeof *b);
    double *diag = tmp_alloc(p, (size_t)n * sizeof *diag);
    double *rhs = tmp_alloc(p, (size_t)n * sizeof *rhs);
    for (int k = 0; k < 5; k++) {
        for (int i = 0; i + 1 < n; i++) {
            h[i] = s->t[i + 1] - s->t[i];
            b[i] = (s->v[i + 1][k] - s->v[i][k]) / h[i];
        }
        /* forward elimination of the tridiagonal system for the interior knots */
        for (int i = 1; i + 1 < n; i++) {
            diag[i] = 2 * (h[i] + h[i - 1]);
            rhs[i] = 6 * (b[i] - b[i - 1]);
            if (i > 1) {
                diag[i] -= h[i - 1] * h[i - 1] / diag[i - 1];
                rhs[i] -= h[i - 1] * rhs[i - 1] / diag[i - 1];
            }
        }
        m[n - 1][k] = 0;
        for (int i = n - 2; i > 0; i--)
            m[i][k] = (rhs[i] - h[i] * m[i + 1][k]) / diag[i];
        m[0][k] = 0;
    }
    s->second = m;
}

/* The first knot at or after t: 0 before the first knot, n at or after the last. */
static int segment_end(const Spline *s, double t)
{
    if (t <= s->t[0])
        return 0;
    if (t >= s->t[s->n - 1])
        return s->n;
    int i = 1;
    while (s->t[i] < t)
        i++;
    return i;
}

static double linear(const Spline *s, int i, int k, double t)
{
    double t1 = s->t[i], t2 = s->t[i + 1];
    return (t - t1) * (s->v[i + 1][k] - s->v[i][k]) / (t2 - t1) + s->v[i][k];
}

/* The parabola through knots i-1, i, i+1, at t (Lagrange's form). */
static double quadratic(const Spline *s, int i, int k, double t)
{
    double t0 = s->t[i - 1], t1 = s->t[i], t2 = s->t[i + 1];
    double v0 = s->v[i - 1][k], v1 = s->v[i][k], v2 = s->v[i + 1][k];
    return v0 * (t - t1) * (t - t2) / ((t0 - t1) * (t0 - t2)) +
           v1 * (t - t0) * (t - t2) / ((t1 - t0) * (t1 - t2)) +
           v2 * (t - t0) * (t - t1) / ((t2 - t0) * (t2 - t1));
}

static double natural(const Spline *s, int i, int k, double t)
{
    double h = s->t[i + 1] - s->t[i], d = t - s->t[i];
    double m0 = s->second[i][k], m1 = s->second[i + 1][k];
    double slope = (s->v[i + 1][k] - s->v[i][k]) / h - h * (m1 + 2 * m0) / 6;
    return s->v[i][k] + d * (slope + d * (m0 / 2 + d * (m1 - m0) / (6 * h)));
}

/* Catmull-Rom on the segment i..i+1, tangents from the neighbouring secants. */
static double catmull_rom(const Spline *s, int i, int k, double t)
{
    double dt = s->t[i + 1] - s->t[i], u = (t - s->t[i]) / dt;
    double s0 = (s->v[i][k] - s->v[i - 1][k]) / (s->t[i] - s->t[i - 1]);
    double s1 = (s->v[i + 1][k] - s->v[i][k]) / dt;
    double s2 = (s->v[i + 2][k] - s->v[i + 1][k]) / (s->t[i + 2] - s->t[i + 1]);
    double d0 = (s0 + s1) / 2 * dt, d1 = (s2 + s1) / 2 * dt;
    double u2 = u * u, u3 = u2 * u;
    return s->v[i][k] * (2 * u3 - 3 * u2 + 1) + s->v[i + 1][k] * (3 * u2 - 2 * u3) +
           d0 * (u3 - 2 * u2 + u) + d1 * (u3 - u2);
}

Val spline_value(Parser *p, Spline *s, double t, SplineKind kind)
{
    Val r = {0};
    r.dim = s->terms;
    if (kind == SPLINE_NONE)
        kind = s->kind;
    int n = s->n, i = segment_end(s, t);
    if (kind == SPLINE_NATURAL && n > 1 && !s->second)
        natural_coefficients(p, s);
    for (int k = 0; k < 5; k++) {
        double v;
        if (n == 1)
            v = s->v[0][k];
        else if (kind == SPLINE_CUBIC)
            v = n == 2       ? (s->v[0][k] + s->v[1][k]) / 2
                : i < 2      ? s->v[1][k]
                : i >= n - 1 ? s->v[n - 2][k]
                             : catmull_rom(s, i - 1, k, t);
        else if (i == 0)
            v = s->v[0][k];
        else if (i >= n)
            v = s->v[n - 1][k];
        else if (kind == SPLINE_LINEAR || (kind == SPLINE_QUADRATIC && n == 2))
            v = linear(s, i - 1, k, t);
        else if (kind == SPLINE_QUADRATIC)
            v = quadratic(s, i > 1 ? i - 1 : i, k, t);
        else
            v = natural(s, i - 1, k, t);
        r.v[k] = v;
    }
    return r;
}
