/* guide.c: the learned incident radiance of guide.h: a kd-tree of leaves, each with a von
 * Mises-Fisher mixture fitted by weighted expectation-maximisation (Herholz et al. 2019, and
 * the fitting of Open PGL: lobes warm-started from the last round, weights by radiance over
 * the sampling pdf, a prior that keeps a lobe fed by few samples broad), plus a component of
 * fixed shape toward one light whose share the same EM fits; the phase function's own fit
 * as lobes, and the product of the two. */
#include "config.h"

#include "guide.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum {
    EM_ITERATIONS = 6,  /* per round, from the last fit (twice that for a first fit) */
    MAX_TREE_DEPTH = 32 /* splits from the root to a leaf at most */
};
/* A sample's weight is capped at this many times its leaf's mean: a rare path that found the
 * light would otherwise pull a whole leaf's mixture onto its one direction. */
#define WEIGHT_CAP 100.0
/* Each lobe keeps this share of a leaf's weight whatever the samples say, so that none dies
 * for good, and its kappa is pulled toward PRIOR_KAPPA as if PRIOR_SAMPLES more samples had
 * had that one: a lobe that few samples feed stays broad, one that many feed keeps its
 * sharpness (shrinking the mean cosine instead broadens every sharp lobe, since kappa grows
 * as 1 / (1 - r)). */
#define WEIGHT_PRIOR 0.01
#define PRIOR_SAMPLES 8.0
#define PRIOR_KAPPA 1.0
/* Lobes of the phase fit may be as sharp as Henyey-Greenstein 0.999's spike; a fit to
 * training samples no sharper than FIT_MAX_KAPPA (a third of a degree wide: beyond what a
 * leaf's samples resolve). */
#define MAX_KAPPA 1e6
#define FIT_MAX_KAPPA 2000.0

typedef struct Node {
    int axis;     /* 0-2: an inner node split at `split`; -1: a leaf */
    int child;    /* inner: the first of its two children; leaf: its leaf's index */
    double split; /* inner: points with x[axis] >= split go to child + 1 */
    Vec3 lo, hi;
    int depth;
} Node;

/* Henyey-Greenstein |g| = i / PHASE_TABLE_STEPS as GUIDE_PHASE_LOBES lobes about the
 * forward direction: weights and concentrations. The table serves vertices where media of
 * different g overlap (each medium's own g is fitted exactly, guide_fit_phase): steps of
 * 0.05 in g are close enough there. */
enum { PHASE_TABLE_STEPS = 20, PHASE_FIT_POINTS = 512, PHASE_FIT_ITERATIONS = 60 };
typedef struct PhaseLobes {
    double w[GUIDE_PHASE_LOBES], kappa[GUIDE_PHASE_LOBES];
    double norm[GUIDE_PHASE_LOBES]; /* vmf_norm(kappa), once: every guided vertex needs them */
} PhaseLobes;

typedef struct Buffer {
    GuideSample *s;
    size_t n, cap;
    size_t dropped; /* samples that found it full (one writer per tile: no race) */
} Buffer;

struct Guide {
    int n_tiles;
    Buffer *buf;     /* one per training tile */
    size_t tile_cap; /* samples one buffer may hold: its share of GUIDE_MAX_SAMPLES */
    Node *nodes;
    int n_nodes;
    GuideMixture *mix; /* per leaf */
    bool *fitted;      /* per leaf: mix has been fitted at least once */
    int *leaf_node;    /* per leaf: its node */
    int n_leaves;
    bool has_tree; /* the first round with samples made the root */
    PhaseLobes phase[PHASE_TABLE_STEPS + 1];
    int n_exact; /* guide_fit_phase's fits, for the media's own g */
    double exact_g[GUIDE_PHASE_FITS];
    PhaseLobes exact[GUIDE_PHASE_FITS];
    double min_contrast, min_variation;
    float *variation; /* per leaf: the squared coefficient of variation of its samples' values */
    bool has_light;   /* guide_set_light's: the light's component in every leaf's fit */
    Vec3 light_pos;
    PhaseLobes light_shape;
    float *contrast; /* per leaf: 4 pi x the fit's largest density at a lobe's mean */
    int rounds;
    size_t samples, peak_bytes;
};

/* ---- von Mises-Fisher lobes ---- */

/* 1 - exp(-2 kappa): by expm1 below kappa 1/2, where the difference would cancel, by exp (the
 * faster) above, where it cancels no more than a bit */
