/* parse_feature.c: what nullray parses but does not render (yet): POV-Ray's other objects,
 * patterns, finish items, camera types, photons, radiosity ... A scene that declares or uses
 * them still parses; each such feature is kept out of the render and reported once, with its
 * position and what nullray does instead (--strict makes that an error).
 *
 * A warning for a feature inside a #declare waits until the declared thing is used (a scene
 * that includes stones.inc for one texture hears nothing of the others): parse_rvalue
 * collects it into the symbol, lookup() reports it. Never renders; never allocates image
 * memory. */
#include "config.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "parse_int.h"

struct PendingWarning {
    PendingWarning *next;
    const char *feature, *message;
    Token at;
};

static bool warned(const Parser *p, const char *feature)
{
    for (const WarnedFeature *w = p->warned; w; w = w->next)
        if (strcmp(w->name, feature) == 0)
            return true;
    return false;
}

static void emit(Parser *p, const Token *at, const char *feature, const char *message)
{
    if (p->collect) { /* inside a declaration: reported when it is used */
        for (const PendingWarning *w = *p->collect; w; w = w->next)
            if (strcmp(w->feature, feature) == 0)
                return;
        PendingWarning *w = tmp_alloc(p, sizeof *w);
        w->feature = feature;
        w->message = message;
        w->at = *at;
        w->next = *p->collect;
        *p->collect = w;
        return;
    }
    WarnedFeature *w = tmp_alloc(p, sizeof *w);
    w->name = feature;
    w->next = p->warned;
    p->warned = w;
    if (p->opt->strict)
        perr(p, at, "%s (--strict)", message);
    pwarn(p, at, "%s", message);
}

void feature_warning(Parser *p, const Token *at, const char *feature, const char *fmt, ...)
{
    if (warned(p, feature))
        return;
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    char *message = tmp_alloc(p, strlen(buf) + 1);
    strcpy(message, buf);
    emit(p, at, intern(p, feature, strlen(feature)), message);
}

void report_pending(Parser *p, const PendingWarning *list)
{
    for (const PendingWarning *w = list; w; w = w->next)
        if (!warned(p, w->feature))
            emit(p, &w->at, w->feature, w->message);
}

PendingWarning **collect_warnings(Parser *p, PendingWarning **list)
{
    PendingWarning **saved = p->collect;
    p->collect = list;
    return saved;
}

void stop_collecting(Parser *p, PendingWarning **saved)
{
    p->collect = saved;
}

/* The arguments of a feature: a block, or values (with optional commas between them). */
/* feature -> WORD ['{' {token} '}' | value {[','] value}] */
void skip_arguments(Parser *p, const Token *word)
{
    Token *t = lookahead(p);
    if (t->kind == TK_LBRACE) {
        /* the block is read token by token (directives and macros run, as in POV-Ray), and
         * its identifiers must exist, as POV-Ray would find; a function's parameters are
         * the exception, names of its own */
        Token open = *next(p);
        int depth = 1;
        const char *params[MAX_PARAMS];
        int n_params = 0;
        enter_level(p);
        while (depth > 0) {
            Token k = *next(p);
            if (k.kind == TK_EOF)
                perr(p, &open,
                     "'{' of this %s is never closed ('}' expected before the end of "
                     "the file)",
                     token_text(p, word));
            if (k.kind == TK_LBRACE)
                depth++;
            else if (k.kind == TK_RBRACE)
                depth--;
            else if (k.kind == TK_KEYWORD && k.kw == KW_FUNCTION &&
                     lookahead(p)->kind == TK_LPAREN) {
                Token lp = *next(p);
                while (lookahead(p)->kind != TK_RPAREN && lookahead(p)->kind != TK_EOF) {
                    Token *a = next_name(p);
                    if (a->kind == TK_IDENT && n_params < MAX_PARAMS)
                        params[n_params++] = intern(p, a->src->text + a->start, a->len);
                }
                expect_close(p, TK_RPAREN, &lp); /* taken as '(' was: the nesting stays even */
            } else if (k.kind == TK_IDENT && !lookup(p, &k)) {
                const char *name = intern(p, k.src->text + k.start, k.len);
                bool param = false;
                for (int i = 0; i < n_params && !param; i++)
                    param = params[i] == name;
                if (!param)
                    perr(p, &k, "unknown identifier '%s' in %s", name, token_text(p, word));
            }
        }
        leave_level(p);
        return;
    }
    while (starts_expression(p, lookahead(p))) {
        (void)parse_value(p);
        accept(p, TK_COMMA);
    }
}

void skip_feature(Parser *p, const Token *word, const char *where, const char *instead)
{
    const char *name = token_text(p, word);
    skip_arguments(p, word);
    feature_warning(p, word, name, "'%s'%s%s is not rendered by nullray: %s", name,
                    where ? " in " : "", where ? where : "", instead);
}

static bool word_in(const Token *t, const char *const *words, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (strlen(words[i]) == t->len && memcmp(t->src->text + t->start, words[i], t->len) == 0)
            return true;
    return false;
}

bool is_object_word(const Token *t)
{
    /* objects nullray renders (cone, disc, triangle ...) are keywords, not among these */
    static const char *const objects[] = {
        "bicubic_patch", "blob",           "cubic",         "difference", "height_field",
        "intersection",  "isosurface",     "julia_fractal", "lathe",      "light_group",
        "merge",         "ovus",           "parametric",    "poly",       "polygon",
        "polynomial",    "prism",          "quadric",       "quartic",    "sor",
        "sphere_sweep",  "superellipsoid", "text",          "torus"};
    return t->kind == TK_UNSUPPORTED && word_in(t, objects, sizeof objects / sizeof *objects);
}

bool is_feature_word(const Token *t)
{
    return t->kind == TK_UNSUPPORTED || t->kind == TK_KEYWORD;
}

bool unknown_item(Parser *p, const Token *k, const char *where, const char *instead)
{
    if (k->kind == TK_IDENT) { /* lookup() reports what the identifier holds */
        Symbol *s = lookup(p, k);
        return s && s->kind == SYM_OPAQUE;
    }
    if (!is_feature_word(k))
        return false;
    skip_feature(p, k, where, instead);
    return true;
}

bool starts_statement(const Token *t)
{
    if (is_object_word(t) || starts_object(t))
        return true;
    if (t->kind != TK_KEYWORD)
        return false;
    switch (t->kw) {
    case KW_CAMERA:
    case KW_LIGHT_SOURCE:
    case KW_GLOBAL_SETTINGS:
    case KW_BACKGROUND:
        return true;
    default:
        return false;
    }
}
