/* test_guide.c: path guiding's parts (guide.h): a mixture and its product with a phase
 * function are densities over the sphere, guide_sample draws from the density guide_pdf
 * reports, the fit finds where light comes from, the fit is the same bytes for the same
 * samples, and the tree and its memory stay bounded; the light-depth grids that NEE's
 * roulette reads interpolate what they were given. The renders that use the guide are
 * tested in test_render.c (furnaces, guided against unguided). */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "guide.h"
#include "lightdepth.h"
#include "medium.h"
#include "sampler.h"
#include "stats.h"

static double norm_of(double kappa)
{
    return kappa < 1e-6 ? 1 / (4 * M_PI) : kappa / (2 * M_PI * -expm1(-2 * kappa));
}

/* Two lobes: a sharp one toward +x, a broad one toward -y (weights 0.7 and 0.3). */
static GuideMixture two_lobes(void)
{
    GuideMixture m;
    memset(&m, 0, sizeof m);
    m.n = 2;
    m.lobe[0] = (GuideLobe){v3(1, 0, 0), 40, 0.7, 0.7 * norm_of(40)};
    m.lobe[1] = (GuideLobe){v3(0, -1, 0), 2, 0.3, 0.3 * norm_of(2)};
    return m;
}

/* The integral of m's density over the sphere, on a grid in (cos, phi) about `axis`, where
 * the sharpest lobes are: rows even in t for cos = 1 - 2 t^4, so that a lobe of kappa 2000
 * (the phase fit's largest, 1 - cos of 5e-4 wide) still spans a few thousand rows. */
