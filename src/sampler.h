/* sampler.h: the random numbers the estimators consume, behind one small interface.
 *
 * A number is a pure function of (seed, pixel, sample index, dimension), so every pixel sample
 * draws the same numbers whichever thread renders it. Two kinds:
 *
 * - independent: a counter-based generator (a strong 64-bit mix of the key, splitmix64's
 *   finaliser applied twice); no two pixels' streams are correlated (seeded streams of an
 *   LCG-based generator can be).
 * - sobol (the default): the first SAMPLER_SOBOL_DIMS numbers of a sample are Owen-scrambled
 *   Sobol points, taken in pairs of dimensions from the 2D Sobol (0,2)-sequence, each pair with
 *   its own nested uniform shuffle of the sample index and its own scramble of the values,
 *   seeded by (seed, pixel) (Burley 2020, "Practical hash-based Owen scrambling"). Every
 *   power-of-two run of a pixel's samples is then a (0,m,2)-net in each pair, so the smooth
 *   integrands of the first vertices (pixel position, hero channel, light choice, distances)
 *   converge faster than with independent numbers, and different pixels and pairs are
 *   decorrelated. Later numbers come from the independent generator.
 *   The samples of a pixel alternate between SAMPLER_REPLICATES independently scrambled
 *   sequences (sample i is point i / R of replicate i % R): the spread of the replicates'
 *   means is an honest estimate of the error of the pixel's mean, which the samples' own
 *   variance is not (stratified samples are negatively correlated, so it overstates it).
 *
 * Each scrambled point is uniform in the unit cube, so every estimator stays unbiased with
 * either kind. Header-only; no state outside the struct. */
#ifndef NR_SAMPLER_H
#define NR_SAMPLER_H

#include <stdbool.h>
#include <stdint.h>

typedef enum SamplerKind { SAMPLER_SOBOL, SAMPLER_INDEPENDENT } SamplerKind;

enum { SAMPLER_SOBOL_DIMS = 16, SAMPLER_REPLICATES = 2 };

typedef struct Sampler {
    uint64_t key;        /* (seed, pixel, sample), mixed: the independent numbers */
    uint64_t pixel_key;  /* (seed, pixel), mixed: the Sobol scrambles */
    uint32_t index;      /* the sample's index in its pixel */
    uint32_t dimension;  /* how many numbers this sample has drawn */
    uint32_t sobol_dims; /* 0 for the independent kind */
    uint32_t pair_index; /* the current pair of dimensions: its shuffled index */
    uint32_t pair_seed;  /* and the seed of its values' scrambles */
} Sampler;

static inline uint64_t sampler_mix(uint64_t x)
{
    /* splitmix64's finaliser: every input bit reaches every output bit */
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

static inline Sampler sampler_start(SamplerKind kind, uint64_t seed, uint64_t pixel,
                                    uint64_t sample)
{
    Sampler s;
    s.pixel_key = sampler_mix(sampler_mix(seed) ^ pixel);
    s.key = sampler_mix(s.pixel_key ^ sample);
    s.pixel_key = sampler_mix(s.pixel_key + sample % SAMPLER_REPLICATES);
    s.index = (uint32_t)(sample / SAMPLER_REPLICATES);
    s.dimension = 0;
    s.sobol_dims = kind == SAMPLER_SOBOL ? SAMPLER_SOBOL_DIMS : 0;
    return s;
}

static inline uint32_t sampler_reverse_bits(uint32_t x)
{
    x = (x << 16) | (x >> 16);
    x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
    x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
    x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
    return ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
}

/* A random permutation of 32-bit words in which bit k of the result depends only on bits
 * 0..k of the input (adding and multiplying by even numbers carry upwards only); applied to
 * bit-reversed numbers it is Owen scrambling, each digit flipped by a hash of the digits
 * above it (Laine and Karras 2011; the multiplier chain is Vegdahl's 2021 refinement). */
static inline uint32_t sampler_lk_permute(uint32_t x, uint32_t seed)
{
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

static inline uint32_t sampler_owen_scramble(uint32_t x, uint32_t seed)
{
    return sampler_reverse_bits(sampler_lk_permute(sampler_reverse_bits(x), seed));
}

/* The second dimension of the Sobol sequence, bit-reversed. Its generator matrix has columns
 * v_k = v_{k-1} xor (v_{k-1} >> 1) from v_0 = 2^31 (primitive polynomial x + 1); reversed,
 * column k is the polynomial (1 + x)^k over GF(2), so the point is the index's bits as a
 * polynomial evaluated at 1 + x. Since (1 + x)^(2^s) = 1 + x^(2^s), halves combine as
 * lo + (1 + x^(2^s)) hi: five xor-shifts instead of a loop over 32 bits. (The first dimension
 * is bit reversal; reversed, the index itself.) */
static inline uint32_t sampler_sobol_second_reversed(uint32_t i)
{
    i ^= (i >> 1) & 0x55555555u;
    i ^= (i >> 2) & 0x33333333u;
    i ^= (i >> 4) & 0x0f0f0f0fu;
    i ^= (i >> 8) & 0x00ff00ffu;
    return i ^ ((i >> 16) & 0x0000ffffu);
}

static inline uint64_t sampler_independent_bits(Sampler *s)
{
    return sampler_mix(sampler_mix(s->key ^ (s->dimension * 0xd1b54a32d192ed03ull)));
}

/* The next number of this sample's stream, uniform in [0, 1), 53 random bits. */
static inline double sampler_next(Sampler *s)
{
    uint32_t d = s->dimension;
    if (d < s->sobol_dims) {
        s->dimension++;
        if (!(d & 1)) { /* a new pair (numbers are drawn in order, so even comes first) */
            uint64_t pair_key = sampler_mix(s->pixel_key ^ (uint64_t)(d >> 1));
            s->pair_index = sampler_owen_scramble(s->index, (uint32_t)pair_key);
            s->pair_seed = (uint32_t)(pair_key >> 32);
        }
        /* owen_scramble(sobol(i)) = reverse(lk_permute(reverse(sobol(i)))), and the reversed
         * Sobol coordinates are i itself and sobol_second_reversed(i) */
        uint32_t r = (d & 1) ? sampler_sobol_second_reversed(s->pair_index) : s->pair_index;
        uint32_t v =
            sampler_reverse_bits(sampler_lk_permute(r, s->pair_seed ^ (d & 1 ? 0x68bc21ebu : 0)));
        /* 32 stratified bits, then 21 independent ones below them */
        uint64_t low = sampler_mix(s->key + d) >> 43;
        return (double)(((uint64_t)v << 21) | low) * 0x1p-53;
    }
    uint64_t bits = sampler_independent_bits(s);
    s->dimension++;
    return (double)(bits >> 11) * 0x1p-53;
}

#endif
