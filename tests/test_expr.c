/* test_expr.c: constant expressions (precedence, types, promotion, colours, built-ins) and
 * compiled density functions (the program computes what the formula says, folds constants,
 * inlines declared functions). Values are exact, so tolerances are double rounding only. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "noise.h"
#include "support.h"

/* The float that `expr` evaluates to, read back through background's red channel. */
static double eval_float(const char *expr)
{
    char text[1024];
    snprintf(text, sizeof text, "background { rgb (%s) }\n", expr);
    Scene *s = parse_ok(text);
    double v = s->background.r;
    scene_free(s);
    return v;
}

static Vec3 eval_vector(const char *expr)
{
    char text[1024];
    snprintf(text, sizeof text, "camera { location %s }\n", expr);
    Scene *s = parse_ok(text);
    Vec3 v = s->camera.location;
    scene_free(s);
    return v;
}

static Colour eval_colour(const char *expr)
{
    char text[1024];
    snprintf(text, sizeof text, "background { %s }\n", expr);
    Scene *s = parse_ok(text);
    Colour c = s->background;
    scene_free(s);
    return c;
}

static void precedence_and_associativity(void **state)
{
    (void)state;
    assert_close(eval_float("1 + 2 * 3"), 7);
    assert_close(eval_float("(1 + 2) * 3"), 9);
    assert_close(eval_float("8 / 4 / 2"), 1);
    assert_close(eval_float("2 - 3 - 4"), -5);
    assert_close(eval_float("-2 * -3"), 6);
    /* outside functions POV-Ray gives & and | one level, left to right */
    assert_close(eval_float("1 | 0 & 0"), 0);
    assert_close(eval_float("0 & 0 | 1"), 1);
    /* and compares constants with a tolerance of 1e-10 */
    assert_close(eval_float("1 = 1 + 1e-11"), 1);
    assert_close(eval_float("1 = 1 + 1e-9"), 0);
    assert_close(eval_float("1 <= 1 - 1e-11"), 1);
    assert_close(eval_float("1 < 1 + 1e-11"), 1);
    assert_close(eval_float("1e-11 ? 1 : 2"), 2);
    assert_close(eval_float("1 + 1 = 2"), 1); /* comparisons below arithmetic */
    assert_close(eval_float("3 > 2 ? 10 : 20"), 10);
    assert_close(eval_float("0 ? 1 : 0 ? 2 : 3"), 3);
    assert_close(eval_float("!0 + !5"), 1);
    assert_close(eval_float("2 != 2 | 3 <= 3"), 1);
    assert_close(eval_float("1 / 0.5 >= 2"), 1);
    assert_close(eval_float("on + yes + true - off - no - false"), 3);
}

static void builtins_match_libm(void **state)
{
    (void)state;
    assert_close(eval_float("abs(-3.5)"), 3.5);
    assert_close(eval_float("sqrt(2)"), sqrt(2));
    assert_close(eval_float("pow(2, 0.5)"), sqrt(2));
    assert_close(eval_float("exp(1)"), M_E);
    assert_close(eval_float("log(1000)"), 3); /* POV-Ray's log is base 10 */
    assert_close(eval_float("ln(exp(2))"), 2);
    assert_close(eval_float("sin(pi / 6)"), 0.5);
    assert_close(eval_float("cos(pi)"), -1);
    assert_close(eval_float("tan(pi / 4)"), 1);
    assert_close(eval_float("atan2(1, 1)"), M_PI / 4);
    assert_close(eval_float("min(3, 1, 2)"), 1);
    assert_close(eval_float("max(3, 1, 7, 2)"), 7);
    assert_close(eval_float("floor(-1.5)"), -2);
    assert_close(eval_float("ceil(-1.5)"), -1);
    assert_close(eval_float("int(-1.5)"), -1);
    assert_close(eval_float("mod(7, 3)"), 1);
    assert_close(eval_float("mod(-7, 3)"), -1); /* fmod: sign of the dividend */
    assert_close(eval_float("div(7, 2)"), 3);
    assert_close(eval_float("radians(180)"), M_PI);
    assert_close(eval_float("degrees(pi / 2)"), 90);
    assert_close(eval_float("select(-1, 10, 20)"), 10);
    assert_close(eval_float("select(0, 10, 20)"), 20);
    assert_close(eval_float("select(0, 10, 20, 30)"), 20);
    assert_close(eval_float("select(2, 10, 20, 30)"), 30);
    assert_close(eval_float("vlength(<3, 4, 0>)"), 5);
    assert_close(eval_float("vdot(<1, 2, 3>, <4, 5, 6>)"), 32);
    assert_close(eval_float("version"), 3.7);
    assert_close(eval_float("image_width / image_height"), 320.0 / 240.0);
}

