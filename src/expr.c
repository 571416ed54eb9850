/* expr.c: compiled density functions (see expr.h): the built-ins, the builder and the
 * evaluator. Never parses; never allocates while evaluating. */
#include "config.h"

#include "expr.h"

#include "noise.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

static const struct {
    const char *name;
    int nargs;
} builtins[BUILTIN_COUNT] = {
#define NR_BI_ROW(name, spelling, n) [BUILTIN_##name] = {spelling, n},
    NR_BUILTINS(NR_BI_ROW)
#undef NR_BI_ROW
};

const char *builtin_name(BuiltinId id)
{
    return builtins[id].name;
}
int builtin_arity(BuiltinId id)
{
    return builtins[id].nargs;
}

double builtin_apply(BuiltinId id, const double *a)
{
    switch (id) {
    case BUILTIN_ABS:
        return fabs(a[0]);
    case BUILTIN_ACOS:
        return acos(a[0]);
    case BUILTIN_ACOSH:
        return acosh(a[0]);
    case BUILTIN_ASIN:
        return asin(a[0]);
    case BUILTIN_ASINH:
        return asinh(a[0]);
    case BUILTIN_ATAN:
        return atan(a[0]);
    case BUILTIN_ATAN2:
        return atan2(a[0], a[1]);
    case BUILTIN_ATANH:
        return atanh(a[0]);
    case BUILTIN_CEIL:
        return ceil(a[0]);
    case BUILTIN_COS:
        return cos(a[0]);
    case BUILTIN_COSH:
        return cosh(a[0]);
    case BUILTIN_DEGREES:
        return a[0] * (180.0 / M_PI);
    case BUILTIN_DIV:
        return trunc(a[0] / a[1]);
    case BUILTIN_EXP:
        return exp(a[0]);
    case BUILTIN_FLOOR:
        return floor(a[0]);
    case BUILTIN_F_NOISE3D:
        return noise3(a[0], a[1], a[2]);
    case BUILTIN_INT:
        return trunc(a[0]);
    case BUILTIN_LN:
        return log(a[0]);
    case BUILTIN_LOG:
        return log10(a[0]);
    case BUILTIN_MAX:
        return a[0] > a[1] ? a[0] : a[1];
    case BUILTIN_MIN:
        return a[0] < a[1] ? a[0] : a[1];
    case BUILTIN_MOD:
        return fmod(a[0], a[1]);
    case BUILTIN_POW:
        return pow(a[0], a[1]);
    case BUILTIN_RADIANS:
        return a[0] * (M_PI / 180.0);
    case BUILTIN_SIN:
        return sin(a[0]);
    case BUILTIN_SINH:
        return sinh(a[0]);
    case BUILTIN_SQRT:
        return sqrt(a[0]);
    case BUILTIN_TAN:
        return tan(a[0]);
    case BUILTIN_TANH:
        return tanh(a[0]);
    case BUILTIN_COUNT:
        break;
    }
    return NAN;
}

/* program_eval's fused ops (pb_finish's fuse), numbered after the program's own: x is the
 * stack's top, s a slot, c a constant; two operands share arg, the second (a slot, below
 * PROGRAM_MAX_SLOTS) shifted by 16. */
enum {
    RUN_LOAD_SQR = OP_COUNT, /* push s * s */
    RUN_ADD_LOAD_SQR,        /* x = x + s * s */
    RUN_ADD_L,               /* x = x op s */
    RUN_SUB_L,
    RUN_MUL_L,
    RUN_DIV_L,
    RUN_ADD_C, /* x = x op c */
    RUN_SUB_C,
    RUN_MUL_C,
    RUN_DIV_C,
    RUN_LOAD_ADD_C, /* push s op c (c | s << 16) */
    RUN_LOAD_SUB_C,
    RUN_SET_ADD_C, /* slot d = slot s op c (c | s << 16 | d << 23) */
    RUN_SET_SUB_C,
    RUN_DIV_LOAD_SQR, /* x = x / (s * s) */
    RUN_COPY,         /* slot b = slot a (a | b << 16) */
    RUN_SET,          /* slot b = constant a (a | b << 16, b a slot) */
    RUN_MAX,          /* builtin max and min, inline */
    RUN_MIN,
    RUN_COUNT
};
_Static_assert(RUN_COUNT <= 256, "run codes fit an Op's code");
_Static_assert(PROGRAM_MAX_OPS <= 1 << 16 && PROGRAM_MAX_SLOTS <= 1 << 15,
               "a constant's index and a slot fit an Op's arg");
enum { RUN_SLOT_BITS = 7 }; /* two slots beside a constant: both below 2^7 */

