/* expr.h: density functions in their compiled form, and the float built-ins they share with
 * the parser's constant expressions.
 *
 * A Program is a flat, branch-free stack code: constants, argument/temporary slots, operators
 * and built-in calls. The parser compiles every `function { }` once; the renderer evaluates it
 * per density lookup without allocating (program_eval), and later bounds it over boxes with
 * interval arithmetic over the same code. expr.c never parses and never sees tokens. */
#ifndef NR_EXPR_H
#define NR_EXPR_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "arena.h"

/* Built-in float functions: X(enum suffix, name, number of arguments). `min`/`max` take two
 * (more are chained by the compiler), `select` three or four (its own opcodes). */
#define NR_BUILTINS(X)                                                                             \
    X(ABS, "abs", 1)                                                                               \
    X(ACOS, "acos", 1)                                                                             \
    X(ACOSH, "acosh", 1)                                                                           \
    X(ASIN, "asin", 1)                                                                             \
    X(ASINH, "asinh", 1)                                                                           \
    X(ATAN, "atan", 1)                                                                             \
    X(ATAN2, "atan2", 2)                                                                           \
    X(ATANH, "atanh", 1)                                                                           \
    X(CEIL, "ceil", 1)                                                                             \
    X(COS, "cos", 1)                                                                               \
    X(COSH, "cosh", 1)                                                                             \
    X(DEGREES, "degrees", 1)                                                                       \
    X(DIV, "div", 2)                                                                               \
    X(EXP, "exp", 1)                                                                               \
    X(FLOOR, "floor", 1)                                                                           \
    X(F_NOISE3D, "f_noise3d", 3)                                                                   \
    X(INT, "int", 1)                                                                               \
    X(LN, "ln", 1)                                                                                 \
    X(LOG, "log", 1)                                                                               \
    X(MAX, "max", 2)                                                                               \
    X(MIN, "min", 2)                                                                               \
    X(MOD, "mod", 2)                                                                               \
    X(POW, "pow", 2)                                                                               \
    X(RADIANS, "radians", 1)                                                                       \
    X(SIN, "sin", 1)                                                                               \
    X(SINH, "sinh", 1)                                                                             \
    X(SQRT, "sqrt", 1)                                                                             \
    X(TAN, "tan", 1)                                                                               \
    X(TANH, "tanh", 1)

typedef enum BuiltinId {
#define NR_BI_ENUM(name, spelling, nargs) BUILTIN_##name,
    NR_BUILTINS(NR_BI_ENUM)
#undef NR_BI_ENUM
        BUILTIN_COUNT
} BuiltinId;

const char *builtin_name(BuiltinId id);
int builtin_arity(BuiltinId id);
/* The built-in applied to arity(id) arguments, POV-Ray's definitions (log is base 10,
 * int truncates towards zero, mod is fmod). */
double builtin_apply(BuiltinId id, const double *args);

typedef enum OpCode {
    OP_CONST, /* push consts[arg] */
    OP_LOAD,  /* push slot[arg] */
    OP_STORE, /* slot[arg] = pop */
    OP_NEG,
    OP_NOT,
    OP_SQR, /* a * a of one operand: its interval is never negative */
    OP_ADD,
    OP_SUB,
    OP_MUL,
    OP_DIV,
    OP_POW,
    OP_LT,
    OP_LE,
    OP_GT,
    OP_GE,
    OP_EQ,
    OP_NE,
    OP_AND,
    OP_OR,
    OP_COND,    /* c a b -> c != 0 ? a : b */
    OP_SELECT3, /* s a b -> s < 0 ? a : b */
    OP_SELECT4, /* s a b c -> s < 0 ? a : s == 0 ? b : c */
    OP_CALL,    /* arg = BuiltinId */
    OP_HOST,    /* arg = host call index: its n_args popped, its value pushed */
    OP_COUNT
} OpCode;

typedef struct Op {
    uint8_t code;
    int32_t arg;
} Op;

enum { PROGRAM_MAX_STACK = 256, PROGRAM_MAX_SLOTS = 256, PROGRAM_MAX_OPS = 1 << 16 };

typedef struct Interval Interval;

/* A function the program's host provides (a pigment's colour component at a point): its value
 * and a bound over argument intervals; data is the host's. */
typedef enum HostKind { HOST_PIGMENT, HOST_PATTERN } HostKind;
typedef struct HostCall {
    HostKind kind;
    int n_args;
    double (*eval)(const void *data, const double *args);
    Interval (*bound)(const void *data, const Interval *args);
    const void *data;
} HostCall;

typedef struct Program {
    int n_hosts;
    const HostCall *hosts;
    int n_ops;
    const Op *ops;
    int n_consts;
    const double *consts;
    int n_params; /* arguments arrive in slots 0 .. n_params-1 */
    int n_slots;  /* arguments plus temporaries */
    int max_stack;
    /* What program_eval runs: ops with their common neighbours fused into one op each (a load
     * and the operator it feeds, a constant stored), the same arithmetic in the same order;
     * ops stays the program (bounds, dumps, export). */
    int n_run;
    const Op *run;
} Program;

/* A closed interval of reals; lo = -INFINITY or hi = INFINITY for unbounded sides. */
struct Interval {
    double lo, hi;
    bool nan; /* the value may also be NaN (an argument outside a function's domain) */
};

/* An interval that holds every value p takes when each argument ranges over its interval:
 * interval arithmetic over the same program, widened outwards a little at every step so that
 * rounding in libm can never make it too tight. Where a value may be NaN the bound says so
 * (nan), and every comparison, select or conditional that could consume the NaN keeps both
 * outcomes; a final NaN itself is not a value (the renderer reads it as no medium). */
Interval program_bound(const Program *p, const Interval *args);

/* Evaluates p on its n_params arguments. No allocation; safe to call from many threads. */
double program_eval(const Program *p, const double *args);
/* One op per line: "  3 mul". */
void program_dump(const Program *p, FILE *out, const char *indent);

/* Building a program. The builder's growing arrays live in `scratch` (the caller's temporary
 * arena); program_finish copies the result into `keep`. Any function returns 0 when a limit
 * is exceeded or memory runs out; the caller turns that into a message. */
typedef struct ProgramBuilder {
    Arena *scratch;
    HostCall *hosts;
    int n_hosts, cap_hosts;
    Op *ops;
    int n_ops, cap_ops;
    double *consts;
    int n_consts, cap_consts;
    int n_params, n_slots, max_slots;
    int depth, max_depth;
} ProgramBuilder;

void pb_init(ProgramBuilder *b, Arena *scratch, int n_params);
int pb_emit(ProgramBuilder *b, OpCode code, int32_t arg);
int pb_const(ProgramBuilder *b, double v);
/* A host call's index for OP_HOST (-1 when there are too many). */
int pb_host(ProgramBuilder *b, HostCall call);
/* A fresh temporary slot, or -1 when there are too many. */
int pb_new_slot(ProgramBuilder *b);
/* Temporaries are freed in stack order: mark, allocate, then release back to the mark. */
int pb_slot_mark(const ProgramBuilder *b);
void pb_slot_release(ProgramBuilder *b, int mark);
const Program *pb_finish(ProgramBuilder *b, Arena *keep);

#endif
