/* picture.h: images a scene reads, as POV-Ray reads them (PNG through libpng, and PGM/PPM):
 * a height field's heights, POV-Ray's 16-bit height values (its image_height_at): a palette
 * index times 256, a grey level times 65535, a 16-bit colour's grey times 65535, an 8-bit
 * colour's red * 256 + green; and an image map's texels with how the file encodes them.
 *
 * Never renders; the heights live in the caller's arena. */
#ifndef NR_PICTURE_H
#define NR_PICTURE_H

#include <stdbool.h>

#include "arena.h"

/* What picture_heights says of a file in a format it does not read (JPEG, TGA ...). */
#define PICTURE_UNSUPPORTED "not a PNG, PGM or PPM picture (the formats nullray reads)"

/* Reads path's heights, row 0 the picture's top, x fastest. Returns NULL, or what went wrong
 * (in a static string; PICTURE_UNSUPPORTED for another format). */
const char *picture_heights(const char *path, Arena *arena, int *width, int *height,
                            float **heights);

/* How a picture's numbers encode light (POV-Ray 3.7's reading, povray-surface-facts 4). */
typedef enum PictureEncoding {
    PICTURE_LINEAR, /* PGM and PPM, a PNG whose gAMA is 1 */
    PICTURE_SRGB,   /* a PNG without gAMA, or with an sRGB chunk */
    PICTURE_GAMMA   /* a PNG's gAMA g other than 1: the number to the power 1 / g is linear */
} PictureEncoding;

/* An image map's texels: PICTURE_TEXEL floats each, red, green, blue (the file's numbers
 * over their maximum, not decoded), filter (0) and transmit (1 - alpha; 0 without alpha),
 * row 0 the picture's top, x fastest; a palette picture's indices beside them. */
enum { PICTURE_TEXEL = 5 };
typedef struct Picture {
    int width, height;
    float *texels;
    unsigned char *index; /* each texel's palette index, or NULL: not a palette picture */
    PictureEncoding encoding;
    double file_gamma; /* PICTURE_GAMMA's g */
    bool alpha;        /* the picture has an alpha channel (or a palette's transparency) */
} Picture;

/* Reads path's texels into pic (in arena). Returns NULL, or what went wrong (in a static
 * string; PICTURE_UNSUPPORTED for another format). */
const char *picture_texels(const char *path, Arena *arena, Picture *pic);

#endif
