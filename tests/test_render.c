/* test_render.c: the estimators against closed forms and against each other.
 *
 * Every statistical comparison is within z standard errors (from the variance of the pixel
 * means), z derived from the number of comparisons the test makes so that a correct renderer
 * fails it for at most one seed in a thousand (stats.h: family_t, Student's t at the degrees of
 * freedom of the error estimate); tests/README.md records each
 * test's failure rate over 200 seeds (make seed-sweep). A closed form that nullray computes in
 * closed form has no noise at all (standard error 0): it is held to a stated absolute slack,
 * the spread of path lengths over a pixel's footprint, and the same medium is rendered again
 * against an explicit majorant, which makes the trackers meet the same closed form at their
 * own standard error. Seeds are fixed (NR_SEED moves them), so every run computes the same
 * numbers. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "frame.h"
#include "world.h"

static int max_depth = 1000;
static bool constant_majorant = false;
static double target_error = 0;
static bool no_equiangular = false;
static int equiangular_samples = 0;
static bool no_guiding = false;
static bool guide_everywhere = false;
static bool uniform_pixels = false;

static Frame render_text(const char *text, int w, int h, int spp, Integrator integ, int threads,
                         uint64_t seed)
{
    RenderOptions o = {0};
    o.width = w, o.height = h, o.spp = spp, o.integrator = integ, o.max_depth = max_depth;
    o.seed = test_seed(seed), o.threads = threads, o.constant_majorant = constant_majorant;
    o.target_error = target_error, o.no_equiangular = no_equiangular;
    o.equiangular_samples = equiangular_samples;
    o.no_guiding = no_guiding, o.guide_everywhere = guide_everywhere;
    o.uniform_pixels = uniform_pixels;
    return render_frame(text, &o);
}

/* Quadrant means of two renders, per channel, within the family's z combined standard errors
 * (12 comparisons per call; family counts the whole test's). */
static void quadrants_agree(const Frame *a, const char *a_name, const Frame *b, const char *b_name,
                            int family)
{
    int hw = a->w / 2, hh = a->h / 2;
    for (int q = 0; q < 4; q++)
        for (int k = 0; k < 3; k++) {
            int x0 = (q % 2) * hw, y0 = (q / 2) * hh;
            expect_agree(region_est(a, x0, y0, x0 + hw, y0 + hh, k),
                         region_est(b, x0, y0, x0 + hw, y0 + hh, k), family, 1e-12,
                         "quadrant %d channel %d: %s against %s", q, k, a_name, b_name);
        }
}

/* A narrow camera looks along +z through slabs perpendicular to it: every ray crosses a slab
 * of thickness d over a length d / cos(theta) with cos(theta) > 0.99996 (angle 1 degree), so
 * a closed form in optical depth tau holds over a pixel to tau x 4e-5: FOOTPRINT is the
 * relative slack of such a closed form rendered without noise. */
#define SLAB_CAMERA "camera { location 0 direction z up y right x angle 1 }\n"
#define FOOTPRINT 2e-4

/* Renders a scene of slabs twice: as written (homogeneous media in closed form: no collision,
 * no noise) and with `majorant M` added to every media block through the %s in its text
 * (the trackers: null collisions, a standard error of their own). */
static void render_closed_and_tracked(const char *fmt, const char *majorant, int w, int spp,
                                      uint64_t seed, Frame out[2])
{
    char text[2048];
    for (int t = 0; t < 2; t++) {
        snprintf(text, sizeof text, fmt, t ? majorant : "", t ? majorant : "");
        out[t] = render_text(text, w, w, t ? spp : 4, INTEGRATOR_MIS, 2, seed + (uint64_t)t);
        if (t ? out[t].stats.null_collisions == 0 : out[t].stats.null_collisions != 0) {
            print_error("%s render: %llu null collisions\n", t ? "tracked" : "closed-form",
                        (unsigned long long)out[t].stats.null_collisions);
            fail();
        }
    }
}

/* Both renders' channel means against want[k]: the closed form's within FOOTPRINT (its standard
 * error is that of the footprint alone, below 1e-6: it is the closed form, no noise), the
 * tracked one's within z standard errors plus FOOTPRINT, the standard error small enough (the
 * test's power) that a bias of 0.5 % shows. family counts both: 6. */
static void closed_and_tracked_match(Frame f[2], const double want[3])
{
    for (int t = 0; t < 2; t++)
        for (int k = 0; k < 3; k++) {
            Mean e = frame_est(&f[t], k);
            expect_mean(e, want[k], 6, FOOTPRINT * want[k], "%s, channel %d",
                        t ? "tracked" : "closed form", k);
            print_message("# %s channel %d: se %.3g of %.4g\n", t ? "tracked" : "closed form", k,
                          e.se, want[k]);
            assert_true(t ? family_z(6) * e.se < 0.005 * want[k] : e.se < 1e-6 * want[k]);
        }
    frame_free(&f[0]), frame_free(&f[1]);
}

static void beer_law_per_channel(void **state)
{
    (void)state;
    Frame f[2];
    render_closed_and_tracked(SLAB_CAMERA "background { rgb 1 }\n"
                                          "box { <-10, -10, 1>, <10, 10, 2> pigment { rgbt 1 } "
                                          "hollow\n  interior { media { absorption <0.5, 1, 2> %s "
                                          "} } }\n",
                              "majorant 3", 64, 512, 1, f);
    const double want[3] = {exp(-0.5), exp(-1), exp(-2)};
    closed_and_tracked_match(f, want);
}

/* Ray-marched transmittance (render.c's march_transmittance: single scattering's chain and its
 * pass on through tracked media, where no MIS weight looks at the trackers) is unbiased: the
 * background through a slab of absorbing gas whose density varies along the ray over z in
 * [1, 2] is exp(-sigma_a tau) per channel, within z standard errors plus FOOTPRINT (6
 * comparisons per case), the standard error small enough that a bias of 0.5 % shows (2 % in
 * the thick case, whose ratio tracking is noisy). A point
 * light makes single's equiangular technique cover the medium, so the march runs (counted).
 * Thin: density 0.5 + 0.4 sin(6 z), sigma_a <0.5, 1, 2>, every transmittance marched. Thick:
 * 0.5 + 0.45 sin(60 z), faster than the majorant grid resolves, at sigma_a 6: on the whole
 * ray the grid's gap passes what a short series takes, and ratio tracking takes over the pass
 * on (the chain's shorter stretches are still marched), with the same answer. */
static void marched_transmittance_is_unbiased(void **state)
{
    (void)state;
    const double sigma[2][3] = {{0.5, 1, 2}, {6, 6, 6}}, amp[2] = {0.4, 0.45}, freq[2] = {6, 60};
    for (int thick = 0; thick < 2; thick++) {
        char text[1024];
        snprintf(text, sizeof text,
                 SLAB_CAMERA "background { rgb 1 }\n"
                             "light_source { <0, 5, 1.5>, rgb 1 }\n"
                             "box { <-10, -10, 1>, <10, 10, 2> pigment { rgbt 1 } hollow\n"
                             "  interior { media { absorption <%g, %g, %g>\n"
                             "    density { function { 0.5 + %g * sin(%g * z) } } } } }\n",
                 sigma[thick][0], sigma[thick][1], sigma[thick][2], amp[thick], freq[thick]);
        Frame f = render_text(text, 32, 32, thick ? 1024 : 64, INTEGRATOR_SINGLE, 2, 70 + thick);
        double w = freq[thick], tau = 0.5 + amp[thick] * (cos(w) - cos(2 * w)) / w;
        /* per path: 8 stretches of the equiangular chain and the pass on (no shadow rays: the
         * gas does not scatter) */
        uint64_t marched = f.stats.transmittances_marched, all = 9 * f.stats.paths;
        print_message("# %s: %llu of %llu transmittances marched\n", thick ? "thick" : "thin",
                      (unsigned long long)marched, (unsigned long long)all);
        assert_true(thick ? marched <= 8 * f.stats.paths : marched == all);
        for (int k = 0; k < 3; k++) {
            double want = exp(-sigma[thick][k] * tau);
            Mean e = frame_est(&f, k);
            expect_mean(e, want, 6, FOOTPRINT * want, "%s slab, channel %d",
                        thick ? "thick" : "thin", k);
            print_message("# channel %d: %.6g (se %.3g) against %.6g\n", k, e.value, e.se, want);
            assert_true(family_z(6) * e.se < (thick ? 0.02 : 0.005) * want);
        }
        frame_free(&f);
    }
}

