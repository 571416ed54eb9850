/* test_hard.c: the hard cases of numerical stability. Each renders a small image with all three
 * estimators (mis, uni, nee) and asserts finite pixels, no dropped sample, no majorant
 * exceeded, no capped collision loop (frame.h checks those on every render), and agreement
 * with a closed form or between the estimators:
 *   - closed forms within z standard errors, each render's standard error at most 0.25 %; a
 *     slab that nullray takes in closed form has no noise (standard error below 1e-6 of the
 *     value) and is held to the pixel footprint's slack, then rendered again against an explicit
 *     majorant so that the trackers meet the same closed form;
 *   - estimators against mis: whole-image means per channel within z combined standard errors;
 *     among them mis guided wherever its guide has a fit against mis by default (path
 *     guiding must never bias, and by default it guides few of these cases).
 * z comes from the number of comparisons the whole test makes (Knobs.family; stats.h), so that
 * a correct renderer fails a test for at most one seed in a thousand; tests/README.md records
 * the failure rates over 200 seeds. Seeds are fixed (NR_SEED moves them).
 * Where a technique cannot work by construction (unidirectional sampling cannot hit a light of
 * radius 1e-4, nor find the rare scattering of a medium of sigma_t 1e-5), the test says so and
 * checks only that it stays finite. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "../frame.h"

enum { SIZE = 16 };

/* the relative spread of path lengths through a slab over a pixel at 1 degree (4e-5), with
 * room for float pixels: a closed form in optical depth tau holds to tau FOOTPRINT */
#define FOOTPRINT 2e-4

static const Integrator all[3] = {INTEGRATOR_MIS, INTEGRATOR_UNI, INTEGRATOR_NEE};

typedef struct Knobs {
    int spp;
    bool constant_majorant;
    int equiangular; /* equiangular vertices per camera ray for mis and nee; 0: none */
    int family;      /* comparisons the whole test makes: sets z (stats.h) */
} Knobs;

static Frame render_guided(const char *text, Integrator integ, const Knobs *k, uint64_t seed,
                           bool everywhere)
{
    RenderOptions o = {0};
    o.guide_everywhere = everywhere;
    o.width = SIZE, o.height = SIZE, o.spp = k->spp, o.integrator = integ, o.max_depth = 1000;
    o.seed = test_seed(seed), o.threads = 2, o.constant_majorant = k->constant_majorant;
    o.equiangular_samples = k->equiangular;
    return render_frame(text, &o);
}

static Frame render_with(const char *text, Integrator integ, const Knobs *k, uint64_t seed)
{
    return render_guided(text, integ, k, seed, false);
}

/* 3 comparisons */
static void agree_within(const Frame *a, const char *a_name, const Frame *b, const char *b_name,
                         int family)
{
    for (int k = 0; k < 3; k++) {
        Mean mb = frame_est(b, k);
        expect_agree(frame_est(a, k), mb, family, 1e-12 * fabs(mb.value),
                     "channel %d: %s against %s", k, a_name, b_name);
    }
}

/* Renders with all three estimators; uni and nee must agree with mis unless skip_uni; and mis
 * guided wherever its guide has a fit (RenderOptions.guide_everywhere: by default mis guides
 * only where the training finds something to win, which most of these cases are not) must
 * agree with mis as it renders by default (9 comparisons, 6 with skip_uni). */
static void estimators_agree(const char *text, const Knobs *k, bool skip_uni, Frame out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = render_with(text, all[i], k, 900 + (uint64_t)i);
    for (int i = skip_uni ? 2 : 1; i < 3; i++)
        agree_within(&out[i], integrator_name(all[i]), &out[0], "mis", k->family);
    Frame guided = render_guided(text, INTEGRATOR_MIS, k, 903, true);
    agree_within(&guided, "mis guided everywhere", &out[0], "mis", k->family);
    frame_free(&guided);
}

static void frames_free(Frame f[3])
{
    for (int i = 0; i < 3; i++)
        frame_free(&f[i]);
}

/* Each estimator's whole-image mean against the closed form want[k], per channel (9
 * comparisons, 6 with a skip): within z standard errors plus slack[k] (absolute), the standard
 * error itself at most 0.25 % (so z of them are about 1 %): spp must be chosen for that. An
 * estimator in skip is rendered (it must stay finite) but not held to the closed form. */
