/* medium.h: what a medium is at a point: coefficients from POV-Ray's media and densities, the
 * constant majorant that bounds them, and the phase functions.
 *
 * Densities follow POV-Ray: the pattern value wraps into [0, 1) (function and gradient as
 * POV-Ray wraps them), then the density_map (linear, clamped at the ends) or the grey ramp
 * gives the colour; several densities multiply. Because of the wrap every density is bounded
 * by the largest map colour (or 1.00001), which is the majorant. Never traces rays. */
#ifndef NR_MEDIUM_H
#define NR_MEDIUM_H

#include <stdint.h>

#include "scene.h"

typedef struct Col {
    double v[3];
} Col;

/* One POV-Ray media ready for rendering. Coefficients are per unit density. */
typedef struct MediumModel {
    const Media *media;
    Col sigma_a, sigma_s, emission;
    Col sigma_t;          /* sigma_a + extinction * sigma_s: what extinguishes */
    Col sigma_bound;      /* max(sigma_t, sigma_a + sigma_s): what a majorant bounds, since
                           * absorption and scattering are sampled as events */
    Col majorant;         /* >= sigma_t * density everywhere */
    bool homogeneous;     /* no density varies in space */
    Col density_constant; /* homogeneous: the product of the constant densities */
    bool emits;
    double emission_floor;     /* least majorant where it emits (medium_emission_floor) */
    struct MajorantGrid *grid; /* per-cell majorants, or NULL: the constant one */
    bool segmented;            /* unbounded and varying (ground fog): bounded per ray segment */
    bool fog;                  /* a POV-Ray fog (Media.fog) */
    char label[64];            /* for messages: "media 1 of object 3" */
} MediumModel;

void medium_prepare(const Media *m, MediumModel *out);
/* Raises an emitting medium's majorant to at least `floor` (per unit length). */
void medium_emission_floor(MediumModel *m, double floor);

/* The product of the media's densities at world point p (per channel). */
Col medium_density(const MediumModel *m, Vec3 p);
/* Lower and upper bounds of medium_density over the world box [lo, hi], per channel: each
 * density's pattern bounded over the box mapped into its own space (interval arithmetic for
 * functions), through POV-Ray's wrap (the lower bound 0 where a pattern may wrap) and the
 * density map. */
void medium_density_range(const MediumModel *m, Vec3 lo, Vec3 hi, Col *min, Col *max);

/* Phase function p(cos) of the angle between the incoming and outgoing propagation
 * directions, normalised over the sphere (POV-Ray's types 2-4 are not; nullray normalises). */
double phase_eval(PhaseType type, double g, double cos_theta);
/* Samples a propagation direction about `forward` (the direction light continues in) exactly
 * by the phase function, for every type; returns the pdf, equal to phase_eval of the result. */
double phase_sample(PhaseType type, double g, Vec3 forward, double u1, double u2, Vec3 *out);

#endif
