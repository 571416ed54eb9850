/* parse_expr.c: expressions of the .nsc language, in one grammar for both of their uses:
 * constant expressions, evaluated while parsing (vectors, colours, floats), and the bodies of
 * `function { }`, compiled into a Program (expr.h) for the renderer.
 *
 * Every expression is parsed into a small tree in the parser's temporary arena; eval_node
 * folds it to a Val and compile_node emits stack code. Subtrees that do not depend on the
 * function's arguments are folded to constants before they reach the program, so the renderer
 * never re-evaluates what the parser already knew. Never touches the scene beyond its arena. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "parse_int.h"

typedef enum NodeKind {
    N_CONST,      /* val */
    N_VAR,        /* function argument or temporary: slot */
    N_UNARY,      /* op: TK_MINUS or TK_BANG; kids[0] */
    N_BINARY,     /* op: TokKind; kids[0..1] */
    N_COND,       /* kids: condition, then, else */
    N_CALL,       /* op: BuiltinId; kids: arguments (min/max: two or more) */
    N_SELECT,     /* kids: 3 or 4 */
    N_VFUNC,      /* op: KW_VLENGTH...; kids: vector arguments */
    N_VECTOR,     /* kids: 2..5 components */
    N_MEMBER,     /* op: component index 0..4; kids[0] */
    N_COLOUR,     /* op: KW_RGB.. / KW_COLOR (bare) / KW_NONE (start black); kids[0] operand
                   * or NULL; then N_COLOUR_MOD kids */
    N_COLOUR_MOD, /* op: component index; kids[0] */
    N_USERCALL,   /* func; kids: arguments */
    N_SDL         /* op: the keyword of a parse-time built-in (parse_builtin.c); kids: args */
} NodeKind;

struct Node {
    NodeKind kind;
    Token tok;   /* the operator or the primary, for messages */
    Token start; /* first token of the whole subexpression */
    int op;
    int n;
    Node **kids;
    Val val;
    FuncDef *func;
    bool has_var; /* depends on the function's arguments */
};

static Node *parse_expr_level(Parser *p);
static Node *parse_sum(Parser *p);
static Node *parse_unary(Parser *p);

static Val val_float(double v)
{
    Val r = {0};
    r.dim = 1;
    r.v[0] = v;
    return r;
}

static Val val_vec3(Vec3 a)
{
    Val r = {0};
    r.dim = 3;
    r.v[0] = a.x;
    r.v[1] = a.y;
    r.v[2] = a.z;
    return r;
}

static const char *val_type(const Val *v)
{
    if (v->dim == 0)
        return "string";
    static const char *const names[] = {
        "?", "float", "2-component vector", "vector", "4-component vector", "5-component vector"};
    if (v->colour)
        return "colour";
    return names[v->dim >= 1 && v->dim <= 5 ? v->dim : 0];
}

/* Constant expressions live in p->nodes, released once evaluated; function bodies are kept
 * (calls inline them), so they live in p->tmp. */
static void *node_alloc(Parser *p, size_t size)
{
    if (p->fn)
        return tmp_alloc(p, size);
    void *m = arena_alloc(&p->nodes, size);
    if (!m)
        perr(p, &p->tok, "expression too large for memory");
    return m;
}

static Node *new_node(Parser *p, NodeKind kind, const Token *tok, int n)
{
    Node *node = node_alloc(p, sizeof *node);
    node->kind = kind;
    node->tok = *tok;
    node->start = *tok;
    node->n = n;
    if (n > 0)
        node->kids = node_alloc(p, (size_t)n * sizeof *node->kids);
    return node;
}

static void set_kid(Node *n, int i, Node *kid)
{
    n->kids[i] = kid;
    if (kid && kid->has_var)
        n->has_var = true;
}

static Node *const_node(Parser *p, const Token *tok, Val v)
{
    Node *n = new_node(p, N_CONST, tok, 0);
    n->val = v;
    return n;
}

/* A list of nodes built while parsing a variable number of arguments. */
typedef struct NodeList {
    Node *item[64];
    int n;
} NodeList;

/* args -> '(' [expr {',' expr}] ')' */
static void parse_args(Parser *p, NodeList *list, const char *fname)
{
    Token open = expect(p, TK_LPAREN, fname);
    bool saved = p->no_gt, saved_parens = p->in_parens;
    p->no_gt = false;
    p->in_parens = true;
    list->n = 0;
    if (!accept(p, TK_RPAREN)) {
        do {
            if (list->n == 64)
                perr(p, &open, "too many arguments to '%s'", fname);
            list->item[list->n++] = parse_expr_level(p);
        } while (accept(p, TK_COMMA));
        Token *t = next(p);
        if (t->kind != TK_RPAREN)
            perr(p, t, "')' expected (to close '(' of '%s' at line %d), found %s", fname, open.line,
                 describe(p, t));
    }
    p->no_gt = saved;
    p->in_parens = saved_parens;
}

static Node *list_node(Parser *p, NodeKind kind, const Token *tok, const NodeList *list)
{
    Node *n = new_node(p, kind, tok, list->n);
    for (int i = 0; i < list->n; i++)
        set_kid(n, i, list->item[i]);
    return n;
}

static int builtin_for_keyword(Keyword kw)
{
    switch (kw) {
    case KW_ABS:
        return BUILTIN_ABS;
    case KW_ACOS:
        return BUILTIN_ACOS;
    case KW_ACOSH:
        return BUILTIN_ACOSH;
    case KW_ASIN:
        return BUILTIN_ASIN;
    case KW_ASINH:
        return BUILTIN_ASINH;
    case KW_ATAN:
        return BUILTIN_ATAN;
    case KW_ATAN2:
        return BUILTIN_ATAN2;
    case KW_ATANH:
        return BUILTIN_ATANH;
    case KW_CEIL:
        return BUILTIN_CEIL;
    case KW_COS:
        return BUILTIN_COS;
    case KW_COSH:
        return BUILTIN_COSH;
    case KW_DEGREES:
        return BUILTIN_DEGREES;
    case KW_DIV:
        return BUILTIN_DIV;
    case KW_EXP:
        return BUILTIN_EXP;
    case KW_FLOOR:
        return BUILTIN_FLOOR;
    case KW_INT:
        return BUILTIN_INT;
    case KW_LN:
        return BUILTIN_LN;
    case KW_LOG:
        return BUILTIN_LOG;
    case KW_MAX:
        return BUILTIN_MAX;
    case KW_MIN:
        return BUILTIN_MIN;
    case KW_MOD:
        return BUILTIN_MOD;
    case KW_POW:
        return BUILTIN_POW;
    case KW_RADIANS:
        return BUILTIN_RADIANS;
    case KW_SIN:
        return BUILTIN_SIN;
    case KW_SINH:
        return BUILTIN_SINH;
    case KW_SQRT:
        return BUILTIN_SQRT;
    case KW_TAN:
        return BUILTIN_TAN;
    case KW_TANH:
        return BUILTIN_TANH;
    default:
        return -1;
    }
}

static int colour_component(Keyword kw)
{
    switch (kw) {
    case KW_RED:
        return 0;
    case KW_GREEN:
        return 1;
    case KW_BLUE:
        return 2;
    case KW_FILTER:
        return 3;
    case KW_TRANSMIT:
        return 4;
    default:
        return -1;
    }
}

static int axis_of(Keyword kw)
{
    return kw == KW_X ? 0 : kw == KW_Y ? 1 : 2;
}

static bool is_colour_keyword(Keyword kw)
{
    return kw == KW_RGB || kw == KW_RGBF || kw == KW_RGBT || kw == KW_RGBFT || kw == KW_COLOR ||
           kw == KW_COLOUR || colour_component(kw) >= 0;
}

