/* parse_query.c: POV-Ray's questions about an object, asked while parsing: trace(), inside(),
 * min_extent() and max_extent(). The object is the scene's own data (scene.h); its
 * primitives are asked through geometry.h, the same code the renderer uses.
 *
 * An object with parts nullray leaves out (a torus, a difference ...) is asked about what it
 * renders, and a warning says so once. Never renders; never allocates image memory. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "geometry.h"
#include "parse_int.h"

/* POV-Ray's extent of an unbounded object (a plane): +-1e10 on every axis. */
#define UNBOUNDED 1e10

typedef struct Leaves {
    Prim *prim;
    int n, cap;
    bool left_out; /* a part nullray does not render */
} Leaves;

static void collect(Parser *p, const Object *o, Leaves *l)
{
    if (o->left_out)
        l->left_out = true;
    if (o->kind == OBJECT_UNION) {
        for (int i = 0; i < o->n_children; i++)
            collect(p, &o->children[i], l);
        return;
    }
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 16;
        Prim *grown = tmp_alloc(p, (size_t)cap * sizeof *grown);
        if (l->n)
            memcpy(grown, l->prim, (size_t)l->n * sizeof *grown);
        l->prim = grown;
        l->cap = cap;
    }
    l->prim[l->n++] = (Prim){.object = o, .texture = NULL, .container = -1, .light = -1};
}

/* A cylinder's box in its own space is exact along the axes (the end discs' extent), then
 * goes through the transform corner by corner, as POV-Ray bounds it. */
static void cylinder_box(const Object *o, Vec3 *lo, Vec3 *hi)
{
    Vec3 p = o->shape.cylinder.base, q = o->shape.cylinder.cap;
    Vec3 a = v3_normalize(v3_sub(q, p));
    double r = o->shape.cylinder.radius;
    Vec3 e = v3(r * sqrt(fmax(0, 1 - a.x * a.x)), r * sqrt(fmax(0, 1 - a.y * a.y)),
                r * sqrt(fmax(0, 1 - a.z * a.z)));
    Vec3 b0 = v3(fmin(p.x, q.x) - e.x, fmin(p.y, q.y) - e.y, fmin(p.z, q.z) - e.z);
    Vec3 b1 = v3(fmax(p.x, q.x) + e.x, fmax(p.y, q.y) + e.y, fmax(p.z, q.z) + e.z);
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int c = 0; c < 8; c++) {
        Vec3 w = affine_point(&o->xform.fwd,
                              v3(c & 1 ? b1.x : b0.x, c & 2 ? b1.y : b0.y, c & 4 ? b1.z : b0.z));
        *lo = v3(fmin(lo->x, w.x), fmin(lo->y, w.y), fmin(lo->z, w.z));
        *hi = v3(fmax(hi->x, w.x), fmax(hi->y, w.y), fmax(hi->z, w.z));
    }
}

static void extent(const Leaves *l, Vec3 *lo, Vec3 *hi)
{
    if (l->n == 0) { /* nothing there: POV-Ray's empty box is the origin */
        *lo = *hi = v3(0, 0, 0);
        return;
    }
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int i = 0; i < l->n; i++) {
        Vec3 a, b;
        const Object *o = l->prim[i].object;
        if (o->kind == OBJECT_CYLINDER) {
            cylinder_box(o, &a, &b);
        } else if (!geometry_bounds(&l->prim[i], &a, &b)) {
            a = v3(-UNBOUNDED, -UNBOUNDED, -UNBOUNDED);
            b = v3(UNBOUNDED, UNBOUNDED, UNBOUNDED);
        }
        *lo = v3(fmin(lo->x, a.x), fmin(lo->y, a.y), fmin(lo->z, a.z));
        *hi = v3(fmax(hi->x, b.x), fmax(hi->y, b.y), fmax(hi->z, b.z));
    }
    *lo = v3(fmax(lo->x, -UNBOUNDED), fmax(lo->y, -UNBOUNDED), fmax(lo->z, -UNBOUNDED));
    *hi = v3(fmin(hi->x, UNBOUNDED), fmin(hi->y, UNBOUNDED), fmin(hi->z, UNBOUNDED));
}

