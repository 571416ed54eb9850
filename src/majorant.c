/* majorant.c: majorant grids and the walk along a ray (see majorant.h). Building runs once
 * per medium before rendering; walking allocates nothing. */
#include "config.h"

#include "majorant.h"

#include <math.h>
#include <stdlib.h>

MajorantGrid *majorant_grid_build(const MediumModel *m, Vec3 lo, Vec3 hi, int longest)
{
    MajorantGrid *g = calloc(1, sizeof *g);
    if (!g)
        return NULL;
    Vec3 ext = v3_sub(hi, lo);
    double e[3] = {ext.x, ext.y, ext.z}, emax = num_max(e[0], num_max(e[1], e[2]));
    for (int i = 0; i < 3; i++)
        g->n[i] =
            emax > 0 ? (int)num_max(1.0, num_min((double)longest, ceil(longest * e[i] / emax))) : 1;
    g->lo = lo;
    g->hi = hi;
    g->size = v3(e[0] / g->n[0], e[1] / g->n[1], e[2] / g->n[2]);
    size_t cells = (size_t)g->n[0] * g->n[1] * g->n[2];
    g->cell = calloc(cells, sizeof *g->cell);
    g->control = calloc(cells, sizeof *g->control);
    if (!g->cell || !g->control) {
        majorant_grid_free(g);
        return NULL;
    }
    for (int z = 0; z < g->n[2]; z++)
        for (int y = 0; y < g->n[1]; y++)
            for (int x = 0; x < g->n[0]; x++) {
                Vec3 a = v3(lo.x + x * g->size.x, lo.y + y * g->size.y, lo.z + z * g->size.z);
                Vec3 b = v3_add(a, g->size);
                Col rho_lo, rho;
                medium_density_range(m, a, b, &rho_lo, &rho);
                size_t i = ((size_t)z * g->n[1] + y) * g->n[0] + x;
                Col *c = &g->cell[i], *ctl = &g->control[i];
                for (int k = 0; k < 3; k++) {
                    double maj = m->sigma_bound.v[k] * rho.v[k];
                    if (m->emits && rho.v[k] > 0)
                        maj = num_max(maj, m->emission_floor);
                    /* never above the constant majorant, which is just as valid */
                    c->v[k] = num_min(maj, m->majorant.v[k]);
                    ctl->v[k] = num_max(0.0, num_min(m->sigma_t.v[k] * rho_lo.v[k], c->v[k]));
                }
            }
    return g;
}

void majorant_grid_free(MajorantGrid *g)
{
    if (!g)
        return;
    free(g->cell);
    free(g->control);
    free(g);
}

void majorant_walk_start_segments(MajorantWalk *w, const MediumModel *const *media, int n,
                                  Col constant, const Ray *ray, double t_end)
{
    majorant_walk_start(w, NULL, constant, ray, t_end);
    w->n_segmented = n < 16 ? n : 16;
    for (int i = 0; i < w->n_segmented; i++)
        w->segmented[i] = media[i];
    w->o = ray->o;
    w->d = ray->d;
    /* the first segment: a hundredth of the scene scale around the origin */
    w->seg_len = 0.01 * (1 + num_max(fabs(ray->o.x), num_max(fabs(ray->o.y), fabs(ray->o.z))));
    if (isinf(t_end)) /* POV-Ray's sky rays end at 2e10; so do these, further off */
        w->t_end = 1e7 * (1 + num_max(fabs(ray->o.x), num_max(fabs(ray->o.y), fabs(ray->o.z))));
}

/* The next of the segments doubling in length, bounded over its box. */
static bool segment_next(MajorantWalk *w, double *t0, double *t1, Col *maj, Col *control)
{
    *t0 = w->t;
    *t1 = num_min(w->t + num_max(w->seg_len, w->t), w->t_end);
    Vec3 a = v3_add(w->o, v3_scale(w->d, *t0)), b = v3_add(w->o, v3_scale(w->d, *t1));
    Vec3 lo = v3(num_min(a.x, b.x), num_min(a.y, b.y), num_min(a.z, b.z));
    Vec3 hi = v3(num_max(a.x, b.x), num_max(a.y, b.y), num_max(a.z, b.z));
    *maj = w->constant;
    *control = (Col){{0, 0, 0}};
    for (int i = 0; i < w->n_segmented; i++) {
        const MediumModel *m = w->segmented[i];
        Col rho_lo, rho;
        medium_density_range(m, lo, hi, &rho_lo, &rho);
        for (int k = 0; k < 3; k++) {
            double bound = m->sigma_bound.v[k] * rho.v[k];
            if (m->emits && rho.v[k] > 0)
                bound = num_max(bound, m->emission_floor);
            maj->v[k] += num_min(bound, m->majorant.v[k]);
        }
    }
    w->t = *t1;
    w->done = !(w->t < w->t_end);
    return true;
}

