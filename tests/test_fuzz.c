/* test_fuzz.c: no input, however malformed, crashes the parser, makes it loop or leaks (the
 * sanitized build of this test checks the last two). Mutates the shipped scenes and throws
 * token soup at the parser with a fixed seed, so a failure reproduces; every scene that does
 * parse must dump, and parse the same way twice. An alarm turns a hang into a failure. */
#include "config.h"

#include <dirent.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "parse.h"

enum { MAX_SEEDS = 64, MUTATIONS = 20000, SOUP = 6000, TIME_LIMIT_S = 240 };

static char *seeds[MAX_SEEDS];
static int n_seeds;
static char scene_dir[4096];

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;

static uint32_t rnd(void)
{
    /* xorshift64*: enough for fuzzing, fixed seed for reproducible failures */
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (uint32_t)((rng_state * 2685821657736338717ull) >> 32);
}

static const char *const vocabulary[] = {
    "{",
    "}",
    "(",
    ")",
    "<",
    ">",
    "[",
    "]",
    ",",
    ";",
    ".",
    "#declare A =",
    "#local B =",
    "#if (",
    "#ifdef (",
    "#else",
    "#elseif (1)",
    "#end",
    "#include \"common.inc\"",
    "#macro M(a)",
    "#version",
    "#default {",
    "sphere",
    "box",
    "plane",
    "cylinder",
    "union",
    "difference",
    "intersection",
    "merge",
    "inverse",
    "clipped_by {",
    "torus { 1, 0.2 }",
    "prism { 0, 1, 4, <0, 0>, <1, 0>, <0, 1>, <0, 0> }",
    "lathe",
    "sor",
    "blob { sphere { 0, 1, 1 } }",
    "isosurface { function { x }",
    "text { ttf \"timrom.ttf\" \"a\" 1, 0 }",
    "height_field",
    "polygon",
    "poly",
    "superellipsoid",
    "sphere_sweep",
    "bicubic_patch",
    "ovus",
    "mesh { triangle { 0, x, y } }",
    "mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 2> } }",
    "inside_vector",
    "smooth_triangle",
    "density_file vdb \"none.vdb\"",
    "object",
    "camera",
    "light_source",
    "media",
    "density",
    "function",
    "function(a, b)",
    "pigment",
    "finish",
    "texture",
    "interior",
    "rgb",
    "rgbft",
    "color",
    "red",
    "x",
    "y",
    "z",
    "pi",
    "A",
    "B",
    "F(",
    "M(",
    "select(",
    "min(",
    "sqrt(",
    "1",
    "0",
    "-1",
    "1e300",
    "2.5",
    "\"s\"",
    "translate",
    "rotate",
    "scale",
    "matrix",
    "spherical",
    "gradient",
    "density_map {",
    "[0 rgb 1]",
    "hollow",
    "spotlight",
    "radius",
    "scattering {",
    "+",
    "-",
    "*",
    "/",
    "=",
    "!=",
    "&",
    "|",
    "?",
    ":",
    "!",
    "/*",
    "*/",
    "//",
    "\n",
    "bozo",
    "@",
    "^",
    "\x01",
};

static char *parse_and_dump(const char *text, int *ok)
{
    char *msg = NULL;
    size_t msg_len = 0;
    FILE *diag = open_memstream(&msg, &msg_len);
    ParseOptions opt = {0};
    opt.diag = diag;
    opt.quiet_warnings = 1;
    opt.pov_include_dir = scene_dir; /* so #include "common.inc" resolves */
    Scene *s = parse_string("fuzz.nsc", text, &opt);
    fclose(diag);
    /* a rejected scene always says why, and never by an internal error */
    if (!s && (msg_len == 0 || strstr(msg, "internal error"))) {
        print_error("bad or missing message for:\n%s\n--- message:\n%s\n", text, msg);
        free(msg);
        fail();
    }
    free(msg);
    *ok = s != NULL;
    if (!s)
        return NULL;
    char *dump = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&dump, &len);
    scene_dump(s, out);
    fclose(out);
    scene_free(s);
    return dump;
}

static void check_one(const char *text)
{
    int ok1, ok2;
    char *a = parse_and_dump(text, &ok1);
    char *b = parse_and_dump(text, &ok2);
    assert_int_equal(ok1, ok2);
    if (ok1)
        assert_string_equal(a, b);
    free(a);
    free(b);
}

