/* parse_shape.c: the primitives beyond the basic ones, read as POV-Ray reads them: torus,
 * ovus, quadric, cubic, quartic, poly, polygon, isosurface, prism, text, lathe, sor,
 * height_field and parametric (parse_object.c has the basic ones, CSG and the modifiers every
 * object takes). Never renders. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "font.h"
#include "parse_int.h"
#include "picture.h"
#include "shape.h"

/* torus -> 'torus' '{' float [','] float object_mods   (in the xz plane, about y) */
void parse_torus(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_TORUS);
    Token at = *peek(p);
    o->shape.torus.major = radius_of(p, "the torus's major radius");
    accept(p, TK_COMMA);
    o->shape.torus.minor = radius_of(p, "the torus's minor radius");
    if (!(o->shape.torus.minor > 0)) {
        left_out_degenerate(p, o, open, "torus", &at, "its minor radius is 0");
        return;
    }
    if (!(o->shape.torus.major > 0)) { /* its tube closed about the axis: a sphere */
        double r = o->shape.torus.minor;
        object_init(o, OBJECT_SPHERE);
        o->shape.sphere.radius = r;
    }
    parse_object_mods(p, o, open, "torus");
}

/* ovus -> 'ovus' '{' float [','] float object_mods   (POV-Ray's bottom and top radii; a top
 * of twice the bottom or more makes it the top sphere, as POV-Ray substitutes) */
void parse_ovus(Parser *p, Object *o, const Token *open)
{
    Token at = *peek(p);
    double rb = parse_float(p);
    accept(p, TK_COMMA);
    double rt = parse_float(p);
    if (!(rb > 0) || !(rt > 0))
        perr(p, &at, "an ovus needs positive radii (found %.6g and %.6g)", rb, rt);
    if (rt >= 2 * rb) {
        pwarn(p, &at,
              "an ovus whose top radius is twice its bottom one or more is that sphere "
              "(as POV-Ray substitutes it)");
        object_init(o, OBJECT_SPHERE);
        o->shape.sphere.center = v3(0, rb, 0);
        o->shape.sphere.radius = rt;
        parse_object_mods(p, o, open, "ovus");
        return;
    }
    object_init(o, OBJECT_OVUS);
    o->shape.ovus.bottom = rb, o->shape.ovus.top = rt;
    double ring, v, h, bottom_y, top_y;
    if (rb > rt) { /* POV-Ray's Parse_Ovus */
        ring = 2 * rb;
        v = 2 * rt - rb - rt * rt / (2 * rb);
        h = sqrt(rb * rb - v * v);
        bottom_y = -v;
        top_y = (rb - v) * rt / (ring - rt) + rb;
    } else {
        ring = 2 * rt;
        v = -2 * rt + rb + 1.5 * rt * rt / rb;
        h = sqrt(rt * rt - (v - rb) * (v - rb));
        top_y = 2 * rb - v;
        bottom_y = -v * rb / (ring - rb);
    }
    o->shape.ovus.ring = ring, o->shape.ovus.v = v, o->shape.ovus.h = h;
    o->shape.ovus.bottom_y = bottom_y, o->shape.ovus.top_y = top_y;
    parse_object_mods(p, o, open, "ovus");
}

enum { MAX_POLY_ORDER = 7 };

static void init_poly(Parser *p, Object *o, ObjectKind kind, int order, int written)
{
    object_init(o, kind);
    o->shape.poly.order = order;
    o->shape.poly.written = written;
    o->shape.poly.coef = keep_alloc(p, (size_t)shape_poly_terms(order) * sizeof(double));
}

/* quadric -> 'quadric' '{' vector [','] vector [','] vector [','] float object_mods
 * (A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J, the vectors <A, B, C>,
 * <D, E, F>, <G, H, I>) */
void parse_quadric(Parser *p, Object *o, const Token *open)
{
    init_poly(p, o, OBJECT_QUADRIC, 2, 2);
    Vec3 sq = parse_vector(p);
    accept(p, TK_COMMA);
    Vec3 mixed = parse_vector(p);
    accept(p, TK_COMMA);
    Vec3 lin = parse_vector(p);
    accept(p, TK_COMMA);
    double j = parse_float(p);
    /* in poly order: x^2 xy xz x y^2 yz y z^2 z 1 */
    const double c[10] = {sq.x, mixed.x, mixed.y, lin.x, sq.y, mixed.z, lin.y, sq.z, lin.z, j};
    memcpy((double *)o->shape.poly.coef, c, sizeof c);
    parse_object_mods(p, o, open, "quadric");
}

/* cubic -> 'cubic' '{' number_list object_mods        (20 coefficients)
 * quartic -> 'quartic' '{' number_list object_mods    (35 coefficients)
 * poly -> 'poly' '{' int [','] number_list object_mods  (order 2 to 7) */
void parse_poly(Parser *p, Object *o, const Token *open, int written)
{
    int order = written;
    if (written == 0) {
        Token at = *peek(p);
        order = parse_int(p, "the poly's order");
        if (order < 2 || order > 35)
            perr(p, &at, "a poly's order must be 2 to 35, found %d", order);
        accept(p, TK_COMMA);
        if (order > MAX_POLY_ORDER) { /* read, and left out */
            double *skip = tmp_alloc(p, (size_t)shape_poly_terms(order) * sizeof(double));
            parse_number_list(p, skip, shape_poly_terms(order), "the poly");
            feature_warning(p, &at, "poly orders above 7",
                            "a poly of order %d: nullray renders orders 2 to 7; it is left out",
                            order);
            object_left_out(o);
            parse_object_mods(p, o, open, "poly");
            return;
        }
    }
    const char *what = written == 3 ? "the cubic" : written == 4 ? "the quartic" : "the poly";
    init_poly(p, o, OBJECT_POLY, order, written);
    parse_number_list(p, (double *)o->shape.poly.coef, shape_poly_terms(order), what);
    parse_object_mods(p, o, open, what + 4);
}

