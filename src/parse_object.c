/* parse_object.c: transforms and objects (the basic primitives, CSG, object {}, clipped_by),
 * the modifiers every object takes, and the dispatch to parse_shape.c and the others. Never
 * renders; never allocates image memory. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csg.h"
#include "parse_int.h"
/* ---- transforms ---- */

static Affine rotation_axis(int axis, double degrees)
{
    double r = degrees * (M_PI / 180.0), c = cos(r), s = sin(r);
    Affine a = affine_identity();
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    a.m[i][i] = c;
    a.m[i][j] = -s;
    a.m[j][i] = s;
    a.m[j][j] = c;
    return a;
}

/* transform_block -> '{' [TRANSFORM_ID] {transform | 'inverse'} '}'   ('inverse' inverts
 * all of the block) */
void parse_transform_block(Parser *p, Affine *t, Affine *t_inv)
{
    Token open = open_block(p, "transform");
    enter_level(p);
    *t = *t_inv = affine_identity();
    Symbol *s = ident_of_kind(p, SYM_TRANSFORM);
    if (s) {
        *t = s->u.transform[0];
        *t_inv = s->u.transform[1];
    }
    bool inverse = false;
    for (;;) {
        Affine a, ai;
        if (accept(p, TK_RBRACE))
            break;
        if (accept_kw(p, KW_INVERSE)) {
            inverse = !inverse;
            continue;
        }
        if (!parse_transform(p, &a, &ai)) {
            next(p);
            unclosed(p, &open, "transform");
        }
        *t = affine_mul(&a, t);
        *t_inv = affine_mul(t_inv, &ai);
    }
    if (inverse) {
        Affine swap = *t;
        *t = *t_inv;
        *t_inv = swap;
    }
    leave_level(p);
}

/* number_list -> '<' float {[','] float} '>'   (exactly n of them; the commas optional, as
 * POV-Ray reads them: a missing one between two numbers is no error there) */
void parse_number_list(Parser *p, double *out, int n, const char *what)
{
    Token open = expect(p, TK_LT, what);
    bool saved = p->no_gt;
    p->no_gt = true;
    for (int i = 0; i < n; i++) {
        if (i > 0)
            accept(p, TK_COMMA);
        Token *c = peek(p);
        if (c->kind == TK_GT || c->kind == TK_RBRACE || c->kind == TK_EOF)
            perr(p, c, "%s needs %d numbers, found %d then %s", what, n, i, describe(p, c));
        out[i] = parse_float(p);
    }
    p->no_gt = saved;
    Token *c = next(p);
    if (c->kind != TK_GT)
        perr(p, c, "'>' expected (%s takes %d numbers; to close '<' at line %d), found %s", what, n,
             open.line, describe(p, c));
}

/* transform -> 'translate' vector | 'rotate' vector | 'scale' vector
 *            | 'matrix' '<' float {',' float} '>' | 'transform' (TRANSFORM_ID | transform_block)
 *            (the matrix: 12 floats, POV-Ray's row order) */
/* Returns false (and leaves the token) when the current token starts no transform. */
bool parse_transform(Parser *p, Affine *t, Affine *t_inv)
{
    Token *k = next(p);
    if (k->kind != TK_KEYWORD ||
        (k->kw != KW_TRANSLATE && k->kw != KW_ROTATE && k->kw != KW_SCALE && k->kw != KW_MATRIX &&
         k->kw != KW_TRANSFORM)) {
        unget(p);
        return false;
    }
    Token at = *k;
    *t = *t_inv = affine_identity();
    if (at.kw == KW_TRANSFORM) {
        Token *n = next(p);
        Symbol *s = lookup(p, n);
        if (s && s->kind == SYM_TRANSFORM) {
            *t = s->u.transform[0];
            *t_inv = s->u.transform[1];
            return true;
        }
        unget(p);
        parse_transform_block(p, t, t_inv);
        return true;
    }
    switch (at.kw) {
    case KW_TRANSLATE: {
        Vec3 v = parse_vector(p);
        t->m[0][3] = v.x, t->m[1][3] = v.y, t->m[2][3] = v.z;
        t_inv->m[0][3] = -v.x, t_inv->m[1][3] = -v.y, t_inv->m[2][3] = -v.z;
    } break;
    case KW_ROTATE: {
        Vec3 v = parse_vector(p); /* about x, then y, then z */
        Affine rx = rotation_axis(0, v.x), ry = rotation_axis(1, v.y), rz = rotation_axis(2, v.z);
        Affine ryx = affine_mul(&ry, &rx);
        *t = affine_mul(&rz, &ryx);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                t_inv->m[i][j] = t->m[j][i];
    } break;
    case KW_SCALE: {
        Token vt = *peek(p);
        Vec3 v = parse_vector(p);
        double *c[3] = {&v.x, &v.y, &v.z};
        for (int i = 0; i < 3; i++) {
            if (*c[i] == 0.0) {
                pwarn(p, &vt, "scale %c by 0 changed to 1 (as POV-Ray does)", "xyz"[i]);
                *c[i] = 1.0;
            }
            t->m[i][i] = *c[i];
            t_inv->m[i][i] = 1.0 / *c[i];
        }
    } break;
    default: { /* KW_MATRIX */
        double m[12];
        parse_number_list(p, m, 12, "'matrix'");
        /* POV-Ray multiplies row vectors: p' = (x y z 1) * M, rows m0..m3 */
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++)
                t->m[i][j] = m[j * 3 + i];
            t->m[i][3] = m[9 + i];
        }
        if (!affine_inverse(t, t_inv))
            perr(p, &at, "the matrix is singular (it cannot be inverted)");
    } break;
    }
    return true;
}

