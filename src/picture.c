/* picture.c: reading pictures for the scene (see picture.h): PNG through libpng's classic
 * interface (so that a palette stays indices and 16 bits stay 16 bits, as POV-Ray reads them,
 * and the file's numbers come undecoded), PGM and PPM by hand. Never renders. */
#include "config.h"

#include "picture.h"

#include <math.h>
#include <png.h>
#include <stdbool.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_SIDE = 1 << 15 };

static int picture_kind(FILE *f);

/* POV-Ray's RGBColour::Greyscale weights */
static double grey(double r, double g, double b)
{
    return 0.297 * r + 0.589 * g + 0.114 * b;
}

static const char *png_heights(FILE *f, Arena *arena, int *w, int *h, float **out)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        png_destroy_read_struct(&png, &info, NULL);
        return "out of memory reading the PNG";
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        return "the PNG file is damaged";
    }
    png_init_io(png, f);
    png_set_user_limits(png, MAX_SIDE, MAX_SIDE);
    png_read_png(png, info, PNG_TRANSFORM_PACKING | PNG_TRANSFORM_STRIP_ALPHA, NULL);
    int width = (int)png_get_image_width(png, info), height = (int)png_get_image_height(png, info);
    int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
    png_bytepp rows = png_get_rows(png, info);
    float *v = arena_alloc_raw(arena, (size_t)width * (size_t)height * sizeof *v);
    if (!v) {
        png_destroy_read_struct(&png, &info, NULL);
        return "out of memory reading the PNG";
    }
    double top = depth == 16 ? 65535.0 : (double)((1 << depth) - 1);
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++) {
            const png_byte *px = rows[y];
            double value;
            if (type == PNG_COLOR_TYPE_PALETTE) {
                value = px[x] * 256.0;
            } else if (type == PNG_COLOR_TYPE_GRAY) {
                double g = depth == 16 ? px[2 * x] * 256 + px[2 * x + 1] : px[x];
                value = (float)(g / top) * 65535.0f; /* in floats, as POV-Ray computes it */
            } else {                                 /* RGB */
                double c[3];
                for (int k = 0; k < 3; k++)
                    c[k] = depth == 16 ? (px[6 * x + 2 * k] * 256 + px[6 * x + 2 * k + 1]) / top
                                       : px[3 * x + k] / top;
                value =
                    depth == 16 ? grey(c[0], c[1], c[2]) * 65535.0 : (c[0] * 256.0 + c[1]) * 255.0;
            }
            v[(size_t)y * width + x] = (float)(int)value; /* POV-Ray's HF_VAL truncates */
        }
    png_destroy_read_struct(&png, &info, NULL);
    *w = width, *h = height, *out = v;
    return NULL;
}

/* A PNM header number, skipping white space and # comments. */
static int pnm_number(FILE *f)
{
    int c = fgetc(f);
    for (;;) {
        while (c == ' ' || c == '\t' || c == '\r' || c == '\n')
            c = fgetc(f);
        if (c != '#')
            break;
        while (c != '\n' && c != EOF)
            c = fgetc(f);
    }
    long n = 0;
    if (c < '0' || c > '9')
        return -1;
    while (c >= '0' && c <= '9' && n < 1 << 20) {
        n = n * 10 + (c - '0');
        c = fgetc(f);
    }
    return (int)n;
}

