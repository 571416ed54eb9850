/* parse_texture.c: pigments, finishes and textures, and the default texture they start
 * from. Never renders; never allocates image memory. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "csg.h"
#include "parse_int.h"
#include "picture.h"
/* ---- colour-like things ---- */

/* POV-Ray's defaults (texture.cpp Create_Finish). */
Finish default_finish(void)
{
    Finish f;
    memset(&f, 0, sizeof f);
    f.ambient = (Rgb){0.1, 0.1, 0.1};
    f.diffuse = 0.6;
    f.brilliance = 1;
    f.phong_size = 40;
    f.roughness = 0.05;
    f.reflection.falloff = 1;
    f.reflection.exponent = 1;
    f.refraction = 1;
    return f;
}

Texture default_texture(void)
{
    Texture t;
    memset(&t, 0, sizeof t);
    t.pigment.kind = PIGMENT_SOLID;
    pattern_init(&t.pigment.pattern, PAT_NONE);
    xform_identity(&t.pigment.xform);
    t.finish = default_finish();
    pattern_init(&t.normal.pattern, PAT_NONE);
    t.normal.amount = 0.5;
    t.normal.accuracy = 0.02;
    xform_identity(&t.normal.xform);
    xform_identity(&t.below_xform);
    xform_identity(&t.map_xform);
    return t;
}

Symbol *ident_of_kind(Parser *p, SymKind kind)
{
    Token *t = next(p);
    Symbol *s = lookup(p, t);
    if (s && s->kind == kind)
        return s;
    unget(p);
    return NULL;
}

/* A colour map's entries, for what nullray does with a pattern it does not render: the
 * pigment takes their mean colour. Entries may give one value and colour, or POV-Ray's old
 * form of two values and two colours. */
/* colour_map -> ('color_map' | 'colour_map') '{' [COLOUR_MAP_ID] {map_entry} '}'
 * map_entry -> '[' float [','] [float [',']] colour [[','] colour] ']' */
ColourMap *parse_colour_map(Parser *p, const char *what)
{
    Token open = open_block(p, what);
    ColourMap *m = tmp_alloc(p, sizeof *m);
    Symbol *s = ident_of_kind(p, SYM_COLOUR_MAP);
    if (s)
        *m = *s->u.colour_map;
    List entries = {.size = sizeof(Colour)}, values = {.size = sizeof(double)};
    for (int i = 0; s && i < m->n; i++) {
        *(Colour *)list_push(p, &entries, &open) = m->colour[i];
        *(double *)list_push(p, &values, &open) = m->value[i];
    }
    for (;;) {
        Token t = *next(p);
        if (t.kind == TK_RBRACE)
            break;
        if (t.kind != TK_LBRACKET) {
            if (t.kind == TK_EOF)
                unclosed(p, &open, what);
            perr(p, &t, "'[' (a map entry) or '}' expected in %s, found %s", what, describe(p, &t));
        }
        Token vt = *peek(p);
        double v[2];
        v[0] = v[1] = parse_float(p);
        accept(p, TK_COMMA);
        Val first = parse_value(p);
        accept(p, TK_COMMA);
        Colour c[2];
        int n = 1;
        if (lookahead(p)->kind != TK_RBRACKET) { /* [v1, v2 colour1 colour2] */
            if (first.dim != 1)
                perr(p, &vt, "a colour map entry [v1, v2 colour1 colour2] needs a second value");
            v[1] = first.v[0];
            c[0] = parse_colour(p);
            accept(p, TK_COMMA);
            c[1] = lookahead(p)->kind != TK_RBRACKET ? parse_colour(p) : c[0];
            n = 2;
        } else {
            if (first.dim == 0)
                perr(p, &t, "a colour expected in this map entry, found a string");
            Val col = first;
            Colour k = {0, 0, 0, 0, 0};
            for (int i = 0; i < 5; i++)
                (&k.r)[i] = col.dim == 1 ? col.v[0] : i < col.dim ? col.v[i] : 0.0;
            c[0] = k;
        }
        Token *close = next(p);
        if (close->kind != TK_RBRACKET)
            perr(p, close, "']' expected (to close '[' at line %d), found %s", t.line,
                 describe(p, close));
        /* POV-Ray takes entries out of order as they come (its lookup is a linear search,
         * as nullray's is): woods.inc has such a map */
        for (int i = 0; i < n; i++) {
            *(Colour *)list_push(p, &entries, &t) = c[i];
            *(double *)list_push(p, &values, &t) = v[i];
        }
        if (entries.n > 256)
            perr(p, &t, "a map has at most 256 entries");
    }
    m->n = entries.n;
    m->colour = entries.items;
    m->value = values.items;
    return m;
}

static Colour mean_colour(const ColourMap *m)
{
    Colour c = {0, 0, 0, 0, 0};
    for (int i = 0; i < m->n; i++)
        for (int k = 0; k < 5; k++)
            (&c.r)[k] += (&m->colour[i].r)[k] / m->n;
    return c;
}

/* The kind a pattern keyword names, with POV-Ray's defaults for its values; PAT_NONE when the
 * word is not a pattern nullray renders. */
PatternKind pattern_keyword(Keyword kw)
{
    switch (kw) {
    case KW_CHECKER:
        return PAT_CHECKER;
    case KW_HEXAGON:
        return PAT_HEXAGON;
    case KW_BRICK:
        return PAT_BRICK;
    case KW_GRADIENT:
        return PAT_GRADIENT;
    case KW_BOZO:
    case KW_SPOTTED:
    case KW_BUMPS:
        return PAT_BOZO;
    case KW_DENTS:
        return PAT_DENTS;
    case KW_GRANITE:
        return PAT_GRANITE;
    case KW_WRINKLES:
        return PAT_WRINKLES;
    case KW_MARBLE:
        return PAT_MARBLE;
    case KW_WOOD:
        return PAT_WOOD;
    case KW_AGATE:
        return PAT_AGATE;
    case KW_LEOPARD:
        return PAT_LEOPARD;
    case KW_ONION:
        return PAT_ONION;
    case KW_RADIAL:
        return PAT_RADIAL;
    case KW_SPHERICAL:
        return PAT_SPHERICAL;
    case KW_BOXED:
        return PAT_BOXED;
    case KW_CYLINDRICAL:
        return PAT_CYLINDRICAL;
    case KW_PLANAR:
        return PAT_PLANAR;
    case KW_SPIRAL1:
        return PAT_SPIRAL1;
    case KW_SPIRAL2:
        return PAT_SPIRAL2;
    case KW_RIPPLES:
        return PAT_RIPPLES;
    case KW_WAVES:
        return PAT_WAVES;
    case KW_QUILTED:
        return PAT_QUILTED;
    case KW_CELLS:
        return PAT_CELLS;
    case KW_CRACKLE:
        return PAT_CRACKLE;
    case KW_MANDEL:
        return PAT_MANDEL;
    case KW_FUNCTION:
        return PAT_FUNCTION;
    case KW_PIGMENT_PATTERN:
        return PAT_PIGMENT_PATTERN;
    case KW_OBJECT:
        return PAT_OBJECT;
    case KW_SLOPE:
        return PAT_SLOPE;
    case KW_JULIA:
        return PAT_JULIA;
    case KW_MAGNET:
        return PAT_MAGNET;
    default:
        return PAT_NONE;
    }
}

static void parse_pigment_body(Parser *p, Pigment *pig, const Token *open, TokKind close,
                               const char *what);

/* The object pattern's object, after its '{' (its entries and '}' follow, which the caller
 * reads: colours, pigments or textures by where the pattern stands). */
/* object_pattern -> 'object' '{' (OBJECT_ID | object) list_entries '}' */
static void parse_pattern_object(Parser *p, Pattern *pat)
{
    Object *o = keep_alloc(p, sizeof *o);
    Token at = *next(p);
    Symbol *id = at.kind == TK_IDENT ? lookup(p, &at) : NULL;
    if (id && id->kind == SYM_OBJECT)
        copy_object(p, o, id->u.object);
    else if (!parse_object(p, o))
        perr(p, &at, "an object expected in the object pattern, found %s", describe(p, &at));
    pat->host = object_pattern_value;
    pat->host_ctx = o;
}