double program_eval(const Program *p, const double *args)
{
    double stack[PROGRAM_MAX_STACK], slot[PROGRAM_MAX_SLOTS];
    int sp = 0;
    for (int i = 0; i < p->n_params; i++)
        slot[i] = args[i];
    for (const Op *op = p->run, *end = p->run + p->n_run; op < end; op++) {
        int a16 = op->arg & 0xffff, b16 = op->arg >> 16;
        switch (op->code) {
        case RUN_LOAD_SQR:
            stack[sp++] = slot[op->arg] * slot[op->arg];
            break;
        case RUN_ADD_LOAD_SQR:
            stack[sp - 1] = stack[sp - 1] + slot[op->arg] * slot[op->arg];
            break;
        case RUN_ADD_L:
            stack[sp - 1] = stack[sp - 1] + slot[op->arg];
            break;
        case RUN_SUB_L:
            stack[sp - 1] = stack[sp - 1] - slot[op->arg];
            break;
        case RUN_MUL_L:
            stack[sp - 1] = stack[sp - 1] * slot[op->arg];
            break;
        case RUN_DIV_L:
            stack[sp - 1] = stack[sp - 1] / slot[op->arg];
            break;
        case RUN_ADD_C:
            stack[sp - 1] = stack[sp - 1] + p->consts[op->arg];
            break;
        case RUN_SUB_C:
            stack[sp - 1] = stack[sp - 1] - p->consts[op->arg];
            break;
        case RUN_MUL_C:
            stack[sp - 1] = stack[sp - 1] * p->consts[op->arg];
            break;
        case RUN_DIV_C:
            stack[sp - 1] = stack[sp - 1] / p->consts[op->arg];
            break;
        case RUN_LOAD_ADD_C:
            stack[sp++] = slot[b16] + p->consts[a16];
            break;
        case RUN_LOAD_SUB_C:
            stack[sp++] = slot[b16] - p->consts[a16];
            break;
        case RUN_SET_ADD_C:
            slot[(op->arg >> 23) & 0x7f] = slot[(op->arg >> 16) & 0x7f] + p->consts[a16];
            break;
        case RUN_SET_SUB_C:
            slot[(op->arg >> 23) & 0x7f] = slot[(op->arg >> 16) & 0x7f] - p->consts[a16];
            break;
        case RUN_DIV_LOAD_SQR:
            stack[sp - 1] = stack[sp - 1] / (slot[op->arg] * slot[op->arg]);
            break;
        case RUN_COPY:
            slot[b16] = slot[a16];
            break;
        case RUN_SET:
            slot[b16] = p->consts[a16];
            break;
        case RUN_MAX: {
            double b = stack[--sp], a = stack[sp - 1];
            stack[sp - 1] = a > b ? a : b; /* as builtin_apply's */
        } break;
        case RUN_MIN: {
            double b = stack[--sp], a = stack[sp - 1];
            stack[sp - 1] = a < b ? a : b;
        } break;
        case OP_CONST:
            stack[sp++] = p->consts[op->arg];
            break;
        case OP_LOAD:
            stack[sp++] = slot[op->arg];
            break;
        case OP_STORE:
            slot[op->arg] = stack[--sp];
            break;
        case OP_NEG:
            stack[sp - 1] = -stack[sp - 1];
            break;
        case OP_NOT:
            stack[sp - 1] = stack[sp - 1] == 0.0;
            break;
        case OP_SQR:
            stack[sp - 1] *= stack[sp - 1];
            break;
#define BINARY(OPC, EXPR)                                                                          \
    case OPC: {                                                                                    \
        double b = stack[--sp], a = stack[sp - 1];                                                 \
        stack[sp - 1] = (EXPR);                                                                    \
    } break;
            BINARY(OP_ADD, a + b)
            BINARY(OP_SUB, a - b)
            BINARY(OP_MUL, a * b)
            BINARY(OP_DIV, a / b)
            BINARY(OP_POW, pow(a, b))
            BINARY(OP_LT, a < b)
            BINARY(OP_LE, a <= b)
            BINARY(OP_GT, a > b)
            BINARY(OP_GE, a >= b)
            BINARY(OP_EQ, a == b)
            BINARY(OP_NE, a != b)
            BINARY(OP_AND, a != 0.0 && b != 0.0)
            BINARY(OP_OR, a != 0.0 || b != 0.0)
#undef BINARY
        case OP_COND: {
            sp -= 2;
            stack[sp - 1] = stack[sp - 1] != 0.0 ? stack[sp] : stack[sp + 1];
        } break;
        case OP_SELECT3: {
            sp -= 2;
            stack[sp - 1] = stack[sp - 1] < 0.0 ? stack[sp] : stack[sp + 1];
        } break;
        case OP_SELECT4: {
            sp -= 3;
            double s = stack[sp - 1];
            stack[sp - 1] = s < 0.0 ? stack[sp] : s == 0.0 ? stack[sp + 1] : stack[sp + 2];
        } break;
        case OP_CALL: {
            int n = builtins[op->arg].nargs;
            sp -= n;
            stack[sp] = builtin_apply((BuiltinId)op->arg, stack + sp);
            sp++;
        } break;
        case OP_HOST: {
            const HostCall *h = &p->hosts[op->arg];
            sp -= h->n_args;
            stack[sp] = h->eval(h->data, stack + sp);
            sp++;
        } break;
        default:
            break;
        }
    }
    return sp > 0 ? stack[sp - 1] : 0.0;
}

