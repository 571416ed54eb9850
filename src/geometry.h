/* geometry.h: rays against the scene's primitives (sphere, box, plane, cylinder, cone, disc,
 * triangle under any affine transform), and which primitives contain a point.
 *
 * Works in each primitive's object space through the inverse transforms the parser already
 * computed; knows nothing of materials, media or light. */
#ifndef NR_GEOMETRY_H
#define NR_GEOMETRY_H

#include <stdbool.h>

#include "scene.h"

typedef struct Ray {
    Vec3 o, d; /* d is unit length, so t is a world distance */
} Ray;

/* One primitive of the flattened scene: the shape and what the renderer needs to shade it. */
typedef struct Prim {
    const Object *object; /* the shape (object space) and its transforms */
    const Texture *texture;
    int container; /* index of the container whose medium this shape bounds, or -1 */
    bool emissive; /* finish emission: an area light */
    int light;     /* its index among the lights when it is sampled as one, else -1 */
} Prim;

typedef struct Hit {
    double t;
    Vec3 p, n; /* world position; unit geometric normal, pointing out of the shape */
    int prim;
} Hit;

/* Nearest hit with t in (t_min, t_max); false if none. */
bool geometry_intersect(const Prim *prims, int n_prims, const Ray *ray, double t_min, double t_max,
                        Hit *hit);
/* A world box holding the primitive; false for a plane, which has none. */
bool geometry_bounds(const Prim *prim, Vec3 *lo, Vec3 *hi);
/* Whether world point p lies inside the primitive (a plane's inside is the side its normal
 * points away from, as in POV-Ray). */
bool geometry_inside(const Prim *prim, Vec3 p);

#endif
