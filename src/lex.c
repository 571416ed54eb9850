/* lex.c: the .nsc lexer (see lex.h). Modelled on Lua's llex.c: one function per token class,
 * positions tracked as it goes, no allocation, no global state.
 *
 * Never parses: it does not know what a directive means, only that `#word` is one. */
#include "config.h"

#include "lex.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const keyword_names[KW_COUNT] = {[KW_NONE] = "",
#define NR_KW_NAME(name, spelling) [KW_##name] = spelling,
                                                    NR_KEYWORDS(NR_KW_NAME)
#undef NR_KW_NAME
};

/* POV-Ray 3.7's reserved words that nullray's language does not have (sorted, for bsearch).
 * Knowing them lets a scene outside the subset get "'bozo' is not supported" instead of a
 * misleading "unknown identifier". */
static const char *const pov_only_words[] = {
    "adc_bailout",
    "alpha",
    "always_sample",
    "anisotropy",
    "aoi",
    "arc_angle",
    "ascii",
    "autostop",
    "black_hole",
    "blend_gamma",
    "blend_mode",
    "brightness",
    "charset",
    "collect",
    "composite",
    "coords",
    "count",
    "cube",
    "cutaway_textures",
    "dispersion_samples",
    "dtag",
    "error_bound",
    "expand_thresholds",
    "facets",
    "falloff_angle",
    "gather",
    "global_lights",
    "gray_threshold",
    "hf_gray_16",
    "hypercomplex",
    "image_pattern",
    "importance",
    "interior_texture",
    "irid_wavelength",
    "julia_fractal",
    "light_group",
    "load_file",
    "low_error_factor",
    "material_map",
    "max_intersections",
    "max_iteration",
    "max_sample",
    "maximum_reuse",
    "mesh_camera",
    "minimum_reuse",
    "mm_per_unit",
    "nearest_count",
    "no_bump_scale",
    "no_radiosity",
    "number_of_sides",
    "number_of_tiles",
    "number_of_waves",
    "omnimax",
    "pass_through",
    "pavement",
    "photons",
    "polynomial",
    "precision",
    "pretrace_end",
    "pretrace_start",
    "prod",
    "projected_through",
    "pwr",
    "quaternion",
    "radiosity",
    "rainbow",
    "reciprocal",
    "recursion_limit",
    "save_file",
    "size",
    "slice",
    "slope_map",
    "spacing",
    "split_union",
    "sqr",
    "square",
    "srgb",
    "srgbf",
    "srgbft",
    "srgbt",
    "steps",
    "subsurface",
    "sum",
    "target",
    "thickness",
    "tiling",
    "translucency",
    "triangular",
    "utf8",
    "width",
    "xyz",
};

static int cmp_word(const char *s, size_t n, const char *word)
{
    int c = strncmp(s, word, n);
    if (c != 0)
        return c;
    return word[n] == '\0' ? 0 : -1;
}

Keyword lex_keyword(const char *s, size_t n)
{
    int lo = 1, hi = KW_COUNT - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        int c = cmp_word(s, n, keyword_names[mid]);
        if (c == 0)
            return (Keyword)mid;
        if (c < 0)
            hi = mid - 1;
        else
            lo = mid + 1;
    }
    return KW_NONE;
}

const char *lex_keyword_name(Keyword kw)
{
    return (kw > KW_NONE && kw < KW_COUNT) ? keyword_names[kw] : "?";
}

int lex_is_pov_only_word(const char *s, size_t n)
{
    int lo = 0, hi = (int)(sizeof pov_only_words / sizeof *pov_only_words) - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        int c = cmp_word(s, n, pov_only_words[mid]);
        if (c == 0)
            return 1;
        if (c < 0)
            hi = mid - 1;
        else
            lo = mid + 1;
    }
    return 0;
}