/* ---- interval arithmetic (ns-mis-design 2.2) ---- */

static Interval iv(double lo, double hi)
{
    return (Interval){lo, hi, false};
}
static const Interval IV_ALL = {-INFINITY, INFINITY, true};
static const Interval IV_BOOL = {0, 1, false};

static Interval with_nan(Interval a, bool nan)
{
    a.nan = a.nan || nan;
    return a;
}

/* Outward widening: a few ulps of relative slack, more than libm's error on any function. An
 * exact zero stays: IEEE rounding is monotone and keeps signs, so a bound of exactly 0 (from
 * max(0, .), a square, a product with 0, a - b with a >= b) is never crossed, and keeping it
 * lets POV-Ray's wrap of the value be known not to happen. */
static Interval widen(Interval a)
{
    if (isnan(a.lo) || isnan(a.hi))
        return IV_ALL;               /* an endpoint we could not compute: anything, NaN included */
    if (a.lo != 0 && isfinite(a.lo)) /* (inf - inf would be NaN) */
        a.lo -= fabs(a.lo) * 1e-13 + 1e-300;
    if (a.hi != 0 && isfinite(a.hi))
        a.hi += fabs(a.hi) * 1e-13 + 1e-300;
    return a;
}

static double min4(double a, double b, double c, double d)
{
    return fmin(fmin(a, b), fmin(c, d));
}
static double max4(double a, double b, double c, double d)
{
    return fmax(fmax(a, b), fmax(c, d));
}

/* 0 * inf counts as 0 here: an exact zero factor keeps the product zero. */
static double mul0(double a, double b)
{
    return (a == 0 || b == 0) ? 0 : a * b;
}

static bool contains(Interval a, double v)
{
    return a.lo <= v && v <= a.hi;
}
static bool unbounded(Interval a)
{
    return isinf(a.lo) || isinf(a.hi);
}

static Interval iv_mul(Interval a, Interval b)
{
    double p1 = mul0(a.lo, b.lo), p2 = mul0(a.lo, b.hi), p3 = mul0(a.hi, b.lo),
           p4 = mul0(a.hi, b.hi);
    /* 0 * inf is NaN at run time */
    bool nan = (contains(a, 0) && unbounded(b)) || (contains(b, 0) && unbounded(a));
    return with_nan(iv(min4(p1, p2, p3, p4), max4(p1, p2, p3, p4)), nan);
}

static Interval iv_div(Interval a, Interval b)
{
    if (b.lo <= 0 && b.hi >= 0)
        return IV_ALL; /* x / 0 is infinite, 0 / 0 NaN */
    double q1 = a.lo / b.lo, q2 = a.lo / b.hi, q3 = a.hi / b.lo, q4 = a.hi / b.hi;
    return iv(min4(q1, q2, q3, q4), max4(q1, q2, q3, q4));
}

/* sin over [lo, hi]: the ends, and +-1 wherever a crest or trough lies inside. */
static Interval iv_sin(Interval a)
{
    if (!isfinite(a.lo) || !isfinite(a.hi) || a.hi - a.lo >= 2 * M_PI)
        return iv(-1, 1);
    double lo = fmin(sin(a.lo), sin(a.hi)), hi = fmax(sin(a.lo), sin(a.hi));
    /* crests at pi/2 + 2 k pi, troughs at -pi/2 + 2 k pi */
    double k = ceil((a.lo - M_PI / 2) / (2 * M_PI));
    if (M_PI / 2 + 2 * M_PI * k <= a.hi)
        hi = 1;
    k = ceil((a.lo + M_PI / 2) / (2 * M_PI));
    if (-M_PI / 2 + 2 * M_PI * k <= a.hi)
        lo = -1;
    return iv(lo, hi);
}

static Interval iv_monotone(double (*f)(double), Interval a)
{
    return iv(f(a.lo), f(a.hi));
}