/* A slope or altitude range: [','] [lo [','] [hi]], hi - lo kept as the range (a zero range, or
 * lo equal to hi, maps nothing: POV-Ray warns and ignores it). */
static void parse_slope_range(Parser *p, double *lo, double *range)
{
    Token at = *peek(p);
    accept(p, TK_COMMA);
    *lo = starts_expression(p, peek(p)) ? parse_float(p) : 0;
    accept(p, TK_COMMA);
    double hi = starts_expression(p, peek(p)) ? parse_float(p) : 0;
    *range = hi - *lo;
    if (hi != 0 && hi == *lo) {
        pwarn(p, &at, "a slope or altitude range of zero width is ignored, as in POV-Ray");
        *lo = *range = 0;
    }
}

/* slope_pattern -> 'slope' (vector | '{' ['point_at'] vector slope_range
 *                  ['altitude' vector slope_range] '}')
 * slope_range -> [','] [float] [','] [float] */
static void parse_slope(Parser *p, const Token *at, Slope *sl)
{
    *sl = (Slope){.weight = 1};
    Vec3 altitude = v3(0, 0, 0);
    if (peek(p)->kind == TK_LBRACE) {
        Token open = open_block(p, "slope");
        sl->point_at = accept_kw(p, KW_POINT_AT);
        sl->direction = parse_vector(p);
        parse_slope_range(p, &sl->lo, &sl->range);
        if (accept_kw(p, KW_ALTITUDE)) {
            if (sl->point_at)
                perr(p, at, "a slope with point_at takes no altitude (POV-Ray's rule)");
            altitude = parse_vector(p);
            parse_slope_range(p, &sl->alt_lo, &sl->alt_range);
        }
        expect_close(p, TK_RBRACE, &open);
    } else {
        sl->direction = parse_vector(p);
    }
    if (sl->point_at)
        return;
    double ls = v3_length(sl->direction), la = v3_length(altitude);
    if (ls + la == 0)
        perr(p, at, "a slope needs a direction or an altitude that is not zero");
    if (ls > 0)
        sl->direction = v3_scale(sl->direction, 1 / ls);
    if (la > 0)
        sl->altitude = v3_scale(altitude, 1 / la);
    sl->weight = ls / (ls + la);
}

/* A fractal's constant: <re, im> (a float: both). */
static void parse_fractal_c(Parser *p, const Token *at, Fractal *f)
{
    Val c = parse_value(p);
    if (c.str || c.dim < 1 || c.dim > 2)
        perr(p, at, "a fractal's constant is <re, im>");
    f->cr = c.v[0];
    f->ci = c.dim > 1 ? c.v[1] : c.v[0];
    accept(p, TK_COMMA);
}

/* The fractal's arguments, after its first word. */
/* fractal -> 'mandel' int | 'julia' vector [','] int
 *          | 'magnet' int ('mandel' | 'julia' vector [',']) int */
static void parse_fractal(Parser *p, const Token *at, PatternKind kind, Fractal *f)
{
    if (kind == PAT_JULIA)
        parse_fractal_c(p, at, f);
    if (kind == PAT_MAGNET) {
        f->magnet = parse_int(p, "magnet");
        if (f->magnet != 1 && f->magnet != 2)
            perr(p, at, "magnet is 1 or 2");
        if (accept_kw(p, KW_JULIA)) {
            f->julia = true;
            parse_fractal_c(p, at, f);
        } else if (!accept_kw(p, KW_MANDEL)) {
            perr(p, peek(p), "magnet's 'mandel' or 'julia' expected, found %s",
                 describe(p, peek(p)));
        }
    }
    Token it = *peek(p);
    double n = parse_float(p);
    if (!(n >= 1 && n <= 1e6))
        perr(p, &it, "a fractal needs 1 to 10^6 iterations");
    f->iterations = (int)n;
}

/* pattern -> 'checker' | 'hexagon' | 'brick' | 'gradient' vector | 'bozo' | 'spotted' | 'bumps'
 *   | 'dents' | 'granite' | 'wrinkles' | 'marble' | 'wood' | 'agate' | 'leopard' | 'onion'
 *   | 'radial' | 'spherical' | 'boxed' | 'cylindrical' | 'planar' | 'spiral1' float
 *   | 'spiral2' float | 'ripples' | 'waves' | 'quilted' | 'cells' | 'crackle'
 *   | fractal | 'function' '{' expr '}' | 'pigment_pattern' '{' pigment_body '}'
 *   | object_pattern | slope_pattern */
/* (a pattern keyword's own arguments, after the keyword) */
void parse_pattern_arguments(Parser *p, const Token *at, Pattern *pat, PatternKind kind)
{
    Pattern fresh;
    pattern_init(&fresh, kind);
    /* the modifiers already given stay; the kind's own values start at POV-Ray's defaults */
    pat->kind = kind;
    pat->vector = fresh.vector;
    pat->a = fresh.a;
    pat->b = fresh.b;
    pat->form = fresh.form;
    pat->solid = false;
    pat->fractal = fresh.fractal;
    switch (kind) {
    case PAT_GRADIENT:
        pat->vector = parse_vector(p);
        if (v3_length(pat->vector) == 0)
            perr(p, at, "gradient vector must not be zero");
        pat->vector = v3_normalize(pat->vector); /* POV-Ray's: only the direction counts */
        break;
    case PAT_SPIRAL1:
    case PAT_SPIRAL2:
        pat->a = parse_float(p);
        break;
    case PAT_MANDEL:
    case PAT_JULIA:
    case PAT_MAGNET:
        parse_fractal(p, at, kind, &pat->fractal);
        break;
    case PAT_FUNCTION: {
        /* a function calling what nullray lacks (a colour function's components) leaves the
         * pattern out, with a warning, as objects are */
        SoftFunctions soft = soft_begin(p);
        pat->function = parse_function_pattern(p);
        Token missing_at;
        const char *missing = soft_end(p, soft, &missing_at);
        if (missing) {
            feature_warning(p, &missing_at, missing,
                            "a function pattern calling %s is not rendered by nullray: the "
                            "pattern is left out",
                            missing);
            pat->kind = PAT_NONE;
            pat->function = NULL;
        }
    } break;
    case PAT_PIGMENT_PATTERN: { /* the pigment lives in this pattern's space */
        Token open = open_block(p, "pigment_pattern");
        Pigment *inner = keep_alloc(p, sizeof *inner);
        *inner = default_texture().pigment;
        parse_pigment_body(p, inner, &open, TK_RBRACE, "pigment_pattern");
        pat->host = pigment_grey_value;
        pat->host_ctx = inner;
    } break;
    case PAT_OBJECT:
        open_block(p, "object");
        parse_pattern_object(p, pat);
        break;
    case PAT_SLOPE:
        parse_slope(p, at, &pat->slope);
        break;
    default:
        break;
    }
}

/* The unit orientation of a mapping warp. */
static Vec3 warp_orientation(Parser *p, const Token *at)
{
    Vec3 v = parse_vector(p);
    if (v3_length(v) == 0)
        perr(p, at, "orientation must not be zero");
    return v3_normalize(v);
}

/* 'repeat' vector {'offset' vector | 'flip' vector} (after 'repeat') */
static void parse_repeat_warp(Parser *p, const Token *at, Warp *w)
{
    Vec3 v = parse_vector(p);
    double c[3] = {v.x, v.y, v.z};
    w->axis = -1;
    for (int k = 0; k < 3; k++)
        if (c[k] != 0) {
            if (w->axis >= 0)
                perr(p, at, "repeat along one axis only (two components given)");
            w->axis = k;
        }
    if (w->axis < 0)
        perr(p, at, "repeat needs an axis (its vector is zero)");
    w->width = c[w->axis];
    for (;;) {
        if (accept_kw(p, KW_OFFSET)) {
            w->offset = parse_vector(p);
        } else if (accept_kw(p, KW_FLIP)) { /* any non-zero component mirrors that axis */
            Vec3 f = parse_vector(p);
            w->flip = v3(f.x != 0 ? -1 : 1, f.y != 0 ? -1 : 1, f.z != 0 ? -1 : 1);
        } else {
            return;
        }
    }
}

