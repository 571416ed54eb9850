/* parse.c: the parser's driver: memory and messages, symbols, source files, the token stream
 * with its directives, and the top-level statements that build the Scene of scene.h. The
 * rules live in files by grammar area, each function under its rule (grammar/nsc.ebnf says
 * the same, rule by rule): parse_directive.c, parse_expr.c, parse_object.c, parse_texture.c,
 * parse_media.c, parse_camera.c; parse_int.h is what they share.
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

#include "csg.h"
#include "parse_int.h"

enum { MAX_FILE_BYTES = 64 << 20, MAX_LIST = 1 << 20 };

/* ---- memory and messages ---- */

static int memory_limit_mib(const ParseOptions *opt)
{
    return opt->memory_limit_mib > 0 ? opt->memory_limit_mib : PARSE_MEMORY_LIMIT_MIB;
}

static noreturn void out_of_memory(Parser *p)
{
    if (p->n_frames > 0)
        perr(p, &p->tok, "the scene needs more than %d MiB of memory (objects copied too often?)",
             memory_limit_mib(p->opt));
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

void *keep_dup(Parser *p, const void *src, size_t size)
{
    void *d = arena_alloc_raw(&p->scene->arena, size ? size : 1);
    if (!d)
        out_of_memory(p);
    if (size)
        memcpy(d, src, size);
    return d;
}

/* Interned: a loop that reads the same identifier a million times keeps one copy (the
 * spellings are bounded by the source text). */
const char *token_text(Parser *p, const Token *t)
{
    return intern(p, t->src->text + t->start, t->len);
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

const char *intern(Parser *p, const char *s, size_t n)
{
    unsigned h = 2166136261u;
    for (size_t i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    h %= NAME_BUCKETS;
    for (Name *e = p->names->bucket[h]; e; e = e->next)
        if (strncmp(e->text, s, n) == 0 && e->text[n] == '\0')
            return e->text;
    Name *e = tmp_alloc(p, sizeof *e + n + 1);
    memcpy(e->text, s, n);
    e->next = p->names->bucket[h];
    p->names->bucket[h] = e;
    return e->text;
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

Symbol *lookup_in_scope(Parser *p, int scope, const char *name)
{
    size_t n = strlen(name);
    unsigned h = hash_span(name, n);
    for (Symbol *sym = p->scopes[scope]->bucket[h]; sym; sym = sym->next)
        if (strcmp(sym->name, name) == 0)
            return sym;
    return NULL;
}

Symbol *lookup_name(Parser *p, const char *name)
{
    return follow_ref(lookup_span(p, name, strlen(name)));
}

Symbol *follow_ref(Symbol *s)
{
    while (s && s->kind == SYM_REF)
        s = s->u.ref;
    return s;
}

Symbol *lookup_binding(Parser *p, const Token *ident)
{
    if (ident->binding)
        return ident->binding;
    if (ident->kind != TK_IDENT)
        return NULL;
    return follow_ref(lookup_span(p, ident->src->text + ident->start, ident->len));
}

Symbol *lookup(Parser *p, const Token *ident)
{
    Symbol *s = lookup_binding(p, ident);
    if (s && s->kind == SYM_UNSET)
        perr(p, ident, "this element of array '%s' is read before anything was assigned to it",
             token_text(p, ident));
    if (s && s->pending) /* it holds features nullray does not render: now it is used */
        report_pending(p, s->pending);
    if (s && s->deprecated) {
        pwarn(p, ident, "%s", s->deprecated);
        s->deprecated = NULL; /* once */
    }
    return s;
}

Symbol *declare(Parser *p, int scope, const char *name)
{
    size_t n = strlen(name);
    unsigned h = hash_span(name, n);
    Scope *sc = p->scopes[scope];
    for (Symbol *sym = sc->bucket[h]; sym; sym = sym->next)
        if (strcmp(sym->name, name) == 0)
            return sym;
    Symbol *sym = p->free_symbols;
    if (sym) {
        p->free_symbols = sym->next;
        memset(sym, 0, sizeof *sym);
    } else {
        sym = tmp_alloc(p, sizeof *sym);
    }
    sym->name = intern(p, name, n);
    sym->next = sc->bucket[h];
    sc->bucket[h] = sym;
    return sym;
}

void undeclare(Parser *p, const char *name)
{
    unsigned h = hash_span(name, strlen(name));
    for (int i = p->n_scopes - 1; i >= 0; i--)
        for (Symbol **link = &p->scopes[i]->bucket[h]; *link; link = &(*link)->next)
            if (strcmp((*link)->name, name) == 0) {
                *link = (*link)->next;
                return;
            }
}

/* Scopes are reused by depth, and a finished macro call's symbols go back to a free list, so
 * a loop that calls a macro a million times does not grow the parse. They go there only when
 * the top-level directive that made them is done (release_symbols): until then a rule may
 * still hold one (a function named by the last token of a macro's body, whose call's
 * arguments end that macro; a reference to a local passed along), and it must stay whole. */
static void push_scope(Parser *p)
{
    int i = p->n_scopes;
    Scope *sc = p->scope_pool[i];
    if (sc)
        memset(sc, 0, sizeof *sc);
    else
        sc = p->scope_pool[i] = tmp_alloc(p, sizeof *sc);
    p->scopes[p->n_scopes++] = sc;
}

static void pop_scope(Parser *p, bool recycle)
{
    Scope *sc = p->scopes[--p->n_scopes];
    if (!recycle) {
        p->scope_pool[p->n_scopes] = NULL; /* symbols may still point into it: keep it */
        return;
    }
    for (int b = 0; b < SCOPE_BUCKETS; b++)
        for (Symbol *sym = sc->bucket[b], *next; sym; sym = next) {
            next = sym->next;
            sym->next = p->dying_symbols;
            p->dying_symbols = sym;
        }
}

void release_symbols(Parser *p)
{
    while (p->dying_symbols) {
        Symbol *sym = p->dying_symbols;
        p->dying_symbols = sym->next;
        sym->next = p->free_symbols;
        p->free_symbols = sym;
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

Frame *push_frame(Parser *p, FrameKind kind, Source *src)
{
    if (p->n_frames >= MAX_FRAMES)
        perr(p, &p->tok, "too many files and macro calls open at once (more than %d)", MAX_FRAMES);
    Frame *f = &p->frames[p->n_frames++];
    memset(f, 0, sizeof *f);
    f->kind = kind;
    f->src = src;
    f->cond_base = p->n_cond;
    lex_init(&f->lx, src);
    push_scope(p);
    if (kind == FRAME_FILE)
        p->n_includes++;
    else
        p->n_macro_calls++;
    return f;
}

void pop_frame(Parser *p)
{
    Frame *f = &p->frames[p->n_frames - 1];
    pop_scope(p, f->kind == FRAME_MACRO);
    if (f->kind == FRAME_FILE)
        p->n_includes--;
    else
        p->n_macro_calls--;
    p->n_frames--;
}

static void push_source(Parser *p, Source *src, const char *real_path)
{
    Frame *f = push_frame(p, FRAME_FILE, src);
    f->real_path = real_path ? (char *)real_path : NULL;
}

static void hash_source(Parser *p, const char *text, size_t len)
{
    uint64_t h = p->scene->source_hash ? p->scene->source_hash : 0xcbf29ce484222325ull;
    for (size_t i = 0; i < len; i++)
        h = (h ^ (unsigned char)text[i]) * 0x100000001b3ull;
    h = (h ^ 0xff) * 0x100000001b3ull; /* where one file ends and the next begins */
    p->scene->source_hash = h;
}

static const ParseFile *memory_file(const Parser *p, const char *path)
{
    for (int i = 0; i < p->opt->n_files; i++)
        if (strcmp(p->opt->files[i].name, path) == 0)
            return &p->opt->files[i];
    return NULL;
}

bool is_file(Parser *p, const char *path)
{
    if (memory_file(p, path))
        return true;
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

char *read_input(Parser *p, const char *path, size_t *len)
{
    const ParseFile *mf = memory_file(p, path);
    if (mf) {
        if (mf->len >= MAX_FILE_BYTES) {
            errno = EFBIG;
            return NULL;
        }
        char *text = tmp_alloc(p, mf->len + 1);
        memcpy(text, mf->text, mf->len);
        text[mf->len] = '\0';
        *len = mf->len;
        hash_source(p, text, *len);
        return text;
    }
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    errno = 0;
    char *text = read_stream(p, f, len);
    int err = errno ? errno : EFBIG;
    fclose(f);
    errno = err;
    if (text)
        hash_source(p, text, *len);
    return text;
}

void require_disk_file(Parser *p, const Token *at, const char *path, const char *what)
{
    if (memory_file(p, path))
        perr(p, at, "the %s '%s' is held in memory, and its reader takes files on disk only", what,
             path);
    struct SceneFile **link = &p->scene->library_files;
    for (; *link; link = &(*link)->next)
        if (strcmp((*link)->path, path) == 0)
            return;
    struct SceneFile *f = keep_alloc(p, sizeof *f);
    size_t n = strlen(path) + 1;
    char *copy = keep_alloc(p, n);
    memcpy(copy, path, n);
    f->path = copy;
    f->next = NULL;
    *link = f;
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
const char *find_picture(Parser *p, const Token *at, const char *name)
{
    const char *path = find_include(p, name);
    /* POV-Ray, given a name without its extension, tries its picture types' extensions */
    static const char *const extensions[] = {".png",  ".ppm", ".pgm", ".tga",  ".jpg",
                                             ".jpeg", ".gif", ".tif", ".tiff", ".bmp",
                                             ".exr",  ".hdr", ".iff", ".sys"};
    for (size_t i = 0; !path && i < sizeof extensions / sizeof *extensions; i++) {
        char *with = tmp_alloc(p, strlen(name) + 8);
        strcpy(with, name);
        strcat(with, extensions[i]);
        path = find_include(p, with);
    }
    if (!path)
        perr(p, at,
             "cannot find the picture '%s' (searched beside the scene, the -L folders and "
             "POV-Ray's include folder)",
             name);
    require_disk_file(p, at, path, "picture");
    return path;
}

const char *find_include(Parser *p, const char *name)
{
    if (memory_file(p, name))
        return name;
    const char *pov = p->opt->pov_include_dir ? p->opt->pov_include_dir : PARSE_POV_INCLUDE_DIR;
    if (p->opt->sandbox) { /* POV-Ray's own include files, and nothing else on disk */
        if (name[0] == '/' || strstr(name, ".."))
            return NULL;
        const char *path = join_path(p, pov, name);
        return exists(path) ? path : NULL;
    }
    if (name[0] == '/')
        return exists(name) ? name : NULL;
    const char *path = join_path(p, p->frames[p->n_frames - 1].src->dir, name);
    if (exists(path))
        return path;
    for (int i = 0; i < p->opt->n_lib_dirs; i++) {
        path = join_path(p, p->opt->lib_dirs[i], name);
        if (exists(path))
            return path;
    }
    path = join_path(p, pov, name);
    return exists(path) ? path : NULL;
}

/* include -> '#include' string */
void directive_include(Parser *p, const Token *at)
{
    Token nt = *peek(p);
    const char *name = parse_string_expr(p, "'#include'");
    const char *path = find_include(p, name);
    if (!path && !strchr(name, '.')) { /* POV-Ray tries the name with ".inc" too */
        size_t n = strlen(name);
        char *with = tmp_alloc(p, n + 5);
        memcpy(with, name, n);
        memcpy(with + n, ".inc", 5);
        path = find_include(p, with);
    }
    if (!path)
        perr(p, &nt, "cannot find include file '%s'", name);
    if (!is_file(p, path))
        perr(p, &nt, "include file '%s' is not a regular file", path);
    char real[PATH_MAX];
    const char *real_copy = NULL;
    if (realpath(path, real)) {
        char *rc = tmp_alloc(p, strlen(real) + 1);
        strcpy(rc, real);
        real_copy = rc;
    }
    if (p->n_includes >= MAX_INCLUDE_DEPTH) {
        /* A file may include itself behind a guard (#ifndef), so re-entry is allowed; one that
         * never stops shows up here, and is named as the cycle it is. */
        for (int i = 0; real_copy && i < p->n_frames; i++)
            if (p->frames[i].real_path && strcmp(p->frames[i].real_path, real_copy) == 0)
                perr(p, &nt,
                     "include cycle: '%s' includes itself (through %s), more than %d "
                     "files deep",
                     name, p->frames[p->n_frames - 1].src->name, MAX_INCLUDE_DEPTH - 1);
        perr(p, at, "too many nested include files (more than %d)", MAX_INCLUDE_DEPTH - 1);
    }
    size_t len = 0;
    char *text = read_input(p, path, &len);
    if (!text)
        perr(p, &nt, "cannot read include file '%s': %s (the limit is %d MiB)", path,
             strerror(errno), MAX_FILE_BYTES >> 20);
    Source *src = tmp_alloc(p, sizeof *src);
    src->name = path;
    src->dir = dir_of(p, path);
    src->text = text;
    src->len = len;
    src->includer = p->frames[p->n_frames - 1].src;
    src->include_line = at->line;
    unread_pushback(p); /* what follows the name belongs after the included file */
    push_source(p, src, real_copy);
}

/* ---- the token stream ---- */

void check_conds_closed(Parser *p)
{
    Frame *f = &p->frames[p->n_frames - 1];
    if (p->n_cond > f->cond_base) {
        CondFrame *c = &p->cond[p->n_cond - 1];
        perr(p, &c->at, "'#end' expected (to close '%s' at line %d) before the end of the file",
             token_text(p, &c->at), c->at.line);
    }
}

/* The #end that closes the macro call being read runs even in lookahead: the body's end is
 * where its value ends (`#declare A = F();` reads past it for the ';'). */
static bool ends_macro_call(Parser *p, const Token *t)
{
    const Frame *f = &p->frames[p->n_frames - 1];
    return t->kind == TK_DIRECTIVE && t->kw == KW_END && f->kind == FRAME_MACRO &&
           p->n_cond == f->cond_base && t->src == f->src && t->start == f->macro->end;
}

/* The next token after directives, macro calls and array subscripts. Lookahead runs them
 * too, as POV-Ray's tokenizer does, except while p->hold_directives is set (the top level of
 * a declared value or a directive's string, where POV-Ray ends the expression at a '#'
 * instead): then a directive is left unrun and a macro uncalled, given back to run when
 * next() takes it. */
static Token *next_token(Parser *p, bool is_lookahead)
{
    bool run_directives = !is_lookahead || p->hold_depth != p->nest;
    for (;;) {
        Token t;
        if (p->n_back > 0) {
            t = p->back[--p->n_back];
        } else {
            Frame *f = &p->frames[p->n_frames - 1];
            t = lex_next(&f->lx);
            if (t.kind == TK_ERROR)
                perr(p, &t, "%s", t.text);
            if (t.kind == TK_EOF)
                check_conds_closed(p);
        }
        p->tok = t;
        /* An included file ends when next() takes its end, not when lookahead sees it, so an
         * #include just before it still nests inside it. */
        if (t.kind == TK_EOF && p->n_frames > 1 && !is_lookahead) {
            pop_frame(p);
            continue;
        }
        if (t.kind == TK_DIRECTIVE && (run_directives || ends_macro_call(p, &t))) {
            directive(p);
            continue;
        }
        if (t.kind == TK_IDENT && !t.binding) {
            Symbol *s = follow_ref(lookup_span(p, t.src->text + t.start, t.len));
            /* held, a macro is called when next() takes its name: `#declare S = "a" M(S)`
             * calls M after S is declared, as POV-Ray does */
            if (s && s->kind == SYM_MACRO && p->no_macro == 0 && run_directives) {
                invoke_macro(p, s->u.macro, &t);
                continue;
            }
            if (s && s->kind == SYM_ARRAY && p->no_subscript == 0)
                subscript(p, &t, s);
        }
        if (!is_lookahead && !p->tok.nested) { /* each bracket counts once, when taken */
            TokKind k = p->tok.kind;
            if (k == TK_LBRACE || k == TK_LPAREN || k == TK_LBRACKET)
                p->nest++;
            else if (k == TK_RBRACE || k == TK_RPAREN || k == TK_RBRACKET)
                p->nest--;
            p->tok.nested = 1;
        }
        return &p->tok;
    }
}

int begin_hold(Parser *p)
{
    int saved = p->hold_depth;
    p->hold_depth = p->nest;
    return saved;
}

void end_hold(Parser *p, int saved)
{
    p->hold_depth = saved;
}

Token *next_name(Parser *p)
{
    p->no_macro++;
    Token *t = next_token(p, true);
    p->no_macro--;
    return t;
}

void unread_pushback(Parser *p)
{
    if (p->n_back == 0)
        return;
    Frame *f = &p->frames[p->n_frames - 1];
    const Token *first = &p->back[p->n_back - 1];
    for (int i = 0; i < p->n_back; i++)
        if (p->back[i].src != f->src || p->back[i].start < first->start)
            perr(p, first, "internal error: tokens read ahead cannot be given back here");
    lex_seek(&f->lx, (LexMark){first->start, first->start - (size_t)(first->col - 1), first->line});
    p->n_back = 0;
}

Token *next(Parser *p)
{
    return next_token(p, false);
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
    Token *t = next_token(p, true);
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

void expect_close(Parser *p, TokKind kind, const Token *open)
{
    Token *c = next(p);
    if (c->kind != kind)
        perr(p, c, "%s expected (to close %s at line %d), found %s", lex_kind_name(kind),
             lex_kind_name(open->kind), open->line, describe(p, c));
}

/* The '{' that opens a block, after its keyword. */
Token open_block(Parser *p, const char *what)
{
    Token *t = next(p);
    if (t->kind != TK_LBRACE)
        perr(p, t, "'{' expected after '%s', found %s", what, describe(p, t));
    return *t;
}

/* Lua's check_match: the error names the brace it should close, and the end of file points
 * at the brace that was left open. Called with the offending token current. */
noreturn void unclosed(Parser *p, const Token *open, const char *what)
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

/* ---- growable lists (in the temporary arena until copied into the scene) ---- */

void *list_push(Parser *p, List *l, const Token *at)
{
    if (l->n >= MAX_LIST)
        perr(p, at, "more than %d items in one list", MAX_LIST);
    if (l->n == l->cap) {
        int cap = l->cap ? l->cap * 2 : 8;
        /* not zeroed: the old items are copied, each new one zeroed as it is pushed */
        void *items = arena_alloc_raw(&p->tmp, (size_t)cap * l->size);
        if (!items)
            out_of_memory(p);
        if (l->n)
            memcpy(items, l->items, (size_t)l->n * l->size);
        l->items = items;
        l->cap = cap;
    }
    void *slot = (char *)l->items + (size_t)l->n++ * l->size;
    memset(slot, 0, l->size);
    return slot;
}

void *list_keep(Parser *p, const List *l)
{
    return l->n ? keep_dup(p, l->items, (size_t)l->n * l->size) : NULL;
}

/* ---- top level ---- */

/* global_settings -> 'global_settings' '{' {'assumed_gamma' float | 'max_trace_level' int
 *                    | 'ambient_light' colour | 'nullray_lights' IDENT (* pov or physical *)
 *                    | feature} '}' */
static void parse_global_settings(Parser *p, Scene *scene)
{
    Token open = open_block(p, "global_settings");
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_ASSUMED_GAMMA) {
            double gamma = parse_float(p);
            if (!(gamma > 0))
                perr(p, &kt, "assumed_gamma must be positive");
            if (p->gamma_given) /* POV-Ray keeps the first */
                pwarn(p, &kt, "a second assumed_gamma is ignored, as in POV-Ray");
            else
                scene->assumed_gamma = gamma;
            p->gamma_given = true;
        } else if (k->kind == TK_KEYWORD && k->kw == KW_MAX_TRACE_LEVEL) {
            scene->max_trace_level = parse_int(p, "max_trace_level");
            if (scene->max_trace_level < 1 || scene->max_trace_level > 256)
                perr(p, &kt, "max_trace_level must be 1 to 256");
        } else if (k->kind == TK_KEYWORD && k->kw == KW_AMBIENT_LIGHT) {
            scene->ambient_light = parse_rgb(p);
        } else if (k->kind == TK_KEYWORD && k->kw == KW_NULLRAY_LIGHTS) {
            /* the two words are not reserved: a POV-Ray scene may use them as names */
            Token *m = next(p);
            const char *word = m->kind == TK_IDENT ? token_text(p, m) : "";
            if (strcmp(word, "pov") == 0)
                scene->light_model = LIGHTS_POV;
            else if (strcmp(word, "physical") == 0)
                scene->light_model = LIGHTS_PHYSICAL;
            else
                perr(p, m, "nullray_lights takes pov or physical, found %s", describe(p, m));
        } else if (!unknown_item(p, &kt, "global_settings", "ignored")) {
            unclosed(p, &open, "global_settings");
        }
    }
}

/* sky_sphere -> 'sky_sphere' '{' [SKY_SPHERE_ID] {pigment | 'emission' colour | transform
 *               | feature} '}' */
void parse_sky_sphere(Parser *p, Sky *sky)
{
    Token open = open_block(p, "sky_sphere");
    enter_level(p);
    *sky = (Sky){.emission = {1, 1, 1}};
    xform_identity(&sky->xform);
    Symbol *s = ident_of_kind(p, SYM_SKY);
    if (s)
        *sky = *s->u.sky;
    List pigments = {.size = sizeof(Pigment)};
    for (int i = 0; i < sky->n_pigments; i++) /* a declared sky's layers, then more */
        *(Pigment *)list_push(p, &pigments, &open) = sky->pigments[i];
    for (;;) {
        Affine t, ti;
        Token kt = *next(p);
        if (kt.kind == TK_RBRACE)
            break;
        if (kt.kind == TK_KEYWORD && kt.kw == KW_PIGMENT) {
            Pigment *pig = list_push(p, &pigments, &kt);
            *pig = default_texture().pigment;
            pig->colour[0] = (Colour){0, 0, 0, 0, 0};
            parse_pigment(p, pig);
            continue;
        }
        if (kt.kind == TK_KEYWORD && kt.kw == KW_EMISSION) {
            sky->emission = parse_rgb(p);
            continue;
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            xform_apply(&sky->xform, &t, &ti);
            continue;
        }
        next(p);
        if (!unknown_item(p, &kt, "a sky_sphere", "ignored"))
            unclosed(p, &open, "sky_sphere");
    }
    sky->n_pigments = pigments.n;
    sky->pigments = list_keep(p, &pigments);
    leave_level(p);
}

static bool texture_uv(const Texture *t, int depth)
{
    if (depth > 16)
        return false;
    if (t->pigment.uv || (t->below && texture_uv(t->below, depth + 1)))
        return true;
    for (int i = 0; t->map && i < t->map->n; i++)
        if (texture_uv(&t->map->textures[i], depth + 1))
            return true;
    return false;
}

/* uv_mapping needs the surface's (u, v), which nullray has on meshes only. */
static void warn_uv(Parser *p, const Object *o, const Token *at)
{
    if (!object_is_csg(o->kind) && o->kind != OBJECT_MESH && o->texture &&
        texture_uv(o->texture, 0))
        feature_warning(p, at, "uv_mapping",
                        "uv_mapping on a %s: nullray has surface (u, v) "
                        "coordinates on meshes only; its pigment is evaluated in space",
                        object_kind_name(o->kind));
    for (int i = 0; i < o->n_children; i++)
        warn_uv(p, &o->children[i], at);
}

static void warn_hidden_media(Parser *p, const Object *o, const Token *at)
{
    if (o->has_interior && o->interior.n_media > 0 && !object_is_csg(o->kind) && object_is_flat(o))
        pwarn(p, at, "this %s has media but no inside, so they are never seen%s",
              object_kind_name(o->kind),
              o->kind == OBJECT_MESH ? " (a mesh has an inside only with an inside_vector)" : "");
    else if (o->has_interior && o->interior.n_media > 0 && !o->hollow)
        pwarn(p, at,
              "this %s has media but is not hollow: POV-Ray never shows media inside a "
              "non-hollow object (add 'hollow')",
              object_is_csg(o->kind) ? object_kind_name(o->kind) : "object");
    for (int i = 0; i < o->n_children; i++)
        warn_hidden_media(p, &o->children[i], at);
}

typedef struct TopLevel {
    List objects, lights, atmosphere;
    List object_at; /* where each object starts */
    CameraSpec camera;
    Token camera_at;
} TopLevel;

/* statement -> object | light_source | camera | background | sky_sphere | global_settings
 *            | media | fog | 'default' default_body | feature | ';'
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
            case KW_LIGHT_SOURCE: {
                Light *l = list_push(p, &top->lights, &at);
                parse_light(p, l);
                if (l->looks_like) { /* its object joins the scene's */
                    Object *o = list_push(p, &top->objects, &at);
                    *(Token *)list_push(p, &top->object_at, &at) = at;
                    copy_object(p, o, l->looks_like);
                    fill_texture(p, o, NULL);
                    inherit_hollow(o, false, false);
                    l->looks_like = NULL; /* the scene's objects hold it */
                }
            }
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
            case KW_SKY_SPHERE:
                if (p->scene->sky.n_pigments > 0) /* POV-Ray keeps the last one */
                    pwarn(p, &at, "only one sky_sphere is allowed: this one replaces the first");
                parse_sky_sphere(p, &p->scene->sky);
                continue;
            case KW_GLOBAL_SETTINGS:
                parse_global_settings(p, p->scene);
                continue;
            case KW_MEDIA:
                parse_media(p, list_push(p, &top->atmosphere, &at));
                continue;
            case KW_FOG:
                if (!parse_fog(p, list_push(p, &top->atmosphere, &at)))
                    top->atmosphere.n--;
                continue;
            case KW_DEFAULT: /* POV-Ray also reads 'default { }' without its '#' */
                parse_default(p);
                continue;
            default: {
                Object *o = list_push(p, &top->objects, &at);
                if (parse_object(p, o)) {
                    for (int i = 0; i < o->n_lights; i++) /* lights in it are the scene's */
                        *(Light *)list_push(p, &top->lights, &at) = o->lights[i];
                    o->n_lights = 0;
                    /* textures and hollow flow down the finished tree, as in POV-Ray */
                    fill_texture(p, o, NULL);
                    inherit_hollow(o, false, false);
                    warn_hidden_media(p, o, &at);
                    warn_uv(p, o, &at);
                    *(Token *)list_push(p, &top->object_at, &at) = at;
                    continue;
                }
                top->objects.n--;
            }
            }
        }
        if (t->kind == TK_IDENT) {
            Symbol *s = lookup(p, t);
            if (s && s->kind == SYM_OPAQUE)
                continue; /* lookup() reported what it holds */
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
        if (is_feature_word(t) && t->kind == TK_UNSUPPORTED) { /* torus, sky_sphere, ... */
            skip_feature(p, &at, NULL, "it is left out of the render");
            continue;
        }
        if (t->kind == TK_RBRACE)
            perr(p, &at, "'}' without a matching '{'");
        perr(p, &at,
             "statement expected (an object, light_source, camera, background, "
             "global_settings or media), found %s",
             describe(p, &at));
    }
}

static void predeclare_float(Parser *p, const char *name, double v)
{
    Symbol *s = declare(p, 0, name);
    s->kind = SYM_VALUE;
    s->u.val.dim = 1;
    s->u.val.v[0] = v;
}

/* POV-Ray's front end declares these before the scene is read (identifiers, not keywords:
 * a scene may redeclare them); `nullray` lets a scene tell nullray from POV-Ray. */
static void predeclare(Parser *p, const Source *main_src)
{
    const ParseOptions *o = p->opt;
    predeclare_float(p, "nullray", 1.0);
    predeclare_float(p, "clock_delta", o->clock_delta);
    predeclare_float(p, "initial_clock", o->initial_clock);
    predeclare_float(p, "final_clock", o->final_clock);
    predeclare_float(p, "initial_frame", o->initial_frame);
    predeclare_float(p, "final_frame", o->final_frame);
    predeclare_float(p, "frame_number", o->frame_number);
    Symbol *in = declare(p, 0, "input_file_name");
    in->kind = SYM_STRING;
    in->u.str = main_src->name ? main_src->name : "";
}

/* POV-Ray computes no media or fog inside a non-hollow object, and a ray from an eye inside
 * one starts there: a classic surprise (a plane whose inside holds the camera), said once. */
static void warn_eye_inside(Parser *p, const TopLevel *top, const Camera *cam)
{
    const Object *objects = top->objects.items;
    bool media = top->atmosphere.n > 0;
    for (int i = 0; i < top->objects.n && !media; i++)
        media = object_shows_media(&objects[i]);
    for (int i = 0; media && i < top->objects.n; i++)
        if (!objects[i].hollow && object_inside(&objects[i], cam->location)) {
            pwarn(p, &((const Token *)top->object_at.items)[i],
                  "the camera is inside this non-hollow %s: as in POV-Ray, its rays see no "
                  "media or fog until they leave it (add 'hollow')",
                  object_kind_name(objects[i].kind));
            return;
        }
}

/* Everything after setup, so that parse_source keeps no locals live across setjmp. */
static void parse_all(Parser *p, const Source *src)
{
    Scene *scene = p->scene;
    Source *main_src = tmp_alloc(p, sizeof *main_src);
    *main_src = *src;
    hash_source(p, src->text, src->len);
    push_source(p, main_src, NULL);
    if (main_src->name && strcmp(main_src->name, "<stdin>") != 0) {
        char real[PATH_MAX];
        if (realpath(main_src->name, real)) {
            char *rc = tmp_alloc(p, strlen(real) + 1);
            strcpy(rc, real);
            p->frames[0].real_path = rc;
        }
    }
    predeclare(p, main_src);

    TopLevel top = {.objects = {.size = sizeof(Object)},
                    .lights = {.size = sizeof(Light)},
                    .atmosphere = {.size = sizeof(Media)},
                    .object_at = {.size = sizeof(Token)}};
    camera_spec_init(&top.camera);
    top.camera_at = (Token){.src = main_src, .line = 1, .col = 1};
    parse_statements(p, &top);

    scene->version = p->version;
    if (!p->gamma_given && p->version < 3.7) /* POV-Ray: gamma handling off, sRGB numbers */
        scene->assumed_gamma = 0;
    scene->camera = resolve_camera(p, &top.camera, &top.camera_at);
    warn_eye_inside(p, &top, &scene->camera);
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
    p->scene->ambient_light = (Rgb){1, 1, 1};
    p->scene->light_model = LIGHTS_POV;
    /* an input may copy objects exponentially (unions of unions of declared unions): bound
     * the memory so such a scene gets a message, not the machine's whole memory */
    size_t limit = (size_t)memory_limit_mib(opt) << 20;
    p->scene->arena.limit = limit;
    p->tmp.limit = limit;
    p->nodes.limit = limit;
    p->max_loop_iterations =
        opt->max_loop_iterations > 0 ? opt->max_loop_iterations : DEFAULT_MAX_LOOP_ITERATIONS;
    p->hold_depth = -1;
    Scene *result = NULL;
    if (setjmp(p->fail) == 0) {
        p->names = tmp_alloc(p, sizeof *p->names);
        parse_all(p, src);
        result = p->scene;
    } else {
        scene_free(p->scene);
    }
    close_data_files(p, result != NULL);
    free(p->rand_streams);
    arena_free(&p->nodes);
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