static Vec3 newell_term(Vec3 a, Vec3 b)
{
    return v3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
}

/* polygon -> 'polygon' '{' int {[','] vector} object_mods
 * (the points, 2-D ones in the xy plane; a point repeating its sub-polygon's first closes
 * it; an open last one is closed) */
void parse_polygon(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_POLYGON);
    Token at = *peek(p);
    int n = parse_int(p, "the number of points");
    if (n < 3)
        perr(p, &at, "a polygon needs at least 3 points, found %d", n);
    if (n > 1000000)
        perr(p, &at, "a polygon of %d points is more than nullray reads (1000000)", n);
    Vec3 *v = keep_alloc(p, (size_t)(n + 1) * sizeof *v);
    int start = 0, m = 0;
    Vec3 newell = {0, 0, 0};
    for (int i = 0; i < n; i++) {
        accept(p, TK_COMMA);
        v[m] = parse_vector(p); /* a 2-D vector arrives with z = 0 */
        bool closes =
            m > start && v3_length(v3_sub(v[m], v[start])) <= 1e-9 * (1 + v3_length(v[start]));
        if (closes)
            v[m] = v[start]; /* exactly the first point, as the hit test compares */
        if (m > start)       /* Newell's normal, robust for any planar loop */
            newell = v3_add(newell, newell_term(v[m - 1], v[m]));
        if (closes)
            start = m + 1;
        m++;
    }
    if (start < m) { /* the last sub-polygon left open: close it, as POV-Ray does */
        pwarn(p, &at, "the polygon is not closed (its last point is not its first): closed");
        newell = v3_add(newell, newell_term(v[m - 1], v[start]));
        v[m++] = v[start];
    }
    o->shape.polygon.v = v;
    o->shape.polygon.n = m;
    if (!(v3_length(newell) > 0))
        perr(p, &at, "the polygon's points are all on one line: it has no plane");
    Vec3 nn = v3_normalize(newell);
    o->shape.polygon.normal = nn;
    o->shape.polygon.axis = fabs(nn.x) >= fabs(nn.y) && fabs(nn.x) >= fabs(nn.z) ? 0
                            : fabs(nn.y) >= fabs(nn.z)                           ? 1
                                                                                 : 2;
    double worst = 0, size = 0;
    for (int i = 0; i < m; i++) {
        worst = fmax(worst, fabs(v3_dot(nn, v3_sub(v[i], v[0]))));
        size = fmax(size, v3_length(v3_sub(v[i], v[0])));
    }
    if (worst > 1e-6 * (1 + size))
        pwarn(p, &at,
              "the polygon's points are not in one plane (off by up to %.3g): it is drawn "
              "in the plane of its first point",
              worst);
    parse_object_mods(p, o, open, "polygon");
}

/* Functions read so that calling what nullray lacks leaves their object out instead of
 * failing (parse_int.h's fn_soft): begin, read them, then end, which says what was missing
 * (NULL: nothing) and where. */
SoftFunctions soft_begin(Parser *p)
{
    SoftFunctions saved = {p->fn_soft, p->fn_missing};
    p->fn_soft = true;
    p->fn_missing = NULL;
    return saved;
}

const char *soft_end(Parser *p, SoftFunctions saved, Token *at)
{
    const char *missing = p->fn_missing;
    if (missing)
        *at = p->fn_missing_at;
    p->fn_soft = saved.soft;
    p->fn_missing = saved.missing;
    return missing;
}

/* contained_by -> 'contained_by' '{' ('box' '{' vector [','] vector '}'
 *                                   | 'sphere' '{' vector [','] float '}') '}' */
static void parse_contained_by(Parser *p, Object *o)
{
    Token open = open_block(p, "contained_by");
    Token k = *next(p);
    if (k.kind != TK_KEYWORD || (k.kw != KW_BOX && k.kw != KW_SPHERE))
        perr(p, &k, "contained_by takes a box or a sphere, found %s", describe(p, &k));
    Token inner = open_block(p, lex_keyword_name(k.kw));
    Vec3 a = parse_vector(p);
    accept(p, TK_COMMA);
    if (k.kw == KW_BOX) {
        Vec3 b = parse_vector(p);
        o->shape.iso.sphere = false;
        o->shape.iso.lo = v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
        o->shape.iso.hi = v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
    } else {
        o->shape.iso.sphere = true;
        o->shape.iso.center = a;
        o->shape.iso.radius = positive(p, "the container's radius");
    }
    if (!accept(p, TK_RBRACE)) {
        next(p);
        unclosed(p, &inner, lex_keyword_name(k.kw));
    }
    if (!accept(p, TK_RBRACE)) {
        next(p);
        unclosed(p, &open, "contained_by");
    }
}

/* A float that should be positive; otherwise POV-Ray's default, with its warning. */
static double positive_or(Parser *p, const Token *at, const char *what, double fallback)
{
    double v = parse_float(p);
    if (v > 0)
        return v;
    pwarn(p, at, "the isosurface's %s is not positive: %g is used", what, fallback);
    return fallback;
}

/* isosurface -> 'isosurface' '{' 'function' '{' expr '}' {iso_item} object_mods
 * iso_item -> contained_by | 'threshold' float | 'accuracy' float | 'max_gradient' float
 *           | 'max_trace' int | 'all_intersections' | 'evaluate' float [','] float [','] float
 *           | 'open' */
