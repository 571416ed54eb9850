/* parse_datafile.c: POV-Ray's data files: #fopen, #read, #write, #fclose.
 *
 * A file opened for reading is read whole and lexed with the scene's own lexer (its values
 * are numbers, vectors and strings separated by commas). A file opened for writing goes to a
 * temporary name beside it and takes its real name when closed (or when the parse ends
 * well), so a failed parse leaves no half-written file; writing is allowed only below the
 * scene's folder or the current one. Never renders; never allocates image memory. */
#include "config.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "parse_int.h"

struct DataFile {
    DataFile *next; /* the parse's open files */
    const char *name;
    bool reading;
    Source src; /* reading: the whole file */
    Lexer lx;
    FILE *out; /* writing: the temporary file, renamed to path when closed */
    char *path, *tmp_path;
    bool closed; /* by #fclose or at its end: any other name for it is refused */
};

static void open_for_reading(Parser *p, DataFile *df, const Token *at, const char *name)
{
    const char *path = find_include(p, name);
    if (!path || !is_file(p, path))
        perr(p, at, "cannot find data file '%s' to read", name);
    size_t len = 0;
    char *text = read_input(p, path, &len);
    if (!text)
        perr(p, at, "cannot read data file '%s': %s", path, strerror(errno));
    df->src.name = path;
    df->src.dir = ".";
    df->src.text = text;
    df->src.len = len;
    lex_init(&df->lx, &df->src);
}

/* Is dir (a real path) at or below base? */
static bool below(const char *dir, const char *base)
{
    size_t n = strlen(base);
    return strncmp(dir, base, n) == 0 && (dir[n] == '\0' || dir[n] == '/' || n == 1);
}

static void open_for_writing(Parser *p, DataFile *df, const Token *at, const char *name,
                             bool append)
{
    if (p->opt->sandbox)
        perr(p, at, "'#fopen %s' for writing: this parse may not write files", name);
    const char *scene_dir = p->frames[0].src->dir ? p->frames[0].src->dir : ".";
    size_t n = strlen(scene_dir) + strlen(name) + 2;
    char *path = tmp_alloc(p, n);
    if (name[0] == '/')
        snprintf(path, n, "%s", name);
    else
        snprintf(path, n, "%s/%s", scene_dir, name);
    char *slash = strrchr(path, '/');
    char parent[PATH_MAX], real_parent[PATH_MAX], real_scene[PATH_MAX], real_cwd[PATH_MAX];
    snprintf(parent, sizeof parent, "%.*s", (int)(slash - path), path);
    if (!realpath(parent[0] ? parent : "/", real_parent))
        perr(p, at, "cannot write '%s': its folder does not exist", name);
    bool allowed = (realpath(scene_dir, real_scene) && below(real_parent, real_scene)) ||
                   (getcwd(real_cwd, sizeof real_cwd) && below(real_parent, real_cwd));
    if (!allowed)
        perr(p, at,
             "'#fopen %s' would write outside the scene's folder and the current one: nullray "
             "writes data files only below those",
             name);
    df->path = path;
    df->tmp_path = tmp_alloc(p, strlen(path) + 16);
    sprintf(df->tmp_path, "%s.nullray-tmp", path);
    df->out = fopen(df->tmp_path, "wb");
    if (!df->out)
        perr(p, at, "cannot write '%s': %s", df->tmp_path, strerror(errno));
    if (append) { /* the old contents first, so that the rename keeps them */
        FILE *old = fopen(path, "rb");
        if (old) {
            char buf[8192];
            size_t got;
            while ((got = fread(buf, 1, sizeof buf, old)) > 0)
                fwrite(buf, 1, got, df->out);
            fclose(old);
        }
    }
}

static void unlink_file(Parser *p, DataFile *df)
{
    for (DataFile **link = &p->open_files; *link; link = &(*link)->next)
        if (*link == df) {
            *link = df->next;
            return;
        }
}

/* Closes a file: a written one takes its real name. */
static bool finish_file(DataFile *df, bool keep)
{
    bool ok = true;
    if (df->out) {
        ok = fclose(df->out) == 0;
        df->out = NULL;
        if (keep && ok)
            ok = rename(df->tmp_path, df->path) == 0;
        else
            remove(df->tmp_path);
    }
    return ok;
}

void close_data_files(Parser *p, bool keep)
{
    for (DataFile *df = p->open_files; df; df = df->next)
        finish_file(df, keep); /* files the scene never closed are kept if it parsed */
    p->open_files = NULL;
}