static double one_less_exp2(double kappa)
{
    return kappa < 0.5 ? -expm1(-2 * kappa) : 1 - exp(-2 * kappa);
}

/* kappa / (2 pi (1 - exp(-2 kappa))): a lobe's density is this times exp(kappa (cos - 1)) */
static double vmf_norm(double kappa)
{
    if (kappa < 1e-6)
        return 1 / (4 * M_PI);
    if (kappa > 20) /* exp(-40) below a double's precision: no expm1 on the hot path */
        return kappa / (2 * M_PI);
    return kappa / (2 * M_PI * one_less_exp2(kappa));
}

/* 1 / vmf_norm, without its division where a product's weight only multiplies by it */
static double vmf_inv_norm(double kappa)
{
    if (kappa < 1e-6)
        return 4 * M_PI;
    if (kappa > 20)
        return 2 * M_PI / kappa;
    return 2 * M_PI * one_less_exp2(kappa) / kappa;
}

/* The concentration whose mean cosine is r (Banerjee et al. 2005's approximation). */
static double vmf_kappa(double r)
{
    if (!(r > 0))
        return 0;
    if (r > 0.9995)
        return FIT_MAX_KAPPA;
    return num_min(FIT_MAX_KAPPA, r * (3 - r * r) / (1 - r * r));
}

static void set_lobe(GuideLobe *l, Vec3 mu, double kappa, double w)
{
    l->mu = mu;
    l->kappa = kappa;
    l->w = w;
    l->norm = w * vmf_norm(kappa);
}

/* Beyond exponents of -60 a lobe adds less than 1e-26 of its peak: below a double's rounding
 * of any pdf it is added to, so its exponential is not worth computing. */
static double lobe_pdf(const GuideLobe *l, Vec3 dir)
{
    double e = l->kappa * (v3_dot(l->mu, dir) - 1);
    return e > -60 ? l->norm * exp(e) : 0;
}

double guide_pdf(const GuideMixture *m, Vec3 dir)
{
    double p = 0;
    if (m->n_factor > 0) { /* a product: (sum of leaf lobes) (sum of phase lobes) / integral */
        double phase = 0;
        for (int k = 0; k < GUIDE_PHASE_LOBES; k++) {
            double e = m->phase_kappa[k] * (v3_dot(m->phase_axis, dir) - 1);
            phase += e > -60 ? m->phase_norm[k] * exp(e) : 0;
        }
        if (!(phase > 0))
            return 0;
        for (int i = 0; i < m->n_factor; i++)
            p += lobe_pdf(&m->factor[i], dir);
        return p * phase * m->inv_total;
    }
    for (int i = 0; i < m->n; i++)
        p += lobe_pdf(&m->lobe[i], dir);
    return p;
}

GuideLobe guide_lobe(const GuideMixture *m, int i)
{
    GuideLobe l = m->lobe[i];
    if (m->n_factor == 0)
        return l;
    if (l.kappa > 1e-9)
        l.mu = v3_scale(l.mu, 1 / l.kappa);
    l.w /= m->weight_sum;
    l.norm = l.w * vmf_norm(l.kappa);
    return l;
}

double guide_sample(const GuideMixture *m, double u0, double u1, double u2, Vec3 *dir)
{
    if (m->n < 1)
        return 0;
    int pick = m->n - 1;
    u0 *= m->n_factor > 0 ? m->weight_sum : 1; /* a product's weights are unnormalised */
    for (int i = 0; i < m->n; i++) {
        if (u0 < m->lobe[i].w) {
            pick = i;
            break;
        }
        u0 -= m->lobe[i].w;
    }
    GuideLobe picked = guide_lobe(m, pick);
    const GuideLobe *l = &picked;
    /* exp(-2 kappa) is below a double's precision beyond kappa 20, as in vmf_norm */
    double e = l->kappa > 20 ? -1 : -one_less_exp2(l->kappa);
    double cos_t = l->kappa < 1e-6 ? 1 - 2 * u1 : 1 + log1p(u1 * e) / l->kappa;
    cos_t = num_max(-1, num_min(1, cos_t));
    double sin_t = sqrt(num_max(0, 1 - cos_t * cos_t)), phi = 2 * M_PI * u2;
    Vec3 a, b;
    v3_basis(l->mu, &a, &b);
    *dir = v3_normalize(v3_add(v3_scale(l->mu, cos_t), v3_add(v3_scale(a, sin_t * cos(phi)),
                                                              v3_scale(b, sin_t * sin(phi)))));
    return guide_pdf(m, *dir);
}