static void emission_closed_forms(void **state)
{
    (void)state;
    /* back to front: background 0.5, then 1 unit of emitting and absorbing gas, then 2 units
     * of gas that only emits: L = (0.5 T + e (1 - T) / s) + 2 e with T = exp(-s) */
    Frame f[2];
    render_closed_and_tracked(
        SLAB_CAMERA "background { rgb 0.5 }\n"
                    "box { <-10, -10, 1>, <10, 10, 3> pigment { rgbt 1 } hollow\n"
                    "  interior { media { emission <0.3, 1, 2> %s } } }\n"
                    "box { <-10, -10, 4>, <10, 10, 5> pigment { rgbt 1 } hollow\n"
                    "  interior { media { emission <0.3, 1, 2> absorption <0.5, 1, 3> %s } } }\n",
        "majorant 4", 64, 512, 2, f);
    const double e[3] = {0.3, 1, 2}, s[3] = {0.5, 1, 3};
    double want[3];
    for (int k = 0; k < 3; k++)
        want[k] = 0.5 * exp(-s[k]) + e[k] * (1 - exp(-s[k])) / s[k] + 2 * e[k];
    closed_and_tracked_match(f, want);
}

/* A medium that scatters without absorbing, lit by a uniform background of radiance 1,
 * returns 1 in every direction: any estimator that loses or adds energy shows here. */
static void furnace_scene_with(const char *text, Integrator integ, int family)
{
    Frame f = render_text(text, 24, 24, 256, integ, 2, 10 + (uint64_t)integ);
    for (int k = 0; k < 3; k++) {
        expect_mean(frame_est(&f, k), 1, family, 0, "%s, channel %d", integrator_name(integ), k);
    }
    frame_free(&f);
}

/* mis, uni and nee: 9 comparisons per scene; family counts the whole test's */
static void furnace_scene(const char *text, int family)
{
    for (int integ = INTEGRATOR_MIS; integ <= INTEGRATOR_NEE; integ++)
        furnace_scene_with(text, (Integrator)integ, family);
}

static void furnace(const char *medium, int family)
{
    char text[1024];
    snprintf(text, sizeof text,
             "camera { location <0, 0, -4> look_at 0 angle 40 }\nbackground { rgb 1 }\n"
             "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { %s } } }\n",
             medium);
    furnace_scene(text, family);
}

static void white_furnace_isotropic(void **state)
{
    (void)state;
    furnace("scattering { 1, <1, 2, 4> }", 9);
}

static void white_furnace_henyey_greenstein(void **state)
{
    (void)state;
    furnace("scattering { 5, <1, 2, 4> eccentricity 0.9 } density { spherical }", 9);
}

/* Path guiding never biases: a furnace of Henyey-Greenstein 0.99 (and -0.99) stays at 1 per
 * channel with mis guided wherever the guide has a fit (guide_everywhere; most vertices
 * then mixed the guide in), and by default, where the guide finds nothing to guide (12
 * comparisons). Guided regardless, within GUIDED_FURNACE_SLACK more: there the weight window,
 * centred on a guide fitted to noise, roulettes and splits paths whose weights were exact,
 * which leaves the estimate unbiased but heavy-tailed, and 256 samples' standard errors short
 * of it (g = -0.99, 40 seeds: z averaging -0.44 down to -3.3, against -0.12 and -2.7 with the
 * window off; those seeds' means, by their spread, 1 within 0.4, 0.3 and 1.9 standard errors
 * per channel). A bias of the guided pdf would be a percent or more. */
#define GUIDED_FURNACE_SLACK 0.002
static void guided_furnace_stays_at_one(void **state)
{
    (void)state;
    const char *fmt = "camera { location <0, 0, -4> look_at 0 angle 40 }\nbackground { rgb 1 }\n"
                      "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
                      "  scattering { 5, <1, 2, 4> eccentricity %g } density { spherical } } } }\n";
    const double g[2] = {0.99, -0.99};
    guide_everywhere = true;
    for (int i = 0; i < 2; i++) {
        char text[512];
        snprintf(text, sizeof text, fmt, g[i]);
        Frame f = render_text(text, 24, 24, 256, INTEGRATOR_MIS, 2, 30 + (uint64_t)i);
        print_message("# g %g: %llu of %llu scattering vertices guided, %d leaves\n", g[i],
                      (unsigned long long)f.stats.guided_vertices,
                      (unsigned long long)f.stats.real_collisions, f.stats.guide_leaves);
        assert_true(f.stats.guided_vertices > f.stats.real_collisions / 2);
        for (int k = 0; k < 3; k++)
            expect_mean(frame_est(&f, k), 1, 12, GUIDED_FURNACE_SLACK, "guided, g %g, channel %d",
                        g[i], k);
        frame_free(&f);
    }
    guide_everywhere = false;
    char text[512];
    snprintf(text, sizeof text, fmt, 0.99);
    Frame f = render_text(text, 24, 24, 256, INTEGRATOR_MIS, 2, 32);
    print_message("# by default: %llu of %llu vertices guided\n",
                  (unsigned long long)f.stats.guided_vertices,
                  (unsigned long long)f.stats.real_collisions);
    assert_true(f.stats.guide_rounds == 2); /* the training stops there */
    /* the radiance a furnace's training paths bring back hardly varies: nothing to guide */
    assert_true(f.stats.guided_vertices < f.stats.real_collisions / 10);
    for (int k = 0; k < 3; k++)
        expect_mean(frame_est(&f, k), 1, 12, 0, "by default, channel %d", k);
    frame_free(&f);
}

/* Issue 17's hard case, small (the next two tests'). */
#define LIT_PUFF                                                                                   \
    "camera { location <0, 0, -3.4> look_at 0 angle 42 }\nbackground { rgb 0 }\n"                  \
    "sphere { <-4, 0.5, -2.5>, 0.2 pigment { rgb 1 } finish { emission 4000 diffuse 0 "            \
    "ambient 0 } }\n"                                                                              \
    "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"                                 \
    "  scattering { 5, 12 * 0.95 eccentricity 0.9 } absorption 12 * 0.05\n"                        \
    "  density { spherical } } } }\n"

/* Guided and unguided mis agree on issue 17's hard case, small: a dense (sigma_s 12), strongly
 * forward-scattering (g 0.9) puff with albedo 0.95, lit from the side by a small spherical
 * emitter, where guiding turns the paths toward the light (most vertices guided) and NEE
 * from deep inside is rouletted before its shadow ray (lightdepth.h). Quadrant
 * means within combined standard errors (12 comparisons). The unguided render takes 2048
 * samples: at 512 its estimate is heavy-tailed (a rare path finds the light), its standard
 * errors short of it (30 seeds against a long render: z averaging -0.31, down to -4.15, and
 * one seed in 70 failed; at 2048, -0.02 and -3.19). */
static void guided_agrees_with_unguided(void **state)
{
    (void)state;
    const char *scene = LIT_PUFF;
    Frame a = render_text(scene, 16, 16, 512, INTEGRATOR_MIS, 2, 40);
    no_guiding = true;
    Frame b = render_text(scene, 16, 16, 2048, INTEGRATOR_MIS, 2, 41);
    no_guiding = false;
    print_message(
        "# guided: %llu of %llu vertices, %llu NEE connections rouletted, rel_stderr "
        "%.3g; unguided rel_stderr %.3g\n",
        (unsigned long long)a.stats.guided_vertices, (unsigned long long)a.stats.real_collisions,
        (unsigned long long)a.stats.nee_rouletted, a.stats.rel_stderr, b.stats.rel_stderr);
    assert_true(a.stats.guided_vertices > a.stats.real_collisions / 2);
    assert_true(a.stats.nee_rouletted > a.stats.real_collisions / 10); /* nee_keep ran */
    assert_true(b.stats.guide_rounds == 0 && b.stats.guided_vertices == 0);
    quadrants_agree(&a, "guided", &b, "unguided", 12);
    frame_free(&a), frame_free(&b);
}

/* Adaptive sampling never biases and pays: the hard case above, lit from the left, where the
 * training's spread is far from uniform (the lit side's paths spread most), rendered with
 * pixel_paths' counts and with one path per sample: quadrant means within combined standard
 * errors (12 comparisons), the adaptive render's counts between 1 and PIXEL_PATHS_MAX on
 * average, and its variance per path lower (rel_stderr^2 x paths, against the uniform
 * render's; 80 seeds: 1.78x on average, 1.21x at the least). */
#define ADAPTIVE_GAIN_FLOOR 1.1
static void adaptive_sampling_agrees_and_pays(void **state)
{
    (void)state;
    const char *scene = LIT_PUFF;
    Frame a = render_text(scene, 24, 24, 256, INTEGRATOR_MIS, 2, 42);
    uniform_pixels = true;
    Frame b = render_text(scene, 24, 24, 512, INTEGRATOR_MIS, 2, 43);
    uniform_pixels = false;
    double gain = b.stats.rel_stderr * b.stats.rel_stderr * (double)b.stats.paths /
                  (a.stats.rel_stderr * a.stats.rel_stderr * (double)a.stats.paths);
    print_message("# adaptive: %.3f paths per sample, rel_stderr %.3g over %llu paths; uniform "
                  "%.3f, %.3g over %llu; variance per path %.2fx lower\n",
                  a.stats.pixel_paths, a.stats.rel_stderr, (unsigned long long)a.stats.paths,
                  b.stats.pixel_paths, b.stats.rel_stderr, (unsigned long long)b.stats.paths, gain);
    assert_true(a.stats.pixel_paths > 1.2 && a.stats.pixel_paths < 8);
    assert_true(b.stats.pixel_paths == 1);
    quadrants_agree(&a, "adaptive", &b, "uniform", 12);
    assert_true(gain > ADAPTIVE_GAIN_FLOOR);
    frame_free(&a), frame_free(&b);
}

