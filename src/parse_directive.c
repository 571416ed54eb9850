/* parse_directive.c: the directives that run inside the token stream (POV-Ray runs them in
 * its tokenizer): conditionals, #declare and #local with every kind of value, #default,
 * #version, #debug, #warning, #error, #undef, #macro.
 *
 * next() (parse.c) calls directive() whenever it meets '#'; the rules above never see a
 * directive. Never renders; never allocates image memory. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "parse_int.h"
/* ---- directives ---- */

/* Skips a false branch at the raw-token level. Returns the directive that ended it
 * (KW_ELSE, KW_ELSEIF or KW_END); with stop_at_else false only #end ends it. */
static Keyword skip_branch(Parser *p, const Token *opener, bool stop_at_else,
                           const Token *else_seen)
{
    SourceFile *f = &p->files[p->n_files - 1];
    int depth = 0;
    Token first_else;
    for (;;) {
        Token t = lex_next(&f->lx);
        if (t.kind == TK_ERROR)
            perr(p, &t, "%s", t.text);
        if (t.kind == TK_EOF)
            perr(p, opener, "'#end' expected (to close '%s' at line %d) before the end of the file",
                 token_text(p, opener), opener->line);
        if (t.kind != TK_DIRECTIVE)
            continue;
        switch (t.kw) {
        case KW_IF:
        case KW_IFDEF:
        case KW_IFNDEF:
        case KW_SWITCH:
        case KW_WHILE:
        case KW_FOR:
        case KW_MACRO:
            depth++;
            break;
        case KW_END:
            if (depth-- == 0)
                return KW_END;
            break;
        case KW_ELSE:
        case KW_ELSEIF:
            if (depth == 0 && else_seen)
                perr(p, &t, "'%s' after the '#else' at line %d", token_text(p, &t),
                     else_seen->line);
            if (depth == 0 && !stop_at_else && t.kw == KW_ELSE) {
                first_else = t; /* a later #else or #elseif in this skip is an error */
                else_seen = &first_else;
            }
            if (depth == 0 && stop_at_else) {
                p->tok = t;
                return t.kw;
            }
            break;
        default:
            break;
        }
    }
}

static void push_cond(Parser *p, const Token *at)
{
    if (p->n_cond >= MAX_COND_DEPTH)
        perr(p, at, "conditionals nested more than %d deep", MAX_COND_DEPTH);
    p->cond[p->n_cond].at = *at;
    p->cond[p->n_cond].file = p->n_files - 1;
    p->n_cond++;
}

/* cond -> '(' expr ')' */
static bool parse_condition(Parser *p, const char *directive_name)
{
    Token open = expect(p, TK_LPAREN, directive_name);
    bool saved = p->in_parens;
    p->in_parens = true;
    double v = parse_float(p);
    p->in_parens = saved;
    Token *c = next(p);
    if (c->kind != TK_RPAREN)
        perr(p, c, "')' expected (to close '(' at line %d), found %s", open.line, describe(p, c));
    return is_true(v);
}

/* ifdef -> '#ifdef' '(' IDENT ')' */
static bool parse_defined(Parser *p, const char *directive_name)
{
    Token open = expect(p, TK_LPAREN, directive_name);
    Token *t = next(p);
    if (t->kind != TK_IDENT)
        perr(p, t, "identifier expected after '(' of %s, found %s", directive_name, describe(p, t));
    bool defined = lookup(p, t) != NULL;
    Token *c = next(p);
    if (c->kind != TK_RPAREN)
        perr(p, c, "')' expected (to close '(' at line %d), found %s", open.line, describe(p, c));
    return defined;
}

/* Enters a conditional whose first condition was `taken`; if not, skips to the branch that
 * holds (#else, a true #elseif) or past #end. */
static void enter_conditional(Parser *p, const Token *at, bool taken)
{
    Token elseif;
    while (!taken) {
        Keyword k = skip_branch(p, at, true, NULL);
        if (k == KW_END)
            return;
        if (k == KW_ELSE) {
            push_cond(p, &p->tok);
            return;
        }
        elseif = p->tok;
        taken = parse_condition(p, "'#elseif'");
        at = &elseif;
    }
    push_cond(p, at);
}

/* An #else/#elseif reached while running a taken branch: skip the rest up to #end. */
static void finish_conditional(Parser *p, const Token *at)
{
    SourceFile *f = &p->files[p->n_files - 1];
    if (p->n_cond <= f->cond_base)
        perr(p, at, "'%s' without a matching '#if'", token_text(p, at));
    CondFrame *c = &p->cond[p->n_cond - 1];
    if (c->at.kw == KW_ELSE)
        perr(p, at, "'%s' after the '#else' at line %d", token_text(p, at), c->at.line);
    skip_branch(p, &c->at, false, at->kw == KW_ELSE ? at : NULL);
    p->n_cond--;
}

