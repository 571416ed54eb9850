/* main.c: the nullray command line. Parses options, hands the scene file to the parser and
 * the result to what was asked for. Nothing else lives here: no parsing of scene text, no
 * rendering. */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "export.h"
#include "bake.h"
#include "checkpoint.h"
#include "image.h"
#include "interrupt.h"
#include "lex.h"
#include "merge.h"
#include "parse.h"
#include "render.h"
#include "report.h"
#include "scene.h"

enum { EXIT_BAD_INPUT = 2, MAX_LIB_DIRS = 64 };

static void usage(FILE *out)
{
    fputs("usage: nullray [options] SCENE [-o FILE]\n"
          "       nullray --check SCENE | --dump-scene SCENE\n"
          "       nullray compare A B [--error-image FILE.png]\n"
          "       nullray bake-vdb SCENE OUT.vdb [--voxel SIZE]\n"
          "       nullray merge PIECE.exr... -o OUT [--keep-sums] [--target-error E]\n"
          "\n"
          "SCENE is a .nsc (or POV-Ray .pov/.inc) scene file; '-' reads standard input.\n"
          "\n"
          "options:\n"
          "  -o FILE, +OFILE    output image: .exr (float, with a variance layer), .png (8-bit\n"
          "                     sRGB) or .pfm; default: the scene's name with .png\n"
          "  -W N, --width N    image width in pixels (default 320; also +WN)\n"
          "  -H N, --height N   image height in pixels (default 240; also +HN)\n"
          "  -s N, --spp N      samples per pixel (default 64)\n"
          "  --time SECONDS     render for this long: stop after the pass that reaches it\n"
          "                     (with --spp too, whichever comes first)\n"
          "  --integrator I     mis (default), uni, nee, single or dirmis\n"
          "  --lights L         pov (default: POV-Ray's look on surfaces) or physical\n"
          "                     (irradiance 4 pi C from POV-Ray's lights everywhere)\n"
          "  --max-depth N      scattering vertices per path at most (default 256)\n"
          "  --guiding on|off   path guiding in scattering media (default on, for mis):\n"
          "                     a guide of where light comes from, trained before the image\n"
          "  --adaptive on|off  with guiding, more paths per sample in the pixels whose\n"
          "                     training spread more (default on; off: one path each)\n"
          "  --majorant M       grid (default: per-cell bounds of heterogeneous media) or\n"
          "                     constant (one bound per medium)\n"
          "  --sampler S        sobol (default: Owen-scrambled Sobol points) or independent\n"
          "  --equiangular N    scattering vertices placed toward point and spot lights per\n"
          "                     camera ray, besides free flight (default: 8 for single, none\n"
          "                     for mis and nee; 0: free flight only)\n"
          "  --pixel-centres, -A\n"
          "                     every camera ray through its pixel's centre, as POV-Ray renders\n"
          "                     without antialiasing (default: jittered over the pixel)\n"
          "  --seed N           random seed (default 0); same seed, same image\n"
          "  --threads N        worker threads (default: all cores)\n"
          "  --exposure E       PNG only: scale by 2^E before the sRGB curve (default 0)\n"
          "  --checkpoint S     every S seconds rewrite the output (an .exr) with the image so\n"
          "                     far and the sums --resume needs\n"
          "  --resume FILE.exr  go on from a checkpoint (or an interrupted render) of the same\n"
          "                     scene and settings to --spp samples in all; the output\n"
          "                     (default: FILE.exr itself) is the one an uninterrupted render\n"
          "                     would have written, byte for byte\n"
          "  --samples F:C      render samples F to F+C-1 of every pixel (instead of --spp):\n"
          "                     a piece for 'nullray merge'\n"
          "  --region x0,y0,x1,y1\n"
          "                     render the pixels x0 <= x < x1, y0 <= y < y1 only (also\n"
          "                     POV-Ray's +SC +EC +SR +ER: pixels from 1, or fractions)\n"
          "  --target-error E   stop once the estimated relative standard error is at most E\n"
          "                     (after 16 spp; --spp then defaults to its maximum)\n"
          "  --reference REF    an EXR/PFM of the converged image: report the error against it\n"
          "  --report-every S   every S seconds print t_s= spp= rmse= relmse= lookups= ...\n"
          "  --report-file F    also write those figures as a tab-separated table\n"
          "  --stats            print one line of key=value statistics at the end\n"
          "  --check            parse and validate the scene, print a summary, render nothing\n"
          "  --dump-scene       print the scene as nullray understood it\n"
          "  --to-pov           write the scene for POV-Ray 3.7 (stdout, or -o FILE.pov) with\n"
          "                     converged media sampling, for comparisons\n"
          "  -L DIR, +LDIR      also search DIR for #include files (repeatable)\n"
          "  --strict           a POV-Ray feature nullray parses but does not render is an\n"
          "                     error, not a warning\n"
          "  --max-loop-iterations N\n"
          "                     #while/#for iterations a scene may run in all (default 10^7)\n"
          "  --clock T, +KT     the value of clock (POV-Ray's animation clock)\n"
          "  --frame N          render this frame of an animation alone (default: every\n"
          "                     frame, or POV-Ray's subset +SFN +EFN, each to its numbered file)\n"
          "  --initial-frame N, +KFIN   --final-frame N, +KFFN   (default 1 and 1)\n"
          "  --initial-clock T, +KIT    --final-clock T, +KFT    (default 0 and 1)\n"
          "                     POV-Ray's animation: frame_number, clock = initial_clock +\n"
          "                     clock_delta * (frame - initial_frame)\n"
          "  -q, --quiet        no warnings, no summary, no progress bar\n"
          "  -h, --help         this help\n"
          "  --version          print the version\n"
          "  --list-keywords    print every keyword of the scene language\n"
          "\n"
          "exit status: 0 success, 1 failure while rendering or writing, 2 bad scene or usage,\n"
          "130/143 interrupted by SIGINT/SIGTERM (the image so far is written)\n",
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
    int check, dump, quiet, stats, to_pov, spp_given;
    const char *scene_path, *output;
    const char *reference, *report_file;
    double report_every;
    double checkpoint_s; /* --checkpoint: 0 = none */
    int samples_given;   /* --samples FIRST:COUNT (render.first_sample, render.spp) */
    int region_given;    /* --region x0,y0,x1,y1 (region) */
    RenderRegion region;
    double crop[4]; /* POV-Ray's +SC, +SR, +EC, +ER as given (crop_given says which) */
    int crop_given[4];
    const char *resume_path; /* --resume */
    const char *lib_dirs[MAX_LIB_DIRS];
    int n_lib_dirs;
    int width, height;
    RenderOptions render;
    double exposure;
    int strict;
    int lights; /* --lights: 0 as the scene says, 1 pov, 2 physical */
    long max_loop_iterations;
    /* animation: what was given (a NaN clock or a frame of INT_MIN is "not given") */
    int animation, clock_given;
    double clock, initial_clock, final_clock;
    int frame, initial_frame, final_frame;
    int frame_given;
    double subset[2]; /* POV-Ray's +SF and +EF, as given (subset_given says which) */
    int subset_given[2];
} Options;

static int parse_number(const char *s, double lo, double hi, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (*s == '\0' || *end != '\0' || !(v >= lo && v <= hi))
        return 0;
    *out = v;
    return 1;
}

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
        } else if (!strcmp(a, "--to-pov")) {
            o->to_pov = 1;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            o->quiet = 1;
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            if (!value)
                return bad_usage("%s needs a file name", a);
            o->output = value;
            i++;
        } else if (!strncmp(a, "+O", 2) && a[2]) {
            o->output = a + 2;
        } else if (!strcmp(a, "-s") || !strcmp(a, "--spp") || !strcmp(a, "--max-depth") ||
                   !strcmp(a, "--threads") || !strcmp(a, "--seed") || !strcmp(a, "--time") ||
                   !strcmp(a, "--exposure") || !strcmp(a, "--report-every") ||
                   !strcmp(a, "--target-error") || !strcmp(a, "--checkpoint")) {
            double v;
            int is_time = !strcmp(a, "--time") || !strcmp(a, "--report-every") ||
                          !strcmp(a, "--target-error") || !strcmp(a, "--checkpoint"),
                is_exp = !strcmp(a, "--exposure");
            double lo = is_exp                                            ? -64
                        : is_time                                         ? 0
                        : !strcmp(a, "--seed") || !strcmp(a, "--threads") ? 0
                                                                          : 1;
            double hi = is_exp                 ? 64
                        : is_time              ? 1e7
                        : !strcmp(a, "--seed") ? 9007199254740991.0
                                               : 1e6;
            if (!value || !parse_number(value, lo, hi, &v) ||
                (!is_time && !is_exp && v != (double)(long long)v)) {
                char what[160];
                snprintf(what, sizeof what, "%%s needs a %s from %.16g to %.16g",
                         is_time || is_exp ? "number" : "whole number", lo, hi);
                return bad_usage(what, a);
            }
            if (!strcmp(a, "-s") || !strcmp(a, "--spp"))
                o->render.spp = (int)v, o->spp_given = 1;
            else if (!strcmp(a, "--report-every"))
                o->report_every = v;
            else if (!strcmp(a, "--target-error"))
                o->render.target_error = v;
            else if (!strcmp(a, "--checkpoint"))
                o->checkpoint_s = v > 0 ? v : 1e-9; /* 0: after every pass */
            else if (!strcmp(a, "--max-depth"))
                o->render.max_depth = (int)v;
            else if (!strcmp(a, "--threads"))
                o->render.threads = (int)v;
            else if (!strcmp(a, "--seed"))
                o->render.seed = (uint64_t)v;
            else if (is_time)
                o->render.time_s = v;
            else
                o->exposure = v;
            i++;
        } else if (!strcmp(a, "--integrator")) {
            int found = -1;
            for (int k = 0; k < INTEGRATOR_COUNT && value; k++)
                if (!strcmp(value, integrator_name((Integrator)k)))
                    found = k;
            if (found < 0)
                return bad_usage("--integrator takes mis, uni, nee, single or dirmis, not '%s'",
                                 value ? value : "");
            o->render.integrator = (Integrator)found;
            i++;
        } else if (!strcmp(a, "--lights")) {
            if (!value || (strcmp(value, "pov") && strcmp(value, "physical")))
                return bad_usage("--lights takes pov or physical, not '%s'", value ? value : "");
            o->lights = !strcmp(value, "physical") ? 2 : 1;
            i++;
        } else if (!strcmp(a, "--guiding")) {
            if (!value || (strcmp(value, "on") && strcmp(value, "off")))
                return bad_usage("--guiding takes on or off, not '%s'", value ? value : "");
            o->render.no_guiding = !strcmp(value, "off");
            i++;
        } else if (!strcmp(a, "--adaptive")) {
            if (!value || (strcmp(value, "on") && strcmp(value, "off")))
                return bad_usage("--adaptive takes on or off, not '%s'", value ? value : "");
            o->render.uniform_pixels = !strcmp(value, "off");
            i++;
        } else if (!strcmp(a, "--majorant")) {
            if (!value || (strcmp(value, "grid") && strcmp(value, "constant")))
                return bad_usage("--majorant takes grid or constant, not '%s'", value ? value : "");
            o->render.constant_majorant = !strcmp(value, "constant");
            i++;
        } else if (!strcmp(a, "--samples")) {
            long first, count;
            char *end = NULL;
            first = value ? strtol(value, &end, 10) : -1;
            count = end && *end == ':' ? strtol(end + 1, &end, 10) : -1;
            if (!value || *end || first < 0 || count < 1 || first + count > EXACT_MAX_SAMPLES)
                return bad_usage("--samples needs FIRST:COUNT, whole numbers with FIRST >= 0, "
                                 "COUNT >= 1 and FIRST + COUNT at most 1048576 (not '%s')",
                                 value ? value : "");
            o->render.first_sample = (int)first;
            o->render.spp = (int)count;
            o->samples_given = 1;
            i++;
        } else if (!strcmp(a, "--region")) {
            RenderRegion *r = &o->region;
            char tail;
            if (!value ||
                sscanf(value, "%d,%d,%d,%d%c", &r->x0, &r->y0, &r->x1, &r->y1, &tail) != 4 ||
                r->x0 < 0 || r->y0 < 0 || r->x1 <= r->x0 || r->y1 <= r->y0)
                return bad_usage("--region needs x0,y0,x1,y1: whole numbers with 0 <= x0 < x1 "
                                 "and 0 <= y0 < y1 (not '%s')",
                                 value ? value : "");
            o->region_given = 1;
            i++;
        } else if ((!strncmp(a, "+SC", 3) || !strncmp(a, "+SR", 3) || !strncmp(a, "+EC", 3) ||
                    !strncmp(a, "+ER", 3)) &&
                   a[3]) {
            /* POV-Ray's crop: start and end column and row, pixels from 1 or fractions */
            int k = (a[1] == 'E') * 2 + (a[2] == 'R');
            if (!parse_number(a + 3, 0, 65536, &o->crop[k]))
                return bad_usage("%s needs a pixel (from 1) or a fraction of the image", a);
            o->crop_given[k] = 1;
        } else if ((!strncmp(a, "+SF", 3) || !strncmp(a, "+EF", 3)) && a[3]) {
            /* POV-Ray's subset of an animation's frames: numbers, or fractions of them */
            int k = a[1] == 'E';
            if (!parse_number(a + 3, -1e9, 1e9, &o->subset[k]))
                return bad_usage("%s needs a frame number or a fraction of the frames", a);
            o->subset_given[k] = 1;
            o->animation = 1;
        } else if (!strcmp(a, "--resume")) {
            if (!value)
                return bad_usage("%s needs the checkpoint's file name", a);
            o->resume_path = value;
            i++;
        } else if (!strcmp(a, "--reference") || !strcmp(a, "--report-file")) {
            if (!value)
                return bad_usage("%s needs a file name", a);
            *(!strcmp(a, "--reference") ? &o->reference : &o->report_file) = value;
            i++;
        } else if (!strcmp(a, "--stats")) {
            o->stats = 1;
        } else if (!strcmp(a, "--sampler")) {
            if (!value || (strcmp(value, "sobol") && strcmp(value, "independent")))
                return bad_usage("--sampler takes sobol or independent, not '%s'",
                                 value ? value : "");
            o->render.sampler = !strcmp(value, "sobol") ? SAMPLER_SOBOL : SAMPLER_INDEPENDENT;
            i++;
        } else if (!strcmp(a, "--pixel-centres") || !strcmp(a, "-A")) {
            o->render.pixel_centres = true; /* -A: POV-Ray's antialiasing off */
        } else if (!strcmp(a, "--equiangular")) {
            double v;
            if (!value || !parse_number(value, 0, 1024, &v) || v != (double)(int)v)
                return bad_usage("%s needs a whole number from 0 to 1024", a);
            o->render.no_equiangular = v == 0;
            o->render.equiangular_samples = (int)v;
            i++;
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
        } else if (!strcmp(a, "--strict")) {
            o->strict = 1;
        } else if (!strcmp(a, "--max-loop-iterations")) {
            double v;
            if (!value || !parse_number(value, 1, 1e15, &v) || v != (double)(long)v)
                return bad_usage("%s needs a whole number of at least 1", a);
            o->max_loop_iterations = (long)v;
            i++;
        } else if (!strcmp(a, "--clock") || !strcmp(a, "--initial-clock") ||
                   !strcmp(a, "--final-clock") || !strncmp(a, "+K", 2)) {
            /* +KT, +KIT, +KFT (clocks) and +KFIN, +KFFN (frames), as POV-Ray spells them */
            int frame_opt = !strncmp(a, "+KFI", 4) || !strncmp(a, "+KFF", 4);
            if (frame_opt)
                goto frame_option;
            const char *v = a[0] == '+' ? a + 2 : value;
            double *dst = &o->clock;
            if (a[0] == '+' && (v[0] == 'I' || v[0] == 'F')) {
                dst = v[0] == 'I' ? &o->initial_clock : &o->final_clock;
                v++;
            } else if (!strcmp(a, "--initial-clock")) {
                dst = &o->initial_clock;
            } else if (!strcmp(a, "--final-clock")) {
                dst = &o->final_clock;
            }
            if (!v || !parse_number(v, -1e300, 1e300, dst))
                return bad_usage("%s needs a number", a);
            if (dst == &o->clock)
                o->clock_given = 1;
            else
                o->animation = 1;
            if (a[0] != '+')
                i++;
        } else if (!strcmp(a, "--frame") || !strcmp(a, "--initial-frame") ||
                   !strcmp(a, "--final-frame")) {
        frame_option:;
            const char *v = a[0] == '+' ? a + 4 : value;
            int *dst = !strcmp(a, "--frame")                          ? &o->frame
                       : !strcmp(a, "--initial-frame") || a[3] == 'I' ? &o->initial_frame
                                                                      : &o->final_frame;
            double d;
            if (!v || !parse_number(v, -1e9, 1e9, &d) || d != (double)(int)d)
                return bad_usage("%s needs a whole number", a);
            *dst = (int)d;
            o->animation = 1;
            if (a[0] != '+')
                i++;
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
    if (o->samples_given && o->spp_given)
        return bad_usage("%s", "give --spp or --samples, not both");
    if (o->region_given &&
        (o->crop_given[0] || o->crop_given[1] || o->crop_given[2] || o->crop_given[3]))
        return bad_usage("%s", "give --region or POV-Ray's +SC +EC +SR +ER, not both");
    if (o->animation) {
        if (o->final_frame < o->initial_frame)
            return bad_usage("%s", "the final frame comes before the initial one");
        o->frame_given = o->frame != INT32_MIN;
        if (o->frame == INT32_MIN)
            o->frame = o->initial_frame;
        if (o->frame < o->initial_frame || o->frame > o->final_frame)
            return bad_usage("%s", "--frame lies outside the animation's frames");
    }
    return -1;
}

