/* parse_builtin.c: the built-in functions that exist only while parsing (POV-Ray's SDL, not
 * its function VM): strings, POV-Ray's seed()/rand() stream, bitwise operations, vector
 * rotations, vturbulence, now and datetime. Values in, a value out; strings they make live in
 * the parser's temporary arena. Never renders; never allocates image memory. */
#include "config.h"

#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "noise.h"
#include "parse_int.h"

static Val float_val(double v)
{
    Val r = {0};
    r.dim = 1;
    r.v[0] = v;
    return r;
}

static Val string_val(const char *s)
{
    Val r = {0};
    r.str = s;
    return r;
}

static Val vector_val(double x, double y, double z)
{
    Val r = {0};
    r.dim = 3;
    r.v[0] = x, r.v[1] = y, r.v[2] = z;
    return r;
}

static char *new_string(Parser *p, const Token *at, size_t n)
{
    if (n > MAX_STRING_BYTES)
        perr(p, at, "string longer than %d bytes", MAX_STRING_BYTES);
    return tmp_alloc(p, n + 1);
}

static const char *need_string(Parser *p, const Token *at, const Val *v, const char *fname)
{
    if (v->dim != 0)
        perr(p, at, "'%s' needs a string here, found a %s", fname,
             v->dim == 1 ? "float" : "vector");
    return v->str;
}

static double need_number(Parser *p, const Token *at, const Val *v, const char *fname)
{
    if (v->dim != 1)
        perr(p, at, "'%s' needs a float here, found a %s", fname,
             v->dim == 0 ? "string" : "vector");
    return v->v[0];
}

static void need_vector3(const Val *v, double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = v->dim == 1 ? v->v[0] : i < v->dim ? v->v[i] : 0.0;
}

/* C's (int) of a double as POV-Ray compiles it on x86-64: out of range gives INT_MIN. */
static int32_t c_int(double v)
{
    if (!(v > -2147483649.0 && v < 2147483648.0))
        return INT32_MIN;
    return (int32_t)v;
}

/* str(F, W, P): printf's %f with width W (negative: zero-padded) and precision P (negative:
 * 6); %g when that would pass 255 characters, as POV-Ray does. */
static const char *format_float(Parser *p, const Token *at, double v, double w, double prec)
{
    char fmt[32], *f = fmt;
    int width = c_int(fmax(-1000, fmin(1000, w))), precision = c_int(prec);
    *f++ = '%';
    if (width < 0) {
        *f++ = '0';
        width = -width;
    }
    if (width > 0)
        f += snprintf(f, 8, "%d", width);
    if (precision >= 0)
        f += snprintf(f, 8, ".%d", precision > 300 ? 300 : precision);
    *f++ = 'f';
    *f = '\0';
    int n = snprintf(NULL, 0, fmt, v);
    if (n > 255) {
        n = snprintf(NULL, 0, "%g", v);
        char *s = new_string(p, at, (size_t)n);
        snprintf(s, (size_t)n + 1, "%g", v);
        return s;
    }
    char *s = new_string(p, at, (size_t)n);
    snprintf(s, (size_t)n + 1, fmt, v);
    return s;
}

static const char *join(Parser *p, const Token *at, const char *const *parts, int n,
                        const char *sep)
{
    size_t len = 0, sl = sep ? strlen(sep) : 0;
    for (int i = 0; i < n; i++)
        len += strlen(parts[i]) + (i ? sl : 0);
    char *s = new_string(p, at, len), *q = s;
    for (int i = 0; i < n; i++) {
        if (i && sl) {
            memcpy(q, sep, sl);
            q += sl;
        }
        size_t k = strlen(parts[i]);
        memcpy(q, parts[i], k);
        q += k;
    }
    *q = '\0';
    return s;
}

/* chr(N) as UTF-8 (N in 0..65535). */
static const char *character(Parser *p, const Token *at, double v)
{
    int32_t c = c_int(v);
    if (c < 0 || c > 65535)
        perr(p, at, "chr(%.6g): the code must lie in 0 ... 65535", v);
    char *s = new_string(p, at, 3), *q = s;
    if (c < 0x80) {
        *q++ = (char)c;
    } else if (c < 0x800) {
        *q++ = (char)(0xC0 | (c >> 6));
        *q++ = (char)(0x80 | (c & 0x3F));
    } else {
        *q++ = (char)(0xE0 | (c >> 12));
        *q++ = (char)(0x80 | ((c >> 6) & 0x3F));
        *q++ = (char)(0x80 | (c & 0x3F));
    }
    *q = '\0';
    return s;
}

/* Days since 2000-01-01 00:00 UTC, POV-Ray's epoch for now and datetime. */
static const time_t pov_epoch = 946684800;

static const char *datetime(Parser *p, const Token *at, double days, const char *fmt)
{
    double secs = days * 86400.0 + (double)pov_epoch;
    if (!(fabs(secs) < 1e15))
        perr(p, at, "datetime(%.6g): that time cannot be shown", days);
    time_t t = (time_t)floor(secs);
    struct tm tm;
    if (!gmtime_r(&t, &tm))
        perr(p, at, "datetime(%.6g): that time cannot be shown", days);
    char buf[512];
    size_t n = strftime(buf, sizeof buf, fmt ? fmt : "%Y-%m-%d %H:%M:%SZ", &tm);
    char *s = new_string(p, at, n);
    memcpy(s, buf, n + 1);
    return s;
}