void parse_isosurface(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_ISOSURFACE);
    o->shape.iso.lo = v3(-1, -1, -1); /* POV-Ray's defaults */
    o->shape.iso.hi = v3(1, 1, 1);
    o->shape.iso.accuracy = 0.001;
    o->shape.iso.max_gradient = 1.1;
    o->shape.iso.max_trace = 1;
    Token *f = next(p);
    if (f->kind != TK_KEYWORD || f->kw != KW_FUNCTION)
        perr(p, f, "an isosurface starts with its function, found %s", describe(p, f));
    Token missing_at = *f;
    SoftFunctions soft = soft_begin(p);
    o->shape.iso.function = parse_function_pattern(p);
    const char *missing = soft_end(p, soft, &missing_at);
    for (;;) {
        Token kt = *next(p);
        if (kt.kind != TK_KEYWORD) {
            unget(p);
            break;
        }
        switch (kt.kw) {
        case KW_CONTAINED_BY:
            parse_contained_by(p, o);
            continue;
        case KW_THRESHOLD:
            o->shape.iso.threshold = parse_float(p);
            continue;
        case KW_ACCURACY:
            o->shape.iso.accuracy = positive_or(p, &kt, "accuracy", 0.001);
            continue;
        case KW_MAX_GRADIENT:
            o->shape.iso.max_gradient = positive_or(p, &kt, "max_gradient", 1.1);
            continue;
        case KW_MAX_TRACE:
            o->shape.iso.max_trace = parse_int(p, "max_trace");
            if (o->shape.iso.max_trace < 1)
                perr(p, &kt, "max_trace must be at least 1");
            continue;
        case KW_ALL_INTERSECTIONS:
            o->shape.iso.max_trace = 0;
            continue;
        case KW_EVALUATE: /* POV-Ray's adaptive max_gradient: nothing to adapt here */
            parse_float(p);
            accept(p, TK_COMMA);
            parse_float(p);
            accept(p, TK_COMMA);
            parse_float(p);
            continue;
        case KW_OPEN:
            o->shape.iso.open = true;
            continue;
        default:
            unget(p);
            break;
        }
        break;
    }
    parse_object_mods(p, o, open, "isosurface");
    if (missing) { /* read whole, and left out */
        char what[160];
        snprintf(what, sizeof what, "isosurfaces of %s", missing);
        feature_warning(p, &missing_at, what,
                        "an isosurface whose function calls %s is not rendered by nullray: it "
                        "is left out",
                        missing);
        object_left_out(o);
    }
}

/* The points of a prism, lathe or sor: n 2-D vectors. */
static double (*parse_outline_points(Parser *p, int n, const char *what))[2]
{
    double(*pt)[2] = keep_alloc(p, (size_t)(n + 1) * sizeof *pt);
    for (int i = 0; i < n; i++) {
        accept(p, TK_COMMA);
        Token vt = *peek(p);
        Val v = parse_value(p);
        if (v.dim < 2)
            perr(p, &vt, "%s's points are 2-D vectors, found %s", what,
                 v.dim == 1 ? "a float" : "a string");
        pt[i][0] = v.v[0], pt[i][1] = v.v[1];
    }
    accept(p, TK_COMMA);
    return pt;
}

/* Whether the token names a spline kind (linear_spline ...), and which. */
static bool spline_kind(const Token *k, SweepSpline *kind)
{
    if (k->kind != TK_KEYWORD)
        return false;
    switch (k->kw) {
    case KW_LINEAR_SPLINE:
        *kind = SWEEP_LINEAR;
        return true;
    case KW_QUADRATIC_SPLINE:
        *kind = SWEEP_QUADRATIC;
        return true;
    case KW_CUBIC_SPLINE:
        *kind = SWEEP_CUBIC;
        return true;
    case KW_BEZIER_SPLINE:
        *kind = SWEEP_BEZIER;
        return true;
    default:
        return false;
    }
}

/* The number of points of a prism or lathe with this spline: at least least[spline], four a
 * segment for Bezier, at most 1000000. */
static int spline_points(Parser *p, SweepSpline spline, const int least[4], const char *what)
{
    static const char *const names[] = {"linear", "quadratic", "cubic", "Bezier"};
    Token at = *peek(p);
    int n = parse_int(p, "the number of points");
    if (n < least[spline] || n > 1000000)
        perr(p, &at,
             "a %s with %s splines needs at least %d points (and at most 1000000), found %d", what,
             names[spline], least[spline], n);
    if (spline == SWEEP_BEZIER && n % 4 != 0)
        perr(p, &at, "a %s with Bezier splines needs four points per segment, found %d", what, n);
    return n;
}

/* POV-Ray's segment of the spline kind starting at point i (its Compute_Prism and
 * Compute_Lathe): linear i to i+1; quadratic and cubic through i+1 and i+2, i and i+3 their
 * guides; Bezier i to i+3, i+1 and i+2 its handles. */
static Segment2 spline_segment(const double (*pt)[2], int i, SweepSpline spline)
{
    int i1 = i + 1, i2 = i + 2, i3 = i + 3;
    Segment2 g = {{0, 0}, {0, 0}, {0, 0}, {0, 0}};
    for (int k = 0; k < 2; k++) {
        switch (spline) {
        case SWEEP_LINEAR:
            g.c[k] = pt[i1][k] - pt[i][k];
            g.d[k] = pt[i][k];
            break;
        case SWEEP_QUADRATIC:
            g.b[k] = 0.5 * pt[i][k] - pt[i1][k] + 0.5 * pt[i2][k];
            g.c[k] = -0.5 * pt[i][k] + 0.5 * pt[i2][k];
            g.d[k] = pt[i1][k];
            break;
        case SWEEP_CUBIC:
            g.a[k] = -0.5 * pt[i][k] + 1.5 * pt[i1][k] - 1.5 * pt[i2][k] + 0.5 * pt[i3][k];
            g.b[k] = pt[i][k] - 2.5 * pt[i1][k] + 2.0 * pt[i2][k] - 0.5 * pt[i3][k];
            g.c[k] = -0.5 * pt[i][k] + 0.5 * pt[i2][k];
            g.d[k] = pt[i1][k];
            break;
        case SWEEP_BEZIER:
            g.a[k] = pt[i3][k] - 3 * pt[i2][k] + 3 * pt[i1][k] - pt[i][k];
            g.b[k] = 3 * pt[i2][k] - 6 * pt[i1][k] + 3 * pt[i][k];
            g.c[k] = 3 * pt[i1][k] - 3 * pt[i][k];
            g.d[k] = pt[i][k];
            break;
        }
    }
    return g;
}