const char *lex_kind_name(TokKind kind)
{
    static const char *const names[TK_KIND_COUNT] = {
        [TK_EOF] = "end of file",
        [TK_ERROR] = "invalid token",
        [TK_NUMBER] = "number",
        [TK_STRING] = "string",
        [TK_IDENT] = "identifier",
        [TK_KEYWORD] = "keyword",
        [TK_UNSUPPORTED] = "unsupported keyword",
        [TK_DIRECTIVE] = "directive",
        [TK_LBRACE] = "'{'",
        [TK_RBRACE] = "'}'",
        [TK_LPAREN] = "'('",
        [TK_RPAREN] = "')'",
        [TK_LBRACKET] = "'['",
        [TK_RBRACKET] = "']'",
        [TK_LT] = "'<'",
        [TK_GT] = "'>'",
        [TK_LE] = "'<='",
        [TK_GE] = "'>='",
        [TK_EQ] = "'='",
        [TK_NE] = "'!='",
        [TK_COMMA] = "','",
        [TK_SEMI] = "';'",
        [TK_DOT] = "'.'",
        [TK_COLON] = "':'",
        [TK_QUESTION] = "'?'",
        [TK_PLUS] = "'+'",
        [TK_MINUS] = "'-'",
        [TK_STAR] = "'*'",
        [TK_SLASH] = "'/'",
        [TK_CARET] = "'^'",
        [TK_AMP] = "'&'",
        [TK_BAR] = "'|'",
        [TK_BANG] = "'!'",
    };
    return (kind >= 0 && kind < TK_KIND_COUNT && names[kind]) ? names[kind] : "token";
}

void lex_init(Lexer *lx, const Source *src)
{
    memset(lx, 0, sizeof *lx);
    lx->src = src;
    lx->line = 1;
}

static int peekc(const Lexer *lx, size_t ahead)
{
    size_t i = lx->pos + ahead;
    return i < lx->src->len ? (unsigned char)lx->src->text[i] : -1;
}

static void newline(Lexer *lx)
{
    lx->line++;
    lx->line_start = lx->pos;
}

