/* world.h: the scene as the renderer walks it, built once before the first ray: primitives
 * flattened out of CSG trees with their containers, media with their majorants, the lights to
 * sample. Precomputed so that no ray recomputes it; read-only while rendering, so threads
 * share one World. */
#ifndef NR_WORLD_H
#define NR_WORLD_H

#include <stddef.h>

#include "geometry.h"
#include "light.h"
#include "medium.h"
#include "scene.h"

/* A hollow object (or CSG) whose interior holds media: they fill its inside, cut by the
 * CSG conditions of the trees it is a member of. Or a non-hollow one that blocks: inside it
 * there are no media at all, neither its own nor those around it (POV-Ray's rule,
 * povray-media-facts 6). */
typedef struct Container {
    const Object *object;
    bool blocks;
    const Condition *conditions;
    int n_conditions;
    bool bounded; /* lo, hi: a world box around the media */
    Vec3 lo, hi;
    int first_medium, n_media;
} Container;

enum { MAX_ACTIVE_MEDIA = 16 };

/* The media present along one stretch of a ray. */
typedef struct ActiveMedia {
    int n;
    const MediumModel *m[MAX_ACTIVE_MEDIA];
    Col majorant; /* the sum of theirs: overlapping media add */
} ActiveMedia;

typedef struct World {
    const Scene *scene;
    PrimList leaves; /* owns prims and the conditions prims and containers point into */
    Prim *prims;
    int n_prims;
    Geometry geometry; /* the BVH over prims */
    Container *containers;
    int n_containers;
    Bvh container_bvh; /* over the bounded containers; the rest are in unbounded_containers */
    int *unbounded_containers;
    int n_unbounded_containers;
    MediumModel *media;
    int n_media;
    int first_atmosphere, n_atmosphere;
    RenderLight *lights; /* POV-Ray's lights first */
    int n_lights;
    int n_pov_lights;
    Col background;
    int background_light; /* index in lights, or -1 when the background is black */
    Arena arena;          /* what the prims point to that the world made (moved textures) */
    /* the cells along the longest axis the majorant grids got: grid_cells, or fewer when so
     * many media need grids that they would take more than grid_mib */
    int grid_cells;
    int n_grids; /* media with a majorant grid */
} World;

/* grid_cells: cells along the longest axis of each heterogeneous medium's majorant grid;
 * 0 keeps one constant majorant per medium. All the grids together take at most grid_mib MiB:
 * a scene of very many smoke puffs gets coarser grids (each still a true bound), not the
 * machine's memory. NULL: out of memory. */
World *world_build(const Scene *scene, int grid_cells, int grid_mib);
void world_free(World *w);
/* The media at world point p: those of all containers it is inside and the atmosphere, or
 * none inside a blocking container. */
void world_media_at(const World *w, Vec3 p, ActiveMedia *out);

#endif
