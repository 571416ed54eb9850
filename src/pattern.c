/* pattern.c: POV-Ray's patterns (see pattern.h). The formulas follow POV-Ray 3.7's
 * descriptions in povray-surface-facts 4 (pattern.cpp there); the lattice noise is
 * nullray's own (noise.h), and so are the random feature points of cells and crackle (a hash
 * of the cell, where POV-Ray draws from its own tables), so those patterns match POV-Ray
 * statistically. Never allocates. */
#include "config.h"

#include "pattern.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "expr.h"
#include "noise.h"

static const char *const names[PAT_COUNT] = {[PAT_NONE] = "plain",
                                             [PAT_CHECKER] = "checker",
                                             [PAT_HEXAGON] = "hexagon",
                                             [PAT_BRICK] = "brick",
                                             [PAT_GRADIENT] = "gradient",
                                             [PAT_BOZO] = "bozo",
                                             [PAT_DENTS] = "dents",
                                             [PAT_GRANITE] = "granite",
                                             [PAT_WRINKLES] = "wrinkles",
                                             [PAT_MARBLE] = "marble",
                                             [PAT_WOOD] = "wood",
                                             [PAT_AGATE] = "agate",
                                             [PAT_LEOPARD] = "leopard",
                                             [PAT_ONION] = "onion",
                                             [PAT_RADIAL] = "radial",
                                             [PAT_SPHERICAL] = "spherical",
                                             [PAT_BOXED] = "boxed",
                                             [PAT_CYLINDRICAL] = "cylindrical",
                                             [PAT_PLANAR] = "planar",
                                             [PAT_SPIRAL1] = "spiral1",
                                             [PAT_SPIRAL2] = "spiral2",
                                             [PAT_RIPPLES] = "ripples",
                                             [PAT_WAVES] = "waves",
                                             [PAT_QUILTED] = "quilted",
                                             [PAT_CELLS] = "cells",
                                             [PAT_CRACKLE] = "crackle",
                                             [PAT_MANDEL] = "mandel",
                                             [PAT_FUNCTION] = "function",
                                             [PAT_PIGMENT_PATTERN] = "pigment_pattern",
                                             [PAT_OBJECT] = "object",
                                             [PAT_SLOPE] = "slope",
                                             [PAT_JULIA] = "julia",
                                             [PAT_MAGNET] = "magnet"};

const char *pattern_name(PatternKind kind)
{
    return kind >= 0 && kind < PAT_COUNT ? names[kind] : "?";
}

void pattern_init(Pattern *pat, PatternKind kind)
{
    *pat = (Pattern){.kind = kind, .frequency = 1, .octaves = 6, .omega = 0.5, .lambda = 2};
    if (kind == PAT_BRICK) {
        pat->vector = v3(8, 3, 4.5);
        pat->a = 0.5;
    } else if (kind == PAT_QUILTED) {
        pat->a = pat->b = 1;
    } else if (kind == PAT_CRACKLE) {
        pat->a = 2; /* metric */
        pat->form = v3(-1, 1, 0);
    } else if (kind == PAT_AGATE) {
        pat->a = 1; /* agate_turb */
    } else if (kind == PAT_GRADIENT) {
        pat->vector = v3(1, 0, 0);
    }
    pat->fractal = (Fractal){.iterations = 1,
                             .exponent = 2,
                             .exterior_type = 1,
                             .ifactor = 1,
                             .efactor = 1,
                             .magnet = 1};
}

bool pattern_is_list(PatternKind kind)
{
    return kind == PAT_CHECKER || kind == PAT_HEXAGON || kind == PAT_BRICK || kind == PAT_OBJECT;
}

/* ---- noise ---- */

/* POV-Ray's DNoise stands here as three offset copies of the scalar noise, each in [-1, 1]. */
static Vec3 dnoise(Vec3 p)
{
    return v3(2 * noise3(p.x + 31.416, p.y - 17.3, p.z + 5.1) - 1,
              2 * noise3(p.x - 11.7, p.y + 43.2, p.z - 29.9) - 1,
              2 * noise3(p.x + 71.1, p.y + 3.3, p.z + 59.7) - 1);
}