static Interval iv_pow(Interval x, Interval y)
{
    if (x.lo >= 0) {
        /* pow is monotone in each argument on x >= 0, so the corners hold the extremes */
        double c1 = pow(x.lo, y.lo), c2 = pow(x.lo, y.hi), c3 = pow(x.hi, y.lo),
               c4 = pow(x.hi, y.hi);
        return iv(min4(c1, c2, c3, c4), max4(c1, c2, c3, c4));
    }
    if (y.lo == y.hi && y.lo == floor(y.lo) && fabs(y.lo) < 1e9) {
        double n = y.lo;
        bool odd = fmod(fabs(n), 2) == 1;
        if (n >= 0) {
            if (odd)
                return iv(pow(x.lo, n), pow(x.hi, n));
            double m = fmax(fabs(x.lo), fabs(x.hi));
            double lo = contains(x, 0) ? 0 : fmin(pow(fabs(x.lo), n), pow(fabs(x.hi), n));
            return iv(lo, pow(m, n));
        }
        if (!contains(x, 0)) {
            double c1 = pow(x.lo, n), c2 = pow(x.hi, n);
            return iv(fmin(c1, c2), fmax(c1, c2));
        }
    }
    return IV_ALL;
}

static Interval iv_builtin(BuiltinId id, const Interval *a)
{
    Interval x = a[0];
    switch (id) {
    case BUILTIN_ABS:
        if (x.lo >= 0)
            return x;
        if (x.hi <= 0)
            return iv(-x.hi, -x.lo);
        return iv(0, fmax(-x.lo, x.hi));
    case BUILTIN_ACOS:
        return iv(acos(fmin(1, x.hi)), acos(fmax(-1, x.lo)));
    case BUILTIN_ACOSH:
        return iv(acosh(fmax(1, x.lo)), acosh(fmax(1, x.hi)));
    case BUILTIN_ASIN:
        return iv(asin(fmax(-1, x.lo)), asin(fmin(1, x.hi)));
    case BUILTIN_ASINH:
        return iv_monotone(asinh, x);
    case BUILTIN_ATAN:
        return iv_monotone(atan, x);
    case BUILTIN_ATAN2: {
        Interval y = a[0], xx = a[1];
        if (xx.lo > 0) { /* monotone in each argument there: corners */
            double c1 = atan2(y.lo, xx.lo), c2 = atan2(y.lo, xx.hi), c3 = atan2(y.hi, xx.lo),
                   c4 = atan2(y.hi, xx.hi);
            return iv(min4(c1, c2, c3, c4), max4(c1, c2, c3, c4));
        }
        return iv(-M_PI, M_PI);
    }
    case BUILTIN_ATANH:
        return iv(x.lo <= -1 ? -INFINITY : atanh(x.lo), x.hi >= 1 ? INFINITY : atanh(x.hi));
    case BUILTIN_CEIL:
        return iv_monotone(ceil, x);
    case BUILTIN_COS:
        return iv_sin(iv(x.lo + M_PI / 2, x.hi + M_PI / 2));
    case BUILTIN_COSH: {
        double hi = fmax(cosh(x.lo), cosh(x.hi));
        return iv(contains(x, 0) ? 1 : fmin(cosh(x.lo), cosh(x.hi)), hi);
    }
    case BUILTIN_DEGREES:
        return iv(x.lo * (180.0 / M_PI), x.hi * (180.0 / M_PI));
    case BUILTIN_DIV: {
        Interval q = iv_div(x, a[1]);
        return iv(trunc(q.lo), trunc(q.hi));
    }
    case BUILTIN_EXP:
        return iv_monotone(exp, x);
    case BUILTIN_FLOOR:
        return iv_monotone(floor, x);
    case BUILTIN_F_NOISE3D: {
        Interval r = {0, 1, false};
        noise3_bound(x.lo, x.hi, a[1].lo, a[1].hi, a[2].lo, a[2].hi, &r.lo, &r.hi);
        return r;
    }
    case BUILTIN_INT:
        return iv_monotone(trunc, x);
    case BUILTIN_LN:
        return iv(x.lo <= 0 ? -INFINITY : log(x.lo), x.hi <= 0 ? -INFINITY : log(x.hi));
    case BUILTIN_LOG:
        return iv(x.lo <= 0 ? -INFINITY : log10(x.lo), x.hi <= 0 ? -INFINITY : log10(x.hi));
    case BUILTIN_MAX:
        return iv(fmax(x.lo, a[1].lo), fmax(x.hi, a[1].hi));
    case BUILTIN_MIN:
        return iv(fmin(x.lo, a[1].lo), fmin(x.hi, a[1].hi));
    case BUILTIN_MOD: {
        /* fmod(a, b) has the sign of a and |fmod| < |b| and <= |a| */
        Interval b = a[1];
        double m = fmax(fabs(b.lo), fabs(b.hi));
        if (!(b.lo > 0 || b.hi < 0))
            m = INFINITY;
        double babs_min = (b.lo > 0) ? b.lo : (b.hi < 0) ? -b.hi : 0;
        if (x.lo >= 0 && x.hi < babs_min)
            return x; /* no wrap happens */
        if (x.lo >= 0)
            return iv(0, fmin(x.hi, m));
        if (x.hi <= 0)
            return iv(fmax(x.lo, -m), 0);
        return iv(fmax(x.lo, -m), fmin(x.hi, m));
    }
    case BUILTIN_POW:
        return iv_pow(x, a[1]);
    case BUILTIN_RADIANS:
        return iv(x.lo * (M_PI / 180.0), x.hi * (M_PI / 180.0));
    case BUILTIN_SIN:
        return iv_sin(x);
    case BUILTIN_SINH:
        return iv_monotone(sinh, x);
    case BUILTIN_SQRT:
        if (x.hi < 0)
            return iv(0, 0); /* NaN everywhere: no value to cover */
        return iv(sqrt(fmax(0, x.lo)), sqrt(x.hi));
    case BUILTIN_TAN: {
        /* monotone between poles at pi/2 + k pi */
        if (!isfinite(x.lo) || !isfinite(x.hi) || x.hi - x.lo >= M_PI)
            return IV_ALL;
        double k = ceil((x.lo - M_PI / 2) / M_PI);
        if (M_PI / 2 + M_PI * k <= x.hi)
            return IV_ALL;
        return iv(tan(x.lo), tan(x.hi));
    }
    case BUILTIN_TANH:
        return iv_monotone(tanh, x);
    case BUILTIN_COUNT:
        break;
    }
    return IV_ALL;
}

