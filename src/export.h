/* export.h: a Scene written back as a POV-Ray 3.7 scene (--to-pov), for comparisons with the
 * real POV-Ray. Reads the scene only; what POV-Ray cannot express is reported to `warn`. */
#ifndef NR_EXPORT_H
#define NR_EXPORT_H

#include <stdbool.h>
#include <stdio.h>

#include "scene.h"

typedef struct ExportOptions {
    int width, height;
    int intervals, samples; /* POV-Ray media sampling: method 2, jitter 0, these */
    bool physical;          /* nullray_lights physical: write what makes POV-Ray's light nullray's */
} ExportOptions;

/* Returns the number of things dropped (each named on warn). */
int export_pov(const Scene *scene, const ExportOptions *opt, FILE *out, FILE *warn);

#endif
