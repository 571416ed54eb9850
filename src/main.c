/* main.c: the nullray command line. Parses options, hands the scene file to the parser and
 * the result to what was asked for. Nothing else lives here: no parsing of scene text, no
 * rendering. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lex.h"
#include "parse.h"
#include "scene.h"

enum { EXIT_BAD_INPUT = 2, MAX_LIB_DIRS = 64 };

static void usage(FILE *out)
{
    fputs("usage: nullray [options] SCENE\n"
          "       nullray --check SCENE | --dump-scene SCENE\n"
          "\n"
          "SCENE is a .nsc (or POV-Ray .pov/.inc) scene file; '-' reads standard input.\n"
          "\n"
          "options:\n"
          "  --check            parse and validate the scene, print a summary, render nothing\n"
          "  --dump-scene       print the scene as nullray understood it\n"
          "  -o FILE, +OFILE    output image (.exr, .png or .pfm)\n"
          "  -W N, --width N    image width in pixels (default 320; also +WN)\n"
          "  -H N, --height N   image height in pixels (default 240; also +HN)\n"
          "  -L DIR, +LDIR      also search DIR for #include files (repeatable)\n"
          "  -q, --quiet        no warnings, no summary\n"
          "  -h, --help         this help\n"
          "  --version          print the version\n"
          "  --list-keywords    print every keyword of the scene language\n"
          "\n"
          "exit status: 0 success, 1 failure while rendering or writing, 2 bad scene or usage\n",
          out);
}

static int parse_size(const char *s, int *out)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (*s == '\0' || *end != '\0' || v < 1 || v > 65536)
        return 0;
    *out = (int)v;
    return 1;
}

typedef struct Options {
    int check, dump, quiet;
    const char *scene_path, *output;
    const char *lib_dirs[MAX_LIB_DIRS];
    int n_lib_dirs;
    int width, height;
} Options;

static int bad_usage(const char *fmt, const char *arg)
{
    fputs("nullray: ", stderr);
    fprintf(stderr, fmt, arg);
    fputs("\n(try 'nullray --help')\n", stderr);
    return EXIT_BAD_INPUT;
}

/* Returns -1 to go on, otherwise the exit status. */
static int parse_args(int argc, char **argv, Options *o)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *value = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--version")) {
            printf("nullray %s\n", PACKAGE_VERSION);
            return 0;
        } else if (!strcmp(a, "--list-keywords")) {
            for (int k = KW_NONE + 1; k < KW_COUNT; k++)
                puts(lex_keyword_name((Keyword)k));
            return 0;
        } else if (!strcmp(a, "--check")) {
            o->check = 1;
        } else if (!strcmp(a, "--dump-scene")) {
            o->dump = 1;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            o->quiet = 1;
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            if (!value)
                return bad_usage("%s needs a file name", a);
            o->output = value;
            i++;
        } else if (!strncmp(a, "+O", 2) && a[2]) {
            o->output = a + 2;
        } else if (!strcmp(a, "-W") || !strcmp(a, "--width") || !strcmp(a, "-H") ||
                   !strcmp(a, "--height")) {
            int *dst = (a[1] == 'W' || a[2] == 'w') ? &o->width : &o->height;
            if (!value || !parse_size(value, dst))
                return bad_usage("%s needs a size from 1 to 65536", a);
            i++;
        } else if ((!strncmp(a, "+W", 2) || !strncmp(a, "+H", 2)) && a[2]) {
            if (!parse_size(a + 2, a[1] == 'W' ? &o->width : &o->height))
                return bad_usage("bad image size '%s'", a);
        } else if (!strcmp(a, "-L") || (!strncmp(a, "+L", 2) && a[2]) ||
                   (!strncmp(a, "-L", 2) && a[2])) {
            const char *dir = a[2] ? a + 2 : value;
            if (!dir)
                return bad_usage("%s needs a folder", a);
            if (!a[2])
                i++;
            if (o->n_lib_dirs == MAX_LIB_DIRS)
                return bad_usage("too many include folders (%s)", dir);
            o->lib_dirs[o->n_lib_dirs++] = dir;
        } else if (a[0] == '-' && a[1] != '\0') {
            return bad_usage("unknown option '%s'", a);
        } else if (a[0] == '+') {
            return bad_usage("unknown POV-Ray style option '%s'", a);
        } else {
            if (o->scene_path)
                return bad_usage("more than one scene file given ('%s')", a);
            o->scene_path = a;
        }
    }
    if (!o->scene_path)
        return bad_usage("%s", "no scene file given");
    return -1;
}

static void summary(const char *path, const Scene *s)
{
    printf("%s: %d object%s (%d primitive%s), %d light%s, %d atmospheric media; camera at "
           "<%g, %g, %g>\n",
           path, s->n_objects, s->n_objects == 1 ? "" : "s", scene_count_primitives(s),
           scene_count_primitives(s) == 1 ? "" : "s", s->n_lights, s->n_lights == 1 ? "" : "s",
           s->n_atmosphere, s->camera.location.x, s->camera.location.y, s->camera.location.z);
}

int main(int argc, char **argv)
{
    Options o = {0};
    int status = parse_args(argc, argv, &o);
    if (status >= 0)
        return status;
    ParseOptions popt = {0};
    popt.diag = stderr;
    popt.quiet_warnings = o.quiet;
    popt.lib_dirs = o.lib_dirs;
    popt.n_lib_dirs = o.n_lib_dirs;
    popt.image_width = o.width;
    popt.image_height = o.height;
    Scene *scene = parse_file(o.scene_path, &popt);
    if (!scene)
        return EXIT_BAD_INPUT;
    if (o.dump)
        scene_dump(scene, stdout);
    if (o.check && !o.quiet && !o.dump)
        summary(o.scene_path, scene);
    if (!o.check && !o.dump) {
        fputs("nullray: rendering is not implemented yet (use --check or --dump-scene)\n", stderr);
        status = 1;
    } else {
        status = 0;
    }
    scene_free(scene);
    return status;
}