static DataFile *file_of(Parser *p, const Token *t, const char *directive)
{
    Symbol *s = lookup(p, t);
    if (!s || s->kind != SYM_FILE)
        perr(p, t, "'%s' needs a file opened by #fopen, found %s", directive, describe(p, t));
    if (s->u.file->closed)
        perr(p, t, "'%s': the file '%s' was closed", directive, s->u.file->name);
    return s->u.file;
}

static void close_file(Parser *p, const Token *id, DataFile *df)
{
    df->closed = true;
    unlink_file(p, df);
    if (!finish_file(df, true))
        perr(p, id, "cannot write '%s': %s", df->path, strerror(errno));
    undeclare(p, token_text(p, id));
}

/* fopen -> '#fopen' IDENT string ('read' | 'write' | 'append') */
static void directive_fopen(Parser *p)
{
    Token id = *next_name(p);
    if (id.kind != TK_IDENT)
        perr(p, &id, "file identifier expected after '#fopen', found %s", describe(p, &id));
    Token nt = *peek(p);
    const char *name = parse_string_expr(p, "the file identifier of '#fopen'");
    Token mode = *next(p);
    if (mode.kind != TK_KEYWORD ||
        (mode.kw != KW_READ && mode.kw != KW_WRITE && mode.kw != KW_APPEND))
        perr(p, &mode, "'read', 'write' or 'append' expected after the file name, found %s",
             describe(p, &mode));
    DataFile *df = tmp_alloc(p, sizeof *df);
    df->name = name;
    df->reading = mode.kw == KW_READ;
    df->next = p->open_files;
    p->open_files = df;
    if (df->reading)
        open_for_reading(p, df, &nt, name);
    else
        open_for_writing(p, df, &nt, name, mode.kw == KW_APPEND);
    Symbol *s = declare(p, 0, token_text(p, &id)); /* always global, as in POV-Ray */
    s->kind = SYM_FILE;
    s->u.file = df;
}

/* One value of a data file: a signed number, a vector '<' ... '>' of 2 to 5, or a string.
 * False at the end of the file. */
static bool read_datum(Parser *p, DataFile *df, Val *v)
{
    Token t;
    do
        t = lex_next(&df->lx);
    while (t.kind == TK_COMMA);
    if (t.kind == TK_EOF)
        return false;
    memset(v, 0, sizeof *v);
    if (t.kind == TK_STRING) {
        size_t n = strlen(t.text);
        char *s = tmp_alloc(p, n + 1);
        memcpy(s, t.text, n + 1);
        v->str = s;
        return true;
    }
    bool vector = t.kind == TK_LT;
    int n = 0;
    for (;;) {
        if (vector || n > 0)
            t = lex_next(&df->lx);
        double sign = 1;
        while (t.kind == TK_MINUS || t.kind == TK_PLUS) {
            if (t.kind == TK_MINUS)
                sign = -sign;
            t = lex_next(&df->lx);
        }
        if (t.kind != TK_NUMBER)
            perr(p, &t, "a number, a vector or a string expected in data file '%s', found %s",
                 df->name, describe(p, &t));
        if (n == 5)
            perr(p, &t, "a vector in data file '%s' has more than 5 components", df->name);
        v->v[n++] = sign * t.num;
        if (!vector)
            break;
        t = lex_next(&df->lx);
        if (t.kind == TK_GT)
            break;
        if (t.kind != TK_COMMA)
            perr(p, &t, "',' or '>' expected in a vector in data file '%s', found %s", df->name,
                 describe(p, &t));
    }
    if (vector && n < 2)
        perr(p, &t, "a vector in data file '%s' needs at least 2 components", df->name);
    v->dim = n;
    return true;
}

