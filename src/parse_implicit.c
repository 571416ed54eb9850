/* parse_implicit.c: POV-Ray's implicit primitives, superellipsoid and blob, read and turned
 * into isosurfaces: their defining field compiled once into a function program (expr.h), so
 * that the isosurface's interval search (shape_isosurface.c) finds their surfaces with the
 * same certainty, and what the scene wrote kept beside it for --dump-scene and --to-pov.
 * Never renders. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "parse_int.h"

/* A component compiles to 54 operations at most (a cylinder): what fits in a program. */
enum { MAX_BLOB_COMPONENTS = PROGRAM_MAX_OPS / 60 };

/* The fine search these primitives get: POV-Ray solves them to machine precision. */
#define IMPLICIT_ACCURACY 1e-6

static void emit(Parser *p, ProgramBuilder *b, const Token *at, OpCode code, int32_t arg)
{
    if (!pb_emit(b, code, arg))
        perr(p, at, "this object's field is too large to compile (%d operations at most)",
             PROGRAM_MAX_OPS);
}

static void emit_const(Parser *p, ProgramBuilder *b, const Token *at, double v)
{
    if (!pb_const(b, v))
        perr(p, at, "out of memory compiling this object's field");
}

static int new_slot(Parser *p, ProgramBuilder *b, const Token *at)
{
    int s = pb_new_slot(b);
    if (s < 0)
        perr(p, at, "this object's field needs too many temporaries");
    return s;
}

static void init_implicit(Object *o)
{
    object_init(o, OBJECT_ISOSURFACE);
    o->shape.iso.accuracy = IMPLICIT_ACCURACY;
    o->shape.iso.max_gradient = 1.1;
    o->shape.iso.max_trace = 1;
    o->shape.iso.open = true; /* the box only bounds the search: the surface closes itself */
}

/* |v|^e of the value on the stack's top. */
static void abs_pow(Parser *p, ProgramBuilder *b, const Token *at, double e)
{
    emit(p, b, at, OP_CALL, BUILTIN_ABS);
    emit_const(p, b, at, e);
    emit(p, b, at, OP_POW, 0);
}

/* superellipsoid -> 'superellipsoid' '{' vector object_mods   (<e, n>: the field
 * (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) - 1, inside where it is negative) */
void parse_superellipsoid(Parser *p, Object *o, const Token *open)
{
    init_implicit(o);
    Token at = *peek(p);
    Val v = parse_value(p);
    if (v.dim < 1)
        perr(p, &at, "a superellipsoid needs <e, n>, found a string");
    double e = v.v[0], n = v.dim >= 2 ? v.v[1] : v.v[0]; /* a float is <f, f>, as in POV-Ray */
    if (!(e > 0) || !(n > 0))
        perr(p, &at, "a superellipsoid's exponents must be positive (found <%.6g, %.6g>)", e, n);
    ProgramBuilder b;
    pb_init(&b, &p->tmp, 3);
    emit(p, &b, &at, OP_LOAD, 0);
    abs_pow(p, &b, &at, 2 / e);
    emit(p, &b, &at, OP_LOAD, 1);
    abs_pow(p, &b, &at, 2 / e);
    emit(p, &b, &at, OP_ADD, 0);
    emit_const(p, &b, &at, e / n);
    emit(p, &b, &at, OP_POW, 0);
    emit(p, &b, &at, OP_LOAD, 2);
    abs_pow(p, &b, &at, 2 / n);
    emit(p, &b, &at, OP_ADD, 0);
    emit_const(p, &b, &at, 1);
    emit(p, &b, &at, OP_SUB, 0);
    o->shape.iso.function = pb_finish(&b, &p->scene->arena);
    if (!o->shape.iso.function)
        perr(p, open, "out of memory");
    o->shape.iso.written = WRITTEN_SUPERELLIPSOID;
    o->shape.iso.e = e;
    o->shape.iso.n = n;
    o->shape.iso.lo = v3(-1, -1, -1);
    o->shape.iso.hi = v3(1, 1, 1);
    parse_object_mods(p, o, open, "superellipsoid");
}