static const char *string_argument(Parser *p, const char *directive_name)
{
    Token *t = next(p);
    if (t->kind == TK_STRING) {
        size_t n = strlen(t->text);
        char *s = tmp_alloc(p, n + 1);
        memcpy(s, t->text, n + 1);
        return s;
    }
    Symbol *sym = lookup(p, t);
    if (sym && sym->kind == SYM_STRING)
        return sym->u.str;
    perr(p, t, "string expected after '%s', found %s", directive_name, describe(p, t));
}

void parse_declare(Parser *p, const Token *at, bool local);
void parse_default(Parser *p);

/* directive -> declare | local | undef | if | ifdef | ifndef | else | elseif | end | include
 *            | version | default | macro | debug | warning | error */
void directive(Parser *p)
{
    Token at = p->tok;
    enter_level(p);
    switch (at.kw) {
    case KW_DECLARE:
        parse_declare(p, &at, false);
        break;
    case KW_LOCAL:
        parse_declare(p, &at, true);
        break;
    case KW_UNDEF: {
        Token *t = next(p);
        if (t->kind != TK_IDENT)
            perr(p, t, "identifier expected after '#undef', found %s", describe(p, t));
        undeclare(p, token_text(p, t));
    } break;
    case KW_IF:
        enter_conditional(p, &at, parse_condition(p, "'#if'"));
        break;
    case KW_IFDEF:
        enter_conditional(p, &at, parse_defined(p, "'#ifdef'"));
        break;
    case KW_IFNDEF:
        enter_conditional(p, &at, !parse_defined(p, "'#ifndef'"));
        break;
    case KW_ELSE:
    case KW_ELSEIF:
        finish_conditional(p, &at);
        break;
    case KW_END: {
        SourceFile *f = &p->files[p->n_files - 1];
        if (p->n_cond <= f->cond_base)
            perr(p, &at, "'#end' without a matching '#if', '#ifdef' or '#ifndef'");
        p->n_cond--;
    } break;
    case KW_INCLUDE:
        directive_include(p, &at);
        break;
    case KW_VERSION: {
        double v = parse_float(p);
        if (v < 1.0 || v > 10.0)
            perr(p, &at, "#version %.6g is not a POV-Ray version", v);
        p->version = v;
        accept(p, TK_SEMI);
    } break;
    case KW_DEFAULT:
        parse_default(p);
        break;
    case KW_MACRO: {
        /* Macros are skipped so that standard includes such as colors.inc load; using one is
         * an error at the call. */
        Token *t = next(p);
        if (t->kind != TK_IDENT)
            perr(p, t, "macro name expected after '#macro', found %s", describe(p, t));
        Symbol *sym = declare(p, 0, token_text(p, t));
        sym->kind = SYM_MACRO;
        skip_branch(p, &at, false, NULL);
    } break;
    case KW_DEBUG: {
        const char *s = string_argument(p, "#debug");
        if (p->diag.out && !p->opt->quiet_warnings)
            fputs(s, p->diag.out);
    } break;
    case KW_WARNING:
        pwarn(p, &at, "%s", string_argument(p, "#warning"));
        break;
    case KW_ERROR:
        perr(p, &at, "%s", string_argument(p, "#error"));
    case KW_NONE:
        perr(p, &at, "unknown directive '%s'", token_text(p, &at));
    default:
        perr(p, &at, "directive '%s' is not supported by nullray", token_text(p, &at));
    }
    leave_level(p);
}

/* ---- declarations ---- */

static Symbol *declare_checked(Parser *p, const Token *name_tok, bool local)
{
    const char *name = token_text(p, name_tok);
    return declare(p, local ? p->n_scopes - 1 : 0, name);
}

/* declare -> ('#declare' | '#local') IDENT '=' rvalue [';']
 * rvalue -> object | light_source | camera | pigment | finish | texture | interior | media
 *         | density | function_def | STRING | IDENT | expr */