bool starts_expression(Parser *p, const Token *t)
{
    switch (t->kind) {
    case TK_NUMBER:
    case TK_LPAREN:
    case TK_LT:
    case TK_MINUS:
    case TK_PLUS:
    case TK_BANG:
    case TK_STRING:
        return true;
    case TK_IDENT: {
        Symbol *s = lookup(p, t);
        return s && (s->kind == SYM_VALUE || s->kind == SYM_FUNCTION || s->kind == SYM_STRING ||
                     s->kind == SYM_SPLINE);
    }
    case TK_KEYWORD:
        switch (t->kw) {
        case KW_X:
        case KW_Y:
        case KW_Z:
        case KW_PI:
        case KW_TRUE:
        case KW_FALSE:
        case KW_ON:
        case KW_OFF:
        case KW_YES:
        case KW_NO:
        case KW_VERSION:
        case KW_IMAGE_WIDTH:
        case KW_IMAGE_HEIGHT:
        case KW_SELECT:
        case KW_VLENGTH:
        case KW_VNORMALIZE:
        case KW_VDOT:
        case KW_VCROSS:
        case KW_CLOCK:
        case KW_CLOCK_ON:
        case KW_NOW:
        case KW_DEFINED:
        case KW_DIMENSIONS:
        case KW_DIMENSION_SIZE:
        case KW_TRACE:
        case KW_INSIDE:
        case KW_MIN_EXTENT:
        case KW_MAX_EXTENT:
            return true;
        default: {
            int lo, hi;
            return builtin_for_keyword(t->kw) >= 0 || is_colour_keyword(t->kw) ||
                   sdl_builtin_arity(t->kw, &lo, &hi);
        }
        }
    default:
        return false;
    }
}

/* In a function body x, y, z and the declared parameter names are variables. */
static int param_slot(Parser *p, const char *name)
{
    if (!p->fn)
        return -1;
    for (int i = 0; i < p->fn->n_params; i++)
        if (strcmp(p->fn->params[i], name) == 0)
            return i;
    return -1;
}

static Node *var_node(Parser *p, const Token *t, int slot)
{
    Node *n = new_node(p, N_VAR, t, 0);
    n->op = slot;
    n->has_var = true;
    return n;
}

/* colour -> ['color'|'colour'] ( ('rgb'|'rgbf'|'rgbt'|'rgbft') sum | sum | ) {component sum}
 * component -> 'red' | 'green' | 'blue' | 'filter' | 'transmit' */
static Node *parse_colour_node(Parser *p, Token *first)
{
    Token start = *first;
    Keyword kind = KW_NONE;
    Node *operand = NULL;
    Token *t = first;
    if (t->kw == KW_COLOR || t->kw == KW_COLOUR) {
        t = next(p);
        if (t->kind == TK_KEYWORD &&
            (t->kw == KW_RGB || t->kw == KW_RGBF || t->kw == KW_RGBT || t->kw == KW_RGBFT)) {
            kind = t->kw;
            operand = parse_sum(p);
        } else if (t->kind == TK_KEYWORD && colour_component(t->kw) >= 0) {
            unget(p);
        } else {
            unget(p);
            kind = KW_COLOR;
            operand = parse_sum(p);
        }
    } else if (t->kw == KW_RGB || t->kw == KW_RGBF || t->kw == KW_RGBT || t->kw == KW_RGBFT) {
        kind = t->kw;
        operand = parse_sum(p);
    } else {
        unget(p); /* starts with a component keyword */
    }
    NodeList mods = {.n = 0};
    for (;;) {
        Token *m = lookahead(p);
        int c = m->kind == TK_KEYWORD ? colour_component(m->kw) : -1;
        if (c < 0)
            break;
        m = next(p);
        Node *mod = new_node(p, N_COLOUR_MOD, m, 1);
        mod->op = c;
        set_kid(mod, 0, parse_sum(p));
        if (mods.n == 64)
            perr(p, m, "too many colour components");
        mods.item[mods.n++] = mod;
    }
    Node *n = new_node(p, N_COLOUR, &start, 1 + mods.n);
    n->op = kind;
    set_kid(n, 0, operand);
    for (int i = 0; i < mods.n; i++)
        set_kid(n, 1 + i, mods.item[i]);
    return n;
}

/* defined -> 'defined' '(' IDENT ')'
 * dimensions -> 'dimensions' '(' IDENT ')'
 * dimension_size -> 'dimension_size' '(' IDENT ',' expr ')' */
static double parse_identifier_query(Parser *p, const Token *kw)
{
    const char *name = lex_keyword_name(kw->kw);
    Token open = expect(p, TK_LPAREN, name);
    Token id = kw->kw == KW_DEFINED ? *next_name(p) : *next(p);
    double r = 0;
    if (kw->kw == KW_DEFINED) {
        r = name_is_defined(p, &id);
    } else {
        Symbol *s = lookup(p, &id);
        if (!s || s->kind != SYM_ARRAY)
            perr(p, &id, "'%s' needs an array, found %s", name, describe(p, &id));
        const Array *a = s->u.array;
        if (kw->kw == KW_DIMENSIONS) {
            r = a->ndim;
        } else {
            expect(p, TK_COMMA, "the array");
            bool saved = p->in_parens;
            p->in_parens = true;
            double d = parse_float(p);
            p->in_parens = saved;
            int i = d >= 1 && d < 6 ? (int)d : 0;
            r = i >= 1 && i <= a->ndim ? a->size[i - 1] : 0; /* POV-Ray: 0 outside */
        }
    }
    Token *c = next(p);
    if (c->kind != TK_RPAREN)
        perr(p, c, "')' expected (to close '(' of '%s' at line %d), found %s", name, open.line,
             describe(p, c));
    return r;
}

/* primary -> NUMBER | STRING | '(' expr ')' | '<' expr {[','] expr} [','] '>' | IDENT [args]
 *          | builtin args | parse_builtin args | 'x' | 'y' | 'z' | 't' | 'u' | 'v' | 'pi'
 *          | boolean | 'version' | 'image_width' | 'image_height' | 'clock' | 'clock_on'
 *          | 'now' | defined | dimensions | dimension_size | trace | inside | extent
 *          | SPLINE_ID '(' expr [',' spline_kind] ')' | colour */
