/* parse.c: the .nsc parser: token stream with directives, then one function per grammar rule
 * (grammar/nsc.ebnf says the same, rule by rule), building the Scene of scene.h.
 *
 * Directives are handled where POV-Ray handles them, in the token stream: next() runs
 * `#declare`, `#if`, `#include` ... wherever they stand, and the rules above it only ever see
 * ordinary tokens. Errors unwind with longjmp to parse_source, which frees both arenas, so no
 * rule needs cleanup code. Never renders; never allocates image memory. */
#include "config.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "parse_int.h"

enum { MAX_FILE_BYTES = 64 << 20, MAX_LIST = 1 << 20, MAX_SCENE_MIB = 1024 };

/* ---- memory and messages ---- */

static noreturn void out_of_memory(Parser *p)
{
    if (p->n_files > 0)
        perr(p, &p->tok, "the scene needs more than %d MiB of memory (objects copied too often?)",
             MAX_SCENE_MIB);
    diag_plain(&p->diag, "out of memory");
    longjmp(p->fail, 1);
}

void *keep_alloc(Parser *p, size_t size)
{
    void *m = arena_alloc(&p->scene->arena, size);
    if (!m)
        out_of_memory(p);
    return m;
}

void *tmp_alloc(Parser *p, size_t size)
{
    void *m = arena_alloc(&p->tmp, size);
    if (!m)
        out_of_memory(p);
    return m;
}

static void *keep_dup(Parser *p, const void *src, size_t size)
{
    void *d = keep_alloc(p, size ? size : 1);
    if (size)
        memcpy(d, src, size);
    return d;
}

const char *token_text(Parser *p, const Token *t)
{
    char *s = tmp_alloc(p, t->len + 1);
    memcpy(s, t->src->text + t->start, t->len);
    s[t->len] = '\0';
    return s;
}

noreturn void perr(Parser *p, const Token *at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_vreport(&p->diag, 1, at->src, at->start, at->line, at->col, fmt, ap);
    va_end(ap);
    longjmp(p->fail, 1);
}

void pwarn(Parser *p, const Token *at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_vreport(&p->diag, 0, at->src, at->start, at->line, at->col, fmt, ap);
    va_end(ap);
}

const char *describe(Parser *p, const Token *t)
{
    char buf[160];
    const char *text = t->kind == TK_EOF ? "" : token_text(p, t);
    switch (t->kind) {
    case TK_EOF:
        return "end of file";
    case TK_IDENT:
        snprintf(buf, sizeof buf, "identifier '%.60s'", text);
        break;
    case TK_NUMBER:
        snprintf(buf, sizeof buf, "number %.60s", text);
        break;
    case TK_STRING:
        return "a string";
    case TK_KEYWORD:
    case TK_UNSUPPORTED:
    case TK_DIRECTIVE:
        snprintf(buf, sizeof buf, "'%.60s'", text);
        break;
    default:
        return lex_kind_name(t->kind);
    }
    char *s = tmp_alloc(p, strlen(buf) + 1);
    strcpy(s, buf);
    return s;
}

void enter_level(Parser *p)
{
    if (++p->level > MAX_NESTING)
        perr(p, &p->tok, "nesting too deep (more than %d levels)", MAX_NESTING);
}

void leave_level(Parser *p)
{
    p->level--;
}

/* ---- symbols ---- */

