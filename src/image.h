/* image.h: the rendered picture in memory, and its files.
 *
 * An Image is linear RGB floats, row 0 at the top, with an optional per-pixel variance layer
 * (the squared standard error of each pixel's mean) that tests use for their tolerances.
 * Writes OpenEXR (float, ZIP), PNG (8-bit sRGB) and PFM; reads OpenEXR and PFM; compares two
 * images. Knows files and pixels only: never sees a scene or a ray, never prints (every
 * failure comes back as a message in the caller's buffer), never exits. */
#ifndef NR_IMAGE_H
#define NR_IMAGE_H

#include <stddef.h>

#include "exact.h"

enum { IMAGE_N_SUMS = 3 };

typedef struct Image {
    int width, height;
    float *rgb;      /* width*height*3, linear, row 0 at the top */
    float *variance; /* NULL or width*height*3: per-pixel variance of the pixel's mean (its squared
                        standard error) */
    int spp; /* samples per pixel the image holds, kept in EXR files as "nullray:spp" (0: not
              * known; an interrupted render records how far it got) */
    /* All NULL, or a render's running sums (a checkpoint, for --resume; a piece, for merge):
     * per pixel and channel, width*height*3 exact sums each (exact.h), of its samples, their
     * squares, and its odd samples (render.h's RenderSums). EXR keeps them bit for bit, each
     * 128-bit integer as four 32-bit UINT channels, word 0 the lowest: nullray.sum.R.0 ...
     * nullray.sum.B.3, nullray.sum2.*, nullray.sumodd.*. Other formats leave them out. */
    ExactSum *sums[IMAGE_N_SUMS];
    char *settings; /* NULL, or what made it, for --resume and merge to check: "nullray:settings" */
    /* NULL, or the sample indices every pixel holds, "FIRST:COUNT" runs joined by commas, in
     * order ("0:64", "0:16,32:16"): "nullray:samples" */
    char *samples;
    /* A crop of a larger picture (--region): the picture's size and where this image's pixel
     * (0, 0) lies in it; display_width 0: the image is the whole picture. EXR keeps them as its
     * display and data windows; PNG and PFM write the whole picture, black outside the crop,
     * as POV-Ray writes a crop. */
    int display_width, display_height, origin_x, origin_y;
} Image;

/* The largest image image_new makes (and so the largest file image_read accepts): 2^28 pixels,
 * 3 GiB of floats, far above any render, so a corrupt header cannot ask for terabytes. */
#define IMAGE_MAX_PIXELS (1L << 28)

/* Zeroed; NULL on a bad size (below 1, or above IMAGE_MAX_PIXELS) or out of memory. */
Image *image_new(int width, int height, int with_variance);
/* Frees the sums, the settings and the samples too. */
void image_free(Image *img);
/* Gives img zeroed sums (the pixels' count x 3 each); -1 when out of memory. */
int image_add_sums(Image *img);

/* A crop (display_width > 0) as the whole picture, black outside it, without sums; NULL when
 * img is no crop, or out of memory. */
Image *image_uncropped(const Image *img);

/* Turns values of a working colour space into linear ones, as POV-Ray writes its files: each
 * value to the power gamma (POV-Ray's assumed_gamma; 1 changes nothing), or through the sRGB
 * curve where gamma is 0 (POV-Ray with its gamma handling off). Values not above 0 stay; the
 * variance layer follows to first order (times the curve's slope squared). */
void image_working_to_linear(Image *img, double gamma);

/* Writes by the extension of path (case does not matter):
 *   .exr  OpenEXR, 32-bit float R, G, B, ZIP compression, plus variance.R, variance.G and
 *         variance.B when img->variance is set;
 *   .png  8-bit sRGB: value * 2^exposure, then the sRGB transfer curve, clamped to [0, 1] and
 *         rounded to nearest (NaN gives 0, +Inf 255);
 *   .pfm  little-endian "PF" colour, linear, bottom row first as the format requires.
 * A crop (display_width > 0) is an EXR data window inside its display window; PNG and PFM
 * get the whole picture, black outside the crop.
 * exposure is used by PNG only; the float formats keep the values as they are, NaN included.
 * Always writes a temporary file in the same folder and renames it over path only on success,
 * so a failure leaves an existing file untouched. Returns 0, or -1 with a message in err. */
int image_write(const Image *img, const char *path, double exposure, char *err, size_t err_size);

/* Whether image_write knows the type of path (its extension), so a caller can refuse a name
 * before the work that would fill the image. */
int image_type_known(const char *path);
/* Whether image_write keeps Image.sums in a file of path's type (OpenEXR alone). */
int image_type_keeps_sums(const char *path);

/* Reads OpenEXR (scanline, half or float R, G, B, or Y alone as grey; variance.R/G/B too when
 * all three are there; any compression the C core decodes, with a clean error for DWA) or PFM
 * (either endianness, colour "PF" or grey "Pf"). The format comes from the file's first bytes,
 * not its name. NULL with a message in err. */
Image *image_read(const char *path, char *err, size_t err_size);

typedef struct ImageDiff {
    double rmse;   /* sqrt(mean (a-b)^2) over all pixels and the three channels */
    double relmse; /* mean (a-b)^2 / (b^2 + 0.01): b is the reference */
    double mean_a, mean_b;
    double maxabs;           /* max |a-b| */
    double max_block_rel;    /* largest |a-b|/b of 8 x 8 block means (b's bright blocks) */
    double max_block_abs;    /* largest |a-b| of 8 x 8 block means */
    double p95_abs, p99_abs; /* 95 % and 99 % of the pixels differ by at most these in every
                              * channel (the rest: edges, noise) */
    /* When a has a variance layer: over blocks of 8 x 8 pixels and the channels, the root mean
     * square of the block mean difference over a's standard error, widened by 1e-3 |b| + 1e-4
     * for b's own precision (half floats, quadrature); near 1 when a and b differ by a's noise
     * only. -1 without a variance layer. */
    double z_rms;
} ImageDiff;

/* RGB only (variance is not compared). -1 with a message when the sizes differ or either image
 * holds a NaN or an infinity, which would make every number meaningless: the message names
 * the first such pixel, "a has NaN at pixel (x, y)". */
int image_compare(const Image *a, const Image *b, ImageDiff *out, char *err, size_t err_size);
/* The same, with names for the two images in the messages ("a.exr has NaN at pixel (3, 0)"). */
int image_compare_named(const Image *a, const char *a_name, const Image *b, const char *b_name,
                        ImageDiff *out, char *err, size_t err_size);

/* A false-colour picture of where a differs from b, for a person to look at: each pixel's
 * relative error sqrt(mean over channels (a-b)^2 / (b^2 + 0.01)) on a log scale from 1e-3
 * (black) through blue, magenta, orange and yellow to 1 and above (white). out must have a's
 * size; it is written linear, so a PNG of it shows the ramp. -1 with a message on a size
 * mismatch. */
int image_error_map(const Image *a, const Image *b, Image *out, char *err, size_t err_size);

#endif
