/* test_sampling.c: the sampler's numbers (stratification, uniformity, independence across
 * pixels and dimensions, determinism), equiangular sampling's density (normalised, matched
 * by its samples, a spotlight's cone clip never losing lit points) and the phase functions'
 * exact sampling. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "light.h"
#include "medium.h"
#include "sampler.h"
#include "stats.h"

/* dimension d of sample i of a pixel */
static double draw(SamplerKind kind, uint64_t seed, uint64_t pixel, uint64_t sample, int d)
{
    Sampler s = sampler_start(kind, seed, pixel, sample);
    double u = 0;
    for (int k = 0; k <= d; k++)
        u = sampler_next(&s);
    return u;
}

/* The 2D Sobol points of one replicate: 2^m of them in a pair of dimensions put exactly one point
 * in every elementary box of area 2^-m (a (0,m,2)-net), for every pair and pixel tried. */
static void every_pair_is_a_net(void **state)
{
    (void)state;
    enum { M = 6, N = 1 << M };
    for (int pixel = 0; pixel < 20; pixel++)
        for (int pair = 0; pair < SAMPLER_SOBOL_DIMS / 2; pair++)
            for (int rep = 0; rep < SAMPLER_REPLICATES; rep++) {
                double x[N], y[N];
                for (int i = 0; i < N; i++) {
                    uint64_t sample = (uint64_t)i * SAMPLER_REPLICATES + rep;
                    x[i] = draw(SAMPLER_SOBOL, test_seed(5), pixel, sample, 2 * pair);
                    y[i] = draw(SAMPLER_SOBOL, test_seed(5), pixel, sample, 2 * pair + 1);
                }
                for (int a = 0; a <= M; a++) { /* boxes of 2^-a by 2^-(M-a) */
                    int count[N] = {0};
                    for (int i = 0; i < N; i++) {
                        int bx = (int)(x[i] * (1 << a)), by = (int)(y[i] * (1 << (M - a)));
                        count[bx * (1 << (M - a)) + by]++;
                    }
                    for (int b = 0; b < N; b++)
                        if (count[b] != 1) {
                            print_error(
                                "pixel %d pair %d replicate %d: box %d of shape %d holds %d\n",
                                pixel, pair, rep, b, a, count[b]);
                            fail();
                        }
                }
            }
}

/* The fast second Sobol dimension against its definition by direction numbers. */
static void second_dimension_matches_its_direction_numbers(void **state)
{
    (void)state;
    uint32_t x = 12345;
    for (int t = 0; t < 100000; t++) {
        x = x * 1664525u + 1013904223u;
        uint32_t i = t < 1000 ? (uint32_t)t : x, want = 0, v = 1u << 31;
        for (uint32_t j = i; j; j >>= 1, v ^= v >> 1)
            if (j & 1)
                want ^= v;
        assert_int_equal(sampler_reverse_bits(sampler_sobol_second_reversed(i)), want);
    }
}

/* Over many pixels, every dimension (Sobol and beyond) has the mean and variance of a uniform
 * number, and neighbouring dimensions and pixels are uncorrelated: each within z standard errors
 * of 40000 draws (2 kinds x 20 dimensions x 4 statistics: 160 comparisons, stats.h). */
static void numbers_are_uniform_and_uncorrelated(void **state)
{
    (void)state;
    enum { P = 40000 };
    const double z = family_z(2 * (SAMPLER_SOBOL_DIMS + 4) * 4);
    const uint64_t seed = test_seed(9);
    for (int kind = 0; kind < 2; kind++)
        for (int d = 0; d < SAMPLER_SOBOL_DIMS + 4; d++) {
            double m = 0, m2 = 0, cross_dim = 0, cross_pixel = 0;
            for (int p = 0; p < P; p++) {
                double u = draw((SamplerKind)kind, seed, p, 3, d);
                double v = draw((SamplerKind)kind, seed, p, 3, d + 2);
                double w = draw((SamplerKind)kind, seed, p + 1, 3, d);
                m += u, m2 += u * u;
                cross_dim += (u - 0.5) * (v - 0.5);
                cross_pixel += (u - 0.5) * (w - 0.5);
            }
            m /= P, m2 /= P, cross_dim /= P, cross_pixel /= P;
            double se_m = sqrt(1.0 / 12 / P), se_c = sqrt(1.0 / 144 / P);
            if (!(fabs(m - 0.5) < z * se_m && fabs(m2 - 1.0 / 3) < z * sqrt(4.0 / 45 / P) &&
                  fabs(cross_dim) < z * se_c && fabs(cross_pixel) < z * se_c)) {
                print_error("kind %d dimension %d: mean %.5f, E[u^2] %.5f, cov %.2g, %.2g\n", kind,
                            d, m, m2, cross_dim, cross_pixel);
                fail();
            }
        }
}

