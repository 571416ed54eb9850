/* geometry.h: rays against the scene's surfaces. The leaves of every object tree (csg.h walks
 * them) become primitives with the CSG conditions their hits must pass; a BVH (bvh.h) over
 * their boxes finds the nearest hit. Each shape works in its own space through the inverse
 * transform the parser already computed (shape.h).
 *
 * Knows nothing of materials, media or light. */
#ifndef NR_GEOMETRY_H
#define NR_GEOMETRY_H

#include <stdbool.h>

#include "bvh.h"
#include "csg.h"
#include "scene.h"

typedef struct Ray {
    Vec3 o, d; /* d is unit length, so t is a world distance */
} Ray;

/* One leaf of the flattened scene: the shape and what the renderer needs to shade it. */
typedef struct Prim {
    const Object *object; /* the shape (object space) and its transforms */
    const Texture *texture;
    /* a mesh's triangles' own textures, moved with it (NULL: none): triangle i shows
     * part_textures[part_texture[i]], or texture where that is -1 */
    const Texture *part_textures;
    const int *part_texture;
    int container;            /* index of the container whose medium this shape bounds, or -1 */
    bool emissive;            /* finish emission: an area light */
    int light;                /* its index among the lights when it is sampled as one, else -1 */
    bool flip;                /* inverted (or subtracted): its normals point the other way */
    unsigned hidden;          /* HIDDEN_FROM_* bits: the rays that pass through it */
    bool double_illuminate;   /* POV-Ray's lights light it from behind too */
    const Interior *interior; /* of the object (or CSG) whose inside this surface bounds */
    const void *solid;        /* that object, rays entering and leaving it pair up by it;
                               * NULL for flat shapes, which have no inside */
    double ior;               /* that inside's index of refraction (1: nothing bends) */
    bool clear; /* texture_clear, not emissive, no fade: where nothing bends, rays cross it as
                 * if it were not there (but for the inside they enter or leave) */
    const Condition *conditions; /* CSG: what a hit must pass to be on the whole's surface */
    int n_conditions;
    bool bounded; /* lo, hi: a world box holding every hit that counts */
    Vec3 lo, hi;
} Prim;

/* Which rays an object is hidden from: POV-Ray's no_shadow, no_image, no_reflection. */
enum {
    HIDDEN_FROM_SHADOWS = 1 << 0,
    HIDDEN_FROM_CAMERA = 1 << 1,     /* a path before its first bounce or scattering */
    HIDDEN_FROM_REFLECTIONS = 1 << 2 /* a path after one */
};

typedef struct Hit {
    double t;
    Vec3 p, n; /* world position; unit geometric normal, pointing out of the whole object */
    int prim;
    int part;    /* which triangle of a mesh, else -1 */
    double w[3]; /* a mesh hit's corner weights */
} Hit;

/* The primitives with their BVH; unbounded ones (planes) are tried on every ray. */
typedef struct Geometry {
    const Prim *prims;
    int n_prims;
    Bvh bvh;
    int *unbounded;
    int n_unbounded;
} Geometry;

/* Leaves gathered from csg_walk visits, each with a copy of its conditions. */
typedef struct PrimList {
    Prim *prims;
    int n, cap;
    Condition *conditions;
    int n_conditions, cap_conditions;
    int *offset; /* each prim's first condition, until prim_list_finish points them there */
    bool failed; /* out of memory */
} PrimList;

/* Appends the visited leaf (texture NULL, no container, no light); returns its index. */
int prim_list_add(PrimList *l, const CsgVisit *v);
/* Copies the visit's conditions; returns their offset in l->conditions (-1: out of memory). */
int prim_list_keep_conditions(PrimList *l, const CsgVisit *v);
/* Once every leaf is in: points each prim at its conditions. False when out of memory. */
bool prim_list_finish(PrimList *l);
void prim_list_free(PrimList *l);
/* The leaves of n object trees, finished (for one-off questions: trace(), inside(), tests). */
bool prim_list_of_objects(PrimList *l, const Object *objects, int n);
/* Builds the BVH over prims (which must outlive g). False when out of memory. */
bool geometry_build(Geometry *g, const Prim *prims, int n_prims);
void geometry_free(Geometry *g);

/* Nearest hit with t in (t_min, t_max) on a primitive not hidden from this ray (hidden: the
 * HIDDEN_FROM_* bits that apply to it; 0 sees everything); false if none. */
bool geometry_intersect(const Geometry *g, const Ray *ray, double t_min, double t_max,
                        unsigned hidden, Hit *hit);

/* The surface's (u, v) at a hit, for uv_mapping: false where the shape has none (nullray
 * has them on meshes only). */
bool geometry_hit_uv(const Geometry *g, const Hit *hit, double *u, double *v);

#endif
