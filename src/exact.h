/* exact.h: the fixed-point sums that let a render split into pieces merge to the very bits of
 * one render of all the samples.
 *
 * Sums of doubles depend on the order of the additions: a render adding its samples in pass
 * order and a merge adding the sums of four sample ranges get different last bits, and a float
 * image rounds some pixel the other way. Integer addition is associative, so nullray sums every
 * sample in fixed point in a 128-bit integer: a sample's value in units of 2^-EXACT_SUM_BITS
 * (its square in units of 2^-EXACT_SQUARE_BITS), rounded to nearest once. Any split of the
 * samples (sample ranges, threads, checkpoints) then adds up to the same integer.
 *
 * The ranges: a pixel holds at most EXACT_MAX_SAMPLES samples, and a sample's channel above
 * EXACT_SAMPLE_LIMIT in magnitude is clamped to it (counted and reported), so no sum can
 * overflow: 2^20 samples x 2^32 x 2^74 < 2^127, and 2^20 x 2^64 x 2^42 < 2^127. Values are
 * resolved to 5e-23, squares to 2e-13: far finer than the float images they become. Header
 * only; image.h stores the integers, render.c makes and reads them. */
#ifndef NR_EXACT_H
#define NR_EXACT_H

#include <math.h>

typedef __int128 ExactSum;

enum { EXACT_SUM_BITS = 74, EXACT_SQUARE_BITS = 42, EXACT_MAX_SAMPLES = 1 << 20 };
#define EXACT_SAMPLE_LIMIT 0x1p32

/* v (finite, |v| <= 2^106 in those units) in units of 2^-bits, rounded to nearest (even).
 * Scaling by a power of two is exact; below 2^62 the rounding is llrint's (one instruction),
 * above it the value is an integer already, which the conversion keeps. */
static inline ExactSum exact_from(double v, int bits)
{
    double x = v * ldexp(1.0, bits);
    return fabs(x) < 0x1p62 ? (ExactSum)llrint(x) : (ExactSum)x;
}

/* a + b and a - b, wrapping around: real sums never come near the ends (the bounds above),
 * but the sums of a crafted file could, and a signed overflow must not be undefined. */
static inline ExactSum exact_add(ExactSum a, ExactSum b)
{
    return (ExactSum)((unsigned __int128)a + (unsigned __int128)b);
}

static inline ExactSum exact_sub(ExactSum a, ExactSum b)
{
    return (ExactSum)((unsigned __int128)a - (unsigned __int128)b);
}

/* The sum as a double (rounded to nearest once). */
static inline double exact_to(ExactSum s, int bits)
{
    return ldexp((double)s, -bits);
}

#endif