static Node *parse_primary(Parser *p)
{
    Token *t = next(p);
    Token tok = *t;
    switch (t->kind) {
    case TK_NUMBER:
        return const_node(p, &tok, val_float(t->num));
    case TK_STRING: {
        if (p->fn)
            perr(p, &tok, "strings are not allowed in a function");
        Val v = {0};
        size_t n = strlen(t->text);
        char *copy = tmp_alloc(p, n + 1);
        memcpy(copy, t->text, n + 1);
        v.str = copy;
        return const_node(p, &tok, v);
    }
    case TK_LPAREN: {
        bool saved = p->no_gt, saved_parens = p->in_parens;
        p->no_gt = false;
        p->in_parens = true;
        Node *inner = parse_expr_level(p); /* one bracket deeper: directives run there */
        p->no_gt = saved;
        p->in_parens = saved_parens;
        expect_close(p, TK_RPAREN, &tok);
        inner->start = tok;
        return inner;
    }
    case TK_LT: {
        bool saved = p->no_gt, saved_parens = p->in_parens;
        int saved_hold = p->hold_depth;
        p->no_gt = true;
        p->in_parens = false; /* a component is a sum unless it has parentheses of its own */
        p->hold_depth = -1;   /* <1, #if (0) 2 #else 5 #end, 3> works, as in POV-Ray */
        NodeList comps = {.n = 0};
        do { /* commas are optional, as POV-Ray reads them: <-1 0 0>; one may end it */
            if (comps.n == 5)
                perr(p, &tok, "a vector has at most 5 components");
            comps.item[comps.n++] = parse_expr_level(p);
        } while ((accept(p, TK_COMMA) && lookahead(p)->kind != TK_GT) ||
                 starts_expression(p, lookahead(p)));
        p->no_gt = saved;
        p->in_parens = saved_parens;
        p->hold_depth = saved_hold;
        Token *c = next(p);
        if (c->kind != TK_GT)
            perr(p, c, "'>' expected (to close '<' at line %d), found %s", tok.line,
                 describe(p, c));
        if (comps.n < 2)
            perr(p, &tok, "a vector needs at least 2 components");
        return list_node(p, N_VECTOR, &tok, &comps);
    }
    case TK_IDENT: {
        const char *name = token_text(p, &tok);
        int slot = param_slot(p, name);
        if (slot >= 0)
            return var_node(p, &tok, slot);
        Symbol *s = lookup(p, &tok);
        if (!s && strcmp(name, "f_noise3d") == 0) {
            /* POV-Ray declares it in functions.inc (from an internal function); nullray
             * has it built in, so scenes need not include that file */
            NodeList args;
            parse_args(p, &args, name);
            if (args.n != 3)
                perr(p, &tok, "'f_noise3d' takes 3 arguments, %d given", args.n);
            Node *n = list_node(p, N_CALL, &tok, &args);
            n->op = BUILTIN_F_NOISE3D;
            return n;
        }
        if (!s)
            perr(p, &tok, "unknown identifier '%s'", name);
        if (s->kind == SYM_VALUE)
            return const_node(p, &tok, s->u.val);
        if (s->kind == SYM_STRING) {
            if (p->fn)
                perr(p, &tok, "strings are not allowed in a function");
            Val v = {0};
            v.str = s->u.str;
            return const_node(p, &tok, v);
        }
        if (s->kind == SYM_FUNCTION) {
            FuncDef *fd = s->u.func; /* the arguments may end the macro call s came from */
            if (fd->missing && !p->fn_soft)
                perr(p, &tok, "'%s' is %s, which nullray does not have", name, fd->missing);
            NodeList args;
            parse_args(p, &args, name);
            const char *lacks = fd->missing;
            if (!lacks && p->fn && p->fn_soft && (fd->transform || fd->spline))
                lacks = "a vector function";
            if (lacks) { /* fn_soft: 0 stands in; the caller leaves its object out */
                if (!p->fn_missing) {
                    p->fn_missing = lacks;
                    p->fn_missing_at = tok;
                }
                return const_node(p, &tok, val_float(0));
            }
            if (args.n != fd->n_params)
                perr(p, &tok, "function '%s' takes %d argument%s, %d given", name, fd->n_params,
                     fd->n_params == 1 ? "" : "s", args.n);
            Node *n = list_node(p, N_USERCALL, &tok, &args);
            n->func = fd;
            return n;
        }
        if (s->kind == SYM_ARRAY)
            perr(p, &tok, "'%s' is an array: an element is read as %s[i]", name, name);
        if (s->kind == SYM_SPLINE) { /* S(t [, kind]) */
            Spline *sp = s->u.spline;
            if (p->fn)
                perr(p, &tok, "a spline gives a vector: not allowed in a function");
            Token open = expect(p, TK_LPAREN, name);
            bool saved_parens = p->in_parens;
            p->in_parens = true;
            double t = parse_float(p);
            SplineKind kind = SPLINE_NONE;
            if (accept(p, TK_COMMA) && (kind = parse_spline_kind(p)) == SPLINE_NONE)
                perr(p, &p->tok, "a spline kind expected after the spline's parameter");
            p->in_parens = saved_parens;
            expect_close(p, TK_RPAREN, &open);
            return const_node(p, &tok, spline_value(p, sp, t, kind));
        }
        static const char *const kinds[SYM_KIND_COUNT] = {
            [SYM_STRING] = "a string",
            [SYM_OBJECT] = "an object",
            [SYM_LIGHT] = "a light_source",
            [SYM_CAMERA] = "a camera",
            [SYM_PIGMENT] = "a pigment",
            [SYM_FINISH] = "a finish",
            [SYM_TEXTURE] = "a texture",
            [SYM_INTERIOR] = "an interior",
            [SYM_MEDIA] = "a media",
            [SYM_DENSITY] = "a density",
            [SYM_MACRO] = "a macro",
            [SYM_FILE] = "a file",
            [SYM_OPAQUE] = "a feature nullray does not model",
            [SYM_COLOUR_MAP] = "a colour_map",
            [SYM_TRANSFORM] = "a transform",
            [SYM_SPLINE] = "a spline",
            [SYM_NORMAL] = "a normal",
            [SYM_SKY] = "a sky_sphere",
            [SYM_MATERIAL] = "a material",
        };
        perr(p, &tok, "'%s' is %s; a number, vector or colour is expected here", name,
             kinds[s->kind] ? kinds[s->kind] : "not a value");
    }
    case TK_KEYWORD: {
        if (t->kw == KW_X || t->kw == KW_Y || t->kw == KW_Z) {
            int axis = axis_of(t->kw);
            if (p->fn) {
                int slot = param_slot(p, axis == 0 ? "x" : axis == 1 ? "y" : "z");
                if (slot < 0)
                    perr(p, &tok, "'%s' is not a parameter of this function",
                         lex_keyword_name(t->kw));
                return var_node(p, &tok, slot);
            }
            Val v = val_vec3(v3(axis == 0, axis == 1, axis == 2));
            return const_node(p, &tok, v);
        }
        if (p->fn && (t->kw == KW_U || t->kw == KW_V)) { /* POV-Ray: x and y by other names */
            int slot = param_slot(p, t->kw == KW_U ? "x" : "y");
            if (slot < 0)
                perr(p, &tok, "'%s' (a function's x or y) is not a parameter of this function",
                     lex_keyword_name(t->kw));
            return var_node(p, &tok, slot);
        }
        if (t->kw == KW_T || t->kw == KW_U || t->kw == KW_V) {
            /* POV-Ray's other built-in vectors: u = <1,0>, v = <0,1>, t = <0,0,0,1> */
            if (p->fn)
                perr(p, &tok, "'%s' is not supported in a function", lex_keyword_name(t->kw));
            Val v = {0};
            v.dim = t->kw == KW_T ? 4 : 2;
            v.v[t->kw == KW_T ? 3 : t->kw == KW_U ? 0 : 1] = 1.0;
            return const_node(p, &tok, v);
        }
        switch (t->kw) {
        case KW_PI:
            return const_node(p, &tok, val_float(M_PI));
        case KW_TRUE:
        case KW_ON:
        case KW_YES:
            return const_node(p, &tok, val_float(1));
        case KW_FALSE:
        case KW_OFF:
        case KW_NO:
            return const_node(p, &tok, val_float(0));
        case KW_VERSION:
            return const_node(p, &tok, val_float(p->version));
        case KW_CLOCK:
            return const_node(p, &tok, val_float(p->opt->clock));
        case KW_CLOCK_ON:
            return const_node(p, &tok, val_float(p->opt->clock_on ? 1 : 0));
        case KW_NOW:
            return const_node(p, &tok, val_float(days_since_2000()));
        case KW_DEFINED:
        case KW_DIMENSIONS:
        case KW_DIMENSION_SIZE:
            return const_node(p, &tok, val_float(parse_identifier_query(p, &tok)));
        case KW_TRACE:
        case KW_INSIDE:
        case KW_MIN_EXTENT:
        case KW_MAX_EXTENT:
            if (p->fn)
                perr(p, &tok, "'%s' is not allowed in a function", lex_keyword_name(tok.kw));
            return const_node(p, &tok, parse_object_query(p, &tok));
        case KW_IMAGE_WIDTH:
            return const_node(p, &tok,
                              val_float(p->opt->image_width > 0 ? p->opt->image_width : 320));
        case KW_IMAGE_HEIGHT:
            return const_node(p, &tok,
                              val_float(p->opt->image_height > 0 ? p->opt->image_height : 240));
        case KW_SELECT: {
            NodeList args;
            parse_args(p, &args, "select");
            if (args.n != 3 && args.n != 4)
                perr(p, &tok, "'select' takes 3 or 4 arguments, %d given", args.n);
            return list_node(p, N_SELECT, &tok, &args);
        }
        case KW_VLENGTH:
        case KW_VNORMALIZE:
        case KW_VDOT:
        case KW_VCROSS: {
            NodeList args;
            const char *name = lex_keyword_name(t->kw);
            int want = (t->kw == KW_VDOT || t->kw == KW_VCROSS) ? 2 : 1;
            parse_args(p, &args, name);
            if (args.n != want)
                perr(p, &tok, "'%s' takes %d argument%s, %d given", name, want,
                     want == 1 ? "" : "s", args.n);
            Node *n = list_node(p, N_VFUNC, &tok, &args);
            n->op = tok.kw;
            return n;
        }
        default:
            break;
        }
        int bi = builtin_for_keyword(t->kw);
        if (bi >= 0) {
            NodeList args;
            const char *name = builtin_name((BuiltinId)bi);
            parse_args(p, &args, name);
            int want = builtin_arity((BuiltinId)bi);
            bool variadic = bi == BUILTIN_MIN || bi == BUILTIN_MAX;
            if (variadic ? args.n < 2 : args.n != want)
                perr(p, &tok, "'%s' takes %s%d argument%s, %d given", name,
                     variadic ? "at least " : "", want, want == 1 ? "" : "s", args.n);
            Node *n = list_node(p, N_CALL, &tok, &args);
            n->op = bi;
            return n;
        }
        if (is_colour_keyword(t->kw)) {
            if (p->fn)
                perr(p, &tok, "colours are not allowed in a function");
            return parse_colour_node(p, t);
        }
        int lo, hi;
        if (sdl_builtin_arity(t->kw, &lo, &hi)) {
            NodeList args;
            const char *name = lex_keyword_name(t->kw);
            parse_args(p, &args, name);
            if (args.n < lo || args.n > hi)
                perr(p, &tok, "'%s' takes %s%d argument%s, %d given", name,
                     hi > lo ? "at least " : "", lo, lo == 1 ? "" : "s", args.n);
            Node *n = list_node(p, N_SDL, &tok, &args);
            n->op = tok.kw;
            return n;
        }
        perr(p, &tok, "expression expected, found %s", describe(p, &tok));
    }
    case TK_UNSUPPORTED:
        perr(p, &tok, "'%s' is not supported by nullray", token_text(p, &tok));
    default:
        perr(p, &tok, "expression expected, found %s", describe(p, &tok));
    }
}

