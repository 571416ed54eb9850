/* font.c: glyph outlines and POV-Ray's layout of them (see font.h), through FreeType. Reads
 * the font unscaled (font units, divided by its units per em), so nothing depends on hinting
 * or a pixel size. Never renders. */
#include "config.h"

#include "font.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The next code point of s, or -1 at its end; a byte that does not start valid UTF-8 is
 * Latin-1. */
static long next_code_point(const unsigned char **s)
{
    const unsigned char *p = *s;
    if (!*p)
        return -1;
    int len = p[0] < 0x80         ? 1
              : (p[0] >> 5) == 6  ? 2
              : (p[0] >> 4) == 14 ? 3
              : (p[0] >> 3) == 30 ? 4
                                  : 0;
    long c = len == 1 ? p[0] : len == 2 ? p[0] & 0x1f : len == 3 ? p[0] & 0x0f : p[0] & 0x07;
    for (int i = 1; i < len; i++) {
        if ((p[i] & 0xc0) != 0x80) {
            len = 0;
            break;
        }
        c = (c << 6) | (p[i] & 0x3f);
    }
    if (len == 0) { /* Latin-1 */
        *s = p + 1;
        return p[0];
    }
    *s = p + len;
    return c;
}

typedef struct Builder {
    Arena *arena;
    Segment2 *seg;
    int n, cap;
    double scale, dx, dy; /* font units to em, and the glyph's place */
    double x0, y0;        /* the pen, in em */
    bool failed;
} Builder;

static void push(Builder *b, Segment2 s)
{
    if (b->n == b->cap) {
        int cap = b->cap ? 2 * b->cap : 256;
        Segment2 *grown = arena_alloc_raw(b->arena, (size_t)cap * sizeof *grown);
        if (!grown) {
            b->failed = true;
            return;
        }
        if (b->n)
            memcpy(grown, b->seg, (size_t)b->n * sizeof *grown);
        b->seg = grown;
        b->cap = cap;
    }
    b->seg[b->n++] = s;
}

static void to_em(const Builder *b, const FT_Vector *v, double *x, double *y)
{
    *x = (double)v->x * b->scale + b->dx;
    *y = (double)v->y * b->scale + b->dy;
}

static int move_to(const FT_Vector *to, void *user)
{
    Builder *b = user;
    to_em(b, to, &b->x0, &b->y0);
    return 0;
}

static int line_to(const FT_Vector *to, void *user)
{
    Builder *b = user;
    double x, y;
    to_em(b, to, &x, &y);
    if (x != b->x0 || y != b->y0) /* a zero-length edge adds nothing but rounding */
        push(b, (Segment2){{0, 0}, {0, 0}, {x - b->x0, y - b->y0}, {b->x0, b->y0}});
    b->x0 = x, b->y0 = y;
    return 0;
}

/* A quadratic Bezier p0 c p1: p0 + 2 t (c - p0) + t^2 (p0 - 2 c + p1). */
static int conic_to(const FT_Vector *control, const FT_Vector *to, void *user)
{
    Builder *b = user;
    double cx, cy, x, y;
    to_em(b, control, &cx, &cy);
    to_em(b, to, &x, &y);
    push(b, (Segment2){{0, 0},
                       {b->x0 - 2 * cx + x, b->y0 - 2 * cy + y},
                       {2 * (cx - b->x0), 2 * (cy - b->y0)},
                       {b->x0, b->y0}});
    b->x0 = x, b->y0 = y;
    return 0;
}

static int cubic_to(const FT_Vector *c1, const FT_Vector *c2, const FT_Vector *to, void *user)
{
    Builder *b = user;
    double p[4][2];
    p[0][0] = b->x0, p[0][1] = b->y0;
    to_em(b, c1, &p[1][0], &p[1][1]);
    to_em(b, c2, &p[2][0], &p[2][1]);
    to_em(b, to, &p[3][0], &p[3][1]);
    Segment2 s;
    for (int k = 0; k < 2; k++) {
        s.a[k] = p[3][k] - 3 * p[2][k] + 3 * p[1][k] - p[0][k];
        s.b[k] = 3 * p[2][k] - 6 * p[1][k] + 3 * p[0][k];
        s.c[k] = 3 * p[1][k] - 3 * p[0][k];
        s.d[k] = p[0][k];
    }
    push(b, s);
    b->x0 = p[3][0], b->y0 = p[3][1];
    return 0;
}

