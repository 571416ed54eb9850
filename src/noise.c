/* noise.c: gradient noise (see noise.h). Improved-Perlin construction: gradients picked from
 * the 12 cube-edge directions by hashing the lattice point (a 64-bit mix, not a permutation
 * table), blended with the quintic fade; scaled into [0, 1] and clamped there, so [0, 1] is a
 * hard bound that interval arithmetic can rely on. */
#include "config.h"

#include "noise.h"

#include <math.h>
#include <stdint.h>

static uint64_t hash3(int64_t i, int64_t j, int64_t k)
{
    uint64_t h = (uint64_t)i * 0x9e3779b97f4a7c15ull ^ (uint64_t)j * 0xc2b2ae3d27d4eb4full ^
                 (uint64_t)k * 0x165667b19e3779f9ull;
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 29;
    return h;
}

/* The 12 cube-edge directions, each two of +-1 and a 0 (grad_range reads them too). */
static const signed char edge[12][3] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0},
                                        {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
                                        {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};

/* g . (x, y, z) by a table, not a twelve-way switch the branch predictor cannot guess: the
 * products by +-1 and 0 are exact, so the sums are the switch's to the sign of a zero. */
static double grad(uint64_t h, double x, double y, double z)
{
    const signed char *g = edge[h % 12];
    return g[0] * x + g[1] * y + g[2] * z;
}

static double fade(double t)
{
    return t * t * t * (t * (t * 6 - 15) + 10);
}
static double lerp(double t, double a, double b)
{
    return a + t * (b - a);
}

double noise3(double x, double y, double z)
{
    if (!isfinite(x) || !isfinite(y) || !isfinite(z))
        return NAN; /* undefined stays undefined: the renderer reads it as no medium */
    double fx = floor(x), fy = floor(y), fz = floor(z);
    int64_t i = (int64_t)fx, j = (int64_t)fy, k = (int64_t)fz;
    double u = x - fx, v = y - fy, w = z - fz;
    double a = fade(u), b = fade(v), c = fade(w);
    double n000 = grad(hash3(i, j, k), u, v, w);
    double n100 = grad(hash3(i + 1, j, k), u - 1, v, w);
    double n010 = grad(hash3(i, j + 1, k), u, v - 1, w);
    double n110 = grad(hash3(i + 1, j + 1, k), u - 1, v - 1, w);
    double n001 = grad(hash3(i, j, k + 1), u, v, w - 1);
    double n101 = grad(hash3(i + 1, j, k + 1), u - 1, v, w - 1);
    double n011 = grad(hash3(i, j + 1, k + 1), u, v - 1, w - 1);
    double n111 = grad(hash3(i + 1, j + 1, k + 1), u - 1, v - 1, w - 1);
    double n = lerp(c, lerp(b, lerp(a, n000, n100), lerp(a, n010, n110)),
                    lerp(b, lerp(a, n001, n101), lerp(a, n011, n111)));
    double v01 = 0.5 + 0.5 * n;
    return v01 < 0 ? 0 : v01 > 1 ? 1 : v01;
}

typedef struct Range {
    double lo, hi;
} Range;

/* g . (u - ox, v - oy, w - oz) over the box of (u, v, w): linear, so exact at the ends. */
static Range grad_range(uint64_t h, Range u, Range v, Range w, int ox, int oy, int oz)
{
    Range d[3] = {{u.lo - ox, u.hi - ox}, {v.lo - oy, v.hi - oy}, {w.lo - oz, w.hi - oz}};
    const signed char *c = edge[h % 12];
    Range r = {0, 0};
    for (int i = 0; i < 3; i++) {
        if (c[i] > 0)
            r.lo += d[i].lo, r.hi += d[i].hi;
        else if (c[i] < 0)
            r.lo -= d[i].hi, r.hi -= d[i].lo;
    }
    return r;
}

/* (1 - t) a + t b for t in [t.lo, t.hi] within [0, 1]: linear in each, so the ends bound it. */
static Range lerp_range(Range t, Range a, Range b)
{
    double lo1 = (1 - t.lo) * a.lo + t.lo * b.lo, lo2 = (1 - t.hi) * a.lo + t.hi * b.lo;
    double hi1 = (1 - t.lo) * a.hi + t.lo * b.hi, hi2 = (1 - t.hi) * a.hi + t.hi * b.hi;
    return (Range){fmin(lo1, lo2), fmax(hi1, hi2)};
}

void noise3_bound(double xlo, double xhi, double ylo, double yhi, double zlo, double zhi,
                  double *lo, double *hi)
{
    *lo = 0, *hi = 1;
    if (!(isfinite(xlo) && isfinite(xhi) && isfinite(ylo) && isfinite(yhi) && isfinite(zlo) &&
          isfinite(zhi)))
        return;
    double i0 = floor(xlo), i1 = floor(xhi), j0 = floor(ylo), j1 = floor(yhi), k0 = floor(zlo),
           k1 = floor(zhi);
    if ((i1 - i0 + 1) * (j1 - j0 + 1) * (k1 - k0 + 1) > 64)
        return;
    double nlo = INFINITY, nhi = -INFINITY;
    for (double k = k0; k <= k1; k++)
        for (double j = j0; j <= j1; j++)
            for (double i = i0; i <= i1; i++) {
                Range u = {fmax(0.0, xlo - i), fmin(1.0, xhi - i)};
                Range v = {fmax(0.0, ylo - j), fmin(1.0, yhi - j)};
                Range w = {fmax(0.0, zlo - k), fmin(1.0, zhi - k)};
                Range a = {fade(u.lo), fade(u.hi)}, b = {fade(v.lo), fade(v.hi)},
                      c = {fade(w.lo), fade(w.hi)}; /* fade is increasing on [0, 1] */
                int64_t ii = (int64_t)i, jj = (int64_t)j, kk = (int64_t)k;
                Range n[8];
                for (int q = 0; q < 8; q++) {
                    int ox = q & 1, oy = (q >> 1) & 1, oz = (q >> 2) & 1;
                    n[q] = grad_range(hash3(ii + ox, jj + oy, kk + oz), u, v, w, ox, oy, oz);
                }
                Range r = lerp_range(
                    c, lerp_range(b, lerp_range(a, n[0], n[1]), lerp_range(a, n[2], n[3])),
                    lerp_range(b, lerp_range(a, n[4], n[5]), lerp_range(a, n[6], n[7])));
                nlo = fmin(nlo, r.lo);
                nhi = fmax(nhi, r.hi);
            }
    /* the same scaling and clamp as noise3, widened a hair for rounding */
    *lo = fmax(0.0, 0.5 + 0.5 * nlo - 1e-12);
    *hi = fmin(1.0, 0.5 + 0.5 * nhi + 1e-12);
}

double turbulence1(double x, double y, double z, int octaves, double omega, double lambda)
{
    double sum = 0, amp = 1, f = 1;
    for (int i = 0; i < octaves; i++) {
        double t = 2 * noise3(x * f, y * f, z * f) - 0.5;
        if (i == 0)
            t = t < 0 ? 0 : t > 1 ? 1 : t;
        sum += amp * t;
        amp *= omega;
        f *= lambda;
    }
    return sum;
}

void turbulence3(double x, double y, double z, int octaves, double omega, double lambda,
                 double out[3])
{
    out[0] = out[1] = out[2] = 0;
    double amp = 1, f = 1;
    for (int i = 0; i < octaves; i++) {
        double px = x * f, py = y * f, pz = z * f;
        /* three decorrelated noises from offset lattices */
        out[0] += amp * (2 * noise3(px, py, pz) - 1);
        out[1] += amp * (2 * noise3(px + 31.416, py - 17.23, pz + 5.77) - 1);
        out[2] += amp * (2 * noise3(px - 11.31, py + 43.7, pz - 23.9) - 1);
        amp *= omega;
        f *= lambda;
    }
}

double turbulence_bound(int octaves, double omega)
{
    double sum = 0, amp = 1;
    for (int i = 0; i < octaves; i++, amp *= fabs(omega))
        sum += amp;
    return sum;
}
