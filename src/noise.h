/* noise.h: smooth gradient noise, nullray's stand-in for POV-Ray's Noise (whose tables are
 * POV-Ray's own): the same lattice frequency (one feature per unit) and the same range, values
 * in [0, 1] around 0.5, so bozo patterns and f_noise3d mean what they do in POV-Ray,
 * statistically. Pure functions of the point; no tables, no state. */
#ifndef NR_NOISE_H
#define NR_NOISE_H

/* Gradient noise at (x, y, z), in [0, 1]. */
double noise3(double x, double y, double z);

/* Bounds of noise3 over the box [xlo, xhi] x [ylo, yhi] x [zlo, zhi], by interval arithmetic
 * over its own formula (exact corner terms and fades, lerps bounded at their ends): every
 * value noise3 takes there lies in [*lo, *hi]. Boxes spanning many lattice cells get [0, 1]. */
void noise3_bound(double xlo, double xhi, double ylo, double yhi, double zlo, double zhi,
                  double *lo, double *hi);

/* POV-Ray-style turbulence: a displacement whose every component lies in
 * [-sum, sum], sum = 1 + omega + ... + omega^(octaves-1), summing octaves of vector noise at
 * frequencies lambda^i with amplitudes omega^i (here each component is 2 noise3 - 1 at an
 * offset point). */
void turbulence3(double x, double y, double z, int octaves, double omega, double lambda,
                 double out[3]);
/* POV-Ray's scalar Turbulence: octaves of 2 noise3 - 0.5 at frequencies lambda^i and
 * amplitudes omega^i, the first clamped to [0, 1]. */
double turbulence1(double x, double y, double z, int octaves, double omega, double lambda);
/* The bound of every |component| of turbulence3. */
double turbulence_bound(int octaves, double omega);

#endif