static void closed_form_but(const char *text, const Knobs *k, const double want[3],
                            const double slack[3], int skip)
{
    for (int i = 0; i < 3; i++) {
        Frame f = render_with(text, all[i], k, 800 + (uint64_t)i);
        for (int c = 0; c < 3 && (int)all[i] != skip; c++) {
            Mean e = frame_est(&f, c);
            double se = e.se;
            expect_mean(e, want[c], k->family, slack[c], "%s channel %d", integrator_name(all[i]),
                        c);
            if (!(se <= 0.0025 * want[c] + 1e-9)) {
                print_error("%s channel %d: standard error %.3g, above 0.25 %% of %.4g\n",
                            integrator_name(all[i]), c, se, want[c]);
                fail();
            }
        }
        frame_free(&f);
    }
}

static void closed_form(const char *text, const Knobs *k, const double want[3])
{
    const double none[3] = {0, 0, 0};
    closed_form_but(text, k, want, none, -1);
}

/* A scene of slabs whose media have a %s for a majorant: rendered as written, where nullray
 * takes the homogeneous media in closed form (no collision; the standard error is the pixel
 * footprint's, below 1e-6 of the value), and with `majorant` in every medium, where the
 * trackers must meet the same closed form at their own standard error, with tracked_spp
 * samples (18 comparisons). The slack is FOOTPRINT of what the media change (want against
 * bare, the image without them) and float rounding (1e-7 of want): a slab whose effect is
 * tiny is held to a tiny slack. The tracked twin adds rare_slack where its events are too rare
 * for a standard error to mean anything (a handful of absorptions in all the paths). */
static void slab_closed_form(const char *fmt, const char *majorant, const Knobs *k, int tracked_spp,
                             const double want[3], const double bare[3], double rare_slack)
{
    char text[2048];
    double slack[3];
    for (int c = 0; c < 3; c++)
        slack[c] = FOOTPRINT * fabs(want[c] - bare[c]) + 1e-7 * want[c];
    snprintf(text, sizeof text, fmt, "", "", "");
    for (int i = 0; i < 3; i++) {
        Frame f = render_with(text, all[i], k, 700 + (uint64_t)i);
        assert_int_equal(f.stats.null_collisions, 0);
        for (int c = 0; c < 3; c++) {
            Mean e = frame_est(&f, c);
            double se = e.se;
            expect_mean(e, want[c], k->family, slack[c], "%s channel %d in closed form",
                        integrator_name(all[i]), c);
            assert_true(se <= 1e-6 * want[c] + 1e-12);
        }
        frame_free(&f);
    }
    snprintf(text, sizeof text, fmt, majorant, majorant, majorant);
    Knobs tracked = *k;
    tracked.spp = tracked_spp;
    for (int c = 0; c < 3; c++)
        slack[c] += rare_slack;
    closed_form_but(text, &tracked, want, slack, -1);
}

/* A narrow camera looking along +z at slabs perpendicular to its axis (1 degree: the path
 * length through a slab is its thickness to 4e-5). */
#define SLAB_CAMERA "camera { location 0 direction z up y right x angle 1 }\n"
#define SLAB(z0, z1, media)                                                                        \
    "box { <-10, -10, " #z0 ">, <10, 10, " #z1                                                     \
    "> pigment { rgbt 1 } hollow interior { media { " media " %s } } }\n"
#define LIT_SPHERE_CAMERA "camera { location <0, 0, -3.5> look_at 0 angle 40 }\n"
#define FURNACE_SPHERE(media)                                                                      \
    LIT_SPHERE_CAMERA "background { rgb 1 }\n"                                                     \
                      "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { " media          \
                      " } } }\n"

/* sigma_t 1e4 per unit: a unit slab of absorption and emission 1e4 glows with exactly
 * e / sigma_a (1 - exp(-1e4)) = 1 and hides the background; a dense scattering cloud of albedo
 * 1/2 (walks end after a few vertices) gives the same answer with every estimator. */