/* POV-Ray's prism segments from its points (its Compute_Prism): linear from each point to
 * the next; quadratic and cubic through the points after a leading control point; Bezier
 * four points a segment; a sub-outline ends where its first point comes again. Returns the
 * number of segments. */
static int prism_segments(const double (*pt)[2], int n, SweepSpline spline, Segment2 *out)
{
    const double eps = 1e-10; /* POV-Ray's EPSILON */
    int first = spline == SWEEP_QUADRATIC || spline == SWEEP_CUBIC ? 1 : 0, count = 0;
    for (int i = 0; i < n - 1; i++) {
        int i1 = i + 1, i2 = i + 2, i3 = i + 3;
        int last = spline == SWEEP_LINEAR ? i1 : spline == SWEEP_QUADRATIC ? i2 : i3;
        if (last >= n)
            break; /* POV-Ray's "too few points": the closing check keeps this from happening */
        Segment2 g = spline_segment(pt, i, spline);
        out[count++] = g;
        int end = spline == SWEEP_LINEAR ? i1 : i2; /* the point the segment ends on */
        bool closes = spline != SWEEP_BEZIER && fabs(pt[end][0] - pt[first][0]) < eps &&
                      fabs(pt[end][1] - pt[first][1]) < eps;
        if (spline == SWEEP_BEZIER) {
            i += 3;
        } else if (closes) {
            i += spline == SWEEP_LINEAR ? 1 : spline == SWEEP_QUADRATIC ? 2 : 3;
            first = spline == SWEEP_LINEAR ? i + 1 : i + 2;
        }
    }
    return count;
}

/* Whether the outline closes as POV-Ray's parser checks it (Parse_Prism). */
static bool prism_closed(const double (*pt)[2], int n, SweepSpline spline)
{
    const double eps = 1e-10;
    if (spline == SWEEP_BEZIER) {
        int start = 0;
        for (int i = 4; i < n; i += 4)
            if (fabs(pt[i][0] - pt[i - 1][0]) > eps || fabs(pt[i][1] - pt[i - 1][1]) > eps) {
                if (fabs(pt[i - 1][0] - pt[start][0]) > eps ||
                    fabs(pt[i - 1][1] - pt[start][1]) > eps)
                    return false;
                start = i;
            }
        return fabs(pt[n - 1][0] - pt[start][0]) <= eps && fabs(pt[n - 1][1] - pt[start][1]) <= eps;
    }
    int i = spline == SWEEP_LINEAR ? 1 : 2;
    const double *first = spline == SWEEP_LINEAR ? pt[0] : pt[1];
    bool closed = false;
    for (; i < n; i++) {
        closed = false;
        if (fabs(first[0] - pt[i][0]) < eps && fabs(first[1] - pt[i][1]) < eps) {
            i += spline == SWEEP_LINEAR ? 1 : spline == SWEEP_QUADRATIC ? 2 : 3;
            if (i < n)
                first = pt[i];
            closed = true;
        }
    }
    return closed;
}

/* prism -> 'prism' '{' {'linear_sweep' | 'conic_sweep' | 'linear_spline' | 'quadratic_spline'
 *          | 'cubic_spline' | 'bezier_spline'} float [','] float [','] int {[','] vector}
 *          ['open'] object_mods   (the points are (x, z), swept along y) */
void parse_prism(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_PRISM);
    for (;;) {
        Token *k = next(p);
        if (k->kind != TK_KEYWORD)
            break;
        if (k->kw == KW_LINEAR_SWEEP || k->kw == KW_CONIC_SWEEP)
            o->shape.sweep.conic = k->kw == KW_CONIC_SWEEP;
        else if (!spline_kind(k, &o->shape.sweep.spline))
            break;
    }
    unget(p);
    double h1 = parse_float(p);
    accept(p, TK_COMMA);
    double h2 = parse_float(p);
    accept(p, TK_COMMA);
    o->shape.sweep.h1 = fmin(h1, h2);
    o->shape.sweep.h2 = fmax(h1, h2);
    Token at = *peek(p);
    SweepSpline spline = o->shape.sweep.spline;
    static const int least[] = {3, 5, 6, 4};
    int n = spline_points(p, spline, least, "prism");
    double(*pt)[2] = parse_outline_points(p, n, "a prism");
    bool closed = prism_closed((const double(*)[2])pt, n, spline);
    if (!closed && spline == SWEEP_LINEAR) {
        pwarn(p, &at, "the linear prism is not closed: closed (as POV-Ray does)");
        pt[n][0] = pt[0][0], pt[n][1] = pt[0][1];
        n++;
    }
    o->shape.sweep.n_points = n;
    o->shape.sweep.points = &pt[0][0];
    Segment2 *seg = keep_alloc(p, (size_t)n * sizeof *seg);
    o->shape.sweep.n_segments = closed || spline == SWEEP_LINEAR
                                    ? prism_segments((const double(*)[2])pt, n, spline, seg)
                                    : 0;
    o->shape.sweep.segments = seg;
    if (!closed && spline != SWEEP_LINEAR)
        pwarn(p, &at, "the prism is not closed: it is left out (as POV-Ray leaves it out)");
    parse_object_mods(p, o, open, "prism");
}

/* text -> 'text' '{' 'ttf' string [','] string [','] float [','] vector object_mods
 * (the font file, the string, the depth, the offset added after each character) */