/* A vMF lobe's mean cosine, coth kappa - 1 / kappa, and its inverse by bisection on log
 * kappa (exact, where vmf_kappa approximates: the phase fit must match the spike). */
static double vmf_mean_cosine(double kappa)
{
    if (kappa < 1e-3)
        return kappa / 3;
    return (1 + exp(-2 * kappa)) / -expm1(-2 * kappa) - 1 / kappa;
}

static double vmf_kappa_exact(double r)
{
    if (!(r > 0))
        return 0;
    double lo = log(1e-4), hi = log(MAX_KAPPA);
    if (vmf_mean_cosine(MAX_KAPPA) <= r)
        return MAX_KAPPA;
    for (int i = 0; i < 60; i++) {
        double mid = 0.5 * (lo + hi);
        if (vmf_mean_cosine(exp(mid)) < r)
            lo = mid;
        else
            hi = mid;
    }
    return exp(0.5 * (lo + hi));
}

/* Henyey-Greenstein g as lobes about the forward direction, by EM on the density of cos over
 * a quadrature dense near cos = 1 (u = 1 - 2 t^4), where the spike is. */
static void fit_phase(double g, PhaseLobes *out)
{
    double kappa[GUIDE_PHASE_LOBES], w[GUIDE_PHASE_LOBES];
    for (int j = 0; j < GUIDE_PHASE_LOBES; j++) { /* isotropic: one lobe of kappa 0 */
        kappa[j] = g > 0 ? 0.5 * pow(15.0, j) : 0;
        w[j] = g > 0 ? 1.0 / GUIDE_PHASE_LOBES : j == 0;
    }
    double u[PHASE_FIT_POINTS], mass[PHASE_FIT_POINTS];
    for (int i = 0; i < PHASE_FIT_POINTS; i++) {
        double t = (i + 0.5) / PHASE_FIT_POINTS,
               denom = 1 + g * g - 2 * g * (1 - 2 * t * t * t * t);
        u[i] = 1 - 2 * t * t * t * t;
        /* HG's density in cos, times du/dt = 8 t^3, times dt */
        mass[i] = 0.5 * (1 - g * g) / (denom * sqrt(denom)) * 8 * t * t * t / PHASE_FIT_POINTS;
    }
    for (int it = 0; g > 0 && it < PHASE_FIT_ITERATIONS; it++) {
        double W[GUIDE_PHASE_LOBES] = {0}, U[GUIDE_PHASE_LOBES] = {0}, total = 0;
        for (int i = 0; i < PHASE_FIT_POINTS; i++) {
            double p[GUIDE_PHASE_LOBES], sum = 0;
            for (int j = 0; j < GUIDE_PHASE_LOBES; j++)
                sum += p[j] = w[j] * 2 * M_PI * vmf_norm(kappa[j]) * exp(kappa[j] * (u[i] - 1));
            if (!(sum > 0))
                continue;
            for (int j = 0; j < GUIDE_PHASE_LOBES; j++) {
                double r = mass[i] * p[j] / sum;
                W[j] += r;
                U[j] += r * u[i];
            }
            total += mass[i];
        }
        for (int j = 0; j < GUIDE_PHASE_LOBES && total > 0; j++) {
            w[j] = W[j] / total;
            kappa[j] = W[j] > 0 ? vmf_kappa_exact(U[j] / W[j]) : kappa[j];
        }
    }
    double total = 0;
    for (int j = 0; j < GUIDE_PHASE_LOBES; j++)
        total += w[j];
    for (int j = 0; j < GUIDE_PHASE_LOBES; j++) {
        out->w[j] = total > 0 ? w[j] / total : 1.0 / GUIDE_PHASE_LOBES;
        out->kappa[j] = kappa[j];
        out->norm[j] = vmf_norm(kappa[j]);
    }
}

/* The product of two lobes is a lobe: kappa mu = kappa_1 mu_1 + kappa_2 mu_2, its weight the
 * integral of the product, C_1 C_2 / C exp(kappa - kappa_1 - kappa_2) (never above 1 in the
 * exponent, so never overflowing). */
static const PhaseLobes *phase_lobes(const Guide *guide, double g)
{
    for (int i = 0; i < guide->n_exact; i++)
        if (guide->exact_g[i] == fabs(g))
            return &guide->exact[i];
    int step = (int)(fabs(g) * PHASE_TABLE_STEPS + 0.5);
    return &guide->phase[step < PHASE_TABLE_STEPS ? step : PHASE_TABLE_STEPS];
}

