/* test_errors.c: every malformed scene in tests/bad_input.txt gets exactly the message written
 * there (file:line:col, the source line, the caret) and the parser returns no scene; cases
 * marked "warns" must parse and print exactly the given warnings. Run twice by `make check`:
 * once as is and once under AddressSanitizer/UBSan, which also proves no case leaks.
 *
 * bad_input.txt format:
 *   === case name
 *   --- file NAME        (the first file is the one parsed; more files may follow)
 *   ...lines...
 *   --- expect           (parse must fail with exactly this output)   or   --- warns
 *   ...lines... */
#include "config.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "parse.h"
#include "support.h"

enum { MAX_FILES = 40, MAX_CASES = 512 };

typedef struct Case {
    char *name;
    int n_files;
    char *file_name[MAX_FILES];
    char *file_text[MAX_FILES];
    char *expect;
    int should_fail;
} Case;

static char *dup_range(const char *a, const char *b)
{
    char *s = malloc((size_t)(b - a) + 1);
    memcpy(s, a, (size_t)(b - a));
    s[b - a] = '\0';
    return s;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (fread(s, 1, (size_t)n, f) != (size_t)n)
        n = 0;
    s[n] = '\0';
    fclose(f);
    return s;
}

/* Splits the file into cases; returns the count. */
static int load_cases(char *text, Case *cases)
{
    int n = -1;
    char **body_owner = NULL;
    const char *body_start = NULL;
    for (char *line = text; *line;) {
        char *end = strchr(line, '\n');
        char *next_line = end ? end + 1 : line + strlen(line);
        int is_header = strncmp(line, "=== ", 4) == 0 || strncmp(line, "--- ", 4) == 0;
        if (is_header && body_owner) {
            *body_owner = dup_range(body_start, line);
            body_owner = NULL;
        }
        if (strncmp(line, "=== ", 4) == 0) {
            n++;
            memset(&cases[n], 0, sizeof cases[n]);
            cases[n].name = dup_range(line + 4, end ? end : next_line);
        } else if (n >= 0 && strncmp(line, "--- file ", 9) == 0) {
            Case *c = &cases[n];
            c->file_name[c->n_files] = dup_range(line + 9, end ? end : next_line);
            body_owner = &c->file_text[c->n_files++];
            body_start = next_line;
        } else if (n >= 0 &&
                   (strncmp(line, "--- expect", 10) == 0 || strncmp(line, "--- warns", 9) == 0)) {
            cases[n].should_fail = line[4] == 'e';
            body_owner = &cases[n].expect;
            body_start = next_line;
        }
        line = next_line;
    }
    if (body_owner)
        *body_owner = dup_range(body_start, body_start + strlen(body_start));
    return n + 1;
}

static void write_file(const char *name, const char *text)
{
    FILE *f = fopen(name, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void run_case(void **state)
{
    Case *c = *state;
    char dir[TEMP_DIR_CAP];
    temp_dir(dir, "nullray-bad");
    char cwd[4096];
    assert_non_null(getcwd(cwd, sizeof cwd));
    assert_int_equal(chdir(dir), 0);
    for (int i = 0; i < c->n_files; i++)
        write_file(c->file_name[i], c->file_text[i]);

    char *got = NULL;
    size_t got_len = 0;
    FILE *diag = open_memstream(&got, &got_len);
    ParseOptions opt = {0};
    opt.diag = diag;
    opt.max_loop_iterations = 100000; /* so that the runaway loop case stops quickly */
    opt.strict = strstr(c->file_text[0], "// nullray: --strict") != NULL;
    Scene *scene = parse_file(c->file_name[0], &opt);
    fclose(diag);

    for (int i = 0; i < c->n_files; i++)
        unlink(c->file_name[i]);
    assert_int_equal(chdir(cwd), 0);
    rmdir(dir);

    int ok_result = c->should_fail ? scene == NULL : scene != NULL;
    scene_free(scene);
    if (!ok_result || strcmp(got, c->expect) != 0) {
        print_error("case '%s': expected %s with\n%s--- but got %s with\n%s---\n", c->name,
                    c->should_fail ? "failure" : "success", c->expect,
                    scene || !c->should_fail ? "a result" : "failure", got);
        free(got);
        fail();
    }
    free(got);
}

int main(void)
{
    const char *top = getenv("top_srcdir");
    char path[4096];
    snprintf(path, sizeof path, "%s/tests/bad_input.txt", top ? top : ".");
    char *text = slurp(path);
    if (!text) {
        fprintf(stderr, "cannot read %s\n", path);
        return 1;
    }
    static Case cases[MAX_CASES];
    int n = load_cases(text, cases);
    struct CMUnitTest *tests = calloc((size_t)n, sizeof *tests);
    for (int i = 0; i < n; i++) {
        tests[i].name = cases[i].name;
        tests[i].test_func = run_case;
        tests[i].initial_state = &cases[i];
    }
    int failed = _cmocka_run_group_tests("bad_input", tests, (size_t)n, NULL, NULL);
    for (int i = 0; i < n; i++) {
        free(cases[i].name);
        free(cases[i].expect);
        for (int j = 0; j < cases[i].n_files; j++) {
            free(cases[i].file_name[j]);
            free(cases[i].file_text[j]);
        }
    }
    free(tests);
    free(text);
    return failed;
}