/* postfix -> primary {'.' member}
 * member -> 'x' | 'y' | 'z' | 't' | 'u' | 'v' | 'red' | 'green' | 'blue' | 'filter'
 *         | 'transmit' | 'gray' */
static Node *parse_postfix(Parser *p)
{
    Node *n = parse_primary(p);
    while (accept(p, TK_DOT)) {
        Token *m = next(p);
        Token mt = *m;
        int index = -1;
        if (m->kind == TK_KEYWORD) {
            if (m->kw == KW_X || m->kw == KW_Y || m->kw == KW_Z)
                index = axis_of(m->kw);
            else
                index = colour_component(m->kw);
            if (m->kw == KW_T)
                index = 3;
            if (m->kw == KW_U || m->kw == KW_V) /* of a 2-component (uv) vector */
                index = m->kw == KW_U ? 0 : 1;
            if (m->kw == KW_GRAY)
                index = 5; /* N_MEMBER 5: POV-Ray's grey of a colour */
        }
        if (index < 0)
            perr(p, &mt, "component name expected after '.', found %s", describe(p, &mt));
        if (p->fn_soft && p->fn_missing) { /* a component of the stand-in 0 */
            n = const_node(p, &mt, val_float(0));
            continue;
        }
        Node *mem = new_node(p, N_MEMBER, &mt, 1);
        mem->op = index;
        mem->start = n->start;
        set_kid(mem, 0, n);
        n = mem;
    }
    if (lookahead(p)->kind == TK_CARET)
        perr(p, &p->tok, "'^' is not an operator in POV-Ray's language: write pow(a, b)");
    return n;
}

static Node *binary(Parser *p, const Token *op, Node *a, Node *b)
{
    Node *n = new_node(p, N_BINARY, op, 2);
    n->op = op->kind;
    n->start = a->start;
    set_kid(n, 0, a);
    set_kid(n, 1, b);
    return n;
}

/* unary -> ('-' | '+' | '!') unary | postfix */
static Node *parse_unary(Parser *p)
{
    Token *t = next(p);
    if (t->kind == TK_MINUS || t->kind == TK_BANG || t->kind == TK_PLUS) {
        Token op = *t;
        enter_level(p);
        Node *kid = parse_unary(p);
        leave_level(p);
        if (op.kind == TK_PLUS)
            return kid;
        Node *n = new_node(p, N_UNARY, &op, 1);
        n->op = op.kind;
        set_kid(n, 0, kid);
        return n;
    }
    unget(p);
    return parse_postfix(p);
}

/* product -> unary {('*' | '/') unary} */
static Node *parse_product(Parser *p)
{
    Node *a = parse_unary(p);
    for (;;) {
        Token *t = lookahead(p);
        if (t->kind != TK_STAR && t->kind != TK_SLASH)
            return a;
        Token op = *next(p);
        a = binary(p, &op, a, parse_unary(p));
    }
}

/* sum -> product {('+' | '-') product} */
static Node *parse_sum(Parser *p)
{
    enter_level(p);
    Node *a = parse_product(p);
    for (;;) {
        Token *t = lookahead(p);
        if (t->kind != TK_PLUS && t->kind != TK_MINUS) {
            leave_level(p);
            return a;
        }
        Token op = *next(p);
        a = binary(p, &op, a, parse_product(p));
    }
}

/* rel -> sum {('<' | '<=' | '=' | '!=' | '>=' | '>') sum}   ('>' closes a vector inside '<>') */
static Node *parse_rel(Parser *p)
{
    Node *a = parse_sum(p);
    for (;;) {
        Token *t = lookahead(p);
        bool is_rel = t->kind == TK_LT || t->kind == TK_LE || t->kind == TK_EQ ||
                      t->kind == TK_NE || t->kind == TK_GE || (t->kind == TK_GT && !p->no_gt);
        if (!is_rel)
            return a;
        Token op = *next(p);
        a = binary(p, &op, a, parse_sum(p));
    }
}

/* and -> rel {'&' rel}   (functions: '&' binds tighter than '|') */
static Node *parse_and(Parser *p)
{
    Node *a = parse_rel(p);
    while (accept(p, TK_AMP)) {
        Token op = p->tok;
        a = binary(p, &op, a, parse_rel(p));
    }
    return a;
}

/* or -> and {'|' and}            in a function
 * or -> rel {('&' | '|') rel}    elsewhere: POV-Ray gives '&' and '|' one level there */