static void vectors_promote(void **state)
{
    (void)state;
    assert_vec(eval_vector("2"), 2, 2, 2);
    assert_vec(eval_vector("x * 2 - z"), 2, 0, -1);
    assert_vec(eval_vector("<1, 2, 3> * <2, 2, 2> + 1"), 3, 5, 7);
    assert_vec(eval_vector("<1, 2>"), 1, 2, 0);
    assert_vec(eval_vector("vcross(x, y)"), 0, 0, 1);
    assert_vec(eval_vector("vnormalize(<0, 3, 4>)"), 0, 0.6, 0.8);
    assert_vec(eval_vector("<(1 > 0), 2, 3>"), 1, 2, 3);
    assert_vec(eval_vector("<1, 2, 3>.y * z"), 0, 0, 2);
    assert_vec(eval_vector("-<1, -2, 3>"), -1, 2, -3);
}

static void colours(void **state)
{
    (void)state;
    Colour c = eval_colour("rgb 0.5");
    assert_close(c.r, 0.5);
    assert_close(c.b, 0.5);
    assert_close(c.filter, 0);
    assert_close(c.transmit, 0);
    c = eval_colour("rgbf 0.5");
    assert_close(c.filter, 0.5);
    assert_close(c.transmit, 0);
    c = eval_colour("rgbt <1, 0, 0, 0.25>");
    assert_close(c.r, 1);
    assert_close(c.filter, 0);
    assert_close(c.transmit, 0.25);
    c = eval_colour("rgbft <0.1, 0.2, 0.3, 0.4, 0.5>");
    assert_close(c.g, 0.2);
    assert_close(c.filter, 0.4);
    assert_close(c.transmit, 0.5);
    c = eval_colour("color red 0.35 green 0.16 blue 0.14");
    assert_close(c.r, 0.35);
    assert_close(c.g, 0.16);
    assert_close(c.b, 0.14);
    c = eval_colour("colour rgb 1 green 0 transmit 0.5");
    assert_close(c.r, 1);
    assert_close(c.g, 0);
    assert_close(c.transmit, 0.5);
    c = eval_colour("rgb <1, 0.5, 0> * 0.5 + rgb <0, 0.25, 0.5>");
    assert_close(c.r, 0.5);
    assert_close(c.g, 0.5);
    assert_close(c.b, 0.5);
    c = eval_colour("<0.2, 0.4, 0.6>");
    assert_close(c.g, 0.4);
    assert_close(c.filter, 0);
    c = eval_colour("rgb <1, 2, 3>.green");
    assert_close(c.r, 2);
    assert_close(c.b, 2);
}

static void declared_values(void **state)
{
    (void)state;
    Scene *s = parse_ok("#declare A = 2;\n#declare V = <1, A, 3>;\n#local B = A * V.y;\n"
                        "#declare C = rgb V / 4;\n#declare A = A + 1;\n"
                        "sphere { V, B + A pigment { C } }\n");
    assert_vec(s->objects[0].shape.sphere.center, 1, 2, 3);
    assert_close(s->objects[0].shape.sphere.radius, 7);
    assert_close(s->objects[0].texture->pigment.colour[0].g, 0.5);
    scene_free(s);
    assert_close(eval_float("nullray"), 1); /* predefined, for #ifdef (nullray) */
}

/* The density function's program at a point. */
static double run_function(const Scene *s, double x, double y, double z)
{
    const Density *d = &s->objects[0].interior.media[0].density[0];
    assert_int_equal(d->pattern, DENSITY_FUNCTION);
    double args[3] = {x, y, z};
    return program_eval(d->function, args);
}