/* A comparison that the intervals decide, or [0, 1]. */
static Interval iv_compare(OpCode op, Interval a, Interval b)
{
    bool always, never;
    switch (op) {
    case OP_LT:
        always = a.hi < b.lo, never = a.lo >= b.hi;
        break;
    case OP_LE:
        always = a.hi <= b.lo, never = a.lo > b.hi;
        break;
    case OP_GT:
        always = a.lo > b.hi, never = a.hi <= b.lo;
        break;
    case OP_GE:
        always = a.lo >= b.hi, never = a.hi < b.lo;
        break;
    case OP_EQ:
        always = a.lo == a.hi && b.lo == b.hi && a.lo == b.lo;
        never = a.hi < b.lo || b.hi < a.lo;
        break;
    default: /* OP_NE */
        always = a.hi < b.lo || b.hi < a.lo;
        never = a.lo == a.hi && b.lo == b.hi && a.lo == b.lo;
        break;
    }
    return always ? iv(1, 1) : never ? iv(0, 0) : IV_BOOL;
}

static Interval iv_truth(Interval a) /* what `a != 0` can be; NaN != 0 is true */
{
    if (a.lo == 0 && a.hi == 0 && !a.nan)
        return iv(0, 0);
    return contains(a, 0) ? IV_BOOL : iv(1, 1);
}

/* Whether the built-in may return NaN for arguments in these intervals. */
static bool domain_nan(BuiltinId id, const Interval *a)
{
    switch (id) {
    case BUILTIN_SQRT:
    case BUILTIN_LN:
    case BUILTIN_LOG:
        return a[0].lo < 0;
    case BUILTIN_ACOS:
    case BUILTIN_ASIN:
    case BUILTIN_ATANH:
        return a[0].lo < -1 || a[0].hi > 1;
    case BUILTIN_ACOSH:
        return a[0].lo < 1;
    case BUILTIN_POW:
        return a[0].lo < 0 && !(a[1].lo == a[1].hi && a[1].lo == floor(a[1].lo));
    case BUILTIN_MOD:
    case BUILTIN_DIV:
        return contains(a[1], 0) || unbounded(a[0]);
    case BUILTIN_F_NOISE3D:
        return unbounded(a[0]) || unbounded(a[1]) || unbounded(a[2]);
    case BUILTIN_SIN:
    case BUILTIN_COS:
    case BUILTIN_TAN:
        return unbounded(a[0]);
    default:
        return false;
    }
}

static Interval iv_union(Interval a, Interval b)
{
    return with_nan(iv(fmin(a.lo, b.lo), fmax(a.hi, b.hi)), a.nan || b.nan);
}