static Node *parse_or(Parser *p)
{
    if (!p->fn) {
        Node *a = parse_rel(p);
        for (;;) {
            Token *t = lookahead(p);
            if (t->kind != TK_AMP && t->kind != TK_BAR)
                return a;
            Token op = *next(p);
            a = binary(p, &op, a, parse_rel(p));
        }
    }
    Node *a = parse_and(p);
    while (accept(p, TK_BAR)) {
        Token op = p->tok;
        a = binary(p, &op, a, parse_and(p));
    }
    return a;
}

/* expr -> or ['?' expr ':' expr]   inside parentheses and function bodies
 * expr -> sum                      elsewhere, as POV-Ray reads it */
/* So `light_source { <0,0,-9> <1,1,1> }` is a position and a colour, not a comparison. */
static Node *parse_expr_level(Parser *p)
{
    if (!p->in_parens && !p->fn)
        return parse_sum(p);
    enter_level(p);
    Node *c = parse_or(p);
    if (accept(p, TK_QUESTION)) {
        Token q = p->tok;
        Node *a = parse_expr_level(p);
        expect(p, TK_COLON, "'?' expression");
        Node *b = parse_expr_level(p);
        Node *n = new_node(p, N_COND, &q, 3);
        n->start = c->start;
        set_kid(n, 0, c);
        set_kid(n, 1, a);
        set_kid(n, 2, b);
        c = n;
    }
    leave_level(p);
    return c;
}

Node *parse_expr_node(Parser *p)
{
    return parse_expr_level(p);
}

/* ---- constant evaluation ---- */

static void enter_tree(Parser *p, const Node *n)
{
    if (++p->expr_depth > MAX_EXPR_DEPTH)
        perr(p, &n->tok, "expression too long or too deeply nested (more than %d levels)",
             MAX_EXPR_DEPTH);
}

static void leave_tree(Parser *p)
{
    p->expr_depth--;
}

static void check_finite(Parser *p, const Node *n, const Val *v)
{
    for (int i = 0; i < v->dim; i++)
        if (!isfinite(v->v[i]))
            perr(p, &n->tok, "the result is not a finite number");
}

static double need_float(Parser *p, Node *n)
{
    Val v = eval_node(p, n);
    if (v.dim != 1)
        perr(p, &n->start, "float expected, found a %s", val_type(&v));
    return v.v[0];
}

static Vec3 need_vector(Parser *p, Node *n)
{
    Val v = eval_node(p, n);
    if (v.dim == 0)
        perr(p, &n->start, "vector expected, found a string");
    if (v.dim == 1)
        return v3(v.v[0], v.v[0], v.v[0]);
    return v3(v.v[0], v.v[1], v.dim > 2 ? v.v[2] : 0.0);
}

/* Brings a and b to the same size: a float spreads over every component, a shorter vector
 * gets zeros (POV-Ray's promotion). */
static void promote(Val *a, Val *b)
{
    if (a->dim == b->dim)
        return;
    Val *small = a->dim < b->dim ? a : b;
    int dim = a->dim > b->dim ? a->dim : b->dim;
    if (small->dim == 1)
        for (int i = 1; i < dim; i++)
            small->v[i] = small->v[0];
    small->dim = dim;
}

bool is_true(double v)
{
    return fabs(v) > POV_EPSILON;
}

static Val eval_numbers(Parser *p, Node *n, Val va, Val vb);

/* Strings compare by strcmp inside parentheses (POV-Ray); nothing else works on them. */
static Val eval_string_binary(Parser *p, Node *n, const Val *a, const Val *b)
{
    TokKind op = (TokKind)n->op;
    if (a->dim != 0 || b->dim != 0)
        perr(p, &n->tok, "a string and a %s cannot be combined with %s",
             val_type(a->dim == 0 ? b : a), describe(p, &n->tok));
    int c = strcmp(a->str, b->str);
    double r;
    switch (op) {
    case TK_LT:
        r = c < 0;
        break;
    case TK_LE:
        r = c <= 0;
        break;
    case TK_GT:
        r = c > 0;
        break;
    case TK_GE:
        r = c >= 0;
        break;
    case TK_EQ:
        r = c == 0;
        break;
    case TK_NE:
        r = c != 0;
        break;
    default:
        perr(p, &n->tok, "%s does not work on strings (only comparisons do)", describe(p, &n->tok));
    }
    return val_float(r);
}

static Val eval_binary(Parser *p, Node *n)
{
    TokKind op = (TokKind)n->op;
    if (op != TK_AMP && op != TK_BAR) {
        /* strings: evaluate each side once, and only then decide */
        Val a = eval_node(p, n->kids[0]), b = eval_node(p, n->kids[1]);
        if (a.dim == 0 || b.dim == 0)
            return eval_string_binary(p, n, &a, &b);
        return eval_numbers(p, n, a, b);
    }
    double a = need_float(p, n->kids[0]), b = need_float(p, n->kids[1]);
    return val_float(op == TK_AMP ? (is_true(a) && is_true(b)) : (is_true(a) || is_true(b)));
}

static Val eval_numbers(Parser *p, Node *n, Val va, Val vb)
{
    TokKind op = (TokKind)n->op;
    if (op != TK_PLUS && op != TK_MINUS && op != TK_STAR && op != TK_SLASH) {
        /* POV-Ray compares constants with a tolerance: 1 = 1 + 1e-11 holds */
        if (va.dim != 1)
            perr(p, &n->kids[0]->start, "float expected, found a %s", val_type(&va));
        if (vb.dim != 1)
            perr(p, &n->kids[1]->start, "float expected, found a %s", val_type(&vb));
        double a = va.v[0], b = vb.v[0], r = 0;
        switch (op) {
        case TK_LT:
            r = a < b;
            break;
        case TK_LE:
            r = a <= b + POV_EPSILON;
            break;
        case TK_GT:
            r = a > b;
            break;
        case TK_GE:
            r = a >= b - POV_EPSILON;
            break;
        case TK_EQ:
            r = fabs(a - b) <= POV_EPSILON;
            break;
        case TK_NE:
            r = fabs(a - b) > POV_EPSILON;
            break;
        case TK_AMP:
            r = is_true(a) && is_true(b);
            break;
        case TK_BAR:
            r = is_true(a) || is_true(b);
            break;
        default:
            break;
        }
        return val_float(r);
    }
    Val a = va, b = vb;
    promote(&a, &b);
    Val r = a;
    r.colour = a.colour || b.colour;
    for (int i = 0; i < a.dim; i++) {
        switch (op) {
        case TK_PLUS:
            r.v[i] = a.v[i] + b.v[i];
            break;
        case TK_MINUS:
            r.v[i] = a.v[i] - b.v[i];
            break;
        case TK_STAR:
            r.v[i] = a.v[i] * b.v[i];
            break;
        default:
            if (b.v[i] == 0.0)
                perr(p, &n->tok, "division by zero");
            r.v[i] = a.v[i] / b.v[i];
            break;
        }
    }
    return r;
}

/* The colour a bare value means where a colour is expected (POV-Ray's rule): a float fills
 * all five components, filter and transmit too; a vector fills r g b filter transmit in
 * order, missing components being 0. */
static Val to_colour(Parser *p, const Token *at, Val v)
{
    if (v.colour)
        return v;
    if (v.dim == 0)
        perr(p, at, "colour expected, found a string");
    Val c = {0};
    c.dim = 5;
    c.colour = true;
    for (int i = 0; i < 5; i++)
        c.v[i] = v.dim == 1 ? v.v[0] : i < v.dim ? v.v[i] : 0.0;
    return c;
}

/* rgb, rgbf, rgbt, rgbft as POV-Ray reads them: a float fills the named components; a vector
 * fills them in order (missing ones 0). Extra components are kept for rgb and rgbf, dropped
 * for rgbt, with POV-Ray's "suspicious expression" warning. */