/* The prims world_build marks clear (texture_clear: crossed unshaded where rays do not bend):
 * a container's rgbt 1 and a white rgbf 1; not what filters, reflects, shades, glows, fades or
 * varies. And the shortcut changes nothing: a lit medium in a clear sphere renders the same
 * bytes as in one whose pigment is a checker of two clear colours (a pattern, so shaded the
 * long way; it draws no numbers), paths and shadow rays crossing it. */
static void clear_surfaces_are_crossed_unshaded(void **state)
{
    (void)state;
    const struct {
        const char *texture;
        bool clear;
    } cases[] = {
        {"pigment { rgbt 1 }", true},
        {"pigment { rgbf 1 }", true},
        {"pigment { rgbt 0.9 }", false},
        {"pigment { rgbf <1, 0.5, 1, 1> }", false},
        {"pigment { rgbt 1 } finish { reflection 0.2 }", false},
        {"pigment { rgbt 1 } finish { phong 1 }", false},
        {"pigment { rgbt 1 } finish { emission 1 }", false},
        {"pigment { checker rgbt 1, rgbt 1 }", false},
        {"pigment { rgbt 1 } interior { fade_distance 1 fade_power 2 }", false},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        char text[512];
        snprintf(text, sizeof text, "camera { location <0, 0, -4> }\nsphere { 0, 1 %s hollow }\n",
                 cases[i].texture);
        Scene *s = parse_ok(text);
        World *w = world_build(s, 32, 64);
        assert_non_null(w);
        assert_int_equal(w->n_prims, 1);
        if (w->prims[0].clear != cases[i].clear)
            fail_msg("%s: clear %d, expected %d", cases[i].texture, w->prims[0].clear,
                     cases[i].clear);
        world_free(w);
        scene_free(s);
    }
    const char *fmt = "camera { location <0, 0, -4> look_at 0 angle 40 }\nbackground { rgb 0.2 }\n"
                      "light_source { <2, 3, -3>, 1 }\n"
                      "sphere { 0, 1 pigment { %s } hollow interior { media {\n"
                      "  scattering { 5, 0.8 eccentricity 0.5 } density { spherical } } } }\n";
    char plain[512], patterned[512];
    snprintf(plain, sizeof plain, fmt, "rgbt 1");
    snprintf(patterned, sizeof patterned, fmt, "checker rgbt 1, rgbt 1");
    Frame a = render_text(plain, 16, 12, 16, INTEGRATOR_MIS, 2, 44);
    Frame b = render_text(patterned, 16, 12, 16, INTEGRATOR_MIS, 2, 44);
    assert_true(a.stats.real_collisions > 0);
    assert_memory_equal(a.rgb, b.rgb, sizeof(float) * 16 * 12 * 3);
    assert_memory_equal(a.var, b.var, sizeof(float) * 16 * 12 * 3);
    frame_free(&a), frame_free(&b);
}

/* A scattering medium, an emissive sphere and a point light: every technique estimates the
 * same image, so the quadrant means agree (24 comparisons). */
static void estimators_agree(void **state)
{
    (void)state;
    const char *scene =
        "camera { location <0, 0, -4> look_at 0 angle 50 }\n"
        "light_source { <2, 3, -2>, rgb <0.3, 0.25, 0.2> }\n"
        "sphere { <-1.6, 1.2, 0.5>, 0.4 pigment { rgb 1 } finish { emission <4, 3, 2> diffuse 0 } "
        "}\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 5, <0.8, 1.2, 1.6> eccentricity 0.4 } absorption <0.3, 0.2, 0.1>\n"
        "  density { spherical density_map { [0 rgb 0.2] [1 rgb 1] } } } } }\n"
        "plane { y, -1 pigment { rgb 0.5 } }\n";
    Frame f[3];
    for (int i = 0; i < 3; i++)
        f[i] = render_text(scene, 24, 24, 1024, (Integrator)i, 2, 100 + (uint64_t)i);
    for (int q = 0; q < 4; q++) {
        int x0 = (q % 2) * 12, y0 = (q / 2) * 12;
        for (int k = 0; k < 3; k++) {
            Mean m = region_est(&f[INTEGRATOR_MIS], x0, y0, x0 + 12, y0 + 12, k);
            for (int i = INTEGRATOR_UNI; i <= INTEGRATOR_NEE; i++) {
                expect_agree(region_est(&f[i], x0, y0, x0 + 12, y0 + 12, k), m, 24, 0,
                             "quadrant %d channel %d: %s against mis", q, k,
                             integrator_name((Integrator)i));
            }
        }
    }
    for (int i = 0; i < 3; i++)
        frame_free(&f[i]);
}

static void same_seed_same_image_for_any_thread_count(void **state)
{
    (void)state;
    const char *scene = "camera { location <0, 0, -4> look_at 0 }\nbackground { rgb 0.3 }\n"
                        "light_source { <1, 4, -3>, 1 }\n"
                        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
                        "  scattering { 1, 1 } density { spherical } } } }\n";
    guide_everywhere = true; /* guided wherever the guide has a fit: its training is threaded */
    Frame a = render_text(scene, 20, 13, 8, INTEGRATOR_MIS, 1, 7);
    Frame b = render_text(scene, 20, 13, 8, INTEGRATOR_MIS, 2, 7);
    Frame c = render_text(scene, 20, 13, 8, INTEGRATOR_MIS, 2, 8);
    guide_everywhere = false;
    assert_true(a.stats.guided_vertices > 0);
    assert_memory_equal(a.rgb, b.rgb, sizeof(float) * 20 * 13 * 3);
    assert_memory_equal(a.var, b.var, sizeof(float) * 20 * 13 * 3);
    assert_true(memcmp(a.rgb, c.rgb, sizeof(float) * 20 * 13 * 3) != 0);
    frame_free(&a), frame_free(&b), frame_free(&c);
}

/* fog { distance D color C } is an atmosphere absorbing 1/D and emitting C/D: in front of an
 * emitting wall at distance 3 it gives wall * T + C * (1 - T), T = exp(-3 / D). The tracked
 * twin is that atmosphere written out as a media statement with a majorant of its own. */
static void fog_is_an_absorbing_emitting_atmosphere(void **state)
{
    (void)state;
    const char *fog[2] = {"fog { distance 2 color rgb <1, 0.5, 0> }\n",
                          "media { absorption 0.5 emission <0.5, 0.25, 0> majorant 1 }\n"};
    Frame f[2];
    for (int t = 0; t < 2; t++) {
        char text[1024];
        snprintf(text, sizeof text,
                 SLAB_CAMERA "%splane { z, 3 pigment { rgb 1 } hollow\n"
                             "  finish { ambient 0 diffuse 0 emission <0, 0.5, 1> } }\n",
                 fog[t]);
        f[t] = render_text(text, t ? 64 : 32, t ? 64 : 32, t ? 512 : 4, INTEGRATOR_MIS, 2,
                           3 + (uint64_t)t);
        assert_true(t ? f[t].stats.null_collisions > 0 : f[t].stats.null_collisions == 0);
    }
    const double wall[3] = {0, 0.5, 1}, colour[3] = {1, 0.5, 0}, T = exp(-1.5);
    double want[3];
    for (int k = 0; k < 3; k++)
        want[k] = wall[k] * T + colour[k] * (1 - T);
    closed_and_tracked_match(f, want);
}

/* POV-Ray's no_shadow, no_image and no_reflection, exactly: a box that is both no_image and
 * no_shadow leaves the image of a lit floor bit for bit as it is without the box (it draws
 * no random number and stops no ray); no_image alone still shades the floor (its shadow
 * darkens the floor's middle); a no_image black sphere in front of a white background is
 * not seen (every pixel 1) but a no_reflection one is. */