static const char *pnm_heights(FILE *f, int kind, Arena *arena, int *w, int *h, float **out)
{
    int width = pnm_number(f), height = pnm_number(f), maxval = pnm_number(f);
    if (width < 1 || height < 1 || width > MAX_SIDE || height > MAX_SIDE || maxval < 1 ||
        maxval > 65535)
        return "the PGM/PPM header is not valid";
    bool colour = kind == '3' || kind == '6', binary = kind == '5' || kind == '6';
    float *v = arena_alloc_raw(arena, (size_t)width * (size_t)height * sizeof *v);
    if (!v)
        return "out of memory reading the picture";
    for (long i = 0; i < (long)width * height; i++) {
        double c[3] = {0, 0, 0};
        for (int k = 0; k < (colour ? 3 : 1); k++) {
            int n;
            if (binary && maxval < 256)
                n = fgetc(f);
            else if (binary)
                n = fgetc(f) << 8, n |= fgetc(f);
            else
                n = pnm_number(f);
            if (n < 0)
                return "the PGM/PPM file ends early";
            c[k] = (double)n / maxval;
        }
        double value = !colour        ? (float)c[0] * 65535.0f
                       : maxval > 255 ? grey(c[0], c[1], c[2]) * 65535.0
                                      : (c[0] * 256.0 + c[1]) * 255.0;
        v[i] = (float)(int)value;
    }
    *w = width, *h = height, *out = v;
    return NULL;
}

const char *picture_heights(const char *path, Arena *arena, int *width, int *height,
                            float **heights)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return "cannot open the picture";
    int kind = picture_kind(f);
    const char *err = kind == 'P' ? png_heights(f, arena, width, height, heights)
                      : kind      ? pnm_heights(f, kind, arena, width, height, heights)
                                  : PICTURE_UNSUPPORTED;
    fclose(f);
    return err;
}

static const char *png_texels(FILE *f, Arena *arena, Picture *pic)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        png_destroy_read_struct(&png, &info, NULL);
        return "out of memory reading the PNG";
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        return "the PNG file is damaged";
    }
    png_init_io(png, f);
    png_set_user_limits(png, MAX_SIDE, MAX_SIDE);
    png_read_info(png, info);
    bool palette = png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE;
    /* a palette stays indices (POV-Ray's per-index filter and transmit need them), small
     * greys become 8 bits, transparency alpha, 16 bits stay 16 */
    if (palette) {
        png_set_packing(png);
    } else {
        png_set_expand(png);
        png_set_packing(png);
    }
    png_read_update_info(png, info);
    int width = (int)png_get_image_width(png, info), height = (int)png_get_image_height(png, info);
    int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
    int channels = png_get_channels(png, info);
    size_t row_bytes = png_get_rowbytes(png, info);
    png_bytep data = arena_alloc_raw(arena, row_bytes * (size_t)height);
    png_bytepp rows = arena_alloc_raw(arena, (size_t)height * sizeof *rows);
    float *t = arena_alloc_raw(arena, (size_t)width * height * PICTURE_TEXEL * sizeof *t);
    unsigned char *index = palette ? arena_alloc_raw(arena, (size_t)width * height) : NULL;
    if (!data || !rows || !t || (palette && !index)) {
        png_destroy_read_struct(&png, &info, NULL);
        return "out of memory reading the PNG";
    }
    for (int y = 0; y < height; y++)
        rows[y] = data + (size_t)y * row_bytes;
    png_read_image(png, rows);
    int intent;
    double g = 0;
    if (png_get_sRGB(png, info, &intent)) {
        pic->encoding = PICTURE_SRGB;
    } else if (png_get_gAMA(png, info, &g) && g > 0) {
        pic->encoding = fabs(g - 1) < 1e-4 ? PICTURE_LINEAR : PICTURE_GAMMA;
        pic->file_gamma = g;
    } else {
        pic->encoding = PICTURE_SRGB;
    }
    png_colorp plte = NULL;
    int n_plte = 0, n_trns = 0;
    png_bytep trns = NULL;
    if (palette) {
        png_get_PLTE(png, info, &plte, &n_plte);
        png_get_tRNS(png, info, &trns, &n_trns, NULL);
    }
    pic->alpha = palette ? n_trns > 0 : (type & PNG_COLOR_MASK_ALPHA) != 0;
    double top = depth == 16 ? 65535.0 : 255.0;
    bool colour = (type & PNG_COLOR_MASK_COLOR) != 0;
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++) {
            float *out = t + PICTURE_TEXEL * ((size_t)y * width + x);
            out[3] = out[4] = 0.0f;
            if (palette) {
                int i = rows[y][x];
                index[(size_t)y * width + x] = (unsigned char)i;
                png_color c = i < n_plte ? plte[i] : (png_color){0, 0, 0};
                out[0] = c.red / 255.0f, out[1] = c.green / 255.0f, out[2] = c.blue / 255.0f;
                if (i < n_trns)
                    out[4] = 1 - trns[i] / 255.0f;
                continue;
            }
            const png_byte *px = rows[y] + (size_t)x * channels * (depth == 16 ? 2 : 1);
            double c[4];
            for (int k = 0; k < channels && k < 4; k++)
                c[k] = (depth == 16 ? px[2 * k] * 256 + px[2 * k + 1] : px[k]) / top;
            out[0] = (float)c[0];
            out[1] = (float)(colour ? c[1] : c[0]);
            out[2] = (float)(colour ? c[2] : c[0]);
            if (pic->alpha)
                out[4] = (float)(1 - c[colour ? 3 : 1]);
        }
    png_destroy_read_struct(&png, &info, NULL);
    pic->width = width, pic->height = height, pic->texels = t, pic->index = index;
    return NULL;
}

