/* parse.h: scene text to Scene (scene.h). The only way into the front end.
 *
 * The parser reads the file and whatever it includes, evaluates all directives and constant
 * expressions, compiles density functions, validates, and returns plain data. On any error it
 * prints `file:line:col: message` with the source line and a caret to opt->diag, frees
 * everything it made and returns NULL. It never renders and never touches image memory. */
#ifndef NR_PARSE_H
#define NR_PARSE_H

#include <stdio.h>

#include "scene.h"

/* Where POV-Ray's standard include files are searched last, unless ParseOptions names another
 * folder (the command line takes NULLRAY_POVRAY_INCLUDE from the environment). */
#define PARSE_POV_INCLUDE_DIR "/usr/share/povray-3.7/include"

typedef struct ParseOptions {
    FILE *diag;                  /* where messages go (NULL: nowhere) */
    int quiet_warnings;          /* errors only */
    const char *const *lib_dirs; /* -L DIR / +LDIR, searched after the including file's folder */
    int n_lib_dirs;
    const char *pov_include_dir;   /* NULL: PARSE_POV_INCLUDE_DIR */
    int image_width, image_height; /* for image_width / image_height; 0 = 320 x 240 */
    int strict;                    /* a feature nullray does not render is an error */
    long max_loop_iterations;      /* #while/#for iterations in all; 0 = the default, 10^7 */
    /* POV-Ray's animation values: clock, clock_delta, frame_number, initial_/final_clock and
     * _frame; clock_on is 1 when an animation or a clock was asked for. */
    int clock_on;
    double clock, clock_delta, initial_clock, final_clock;
    int frame_number, initial_frame, final_frame;
} ParseOptions;

/* path "-" reads standard input. */
Scene *parse_file(const char *path, const ParseOptions *opt);
/* Parses text in memory; `name` is what messages call it; includes resolve from the current
 * folder. */
Scene *parse_string(const char *name, const char *text, const ParseOptions *opt);

#endif
