/* parse_directive.c: the directives that run inside the token stream (POV-Ray runs them in
 * its tokenizer): conditionals, loops (#while, #for), #switch, macros (definition and call),
 * #declare and #local with every kind of value, arrays, #undef, #default, #version, #debug,
 * #warning, #error.
 *
 * next() (parse.c) calls directive() whenever it meets '#', invoke_macro() when it meets a
 * macro's name and subscript() when it meets an array's; the rules above never see any of
 * them. Loops and macros replay their text: a loop seeks its frame's lexer back to a LexMark,
 * a call pushes a frame that reads the macro's body where it was defined. Never renders;
 * never allocates image memory. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "parse_int.h"

/* ---- skipping text ---- */

static bool opens_block(Keyword kw)
{
    return kw == KW_IF || kw == KW_IFDEF || kw == KW_IFNDEF || kw == KW_SWITCH || kw == KW_WHILE ||
           kw == KW_FOR || kw == KW_MACRO;
}

/* A raw token of skipped text: comments and strings are still recognised, so that an #end
 * inside them does not count; other mistakes there are POV-Ray's to ignore, not ours. */
static Token skipped_token(Parser *p, const Token *opener)
{
    Frame *f = &p->frames[p->n_frames - 1];
    for (;;) {
        Token t = lex_next(&f->lx);
        if (t.kind == TK_ERROR && strncmp(t.text, "unterminated", 12) == 0)
            perr(p, &t, "%s", t.text);
        if (t.kind == TK_EOF)
            perr(p, opener, "'#end' expected (to close '%s' at line %d) before the end of the %s",
                 token_text(p, opener), opener->line,
                 f->kind == FRAME_MACRO ? "macro's body" : "file");
        if (t.kind != TK_ERROR)
            return t;
    }
}

/* Skips a false branch at the raw-token level. Returns the directive that ended it
 * (KW_ELSE, KW_ELSEIF or KW_END), which is left in p->tok; with stop_at_else false only
 * #end ends it. */
static Keyword skip_branch(Parser *p, const Token *opener, bool stop_at_else,
                           const Token *else_seen)
{
    unread_pushback(p);
    int depth = 0;
    Token first_else;
    for (;;) {
        Token t = skipped_token(p, opener);
        if (t.kind != TK_DIRECTIVE)
            continue;
        if (opens_block(t.kw)) {
            depth++;
            continue;
        }
        if (t.kw == KW_END) {
            if (depth-- == 0) {
                p->tok = t;
                return KW_END;
            }
            continue;
        }
        if (t.kw == KW_ELSE || t.kw == KW_ELSEIF) {
            if (depth == 0 && else_seen && opener->kw != KW_SWITCH)
                perr(p, &t, "'%s' after the '#else' at line %d", token_text(p, &t),
                     else_seen->line);
            if (depth == 0 && !stop_at_else && t.kw == KW_ELSE) {
                first_else = t; /* a later #else or #elseif in this skip is an error */
                else_seen = &first_else;
            }
            if (depth == 0 && stop_at_else) {
                p->tok = t;
                return t.kw;
            }
        }
    }
}

static CondFrame *push_cond(Parser *p, const Token *at, CondKind kind)
{
    if (p->n_cond >= MAX_COND_DEPTH)
        perr(p, at, "conditionals, loops and switches nested more than %d deep", MAX_COND_DEPTH);
    CondFrame *c = &p->cond[p->n_cond++];
    memset(c, 0, sizeof *c);
    c->at = *at;
    c->file = p->n_frames - 1;
    c->kind = kind;
    return c;
}

/* The innermost open conditional of the frame being read, or NULL. */
static CondFrame *open_cond(Parser *p)
{
    return p->n_cond > p->frames[p->n_frames - 1].cond_base ? &p->cond[p->n_cond - 1] : NULL;
}

/* ---- conditionals ---- */

/* cond -> '(' expr ')' */
static double parse_condition_value(Parser *p, const char *directive_name)
{
    Token open = expect(p, TK_LPAREN, directive_name);
    bool saved = p->in_parens;
    p->in_parens = true;
    double v = parse_float(p);
    p->in_parens = saved;
    expect_close(p, TK_RPAREN, &open);
    return v;
}

static bool parse_condition(Parser *p, const char *directive_name)
{
    return is_true(parse_condition_value(p, directive_name));
}

bool name_is_defined(Parser *p, const Token *t)
{
    if (t->kind != TK_IDENT)
        return false; /* keywords are never "defined" (POV-Ray) */
    Symbol *s = lookup_binding(p, t);
    return s && s->kind != SYM_UNSET;
}

/* ifdef -> '#ifdef' '(' IDENT ')' */
static bool parse_defined(Parser *p, const char *directive_name)
{
    Token open = expect(p, TK_LPAREN, directive_name);
    Token *t = next_name(p);
    if (t->kind != TK_IDENT && t->kind != TK_KEYWORD && t->kind != TK_UNSUPPORTED)
        perr(p, t, "identifier expected after '(' of %s, found %s", directive_name, describe(p, t));
    bool defined = name_is_defined(p, t);
    expect_close(p, TK_RPAREN, &open);
    return defined;
}

/* Enters a conditional whose first condition was `taken`; if not, skips to the branch that
 * holds (#else, a true #elseif) or past #end. */
static void enter_conditional(Parser *p, const Token *at, bool taken)
{
    Token elseif;
    while (!taken) {
        Keyword k = skip_branch(p, at, true, NULL);
        if (k == KW_END)
            return;
        if (k == KW_ELSE) {
            push_cond(p, &p->tok, COND_IF);
            return;
        }
        elseif = p->tok;
        taken = parse_condition(p, "'#elseif'");
        at = &elseif;
    }
    push_cond(p, at, COND_IF);
}