/* ---- objects ---- */

void object_init(Object *o, ObjectKind kind)
{
    memset(o, 0, sizeof *o);
    o->kind = kind;
    xform_identity(&o->xform);
    o->interior.ior = 1.0;
    o->interior.dispersion = 1.0;
}

/* A deep copy in the scene's arena, so that modifying an instance leaves the declared
 * original alone. */
void copy_object(Parser *p, Object *dst, const Object *src)
{
    *dst = *src;
    if (src->has_texture) /* each object owns its texture while transforms may come */
        dst->texture = keep_dup(p, src->texture, sizeof *src->texture);
    if (src->has_interior && src->interior.n_media)
        dst->interior.media = copy_media_array(p, src->interior.media, src->interior.n_media);
    if (src->n_children) {
        dst->children = keep_alloc(p, (size_t)src->n_children * sizeof *dst->children);
        for (int i = 0; i < src->n_children; i++)
            copy_object(p, &dst->children[i], &src->children[i]);
    }
    if (src->n_clip) {
        dst->clip = keep_alloc(p, (size_t)src->n_clip * sizeof *dst->clip);
        for (int i = 0; i < src->n_clip; i++)
            copy_object(p, &dst->clip[i], &src->clip[i]);
    }
    if (src->n_lights) /* moved with the copy */
        dst->lights = keep_dup(p, src->lights, (size_t)src->n_lights * sizeof *src->lights);
    if (src->n_bound) {
        dst->bound = keep_alloc(p, (size_t)src->n_bound * sizeof *dst->bound);
        for (int i = 0; i < src->n_bound; i++)
            copy_object(p, &dst->bound[i], &src->bound[i]);
    }
}

/* POV-Ray's Recompute_BBox: the box of the transformed box's corners (an unbounded side
 * stays unbounded). */
static void transform_pov_box(Object *o, const Affine *t)
{
    Vec3 a = o->pov_lo, b = o->pov_hi;
    if (fmax(fmax(fabs(a.x), fabs(a.y)),
             fmax(fabs(a.z), fmax(fabs(b.x), fmax(fabs(b.y), fabs(b.z))))) >= 1e10)
        return;
    o->pov_lo = v3(INFINITY, INFINITY, INFINITY);
    o->pov_hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int c = 0; c < 8; c++) {
        Vec3 q = affine_point(t, v3(c & 1 ? b.x : a.x, c & 2 ? b.y : a.y, c & 4 ? b.z : a.z));
        o->pov_lo = v3(fmin(o->pov_lo.x, q.x), fmin(o->pov_lo.y, q.y), fmin(o->pov_lo.z, q.z));
        o->pov_hi = v3(fmax(o->pov_hi.x, q.x), fmax(o->pov_hi.y, q.y), fmax(o->pov_hi.z, q.z));
    }
}

void transform_object(Object *o, const Affine *t, const Affine *ti)
{
    xform_apply(&o->xform, t, ti);
    if (o->has_pov_box)
        transform_pov_box(o, t);
    if (o->has_texture) {
        texture_transform(o->texture, t, ti);
    }
    if (o->has_interior)
        for (int i = 0; i < o->interior.n_media; i++)
            for (int j = 0; j < o->interior.media[i].n_density; j++)
                xform_apply(&o->interior.media[i].density[j].xform, t, ti);
    for (int i = 0; i < o->n_children; i++)
        transform_object(&o->children[i], t, ti);
    for (int i = 0; i < o->n_lights; i++) /* a light in an object has no looks_like */
        light_transform(NULL, &o->lights[i], t, ti);
    for (int i = 0; i < o->n_clip; i++) /* clipping and bounding objects move with it */
        transform_object(&o->clip[i], t, ti);
    for (int i = 0; i < o->n_bound; i++)
        transform_object(&o->bound[i], t, ti);
}