/* POV-Ray 3.7's generator (povray-language-facts §6): a linear congruential stream per seed()
 * handle, s = s * 1812433253 + 12345 mod 2^32, values s / (2^32 - 1). */
static double pov_rand(Parser *p, const Token *at, double handle)
{
    int32_t i = c_int(handle);
    if (i < 0 || i >= p->n_rand_streams)
        perr(p, at, "rand(%.6g): not a stream made by seed()", handle);
    uint32_t s = p->rand_streams[i] * 1812433253u + 12345u;
    p->rand_streams[i] = s;
    return s / 4294967295.0;
}

static double new_stream(Parser *p, const Token *at, double seed)
{
    if (p->n_rand_streams == p->cap_rand_streams) {
        if (p->cap_rand_streams >= 1 << 24)
            perr(p, at, "more than %d random streams (seed() called in a loop?)", 1 << 24);
        int cap = p->cap_rand_streams ? p->cap_rand_streams * 2 : 16;
        uint32_t *grown = realloc(p->rand_streams, (size_t)cap * sizeof *grown);
        if (!grown)
            perr(p, at, "out of memory for random streams");
        p->rand_streams = grown;
        p->cap_rand_streams = cap;
    }
    p->rand_streams[p->n_rand_streams] = (uint32_t)c_int(seed);
    return p->n_rand_streams++;
}

/* vrotate(V, <a, b, c>): about x by a, then y by b, then z by c (degrees). */
static Val rotate_xyz(const double v[3], const double a[3])
{
    double r[3] = {v[0], v[1], v[2]};
    for (int axis = 0; axis < 3; axis++) {
        double ang = a[axis] * (M_PI / 180.0), c = cos(ang), s = sin(ang);
        int i = (axis + 1) % 3, j = (axis + 2) % 3;
        double ri = r[i] * c - r[j] * s, rj = r[i] * s + r[j] * c;
        r[i] = ri, r[j] = rj;
    }
    return vector_val(r[0], r[1], r[2]);
}

/* vaxis_rotate(V, A, deg): Rodrigues' formula about the unit axis A. */
static Val rotate_axis(Parser *p, const Token *at, const double v[3], const double a[3], double deg)
{
    double len = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(len > 0))
        perr(p, at, "vaxis_rotate about a zero-length axis");
    double k[3] = {a[0] / len, a[1] / len, a[2] / len};
    double th = deg * (M_PI / 180.0), c = cos(th), s = sin(th);
    double kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
    double kx[3] = {k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2],
                    k[0] * v[1] - k[1] * v[0]};
    double r[3];
    for (int i = 0; i < 3; i++)
        r[i] = v[i] * c + kx[i] * s + k[i] * kv * (1 - c);
    return vector_val(r[0], r[1], r[2]);
}

bool sdl_builtin_arity(Keyword kw, int *min, int *max)
{
    static const struct {
        Keyword kw;
        int min, max;
    } table[] = {
        {KW_CONCAT, 1, MAX_PARAMS},
        {KW_STR, 3, 3},
        {KW_CHR, 1, 1},
        {KW_SUBSTR, 3, 3},
        {KW_STRUPR, 1, 1},
        {KW_STRLWR, 1, 1},
        {KW_VSTR, 5, 5},
        {KW_DATETIME, 1, 2},
        {KW_STRLEN, 1, 1},
        {KW_VAL, 1, 1},
        {KW_ASC, 1, 1},
        {KW_STRCMP, 2, 2},
        {KW_FILE_EXISTS, 1, 1},
        {KW_BITWISE_AND, 1, MAX_PARAMS},
        {KW_BITWISE_OR, 1, MAX_PARAMS},
        {KW_BITWISE_XOR, 1, MAX_PARAMS},
        {KW_VROTATE, 2, 2},
        {KW_VAXIS_ROTATE, 3, 3},
        {KW_VTURBULENCE, 4, 4},
        {KW_SEED, 1, 1},
        {KW_RAND, 1, 1},
    };
    for (size_t i = 0; i < sizeof table / sizeof *table; i++)
        if (table[i].kw == kw) {
            *min = table[i].min;
            *max = table[i].max;
            return true;
        }
    return false;
}