static double turbulence(const Pattern *pat, Vec3 p)
{
    return turbulence1(p.x, p.y, p.z, pat->octaves, pat->omega, pat->lambda);
}

static Vec3 dturbulence(const Pattern *pat, Vec3 p)
{
    double t[3];
    turbulence3(p.x, p.y, p.z, pat->octaves, pat->omega, pat->lambda, t);
    return v3(t[0], t[1], t[2]);
}

static bool has_turbulence(const Pattern *pat)
{
    return pat->turbulence.x != 0 || pat->turbulence.y != 0 || pat->turbulence.z != 0;
}

/* A well-mixed 32-bit hash of a lattice cell (splitmix64's finaliser). */
static uint64_t cell_hash(int64_t i, int64_t j, int64_t k, uint64_t salt)
{
    uint64_t h = (uint64_t)i * 0x9E3779B97F4A7C15u ^ (uint64_t)j * 0xC2B2AE3D27D4EB4Fu ^
                 (uint64_t)k * 0x165667B19E3779F9u ^ salt;
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9u;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBu;
    h ^= h >> 31;
    return h;
}

static double hash01(uint64_t h)
{
    return (double)(h >> 11) * (1.0 / 9007199254740992.0);
}

static double tri(double v)
{
    double f = v - floor(v);
    return f < 0.5 ? 2 * f : 2 * (1 - f);
}

/* ---- the formulas ---- */

static double hexagon(double x, double z)
{
    /* hexagons of side 1 with corners on +-x: columns m at x = 1.5 m, rows k at
     * z = sqrt(3) (k + m / 2); the nearest centre owns the point; (k - m) mod 3 colours it so
     * that neighbours differ and the pattern is mirror symmetric in x, as POV-Ray's is */
    const double s3 = sqrt(3.0);
    double fm = x / 1.5;
    int64_t m0 = (int64_t)floor(fm);
    double best = INFINITY;
    int64_t bm = 0, bk = 0;
    for (int64_t m = m0 - 1; m <= m0 + 2; m++) {
        double kz = z / s3 - 0.5 * (double)m;
        int64_t k0 = (int64_t)floor(kz);
        for (int64_t k = k0 - 1; k <= k0 + 2; k++) {
            double cx = 1.5 * (double)m, cz = s3 * ((double)k + 0.5 * (double)m);
            double d = (x - cx) * (x - cx) + (z - cz) * (z - cz);
            if (d < best)
                best = d, bm = m, bk = k;
        }
    }
    int64_t c = (bk - bm) % 3;
    return (double)(c < 0 ? c + 3 : c);
}

static double frac01(double v)
{
    return v - floor(v);
}

/* POV-Ray's brick: mortar layers every size.y, head joints every size.x (offset by half a
 * brick on alternate courses) and every size.z (offset the other way), mortar in world units. */
static double brick(const Pattern *pat, Vec3 p)
{
    double m = pat->a, fudge = 1e-10 + m;
    Vec3 s = pat->vector;
    double x = p.x + fudge, y = p.y + fudge, z = p.z + fudge;
    if (frac01(y / s.y) <= m / s.y)
        return 0;
    bool even = frac01(y / s.y * 0.5) <= 0.5;
    double bx = frac01(x / s.x + (even ? 0 : 0.5)), bz = frac01(z / s.z + (even ? 0.5 : 0));
    if (bx <= m / s.x || bz <= m / s.z)
        return 0;
    return 1;
}

static double quilted(const Pattern *pat, Vec3 p)
{
    double q[3] = {p.x - floor(p.x) - 0.5, p.y - floor(p.y) - 0.5, p.z - floor(p.z) - 0.5};
    double t = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    double c0 = pat->a, c1 = pat->b;
    double c = (t * t * t + 3 * t * (1 - t) * (1 - t) * c0 + 3 * t * t * (1 - t) * c1) / sqrt(0.75);
    return (fabs(q[0]) + fabs(q[1]) + fabs(q[2])) * c / 3;
}

/* The wave sources of ripples and waves: POV-Ray's ten, from its random number generator
 * (its LCG for the frequencies; the directions here from nullray's noise). */