static const char *pnm_texels(FILE *f, int kind, Arena *arena, Picture *pic)
{
    int width = pnm_number(f), height = pnm_number(f), maxval = pnm_number(f);
    if (width < 1 || height < 1 || width > MAX_SIDE || height > MAX_SIDE || maxval < 1 ||
        maxval > 65535)
        return "the PGM/PPM header is not valid";
    bool colour = kind == '3' || kind == '6', binary = kind == '5' || kind == '6';
    float *t = arena_alloc_raw(arena, (size_t)width * height * PICTURE_TEXEL * sizeof *t);
    if (!t)
        return "out of memory reading the picture";
    for (long i = 0; i < (long)width * height; i++) {
        for (int k = 0; k < (colour ? 3 : 1); k++) {
            int n;
            if (binary && maxval < 256)
                n = fgetc(f);
            else if (binary)
                n = fgetc(f) << 8, n |= fgetc(f);
            else
                n = pnm_number(f);
            if (n < 0)
                return "the PGM/PPM file ends early";
            t[PICTURE_TEXEL * i + k] = (float)((double)n / maxval);
        }
        float *out = t + PICTURE_TEXEL * i;
        if (!colour)
            out[1] = out[2] = out[0];
        out[3] = out[4] = 0.0f;
    }
    pic->width = width, pic->height = height, pic->texels = t;
    pic->encoding = PICTURE_LINEAR;
    pic->alpha = false;
    return NULL;
}

/* The picture's kind by its first bytes: 'P' for PNG, '2' ... '6' for PNM, 0 for another. */
static int picture_kind(FILE *f)
{
    unsigned char magic[8] = {0};
    size_t n = fread(magic, 1, sizeof magic, f);
    if (n == 8 && !png_sig_cmp(magic, 0, 8)) {
        rewind(f);
        return 'P';
    }
    if (n >= 2 && magic[0] == 'P' && magic[1] >= '2' && magic[1] <= '6' && magic[1] != '4') {
        fseek(f, 2, SEEK_SET);
        return magic[1];
    }
    return 0;
}

const char *picture_texels(const char *path, Arena *arena, Picture *pic)
{
    memset(pic, 0, sizeof *pic);
    FILE *f = fopen(path, "rb");
    if (!f)
        return "cannot open the picture";
    int kind = picture_kind(f);
    const char *err = kind == 'P' ? png_texels(f, arena, pic)
                      : kind      ? pnm_texels(f, kind, arena, pic)
                                  : PICTURE_UNSUPPORTED;
    fclose(f);
    return err;
}