/* CSG members without a texture of their own wear the union's (POV-Ray's rule). */
void fill_texture(Parser *p, Object *o, Texture *tex)
{
    /* done once the top-level object is whole: no transform follows, so members share; the
     * default texture is copied only when some member needs it */
    if (!o->has_texture) {
        if (!tex)
            tex = keep_dup(p, &p->default_texture, sizeof *tex);
        o->has_texture = true;
        o->texture = tex;
    }
    for (int i = 0; i < o->n_children; i++)
        fill_texture(p, &o->children[i], o->texture);
}

/* CSG members that do not say hollow themselves follow the nearest union that does. Done
 * once on the finished top-level object, so `object { U hollow }` reaches U's members. */
void inherit_hollow(Object *o, bool given, bool hollow)
{
    if (o->hollow_set) {
        given = true;
        hollow = o->hollow;
    } else if (given) {
        o->hollow = hollow;
    }
    for (int i = 0; i < o->n_children; i++)
        inherit_hollow(&o->children[i], given, hollow);
}

static void ensure_texture(Parser *p, Object *o)
{
    if (!o->has_texture) {
        o->has_texture = true;
        o->texture = keep_alloc(p, sizeof *o->texture);
        *o->texture = p->default_texture;
    }
}

/* material -> 'material' '{' [MATERIAL_ID] {texture | interior | transform | feature} '}' */
void parse_material(Parser *p, Material *m)
{
    Token open = open_block(p, "material");
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_MATERIAL);
    if (s && s->u.material->has_texture) { /* POV-Ray: the declared one's, on top */
        m->has_texture = true;
        m->texture = s->u.material->texture;
    }
    if (s && s->u.material->has_interior) {
        m->has_interior = true;
        m->interior = s->u.material->interior;
    }
    for (;;) {
        Affine t, ti;
        Token kt = *next(p);
        if (kt.kind == TK_RBRACE)
            break;
        if (kt.kind == TK_KEYWORD && kt.kw == KW_TEXTURE) {
            if (m->has_texture) /* POV-Ray's layers: the new one on top */
                push_texture_layer(p, &m->texture);
            else
                m->texture = p->default_texture;
            m->has_texture = true;
            parse_texture(p, &m->texture);
            continue;
        }
        if (kt.kind == TK_KEYWORD && kt.kw == KW_INTERIOR) {
            if (!m->has_interior)
                m->interior = (Interior){.ior = 1.0, .dispersion = 1.0};
            m->has_interior = true;
            parse_interior(p, &m->interior);
            continue;
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) { /* moves the material, not the object */
            if (m->has_texture)
                texture_transform(&m->texture, &t, &ti);
            continue;
        }
        next(p);
        if (!unknown_item(p, &kt, "a material", "ignored"))
            unclosed(p, &open, "material");
    }
    leave_level(p);
}

/* An object's material: what it has, with the material's texture and interior over it. */
static void object_material(Parser *p, Object *o)
{
    Material m = {.has_texture = o->has_texture, .has_interior = o->has_interior};
    if (o->has_texture)
        m.texture = *o->texture;
    m.interior = o->interior;
    parse_material(p, &m);
    if (m.has_texture) {
        ensure_texture(p, o);
        *o->texture = m.texture;
    }
    o->has_interior = m.has_interior;
    o->interior = m.interior;
}

/* object_list -> '{' {object | OBJECT_ID} '}'   (clipped_by, bounded_by, looks_like) */
Object *parse_object_list(Parser *p, const char *what, int *n)
{
    Token open = open_block(p, what);
    List items = {.size = sizeof(Object)};
    for (;;) {
        Token at = *next(p);
        if (at.kind == TK_RBRACE)
            break;
        Object o;
        if (is_object_word(&at)) {
            skip_feature(p, &at, what, "it is left out");
            continue;
        }
        Symbol *id = at.kind == TK_IDENT ? lookup(p, &at) : NULL;
        if (id && id->kind == SYM_OBJECT) { /* POV-Ray takes a bare object identifier here */
            copy_object(p, &o, id->u.object);
            *(Object *)list_push(p, &items, &at) = o;
            continue;
        }
        if (!parse_object(p, &o)) {
            if (!unknown_item(p, &at, what, "ignored"))
                unclosed(p, &open, what);
            continue;
        }
        *(Object *)list_push(p, &items, &at) = o;
    }
    *n = items.n;
    return list_keep(p, &items);
}