void parse_text(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_TEXT);
    Token *k = next(p);
    if (k->kind != TK_KEYWORD || k->kw != KW_TTF)
        perr(p, k, "'ttf' and a font file expected in a text, found %s", describe(p, k));
    Token at = *peek(p);
    const char *font = parse_string_expr(p, "the font file");
    accept(p, TK_COMMA); /* POV-Ray's commas here are optional */
    const char *text = parse_string_expr(p, "the text");
    accept(p, TK_COMMA);
    Token dt = *peek(p);
    double depth = parse_float(p);
    accept(p, TK_COMMA);
    Vec3 offset = parse_vector(p);
    const char *path = find_include(p, font);
    if (!path && !strchr(font, '.')) { /* "cyrvetic": POV-Ray tries the .ttf it means */
        char *with = tmp_alloc(p, strlen(font) + 5);
        sprintf(with, "%s.ttf", font);
        path = find_include(p, with);
    }
    if (!path)
        perr(p, &at,
             "cannot find the font file '%s' (searched beside the scene, the -L folders "
             "and POV-Ray's include folder)",
             font);
    require_disk_file(p, &at, path, "font file");
    TextOutline t;
    const char *err = font_outline(path, text, offset.x, offset.y, &p->scene->arena, &t);
    if (err)
        perr(p, &at, "%s: %s", path, err);
    if (t.missing_glyphs)
        pwarn(p, &at,
              "the font has no glyph for %d of the characters: its empty-box glyph "
              "stands in, as in POV-Ray",
              t.missing_glyphs);
    if (offset.z != 0)
        pwarn(p, &dt, "a text offset's z (%.6g) moves nothing in nullray: the glyphs stay at z 0",
              offset.z);
    if (!(depth > 0)) { /* POV-Ray draws nothing of a text with no depth */
        pwarn(p, &dt, "a text of depth %.6g has no inside: it is left out", depth);
        t.n_segments = t.n_pieces = 0;
    }
    o->shape.sweep.segments = t.segments;
    o->shape.sweep.n_segments = t.n_segments;
    o->shape.sweep.pieces = t.pieces;
    o->shape.sweep.n_pieces = t.n_pieces;
    o->shape.sweep.h1 = 0;
    o->shape.sweep.h2 = fmax(depth, 0);
    o->shape.sweep.font = keep_dup(p, font, strlen(font) + 1);
    o->shape.sweep.string = keep_dup(p, text, strlen(text) + 1);
    o->shape.sweep.offset = offset;
    /* the sweep's space has the outline in x, z and its depth along y: swap y and z */
    Affine swap = affine_identity();
    swap.m[1][1] = swap.m[2][2] = 0;
    swap.m[1][2] = swap.m[2][1] = 1;
    o->xform.fwd = o->xform.inv = swap;
    if (t.n_pieces == 0 && t.n_segments > 0) /* never: every outline is in a piece */
        o->shape.sweep.n_pieces = 0;
    parse_object_mods(p, o, open, "text");
}

/* The exact range of a cubic c0 + c1 s + c2 s^2 + c3 s^3 over s in [0, 1]. */
static void cubic_range(const double c[4], double *lo, double *hi)
{
    double d[3] = {c[1], 2 * c[2], 3 * c[3]}, r[3];
    *lo = fmin(c[0], c[0] + c[1] + c[2] + c[3]);
    *hi = fmax(c[0], c[0] + c[1] + c[2] + c[3]);
    int n = shape_real_roots(d, 2, 0, 1, r);
    for (int i = 0; i < n; i++) {
        double v = ((c[3] * r[i] + c[2]) * r[i] + c[1]) * r[i] + c[0];
        *lo = fmin(*lo, v);
        *hi = fmax(*hi, v);
    }
}

/* lathe -> 'lathe' '{' ['linear_spline' | 'quadratic_spline' | 'cubic_spline'
 *          | 'bezier_spline'] int {[','] vector} object_mods   (points <r, y> about y) */
void parse_lathe(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_LATHE);
    SweepSpline spline = SWEEP_LINEAR;
    if (!spline_kind(next(p), &spline))
        unget(p);
    static const int least[] = {2, 3, 4, 4};
    int n = spline_points(p, spline, least, "lathe");
    double(*pt)[2] = parse_outline_points(p, n, "a lathe");
    int segments = spline == SWEEP_BEZIER ? n / 4 : n - least[spline] + 1;
    Segment2 *seg = keep_alloc(p, (size_t)segments * sizeof *seg);
    double rmax = 0, ymin = INFINITY, ymax = -INFINITY;
    for (int i = 0; i < segments; i++) {
        seg[i] = spline_segment((const double(*)[2])pt, spline == SWEEP_BEZIER ? 4 * i : i, spline);
        double r[4] = {seg[i].d[0], seg[i].c[0], seg[i].b[0], seg[i].a[0]};
        double y[4] = {seg[i].d[1], seg[i].c[1], seg[i].b[1], seg[i].a[1]};
        double lo, hi;
        if (spline == SWEEP_BEZIER) { /* POV-Ray bounds a Bezier segment by its handles */
            const double(*q)[2] = (const double(*)[2])pt + 4 * i;
            lo = fmin(fmin(q[0][0], q[1][0]), fmin(q[2][0], q[3][0]));
            hi = fmax(fmax(q[0][0], q[1][0]), fmax(q[2][0], q[3][0]));
            rmax = fmax(rmax, fmax(fabs(lo), fabs(hi)));
            lo = fmin(fmin(q[0][1], q[1][1]), fmin(q[2][1], q[3][1]));
            hi = fmax(fmax(q[0][1], q[1][1]), fmax(q[2][1], q[3][1]));
        } else { /* the others exactly, as POV-Ray's Compute_Lathe */
            cubic_range(r, &lo, &hi);
            rmax = fmax(rmax, fmax(fabs(lo), fabs(hi)));
            cubic_range(y, &lo, &hi);
        }
        ymin = fmin(ymin, lo), ymax = fmax(ymax, hi);
    }
    o->shape.revolve.segments = seg;
    o->shape.revolve.n_segments = segments;
    o->shape.revolve.spline = spline;
    o->shape.revolve.rmax = rmax;
    o->shape.revolve.ymin = ymin;
    o->shape.revolve.ymax = ymax;
    o->shape.revolve.n_points = n;
    o->shape.revolve.points = &pt[0][0];
    parse_object_mods(p, o, open, "lathe");
}

