/* majorant.h: where along a ray the media are bounded by what. A majorant grid stores, per
 * cell of a medium's bounding box and per channel, an upper bound of sigma_t (from interval
 * bounds of the densities, medium.h) and a lower one, the control that residual ratio tracking
 * takes in closed form (Novak et al. 2014); a walk cuts a ray into segments of constant majorant,
 * one per grid cell crossed (a 3D DDA, as pbrt-v4's DDAMajorantIterator), or one segment with
 * the medium's constant majorant. Free-flight sampling restarts at each segment boundary,
 * which the exponential's memorylessness makes exact (ns-mis-design 1.1). */
#ifndef NR_MAJORANT_H
#define NR_MAJORANT_H

#include <stdbool.h>

#include "geometry.h"
#include "medium.h"

typedef struct MajorantGrid {
    Vec3 lo, hi; /* world bounds the cells tile */
    int n[3];
    Vec3 size;            /* of one cell */
    Col *cell;            /* n[0] * n[1] * n[2], x fastest: the majorant */
    Col *control;         /* the same cells: sigma_t at least this everywhere in the cell */
    double null_fraction; /* built from constant vs grid: for reports */
} MajorantGrid;

/* Cells of at most `longest` along the longest axis of [lo, hi]; NULL if out of memory. */
MajorantGrid *majorant_grid_build(const MediumModel *m, Vec3 lo, Vec3 hi, int longest);
void majorant_grid_free(MajorantGrid *g);

typedef struct MajorantWalk {
    Col constant;
    const MajorantGrid *g; /* NULL: one segment of `constant`, unless segments are bounded */
    /* unbounded media whose density varies (ground fog): segments doubling in length along
     * the ray, each bounded over its own box, so that a ray rising out of the fog takes few
     * null collisions and ends */
    int n_segmented;
    const MediumModel *segmented[16];
    Vec3 o, d;
    double seg_len;
    double t, t_end;
    int cell[3], step[3];
    double t_next[3], t_delta[3];
    bool done;
} MajorantWalk;

/* Over [0, t_end) of the ray (t_end may be INFINITY). A grid is used when `g` is not NULL. */
void majorant_walk_start(MajorantWalk *w, const MajorantGrid *g, Col constant, const Ray *ray,
                         double t_end);
/* The same over segments bounded box by box, for the n media (constant: the rest's majorant
 * sum). An infinite interval ends where the media's remaining optical depth is below 1e-7 of
 * what a unit of the densest medium holds (MAJORANT_FAR along the ray), as POV-Ray's sky
 * rays end at 2e10. */
void majorant_walk_start_segments(MajorantWalk *w, const MediumModel *const *media, int n,
                                  Col constant, const Ray *ray, double t_end);
/* The next segment [t0, t1), its majorant and its control (0 without a grid); false when the
 * ray's interval is done. */
bool majorant_walk_next(MajorantWalk *w, double *t0, double *t1, Col *maj, Col *control);

#endif