static void extremely_dense(void **state)
{
    (void)state;
    Knobs k = {64, false, 0, 18 + 9};
    const double one[3] = {1, 1, 1}, five[3] = {5, 5, 5};
    slab_closed_form(SLAB_CAMERA "background { rgb 5 }\n" SLAB(1, 2, "absorption 1e4 emission 1e4"),
                     "majorant 1.5e4", &k, 512, one, five, 0);
    Frame f[3];
    estimators_agree(LIT_SPHERE_CAMERA "background { rgb <0.2, 0.3, 0.4> }\n"
                                       "light_source { <-3, 3, -3>, rgb 1 }\n"
                                       "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { "
                                       "scattering { 1, 5e3 } absorption 5e3 } } }\n",
                     &k, false, f);
    frames_free(f);
}

/* The mean over a SIZE x SIZE image of the chord length through the unit sphere at the origin
 * seen from the camera of camera_text, each pixel averaged over its area on an n x n grid (the
 * pixel's box filter). */
static double mean_chord(const char *camera_text, int n)
{
    Scene *s = parse_ok(camera_text);
    const Camera *c = &s->camera;
    double sum = 0;
    for (int y = 0; y < SIZE * n; y++)
        for (int x = 0; x < SIZE * n; x++) {
            double x0 = (x + 0.5) / (SIZE * n) - 0.5, y0 = 0.5 - (y + 0.5) / (SIZE * n);
            Vec3 d = v3_normalize(
                v3_add(c->direction, v3_add(v3_scale(c->right, x0), v3_scale(c->up, y0))));
            double b = v3_dot(c->location, d),
                   disc = b * b - (v3_dot(c->location, c->location) - 1);
            sum += disc > 0 ? 2 * sqrt(disc) : 0;
        }
    scene_free(s);
    return sum / ((double)SIZE * n * SIZE * n);
}

/* sigma_t 1e-5: almost nothing happens, and what does must still be counted right. A slab of
 * absorption 1e-5 and emission 2e-5 in front of a background of 0.5 shows 0.5 T + 2 (1 - T),
 * T = exp(-1e-5): 1.5e-5 above the background, and the closed form is held to 1e-3 of that
 * (rendering no medium at all fails by 1000 times the slack). Its tracked twin absorbs or
 * emits on about one path in 10^5, a dozen events in the whole render: no standard error
 * describes that, so it is held only to the size of the effect (2e-5) beyond its standard
 * error, which still catches tracking gone wrong. Lit by a point light (no falloff), the single
 * scattering of the thin sphere is sigma_s C = 1e-5 x 1e4 = 0.1 per unit of chord (isotropic phase
 * 1 / 4 pi against POV-Ray's irradiance 4 pi C; transmittance and multiple scattering change it by
 * 4e-5 at most): the image mean is 0.1 times the mean chord, to which mis and nee, given
 * equiangular vertices that find it on every camera ray, must agree within z standard errors plus
 * 1e-4 of it. uni, which can only wait for free flight to scatter (about 2 in 10^5 rays), cannot by
 * construction and is only rendered. */
static void extremely_thin(void **state)
{
    (void)state;
    Knobs k = {64, false, 0, 18 + 6 + 6};
    double T = exp(-1e-5), want = 0.5 * T + 2 * (1 - T); /* e / sigma_a = 2e-5 / 1e-5 */
    const double w3[3] = {want, want, want}, half[3] = {0.5, 0.5, 0.5};
    slab_closed_form(SLAB_CAMERA
                     "background { rgb 0.5 }\n" SLAB(1, 2, "absorption 1e-5 emission 2e-5"),
                     "majorant 1", &k, 64, w3, half, 2e-5);
    Frame f[3];
    Knobs many = {512, false, 8, k.family};
    estimators_agree(LIT_SPHERE_CAMERA "light_source { <-3, 3, -3>, rgb 1e4 }\n"
                                       "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { "
                                       "scattering { 1, 1e-5 } } } }\n",
                     &many, true, f);
    double lit = 0.1 * mean_chord(LIT_SPHERE_CAMERA, 64);
    for (int i = 0; i < 3; i += 2) /* mis and nee */
        for (int c = 0; c < 3; c++) {
            Mean e = frame_est(&f[i], c);
            double se = e.se;
            expect_mean(e, lit, k.family, 1e-4 * lit, "%s channel %d: single scattering",
                        integrator_name(all[i]), c);
            assert_true(se < 0.002 * lit); /* the equiangular vertex sees it on every ray */
        }
    frames_free(f);
}