void majorant_walk_start(MajorantWalk *w, const MajorantGrid *g, Col constant, const Ray *ray,
                         double t_end)
{
    w->n_segmented = 0;
    w->constant = constant;
    w->g = g;
    w->t = 0;
    w->t_end = t_end;
    w->done = false;
    if (!g)
        return;
    /* clip the ray to the grid's box (slabs); outside it no medium of this grid exists */
    const double o[3] = {ray->o.x, ray->o.y, ray->o.z}, d[3] = {ray->d.x, ray->d.y, ray->d.z};
    const double lo[3] = {g->lo.x, g->lo.y, g->lo.z}, hi[3] = {g->hi.x, g->hi.y, g->hi.z};
    const double size[3] = {g->size.x, g->size.y, g->size.z};
    double t0 = 0, t1 = t_end;
    for (int i = 0; i < 3; i++) {
        if (d[i] == 0) {
            if (o[i] < lo[i] || o[i] > hi[i])
                t1 = -1;
            continue;
        }
        double ta = (lo[i] - o[i]) / d[i], tb = (hi[i] - o[i]) / d[i];
        if (ta > tb) {
            double tmp = ta;
            ta = tb;
            tb = tmp;
        }
        t0 = num_max(t0, ta);
        t1 = num_min(t1, tb);
    }
    if (!(t0 < t1)) {
        w->done = true; /* the ray misses the grid: a segment of zero majorant */
        w->t = t_end;
        return;
    }
    w->t = t0;
    w->t_end = t1;
    for (int i = 0; i < 3; i++) {
        double p = o[i] + d[i] * t0;
        int c = (int)floor((p - lo[i]) / size[i]);
        c = c < 0 ? 0 : c >= g->n[i] ? g->n[i] - 1 : c;
        w->cell[i] = c;
        if (d[i] > 0) {
            w->step[i] = 1;
            w->t_next[i] = t0 + (lo[i] + (c + 1) * size[i] - p) / d[i];
            w->t_delta[i] = size[i] / d[i];
        } else if (d[i] < 0) {
            w->step[i] = -1;
            w->t_next[i] = t0 + (lo[i] + c * size[i] - p) / d[i];
            w->t_delta[i] = -size[i] / d[i];
        } else {
            w->step[i] = 0;
            w->t_next[i] = INFINITY;
            w->t_delta[i] = INFINITY;
        }
    }
}

bool majorant_walk_next(MajorantWalk *w, double *t0, double *t1, Col *maj, Col *control)
{
    if (w->done)
        return false;
    if (w->n_segmented > 0)
        return segment_next(w, t0, t1, maj, control);
    if (!w->g) {
        *t0 = 0;
        *t1 = w->t_end;
        *maj = w->constant;
        *control = (Col){{0, 0, 0}};
        w->done = true;
        return true;
    }
    const MajorantGrid *g = w->g;
    int axis = w->t_next[0] < w->t_next[1] ? (w->t_next[0] < w->t_next[2] ? 0 : 2)
                                           : (w->t_next[1] < w->t_next[2] ? 1 : 2);
    *t0 = w->t;
    *t1 = num_min(w->t_next[axis], w->t_end);
    size_t i = ((size_t)w->cell[2] * g->n[1] + w->cell[1]) * g->n[0] + w->cell[0];
    *maj = g->cell[i];
    *control = g->control[i];
    w->t = *t1;
    if (w->t_next[axis] >= w->t_end) {
        w->done = true;
    } else {
        w->cell[axis] += w->step[axis];
        w->t_next[axis] += w->t_delta[axis];
        if (w->cell[axis] < 0 || w->cell[axis] >= g->n[axis])
            w->done = true;
    }
    return true;
}
