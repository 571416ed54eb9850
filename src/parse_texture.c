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

/* pigment -> 'pigment' '{' [PIGMENT_ID] [colour | 'checker' [colour [','] colour]]
 *            {transform} '}' */
void parse_pigment(Parser *p, Pigment *pig)
{
    Token open = open_block(p, "pigment");
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_PIGMENT);
    if (s)
        *pig = *s->u.pigment;
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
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
        unclosed(p, &open, "pigment");
    }
    leave_level(p);
}

/* finish -> 'finish' '{' [FINISH_ID] {'ambient' colour | 'diffuse' float
 *           | 'emission' colour} '}' */
void parse_finish(Parser *p, Finish *fin)
{
    Token open = open_block(p, "finish");
    Symbol *s = ident_of_kind(p, SYM_FINISH);
    if (s)
        *fin = *s->u.finish;
    for (;;) {
        Token *k = next(p);
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_AMBIENT)
            fin->ambient = parse_rgb(p);
        else if (k->kind == TK_KEYWORD && k->kw == KW_DIFFUSE)
            fin->diffuse = parse_float(p);
        else if (k->kind == TK_KEYWORD && k->kw == KW_EMISSION)
            fin->emission = parse_rgb(p);
        else
            unclosed(p, &open, "finish");
    }
}

/* texture -> 'texture' '{' [TEXTURE_ID] {pigment | finish | transform} '}' */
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
        unclosed(p, &open, "texture");
    }
    leave_level(p);
}