/* A majorant 1000 times the density: mostly null collisions, same answer. */
static void majorant_far_above_the_density(void **state)
{
    (void)state;
    const char *tight = LIT_SPHERE_CAMERA
        "background { rgb <0.2, 0.3, 0.4> }\nlight_source { <-3, 3, -3>, rgb 1 }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { scattering { 1, 2 } "
        "absorption 0.5 density { spherical } } } }\n";
    const char *loose = LIT_SPHERE_CAMERA
        "background { rgb <0.2, 0.3, 0.4> }\nlight_source { <-3, 3, -3>, rgb 1 }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { scattering { 1, 2 } "
        "absorption 0.5 density { spherical } majorant 2500 } } }\n";
    Knobs k = {16, true, 0, 9 + 3};
    Frame f[3], g = render_with(tight, INTEGRATOR_MIS, &k, 42);
    estimators_agree(loose, &k, false, f);
    agree_within(&f[0], "mis with majorant 1000x", &g, "mis with a tight majorant", k.family);
    double nulls = (double)f[0].stats.null_collisions, reals = (double)f[0].stats.real_collisions;
    assert_true(nulls > 100 * reals); /* it really was that loose */
    frame_free(&g);
    frames_free(f);
}

/* Henyey-Greenstein g = +-0.999 in a white furnace: albedo one, lit by a uniform background of
 * radiance 1, so every pixel is 1 for any phase function. Next-event estimation alone fails here
 * by construction (the paper's point): a light sample lands in the phase function's lobe of
 * about 1e-6 sr almost never, so its mean is heavy-tailed (measured: 0.47, 1.30, 0.77 at 128,
 * 1024, 8192 spp, rel_stderr above 1). It must stay finite; mis and uni must be exact, and mis
 * guided regardless must stay at 1. */
static void henyey_greenstein_extremes(void **state)
{
    (void)state;
    Knobs k = {256, false, 0, 6 + 6 + 6};
    const double one[3] = {1, 1, 1}, none[3] = {0, 0, 0};
    const char *furnace[2] = {FURNACE_SPHERE("scattering { 5, 2 eccentricity 0.999 }"),
                              FURNACE_SPHERE("scattering { 5, 2 eccentricity -0.999 }")};
    for (int i = 0; i < 2; i++) {
        closed_form_but(furnace[i], &k, one, none, INTEGRATOR_NEE);
        /* guided wherever the guide has a fit (by default it finds nothing to guide in a
         * furnace): its weights add noise, never a bias (3 comparisons each) */
        Frame f = render_guided(furnace[i], INTEGRATOR_MIS, &k, 910 + (uint64_t)i, true);
        assert_true(f.stats.guided_vertices > 0);
        for (int c = 0; c < 3; c++)
            expect_mean(frame_est(&f, c), 1, k.family, 0,
                        "mis guided everywhere, g %s0.999, "
                        "channel %d",
                        i ? "-" : "", c);
        frame_free(&f);
    }
}

/* The fraction of pixels with light in them. */
static double lit_fraction(const Frame *f)
{
    int lit = 0;
    for (int i = 0; i < f->w * f->h; i++)
        lit += f->rgb[3 * i] > 0;
    return (double)lit / (f->w * f->h);
}

/* A spherical light of radius 1e-4, outside the medium and inside it. Unidirectional sampling
 * cannot find it (a hit has probability about 1e-9 per path) and returns the rest of the light
 * only; mis and nee must agree, uni must stay finite, and the light must reach the pixels that
 * look through the medium (40 % of them or more; the sphere covers about half the image). Inside
 * the medium the light samples near the light are heavy-tailed (1 / r^2 down to r = 1e-4): a few
 * pixels carry most of the variance, the standard error has 2 to 6 degrees of freedom, and
 * Student's t at those degrees (stats.h) is what keeps the agreement from failing a correct
 * renderer there; it is still held, only with the width its error estimate has. */