enum { N_WAVES = 10 };

static void wave_source(int i, Vec3 *centre, double *freq)
{
    uint32_t r = (uint32_t)-560851967;
    double f = 1;
    for (int k = 0; k <= i; k++) {
        r = r * 1812433253u + 12345u;
        f = ((r >> 16) & 0x7FFF) * 0.000030518509476 + 0.01;
    }
    Vec3 d = dnoise(v3(i, 0, 0));
    double len = v3_length(d);
    *centre = len > 0 ? v3_scale(d, 1 / len) : v3(1, 0, 0);
    *freq = f;
}

static double ripples_or_waves(const Pattern *pat, Vec3 p, bool waves)
{
    double sum = 0;
    for (int i = 0; i < N_WAVES; i++) {
        Vec3 c;
        double f;
        wave_source(i, &c, &f);
        double d = v3_length(v3_sub(p, c));
        if (waves)
            sum += sin(2 * M_PI * (d * pat->frequency * f + pat->phase)) / f;
        else
            sum += sin(2 * M_PI * (d * pat->frequency + pat->phase));
    }
    sum /= N_WAVES;
    return waves ? 0.2 * (2.5 + sum) : 0.5 * (1 + sum);
}

/* A random point in each unit cell; distances to those of the 81 cells within a 3-D knight's
 * move (POV-Ray's neighbourhood), the nearest three kept. */
static double crackle(const Pattern *pat, Vec3 p)
{
    int64_t ci = (int64_t)floor(p.x), cj = (int64_t)floor(p.y), ck = (int64_t)floor(p.z);
    double d[3] = {INFINITY, INFINITY, INFINITY};
    Vec3 nearest = p;
    double metric = pat->a;
    for (int dx = -2; dx <= 2; dx++)
        for (int dy = -2; dy <= 2; dy++)
            for (int dz = -2; dz <= 2; dz++) {
                int twos = (abs(dx) == 2) + (abs(dy) == 2) + (abs(dz) == 2);
                if (twos > 1)
                    continue;
                int64_t i = ci + dx, j = cj + dy, k = ck + dz;
                uint64_t h = cell_hash(i, j, k, 0x5EEDu);
                Vec3 f = v3((double)i + hash01(h), (double)j + hash01(cell_hash(i, j, k, h)),
                            (double)k + hash01(cell_hash(i, j, k, h ^ 0xABCDu)));
                Vec3 v = v3_sub(f, p);
                double dist;
                if (metric == 2)
                    dist = v3_length(v);
                else if (metric == 1)
                    dist = fabs(v.x) + fabs(v.y) + fabs(v.z);
                else
                    dist = pow(pow(fabs(v.x), metric) + pow(fabs(v.y), metric) +
                                   pow(fabs(v.z), metric),
                               1 / metric);
                if (dist < d[0]) {
                    d[2] = d[1], d[1] = d[0], d[0] = dist;
                    nearest = f;
                } else if (dist < d[1]) {
                    d[2] = d[1], d[1] = dist;
                } else if (dist < d[2]) {
                    d[2] = dist;
                }
            }
    if (pat->solid)
        return noise3(nearest.x, nearest.y, nearest.z);
    if (pat->b != 0) { /* offset */
        double o = pow(pat->b, metric);
        for (int i = 0; i < 3; i++)
            d[i] += o;
    }
    double v = pat->form.x * d[0] + pat->form.y * d[1] + pat->form.z * d[2];
    return fmin(1.0, fmax(0.0, v));
}

/* The value of a point that escaped after iters steps at z = a + bi. */
static double fractal_exterior(const Fractal *f, int iters, double a, double b)
{
    switch (f->exterior_type) {
    case 0:
        return f->efactor;
    case 1:
        return (double)iters / f->iterations;
    case 2:
        return a * f->efactor;
    case 3:
        return b * f->efactor;
    case 4:
        return a * a * f->efactor;
    case 5:
        return b * b * f->efactor;
    case 6:
        return sqrt(a * a + b * b) * f->efactor;
    case 7: /* the escape count modulo efactor, over efactor */
    case 8: {
        unsigned m = (unsigned)f->efactor + (f->exterior_type == 8);
        return m > 0 ? (double)(iters % m) / f->efactor : 0;
    }
    default:
        return 0;
    }
}