/* The light's component at x toward direction dir: the phase lobes about the direction from
 * x to the light, weighted to 1. */
static double light_pdf(const Guide *g, Vec3 x, Vec3 dir)
{
    Vec3 to = v3_sub(g->light_pos, x);
    double len = v3_length(to), p = 0;
    if (!(len > 0))
        return 0;
    double cos_t = v3_dot(to, dir) / len;
    for (int k = 0; k < GUIDE_PHASE_LOBES; k++)
        if (g->light_shape.w[k] > 0)
            p += g->light_shape.w[k] * g->light_shape.norm[k] *
                 exp(g->light_shape.kappa[k] * (cos_t - 1));
    return p;
}

/* The lobes of m, the leaf of x, and of its light component about the direction from x to
 * the light, into out (no copy of a whole mixture: this runs at every guided vertex); returns
 * how many. */
static int with_light(const Guide *g, const GuideMixture *m, Vec3 x, GuideLobe *out)
{
    int n = m->n;
    memcpy(out, m->lobe, (size_t)n * sizeof *out);
    Vec3 to = v3_sub(g->light_pos, x);
    double len = v3_length(to);
    if (!(m->light_share > 0) || !(len > 0))
        return n;
    Vec3 mu = v3_scale(to, 1 / len);
    for (int k = 0; k < GUIDE_PHASE_LOBES; k++)
        if (g->light_shape.w[k] > 0) {
            double w = m->light_share * g->light_shape.w[k];
            out[n++] = (GuideLobe){mu, g->light_shape.kappa[k], w, w * g->light_shape.norm[k]};
        }
    return n;
}

bool guide_product(const Guide *guide, const GuideMixture *leaf, Vec3 x, Vec3 d, double g,
                   GuideMixture *out)
{
    GuideLobe whole[GUIDE_LOBES + GUIDE_PHASE_LOBES];
    int n_whole = with_light(guide, leaf, x, whole);
    const PhaseLobes *ph = phase_lobes(guide, g);
    Vec3 mu_p = g < 0 ? v3_scale(d, -1) : d, kmu[GUIDE_LOBES + GUIDE_PHASE_LOBES];
    for (int i = 0; i < n_whole; i++)
        kmu[i] = v3_scale(whole[i].mu, whole[i].kappa);
    double total = 0;
    int n = 0;
    for (int k = 0; k < GUIDE_PHASE_LOBES; k++) {
        double kappa_p = ph->kappa[k], c_p = ph->norm[k];
        Vec3 kp = v3_scale(mu_p, kappa_p);
        for (int i = 0; i < n_whole; i++) {
            const GuideLobe *l = &whole[i];
            Vec3 v = v3_add(kmu[i], kp);
            double kappa = v3_length(v);
            /* l->norm is l->w times its normalisation; one division per pair, by kappa */
            double w = ph->w[k] * l->norm * c_p * vmf_inv_norm(kappa) *
                       exp(num_min(0, kappa - l->kappa - kappa_p));
            if (!(w > 0) || !isfinite(w))
                continue;
            /* as they come: kappa mu, the weight unnormalised, no norm yet (guide_lobe) */
            out->lobe[n++] = (GuideLobe){kappa > 1e-9 ? v : l->mu, kappa, w, 0};
            total += w;
        }
    }
    if (!(total > 0) || !isfinite(total) || n == 0)
        return false;
    out->n = n;
    out->radiance = leaf->radiance * total;
    out->light_share = 0;
    out->weight_sum = total;
    /* The product of lobes i and k is C_ik exp(kappa_ik (mu_ik . w - 1)) with kappa_ik mu_ik =
     * kappa_i mu_i + kappa_k d, and its weight carries exp(kappa_ik - kappa_i - kappa_k), so
     * the sum of all of them, the mixture sampled, is the leaf's lobes times the phase lobes
     * over the total: guide_pdf evaluates it so, n_whole + 3 exponentials instead of one per
     * product lobe. (Hence no lobe is dropped, however small: the factors hold them all.) */
    out->n_factor = n_whole;
    memcpy(out->factor, whole, (size_t)n_whole * sizeof *whole);
    out->phase_axis = mu_p;
    for (int k = 0; k < GUIDE_PHASE_LOBES; k++) {
        out->phase_kappa[k] = ph->kappa[k];
        out->phase_norm[k] = ph->w[k] * ph->norm[k];
    }
    out->inv_total = 1 / total;
    return true;
}