static double integral(const GuideMixture *m, Vec3 axis)
{
    enum { ROWS = 20000, COLS = 256 };
    Vec3 t0 = fabs(axis.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
    Vec3 a = v3_normalize(v3_cross(axis, t0)), b = v3_cross(axis, a);
    double sum = 0;
    for (int i = 0; i < ROWS; i++) {
        double t = (i + 0.5) / ROWS, c = 1 - 2 * t * t * t * t, s = sqrt(fmax(0, 1 - c * c));
        double row = 0;
        for (int j = 0; j < COLS; j++) {
            double phi = 2 * M_PI * (j + 0.5) / COLS;
            Vec3 w = v3_add(v3_scale(axis, c),
                            v3_add(v3_scale(a, s * cos(phi)), v3_scale(b, s * sin(phi))));
            row += guide_pdf(m, w);
        }
        sum += row * 8 * t * t * t; /* |dcos / dt| */
    }
    return sum / ROWS * (2 * M_PI / COLS);
}

/* A mixture integrates to 1, and so does its product with Henyey-Greenstein for any g and
 * direction (the renormalised product is what render.c samples): within 1e-3, the grid's
 * error on these lobes. The product's pdf, which guide_pdf evaluates in factors, is the sum
 * of the lobes guide_sample picks from, to 1e-10 anywhere. */
static void mixtures_and_products_are_densities(void **state)
{
    (void)state;
    Guide *g = guide_new(1, 1, 0);
    assert_non_null(g);
    GuideMixture m = two_lobes(), p;
    double whole = integral(&m, v3(1, 0, 0));
    print_message("# mixture: %.6f\n", whole);
    assert_true(fabs(whole - 1) < 1e-3);
    const double gs[] = {0.99, 0.9, 0.3, 0, -0.5};
    const Vec3 ds[] = {{1, 0, 0}, {0, 0, 1}, {-0.6, 0.8, 0}};
    for (size_t i = 0; i < sizeof gs / sizeof *gs; i++)
        for (size_t k = 0; k < sizeof ds / sizeof *ds; k++) {
            assert_true(guide_product(g, &m, v3(0, 0, 0), ds[k], gs[i], &p));
            double v = integral(&p, gs[i] < 0 ? v3_scale(ds[k], -1) : ds[k]);
            print_message("# product with g %.2f along (%g, %g, %g): %.6f, %d lobes\n", gs[i],
                          ds[k].x, ds[k].y, ds[k].z, v, p.n);
            assert_true(fabs(v - 1) < 1e-3);
            /* guide_pdf's factors are the sum of the lobes guide_sample picks from */
            Sampler s = sampler_start(SAMPLER_INDEPENDENT, 3, i, k);
            for (int j = 0; j < 200; j++) {
                double z = 1 - 2 * sampler_next(&s), phi = 2 * M_PI * sampler_next(&s),
                       r = sqrt(1 - z * z), sum = 0;
                Vec3 w = v3(r * cos(phi), r * sin(phi), z);
                for (int l = 0; l < p.n; l++) {
                    GuideLobe b = guide_lobe(&p, l);
                    sum += b.norm * exp(b.kappa * (v3_dot(b.mu, w) - 1));
                }
                assert_true(fabs(guide_pdf(&p, w) - sum) <= 1e-10 * sum + 1e-300);
            }
        }
    guide_free(g);
}

/* guide_sample draws from guide_pdf: the pdf it returns is guide_pdf of the direction, and the
 * mean of h / pdf over its samples is the integral of h (z standard errors) for bounded h:
 * a cap around each lobe and the Henyey-Greenstein density of g = 0.5 about +z. Also the
 * product: samples from it weighted by HG(0.9) / pdf estimate 1, the HG's integral. */
static void samples_follow_the_pdf(void **state)
{
    (void)state;
    enum { N = 200000 };
    Guide *g = guide_new(1, 1, 0);
    GuideMixture m = two_lobes(), prod;
    assert_true(guide_product(g, &m, v3(0, 0, 0), v3(0, 0, 1), 0.9, &prod));
    const GuideMixture *mix[2] = {&m, &prod};
    double z = family_z(4);
    for (int which = 0; which < 2; which++) {
        Sampler s = sampler_start(SAMPLER_INDEPENDENT, test_seed(11 + (uint64_t)which), 0, 0);
        double sum_cap = 0, sq_cap = 0, sum_hg = 0, sq_hg = 0;
        for (int i = 0; i < N; i++) {
            Vec3 w;
            double u0 = sampler_next(&s), u1 = sampler_next(&s), u2 = sampler_next(&s);
            double pdf = guide_sample(mix[which], u0, u1, u2, &w);
            assert_true(pdf > 0);
            assert_true(fabs(pdf - guide_pdf(mix[which], w)) <= 1e-12 * pdf);
            assert_true(fabs(v3_length(w) - 1) < 1e-9);
            double cap = w.x > 0.9 ? 1 / pdf : 0; /* the cap of cos > 0.9 about +x */
            double hg = phase_eval(PHASE_HENYEY_GREENSTEIN, which ? 0.9 : 0.5, w.z) / pdf;
            sum_cap += cap, sq_cap += cap * cap, sum_hg += hg, sq_hg += hg * hg;
        }
        double cap_mean = sum_cap / N, cap_se = sqrt((sq_cap / N - cap_mean * cap_mean) / N);
        double hg_mean = sum_hg / N, hg_se = sqrt((sq_hg / N - hg_mean * hg_mean) / N);
        double cap_want = 2 * M_PI * 0.1;
        print_message("# %s: cap %.5f (se %.2g) against %.5f; HG %.5f (se %.2g) against 1\n",
                      which ? "product" : "mixture", cap_mean, cap_se, cap_want, hg_mean, hg_se);
        assert_true(fabs(cap_mean - cap_want) < z * cap_se);
        assert_true(fabs(hg_mean - 1) < z * hg_se);
    }
    guide_free(g);
}

/* Samples of a place where light comes from direction L (a vMF of kappa 50 about L over
 * uniform directions, as radiance over the pdf): the fit puts most of its density there,
 * more than ten times the uniform density at L and its densest lobe within 3 degrees of L.
 * The same samples in the same tiles fit to the same bytes, and a second round with more
 * samples than a leaf holds splits the tree, inside the memory the guide reports. */
static void fit_finds_where_light_comes_from(void **state)
{
    (void)state;
    Vec3 L = v3_normalize(v3(-0.8, 0.1, -0.55));
    Guide *a = guide_new(4, 1, 0), *b = guide_new(4, 1, 0);
    assert_non_null(a);
    assert_non_null(b);
    for (int round = 0; round < 2; round++) {
        int n = round ? 4 * GUIDE_SPLIT_SAMPLES : 2000;
        Sampler s = sampler_start(SAMPLER_INDEPENDENT, test_seed(21 + (uint64_t)round), 0, 0);
        for (int i = 0; i < n; i++) {
            double zc = 1 - 2 * sampler_next(&s), phi = 2 * M_PI * sampler_next(&s);
            double r = sqrt(1 - zc * zc);
            Vec3 w = v3(r * cos(phi), r * sin(phi), zc);
            double value = norm_of(50) * exp(50 * (v3_dot(w, L) - 1));
            GuideSample gs = {
                {(float)sampler_next(&s), (float)sampler_next(&s), (float)sampler_next(&s)},
                {(float)w.x, (float)w.y, (float)w.z},
                (float)(value * 4 * M_PI),
                (float)value};
            guide_record(a, i % 4, &gs);
            guide_record(b, i % 4, &gs);
        }
        assert_true(guide_update(a));
        assert_true(guide_update(b));
    }
    const GuideMixture *ma = guide_lookup(a, v3(0.5, 0.5, 0.5));
    const GuideMixture *mb = guide_lookup(b, v3(0.5, 0.5, 0.5));
    assert_non_null(ma);
    assert_non_null(mb);
    assert_memory_equal(ma, mb, sizeof *ma);
    int best = 0;
    for (int i = 1; i < ma->n; i++)
        if (ma->lobe[i].w > ma->lobe[best].w)
            best = i;
    double angle = acos(fmin(1, v3_dot(ma->lobe[best].mu, L))) * 180 / M_PI;
    GuideStats st;
    guide_stats(a, &st);
    print_message("# density at L %.3f (uniform %.3f); densest lobe %.2f deg off, kappa %.1f; "
                  "%d leaves, %zu samples, %.2f MiB\n",
                  guide_pdf(ma, L), 1 / (4 * M_PI), angle, ma->lobe[best].kappa, st.leaves,
                  st.samples, st.bytes / 1048576.0);
    assert_true(guide_pdf(ma, L) > 10 / (4 * M_PI));
    assert_true(angle < 3);
    assert_true(st.leaves > 1 && st.leaves <= GUIDE_MAX_LEAVES);
    assert_int_equal(st.rounds, 2);
    assert_true(st.samples == 2000 + 4 * GUIDE_SPLIT_SAMPLES);
    assert_true(st.bytes < 64u << 20);
    guide_free(a);
    guide_free(b);
}

/* Before any fit the guide knows nothing (render.c then samples the phase function), and a
 * full tile drops what it cannot hold, counted. */
static void untrained_and_full(void **state)
{
    (void)state;
    Guide *g = guide_new(1 << 16, 1, 0); /* shares of GUIDE_MAX_SAMPLES below the 256 floor */
    assert_non_null(g);
    assert_null(guide_lookup(g, v3(0, 0, 0)));
    GuideSample s = {{0, 0, 0}, {0, 0, 1}, 1, 1};
    for (int i = 0; i < 300; i++)
        guide_record(g, 7, &s);
    GuideStats st;
    guide_stats(g, &st);
    assert_int_equal(st.samples_dropped, 300 - 256);
    guide_free(g);
}

/* lightdepth.h's grids: light 0's depth, linear in x, comes back exactly wherever it is asked
 * (trilinear interpolation of a linear function is the function; 1e-5 for the floats the grid
 * stores), at the box's nearest point outside it; light 1's estimate failed (NaN) and is
 * stored as no depth, 0; a light past LIGHT_DEPTH_LIGHTS, or no grid at all, answers -1. */
static double test_depth(const void *ctx, Vec3 x, int light)
{
    (void)ctx;
    return light == 0 ? 1 + x.x + 2 * x.y + 3 * x.z : light == 1 ? NAN : 5;
}

static void light_depths_interpolate(void **state)
{
    (void)state;
    Vec3 lo = v3(-1, 0, 2), hi = v3(1, 3, 2.5);
    LightDepths *d = light_depths_new(lo, hi, LIGHT_DEPTH_LIGHTS + 2, test_depth, NULL);
    assert_non_null(d);
    Sampler s = sampler_start(SAMPLER_INDEPENDENT, 5, 0, 0);
    for (int i = 0; i < 1000; i++) {
        Vec3 x =
            v3(lo.x + (hi.x - lo.x) * sampler_next(&s), lo.y + (hi.y - lo.y) * sampler_next(&s),
               lo.z + (hi.z - lo.z) * sampler_next(&s));
        assert_true(fabs(light_depths_at(d, 0, x) - test_depth(NULL, x, 0)) < 1e-5);
        assert_true(light_depths_at(d, 1, x) == 0);
    }
    assert_true(fabs(light_depths_at(d, 0, v3(-7, 1, 9)) - test_depth(NULL, v3(-1, 1, 2.5), 0)) <
                1e-5);
    assert_true(light_depths_at(d, LIGHT_DEPTH_LIGHTS - 1, v3(0, 1, 2)) == 5);
    assert_true(light_depths_at(d, LIGHT_DEPTH_LIGHTS, v3(0, 1, 2)) == -1);
    assert_true(light_depths_at(NULL, 0, v3(0, 1, 2)) == -1);
    assert_true(light_depths_bytes(d) >= (size_t)LIGHT_DEPTH_LIGHTS * LIGHT_DEPTH_NODES *
                                             LIGHT_DEPTH_NODES * LIGHT_DEPTH_NODES * sizeof(float));
    assert_null(light_depths_new(lo, hi, 0, test_depth, NULL));
    light_depths_free(d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(mixtures_and_products_are_densities),
        cmocka_unit_test(samples_follow_the_pdf),
        cmocka_unit_test(fit_finds_where_light_comes_from),
        cmocka_unit_test(untrained_and_full),
        cmocka_unit_test(light_depths_interpolate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