Interval program_bound(const Program *p, const Interval *args)
{
    Interval stack[PROGRAM_MAX_STACK], slot[PROGRAM_MAX_SLOTS];
    int sp = 0;
    for (int i = 0; i < p->n_params; i++)
        slot[i] = args[i];
    for (const Op *op = p->ops, *end = p->ops + p->n_ops; op < end; op++) {
        Interval r;
        switch ((OpCode)op->code) {
        case OP_CONST:
            stack[sp++] = iv(p->consts[op->arg], p->consts[op->arg]);
            continue;
        case OP_LOAD:
            stack[sp++] = slot[op->arg];
            continue;
        case OP_STORE:
            slot[op->arg] = stack[--sp];
            continue;
        case OP_NEG:
            r = with_nan(iv(-stack[sp - 1].hi, -stack[sp - 1].lo), stack[sp - 1].nan);
            break;
        case OP_SQR: {
            Interval a = stack[sp - 1];
            double lo2 = a.lo * a.lo, hi2 = a.hi * a.hi;
            r = contains(a, 0) ? iv(0, fmax(lo2, hi2)) : iv(fmin(lo2, hi2), fmax(lo2, hi2));
            r.nan = a.nan;
        } break;
        case OP_NOT: {
            Interval t = iv_truth(stack[sp - 1]);
            r = iv(1 - t.hi, 1 - t.lo);
        } break;
        case OP_ADD:
        case OP_SUB:
        case OP_MUL:
        case OP_DIV:
        case OP_POW:
        case OP_LT:
        case OP_LE:
        case OP_GT:
        case OP_GE:
        case OP_EQ:
        case OP_NE:
        case OP_AND:
        case OP_OR: {
            Interval b = stack[--sp], a = stack[sp - 1];
            bool either_nan = a.nan || b.nan;
            switch ((OpCode)op->code) {
            case OP_ADD:
                r = iv(a.lo + b.lo, a.hi + b.hi); /* inf + -inf is NaN */
                r.nan = either_nan || (a.hi == INFINITY && b.lo == -INFINITY) ||
                        (a.lo == -INFINITY && b.hi == INFINITY);
                break;
            case OP_SUB:
                r = iv(a.lo - b.hi, a.hi - b.lo);
                r.nan = either_nan || (a.hi == INFINITY && b.hi == INFINITY) ||
                        (a.lo == -INFINITY && b.lo == -INFINITY);
                break;
            case OP_MUL:
                r = with_nan(iv_mul(a, b), either_nan);
                break;
            case OP_DIV:
                r = with_nan(iv_div(a, b), either_nan);
                break;
            case OP_POW:
                r = with_nan(iv_pow(a, b), either_nan || a.lo < 0);
                break;
            case OP_AND: {
                Interval ta = iv_truth(a), tb = iv_truth(b);
                r = iv(fmin(ta.lo, tb.lo), fmin(ta.hi, tb.hi));
            } break;
            case OP_OR: {
                Interval ta = iv_truth(a), tb = iv_truth(b);
                r = iv(fmax(ta.lo, tb.lo), fmax(ta.hi, tb.hi));
            } break;
            default:
                r = iv_compare((OpCode)op->code, a, b);
                if (either_nan) /* NaN compares false, except != */
                    r = iv_union(r, op->code == OP_NE ? iv(1, 1) : iv(0, 0));
                break;
            }
        } break;
        case OP_COND: {
            sp -= 2;
            Interval c = iv_truth(stack[sp - 1]), a = stack[sp], b = stack[sp + 1];
            r = c.lo == 1 ? a : c.hi == 0 ? b : iv_union(a, b);
        } break;
        case OP_SELECT3: {
            sp -= 2;
            Interval s = stack[sp - 1], a = stack[sp], b = stack[sp + 1];
            r = s.hi < 0 ? a : s.lo >= 0 ? b : iv_union(a, b);
            if (s.nan) /* NaN < 0 is false */
                r = iv_union(r, b);
        } break;
        case OP_SELECT4: {
            sp -= 3;
            Interval s = stack[sp - 1], a = stack[sp], b = stack[sp + 1], c = stack[sp + 2];
            bool neg = s.lo<0, zero = contains(s, 0), pos = s.hi> 0;
            r = iv(INFINITY, -INFINITY);
            if (neg)
                r = iv_union(r, a);
            if (zero)
                r = iv_union(r, b);
            if (pos || s.nan) /* NaN is neither below nor equal to 0 */
                r = iv_union(r, c);
        } break;
        case OP_CALL: {
            int n = builtins[op->arg].nargs;
            sp -= n;
            const Interval *args_in = stack + sp;
            r = iv_builtin((BuiltinId)op->arg, args_in);
            bool in_nan = false;
            for (int i = 0; i < n; i++)
                in_nan = in_nan || args_in[i].nan;
            if ((op->arg == BUILTIN_MIN || op->arg == BUILTIN_MAX) && in_nan)
                r = iv_union(r, iv_union(args_in[0], args_in[1])); /* fmin(NaN, b) is b */
            r.nan = r.nan || in_nan || domain_nan((BuiltinId)op->arg, args_in);
            sp++;
        } break;
        case OP_HOST: {
            const HostCall *h = &p->hosts[op->arg];
            sp -= h->n_args;
            r = h->bound ? h->bound(h->data, stack + sp) : IV_ALL;
            for (int i = 0; i < h->n_args; i++)
                r.nan = r.nan || stack[sp + i].nan;
            sp++;
        } break;
        default:
            r = IV_ALL;
            break;
        }
        stack[sp - 1] = widen(r);
    }
    return sp > 0 ? stack[sp - 1] : iv(0, 0);
}

