/* picture.h: images a scene reads, as POV-Ray reads them (PNG through libpng, and PGM/PPM):
 * for now a height field's heights, POV-Ray's 16-bit height values (its image_height_at):
 * a palette index times 256, a grey level times 65535, a 16-bit colour's grey times 65535,
 * an 8-bit colour's red * 256 + green.
 *
 * Never renders; the heights live in the caller's arena. */
#ifndef NR_PICTURE_H
#define NR_PICTURE_H

#include "arena.h"

/* What picture_heights says of a file in a format it does not read (JPEG, TGA ...). */
#define PICTURE_UNSUPPORTED "not a PNG, PGM or PPM picture (nullray reads those for height fields)"

/* Reads path's heights, row 0 the picture's top, x fastest. Returns NULL, or what went wrong
 * (in a static string; PICTURE_UNSUPPORTED for another format). */
const char *picture_heights(const char *path, Arena *arena, int *width, int *height,
                            float **heights);

#endif
