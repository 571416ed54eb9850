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

static double grad(uint64_t h, double x, double y, double z)
{
    switch (h % 12) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    default: return -y - z;
    }
}

static double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
static double lerp(double t, double a, double b) { return a + t * (b - a); }

double noise3(double x, double y, double z)
{
    if (!isfinite(x) || !isfinite(y) || !isfinite(z))
        return 0.5;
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
