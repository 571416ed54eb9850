/* parse_texture.c: pigments, finishes and textures, and the default texture they start
 * from. Never renders; never allocates image memory. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "parse_int.h"
/* ---- colour-like things ---- */

Texture default_texture(void)
{
    Texture t;
    memset(&t, 0, sizeof t);
    t.pigment.kind = PIGMENT_SOLID;
    xform_identity(&t.pigment.xform);
    t.finish.ambient = (Rgb){0.1, 0.1, 0.1};
    t.finish.diffuse = 0.6;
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

/* finish -> 'finish' '{' [FINISH_ID] {'ambient' colour | 'diffuse' float
 *           | 'emission' colour | feature} '}' */
void parse_finish(Parser *p, Finish *fin)
{
    Token open = open_block(p, "finish");
    Symbol *s = ident_of_kind(p, SYM_FINISH);
    if (s)
        *fin = *s->u.finish;
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_AMBIENT) {
            fin->ambient = parse_rgb(p);
        } else if (k->kind == TK_KEYWORD && k->kw == KW_DIFFUSE) {
            fin->diffuse = parse_float(p);
            if (accept(p, TK_COMMA)) /* POV-Ray's backside diffuse */
                skip_feature(p, &kt, "a finish (its second value, the back side)", "ignored");
        } else if (k->kind == TK_KEYWORD && k->kw == KW_EMISSION) {
            fin->emission = parse_rgb(p);
        } else if (!unknown_item(p, &kt, "a finish", "ignored")) {
            unclosed(p, &open, "finish");
        }
    }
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
