/* world.h: the scene as the renderer walks it, built once before the first ray: primitives
 * flattened out of unions with their containers, media with their majorants, the lights to
 * sample. Precomputed so that no ray recomputes it; read-only while rendering, so threads
 * share one World. */
#ifndef NR_WORLD_H
#define NR_WORLD_H

#include <stddef.h>

#include "geometry.h"
#include "light.h"
#include "medium.h"
#include "scene.h"

/* A hollow object (or union) whose interior holds media: its primitives bound the media. */
typedef struct Container {
    int n_prims;
    int *prims;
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
    Prim *prims;
    int n_prims;
    Container *containers;
    int n_containers;
    MediumModel *media;
    int n_media;
    int first_atmosphere, n_atmosphere;
    RenderLight *lights;
    int n_lights;
    Col background;
    int background_light; /* index in lights, or -1 when the background is black */
} World;

/* grid_cells: cells along the longest axis of each heterogeneous medium's majorant grid;
 * 0 keeps one constant majorant per medium. */
World *world_build(const Scene *scene, int grid_cells);
void world_free(World *w);
/* The media at world point p (all containers it is inside; else the atmosphere). */
void world_media_at(const World *w, Vec3 p, ActiveMedia *out);

#endif
