/* parse_query.c: POV-Ray's questions about an object, asked while parsing: trace(), inside(),
 * min_extent() and max_extent(). The object is the scene's own data (scene.h); its
 * primitives are asked through geometry.h, the same code the renderer uses.
 *
 * An object with parts nullray leaves out (a torus, a text ...) is asked about what it
 * renders, and a warning says so once. Never renders; never allocates image memory. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "geometry.h"
#include "parse_int.h"

/* POV-Ray's extent of an unbounded object (a plane): +-1e10 on every axis. */
#define UNBOUNDED 1e10

/* Whether the object has parts nullray leaves out (a torus, a text ...). */
static bool has_left_out(const Object *o)
{
    if (o->left_out)
        return true;
    for (int i = 0; i < o->n_children; i++)
        if (has_left_out(&o->children[i]))
            return true;
    for (int i = 0; i < o->n_clip; i++)
        if (has_left_out(&o->clip[i]))
            return true;
    return false;
}

/* POV-Ray's bounding box of the object (csg.h's, as POV-Ray computes CSG boxes), within
 * +-1e10. */
static void extent(const Object *o, Vec3 *lo, Vec3 *hi)
{
    if (o->has_pov_box) {
        *lo = o->pov_lo, *hi = o->pov_hi;
    } else if (!object_bounds(o, lo, hi)) {
        *lo = v3(-UNBOUNDED, -UNBOUNDED, -UNBOUNDED);
        *hi = v3(UNBOUNDED, UNBOUNDED, UNBOUNDED);
    }
    *lo = v3(fmax(lo->x, -UNBOUNDED), fmax(lo->y, -UNBOUNDED), fmax(lo->z, -UNBOUNDED));
    *hi = v3(fmin(hi->x, UNBOUNDED), fmin(hi->y, UNBOUNDED), fmin(hi->z, UNBOUNDED));
}

/* The nearest hit on the object (all its CSG rules applied); false when it is missed. */
static bool trace_object(Parser *p, const Object *o, const Ray *ray, Hit *hit)
{
    PrimList l;
    Geometry g;
    if (!prim_list_of_objects(&l, o, 1) || !geometry_build(&g, l.prims, l.n)) {
        prim_list_free(&l);
        perr(p, &p->tok, "out of memory");
    }
    bool found = geometry_intersect(&g, ray, 0, INFINITY, 0, hit); /* trace() sees it all */
    geometry_free(&g);
    prim_list_free(&l);
    return found;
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
    const Object *object = object_argument(p, name);
    Val r = {0};
    if (kw->kw == KW_MIN_EXTENT || kw->kw == KW_MAX_EXTENT) {
        Vec3 lo, hi;
        extent(object, &lo, &hi);
        r = vector(kw->kw == KW_MIN_EXTENT ? lo : hi);
    } else if (kw->kw == KW_INSIDE) {
        expect(p, TK_COMMA, "the object");
        Vec3 pt = parse_vector(p);
        r.dim = 1;
        r.v[0] = object_inside(object, pt);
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
        bool found = trace_object(p, object, &ray, &hit);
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
    if (has_left_out(object))
        feature_warning(p, kw, "queries of left-out parts",
                        "%s of an object with parts nullray leaves out: it sees only the parts "
                        "nullray renders",
                        name);
    return r;
}