static Scene *function_scene(const char *decls, const char *body)
{
    char text[4096];
    snprintf(text, sizeof text,
             "%s\nsphere { 0, 1 hollow interior { media { density { function { %s } } } } }\n",
             decls, body);
    return parse_ok(text);
}

static void function_programs_compute_the_formula(void **state)
{
    (void)state;
    Scene *s = function_scene(
        "#declare K = 0.5;",
        "x * x + sin(y) - z / 2 + pow(K, 2) + (x > y ? 1 : -1) + 100 * (1 | x < -5 & 0) + "
        "select(z, 10, 20, 30) + max(x, y, z) + abs(x - 1) + (x < 0 | y < 0)");
    const double pts[][3] = {{0.1, 0.2, -0.3}, {-1, 2, 0}, {0.7, -0.4, 0.9}, {0, 0, 0}};
    for (int i = 0; i < 4; i++) {
        double x = pts[i][0], y = pts[i][1], z = pts[i][2];
        double want = x * x + sin(y) - z / 2 + 0.25 + (x > y ? 1 : -1) +
                      (z < 0    ? 10
                       : z == 0 ? 20
                                : 30) +
                      fmax(x, fmax(y, z)) + fabs(x - 1) + (x < 0 || y < 0) +
                      100; /* inside a function & binds tighter than | */
        assert_close(run_function(s, x, y, z), want);
    }
    scene_free(s);
}

static void declared_functions_are_inlined(void **state)
{
    (void)state;
    Scene *s = function_scene("#declare F = function(a, b) { a * b + sin(a) }\n"
                              "#declare G = function { F(x, 2) - y }",
                              "F(x, y) + G(z, x, y) * 0.5");
    for (double t = -1; t <= 1; t += 0.25) {
        double x = t, y = 0.3 - t, z = 2 * t;
        double F1 = x * y + sin(x), G = (z * 2 + sin(z)) - x;
        assert_close(run_function(s, x, y, z), F1 + G * 0.5);
    }
    scene_free(s);
    /* a declared function called with constants folds to a constant, also at parse time */
    assert_close(eval_float("0 + 0"), 0);
    s = parse_ok("#declare F = function(a) { a * a + 1 }\nbackground { rgb F(3) }\n");
    assert_close(s->background.r, 10);
    scene_free(s);
}

static void constants_are_folded(void **state)
{
    (void)state;
    Scene *s = function_scene("#declare R = 2;", "x + (R * 3 + sqrt(16)) / 2");
    const Program *prog = s->objects[0].interior.media[0].density[0].function;
    assert_int_equal(prog->n_ops, 3); /* load x, const 5, add */
    assert_close(run_function(s, 1, 0, 0), 6);
    scene_free(s);
}

/* ---- interval bounds: thousands of random programs, boxes and points ---- */

static uint64_t prop_state = 88172645463325252ull;
static double prop_uniform(void)
{
    prop_state ^= prop_state << 13;
    prop_state ^= prop_state >> 7;
    prop_state ^= prop_state << 17;
    return (double)(prop_state >> 11) * 0x1p-53;
}

static const char *const unary_fns[] = {
    "abs", "acos", "asin", "atan", "ceil", "cos",  "cosh",    "exp",     "floor", "int",   "ln",
    "log", "sin",  "sinh", "sqrt", "tan",  "tanh", "degrees", "radians", "asinh", "acosh", "atanh"};
static const char *const binary_fns[] = {"max", "min", "mod", "pow", "atan2", "div"};

/* Long random expressions are cut at the buffer's end; a cut one simply fails to parse. */
#pragma GCC diagnostic ignored "-Wformat-truncation"