static void same_key_same_numbers(void **state)
{
    (void)state;
    for (int d = 0; d < 40; d++) {
        assert_true(draw(SAMPLER_SOBOL, 1, 7, 11, d) == draw(SAMPLER_SOBOL, 1, 7, 11, d));
        assert_true(draw(SAMPLER_SOBOL, 1, 7, 11, d) != draw(SAMPLER_SOBOL, 2, 7, 11, d));
        double u = draw(SAMPLER_SOBOL, 1, 7, 11, d);
        assert_true(u >= 0 && u < 1);
    }
}

/* ---- equiangular sampling ---- */

static RenderLight point_light(Light *pov, LightKind kind, Vec3 at, Vec3 point_at, double falloff)
{
    memset(pov, 0, sizeof *pov);
    pov->kind = kind;
    pov->position = at;
    pov->point_at = point_at;
    pov->radius = falloff * 0.5, pov->falloff = falloff, pov->tightness = 0;
    pov->colour = (Rgb){1, 1, 1};
    RenderLight l = {
        .type = LIGHTTYPE_POV, .pov = pov, .lights_media = true, .casts_shadows = true};
    return l;
}

/* The density integrates to one over the interval (midpoint rule, 10^6 steps) and a histogram
 * of 10^6 samples in 20 bins follows it within z standard errors per bin (20 comparisons). */
static void equiangular_density_is_normalised_and_sampled(void **state)
{
    (void)state;
    Light pov;
    RenderLight l = point_light(&pov, LIGHT_POINT, v3(0.3, 0.4, 1.0), v3(0, 0, 0), 0);
    Vec3 o = v3(-2, 0, 0), d = v3(1, 0, 0);
    double t_end = 5;
    Equiangular e;
    assert_true(equiangular_setup(&l, o, d, t_end, &e));
    enum { STEPS = 1000000, BINS = 20, DRAWS = 1000000 };
    double total = 0;
    for (int i = 0; i < STEPS; i++)
        total += equiangular_pdf(&e, (i + 0.5) * t_end / STEPS) * t_end / STEPS;
    assert_true(fabs(total - 1) < 1e-6);
    int hist[BINS] = {0};
    uint64_t x = test_seed(42);
    for (int i = 0; i < DRAWS; i++) {
        x = sampler_mix(x);
        double pdf, t = equiangular_sample(&e, (double)(x >> 11) * 0x1p-53, &pdf);
        assert_true(t >= 0 && t <= t_end);
        assert_true(fabs(pdf - equiangular_pdf(&e, t)) <= 1e-9 * pdf);
        hist[(int)fmin(BINS - 1, t / t_end * BINS)]++;
    }
    for (int b = 0; b < BINS; b++) {
        double p = 0; /* the bin's probability */
        for (int i = 0; i < 1000; i++)
            p += equiangular_pdf(&e, (b + (i + 0.5) / 1000) * t_end / BINS) * t_end / BINS / 1000;
        double want = p * DRAWS, se = sqrt(want * (1 - p));
        if (!(fabs(hist[b] - want) < family_z(BINS) * se)) {
            print_error("bin %d: %d samples, expected %.0f\n", b, hist[b], want);
            fail();
        }
    }
    /* an infinite interval still normalises: the cdf reaches 1 at theta = pi / 2 */
    assert_true(equiangular_setup(&l, o, d, INFINITY, &e));
    assert_true(fabs(e.theta_b - M_PI / 2) < 1e-12);
    /* on the light's line there is nothing to sample */
    RenderLight on_line = point_light(&pov, LIGHT_POINT, v3(1, 0, 0), v3(0, 0, 0), 0);
    assert_false(equiangular_setup(&on_line, o, d, t_end, &e));
}

