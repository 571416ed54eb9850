/* guide.h: volume path guiding. What it learns is where light comes from inside the media:
 * a kd-tree over the space where paths scatter, each leaf holding a mixture of von
 * Mises-Fisher lobes fitted to the incident radiance that training paths saw there (Herholz
 * et al. 2019; the structure of Open PGL, built for nullray's needs alone). The renderer
 * multiplies a leaf's mixture by lobes standing for the phase function and samples
 * scattering directions from that product, in a defensive mixture with phase sampling, so
 * every estimate stays unbiased whatever the guide learned; it also rests its weight window
 * (Russian roulette and splitting) on the radiance a leaf expects (render.c).
 *
 * Training is deterministic: each training tile appends its samples to a buffer of its own,
 * and guide_update reads the buffers in tile order, so no thread count or schedule shows in
 * the fit. Memory is bounded (GUIDE_MAX_SAMPLES, GUIDE_MAX_LEAVES) and reported. Never traces
 * rays; allocates only in guide_new, guide_record and guide_update, never while sampling. */
#ifndef NR_GUIDE_H
#define NR_GUIDE_H

#include <stdbool.h>
#include <stddef.h>

#include "vecmath.h"

enum {
    GUIDE_LOBES = 4,             /* vMF lobes per leaf (bench/RESULTS.md: 4 beat 2, 3, 5, 6, 8) */
    GUIDE_PHASE_LOBES = 3,       /* vMF lobes that stand for a Henyey-Greenstein lobe */
    GUIDE_MAX_LEAVES = 4096,     /* kd-tree leaves at most */
    GUIDE_SPLIT_SAMPLES = 16000, /* a leaf with more samples in one round is split */
    GUIDE_MIN_SAMPLES = 64,      /* a leaf with fewer samples in a round keeps its fit */
    GUIDE_MAX_SAMPLES = 1 << 21, /* training samples held per round, all tiles together */
    GUIDE_PATH_VERTICES = 32,    /* vertices of one training path that are recorded */
    GUIDE_PHASE_FITS = 16        /* media eccentricities fitted exactly (guide_fit_phase) */
};

/* One lobe: weight w, mean direction mu, concentration kappa; norm = w x the density's
 * normalisation kappa / (2 pi (1 - e^(-2 kappa))), so that its density is
 * norm exp(kappa (mu.omega - 1)), which never overflows. */
typedef struct GuideLobe {
    Vec3 mu;
    double kappa, w, norm;
} GuideLobe;

/* A leaf's fit has GUIDE_LOBES lobes and, where the guide has a light (guide_set_light), the
 * share light_share of a component toward it; its product with a phase function one lobe per
 * pair. */
typedef struct GuideMixture {
    int n;
    double light_share; /* a leaf's: the weight of the light's component (the lobes' weights
                           sum to 1 - light_share); a product's: 0 */
    /* A leaf's: the incident radiance its samples saw, integrated over the sphere. A
     * product's: that times the integral of the product, the radiance the vertex scatters
     * on (what a path there may expect per unit of its weight). */
    double radiance;
    /* A leaf's lobes; a product's one per pair, as guide_product made them: each kappa mu,
     * kappa, its weight unnormalised (their sum weight_sum) and no norm, so that only the
     * lobe sampled is ever normalised (guide_lobe). */
    GuideLobe lobe[(GUIDE_LOBES + GUIDE_PHASE_LOBES) * GUIDE_PHASE_LOBES];
    double weight_sum;
    /* A product's pdf in factors (guide_product): the leaf's n_factor lobes, light's
     * included, times the phase lobes about phase_axis (weights times normalisations in
     * phase_norm), over their integral; n_factor 0: a leaf's, the sum of its lobes. */
    int n_factor;
    GuideLobe factor[GUIDE_LOBES + GUIDE_PHASE_LOBES];
    Vec3 phase_axis;
    double phase_kappa[GUIDE_PHASE_LOBES], phase_norm[GUIDE_PHASE_LOBES], inv_total;
} GuideMixture;

/* One training sample: where, the direction the path left in, and the incident radiance it
 * brought back over the pdf that direction was drawn with (the fit's weight), and alone (how
 * much it varies says whether there is anything to guide). */