/* sor -> 'sor' '{' int {[','] vector} ['open'] object_mods   (points <r, y>; the first and
 * last guide the ends) */
void parse_sor(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_SOR);
    Token at = *peek(p);
    int n = parse_int(p, "the number of points");
    if (n < 4 || n > 1000000)
        perr(p, &at, "a sor needs at least 4 points (and at most 1000000), found %d", n);
    double(*pt)[2] = parse_outline_points(p, n, "a sor");
    int segments = n - 3;
    double *e = keep_alloc(p, (size_t)segments * 6 * sizeof *e);
    double rmax = 0;
    for (int i = 0; i < segments; i++) {
        const double *p0 = pt[i], *p1 = pt[i + 1], *p2 = pt[i + 2], *p3 = pt[i + 3];
        if (fabs(p2[1] - p0[1]) < 1e-10 || fabs(p3[1] - p1[1]) < 1e-10)
            perr(p, &at, "the sor's points %d to %d do not climb in y (POV-Ray: incorrect point)",
                 i + 1, i + 4);
        /* r^2 through (y1, r1^2) and (y2, r2^2), its slopes from the neighbours (POV-Ray's) */
        double y1 = p1[1], y2 = p2[1];
        double m[4][5] = {
            {y1 * y1 * y1, y1 * y1, y1, 1, p1[0] * p1[0]},
            {y2 * y2 * y2, y2 * y2, y2, 1, p2[0] * p2[0]},
            {3 * y1 * y1, 2 * y1, 1, 0, 2 * p1[0] * (p2[0] - p0[0]) / (p2[1] - p0[1])},
            {3 * y2 * y2, 2 * y2, 1, 0, 2 * p2[0] * (p3[0] - p1[0]) / (p3[1] - p1[1])}};
        for (int c = 0; c < 4; c++) { /* Gauss-Jordan with partial pivoting */
            int piv = c;
            for (int r = c + 1; r < 4; r++)
                if (fabs(m[r][c]) > fabs(m[piv][c]))
                    piv = r;
            if (!(fabs(m[piv][c]) > 1e-300))
                perr(p, &at, "the sor's points %d and %d are at the same height", i + 2, i + 3);
            for (int k = 0; k < 5; k++) {
                double t = m[c][k];
                m[c][k] = m[piv][k];
                m[piv][k] = t;
            }
            for (int r = 0; r < 4; r++) {
                if (r == c)
                    continue;
                double f = m[r][c] / m[c][c];
                for (int k = c; k < 5; k++)
                    m[r][k] -= f * m[c][k];
            }
        }
        for (int c = 0; c < 4; c++) {
            double v = m[c][4] / m[c][c];
            e[6 * i + c] = fabs(v) < 1e-10 ? 0 : v; /* as POV-Ray rounds them */
        }
        e[6 * i + 4] = fmin(y1, y2);
        e[6 * i + 5] = fmax(y1, y2);
        double rr[4] = {p1[0] * p1[0], p2[0] * p2[0], 0, 0};
        rmax = fmax(rmax, sqrt(fmax(rr[0], rr[1])));
        /* r^2's largest value between the ends: where its slope is 0 */
        double d[3] = {e[6 * i + 2], 2 * e[6 * i + 1], 3 * e[6 * i]}, roots[3];
        int k = shape_real_roots(d, 2, fmin(y1, y2), fmax(y1, y2), roots);
        for (int j = 0; j < k; j++) {
            double w = roots[j];
            double v = ((e[6 * i] * w + e[6 * i + 1]) * w + e[6 * i + 2]) * w + e[6 * i + 3];
            rmax = fmax(rmax, sqrt(fmax(v, 0)));
        }
    }
    o->shape.revolve.sor = e;
    o->shape.revolve.n_segments = segments;
    o->shape.revolve.rmax = rmax;
    o->shape.revolve.ymin = INFINITY, o->shape.revolve.ymax = -INFINITY;
    for (int i = 0; i < segments; i++) {
        o->shape.revolve.ymin = fmin(o->shape.revolve.ymin, e[6 * i + 4]);
        o->shape.revolve.ymax = fmax(o->shape.revolve.ymax, e[6 * i + 5]);
    }
    const double *first = &e[0], *last = &e[6 * (segments - 1)];
    double wb = first[4], wc = last[5];
    o->shape.revolve.base_r2 =
        fmax(0, ((first[0] * wb + first[1]) * wb + first[2]) * wb + first[3]);
    o->shape.revolve.cap_r2 = fmax(0, ((last[0] * wc + last[1]) * wc + last[2]) * wc + last[3]);
    o->shape.revolve.n_points = n;
    o->shape.revolve.points = &pt[0][0];
    parse_object_mods(p, o, open, "sor");
}

/* POV-Ray's smooth height field normals (its smooth_height_field): at each grid point the
 * sum of its four neighbouring triangles' unit normals, each turned upwards, made unit,
 * stored in shorts. */