/* warp -> 'warp' '{' ('turbulence' vector {'octaves' int | 'omega' float | 'lambda' float}
 *         | 'repeat' vector {'offset' vector | 'flip' vector} | 'planar' [vector ',' float]
 *         | ('cylindrical' | 'spherical' | 'toroidal') {'orientation' vector
 *           | 'dist_exp' float | 'major_radius' float}
 *         | feature) '}' */
static void parse_warp(Parser *p, Pattern *pat, Xform *xf)
{
    Token open = open_block(p, "warp");
    Warp w = {.kind = WARP_TURBULENCE,
              .before = xf->inv,
              .octaves = 6,
              .omega = 0.5,
              .lambda = 2,
              .flip = v3(1, 1, 1),
              .orientation = v3(0, 0, 1),
              .major_radius = 1};
    bool given = false, foreign = false; /* foreign: a warp nullray lacks holds the block */
    for (;;) {
        Token kt = *next(p);
        if (kt.kind == TK_RBRACE)
            break;
        if (foreign) { /* its own items, warned with it (black_hole's repeat is its own) */
            if (kt.kind == TK_EOF || starts_statement(&kt))
                unclosed(p, &open, "warp");
            skip_arguments(p, &kt);
            continue;
        }
        bool mapping =
            w.kind == WARP_CYLINDRICAL || w.kind == WARP_SPHERICAL || w.kind == WARP_TOROIDAL;
        if (kt.kind == TK_KEYWORD && kt.kw == KW_TURBULENCE && !given) {
            w.turbulence = parse_vector(p);
            given = true;
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_OCTAVES && w.kind == WARP_TURBULENCE) {
            w.octaves = parse_int(p, "octaves");
            if (w.octaves < 1 || w.octaves > 10)
                perr(p, &kt, "octaves must be 1 to 10");
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_OMEGA && w.kind == WARP_TURBULENCE) {
            w.omega = parse_float(p);
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_LAMBDA && w.kind == WARP_TURBULENCE) {
            w.lambda = parse_float(p);
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_REPEAT && !given) {
            w.kind = WARP_REPEAT;
            parse_repeat_warp(p, &kt, &w);
            given = true;
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_PLANAR && !given) {
            w.kind = WARP_PLANAR;
            if (starts_expression(p, peek(p))) {
                w.orientation = warp_orientation(p, &kt);
                expect(p, TK_COMMA, "the planar warp's orientation");
                w.plane_offset = parse_float(p);
            }
            given = true;
        } else if (kt.kind == TK_KEYWORD && !given &&
                   (kt.kw == KW_CYLINDRICAL || kt.kw == KW_SPHERICAL || kt.kw == KW_TOROIDAL)) {
            w.kind = kt.kw == KW_CYLINDRICAL ? WARP_CYLINDRICAL
                     : kt.kw == KW_SPHERICAL ? WARP_SPHERICAL
                                             : WARP_TOROIDAL;
            given = true;
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_ORIENTATION && mapping) {
            w.orientation = warp_orientation(p, &kt);
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_DIST_EXP && mapping) {
            w.dist_exp = parse_float(p);
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_MAJOR_RADIUS && w.kind == WARP_TOROIDAL) {
            w.major_radius = parse_float(p);
        } else {
            foreign = !given;
            if (!unknown_item(p, &kt, "a warp", "the warp does nothing"))
                unclosed(p, &open, "warp");
        }
    }
    if (!given || foreign)
        return;
    Warp *list = tmp_alloc(p, sizeof(Warp) * (size_t)(pat->n_warps + 1));
    for (int i = 0; i < pat->n_warps; i++)
        list[i] = pat->warps[i];
    list[pat->n_warps] = w;
    pat->warps = keep_dup(p, list, sizeof(Warp) * (size_t)(pat->n_warps + 1));
    pat->n_warps++;
    xform_identity(xf); /* what follows is written after the warp */
}

/* pattern_mod -> 'turbulence' vector | 'octaves' int | 'omega' float | 'lambda' float
 *   | 'frequency' float | 'phase' float | 'ramp_wave' | 'sine_wave' | 'triangle_wave'
 *   | 'scallop_wave' | 'cubic_wave' | 'poly_wave' [float] | warp | 'noise_generator' int
 *   | 'agate_turb' float | 'brick_size' vector | 'mortar' float | 'control0' float
 *   | 'control1' float | 'metric' float | 'form' vector | 'offset' float | 'solid'
 *   | 'exponent' int | ('interior' | 'exterior') int [','] float (* fractals *) */
/* (the keyword k already read); false when k is none of these. */
bool parse_pattern_mod(Parser *p, const Token *k, Pattern *pat, Xform *xf)
{
    if (k->kind != TK_KEYWORD)
        return false;
    bool fractal = pat->kind == PAT_MANDEL || pat->kind == PAT_JULIA || pat->kind == PAT_MAGNET;
    Fractal *f = &pat->fractal;
    switch (k->kw) {
    case KW_EXPONENT:
        if (!fractal || pat->kind == PAT_MAGNET)
            return false;
        f->exponent = parse_int(p, "exponent");
        if (f->exponent < 2 || f->exponent > 33) {
            pwarn(p, k, "a fractal's exponent is 2 to 33: 2 is used, as in POV-Ray");
            f->exponent = 2;
        }
        return true;
    case KW_INTERIOR:
    case KW_EXTERIOR: {
        if (!fractal)
            return false;
        bool in = k->kw == KW_INTERIOR;
        int type = parse_int(p, in ? "interior" : "exterior");
        if (type < 0 || type > (in ? 6 : 8))
            perr(p, k, "a fractal's %s type is 0 to %d", in ? "interior" : "exterior", in ? 6 : 8);
        accept(p, TK_COMMA);
        double factor = parse_float(p);
        if (in)
            f->interior_type = type, f->ifactor = factor;
        else
            f->exterior_type = type, f->efactor = factor;
        return true;
    }
    case KW_TURBULENCE:
        pat->turbulence = parse_vector(p);
        return true;
    case KW_OCTAVES:
        pat->octaves = parse_int(p, "octaves");
        if (pat->octaves < 1 || pat->octaves > 10)
            perr(p, k, "octaves must be 1 to 10");
        return true;
    case KW_OMEGA:
        pat->omega = parse_float(p);
        return true;
    case KW_LAMBDA:
        pat->lambda = parse_float(p);
        return true;
    case KW_FREQUENCY:
        pat->frequency = parse_float(p);
        return true;
    case KW_PHASE:
        pat->phase = parse_float(p);
        return true;
    case KW_RAMP_WAVE:
    case KW_SINE_WAVE:
    case KW_TRIANGLE_WAVE:
    case KW_SCALLOP_WAVE:
    case KW_CUBIC_WAVE:
    case KW_POLY_WAVE:
        pat->wave = k->kw == KW_RAMP_WAVE       ? WAVE_RAMP
                    : k->kw == KW_SINE_WAVE     ? WAVE_SINE
                    : k->kw == KW_TRIANGLE_WAVE ? WAVE_TRIANGLE
                    : k->kw == KW_SCALLOP_WAVE  ? WAVE_SCALLOP
                    : k->kw == KW_CUBIC_WAVE    ? WAVE_CUBIC
                                                : WAVE_POLY;
        pat->wave_given = true;
        pat->wave_exponent = 1;
        if (k->kw == KW_POLY_WAVE && starts_expression(p, peek(p)))
            pat->wave_exponent = parse_float(p);
        return true;
    case KW_WARP:
        parse_warp(p, pat, xf);
        return true;
    case KW_NOISE_GENERATOR: {
        int g = parse_int(p, "noise_generator");
        if (g < 1 || g > 3)
            perr(p, k, "noise_generator must be 1, 2 or 3");
        return true; /* nullray has one noise (pattern.h) */
    }
    case KW_AGATE_TURB:
        if (pat->kind == PAT_AGATE)
            pat->a = parse_float(p);
        else
            (void)parse_float(p);
        return true;
    case KW_BRICK_SIZE:
        pat->vector = parse_vector(p);
        if (!(pat->vector.x > 0 && pat->vector.y > 0 && pat->vector.z > 0))
            perr(p, k, "brick_size must be positive");
        return true;
    case KW_MORTAR:
        pat->a = parse_float(p);
        return true;
    case KW_CONTROL0:
        pat->a = parse_float(p);
        return true;
    case KW_CONTROL1:
        pat->b = parse_float(p);
        return true;
    case KW_METRIC:
        pat->a = parse_float(p);
        if (!(pat->a > 0))
            perr(p, k, "metric must be positive");
        return true;
    case KW_FORM:
        pat->form = parse_vector(p);
        return true;
    case KW_OFFSET:
        pat->b = parse_float(p);
        return true;
    case KW_SOLID:
        pat->solid = true;
        return true;
    default:
        return false;
    }
}