static double uniform(uint64_t *x)
{
    *x = sampler_mix(*x);
    return (double)(*x >> 11) * 0x1p-53;
}

/* a point of the cube [-r, r]^3 */
static Vec3 random_point(uint64_t *x, double r)
{
    double a = uniform(x), b = uniform(x), c = uniform(x);
    return v3(r * (2 * a - 1), r * (2 * b - 1), r * (2 * c - 1));
}

/* A spotlight's clipped interval contains every point of the ray that it lights, for random
 * rays and cones; rays that miss the cone are rejected only when no point is lit. */
static void spotlight_clip_keeps_every_lit_point(void **state)
{
    (void)state;
    uint64_t x = test_seed(7);
    int clipped = 0, rejected = 0;
    for (int trial = 0; trial < 3000; trial++) {
        Light pov;
        Vec3 at = random_point(&x, 2), aim = random_point(&x, 2), o = random_point(&x, 2);
        RenderLight l = point_light(&pov, LIGHT_SPOT, at, aim, 5 + 80 * uniform(&x));
        Vec3 d = v3_normalize(random_point(&x, 1));
        double t_end = 6;
        Equiangular e;
        bool usable = equiangular_setup(&l, o, d, t_end, &e);
        for (int i = 0; i < 2000; i++) {
            double t = (i + 0.5) * t_end / 2000;
            LightSample s;
            if (!light_sample(&l, v3_add(o, v3_scale(d, t)), 0.5, 0.5, &s))
                continue;
            if (!usable || !(equiangular_pdf(&e, t) > 0)) {
                print_error("trial %d: t = %.4f is lit but outside the clipped interval\n", trial,
                            t);
                fail();
            }
        }
        rejected += !usable;
        clipped += usable && (e.theta_a > atan2(-e.foot, e.height) + 1e-9 ||
                              e.theta_b < atan2(t_end - e.foot, e.height) - 1e-9);
    }
    print_message("# of 3000 intervals the clip narrowed %d and rejected %d\n", clipped, rejected);
    /* it does narrow and reject: about 570 and 325 of 3000 (binomial, standard deviations near
     * 22 and 17), so half of each is more than nine of them away */
    assert_true(clipped > 280 && rejected > 160);
}

/* E[mu] and E[mu^2], mu = cos(theta), of the density 1 + a ((1 + mu) / 2)^n over mu in [-1, 1]
 * (POV-Ray's Mie hazy: a = 9, n = 8; murky: a = 50, n = 32), worked by hand: with u = (1 + mu)/2,
 * the integrals of u^n (2u - 1)^k 2 du over [0, 1] are 2 / (n + 1), 2 (2 / (n + 2) - 1 / (n + 1))
 * and 2 (4 / (n + 3) - 4 / (n + 2) + 1 / (n + 1)) for k = 0, 1, 2; the constant 1 adds 2, 0, 2/3.
 */
static void power_lobe_moments(double a, double n, double *mean, double *second)
{
    double norm = 2 + a * 2 / (n + 1);
    *mean = a * 2 * (2 / (n + 2) - 1 / (n + 1)) / norm;
    *second = (2.0 / 3 + a * 2 * (4 / (n + 3) - 4 / (n + 2) + 1 / (n + 1))) / norm;
}

/* Every phase function is sampled by its own density: the returned pdf is phase_eval of the
 * direction, and a histogram of cos(theta) over 20 bins follows the density's integral per bin
 * (10^6 draws). Since both of those rest on phase_eval, the draws' mean cosine and mean squared
 * cosine are also held to moments derived independently of the code: isotropic 0 and 1/3;
 * Rayleigh (1 + mu^2) 0 and 2/5; Henyey-Greenstein g and (1 + 2 g^2) / 3 (its Legendre
 * coefficients are g^l, and mu^2 = (2 P2 + 1) / 3); Mie hazy and murky from
 * power_lobe_moments. Each within z standard errors (sample variances of mu and mu^2) of a
 * family of 6 x (20 + 2) comparisons. */