static float *height_field_normals(Parser *p, const Object *o)
{
    int W = o->shape.hf.w, H = o->shape.hf.h;
    const float *m = o->shape.hf.height;
    float *out = keep_alloc(p, (size_t)W * H * 3 * sizeof *out);
    static const int tri[4][4] = {{1, 0, 0, 1}, {0, 1, -1, 0}, {-1, 0, 0, -1}, {0, -1, 1, 0}};
    for (int z = 0; z < H; z++)
        for (int x = 0; x < W; x++) {
            Vec3 n = {0, 0, 0};
            for (int k = 0; k < 4; k++) {
                int x1 = x + tri[k][0], z1 = z + tri[k][1], x2 = x + tri[k][2], z2 = z + tri[k][3];
                if (x1 < 0 || z1 < 0 || x2 < 0 || z2 < 0 || x1 >= W || z1 >= H || x2 >= W ||
                    z2 >= H)
                    continue;
                Vec3 v0 = v3(x, m[(size_t)z * W + x], z), v1 = v3(x1, m[(size_t)z1 * W + x1], z1),
                     v2 = v3(x2, m[(size_t)z2 * W + x2], z2);
                Vec3 t = v3_cross(v3_sub(v2, v0), v3_sub(v1, v0));
                if (!(v3_length(t) > 0))
                    continue;
                t = v3_normalize(t);
                n = v3_add(n, t.y < 0 ? v3_scale(t, -1) : t);
            }
            n = v3_length(n) > 0 ? v3_normalize(n) : v3(0, 1, 0);
            /* kept as POV-Ray keeps them, in shorts of 32767: in grid units the normal is
             * nearly level, so that rounding shows in its shading, and POV-Ray's is this */
            float *c = &out[3 * ((size_t)z * W + x)];
            c[0] = (float)(short)(32767 * n.x), c[1] = (float)(short)(32767 * n.y),
            c[2] = (float)(short)(32767 * n.z);
        }
    return out;
}

/* height_field -> 'height_field' '{' (picture_kind string
 *                 | 'function' float [','] float '{' expr '}') {'smooth' | 'water_level' float
 *                 | 'hierarchy' [bool]} object_mods
 * picture_kind -> ['png' | 'pgm' | 'ppm' | 'tga' | 'gif' | 'jpeg' | 'tiff' | 'sys' | 'iff'
 *                 | 'pot']
 * (nullray reads PNG, PGM and PPM, named or not; a field from the others is left out, with a
 * warning) */
void parse_height_field(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_HEIGHT_FIELD);
    Token k = *next(p);
    const char *missing = NULL;
    Token missing_at = k;
    if (k.kind == TK_KEYWORD && k.kw == KW_FUNCTION) { /* f(x, y, 0) at each pixel */
        int w = parse_int(p, "the function's width"), h;
        accept(p, TK_COMMA);
        h = parse_int(p, "the function's height");
        if (w < 2 || h < 2 || w > 16384 || h > 16384)
            perr(p, &k, "a height field function needs 2 to 16384 points each way, found %d x %d",
                 w, h);
        SoftFunctions soft = soft_begin(p);
        FuncDef *fd = parse_function_def(p); /* a float function, or a pigment's */
        missing = soft_end(p, soft, &missing_at);
        if (!missing)
            missing = fd->missing;
        if (!missing && !fd->pigment && (!fd->prog || fd->n_params != 3))
            missing = "a function that is not a float or pigment function of x, y, z";
        float *v = keep_alloc(p, (size_t)w * h * sizeof *v);
        for (int z = 0; z < h && !missing; z++)
            for (int x = 0; x < w; x++) {
                /* POV-Ray: a 16-bit picture of f (grey, or a pigment's colour), then row z
                 * from its bottom; each channel truncated to 16 bits, read back as floats */
                double args[3] = {(double)x / (w - 1), (double)(h - 1 - z) / (h - 1), 0};
                float height;
                if (fd->pigment) {
                    Colour c = pigment_colour(fd->pigment, v3(args[0], args[1], args[2]));
                    const double ch[3] = {c.r, c.g, c.b};
                    float q[3];
                    for (int i = 0; i < 3; i++)
                        q[i] = (float)floor((ch[i] > 0 ? (ch[i] < 1 ? ch[i] : 1) : 0) * 65535.0) /
                               65535.0f;
                    height = (0.297f * q[0] + 0.589f * q[1] + 0.114f * q[2]) * 65535.0f;
                } else {
                    double g = program_eval(fd->prog, args);
                    g = g > 0 ? (g < 1 ? g : 1) : 0; /* NaN to 0 too */
                    float q = (float)floor(g * 65535.0);
                    height = (q / 65535.0f) * 65535.0f;
                }
                v[(size_t)z * w + x] = (float)(int)height; /* POV-Ray's HF_VAL truncates */
            }
        o->shape.hf.w = w, o->shape.hf.h = h, o->shape.hf.height = v;
        o->shape.hf.function = fd->pigment ? NULL : fd->prog;
    } else if ((k.kind == TK_KEYWORD && (k.kw == KW_PNG || k.kw == KW_PGM || k.kw == KW_PPM)) ||
               k.kind == TK_STRING || (k.kind == TK_IDENT && lookahead(p)->kind != TK_LBRACE)) {
        if (k.kind != TK_KEYWORD) /* no type given: the file says what it is */
            push_token(p, &k);
        Token at = *peek(p);
        const char *name = parse_string_expr(p, "the picture");
        const char *path = find_picture(p, &at, name);
        int w, h;
        float *rows;
        const char *err = picture_heights(path, &p->scene->arena, &w, &h, &rows);
        if (err && !strcmp(err, PICTURE_UNSUPPORTED) && k.kind != TK_KEYWORD) {
            /* named without a type, in a format nullray lacks: left out, as the typed ones */
            missing = "a picture format nullray does not read (only png, pgm and ppm)";
            missing_at = at;
            w = h = 2;
            rows = keep_alloc(p, 4 * sizeof *rows);
        } else if (err) {
            perr(p, &at, "%s: %s", path, err);
        }
        if (w < 2 || h < 2)
            perr(p, &at, "%s: a height field needs a picture at least 2 x 2, found %d x %d", path,
                 w, h);
        float *v = keep_alloc(p, (size_t)w * h * sizeof *v);
        for (int z = 0; z < h; z++) /* the picture's bottom row is z = 0 */
            memcpy(&v[(size_t)z * w], &rows[(size_t)(h - 1 - z) * w], (size_t)w * sizeof *v);
        o->shape.hf.w = w, o->shape.hf.h = h, o->shape.hf.height = v;
        o->shape.hf.source = keep_dup(p, name, strlen(name) + 1);
    } else if (k.kind == TK_KEYWORD &&
               (k.kw == KW_TGA || k.kw == KW_GIF || k.kw == KW_JPEG || k.kw == KW_TIFF ||
                k.kw == KW_SYS || k.kw == KW_IFF || k.kw == KW_POT)) {
        parse_string_expr(p, "the picture");
        missing = "a picture format nullray does not read (only png, pgm and ppm)";
    } else {
        perr(p, &k, "png, pgm, ppm or function expected in a height_field, found %s",
             describe(p, &k));
    }
    bool smooth = false;
    for (;;) {
        Token *t = next(p);
        if (t->kind == TK_KEYWORD && t->kw == KW_SMOOTH) {
            smooth = true;
        } else if (t->kind == TK_KEYWORD && t->kw == KW_WATER_LEVEL) {
            double level = parse_float(p);
            if (p->version < 2.0)
                level /= 256; /* POV-Ray before 2.0 read it in 0 to 256 */
            o->shape.hf.water = (float)(65536.0 * level);
        } else if (t->kind == TK_KEYWORD && t->kw == KW_HIERARCHY) {
            parse_bool_opt(p); /* a bounding choice: nullray walks the grid */
        } else {
            unget(p);
            break;
        }
    }
    if (!missing) {
        float lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < (size_t)o->shape.hf.w * o->shape.hf.h; i++)
            lo = fminf(lo, o->shape.hf.height[i]), hi = fmaxf(hi, o->shape.hf.height[i]);
        o->shape.hf.min_h = lo, o->shape.hf.max_h = hi;
        if (smooth)
            o->shape.hf.normal = height_field_normals(p, o);
    }
    parse_object_mods(p, o, open, "height_field");
    if (missing) {
        feature_warning(p, &missing_at, "height fields nullray cannot read",
                        "a height field from %s is not rendered by nullray: it is left out",
                        missing);
        object_left_out(o);
    }
}

