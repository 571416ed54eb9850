/* replay.c: the fuzz harness (fuzz_parse.c) without libFuzzer, for `make check`: every file
 * of the regression corpus (tests/fuzz/corpus, or the files and folders named on the command
 * line) goes through LLVMFuzzerTestOneInput once, reported in TAP, one line per input. A
 * crash or a sanitizer report (in the _san build) stops the run short of its plan, which the
 * driver counts as an error; so does the alarm, on a hang. The inputs are the fuzzer's
 * findings and a sample of its corpus (tests/fuzz/README.md). */
#include "config.h"

#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

enum { TIME_LIMIT_S = 300, MAX_INPUT_BYTES = 1 << 20 };

typedef struct Paths {
    char **v;
    size_t n, cap;
} Paths;

static void add_path(Paths *ps, const char *path)
{
    if (ps->n == ps->cap) {
        ps->cap = ps->cap ? ps->cap * 2 : 256;
        char **bigger = realloc(ps->v, ps->cap * sizeof *ps->v);
        if (!bigger) {
            perror("replay");
            exit(99);
        }
        ps->v = bigger;
    }
    ps->v[ps->n++] = strdup(path);
}

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* A file, or a folder's files (not its dot files) in name order, so that a failure names the
 * same input every time. */
static void collect(Paths *ps, const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        printf("Bail out! no such file or folder: %s\n", path);
        exit(99);
    }
    if (!S_ISDIR(st.st_mode)) {
        add_path(ps, path);
        return;
    }
    DIR *d = opendir(path);
    if (!d) {
        printf("Bail out! cannot read the folder %s\n", path);
        exit(99);
    }
    size_t first = ps->n;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        if (e->d_name[0] == '.')
            continue;
        char full[4096];
        snprintf(full, sizeof full, "%s/%s", path, e->d_name);
        add_path(ps, full);
    }
    closedir(d);
    qsort(ps->v + first, ps->n - first, sizeof *ps->v, compare_names);
}

int main(int argc, char **argv)
{
    alarm(TIME_LIMIT_S); /* a hang is a failure, not a stuck suite */
    Paths ps = {0};
    if (argc > 1) {
        for (int i = 1; i < argc; i++)
            collect(&ps, argv[i]);
    } else {
        const char *top = getenv("top_srcdir");
        char dir[4096];
        snprintf(dir, sizeof dir, "%s/tests/fuzz/corpus", top ? top : ".");
        collect(&ps, dir);
    }
    if (ps.n == 0) {
        puts("Bail out! the regression corpus is empty");
        return 99;
    }
    static uint8_t buf[MAX_INPUT_BYTES];
    printf("1..%zu\n", ps.n);
    fflush(stdout);
    for (size_t i = 0; i < ps.n; i++) {
        FILE *f = fopen(ps.v[i], "rb");
        size_t n = f ? fread(buf, 1, sizeof buf, f) : 0;
        if (!f) {
            printf("not ok %zu - %s (cannot open)\n", i + 1, ps.v[i]);
            continue;
        }
        fclose(f);
        LLVMFuzzerTestOneInput(buf, n);
        /* the name without the folder: the input's hash, or what the finding was */
        const char *slash = strrchr(ps.v[i], '/');
        printf("ok %zu - %s\n", i + 1, slash ? slash + 1 : ps.v[i]);
        fflush(stdout);
        free(ps.v[i]);
    }
    free(ps.v);
    return 0;
}
