/* lightdepth.h: how deep in the media each point lies as seen from each light. A grid over a
 * box (where the guide found the paths scattering) holds, per light and node, an estimate of
 * the optical depth from the node to the light, which the renderer computes (render.c); a
 * query interpolates it trilinearly. It is never a factor of an estimate: it only tells NEE
 * which connections are hardly worth their shadow ray, so that Russian roulette can skip
 * most of them (a survivor weighs 1 / its chance: unbiased whatever the estimate says). Built
 * once, between the guide's training and the image's passes; read-only after. */
#ifndef NR_LIGHTDEPTH_H
#define NR_LIGHTDEPTH_H

#include <stddef.h>

#include "vecmath.h"

enum {
    LIGHT_DEPTH_NODES = 24, /* nodes along each axis of the box */
    LIGHT_DEPTH_LIGHTS = 8  /* lights with a grid at most (the first ones); the others none */
};

/* The optical depth from x to light `light` (render.c's estimate). */
typedef double (*LightDepthFn)(const void *ctx, Vec3 x, int light);

typedef struct LightDepths LightDepths;

/* Grids over [lo, hi] for the first min(n_lights, LIGHT_DEPTH_LIGHTS) lights, each node's
 * depth from `depth`; NULL when out of memory or with no light. */
LightDepths *light_depths_new(Vec3 lo, Vec3 hi, int n_lights, LightDepthFn depth, const void *ctx);
void light_depths_free(LightDepths *d);
/* The depth at x toward light (trilinear; x clamped into the box); -1: no grid for it. */
double light_depths_at(const LightDepths *d, int light, Vec3 x);
size_t light_depths_bytes(const LightDepths *d);

#endif
