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
} Frame;

/* Renders text; fails the test if the scene does not parse or the render dropped a non-finite
 * sample, exceeded a majorant or capped a collision loop: none of those may happen. */
static inline Frame render_frame(const char *text, const RenderOptions *o)
{
    Scene *s = parse_ok(text);
    size_t n = (size_t)o->width * o->height * 3;
    Frame f = {o->width, o->height, calloc(n, sizeof(float)), calloc(n, sizeof(float)), {.spp = 0}};
    assert_int_equal(render(s, o, f.rgb, f.var, &f.stats), 0);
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

/* Mean of channel k over the pixel rectangle, and its standard error from the variance layer
 * (pixels are independent, so the variances of their means add). */
static inline double region_mean(const Frame *f, int x0, int y0, int x1, int y1, int k, double *se)
{
    double sum = 0, var = 0;
    int n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++, n++) {
            sum += f->rgb[(y * f->w + x) * 3 + k];
            var += f->var[(y * f->w + x) * 3 + k];
        }
    *se = sqrt(var) / n;
    return sum / n;
}

static inline double frame_mean(const Frame *f, int k, double *se)
{
    return region_mean(f, 0, 0, f->w, f->h, k, se);
}

/* Fails the test unless got is within the family's z standard errors of want, plus slack
 * (stats.h: family is the number of comparisons the whole test makes). what says which
 * comparison, printf-style. */
static inline void expect_within(double got, double want, double se, int family, double slack,
                                 const char *what, ...)
{
    if (within_family(got, want, se, family, slack))
        return;
    char name[256];
    va_list ap;
    va_start(ap, what);
    vsnprintf(name, sizeof name, what, ap);
    va_end(ap);
    print_error("%s: %.7g, expected %.7g (se %.3g; %d comparisons, z = %.2f; slack %.3g)\n", name,
                got, want, se, family, family_z(family), slack);
    fail();
}

#endif
