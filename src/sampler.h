/* sampler.h: the random numbers the estimators consume, behind one small interface.
 *
 * A number is a pure function of (seed, pixel, sample index, dimension): a counter-based
 * generator (a strong 64-bit mix of the key, splitmix64's finaliser applied twice), so every
 * pixel sample draws the same numbers whichever thread renders it and no two pixels' streams
 * are correlated (seeded streams of an LCG-based generator can be). A stratified
 * low-discrepancy sampler can replace sampler_next without touching the estimators, which only
 * ever ask for the next number of their sample. Header-only; no state outside the struct. */
#ifndef NR_SAMPLER_H
#define NR_SAMPLER_H

#include <stdint.h>

typedef struct Sampler {
    uint64_t key;       /* (seed, pixel, sample), mixed */
    uint64_t dimension; /* how many numbers this sample has drawn */
} Sampler;

static inline uint64_t sampler_mix(uint64_t x)
{
    /* splitmix64's finaliser: every input bit reaches every output bit */
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

static inline Sampler sampler_start(uint64_t seed, uint64_t pixel, uint64_t sample)
{
    Sampler s;
    s.key = sampler_mix(sampler_mix(sampler_mix(seed) ^ pixel) ^ sample);
    s.dimension = 0;
    return s;
}

/* The next number of this sample's stream, uniform in [0, 1), 53 random bits. */
static inline double sampler_next(Sampler *s)
{
    uint64_t v = sampler_mix(sampler_mix(s->key ^ (s->dimension++ * 0xd1b54a32d192ed03ull)));
    return (double)(v >> 11) * 0x1p-53;
}

#endif