/* The linear value of a picture's number c: POV-Ray 3.7 decodes by the file's encoding, or
 * by the scene's `gamma` (gamma > 0; 0: the file's); scenes before #version 3.7 not at all. */
static double linear_texel(double c, const Picture *pic, double gamma, bool srgb)
{
    if (srgb || (gamma == 0 && pic->encoding == PICTURE_SRGB))
        return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
    if (gamma > 0)
        return pow(c, gamma);
    return pic->encoding == PICTURE_GAMMA ? pow(c, 1 / pic->file_gamma) : c;
}

/* A picture's number c in the scene's working space: decoded to linear (linear_texel), then
 * encoded by the assumed_gamma, as POV-Ray does; scenes before #version 3.7 take it as it is
 * unless the image_map gives its gamma. */
static double decode_texel(double c, const Picture *pic, double gamma, bool srgb, const Parser *p)
{
    if (p->version < 3.7 && gamma == 0 && !srgb)
        return c;
    double linear = linear_texel(c, pic, gamma, srgb), working = p->scene->assumed_gamma;
    return working == 1 || !(linear > 0) ? linear : pow(linear, 1 / working);
}

/* An image_map's filter or transmit: 'all' F into *all, or a palette index's onto the list. */
static void parse_image_amount(Parser *p, bool transmit, double *all, List *per_index)
{
    if (accept_kw(p, KW_ALL)) {
        *all = parse_float(p);
        return;
    }
    Token at = *peek(p);
    double index = parse_float(p);
    accept(p, TK_COMMA);
    double amount = parse_float(p);
    if (!(index >= 0 && index < 256))
        perr(p, &at, "a palette index is 0 to 255, found %.6g", index);
    *(IndexAmount *)list_push(p, per_index, &at) = (IndexAmount){(int)index, transmit, amount};
}

/* image_map -> 'image_map' '{' [picture_type] string {'gamma' (float | IDENT (* srgb *))
 *              | 'premultiplied' [bool] | 'map_type' int | 'interpolate' int | 'once'
 *              | 'filter' ('all' float | int [','] float) | 'transmit' ('all' float
 *              | int [','] float) | 'use_colour' | 'use_color' | 'use_index' | 'use_alpha'
 *              | feature} '}'
 * picture_type -> 'png' | 'pgm' | 'ppm' | 'gif' | 'tga' | 'iff' | 'jpeg' | 'tiff' | 'bmp'
 *              | 'exr' | 'hdr' | 'sys' */
/* bump_map -> 'bump_map' '{' [picture_type] string {'map_type' int | 'interpolate' int
 *             | 'once' | 'bump_size' float | 'use_colour' | 'use_color' | 'use_index'
 *             | feature} '}' */
/* The picture of either (at: its keyword), decoded for an image_map, raw for a bump_map (as
 * POV-Ray reads them); NULL (and a warning) for one nullray cannot read. */
static const ImageMap *parse_picture_map(Parser *p, const Token *at, bool bump, double *bump_size)
{
    const char *block = bump ? "bump_map" : "image_map";
    Token open = open_block(p, block);
    Token type = *peek(p);
    bool typed =
        type.kind == TK_KEYWORD &&
        (type.kw == KW_PNG || type.kw == KW_PGM || type.kw == KW_PPM || type.kw == KW_GIF ||
         type.kw == KW_TGA || type.kw == KW_IFF || type.kw == KW_JPEG || type.kw == KW_TIFF ||
         type.kw == KW_BMP || type.kw == KW_EXR || type.kw == KW_HDR || type.kw == KW_SYS);
    if (typed)
        next(p);
    if (peek(p)->kind == TK_KEYWORD && peek(p)->kw == KW_FUNCTION) {
        skip_feature(p, next(p), bump ? "a bump_map" : "an image_map",
                     bump ? "the normal is smooth" : "the pigment is its plain colour");
        skip_arguments(p, &open);
        return NULL;
    }
    Token name_at = *peek(p);
    const char *name = parse_string_expr(p, "the picture");
    ImageMap *im = keep_alloc(p, sizeof *im);
    List per_index = {.size = sizeof(IndexAmount)};
    Token first_index = open;
    double gamma = 0;
    bool srgb = false;
    for (;;) {
        Token kt = *next(p);
        if (kt.kind == TK_RBRACE)
            break;
        if (kt.kind != TK_KEYWORD) {
            if (!unknown_item(p, &kt, block, "ignored"))
                unclosed(p, &open, block);
            continue;
        }
        if (bump && kt.kw == KW_BUMP_SIZE) {
            *bump_size = parse_float(p);
            continue;
        }
        if (bump && (kt.kw == KW_GAMMA || kt.kw == KW_PREMULTIPLIED || kt.kw == KW_FILTER ||
                     kt.kw == KW_TRANSMIT || kt.kw == KW_USE_ALPHA)) {
            if (!unknown_item(p, &kt, block, "ignored"))
                unclosed(p, &open, block);
            continue;
        }
        switch (kt.kw) {
        case KW_GAMMA:
            if (peek(p)->kind == TK_IDENT && strcmp(token_text(p, peek(p)), "srgb") == 0) {
                next(p);
                srgb = true;
            } else {
                Token g = *peek(p);
                gamma = parse_float(p);
                if (!(gamma > 0))
                    perr(p, &g, "an image_map's gamma must be positive");
            }
            break;
        case KW_PREMULTIPLIED:
            if (parse_bool_opt(p))
                feature_warning(p, &kt, "premultiplied",
                                "'premultiplied' in an image_map is not rendered by nullray: "
                                "the alpha is read as not premultiplied");
            break;
        case KW_MAP_TYPE: {
            Token m = *peek(p);
            im->map_type = (int)parse_float(p);
            if (im->map_type != 0 && im->map_type != 1 && im->map_type != 2 && im->map_type != 5)
                perr(p, &m,
                     "map_type is 0 (planar), 1 (spherical), 2 (cylindrical) or 5 "
                     "(torus), found %d",
                     im->map_type);
        } break;
        case KW_INTERPOLATE: {
            Token m = *peek(p);
            im->interpolate = (int)parse_float(p);
            if (im->interpolate == 4) {
                feature_warning(p, &m, "interpolate 4",
                                "interpolate 4 (normalised distance) is not rendered by "
                                "nullray: the picture is interpolated bilinearly");
                im->interpolate = 2;
            } else if (im->interpolate != 2 && im->interpolate != 3) {
                perr(p, &m, "interpolate is 2 (bilinear), 3 (bicubic) or 4, found %d",
                     im->interpolate);
            }
        } break;
        case KW_ONCE:
            im->once = true;
            break;
        case KW_FILTER:
        case KW_TRANSMIT:
            if (per_index.n == 0)
                first_index = kt;
            parse_image_amount(p, kt.kw == KW_TRANSMIT,
                               kt.kw == KW_TRANSMIT ? &im->transmit_all : &im->filter_all,
                               &per_index);
            break;
        case KW_USE_COLOUR:
        case KW_USE_COLOR:
            break;
        case KW_USE_INDEX:
        case KW_USE_ALPHA:
            feature_warning(p, &kt, token_text(p, &kt),
                            "'%s' in an image_map is not rendered by nullray: the picture is "
                            "read as colours",
                            token_text(p, &kt));
            break;
        default:
            if (!unknown_item(p, &kt, block, "ignored"))
                unclosed(p, &open, block);
            break;
        }
    }
    const char *path = find_picture(p, &name_at, name);
    Picture pic;
    const char *err = typed && type.kw != KW_PNG && type.kw != KW_PGM && type.kw != KW_PPM
                          ? PICTURE_UNSUPPORTED
                          : picture_texels(path, &p->scene->arena, &pic);
    if (err && !strcmp(err, PICTURE_UNSUPPORTED)) {
        feature_warning(p, at, bump ? "bump_map format" : "image_map format",
                        "%s from a picture format nullray does not read (only png, pgm and "
                        "ppm) is not rendered by nullray: %s",
                        bump ? "a bump_map" : "an image_map",
                        bump ? "the normal is smooth" : "the pigment is its plain colour");
        return NULL;
    }
    if (err)
        perr(p, &name_at, "%s: %s", path, err);
    /* an image_map decoded once here (the render reads linear numbers); a bump_map's heights
     * are the file's numbers */
    double lut[256];
    bool eight = true;
    for (int i = 0; i < 256; i++)
        lut[i] = decode_texel(i / 255.0, &pic, gamma, srgb, p);
    for (size_t i = 0; !bump && i < (size_t)pic.width * pic.height; i++)
        for (int k = 0; k < 3; k++) {
            float c = pic.texels[PICTURE_TEXEL * i + k];
            int q = (int)lrint(c * 255.0);
            eight = fabs(c - q / 255.0) < 1e-7;
            pic.texels[PICTURE_TEXEL * i + k] =
                (float)(eight ? lut[q] : decode_texel(c, &pic, gamma, srgb, p));
        }
    /* POV-Ray's filter and transmit: 'all' added to every texel (to an alpha's transmit
     * too), or set on every palette entry; a palette index's set on its texels */
    if (per_index.n > 0 && !pic.index)
        feature_warning(p, &first_index, "image_map index amounts",
                        "an image_map's filter or transmit of a palette index, on a picture "
                        "without a palette, is not rendered by nullray: ignored");
    const IndexAmount *amounts = per_index.items;
    for (size_t i = 0; i < (size_t)pic.width * pic.height; i++) {
        float *t = pic.texels + PICTURE_TEXEL * i;
        if (pic.index) { /* POV-Ray: 'all' sets every palette entry's (over tRNS) */
            if (im->filter_all != 0)
                t[3] = (float)im->filter_all;
            if (im->transmit_all != 0)
                t[4] = (float)im->transmit_all;
        } else {
            t[3] += (float)im->filter_all;
            t[4] += (float)im->transmit_all;
        }
        for (int j = 0; pic.index && j < per_index.n; j++)
            if (amounts[j].index == pic.index[i])
                t[amounts[j].transmit ? 4 : 3] = (float)amounts[j].amount;
    }
    im->n_index_amounts = per_index.n;
    im->index_amounts = list_keep(p, &per_index);
    im->width = pic.width;
    im->height = pic.height;
    im->texels = pic.texels;
    im->path = keep_dup(p, path, strlen(path) + 1);
    im->gamma_used = srgb ? -1 : gamma != 0 ? gamma : p->version < 3.7 ? 1.0 : 0;
    return im;
}