/* clipped_by -> 'clipped_by' (object_list | '{' 'bounded_by' '}')
 * bounded_by -> 'bounded_by' (object_list | '{' 'clipped_by' '}')
 * ({ bounded_by } clips by the bounds, { clipped_by } bounds by the clip, as in POV-Ray) */
static void parse_clip_or_bound(Parser *p, Object *o, bool clip)
{
    const char *what = clip ? "clipped_by" : "bounded_by";
    if (peek(p)->kind == TK_LBRACE && lookahead(p)->kind == TK_KEYWORD &&
        lookahead(p)->kw == (clip ? KW_BOUNDED_BY : KW_CLIPPED_BY)) {
        Token open = open_block(p, what);
        next(p);
        Token *c = next(p);
        if (c->kind != TK_RBRACE)
            unclosed(p, &open, what);
        if (clip) {
            o->clip = o->bound;
            o->n_clip = o->n_bound;
        } else {
            o->bound = o->clip;
            o->n_bound = o->n_clip;
        }
        return;
    }
    int n;
    Object *list = parse_object_list(p, what, &n);
    if (clip) {
        o->clip = list;
        o->n_clip = n;
    } else {
        o->bound = list;
        o->n_bound = n;
    }
}

/* object_mods -> {pigment | finish | normal | texture | interior | material | 'hollow' [bool]
 *                | 'no_shadow' | 'no_image' | 'no_reflection' | 'double_illuminate' | 'open'
 *                | 'inverse' | 'sturm' | 'uv_mapping' | clipped_by | bounded_by
 *                | transform | feature} '}' */
/* POV-Ray's object-level uv_mapping (before any texture) maps the pigments given after it
 * onto the surface's (u, v): the object's transforms then leave them where they are. */
void parse_object_mods(Parser *p, Object *o, const Token *open, const char *what)
{
    bool uv = false;
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD) {
            switch (k->kw) {
            case KW_PIGMENT:
                ensure_texture(p, o);
                parse_pigment(p, &o->texture->pigment);
                o->texture->pigment.uv = o->texture->pigment.uv || uv;
                continue;
            case KW_UV_MAPPING:
                if (o->has_texture)
                    perr(p, &kt, "uv_mapping must come before the texture (POV-Ray's rule)");
                uv = true;
                continue;
            case KW_FINISH:
                ensure_texture(p, o);
                parse_finish(p, &o->texture->finish);
                continue;
            case KW_NORMAL:
                ensure_texture(p, o);
                parse_normal(p, &o->texture->normal);
                continue;
            case KW_TEXTURE:
                if (o->has_texture) /* POV-Ray's layers: the new one on top */
                    push_texture_layer(p, o->texture);
                ensure_texture(p, o);
                parse_texture(p, o->texture);
                o->texture->pigment.uv = o->texture->pigment.uv || uv;
                continue;
            case KW_INTERIOR:
                o->has_interior = true;
                parse_interior(p, &o->interior);
                continue;
            case KW_MATERIAL:
                object_material(p, o);
                continue;
            case KW_HOLLOW:
                o->hollow = parse_bool_opt(p);
                o->hollow_set = true;
                continue;
            case KW_NO_SHADOW:
                o->no_shadow = true;
                continue;
            case KW_NO_IMAGE:
                o->no_image = true;
                continue;
            case KW_NO_REFLECTION:
                o->no_reflection = true;
                continue;
            case KW_DOUBLE_ILLUMINATE:
                o->double_illuminate = true;
                continue;
            case KW_INVERSE:
                o->inverse = !o->inverse;
                continue;
            case KW_STURM:
                if (o->kind == OBJECT_POLY || o->kind == OBJECT_QUADRIC)
                    o->shape.poly.sturm = true;
                else if (o->kind == OBJECT_PRISM)
                    o->shape.sweep.sturm = true;
                else if (o->kind == OBJECT_LATHE || o->kind == OBJECT_SOR)
                    o->shape.revolve.sturm = true;
                else if (o->kind != OBJECT_TORUS)
                    pwarn(p, &kt, "'sturm' has no meaning for a %s (ignored)", what);
                continue;
            case KW_CLIPPED_BY:
            case KW_BOUNDED_BY:
                parse_clip_or_bound(p, o, k->kw == KW_CLIPPED_BY);
                continue;
            case KW_OPEN:
                if (o->kind == OBJECT_ISOSURFACE)
                    o->shape.iso.open = true;
                else if (o->kind == OBJECT_PRISM)
                    o->shape.sweep.open = true;
                else if (o->kind == OBJECT_SOR)
                    o->shape.revolve.open = true;
                else if (o->kind == OBJECT_CYLINDER)
                    o->shape.cylinder.open = true;
                else if (o->kind == OBJECT_CONE)
                    o->shape.cone.open = true;
                else
                    perr(p, &kt,
                         "'open' applies to cylinders, cones, prisms, sors and isosurfaces only, "
                         "not to a %s",
                         what);
                continue;
            default:
                break;
            }
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            transform_object(o, &t, &ti);
            continue;
        }
        next(p);
        char where[64];
        snprintf(where, sizeof where, "a%s %s", strchr("aeiou", what[0]) ? "n" : "", what);
        if (starts_statement(&kt) || !unknown_item(p, &kt, where, "ignored"))
            unclosed(p, open, what);
    }
}