/* Whether a file can be made beside path (its folder exists and takes new files): tried with
 * a real file, removed at once, since permissions alone do not say (root, read-only mounts). */
static bool folder_takes_files(const char *path, char *err, size_t err_size)
{
    const char *slash = strrchr(path, '/');
    char probe[4096];
    int dir_len = slash ? (int)(slash - path) : 1;
    snprintf(probe, sizeof probe, "%.*s/.nullray-probe-XXXXXX", dir_len,
             slash ? (slash == path ? "/" : path) : ".");
    int fd = mkstemp(probe);
    if (fd < 0) {
        snprintf(err, err_size, "cannot write '%s': %s", path, strerror(errno));
        return false;
    }
    close(fd);
    unlink(probe);
    return true;
}

/* The crop window of --region, or of POV-Ray's +SC +SR +EC +ER by POV-Ray's rules (its
 * View::StartRender): a start in [0, 1) or an end in [0, 1] is a fraction of the image, start
 * at int(f size), end before int(f size); any other value a pixel counted from 1, the end
 * included. Into o->render.region; the whole image leaves it all zero, so that the file is
 * the one a render without a crop writes. Returns -1 to go on, or the exit status. */
static int resolve_region(Options *o)
{
    int w = o->render.width, h = o->render.height;
    RenderRegion r = o->region;
    if (!o->region_given) {
        int size[2] = {w, h};
        int start[2] = {0, 0}, end[2] = {w, h};
        for (int k = 0; k < 2; k++) {
            double v = o->crop[k], e = o->crop[2 + k];
            if (o->crop_given[k])
                start[k] = v < 1 ? (int)(size[k] * v) : (int)v - 1;
            if (o->crop_given[2 + k])
                end[k] = e <= 1 ? (int)(size[k] * e) : (int)(e - 1) + 1;
        }
        r = (RenderRegion){start[0], start[1], end[0], end[1]};
        if (r.x0 >= w || r.y0 >= h || r.x1 > w || r.y1 > h || r.x1 <= r.x0 || r.y1 <= r.y0) {
            fprintf(stderr,
                    "nullray: the crop +SC +EC +SR +ER gives columns %d to %d and rows %d to %d "
                    "(from 1), not inside a %d x %d image with the start before the end\n",
                    r.x0 + 1, r.x1, r.y0 + 1, r.y1, w, h);
            return EXIT_BAD_INPUT;
        }
    } else if (r.x1 > w || r.y1 > h) {
        fprintf(stderr, "nullray: --region %d,%d,%d,%d reaches outside the %d x %d image\n", r.x0,
                r.y0, r.x1, r.y1, w, h);
        return EXIT_BAD_INPUT;
    }
    if (r.x0 == 0 && r.y0 == 0 && r.x1 == w && r.y1 == h)
        r = (RenderRegion){0, 0, 0, 0};
    o->render.region = r;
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

/* The output name when none is given: the scene's name with .png, in the current folder. */
static const char *default_output(const char *scene, char *buf, size_t n)
{
    const char *base = strrchr(scene, '/');
    base = base ? base + 1 : scene;
    if (!strcmp(scene, "-"))
        base = "nullray";
    const char *dot = strrchr(base, '.');
    size_t len = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    snprintf(buf, n, "%.*s.png", (int)len, base);
    return buf;
}

static double seconds_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void print_stats(const RenderStats *st, double parse_s)
{
    printf("parse_s=%.3f build_s=%.3f prims=%d ", parse_s, st->build_s, st->prims);
    printf("time_s=%.3f rel_stderr=%.6g spp=%d paths=%llu samples_per_s=%.0f density_lookups=%llu "
           "null_collisions=%llu real_collisions=%llu majorant_violations=%llu "
           "nan_discarded=%llu zero_pdf=%llu null_loop_capped=%llu null_ratio=%.4f "
           "lookups_per_path=%.3f ltuv=%.6g marched=%llu",
           st->time_s, st->rel_stderr, st->spp, (unsigned long long)st->paths,
           st->time_s > 0 ? (double)st->paths / st->time_s : 0.0,
           (unsigned long long)st->density_lookups, (unsigned long long)st->null_collisions,
           (unsigned long long)st->real_collisions, (unsigned long long)st->majorant_violations,
           (unsigned long long)st->nan_discarded, (unsigned long long)st->zero_pdf,
           (unsigned long long)st->null_loop_capped,
           st->null_collisions + st->real_collisions
               ? (double)st->null_collisions / (double)(st->null_collisions + st->real_collisions)
               : 0.0,
           st->paths ? (double)st->density_lookups / (double)st->paths : 0.0, st->ltuv,
           (unsigned long long)st->transmittances_marched);
    if (st->guide_rounds > 0)
        printf(" guide_rounds=%d guide_leaves=%d guide_samples=%llu guide_dropped=%llu "
               "guide_mib=%.2f training_s=%.3f guided_vertices=%llu split_copies=%llu "
               "window_kills=%llu nee_rouletted=%llu pixel_paths=%.3f",
               st->guide_rounds, st->guide_leaves, (unsigned long long)st->guide_samples,
               (unsigned long long)st->guide_samples_dropped,
               (double)st->guide_bytes / (1024.0 * 1024.0), st->training_s,
               (unsigned long long)st->guided_vertices, (unsigned long long)st->split_copies,
               (unsigned long long)st->window_kills, (unsigned long long)st->nee_rouletted,
               st->pixel_paths);
    putchar('\n');
}

/* The renderer says when anything was clamped, dropped or exceeded a bound. */
static void warn_counters(const RenderStats *st)
{
    if (st->majorant_grids > 0 && st->majorant_grid_cells < RENDER_GRID_CELLS)
        fprintf(stderr,
                "nullray: warning: %d media with majorant grids: their grids have %d cells "
                "along the longest axis instead of %d, to stay within %d MiB (an unbiased "
                "image, rendered more slowly)\n",
                st->majorant_grids, st->majorant_grid_cells, RENDER_GRID_CELLS, RENDER_GRID_MIB);
    if (st->majorant_violations)
        fprintf(stderr,
                "nullray: warning: %llu density lookups exceeded their majorant (worst "
                "sigma_t/majorant %.4g, in %s): the image may be biased\n",
                (unsigned long long)st->majorant_violations, st->worst_violation, st->worst_medium);
    if (st->nan_discarded)
        fprintf(stderr, "nullray: warning: %llu samples were not finite and were dropped\n",
                (unsigned long long)st->nan_discarded);
    if (st->samples_clamped)
        fprintf(stderr,
                "nullray: warning: %llu pixel samples were larger than %g and were clamped to it "
                "(the sums' range: the image is biased there)\n",
                (unsigned long long)st->samples_clamped, EXACT_SAMPLE_LIMIT);
    if (st->null_loop_capped)
        fprintf(stderr,
                "nullray: warning: %llu paths hit the limit of collisions per flight and were "
                "dropped\n",
                (unsigned long long)st->null_loop_capped);
}

/* nullray compare A B [--error-image FILE]: the error figures, and optionally the picture. */
static int compare_main(int argc, char **argv)
{
    const char *paths[2] = {NULL, NULL}, *error_image = NULL;
    int n_paths = 0, bad = 0;
    for (int i = 2; i < argc; i++) {
        if (!strcmp(argv[i], "--error-image") && i + 1 < argc)
            error_image = argv[++i];
        else if (argv[i][0] == '-' && argv[i][1] != '\0')
            bad = 1;
        else if (n_paths < 2)
            paths[n_paths++] = argv[i];
        else
            bad = 1;
    }
    if (bad || n_paths != 2) {
        fputs("usage: nullray compare A B [--error-image FILE.png]   (EXR or PFM images of the "
              "same size)\n",
              stderr);
        return EXIT_BAD_INPUT;
    }
    char err[512];
    Image *a = image_read(paths[0], err, sizeof err);
    if (!a) {
        fprintf(stderr, "nullray: %s\n", err);
        return EXIT_BAD_INPUT;
    }
    Image *b = image_read(paths[1], err, sizeof err);
    if (!b) {
        fprintf(stderr, "nullray: %s\n", err);
        image_free(a);
        return EXIT_BAD_INPUT;
    }
    ImageDiff d;
    int rc = image_compare_named(a, paths[0], b, paths[1], &d, err, sizeof err);
    if (rc == 0)
        printf("rmse=%.9g relmse=%.9g mean_a=%.9g mean_b=%.9g maxabs=%.9g max_block_rel=%.6g "
               "z_rms=%.6g max_block_abs=%.6g p95_abs=%.6g p99_abs=%.6g\n",
               d.rmse, d.relmse, d.mean_a, d.mean_b, d.maxabs, d.max_block_rel, d.z_rms,
               d.max_block_abs, d.p95_abs, d.p99_abs);
    else
        fprintf(stderr, "nullray: %s\n", err);
    int status = rc == 0 ? 0 : EXIT_BAD_INPUT;
    if (rc == 0 && error_image) {
        Image *map = image_new(a->width, a->height, 0);
        if (!map || image_error_map(a, b, map, err, sizeof err) != 0 ||
            image_write(map, error_image, 0, err, sizeof err) != 0) {
            fprintf(stderr, "nullray: %s\n", map ? err : "out of memory for the error image");
            status = 1;
        }
        image_free(map);
    }
    image_free(a);
    image_free(b);
    return status;
}

/* --to-pov: to stdout, or to a file written in place only when complete. */
static int write_pov(const Scene *scene, const Options *o)
{
    ExportOptions eo = {o->width > 0 ? o->width : 320, o->height > 0 ? o->height : 240, 100, 8,
                        scene->light_model == LIGHTS_PHYSICAL};
    if (!o->output) {
        export_pov(scene, &eo, stdout, o->quiet ? NULL : stderr);
        return fflush(stdout) == 0 ? 0 : 1;
    }
    char tmp[4096];
    snprintf(tmp, sizeof tmp, "%s.tmp%ld", o->output, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f) {
        fprintf(stderr, "nullray: cannot write '%s'\n", tmp);
        return 1;
    }
    export_pov(scene, &eo, f, o->quiet ? NULL : stderr);
    if (fclose(f) != 0 || rename(tmp, o->output) != 0) {
        remove(tmp);
        fprintf(stderr, "nullray: cannot write '%s'\n", o->output);
        return 1;
    }
    return 0;
}

/* --reference, --report-every, --report-file: the table goes to a temporary file that
 * end_report renames into place. Returns 0 or the exit status. */
static int start_report(const Options *o, Reporter *rep, char *tmp, size_t tmp_size)
{
    char err[512];
    rep->every_s = o->report_every;
    rep->lines = stdout;
    if (o->reference) {
        Image *ref = image_read(o->reference, err, sizeof err);
        if (!ref) {
            fprintf(stderr, "nullray: %s\n", err);
            return EXIT_BAD_INPUT;
        }
        rep->reference = ref;
    }
    if (o->report_file) {
        snprintf(tmp, tmp_size, "%s.tmp%ld", o->report_file, (long)getpid());
        rep->table = fopen(tmp, "w");
        if (!rep->table) {
            fprintf(stderr, "nullray: cannot write '%s'\n", tmp);
            image_free((Image *)rep->reference);
            return 1;
        }
    }
    if (reporter_start(rep, o->render.width, o->render.height, err, sizeof err) != 0) {
        fprintf(stderr, "nullray: --reference: %s\n", err);
        if (rep->table)
            fclose(rep->table), remove(tmp);
        image_free((Image *)rep->reference);
        return EXIT_BAD_INPUT;
    }
    return 0;
}

static int end_report(const Options *o, Reporter *rep, const char *tmp)
{
    int status = 0;
    if (rep->table && (fclose(rep->table) != 0 || rename(tmp, o->report_file) != 0)) {
        remove(tmp);
        fprintf(stderr, "nullray: cannot write '%s'\n", o->report_file);
        status = 1;
    }
    reporter_end(rep);
    image_free((Image *)rep->reference);
    return status;
}

/* nullray merge PIECE.exr... -o OUT [--keep-sums] [--exposure E] [--target-error E] [--stats]
 * [-q]: the pieces of one render (merge.h). */
static int merge_main(int argc, char **argv)
{
    MergeOptions mo = {0};
    const char **paths = calloc((size_t)argc, sizeof *paths);
    int n = 0, bad = !paths;
    for (int i = 2; i < argc && !bad; i++) {
        const char *a = argv[i], *value = i + 1 < argc ? argv[i + 1] : NULL;
        double v;
        if (!strcmp(a, "-o") && value) {
            mo.output = value, i++;
        } else if (!strcmp(a, "--keep-sums")) {
            mo.keep_sums = true;
        } else if (!strcmp(a, "--stats")) {
            mo.stats = true;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            mo.quiet = true;
        } else if ((!strcmp(a, "--exposure") || !strcmp(a, "--target-error")) && value &&
                   parse_number(value, a[2] == 'e' ? -64 : 0, 64, &v)) {
            *(a[2] == 'e' ? &mo.exposure : &mo.target_error) = v;
            i++;
        } else if (a[0] == '-' && a[1]) {
            bad = 1;
        } else {
            paths[n++] = a;
        }
    }
    if (bad || n < 1 || !mo.output) {
        fputs("usage: nullray merge PIECE.exr... -o OUT.exr [--keep-sums] [--exposure E] "
              "[--target-error E] [--stats] [-q]\n",
              stderr);
        free(paths);
        return EXIT_BAD_INPUT;
    }
    int status = merge_pieces(paths, n, &mo);
    free(paths);
    return status;
}

/* nullray bake-vdb SCENE OUT.vdb [--voxel SIZE]: the scene's first bounded medium as an
 * OpenVDB fog volume. */
static int bake_main(int argc, char **argv)
{
    const char *paths[2] = {NULL, NULL};
    double voxel = 0;
    int n_paths = 0, bad = 0;
    for (int i = 2; i < argc; i++) {
        char *end;
        if (!strcmp(argv[i], "--voxel") && i + 1 < argc) {
            voxel = strtod(argv[++i], &end);
            bad |= *end != '\0' || !(voxel > 0);
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            bad = 1;
        } else if (n_paths < 2) {
            paths[n_paths++] = argv[i];
        } else {
            bad = 1;
        }
    }
    if (bad || n_paths != 2) {
        fputs("usage: nullray bake-vdb SCENE OUT.vdb [--voxel SIZE]   (SIZE > 0; default: the "
              "medium's box over 128)\n",
              stderr);
        return EXIT_BAD_INPUT;
    }
    ParseOptions popt = {0};
    popt.diag = stderr;
    const char *pov_include = getenv("NULLRAY_POVRAY_INCLUDE");
    popt.pov_include_dir = pov_include && *pov_include ? pov_include : NULL;
    Scene *scene = parse_file(paths[0], &popt);
    if (!scene)
        return EXIT_BAD_INPUT;
    int status = bake_vdb(scene, paths[1], voxel, stderr);
    scene_free(scene);
    return status;
}

/* The frames an animation renders: POV-Ray's subset (+SF, +EF; its AnimationProcessing),
 * where a value in (0, 1) is a fraction of the frames and any other a frame number, clamped
 * to the animation. */
static void subset_frames(const Options *o, int *first, int *last)
{
    int count = o->final_frame - o->initial_frame + 1;
    *first = o->initial_frame;
    *last = o->final_frame;
    if (o->subset_given[0]) {
        double v = fmax(o->subset[0], 0);
        *first = v == 0 || v >= 1 ? (int)v : (int)(count * v);
        if (*first < o->initial_frame)
            *first = o->initial_frame;
    }
    if (o->subset_given[1]) {
        double v = fmax(o->subset[1], 0);
        *last = v == 0 || v >= 1 ? (int)v : (int)(count * v);
        if (*last < *first)
            *last = *first;
        if (*last > o->final_frame)
            *last = o->final_frame;
    }
}

/* An animation frame's file, as POV-Ray names it: the frame number, zero-padded to as many
 * digits as the final frame has, before the extension ("cloud.png" -> "cloud07.png"). */
static void frame_name(const char *out, int frame, int digits, char *buf, size_t n)
{
    const char *slash = strrchr(out, '/'), *dot = strrchr(out, '.');
    if (!dot || (slash && dot < slash))
        dot = out + strlen(out);
    snprintf(buf, n, "%.*s%0*d%s", (int)(dot - out), out, digits, frame, dot);
}

/* Reads the scene (at o->frame of an animation) and renders it to out: the whole of a run
 * without frames, one frame of an animation. Returns the exit status. */
static int render_one(Options *o, const char *out)
{
    int status = 0;
    const RenderRegion *crop = &o->render.region;
    bool cropped = crop->x1 > 0, piece = cropped || o->samples_given;
    ParseOptions popt = {0};
    popt.diag = stderr;
    popt.quiet_warnings = o->quiet;
    popt.lib_dirs = o->lib_dirs;
    popt.n_lib_dirs = o->n_lib_dirs;
    /* POV-Ray's include folder elsewhere, or (tests) hidden */
    const char *pov_include = getenv("NULLRAY_POVRAY_INCLUDE");
    popt.pov_include_dir = pov_include && *pov_include ? pov_include : NULL;
    popt.image_width = o->width;
    popt.image_height = o->height;
    popt.strict = o->strict;
    popt.max_loop_iterations = o->max_loop_iterations;
    if (o->animation) { /* POV-Ray's animation values (its INI Initial_Frame ... Final_Clock) */
        popt.clock_on = 1;
        popt.initial_frame = o->initial_frame;
        popt.final_frame = o->final_frame;
        popt.initial_clock = o->initial_clock;
        popt.final_clock = o->final_clock;
        popt.frame_number = o->frame;
        popt.clock_delta =
            o->final_frame > o->initial_frame
                ? (o->final_clock - o->initial_clock) / (o->final_frame - o->initial_frame)
                : 0.0;
        popt.clock = o->initial_clock + popt.clock_delta * (o->frame - o->initial_frame);
    }
    if (o->clock_given) {
        popt.clock_on = 1;
        popt.clock = o->clock;
    }
    double parse_start = seconds_now();
    Scene *scene = parse_file(o->scene_path, &popt);
    if (!scene)
        return EXIT_BAD_INPUT;
    double parse_s = seconds_now() - parse_start;
    if (o->lights)
        scene->light_model = o->lights == 2 ? LIGHTS_PHYSICAL : LIGHTS_POV;
    if (o->dump)
        scene_dump(scene, stdout);
    if (o->check && !o->quiet && !o->dump)
        summary(o->scene_path, scene);
    if (o->to_pov) {
        status = write_pov(scene, o);
        scene_free(scene);
        return status;
    }
    if (o->check || o->dump) {
        scene_free(scene);
        return 0;
    }
    o->render.progress = !o->quiet;
    char settings[1024] = ""; /* made when a checkpoint needs it: it reads the library files */
    if (o->resume_path || o->checkpoint_s > 0 || piece)
        checkpoint_settings(scene, &o->render, &popt, settings, sizeof settings);
    Image *img = NULL;
    RenderSums sums = {o->render.first_sample, 0, 0, NULL, NULL, NULL};
    if (o->resume_path) {
        RenderRegion whole = {0, 0, o->render.width, o->render.height};
        img = checkpoint_read(o->resume_path, settings, cropped ? crop : &whole, &sums);
        if (img && o->samples_given && sums.first != o->render.first_sample) {
            fprintf(stderr,
                    "nullray: cannot resume '%s' with --samples %d:%d: its samples start at %d\n",
                    o->resume_path, o->render.first_sample, o->render.spp, sums.first);
            image_free(img);
            img = NULL;
        }
        if (!img) {
            scene_free(scene);
            return EXIT_BAD_INPUT;
        }
    } else {
        int w = cropped ? crop->x1 - crop->x0 : o->render.width,
            h = cropped ? crop->y1 - crop->y0 : o->render.height;
        img = image_new(w, h, 1);
        /* an EXR keeps the sums when asked to, or when a signal ends the render early */
        if (img && image_type_keeps_sums(out) && image_add_sums(img) != 0) {
            image_free(img);
            img = NULL;
        }
        if (!img) {
            size_t pixels = (size_t)w * (size_t)h;
            fprintf(stderr, "nullray: out of memory for an image of %d x %d pixels (%.1f GiB)\n", w,
                    h, (double)pixels * (6 * sizeof(float) + 9 * sizeof(ExactSum)) / (1 << 30));
            scene_free(scene);
            return 1;
        }
        if (cropped) {
            img->display_width = o->render.width, img->display_height = o->render.height;
            img->origin_x = crop->x0, img->origin_y = crop->y0;
        }
        sums.sum = img->sums[0], sums.sum2 = img->sums[1], sums.sum_odd = img->sums[2];
    }
    if (piece && !image_type_keeps_sums(out) && !o->quiet)
        fprintf(stderr,
                "nullray: warning: '%s' holds no sums, so it cannot be merged with other pieces "
                "(write .exr for that)\n",
                out);
    if (img->sums[0])
        o->render.sums = &sums;
    if ((o->render.target_error > 0 || o->render.time_s > 0) && !o->spp_given)
        o->render.spp = 1000000; /* the target or the time decides, not the default 64 */
    Reporter rep = {0};
    char report_tmp[4096];
    bool reporting = o->reference || o->report_every > 0 || o->report_file;
    if (reporting) {
        status = start_report(o, &rep, report_tmp, sizeof report_tmp);
        if (status) {
            image_free(img);
            scene_free(scene);
            return status;
        }
        o->render.on_pass = reporter_pass;
        o->render.on_pass_ctx = &rep;
    }
    Checkpoint cp = {o->checkpoint_s,
                     0,
                     out,
                     img,
                     settings,
                     scene->assumed_gamma,
                     o->render.sampler,
                     o->quiet,
                     false,
                     o->render.on_pass,
                     o->render.on_pass_ctx};
    if (o->checkpoint_s > 0) {
        o->render.on_pass = checkpoint_pass;
        o->render.on_pass_ctx = &cp;
    }
    if (o->resume_path && !o->quiet)
        fprintf(stderr, "nullray: resuming '%s' from %d samples per pixel%s\n", o->resume_path,
                sums.passes, sums.passes >= o->render.spp ? ", which are all it asks for" : "");
    RenderStats st;
    rep.working_gamma = scene->assumed_gamma;
    /* SIGINT and SIGTERM end the render after the pass in flight, and the image so far is
     * written (until then, and while it is written, they wait: interrupt.h) */
    Interrupt intr;
    o->render.interrupt = interrupt_start(&intr, o->quiet) ? &intr.signal : NULL;
    status = render(scene, &o->render, img->rgb, img->variance, &st) == 0 ? 0 : 1;
    img->spp = st.spp;
    /* the render is in the scene's working space; files hold linear values (POV-Ray's) */
    image_working_to_linear(img, scene->assumed_gamma);
    /* The sums go into the file with --checkpoint and --resume, and when a signal stopped the
     * render (so that --resume can finish it); otherwise the image is the image alone. */
    bool keep_sums =
        o->checkpoint_s > 0 || o->resume_path || piece || atomic_load(&intr.signal) != 0;
    if (keep_sums && img->sums[0] && !settings[0])
        checkpoint_settings(scene, &o->render, &popt, settings, sizeof settings);
    scene_free(scene);
    if (reporting && end_report(o, &rep, report_tmp) != 0)
        status = 1;
    if (keep_sums && img->sums[0]) {
        free(img->settings);
        img->settings = NULL;
        if (!checkpoint_set_header(img, &sums, settings)) {
            fputs("nullray: out of memory\n", stderr);
            status = 1;
        }
    } else {
        for (int i = 0; i < IMAGE_N_SUMS; i++)
            free(img->sums[i]), img->sums[i] = NULL;
    }
    if (status == 0 && o->render.target_error > 0 && !o->quiet)
        fprintf(stderr,
                "nullray: target error %g %s: relative standard error %.4g after %d spp, %.2f s\n",
                o->render.target_error,
                st.spp >= RENDER_MIN_PASSES && st.rel_stderr <= o->render.target_error
                    ? "reached"
                    : "not reached",
                st.rel_stderr, st.spp, st.time_s);
    if (status == 0) {
        char err[512];
        if (image_write(img, out, o->exposure, err, sizeof err) != 0) {
            fprintf(stderr, "nullray: %s\n", err);
            status = 1;
        }
    }
    if (status == 0) {
        if (!o->quiet)
            warn_counters(&st);
        if (o->stats)
            print_stats(&st, parse_s);
    }
    int stopped = interrupt_status(&intr);
    if (stopped && status == 0) { /* the shell's status for the signal, the image written */
        fprintf(stderr, "nullray: %s after %d samples per pixel: the image so far is in %s\n",
                stopped == 128 + SIGINT ? "interrupted" : "terminated", st.spp, out);
        status = stopped;
    } else if (stopped) {
        status = stopped;
    }
    interrupt_stop(&intr);
    image_free(img);
    return status;
}

int main(int argc, char **argv)
{
    /* past a file size limit (a full disk's stand-in), a write then fails with EFBIG and is
     * reported, instead of the signal killing the process with a partial file */
    signal(SIGXFSZ, SIG_IGN);
    if (argc > 1 && !strcmp(argv[1], "compare"))
        return compare_main(argc, argv);
    if (argc > 1 && !strcmp(argv[1], "bake-vdb"))
        return bake_main(argc, argv);
    if (argc > 1 && !strcmp(argv[1], "merge"))
        return merge_main(argc, argv);
    Options o = {0};
    o.render.spp = 64;
    o.render.max_depth = 256;
    o.render.integrator = INTEGRATOR_MIS;
    o.frame = INT32_MIN; /* not given */
    o.initial_frame = o.final_frame = 1;
    o.final_clock = 1;
    int status = parse_args(argc, argv, &o);
    if (status >= 0)
        return status;
    if (o.output && !o.check && !o.dump && !o.to_pov && !image_type_known(o.output)) {
        /* before the scene is read or rendered: a name refused after the render loses it */
        fprintf(stderr, "nullray: cannot write '%s': unknown image type (use .exr, .png or .pfm)\n",
                o.output);
        return 1;
    }
    if (!o.check && !o.dump && !o.to_pov && o.width > 0 && o.height > 0 &&
        (long long)o.width * o.height > IMAGE_MAX_PIXELS) {
        fprintf(stderr,
                "nullray: an image of %d x %d pixels is larger than nullray renders (%ld pixels "
                "at most)\n",
                o.width, o.height, (long)IMAGE_MAX_PIXELS);
        return EXIT_BAD_INPUT;
    }
    o.render.width = o.width > 0 ? o.width : 320;
    o.render.height = o.height > 0 ? o.height : 240;
    if (!o.check && !o.dump && !o.to_pov && (status = resolve_region(&o)) >= 0)
        return status;
    if (o.render.region.x1 > 0 && o.reference) {
        fputs("nullray: --reference compares whole images: merge the pieces, then compare\n",
              stderr);
        return EXIT_BAD_INPUT;
    }
    bool in_place = !o.output && o.resume_path; /* the checkpoint goes on in its own file */
    if (in_place)
        o.output = o.resume_path;
    if (o.checkpoint_s > 0 && !image_type_keeps_sums(o.output)) {
        fputs("nullray: --checkpoint needs an .exr output (-o FILE.exr): its sums are kept in "
              "the file's extra channels\n",
              stderr);
        return EXIT_BAD_INPUT;
    }
    char name[4096];
    const char *out = o.output ? o.output : default_output(o.scene_path, name, sizeof name);
    bool rendering = !o.check && !o.dump && !o.to_pov;
    if (rendering) {
        char err[4096 + 256];
        if (!folder_takes_files(out, err, sizeof err)) { /* before hours of rendering */
            fprintf(stderr, "nullray: %s\n", err);
            return 1;
        }
    }
    /* An animation renders every frame (of the subset +SF +EF), or the one --frame names, each
     * to its own file numbered as POV-Ray numbers them; anything else reads one frame. */
    int first = o.frame, last = o.frame;
    if (rendering && o.animation && !o.frame_given)
        subset_frames(&o, &first, &last);
    bool numbered = rendering && o.animation && o.final_frame > o.initial_frame && !in_place;
    if (o.resume_path && last > first) {
        fputs("nullray: --resume goes on with one frame: name it with --frame\n", stderr);
        return EXIT_BAD_INPUT;
    }
    int digits = 1;
    for (int f = o.final_frame; f >= 10; f /= 10)
        digits++;
    for (int f = first; f <= last && status <= 0; f++) {
        char frame_out[4096 + 16];
        o.frame = f;
        if (numbered)
            frame_name(out, f, digits, frame_out, sizeof frame_out);
        status = render_one(&o, numbered ? frame_out : out);
    }
    return status;
}