/* An #else/#elseif reached while running a taken branch: skip the rest up to #end. In a
 * #switch whose branch runs, #else falls through (POV-Ray's rule). */
static void finish_conditional(Parser *p, const Token *at)
{
    CondFrame *c = open_cond(p);
    if (!c || c->kind == COND_WHILE || c->kind == COND_FOR)
        perr(p, at, "'%s' without a matching '#if'", token_text(p, at));
    if (c->kind == COND_SWITCH) {
        if (at->kw == KW_ELSEIF)
            perr(p, at, "'#elseif' in a '#switch' (use '#case' or '#range')");
        return;
    }
    if (c->at.kw == KW_ELSE)
        perr(p, at, "'%s' after the '#else' at line %d", token_text(p, at), c->at.line);
    skip_branch(p, &c->at, false, at->kw == KW_ELSE ? at : NULL);
    p->n_cond--;
}

/* ---- loops ---- */

static void count_iteration(Parser *p, const CondFrame *c)
{
    if (++p->loop_iterations > p->max_loop_iterations)
        perr(p, &c->at,
             "this '%s' loop has run past the limit of %ld loop iterations for the whole scene "
             "(an endless loop? --max-loop-iterations N raises the limit)",
             token_text(p, &c->at), p->max_loop_iterations);
}

/* while -> '#while' cond {token} '#end' */
static void directive_while(Parser *p, const Token *at)
{
    unread_pushback(p);
    LexMark condition = lex_mark(&p->frames[p->n_frames - 1].lx);
    if (!parse_condition(p, "'#while'")) {
        skip_branch(p, at, false, NULL);
        return;
    }
    push_cond(p, at, COND_WHILE)->resume = condition;
}

static bool for_runs(double v, double end, double step)
{
    return step > 0 ? v <= end + POV_EPSILON : v >= end - POV_EPSILON;
}

static Symbol *for_variable(Parser *p, const CondFrame *c)
{
    Token at = c->at;
    Symbol *v = lookup_name(p, c->var);
    if (!v || v->kind != SYM_VALUE || v->u.val.dim != 1)
        perr(p, &at, "the '#for' loop variable '%s' must stay defined and a float", c->var);
    return v;
}

/* for -> '#for' '(' IDENT ',' expr ',' expr [',' expr] ')' {token} '#end' */
static void directive_for(Parser *p, const Token *at)
{
    Token open = expect(p, TK_LPAREN, "'#for'");
    Token name = *next_name(p);
    if (name.kind != TK_IDENT)
        perr(p, &name, "loop variable (an identifier) expected after '#for (', found %s",
             describe(p, &name));
    expect(p, TK_COMMA, "the loop variable");
    double start = parse_float(p);
    expect(p, TK_COMMA, "the loop's start");
    double end = parse_float(p), step = 1;
    if (accept(p, TK_COMMA)) {
        Token st = *peek(p);
        step = parse_float(p);
        if (fabs(step) < POV_EPSILON)
            perr(p, &st, "the '#for' loop's step must not be zero");
    }
    expect_close(p, TK_RPAREN, &open);
    const char *var = intern(p, name.src->text + name.start, name.len);
    Symbol *v = follow_ref(declare(p, p->n_scopes - 1, var));
    v->kind = SYM_VALUE;
    memset(&v->u.val, 0, sizeof v->u.val);
    v->u.val.dim = 1;
    v->u.val.v[0] = start;
    if (!for_runs(start, end, step)) {
        skip_branch(p, at, false, NULL);
        return;
    }
    unread_pushback(p);
    CondFrame *f = push_cond(p, at, COND_FOR);
    f->resume = lex_mark(&p->frames[p->n_frames - 1].lx);
    f->var = var;
    f->end = end;
    f->step = step;
}

/* The #end of a loop: run the body again, or go on after the #end. */
static void loop_end(Parser *p, CondFrame *c)
{
    count_iteration(p, c);
    Frame *f = &p->frames[p->n_frames - 1];
    unread_pushback(p);
    LexMark after = lex_mark(&f->lx);
    if (c->kind == COND_WHILE) {
        lex_seek(&f->lx, c->resume);
        if (parse_condition(p, "'#while'"))
            return;
        unread_pushback(p);
        lex_seek(&f->lx, after);
    } else {
        Symbol *v = for_variable(p, c);
        v->u.val.v[0] += c->step;
        if (for_runs(v->u.val.v[0], c->end, c->step)) {
            lex_seek(&f->lx, c->resume);
            return;
        }
    }
    p->n_cond--;
}

/* ---- #switch ---- */

/* case -> '#case' '(' expr ')' | '#range' '(' expr ',' expr ')' */
static bool case_matches(Parser *p, const Token *at, double value)
{
    if (at->kw == KW_CASE)
        return fabs(parse_condition_value(p, "'#case'") - value) < POV_EPSILON;
    Token open = expect(p, TK_LPAREN, "'#range'");
    bool saved = p->in_parens;
    p->in_parens = true;
    double lo = parse_float(p);
    expect(p, TK_COMMA, "the lower end of '#range'");
    double hi = parse_float(p);
    p->in_parens = saved;
    expect_close(p, TK_RPAREN, &open);
    return value >= lo && value <= hi; /* exact, as POV-Ray */
}

/* Skips to the #case, #range or #else of the innermost #switch that holds, or past its
 * #end. */
