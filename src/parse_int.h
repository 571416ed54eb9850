/* parse_int.h: what the parser's files share: parse.c (driver, token stream, statements),
 * parse_directive.c, parse_expr.c (expressions, constant evaluation, function compilation),
 * parse_object.c, parse_texture.c, parse_media.c, parse_camera.c. Not for other modules:
 * everything here dies with the parse. */
#ifndef NR_PARSE_INT_H
#define NR_PARSE_INT_H

#include <setjmp.h>
#include <stdbool.h>
#include <stdnoreturn.h>

#include "diag.h"
#include "expr.h"
#include "lex.h"
#include "parse.h"
#include "scene.h"

enum {
    MAX_INCLUDE_DEPTH = 32, /* files open at once, the scene included: POV-Ray's limit */
    MAX_COND_DEPTH = 256,
    MAX_NESTING = 200,     /* recursion guard for every recursive rule */
    MAX_EXPR_DEPTH = 2000, /* depth of one expression tree (a + b + c ... is deep too) */
    SCOPE_BUCKETS = 64
};

/* A constant value: dim 1 is a float, 2..5 a vector; `colour` marks a value built by a colour
 * keyword (rgb...), always 5 components r g b filter transmit. */
typedef struct Val {
    int dim;
    bool colour;
    double v[5];
} Val;

/* POV-Ray's tolerance for comparing constants and for what counts as true. */
#define POV_EPSILON 1e-10

typedef struct Node Node;

typedef struct FuncDef {
    int n_params;
    const char **params;
    Node *body;
    const Program *prog; /* the same body compiled, for calls from constant expressions */
} FuncDef;

/* A camera as written: POV-Ray applies its modifiers in a fixed order at the end. */
typedef struct CameraSpec {
    Vec3 location, direction, up, right, sky, look_at;
    double angle;
    bool has_look_at, has_angle;
    Affine xform, xform_inv;
} CameraSpec;

typedef enum SymKind {
    SYM_VALUE,
    SYM_STRING,
    SYM_OBJECT,
    SYM_LIGHT,
    SYM_CAMERA,
    SYM_PIGMENT,
    SYM_FINISH,
    SYM_TEXTURE,
    SYM_INTERIOR,
    SYM_MEDIA,
    SYM_DENSITY,
    SYM_FUNCTION,
    SYM_MACRO
} SymKind;

typedef struct Symbol {
    struct Symbol *next;
    const char *name;
    SymKind kind;
    union {
        Val val;
        const char *str;
        Object *object;
        Light *light;
        CameraSpec *camera;
        Pigment *pigment;
        Finish *finish;
        Texture *texture;
        Interior *interior;
        Media *media;
        Density *density;
        FuncDef *func;
    } u;
} Symbol;

typedef struct Scope {
    Symbol *bucket[SCOPE_BUCKETS];
} Scope;

typedef struct SourceFile {
    Lexer lx;
    Source *src;
    char *real_path; /* for include-cycle detection; NULL for stdin/strings */
    int cond_base;   /* conditionals open when this file started */
} SourceFile;

typedef struct CondFrame {
    Token at; /* the #if/#ifdef/#ifndef/#else, for "never closed" messages */
    int file; /* index into files */
} CondFrame;

/* The function being compiled, if any: its parameter names become variables. */
typedef struct FnContext {
    int n_params;
    const char **params;
} FnContext;

typedef struct Parser {
    Diag diag;
    const ParseOptions *opt;
    Scene *scene; /* everything kept goes into scene->arena */
    Arena tmp;    /* tokens' strings, AST, symbols: freed at the end */
    jmp_buf fail;

    SourceFile files[MAX_INCLUDE_DEPTH];
    int n_files;
    Token tok;     /* the current token (after directives) */
    Token back[4]; /* tokens given back, returned by next() before new ones (last first) */
    int n_back;

    CondFrame cond[MAX_COND_DEPTH];
    int n_cond;

    Scope *scopes[MAX_INCLUDE_DEPTH + 1]; /* [0] global; one per open include file */
    int n_scopes;

    int level;      /* nesting of recursive rules */
    int expr_depth; /* recursion of constant evaluation and function compilation */
    FnContext *fn;
    bool no_gt;     /* inside '<...>': '>' closes the vector instead of comparing */
    bool in_parens; /* comparisons, logic and ?: are read only inside parentheses */
    double version;
    Texture default_texture;
} Parser;