static void tiny_spherical_light(void **state)
{
    (void)state;
    Knobs k = {128, false, 0, 6 + 6};
    const char *outside = LIT_SPHERE_CAMERA
        "sphere { <-2, 1.5, -1>, 1e-4 pigment { rgb 1 } finish { emission 3e8 diffuse 0 } }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { scattering { 5, 1.5 "
        "eccentricity 0.5 } absorption 0.2 } } }\n";
    const char *inside = LIT_SPHERE_CAMERA
        "sphere { <0.3, 0.2, 0>, 1e-4 pigment { rgb 1 } finish { emission 3e7 diffuse 0 } }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { scattering { 5, 1.5 "
        "eccentricity 0.5 } absorption 0.2 } } }\n";
    Frame f[3];
    estimators_agree(outside, &k, true, f);
    Mean m = frame_est(&f[0], 0);
    print_message("# outside: mis %.5g, se %.3g (%.0f degrees of freedom)\n", m.value, m.se, m.dof);
    assert_true(lit_fraction(&f[0]) > 0.4); /* the light does reach the medium's pixels */
    frames_free(f);
    estimators_agree(inside, &k, true, f);
    m = frame_est(&f[0], 0);
    print_message("# inside: mis %.5g, se %.3g (%.0f degrees of freedom)\n", m.value, m.se, m.dof);
    assert_true(lit_fraction(&f[0]) > 0.4);
    frames_free(f);
}

/* sigma_t 100 in red, 1 in green, 0.01 in blue: Beer's law per channel through a slab, and a
 * chromatic scattering cloud where the hero channel's choices must serve all three. */
static void chromatic_extremes(void **state)
{
    (void)state;
    Knobs k = {4, false, 0, 18 + 9};
    const double want[3] = {exp(-100), exp(-1), exp(-0.01)}, one[3] = {1, 1, 1};
    slab_closed_form(SLAB_CAMERA "background { rgb 1 }\n" SLAB(1, 2, "absorption <100, 1, 0.01>"),
                     "majorant 150", &k, 600, want, one, 0);
    k.spp = 64;
    Frame f[3];
    estimators_agree(LIT_SPHERE_CAMERA "background { rgb <0.2, 0.3, 0.4> }\n"
                                       "light_source { <-3, 3, -3>, rgb 1 }\n"
                                       "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { "
                                       "scattering { 5, <100, 1, 0.01> eccentricity 0.3 } } } }\n",
                     &k, false, f);
    frames_free(f);
}

/* The camera inside a scattering medium, and a point light inside one. At 512 spp: at 128 uni's
 * rare long paths left it 4.3 standard errors from mis at seed 187 of the sweep. */
static void camera_and_light_inside_a_medium(void **state)
{
    (void)state;
    Knobs k = {512, false, 0, 9 + 9};
    Frame f[3];
    estimators_agree("camera { location <0.1, 0, -0.2> look_at <0, 0, 1> angle 70 }\n"
                     "background { rgb <0.5, 0.6, 0.8> }\n"
                     "light_source { <1.5, 2, -1>, rgb 1 }\n"
                     "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { "
                     "scattering { 5, 1.2 eccentricity 0.6 } absorption 0.3 } } }\n",
                     &k, false, f);
    frames_free(f);
    estimators_agree(LIT_SPHERE_CAMERA "background { rgb 0.1 }\n"
                                       "light_source { <0.2, 0.3, -0.1>, rgb 1 }\n"
                                       "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { "
                                       "scattering { 1, 1.5 } absorption 0.2 } } }\n",
                     &k, false, f);
    frames_free(f);
}

/* Overlapping slabs and one nested inside another: optical depths add where media overlap. */
static void nested_and_overlapping_media(void **state)
{
    (void)state;
    Knobs k = {4, false, 0, 18 + 9};
    double tau = 0.2 * 2 + 0.4 * 2 + 1.0 * 0.3;
    const double want[3] = {exp(-tau), exp(-tau), exp(-tau)}, one[3] = {1, 1, 1};
    slab_closed_form(SLAB_CAMERA "background { rgb 1 }\n" SLAB(1, 3, "absorption 0.2")
                         SLAB(2, 4, "absorption 0.4") SLAB(2.5, 2.8, "absorption 1"),
                     "majorant 1.5", &k, 2400, want, one, 0);
    k.spp = 64;
    Frame f[3];
    estimators_agree(LIT_SPHERE_CAMERA "background { rgb <0.2, 0.3, 0.4> }\n"
                                       "light_source { <-3, 3, -3>, rgb 1 }\n"
                                       "sphere { <-0.4, 0, 0>, 0.8 pigment { rgbt 1 } hollow "
                                       "interior { media { scattering { 1, 2 } } } }\n"
                                       "sphere { <0.4, 0, 0>, 0.8 pigment { rgbt 1 } hollow "
                                       "interior { media { scattering { 5, <0.5, 1, 2> "
                                       "eccentricity 0.7 } absorption 0.3 } } }\n"
                                       "sphere { <0.4, 0, 0>, 0.3 pigment { rgbt 1 } hollow "
                                       "interior { media { absorption 3 } } }\n",
                     &k, false, f);
    frames_free(f);
}