static unsigned hash_span(const char *s, size_t n)
{
    unsigned h = 2166136261u;
    for (size_t i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h % SCOPE_BUCKETS;
}

static Symbol *lookup_span(Parser *p, const char *s, size_t n)
{
    unsigned h = hash_span(s, n);
    for (int i = p->n_scopes - 1; i >= 0; i--)
        for (Symbol *sym = p->scopes[i]->bucket[h]; sym; sym = sym->next)
            if (strncmp(sym->name, s, n) == 0 && sym->name[n] == '\0')
                return sym;
    return NULL;
}

Symbol *lookup(Parser *p, const Token *ident)
{
    if (ident->kind != TK_IDENT)
        return NULL;
    return lookup_span(p, ident->src->text + ident->start, ident->len);
}

/* The symbol `name` in scope `scope`, new or (when redeclared) reused. */
static Symbol *declare(Parser *p, int scope, const char *name)
{
    unsigned h = hash_span(name, strlen(name));
    Scope *sc = p->scopes[scope];
    for (Symbol *sym = sc->bucket[h]; sym; sym = sym->next)
        if (strcmp(sym->name, name) == 0)
            return sym;
    Symbol *sym = tmp_alloc(p, sizeof *sym);
    sym->name = name;
    sym->next = sc->bucket[h];
    sc->bucket[h] = sym;
    return sym;
}

static void undeclare(Parser *p, const char *name)
{
    unsigned h = hash_span(name, strlen(name));
    for (int i = p->n_scopes - 1; i >= 0; i--)
        for (Symbol **link = &p->scopes[i]->bucket[h]; *link; link = &(*link)->next)
            if (strcmp((*link)->name, name) == 0) {
                *link = (*link)->next;
                return;
            }
}

/* ---- sources ---- */

static char *read_stream(Parser *p, FILE *f, size_t *len)
{
    size_t cap = 4096, n = 0;
    char *buf = tmp_alloc(p, cap);
    for (;;) {
        if (n + 1 >= cap) {
            if (cap >= MAX_FILE_BYTES)
                return NULL;
            char *bigger = tmp_alloc(p, cap * 2);
            memcpy(bigger, buf, n);
            buf = bigger;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, cap - 1 - n, f);
        n += got;
        if (got == 0)
            break;
    }
    if (ferror(f))
        return NULL;
    buf[n] = '\0';
    *len = n;
    return buf;
}

static const char *dir_of(Parser *p, const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        return ".";
    size_t n = (size_t)(slash - path);
    char *d = tmp_alloc(p, n + 2);
    memcpy(d, path, n ? n : 1);
    d[n ? n : 1] = '\0';
    return d;
}

static void push_source(Parser *p, Source *src, const char *real_path)
{
    SourceFile *f = &p->files[p->n_files++];
    memset(f, 0, sizeof *f);
    f->src = src;
    f->real_path = real_path ? (char *)real_path : NULL;
    f->cond_base = p->n_cond;
    lex_init(&f->lx, src);
    p->scopes[p->n_scopes++] = tmp_alloc(p, sizeof(Scope));
}

static bool is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static bool exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static const char *join_path(Parser *p, const char *dir, const char *name)
{
    if (strcmp(dir, ".") == 0)
        return name; /* messages then say "a.inc", not "./a.inc" */
    size_t a = strlen(dir), b = strlen(name);
    char *s = tmp_alloc(p, a + b + 2);
    memcpy(s, dir, a);
    s[a] = '/';
    memcpy(s + a + 1, name, b + 1);
    return s;
}

/* Search order: the including file's folder, then -L folders, then POV-Ray's includes. */
static const char *find_include(Parser *p, const char *name)
{
    if (name[0] == '/')
        return exists(name) ? name : NULL;
    const char *path = join_path(p, p->files[p->n_files - 1].src->dir, name);
    if (exists(path))
        return path;
    for (int i = 0; i < p->opt->n_lib_dirs; i++) {
        path = join_path(p, p->opt->lib_dirs[i], name);
        if (exists(path))
            return path;
    }
    const char *pov = p->opt->pov_include_dir ? p->opt->pov_include_dir : PARSE_POV_INCLUDE_DIR;
    path = join_path(p, pov, name);
    return exists(path) ? path : NULL;
}

/* include -> '#include' STRING */
static void directive_include(Parser *p, const Token *at)
{
    Token *t = next(p);
    Token nt = *t;
    const char *name = NULL;
    if (t->kind == TK_STRING) {
        size_t n = strlen(t->text);
        char *s = tmp_alloc(p, n + 1);
        memcpy(s, t->text, n + 1);
        name = s;
    } else if (t->kind == TK_IDENT && lookup(p, t) && lookup(p, t)->kind == SYM_STRING) {
        name = lookup(p, t)->u.str;
    } else {
        perr(p, &nt, "file name (a string) expected after '#include', found %s", describe(p, &nt));
    }
    const char *path = find_include(p, name);
    if (!path)
        perr(p, &nt, "cannot find include file '%s'", name);
    if (!is_file(path))
        perr(p, &nt, "include file '%s' is not a regular file", path);
    char real[PATH_MAX];
    const char *real_copy = NULL;
    if (realpath(path, real)) {
        char *rc = tmp_alloc(p, strlen(real) + 1);
        strcpy(rc, real);
        real_copy = rc;
    }
    if (p->n_files >= MAX_INCLUDE_DEPTH) {
        /* A file may include itself behind a guard (#ifndef), so re-entry is allowed; one that
         * never stops shows up here, and is named as the cycle it is. */
        for (int i = 0; real_copy && i < p->n_files; i++)
            if (p->files[i].real_path && strcmp(p->files[i].real_path, real_copy) == 0)
                perr(p, &nt,
                     "include cycle: '%s' includes itself (through %s), more than %d "
                     "files deep",
                     name, p->files[p->n_files - 1].src->name, MAX_INCLUDE_DEPTH - 1);
        perr(p, at, "too many nested include files (more than %d)", MAX_INCLUDE_DEPTH - 1);
    }
    FILE *f = fopen(path, "rb");
    if (!f)
        perr(p, &nt, "cannot open include file '%s': %s", path, strerror(errno));
    size_t len = 0;
    char *text = read_stream(p, f, &len);
    fclose(f);
    if (!text)
        perr(p, &nt, "cannot read include file '%s' (unreadable or larger than %d MiB)", path,
             MAX_FILE_BYTES >> 20);
    Source *src = tmp_alloc(p, sizeof *src);
    src->name = path;
    src->dir = dir_of(p, path);
    src->text = text;
    src->len = len;
    src->includer = p->files[p->n_files - 1].src;
    src->include_line = at->line;
    push_source(p, src, real_copy);
}

/* ---- the token stream ---- */

static void directive(Parser *p);

static void check_conds_closed(Parser *p)
{
    SourceFile *f = &p->files[p->n_files - 1];
    if (p->n_cond > f->cond_base) {
        CondFrame *c = &p->cond[p->n_cond - 1];
        perr(p, &c->at, "'#end' expected (to close '%s' at line %d) before the end of the file",
             token_text(p, &c->at), c->at.line);
    }
}

/* The next token after directives. run_directives false leaves a directive unrun, for
 * lookahead: it is given back and runs when next() takes it. */
static Token *next_token(Parser *p, bool run_directives)
{
    for (;;) {
        if (p->n_back > 0) {
            p->tok = p->back[--p->n_back];
            if (p->tok.kind == TK_DIRECTIVE && run_directives) {
                directive(p);
                continue;
            }
            return &p->tok;
        }
        SourceFile *f = &p->files[p->n_files - 1];
        Token t = lex_next(&f->lx);
        if (t.kind == TK_ERROR)
            perr(p, &t, "%s", t.text);
        if (t.kind == TK_EOF) {
            check_conds_closed(p);
            if (p->n_files > 1) {
                p->n_files--;
                p->n_scopes--;
                continue;
            }
        }
        p->tok = t;
        if (t.kind == TK_DIRECTIVE && run_directives) {
            directive(p);
            continue;
        }
        return &p->tok;
    }
}

Token *next(Parser *p)
{
    return next_token(p, true);
}

void push_token(Parser *p, const Token *t)
{
    if (p->n_back == (int)(sizeof p->back / sizeof *p->back))
        perr(p, t, "internal error: token pushback overflow");
    p->back[p->n_back++] = *t;
}

void unget(Parser *p)
{
    push_token(p, &p->tok);
}

Token *lookahead(Parser *p)
{
    Token *t = next_token(p, false);
    push_token(p, t);
    return t;
}

Token *peek(Parser *p)
{
    return lookahead(p);
}

bool accept(Parser *p, TokKind kind)
{
    if (lookahead(p)->kind != kind)
        return false;
    next(p);
    return true;
}

bool accept_kw(Parser *p, Keyword kw)
{
    Token *t = lookahead(p);
    if (t->kind != TK_KEYWORD || t->kw != kw)
        return false;
    next(p);
    return true;
}

Token expect(Parser *p, TokKind kind, const char *context)
{
    Token *t = next(p);
    if (t->kind != kind)
        perr(p, t, "%s expected after %s, found %s", lex_kind_name(kind), context, describe(p, t));
    return *t;
}

/* The '{' that opens a block, after its keyword. */
static Token open_block(Parser *p, const char *what)
{
    Token *t = next(p);
    if (t->kind != TK_LBRACE)
        perr(p, t, "'{' expected after '%s', found %s", what, describe(p, t));
    return *t;
}

/* Lua's check_match: the error names the brace it should close, and the end of file points
 * at the brace that was left open. Called with the offending token current. */
static noreturn void unclosed(Parser *p, const Token *open, const char *what)
{
    Token t = p->tok;
    if (t.kind == TK_EOF)
        perr(p, open, "'{' of this %s is never closed ('}' expected before the end of the file)",
             what);
    if (t.kind == TK_IDENT && !lookup(p, &t))
        perr(p, &t, "unknown identifier '%s' in %s", token_text(p, &t), what);
    if (t.kind == TK_UNSUPPORTED)
        perr(p, &t, "'%s' is not supported by nullray", token_text(p, &t));
    perr(p, &t, "'}' expected (to close '{' at line %d), found %s", open->line, describe(p, &t));
}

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

static void parse_declare(Parser *p, const Token *at, bool local);
static void parse_default(Parser *p);

/* directive -> declare | local | undef | if | ifdef | ifndef | else | elseif | end | include
 *            | version | default | macro | debug | warning | error */
static void directive(Parser *p)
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

/* ---- growable lists (in the temporary arena until copied into the scene) ---- */

typedef struct List {
    void *items;
    int n, cap;
    size_t size;
} List;

static void *list_push(Parser *p, List *l, const Token *at)
{
    if (l->n >= MAX_LIST)
        perr(p, at, "more than %d items in one list", MAX_LIST);
    if (l->n == l->cap) {
        int cap = l->cap ? l->cap * 2 : 8;
        void *items = tmp_alloc(p, (size_t)cap * l->size);
        if (l->n)
            memcpy(items, l->items, (size_t)l->n * l->size);
        l->items = items;
        l->cap = cap;
    }
    return (char *)l->items + (size_t)l->n++ * l->size;
}

static void *list_keep(Parser *p, const List *l)
{
    return l->n ? keep_dup(p, l->items, (size_t)l->n * l->size) : NULL;
}

/* ---- transforms ---- */

static void xform_identity(Xform *x)
{
    x->fwd = x->inv = affine_identity();
}

static void xform_apply(Xform *x, const Affine *t, const Affine *t_inv)
{
    x->fwd = affine_mul(t, &x->fwd);
    x->inv = affine_mul(&x->inv, t_inv);
}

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

/* transform -> 'translate' vector | 'rotate' vector | 'scale' vector
 *            | 'matrix' '<' float {',' float} '>'   (12 floats, POV-Ray's row order) */
/* Returns false (and leaves the token) when the current token starts no transform. */
static bool parse_transform(Parser *p, Affine *t, Affine *t_inv)
{
    Token *k = next(p);
    if (k->kind != TK_KEYWORD ||
        (k->kw != KW_TRANSLATE && k->kw != KW_ROTATE && k->kw != KW_SCALE && k->kw != KW_MATRIX)) {
        unget(p);
        return false;
    }
    Token at = *k;
    *t = *t_inv = affine_identity();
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
        Token open = expect(p, TK_LT, "'matrix'");
        double m[12];
        bool saved = p->no_gt;
        p->no_gt = true;
        for (int i = 0; i < 12; i++) {
            if (i > 0) {
                Token *c = next(p);
                if (c->kind != TK_COMMA)
                    perr(p, c, "'matrix' needs 12 numbers, found %d then %s", i, describe(p, c));
            }
            m[i] = parse_float(p);
        }
        p->no_gt = saved;
        Token *c = next(p);
        if (c->kind != TK_GT)
            perr(p, c, "'>' expected (to close '<' at line %d), found %s", open.line,
                 describe(p, c));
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

/* ---- colour-like things ---- */

static Texture default_texture(void)
{
    Texture t;
    memset(&t, 0, sizeof t);
    t.pigment.kind = PIGMENT_SOLID;
    xform_identity(&t.pigment.xform);
    t.finish.ambient = (Rgb){0.1, 0.1, 0.1};
    t.finish.diffuse = 0.6;
    return t;
}

static Symbol *ident_of_kind(Parser *p, SymKind kind)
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
static void parse_pigment(Parser *p, Pigment *pig)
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
static void parse_finish(Parser *p, Finish *fin)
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
static void parse_texture(Parser *p, Texture *tex)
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

/* ---- density and media ---- */

static void density_init(Density *d)
{
    memset(d, 0, sizeof *d);
    d->pattern = DENSITY_CONSTANT;
    d->constant = (Rgb){1, 1, 1};
    xform_identity(&d->xform);
    d->octaves = 6; /* POV-Ray's turbulence defaults */
    d->omega = 0.5;
    d->lambda = 2;
}

static void expect_kw(Parser *p, Keyword kw, const char *context)
{
    Token *t = next(p);
    if (t->kind != TK_KEYWORD || t->kw != kw)
        perr(p, t, "'%s' expected after %s, found %s", lex_keyword_name(kw), context,
             describe(p, t));
}

/* density_file -> 'density_file' 'df3' STRING ['interpolate' int] */
/* POV-Ray's df3: three big-endian 16-bit sizes, then the voxels, x fastest, 1, 2 or 4 bytes
 * each (the file size says which), big-endian, normalised by 255, 65535 or 4294967295. */
static void parse_df3(Parser *p, Density *d)
{
    expect_kw(p, KW_DF3, "'density_file'");
    Token nt = *next(p);
    if (nt.kind != TK_STRING)
        perr(p, &nt, "file name (a string) expected after 'density_file df3', found %s",
             describe(p, &nt));
    size_t len = strlen(nt.text);
    char *name = tmp_alloc(p, len + 1);
    memcpy(name, nt.text, len + 1);
    const char *path = find_include(p, name);
    if (!path || !is_file(path))
        perr(p, &nt, "cannot find df3 file '%s'", name);
    FILE *f = fopen(path, "rb");
    if (!f)
        perr(p, &nt, "cannot open df3 file '%s': %s", path, strerror(errno));
    size_t size = 0;
    unsigned char *data = (unsigned char *)read_stream(p, f, &size);
    fclose(f);
    if (!data)
        perr(p, &nt, "cannot read df3 file '%s'", path);
    if (size < 6)
        perr(p, &nt, "df3 file '%s' is too short for its header (%zu bytes)", path, size);
    int nx = data[0] << 8 | data[1], ny = data[2] << 8 | data[3], nz = data[4] << 8 | data[5];
    size_t voxels = (size_t)nx * ny * nz, body = size - 6;
    if (voxels == 0 || body % voxels != 0 ||
        (body / voxels != 1 && body / voxels != 2 && body / voxels != 4))
        perr(p, &nt, "df3 file '%s': %d x %d x %d voxels do not match its %zu bytes of data",
             path, nx, ny, nz, body);
    int bytes = (int)(body / voxels);
    Voxels *v = keep_alloc(p, sizeof *v);
    v->nx = nx, v->ny = ny, v->nz = nz;
    v->value = keep_alloc(p, voxels * sizeof *v->value);
    double scale = bytes == 1 ? 255.0 : bytes == 2 ? 65535.0 : 4294967295.0;
    const unsigned char *q = data + 6;
    for (size_t i = 0; i < voxels; i++, q += bytes) {
        uint32_t u = 0;
        for (int b = 0; b < bytes; b++)
            u = u << 8 | q[b];
        v->value[i] = (float)(u / scale);
        if (v->value[i] > v->max)
            v->max = v->value[i];
    }
    d->pattern = DENSITY_DF3;
    d->voxels = v;
    d->interpolate = 0;
    if (accept_kw(p, KW_INTERPOLATE)) {
        Token it = *peek(p);
        d->interpolate = parse_int(p, "interpolate");
        if (d->interpolate < 0 || d->interpolate > 2)
            perr(p, &it, "interpolate must be 0, 1 or 2");
    }
}

/* map -> ('density_map' | 'color_map' | 'colour_map') '{' { '[' float [','] colour ']' } '}' */
static void parse_map(Parser *p, Density *d, const char *what)
{
    Token open = open_block(p, what);
    List entries = {.size = sizeof(MapEntry)};
    for (;;) {
        Token *t = next(p);
        if (t->kind == TK_RBRACE)
            break;
        if (t->kind != TK_LBRACKET) {
            if (t->kind == TK_EOF)
                unclosed(p, &open, what);
            perr(p, t, "'[' (a map entry) or '}' expected in %s, found %s", what, describe(p, t));
        }
        Token lb = *t;
        MapEntry *e = list_push(p, &entries, &lb);
        Token vt = *peek(p);
        e->value = parse_float(p);
        accept(p, TK_COMMA);
        e->colour = parse_rgb(p);
        Token *c = next(p);
        if (c->kind != TK_RBRACKET)
            perr(p, c, "']' expected (to close '[' at line %d), found %s", lb.line, describe(p, c));
        if (entries.n > 256)
            perr(p, &lb, "a map has at most 256 entries");
        if (e->colour.r < 0 || e->colour.g < 0 || e->colour.b < 0)
            pwarn(p, &lb, "a negative density is clamped to 0");
        if (entries.n > 1 && e->value < e[-1].value)
            perr(p, &vt, "map entries must be in ascending order (%.6g after %.6g)", e->value,
                 e[-1].value);
    }
    if (entries.n == 0)
        perr(p, &open, "empty %s", what);
    d->n_map = entries.n;
    d->map = list_keep(p, &entries);
}

/* density -> 'density' '{' [DENSITY_ID] [pattern | colour] [map] {density_mod | transform}
 *            '}'
 * pattern -> 'spherical' | 'boxed' | 'cylindrical' | 'planar' | 'gradient' vector
 *          | 'function' body | 'bozo' | 'spotted' | 'bumps' | density_file
 * density_mod -> 'turbulence' vector | 'octaves' int | 'omega' float | 'lambda' float */
static void parse_density(Parser *p, Density *d)
{
    Token open = open_block(p, "density");
    enter_level(p);
    density_init(d);
    Symbol *s = ident_of_kind(p, SYM_DENSITY);
    if (s)
        *d = *s->u.density;
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD) {
            switch (k->kw) {
            case KW_SPHERICAL:
                d->pattern = DENSITY_SPHERICAL;
                continue;
            case KW_BOXED:
                d->pattern = DENSITY_BOXED;
                continue;
            case KW_CYLINDRICAL:
                d->pattern = DENSITY_CYLINDRICAL;
                continue;
            case KW_PLANAR:
                d->pattern = DENSITY_PLANAR;
                continue;
            case KW_GRADIENT: {
                d->pattern = DENSITY_GRADIENT;
                d->gradient = parse_vector(p);
                if (v3_length(d->gradient) == 0.0)
                    perr(p, &kt, "gradient vector must not be zero");
            }
                continue;
            case KW_FUNCTION:
                d->pattern = DENSITY_FUNCTION;
                d->function = parse_function_pattern(p);
                continue;
            case KW_DENSITY_MAP:
                parse_map(p, d, "density_map");
                continue;
            case KW_BOZO:
            case KW_SPOTTED:
            case KW_BUMPS: d->pattern = DENSITY_BOZO; continue;
            case KW_DENSITY_FILE: parse_df3(p, d); continue;
            case KW_TURBULENCE: d->turbulence = parse_vector(p); continue;
            case KW_OCTAVES:
                d->octaves = parse_int(p, "octaves");
                if (d->octaves < 1 || d->octaves > 10)
                    perr(p, &kt, "octaves must be 1 to 10");
                continue;
            case KW_OMEGA: d->omega = parse_float(p); continue;
            case KW_LAMBDA: d->lambda = parse_float(p); continue;
            case KW_COLOR_MAP:
            case KW_COLOUR_MAP:
                parse_map(p, d, lex_keyword_name(k->kw));
                continue;
            default:
                break;
            }
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            xform_apply(&d->xform, &t, &ti);
            continue;
        }
        if (starts_expression(p, &kt)) {
            d->pattern = DENSITY_CONSTANT;
            d->constant = parse_rgb(p);
            continue;
        }
        next(p);
        unclosed(p, &open, "density");
    }
    if (d->pattern == DENSITY_BOZO && d->n_map == 0)
        pwarn(p, &open, "a noise density without a density_map: nullray uses the grey ramp, "
                        "POV-Ray its colourful default map (give a map to mean the same)");
    leave_level(p);
}