static void switch_seek(Parser *p, CondFrame *c)
{
    unread_pushback(p);
    Token opener = c->at;
    int depth = 0;
    for (;;) {
        Token t = skipped_token(p, &opener);
        if (t.kind != TK_DIRECTIVE)
            continue;
        if (opens_block(t.kw)) {
            depth++;
        } else if (t.kw == KW_END) {
            if (depth-- == 0) {
                p->n_cond--;
                return;
            }
        } else if (depth == 0 && (t.kw == KW_CASE || t.kw == KW_RANGE)) {
            p->tok = t;
            if (case_matches(p, &t, c->value)) {
                c->matched = true;
                return;
            }
            unread_pushback(p);
        } else if (depth == 0 && t.kw == KW_ELSE) {
            c->matched = true;
            return;
        }
    }
}

/* switch -> '#switch' cond {case {token}} ['#else' {token}] '#end' */
static void directive_switch(Parser *p, const Token *at)
{
    double value = parse_condition_value(p, "'#switch'");
    CondFrame *c = push_cond(p, at, COND_SWITCH);
    c->value = value;
    switch_seek(p, c);
}

/* A #case or #range met while a branch runs: it falls through (its test is read and
 * ignored). */
static void directive_case(Parser *p, const Token *at)
{
    CondFrame *c = open_cond(p);
    if (!c || c->kind != COND_SWITCH)
        perr(p, at, "'%s' outside a '#switch'", token_text(p, at));
    (void)case_matches(p, at, c->value);
}

/* #break leaves the innermost loop, #switch or macro call, whatever #if blocks stand in
 * between; in an included file it leaves the file too, for the loop that included it. */
/* break -> '#break' */
static void directive_break(Parser *p, const Token *at)
{
    for (;;) {
        Frame *f = &p->frames[p->n_frames - 1];
        for (int i = p->n_cond - 1; i >= f->cond_base; i--) {
            if (p->cond[i].kind == COND_IF)
                continue;
            for (int k = p->n_cond; k > i; k--) /* the #end of each block from here out */
                skip_branch(p, at, false, NULL);
            p->n_cond = i;
            return;
        }
        if (f->kind == FRAME_MACRO || p->n_frames == 1)
            break;
        unread_pushback(p); /* an included file: leave it, and look in its includer */
        p->n_cond = f->cond_base;
        pop_frame(p);
    }
    Frame *f = &p->frames[p->n_frames - 1];
    if (f->kind == FRAME_MACRO) {
        unread_pushback(p);
        p->n_cond = f->cond_base;
        pop_frame(p);
        return;
    }
    perr(p, at, "'#break' outside a loop, a '#switch' or a macro");
}

/* end -> '#end' */
static void directive_end(Parser *p, const Token *at)
{
    Frame *f = &p->frames[p->n_frames - 1];
    CondFrame *c = open_cond(p);
    if (!c) {
        if (f->kind == FRAME_MACRO) {
            unread_pushback(p);
            pop_frame(p);
            return;
        }
        perr(p, at, "'#end' without a matching '#if', '#while', '#for', '#switch' or '#macro'");
    }
    if (c->kind == COND_WHILE || c->kind == COND_FOR)
        loop_end(p, c);
    else
        p->n_cond--;
}

/* ---- macros ---- */

static void check_new_name(Parser *p, const Token *name, const char *what)
{
    if (name->kind == TK_KEYWORD || name->kind == TK_UNSUPPORTED)
        perr(p, name, "'%s' is a reserved word and cannot be %s", token_text(p, name), what);
    if (name->kind != TK_IDENT)
        perr(p, name, "identifier expected, found %s", describe(p, name));
}

/* macro -> '#macro' IDENT '(' [IDENT {[','] IDENT} [',']] ')' {token} '#end' */
static void define_macro(Parser *p, const Token *at)
{
    Token name = *next_name(p);
    check_new_name(p, &name, "a macro's name");
    Symbol *old = lookup_binding(p, &name);
    if (old && old->kind != SYM_MACRO)
        perr(p, &name, "'%s' is already declared (not as a macro): a macro needs a name of its own",
             token_text(p, &name));
    Token open = *next_name(p);
    if (open.kind != TK_LPAREN)
        perr(p, &open, "'(' expected after the macro name '%s', found %s", token_text(p, &name),
             describe(p, &open));
    const char *params[MAX_PARAMS];
    int n = 0;
    for (;;) {
        Token t = *next_name(p);
        if (t.kind == TK_RPAREN)
            break;
        if (n > 0 && t.kind == TK_COMMA) { /* commas are optional, a trailing one too */
            t = *next_name(p);
            if (t.kind == TK_RPAREN)
                break;
        }
        check_new_name(p, &t, "a macro parameter");
        if (n == MAX_PARAMS)
            perr(p, &t, "a macro takes at most %d parameters", MAX_PARAMS);
        params[n] = intern(p, t.src->text + t.start, t.len);
        for (int i = 0; i < n; i++)
            if (params[i] == params[n])
                perr(p, &t, "parameter '%s' given twice", params[n]);
        n++;
    }
    unread_pushback(p);
    Frame *f = &p->frames[p->n_frames - 1];
    Macro *m = tmp_alloc(p, sizeof *m);
    m->name = intern(p, name.src->text + name.start, name.len);
    m->n_params = n;
    m->params = tmp_alloc(p, (size_t)(n ? n : 1) * sizeof *m->params);
    memcpy(m->params, params, (size_t)n * sizeof *params);
    m->src = f->src;
    m->body = lex_mark(&f->lx);
    m->at = name;
    skip_branch(p, at, false, NULL);
    m->end = p->tok.start;
    Symbol *sym = declare(p, 0, m->name); /* macros are always global */
    sym->kind = SYM_MACRO;
    sym->u.macro = m;
}

/* One argument: a lone identifier (or array element) is passed by reference, so that the
 * macro's assignments to its parameter reach the caller's variable; anything else is
 * evaluated here, in the caller's scope. Functions are always copied. */