/* The value of a point that never escaped, ending at a + bi, nearest the origin at mindist2. */
static double fractal_interior(const Fractal *f, double a, double b, double mindist2)
{
    switch (f->interior_type) {
    case 0:
        return f->ifactor;
    case 1:
        return sqrt(mindist2) * f->ifactor;
    case 2:
        return a * f->ifactor;
    case 3:
        return b * f->ifactor;
    case 4:
        return a * a * f->ifactor;
    case 5:
        return b * b * f->ifactor;
    case 6: /* POV-Ray's own precedence: only b^2 takes the factor */
        return a * a + b * b * f->ifactor;
    default:
        return 0;
    }
}

/* mandel (z_0 = p, c = p) and julia (z_0 = p, c given): z^exponent + c. */
static double mandel_julia(const Pattern *pat, Vec3 p)
{
    const Fractal *f = &pat->fractal;
    bool julia = pat->kind == PAT_JULIA;
    double cr = julia ? f->cr : p.x, ci = julia ? f->ci : p.y;
    double a = p.x, b = p.y, mindist2 = a * a + b * b;
    for (int i = 0; i < f->iterations; i++) {
        double za = a, zb = b; /* z^e by repeated products */
        for (int k = 1; k < f->exponent; k++) {
            double na = za * a - zb * b;
            zb = za * b + zb * a;
            za = na;
        }
        a = za + cr;
        b = zb + ci;
        double d2 = a * a + b * b;
        mindist2 = fmin(mindist2, d2);
        if (d2 > 4)
            return fractal_exterior(f, i, a, b);
    }
    return fractal_interior(f, a, b, mindist2);
}

/* POV-Ray's magnet fractals: z <- ((z^2 + c - 1) / (2z + c - 2))^2 (type 1) or
 * ((z^3 + 3(c-1)z + (c-1)(c-2)) / (3z^2 + 3(c-2)z + (c-1)(c-2) + 1))^2 (type 2), from z = 0
 * with c = p (mandel form) or from z = p with c given (julia form), until |z| passes 100 or
 * z comes within 0.01 of 1. */
static double magnet(const Pattern *pat, Vec3 p)
{
    const Fractal *f = &pat->fractal;
    double cr = f->julia ? f->cr : p.x, ci = f->julia ? f->ci : p.y;
    double a = f->julia ? p.x : 0, b = f->julia ? p.y : 0;
    double mindist2 = f->julia ? a * a + b * b : 10000;
    double c1r = cr - 1, c2r = cr - 2;
    double c12r = c1r * c2r - ci * ci, c12i = (c1r + c2r) * ci; /* (c-1)(c-2) */
    for (int i = 0; i < f->iterations; i++) {
        double a2 = a * a, b2 = b * b, nr, ni, dr, di;
        if (f->magnet == 1) {
            nr = a2 - b2 + c1r, ni = 2 * a * b + ci;
            dr = 2 * a + c2r, di = 2 * b + ci;
        } else {
            nr = a2 * a - 3 * a * b2 + 3 * (a * c1r - b * ci) + c12r;
            ni = 3 * a2 * b - b2 * b + 3 * (a * ci + b * c1r) + c12i;
            dr = 3 * (a2 - b2) + 3 * (a * c2r - b * ci) + c12r + 1;
            di = 6 * a * b + 3 * (a * ci + b * c2r) + c12i;
        }
        double den = dr * dr + di * di;
        double qa = (nr * dr + ni * di) / den, qb = (ni * dr - nr * di) / den;
        a = qa * qa - qb * qb;
        b = 2 * qa * qb;
        double d2 = a * a + b * b;
        mindist2 = fmin(mindist2, d2);
        if (!isfinite(d2) || d2 > 10000.0 || (a - 1) * (a - 1) + b * b < 1 / 10000.0)
            return fractal_exterior(f, i, a, b);
    }
    return fractal_interior(f, a, b, mindist2);
}