static void media_init(Media *m)
{
    memset(m, 0, sizeof *m);
    m->phase = PHASE_ISOTROPIC;
    m->extinction = 1.0;
    m->sampling.method = 3; /* POV-Ray 3.7's defaults, kept for export */
    m->sampling.intervals = 1;
    m->sampling.samples_min = m->sampling.samples_max = 10;
    m->sampling.aa_level = 3;
    m->sampling.aa_threshold = 0.1;
    m->sampling.confidence = 0.9;
    m->sampling.variance = 1.0 / 128;
    m->sampling.ratio = 0.9;
}

static Media *copy_media_array(Parser *p, const Media *src, int n)
{
    Media *m = keep_dup(p, src, (size_t)n * sizeof *m);
    for (int i = 0; i < n; i++)
        m[i].density = m[i].n_density
                           ? keep_dup(p, src[i].density, (size_t)src[i].n_density * sizeof(Density))
                           : NULL;
    return m;
}

/* scattering -> 'scattering' '{' float ',' colour {'eccentricity' float | 'extinction' float} '}'
 */
static void parse_scattering(Parser *p, Media *m)
{
    Token open = open_block(p, "scattering");
    Token tt = *peek(p);
    double type_value = parse_float(p);
    int type = fabs(type_value) < 100 ? (int)type_value : 0; /* POV-Ray truncates: 1.7 is 1 */
    if (type < 1 || type > 5) {
        pwarn(p, &tt,
              "unknown scattering type %.6g: isotropic (type 1) is used, as in POV-Ray "
              "(types: 1 isotropic, 2 Mie hazy, 3 Mie murky, 4 Rayleigh, "
              "5 Henyey-Greenstein)",
              type_value);
        type = PHASE_ISOTROPIC;
    }
    m->phase = (PhaseType)type;
    expect(p, TK_COMMA, "the scattering type");
    m->scattering = parse_rgb(p);
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_ECCENTRICITY) {
            if (m->phase != PHASE_HENYEY_GREENSTEIN)
                perr(p, &kt, "'eccentricity' is only allowed with scattering type 5");
            double g = parse_float(p);
            if (!(g > -1.0 && g < 1.0))
                perr(p, &kt, "eccentricity must lie strictly between -1 and 1, found %.6g", g);
            m->eccentricity = g;
        } else if (k->kind == TK_KEYWORD && k->kw == KW_EXTINCTION) {
            m->extinction = parse_float(p);
        } else {
            unclosed(p, &open, "scattering");
        }
    }
}

