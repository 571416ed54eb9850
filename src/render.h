/* render.h: from a Scene to an image of radiance, with the null-scattering estimators.
 * render.c holds the integrators; this header is what the command line and tests use. */
#ifndef NR_RENDER_H
#define NR_RENDER_H

#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>

#include "exact.h"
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
 * sample is a function of the seed, its pixel and its sample index alone (sampler.h). That is
 * how --resume continues a checkpoint, and how `nullray merge` joins pieces, to the very bytes
 * of one render of all the samples: the sums are exact (exact.h), so no order of additions
 * shows in them. */
typedef struct RenderSums {
    int first;  /* the first sample's index; -1: the samples are not one run (a merge of pieces
                   with a gap between them), which no render continues */
    int passes; /* every pixel holds this many samples */
    int odd;    /* of them, those of odd index (the second Sobol replicate) */
    /* per pixel (of the region) and channel, pixels x 3 each: the samples, their squares, and
     * the samples of odd index, in exact.h's fixed point */
    ExactSum *sum, *sum2, *sum_odd;
} RenderSums;

/* The image the sums make: each pixel's mean, and (variance not NULL) the variance of that
 * mean, as render() computes them. n_values is pixels x 3. */
void render_sums_image(const RenderSums *s, SamplerKind sampler, size_t n_values, float *rgb,
                       float *variance);
/* One value's mean, as the image holds it before its conversion to float. */
double render_sums_mean(const RenderSums *s, size_t i);
/* The image's relative standard error (sqrt of the mean variance of the pixel means over the
 * mean value; 0 for a black image), as --target-error measures it. */
double render_sums_rel_stderr(const RenderSums *s, SamplerKind sampler, size_t n_values,
                              double *mean_variance);

/* A crop window (--region, POV-Ray's +SC +EC +SR +ER): the pixels x0 <= x < x1, y0 <= y < y1
 * of the image, row 0 at the top. All zero: the whole image. */
typedef struct RenderRegion {
    int x0, y0, x1, y1;
} RenderRegion;

/* What one finished pass leaves, for a caller watching convergence (--report-every,
 * --reference) or keeping checkpoints. Valid only during the call. */
typedef struct PassReport {
    int spp; /* passes done: every pixel holds this many samples */
    double elapsed_s;
    uint64_t density_lookups; /* so far */
    double rel_stderr;        /* the image's estimated relative standard error so far */
    bool last;                /* the render stops after this pass */
    const RenderSums *sums;   /* the sums so far (sums->passes is spp) */
} PassReport;

typedef void (*PassCallback)(void *ctx, const PassReport *report);

typedef struct RenderOptions {
    int width, height;   /* the whole image's: the camera's frame */
    RenderRegion region; /* the pixels rendered (all zero: all); rgb, variance and the sums
                            hold this region's pixels alone */
    int first_sample;    /* the index of the first sample (--samples FIRST:COUNT); 0 */
    int spp;             /* samples per pixel (passes) at most, in all */
    double time_s;       /* stop after the pass that crosses this many seconds; 0 = no limit */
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
    bool pixel_centres;      /* every camera ray through its pixel's centre, as POV-Ray without
                                antialiasing (-A), instead of jittered over the pixel */
    bool no_guiding;         /* phase sampling alone: no path guiding (mis guides by default) */
    bool uniform_pixels;     /* one path per sample in every pixel: no adaptive sampling (with
                                guiding, by default, its training sets the paths per pixel) */
    bool guide_everywhere;   /* guide wherever the guide has a fit, not only where it pays
                                (RENDER_GUIDE_CONTRAST, RENDER_GUIDE_VARIATION): for tests, so
                                that a furnace, where guiding has nothing to win, is guided */
    double
        target_error; /* stop once rel_stderr is at most this (after RENDER_MIN_PASSES); 0 = off */
    PassCallback on_pass; /* NULL, or called by one thread after every pass while the rest wait */
    void *on_pass_ctx;
    /* NULL, or set (non-zero) from another thread (a signal: interrupt.h) to stop after the
     * pass in flight: the image then holds the passes done, every pixel alike */
    const atomic_int *interrupt;
    /* NULL: the render sums from nothing in memory of its own. Else it adds its passes to
     * these (all zero, or a checkpoint's of the same scene, settings and region, whose first
     * sample then replaces first_sample), from sample first + passes on, and leaves them
     * there; spp counts those passes too. */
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

/* Path guiding (guide.h) trains on a lattice of about this many pixels of the whole frame, in
 * this many rounds of 1, 2, 4, ... samples each (31 samples per lattice pixel for 5), before
 * the image's first pass; the image's samples all use the last fit. A fifth round made the
 * dense cloud 15 % more efficient than four (twice the training, 16 leaves instead of 7, and
 * paths cheaper for it: fewer of them split). */
#define RENDER_GUIDE_PIXELS 4096
#define RENDER_GUIDE_ROUNDS 5
/* A leaf guides where its fit is this many times as dense as uniform in some direction, and
 * the radiance its samples brought back has a squared coefficient of variation of this
 * much (guide_new): 15-27 in bench/dense_cloud.nsc, 0.4 in bench/thin_cloud.nsc, 0.2-0.3 in
 * furnaces. */
#define RENDER_GUIDE_CONTRAST 3.0
#define RENDER_GUIDE_VARIATION 1.0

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
    uint64_t samples_clamped;        /* pixel samples above EXACT_SAMPLE_LIMIT, clamped to it */
    uint64_t transmittances_marched; /* estimated by ray marching, not tracking (render.c) */
    double worst_violation;          /* largest sigma_t / sigma_maj seen, when above 1 */
    int guide_rounds, guide_leaves;  /* path guiding's fits and kd-tree leaves; 0: no guiding */
    uint64_t guide_samples, guide_samples_dropped; /* training samples fitted; buffers full */
    size_t guide_bytes;       /* the guide's peak memory, light-depth grids included */
    double training_s;        /* of time_s: the guide's training */
    double pixel_paths;       /* paths per pixel sample, on average (adaptive sampling) */
    uint64_t guided_vertices; /* scattering vertices that mixed the guide into their pdf */
    uint64_t split_copies, window_kills; /* the guide's weight window: paths split, ended */
    uint64_t nee_rouletted;              /* NEE ended before its shadow ray (lightdepth.h) */
    char worst_medium[64];               /* the medium where it was seen */
    /* Speed against error without a reference (ns-mis-design section 4): the image's relative
     * standard error sqrt(mean v) / mean L, where v is each pixel channel's variance of its mean
     * (the sample variance over spp); and LTUV, lookups to unit variance = density_lookups x
     * mean v, which does not depend on the sample count. */
    double rel_stderr, mean_variance, ltuv;
} RenderStats;

/* Per-pixel mean radiance (rgb, row 0 at the top) and the variance of that mean. The caller
 * owns both arrays of pixels*3 floats, the pixels of the region. Returns 0, or -1 if the scene
 * cannot be rendered (a message goes to stderr). */
int render(const Scene *scene, const RenderOptions *opt, float *rgb, float *variance,
           RenderStats *stats);

const char *integrator_name(Integrator i);

#endif