static Val eval_colour(Parser *p, Node *n)
{
    Val c = {0};
    c.dim = 5;
    c.colour = true;
    Node *operand = n->kids[0];
    if (operand) {
        Val v = eval_node(p, operand);
        Keyword kind = (Keyword)n->op;
        if (v.dim == 0)
            perr(p, &operand->start, "colour expected, found a string");
        if (kind == KW_COLOR) {
            c = to_colour(p, &operand->start, v);
        } else if (v.dim == 1) {
            c.v[0] = c.v[1] = c.v[2] = v.v[0];
            if (kind == KW_RGBF || kind == KW_RGBFT)
                c.v[3] = v.v[0];
            if (kind == KW_RGBT || kind == KW_RGBFT)
                c.v[4] = v.v[0];
        } else {
            int named = kind == KW_RGB ? 3 : kind == KW_RGBFT ? 5 : 4;
            if (v.dim > named)
                pwarn(p, &operand->start,
                      "suspicious expression after '%s': %d components "
                      "given, %d expected",
                      lex_keyword_name(kind), v.dim, named);
            for (int i = 0; i < v.dim && i < 5; i++)
                c.v[i] = v.v[i];
            if (kind == KW_RGBT) {
                c.v[4] = v.dim > 3 ? v.v[3] : 0.0;
                c.v[3] = 0.0;
            }
        }
    }
    for (int i = 1; i < n->n; i++)
        c.v[n->kids[i]->op] = need_float(p, n->kids[i]->kids[0]);
    return c;
}

Val eval_node(Parser *p, Node *n)
{
    Val r = {0};
    enter_tree(p, n);
    switch (n->kind) {
    case N_CONST:
        r = n->val;
        break;
    case N_VAR:
        perr(p, &n->tok, "a function argument cannot be used outside its function");
    case N_UNARY: {
        r = eval_node(p, n->kids[0]);
        if (r.dim == 0)
            perr(p, &n->tok, "%s does not work on a string", describe(p, &n->tok));
        if (n->op == TK_BANG) {
            if (r.dim != 1)
                perr(p, &n->kids[0]->start, "float expected, found a %s", val_type(&r));
            r.v[0] = !is_true(r.v[0]);
        } else {
            for (int i = 0; i < r.dim; i++)
                r.v[i] = -r.v[i];
        }
    } break;
    case N_BINARY:
        r = eval_binary(p, n);
        break;
    case N_COND:
        r = eval_node(p, is_true(need_float(p, n->kids[0])) ? n->kids[1] : n->kids[2]);
        break;
    case N_SELECT: {
        double s = need_float(p, n->kids[0]);
        int pick = s < 0 ? 1 : (n->n == 3 || s == 0) ? 2 : 3;
        for (int i = 1; i < n->n; i++) { /* every argument once, as POV-Ray (rand advances) */
            Val v = eval_node(p, n->kids[i]);
            if (v.dim != 1)
                perr(p, &n->kids[i]->start, "float expected, found a %s", val_type(&v));
            if (i == pick)
                r = v;
        }
    } break;
    case N_SDL: {
        Val *args = node_alloc(p, (size_t)(n->n ? n->n : 1) * sizeof *args);
        for (int i = 0; i < n->n; i++)
            args[i] = eval_node(p, n->kids[i]);
        r = sdl_builtin(p, &n->tok, (Keyword)n->op, args, n->n);
    } break;
    case N_CALL: {
        double args[64] = {0};
        for (int i = 0; i < n->n; i++)
            args[i] = need_float(p, n->kids[i]);
        double v = args[0];
        if (n->op == BUILTIN_MIN || n->op == BUILTIN_MAX) {
            for (int i = 1; i < n->n; i++)
                v = (n->op == BUILTIN_MIN) ? fmin(v, args[i]) : fmax(v, args[i]);
        } else {
            if ((n->op == BUILTIN_MOD || n->op == BUILTIN_DIV) && args[1] == 0.0)
                perr(p, &n->tok, "division by zero in '%s'", builtin_name((BuiltinId)n->op));
            v = builtin_apply((BuiltinId)n->op, args);
            if (!isfinite(v))
                perr(p, &n->tok, "'%s' is undefined for %s %.6g%s", builtin_name((BuiltinId)n->op),
                     n->n > 1 ? "arguments" : "argument", args[0], n->n > 1 ? ", ..." : "");
        }
        r = val_float(v);
    } break;
    case N_VFUNC: {
        Vec3 a = need_vector(p, n->kids[0]);
        if (n->op == KW_VLENGTH) {
            r = val_float(v3_length(a));
        } else if (n->op == KW_VNORMALIZE) {
            if (v3_length(a) == 0.0)
                perr(p, &n->tok, "cannot normalize a zero-length vector");
            r = val_vec3(v3_normalize(a));
        } else {
            Vec3 b = need_vector(p, n->kids[1]);
            r = n->op == KW_VDOT ? val_float(v3_dot(a, b)) : val_vec3(v3_cross(a, b));
        }
    } break;
    case N_VECTOR:
        r.dim = n->n;
        for (int i = 0; i < n->n; i++)
            r.v[i] = need_float(p, n->kids[i]);
        break;
    case N_MEMBER: {
        Val v = eval_node(p, n->kids[0]);
        if (n->op == 5 && v.dim >= 3) { /* .gray: POV-Ray's weights */
            r = val_float(0.297 * v.v[0] + 0.589 * v.v[1] + 0.114 * v.v[2]);
            break;
        }
        if (v.dim <= 1 || n->op >= v.dim)
            perr(p, &n->tok, "a %s has no component '%s'", val_type(&v), token_text(p, &n->tok));
        r = val_float(v.v[n->op]);
    } break;
    case N_COLOUR:
        r = eval_colour(p, n);
        break;
    case N_COLOUR_MOD:
        r = eval_node(p, n->kids[0]);
        break;
    case N_USERCALL: {
        double args[64] = {0};
        for (int i = 0; i < n->n; i++)
            args[i] = need_float(p, n->kids[i]);
        if (n->func->transform)
            r = val_vec3(affine_point(&n->func->transform[0], v3(args[0], args[1], args[2])));
        else if (n->func->spline)
            r = spline_value(p, n->func->spline, args[0], SPLINE_NONE);
        else if (n->func->pattern)
            r = val_float(pattern_call_eval(n->func->pattern, args));
        else if (n->func->pigment) {
            Colour c = pigment_colour(n->func->pigment, v3(args[0], args[1], args[2]));
            r.dim = 5;
            r.colour = true;
            r.v[0] = c.r, r.v[1] = c.g, r.v[2] = c.b, r.v[3] = c.filter, r.v[4] = c.transmit;
        } else
            r = val_float(program_eval(n->func->prog, args));
    } break;
    }
    check_finite(p, n, &r);
    leave_tree(p);
    return r;
}

/* The entry points below parse one constant expression, evaluate it and give its tree back
 * (a loop that runs a million times must not keep a million trees). */
static ArenaMark begin_constant(Parser *p)
{
    return arena_mark(&p->nodes);
}

static void end_constant(Parser *p, ArenaMark m)
{
    if (!p->fn)
        arena_release(&p->nodes, m);
}

Val parse_value(Parser *p)
{
    ArenaMark m = begin_constant(p);
    Val v = eval_node(p, parse_expr_level(p));
    end_constant(p, m);
    return v;
}

double parse_float(Parser *p)
{
    ArenaMark m = begin_constant(p);
    double v = need_float(p, parse_expr_level(p));
    end_constant(p, m);
    return v;
}