static void parse_macro_argument(Parser *p, Symbol *out, const Macro *m)
{
    Token t = *next(p);
    if (t.kind == TK_IDENT) {
        /* looked up before the lookahead, which may end the macro call that t came from */
        Symbol *s = lookup_binding(p, &t);
        Symbol seen = s ? *s : (Symbol){0};
        int frames = p->n_frames;
        Token after = *lookahead(p);
        if (after.kind == TK_COMMA || after.kind == TK_RPAREN) {
            if (!s || seen.kind == SYM_UNSET)
                perr(p, &t, "'%s' passed to macro '%s' is not defined (declare it first)",
                     token_text(p, &t), m->name);
            if (seen.kind == SYM_FUNCTION || seen.kind == SYM_MACRO || p->n_frames < frames) {
                /* functions are copied; so is the value a macro returned as its last token
                 * (`M(F())`, F ending in `#local R = ...; R`): its scope is gone */
                out->kind = seen.kind;
                out->u = seen.u;
                out->pending = seen.pending;
            } else {
                out->kind = SYM_REF;
                out->u.ref = s;
            }
            return;
        }
    }
    push_token(p, &t);
    parse_rvalue(p, out);
}

void invoke_macro(Parser *p, const Macro *m, const Token *call_token)
{
    Token call = *call_token;
    if (p->n_macro_calls >= MAX_MACRO_DEPTH)
        perr(p, &call,
             "macro '%s' called with %d macro calls already open: calls may nest at most %d "
             "deep (endless recursion?)",
             m->name, p->n_macro_calls, MAX_MACRO_DEPTH);
    Token open = *next(p);
    if (open.kind != TK_LPAREN)
        perr(p, &open,
             "'(' expected after macro '%s' (a call needs its arguments, even none), found %s",
             m->name, describe(p, &open));
    /* the arguments live until they are bound, in scratch memory given back at once */
    ArenaMark scratch = arena_mark(&p->nodes);
    Symbol *args = arena_alloc(&p->nodes, (size_t)(m->n_params ? m->n_params : 1) * sizeof *args);
    if (!args)
        perr(p, &call, "out of memory for the arguments of macro '%s'", m->name);
    int n = 0;
    enter_level(p);
    for (;;) {
        Token c = *next(p); /* directives run: an argument may end inside a macro's #if */
        if (c.kind == TK_RPAREN)
            break;
        push_token(p, &c);
        if (c.kind == TK_EOF)
            perr(p, &open, "'(' of this call to macro '%s' is never closed", m->name);
        if (n == m->n_params)
            perr(p, &c,
                 "')' expected after %d argument%s to macro '%s' (defined at %s:%d), found %s", n,
                 n == 1 ? "" : "s", m->name, m->at.src->name, m->at.line, describe(p, &c));
        parse_macro_argument(p, &args[n++], m);
        accept(p, TK_COMMA);
    }
    leave_level(p);
    if (n < m->n_params)
        perr(p, &call, "macro '%s' takes %d argument%s, %d given (defined at %s:%d)", m->name,
             m->n_params, m->n_params == 1 ? "" : "s", n, m->at.src->name, m->at.line);
    unread_pushback(p);
    Frame *f = push_frame(p, FRAME_MACRO, (Source *)m->src);
    f->macro = m;
    f->call = call;
    lex_seek(&f->lx, m->body);
    for (int i = 0; i < n; i++) {
        Symbol *s = declare(p, p->n_scopes - 1, m->params[i]);
        s->kind = args[i].kind;
        s->u = args[i].u;
        s->pending = args[i].pending;
    }
    arena_release(&p->nodes, scratch);
}

/* ---- arrays ---- */

static long array_index(Parser *p, const Array *a, int d)
{
    Token at = *peek(p);
    bool saved_gt = p->no_gt, saved_parens = p->in_parens;
    p->no_gt = false;
    p->in_parens = false;
    double v = parse_float(p);
    p->no_gt = saved_gt;
    p->in_parens = saved_parens;
    Token *c = next(p);
    if (c->kind != TK_RBRACKET)
        perr(p, c, "']' expected after an array subscript, found %s", describe(p, c));
    if (v < 0)
        perr(p, &at, "negative array subscript %.6g", v);
    double i = floor(v + POV_EPSILON);
    if (i >= a->size[d])
        perr(p, &at, "array subscript %.6g out of range: the array has %d element%s%s", i,
             a->size[d], a->size[d] == 1 ? "" : "s", a->ndim > 1 ? " in this dimension" : "");
    return (long)i;
}

void subscript(Parser *p, Token *name, Symbol *s)
{
    Token result = *name;
    Symbol *cur = s;
    while (cur->kind == SYM_ARRAY) {
        p->no_subscript++; /* what follows is looked at, not resolved: `A A A` stays flat */
        Token b = *lookahead(p);
        p->no_subscript--;
        if (b.kind != TK_LBRACKET)
            break;
        next(p);
        Array *a = cur->u.array;
        long index = 0;
        for (int d = 0; d < a->ndim; d++) {
            if (d > 0) {
                Token *lb = next(p);
                if (lb->kind != TK_LBRACKET)
                    perr(p, lb, "'[' expected: array '%s' has %d dimensions, found %s",
                         token_text(p, name), a->ndim, describe(p, lb));
            }
            index = index * a->size[d] + array_index(p, a, d);
        }
        cur = &a->elem[index];
        result.binding = cur;
    }
    p->tok = result;
}