double pattern_shape(PatternKind kind, Vec3 direction, Vec3 q)
{
    switch (kind) {
    case PAT_GRADIENT: {
        double v = v3_dot(q, direction);
        return v > 1 ? fmod(v, 1.0) : v;
    }
    case PAT_BOZO:
        return noise3(q.x, q.y, q.z);
    case PAT_SPHERICAL: {
        double r = v3_length(q);
        return r <= 1 ? 1 - r : 0;
    }
    case PAT_BOXED: {
        double m = fmax(fabs(q.x), fmax(fabs(q.y), fabs(q.z)));
        return m <= 1 ? 1 - m : 0;
    }
    case PAT_CYLINDRICAL: {
        double r = sqrt(q.x * q.x + q.z * q.z);
        return r <= 1 ? 1 - r : 0;
    }
    case PAT_PLANAR:
        return fabs(q.y) <= 1 ? 1 - fabs(q.y) : 0;
    default:
        return 0;
    }
}

double pattern_formula(const Pattern *pat, Vec3 q)
{
    double x = q.x, y = q.y, z = q.z;
    switch (pat->kind) {
    case PAT_NONE:
        return 0;
    case PAT_CHECKER: {
        long parity = (long)(floor(x + 1e-9) + floor(y + 1e-9) + floor(z + 1e-9));
        return (double)(parity & 1);
    }
    case PAT_HEXAGON:
        return hexagon(x, z);
    case PAT_BRICK:
        return brick(pat, q);
    case PAT_GRADIENT:
    case PAT_BOZO:
    case PAT_SPHERICAL:
    case PAT_BOXED:
    case PAT_CYLINDRICAL:
    case PAT_PLANAR:
        return pattern_shape(pat->kind, pat->vector, q);
    case PAT_DENTS: {
        double n = noise3(x, y, z);
        return n * n * n;
    }
    case PAT_GRANITE: {
        double sum = 0, f = 4;
        for (int i = 0; i < 6; i++, f *= 2)
            sum += fmin(0.5, fabs(1 - 2 * noise3(x * f, y * f, z * f))) / (1 << i);
        return sum;
    }
    case PAT_WRINKLES: {
        double sum = 0, f = 1, amp = 1;
        for (int i = 0; i < 10; i++, f *= 2, amp *= 0.5)
            sum += amp * fmin(1.0, fmax(0.0, 2 * noise3(x * f, y * f, z * f) - 0.5));
        return sum / 2;
    }
    case PAT_MARBLE:
        return x + (has_turbulence(pat) ? pat->turbulence.x * turbulence(pat, q) : 0);
    case PAT_WOOD: {
        double px = x, py = y;
        if (has_turbulence(pat)) {
            Vec3 t = dturbulence(pat, q);
            px += sin(2 * M_PI * (x + t.x) * pat->turbulence.x);
            py += sin(2 * M_PI * (y + t.y) * pat->turbulence.y);
        }
        return sqrt(px * px + py * py);
    }
    case PAT_AGATE: {
        double t = pat->a * turbulence(pat, q);
        double v = 0.5 * (sin(2 * M_PI * (1.3 * t + 1.1 * z)) + 1);
        return v < 0 ? 0 : pow(fmin(1.0, v), 0.77);
    }
    case PAT_LEOPARD: {
        double v = (sin(x) + sin(y) + sin(z)) / 3;
        return v * v;
    }
    case PAT_ONION:
        return fmod(v3_length(q), 1.0);
    case PAT_RADIAL:
        if (x == 0 && z == 0)
            return 0.25;
        return 0.25 + (atan2(x, z) + M_PI) / (2 * M_PI);
    case PAT_SPIRAL1:
    case PAT_SPIRAL2: {
        double r = sqrt(x * x + y * y), phi = 0;
        if (r > 0)
            phi = x < 0 ? 1.5 * M_PI - asin(y / r) : 0.5 * M_PI + asin(y / r);
        double t = has_turbulence(pat) ? pat->turbulence.x * turbulence(pat, q) : 0;
        double v = z + r + pat->a * phi / (2 * M_PI) + t;
        return pat->kind == PAT_SPIRAL1 ? v : tri(r) + tri(v);
    }
    case PAT_RIPPLES:
        return ripples_or_waves(pat, q, false);
    case PAT_WAVES:
        return ripples_or_waves(pat, q, true);
    case PAT_QUILTED:
        return quilted(pat, q);
    case PAT_CELLS:
        return hash01(cell_hash((int64_t)floor(x + 1e-9), (int64_t)floor(y + 1e-9),
                                (int64_t)floor(z + 1e-9), 0xCE11u));
    case PAT_CRACKLE:
        return crackle(pat, q);
    case PAT_MANDEL:
    case PAT_JULIA:
        return mandel_julia(pat, q);
    case PAT_MAGNET:
        return magnet(pat, q);
    case PAT_FUNCTION: {
        double args[3] = {x, y, z};
        return pat->function ? program_eval(pat->function, args) : 0;
    }
    case PAT_PIGMENT_PATTERN:
    case PAT_OBJECT:
        return pat->host ? pat->host(pat->host_ctx, q) : 0;
    case PAT_SLOPE: /* needs a surface: pattern_value_at */
    case PAT_COUNT:
        break;
    }
    return 0;
}