static void objects_hidden_from_some_rays(void **state)
{
    (void)state;
    const char *floor_scene = "camera { location <0, 3, -3> look_at 0 angle 50 }\n"
                              "light_source { <0, 4, 0> rgb 4 }\n"
                              "plane { y, 0 pigment { rgb 0.8 } }\n";
    char text[1024];
    Frame bare = render_text(floor_scene, 16, 16, 4, INTEGRATOR_MIS, 2, 40);
    snprintf(text, sizeof text, "%sbox { <-0.5, 1, -0.5>, <0.5, 1.2, 0.5> no_image no_shadow }\n",
             floor_scene);
    Frame hidden = render_text(text, 16, 16, 4, INTEGRATOR_MIS, 2, 40);
    snprintf(text, sizeof text, "%sbox { <-0.5, 1, -0.5>, <0.5, 1.2, 0.5> no_image }\n",
             floor_scene);
    Frame shadowing = render_text(text, 16, 16, 4, INTEGRATOR_MIS, 2, 40);
    assert_memory_equal(bare.rgb, hidden.rgb, 16 * 16 * 3 * sizeof(float));
    Mean lit = region_est(&bare, 6, 6, 10, 10, 1), dark = region_est(&shadowing, 6, 6, 10, 10, 1);
    assert_true(dark.value < 0.5 * lit.value); /* the box's shadow on the middle of the floor */
    frame_free(&bare);
    frame_free(&hidden);
    frame_free(&shadowing);
    const char *sky = "camera { location <0, 0, -3> look_at 0 angle 40 }\n"
                      "background { rgb 1 }\n";
    snprintf(text, sizeof text, "%ssphere { 0, 1 pigment { rgb 0 } no_image }\n", sky);
    Frame unseen = render_text(text, 8, 8, 2, INTEGRATOR_MIS, 2, 41);
    for (int i = 0; i < 8 * 8 * 3; i++)
        assert_true(fabs(unseen.rgb[i] - 1) < 1e-6);
    snprintf(text, sizeof text, "%ssphere { 0, 1 pigment { rgb 0 } no_reflection }\n", sky);
    Frame seen = render_text(text, 8, 8, 2, INTEGRATOR_MIS, 2, 41);
    assert_true(seen.rgb[(4 * 8 + 4) * 3] < 1e-6); /* the middle pixel: the black sphere */
    frame_free(&unseen);
    frame_free(&seen);
}

/* POV-Ray's double_illuminate: a disc lit by a point light from behind shows, from the front,
 * what it shows lit from the mirror-image point in front (|cos|, the same distance), to
 * rounding: direct light only (one vertex), the same seed, so the same pixel samples; and
 * without it the disc stays black (no ambient, no background). */
static void double_illuminate_lights_the_back(void **state)
{
    (void)state;
    const char *fmt = "camera { location <0, 0, -3> look_at 0 angle 40 }\n"
                      "light_source { <0.5, 0.8, %g> rgb 2 }\n"
                      "disc { 0, z, 1 pigment { rgb 0.8 } finish { ambient 0 } %s }\n";
    char text[512];
    int saved = max_depth;
    max_depth = 1;
    snprintf(text, sizeof text, fmt, -2.0, "");
    Frame front = render_text(text, 16, 16, 4, INTEGRATOR_MIS, 2, 42);
    snprintf(text, sizeof text, fmt, 2.0, "double_illuminate");
    Frame back = render_text(text, 16, 16, 4, INTEGRATOR_MIS, 2, 42);
    snprintf(text, sizeof text, fmt, 2.0, "");
    Frame dark = render_text(text, 16, 16, 4, INTEGRATOR_MIS, 2, 42);
    max_depth = saved;
    double lit = 0;
    for (int i = 0; i < 16 * 16 * 3; i++) {
        assert_true(fabs(front.rgb[i] - back.rgb[i]) <= 1e-5 * (1 + front.rgb[i]));
        assert_true(dark.rgb[i] == 0);
        lit += front.rgb[i];
    }
    assert_true(lit > 1); /* the disc is lit at all */
    frame_free(&front);
    frame_free(&back);
    frame_free(&dark);
}

/* A small object far from the origin is not stepped over: a medium sphere of radius 5e-5 at
 * x = 1000, where the hit point's rounding allows an offset of 1e-4 (more than its radius);
 * the offset is held to a thousandth of the object. Through its middle the transmittance is
 * exp(-20000 * 1e-4) = exp(-2) = 0.135; the centre pixel's footprint holds shorter chords, so
 * between 0.1 and 0.2 (stepped over, it was 1). */
static void small_object_far_out_is_not_stepped_over(void **state)
{
    (void)state;
    Frame f = render_text("camera { location <1000, 0, -0.0002> look_at <1000, 0, 0> angle 20 }\n"
                          "background { rgb 1 }\n"
                          "sphere { <1000, 0, 0>, 0.00005 pigment { rgbt 1 } hollow\n"
                          "  interior { media { absorption 20000 } } }\n",
                          8, 8, 4, INTEGRATOR_MIS, 2, 43);
    double centre = f.rgb[(4 * 8 + 4) * 3];
    assert_true(centre > 0.1 && centre < 0.2);
    frame_free(&f);
}

/* A camera inside an absorbing sphere of radius 1 sees exp(-sigma) in every direction: the
 * medium the camera starts in is found without any ray having entered it. */
static void camera_inside_a_medium(void **state)
{
    (void)state;
    Frame f = render_text("camera { location <0.2, 0, 0> look_at <1, 0.3, 1> angle 90 }\n"
                          "background { rgb 1 }\n"
                          "sphere { 0, 1 pigment { rgbt 1 } hollow\n"
                          "  interior { media { absorption <0.2, 0.7, 1.5> } } }\n",
                          32, 32, 64, INTEGRATOR_MIS, 2, 4);
    /* the distance to the sphere differs per pixel: compare each pixel with its own ray */
    Scene *s = parse_ok("camera { location <0.2, 0, 0> look_at <1, 0.3, 1> angle 90 }\n");
    const double sigma[3] = {0.2, 0.7, 1.5};
    double worst = 0;
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            double x0 = (x + 0.5) / 32 - 0.5, y0 = 0.5 - (y + 0.5) / 32;
            const Camera *c = &s->camera;
            Vec3 d = v3_normalize(
                v3_add(c->direction, v3_add(v3_scale(c->right, x0), v3_scale(c->up, y0))));
            double b = v3_dot(c->location, d), cc = v3_dot(c->location, c->location) - 1;
            double t = -b + sqrt(b * b - cc);
            for (int k = 0; k < 3; k++) {
                double want = exp(-sigma[k] * t), got = f.rgb[(y * 32 + x) * 3 + k];
                double se = sqrt(f.var[(y * 32 + x) * 3 + k]);
                /* the pixel footprint spreads t a little: allow z se plus 2 % of it (one
                 * comparison per pixel and channel) */
                worst = fmax(worst, fabs(got - want) / (family_z(3 * 32 * 32) * se + 0.02 * want));
            }
        }
    scene_free(s);
    assert_true(worst < 1);
    double m = frame_est(&f, 2).value;
    assert_true(m > 0.2 && m < 0.3); /* blue: exp(-1.5 t), t between 0.8 and 1.2 */
    frame_free(&f);
}

/* With POV-Ray's lights only and one scattering vertex, `single` and `mis` cover the same
 * transport, so they estimate the same image. */
/* Single's flight does not choose between scattering and passing on: in homogeneous media it
 * does both (the split); in tracked media lit only by lights the equiangular technique aims at,
 * the equiangular vertices alone scatter and the flight passes on by ratio tracking. mis limited
 * to one vertex chooses. A chromatic medium, homogeneous and then heterogeneous, in front of a
 * floor lit by a point light, so that both branches carry light (no background: mis would light
 * the medium with it, single does not): quadrant means agree (24 comparisons), and the split
 * the less noisy. */
static void split_flight_matches_mis_at_depth_one(void **state)
{
    (void)state;
    const char *scene =
        "camera { location <0, 0.5, -4> look_at 0 angle 45 }\n"
        "light_source { <2, 3, -2>, rgb <0.4, 0.3, 0.2> }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 5, <0.5, 1, 2> eccentricity 0.5 } absorption <0.3, 0.2, 0.1> %s } } }\n"
        "plane { y, -1 pigment { rgb 0.7 } }\n";
    const char *density[2] = {"", "density { function { 0.6 + 0.4 * sin(4 * x) * sin(3 * y) } }"};
    for (int m = 0; m < 2; m++) {
        char text[1024];
        snprintf(text, sizeof text, scene, density[m]);
        max_depth = 1;
        no_equiangular = m == 0; /* the split alone */
        Frame a = render_text(text, 16, 16, 512, INTEGRATOR_MIS, 2, 23);
        Frame b = render_text(text, 16, 16, 512, INTEGRATOR_SINGLE, 2, 24);
        no_equiangular = false;
        max_depth = 1000;
        print_message("# medium %d rel_stderr: mis at depth 1 %.4f, single %.4f\n", m,
                      a.stats.rel_stderr, b.stats.rel_stderr);
        quadrants_agree(&a, "mis at depth 1", &b, "single", 24);
        assert_true(b.stats.rel_stderr < a.stats.rel_stderr);
        frame_free(&a), frame_free(&b);
    }
}