int parse_int(Parser *p, const char *what)
{
    ArenaMark m = begin_constant(p);
    Node *n = parse_expr_level(p);
    double v = need_float(p, n);
    if (v != floor(v) || fabs(v) > 1e9)
        perr(p, &n->start, "%s must be a whole number, found %.6g", what, v);
    end_constant(p, m);
    return (int)v;
}

const char *parse_string_expr(Parser *p, const char *what)
{
    ArenaMark m = begin_constant(p);
    int hold = begin_hold(p); /* what follows a directive's string runs after the directive */
    Node *n = parse_expr_level(p);
    end_hold(p, hold);
    Val v = eval_node(p, n);
    if (v.dim != 0)
        perr(p, &n->start, "string expected after %s, found a %s", what, val_type(&v));
    end_constant(p, m);
    return v.str;
}

bool parse_bool_opt(Parser *p)
{
    if (!starts_expression(p, peek(p)))
        return true;
    return is_true(parse_float(p));
}

Vec3 parse_vector(Parser *p)
{
    ArenaMark m = begin_constant(p);
    Vec3 v = need_vector(p, parse_expr_level(p));
    end_constant(p, m);
    return v;
}

Colour parse_colour(Parser *p)
{
    Token at = *peek(p);
    Val v = to_colour(p, &at, parse_value(p));
    return (Colour){v.v[0], v.v[1], v.v[2], v.v[3], v.v[4]};
}

Rgb parse_rgb(Parser *p)
{
    Colour c = parse_colour(p);
    return (Rgb){c.r, c.g, c.b};
}

/* ---- compilation of function bodies ---- */

static void emit(Parser *p, const Node *at, bool ok)
{
    if (!ok)
        perr(p, &at->tok,
             "function too large (more than %d operations, %d stack entries or "
             "%d temporaries)",
             PROGRAM_MAX_OPS, PROGRAM_MAX_STACK, PROGRAM_MAX_SLOTS);
}

static OpCode binary_opcode(int tok)
{
    switch ((TokKind)tok) {
    case TK_PLUS:
        return OP_ADD;
    case TK_MINUS:
        return OP_SUB;
    case TK_STAR:
        return OP_MUL;
    case TK_SLASH:
        return OP_DIV;
    case TK_LT:
        return OP_LT;
    case TK_LE:
        return OP_LE;
    case TK_GT:
        return OP_GT;
    case TK_GE:
        return OP_GE;
    case TK_EQ:
        return OP_EQ;
    case TK_NE:
        return OP_NE;
    case TK_AMP:
        return OP_AND;
    default:
        return OP_OR;
    }
}

/* slot_map: where the parameters of the function whose body this is live (NULL: the slots
 * are the parameters themselves). Calls to declared functions are inlined: their arguments
 * go to fresh slots and their body is compiled against those. */
/* A pattern's values: 0 to 1, list patterns' indices 0 to 2. */
static Interval pattern_call_bound(const void *call, const Interval *xyz)
{
    (void)xyz;
    const Pigment *pig = call;
    return (Interval){0, pattern_is_list(pig->pattern.kind) ? 2 : 1, false};
}

/* A pigment call's bound: the colours it can take, whatever the point. */
static Interval pigment_call_bound(const void *call, const Interval *xyz)
{
    (void)xyz;
    const PigmentCall *pc = call;
    return (Interval){pc->lo, pc->hi, false};
}

static void compile_node(Parser *p, ProgramBuilder *b, Node *n, const int *slot_map)
{
    enter_tree(p, n);
    if (!n->has_var) {
        Val v = eval_node(p, n);
        if (v.dim != 1)
            perr(p, &n->start, "float expected in a function, found a %s", val_type(&v));
        emit(p, n, pb_const(b, v.v[0]));
        leave_tree(p);
        return;
    }
    switch (n->kind) {
    case N_VAR:
        emit(p, n, pb_emit(b, OP_LOAD, slot_map ? slot_map[n->op] : n->op));
        break;
    case N_UNARY:
        compile_node(p, b, n->kids[0], slot_map);
        emit(p, n, pb_emit(b, n->op == TK_BANG ? OP_NOT : OP_NEG, 0));
        break;
    case N_BINARY:
        compile_node(p, b, n->kids[0], slot_map);
        if (n->op == TK_STAR && n->kids[0]->kind == N_VAR && n->kids[1]->kind == N_VAR &&
            n->kids[0]->op == n->kids[1]->op) {
            /* x * x: one operand squared, so interval bounds know it is never negative */
            emit(p, n, pb_emit(b, OP_SQR, 0));
            break;
        }
        compile_node(p, b, n->kids[1], slot_map);
        emit(p, n, pb_emit(b, binary_opcode(n->op), 0));
        break;
    case N_COND:
    case N_SELECT:
        for (int i = 0; i < n->n; i++)
            compile_node(p, b, n->kids[i], slot_map);
        emit(p, n,
             pb_emit(b,
                     n->kind == N_COND ? OP_COND
                     : n->n == 3       ? OP_SELECT3
                                       : OP_SELECT4,
                     0));
        break;
    case N_CALL:
        if (n->op == BUILTIN_MIN || n->op == BUILTIN_MAX) { /* of many: chained pairs */
            compile_node(p, b, n->kids[0], slot_map);
            for (int i = 1; i < n->n; i++) {
                compile_node(p, b, n->kids[i], slot_map);
                emit(p, n, pb_emit(b, OP_CALL, n->op));
            }
            break;
        }
        for (int i = 0; i < n->n; i++)
            compile_node(p, b, n->kids[i], slot_map);
        emit(p, n, pb_emit(b, OP_CALL, n->op));
        break;
    case N_MEMBER: /* a pigment function's component: a call to the host */
        if (n->kids[0]->kind == N_USERCALL && n->kids[0]->func->pigment && n->kids[0]->n == 3) {
            Node *call = n->kids[0];
            for (int i = 0; i < 3; i++)
                compile_node(p, b, call->kids[i], slot_map);
            PigmentCall *pc = keep_alloc(p, sizeof *pc);
            /* the function's pigment may be a macro's #local: the program keeps its own */
            pc->pigment = keep_dup(p, call->func->pigment, sizeof(Pigment));
            pc->component = n->op;
            pigment_component_range(pc->pigment, pc->component, &pc->lo, &pc->hi);
            int h =
                pb_host(b, (HostCall){HOST_PIGMENT, 3, pigment_call_eval, pigment_call_bound, pc});
            emit(p, n, h >= 0 && pb_emit(b, OP_HOST, h));
            break;
        }
        perr(p, &n->start,
             "vectors and colours are not allowed in a function (use a "
             "component such as .x)");
    case N_USERCALL: {
        if (n->func->pattern && n->n == 3) { /* a pattern function: a call to the host */
            for (int i = 0; i < 3; i++)
                compile_node(p, b, n->kids[i], slot_map);
            int h = pb_host(b, (HostCall){HOST_PATTERN, 3, pattern_call_eval, pattern_call_bound,
                                          n->func->pattern});
            emit(p, n, h >= 0 && pb_emit(b, OP_HOST, h));
            break;
        }
        if (n->func->transform || n->func->spline || n->func->pigment)
            perr(p, &n->tok, "a %s function gives a vector: not allowed in a function",
                 n->func->spline    ? "spline"
                 : n->func->pigment ? "pigment"
                                    : "transform");
        int slots[64], first_free = pb_slot_mark(b);
        for (int i = 0; i < n->n; i++) {
            compile_node(p, b, n->kids[i], slot_map);
            slots[i] = pb_new_slot(b);
            emit(p, n, slots[i] >= 0);
            emit(p, n, pb_emit(b, OP_STORE, slots[i]));
        }
        compile_node(p, b, n->func->body, slots);
        pb_slot_release(b, first_free); /* the call's temporaries are free again */
    } break;
    default:
        perr(p, &n->start,
             "vectors and colours are not allowed in a function (use a "
             "component such as .x)");
    }
    leave_tree(p);
}