/* The next item of a body closed by `close` ('}' or a map entry's ']'): NULL at the close;
 * running into the file's end, or an entry into its map's '}', is an error at its opening. */
static Token *body_item(Parser *p, const Token *open, TokKind close, const char *what)
{
    Token *k = next(p);
    if (k->kind == close)
        return NULL;
    if (k->kind == TK_EOF || (close == TK_RBRACKET && k->kind == TK_RBRACE))
        unclosed(p, open, what);
    return k;
}

/* A map's next entry: true after its '[', false at the map's closing '}'. */
static bool map_entry(Parser *p, const Token *open, const char *what, Token *entry)
{
    *entry = *next(p);
    if (entry->kind == TK_RBRACE)
        return false;
    if (entry->kind != TK_LBRACKET) {
        if (entry->kind == TK_EOF)
            unclosed(p, open, what);
        perr(p, entry, "'[' (a map entry) or '}' expected in %s, found %s", what,
             describe(p, entry));
    }
    return true;
}

/* pigment_map -> 'pigment_map' '{' {'[' float [','] pigment_body ']'} '}' */
static void parse_pigment_map(Parser *p, Pigment *pig)
{
    Token open = open_block(p, "pigment_map"), t;
    List pigments = {.size = sizeof(Pigment)}, values = {.size = sizeof(double)};
    while (map_entry(p, &open, "pigment_map", &t)) {
        /* POV-Ray's average takes entries without a value: weight 1 */
        double v = starts_expression(p, peek(p)) ? parse_float(p) : 1.0;
        accept(p, TK_COMMA);
        Pigment *e = list_push(p, &pigments, &t);
        *e = default_texture().pigment;
        parse_pigment_body(p, e, &t, TK_RBRACKET, "a pigment_map entry");
        *(double *)list_push(p, &values, &t) = v;
        if (pigments.n > 256)
            perr(p, &t, "a map has at most 256 entries");
    }
    pig->n_pigments = pigments.n;
    pig->pigments = list_keep(p, &pigments);
    pig->values = list_keep(p, &values);
}

/* A list pattern's entries in a pigment: colours, or pigments (then the pigment becomes a map
 * of them at the values 0, 1, 2 the pattern gives). True when they are pigments. */
/* list_entries -> list_entry [[','] list_entry [[','] list_entry]] (* object: in its braces *)
 * list_entry -> colour | 'pigment' '{' pigment_body '}' */
static bool parse_pigment_list(Parser *p, Pigment *pig, PatternKind kind)
{
    static const Colour defaults[4][3] = {
        {{0, 0, 1, 0, 0}, {0, 1, 0, 0, 0}, {0, 0, 0, 0, 0}},               /* checker */
        {{0, 0, 1, 0, 0}, {0, 1, 0, 0, 0}, {1, 0, 0, 0, 0}},               /* hexagon */
        {{0.5, 0.5, 0.5, 0, 0}, {0.6, 0.15, 0.15, 0, 0}, {0, 0, 0, 0, 0}}, /* brick */
        {{0, 0, 0, 0, 0}, {1, 1, 1, 0, 0}, {0, 0, 0, 0, 0}}};              /* object */
    int which = kind == PAT_CHECKER ? 0 : kind == PAT_HEXAGON ? 1 : kind == PAT_BRICK ? 2 : 3;
    int n = kind == PAT_HEXAGON ? 3 : 2;
    for (int i = 0; i < 3; i++)
        pig->colour[i] = defaults[which][i];
    Pigment *entries = NULL;
    for (int i = 0; i < n; i++) {
        if (accept_kw(p, KW_PIGMENT)) {
            if (!entries) {
                entries = keep_alloc(p, 3 * sizeof *entries);
                double *values = keep_alloc(p, 3 * sizeof *values);
                for (int j = 0; j < 3; j++) {
                    entries[j] = default_texture().pigment;
                    entries[j].kind = PIGMENT_SOLID;
                    entries[j].colour[0] = pig->colour[j];
                    values[j] = j;
                }
                pig->pigments = entries;
                pig->values = values;
                pig->n_pigments = n;
            }
            Token open = open_block(p, "pigment");
            parse_pigment_body(p, &entries[i], &open, TK_RBRACE, "pigment");
        } else if (starts_expression(p, peek(p))) {
            pig->colour[i] = parse_colour(p);
            if (entries)
                entries[i].colour[0] = pig->colour[i];
        } else {
            break;
        }
        accept(p, TK_COMMA);
    }
    return entries != NULL;
}