static void single_scattering_matches_mis_at_depth_one(void **state)
{
    (void)state;
    const char *scene =
        "camera { location <0, 0, -4> look_at 0 angle 45 }\n"
        "light_source { <2, 3, -2>, rgb <0.4, 0.3, 0.2> }\n"
        "light_source { <-3, 1, 0>, rgb 0.2 spotlight point_at 0 radius 10 falloff 20 }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 5, <1, 1.5, 2> eccentricity 0.5 } absorption 0.2\n"
        "  density { spherical } } } }\n";
    max_depth = 1;
    Frame a = render_text(scene, 16, 16, 512, INTEGRATOR_MIS, 2, 21);
    Frame b = render_text(scene, 16, 16, 512, INTEGRATOR_SINGLE, 2, 22);
    max_depth = 1000;
    for (int k = 0; k < 3; k++) {
        assert_true(frame_est(&a, k).value > 0.01);
        expect_agree(frame_est(&b, k), frame_est(&a, k), 3, 0, "channel %d: single against mis", k);
    }
    frame_free(&a), frame_free(&b);
}

/* A majorant grid only changes where tentative collisions fall, never the mean: the same
 * heterogeneous chromatic cloud with one constant majorant and with the grid agrees per
 * quadrant (12 comparisons), with fewer density lookups and no violation (render_text asserts
 * none). */
static void grid_and_constant_majorants_agree(void **state)
{
    (void)state;
    const char *scene =
        "camera { location <0, 0, -3.5> look_at 0 angle 40 }\n"
        "background { rgb 0.5 }\n"
        "light_source { <2, 3, -2>, rgb <0.3, 0.25, 0.2> }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 5, <1, 2, 3> eccentricity 0.3 } absorption <0.5, 0.2, 0.1>\n"
        "  density { function { max(0, 1 - (x*x + y*y + z*z)) *\n"
        "                       (0.6 + 0.4 * sin(5*x) * sin(5*y) * sin(5*z)) } } } } }\n";
    constant_majorant = true;
    Frame a = render_text(scene, 24, 24, 256, INTEGRATOR_MIS, 2, 31);
    constant_majorant = false;
    Frame b = render_text(scene, 24, 24, 256, INTEGRATOR_MIS, 2, 32);
    for (int q = 0; q < 4; q++) {
        int x0 = (q % 2) * 12, y0 = (q / 2) * 12;
        for (int k = 0; k < 3; k++) {
            expect_agree(region_est(&b, x0, y0, x0 + 12, y0 + 12, k),
                         region_est(&a, x0, y0, x0 + 12, y0 + 12, k), 12, 0,
                         "quadrant %d channel %d: grid against constant", q, k);
        }
    }
    /* per path, the grid needs clearly fewer lookups than the constant bound */
    assert_true(1.5 * b.stats.density_lookups < a.stats.density_lookups);
    frame_free(&a), frame_free(&b);
}

/* Absorption-only heterogeneous media against the optical depth integrated numerically
 * along the same rays: a camera of tiny angle looks along one ray per render, and the image's
 * transmittance is exp(-integral of sigma_a * density) within z standard errors (18
 * comparisons) plus 1e-5 (Simpson's rule and the 1e-6 spread of the rays). At 512 spp the
 * standard errors are near 0.06 %, so a bias of 0.5 % shows (asserted). */
static double density_spherical(Vec3 p)
{
    double r = v3_length(p);
    return r <= 1 ? 1 - r : 0;
}
static double density_sine(Vec3 p)
{
    double v = 0.5 + 0.4 * sin(3 * p.x) * sin(2 * p.y + 1) * sin(4 * p.z);
    return v; /* stays inside [0, 1]: POV-Ray's wrap leaves it alone */
}

static void heterogeneous_absorption_matches_integrated_optical_depth(void **state)
{
    (void)state;
    const char *density[2] = {"spherical",
                              "function { 0.5 + 0.4 * sin(3*x) * sin(2*y + 1) * sin(4*z) }"};
    double (*f[2])(Vec3) = {density_spherical, density_sine};
    const double sigma[3] = {0.3, 0.5, 0.8};
    const Vec3 targets[3] = {{0, 0, 0}, {0.4, -0.3, 0.2}, {-0.5, 0.2, -0.1}};
    for (int d = 0; d < 2; d++)
        for (int r = 0; r < 3; r++) {
            char text[1024];
            Vec3 from = v3(0.3, 0.2, -3);
            snprintf(text, sizeof text,
                     "camera { location <%g, %g, %g> look_at <%g, %g, %g> angle 0.01 }\n"
                     "background { rgb 1 }\n"
                     "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
                     "  absorption <0.3, 0.5, 0.8> density { %s } } } }\n",
                     from.x, from.y, from.z, targets[r].x, targets[r].y, targets[r].z, density[d]);
            /* 16 x 16 pixels inside 0.01 degrees see the same ray to 1e-6 */
            Frame fr = render_text(text, 16, 16, 512, INTEGRATOR_MIS, 2, 40 + (uint64_t)r);
            /* the optical depth along the ray through the pixel centre, Simpson's rule */
            Vec3 dir = v3_normalize(v3_sub(targets[r], from));
            double b = v3_dot(from, dir), c = v3_dot(from, from) - 1, disc = b * b - c;
            double t0 = -b - sqrt(disc), t1 = -b + sqrt(disc), tau = 0;
            int n = 20000;
            for (int i = 0; i <= n; i++) {
                double t = t0 + (t1 - t0) * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
                tau += w * f[d](v3_add(from, v3_scale(dir, t)));
            }
            tau *= (t1 - t0) / (3.0 * n);
            for (int k = 0; k < 3; k++) {
                Mean got = frame_est(&fr, k);
                double se = got.se, want = exp(-sigma[k] * tau);
                expect_mean(got, want, 18, 1e-5 * want, "%s, ray %d, channel %d", density[d], r, k);
                assert_true(family_z(18) * se < 0.005 * want);
            }
            frame_free(&fr);
        }
}

/* A chromatic heterogeneous cloud lit by a point light and the background: uni, nee and mis
 * agree per quadrant (24 comparisons), also where the density is zero. */
static void estimators_agree_on_a_heterogeneous_chromatic_cloud(void **state)
{
    (void)state;
    const char *scene =
        "camera { location <0, 0, -3.5> look_at 0 angle 40 }\n"
        "background { rgb <0.2, 0.3, 0.5> }\n"
        "light_source { <-2, 3, -2>, rgb <0.4, 0.3, 0.2> }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 5, <4, 1, 0.3> eccentricity 0.6 } absorption <0, 0.5, 1>\n"
        "  density { function { select(x, 0, max(0, 1 - (x*x + y*y + z*z))) } } } } }\n";
    Frame f[3];
    for (int i = 0; i < 3; i++)
        f[i] = render_text(scene, 24, 24, 512, (Integrator)i, 2, 200 + (uint64_t)i);
    for (int q = 0; q < 4; q++) {
        int x0 = (q % 2) * 12, y0 = (q / 2) * 12;
        for (int k = 0; k < 3; k++) {
            Mean m = region_est(&f[0], x0, y0, x0 + 12, y0 + 12, k);
            for (int i = 1; i < 3; i++) {
                expect_agree(region_est(&f[i], x0, y0, x0 + 12, y0 + 12, k), m, 24, 0,
                             "quadrant %d channel %d: %s against mis", q, k,
                             integrator_name((Integrator)i));
            }
        }
    }
    for (int i = 0; i < 3; i++)
        frame_free(&f[i]);
}

/* A density that is zero everywhere is no medium at all: the background comes through. */
static void zero_density_everywhere(void **state)
{
    (void)state;
    Frame f =
        render_text("camera { location <0, 0, -3> look_at 0 }\nbackground { rgb <0.2, 0.4, 0.6> }\n"
                    "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
                    "  scattering { 1, 2 } absorption 1 density { function { 0 } } } } }\n",
                    8, 8, 4, INTEGRATOR_MIS, 1, 5);
    for (int i = 0; i < 64; i++) {
        assert_close(f.rgb[i * 3 + 0], 0.2f);
        assert_close(f.rgb[i * 3 + 2], 0.6f);
    }
    frame_free(&f);
}

/* A white furnace through tracked media, where the MIS of hitting the background against
 * sampling it rests on the null-vertex pdfs of delta tracking and of (residual) ratio tracking:
 * a chromatic density whose grid cells have high controls, and a homogeneous medium that names
 * its majorant. Within z standard errors of 1 per channel (18 comparisons); mis with 2048 spp
 * (0.04 %), where a tracker using the majorant instead of the residual rate shows a 0.5 %
 * deficit. */
