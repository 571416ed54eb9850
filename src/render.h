/* render.h: from a Scene to an image of radiance, with the null-scattering estimators.
 * render.c holds the integrators; this header is what the command line and tests use. */
#ifndef NR_RENDER_H
#define NR_RENDER_H

#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>

#include "sampler.h"
#include "scene.h"

typedef enum Integrator {
    INTEGRATOR_MIS,    /* unidirectional + next-event estimation, balance heuristic */
    INTEGRATOR_UNI,    /* unidirectional only: delta tracking, emitters found by hitting them */
    INTEGRATOR_NEE,    /* next-event estimation only: ratio tracking on shadow rays */
    INTEGRATOR_SINGLE, /* at most one real scattering vertex: what POV-Ray computes */
    INTEGRATOR_DIRMIS  /* phase and light sampling by MIS on direction pdfs only, delta tracking
                          on shadow rays (Kutz et al. 2017): the paper's comparison column */
} Integrator;

#define INTEGRATOR_COUNT 5

/* A render's running sums: with the scene and the settings, all it takes to go on, since every
 * sample is a function of the seed, its pixel and its pass alone (sampler.h). That is how
 * --resume continues a checkpoint to the very bytes of a render that never stopped. */
typedef struct RenderSums {
    int passes; /* every pixel holds this many samples */
    /* per pixel and channel, width x height x 3 each: the samples, their squares, and the
     * samples of odd passes (the second Sobol replicate) */
    double *sum, *sum2, *sum_odd;
} RenderSums;

/* The image the sums make: each pixel's mean, and (variance not NULL) the variance of that
 * mean, as render() computes them. n_values is width x height x 3. */
void render_sums_image(const RenderSums *s, SamplerKind sampler, size_t n_values, float *rgb,
                       float *variance);

/* What one finished pass leaves, for a caller watching convergence (--report-every,
 * --reference) or keeping checkpoints. Valid only during the call. */
typedef struct PassReport {
    int spp; /* passes done: every pixel holds this many samples */
    double elapsed_s;
    uint64_t density_lookups; /* so far */
    double rel_stderr;        /* the image's estimated relative standard error so far */
    bool last;                /* the render stops after this pass */
    const double *sum;        /* per pixel and channel, the sum of its spp samples */
    const RenderSums *sums;   /* all of them (sums->passes is spp) */
} PassReport;

typedef void (*PassCallback)(void *ctx, const PassReport *report);

typedef struct RenderOptions {
    int width, height;
    int spp;       /* samples per pixel (passes) at most */
    double time_s; /* stop after the pass that crosses this many seconds; 0 = no limit */
    Integrator integrator;
    int max_depth; /* scattering vertices per path at most */
    uint64_t seed;
    int threads;             /* 0 = all cores */
    bool progress;           /* a progress line on stderr */
    bool constant_majorant;  /* one majorant per medium instead of majorant grids */
    bool no_equiangular;     /* free-flight distance sampling only (mis, nee, single) */
    int equiangular_samples; /* equiangular vertices per camera ray; 0 = the default (single:
                                RENDER_EQUIANGULAR_SAMPLES; mis and nee: none) */
    SamplerKind sampler;     /* SAMPLER_SOBOL (the zero value) or SAMPLER_INDEPENDENT */
    double
        target_error; /* stop once rel_stderr is at most this (after RENDER_MIN_PASSES); 0 = off */
    PassCallback on_pass; /* NULL, or called by one thread after every pass while the rest wait */
    void *on_pass_ctx;
    /* NULL, or set (non-zero) from another thread (a signal: interrupt.h) to stop after the
     * pass in flight: the image then holds the passes done, every pixel alike */
    const atomic_int *interrupt;
    /* NULL: the render sums from nothing in memory of its own. Else it adds its passes to
     * these, from sums->passes on (all zero, or a checkpoint's of the same scene and
     * settings), and leaves them there; spp counts those passes too. */
    RenderSums *sums;
} RenderOptions;

/* Equiangular vertices per camera ray through a medium lit by a point or spot light, stratified
 * over the light's distance cdf (one per later free flight). On smooth single-scattering
 * integrands the variance falls faster than the cost grows: at 64x64 on tests/povray's point
 * and spot light scenes, 8 of them are 12-40x as efficient as one. The default of single
 * only: mis and nee take them when asked. */
#define RENDER_EQUIANGULAR_SAMPLES 8

/* Majorant grid cells along a heterogeneous medium's longest axis, and the memory all the
 * grids may take (very many media then share it with coarser grids). */
#define RENDER_GRID_CELLS 32
#define RENDER_GRID_MIB 512

/* --target-error trusts the variance estimate only after this many samples per pixel. */
#define RENDER_MIN_PASSES 16

/* What the render did, for --stats: the guards of ns-mis-design section 3 each count here. */
typedef struct RenderStats {
    double time_s;                           /* rendering, after the world is built */
    double build_s;                          /* building the world: BVHs, media, majorant grids */
    int prims;                               /* the primitives (CSG leaves) the BVH holds */
    int majorant_grids, majorant_grid_cells; /* media with grids; cells along a longest axis */
    int spp;
    uint64_t paths, density_lookups, null_collisions, real_collisions;
    uint64_t majorant_violations, nan_discarded, zero_pdf, null_loop_capped;
    double worst_violation; /* largest sigma_t / sigma_maj seen, when above 1 */
    char worst_medium[64];  /* the medium where it was seen */
    /* Speed against error without a reference (ns-mis-design section 4): the image's relative
     * standard error sqrt(mean v) / mean L, where v is each pixel channel's variance of its mean
     * (the sample variance over spp); and LTUV, lookups to unit variance = density_lookups x
     * mean v, which does not depend on the sample count. */
    double rel_stderr, mean_variance, ltuv;
} RenderStats;

/* Per-pixel mean radiance (rgb, row 0 at the top) and the variance of that mean. The caller
 * owns both arrays of width*height*3 floats. Returns 0, or -1 if the scene cannot be
 * rendered (a message goes to stderr). */
int render(const Scene *scene, const RenderOptions *opt, float *rgb, float *variance,
           RenderStats *stats);

const char *integrator_name(Integrator i);

#endif
