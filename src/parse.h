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

/* A file held in memory, found by its name before any folder is searched: how the fuzzer's
 * scenes bring the files they include and read. */
/* The memory a scene may take (objects copied exponentially by unions of declared unions
 * would otherwise take the machine's): each of the parser's three arenas at most. */
#define PARSE_MEMORY_LIMIT_MIB 1024

typedef struct ParseFile {
    const char *name;
    const char *text;
    size_t len;
} ParseFile;

typedef struct ParseOptions {
    FILE *diag;                  /* where messages go (NULL: nowhere) */
    int quiet_warnings;          /* errors only */
    const char *const *lib_dirs; /* -L DIR / +LDIR, searched after the including file's folder */
    int n_lib_dirs;
    const char *pov_include_dir;   /* NULL: PARSE_POV_INCLUDE_DIR */
    int image_width, image_height; /* for image_width / image_height; 0 = 320 x 240 */
    int strict;                    /* a feature nullray does not render is an error */
    long max_loop_iterations;      /* #while/#for iterations in all; 0 = the default, 10^7 */
    int memory_limit_mib;          /* each of the parser's arenas; 0 = PARSE_MEMORY_LIMIT_MIB */
    /* POV-Ray's animation values: clock, clock_delta, frame_number, initial_/final_clock and
     * _frame; clock_on is 1 when an animation or a clock was asked for. */
    int clock_on;
    double clock, clock_delta, initial_clock, final_clock;
    int frame_number, initial_frame, final_frame;
    const ParseFile *files; /* searched first by name (includes, #fopen reads, df3) */
    int n_files;
    /* For untrusted text (the fuzzer): files are read only from `files` and POV-Ray's include
     * folder, never written (#fopen for writing is an error), and never handed to the
     * libraries that read meshes, VDB grids, pictures and fonts by path unless on disk. */
    int sandbox;
} ParseOptions;

/* path "-" reads standard input. */
Scene *parse_file(const char *path, const ParseOptions *opt);
/* Parses text in memory; `name` is what messages call it; includes resolve from the current
 * folder. */
Scene *parse_string(const char *name, const char *text, const ParseOptions *opt);

#endif