double pattern_wave(WaveType wave, double exponent, double v)
{
    switch (wave) {
    case WAVE_RAMP:
        return v;
    case WAVE_SINE:
        return 0.5 * (1 + sin(2 * M_PI * v));
    case WAVE_TRIANGLE:
        return tri(v);
    case WAVE_SCALLOP:
        return fabs(sin(M_PI * v));
    case WAVE_CUBIC:
        return v * v * (3 - 2 * v);
    case WAVE_POLY:
        return pow(v, exponent);
    }
    return v;
}

/* Patterns that use the classic turbulence inside their formula rather than being displaced
 * by it (POV-Ray's marble and wood). */
static bool turbulence_inside(PatternKind k)
{
    return k == PAT_MARBLE || k == PAT_WOOD;
}

/* The angle about the y axis from +x towards +z, as a fraction of a turn in [0, 1). */
static double turn_about_y(double x, double z)
{
    double len = sqrt(x * x + z * z);
    if (z == 0)
        return x > 0 ? 0.0 : 0.5;
    double theta = acos(fmax(-1.0, fmin(1.0, x / len)));
    return (z < 0 ? 2 * M_PI - theta : theta) / (2 * M_PI);
}

/* A mapping warp's (u, v, distance) placed by its orientation, POV-Ray's way: <0, 0, 1> keeps
 * them as x, y, z; any other orientation mixes them by its components. */
static Vec3 oriented(Vec3 o, double x, double y, double z)
{
    if (o.x == 0 && o.y == 0 && o.z == 1)
        return v3(x, y, z);
    return v3(o.x * z + o.y * x + o.z * x, o.x * y - o.y * z + o.z * y,
              -o.x * x + o.y * y + o.z * z);
}