static void white_furnace_tracked_media(void **state)
{
    (void)state;
    const char *media[2] = {
        "scattering { 1, <2, 4, 8> } density { function { 0.7 + 0.3 * sin(6 * x) * sin(6 * y) } }",
        "scattering { 1, <1, 2, 4> } majorant 6"};
    for (int m = 0; m < 2; m++)
        for (int integ = INTEGRATOR_MIS; integ <= INTEGRATOR_NEE; integ++) {
            char text[1024];
            snprintf(text, sizeof text,
                     "camera { location <0, 0, -4> look_at 0 angle 40 }\nbackground { rgb 1 }\n"
                     "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { %s } } }\n",
                     media[m]);
            int spp = integ == INTEGRATOR_MIS && m == 0 ? 2048 : 256;
            Frame f = render_text(text, 24, 24, spp, (Integrator)integ, 2, 40 + (uint64_t)integ);
            assert_true(f.stats.null_collisions > 0);
            for (int k = 0; k < 3; k++) {
                expect_mean(frame_est(&f, k), 1, 18, 0, "medium %d %s channel %d", m,
                            integrator_name((Integrator)integ), k);
            }
            frame_free(&f);
        }
}

/* Review found these biases; each case is a furnace or an agreement that caught one. */
static void white_furnace_other_phase_functions(void **state)
{
    (void)state;
    furnace("scattering { 2, <1, 2, 3> }", 18); /* Mie hazy */
    furnace("scattering { 4, 1.5 }", 18);       /* Rayleigh */
}

static void white_furnace_partly_transparent_surface(void **state)
{
    (void)state;
    /* NEE at a surface chosen with probability 1 - (filter + transmit) */
    furnace_scene("camera { location <0, 0, -4> look_at 0 angle 40 }\nbackground { rgb 1 }\n"
                  "sphere { 0, 1 pigment { rgbt <1, 1, 1, 0.5> } finish { diffuse 1 ambient 0 } }\n"
                  "sphere { <0.3, 0.2, -0.2>, 0.4 pigment { rgbf <1, 1, 1, 0.3> } finish { diffuse "
                  "1 ambient 0 "
                  "} }\n",
                  9);
}

/* A sky_sphere is an environment light sampled by its brightness: a white Lambertian plane
 * under the sky gradient y (radiance d.y above the horizon) receives irradiance
 * int cos^2 dw = 2 pi / 3 and returns 2/3, by every estimator (the uniform part of the sky's
 * sampling mixture and the lobe's samples below the horizon, where it wraps to 1 + d.y, must
 * not bias it; the plane hides that half). Also with a mirror between: pure specular paths
 * see the sky too. */
static void sky_sphere_lights_a_diffuse_plane(void **state)
{
    (void)state;
    const char *scene = "camera { location <0, 1, 0> look_at <0, 0, 0.01> angle 30 }\n"
                        "sky_sphere { pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } } }\n"
                        "plane { y, 0 pigment { rgb 1 } finish { diffuse 1 ambient 0 } }\n";
    for (int integ = INTEGRATOR_MIS; integ <= INTEGRATOR_NEE; integ++) {
        Frame f = render_text(scene, 16, 16, 256, (Integrator)integ, 2, 70 + (uint64_t)integ);
        for (int k = 0; k < 3; k++)
            expect_mean(frame_est(&f, k), 2.0 / 3.0, 9, 0, "%s, channel %d",
                        integrator_name((Integrator)integ), k);
        frame_free(&f);
    }
}

/* Far from the origin, a shadow ray that crosses container walls must still stop before the
 * light it aims at (the origin offsets once made it overshoot and hit the light itself). */
static void shadow_rays_end_before_their_light(void **state)
{
    (void)state;
    const char *scene =
        "camera { location <0, 0, -4> look_at 0 angle 50 translate <30, 0, 0> }\n"
        "box { -1, 1 pigment { rgbt 1 } hollow interior { media { scattering { 1, 0.5 } } }\n"
        "  translate <30, 0, 0> }\n"
        "sphere { <0.5, 1.5, 0>, 0.3 pigment { rgbt 0.9 } finish { emission 0.01 } translate <30, "
        "0, 0> }\n"
        "sphere { <0.5, 2.2, 0>, 0.2 pigment { rgb 1 } finish { emission 30 } translate <30, 0, 0> "
        "}\n";
    Frame f[3];
    for (int i = 0; i < 3; i++)
        f[i] = render_text(scene, 16, 16, 256, (Integrator)i, 2, 300 + (uint64_t)i);
    for (int k = 0; k < 3; k++) {
        Mean m = frame_est(&f[0], k);
        assert_true(m.value > 0.001);
        for (int i = 1; i < 3; i++)
            expect_agree(frame_est(&f[i], k), m, 6, 0, "channel %d: %s against mis", k,
                         integrator_name((Integrator)i));
    }
    for (int i = 0; i < 3; i++)
        frame_free(&f[i]);
}

/* POV-Ray's `extinction` scales only what scattering takes out of a ray: seen straight
 * through a slab (single: no scattered light comes back), the background is attenuated by
 * exp(-(sigma_a + extinction * sigma_s) d), also for extinction 0 and 0.5 (in closed form: no
 * noise); and the single scattering of a lit box is POV-Ray's, also at extinction 0 (it was
 * once sampled at a zero rate). POV-Ray 3.7.0.10's image means at 32x24, recorded with
 *     nullray --to-pov ext.nsc -W 32 -H 24 -o ext.pov      (the second scene below)
 *     povray +Iext.pov +Oext.exr +FE +W32 +H24 -A -D -V    (method 2, 100 intervals x 8)
 *     nullray compare ext.exr ext.exr                       (mean_a)
 * are 0.0819266, 0.1245071 and 0.1965236 for extinction 1, 0.5 and 0 (nullray single at 256 spp
 * agrees within 0.03 %); tests/povray/extinction_*.nsc repeat the comparison live. Within 1 %
 * (POV-Ray's quadrature) plus z standard errors: a 2 % error in any of them fails. */
static void extinction_factor(void **state)
{
    (void)state;
    const double ext[3] = {1, 0.5, 0}, povray[3] = {0.0819266, 0.1245071, 0.1965236};
    for (int i = 0; i < 3; i++) {
        char text[1024];
        snprintf(text, sizeof text,
                 SLAB_CAMERA
                 "background { rgb 1 }\n"
                 "box { <-10, -10, 1>, <10, 10, 2> pigment { rgbt 1 } hollow\n"
                 "  interior { media { absorption 0.2 scattering { 1, 0.8 extinction %g } } } }\n",
                 ext[i]);
        Frame f = render_text(text, 16, 16, 4, INTEGRATOR_SINGLE, 2, 50 + (uint64_t)i);
        Mean through = frame_est(&f, 0);
        double want = exp(-(0.2 + ext[i] * 0.8));
        expect_mean(through, want, 6, FOOTPRINT * want, "extinction %g: transmittance", ext[i]);
        assert_true(through.se < 1e-6 * want); /* a closed form: no noise */
        frame_free(&f);
        snprintf(text, sizeof text,
                 "camera { location <0, 0, -4> look_at 0 angle 40 }\n"
                 "light_source { <0, 3, 0>, rgb 0.3 }\n"
                 "box { -1, 1 pigment { rgbt 1 } hollow interior { media {\n"
                 "  scattering { 1, 0.5 extinction %g } } } }\n",
                 ext[i]);
        f = render_text(text, 32, 24, 64, INTEGRATOR_SINGLE, 2, 60 + (uint64_t)i);
        expect_mean(frame_est(&f, 0), povray[i], 6, 0.01 * povray[i], "extinction %g: lit box",
                    ext[i]);
        frame_free(&f);
    }
}

/* A density that is a constant function renders as the homogeneous medium it equals. */
static void constant_function_density_is_homogeneous(void **state)
{
    (void)state;
    const char *fmt =
        "camera { location <0, 0, -3.5> look_at 0 angle 40 }\nbackground { rgb 0.4 }\n"
        "light_source { <2, 3, -2>, rgb 0.3 }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 1, <1, 1.5, 2> } absorption 0.3 %s } } }\n";
    char a_text[1024], b_text[1024];
    snprintf(a_text, sizeof a_text, fmt, "density { function { 0.7 } }");
    snprintf(b_text, sizeof b_text, fmt, "density { rgb 0.7 }");
    Frame a = render_text(a_text, 20, 20, 256, INTEGRATOR_MIS, 2, 71);
    Frame b = render_text(b_text, 20, 20, 256, INTEGRATOR_MIS, 2, 72);
    for (int k = 0; k < 3; k++) {
        expect_agree(frame_est(&a, k), frame_est(&b, k), 3, 0, "channel %d", k);
    }
    frame_free(&a), frame_free(&b);
}

/* POV-Ray's spiral.df3 (50 x 50 x 5, 8 bits) read by hand here and sampled as POV-Ray does
 * (voxel i at i / n, trilinear, the upper neighbour wrapping): the absorption through it
 * along a few rays matches exp(-integral) within z standard errors (9 comparisons) plus 1e-5
 * (the midpoint rule and the rays' spread), a bias of 0.5 % seen (asserted). */