static Array *new_array(Parser *p, const Token *at, int ndim, const int *size)
{
    Array *a = tmp_alloc(p, sizeof *a);
    a->ndim = ndim;
    long n = 1;
    for (int d = 0; d < ndim; d++) {
        a->size[d] = size[d];
        n *= size[d];
        if (n > MAX_ARRAY_ELEMENTS)
            perr(p, at, "an array has at most %d elements", MAX_ARRAY_ELEMENTS);
    }
    a->n = n;
    a->elem = tmp_alloc(p, (size_t)n * sizeof *a->elem);
    for (long i = 0; i < n; i++)
        a->elem[i].owner = a;
    return a;
}

static Array *copy_array(Parser *p, const Array *src)
{
    Array *a = new_array(p, &p->tok, src->ndim, src->size);
    a->kind = src->kind;
    a->dim = src->dim;
    for (long i = 0; i < a->n; i++) {
        a->elem[i].kind = src->elem[i].kind;
        a->elem[i].u = src->elem[i].u;
        a->elem[i].pending = src->elem[i].pending;
        if (src->elem[i].kind == SYM_ARRAY)
            a->elem[i].u.array = copy_array(p, src->elem[i].u.array);
    }
    return a;
}

static const char *kind_name(SymKind kind, int dim)
{
    static const char *const values[] = {"?",
                                         "float",
                                         "2-component vector",
                                         "vector",
                                         "4-component vector",
                                         "5-component vector",
                                         "colour"};
    static const char *const kinds[SYM_KIND_COUNT] = {
        [SYM_UNSET] = "nothing",       [SYM_STRING] = "string",    [SYM_OBJECT] = "object",
        [SYM_LIGHT] = "light_source",  [SYM_CAMERA] = "camera",    [SYM_PIGMENT] = "pigment",
        [SYM_FINISH] = "finish",       [SYM_TEXTURE] = "texture",  [SYM_INTERIOR] = "interior",
        [SYM_MEDIA] = "media",         [SYM_DENSITY] = "density",  [SYM_FUNCTION] = "function",
        [SYM_MACRO] = "macro",         [SYM_ARRAY] = "array",      [SYM_REF] = "reference",
        [SYM_FILE] = "file",           [SYM_OPAQUE] = "feature",   [SYM_COLOUR_MAP] = "colour_map",
        [SYM_TRANSFORM] = "transform", [SYM_SPLINE] = "spline",    [SYM_NORMAL] = "normal",
        [SYM_SKY] = "sky_sphere",      [SYM_MATERIAL] = "material"};
    if (kind == SYM_VALUE)
        return values[dim >= 1 && dim <= 6 ? dim : 0];
    return kinds[kind] ? kinds[kind] : "?";
}

static int value_class(const Val *v)
{
    return v->colour ? 6 : v->dim;
}

/* Stores a value into an array element: every element has the type of the first one
 * assigned (POV-Ray's rule). */
static void check_element_type(Parser *p, const Token *at, const Symbol *elem, const Symbol *v)
{
    Array *a = elem->owner;
    int cls = v->kind == SYM_VALUE ? value_class(&v->u.val) : 0;
    if (a->kind == SYM_UNSET) {
        a->kind = v->kind;
        a->dim = cls;
        return;
    }
    if (a->kind != v->kind || a->dim != cls)
        perr(p, at, "this array holds %ss: a %s cannot be stored in it", kind_name(a->kind, a->dim),
             kind_name(v->kind, cls));
}

/* An item is an rvalue, or an array_init for each dimension but the last. */
/* array_init -> '{' item {[','] item} [','] '}' */
static void parse_array_init(Parser *p, Array *a, int d, long *next_elem)
{
    Token open = open_block(p, "the array's dimensions");
    for (int i = 0; i < a->size[d]; i++) {
        Token at = *peek(p);
        if (at.kind == TK_RBRACE)
            perr(p, &at, "%d item%s given in this array initializer, %d expected", i,
                 i == 1 ? "" : "s", a->size[d]);
        if (d + 1 < a->ndim) {
            parse_array_init(p, a, d + 1, next_elem);
        } else {
            Symbol v = {0};
            parse_rvalue(p, &v);
            Symbol *e = &a->elem[(*next_elem)++];
            check_element_type(p, &at, e, &v);
            e->kind = v.kind;
            e->u = v.u;
            e->pending = v.pending;
        }
        accept(p, TK_COMMA);
    }
    Token *c = next(p);
    if (c->kind != TK_RBRACE)
        perr(p, c,
             "'}' expected (to close '{' at line %d): this array initializer has %d item%s "
             "in this dimension, found %s",
             open.line, a->size[d], a->size[d] == 1 ? "" : "s", describe(p, c));
}

/* array_def -> 'array' '[' expr ']' {'[' expr ']'} [array_init] */
static Array *parse_array(Parser *p, const Token *at)
{
    int size[5], ndim = 0;
    enter_level(p); /* array { array { ... } }: nested initializers recurse */
    while (lookahead(p)->kind == TK_LBRACKET) {
        Token lb = *next(p);
        if (ndim == 5)
            perr(p, &lb, "an array has at most 5 dimensions");
        Token vt = *peek(p);
        double v = parse_float(p);
        Token *c = next(p);
        if (c->kind != TK_RBRACKET)
            perr(p, c, "']' expected (to close '[' at line %d), found %s", lb.line, describe(p, c));
        if (!(v >= 1) || v > MAX_ARRAY_ELEMENTS)
            perr(p, &vt, "an array dimension must be at least 1, found %.6g", v);
        size[ndim++] = (int)v;
    }
    if (ndim == 0)
        perr(p, at, "an array declaration needs at least one dimension, as in array[10]");
    Array *a = new_array(p, at, ndim, size);
    if (lookahead(p)->kind == TK_LBRACE) {
        long next_elem = 0;
        parse_array_init(p, a, 0, &next_elem);
    }
    leave_level(p);
    return a;
}

/* ---- declarations ---- */