static void check_non_negative(Parser *p, const Token *at, const char *what, Rgb c)
{
    if (c.r < 0 || c.g < 0 || c.b < 0)
        perr(p, at, "%s must not be negative", what);
}

/* media -> 'media' '{' [MEDIA_ID] {'absorption' colour | 'emission' colour | scattering
 *          | density | sampling | transform} '}'
 * sampling -> 'method' int | 'intervals' int | 'samples' int [',' int] | 'confidence' float
 *           | 'variance' float | 'ratio' float | 'jitter' float | 'aa_level' int
 *           | 'aa_threshold' float | 'majorant' float */
static void parse_media(Parser *p, Media *m)
{
    Token open = open_block(p, "media");
    enter_level(p);
    media_init(m);
    Symbol *s = ident_of_kind(p, SYM_MEDIA);
    if (s)
        *m = *copy_media_array(p, s->u.media, 1);
    List dens = {.size = sizeof(Density)};
    for (int i = 0; i < m->n_density; i++)
        *(Density *)list_push(p, &dens, &open) = m->density[i];
    MediaSampling *ms = &m->sampling;
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD) {
            switch (k->kw) {
            case KW_ABSORPTION:
                m->absorption = parse_rgb(p);
                check_non_negative(p, &kt, "absorption", m->absorption);
                continue;
            case KW_EMISSION:
                m->emission = parse_rgb(p);
                continue;
            case KW_SCATTERING:
                parse_scattering(p, m);
                check_non_negative(p, &kt, "scattering", m->scattering);
                continue;
            case KW_DENSITY:
                parse_density(p, list_push(p, &dens, &kt));
                continue;
            case KW_METHOD:
                ms->method = parse_int(p, "method");
                if (ms->method < 1 || ms->method > 3)
                    perr(p, &kt, "method must be 1, 2 or 3");
                ms->given |= SAMPLING_METHOD;
                continue;
            case KW_INTERVALS:
                ms->intervals = parse_int(p, "intervals");
                if (ms->intervals < 1)
                    perr(p, &kt, "intervals must be at least 1");
                ms->given |= SAMPLING_INTERVALS;
                continue;
            case KW_SAMPLES:
                ms->samples_min = ms->samples_max = parse_int(p, "samples");
                if (accept(p, TK_COMMA))
                    ms->samples_max = parse_int(p, "samples");
                if (ms->samples_min < 1 || ms->samples_max < ms->samples_min)
                    perr(p, &kt, "samples must be at least 1 (and max at least min)");
                ms->given |= SAMPLING_SAMPLES;
                continue;
            case KW_CONFIDENCE:
                ms->confidence = parse_float(p);
                ms->given |= SAMPLING_CONFIDENCE;
                continue;
            case KW_VARIANCE:
                ms->variance = parse_float(p);
                ms->given |= SAMPLING_VARIANCE;
                continue;
            case KW_RATIO:
                ms->ratio = parse_float(p);
                ms->given |= SAMPLING_RATIO;
                continue;
            case KW_JITTER:
                ms->jitter = parse_float(p);
                ms->given |= SAMPLING_JITTER;
                continue;
            case KW_AA_LEVEL:
                ms->aa_level = parse_int(p, "aa_level");
                ms->given |= SAMPLING_AA_LEVEL;
                continue;
            case KW_AA_THRESHOLD:
                ms->aa_threshold = parse_float(p);
                ms->given |= SAMPLING_AA_THRESHOLD;
                continue;
            case KW_MAJORANT: /* nullray's own: write it inside #ifdef (nullray) */
                m->majorant = parse_float(p);
                if (!(m->majorant > 0))
                    perr(p, &kt, "majorant must be positive");
                continue;
            default:
                break;
            }
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) { /* moves the densities given so far */
            for (int i = 0; i < dens.n; i++)
                xform_apply(&((Density *)dens.items)[i].xform, &t, &ti);
            continue;
        }
        next(p);
        unclosed(p, &open, "media");
    }
    m->n_density = dens.n;
    m->density = list_keep(p, &dens);
    leave_level(p);
}