/* parse.c: the token stream and messages */
noreturn void perr(Parser *p, const Token *at, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void pwarn(Parser *p, const Token *at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
Token *next(Parser *p);
void unget(Parser *p); /* next() returns the current token again */
void push_token(Parser *p, const Token *t);
Token *peek(Parser *p);
/* The next token, left to be read again; a directive standing there has not run yet (it runs
 * when next() takes it), so lookahead never executes what follows a value. */
Token *lookahead(Parser *p);
bool accept(Parser *p, TokKind kind);
bool accept_kw(Parser *p, Keyword kw);
Token expect(Parser *p, TokKind kind, const char *context);
void enter_level(Parser *p);
void leave_level(Parser *p);
/* "'sphere'", "identifier 'foo'", "number 3", "end of file" */
const char *describe(Parser *p, const Token *t);
Symbol *lookup(Parser *p, const Token *ident);
void *keep_alloc(Parser *p, size_t size);
void *tmp_alloc(Parser *p, size_t size);
const char *token_text(Parser *p, const Token *t);

/* A growable list in the temporary arena until list_keep copies it into the scene. */
typedef struct List {
    void *items;
    int n, cap;
    size_t size;
} List;

void *list_push(Parser *p, List *l, const Token *at);
void *list_keep(Parser *p, const List *l);
void *keep_dup(Parser *p, const void *src, size_t size);
/* The symbol `name` in scope `scope`, new or (when redeclared) reused. */
Symbol *declare(Parser *p, int scope, const char *name);
void undeclare(Parser *p, const char *name);
char *read_stream(Parser *p, FILE *f, size_t *len);
/* Search order: the including file's folder, then -L folders, then POV-Ray's includes. */
const char *find_include(Parser *p, const char *name);
bool is_file(const char *path);
void directive_include(Parser *p, const Token *at);
void check_conds_closed(Parser *p);
/* The '{' that opens a block, after its keyword. */
Token open_block(Parser *p, const char *what);
/* The error for a token that does not belong in a block opened at `open` (current token). */
noreturn void unclosed(Parser *p, const Token *open, const char *what);
void expect_kw(Parser *p, Keyword kw, const char *context);

/* parse_directive.c */
void directive(Parser *p); /* runs the directive whose '#' token is current */
void parse_declare(Parser *p, const Token *at, bool local);
void parse_default(Parser *p);

/* parse_object.c */
void xform_identity(Xform *x);
void xform_apply(Xform *x, const Affine *t, const Affine *t_inv);
/* False (and the token left) when the next token starts no transform. */
bool parse_transform(Parser *p, Affine *t, Affine *t_inv);
/* Called with the first token current; false if it starts no object. */
bool parse_object(Parser *p, Object *o);
void fill_texture(Object *o, const Texture *tex);
void inherit_hollow(Object *o, bool given, bool hollow);

/* parse_texture.c */
Texture default_texture(void);
/* The next token's symbol if it is an identifier of that kind; else the token is left. */
Symbol *ident_of_kind(Parser *p, SymKind kind);
void parse_pigment(Parser *p, Pigment *pig);
void parse_finish(Parser *p, Finish *fin);
void parse_texture(Parser *p, Texture *tex);

/* parse_media.c */
void media_init(Media *m);
Media *copy_media_array(Parser *p, const Media *src, int n);
void parse_media(Parser *p, Media *m);
void parse_interior(Parser *p, Interior *in);
void parse_density(Parser *p, Density *d);
void parse_fog(Parser *p, Media *m);

/* parse_camera.c */
void parse_light(Parser *p, Light *l);
void camera_spec_init(CameraSpec *c);
void parse_camera(Parser *p, CameraSpec *c);
Camera resolve_camera(Parser *p, const CameraSpec *c, const Token *at);

/* parse_expr.c: expressions */
/* Can this token start an expression? (used to decide whether an optional value follows) */
bool starts_expression(Parser *p, const Token *t);
Node *parse_expr_node(Parser *p);
Val eval_node(Parser *p, Node *n);
Val parse_value(Parser *p);
double parse_float(Parser *p);
int parse_int(Parser *p, const char *what);
bool parse_bool_opt(Parser *p);
bool is_true(double v); /* POV-Ray's truth: |v| > POV_EPSILON */ /* an optional boolean after a flag
                                                                    keyword: absent means on */
Vec3 parse_vector(Parser *p);
Colour parse_colour(Parser *p);
Rgb parse_rgb(Parser *p);
/* function [ '(' params ')' ] '{' expr '}' (the FUNCTION keyword already read) */
FuncDef *parse_function_def(Parser *p);
/* function '{' expr '}' as a density pattern: body compiled with parameters x y z */
const Program *parse_function_pattern(Parser *p);

#endif
