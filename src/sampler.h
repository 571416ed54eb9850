/* sampler.h: the random numbers the estimators consume, behind one small interface.
 *
 * A Sampler is keyed by (seed, pixel, sample index), so every pixel sample draws the same
 * numbers whichever thread renders it: the image depends on the seed, never on the thread
 * count. Today the numbers come from PCG32 (O'Neill 2014); a stratified low-discrepancy
 * sampler can replace sampler_next without touching the estimators, which only ever ask for
 * the next number of their stream. Header-only; no state outside the struct. */
#ifndef NR_SAMPLER_H
#define NR_SAMPLER_H

#include <stdint.h>

typedef struct Sampler {
    uint64_t state, inc;
    uint32_t dimension; /* how many numbers this sample has drawn */
} Sampler;

static inline uint64_t sampler_mix(uint64_t x)
{
    /* splitmix64 finaliser: decorrelates neighbouring keys */
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

static inline uint32_t sampler_u32(Sampler *s)
{
    uint64_t old = s->state;
    s->state = old * 6364136223846793005ull + s->inc;
    uint32_t xorshifted = (uint32_t)(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = (uint32_t)(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31));
}

static inline Sampler sampler_start(uint64_t seed, uint64_t pixel, uint64_t sample)
{
    Sampler s;
    s.inc = (sampler_mix(seed ^ sampler_mix(pixel)) << 1u) | 1u;
    s.state = sampler_mix(sampler_mix(seed + 0x632be59bd9b4e019ull) ^ sampler_mix(sample) ^
                          (pixel * 0xd1342543de82ef95ull));
    s.dimension = 0;
    (void)sampler_u32(&s);
    return s;
}

/* The next number of this sample's stream, uniform in [0, 1). */
static inline double sampler_next(Sampler *s)
{
    s->dimension++;
    uint64_t hi = sampler_u32(s), lo = sampler_u32(s);
    return (double)((hi << 21) ^ lo) * 0x1p-53; /* 53 random bits */
}

#endif