/* interior -> 'interior' '{' [INTERIOR_ID] {media | 'ior' float} '}' */
static void parse_interior(Parser *p, Interior *in)
{
    Token open = open_block(p, "interior");
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_INTERIOR);
    /* a second interior adds to the first, as in POV-Ray; an identifier replaces it */
    List media = {.size = sizeof(Media)};
    const Interior *from = s ? s->u.interior : in;
    in->ior = from->ior;
    if (from->n_media) {
        Media *copy = copy_media_array(p, from->media, from->n_media);
        for (int i = 0; i < from->n_media; i++)
            *(Media *)list_push(p, &media, &open) = copy[i];
    }
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_MEDIA)
            parse_media(p, list_push(p, &media, &kt));
        else if (k->kind == TK_KEYWORD && k->kw == KW_IOR) {
            in->ior = parse_float(p);
            if (in->ior <= 0)
                perr(p, &kt, "ior must be positive");
        } else
            unclosed(p, &open, "interior");
    }
    in->n_media = media.n;
    in->media = list_keep(p, &media);
    leave_level(p);
}

/* ---- objects ---- */

static void object_init(Object *o, ObjectKind kind)
{
    memset(o, 0, sizeof *o);
    o->kind = kind;
    xform_identity(&o->xform);
    o->interior.ior = 1.0;
}

/* A deep copy in the scene's arena, so that modifying an instance leaves the declared
 * original alone. */
static void copy_object(Parser *p, Object *dst, const Object *src)
{
    *dst = *src;
    if (src->has_interior && src->interior.n_media)
        dst->interior.media = copy_media_array(p, src->interior.media, src->interior.n_media);
    if (src->n_children) {
        dst->children = keep_alloc(p, (size_t)src->n_children * sizeof *dst->children);
        for (int i = 0; i < src->n_children; i++)
            copy_object(p, &dst->children[i], &src->children[i]);
    }
}

static void transform_object(Object *o, const Affine *t, const Affine *ti)
{
    xform_apply(&o->xform, t, ti);
    if (o->has_texture)
        xform_apply(&o->texture.pigment.xform, t, ti);
    if (o->has_interior)
        for (int i = 0; i < o->interior.n_media; i++)
            for (int j = 0; j < o->interior.media[i].n_density; j++)
                xform_apply(&o->interior.media[i].density[j].xform, t, ti);
    for (int i = 0; i < o->n_children; i++)
        transform_object(&o->children[i], t, ti);
}

/* CSG members without a texture of their own wear the union's (POV-Ray's rule). */
static void fill_texture(Object *o, const Texture *tex)
{
    if (!o->has_texture) {
        o->has_texture = true;
        o->texture = *tex;
    }
    for (int i = 0; i < o->n_children; i++)
        fill_texture(&o->children[i], &o->texture);
}

/* CSG members that do not say hollow themselves follow the nearest union that does. Done
 * once on the finished top-level object, so `object { U hollow }` reaches U's members. */
static void inherit_hollow(Object *o, bool given, bool hollow)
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
        o->texture = p->default_texture;
    }
}

/* object_mods -> {pigment | finish | texture | interior | 'hollow' [bool] | 'no_shadow'
 *                | 'open' | transform} '}' */
static void parse_object_mods(Parser *p, Object *o, const Token *open, const char *what)
{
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
                parse_pigment(p, &o->texture.pigment);
                continue;
            case KW_FINISH:
                ensure_texture(p, o);
                parse_finish(p, &o->texture.finish);
                continue;
            case KW_TEXTURE:
                ensure_texture(p, o);
                parse_texture(p, &o->texture);
                continue;
            case KW_INTERIOR:
                o->has_interior = true;
                parse_interior(p, &o->interior);
                continue;
            case KW_HOLLOW:
                o->hollow = parse_bool_opt(p);
                o->hollow_set = true;
                continue;
            case KW_NO_SHADOW:
                o->no_shadow = true;
                continue;
            case KW_OPEN:
                if (o->kind != OBJECT_CYLINDER)
                    perr(p, &kt, "'open' applies to cylinders only, not to a %s", what);
                o->shape.cylinder.open = true;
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
        if (kt.kind == TK_KEYWORD && kt.kw == KW_LIGHT_SOURCE)
            perr(p, &kt, "a light_source inside an object is not supported by nullray");
        unclosed(p, open, what);
    }
}

static bool parse_object(Parser *p, Object *o);

static double positive(Parser *p, const char *what)
{
    Token at = *peek(p);
    double v = parse_float(p);
    if (!(v > 0))
        perr(p, &at, "%s must be positive, found %.6g", what, v);
    return v;
}