/* Before any fit: lobes toward the corners of a regular tetrahedron (alternate corners of a
 * cube), broad, alike: no direction favoured. */
_Static_assert(GUIDE_LOBES == 4, "initial_mixture spreads four lobes");
static void initial_mixture(GuideMixture *m, bool has_light)
{
    static const double corner[GUIDE_LOBES][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    m->n = GUIDE_LOBES;
    m->n_factor = 0; /* a leaf's pdf: the sum of its lobes */
    m->radiance = 0;
    m->light_share = has_light ? 1.0 / (GUIDE_LOBES + 1) : 0;
    for (int i = 0; i < GUIDE_LOBES; i++) {
        Vec3 mu = v3_normalize(v3(corner[i][0], corner[i][1], corner[i][2]));
        set_lobe(&m->lobe[i], mu, 2.0, (1 - m->light_share) / GUIDE_LOBES);
    }
}

/* ---- fitting ---- */

static Vec3 sample_dir(const GuideSample *s)
{
    return v3(s->dir[0], s->dir[1], s->dir[2]);
}

static Vec3 sample_pos(const GuideSample *s)
{
    return v3(s->x[0], s->x[1], s->x[2]);
}

/* Weighted EM over the samples in[0..n) of one leaf, from m as it is: its lobes, and the
 * light's component (fixed in shape, its share learned) where the guide has a light. */
static void fit(const Guide *g, GuideMixture *m, const GuideSample *in, size_t n, int iterations)
{
    double mean = 0;
    size_t positive = 0;
    for (size_t i = 0; i < n; i++)
        if (in[i].weight > 0 && isfinite(in[i].weight))
            mean += in[i].weight, positive++;
    if (positive < GUIDE_MIN_SAMPLES || !(mean > 0))
        return;
    mean /= (double)positive;
    double cap = WEIGHT_CAP * mean;
    int parts = m->n + (g->has_light ? 1 : 0); /* the light's component is the last */
    for (int it = 0; it < iterations; it++) {
        double W[GUIDE_LOBES + 1] = {0}, N[GUIDE_LOBES + 1] = {0}, total = 0;
        Vec3 R[GUIDE_LOBES] = {{0, 0, 0}};
        for (size_t i = 0; i < n; i++) {
            double w = in[i].weight;
            if (!(w > 0) || !isfinite(w))
                continue;
            w = num_min(w, cap);
            Vec3 dir = sample_dir(&in[i]);
            double p[GUIDE_LOBES + 1], sum = 0;
            for (int j = 0; j < m->n; j++)
                sum += p[j] = lobe_pdf(&m->lobe[j], dir);
            if (g->has_light)
                sum += p[m->n] = m->light_share * light_pdf(g, sample_pos(&in[i]), dir);
            if (!(sum > 0))
                continue;
            if (g->has_light) {
                double gamma = p[m->n] / sum;
                W[m->n] += w * gamma;
                N[m->n] += gamma;
            }
            for (int j = 0; j < m->n; j++) {
                double gamma = p[j] / sum;
                W[j] += w * gamma;
                N[j] += gamma;
                R[j] = v3_add(R[j], v3_scale(dir, w * gamma));
            }
            total += w;
        }
        if (!(total > 0))
            return;
        if (g->has_light)
            m->light_share =
                (W[m->n] + WEIGHT_PRIOR * total / parts) / (total * (1 + WEIGHT_PRIOR));
        for (int j = 0; j < m->n; j++) {
            double w = (W[j] + WEIGHT_PRIOR * total / parts) / (total * (1 + WEIGHT_PRIOR));
            double len = v3_length(R[j]);
            if (!(W[j] > 0) || !(len > 0)) {
                set_lobe(&m->lobe[j], m->lobe[j].mu, m->lobe[j].kappa, w);
                continue;
            }
            double kappa = (N[j] * vmf_kappa(len / W[j]) + PRIOR_SAMPLES * PRIOR_KAPPA) /
                           (N[j] + PRIOR_SAMPLES);
            set_lobe(&m->lobe[j], v3_scale(R[j], 1 / len), kappa, w);
        }
    }
}

/* ---- the tree ---- */

static int leaf_of(const Guide *g, Vec3 x)
{
    const Node *nd = &g->nodes[0];
    for (int guard = 0; nd->axis >= 0 && guard <= MAX_TREE_DEPTH; guard++) {
        double v = nd->axis == 0 ? x.x : nd->axis == 1 ? x.y : x.z;
        nd = &g->nodes[nd->child + (v >= nd->split)];
    }
    return nd->child;
}

bool guide_bounds(const Guide *g, Vec3 *lo, Vec3 *hi)
{
    if (!g->has_tree)
        return false;
    *lo = g->nodes[0].lo;
    *hi = g->nodes[0].hi;
    return true;
}

const GuideMixture *guide_lookup(const Guide *g, Vec3 x)
{
    if (!g->has_tree)
        return NULL;
    int leaf = leaf_of(g, x);
    return g->fitted[leaf] && g->contrast[leaf] >= g->min_contrast &&
                   g->variation[leaf] >= g->min_variation
               ? &g->mix[leaf]
               : NULL;
}

void guide_set_light(Guide *g, Vec3 position, double ecc)
{
    g->has_light = true;
    g->light_pos = position;
    guide_fit_phase(g, ecc); /* the medium's own fit, which the product uses too */
    g->light_shape = *phase_lobes(g, ecc);
    /* the spike alone: the phase fit's broadest lobe left out, the others' weights made whole.
     * With it the component spread part of its share over the whole sphere about the light,
     * which the leaf's own lobes cover; without it the dense cloud renders 5 % and the cloud
     * lit from three sides 12 % more efficiently (bench/RESULTS.md); one lobe alone was
     * worse lit from three sides. */
    int broadest = 0;
    for (int k = 1; k < GUIDE_PHASE_LOBES; k++)
        if (g->light_shape.kappa[k] < g->light_shape.kappa[broadest])
            broadest = k;
    double rest = 1 - g->light_shape.w[broadest];
    if (rest > 0) {
        for (int k = 0; k < GUIDE_PHASE_LOBES; k++)
            g->light_shape.w[k] = k == broadest ? 0 : g->light_shape.w[k] / rest;
    }
}

void guide_fit_phase(Guide *g, double ecc)
{
    for (int i = 0; i < g->n_exact; i++)
        if (g->exact_g[i] == fabs(ecc))
            return;
    if (g->n_exact < GUIDE_PHASE_FITS) {
        g->exact_g[g->n_exact] = fabs(ecc);
        fit_phase(num_min(fabs(ecc), 0.9999), &g->exact[g->n_exact++]);
    }
}

int guide_guiding_leaves(const Guide *g, int *fitted)
{
    int n = 0;
    *fitted = 0;
    for (int i = 0; g->has_tree && i < g->n_leaves; i++) {
        *fitted += g->fitted[i];
        n += g->fitted[i] && g->contrast[i] >= g->min_contrast &&
             g->variation[i] >= g->min_variation;
    }
    return n;
}

Guide *guide_new(int n_tiles, double min_contrast, double min_variation)
{
    Guide *g = calloc(1, sizeof *g);
    if (!g)
        return NULL;
    g->n_tiles = n_tiles > 0 ? n_tiles : 1;
    g->buf = calloc((size_t)g->n_tiles, sizeof *g->buf);
    g->nodes = malloc((size_t)(2 * GUIDE_MAX_LEAVES) * sizeof *g->nodes);
    g->mix = malloc((size_t)GUIDE_MAX_LEAVES * sizeof *g->mix);
    g->fitted = calloc((size_t)GUIDE_MAX_LEAVES, sizeof *g->fitted);
    g->leaf_node = malloc((size_t)GUIDE_MAX_LEAVES * sizeof *g->leaf_node);
    g->contrast = calloc((size_t)GUIDE_MAX_LEAVES, sizeof *g->contrast);
    g->min_contrast = min_contrast;
    g->min_variation = min_variation;
    g->variation = calloc((size_t)GUIDE_MAX_LEAVES, sizeof *g->variation);
    if (!g->buf || !g->nodes || !g->mix || !g->fitted || !g->leaf_node || !g->contrast ||
        !g->variation) {
        guide_free(g);
        return NULL;
    }
    for (int i = 0; i <= PHASE_TABLE_STEPS; i++)
        fit_phase((double)i / PHASE_TABLE_STEPS * (i == PHASE_TABLE_STEPS ? 0.995 : 1),
                  &g->phase[i]);
    size_t share = GUIDE_MAX_SAMPLES / (size_t)g->n_tiles;
    g->tile_cap = share > 256 ? share : 256;
    g->peak_bytes = sizeof *g + (size_t)g->n_tiles * sizeof *g->buf +
                    (size_t)GUIDE_MAX_LEAVES * (2 * sizeof(Node) + sizeof(GuideMixture) +
                                                sizeof(bool) + sizeof(int) + 2 * sizeof(float));
    return g;
}

void guide_free(Guide *g)
{
    if (!g)
        return;
    for (int i = 0; g->buf && i < g->n_tiles; i++)
        free(g->buf[i].s);
    free(g->buf), free(g->nodes), free(g->mix), free(g->fitted), free(g->leaf_node);
    free(g->contrast), free(g->variation);
    free(g);
}

void guide_record(Guide *g, int tile, const GuideSample *s)
{
    Buffer *b = &g->buf[tile];
    if (b->n == b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 256;
        if (cap > g->tile_cap)
            cap = g->tile_cap;
        GuideSample *grown = cap > b->cap ? realloc(b->s, cap * sizeof *grown) : NULL;
        if (!grown) {
            b->dropped++;
            return;
        }
        b->s = grown;
        b->cap = cap;
    }
    b->s[b->n++] = *s;
}

static double axis_of(Vec3 v, int axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

/* Splits the leaf of node `at` in two at the middle of its longest side; the new leaf starts
 * from the old one's mixture. false when there is no room. */
static bool split_leaf(Guide *g, int at)
{
    if (g->n_leaves >= GUIDE_MAX_LEAVES || g->n_nodes + 2 > 2 * GUIDE_MAX_LEAVES ||
        g->nodes[at].depth >= MAX_TREE_DEPTH)
        return false;
    Node *nd = &g->nodes[at];
    Vec3 ext = v3_sub(nd->hi, nd->lo);
    int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
    double split = 0.5 * (axis_of(nd->lo, axis) + axis_of(nd->hi, axis));
    int old_leaf = nd->child, new_leaf = g->n_leaves++;
    int left = g->n_nodes, right = left + 1;
    g->n_nodes += 2;
    Node l = {-1, old_leaf, 0, nd->lo, nd->hi, nd->depth + 1}, r = l;
    r.child = new_leaf;
    if (axis == 0)
        l.hi.x = r.lo.x = split;
    else if (axis == 1)
        l.hi.y = r.lo.y = split;
    else
        l.hi.z = r.lo.z = split;
    g->nodes[left] = l, g->nodes[right] = r;
    nd->axis = axis, nd->split = split, nd->child = left;
    g->mix[new_leaf] = g->mix[old_leaf];
    g->fitted[new_leaf] = g->fitted[old_leaf];
    g->contrast[new_leaf] = g->contrast[old_leaf];
    g->variation[new_leaf] = g->variation[old_leaf];
    g->leaf_node[old_leaf] = left, g->leaf_node[new_leaf] = right;
    return true;
}

/* Stable partition of s[0..n) by x[axis] < split into tmp, back into s; returns the left
 * part's size. */
static size_t partition(GuideSample *s, GuideSample *tmp, size_t n, int axis, double split)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (axis_of(sample_pos(&s[i]), axis) < split)
            tmp[k++] = s[i];
    size_t left = k;
    for (size_t i = 0; i < n; i++)
        if (!(axis_of(sample_pos(&s[i]), axis) < split))
            tmp[k++] = s[i];
    memcpy(s, tmp, n * sizeof *s);
    return left;
}

/* Splits node `at` (a leaf holding s[0..n)) while it holds too many, then fits its leaves. */
static void refine(Guide *g, int at, GuideSample *s, GuideSample *tmp, size_t n)
{
    if (n > GUIDE_SPLIT_SAMPLES && split_leaf(g, at)) {
        const Node *nd = &g->nodes[at];
        size_t left = partition(s, tmp, n, nd->axis, nd->split);
        int child = nd->child;
        refine(g, child, s, tmp, left);
        refine(g, child + 1, s + left, tmp, n - left);
        return;
    }
    int leaf = g->nodes[at].child;
    if (n < GUIDE_MIN_SAMPLES)
        return;
    bool first = !g->fitted[leaf];
    GuideMixture *m = &g->mix[leaf];
    fit(g, m, s, n, first ? 2 * EM_ITERATIONS : EM_ITERATIONS);
    double sum = 0; /* every sample: radiance over pdf estimates the integral, zeros too */
    for (size_t i = 0; i < n; i++)
        sum += isfinite(s[i].weight) && s[i].weight > 0 ? s[i].weight : 0;
    m->radiance = sum / (double)n;
    g->fitted[leaf] = true;
    double peak = 0; /* the light's component alone peaks at the sharpest phase lobe */
    for (int i = 0; i < m->n; i++)
        peak = num_max(peak, guide_pdf(m, m->lobe[i].mu));
    for (int k = 0; g->has_light && k < GUIDE_PHASE_LOBES; k++)
        peak =
            num_max(peak, m->light_share * g->light_shape.w[k] * vmf_norm(g->light_shape.kappa[k]));
    g->contrast[leaf] = (float)(4 * M_PI * peak);
    double v1 = 0, v2 = 0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(s[i].value))
            v1 += s[i].value, v2 += (double)s[i].value * s[i].value;
    g->variation[leaf] = v1 > 0 ? (float)(v2 * (double)n / (v1 * v1) - 1) : 0;
}