/* rvalue -> object | light_source | camera | pigment | finish | texture | interior | media
 *         | density | colour_map | 'transform' (TRANSFORM_ID | transform_block) | spline
 *         | function_def | array_def | IDENT | expr | feature */
static bool rvalue(Parser *p, Symbol *out)
{
    Token vt = *next(p);
    Symbol *src = vt.kind == TK_IDENT ? lookup(p, &vt) : NULL;
    memset(&out->u, 0, sizeof out->u);
    if (starts_object(&vt)) {
        out->kind = SYM_OBJECT;
        out->u.object = keep_alloc(p, sizeof(Object));
        parse_object(p, out->u.object);
        return false;
    }
    if (vt.kind == TK_KEYWORD) {
        switch (vt.kw) {
        case KW_LIGHT_SOURCE:
            out->kind = SYM_LIGHT;
            out->u.light = keep_alloc(p, sizeof(Light));
            parse_light(p, out->u.light);
            return false;
        case KW_CAMERA:
            out->kind = SYM_CAMERA;
            out->u.camera = tmp_alloc(p, sizeof(CameraSpec));
            parse_camera(p, out->u.camera);
            return false;
        case KW_PIGMENT:
            out->kind = SYM_PIGMENT;
            out->u.pigment = tmp_alloc(p, sizeof(Pigment));
            *out->u.pigment = p->default_texture.pigment;
            parse_pigment(p, out->u.pigment);
            return false;
        case KW_NORMAL:
            out->kind = SYM_NORMAL;
            out->u.normal = tmp_alloc(p, sizeof(Normal));
            *out->u.normal = p->default_texture.normal;
            parse_normal(p, out->u.normal);
            return false;
        case KW_MATERIAL:
            out->kind = SYM_MATERIAL;
            out->u.material = keep_alloc(p, sizeof(Material));
            parse_material(p, out->u.material);
            return false;
        case KW_SKY_SPHERE:
            out->kind = SYM_SKY;
            out->u.sky = keep_alloc(p, sizeof(Sky));
            parse_sky_sphere(p, out->u.sky);
            return false;
        case KW_FINISH:
            out->kind = SYM_FINISH;
            out->u.finish = tmp_alloc(p, sizeof(Finish));
            *out->u.finish = p->default_texture.finish;
            parse_finish(p, out->u.finish);
            return false;
        case KW_TEXTURE:
            out->kind = SYM_TEXTURE;
            out->u.texture = tmp_alloc(p, sizeof(Texture));
            *out->u.texture = p->default_texture;
            parse_texture(p, out->u.texture);
            while (lookahead(p)->kind == TK_KEYWORD && lookahead(p)->kw == KW_TEXTURE) {
                /* texture {...} texture {...}: POV-Ray's layered texture, the last on top */
                next(p);
                push_texture_layer(p, out->u.texture);
                parse_texture(p, out->u.texture);
            }
            return false;
        case KW_INTERIOR:
            out->kind = SYM_INTERIOR;
            out->u.interior = keep_alloc(p, sizeof(Interior));
            out->u.interior->ior = 1.0;
            out->u.interior->dispersion = 1.0;
            parse_interior(p, out->u.interior);
            return false;
        case KW_MEDIA:
            out->kind = SYM_MEDIA;
            out->u.media = keep_alloc(p, sizeof(Media));
            parse_media(p, out->u.media);
            return false;
        case KW_DENSITY:
            out->kind = SYM_DENSITY;
            out->u.density = keep_alloc(p, sizeof(Density));
            parse_density(p, out->u.density);
            return false;
        case KW_FUNCTION:
            out->kind = SYM_FUNCTION;
            out->u.func = parse_function_def(p);
            return false;
        case KW_ARRAY:
            out->kind = SYM_ARRAY;
            out->u.array = parse_array(p, &vt);
            return false;
        case KW_TRANSFORM:
            out->kind = SYM_TRANSFORM;
            out->u.transform = tmp_alloc(p, 2 * sizeof(Affine));
            if (lookahead(p)->kind != TK_LBRACE) { /* transform T, a copy */
                Token id = *next(p);
                Symbol *s = lookup(p, &id);
                if (!s || s->kind != SYM_TRANSFORM)
                    perr(p, &id, "transform identifier or '{' expected after 'transform', found %s",
                         describe(p, &id));
                out->u.transform[0] = s->u.transform[0];
                out->u.transform[1] = s->u.transform[1];
                return false;
            }
            parse_transform_block(p, &out->u.transform[0], &out->u.transform[1]);
            return false;
        case KW_SPLINE:
            out->kind = SYM_SPLINE;
            out->u.spline = parse_spline(p);
            return false;
        case KW_COLOR_MAP:
        case KW_COLOUR_MAP:
            out->kind = SYM_COLOUR_MAP;
            out->u.colour_map = parse_colour_map(p, lex_keyword_name(vt.kw));
            return false;
        default:
            break;
        }
    }
    if (src && src->kind == SYM_FUNCTION && lookahead(p)->kind != TK_LPAREN) {
        *out = *src;
        return false;
    }
    if (src && src->kind == SYM_FILE) /* POV-Ray: one name per open file */
        perr(p, &vt, "'%s' is a file: a file identifier cannot be copied", token_text(p, &vt));
    if (src && src->kind == SYM_ARRAY) {
        out->kind = SYM_ARRAY;
        out->u.array = copy_array(p, src->u.array); /* POV-Ray copies arrays whole */
        return false;
    }
    bool called = src && src->kind == SYM_SPLINE && lookahead(p)->kind == TK_LPAREN;
    if (src && !called && src->kind != SYM_VALUE && src->kind != SYM_STRING &&
        src->kind != SYM_FUNCTION) {
        out->kind = src->kind; /* instances copy on use, so sharing the declared data is safe */
        out->u = src->u;
        return false; /* lookup() put src's pending warnings into this declaration's */
    }
    if (is_object_word(&vt)) { /* an object nullray lacks: an empty union, reported at use */
        out->kind = SYM_OBJECT;
        out->u.object = keep_alloc(p, sizeof(Object));
        object_init(out->u.object, OBJECT_UNION);
        out->u.object->left_out = true;
        skip_feature(p, &vt, NULL, "it is left out of the render");
        return false;
    }
    if (!starts_expression(p, &vt) && is_feature_word(&vt) && lookahead(p)->kind == TK_LBRACE) {
        /* torus, normal, color_map, spline ...: kept as what it is, reported when used */
        out->kind = SYM_OPAQUE;
        out->u.opaque = intern(p, vt.src->text + vt.start, vt.len);
        skip_feature(p, &vt, NULL, "what uses it is left out");
        return false;
    }
    push_token(p, &vt);
    Val v = parse_value(p);
    if (v.dim == 0) {
        out->kind = SYM_STRING;
        out->u.str = v.str;
        return false;
    }
    out->kind = SYM_VALUE;
    out->u.val = v;
    return true;
}