bool parse_object(Parser *p, Object *o);

double positive(Parser *p, const char *what)
{
    Token at = *peek(p);
    double v = parse_float(p);
    if (!(v > 0))
        perr(p, &at, "%s must be positive, found %.6g", what, v);
    return v;
}

/* A radius as POV-Ray uses it: squared, so a negative one draws as its size (a warning says
 * so). */
double radius_of(Parser *p, const char *what)
{
    Token at = *peek(p);
    double r = parse_float(p);
    if (r < 0) {
        pwarn(p, &at, "%s %.6g is negative: it is read as %.6g, as POV-Ray draws it", what, r, -r);
        r = -r;
    }
    return r;
}

/* POV-Ray draws a degenerate object (a zero radius, its two end points the same) as nothing
 * and reads on: so does nullray, with a warning, after its modifiers. */
void left_out_degenerate(Parser *p, Object *o, const Token *open, const char *what, const Token *at,
                         const char *why)
{
    pwarn(p, at, "a degenerate %s (%s): it is left out, as POV-Ray draws nothing of it", what, why);
    parse_object_mods(p, o, open, what);
    object_init(o, OBJECT_UNION);
}

void object_left_out(Object *o)
{
    object_init(o, OBJECT_UNION);
    o->left_out = true;
}

/* sphere -> 'sphere' '{' vector [','] float object_mods */
static void parse_sphere(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_SPHERE);
    o->shape.sphere.center = parse_vector(p);
    accept(p, TK_COMMA); /* optional, as everywhere in POV-Ray's lists */
    Token rt = *peek(p);
    o->shape.sphere.radius = radius_of(p, "the sphere's radius");
    if (!(o->shape.sphere.radius > 0)) {
        left_out_degenerate(p, o, open, "sphere", &rt, "its radius is 0");
        return;
    }
    parse_object_mods(p, o, open, "sphere");
}

/* box -> 'box' '{' vector [','] vector object_mods */
static void parse_box(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_BOX);
    Vec3 a = parse_vector(p);
    accept(p, TK_COMMA);
    Vec3 b = parse_vector(p);
    o->shape.box.lo = v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
    o->shape.box.hi = v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
    parse_object_mods(p, o, open, "box");
}

/* plane -> 'plane' '{' vector [','] float object_mods */
static void parse_plane(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_PLANE);
    Token nt = *peek(p);
    Vec3 n = parse_vector(p);
    accept(p, TK_COMMA);
    double d = parse_float(p);
    double len = v3_length(n);
    if (!(len > 1e-12))
        perr(p, &nt, "the plane's normal must not be zero");
    o->shape.plane.normal = v3_scale(n, 1.0 / len);
    o->shape.plane.offset = d; /* along the unit normal, as POV-Ray 3.7 places it */
    parse_object_mods(p, o, open, "plane");
}

/* cylinder -> 'cylinder' '{' vector [','] vector [','] float ['open'] object_mods */
static void parse_cylinder(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_CYLINDER);
    Token bt = *peek(p);
    o->shape.cylinder.base = parse_vector(p);
    accept(p, TK_COMMA);
    o->shape.cylinder.cap = parse_vector(p);
    accept(p, TK_COMMA);
    Token rt = *peek(p);
    o->shape.cylinder.radius = radius_of(p, "the cylinder's radius");
    if (v3_length(v3_sub(o->shape.cylinder.cap, o->shape.cylinder.base)) < 1e-12) {
        left_out_degenerate(p, o, open, "cylinder", &bt, "its base and cap points are the same");
        return;
    }
    if (!(o->shape.cylinder.radius > 0)) {
        left_out_degenerate(p, o, open, "cylinder", &rt, "its radius is 0");
        return;
    }
    parse_object_mods(p, o, open, "cylinder");
}