static const char *const op_names[OP_COUNT] = {
    [OP_CONST] = "const",     [OP_LOAD] = "load",       [OP_STORE] = "store", [OP_NEG] = "neg",
    [OP_NOT] = "not",         [OP_SQR] = "sqr",         [OP_ADD] = "add",     [OP_SUB] = "sub",
    [OP_MUL] = "mul",         [OP_DIV] = "div",         [OP_POW] = "pow",     [OP_LT] = "lt",
    [OP_LE] = "le",           [OP_GT] = "gt",           [OP_GE] = "ge",       [OP_EQ] = "eq",
    [OP_NE] = "ne",           [OP_AND] = "and",         [OP_OR] = "or",       [OP_COND] = "cond",
    [OP_SELECT3] = "select3", [OP_SELECT4] = "select4", [OP_CALL] = "call",   [OP_HOST] = "host",
};

void program_dump(const Program *p, FILE *out, const char *indent)
{
    for (int i = 0; i < p->n_ops; i++) {
        const Op *op = &p->ops[i];
        fprintf(out, "%s%d %s", indent, i, op_names[op->code]);
        if (op->code == OP_CONST)
            fprintf(out, " %.9g", p->consts[op->arg]);
        else if (op->code == OP_LOAD || op->code == OP_STORE)
            fprintf(out, " %d", op->arg);
        else if (op->code == OP_CALL)
            fprintf(out, " %s", builtins[op->arg].name);
        else if (op->code == OP_HOST)
            fprintf(out, " %d (%s)", op->arg,
                    p->hosts[op->arg].kind == HOST_PIGMENT ? "pigment" : "?");
        fputc('\n', out);
    }
}

void pb_init(ProgramBuilder *b, Arena *scratch, int n_params)
{
    memset(b, 0, sizeof *b);
    b->scratch = scratch;
    b->n_params = b->n_slots = b->max_slots = n_params;
}

static int grow(Arena *a, void **arr, int *cap, int need, size_t elem)
{
    if (need <= *cap)
        return 1;
    int ncap = *cap ? *cap * 2 : 32;
    while (ncap < need)
        ncap *= 2;
    void *n = arena_alloc(a, (size_t)ncap * elem);
    if (!n)
        return 0;
    if (*cap)
        memcpy(n, *arr, (size_t)*cap * elem);
    *arr = n;
    *cap = ncap;
    return 1;
}

/* How each op changes the stack depth. */
static int stack_effect(OpCode code, int32_t arg)
{
    switch (code) {
    case OP_CONST:
    case OP_LOAD:
        return 1;
    case OP_STORE:
        return -1;
    case OP_NEG:
    case OP_NOT:
        return 0;
    case OP_COND:
    case OP_SELECT3:
        return -2;
    case OP_SELECT4:
        return -3;
    case OP_CALL:
        return 1 - builtins[arg].nargs;
    default:
        return -1; /* binary operators */
    }
}

int pb_emit(ProgramBuilder *b, OpCode code, int32_t arg)
{
    if (b->n_ops >= PROGRAM_MAX_OPS)
        return 0;
    if (!grow(b->scratch, (void **)&b->ops, &b->cap_ops, b->n_ops + 1, sizeof *b->ops))
        return 0;
    b->depth += code == OP_HOST ? 1 - b->hosts[arg].n_args : stack_effect(code, arg);
    if (b->depth > b->max_depth)
        b->max_depth = b->depth;
    if (b->max_depth > PROGRAM_MAX_STACK)
        return 0;
    b->ops[b->n_ops++] = (Op){(uint8_t)code, arg};
    return 1;
}

int pb_const(ProgramBuilder *b, double v)
{
    if (!grow(b->scratch, (void **)&b->consts, &b->cap_consts, b->n_consts + 1, sizeof *b->consts))
        return 0;
    b->consts[b->n_consts] = v;
    return pb_emit(b, OP_CONST, b->n_consts++);
}

int pb_new_slot(ProgramBuilder *b)
{
    if (b->n_slots >= PROGRAM_MAX_SLOTS)
        return -1;
    int s = b->n_slots++;
    if (b->n_slots > b->max_slots)
        b->max_slots = b->n_slots;
    return s;
}

int pb_slot_mark(const ProgramBuilder *b)
{
    return b->n_slots;
}

void pb_slot_release(ProgramBuilder *b, int mark)
{
    b->n_slots = mark;
}

int pb_host(ProgramBuilder *b, HostCall call)
{
    if (b->n_hosts == b->cap_hosts) {
        int cap = b->cap_hosts ? 2 * b->cap_hosts : 8;
        if (cap > 4096)
            return -1;
        HostCall *h = arena_alloc_raw(b->scratch, (size_t)cap * sizeof *h);
        if (!h)
            return -1;
        if (b->n_hosts)
            memcpy(h, b->hosts, (size_t)b->n_hosts * sizeof *h);
        b->hosts = h;
        b->cap_hosts = cap;
    }
    b->hosts[b->n_hosts] = call;
    return b->n_hosts++;
}