bool parse_rvalue(Parser *p, Symbol *out)
{
    PendingWarning *pending = NULL;
    PendingWarning **saved = collect_warnings(p, &pending);
    /* POV-Ray: a '#' after the value, at its top level, ends it unrun (inside its braces and
     * parentheses directives run) */
    int hold = begin_hold(p);
    bool r = rvalue(p, out);
    end_hold(p, hold);
    stop_collecting(p, saved);
    out->pending = pending;
    return r;
}

/* Where `#declare Name` or `#local Name` stores: #local in the innermost scope; #declare in
 * the innermost scope that already has Name, else the global one (POV-Ray's rules); a
 * parameter passed by reference stands for the caller's variable. Decided before the value
 * is read, as POV-Ray does: a value that ends inside a macro's body (`#local A = F()`, F's
 * last token read) must not land in the macro's scope. */
typedef struct Target {
    Symbol *sym; /* the existing symbol assigned, or NULL */
    int scope;   /* else: where a new one goes */
    const char *name;
} Target;

static Target declare_target(Parser *p, const Token *name, bool local)
{
    Target t = {name->binding, p->n_scopes - 1, NULL};
    if (t.sym)
        return t;
    t.name = intern(p, name->src->text + name->start, name->len);
    if (local) {
        Symbol *here = lookup_in_scope(p, t.scope, t.name);
        t.sym = here ? follow_ref(here) : NULL;
    } else {
        t.sym = lookup_binding(p, name);
        t.scope = 0;
    }
    return t;
}

/* declare -> ('#declare' | '#local') [deprecation] (IDENT | IDENT '[' expr ']'
 *            {'[' expr ']'}) '=' rvalue [';']
 * deprecation -> 'deprecated' ['once'] string */
void parse_declare(Parser *p, const Token *at, bool local)
{
    const char *dname = local ? "#local" : "#declare";
    Token name = *next_name(p);
    const char *deprecated = NULL;
    if (name.kind == TK_KEYWORD && name.kw == KW_DEPRECATED) {
        if (lookahead(p)->kind == TK_KEYWORD && lookahead(p)->kw == KW_ONCE)
            next(p); /* nullray says it once per identifier in any case */
        deprecated = parse_string_expr(p, "'deprecated'");
        name = *next_name(p);
    }
    if (name.kind == TK_KEYWORD || name.kind == TK_UNSUPPORTED)
        perr(p, &name, "'%s' is a reserved word and cannot be declared", token_text(p, &name));
    if (name.kind != TK_IDENT)
        perr(p, &name, "identifier expected after '%s', found %s", dname, describe(p, &name));
    Symbol *old = lookup_binding(p, &name);
    if (old && old->kind == SYM_MACRO)
        perr(p, &name, "'%s' is a macro and cannot be declared as a value", token_text(p, &name));
    expect(p, TK_EQ, "the identifier being declared");
    Target target = declare_target(p, &name, local);
    Symbol value = {0};
    int hold = begin_hold(p); /* the value's first token, for messages: nothing runs yet */
    Token vt = *peek(p);
    end_hold(p, hold);
    bool needs_semicolon = parse_rvalue(p, &value);
    if (!target.sym && target.scope >= p->n_scopes)
        return; /* `#local A = ... #end`: the value ended its macro, and its scope is gone */
    Symbol *sym = target.sym ? target.sym : declare(p, target.scope, target.name);
    if (sym->owner)
        check_element_type(p, &vt, sym, &value);
    sym->kind = value.kind;
    sym->u = value.u;
    sym->pending = value.pending;
    sym->deprecated = deprecated;
    if (!accept(p, TK_SEMI) && needs_semicolon) {
        Token after = *peek(p);
        bool op = after.kind == TK_LT || after.kind == TK_LE || after.kind == TK_GT ||
                  after.kind == TK_GE || after.kind == TK_EQ || after.kind == TK_NE ||
                  after.kind == TK_AMP || after.kind == TK_BAR || after.kind == TK_QUESTION;
        if (op)
            perr(p, &after,
                 "%s outside parentheses: comparisons, '&', '|' and '?' need them in POV-Ray's "
                 "language, as in (a < b)",
                 describe(p, &after));
        if (p->version >= 3.5)
            perr(p, &after,
                 "';' expected after '%s %s = ...' (a float, vector or colour "
                 "declaration needs one since POV-Ray 3.5), found %s",
                 dname, token_text(p, &name), describe(p, &after));
        pwarn(p, at, "'%s' of a float, vector or colour should end with ';'", dname);
    }
}