/* cone -> 'cone' '{' vector [','] float [','] vector [','] float ['open'] object_mods */
static void parse_cone(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_CONE);
    Token bt = *peek(p);
    o->shape.cone.base = parse_vector(p);
    accept(p, TK_COMMA);
    Token rt = *peek(p);
    o->shape.cone.base_radius = radius_of(p, "the cone's base radius");
    accept(p, TK_COMMA);
    o->shape.cone.cap = parse_vector(p);
    accept(p, TK_COMMA);
    o->shape.cone.cap_radius = radius_of(p, "the cone's cap radius");
    if (v3_length(v3_sub(o->shape.cone.cap, o->shape.cone.base)) < 1e-12) {
        left_out_degenerate(p, o, open, "cone", &bt, "its base and cap points are the same");
        return;
    }
    if (!(o->shape.cone.base_radius + o->shape.cone.cap_radius > 0)) {
        left_out_degenerate(p, o, open, "cone", &rt, "both its radii are 0");
        return;
    }
    parse_object_mods(p, o, open, "cone");
}

/* disc -> 'disc' '{' vector [','] vector [','] float [[','] float] object_mods */
static void parse_disc(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_DISC);
    o->shape.disc.center = parse_vector(p);
    accept(p, TK_COMMA);
    Token nt = *peek(p);
    Vec3 n = parse_vector(p);
    accept(p, TK_COMMA);
    if (!(v3_length(n) > 1e-12))
        perr(p, &nt, "the disc's normal must not be zero");
    o->shape.disc.normal = v3_normalize(n);
    Token rt = *peek(p);
    o->shape.disc.radius = radius_of(p, "the disc's radius");
    if (accept(p, TK_COMMA) || starts_expression(p, lookahead(p)))
        o->shape.disc.hole = radius_of(p, "the disc's hole radius");
    if (!(o->shape.disc.radius > o->shape.disc.hole)) {
        left_out_degenerate(p, o, open, "disc", &rt, "its hole is as wide as it is, or wider");
        return;
    }
    parse_object_mods(p, o, open, "disc");
}

/* triangle -> 'triangle' '{' vector [','] vector [','] vector object_mods
 * smooth_triangle -> 'smooth_triangle' '{' vector [','] vector [','] vector [','] vector
 *                    [','] vector [','] vector object_mods */
static void parse_triangle(Parser *p, Object *o, const Token *open, bool smooth)
{
    object_init(o, OBJECT_TRIANGLE);
    o->shape.triangle.smooth = smooth;
    for (int i = 0; i < 3; i++) {
        if (i)
            accept(p, TK_COMMA);
        o->shape.triangle.v[i] = parse_vector(p);
        if (smooth) { /* each corner, then its normal */
            accept(p, TK_COMMA);
            Vec3 n = parse_vector(p);
            o->shape.triangle.n[i] = v3_length(n) > 0 ? v3_normalize(n) : n;
        }
    }
    const Vec3 *v = o->shape.triangle.v;
    if (!(v3_length(v3_cross(v3_sub(v[1], v[0]), v3_sub(v[2], v[0]))) > 0))
        pwarn(p, open, "a degenerate %s (its corners are on one line): it is never hit",
              smooth ? "smooth_triangle" : "triangle");
    parse_object_mods(p, o, open, smooth ? "smooth_triangle" : "triangle");
}

/* POV-Ray's box for min_extent, within +-1e10 (its CSG::Compute_BBox): the join of the
 * members' boxes, or for an intersection the meet of those not inverted (a difference's
 * first), with axis-aligned planes as half-spaces. */
#define POV_HUGE 1e10

static void pov_box(const Object *o, Vec3 *lo, Vec3 *hi)
{
    if (o->has_pov_box) {
        *lo = o->pov_lo, *hi = o->pov_hi;
    } else if (!object_bounds(o, lo, hi)) {
        *lo = v3(-POV_HUGE, -POV_HUGE, -POV_HUGE);
        *hi = v3(POV_HUGE, POV_HUGE, POV_HUGE);
    }
}

static void set_pov_box(Object *o)
{
    Vec3 lo, hi, a, b;
    bool meet = o->kind == OBJECT_INTERSECTION || o->kind == OBJECT_DIFFERENCE;
    double start = meet ? POV_HUGE : -POV_HUGE;
    lo = v3(-start, -start, -start);
    hi = v3(start, start, start);
    for (int i = 0; i < o->n_children; i++) {
        const Object *c = &o->children[i];
        if (meet && (c->inverse || (o->kind == OBJECT_DIFFERENCE && i > 0)))
            continue;
        if (!(meet && plane_half_space(c, &a, &b)))
            pov_box(c, &a, &b);
        if (meet) {
            lo = v3(fmax(lo.x, a.x), fmax(lo.y, a.y), fmax(lo.z, a.z));
            hi = v3(fmin(hi.x, b.x), fmin(hi.y, b.y), fmin(hi.z, b.z));
        } else {
            lo = v3(fmin(lo.x, a.x), fmin(lo.y, a.y), fmin(lo.z, a.z));
            hi = v3(fmax(hi.x, b.x), fmax(hi.y, b.y), fmax(hi.z, b.z));
        }
    }
    o->pov_lo = v3(fmax(lo.x, -POV_HUGE), fmax(lo.y, -POV_HUGE), fmax(lo.z, -POV_HUGE));
    o->pov_hi = v3(fmin(hi.x, POV_HUGE), fmin(hi.y, POV_HUGE), fmin(hi.z, POV_HUGE));
    /* an empty result is not used (POV-Ray keeps its infinite box) */
    o->has_pov_box = o->n_children > 0 && lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z;
}