static const Program *compile_body(Parser *p, Node *body, int n_params)
{
    ProgramBuilder b;
    pb_init(&b, &p->tmp, n_params);
    compile_node(p, &b, body, NULL);
    const Program *prog = pb_finish(&b, &p->scene->arena);
    if (!prog)
        perr(p, &body->start, "out of memory compiling this function");
    return prog;
}

static const char *const xyz_params[3] = {"x", "y", "z"};

/* body -> '{' expr '}' */
static Node *parse_body(Parser *p, FnContext *ctx)
{
    Token open = expect(p, TK_LBRACE, "function");
    FnContext *saved = p->fn;
    bool saved_gt = p->no_gt;
    p->fn = ctx;
    p->no_gt = false;
    Node *body = parse_expr_level(p);
    p->fn = saved;
    p->no_gt = saved_gt;
    Token *t = next(p);
    if (t->kind != TK_RBRACE) {
        if (t->kind == TK_EOF)
            perr(p, &open,
                 "'{' of this function is never closed ('}' expected before the end "
                 "of the file)");
        perr(p, t, "'}' expected (to close '{' at line %d), found %s", open.line, describe(p, t));
    }
    return body;
}

static bool is_kw(const Token *t, Keyword kw)
{
    return t->kind == TK_KEYWORD && t->kw == kw;
}

/* internal -> 'internal' '(' NUMBER ')' */
static void parse_internal(Parser *p, FuncDef *f, const Token *word)
{
    expect(p, TK_LPAREN, "'internal'");
    Token nt = *next(p);
    if (nt.kind != TK_NUMBER)
        perr(p, &nt, "the number of an internal function expected, found %s", describe(p, &nt));
    expect(p, TK_RPAREN, "the internal function's number");
    const InternalFunction *in = nt.num == floor(nt.num) && nt.num >= 0 && nt.num < 1000
                                     ? internal_function((int)nt.num)
                                     : NULL;
    if (!in)
        perr(p, &nt, "function 'internal(%.6g)' does not exist (POV-Ray has 0 to 78)", nt.num);
    static const char *const extra[] = {"P0", "P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8", "P9"};
    f->n_params = 3 + in->n_extra;
    f->params = tmp_alloc(p, (size_t)f->n_params * sizeof *f->params);
    for (int i = 0; i < f->n_params; i++)
        f->params[i] = i < 3 ? xyz_params[i] : extra[i - 3];
    char what[96];
    snprintf(what, sizeof what, "POV-Ray's internal(%d) (%s)", (int)nt.num, in->name);
    if (!in->body) {
        f->missing = intern(p, what, strlen(what));
        return;
    }
    /* the body is read from its text in parse_internal.c, as a file of its own */
    Source *src = tmp_alloc(p, sizeof *src);
    src->name = intern(p, what, strlen(what));
    src->dir = ".";
    src->text = in->body;
    src->len = strlen(in->body);
    src->includer = word->src;
    src->include_line = word->line;
    unread_pushback(p);
    push_frame(p, FRAME_FILE, src);
    FnContext ctx = {f->n_params, f->params};
    FnContext *saved = p->fn;
    p->fn = &ctx;
    f->body = parse_expr_level(p);
    p->fn = saved;
    Token *end = lookahead(p);
    if (end->kind != TK_EOF || end->src != src)
        perr(p, end, "internal error: the body of %s does not end where it should", in->name);
    p->n_back--;
    pop_frame(p);
    f->prog = compile_body(p, f->body, f->n_params);
}

/* function_def -> 'function' ['(' param {',' param} ')'] (body | special_body)
 * special_body -> '{' (internal | 'transform' (TRANSFORM_ID | transform_block) | spline
 *               | pigment | 'pattern' '{' {token} '}') '}' */
FuncDef *parse_function_def(Parser *p)
{
    FuncDef *f = tmp_alloc(p, sizeof *f);
    FnContext ctx = {3, (const char **)xyz_params};
    if (accept(p, TK_LPAREN)) {
        const char *names[64];
        int n = 0;
        do {
            Token *t = next(p);
            bool ok = t->kind == TK_IDENT ||
                      (t->kind == TK_KEYWORD && (t->kw == KW_X || t->kw == KW_Y || t->kw == KW_Z));
            if (!ok)
                perr(p, t, "parameter name expected, found %s", describe(p, t));
            if (n == 64)
                perr(p, t, "too many parameters");
            const char *name = token_text(p, t);
            for (int i = 0; i < n; i++)
                if (strcmp(names[i], name) == 0)
                    perr(p, t, "parameter '%s' given twice", name);
            names[n++] = name;
        } while (accept(p, TK_COMMA));
        expect(p, TK_RPAREN, "parameter list");
        ctx.n_params = n;
        ctx.params = tmp_alloc(p, (size_t)n * sizeof *ctx.params);
        memcpy(ctx.params, names, (size_t)n * sizeof *names);
    }
    f->n_params = ctx.n_params;
    f->params = ctx.params;
    Token open = expect(p, TK_LBRACE, "function");
    Token word = *lookahead(p);
    if (is_kw(&word, KW_INTERNAL)) {
        next(p);
        parse_internal(p, f, &word);
        expect(p, TK_RBRACE, "the internal function");
        return f;
    }
    if (is_kw(&word, KW_TRANSFORM)) { /* a vector function: the point transformed */
        next(p);
        Affine *a = tmp_alloc(p, 2 * sizeof *a);
        Token *n = next(p);
        Symbol *s = lookup(p, n);
        if (s && s->kind == SYM_TRANSFORM) {
            a[0] = s->u.transform[0];
            a[1] = s->u.transform[1];
        } else {
            unget(p);
            parse_transform_block(p, &a[0], &a[1]);
        }
        f->transform = a;
        expect(p, TK_RBRACE, "the transform function");
        return f;
    }
    if (is_kw(&word, KW_SPLINE)) { /* a vector function of its one argument */
        next(p);
        f->spline = parse_spline(p);
        f->n_params = 1;
        expect(p, TK_RBRACE, "the spline function");
        return f;
    }
    if (is_kw(&word, KW_PIGMENT)) { /* the colour at a point (functions.inc's eval_pigment) */
        next(p);
        Pigment *pig = tmp_alloc(p, sizeof *pig);
        *pig = default_texture().pigment;
        pig->colour[0] = (Colour){0, 0, 0, 0, 0}; /* POV-Ray's pigment starts black */
        parse_pigment(p, pig);
        f->pigment = pig;
        expect(p, TK_RBRACE, "the pigment function");
        return f;
    }
    if (is_kw(&word, KW_PATTERN)) { /* a pattern's value at a point (its colours unused) */
        next(p);
        Pigment *pig = keep_alloc(p, sizeof *pig);
        *pig = default_texture().pigment;
        parse_pigment(p, pig);
        if (pig->pattern.kind == PAT_NONE) /* one nullray lacks (warned): calls say so */
            f->missing = "a pattern function of a pattern nullray lacks";
        else
            f->pattern = pig;
        expect(p, TK_RBRACE, "the pattern function");
        return f;
    }
    push_token(p, &open); /* the '{' again, before the word lookahead gave back */
    f->body = parse_body(p, &ctx);
    f->prog = compile_body(p, f->body, f->n_params);
    return f;
}

const Program *parse_function_pattern(Parser *p)
{
    FnContext ctx = {3, (const char **)xyz_params};
    Node *body = parse_body(p, &ctx);
    return compile_body(p, body, 3);
}