bool guide_update(Guide *g)
{
    size_t n = 0, held = 0;
    for (int t = 0; t < g->n_tiles; t++)
        n += g->buf[t].n, held += g->buf[t].cap * sizeof(GuideSample);
    g->rounds++;
    if (n == 0)
        return true;
    GuideSample *all = malloc(n * sizeof *all), *tmp = malloc(n * sizeof *tmp);
    int *leaf = malloc(n * sizeof *leaf);
    size_t *start = calloc((size_t)GUIDE_MAX_LEAVES + 1, sizeof *start);
    if (!all || !tmp || !leaf || !start) {
        free(all), free(tmp), free(leaf), free(start);
        return false;
    }
    size_t bytes = g->peak_bytes + held + n * (2 * sizeof *all + sizeof *leaf) +
                   (GUIDE_MAX_LEAVES + 1) * sizeof *start;
    size_t k = 0;
    for (int t = 0; t < g->n_tiles; t++) { /* tile order: the fit sees one order always */
        if (g->buf[t].n > 0)               /* a tile that got none has no buffer at all */
            memcpy(all + k, g->buf[t].s, g->buf[t].n * sizeof *all);
        k += g->buf[t].n;
        g->buf[t].n = 0;
    }
    if (!g->has_tree) { /* the root: the box of the first round's samples */
        Vec3 lo = sample_pos(&all[0]), hi = lo;
        for (size_t i = 1; i < n; i++) {
            Vec3 p = sample_pos(&all[i]);
            lo = v3(num_min(lo.x, p.x), num_min(lo.y, p.y), num_min(lo.z, p.z));
            hi = v3(num_max(hi.x, p.x), num_max(hi.y, p.y), num_max(hi.z, p.z));
        }
        g->nodes[0] = (Node){-1, 0, 0, lo, hi, 0};
        g->n_nodes = 1;
        g->n_leaves = 1;
        g->leaf_node[0] = 0;
        initial_mixture(&g->mix[0], g->has_light);
        g->has_tree = true;
    }
    /* the samples grouped by leaf, each group in tile order (a counting sort) */
    for (size_t i = 0; i < n; i++) {
        leaf[i] = leaf_of(g, sample_pos(&all[i]));
        start[leaf[i] + 1]++;
    }
    int leaves = g->n_leaves;
    for (int l = 0; l < leaves; l++)
        start[l + 1] += start[l];
    size_t *next = calloc((size_t)leaves, sizeof *next);
    if (!next) {
        free(all), free(tmp), free(leaf), free(start);
        return false;
    }
    memcpy(next, start, (size_t)leaves * sizeof *next);
    for (size_t i = 0; i < n; i++)
        tmp[next[leaf[i]]++] = all[i];
    memcpy(all, tmp, n * sizeof *all);
    free(next);
    for (int l = 0; l < leaves; l++)
        refine(g, g->leaf_node[l], all + start[l], tmp, start[l + 1] - start[l]);
    g->samples += n;
    if (bytes > g->peak_bytes)
        g->peak_bytes = bytes;
    free(all), free(tmp), free(leaf), free(start);
    return true;
}

void guide_stats(const Guide *g, GuideStats *out)
{
    size_t held = 0, dropped = 0;
    for (int t = 0; t < g->n_tiles; t++)
        held += g->buf[t].cap * sizeof(GuideSample), dropped += g->buf[t].dropped;
    *out = (GuideStats){g->rounds, g->n_leaves, g->samples, dropped,
                        g->peak_bytes > held ? g->peak_bytes : held};
}
