/* frame.h: a test's render of scene text, with the per-pixel variance of each pixel's mean,
 * and the standard errors of region means that the tolerances of render tests come from. */
#ifndef NR_TEST_FRAME_H
#define NR_TEST_FRAME_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "render.h"
#include "stats.h"
#include "support.h"

typedef struct Frame {
    int w, h;
    float *rgb, *var;
    RenderStats stats;
    double pixel_dof; /* degrees of freedom of each pixel's variance estimate (stats.h) */
} Frame;

/* Renders text; fails the test if the scene does not parse or the render dropped a non-finite
 * sample, exceeded a majorant or capped a collision loop: none of those may happen. */
static inline Frame render_frame(const char *text, const RenderOptions *o)
{
    Scene *s = parse_ok(text);
    size_t n = (size_t)o->width * o->height * 3;
    Frame f = {o->width,   o->height, calloc(n, sizeof(float)), calloc(n, sizeof(float)),
               {.spp = 0}, 0};
    assert_int_equal(render(s, o, f.rgb, f.var, &f.stats), 0);
    /* render.c's variance_of_mean: Sobol from its replicates' means, independent samples from
     * their sample variance */
    f.pixel_dof = o->sampler == SAMPLER_INDEPENDENT ? f.stats.spp - 1.0 : SAMPLER_REPLICATES - 1.0;
    scene_free(s);
    assert_int_equal(f.stats.nan_discarded, 0);
    assert_int_equal(f.stats.majorant_violations, 0);
    assert_int_equal(f.stats.null_loop_capped, 0);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(f.rgb[i]) || !isfinite(f.var[i])) {
            print_error("pixel value %zu is not finite\n", i / 3);
            fail();
        }
    return f;
}

static inline void frame_free(Frame *f)
{
    free(f->rgb);
    free(f->var);
}

/* A region's mean of one channel, its standard error, and the Welch-Satterthwaite degrees of
 * freedom of that error (stats.h): pixels are independent, so the variances of their means add,
 * nu = (sum v)^2 / sum (v^2 / pixel_dof). */
typedef struct Mean {
    double value, se, dof;
} Mean;

static inline Mean region_est(const Frame *f, int x0, int y0, int x1, int y1, int k)
{
    double sum = 0, var = 0, var2 = 0;
    int n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++, n++) {
            double v = f->var[(y * f->w + x) * 3 + k];
            sum += f->rgb[(y * f->w + x) * 3 + k];
            var += v;
            var2 += v * v / f->pixel_dof;
        }
    Mean m = {sum / n, sqrt(var) / n, var2 > 0 ? var * var / var2 : INFINITY};
    return m;
}

static inline Mean frame_est(const Frame *f, int k)
{
    return region_est(f, 0, 0, f->w, f->h, k);
}

/* a - b of independent estimates: variances add, degrees of freedom by Welch-Satterthwaite */
static inline Mean mean_minus(Mean a, Mean b)
{
    double va = a.se * a.se, vb = b.se * b.se, den = 0;
    if (va > 0)
        den += va * va / a.dof;
    if (vb > 0)
        den += vb * vb / b.dof;
    Mean d = {a.value - b.value, sqrt(va + vb), den > 0 ? (va + vb) * (va + vb) / den : INFINITY};
    return d;
}

static inline void expect_failed(double got, double want, Mean e, int family, double slack,
                                 const char *what, va_list ap)
{
    char name[256];
    vsnprintf(name, sizeof name, what, ap);
    print_error("%s: %.7g, expected %.7g (se %.3g with %.0f degrees of freedom; %d comparisons, "
                "z = %.2f; slack %.3g)\n",
                name, got, want, e.se, e.dof, family, family_t(family, e.dof), slack);
    fail();
}

/* Fails the test unless the estimate is within the family's z standard errors of want, plus
 * slack (stats.h: family is the number of comparisons the whole test makes; z is Student's
 * for the estimate's degrees of freedom). what says which comparison, printf-style. */
static inline void expect_mean(Mean got, double want, int family, double slack, const char *what,
                               ...)
{
    if (within_family(got.value, want, got.se, got.dof, family, slack))
        return;
    va_list ap;
    va_start(ap, what);
    expect_failed(got.value, want, got, family, slack, what, ap);
    va_end(ap);
}

/* The same for two estimates of one quantity: a - b within z of their combined error. */
static inline void expect_agree(Mean a, Mean b, int family, double slack, const char *what, ...)
{
    Mean d = mean_minus(a, b);
    if (within_family(d.value, 0, d.se, d.dof, family, slack))
        return;
    va_list ap;
    va_start(ap, what);
    expect_failed(a.value, b.value, d, family, slack, what, ap);
    va_end(ap);
}

#endif