static char *mutate(const char *seed)
{
    size_t n = strlen(seed), cap = n * 2 + 4096;
    char *s = malloc(cap);
    memcpy(s, seed, n + 1);
    int k = 1 + (int)(rnd() % 8);
    for (int m = 0; m < k; m++) {
        size_t pos = n ? rnd() % (n + 1) : 0;
        switch (rnd() % 6) {
        case 0: /* replace a byte */
            if (pos < n)
                s[pos] = (char)(rnd() % 128);
            break;
        case 1: { /* insert a token from the vocabulary */
            const char *w = vocabulary[rnd() % (sizeof vocabulary / sizeof *vocabulary)];
            size_t wl = strlen(w);
            if (n + wl + 2 < cap) {
                memmove(s + pos + wl + 1, s + pos, n - pos + 1);
                memcpy(s + pos, w, wl);
                s[pos + wl] = ' ';
                n += wl + 1;
            }
        } break;
        case 2: { /* delete a range */
            size_t len = rnd() % 16;
            if (pos + len > n)
                len = n - pos;
            memmove(s + pos, s + pos + len, n - pos - len + 1);
            n -= len;
        } break;
        case 3: { /* duplicate a range */
            size_t len = rnd() % 64;
            if (pos + len > n)
                len = n - pos;
            if (n + len + 1 < cap) {
                memmove(s + pos + len, s + pos, n - pos + 1);
                n += len;
            }
        } break;
        case 4: /* truncate */
            s[pos] = '\0';
            n = pos;
            break;
        default: /* swap two bytes */
            if (n > 1) {
                size_t q = rnd() % n;
                if (pos < n) {
                    char c = s[pos];
                    s[pos] = s[q];
                    s[q] = c;
                }
            }
            break;
        }
    }
    return s;
}

static void mutated_scenes_never_crash(void **state)
{
    (void)state;
    assert_true(n_seeds > 0);
    for (int i = 0; i < MUTATIONS; i++) {
        char *s = mutate(seeds[i % n_seeds]);
        check_one(s);
        free(s);
    }
}

static void token_soup_never_crashes(void **state)
{
    (void)state;
    char buf[8192];
    for (int i = 0; i < SOUP; i++) {
        size_t n = 0;
        int tokens = 1 + (int)(rnd() % 120);
        for (int t = 0; t < tokens; t++) {
            const char *w = vocabulary[rnd() % (sizeof vocabulary / sizeof *vocabulary)];
            size_t wl = strlen(w);
            if (n + wl + 2 >= sizeof buf)
                break;
            memcpy(buf + n, w, wl);
            n += wl;
            buf[n++] = ' ';
        }
        buf[n] = '\0';
        check_one(buf);
    }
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
    size_t got = fread(s, 1, (size_t)n, f);
    s[got] = '\0';
    fclose(f);
    return s;
}

/* A scene that imports a big mesh (the bunny: 0.4 s a parse) would spend the whole time
 * budget loading it: its mutations read a tetrahedron instead, written beside the scenes'
 * copies in a temporary folder. The parser is fuzzed here, not OpenMesh. */
static char small_mesh[4200];

static char *small_meshes(char *text)
{
    const char *big = "\"/usr/share/glmark2/models/bunny.obj\"";
    char *at = strstr(text, big);
    if (!at || !small_mesh[0])
        return text;
    size_t head = (size_t)(at - text), bl = strlen(big), sl = strlen(small_mesh);
    char *out = malloc(strlen(text) - bl + sl + 3);
    memcpy(out, text, head);
    sprintf(out + head, "\"%s\"%s", small_mesh, at + bl);
    free(text);
    return small_meshes(out);
}

int main(void)
{
    const char *tmp = getenv("TMPDIR");
    char dir_buf[4096];
    snprintf(dir_buf, sizeof dir_buf, "%s/nullray-fuzz-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (mkdtemp(dir_buf)) {
        snprintf(small_mesh, sizeof small_mesh, "%s/tet.obj", dir_buf);
        FILE *f = fopen(small_mesh, "w");
        if (f) {
            fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n", f);
            fclose(f);
        } else {
            small_mesh[0] = '\0';
        }
    }
    const char *top = getenv("top_srcdir");
    snprintf(scene_dir, sizeof scene_dir, "%s/scenes", top ? top : ".");
    DIR *d = opendir(scene_dir);
    if (d) {
        struct dirent *e;
        while ((e = readdir(d)) && n_seeds < MAX_SEEDS) {
            size_t l = strlen(e->d_name);
            if (l > 4 &&
                (!strcmp(e->d_name + l - 4, ".nsc") || !strcmp(e->d_name + l - 4, ".inc"))) {
                char path[8192];
                snprintf(path, sizeof path, "%s/%s", scene_dir, e->d_name);
                char *text = slurp(path);
                if (text)
                    seeds[n_seeds++] = small_meshes(text);
            }
        }
        closedir(d);
    }
    alarm(TIME_LIMIT_S);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(mutated_scenes_never_crash),
        cmocka_unit_test(token_soup_never_crashes),
    };
    int failed = cmocka_run_group_tests_name("fuzz", tests, NULL, NULL);
    for (int i = 0; i < n_seeds; i++)
        free(seeds[i]);
    if (small_mesh[0]) {
        remove(small_mesh);
        rmdir(dir_buf);
    }
    return failed;
}