/* One warp applied to the point (warps.cpp's repeat and mapping warps; turbulence aside). */
static Vec3 warp_point(const Warp *w, Vec3 p)
{
    double c[3] = {p.x, p.y, p.z};
    switch (w->kind) {
    case WARP_REPEAT: {
        double f[3] = {w->flip.x, w->flip.y, w->flip.z};
        double block = floor(c[w->axis] / w->width), r[3] = {c[0], c[1], c[2]};
        r[w->axis] = c[w->axis] - block * w->width;
        if (fmod(fabs(block), 2.0) == 1.0) { /* odd slabs are mirrored where flip says */
            for (int k = 0; k < 3; k++)
                r[k] *= f[k];
            if (f[w->axis] < 0)
                r[w->axis] += w->width;
        }
        return v3(r[0] + block * w->offset.x, r[1] + block * w->offset.y,
                  r[2] + block * w->offset.z);
    }
    case WARP_PLANAR:
        return oriented(w->orientation, p.x, p.y, w->plane_offset);
    case WARP_CYLINDRICAL: {
        double len = sqrt(p.x * p.x + p.z * p.z);
        if (len == 0)
            return p;
        double u = turn_about_y(p.x, p.z);
        if (w->dist_exp != 0)
            u *= pow(len, w->dist_exp);
        return oriented(w->orientation, u, p.y, len);
    }
    case WARP_SPHERICAL: {
        double dist = v3_length(p);
        if (dist == 0)
            return p;
        Vec3 d = v3_scale(p, 1 / dist);
        double v = 0.5 + asin(fmax(-1.0, fmin(1.0, d.y))) / M_PI;
        double u = d.x == 0 && d.z == 0 ? 0 : turn_about_y(d.x, d.z);
        if (w->dist_exp != 0) {
            double s = pow(dist, w->dist_exp);
            u *= s, v *= s;
        }
        return oriented(w->orientation, u, v, dist);
    }
    case WARP_TOROIDAL: {
        double len = sqrt(p.x * p.x + p.z * p.z);
        if (len == 0)
            return p;
        double u = turn_about_y(p.x, p.z), x = len - w->major_radius;
        double minor = sqrt(x * x + p.y * p.y);
        double phi = minor > 0 ? acos(fmax(-1.0, fmin(1.0, -x / minor))) : 0;
        if (p.y > 0)
            phi = 2 * M_PI - phi;
        double v = phi / (2 * M_PI);
        if (w->dist_exp != 0) {
            double s = pow(minor, w->dist_exp);
            u *= s, v *= s;
        }
        return oriented(w->orientation, u, v, minor);
    }
    case WARP_TURBULENCE:
        break;
    }
    return p;
}

/* The point the formula sees: warps (the last written first), then the classic turbulence. */
static Vec3 warped(const Pattern *pat, Vec3 p)
{
    for (int i = pat->n_warps - 1; i >= 0; i--) { /* the last written acts first */
        const Warp *w = &pat->warps[i];
        if (w->kind == WARP_TURBULENCE) {
            Pattern t = *pat;
            t.octaves = w->octaves, t.omega = w->omega, t.lambda = w->lambda;
            Vec3 d = dturbulence(&t, p);
            p = v3(p.x + w->turbulence.x * d.x, p.y + w->turbulence.y * d.y,
                   p.z + w->turbulence.z * d.z);
        } else {
            p = warp_point(w, p);
        }
        p = affine_point(&w->before, p);
    }
    if (has_turbulence(pat) && !turbulence_inside(pat->kind)) {
        Vec3 d = dturbulence(pat, p);
        p = v3(p.x + pat->turbulence.x * d.x, p.y + pat->turbulence.y * d.y,
               p.z + pat->turbulence.z * d.z);
    }
    return v3(fmax(-1e17, fmin(1e17, p.x)), fmax(-1e17, fmin(1e17, p.y)),
              fmax(-1e17, fmin(1e17, p.z)));
}

/* A value wrapped into [0, 1), POV-Ray's way: exactly 1 stays just below it. */
static double wrap01(double v)
{
    if (v >= 1 && v - 1 < 1e-10)
        return 1 - 1e-10;
    return v < 0 ? 1 + fmod(v, 1.0) : fmod(v, 1.0);
}

/* POV-Ray's slope pattern at the warped point q of a surface hit (pattern.cpp slope_pattern):
 * the normal's angle to the direction, asin mapped onto [0, 1], and the height of q along the
 * altitude, each through its range, mixed by the weights. */
static double slope_value(const Slope *sl, Vec3 q, const PatternHit *hit)
{
    if (!hit)
        return 0;
    Vec3 to = sl->point_at ? v3_normalize(v3_sub(sl->direction, hit->point)) : sl->direction;
    double c = fmax(-1.0, fmin(1.0, v3_dot(hit->normal, to)));
    double v = (asin(c) / M_PI * 2 + 1) * 0.5;
    if (sl->range != 0)
        v = (v - sl->lo) / sl->range;
    if (sl->weight >= 1)
        return wrap01(v);
    double h = v3_dot(q, sl->altitude);
    if (sl->alt_range != 0)
        h = (h - sl->alt_lo) / sl->alt_range;
    return wrap01(sl->weight * v + (1 - sl->weight) * h);
}