static void random_expr(char *out, size_t n, int depth)
{
    int choice = depth <= 0 ? (int)(prop_uniform() * 2) : (int)(prop_uniform() * 10);
    char a[1024], b[1024], c[1024];
    switch (choice) {
    case 0:
        snprintf(out, n, "%s", (const char *[]){"x", "y", "z"}[(int)(prop_uniform() * 3)]);
        break;
    case 1:
        snprintf(out, n, "%.3g", (prop_uniform() - 0.5) * 8);
        break;
    case 2:
        random_expr(a, sizeof a, depth - 1);
        random_expr(b, sizeof b, depth - 1);
        snprintf(out, n, "(%s %c %s)", a, "+-*/"[(int)(prop_uniform() * 4)], b);
        break;
    case 3:
        random_expr(a, sizeof a, depth - 1);
        snprintf(out, n, "%s(%s)", unary_fns[(int)(prop_uniform() * 22)], a);
        break;
    case 4:
        random_expr(a, sizeof a, depth - 1);
        random_expr(b, sizeof b, depth - 1);
        snprintf(out, n, "%s(%s, %s)", binary_fns[(int)(prop_uniform() * 6)], a, b);
        break;
    case 5:
        random_expr(a, sizeof a, depth - 1);
        random_expr(b, sizeof b, depth - 1);
        random_expr(c, sizeof c, depth - 1);
        snprintf(out, n, "select(%s, %s, %s)", a, b, c);
        break;
    case 6:
        random_expr(a, sizeof a, depth - 1);
        random_expr(b, sizeof b, depth - 1);
        snprintf(
            out, n, "(%s %s %s)", a,
            (const char *[]){"<", "<=", ">", ">=", "=", "!=", "&", "|"}[(int)(prop_uniform() * 8)],
            b);
        break;
    case 7:
        random_expr(a, sizeof a, depth - 1);
        random_expr(b, sizeof b, depth - 1);
        random_expr(c, sizeof c, depth - 1);
        snprintf(out, n, "(%s ? %s : %s)", a, b, c);
        break;
    case 8:
        random_expr(a, sizeof a, depth - 1);
        snprintf(out, n, "(%s * %s)", a, a); /* squares: the sqr opcode */
        break;
    default:
        random_expr(a, sizeof a, depth - 1);
        random_expr(b, sizeof b, depth - 1);
        snprintf(out, n, "f_noise3d(%s, %s, 2 * z)", a, b);
        break;
    }
}

/* Random program e (its text into body) compiled through a density, so that the program is
 * the one the renderer would use; in_function: inside a declared function called twice, its
 * inlined arguments stored into slots. NULL where the parser refused it (e.g. a constant part
 * dividing by zero: the parser said so). */
static Scene *random_density(char *body, size_t n, int e, bool in_function)
{
    char text[2048];
    random_expr(body, n, 1 + e % 4);
    if (in_function)
        snprintf(text, sizeof text,
                 "#declare F = function(x, y, z) { %s }\nsphere { 0, 1 hollow interior { "
                 "media { density { function { F(x + 0.35, y - 0.1, z) + F(z, x, 2) } } } } }\n",
                 body);
    else
        snprintf(text, sizeof text,
                 "sphere { 0, 1 hollow interior { media { density { function { %s } } } } }\n",
                 body);
    ParseOptions opt = {0};
    return parse_string("prop.nsc", text, &opt);
}

/* For every random program, box and point: the value at the point (when it is a number) lies
 * inside the program's interval bound over the box. */
static void interval_bounds_contain_every_value(void **state)
{
    (void)state;
    int programs = 0, checked = 0;
    for (int e = 0; e < 600; e++) {
        char body[1024];
        Scene *s = random_density(body, sizeof body, e, false);
        if (!s)
            continue;
        const Program *prog = s->objects[0].interior.media[0].density[0].function;
        programs++;
        for (int b = 0; b < 8; b++) {
            Interval box[3];
            for (int i = 0; i < 3; i++) {
                double c = (prop_uniform() - 0.5) * 6, h = prop_uniform() * prop_uniform() * 3;
                box[i] = (Interval){c - h, c + h, false};
            }
            Interval bound = program_bound(prog, box);
            for (int k = 0; k < 40; k++) {
                double p[3];
                for (int i = 0; i < 3; i++) {
                    double f = k == 0 ? 0 : k == 1 ? 1 : prop_uniform();
                    p[i] = fmin(box[i].hi, box[i].lo + (box[i].hi - box[i].lo) * f);
                }
                double v = program_eval(prog, p);
                if (isnan(v))
                    continue;
                checked++;
                if (!(v >= bound.lo && v <= bound.hi)) {
                    print_error("f = %s at (%g, %g, %g) is %.17g, outside [%.17g, %.17g] over "
                                "[%g,%g]x[%g,%g]x[%g,%g]\n",
                                body, p[0], p[1], p[2], v, bound.lo, bound.hi, box[0].lo, box[0].hi,
                                box[1].lo, box[1].hi, box[2].lo, box[2].hi);
                    scene_free(s);
                    fail();
                }
            }
        }
        scene_free(s);
    }
    assert_true(programs > 500);
    assert_true(checked > 100000);
}