/* parametric -> 'parametric' '{' 'function' '{' expr '}' 'function' '{' expr '}'
 *               'function' '{' expr '}' vector [','] vector {param_item} object_mods
 * param_item -> contained_by | 'max_gradient' float | 'accuracy' float
 *             | 'precompute' float [','] ['x'] [','] ['y'] [','] ['z']
 * (x, y, z of (u, v), u and v the functions' x and y, over <u0, v0> to <u1, v1>) */
void parse_parametric(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_PARAMETRIC);
    Token missing_at = *open;
    SoftFunctions soft = soft_begin(p);
    for (int k = 0; k < 3; k++) {
        Token *f = next(p);
        if (f->kind != TK_KEYWORD || f->kw != KW_FUNCTION)
            perr(p, f, "a parametric needs three functions, found %s", describe(p, f));
        o->shape.param.f[k] = parse_function_pattern(p);
    }
    const char *missing = soft_end(p, soft, &missing_at);
    Token at = *peek(p);
    Val a = parse_value(p);
    accept(p, TK_COMMA);
    Val b = parse_value(p);
    if (a.dim < 2 || b.dim < 2)
        perr(p, &at, "a parametric's (u, v) range is two 2-D vectors <u0, v0>, <u1, v1>");
    o->shape.param.u0 = fmin(a.v[0], b.v[0]), o->shape.param.u1 = fmax(a.v[0], b.v[0]);
    o->shape.param.v0 = fmin(a.v[1], b.v[1]), o->shape.param.v1 = fmax(a.v[1], b.v[1]);
    o->shape.param.lo = v3(-1, -1, -1); /* POV-Ray's default container */
    o->shape.param.hi = v3(1, 1, 1);
    o->shape.param.accuracy = 0.001;
    o->shape.param.max_gradient = 1;
    for (;;) {
        Token kt = *next(p);
        if (kt.kind == TK_KEYWORD && kt.kw == KW_CONTAINED_BY) {
            Object box;
            object_init(&box, OBJECT_ISOSURFACE);
            parse_contained_by(p, &box);
            if (box.shape.iso.sphere) {
                double r = box.shape.iso.radius;
                o->shape.param.lo = v3_sub(box.shape.iso.center, v3(r, r, r));
                o->shape.param.hi = v3_add(box.shape.iso.center, v3(r, r, r));
            } else {
                o->shape.param.lo = box.shape.iso.lo, o->shape.param.hi = box.shape.iso.hi;
            }
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_MAX_GRADIENT) {
            o->shape.param.max_gradient = parse_float(p);
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_ACCURACY) {
            o->shape.param.accuracy = positive_or(p, &kt, "accuracy", 0.001);
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_PRECOMPUTE) {
            parse_float(p); /* POV-Ray's cache of bounds: nullray bounds each piece afresh */
            for (int i = 0; i < 3; i++) {
                accept(p, TK_COMMA);
                if (!accept_kw(p, KW_X) && !accept_kw(p, KW_Y) && !accept_kw(p, KW_Z))
                    break;
            }
        } else {
            unget(p);
            break;
        }
    }
    parse_object_mods(p, o, open, "parametric");
    if (missing) {
        feature_warning(p, &missing_at, "parametrics of functions nullray lacks",
                        "a parametric whose functions call %s is not rendered by nullray: it is "
                        "left out",
                        missing);
        object_left_out(o);
    }
}
