/* imagemap.h: an image_map's colour at a point of its pattern space, as POV-Ray 3.7 looks it
 * up (imageutil.cpp: map_pos, no_interpolation, Interp, InterpolateBicubic). Never reads
 * files: the texels come decoded from the parser (picture.h). */
#ifndef NR_IMAGEMAP_H
#define NR_IMAGEMAP_H

#include "scene.h"

/* The colour at p; outside a `once` picture transparent white (transmit 1), as in POV-Ray. */
Colour image_map_colour(const ImageMap *im, Vec3 p);

#endif