Val sdl_builtin(Parser *p, const Token *at, Keyword kw, const Val *a, int n)
{
    const char *name = lex_keyword_name(kw);
    switch (kw) {
    case KW_CONCAT: {
        const char **parts = tmp_alloc(p, (size_t)n * sizeof *parts);
        for (int i = 0; i < n; i++)
            parts[i] = need_string(p, at, &a[i], name);
        return string_val(join(p, at, parts, n, NULL));
    }
    case KW_STR:
        return string_val(format_float(p, at, need_number(p, at, &a[0], name),
                                       need_number(p, at, &a[1], name),
                                       need_number(p, at, &a[2], name)));
    case KW_VSTR: {
        int k = c_int(need_number(p, at, &a[0], name));
        k = k < 2 ? 2 : k > 5 ? 5 : k;
        const char *sep = need_string(p, at, &a[2], name);
        double w = need_number(p, at, &a[3], name), prec = need_number(p, at, &a[4], name);
        const char *parts[5];
        for (int i = 0; i < k; i++) { /* a float is not spread over the components */
            double c = a[1].dim == 1 ? (i == 0 ? a[1].v[0] : 0.0) : i < a[1].dim ? a[1].v[i] : 0.0;
            if (a[1].dim == 0)
                perr(p, at, "'vstr' needs a vector, found a string");
            parts[i] = format_float(p, at, c, w, prec);
        }
        return string_val(join(p, at, parts, k, sep));
    }
    case KW_CHR:
        return string_val(character(p, at, need_number(p, at, &a[0], name)));
    case KW_SUBSTR: {
        const char *s = need_string(p, at, &a[0], name);
        double pos = need_number(p, at, &a[1], name), len = need_number(p, at, &a[2], name);
        size_t sl = strlen(s);
        int32_t ip = c_int(pos), il = c_int(len);
        if (ip < 1 || il < 0 || (size_t)ip + (size_t)il - 1 > sl)
            perr(p, at, "substr(\"%.40s\", %.6g, %.6g): the part lies outside the string", s, pos,
                 len);
        char *r = new_string(p, at, (size_t)il);
        memcpy(r, s + ip - 1, (size_t)il);
        return string_val(r);
    }
    case KW_STRUPR:
    case KW_STRLWR: {
        const char *s = need_string(p, at, &a[0], name);
        size_t sl = strlen(s);
        char *r = new_string(p, at, sl);
        for (size_t i = 0; i < sl; i++)
            r[i] = (char)(kw == KW_STRUPR ? toupper((unsigned char)s[i])
                                          : tolower((unsigned char)s[i]));
        return string_val(r);
    }
    case KW_DATETIME:
        return string_val(datetime(p, at, need_number(p, at, &a[0], name),
                                   n > 1 ? need_string(p, at, &a[1], name) : NULL));
    case KW_STRLEN:
        return float_val((double)strlen(need_string(p, at, &a[0], name)));
    case KW_VAL:
        return float_val(atof(need_string(p, at, &a[0], name)));
    case KW_ASC:
        return float_val((unsigned char)need_string(p, at, &a[0], name)[0]);
    case KW_STRCMP: { /* the difference of the first codes that differ, as POV-Ray */
        const unsigned char *x = (const unsigned char *)need_string(p, at, &a[0], name);
        const unsigned char *y = (const unsigned char *)need_string(p, at, &a[1], name);
        while (*x && *x == *y)
            x++, y++;
        return float_val((double)*x - (double)*y);
    }
    case KW_FILE_EXISTS: {
        const char *path = find_include(p, need_string(p, at, &a[0], name));
        return float_val(path && is_file(p, path));
    }
    case KW_BITWISE_AND:
    case KW_BITWISE_OR:
    case KW_BITWISE_XOR: {
        int32_t r = c_int(need_number(p, at, &a[0], name));
        for (int i = 1; i < n; i++) {
            int32_t b = c_int(need_number(p, at, &a[i], name));
            r = kw == KW_BITWISE_AND ? (r & b) : kw == KW_BITWISE_OR ? (r | b) : (r ^ b);
        }
        return float_val(r);
    }
    case KW_VROTATE: {
        double v[3], ang[3];
        need_vector3(&a[0], v);
        need_vector3(&a[1], ang);
        return rotate_xyz(v, ang);
    }
    case KW_VAXIS_ROTATE: {
        double v[3], axis[3];
        need_vector3(&a[0], v);
        need_vector3(&a[1], axis);
        return rotate_axis(p, at, v, axis, need_number(p, at, &a[2], name));
    }
    case KW_VTURBULENCE: {
        double lambda = need_number(p, at, &a[0], name), omega = need_number(p, at, &a[1], name);
        int octaves = c_int(need_number(p, at, &a[2], name));
        octaves = octaves < 1 ? 1 : octaves > 10 ? 10 : octaves;
        double pt[3], out[3];
        need_vector3(&a[3], pt);
        feature_warning(p, at, "vturbulence",
                        "vturbulence uses nullray's noise, not POV-Ray's: the displacement "
                        "has POV-Ray's scale and statistics, not its values");
        turbulence3(pt[0], pt[1], pt[2], octaves, omega, lambda, out);
        return vector_val(out[0], out[1], out[2]);
    }
    case KW_SEED:
        return float_val(new_stream(p, at, need_number(p, at, &a[0], name)));
    case KW_RAND:
        return float_val(pov_rand(p, at, need_number(p, at, &a[0], name)));
    default:
        perr(p, at, "internal error: '%s' is not a built-in function", name);
    }
}

double days_since_2000(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return ((double)(ts.tv_sec - pov_epoch) + ts.tv_nsec * 1e-9) / 86400.0;
}
