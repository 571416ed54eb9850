/* fuzz_parse.c: one fuzz input through the whole front end: the lexer, the parser with its
 * directive layer (macros, loops, #include, #read from an in-memory file set) and the function
 * compiler; then every density and isosurface function the scene compiled is evaluated and
 * bounded, and the scene is dumped. libFuzzer calls LLVMFuzzerTestOneInput (`make fuzz`);
 * tests/fuzz/replay.c calls it on the regression corpus in `make check`.
 *
 * An input is a scene, optionally followed by files it may include or read, each starting at
 * a line "//@file NAME" (NAME: letters, digits, '.', '_', '-'). The parse is sandboxed
 * (parse.h): nothing is written, nothing but those files and POV-Ray's include folder read. */
#include "config.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "expr.h"
#include "parse.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

enum {
    MAX_FILES = 8,
    MAX_NAME = 64,
    /* small enough that every input parses in well under a second under ASan */
    FUZZ_LOOP_ITERATIONS = 20000,
    FUZZ_MEMORY_MIB = 128
};

static const char FILE_MARK[] = "//@file ";

/* Splits text (NUL-terminated, writable) at its file marks: the scene is files[0]. */
static int split_files(char *text, size_t size, ParseFile *files, char names[][MAX_NAME])
{
    int n = 1;
    files[0] = (ParseFile){"fuzz.pov", text, size};
    char *at = text;
    while (n < MAX_FILES && (at = strstr(at, FILE_MARK)) != NULL) {
        if (at != text && at[-1] != '\n') {
            at += sizeof FILE_MARK - 1;
            continue;
        }
        char *name = at + sizeof FILE_MARK - 1;
        size_t len = strspn(name, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                  "0123456789._-");
        if (len == 0 || len >= MAX_NAME || (name[len] != '\n' && name[len] != '\0')) {
            at = name;
            continue;
        }
        ParseFile *prev = &files[n - 1];
        prev->len = (size_t)(at - prev->text);
        *at = '\0'; /* the previous file ends at the mark */
        memcpy(names[n], name, len);
        names[n][len] = '\0';
        char *body = name[len] ? name + len + 1 : name + len;
        files[n] = (ParseFile){names[n], body, size - (size_t)(body - text)};
        n++;
        at = body;
    }
    return n;
}

/* A compiled function at a few points, and its interval bound over a box around them: the
 * evaluator and the bounder meet the same code the renderer would give them. */
static void exercise_program(const Program *prog)
{
    static const double points[][3] = {{0, 0, 0}, {0.5, -0.25, 1}, {-3, 7, 1e3}, {1e-300, 0, -1}};
    volatile double sink = 0;
    for (size_t i = 0; prog && i < sizeof points / sizeof *points; i++) {
        sink += program_eval(prog, points[i]);
        Interval box[3];
        for (int k = 0; k < 3; k++)
            box[k] = (Interval){points[i][k] - 0.5, points[i][k] + 0.5, false};
        Interval b = program_bound(prog, box);
        sink += b.lo + b.hi;
    }
    (void)sink;
}

static void exercise_media(const Media *m, int n)
{
    for (int i = 0; i < n; i++)
        for (int k = 0; k < m[i].n_density; k++)
            if (m[i].density[k].pattern == DENSITY_FUNCTION)
                exercise_program(m[i].density[k].function);
}

static void exercise_objects(const Object *o, int n)
{
    for (int i = 0; i < n; i++) {
        if (o[i].kind == OBJECT_ISOSURFACE)
            exercise_program(o[i].shape.iso.function);
        exercise_media(o[i].interior.media, o[i].interior.n_media);
        exercise_objects(o[i].children, o[i].n_children);
        exercise_objects(o[i].clip, o[i].n_clip);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    ParseFile files[MAX_FILES];
    char names[MAX_FILES][MAX_NAME];
    ParseOptions opt = {0};
    opt.quiet_warnings = 1;
    opt.max_loop_iterations = FUZZ_LOOP_ITERATIONS;
    opt.memory_limit_mib = FUZZ_MEMORY_MIB;
    opt.sandbox = 1;
    opt.n_files = split_files(text, size, files, names);
    opt.files = files;
    Scene *scene = parse_string("fuzz.pov", files[0].text, &opt);
    if (scene) {
        exercise_media(scene->atmosphere, scene->n_atmosphere);
        exercise_objects(scene->objects, scene->n_objects);
        FILE *sink = fopen("/dev/null", "w");
        if (sink) {
            scene_dump(scene, sink);
            fclose(sink);
        }
        scene_free(scene);
    }
    free(text);
    return 0;
}
