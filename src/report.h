/* report.h: speed against error while a render runs (--report-every, --reference,
 * --report-file). A Reporter is the render's PassCallback: after the passes it is asked for, it
 * compares the image so far with a reference and prints one line
 *   t_s=... spp=... rmse=... relmse=... lookups=... ltuv=... rel_stderr=...
 * (rmse, relmse and ltuv only with a reference; ltuv here is lookups x MSE against it), and the
 * same figures as a row of a tab-separated table. Knows images and numbers, not scenes. */
#ifndef NR_REPORT_H
#define NR_REPORT_H

#include <stdio.h>

#include "image.h"
#include "render.h"

typedef struct Reporter {
    const Image *reference; /* NULL: report only what the render itself knows */
    double every_s;         /* a line each time this much more time has passed; 0 = last only */
    FILE *lines;            /* NULL or where the lines go */
    FILE *table;            /* NULL or the open table file */
    Image *current;         /* scratch: the image so far */
    double working_gamma;   /* the render's colour space (image_working_to_linear): 1 linear */
    double next_s;
    int failed; /* a comparison could not be made (message already printed) */
} Reporter;

/* width x height is the render's size; the reference must have it. Returns 0, or -1 with a
 * message in err. */
int reporter_start(Reporter *r, int width, int height, char *err, size_t err_size);
void reporter_pass(void *reporter, const PassReport *pass);
void reporter_end(Reporter *r);

#endif