/* sphere -> 'sphere' '{' vector ',' float object_mods */
static void parse_sphere(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_SPHERE);
    o->shape.sphere.center = parse_vector(p);
    expect(p, TK_COMMA, "the sphere's centre");
    o->shape.sphere.radius = positive(p, "the sphere's radius");
    parse_object_mods(p, o, open, "sphere");
}

/* box -> 'box' '{' vector ',' vector object_mods */
static void parse_box(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_BOX);
    Vec3 a = parse_vector(p);
    expect(p, TK_COMMA, "the box's first corner");
    Vec3 b = parse_vector(p);
    o->shape.box.lo = v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
    o->shape.box.hi = v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
    parse_object_mods(p, o, open, "box");
}

/* plane -> 'plane' '{' vector ',' float object_mods */
static void parse_plane(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_PLANE);
    Token nt = *peek(p);
    Vec3 n = parse_vector(p);
    expect(p, TK_COMMA, "the plane's normal");
    double d = parse_float(p);
    double len = v3_length(n);
    if (!(len > 1e-12))
        perr(p, &nt, "the plane's normal must not be zero");
    o->shape.plane.normal = v3_scale(n, 1.0 / len);
    o->shape.plane.offset = d; /* along the unit normal, as POV-Ray 3.7 places it */
    parse_object_mods(p, o, open, "plane");
}

/* cylinder -> 'cylinder' '{' vector ',' vector ',' float ['open'] object_mods */
static void parse_cylinder(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_CYLINDER);
    Token bt = *peek(p);
    o->shape.cylinder.base = parse_vector(p);
    expect(p, TK_COMMA, "the cylinder's base point");
    o->shape.cylinder.cap = parse_vector(p);
    expect(p, TK_COMMA, "the cylinder's cap point");
    o->shape.cylinder.radius = positive(p, "the cylinder's radius");
    if (v3_length(v3_sub(o->shape.cylinder.cap, o->shape.cylinder.base)) < 1e-12)
        perr(p, &bt, "the cylinder's base and cap points are the same");
    parse_object_mods(p, o, open, "cylinder");
}

/* union -> 'union' '{' {object} object_mods */
static void parse_union(Parser *p, Object *o, const Token *open)
{
    object_init(o, OBJECT_UNION);
    List kids = {.size = sizeof(Object)};
    for (;;) {
        Token at = *peek(p);
        Object child;
        next(p);
        if (!parse_object(p, &child)) {
            unget(p);
            break;
        }
        *(Object *)list_push(p, &kids, &at) = child;
    }
    if (kids.n == 0)
        pwarn(p, open, "empty union");
    o->n_children = kids.n;
    o->children = list_keep(p, &kids);
    parse_object_mods(p, o, open, "union");
}

/* object -> sphere | box | plane | cylinder | union
 *         | 'object' '{' (OBJECT_ID | object) object_mods */
/* Called with the first token current; false if it starts no object. */
static bool parse_object(Parser *p, Object *o)
{
    Token k = p->tok;
    if (k.kind != TK_KEYWORD)
        return false;
    switch (k.kw) {
    case KW_SPHERE:
    case KW_BOX:
    case KW_PLANE:
    case KW_CYLINDER:
    case KW_UNION:
    case KW_OBJECT:
        break;
    default:
        return false;
    }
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
    case KW_UNION:
        parse_union(p, o, &open);
        break;
    default: {
        Token *t = next(p);
        Token tt = *t;
        Symbol *s = lookup(p, t);
        if (s && s->kind == SYM_OBJECT) {
            copy_object(p, o, s->u.object);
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

/* ---- lights ---- */

/* light_source -> 'light_source' '{' (LIGHT_ID | vector [','] colour) {light_mod} '}'
 * light_mod -> 'spotlight' | 'cylinder' | 'parallel' | 'point_at' vector | 'radius' float
 *            | 'falloff' float | 'tightness' float | 'fade_distance' float | 'fade_power' float
 *            | 'media_interaction' [bool] | 'media_attenuation' [bool] | 'shadowless'
 *            | transform */
static void parse_light(Parser *p, Light *l)
{
    Token open = open_block(p, "light_source");
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_LIGHT);
    if (s) {
        *l = *s->u.light;
    } else {
        memset(l, 0, sizeof *l);
        l->kind = LIGHT_POINT;
        l->point_at = v3(0, 0, 1);
        l->media_interaction = true;
        l->position = parse_vector(p);
        accept(p, TK_COMMA);
        l->colour = parse_rgb(p);
    }
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD) {
            switch (k->kw) {
            /* as in POV-Ray, the kind keyword sets that kind's defaults, so radius and
             * friends must follow it */
            case KW_SPOTLIGHT:
                l->kind = LIGHT_SPOT;
                l->radius = 30, l->falloff = 45, l->tightness = 0;
                continue;
            case KW_CYLINDER:
                l->kind = LIGHT_CYLINDER;
                l->radius = 0.75, l->falloff = 1, l->tightness = 0;
                continue;
            case KW_PARALLEL:
                l->parallel = true;
                continue;
            case KW_POINT_AT:
            case KW_RADIUS:
            case KW_FALLOFF:
            case KW_TIGHTNESS: {
                bool needs_spot = k->kw != KW_POINT_AT || !l->parallel;
                if (l->kind == LIGHT_POINT && needs_spot)
                    perr(p, &kt,
                         "'%s' needs a spotlight%s (write 'spotlight' or 'cylinder' "
                         "before it)",
                         lex_keyword_name(kt.kw),
                         kt.kw == KW_POINT_AT ? ", cylinder or parallel light"
                                              : " or cylinder light");
                if (kt.kw == KW_POINT_AT)
                    l->point_at = parse_vector(p);
                else if (kt.kw == KW_RADIUS)
                    l->radius = parse_float(p);
                else if (kt.kw == KW_FALLOFF)
                    l->falloff = parse_float(p);
                else
                    l->tightness = parse_float(p);
            }
                continue;
            case KW_FADE_DISTANCE:
                l->fade_distance = parse_float(p);
                if (l->fade_distance < 0)
                    perr(p, &kt, "fade_distance must not be negative");
                continue;
            case KW_FADE_POWER:
                l->fade_power = parse_float(p);
                if (l->fade_power < 0)
                    perr(p, &kt, "fade_power must not be negative");
                continue;
            case KW_MEDIA_INTERACTION:
                l->media_interaction = parse_bool_opt(p);
                continue;
            case KW_MEDIA_ATTENUATION:
                l->media_attenuation = parse_bool_opt(p);
                continue;
            case KW_SHADOWLESS:
                l->shadowless = true;
                continue;
            default:
                break;
            }
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            l->position = affine_point(&t, l->position);
            l->point_at = affine_point(&t, l->point_at);
            continue;
        }
        next(p);
        unclosed(p, &open, "light_source");
    }
    if ((l->kind != LIGHT_POINT || l->parallel) &&
        v3_length(v3_sub(l->point_at, l->position)) < 1e-12)
        perr(p, &open, "point_at must differ from the light's position");
    if (l->kind == LIGHT_SPOT && (l->radius < 0 || l->falloff > 180 || l->radius > l->falloff))
        pwarn(p, &open,
              "spotlight radius %.6g and falloff %.6g: expected 0 <= radius <= "
              "falloff <= 180 degrees",
              l->radius, l->falloff);
    leave_level(p);
}

/* ---- camera ---- */

