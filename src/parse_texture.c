/* parse_texture.c: pigments, finishes and textures, and the default texture they start
 * from. Never renders; never allocates image memory. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "parse_int.h"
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
    xform_identity(&t.pigment.xform);
    t.finish = default_finish();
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
    List entries = {.size = sizeof(Colour)};
    for (int i = 0; s && i < m->n; i++)
        *(Colour *)list_push(p, &entries, &open) = m->colour[i];
    for (;;) {
        Token t = *next(p);
        if (t.kind == TK_RBRACE)
            break;
        if (t.kind != TK_LBRACKET) {
            if (t.kind == TK_EOF)
                unclosed(p, &open, what);
            perr(p, &t, "'[' (a map entry) or '}' expected in %s, found %s", what, describe(p, &t));
        }
        (void)parse_float(p);
        accept(p, TK_COMMA);
        Val first = parse_value(p);
        accept(p, TK_COMMA);
        Colour c[2];
        int n = 1;
        if (lookahead(p)->kind != TK_RBRACKET) { /* [v1, v2 colour1 colour2] */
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
        for (int i = 0; i < n; i++)
            *(Colour *)list_push(p, &entries, &t) = c[i];
    }
    m->n = entries.n;
    m->colour = entries.items;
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

/* pigment -> 'pigment' '{' [PIGMENT_ID] [colour | 'checker' [colour [','] colour]]
 *            {colour_map | transform | feature} '}' */
void parse_pigment(Parser *p, Pigment *pig)
{
    Token open = open_block(p, "pigment");
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_PIGMENT);
    if (s)
        *pig = *s->u.pigment;
    Token pattern = {0}; /* a pattern nullray does not render, if one was given */
    const ColourMap *map = NULL;
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_CHECKER) {
            pig->kind = PIGMENT_CHECKER;
            pig->colour[0] = (Colour){0, 0, 1, 0, 0}; /* POV-Ray's defaults: blue, green */
            pig->colour[1] = (Colour){0, 1, 0, 0, 0};
            if (starts_expression(p, peek(p))) {
                pig->colour[0] = parse_colour(p);
                accept(p, TK_COMMA);
                if (starts_expression(p, peek(p)))
                    pig->colour[1] = parse_colour(p);
            }
            continue;
        }
        if (k->kind == TK_KEYWORD && (k->kw == KW_COLOR_MAP || k->kw == KW_COLOUR_MAP)) {
            map = parse_colour_map(p, lex_keyword_name(k->kw));
            continue;
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            xform_apply(&pig->xform, &t, &ti);
            continue;
        }
        if (starts_expression(p, k)) {
            pig->kind = PIGMENT_SOLID;
            pig->colour[0] = parse_colour(p);
            continue;
        }
        next(p);
        if (kt.kind == TK_IDENT && lookup(p, &kt) && lookup(p, &kt)->kind == SYM_OPAQUE)
            continue; /* lookup() said what it holds */
        if (!is_feature_word(&kt))
            unclosed(p, &open, "pigment");
        /* the first such word is the pattern; what follows modifies it */
        if (pattern.kind == TK_EOF)
            pattern = kt;
        skip_arguments(p, &kt);
    }
    if (pattern.kind != TK_EOF) {
        pig->kind = PIGMENT_SOLID;
        if (map)
            pig->colour[0] = mean_colour(map);
        feature_warning(p, &pattern, token_text(p, &pattern),
                        "'%s' in a pigment is not rendered by nullray: the pigment is %s",
                        token_text(p, &pattern),
                        map ? "the mean colour of its colour_map" : "its plain colour");
    }
    leave_level(p);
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

/* texture -> 'texture' '{' [TEXTURE_ID] {pigment | finish | transform | feature} '}' */
void parse_texture(Parser *p, Texture *tex)
{
    Token open = open_block(p, "texture");
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_TEXTURE);
    if (s)
        *tex = *s->u.texture;
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_PIGMENT) {
            parse_pigment(p, &tex->pigment);
            continue;
        }
        if (k->kind == TK_KEYWORD && k->kw == KW_FINISH) {
            parse_finish(p, &tex->finish);
            continue;
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            xform_apply(&tex->pigment.xform, &t, &ti);
            continue;
        }
        next(p);
        if (!unknown_item(p, &kt, "a texture", "ignored"))
            unclosed(p, &open, "texture");
    }
    leave_level(p);
}