/* Pushes the component's field strength * max(0, 1 - d^2 / r^2)^2 at the point (x, y, z). */
static void component_field(Parser *p, ProgramBuilder *b, const Token *at, const BlobComponent *c)
{
    int mark = pb_slot_mark(b);
    int q[3];
    const Affine *m = &c->xform.inv; /* blob space to the component's */
    for (int i = 0; i < 3; i++) {
        q[i] = new_slot(p, b, at);
        emit_const(p, b, at, m->m[i][3]);
        for (int j = 0; j < 3; j++) {
            emit(p, b, at, OP_LOAD, j);
            emit_const(p, b, at, m->m[i][j]);
            emit(p, b, at, OP_MUL, 0);
            emit(p, b, at, OP_ADD, 0);
        }
        emit(p, b, at, OP_STORE, q[i]);
    }
    const double a[3] = {c->a.x, c->a.y, c->a.z};
    if (c->cylinder) { /* the nearest point of the axis: a + h u, h clamped to [0, L] */
        Vec3 axis = v3_sub(c->b, c->a);
        double len = v3_length(axis);
        Vec3 un = v3_scale(axis, 1 / len);
        const double u[3] = {un.x, un.y, un.z};
        int h = new_slot(p, b, at);
        emit_const(p, b, at, 0);
        for (int i = 0; i < 3; i++) {
            emit(p, b, at, OP_LOAD, q[i]);
            emit_const(p, b, at, a[i]);
            emit(p, b, at, OP_SUB, 0);
            emit_const(p, b, at, u[i]);
            emit(p, b, at, OP_MUL, 0);
            emit(p, b, at, OP_ADD, 0);
        }
        emit_const(p, b, at, 0);
        emit(p, b, at, OP_CALL, BUILTIN_MAX);
        emit_const(p, b, at, len);
        emit(p, b, at, OP_CALL, BUILTIN_MIN);
        emit(p, b, at, OP_STORE, h);
        emit_const(p, b, at, 0);
        for (int i = 0; i < 3; i++) {
            emit(p, b, at, OP_LOAD, q[i]);
            emit_const(p, b, at, a[i]);
            emit(p, b, at, OP_SUB, 0);
            emit(p, b, at, OP_LOAD, h);
            emit_const(p, b, at, u[i]);
            emit(p, b, at, OP_MUL, 0);
            emit(p, b, at, OP_SUB, 0);
            emit(p, b, at, OP_SQR, 0);
            emit(p, b, at, OP_ADD, 0);
        }
    } else {
        emit_const(p, b, at, 0);
        for (int i = 0; i < 3; i++) {
            emit(p, b, at, OP_LOAD, q[i]);
            emit_const(p, b, at, a[i]);
            emit(p, b, at, OP_SUB, 0);
            emit(p, b, at, OP_SQR, 0);
            emit(p, b, at, OP_ADD, 0);
        }
    }
    /* d^2 on the stack: 1 - d^2 / r^2, clamped at 0, squared, times the strength */
    emit_const(p, b, at, -1 / (c->radius * c->radius));
    emit(p, b, at, OP_MUL, 0);
    emit_const(p, b, at, 1);
    emit(p, b, at, OP_ADD, 0);
    emit_const(p, b, at, 0);
    emit(p, b, at, OP_CALL, BUILTIN_MAX);
    emit(p, b, at, OP_SQR, 0);
    emit_const(p, b, at, c->strength);
    emit(p, b, at, OP_MUL, 0);
    pb_slot_release(b, mark);
}

/* The box around a component's reach (its radius about its centre or axis), in the blob's
 * space. */
static void component_box(const BlobComponent *c, Vec3 *lo, Vec3 *hi)
{
    double r = c->radius;
    Vec3 a = v3(fmin(c->a.x, c->cylinder ? c->b.x : c->a.x) - r,
                fmin(c->a.y, c->cylinder ? c->b.y : c->a.y) - r,
                fmin(c->a.z, c->cylinder ? c->b.z : c->a.z) - r);
    Vec3 z = v3(fmax(c->a.x, c->cylinder ? c->b.x : c->a.x) + r,
                fmax(c->a.y, c->cylinder ? c->b.y : c->a.y) + r,
                fmax(c->a.z, c->cylinder ? c->b.z : c->a.z) + r);
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int k = 0; k < 8; k++) {
        Vec3 q = affine_point(&c->xform.fwd,
                              v3(k & 1 ? z.x : a.x, k & 2 ? z.y : a.y, k & 4 ? z.z : a.z));
        *lo = v3(fmin(lo->x, q.x), fmin(lo->y, q.y), fmin(lo->z, q.z));
        *hi = v3(fmax(hi->x, q.x), fmax(hi->y, q.y), fmax(hi->z, q.z));
    }
}

/* blob_component -> ('sphere' '{' vector [','] float [','] ['strength'] float
 *              | 'cylinder' '{' vector [','] vector [','] float [','] ['strength'] float)
 *              {transform | pigment | texture | finish | feature} '}'
 *            | 'component' float [','] float [','] vector */