void parse_declare(Parser *p, const Token *at, bool local)
{
    const char *dname = local ? "#local" : "#declare";
    Token *t = next(p);
    Token name = *t;
    if (t->kind == TK_KEYWORD || t->kind == TK_UNSUPPORTED)
        perr(p, &name, "'%s' is a reserved word and cannot be declared", token_text(p, &name));
    if (t->kind != TK_IDENT)
        perr(p, &name, "identifier expected after '%s', found %s", dname, describe(p, &name));
    expect(p, TK_EQ, "the identifier being declared");
    Token *v = next(p);
    Token vt = *v;
    Symbol tmp = {0};
    Symbol *src = lookup(p, &vt);
    bool needs_semicolon = false;
    bool is_string = false;
    if (v->kind == TK_KEYWORD) {
        switch (v->kw) {
        case KW_SPHERE:
        case KW_BOX:
        case KW_PLANE:
        case KW_CYLINDER:
        case KW_UNION:
        case KW_OBJECT:
            tmp.kind = SYM_OBJECT;
            tmp.u.object = keep_alloc(p, sizeof(Object));
            parse_object(p, tmp.u.object);
            break;
        case KW_LIGHT_SOURCE:
            tmp.kind = SYM_LIGHT;
            tmp.u.light = keep_alloc(p, sizeof(Light));
            parse_light(p, tmp.u.light);
            break;
        case KW_CAMERA:
            tmp.kind = SYM_CAMERA;
            tmp.u.camera = tmp_alloc(p, sizeof(CameraSpec));
            parse_camera(p, tmp.u.camera);
            break;
        case KW_PIGMENT:
            tmp.kind = SYM_PIGMENT;
            tmp.u.pigment = tmp_alloc(p, sizeof(Pigment));
            *tmp.u.pigment = p->default_texture.pigment;
            parse_pigment(p, tmp.u.pigment);
            break;
        case KW_FINISH:
            tmp.kind = SYM_FINISH;
            tmp.u.finish = tmp_alloc(p, sizeof(Finish));
            *tmp.u.finish = p->default_texture.finish;
            parse_finish(p, tmp.u.finish);
            break;
        case KW_TEXTURE:
            tmp.kind = SYM_TEXTURE;
            tmp.u.texture = tmp_alloc(p, sizeof(Texture));
            *tmp.u.texture = p->default_texture;
            parse_texture(p, tmp.u.texture);
            break;
        case KW_INTERIOR:
            tmp.kind = SYM_INTERIOR;
            tmp.u.interior = keep_alloc(p, sizeof(Interior));
            tmp.u.interior->ior = 1.0;
            parse_interior(p, tmp.u.interior);
            break;
        case KW_MEDIA:
            tmp.kind = SYM_MEDIA;
            tmp.u.media = keep_alloc(p, sizeof(Media));
            parse_media(p, tmp.u.media);
            break;
        case KW_DENSITY:
            tmp.kind = SYM_DENSITY;
            tmp.u.density = keep_alloc(p, sizeof(Density));
            parse_density(p, tmp.u.density);
            break;
        case KW_FUNCTION:
            tmp.kind = SYM_FUNCTION;
            tmp.u.func = parse_function_def(p);
            break;
        default:
            unget(p);
            tmp.kind = SYM_VALUE;
            break;
        }
    } else if (v->kind == TK_STRING) {
        tmp.kind = SYM_STRING;
        size_t n = strlen(v->text);
        char *s = tmp_alloc(p, n + 1);
        memcpy(s, v->text, n + 1);
        tmp.u.str = s;
        is_string = true;
    } else if (src && src->kind == SYM_FUNCTION) {
        if (peek(p)->kind == TK_LPAREN) { /* a call: give both tokens back to the expression */
            push_token(p, &vt);
            tmp.kind = SYM_VALUE;
        } else {
            tmp = *src;
        }
    } else if (src && src->kind == SYM_MACRO) {
        perr(p, &vt, "'%s' is a macro; macros are not supported by nullray", token_text(p, &vt));
    } else if (src && src->kind != SYM_VALUE) {
        tmp = *src; /* instances copy on use, so sharing the declared data is safe */
    } else {
        unget(p);
        tmp.kind = SYM_VALUE;
    }
    if (tmp.kind == SYM_VALUE) {
        tmp.u.val = parse_value(p);
        needs_semicolon = true;
    }
    Symbol *sym = declare_checked(p, &name, local);
    sym->kind = tmp.kind;
    sym->u = tmp.u;
    (void)is_string; /* strings, like objects, need no ';' */
    if (!accept(p, TK_SEMI) && needs_semicolon) {
        Token after = *peek(p);
        bool op = after.kind == TK_LT || after.kind == TK_LE || after.kind == TK_GT ||
                  after.kind == TK_GE || after.kind == TK_EQ || after.kind == TK_NE ||
                  after.kind == TK_AMP || after.kind == TK_BAR || after.kind == TK_QUESTION;
        if (op)
            perr(p, &after,
                 "%s outside parentheses: comparisons, '&', '|' and '?' need them in POV-Ray's "
                 "language, as in (a < b)",
                 describe(p, &after));
        if (p->version >= 3.5)
            perr(p, &after,
                 "';' expected after '%s %s = ...' (a float, vector or colour "
                 "declaration needs one since POV-Ray 3.5), found %s",
                 dname, token_text(p, &name), describe(p, &after));
        pwarn(p, at, "'%s' of a float, vector or colour should end with ';'", dname);
    }
}

/* default -> '#default' '{' {texture | pigment | finish} '}' */
void parse_default(Parser *p)
{
    Token open = open_block(p, "#default");
    for (;;) {
        Token *k = next(p);
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_TEXTURE)
            parse_texture(p, &p->default_texture);
        else if (k->kind == TK_KEYWORD && k->kw == KW_PIGMENT)
            parse_pigment(p, &p->default_texture.pigment);
        else if (k->kind == TK_KEYWORD && k->kw == KW_FINISH)
            parse_finish(p, &p->default_texture.finish);
        else
            unclosed(p, &open, "#default");
    }
}