/* default -> '#default' default_body
 * default_body -> '{' {texture | pigment | finish | normal | feature} '}' */
void parse_default(Parser *p)
{
    Token open = open_block(p, "#default");
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_TEXTURE)
            parse_texture(p, &p->default_texture);
        else if (k->kind == TK_KEYWORD && k->kw == KW_PIGMENT)
            parse_pigment(p, &p->default_texture.pigment);
        else if (k->kind == TK_KEYWORD && k->kw == KW_FINISH)
            parse_finish(p, &p->default_texture.finish);
        else if (k->kind == TK_KEYWORD && k->kw == KW_NORMAL)
            parse_normal(p, &p->default_texture.normal);
        else if (!unknown_item(p, &kt, "#default", "ignored"))
            unclosed(p, &open, "#default");
    }
}

/* ---- the directive dispatcher ---- */

/* version -> '#version' [IDENT] expr [';'] */
/* The IDENT is 'unofficial' (Debian's POV-Ray accepts '#version unofficial 3.7;'). */
static void directive_version(Parser *p, const Token *at)
{
    Token *t = lookahead(p);
    if (t->kind == TK_IDENT && t->len == 10 &&
        memcmp(t->src->text + t->start, "unofficial", 10) == 0)
        next(p); /* Debian's POV-Ray accepts `#version unofficial 3.7;` */
    int hold = begin_hold(p);
    double v = parse_float(p);
    end_hold(p, hold);
    if (v < 1.0 || v > 10.0)
        perr(p, at, "#version %.6g is not a POV-Ray version", v);
    if (v > 3.705) /* POV-Ray 3.7 stops here; nullray reads on, and says so */
        feature_warning(p, at, "version above 3.7",
                        "#version %.6g: nullray reads POV-Ray 3.7's language (POV-Ray 3.7 "
                        "refuses a later version)",
                        v);
    p->version = v;
    accept(p, TK_SEMI);
}

/* undef -> '#undef' IDENT */
static void directive_undef(Parser *p)
{
    Token t = *next_name(p);
    if (t.kind != TK_IDENT)
        perr(p, &t, "identifier expected after '#undef', found %s", describe(p, &t));
    if (!lookup_binding(p, &t)) {
        pwarn(p, &t, "'#undef' of '%s', which is not defined", token_text(p, &t));
        return;
    }
    undeclare(p, token_text(p, &t));
}

/* directive -> declare | undef | if | ifdef | ifndef | else | elseif | end | include
 *            | version | default | macro | while | for | switch | case | break | debug
 *            | warning | error | message | fopen | fclose | read | write */
void directive(Parser *p)
{
    Token at = p->tok;
    enter_level(p);
    /* at the directive's own level, what lookahead meets waits until the directive is done
     * (POV-Ray runs nothing there either); inside its braces and parentheses it runs */
    int hold = begin_hold(p);
    switch (at.kw) {
    case KW_DECLARE:
        parse_declare(p, &at, false);
        break;
    case KW_LOCAL:
        parse_declare(p, &at, true);
        break;
    case KW_UNDEF:
        directive_undef(p);
        break;
    case KW_IF:
        enter_conditional(p, &at, parse_condition(p, "'#if'"));
        break;
    case KW_IFDEF:
        enter_conditional(p, &at, parse_defined(p, "'#ifdef'"));
        break;
    case KW_IFNDEF:
        enter_conditional(p, &at, !parse_defined(p, "'#ifndef'"));
        break;
    case KW_ELSE:
    case KW_ELSEIF:
        finish_conditional(p, &at);
        break;
    case KW_END:
        directive_end(p, &at);
        break;
    case KW_WHILE:
        directive_while(p, &at);
        break;
    case KW_FOR:
        directive_for(p, &at);
        break;
    case KW_SWITCH:
        directive_switch(p, &at);
        break;
    case KW_CASE:
    case KW_RANGE:
        directive_case(p, &at);
        break;
    case KW_BREAK:
        directive_break(p, &at);
        break;
    case KW_INCLUDE:
        directive_include(p, &at);
        break;
    case KW_VERSION:
        directive_version(p, &at);
        break;
    case KW_DEFAULT:
        parse_default(p);
        break;
    case KW_MACRO:
        define_macro(p, &at);
        break;
    case KW_DEBUG: {
        const char *s = parse_string_expr(p, "'#debug'");
        if (p->diag.out && !p->opt->quiet_warnings)
            fputs(s, p->diag.out);
    } break;
    case KW_WARNING:
        pwarn(p, &at, "%s", parse_string_expr(p, "'#warning'"));
        break;
    case KW_ERROR:
        perr(p, &at, "#error: %s", parse_string_expr(p, "'#error'"));
    case KW_RENDER: /* message -> ('#render' | '#statistics') string */
    case KW_STATISTICS: {
        const char *s = parse_string_expr(p, lex_keyword_name(at.kw));
        if (p->diag.out && !p->opt->quiet_warnings)
            fputs(s, p->diag.out);
    } break;
    case KW_FOPEN:
    case KW_FCLOSE:
    case KW_READ:
    case KW_WRITE:
        directive_file(p, &at);
        break;
    case KW_NONE:
        if (at.len == 1) { /* '#' and no word after it */
            pwarn(p, &at, "'#' without a directive name after it is ignored (as POV-Ray does)");
            break;
        }
        perr(p, &at, "unknown directive '%s'", token_text(p, &at));
    default:
        perr(p, &at, "'%s' is not a directive", token_text(p, &at));
    }
    end_hold(p, hold);
    leave_level(p);
    if (p->level == 0) /* between statements: no rule holds a symbol of a finished call */
        release_symbols(p);
}
