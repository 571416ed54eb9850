/* support.h: what the C tests share: parsing a scene from a string, failing the test with
 * the parser's own message when it does not parse. */
#ifndef NR_TEST_SUPPORT_H
#define NR_TEST_SUPPORT_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "parse.h"

/* POV-Ray's include folder as nullray finds it (NULLRAY_POVRAY_INCLUDE, else the default), and
 * POV-Ray itself (POVRAY, else povray on the PATH): a test that needs either skips without it.
 * tests/no-povray.sh hides both to check that those tests do skip. */
static inline const char *pov_include_dir(void)
{
    const char *d = getenv("NULLRAY_POVRAY_INCLUDE");
    return d && *d ? d : PARSE_POV_INCLUDE_DIR;
}

/* the path of a file in POV-Ray's include folder, in buf */
static inline const char *pov_include_file(char *buf, size_t size, const char *name)
{
    snprintf(buf, size, "%s/%s", pov_include_dir(), name);
    return buf;
}

/* A fresh folder NAME-XXXXXX under TMPDIR (or /tmp), in buf; fails the test if it cannot. */
enum { TEMP_DIR_CAP = 256 };
static inline char *temp_dir(char buf[TEMP_DIR_CAP], const char *name)
{
    const char *t = getenv("TMPDIR");
    if (snprintf(buf, TEMP_DIR_CAP, "%s/%s-XXXXXX", t && *t ? t : "/tmp", name) >= TEMP_DIR_CAP ||
        !mkdtemp(buf)) {
        print_error("cannot make a temporary folder %s\n", buf);
        fail();
    }
    return buf;
}

static inline const char *povray_command(void)
{
    const char *p = getenv("POVRAY");
    return p && *p ? p : "povray";
}

/* Parses text; on failure prints the message and fails the current test. */
static inline Scene *parse_ok(const char *text)
{
    char *msg = NULL;
    size_t len = 0;
    FILE *diag = open_memstream(&msg, &len);
    ParseOptions opt = {0};
    opt.diag = diag;
    Scene *s = parse_string("test.nsc", text, &opt);
    fclose(diag);
    if (!s) {
        print_error("scene did not parse:\n%s\n--- scene was:\n%s\n", msg, text);
        free(msg);
        fail();
    }
    free(msg);
    return s;
}

/* The message parsing text produces (the scene must fail to parse); caller frees. */
static inline char *parse_error(const char *text)
{
    char *msg = NULL;
    size_t len = 0;
    FILE *diag = open_memstream(&msg, &len);
    ParseOptions opt = {0};
    opt.diag = diag;
    Scene *s = parse_string("test.nsc", text, &opt);
    fclose(diag);
    if (s) {
        scene_free(s);
        print_error("scene parsed but should not have:\n%s\n", text);
        free(msg);
        fail();
    }
    return msg;
}

/* |a - b| within a relative-plus-absolute tolerance suited to double arithmetic on values
 * of order one: these are exact computations, not estimates. */
#define assert_close(a, b)                                                                         \
    do {                                                                                           \
        double a_ = (a), b_ = (b);                                                                 \
        if (!(fabs(a_ - b_) <= 1e-9 * (1.0 + fabs(b_)))) {                                         \
            print_error("%s = %.17g, expected %.17g\n", #a, a_, b_);                               \
            fail();                                                                                \
        }                                                                                          \
    } while (0)

#define assert_vec(v, X, Y, Z)                                                                     \
    do {                                                                                           \
        Vec3 v_ = (v);                                                                             \
        assert_close(v_.x, X);                                                                     \
        assert_close(v_.y, Y);                                                                     \
        assert_close(v_.z, Z);                                                                     \
    } while (0)

#endif