static Val vector(Vec3 a)
{
    Val v = {0};
    v.dim = 3;
    v.v[0] = a.x, v.v[1] = a.y, v.v[2] = a.z;
    return v;
}

/* object_ref -> OBJECT_ID | object */
static const Object *object_argument(Parser *p, const char *fname)
{
    Token t = *next(p);
    Symbol *s = lookup(p, &t);
    if (s && s->kind == SYM_OBJECT)
        return s->u.object;
    Object *o = tmp_alloc(p, sizeof *o);
    if (is_object_word(&t)) { /* inline, and not rendered: an empty stand-in */
        object_init(o, OBJECT_UNION);
        o->left_out = true;
        skip_feature(p, &t, NULL, "it is left out of the render");
        return o;
    }
    if (!parse_object(p, o))
        perr(p, &t, "'%s' needs an object, found %s", fname, describe(p, &t));
    return o;
}

/* trace -> 'trace' '(' object_ref ',' expr ',' expr [',' IDENT] ')'
 * inside -> 'inside' '(' object_ref ',' expr ')'
 * extent -> ('min_extent' | 'max_extent') '(' object_ref ')' */
Val parse_object_query(Parser *p, const Token *kw)
{
    const char *name = lex_keyword_name(kw->kw);
    Token open = expect(p, TK_LPAREN, name);
    bool saved_gt = p->no_gt, saved_parens = p->in_parens;
    p->no_gt = false;
    p->in_parens = true;
    Leaves l = {0};
    collect(p, object_argument(p, name), &l);
    Val r = {0};
    if (kw->kw == KW_MIN_EXTENT || kw->kw == KW_MAX_EXTENT) {
        Vec3 lo, hi;
        extent(&l, &lo, &hi);
        r = vector(kw->kw == KW_MIN_EXTENT ? lo : hi);
    } else if (kw->kw == KW_INSIDE) {
        expect(p, TK_COMMA, "the object");
        Vec3 pt = parse_vector(p);
        bool in = false;
        for (int i = 0; i < l.n && !in; i++)
            in = geometry_inside(&l.prim[i], pt);
        r.dim = 1;
        r.v[0] = in;
    } else { /* trace: the nearest hit, or <0, 0, 0> (and a zero normal) for a miss */
        expect(p, TK_COMMA, "the object");
        Vec3 from = parse_vector(p);
        expect(p, TK_COMMA, "the start point");
        Token dt = *peek(p);
        Vec3 dir = parse_vector(p);
        if (!(v3_length(dir) > 0))
            perr(p, &dt, "trace needs a direction that is not zero");
        Ray ray = {from, v3_normalize(dir)};
        Hit hit;
        bool found = geometry_intersect(l.prim, l.n, &ray, 0, INFINITY, &hit);
        r = vector(found ? hit.p : v3(0, 0, 0));
        if (accept(p, TK_COMMA)) {
            Token nt = *next_name(p);
            if (nt.kind != TK_IDENT)
                perr(p, &nt, "an identifier for the normal expected, found %s", describe(p, &nt));
            Symbol *target = nt.binding ? nt.binding : lookup_binding(p, &nt);
            if (!target)
                target = declare(p, 0, token_text(p, &nt));
            target->kind = SYM_VALUE;
            target->u.val = vector(found ? hit.n : v3(0, 0, 0));
        }
    }
    p->no_gt = saved_gt;
    p->in_parens = saved_parens;
    Token *c = next(p);
    if (c->kind != TK_RPAREN)
        perr(p, c, "')' expected (to close '(' of '%s' at line %d), found %s", name, open.line,
             describe(p, c));
    if (l.left_out)
        feature_warning(p, kw, "queries of left-out parts",
                        "%s of an object with parts nullray leaves out: it sees only the parts "
                        "nullray renders",
                        name);
    return r;
}