/* pigment -> 'pigment' '{' pigment_body '}'
 * pigment_body -> [PIGMENT_ID] ['uv_mapping'] [colour | pattern [list_entries] | 'average']
 *                 {colour_map | pigment_map | image_map | ('quick_color' | 'quick_colour')
 *                 colour | 'uv_mapping' | pattern_mod | transform | feature} */
static void parse_pigment_body(Parser *p, Pigment *pig, const Token *open, TokKind close,
                               const char *what)
{
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_PIGMENT);
    if (s)
        *pig = *s->u.pigment;
    Token pattern = {0}; /* a pattern nullray does not render, if one was given */
    const ColourMap *map = NULL;
    bool pigment_map = false, average = s && s->u.pigment->kind == PIGMENT_AVERAGE;
    /* a list pattern's entries are pigments (a declared pigment's too) */
    bool list_pigments = s && s->u.pigment->kind == PIGMENT_PIGMENT_MAP &&
                         pattern_is_list(s->u.pigment->pattern.kind);
    for (;;) {
        Affine t, ti;
        Token *k = body_item(p, open, close, what);
        if (!k)
            break;
        Token kt = *k;
        PatternKind kind = k->kind == TK_KEYWORD ? pattern_keyword(k->kw) : PAT_NONE;
        if (kind != PAT_NONE) {
            Token object_open = *peek(p);
            parse_pattern_arguments(p, &kt, &pig->pattern, kind);
            list_pigments = pattern_is_list(kind) && parse_pigment_list(p, pig, kind);
            if (kind == PAT_OBJECT)
                expect_close(p, TK_RBRACE, &object_open);
            continue;
        }
        if (k->kind == TK_KEYWORD && (k->kw == KW_COLOR_MAP || k->kw == KW_COLOUR_MAP)) {
            map = parse_colour_map(p, lex_keyword_name(k->kw));
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_PIGMENT_MAP) {
            parse_pigment_map(p, pig);
            pigment_map = true;
            continue;
        }
        if (k->kind == TK_KEYWORD && (k->kw == KW_QUICK_COLOR || k->kw == KW_QUICK_COLOUR)) {
            (void)parse_colour(p); /* POV-Ray's preview colour (below +Q6): no meaning here */
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_UV_MAPPING) {
            /* POV-Ray: the rest of the pigment is evaluated at the surface's (u, v, 0) */
            pig->uv = true;
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_AVERAGE) {
            average = true;
            pig->pattern.kind = PAT_NONE;
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_IMAGE_MAP) {
            const ImageMap *im = parse_picture_map(p, &kt, false, NULL);
            if (im) {
                pig->image = im;
                pig->pattern.kind = PAT_NONE;
            }
            continue;
        }
        if (parse_pattern_mod(p, &kt, &pig->pattern, &pig->xform))
            continue;
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            xform_apply(&pig->xform, &t, &ti);
            continue;
        }
        if (starts_expression(p, k)) {
            pig->pattern.kind = PAT_NONE;
            pig->colour[0] = parse_colour(p);
            continue;
        }
        next(p);
        if (kt.kind == TK_IDENT && lookup(p, &kt) && lookup(p, &kt)->kind == SYM_OPAQUE)
            continue; /* lookup() said what it holds */
        if (!is_feature_word(&kt))
            unclosed(p, open, what);
        /* the first such word is the pattern; what follows modifies it */
        if (pattern.kind == TK_EOF)
            pattern = kt;
        skip_arguments(p, &kt);
    }
    if (pattern.kind != TK_EOF) {
        pig->kind = PIGMENT_SOLID;
        pig->pattern.kind = PAT_NONE;
        if (map)
            pig->colour[0] = mean_colour(map);
        feature_warning(p, &pattern, token_text(p, &pattern),
                        "'%s' in a pigment is not rendered by nullray: the pigment is %s",
                        token_text(p, &pattern),
                        map ? "the mean colour of its colour_map" : "its plain colour");
    } else if (average && pig->pattern.kind == PAT_NONE) {
        if (pig->n_pigments == 0)
            perr(p, open, "an average pigment needs a pigment_map (POV-Ray's rule)");
        pig->kind = PIGMENT_AVERAGE;
    } else if (pig->image && pig->pattern.kind == PAT_NONE) {
        pig->kind = PIGMENT_IMAGE;
    } else if (pig->pattern.kind == PAT_NONE) {
        pig->kind = PIGMENT_SOLID;
        if (map && !s) /* a map without a pattern: POV-Ray's plain pigment, the map's start */
            pig->colour[0] = map->n > 0 ? map->colour[0] : pig->colour[0];
    } else if (pattern_is_list(pig->pattern.kind) && !list_pigments) {
        pig->kind = PIGMENT_LIST;
    } else if (pigment_map || list_pigments || pig->n_pigments > 0) {
        pig->kind = PIGMENT_PIGMENT_MAP;
    } else {
        pig->kind = PIGMENT_MAP;
        if (!map && pig->n_map == 0 && pig->pattern.kind == PAT_MANDEL &&
            pig->pattern.fractal.exponent != 2)
            pig->map =
                pigment_default_map(PAT_NONE, &pig->n_map); /* POV-Ray's grey, not mandel's */
        if (map) {
            ColourEntry *e = keep_alloc(p, sizeof(ColourEntry) * (size_t)(map->n ? map->n : 1));
            for (int i = 0; i < map->n; i++)
                e[i] = (ColourEntry){map->value[i], map->colour[i]};
            pig->map = e;
            pig->n_map = map->n;
        }
    }
    leave_level(p);
}

void parse_pigment(Parser *p, Pigment *pig)
{
    Token open = open_block(p, "pigment");
    parse_pigment_body(p, pig, &open, TK_RBRACE, "pigment");
}

static void parse_normal_body(Parser *p, Normal *n, const Token *open, TokKind close,
                              const char *what);

/* normal_map -> 'normal_map' '{' {'[' float [','] normal_body ']'} '}' */
static void parse_normal_map(Parser *p, Normal *n)
{
    if (!n->map_average && (pattern_is_list(n->pattern.kind) || n->pattern.kind == PAT_NONE))
        perr(p, peek(p), "a normal_map needs a pattern that is not a list (%s): POV-Ray's rule",
             n->pattern.kind == PAT_NONE ? "none given" : pattern_name(n->pattern.kind));
    Token open = open_block(p, "normal_map"), t;
    List normals = {.size = sizeof(Normal)}, values = {.size = sizeof(double)};
    while (map_entry(p, &open, "normal_map", &t)) {
        double v = n->map_average && !starts_expression(p, peek(p)) ? 1.0 : parse_float(p);
        accept(p, TK_COMMA);
        Normal *e = list_push(p, &normals, &t);
        *e = default_texture().normal;
        parse_normal_body(p, e, &t, TK_RBRACKET, "a normal_map entry");
        *(double *)list_push(p, &values, &t) = v;
        if (normals.n > 256)
            perr(p, &t, "a map has at most 256 entries");
        if (!n->map_average && values.n > 1 && v < ((double *)values.items)[values.n - 2])
            perr(p, &t, "normal_map values must not decrease (%.6g after %.6g)", v,
                 ((double *)values.items)[values.n - 2]);
    }
    n->n_map = normals.n;
    n->map = list_keep(p, &normals);
    n->map_values = list_keep(p, &values);
}

/* normal -> 'normal' '{' normal_body '}'
 * normal_body -> [NORMAL_ID] [pattern [[','] float] | 'average'] {pattern_mod
 *                | 'bump_size' float | 'accuracy' float | bump_map | normal_map | transform
 *                | feature} */
