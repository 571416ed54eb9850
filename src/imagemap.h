/* imagemap.h: an image_map's colour at a point of its pattern space, as POV-Ray 3.7 looks it
 * up (imageutil.cpp: map_pos, no_interpolation, Interp, InterpolateBicubic). Never reads
 * files: the texels come decoded from the parser (picture.h). */
#ifndef NR_IMAGEMAP_H
#define NR_IMAGEMAP_H

#include "scene.h"

/* The colour at p; outside a `once` picture transparent white (transmit 1), as in POV-Ray. */
Colour image_map_colour(const ImageMap *im, Vec3 p);

/* POV-Ray's bump_map (imageutil.cpp bump_map): the normal n at p replaced by the normal of
 * the triangle through the heights amount * grey at texels (x, y), (x - 1, y + 1) and
 * (x + 1, y + 1), turned into n's frame; n where the picture does not reach. */
Vec3 image_bump_normal(const ImageMap *im, double amount, Vec3 p, Vec3 n);

#endif