/* The fused program of program_eval from ops[0..n) into out (at most n ops): one pass, each
 * op merged with the one or two after it where a pattern fits. The VM has no jumps, so any
 * neighbours may merge; each fused op does its ops' arithmetic in their order. */
static int fuse(const Op *ops, int n, Op *out)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        OpCode c0 = (OpCode)ops[i].code, c1 = i + 1 < n ? (OpCode)ops[i + 1].code : OP_COUNT,
               c2 = i + 2 < n ? (OpCode)ops[i + 2].code : OP_COUNT;
        int32_t a = ops[i].arg, a1 = i + 1 < n ? ops[i + 1].arg : 0;
        bool arith1 = c1 == OP_ADD || c1 == OP_SUB || c1 == OP_MUL || c1 == OP_DIV;
        OpCode c3 = i + 3 < n ? (OpCode)ops[i + 3].code : OP_COUNT;
        int32_t a3 = i + 3 < n ? ops[i + 3].arg : 0;
        if (c0 == OP_LOAD && c1 == OP_SQR) {
            bool add = c2 == OP_ADD, div = c2 == OP_DIV;
            out[m++] = (Op){add ? RUN_ADD_LOAD_SQR : div ? RUN_DIV_LOAD_SQR : RUN_LOAD_SQR, a};
            i += add || div ? 2 : 1;
        } else if (c0 == OP_LOAD && c1 == OP_CONST && (c2 == OP_ADD || c2 == OP_SUB) &&
                   c3 == OP_STORE && a < 1 << RUN_SLOT_BITS && a3 < 1 << RUN_SLOT_BITS) {
            /* slot d = slot s op c */
            out[m++] = (Op){c2 == OP_ADD ? RUN_SET_ADD_C : RUN_SET_SUB_C, a1 | a << 16 | a3 << 23};
            i += 3;
        } else if (c0 == OP_LOAD && c1 == OP_STORE) {
            out[m++] = (Op){RUN_COPY, a | a1 << 16};
            i++;
        } else if (c0 == OP_LOAD && c1 == OP_CONST && (c2 == OP_ADD || c2 == OP_SUB)) {
            out[m++] = (Op){c2 == OP_ADD ? RUN_LOAD_ADD_C : RUN_LOAD_SUB_C, a1 | a << 16};
            i += 2;
        } else if (c0 == OP_LOAD && arith1) {
            out[m++] = (Op){(uint8_t)(RUN_ADD_L + (c1 - OP_ADD)), a};
            i++;
        } else if (c0 == OP_CONST && c1 == OP_STORE) {
            out[m++] = (Op){RUN_SET, a | a1 << 16};
            i++;
        } else if (c0 == OP_CONST && arith1) {
            out[m++] = (Op){(uint8_t)(RUN_ADD_C + (c1 - OP_ADD)), a};
            i++;
        } else if (c0 == OP_CALL && (a == BUILTIN_MAX || a == BUILTIN_MIN)) {
            out[m++] = (Op){a == BUILTIN_MAX ? RUN_MAX : RUN_MIN, 0};
        } else {
            out[m++] = ops[i];
        }
    }
    return m;
}
_Static_assert(OP_SUB == OP_ADD + 1 && OP_MUL == OP_ADD + 2 && OP_DIV == OP_ADD + 3 &&
                   RUN_SUB_L == RUN_ADD_L + 1 && RUN_MUL_L == RUN_ADD_L + 2 &&
                   RUN_DIV_L == RUN_ADD_L + 3 && RUN_SUB_C == RUN_ADD_C + 1 &&
                   RUN_MUL_C == RUN_ADD_C + 2 && RUN_DIV_C == RUN_ADD_C + 3,
               "fuse maps the four operators by offset");

const Program *pb_finish(ProgramBuilder *b, Arena *keep)
{
    Program *p = arena_alloc(keep, sizeof *p);
    if (!p)
        return NULL;
    p->n_hosts = b->n_hosts;
    p->hosts =
        b->n_hosts ? arena_memdup(keep, b->hosts, (size_t)b->n_hosts * sizeof *b->hosts) : NULL;
    if (b->n_hosts && !p->hosts)
        return NULL;
    p->n_ops = b->n_ops;
    p->ops = arena_memdup(keep, b->ops, (size_t)b->n_ops * sizeof *b->ops);
    p->n_consts = b->n_consts;
    p->consts = arena_memdup(keep, b->consts, (size_t)b->n_consts * sizeof *b->consts);
    p->n_params = b->n_params;
    p->n_slots = b->max_slots;
    p->max_stack = b->max_depth;
    if ((b->n_ops && !p->ops) || (b->n_consts && !p->consts))
        return NULL;
    Op *run = b->n_ops ? arena_alloc(keep, (size_t)b->n_ops * sizeof *run) : NULL;
    if (b->n_ops && !run)
        return NULL;
    p->n_run = run ? fuse(b->ops, b->n_ops, run) : 0;
    p->run = run;
    return p;
}