/* The value after frequency, phase and wave, of the formula at the warped point. */
static double shaped(const Pattern *pat, Vec3 p, const PatternHit *hit)
{
    double v = pat->kind == PAT_SLOPE ? slope_value(&pat->slope, p, hit) : pattern_formula(pat, p);
    if (!isfinite(v))
        v = 0;
    if (pattern_is_list(pat->kind))
        return v;
    if (pat->frequency != 0) {
        /* POV-Ray: fmod(v * frequency + phase, 1.00001), negatives wrapped up */
        v = fmod(v * pat->frequency + pat->phase, 1.00001);
        if (v < 0)
            v -= floor(v);
    }
    WaveType wave = pat->wave;
    if (!pat->wave_given && (pat->kind == PAT_MARBLE || pat->kind == PAT_WOOD ||
                             pat->kind == PAT_SPIRAL1 || pat->kind == PAT_SPIRAL2))
        wave = WAVE_TRIANGLE;
    return pattern_wave(wave, pat->wave_exponent, v);
}

double pattern_value(const Pattern *pat, Vec3 p)
{
    return shaped(pat, warped(pat, p), NULL);
}

double pattern_value_at(const Pattern *pat, Vec3 p, const PatternHit *hit)
{
    return shaped(pat, warped(pat, p), hit);
}

Vec3 pattern_slope(const Pattern *pat, bool bumps, double accuracy, Vec3 p)
{
    Vec3 q = warped(pat, p);
    switch (pat->kind) {
    case PAT_BOZO:
        if (bumps)
            return dnoise(q);
        break;
    case PAT_DENTS: {
        double n = noise3(q.x, q.y, q.z);
        return v3_scale(dnoise(q), n * n * n);
    }
    case PAT_WRINKLES: {
        Vec3 s = v3(0, 0, 0);
        double f = 1;
        for (int i = 0; i < 10; i++, f *= 2) {
            Vec3 d = dnoise(v3_scale(q, f));
            s = v3_add(s, v3(fabs(d.x) / f, fabs(d.y) / f, fabs(d.z) / f));
        }
        return s;
    }
    case PAT_RIPPLES:
    case PAT_WAVES: {
        Vec3 s = v3(0, 0, 0);
        for (int i = 0; i < N_WAVES; i++) {
            Vec3 c;
            double f;
            wave_source(i, &c, &f);
            Vec3 d = v3_sub(q, c);
            double len = v3_length(d);
            if (!(len > 0))
                continue;
            double index = pat->kind == PAT_WAVES ? len * pat->frequency * f + pat->phase
                                                  : len * pat->frequency + pat->phase;
            double k = sin(2 * M_PI * index) / (len * N_WAVES);
            if (pat->kind == PAT_WAVES)
                k /= f;
            s = v3_add(s, v3_scale(d, k));
        }
        return s;
    }
    case PAT_QUILTED: {
        Vec3 f = v3(q.x - floor(q.x) - 0.5, q.y - floor(q.y) - 0.5, q.z - floor(q.z) - 0.5);
        double t = v3_length(f), c0 = pat->a, c1 = pat->b;
        double c =
            (t * t * t + 3 * t * (1 - t) * (1 - t) * c0 + 3 * t * t * (1 - t) * c1) / sqrt(0.75);
        return v3_scale(f, c);
    }
    default:
        break;
    }
    /* POV-Ray's slope of any other pattern: its values at the corners of a tetrahedron */
    static const double v[4][3] = {{0.9428, -1.0 / 3, 0},
                                   {-0.4714, -1.0 / 3, 0.8165},
                                   {-0.4714, -1.0 / 3, -0.8165},
                                   {0, 1, 0}};
    Vec3 s = v3(0, 0, 0);
    double scale = -5 * 0.02 / accuracy;
    for (int k = 0; k < 4; k++) {
        Vec3 vk = v3(v[k][0], v[k][1], v[k][2]);
        double value = shaped(pat, v3_add(q, v3_scale(vk, accuracy)), NULL);
        s = v3_add(s, v3_scale(vk, value * scale));
    }
    return s;
}