/* program_eval runs the fused ops (expr.c's fuse): for every random program and point they
 * give the very double the program's own ops give, run one by one; and on a density like the
 * shipped clouds' (argument set-up, squares, max) they are far fewer. */
static void fused_programs_match_their_ops(void **state)
{
    (void)state;
    int programs = 0, fused = 0;
    for (int e = 0; e < 600; e++) {
        char body[1024]; /* every other one inside a declared function */
        Scene *s = random_density(body, sizeof body, e, e & 1);
        if (!s)
            continue;
        const Program *prog = s->objects[0].interior.media[0].density[0].function;
        Program plain = *prog;
        plain.run = plain.ops, plain.n_run = plain.n_ops;
        programs++;
        fused += prog->n_run < prog->n_ops;
        for (int k = 0; k < 20; k++) {
            double p[3];
            for (int i = 0; i < 3; i++)
                p[i] = (prop_uniform() - 0.5) * 6;
            double got = program_eval(prog, p), want = program_eval(&plain, p);
            if (!(got == want || (isnan(got) && isnan(want)))) {
                print_error("f = %s at (%g, %g, %g): fused %.17g, ops %.17g\n", body, p[0], p[1],
                            p[2], got, want);
                scene_free(s);
                fail();
            }
        }
        scene_free(s);
    }
    assert_true(programs > 500);
    print_message("# %d of %d random programs fused\n", fused, programs);
    assert_true(fused > programs / 4);
    Scene *s = function_scene("#declare Puff = function(px, py, pz, r) { max(0, 1 - (px*px + "
                              "py*py + pz*pz) / (r*r)) }",
                              "max(Puff(x + 0.35, y + 0.1, z, 0.8), Puff(x - 0.45, y - 0.15, z, "
                              "0.65)) * (0.55 + 0.45 * f_noise3d(4*x, 4*y, 4*z))");
    const Program *prog = s->objects[0].interior.media[0].density[0].function;
    print_message("# the cloud's density: %d ops, %d fused\n", prog->n_ops, prog->n_run);
    assert_true(prog->n_run * 10 <= prog->n_ops * 6);
    Program plain = *prog;
    plain.run = plain.ops, plain.n_run = plain.n_ops;
    for (int k = 0; k < 1000; k++) {
        double p[3];
        for (int i = 0; i < 3; i++)
            p[i] = (prop_uniform() - 0.5) * 2.4;
        assert_true(program_eval(prog, p) == program_eval(&plain, p));
    }
    scene_free(s);
}

static void noise_builtin_is_noise3(void **state)
{
    (void)state;
    Scene *s = function_scene("", "f_noise3d(x * 2, y - 1, z + 0.5) + atan2(y, x)");
    for (double t = -2; t <= 2; t += 0.37) {
        double x = t, y = 0.3 * t + 0.1, z = 1 - t;
        assert_close(run_function(s, x, y, z), noise3(x * 2, y - 1, z + 0.5) + atan2(y, x));
    }
    scene_free(s);
    /* the noise lies in [0, 1] and is smooth: nearby points differ little */
    for (int i = 0; i < 1000; i++) {
        double x = i * 0.0137, v = noise3(x, 2 * x, -x);
        assert_true(v >= 0 && v <= 1);
        assert_true(fabs(noise3(x + 1e-4, 2 * x, -x) - v) < 1e-3);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(precedence_and_associativity),
        cmocka_unit_test(builtins_match_libm),
        cmocka_unit_test(vectors_promote),
        cmocka_unit_test(colours),
        cmocka_unit_test(declared_values),
        cmocka_unit_test(function_programs_compute_the_formula),
        cmocka_unit_test(declared_functions_are_inlined),
        cmocka_unit_test(constants_are_folded),
        cmocka_unit_test(noise_builtin_is_noise3),
        cmocka_unit_test(interval_bounds_contain_every_value),
        cmocka_unit_test(fused_programs_match_their_ops),
    };
    return cmocka_run_group_tests_name("expr", tests, NULL, NULL);
}