static unsigned char spiral[12506];
static double spiral_density(Vec3 p)
{
    int n[3] = {50, 50, 5};
    double q[3] = {p.x, p.y, p.z};
    for (int i = 0; i < 3; i++)
        if (!(q[i] >= 0 && q[i] < 1))
            return 0;
    int i0[3], i1[3];
    double f[3];
    for (int t = 0; t < 3; t++) {
        double g = q[t] * n[t];
        i0[t] = (int)g;
        f[t] = g - i0[t];
        i1[t] = (i0[t] + 1) % n[t];
    }
    double v = 0;
    for (int c = 0; c < 8; c++) {
        int ix = c & 1 ? i1[0] : i0[0], iy = c & 2 ? i1[1] : i0[1], iz = c & 4 ? i1[2] : i0[2];
        double w =
            (c & 1 ? f[0] : 1 - f[0]) * (c & 2 ? f[1] : 1 - f[1]) * (c & 4 ? f[2] : 1 - f[2]);
        v += w * spiral[6 + (iz * 50 + iy) * 50 + ix] / 255.0;
    }
    return v;
}

static void df3_absorption_matches_integrated_optical_depth(void **state)
{
    (void)state;
    char spiral_path[4096];
    FILE *file = fopen(pov_include_file(spiral_path, sizeof spiral_path, "spiral.df3"), "rb");
    if (!file)
        skip(); /* povray-includes is not installed */
    size_t got = fread(spiral, 1, sizeof spiral, file);
    fclose(file);
    assert_int_equal(got, sizeof spiral);
    /* rays through the slab, slanted so they cross voxels in x and z */
    const Vec3 from[3] = {{0.45, 0.55, -1}, {0.3, 0.62, -1}, {0.6, 0.4, -1}};
    const Vec3 to[3] = {{0.5, 0.5, 1}, {0.38, 0.55, 1}, {0.52, 0.48, 1}};
    for (int r = 0; r < 3; r++) {
        char text[sizeof spiral_path + 1024];
        snprintf(
            text, sizeof text,
            "camera { location <%g, %g, %g> look_at <%g, %g, %g> angle 0.01 }\n"
            "background { rgb 1 }\n"
            "box { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
            "  absorption <0.5, 1, 2> density { density_file df3 \"%s\" interpolate 1 } } } }\n",
            from[r].x, from[r].y, from[r].z, to[r].x, to[r].y, to[r].z, spiral_path);
        Frame fr = render_text(text, 16, 16, 4000, INTEGRATOR_MIS, 2, 80 + (uint64_t)r);
        Vec3 d = v3_normalize(v3_sub(to[r], from[r]));
        double t0 = (0 - from[r].z) / d.z, t1 = (1 - from[r].z) / d.z, tau = 0;
        int n = 40000; /* the trilinear density has kinks: many small steps */
        for (int i = 0; i < n; i++) {
            double t = t0 + (t1 - t0) * (i + 0.5) / n;
            tau += spiral_density(v3_add(from[r], v3_scale(d, t)));
        }
        tau *= (t1 - t0) / n;
        const double sigma[3] = {0.5, 1, 2};
        for (int k = 0; k < 3; k++) {
            Mean got_k = frame_est(&fr, k);
            double se = got_k.se, want = exp(-sigma[k] * tau);
            expect_mean(got_k, want, 9, 1e-5 * want, "ray %d channel %d (tau %.4f)", r, k, tau);
            print_message("# ray %d channel %d: se %.3g of %.4g\n", r, k, se, want);
            assert_true(family_z(9) * se < 0.005 * want);
        }
        frame_free(&fr);
    }
}

/* The relative error of the whole image measured against a converged reference: the root mean
 * square difference over the reference's mean, with the reference's own variance taken out. */
static double measured_relative_error(const Frame *a, const Frame *ref)
{
    size_t n = (size_t)a->w * a->h * 3;
    double sq = 0, total = 0;
    for (size_t i = 0; i < n; i++) {
        double d = a->rgb[i] - ref->rgb[i];
        sq += d * d;
        total += ref->rgb[i];
    }
    double mse = sq / n - ref->stats.mean_variance;
    return sqrt(fmax(mse, 0.0)) / (total / n);
}

/* rel_stderr comes from each pixel's own sample variance; it must predict the error measured
 * against a reference with 32 times the samples (its own variance taken out) within a factor of
 * 1.25 (1.56 in variance), for a fixed sample count and for --target-error, which must stop near
 * its target. The measured error is itself an estimate, from 2304 pixel channels: over 40 seeds
 * the log of the ratio had mean 0.00 and standard deviation 0.05 (0.10 at 16 x 12, too wide
 * for 1.25), so 1.25 is 4.4 of those deviations away, and an estimate off by 1.25 fails, where
 * the bound of 1.5 let a 2.25x error in variance pass. */
static void relative_stderr_predicts_the_measured_error(void **state)
{
    (void)state;
    const char *scene = "camera { location <0, 0, -3.5> look_at 0 angle 40 }\n"
                        "background { rgb <0.1, 0.15, 0.25> }\n"
                        "light_source { <-2, 3, -2>, rgb <0.4, 0.3, 0.2> }\n"
                        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
                        "  scattering { 5, <3, 1.5, 0.5> eccentricity 0.5 } absorption 0.2\n"
                        "  density { function { max(0, 1 - (x*x + y*y + z*z)) } } } } }\n";
    Frame ref = render_text(scene, 32, 24, 2048, INTEGRATOR_MIS, 2, 7001);
    Frame a = render_text(scene, 32, 24, 64, INTEGRATOR_MIS, 2, 7002);
    double measured = measured_relative_error(&a, &ref);
    print_message("# 64 spp: rel_stderr %.4f, measured %.4f\n", a.stats.rel_stderr, measured);
    assert_true(a.stats.rel_stderr > 0);
    assert_true(measured / a.stats.rel_stderr < 1.25 && a.stats.rel_stderr / measured < 1.25);
    assert_true(fabs(a.stats.ltuv - a.stats.density_lookups * a.stats.mean_variance) <=
                1e-9 * a.stats.ltuv);
    target_error = 0.08;
    Frame t = render_text(scene, 32, 24, 100000, INTEGRATOR_MIS, 2, 7003);
    target_error = 0;
    measured = measured_relative_error(&t, &ref);
    print_message("# target 0.08: %d spp, rel_stderr %.4f, measured %.4f\n", t.stats.spp,
                  t.stats.rel_stderr, measured);
    assert_true(t.stats.spp >= RENDER_MIN_PASSES && t.stats.spp < 100000);
    assert_true(t.stats.rel_stderr <= 0.08 && t.stats.rel_stderr > 0.08 / 1.25);
    assert_true(measured / t.stats.rel_stderr < 1.25 && t.stats.rel_stderr / measured < 1.25);
    frame_free(&ref);
    frame_free(&a);
    frame_free(&t);
}

/* Directional MIS against mis: a white furnace (albedo one, HG 0.9, light only from the
 * background, so every pixel is 1) and the chromatic heterogeneous cloud with a point light and
 * the background; means over the cloud agree (6 comparisons). */
static void directional_mis_agrees(void **state)
{
    (void)state;
    furnace_scene_with("camera { location <0, 0, -4> look_at 0 angle 40 }\nbackground { rgb 1 }\n"
                       "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { scattering { 5, "
                       "<1, 2, 4> eccentricity 0.9 } density { spherical } } } }\n",
                       INTEGRATOR_DIRMIS, 6);
    const char *scene =
        "camera { location <0, 0, -3.5> look_at 0 angle 40 }\n"
        "background { rgb <0.2, 0.3, 0.5> }\n"
        "light_source { <-2, 3, -2>, rgb <0.4, 0.3, 0.2> }\n"
        "sphere { <1.5, 1.2, -0.5>, 0.3 pigment { rgb 1 } finish { emission 3 diffuse 0 } }\n"
        "plane { y, -1 pigment { rgb 0.5 } }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 5, <8, 3, 0.5> eccentricity 0.6 } absorption <0.5, 1, 1.5>\n"
        "  density { function { 0.6 + 0.4 * max(0, 1 - (x*x + y*y + z*z)) } } } } }\n";
    /* one majorant for the whole cloud: null coefficients above 1, where a delta-tracking
     * shadow ray that confuses the null coefficient with its probability is biased */
    constant_majorant = true;
    Frame m = render_text(scene, 24, 24, 256, INTEGRATOR_MIS, 2, 300);
    Frame d = render_text(scene, 24, 24, 256, INTEGRATOR_DIRMIS, 2, 301);
    constant_majorant = false;
    for (int k = 0; k < 3; k++) { /* the cloud's square, where the estimators differ */
        expect_agree(region_est(&d, 6, 6, 18, 18, k), region_est(&m, 6, 6, 18, 18, k), 6, 0,
                     "channel %d: dirmis against mis", k);
    }
    frame_free(&m);
    frame_free(&d);
}