/* A box of medium standing on a diffuse floor, their faces touching. */
static void medium_touching_a_surface(void **state)
{
    (void)state;
    Knobs k = {128, false, 0, 9};
    Frame f[3];
    estimators_agree("camera { location <0, 1, -4> look_at <0, -0.5, 0> angle 50 }\n"
                     "background { rgb <0.2, 0.3, 0.4> }\n"
                     "light_source { <-3, 4, -3>, rgb 1 }\n"
                     "plane { y, -1 pigment { rgb 0.7 } }\n"
                     "box { <-1, -1, -1>, <1, 0.5, 1> pigment { rgbt 1 } hollow interior { media "
                     "{ scattering { 1, 1.5 } absorption 0.2 } } }\n",
                     &k, false, f);
    frames_free(f);
}

/* The same scene at 1e-3 and 1e4 units, densities divided by the scale: lit by the background
 * and a spherical light (radiance does not change with scale), the image must not either. */
static void scene_scale_does_not_matter(void **state)
{
    (void)state;
    Knobs k = {512, false, 0, 3 * 9 + 2 * 3};
    const double scales[3] = {1, 1e-3, 1e4};
    Frame f[3][3];
    for (int s = 0; s < 3; s++) {
        double x = scales[s];
        char text[1024];
        snprintf(text, sizeof text,
                 "camera { location <0, 0, %.17g> look_at 0 angle 40 }\n"
                 "background { rgb <0.2, 0.3, 0.4> }\n"
                 "sphere { <%.17g, %.17g, %.17g>, %.17g pigment { rgb 1 } finish { emission 20 "
                 "diffuse 0 } }\n"
                 "sphere { 0, %.17g pigment { rgbt 1 } hollow interior { media { scattering { 5, "
                 "%.17g eccentricity 0.5 } absorption %.17g } } }\n",
                 -3.5 * x, -1.5 * x, 1.5 * x, -1 * x, 0.3 * x, x, 2 / x, 0.3 / x);
        estimators_agree(text, &k, false, f[s]);
    }
    for (int s = 1; s < 3; s++)
        agree_within(&f[s][0], s == 1 ? "mis at scale 1e-3" : "mis at scale 1e4", &f[0][0],
                     "mis at scale 1", k.family);
    for (int s = 0; s < 3; s++)
        frames_free(f[s]);
}

/* Albedo zero (a pure absorber, Beer's law) and albedo one (a white furnace). */
static void albedo_zero_and_one(void **state)
{
    (void)state;
    Knobs k = {4, false, 0, 18 + 9};
    const double want[3] = {exp(-1), exp(-1), exp(-1)}, one3[3] = {1, 1, 1};
    slab_closed_form(SLAB_CAMERA
                     "background { rgb 1 }\n" SLAB(1, 2, "scattering { 1, 0 } absorption 1"),
                     "majorant 1.5", &k, 1200, want, one3, 0);
    k.spp = 640;
    const double one[3] = {1, 1, 1};
    closed_form(FURNACE_SPHERE("scattering { 1, 3 }"), &k, one);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(extremely_dense),
        cmocka_unit_test(extremely_thin),
        cmocka_unit_test(majorant_far_above_the_density),
        cmocka_unit_test(henyey_greenstein_extremes),
        cmocka_unit_test(tiny_spherical_light),
        cmocka_unit_test(chromatic_extremes),
        cmocka_unit_test(camera_and_light_inside_a_medium),
        cmocka_unit_test(nested_and_overlapping_media),
        cmocka_unit_test(medium_touching_a_surface),
        cmocka_unit_test(scene_scale_does_not_matter),
        cmocka_unit_test(albedo_zero_and_one),
    };
    return run_test_group("hard", tests);
}
