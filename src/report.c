/* report.c: error against time, measured while rendering (see report.h). */
#include "report.h"

#include <math.h>
#include <stdio.h>

int reporter_start(Reporter *r, int width, int height, char *err, size_t err_size)
{
    if (r->reference && (r->reference->width != width || r->reference->height != height)) {
        snprintf(err, err_size, "the reference is %dx%d but the render is %dx%d",
                 r->reference->width, r->reference->height, width, height);
        return -1;
    }
    r->current = image_new(width, height, 0);
    if (!r->current) {
        snprintf(err, err_size, "out of memory for the report");
        return -1;
    }
    r->next_s = r->every_s;
    if (r->table)
        fputs("t_s\tspp\trmse\trelmse\tlookups\tltuv\trel_stderr\n", r->table);
    return 0;
}

void reporter_pass(void *reporter, const PassReport *pass)
{
    Reporter *r = reporter;
    if (!pass->last && (r->every_s <= 0 || pass->elapsed_s < r->next_s))
        return;
    while (r->every_s > 0 && r->next_s <= pass->elapsed_s)
        r->next_s += r->every_s;
    double rmse = NAN, relmse = NAN, ltuv = NAN;
    if (r->reference && !r->failed) {
        size_t n = (size_t)r->current->width * (size_t)r->current->height * 3;
        for (size_t i = 0; i < n; i++)
            r->current->rgb[i] = (float)render_sums_mean(pass->sums, i);
        image_working_to_linear(r->current, r->working_gamma);
        ImageDiff d;
        char err[512];
        if (image_compare_named(r->current, "the render", r->reference, "the reference", &d, err,
                                sizeof err) == 0) {
            rmse = d.rmse;
            relmse = d.relmse;
            ltuv = (double)pass->density_lookups * rmse * rmse;
        } else {
            fprintf(stderr, "nullray: report: %s\n", err);
            r->failed = 1;
        }
    }
    unsigned long long lookups = (unsigned long long)pass->density_lookups;
    if (r->lines) {
        fprintf(r->lines, "t_s=%.3f spp=%d", pass->elapsed_s, pass->spp);
        if (!isnan(rmse))
            fprintf(r->lines, " rmse=%.6g relmse=%.6g", rmse, relmse);
        fprintf(r->lines, " lookups=%llu", lookups);
        if (!isnan(ltuv))
            fprintf(r->lines, " ltuv=%.6g", ltuv);
        fprintf(r->lines, " rel_stderr=%.6g\n", pass->rel_stderr);
        fflush(r->lines);
    }
    if (r->table)
        fprintf(r->table, "%.6f\t%d\t%.9g\t%.9g\t%llu\t%.9g\t%.9g\n", pass->elapsed_s, pass->spp,
                rmse, relmse, lookups, ltuv, pass->rel_stderr);
}

void reporter_end(Reporter *r)
{
    image_free(r->current);
    r->current = NULL;
}
