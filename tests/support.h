/* support.h: what the C tests share: parsing a scene from a string, failing the test with
 * the parser's own message when it does not parse. */
#ifndef NR_TEST_SUPPORT_H
#define NR_TEST_SUPPORT_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "parse.h"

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
