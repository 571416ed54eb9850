/* lightdepth.c: per-light grids of optical depths toward the light (lightdepth.h). Knows
 * boxes and numbers only: the depths come from the caller's function, so this file never
 * traces a ray or reads a medium. */
#include "lightdepth.h"

#include <stdlib.h>

struct LightDepths {
    int n_lights;
    Vec3 lo, hi;
    float *tau; /* n_lights x LIGHT_DEPTH_NODES^3, x fastest */
};

enum { NODES_PER_LIGHT = LIGHT_DEPTH_NODES * LIGHT_DEPTH_NODES * LIGHT_DEPTH_NODES };

LightDepths *light_depths_new(Vec3 lo, Vec3 hi, int n_lights, LightDepthFn depth, const void *ctx)
{
    if (n_lights < 1)
        return NULL;
    LightDepths *d = malloc(sizeof *d);
    int n = n_lights < LIGHT_DEPTH_LIGHTS ? n_lights : LIGHT_DEPTH_LIGHTS;
    float *tau = malloc((size_t)n * NODES_PER_LIGHT * sizeof *tau);
    if (!d || !tau) {
        free(d), free(tau);
        return NULL;
    }
    *d = (LightDepths){n, lo, hi, tau};
    const int N = LIGHT_DEPTH_NODES;
    for (int li = 0; li < n; li++)
        for (int k = 0; k < N; k++)
            for (int j = 0; j < N; j++)
                for (int i = 0; i < N; i++) {
                    Vec3 x =
                        v3(lo.x + (hi.x - lo.x) * i / (N - 1), lo.y + (hi.y - lo.y) * j / (N - 1),
                           lo.z + (hi.z - lo.z) * k / (N - 1));
                    double t = depth(ctx, x, li);
                    /* an estimate that failed stands for no depth: it only keeps more */
                    tau[(size_t)li * NODES_PER_LIGHT + (size_t)((k * N + j) * N + i)] =
                        t >= 0 && t < 1e30 ? (float)t : 0;
                }
    return d;
}

void light_depths_free(LightDepths *d)
{
    if (d)
        free(d->tau);
    free(d);
}

double light_depths_at(const LightDepths *d, int light, Vec3 x)
{
    if (!d || light < 0 || light >= d->n_lights)
        return -1;
    const int N = LIGHT_DEPTH_NODES;
    double p[3] = {x.x, x.y, x.z}, lo[3] = {d->lo.x, d->lo.y, d->lo.z},
           hi[3] = {d->hi.x, d->hi.y, d->hi.z}, f[3];
    int c[3];
    for (int a = 0; a < 3; a++) {
        double u = hi[a] > lo[a] ? (p[a] - lo[a]) / (hi[a] - lo[a]) * (N - 1) : 0;
        u = u > 0 ? (u < N - 1 ? u : N - 1) : 0; /* NaN clamps to 0 too */
        c[a] = u < N - 1 ? (int)u : N - 2;
        f[a] = u - c[a];
    }
    const float *t = d->tau + (size_t)light * NODES_PER_LIGHT;
    double sum = 0;
    for (int corner = 0; corner < 8; corner++) {
        int di = corner & 1, dj = (corner >> 1) & 1, dk = corner >> 2;
        double w = (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
        sum += w * t[((c[2] + dk) * N + c[1] + dj) * N + c[0] + di];
    }
    return sum;
}

size_t light_depths_bytes(const LightDepths *d)
{
    return d ? sizeof *d + (size_t)d->n_lights * NODES_PER_LIGHT * sizeof(float) : 0;
}