static void parse_normal_body(Parser *p, Normal *n, const Token *open, TokKind close,
                              const char *what)
{
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_NORMAL);
    if (s)
        *n = *s->u.normal;
    for (;;) {
        Affine t, ti;
        Token *k = body_item(p, open, close, what);
        if (!k)
            break;
        Token kt = *k;
        PatternKind kind = k->kind == TK_KEYWORD ? pattern_keyword(k->kw) : PAT_NONE;
        if (kind == PAT_OBJECT) { /* its entries would be normals, which lists lack here */
            skip_feature(p, &kt, "a normal", "ignored");
            continue;
        }
        if (kind != PAT_NONE) { /* list patterns too: the slope of their 0, 1 (2) */
            parse_pattern_arguments(p, &kt, &n->pattern, kind);
            n->bumps = kt.kw == KW_BUMPS; /* bozo and spotted are slopes of the value */
            accept(p, TK_COMMA);
            if (starts_expression(p, peek(p)))
                n->amount = parse_float(p);
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_BUMP_SIZE) {
            n->amount = parse_float(p);
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_BUMP_MAP) {
            const ImageMap *im = parse_picture_map(p, &kt, true, &n->amount);
            if (im) {
                n->bump_image = im;
                n->pattern.kind = PAT_NONE;
            }
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_NORMAL_MAP) {
            parse_normal_map(p, n);
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_AVERAGE) {
            n->map_average = true;
            n->pattern.kind = PAT_NONE;
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_ACCURACY) {
            n->accuracy = parse_float(p);
            if (!(n->accuracy > 0))
                perr(p, &kt, "accuracy must be positive");
            continue;
        }
        if (parse_pattern_mod(p, &kt, &n->pattern, &n->xform))
            continue;
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            xform_apply(&n->xform, &t, &ti);
            continue;
        }
        next(p);
        if (!unknown_item(p, &kt, "a normal", "ignored"))
            unclosed(p, open, what);
        if (kt.kind == TK_UNSUPPORTED) { /* a pattern nullray lacks: its amount may follow */
            accept(p, TK_COMMA);
            if (starts_expression(p, peek(p)))
                (void)parse_float(p);
        }
    }
    leave_level(p);
}

void parse_normal(Parser *p, Normal *n)
{
    Token open = open_block(p, "normal");
    parse_normal_body(p, n, &open, TK_RBRACE, "normal");
}

/* An optional 'albedo' before a finish's amount: true when it was there. */
static bool accept_albedo(Parser *p)
{
    if (lookahead(p)->kind == TK_KEYWORD && lookahead(p)->kw == KW_ALBEDO) {
        next(p);
        return true;
    }
    return false;
}

/* reflection_block -> '{' colour [[','] colour] {'fresnel' [bool] | 'falloff' float
 *                     | 'exponent' float | 'metallic' [float]} '}' */
static void parse_reflection_block(Parser *p, Reflection *r)
{
    Token open = open_block(p, "reflection");
    r->min = parse_rgb(p);
    accept(p, TK_COMMA);
    bool second = starts_expression(p, peek(p));
    r->max = second ? parse_rgb(p) : r->min;
    for (;;) {
        Token kt = *next(p);
        if (kt.kind == TK_RBRACE)
            break;
        if (kt.kind == TK_KEYWORD && kt.kw == KW_FRESNEL) {
            r->fresnel = parse_bool_opt(p);
            if (r->fresnel && !second) /* POV-Ray: one colour is the grazing one */
                r->min = (Rgb){0, 0, 0};
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_FALLOFF) {
            r->falloff = parse_float(p);
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_EXPONENT) {
            Token at = *peek(p);
            r->exponent = parse_float(p);
            if (!(r->exponent > 0))
                perr(p, &at, "reflection exponent must be positive");
        } else if (kt.kind == TK_KEYWORD && kt.kw == KW_METALLIC) {
            r->metallic = starts_expression(p, peek(p)) ? parse_float(p) : 1.0;
        } else if (!unknown_item(p, &kt, "a reflection", "ignored")) {
            unclosed(p, &open, "reflection");
        }
    }
}

/* finish -> 'finish' '{' [FINISH_ID] {finish_item} '}'
 * finish_item -> 'ambient' colour | 'emission' colour | 'diffuse' ['albedo'] float [',' float]
 *   | 'brilliance' float | 'phong' ['albedo'] float | 'phong_size' float
 *   | 'specular' ['albedo'] float | 'roughness' float | 'metallic' [float]
 *   | 'reflection' (colour | reflection_block) | 'reflection_exponent' float
 *   | 'conserve_energy' [bool] | 'crand' float | 'ior' float | 'refraction' float
 *   | 'irid' '{' ... '}' | 'caustics' float | feature */
void parse_finish(Parser *p, Finish *fin)
{
    Token open = open_block(p, "finish");
    Symbol *s = ident_of_kind(p, SYM_FINISH);
    if (s)
        *fin = *s->u.finish;
    bool diffuse_albedo = false, phong_albedo = false, specular_albedo = false;
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        Keyword kw = k->kind == TK_KEYWORD ? k->kw : KW_COUNT;
        Token at = *peek(p);
        switch (kw) {
        case KW_AMBIENT:
            fin->ambient = parse_rgb(p);
            break;
        case KW_EMISSION:
            fin->emission = parse_rgb(p);
            break;
        case KW_DIFFUSE:
            diffuse_albedo = accept_albedo(p);
            fin->diffuse = parse_float(p);
            fin->diffuse_back = accept(p, TK_COMMA) ? parse_float(p) : 0.0;
            break;
        case KW_BRILLIANCE:
            fin->brilliance = parse_float(p);
            break;
        case KW_PHONG:
            phong_albedo = accept_albedo(p);
            fin->phong = parse_float(p);
            break;
        case KW_PHONG_SIZE:
            fin->phong_size = parse_float(p);
            break;
        case KW_SPECULAR:
            specular_albedo = accept_albedo(p);
            fin->specular = parse_float(p);
            break;
        case KW_ROUGHNESS:
            fin->roughness = parse_float(p);
            if (!(fin->roughness > 0))
                perr(p, &at, "roughness must be positive");
            break;
        case KW_METALLIC:
            fin->metallic = starts_expression(p, peek(p)) ? parse_float(p) : 1.0;
            break;
        case KW_REFLECTION:
            fin->reflection.fresnel = false;
            fin->reflection.falloff = 1;
            if (peek(p)->kind == TK_LBRACE) {
                parse_reflection_block(p, &fin->reflection);
            } else {
                fin->reflection.max = fin->reflection.min = parse_rgb(p);
            }
            break;
        case KW_REFLECTION_EXPONENT:
            fin->reflection.exponent = parse_float(p);
            if (!(fin->reflection.exponent > 0))
                perr(p, &at, "reflection_exponent must be positive");
            break;
        case KW_CONSERVE_ENERGY:
            fin->conserve_energy = parse_bool_opt(p);
            break;
        case KW_CRAND:
            fin->crand = parse_float(p);
            if (fin->crand > 0)
                feature_warning(p, &kt, "crand",
                                "crand (random speckles) is not rendered by nullray: the "
                                "surface is smooth");
            break;
        case KW_IOR: /* POV-Ray moves it to the interior */
            fin->ior = parse_float(p);
            if (!(fin->ior > 0))
                perr(p, &at, "ior must be positive");
            break;
        case KW_REFRACTION:
            fin->refraction = parse_float(p);
            break;
        case KW_IRID:
            skip_feature(p, &kt, "a finish", "the surface has no iridescence");
            break;
        default:
            if (!unknown_item(p, &kt, "a finish", "ignored"))
                unclosed(p, &open, "finish");
        }
    }
    /* POV-Ray's albedo: 1 means all the light is reflected, whatever the exponent */
    if (diffuse_albedo) {
        fin->diffuse *= (fin->brilliance + 1) / 2;
        fin->diffuse_back *= (fin->brilliance + 1) / 2;
    }
    if (phong_albedo)
        fin->phong *= (fin->phong_size + 1) / 2;
    if (specular_albedo) {
        double e = 1 / fin->roughness;
        fin->specular *= (e + 2) / (4 * (2 - pow(2, -e / 2)));
    }
    if (fin->reflection.exponent != 1)
        feature_warning(p, &open, "reflection exponent",
                        "reflection exponent is not rendered by nullray (no unbiased estimate of "
                        "a power of light exists): reflections are linear");
}

void push_texture_layer(Parser *p, Texture *top)
{
    Texture *below = keep_alloc(p, sizeof *below);
    *below = *top;
    *top = p->default_texture;
    top->below = below;
    xform_identity(&top->below_xform);
}