/* csg -> ('union' | 'merge' | 'intersection' | 'difference') '{' {object} object_mods */
/* Moves o's lights (and its members', recursively) onto the list. */
static void lights_from(Parser *p, const Token *at, List *lights, Object *o)
{
    for (int i = 0; i < o->n_lights; i++)
        *(Light *)list_push(p, lights, at) = o->lights[i];
    o->n_lights = 0;
    for (int i = 0; i < o->n_children; i++)
        lights_from(p, at, lights, &o->children[i]);
}

static void parse_csg(Parser *p, Object *o, const Token *open, ObjectKind kind, const char *what)
{
    object_init(o, kind);
    List kids = {.size = sizeof(Object)}, lights = {.size = sizeof(Light)};
    int left_out = 0;
    for (;;) {
        Token at = *next(p); /* after directives: an #include may bring the members */
        Object child;
        if (at.kind == TK_KEYWORD && at.kw == KW_LIGHT_SOURCE) { /* POV-Ray: still a light */
            Light *l = list_push(p, &lights, &at);
            parse_light(p, l);
            if (l->looks_like)
                pwarn(p, &at, "a light in a %s keeps no looks_like object (nullray)", what);
            l->looks_like = NULL;
            continue;
        }
        if (is_object_word(&at)) {
            char where[40];
            snprintf(where, sizeof where, "a%s %s", kind == OBJECT_INTERSECTION ? "n" : "", what);
            skip_feature(p, &at, where, "it is left out of the render");
            left_out++;
            continue;
        }
        if (!parse_object(p, &child)) {
            unget(p);
            break;
        }
        *(Object *)list_push(p, &kids, &at) = child;
    }
    for (int i = 0; i < kids.n; i++) /* the members' lights are the CSG's */
        lights_from(p, open, &lights, &((Object *)kids.items)[i]);
    o->n_lights = lights.n;
    o->lights = list_keep(p, &lights);
    if (kids.n == 0 && left_out == 0 && lights.n == 0)
        pwarn(p, open, "empty %s", what);
    else if (kids.n + left_out == 1 && kind != OBJECT_UNION)
        pwarn(p, open, "a %s of one object is that object (POV-Ray wants at least two)", what);
    o->left_out = left_out > 0;
    o->n_children = kids.n;
    o->children = list_keep(p, &kids);
    set_pov_box(o);
    parse_object_mods(p, o, open, what);
}

/* object -> sphere | box | plane | cylinder | cone | disc | triangle | smooth_triangle
 *         | torus | quadric | cubic | quartic | poly | polygon | isosurface | superellipsoid
 *         | blob | prism | text | lathe | sor | height_field | sphere_sweep
 *         | bicubic_patch | ovus | parametric | mesh | mesh2 | csg
 *         | 'object' '{' (OBJECT_ID | object) object_mods */
/* Called with the first token current; false if it starts no object. */
bool starts_object(const Token *t)
{
    if (t->kind != TK_KEYWORD)
        return false;
    switch (t->kw) {
    case KW_SPHERE:
    case KW_BOX:
    case KW_PLANE:
    case KW_CYLINDER:
    case KW_CONE:
    case KW_DISC:
    case KW_TRIANGLE:
    case KW_SMOOTH_TRIANGLE:
    case KW_TORUS:
    case KW_QUADRIC:
    case KW_CUBIC:
    case KW_QUARTIC:
    case KW_POLY:
    case KW_POLYGON:
    case KW_ISOSURFACE:
    case KW_SUPERELLIPSOID:
    case KW_BLOB:
    case KW_PRISM:
    case KW_TEXT:
    case KW_LATHE:
    case KW_SOR:
    case KW_HEIGHT_FIELD:
    case KW_SPHERE_SWEEP:
    case KW_BICUBIC_PATCH:
    case KW_OVUS:
    case KW_PARAMETRIC:
    case KW_MESH:
    case KW_MESH2:
    case KW_UNION:
    case KW_MERGE:
    case KW_INTERSECTION:
    case KW_DIFFERENCE:
    case KW_OBJECT:
        return true;
    default:
        return false;
    }
}