typedef struct GuideSample {
    float x[3], dir[3];
    float weight;
    float value; /* the radiance alone */
} GuideSample;

typedef struct Guide Guide;

/* A guide with n_tiles training buffers; NULL when out of memory. A leaf guides only where
 * the radiance its samples brought back varies, the squared coefficient of variation of
 * their values at least min_variation, and its fit is at least min_contrast times as dense as
 * the uniform density in some direction: where light comes from everywhere alike (a
 * furnace, the inside of a thick isotropic cloud) phase sampling already does what the guide
 * would, and the fit's noise and the phase lobes' approximation would only add variance.
 * (The fit alone cannot tell: under a peaked phase function the samples cover only the cone
 * the walk takes, so even a furnace's fit looks sharp.) */
Guide *guide_new(int n_tiles, double min_contrast, double min_variation);
void guide_free(Guide *g);

/* Appends a sample to tile's buffer (dropped once the buffer holds its share of
 * GUIDE_MAX_SAMPLES; counted). Only the thread rendering the tile calls it. */
void guide_record(Guide *g, int tile, const GuideSample *s);
/* Fits the guide to the buffers' samples (read in tile order), splitting the leaves that got
 * many, then empties the buffers. Single-threaded; between passes. false: out of memory (the
 * guide keeps its last fit). */
bool guide_update(Guide *g);

/* The fitted mixture of the leaf holding x; NULL before any fit, or where the leaf never got
 * enough samples. */
const GuideMixture *guide_lookup(const Guide *g, Vec3 x);

/* The light whose glow the fit may explain with a component of its own, before the first
 * update: in a dense cloud lit by a small light, the radiance arriving at a point comes in a
 * spike about the direction to the light, shaped by the phase function (light scattered
 * once on its way), which no lobe fitted to a leaf's samples resolves across the leaf's
 * width. The component is that shape (the sharper lobes of Henyey-Greenstein g, its spike)
 * about the direction from each point to `position`; the fit learns its share per leaf, zero
 * where it explains nothing (a large light behind a thin cloud). */
void guide_set_light(Guide *g, Vec3 position, double ecc);

/* The product of mixture m (the leaf of x) with Henyey-Greenstein g for light going on
 * along d, normalised:
 * the guiding density at a scattering vertex. The phase function enters as the
 * GUIDE_PHASE_LOBES-lobe vMF mixture fitted to it in guide_new (one lobe cannot hold both
 * its forward spike and its tails; where the product misses the spike, each phase-sampled
 * direction's weight grows by 1 / (1 - the guided share) and dense media multiply that over
 * tens of vertices). Its pdf is kept in factors as well (GuideMixture.factor): guide_pdf
 * evaluates a product as the leaf's density times the phase lobes', not lobe by lobe. false
 * where the product vanishes. */
bool guide_product(const Guide *guide, const GuideMixture *m, Vec3 x, Vec3 d, double g,
                   GuideMixture *out);
/* Fits the phase lobes of Henyey-Greenstein g exactly (g of a medium of the scene), for
 * guide_product to use instead of the table's nearest g in steps of 0.01; up to
 * GUIDE_PHASE_FITS of them. Before rendering. */
void guide_fit_phase(Guide *g, double ecc);
double guide_pdf(const GuideMixture *m, Vec3 dir);
/* Lobe i of m as a lobe of its density: unit mu, its share w of the whole, norm w C. */
GuideLobe guide_lobe(const GuideMixture *m, int i);
/* The box of the first round's samples, the tree's root (false before any fit). */
bool guide_bounds(const Guide *g, Vec3 *lo, Vec3 *hi);
/* A direction from m's density with three uniform numbers; returns its pdf (0: none). */
double guide_sample(const GuideMixture *m, double u0, double u1, double u2, Vec3 *dir);

/* The leaves that guide (guide_new's criteria), and those fitted at all: fitted leaves and
 * none that guides, and the guide is no use. */
int guide_guiding_leaves(const Guide *g, int *fitted);

typedef struct GuideStats {
    int rounds, leaves;
    size_t samples, samples_dropped;
    size_t bytes; /* the most the guide held at once: tree, mixtures, sample buffers */
} GuideStats;
void guide_stats(const Guide *g, GuideStats *out);

#endif