static void phase_functions_are_sampled_exactly(void **state)
{
    (void)state;
    const PhaseType types[] = {PHASE_ISOTROPIC, PHASE_RAYLEIGH,          PHASE_MIE_HAZY,
                               PHASE_MIE_MURKY, PHASE_HENYEY_GREENSTEIN, PHASE_HENYEY_GREENSTEIN};
    const double gs[] = {0, 0, 0, 0, 0.7, -0.4};
    double mean[6] = {0, 0}, second[6] = {1.0 / 3, 0.4};
    power_lobe_moments(9, 8, &mean[2], &second[2]);
    power_lobe_moments(50, 32, &mean[3], &second[3]);
    for (int t = 4; t < 6; t++)
        mean[t] = gs[t], second[t] = (1 + 2 * gs[t] * gs[t]) / 3;
    enum { BINS = 20, DRAWS = 1000000 };
    const double z = family_z(6 * (BINS + 2));
    Vec3 forward = v3_normalize(v3(0.3, -0.5, 0.8));
    for (int t = 0; t < 6; t++) {
        int hist[BINS] = {0};
        double sum1 = 0, sum2 = 0, sum4 = 0;
        uint64_t x = test_seed(99);
        for (int i = 0; i < DRAWS; i++) {
            double u1 = (double)((x = sampler_mix(x)) >> 11) * 0x1p-53;
            double u2 = (double)((x = sampler_mix(x)) >> 11) * 0x1p-53;
            Vec3 w;
            double pdf = phase_sample(types[t], gs[t], forward, u1, u2, &w);
            double c = v3_dot(w, forward);
            assert_true(fabs(v3_length(w) - 1) < 1e-9);
            assert_true(fabs(pdf - phase_eval(types[t], gs[t], c)) <= 1e-9 * pdf);
            hist[(int)fmin(BINS - 1, (c + 1) / 2 * BINS)]++;
            sum1 += c, sum2 += c * c, sum4 += c * c * c * c;
        }
        double m1 = sum1 / DRAWS, m2 = sum2 / DRAWS, m4 = sum4 / DRAWS;
        double se1 = sqrt((m2 - m1 * m1) / DRAWS), se2 = sqrt((m4 - m2 * m2) / DRAWS);
        print_message("# phase %d: E[mu] %.5f (%.5f), E[mu^2] %.5f (%.5f)\n", t, m1, mean[t], m2,
                      second[t]);
        if (!(fabs(m1 - mean[t]) <= z * se1 && fabs(m2 - second[t]) <= z * se2)) {
            print_error("phase %d: E[mu] %.6f, closed form %.6f; E[mu^2] %.6f, closed form %.6f\n",
                        t, m1, mean[t], m2, second[t]);
            fail();
        }
        for (int b = 0; b < BINS; b++) {
            double p = 0; /* 2 pi times the integral of the density over the bin's cosines */
            for (int i = 0; i < 1000; i++) {
                double c = -1 + 2.0 * (b + (i + 0.5) / 1000) / BINS;
                p += 2 * M_PI * phase_eval(types[t], gs[t], c) * 2.0 / BINS / 1000;
            }
            double want = p * DRAWS, se = sqrt(want * (1 - p)) + 1;
            if (!(fabs(hist[b] - want) < z * se)) {
                print_error("phase %d: bin %d holds %d, expected %.0f\n", t, b, hist[b], want);
                fail();
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_pair_is_a_net),
        cmocka_unit_test(second_dimension_matches_its_direction_numbers),
        cmocka_unit_test(numbers_are_uniform_and_uncorrelated),
        cmocka_unit_test(same_key_same_numbers),
        cmocka_unit_test(equiangular_density_is_normalised_and_sampled),
        cmocka_unit_test(spotlight_clip_keeps_every_lit_point),
        cmocka_unit_test(phase_functions_are_sampled_exactly),
    };
    return run_test_group("sampling", tests);
}