static void camera_spec_init(CameraSpec *c)
{
    memset(c, 0, sizeof *c);
    c->direction = v3(0, 0, 1);
    c->up = v3(0, 1, 0);
    c->right = v3(1.33, 0, 0);
    c->sky = v3(0, 1, 0);
    c->look_at = v3(0, 0, 1);
    c->xform = c->xform_inv = affine_identity();
}

/* camera -> 'camera' '{' [CAMERA_ID] {camera_item} '}'
 * camera_item -> 'perspective' | 'location' vector | 'look_at' vector | 'up' vector
 *              | 'right' vector | 'sky' vector | 'direction' vector | 'angle' float | transform */
static void parse_camera(Parser *p, CameraSpec *c)
{
    Token open = open_block(p, "camera");
    Symbol *s = ident_of_kind(p, SYM_CAMERA);
    if (s)
        *c = *s->u.camera;
    else
        camera_spec_init(c);
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD) {
            switch (k->kw) {
            case KW_PERSPECTIVE:
                continue;
            case KW_LOCATION:
                c->location = parse_vector(p);
                continue;
            case KW_LOOK_AT:
                c->look_at = parse_vector(p);
                c->has_look_at = true;
                continue;
            case KW_UP:
                c->up = parse_vector(p);
                continue;
            case KW_RIGHT:
                c->right = parse_vector(p);
                continue;
            case KW_SKY:
                c->sky = parse_vector(p);
                continue;
            case KW_DIRECTION:
                c->direction = parse_vector(p);
                continue;
            case KW_ANGLE:
                c->angle = parse_float(p);
                if (!(c->angle > 0 && c->angle < 180))
                    perr(p, &kt, "camera angle must lie between 0 and 180 degrees, found %.6g",
                         c->angle);
                c->has_angle = true;
                continue;
            default:
                break;
            }
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            c->xform = affine_mul(&t, &c->xform);
            c->xform_inv = affine_mul(&c->xform_inv, &ti);
            continue;
        }
        next(p);
        unclosed(p, &open, "camera");
    }
}

/* POV-Ray 3.5+ applies the modifiers in a fixed order: angle, then look_at (keeping the
 * lengths of direction, right and up, and the handedness of right), then transforms. */
static Camera resolve_camera(Parser *p, const CameraSpec *c, const Token *at)
{
    Camera cam = {c->location, c->direction, c->right, c->up};
    if (v3_length(cam.direction) == 0 || v3_length(cam.right) == 0 || v3_length(cam.up) == 0)
        perr(p, at, "camera direction, right and up must not be zero");
    if (c->has_angle)
        cam.direction = v3_scale(v3_normalize(cam.direction),
                                 0.5 * v3_length(cam.right) / tan(c->angle * M_PI / 360.0));
    if (c->has_look_at) {
        double dl = v3_length(cam.direction), ul = v3_length(cam.up), rl = v3_length(cam.right);
        double handed = v3_dot(v3_cross(cam.up, cam.direction), cam.right);
        Vec3 d = v3_sub(c->look_at, c->location);
        if (v3_length(d) < 1e-12)
            perr(p, at, "camera look_at is the same point as its location");
        d = v3_normalize(d);
        Vec3 r = v3_cross(c->sky, d);
        if (v3_length(r) < 1e-12 * v3_length(c->sky) || v3_length(c->sky) == 0) {
            /* POV-Ray warns and keeps the given right vector */
            pwarn(p, at, "camera looks along its sky vector: the right vector is used as given");
            r = v3_sub(cam.right, v3_scale(d, v3_dot(cam.right, d)));
            if (v3_length(r) < 1e-12)
                perr(p, at, "camera right, sky and viewing direction are all parallel");
            handed = 1; /* r already carries the sign of right */
        }
        r = v3_normalize(r);
        Vec3 u = v3_normalize(v3_cross(d, r));
        cam.direction = v3_scale(d, dl);
        cam.up = v3_scale(u, ul);
        cam.right = v3_scale(r, handed >= 0 ? rl : -rl);
    }
    cam.location = affine_point(&c->xform, cam.location);
    cam.direction = affine_vector(&c->xform, cam.direction);
    cam.right = affine_vector(&c->xform, cam.right);
    cam.up = affine_vector(&c->xform, cam.up);
    return cam;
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
static void parse_declare(Parser *p, const Token *at, bool local)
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
static void parse_default(Parser *p)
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

/* ---- top level ---- */

/* global_settings -> 'global_settings' '{' {'assumed_gamma' float | 'max_trace_level' int} '}' */
static void parse_global_settings(Parser *p, Scene *scene)
{
    Token open = open_block(p, "global_settings");
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_ASSUMED_GAMMA) {
            scene->assumed_gamma = parse_float(p);
            if (!(scene->assumed_gamma > 0))
                perr(p, &kt, "assumed_gamma must be positive");
        } else if (k->kind == TK_KEYWORD && k->kw == KW_MAX_TRACE_LEVEL) {
            scene->max_trace_level = parse_int(p, "max_trace_level");
            if (scene->max_trace_level < 1 || scene->max_trace_level > 256)
                perr(p, &kt, "max_trace_level must be 1 to 256");
        } else {
            unclosed(p, &open, "global_settings");
        }
    }
}

/* fog -> 'fog' '{' {'fog_type' int | 'distance' float | colour} '}' */
/* POV-Ray's constant fog blends towards its colour as 1 - exp(-d / distance): exactly an
 * atmosphere that absorbs 1/distance and emits colour/distance, which is what it becomes. */
static void parse_fog(Parser *p, Media *m)
{
    Token open = open_block(p, "fog");
    media_init(m);
    double distance = 0;
    Rgb colour = {0, 0, 0};
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_FOG_TYPE) {
            Token vt = *peek(p);
            int type = parse_int(p, "fog_type");
            if (type != 1)
                perr(p, &vt, "fog_type %d is not supported by nullray (only constant fog, 1)",
                     type);
        } else if (k->kind == TK_KEYWORD && k->kw == KW_DISTANCE) {
            distance = parse_float(p);
            if (!(distance > 0))
                perr(p, &kt, "fog distance must be positive");
        } else if (starts_expression(p, k)) {
            unget(p);
            colour = parse_rgb(p);
        } else {
            unclosed(p, &open, "fog");
        }
    }
    if (!(distance > 0))
        perr(p, &open, "fog needs a distance");
    m->absorption = (Rgb){1 / distance, 1 / distance, 1 / distance};
    m->emission = (Rgb){colour.r / distance, colour.g / distance, colour.b / distance};
}

static void warn_hidden_media(Parser *p, const Object *o, const Token *at)
{
    if (o->has_interior && o->interior.n_media > 0 && !o->hollow)
        pwarn(p, at,
              "this %s has media but is not hollow: POV-Ray never shows media inside a "
              "non-hollow object (add 'hollow')",
              o->kind == OBJECT_UNION ? "union" : "object");
    for (int i = 0; i < o->n_children; i++)
        warn_hidden_media(p, &o->children[i], at);
}

typedef struct TopLevel {
    List objects, lights, atmosphere;
    CameraSpec camera;
    Token camera_at;
} TopLevel;

/* statement -> object | light_source | camera | background | global_settings | media | fog
 *            | ';'
 * scene -> {statement} EOF */