/* Equiangular sampling MIS'd with free flight against free flight alone, for single and mis:
 * a homogeneous chromatic medium (extinction 0.5, absorption, HG) under a point light and a
 * spotlight whose cone the camera rays cross, and a heterogeneous one with a light inside it
 * (fade_power 2, the 1/d^2 falloff equiangular sampling is made for); quadrant means agree (48
 * comparisons). On the first scene single must also be better with it: rel_stderr at least
 * 1.33x lower at equal samples (4.6x measured at the base seeds). Not asserted
 * for mis, whose noise there is dominated by multiple scattering with extinction 0.5 (light
 * that scatters without leaving the beam, weighted up along long paths). */
static void equiangular_agrees_with_free_flight(void **state)
{
    (void)state;
    const char *scenes[2] = {
        "camera { location <0, 0.5, -5> look_at <0, 0.3, 0> angle 45 }\n"
        "light_source { <2.5, 2, -1.5>, rgb <0.3, 0.2, 0.1> }\n"
        "light_source { <0, 4, 0>, rgb 0.6 spotlight point_at 0 radius 10 falloff 18 }\n"
        "box { <-2, -1, -1>, <2, 2, 1> pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 5, <0.3, 0.5, 0.8> eccentricity 0.3 extinction 0.5 } absorption 0.1 } } }\n"
        "plane { y, -1 pigment { rgb 0.6 } }\n",
        "camera { location <0, 0, -4> look_at 0 angle 45 }\n"
        "light_source { <0.3, 0.2, 0>, rgb <0.05, 0.04, 0.03> fade_distance 0.5 fade_power 2 }\n"
        "sphere { 0, 1.2 pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 1, <1.5, 1, 0.5> } absorption 0.2\n"
        "  density { function { 0.5 + 0.5 * sin(4 * x) * sin(3 * y) } } } } }\n",
    };
    const Integrator integ[2] = {INTEGRATOR_SINGLE, INTEGRATOR_MIS};
    for (int sc = 0; sc < 2; sc++)
        for (int i = 0; i < 2; i++) {
            equiangular_samples = 8; /* mis takes it only when asked */
            Frame e = render_text(scenes[sc], 24, 24, 256, integ[i], 2, 500 + (uint64_t)sc);
            equiangular_samples = 0;
            no_equiangular = true;
            Frame f = render_text(scenes[sc], 24, 24, 256, integ[i], 2, 510 + (uint64_t)sc);
            no_equiangular = false;
            print_message("# scene %d %s: rel_stderr %.4f with equiangular, %.4f without\n", sc,
                          integrator_name(integ[i]), e.stats.rel_stderr, f.stats.rel_stderr);
            quadrants_agree(&e, "equiangular", &f, "free flight", 48);
            if (sc == 0 && integ[i] == INTEGRATOR_SINGLE)
                assert_true(e.stats.rel_stderr < 0.75 * f.stats.rel_stderr);
            frame_free(&e);
            frame_free(&f);
        }
}

/* Homogeneous media in closed form against the same media tracked against a majorant of their
 * own (which turns the closed form off): chromatic, extinction 0.6, absorbing, emitting, HG,
 * two overlapping containers, with a point light and the background; every estimator, quadrant
 * means agree (36 comparisons). */
static void closed_form_agrees_with_tracking(void **state)
{
    (void)state;
    const char *scene = "camera { location <0, 0, -4> look_at 0 angle 50 }\n"
                        "background { rgb <0.2, 0.3, 0.4> }\n"
                        "light_source { <-2, 3, -2>, rgb <0.4, 0.3, 0.2> }\n"
                        "sphere { <-0.3, 0, 0>, 1 pigment { rgbt 1 } hollow interior { media {\n"
                        "  scattering { 5, <2, 1, 0.4> eccentricity 0.6 extinction 0.6 } "
                        "absorption <0.2, 0.4, 0.6>\n"
                        "  emission <0.1, 0.05, 0.02> %s } } }\n"
                        "sphere { <0.6, 0.2, 0>, 0.7 pigment { rgbt 1 } hollow interior { media {\n"
                        "  scattering { 1, 0.8 } %s } } }\n";
    char closed[2048], tracked[2048];
    snprintf(closed, sizeof closed, scene, "", "");
    snprintf(tracked, sizeof tracked, scene, "majorant 4", "majorant 1.5");
    for (int i = INTEGRATOR_MIS; i <= INTEGRATOR_NEE; i++) {
        Frame c = render_text(closed, 24, 24, 256, (Integrator)i, 2, 600 + (uint64_t)i);
        Frame t = render_text(tracked, 24, 24, 256, (Integrator)i, 2, 610 + (uint64_t)i);
        assert_true(c.stats.null_collisions == 0 && t.stats.null_collisions > 0);
        print_message("# %s: rel_stderr %.4f closed form, %.4f tracked\n",
                      integrator_name((Integrator)i), c.stats.rel_stderr, t.stats.rel_stderr);
        quadrants_agree(&c, "closed form", &t, "tracked", 36);
        frame_free(&c);
        frame_free(&t);
    }
}

/* The Sobol sampler against independent numbers on a chromatic heterogeneous cloud with a
 * surface and two lights: quadrant means agree (12 comparisons; the samplers differ in noise,
 * never in the answer). At 1024 spp: at 256 the rare bright paths to the small emitter left the
 * independent render's mean and variance both low now and then (seed 75 of the sweep: 4.8
 * standard errors, the two agreeing to 1e-3 at 4096 spp). */
static void samplers_agree(void **state)
{
    (void)state;
    const char *scene =
        "camera { location <0, 0, -3.5> look_at 0 angle 45 }\n"
        "background { rgb <0.1, 0.2, 0.3> }\n"
        "light_source { <2, 3, -2>, rgb <0.4, 0.3, 0.2> }\n"
        "sphere { <-1.5, 1.2, 0.5>, 0.3 pigment { rgb 1 } finish { emission 3 diffuse 0 } }\n"
        "plane { y, -1 pigment { rgb 0.5 } }\n"
        "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
        "  scattering { 1, <3, 2, 1> } absorption 0.3 density { spherical } } } }\n";
    Frame f[2];
    for (int k = 0; k < 2; k++) {
        RenderOptions o = {0};
        o.width = 24, o.height = 24, o.spp = 1024, o.integrator = INTEGRATOR_MIS;
        o.max_depth = max_depth, o.seed = test_seed(700 + (uint64_t)k), o.threads = 2;
        o.sampler = k ? SAMPLER_INDEPENDENT : SAMPLER_SOBOL;
        f[k] = render_frame(scene, &o);
    }
    quadrants_agree(&f[0], "sobol", &f[1], "independent", 12);
    frame_free(&f[0]);
    frame_free(&f[1]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(beer_law_per_channel),
        cmocka_unit_test(marched_transmittance_is_unbiased),
        cmocka_unit_test(emission_closed_forms),
        cmocka_unit_test(fog_is_an_absorbing_emitting_atmosphere),
        cmocka_unit_test(camera_inside_a_medium),
        cmocka_unit_test(objects_hidden_from_some_rays),
        cmocka_unit_test(double_illuminate_lights_the_back),
        cmocka_unit_test(small_object_far_out_is_not_stepped_over),
        cmocka_unit_test(white_furnace_isotropic),
        cmocka_unit_test(white_furnace_henyey_greenstein),
        cmocka_unit_test(guided_furnace_stays_at_one),
        cmocka_unit_test(guided_agrees_with_unguided),
        cmocka_unit_test(adaptive_sampling_agrees_and_pays),
        cmocka_unit_test(clear_surfaces_are_crossed_unshaded),
        cmocka_unit_test(white_furnace_other_phase_functions),
        cmocka_unit_test(white_furnace_tracked_media),
        cmocka_unit_test(white_furnace_partly_transparent_surface),
        cmocka_unit_test(shadow_rays_end_before_their_light),
        cmocka_unit_test(sky_sphere_lights_a_diffuse_plane),
        cmocka_unit_test(extinction_factor),
        cmocka_unit_test(estimators_agree),
        cmocka_unit_test(grid_and_constant_majorants_agree),
        cmocka_unit_test(heterogeneous_absorption_matches_integrated_optical_depth),
        cmocka_unit_test(estimators_agree_on_a_heterogeneous_chromatic_cloud),
        cmocka_unit_test(zero_density_everywhere),
        cmocka_unit_test(constant_function_density_is_homogeneous),
        cmocka_unit_test(df3_absorption_matches_integrated_optical_depth),
        cmocka_unit_test(single_scattering_matches_mis_at_depth_one),
        cmocka_unit_test(split_flight_matches_mis_at_depth_one),
        cmocka_unit_test(same_seed_same_image_for_any_thread_count),
        cmocka_unit_test(relative_stderr_predicts_the_measured_error),
        cmocka_unit_test(directional_mis_agrees),
        cmocka_unit_test(equiangular_agrees_with_free_flight),
        cmocka_unit_test(closed_form_agrees_with_tracking),
        cmocka_unit_test(samplers_agree),
    };
    return run_test_group("render", tests);
}