bool parse_object(Parser *p, Object *o)
{
    Token k = p->tok;
    if (!starts_object(&k))
        return false;
    enter_level(p);
    Token open = open_block(p, lex_keyword_name(k.kw));
    switch (k.kw) {
    case KW_SPHERE:
        parse_sphere(p, o, &open);
        break;
    case KW_BOX:
        parse_box(p, o, &open);
        break;
    case KW_PLANE:
        parse_plane(p, o, &open);
        break;
    case KW_CYLINDER:
        parse_cylinder(p, o, &open);
        break;
    case KW_CONE:
        parse_cone(p, o, &open);
        break;
    case KW_DISC:
        parse_disc(p, o, &open);
        break;
    case KW_TRIANGLE:
    case KW_SMOOTH_TRIANGLE:
        parse_triangle(p, o, &open, k.kw == KW_SMOOTH_TRIANGLE);
        break;
    case KW_TORUS:
        parse_torus(p, o, &open);
        break;
    case KW_QUADRIC:
        parse_quadric(p, o, &open);
        break;
    case KW_CUBIC:
    case KW_QUARTIC:
    case KW_POLY:
        parse_poly(p, o, &open, k.kw == KW_CUBIC ? 3 : k.kw == KW_QUARTIC ? 4 : 0);
        break;
    case KW_POLYGON:
        parse_polygon(p, o, &open);
        break;
    case KW_ISOSURFACE:
        parse_isosurface(p, o, &open);
        break;
    case KW_SUPERELLIPSOID:
        parse_superellipsoid(p, o, &open);
        break;
    case KW_BLOB:
        parse_blob(p, o, &open);
        break;
    case KW_PRISM:
        parse_prism(p, o, &open);
        break;
    case KW_TEXT:
        parse_text(p, o, &open);
        break;
    case KW_LATHE:
        parse_lathe(p, o, &open);
        break;
    case KW_SOR:
        parse_sor(p, o, &open);
        break;
    case KW_HEIGHT_FIELD:
        parse_height_field(p, o, &open);
        break;
    case KW_SPHERE_SWEEP:
        parse_sphere_sweep(p, o, &open);
        break;
    case KW_BICUBIC_PATCH:
        parse_bicubic_patch(p, o, &open);
        break;
    case KW_OVUS:
        parse_ovus(p, o, &open);
        break;
    case KW_PARAMETRIC:
        parse_parametric(p, o, &open);
        break;
    case KW_MESH:
        parse_mesh(p, o, &open);
        break;
    case KW_MESH2:
        parse_mesh2(p, o, &open);
        break;
    case KW_UNION:
        parse_csg(p, o, &open, OBJECT_UNION, "union");
        break;
    case KW_MERGE:
        parse_csg(p, o, &open, OBJECT_MERGE, "merge");
        break;
    case KW_INTERSECTION:
        parse_csg(p, o, &open, OBJECT_INTERSECTION, "intersection");
        break;
    case KW_DIFFERENCE:
        parse_csg(p, o, &open, OBJECT_DIFFERENCE, "difference");
        break;
    default: {
        Token *t = next(p);
        Token tt = *t;
        Symbol *s = lookup(p, t);
        if (s && s->kind == SYM_OBJECT) {
            copy_object(p, o, s->u.object);
        } else if (s && s->kind == SYM_OPAQUE) {
            object_init(o, OBJECT_UNION); /* lookup() reported it; an empty union is nothing */
            o->left_out = true;
        } else if (s && s->kind == SYM_LIGHT) { /* POV-Ray: a light, moved by the object */
            object_init(o, OBJECT_UNION);
            o->n_lights = 1;
            o->lights = keep_dup(p, s->u.light, sizeof(Light));
            if (o->lights->looks_like)
                pwarn(p, &tt, "a light in an object keeps no looks_like object (nullray)");
            o->lights->looks_like = NULL;
        } else if (is_object_word(&tt)) {
            object_init(o, OBJECT_UNION);
            o->left_out = true;
            skip_feature(p, &tt, NULL, "it is left out of the render");
        } else if (!parse_object(p, o)) {
            if (tt.kind == TK_IDENT && !s)
                perr(p, &tt, "unknown identifier '%s'", token_text(p, &tt));
            perr(p, &tt, "object identifier or object expected after 'object {', found %s",
                 describe(p, &tt));
        }
        parse_object_mods(p, o, &open, "object");
    } break;
    }
    leave_level(p);
    return true;
}