static void parse_statements(Parser *p, TopLevel *top)
{
    for (;;) {
        Token *t = next(p);
        Token at = *t;
        if (t->kind == TK_EOF)
            return;
        if (t->kind == TK_SEMI)
            continue;
        if (t->kind == TK_KEYWORD) {
            switch (t->kw) {
            case KW_CAMERA:
                top->camera_at = at;
                parse_camera(p, &top->camera);
                continue;
            case KW_LIGHT_SOURCE:
                parse_light(p, list_push(p, &top->lights, &at));
                continue;
            case KW_BACKGROUND: {
                Token open = open_block(p, "background");
                p->scene->background = parse_colour(p);
                if (!accept(p, TK_RBRACE)) {
                    next(p);
                    unclosed(p, &open, "background");
                }
            }
                continue;
            case KW_GLOBAL_SETTINGS:
                parse_global_settings(p, p->scene);
                continue;
            case KW_MEDIA:
                parse_media(p, list_push(p, &top->atmosphere, &at));
                continue;
            case KW_FOG: parse_fog(p, list_push(p, &top->atmosphere, &at)); continue;
            default: {
                Object *o = list_push(p, &top->objects, &at);
                if (parse_object(p, o)) {
                    /* textures and hollow flow down the finished tree, as in POV-Ray */
                    fill_texture(o, &p->default_texture);
                    inherit_hollow(o, false, false);
                    warn_hidden_media(p, o, &at);
                    continue;
                }
                top->objects.n--;
            }
            }
        }
        if (t->kind == TK_IDENT) {
            Symbol *s = lookup(p, t);
            if (!s)
                perr(p, &at, "unknown identifier '%s'", token_text(p, &at));
            if (s->kind == SYM_OBJECT)
                perr(p, &at, "'%s' is a declared object: write object { %s }", token_text(p, &at),
                     token_text(p, &at));
            if (s->kind == SYM_LIGHT)
                perr(p, &at, "'%s' is a declared light: write light_source { %s }",
                     token_text(p, &at), token_text(p, &at));
            perr(p, &at,
                 "'%s' cannot stand alone here (a statement such as an object, "
                 "light_source or camera expected)",
                 token_text(p, &at));
        }
        if (t->kind == TK_UNSUPPORTED)
            perr(p, &at, "'%s' is not supported by nullray", token_text(p, &at));
        if (t->kind == TK_RBRACE)
            perr(p, &at, "'}' without a matching '{'");
        perr(p, &at,
             "statement expected (an object, light_source, camera, background, "
             "global_settings or media), found %s",
             describe(p, &at));
    }
}

/* Everything after setup, so that parse_source keeps no locals live across setjmp. */
static void parse_all(Parser *p, const Source *src)
{
    Scene *scene = p->scene;
    Source *main_src = tmp_alloc(p, sizeof *main_src);
    *main_src = *src;
    push_source(p, main_src, NULL);
    if (main_src->name && strcmp(main_src->name, "<stdin>") != 0) {
        char real[PATH_MAX];
        if (realpath(main_src->name, real)) {
            char *rc = tmp_alloc(p, strlen(real) + 1);
            strcpy(rc, real);
            p->files[0].real_path = rc;
        }
    }
    Symbol *nr = declare(p, 0, "nullray");
    nr->kind = SYM_VALUE;
    nr->u.val.dim = 1;
    nr->u.val.v[0] = 1.0;

    TopLevel top = {.objects = {.size = sizeof(Object)},
                    .lights = {.size = sizeof(Light)},
                    .atmosphere = {.size = sizeof(Media)}};
    camera_spec_init(&top.camera);
    top.camera_at = (Token){.src = main_src, .line = 1, .col = 1};
    parse_statements(p, &top);

    scene->version = p->version;
    scene->camera = resolve_camera(p, &top.camera, &top.camera_at);
    scene->n_objects = top.objects.n;
    scene->objects = list_keep(p, &top.objects);
    scene->n_lights = top.lights.n;
    scene->lights = list_keep(p, &top.lights);
    scene->n_atmosphere = top.atmosphere.n;
    scene->atmosphere = list_keep(p, &top.atmosphere);
}

static Scene *parse_source(const Source *src, const ParseOptions *opt)
{
    Parser *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->scene = calloc(1, sizeof *p->scene);
    if (!p->scene) {
        free(p);
        return NULL;
    }
    p->opt = opt;
    p->diag.out = opt->diag;
    p->diag.quiet_warnings = opt->quiet_warnings;
    p->version = 3.7;
    p->default_texture = default_texture();
    p->scene->assumed_gamma = 1.0;
    p->scene->max_trace_level = 5;
    /* an input may copy objects exponentially (unions of unions of declared unions): bound
     * the memory so such a scene gets a message, not the machine's whole memory */
    p->scene->arena.limit = (size_t)MAX_SCENE_MIB << 20;
    p->tmp.limit = (size_t)MAX_SCENE_MIB << 20;
    Scene *result = NULL;
    if (setjmp(p->fail) == 0) {
        parse_all(p, src);
        result = p->scene;
    } else {
        scene_free(p->scene);
    }
    arena_free(&p->tmp);
    free(p);
    return result;
}

Scene *parse_string(const char *name, const char *text, const ParseOptions *opt)
{
    Source src = {0};
    src.name = name;
    src.dir = ".";
    src.text = text;
    src.len = strlen(text);
    return parse_source(&src, opt);
}

Scene *parse_file(const char *path, const ParseOptions *opt)
{
    FILE *f = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
    Diag d = {opt->diag, 0, 0, 0};
    if (!f) {
        diag_plain(&d, "cannot open '%s': %s", path, strerror(errno));
        return NULL;
    }
    size_t cap = 1 << 16, n = 0;
    char *text = malloc(cap);
    while (text) {
        if (n + 1 >= cap) {
            if (cap >= MAX_FILE_BYTES) {
                free(text);
                text = NULL;
                break;
            }
            char *bigger = realloc(text, cap * 2);
            if (!bigger) {
                free(text);
                text = NULL;
                break;
            }
            text = bigger;
            cap *= 2;
        }
        size_t got = fread(text + n, 1, cap - 1 - n, f);
        n += got;
        if (got == 0)
            break;
    }
    bool failed = !text || ferror(f);
    if (f != stdin)
        fclose(f);
    if (failed) {
        free(text);
        diag_plain(&d, "cannot read '%s' (unreadable, or larger than %d MiB)", path,
                   MAX_FILE_BYTES >> 20);
        return NULL;
    }
    text[n] = '\0';
    Source src = {0};
    src.name = strcmp(path, "-") == 0 ? "<stdin>" : path;
    src.dir = strcmp(path, "-") == 0 ? "." : NULL;
    src.text = text;
    src.len = n;
    Scene *scene;
    {
        /* the folder of the scene file is searched first by its #include lines */
        char dir[PATH_MAX];
        const char *slash = strrchr(path, '/');
        if (!src.dir) {
            if (slash && (size_t)(slash - path) < sizeof dir - 1) {
                size_t k = slash == path ? 1 : (size_t)(slash - path);
                memcpy(dir, path, k);
                dir[k] = '\0';
                src.dir = dir;
            } else {
                src.dir = ".";
            }
        }
        scene = parse_source(&src, opt);
    }
    free(text);
    return scene;
}
