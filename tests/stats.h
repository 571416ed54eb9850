/* stats.h: what makes a statistical test honest: a tolerance derived from how many comparisons
 * the test makes, a seed that the seed-sweep harness can move, and a test filter.
 *
 * The tolerance. A test that compares M estimates, each with its standard error se, fails a
 * correct renderer when any |estimate - expected| > z se. With normal errors each comparison
 * fails with probability P(|Z| > z) = erfc(z / sqrt 2); by the union (Bonferroni) bound the
 * test fails with probability at most M erfc(z / sqrt 2), whatever the comparisons' correlation.
 * Setting that to NR_FAMILY_RATE = 1e-3 gives z = sqrt 2 erfc^-1(1e-3 / M):
 *     M = 1: 3.29   3: 3.59   4: 3.66   6: 3.76   9: 3.86   12: 3.93   18: 4.03   24: 4.10
 *     36: 4.19   90: 4.39
 * The estimates are means over hundreds of pixels of many samples each, so the normal law holds
 * for them (the central limit theorem). Their standard errors, though, are estimated from the
 * same samples, and with the Sobol sampler each pixel's variance comes from the spread of two
 * replicates: one degree of freedom per pixel (render.c, variance_of_mean). Over a region the
 * estimate has the Welch-Satterthwaite degrees of freedom nu = (sum v_i)^2 / sum (v_i^2 / nu_i)
 * (v_i the pixels' variances, nu_i theirs), a few dozen where a few pixels carry most of the
 * variance, and (estimate - expected) / se then follows Student's t with nu degrees, whose
 * tails are far heavier than the normal's that far out: at nu = 20, |t| > 4.10 has probability
 * 5e-4, not 4e-5. So z is the t quantile, family_t(M, nu): P(|t_nu| > z) = rate / M (it tends
 * to family_z as nu grows). The seed sweep (tests/seed-sweep, `make seed-sweep`) checks the
 * resulting failure rate for every such test, and tests/README.md records it.
 *
 * A standard error of exactly zero means a deterministic estimate (a closed form taken in closed
 * form): it is compared with an absolute slack that the caller states, never with equality.
 *
 * The seed. Each test's base seeds are fixed (so every run computes the same numbers);
 * NR_SEED=n in the environment moves every one of them to another fixed stream, which is how
 * the sweep repeats a test over independent randomness. NR_TEST_FILTER=name runs one test. */
#ifndef NR_TEST_STATS_H
#define NR_TEST_STATS_H

#include <math.h>
#include <stdint.h>
#include <stdbool.h>
#include <stdlib.h>

/* The largest false-failure probability a statistical test may have, for any seed. */
#define NR_FAMILY_RATE 1e-3

/* z such that M comparisons at z standard errors fail together with probability at most
 * NR_FAMILY_RATE (two-sided, Bonferroni): solves erfc(z / sqrt 2) = rate / M by bisection. */
static inline double family_z(int comparisons)
{
    double per = NR_FAMILY_RATE / (comparisons > 0 ? comparisons : 1), lo = 0, hi = 40;
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (erfc(mid / sqrt(2.0)) > per)
            lo = mid;
        else
            hi = mid;
    }
    return hi;
}

/* P(|T| > t) for Student's t with nu degrees of freedom: twice the integral of its density
 * from t to infinity, taken as 1 - 2 x (the integral from 0 to t) by Simpson's rule on 2000
 * steps (the density is smooth; the error is below 1e-10, far under the rates used here). */
static inline double t_two_sided_tail(double t, double nu)
{
    double c = exp(lgamma((nu + 1) / 2) - lgamma(nu / 2)) / sqrt(nu * M_PI), sum = 0;
    const int n = 2000;
    for (int i = 0; i <= n; i++) {
        double x = t * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * pow(1 + x * x / nu, -(nu + 1) / 2);
    }
    return fmax(0.0, 1 - 2 * c * sum * t / (3.0 * n));
}

/* z for M comparisons whose standard errors have nu degrees of freedom: P(|t_nu| > z) =
 * NR_FAMILY_RATE / M by bisection; the normal's family_z above 10^4 degrees (where they
 * differ by less than 1e-3) or when nu is not finite. At least 1 degree is assumed. */
static inline double family_t(int comparisons, double nu)
{
    if (!(nu < 1e4))
        return family_z(comparisons);
    nu = fmax(nu, 1.0);
    double per = NR_FAMILY_RATE / (comparisons > 0 ? comparisons : 1), lo = 0, hi = 1;
    while (t_two_sided_tail(hi, nu) > per && hi < 1e7)
        hi *= 2;
    for (int i = 0; i < 50; i++) {
        double mid = 0.5 * (lo + hi);
        if (t_two_sided_tail(mid, nu) > per)
            lo = mid;
        else
            hi = mid;
    }
    return hi;
}

/* |got - want| within z standard errors (se with nu degrees of freedom; INFINITY when it is
 * known exactly) of a family of `comparisons`, plus an absolute slack (what a deterministic
 * estimate may differ by: rounding, a pixel's footprint). */
static inline bool within_family(double got, double want, double se, double nu, int comparisons,
                                 double slack)
{
    return fabs(got - want) <= (se > 0 ? family_t(comparisons, nu) * se : 0) + slack;
}

/* The base seed moved by NR_SEED (unset or 0: the base itself). */
static inline uint64_t test_seed(uint64_t base)
{
    const char *s = getenv("NR_SEED");
    uint64_t n = s ? strtoull(s, NULL, 10) : 0;
    return base + n * 1000003u;
}

/* Only the tests whose names match NR_TEST_FILTER will run, when it is set and not empty
 * (cmocka's pattern: * and ?). Include after cmocka.h. */
static inline void apply_test_filter(void)
{
    const char *f = getenv("NR_TEST_FILTER");
    if (f && *f)
        cmocka_set_test_filter(f);
}

#define run_test_group(name, tests)                                                                \
    (apply_test_filter(), cmocka_run_group_tests_name(name, tests, NULL, NULL))

#endif
