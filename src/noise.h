/* noise.h: smooth gradient noise, nullray's stand-in for POV-Ray's Noise (whose tables are
 * POV-Ray's own): the same lattice frequency (one feature per unit) and the same range, values
 * in [0, 1] around 0.5, so bozo patterns and f_noise3d mean what they do in POV-Ray,
 * statistically. Pure functions of the point; no tables, no state. */
#ifndef NR_NOISE_H
#define NR_NOISE_H

/* Gradient noise at (x, y, z), in [0, 1]. */
double noise3(double x, double y, double z);

#endif