static void parse_texture_body(Parser *p, Texture *tex, const Token *open, TokKind close,
                               const char *what);

/* texture_map -> 'texture_map' '{' {'[' float [','] texture_body ']'} '}' */
static void parse_texture_map(Parser *p, List *textures, List *values, bool average)
{
    Token open = open_block(p, "texture_map"), t;
    while (map_entry(p, &open, "texture_map", &t)) {
        /* average's entries may go without a value: weight 1 */
        double v = average && !starts_expression(p, peek(p)) ? 1.0 : parse_float(p);
        accept(p, TK_COMMA);
        Texture *e = list_push(p, textures, &t);
        *e = p->default_texture;
        parse_texture_body(p, e, &t, TK_RBRACKET, "a texture_map entry");
        *(double *)list_push(p, values, &t) = v;
        if (textures->n > 256)
            perr(p, &t, "a map has at most 256 entries");
        if (!average && values->n > 1 && v < ((double *)values->items)[values->n - 2])
            perr(p, &t, "texture_map values must not decrease (%.6g after %.6g)", v,
                 ((double *)values->items)[values->n - 2]);
    }
}

/* One texture of a list pattern, or a tile: 'texture' '{' texture_body '}'. */
static void parse_list_texture(Parser *p, Texture *e)
{
    *e = p->default_texture;
    Token open = open_block(p, "texture");
    parse_texture_body(p, e, &open, TK_RBRACE, "texture");
}

/* tiles -> 'tiles' '{' ['texture' '{' texture_body '}'] 'tile2' ['texture' '{' texture_body '}']
 *          '}'   (* POV-Ray's old checker of textures: the first tile where checker gives 1 *) */
static void parse_tiles(Parser *p, Texture *entries)
{
    Token open = open_block(p, "tiles");
    entries[0] = entries[1] = p->default_texture;
    if (accept_kw(p, KW_TEXTURE))
        parse_list_texture(p, &entries[1]);
    Token *t = next(p);
    if (t->kind != TK_KEYWORD || t->kw != KW_TILE2)
        perr(p, t, "'tile2' expected in tiles, found %s", describe(p, t));
    if (accept_kw(p, KW_TEXTURE))
        parse_list_texture(p, &entries[0]);
    t = next(p);
    if (t->kind != TK_RBRACE)
        unclosed(p, &open, "tiles");
}

/* patterned_texture -> (pattern [texture_list] | tiles | 'average') {texture_map | pattern_mod
 *                      | transform | feature}
 * texture_list -> 'texture' '{' texture_body '}' [[','] 'texture' '{' texture_body '}'
 *                 [[','] 'texture' '{' texture_body '}']]   (* checker, hexagon, brick *) */
static void parse_patterned_texture(Parser *p, Texture *tex, const Token *at, PatternKind kind,
                                    const Token *open, TokKind close, const char *what)
{
    TextureMap *map = keep_alloc(p, sizeof *map);
    pattern_init(&map->pattern, PAT_NONE);
    List textures = {.size = sizeof(Texture)}, values = {.size = sizeof(double)};
    Xform xf; /* the pattern's transforms; with the map's after it, the whole texture's */
    xform_identity(&xf);
    map->average = at->kind == TK_KEYWORD && at->kw == KW_AVERAGE;
    if (map->average) {
        /* no pattern: the entries' weights */
    } else if (kind == PAT_NONE) { /* tiles */
        map->pattern.kind = PAT_CHECKER;
        Texture *entries = keep_alloc(p, 2 * sizeof(Texture));
        parse_tiles(p, entries);
        map->list = true;
        map->n = 2;
        map->textures = entries;
    } else {
        Token object_open = *peek(p);
        parse_pattern_arguments(p, at, &map->pattern, kind);
        map->list = pattern_is_list(kind);
        for (int i = 0; map->list && i < (kind == PAT_HEXAGON ? 3 : 2); i++) {
            accept(p, TK_COMMA);
            Texture *e = list_push(p, &textures, at);
            if (accept_kw(p, KW_TEXTURE))
                parse_list_texture(p, e);
            else /* POV-Ray's missing entries: the default texture */
                *e = p->default_texture;
        }
        if (kind == PAT_OBJECT)
            expect_close(p, TK_RBRACE, &object_open);
    }
    bool mapped = map->list;
    for (;;) {
        Affine t, ti;
        Token *k = body_item(p, open, close, what);
        if (!k)
            break;
        Token kt = *k;
        if (k->kind == TK_KEYWORD && k->kw == KW_TEXTURE_MAP) {
            if (map->list)
                perr(p, &kt, "a %s pattern takes its textures in a list, not a texture_map",
                     pattern_name(map->pattern.kind));
            textures.n = values.n = 0;
            parse_texture_map(p, &textures, &values, map->average);
            mapped = true;
            continue;
        }
        if (parse_pattern_mod(p, &kt, &map->pattern, &xf))
            continue;
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            xform_apply(&xf, &t, &ti);
            continue;
        }
        next(p);
        if (!unknown_item(p, &kt, "a texture", "ignored"))
            unclosed(p, open, what);
    }
    if (!mapped)
        perr(p, at, "a patterned texture needs a texture_map (POV-Ray's rule)");
    if (kind != PAT_NONE || map->average) {
        map->n = textures.n;
        map->textures = list_keep(p, &textures);
        map->values = list_keep(p, &values);
    }
    *tex = p->default_texture;
    tex->map = map;
    tex->map_xform = xf;
}

/* texture -> 'texture' '{' texture_body '}'
 * texture_body -> [TEXTURE_ID] (patterned_texture | {'uv_mapping' | pigment | normal | finish
 *                 | transform | feature}) */
/* After uv_mapping (POV-Ray's texture-level one) the rest of the texture lives on the
 * surface: its pigment is uv-mapped, and the texture's own transforms after it still move it. */
static void parse_texture_body(Parser *p, Texture *tex, const Token *open, TokKind close,
                               const char *what)
{
    enter_level(p);
    bool uv = false;
    Symbol *s = ident_of_kind(p, SYM_TEXTURE);
    if (s)
        *tex = *s->u.texture;
    for (bool first = !s;; first = false) {
        Affine t, ti;
        Token *k = body_item(p, open, close, what);
        if (!k)
            break;
        Token kt = *k;
        PatternKind kind = k->kind == TK_KEYWORD ? pattern_keyword(k->kw) : PAT_NONE;
        if (first && (kind != PAT_NONE ||
                      (k->kind == TK_KEYWORD && (k->kw == KW_TILES || k->kw == KW_AVERAGE)))) {
            parse_patterned_texture(p, tex, &kt, kind, open, close, what);
            break;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_UV_MAPPING && !tex->map) {
            uv = tex->pigment.uv = true;
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_PIGMENT && !tex->map) {
            parse_pigment(p, &tex->pigment);
            tex->pigment.uv = tex->pigment.uv || uv;
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_FINISH && !tex->map) {
            parse_finish(p, &tex->finish);
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_NORMAL && !tex->map) {
            parse_normal(p, &tex->normal);
            continue;
        }
        if (k->kind == TK_KEYWORD && tex->map &&
            (k->kw == KW_PIGMENT || k->kw == KW_FINISH || k->kw == KW_NORMAL))
            perr(p, &kt, "a patterned texture has no %s of its own (its entries have)",
                 token_text(p, &kt));
        unget(p);
        if (parse_transform(p, &t, &ti)) { /* a texture's transforms move all of it */
            texture_transform(tex, &t, &ti);
            if (uv) /* in uv space, where texture_transform leaves it */
                xform_apply(&tex->pigment.xform, &t, &ti);
            continue;
        }
        next(p);
        if (!unknown_item(p, &kt, "a texture", "ignored"))
            unclosed(p, open, what);
    }
    leave_level(p);
}

void parse_texture(Parser *p, Texture *tex)
{
    Token open = open_block(p, "texture");
    parse_texture_body(p, tex, &open, TK_RBRACE, "texture");
}