const char *font_outline(const char *path, const char *text, double offset_x, double offset_y,
                         Arena *arena, TextOutline *out)
{
    memset(out, 0, sizeof *out);
    FT_Library lib;
    if (FT_Init_FreeType(&lib))
        return "FreeType could not start";
    FT_Face face;
    if (FT_New_Face(lib, path, 0, &face)) {
        FT_Done_FreeType(lib);
        return "cannot read the font (not a TrueType or OpenType file?)";
    }
    if (FT_Select_Charmap(face, FT_ENCODING_UNICODE) && face->num_charmaps > 0)
        FT_Set_Charmap(face, face->charmaps[0]); /* a symbol font: its own codes */
    const char *err = NULL;
    Builder b = {.arena = arena, .scale = 1.0 / (face->units_per_EM ? face->units_per_EM : 1000)};
    int cap_pieces = 16;
    out->pieces = arena_alloc_raw(arena, (size_t)cap_pieces * sizeof *out->pieces);
    double pen_x = 0, pen_y = 0; /* POV-Ray's total_offset */
    FT_UInt last = 0;
    const unsigned char *s = (const unsigned char *)text;
    FT_Outline_Funcs funcs = {move_to, line_to, conic_to, cubic_to, 0, 0};
    for (int i = 0; out->pieces && !b.failed; i++) {
        long code = next_code_point(&s);
        if (code < 0)
            break;
        FT_UInt glyph = FT_Get_Char_Index(face, (FT_ULong)code);
        if (glyph == 0)
            out->missing_glyphs++;
        if (FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP)) {
            err = "a glyph of the font cannot be read";
            break;
        }
        FT_GlyphSlot g = face->glyph;
        FT_BBox box = {0, 0, 0, 0};
        if (g->format == FT_GLYPH_FORMAT_OUTLINE && g->outline.n_points > 0)
            FT_Outline_Get_CBox(&g->outline, &box);
        double lsb = (double)g->metrics.horiBearingX, advance = (double)g->metrics.horiAdvance;
        double place_x, place_y;
        if (i == 0) { /* its left edge at the origin */
            place_x = -(double)box.xMin * b.scale;
            place_y = 0;
            pen_x = (advance - lsb) * b.scale;
        } else {
            double kern = 0;
            FT_Vector k;
            if (FT_HAS_KERNING(face) && !FT_Get_Kerning(face, last, glyph, FT_KERNING_UNSCALED, &k))
                kern = fmax((double)k.x, -(double)face->units_per_EM);
            place_x = pen_x + (lsb - (double)box.xMin + kern) * b.scale;
            place_y = pen_y;
            pen_x += (advance + kern) * b.scale;
        }
        pen_x += offset_x;
        pen_y += offset_y;
        last = glyph;
        if (g->format != FT_GLYPH_FORMAT_OUTLINE || g->outline.n_contours == 0)
            continue; /* a space: advance only */
        int first = b.n;
        b.dx = place_x, b.dy = place_y;
        if (FT_Outline_Decompose(&g->outline, &funcs, &b)) {
            err = "a glyph's outline cannot be read";
            break;
        }
        if (b.n == first)
            continue;
        if (out->n_pieces == cap_pieces) {
            SweepPiece *grown = arena_alloc_raw(arena, (size_t)(2 * cap_pieces) * sizeof *grown);
            if (!grown) {
                b.failed = true;
                break;
            }
            memcpy(grown, out->pieces, (size_t)out->n_pieces * sizeof *grown);
            out->pieces = grown;
            cap_pieces *= 2;
        }
        SweepPiece *pc = &out->pieces[out->n_pieces++];
        pc->first = first;
        pc->n = b.n - first;
        pc->umin = (double)box.xMin * b.scale + place_x;
        pc->umax = (double)box.xMax * b.scale + place_x;
        pc->vmin = (double)box.yMin * b.scale + place_y;
        pc->vmax = (double)box.yMax * b.scale + place_y;
    }
    if (!err && (b.failed || !out->pieces))
        err = "out of memory reading the font";
    out->segments = b.seg;
    out->n_segments = b.n;
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
    return err;
}
