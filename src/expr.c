/* expr.c: compiled density functions (see expr.h): the built-ins, the builder and the
 * evaluator. Never parses; never allocates while evaluating. */
#include "config.h"

#include "expr.h"

#include <math.h>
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

double program_eval(const Program *p, const double *args)
{
    double stack[PROGRAM_MAX_STACK], slot[PROGRAM_MAX_SLOTS];
    int sp = 0;
    for (int i = 0; i < p->n_params; i++)
        slot[i] = args[i];
    for (const Op *op = p->ops, *end = p->ops + p->n_ops; op < end; op++) {
        switch ((OpCode)op->code) {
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
        case OP_COUNT:
            break;
        }
    }
    return sp > 0 ? stack[sp - 1] : 0.0;
}

static const char *const op_names[OP_COUNT] = {
    [OP_CONST] = "const",     [OP_LOAD] = "load", [OP_STORE] = "store", [OP_NEG] = "neg",
    [OP_NOT] = "not",         [OP_ADD] = "add",   [OP_SUB] = "sub",     [OP_MUL] = "mul",
    [OP_DIV] = "div",         [OP_POW] = "pow",   [OP_LT] = "lt",       [OP_LE] = "le",
    [OP_GT] = "gt",           [OP_GE] = "ge",     [OP_EQ] = "eq",       [OP_NE] = "ne",
    [OP_AND] = "and",         [OP_OR] = "or",     [OP_COND] = "cond",   [OP_SELECT3] = "select3",
    [OP_SELECT4] = "select4", [OP_CALL] = "call",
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
    b->depth += stack_effect(code, arg);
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

const Program *pb_finish(ProgramBuilder *b, Arena *keep)
{
    Program *p = arena_alloc(keep, sizeof *p);
    if (!p)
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
    return p;
}