static void parse_component(Parser *p, BlobComponent *c, const Token *kw)
{
    memset(c, 0, sizeof *c);
    xform_identity(&c->xform);
    if (kw->kw == KW_COMPONENT) { /* POV-Ray 3.1's form: strength, radius, centre */
        c->strength = parse_float(p);
        accept(p, TK_COMMA);
        c->radius = positive(p, "a blob component's radius");
        accept(p, TK_COMMA);
        c->a = parse_vector(p);
        return;
    }
    const char *what = kw->kw == KW_CYLINDER ? "cylinder" : "sphere";
    Token open = open_block(p, what);
    c->cylinder = kw->kw == KW_CYLINDER;
    c->a = parse_vector(p);
    accept(p, TK_COMMA);
    if (c->cylinder) {
        c->b = parse_vector(p);
        accept(p, TK_COMMA);
        if (!(v3_length(v3_sub(c->b, c->a)) > 0))
            perr(p, &open, "a blob cylinder's ends are the same point");
    }
    c->radius = positive(p, "a blob component's radius");
    accept(p, TK_COMMA);
    accept_kw(p, KW_STRENGTH);
    c->strength = parse_float(p);
    for (;;) {
        Affine t, ti;
        Token kt = *next(p);
        if (kt.kind == TK_RBRACE)
            break;
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            xform_apply(&c->xform, &t, &ti);
            continue;
        }
        next(p);
        if (kt.kind == TK_KEYWORD &&
            (kt.kw == KW_PIGMENT || kt.kw == KW_TEXTURE || kt.kw == KW_FINISH)) {
            feature_warning(p, &kt, "blob component textures",
                            "a blob component's own %s is not rendered by nullray: the blob's "
                            "texture is used",
                            lex_keyword_name(kt.kw));
            Pigment scratch_pigment = p->default_texture.pigment;
            Texture scratch_texture = p->default_texture;
            Finish scratch_finish = p->default_texture.finish;
            if (kt.kw == KW_PIGMENT)
                parse_pigment(p, &scratch_pigment);
            else if (kt.kw == KW_TEXTURE)
                parse_texture(p, &scratch_texture);
            else
                parse_finish(p, &scratch_finish);
            continue;
        }
        if (!unknown_item(p, &kt, "a blob component", "ignored"))
            unclosed(p, &open, what);
    }
}

/* blob -> 'blob' '{' {'threshold' float | blob_component | 'sturm' [bool] | 'hierarchy' [bool]}
 *         object_mods */
void parse_blob(Parser *p, Object *o, const Token *open)
{
    init_implicit(o);
    o->shape.iso.written = WRITTEN_BLOB;
    double threshold = 1.0; /* POV-Ray's default */
    List parts = {.size = sizeof(BlobComponent)};
    for (;;) {
        Token kt = *next(p);
        if (kt.kind == TK_KEYWORD && kt.kw == KW_THRESHOLD) {
            threshold = parse_float(p);
            continue;
        }
        if (kt.kind == TK_KEYWORD &&
            (kt.kw == KW_SPHERE || kt.kw == KW_CYLINDER || kt.kw == KW_COMPONENT)) {
            parse_component(p, list_push(p, &parts, &kt), &kt);
            continue;
        }
        if (kt.kind == TK_KEYWORD && (kt.kw == KW_STURM || kt.kw == KW_HIERARCHY)) {
            parse_bool_opt(p); /* solver and bounding choices: nullray's are fixed */
            continue;
        }
        unget(p);
        break;
    }
    if (parts.n == 0)
        perr(p, open, "a blob needs at least one component");
    if (parts.n > MAX_BLOB_COMPONENTS) { /* its field would not compile: read, left out */
        feature_warning(p, open, "blobs of many components",
                        "a blob of %d components is more than nullray renders (%d): it is left "
                        "out",
                        parts.n, MAX_BLOB_COMPONENTS);
        parse_object_mods(p, o, open, "blob");
        object_left_out(o);
        return;
    }
    const BlobComponent *c = list_keep(p, &parts);
    /* the function is minus the fields' sum, the threshold minus the blob's: inside where
     * the fields add up to more than the blob's threshold */
    ProgramBuilder b;
    pb_init(&b, &p->tmp, 3);
    emit_const(p, &b, open, 0);
    Vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int i = 0; i < parts.n; i++) {
        component_field(p, &b, open, &c[i]);
        emit(p, &b, open, OP_SUB, 0);
        if (c[i].strength > 0) {
            Vec3 a, z;
            component_box(&c[i], &a, &z);
            lo = v3(fmin(lo.x, a.x), fmin(lo.y, a.y), fmin(lo.z, a.z));
            hi = v3(fmax(hi.x, z.x), fmax(hi.y, z.y), fmax(hi.z, z.z));
        }
    }
    o->shape.iso.function = pb_finish(&b, &p->scene->arena);
    if (!o->shape.iso.function)
        perr(p, open, "out of memory");
    o->shape.iso.threshold = -threshold;
    o->shape.iso.n_components = parts.n;
    o->shape.iso.components = c;
    if (!(lo.x <= hi.x)) /* no positive component: nothing is inside */
        lo = hi = v3(0, 0, 0);
    o->shape.iso.lo = lo;
    o->shape.iso.hi = hi;
    parse_object_mods(p, o, open, "blob");
}