/* The first IDENT is the file. */
/* read -> '#read' '(' IDENT {[','] IDENT} ')' */
static void directive_read(Parser *p)
{
    Token open = expect(p, TK_LPAREN, "'#read'");
    Token id = *next(p);
    DataFile *df = file_of(p, &id, "#read");
    if (!df->reading)
        perr(p, &id, "'#read' of a file opened for writing");
    bool at_end = false;
    for (;;) { /* commas between the items are optional, as POV-Ray reads them */
        accept(p, TK_COMMA);
        if (lookahead(p)->kind == TK_RPAREN)
            break;
        Token var = *next_name(p);
        if (var.kind != TK_IDENT)
            perr(p, &var, "identifier expected in '#read', found %s", describe(p, &var));
        Val v;
        if (at_end || !read_datum(p, df, &v)) {
            at_end = true; /* POV-Ray: the variable keeps its value, the file closes */
            continue;
        }
        Symbol *target = var.binding ? var.binding : lookup_binding(p, &var);
        if (!target)
            target = declare(p, 0, token_text(p, &var));
        if (v.dim == 0) {
            target->kind = SYM_STRING;
            target->u.str = v.str;
        } else {
            target->kind = SYM_VALUE;
            target->u.val = v;
        }
    }
    expect_close(p, TK_RPAREN, &open);
    if (at_end) /* POV-Ray: a read past the end closes the file and undefines it */
        close_file(p, &id, df);
}

static void write_binary(Parser *p, DataFile *df, const Token *at, Keyword kind, double v)
{
    static const struct {
        Keyword kw;
        int bytes;
        bool is_signed, big;
    } formats[] = {
        {KW_UINT8, 1, false, false},    {KW_SINT8, 1, true, false},
        {KW_UINT16LE, 2, false, false}, {KW_UINT16BE, 2, false, true},
        {KW_SINT16LE, 2, true, false},  {KW_SINT16BE, 2, true, true},
        {KW_SINT32LE, 4, true, false},  {KW_SINT32BE, 4, true, true},
    };
    for (size_t i = 0; i < sizeof formats / sizeof *formats; i++) {
        if (formats[i].kw != kind)
            continue;
        int bits = formats[i].bytes * 8;
        double lo = formats[i].is_signed ? -ldexp(1, bits - 1) : 0;
        double hi = formats[i].is_signed ? ldexp(1, bits - 1) - 1 : ldexp(1, bits) - 1;
        double r = floor(v + 0.5);
        r = r < lo ? lo : r > hi ? hi : r;
        if (!isfinite(v))
            perr(p, at, "a binary write of a value that is not a finite number");
        uint32_t u = (uint32_t)(int64_t)r;
        for (int b = 0; b < formats[i].bytes; b++) {
            int shift = formats[i].big ? (formats[i].bytes - 1 - b) * 8 : b * 8;
            fputc((int)((u >> shift) & 0xFF), df->out);
        }
        return;
    }
}

/* write -> '#write' '(' IDENT {[','] (expr | binary_format expr)} ')'
 * binary_format -> 'uint8' | 'sint8' | 'uint16le' | 'uint16be' | 'sint16le' | 'sint16be'
 *                | 'sint32le' | 'sint32be' */
static void directive_write(Parser *p)
{
    Token open = expect(p, TK_LPAREN, "'#write'");
    Token id = *next(p);
    DataFile *df = file_of(p, &id, "#write");
    if (df->reading)
        perr(p, &id, "'#write' to a file opened for reading");
    for (;;) {
        accept(p, TK_COMMA);
        Token at = *peek(p);
        if (at.kind == TK_RPAREN)
            break;
        if (at.kind == TK_KEYWORD &&
            (at.kw == KW_UINT8 || at.kw == KW_SINT8 || at.kw == KW_UINT16LE ||
             at.kw == KW_UINT16BE || at.kw == KW_SINT16LE || at.kw == KW_SINT16BE ||
             at.kw == KW_SINT32LE || at.kw == KW_SINT32BE)) {
            next(p);
            write_binary(p, df, &at, at.kw, parse_float(p));
            continue;
        }
        Val v = parse_value(p);
        if (v.dim == 0) {
            fputs(v.str, df->out);
        } else if (v.dim == 1) {
            fprintf(df->out, "%g", v.v[0]);
        } else {
            fputc('<', df->out);
            for (int i = 0; i < v.dim; i++)
                fprintf(df->out, i ? ",%g" : "%g", v.v[i]);
            fputs("> ", df->out);
        }
    }
    expect_close(p, TK_RPAREN, &open);
}

void directive_file(Parser *p, const Token *at)
{
    switch (at->kw) {
    case KW_FOPEN:
        directive_fopen(p);
        break;
    case KW_READ:
        directive_read(p);
        break;
    case KW_WRITE:
        directive_write(p);
        break;
    default: { /* fclose -> '#fclose' IDENT */
        Token id = *next(p);
        close_file(p, &id, file_of(p, &id, "#fclose"));
    } break;
    }
}