static int is_ident_start(int c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
static int is_digit(int c)
{
    return c >= '0' && c <= '9';
}
static int is_ident_char(int c)
{
    return is_ident_start(c) || is_digit(c);
}

static Token make(const Lexer *lx, TokKind kind, size_t start, int line, int col)
{
    Token t = {0};
    t.kind = kind;
    t.src = lx->src;
    t.start = start;
    t.len = lx->pos - start;
    t.line = line;
    t.col = col;
    return t;
}

static Token error_token(Lexer *lx, size_t start, int line, int col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(lx->buf, sizeof lx->buf, fmt, ap);
    va_end(ap);
    Token t = make(lx, TK_ERROR, start, line, col);
    t.text = lx->buf;
    return t;
}

/* Skips blanks and comments; block comments nest, as in POV-Ray. Returns an error token for
 * an unterminated block comment, else a TK_EOF token meaning "nothing to report". */
static Token skip_space(Lexer *lx)
{
    for (;;) {
        int c = peekc(lx, 0);
        if (c == '\n') {
            lx->pos++;
            newline(lx);
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            lx->pos++;
        } else if (c == '/' && peekc(lx, 1) == '/') {
            while (peekc(lx, 0) != -1 && peekc(lx, 0) != '\n')
                lx->pos++;
        } else if (c == '/' && peekc(lx, 1) == '*') {
            size_t start = lx->pos;
            int line = lx->line, col = (int)(lx->pos - lx->line_start) + 1, depth = 0;
            do {
                int d = peekc(lx, 0);
                if (d == -1)
                    return error_token(lx, start, line, col,
                                       "unterminated comment (opened here with '/*')");
                if (d == '/' && peekc(lx, 1) == '*') {
                    depth++;
                    lx->pos += 2;
                } else if (d == '*' && peekc(lx, 1) == '/') {
                    depth--;
                    lx->pos += 2;
                } else {
                    lx->pos++;
                    if (d == '\n')
                        newline(lx);
                }
            } while (depth > 0);
        } else {
            Token none = {0};
            return none;
        }
    }
}

/* number -> digits ['.' digits] [('e'|'E') ['+'|'-'] digits] | '.' digits ... */
static Token read_number(Lexer *lx, size_t start, int line, int col)
{
    while (is_digit(peekc(lx, 0)))
        lx->pos++;
    if (peekc(lx, 0) == '.') {
        lx->pos++;
        while (is_digit(peekc(lx, 0)))
            lx->pos++;
    }
    int bad = 0;
    if (peekc(lx, 0) == 'e' || peekc(lx, 0) == 'E') {
        lx->pos++;
        if (peekc(lx, 0) == '+' || peekc(lx, 0) == '-')
            lx->pos++;
        if (!is_digit(peekc(lx, 0)))
            bad = 1;
        while (is_digit(peekc(lx, 0)))
            lx->pos++;
    }
    /* "1.2.3" or "3abc" is a typo, not two tokens: say so at the number. */
    if (is_ident_char(peekc(lx, 0)) || peekc(lx, 0) == '.')
        bad = 1;
    if (bad) {
        while (is_ident_char(peekc(lx, 0)) || peekc(lx, 0) == '.' ||
               ((peekc(lx, 0) == '+' || peekc(lx, 0) == '-') &&
                (lx->src->text[lx->pos - 1] == 'e' || lx->src->text[lx->pos - 1] == 'E')))
            lx->pos++;
        int n = (int)(lx->pos - start);
        return error_token(lx, start, line, col, "bad number '%.*s'", n > 60 ? 60 : n,
                           lx->src->text + start);
    }
    char tmp[128];
    size_t n = lx->pos - start;
    if (n >= sizeof tmp)
        return error_token(lx, start, line, col, "number too long");
    memcpy(tmp, lx->src->text + start, n);
    tmp[n] = '\0';
    errno = 0;
    double v = strtod(tmp, NULL);
    if (!isfinite(v) || errno == ERANGE) {
        if (!(errno == ERANGE && fabs(v) < 1.0))
            return error_token(lx, start, line, col, "number '%s' out of range", tmp);
        v = 0.0; /* underflow to zero is harmless */
    }
    Token t = make(lx, TK_NUMBER, start, line, col);
    t.num = v;
    return t;
}

/* string -> '"' { char | '\' escape } '"'   (a newline may stand inside, as in POV-Ray) */
static Token read_string(Lexer *lx, size_t start, int line, int col)
{
    size_t n = 0;
    lx->pos++; /* opening quote */
    for (;;) {
        int c = peekc(lx, 0);
        if (c == -1)
            return error_token(lx, start, line, col, "unterminated string");
        lx->pos++;
        if (c == '"')
            break;
        if (c == '\n') /* POV-Ray keeps a newline inside a string */
            newline(lx);
        if (c == '\\') {
            int e = peekc(lx, 0);
            if (e == -1 || e == '\n')
                return error_token(lx, start, line, col, "unterminated string");
            lx->pos++;
            switch (e) {
            case 'n':
                c = '\n';
                break;
            case 't':
                c = '\t';
                break;
            case '\\':
                c = '\\';
                break;
            case '"':
                c = '"';
                break;
            case '\'':
                c = '\'';
                break;
            case 'a':
                c = '\a';
                break;
            case 'b':
                c = '\b';
                break;
            case 'f':
                c = '\f';
                break;
            case 'r':
                c = '\r';
                break;
            case 'v':
                c = '\v';
                break;
            case 'u': { /* \uXXXX, kept as UTF-8 */
                unsigned code = 0;
                for (int i = 0; i < 4; i++) {
                    int h = peekc(lx, 0);
                    int d = h >= '0' && h <= '9'   ? h - '0'
                            : h >= 'a' && h <= 'f' ? h - 'a' + 10
                            : h >= 'A' && h <= 'F' ? h - 'A' + 10
                                                   : -1;
                    if (d < 0)
                        return error_token(lx, lx->pos, line, (int)(lx->pos - lx->line_start) + 1,
                                           "'\\u' needs four hexadecimal digits");
                    code = code * 16 + (unsigned)d;
                    lx->pos++;
                }
                if (code >= 0x80) {
                    char u[3];
                    int k = 0;
                    if (code >= 0x800) {
                        u[k++] = (char)(0xE0 | (code >> 12));
                        u[k++] = (char)(0x80 | ((code >> 6) & 0x3F));
                    } else {
                        u[k++] = (char)(0xC0 | (code >> 6));
                    }
                    u[k++] = (char)(0x80 | (code & 0x3F));
                    if (n + (size_t)k + 1 >= sizeof lx->buf)
                        return error_token(lx, start, line, col, "string longer than %zu bytes",
                                           sizeof lx->buf - 1);
                    for (int i = 0; i < k - 1; i++)
                        lx->buf[n++] = u[i];
                    c = (unsigned char)u[k - 1];
                } else {
                    c = (int)code;
                }
            } break;
            default:
                if (e >= 0x20 && e < 0x7f)
                    return error_token(lx, lx->pos - 2, line,
                                       (int)(lx->pos - 2 - lx->line_start) + 1,
                                       "unknown escape '\\%c' in string", e);
                return error_token(lx, lx->pos - 2, line, (int)(lx->pos - 2 - lx->line_start) + 1,
                                   "unknown escape (backslash, then byte 0x%02x) in string", e);
            }
        }
        if (n + 1 >= sizeof lx->buf)
            return error_token(lx, start, line, col, "string longer than %zu bytes",
                               sizeof lx->buf - 1);
        lx->buf[n++] = (char)c;
    }
    lx->buf[n] = '\0';
    Token t = make(lx, TK_STRING, start, line, col);
    t.text = lx->buf;
    return t;
}

static Token read_word(Lexer *lx, size_t start, int line, int col)
{
    while (is_ident_char(peekc(lx, 0)))
        lx->pos++;
    const char *s = lx->src->text + start;
    size_t n = lx->pos - start;
    Token t = make(lx, TK_IDENT, start, line, col);
    if ((t.kw = lex_keyword(s, n)) != KW_NONE)
        t.kind = TK_KEYWORD;
    else if (lex_is_pov_only_word(s, n))
        t.kind = TK_UNSUPPORTED;
    return t;
}

/* directive -> '#' {blank | newline | comment} word   (POV-Ray allows all three) */
static Token read_directive(Lexer *lx, size_t start, int line, int col)
{
    lx->pos++;
    Token err = skip_space(lx);
    if (err.kind == TK_ERROR)
        return err;
    if (!is_ident_start(peekc(lx, 0))) { /* a lone '#': the parser decides (POV-Ray ignores it) */
        Token t = make(lx, TK_DIRECTIVE, start, line, col);
        t.len = 1;
        t.kw = KW_NONE;
        return t;
    }
    size_t word = lx->pos;
    while (is_ident_char(peekc(lx, 0)))
        lx->pos++;
    Token t = make(lx, TK_DIRECTIVE, start, line, col);
    t.kw = lex_keyword(lx->src->text + word, lx->pos - word);
    return t;
}

LexMark lex_mark(const Lexer *lx)
{
    return (LexMark){lx->pos, lx->line_start, lx->line};
}

void lex_seek(Lexer *lx, LexMark m)
{
    lx->pos = m.pos;
    lx->line_start = m.line_start;
    lx->line = m.line;
}

Token lex_next(Lexer *lx)
{
    Token err = skip_space(lx);
    if (err.kind == TK_ERROR)
        return err;
    size_t start = lx->pos;
    int line = lx->line, col = (int)(lx->pos - lx->line_start) + 1;
    int c = peekc(lx, 0);
    if (c == -1)
        return make(lx, TK_EOF, start, line, col);
    if (is_digit(c) || (c == '.' && is_digit(peekc(lx, 1))))
        return read_number(lx, start, line, col);
    if (is_ident_start(c))
        return read_word(lx, start, line, col);
    if (c == '"')
        return read_string(lx, start, line, col);
    if (c == '#')
        return read_directive(lx, start, line, col);
    lx->pos++;
    TokKind k;
    switch (c) {
    case '{':
        k = TK_LBRACE;
        break;
    case '}':
        k = TK_RBRACE;
        break;
    case '(':
        k = TK_LPAREN;
        break;
    case ')':
        k = TK_RPAREN;
        break;
    case '[':
        k = TK_LBRACKET;
        break;
    case ']':
        k = TK_RBRACKET;
        break;
    case ',':
        k = TK_COMMA;
        break;
    case ';':
        k = TK_SEMI;
        break;
    case '.':
        k = TK_DOT;
        break;
    case ':':
        k = TK_COLON;
        break;
    case '?':
        k = TK_QUESTION;
        break;
    case '+':
        k = TK_PLUS;
        break;
    case '-':
        k = TK_MINUS;
        break;
    case '*':
        k = TK_STAR;
        break;
    case '/':
        k = TK_SLASH;
        break;
    case '^':
        k = TK_CARET;
        break;
    case '&':
        k = TK_AMP;
        break;
    case '|':
        k = TK_BAR;
        break;
    case '=':
        k = TK_EQ;
        break;
    case '<':
        k = TK_LT;
        if (peekc(lx, 0) == '=') {
            lx->pos++;
            k = TK_LE;
        }
        break;
    case '>':
        k = TK_GT;
        if (peekc(lx, 0) == '=') {
            lx->pos++;
            k = TK_GE;
        }
        break;
    case '!':
        k = TK_BANG;
        if (peekc(lx, 0) == '=') {
            lx->pos++;
            k = TK_NE;
        }
        break;
    default:
        if (c >= 0x20 && c < 0x7f)
            return error_token(lx, start, line, col, "unexpected character '%c'", c);
        return error_token(lx, start, line, col, "unexpected byte 0x%02x", c);
    }
    return make(lx, k, start, line, col);
}
