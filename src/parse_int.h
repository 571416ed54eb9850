/* parse_int.h: what the parser's files share: parse.c (driver, token stream, statements),
 * parse_directive.c, parse_expr.c (expressions, constant evaluation, function compilation),
 * parse_object.c, parse_texture.c, parse_media.c, parse_camera.c. Not for other modules:
 * everything here dies with the parse. */
#ifndef NR_PARSE_INT_H
#define NR_PARSE_INT_H

#include <setjmp.h>
#include <stdint.h>
#include <stdbool.h>
#include <stdnoreturn.h>

#include "diag.h"
#include "expr.h"
#include "lex.h"
#include "parse.h"
#include "scene.h"

enum {
    MAX_INCLUDE_DEPTH = 32, /* files open at once, the scene included: POV-Ray's limit */
    MAX_MACRO_DEPTH = 100,  /* macro calls open at once (POV-Ray stops near 98) */
    MAX_FRAMES = MAX_INCLUDE_DEPTH + MAX_MACRO_DEPTH,
    MAX_COND_DEPTH = 256,
    MAX_NESTING = 200,     /* recursion guard for every recursive rule */
    MAX_EXPR_DEPTH = 2000, /* depth of one expression tree (a + b + c ... is deep too) */
    MAX_PARAMS = 64,       /* of a macro or a function */
    MAX_ARRAY_ELEMENTS = 1 << 22,
    MAX_STRING_BYTES = 1 << 20,
    SCOPE_BUCKETS = 64
};

/* How many loop iterations one parse may run unless ParseOptions says otherwise. */
#define DEFAULT_MAX_LOOP_ITERATIONS 10000000L

/* A constant value: dim 1 is a float, 2..5 a vector, 0 a string (str); `colour` marks a value
 * built by a colour keyword (rgb...), always 5 components r g b filter transmit. A string
 * lives only as long as the expression that made it: store_value copies what is kept. */
typedef struct Val {
    int dim;
    bool colour;
    double v[5];
    const char *str;
} Val;

/* POV-Ray's tolerance for comparing constants and for what counts as true. */
#define POV_EPSILON 1e-10

typedef struct Node Node;

typedef struct FuncDef {
    int n_params;
    const char **params;
    Node *body;
    const Program *prog;     /* the same body compiled, for calls from constant expressions */
    const char *missing;     /* what nullray lacks (a pigment function, internal(8) ...): calling
                              * it is an error; NULL for a function nullray has */
    const Affine *transform; /* function { transform {...} }: a vector function of x, y, z */
    struct Spline *spline;   /* function { spline {...} }: a vector function of its one argument */
    const Pigment *pigment;  /* function { pigment {...} }: its colour at x, y, z */
    const Pigment *pattern;  /* function { pattern {...} }: its pattern's value at x, y, z */
} FuncDef;

typedef enum SplineKind {
    SPLINE_NONE,
    SPLINE_LINEAR,
    SPLINE_QUADRATIC,
    SPLINE_CUBIC,
    SPLINE_NATURAL
} SplineKind;

/* spline { ... }: knots sorted by t, each a point of up to 5 components. */
typedef struct Spline {
    SplineKind kind;
    int n, cap, terms; /* terms: the components of its values */
    double *t;
    double (*v)[5];
    double (*second)[5]; /* natural_spline: second derivatives at the knots, once computed */
} Spline;

/* One of POV-Ray's internal functions: its name, how many parameters it takes after x, y, z,
 * and its body in nullray's function language (NULL: nullray lacks it). */
typedef struct InternalFunction {
    const char *name;
    int n_extra;
    const char *body;
} InternalFunction;

/* parse_internal.c */
const InternalFunction *internal_function(int n); /* NULL past the last, 78 */

/* A camera as written: POV-Ray applies its modifiers in a fixed order at the end. */
typedef struct CameraSpec {
    Vec3 location, direction, up, right, sky, look_at;
    double angle;
    bool has_look_at, has_angle, has_right, has_up;
    bool orthographic;
    int type;        /* CameraType */
    bool other_type; /* a camera word nullray lacks */
    double v_angle;  /* spherical's second angle; 0: not given */
    int cylinder_type;
    double aperture; /* focal_blur: 0 off, as without blur_samples */
    int blur_samples, blur_samples_min;
    double confidence, variance;
    Vec3 focal_point;
    bool has_focal_point;
    const Normal *normal; /* POV-Ray's camera normal, or NULL */
    Affine xform, xform_inv;
} CameraSpec;

typedef enum SymKind {
    SYM_UNSET, /* an array element not assigned yet */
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
    SYM_MACRO,
    SYM_ARRAY,
    SYM_REF,    /* a macro parameter passed by reference: the caller's symbol */
    SYM_FILE,   /* #fopen */
    SYM_OPAQUE, /* something nullray parses but does not model (opaque: what it is) */
    SYM_COLOUR_MAP,
    SYM_TRANSFORM,
    SYM_SPLINE,
    SYM_NORMAL,
    SYM_SKY,      /* a sky_sphere */
    SYM_MATERIAL, /* a material: texture and interior */
    SYM_KIND_COUNT
} SymKind;

/* #macro Name(params) body #end: where the body is, to be replayed at each call. */
typedef struct Macro {
    const char *name;
    int n_params;
    const char **params;
    const Source *src;
    LexMark body; /* just after the parameter list */
    size_t end;   /* offset of the '#' of its #end */
    Token at;     /* its name in the #macro line */
} Macro;

typedef struct Array Array;
typedef struct DataFile DataFile;
typedef struct PendingWarning PendingWarning;

/* A pigment's colour map, as far as nullray uses it yet: its colours. */
typedef struct ColourMap {
    int n;
    Colour *colour;
    double *value; /* each entry's pattern value, ascending */
} ColourMap;

typedef struct Symbol {
    struct Symbol *next;
    const char *name;
    SymKind kind;
    Array *owner;            /* the array this symbol is an element of, or NULL */
    PendingWarning *pending; /* features it holds that nullray does not render (at use) */
    const char *deprecated;  /* #declare deprecated "why" Name: said when it is used */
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
        Macro *macro;
        Array *array;
        struct Symbol *ref;
        DataFile *file;
        const char *opaque;
        ColourMap *colour_map;
        Affine *transform; /* [0] forward, [1] inverse */
        struct Spline *spline;
        Normal *normal;
        Sky *sky;
        struct Material *material;
    } u;
} Symbol;

/* array[d1][d2]...: elements in row-major order, every one of the kind the first assigned
 * one had (POV-Ray's rule); `dim` tells float, vector sizes and colour apart for values. */
struct Array {
    int ndim, size[5];
    long n;
    Symbol *elem;
    SymKind kind;
    int dim; /* SYM_VALUE elements: 1..5, 6 for a colour */
};

typedef struct Scope {
    Symbol *bucket[SCOPE_BUCKETS];
} Scope;

/* Every spelling the parse has needed as a string, once (intern()). */
enum { NAME_BUCKETS = 4096 };
typedef struct Name {
    struct Name *next;
    char text[];
} Name;
typedef struct NameTable {
    Name *bucket[NAME_BUCKETS];
} NameTable;

/* What the token stream reads from: a file, or a macro body being replayed. */
typedef enum FrameKind { FRAME_FILE, FRAME_MACRO } FrameKind;

typedef struct Frame {
    Lexer lx;
    FrameKind kind;
    Source *src;
    char *real_path;    /* for include-cycle detection; NULL for stdin/strings */
    int cond_base;      /* conditionals open when this frame started */
    const Macro *macro; /* FRAME_MACRO: the macro, and its name at the call */
    Token call;
} Frame;

typedef enum CondKind { COND_IF, COND_WHILE, COND_FOR, COND_SWITCH } CondKind;

/* An open #if, #while, #for or #switch. */
typedef struct CondFrame {
    Token at; /* the directive, for "never closed" messages */
    int file; /* index into frames */
    CondKind kind;
    LexMark resume;  /* #while: its condition; #for: its body */
    const char *var; /* #for: the loop variable, its last value and step */
    double end, step;
    double value; /* #switch: the value, and whether a branch was taken */
    bool matched;
} CondFrame;

/* The function being compiled, if any: its parameter names become variables. */
typedef struct FnContext {
    int n_params;
    const char **params;
} FnContext;

typedef struct WarnedFeature {
    struct WarnedFeature *next;
    const char *name;
} WarnedFeature;

typedef struct Parser {
    Diag diag;
    const ParseOptions *opt;
    Scene *scene; /* everything kept goes into scene->arena */
    Arena tmp;    /* tokens' strings, symbols, function bodies: freed at the end */
    Arena nodes;  /* expression trees of constant expressions: released after each */
    jmp_buf fail;

    Frame frames[MAX_FRAMES];
    int n_frames, n_includes, n_macro_calls;
    Token tok;     /* the current token (after directives) */
    Token back[4]; /* tokens given back, returned by next() before new ones (last first) */
    int n_back;
    int no_macro;     /* > 0: identifiers are read as names (#macro, #undef, #ifdef, defined) */
    int no_subscript; /* > 0: an array's name is left unresolved (subscript's lookahead) */
    /* Brackets ( { [ open around the token taken last; while hold_depth equals it (the top
     * level of a declared value, a directive's string), lookahead leaves directives and macro
     * calls for next() to run, as POV-Ray ends a declaration at a '#' there. -1: no hold. */
    int nest, hold_depth;

    CondFrame cond[MAX_COND_DEPTH];
    int n_cond;

    Scope *scopes[MAX_FRAMES + 1]; /* [0] global; one per open include file and macro call */
    int n_scopes;
    Scope *scope_pool[MAX_FRAMES + 1]; /* scopes of finished calls, reused */
    Symbol *free_symbols;              /* symbols of finished calls, reused */
    Symbol *dying_symbols;             /* ... once the top-level directive is done */
    NameTable *names;                  /* every spelling, interned */

    long loop_iterations, max_loop_iterations;
    uint32_t *rand_streams; /* seed() handles: POV-Ray's generator states */
    int n_rand_streams, cap_rand_streams;
    DataFile *open_files; /* #fopen: closed at the end of the parse */
    WarnedFeature *warned;
    PendingWarning **collect; /* where feature warnings wait, inside a declaration */

    int level;      /* nesting of recursive rules */
    int expr_depth; /* recursion of constant evaluation and function compilation */
    FnContext *fn;
    /* An isosurface's function calling what nullray lacks (a pattern function ...) leaves the
     * isosurface out with a warning instead of failing: fn_soft asks for it, fn_missing says
     * what was missing and fn_missing_at where (the call compiles as 0 meanwhile). */
    bool fn_soft;
    const char *fn_missing;
    Token fn_missing_at;
    bool no_gt;     /* inside '<...>': '>' closes the vector instead of comparing */
    bool in_parens; /* comparisons, logic and ?: are read only inside parentheses */
    double version;
    bool gamma_given; /* an assumed_gamma was read (POV-Ray keeps the first) */
    Texture default_texture;
} Parser;

/* parse.c: the token stream and messages */
noreturn void perr(Parser *p, const Token *at, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void pwarn(Parser *p, const Token *at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* parse_feature.c: what nullray parses but does not render */
/* A feature nullray parses but does not render, or renders differently: warned once per
 * feature (named by `feature`), an error under --strict; inside a declaration the warning
 * waits for the declared thing to be used. */
void feature_warning(Parser *p, const Token *at, const char *feature, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
void report_pending(Parser *p, const PendingWarning *list);
/* Collects feature warnings into *list until stop_collecting (returns what to give it). */
PendingWarning **collect_warnings(Parser *p, PendingWarning **list);
void stop_collecting(Parser *p, PendingWarning **saved);
/* Reads the arguments of a feature word just read (a block, or values) and warns. `where`
 * ("a finish") may be NULL; `instead` says what nullray does. */
void skip_feature(Parser *p, const Token *word, const char *where, const char *instead);
/* A token that a block's rule does not handle: a POV-Ray word is skipped as a feature (true),
 * as is an identifier of such a feature; false leaves the error to the caller. */
bool unknown_item(Parser *p, const Token *k, const char *where, const char *instead);
bool is_feature_word(const Token *t);
/* One of POV-Ray's objects that nullray lacks (torus, difference, ...). */
bool is_object_word(const Token *t);
/* An object or a top-level statement: what a missing '}' before it usually means. */
bool starts_statement(const Token *t);
/* The arguments of a feature word just read: its block, or values with optional commas. */
void skip_arguments(Parser *p, const Token *word);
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
/* The symbol an identifier token stands for (its array element, a reference followed); an
 * element never assigned is an error here. lookup_binding lets it through, for targets. */
Symbol *lookup(Parser *p, const Token *ident);
Symbol *lookup_binding(Parser *p, const Token *ident);
Symbol *lookup_name(Parser *p, const char *name);
Symbol *lookup_in_scope(Parser *p, int scope, const char *name); /* that scope only, raw */
Symbol *follow_ref(Symbol *s);
/* One stored copy of each identifier spelling. */
const char *intern(Parser *p, const char *s, size_t n);
/* next() that reads a macro's name as a name instead of calling it. */
Token *next_name(Parser *p);
/* Holds directives at the current nesting depth (returns what to give end_hold). */
int begin_hold(Parser *p);
void end_hold(Parser *p, int saved);
/* Gives tokens read ahead back to the text, before the stream seeks or switches frame. */
void unread_pushback(Parser *p);
Frame *push_frame(Parser *p, FrameKind kind, Source *src);
void pop_frame(Parser *p);
/* Lets the symbols of finished macro calls be reused: only between top-level statements. */
void release_symbols(Parser *p);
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
/* The whole of a file find_include found (a ParseFile's text, or the disk's), NUL-terminated,
 * in tmp memory; NULL when it cannot be read (errno says why; EFBIG: over MAX_FILE_BYTES). */
char *read_input(Parser *p, const char *path, size_t *len);
/* The error at `at` unless path is a file on disk: the libraries that read meshes, VDB grids,
 * pictures and fonts take a path, not the memory of a ParseFile. Otherwise adds it to the
 * scene's library_files. */
void require_disk_file(Parser *p, const Token *at, const char *path, const char *what);
/* Search order: the including file's folder, then -L folders, then POV-Ray's includes. */
const char *find_include(Parser *p, const char *name);
/* A picture's path by find_include, or the error at `at`. */
const char *find_picture(Parser *p, const Token *at, const char *name);
bool is_file(Parser *p, const char *path);
void directive_include(Parser *p, const Token *at);
void check_conds_closed(Parser *p);
/* The '{' that opens a block, after its keyword. */
Token open_block(Parser *p, const char *what);
/* The token that closes a pair opened at `open`: the error names the opener's line. */
void expect_close(Parser *p, TokKind kind, const Token *open);
/* The error for a token that does not belong in a block opened at `open` (current token). */
noreturn void unclosed(Parser *p, const Token *open, const char *what);
void expect_kw(Parser *p, Keyword kw, const char *context);

/* parse_directive.c */
void directive(Parser *p); /* runs the directive whose '#' token is current */
/* Calls a macro whose name is the current token: arguments, then a frame on its body. */
void invoke_macro(Parser *p, const Macro *m, const Token *call);
/* Reads the subscripts after an array's name (if any); p->tok becomes the name bound to the
 * element. */
void subscript(Parser *p, Token *name, Symbol *array);
/* Any value a #declare, a macro argument or an array item takes; true for a float, vector
 * or colour (the ones POV-Ray wants a ';' after). */
bool parse_rvalue(Parser *p, Symbol *out);
bool name_is_defined(Parser *p, const Token *t);
void parse_declare(Parser *p, const Token *at, bool local);
void parse_default(Parser *p);

/* parse_builtin.c: built-ins that exist only while parsing */
/* Is kw such a built-in function, and with how many arguments? */
bool sdl_builtin_arity(Keyword kw, int *min, int *max);
Val sdl_builtin(Parser *p, const Token *at, Keyword kw, const Val *args, int n);
double days_since_2000(void); /* POV-Ray's `now` */

/* parse_spline.c */
Spline *parse_spline(Parser *p);         /* after 'spline' */
SplineKind parse_spline_kind(Parser *p); /* an optional spline kind keyword */
Val spline_value(Parser *p, Spline *s, double t, SplineKind kind); /* SPLINE_NONE: its own */

/* parse_query.c: trace(), inside(), min_extent(), max_extent() of an object */
Val parse_object_query(Parser *p, const Token *kw);

/* parse_datafile.c: #fopen, #read, #write, #fclose */
void directive_file(Parser *p, const Token *at);
/* Ends the parse's open files: written ones are kept only when keep (the parse succeeded). */
void close_data_files(Parser *p, bool keep);

/* parse_object.c */
/* POV-Ray's material: a texture and an interior, declared or in an object. */
typedef struct Material {
    bool has_texture, has_interior;
    Texture texture;
    Interior interior;
} Material;
/* The block after 'material': over what m holds (the object's texture and interior). */
void parse_material(Parser *p, Material *m);
/* False (and the token left) when the next token starts no transform. */
bool parse_transform(Parser *p, Affine *t, Affine *t_inv);
/* The '{' ... '}' of a transform block (the 'transform' keyword already read). */
void parse_transform_block(Parser *p, Affine *t, Affine *t_inv);
/* number_list -> '<' float {',' float} '>': exactly n numbers (a matrix, a poly's coefficients). */
void parse_number_list(Parser *p, double *out, int n, const char *what);
/* Called with the first token current; false if it starts no object. */
bool parse_object(Parser *p, Object *o);
/* A deep copy (its texture and members its own). */
void copy_object(Parser *p, Object *dst, const Object *src);
/* Moves the object and what moves with it (texture, media, members, clipping). */
void transform_object(Object *o, const Affine *t, const Affine *ti);
/* object_list: '{' {object} '}' after what ("clipped_by"), its objects (n of them). */
Object *parse_object_list(Parser *p, const char *what, int *n);
bool starts_object(const Token *t); /* one of the objects nullray renders */
/* The modifiers after an object's own items, up to and with its '}'. */
void parse_object_mods(Parser *p, Object *o, const Token *open, const char *what);
/* A float that must be positive ("WHAT must be positive" otherwise). */
double positive(Parser *p, const char *what);

/* A radius as POV-Ray uses it: a negative one draws as its size (with a warning). */
double radius_of(Parser *p, const char *what);
/* What stands for an object nullray reads but does not render (its warning already given):
 * an empty union marked left out, so queries of it say so. */
void object_left_out(Object *o);
/* A degenerate object POV-Ray draws nothing of: warned, its modifiers read, left out. */
void left_out_degenerate(Parser *p, Object *o, const Token *open, const char *what, const Token *at,
                         const char *why);

/* parse_shape.c: the primitives beyond the basic ones; each called with the '{' read */
void parse_torus(Parser *p, Object *o, const Token *open);
void parse_ovus(Parser *p, Object *o, const Token *open);
void parse_quadric(Parser *p, Object *o, const Token *open);
/* written: 3 cubic, 4 quartic, 0 poly (its order first) */
void parse_poly(Parser *p, Object *o, const Token *open, int written);
void parse_polygon(Parser *p, Object *o, const Token *open);
void parse_isosurface(Parser *p, Object *o, const Token *open);
void parse_prism(Parser *p, Object *o, const Token *open);
void parse_text(Parser *p, Object *o, const Token *open);
void parse_lathe(Parser *p, Object *o, const Token *open);
void parse_sor(Parser *p, Object *o, const Token *open);
void parse_height_field(Parser *p, Object *o, const Token *open);
void parse_parametric(Parser *p, Object *o, const Token *open);
/* parse_mesh.c: POV-Ray's mesh and mesh2, and nullray's mesh read from a file */
void parse_mesh(Parser *p, Object *o, const Token *open);
void parse_mesh2(Parser *p, Object *o, const Token *open);

/* parse_implicit.c: POV-Ray's implicit primitives as isosurface functions */
void parse_superellipsoid(Parser *p, Object *o, const Token *open);
void parse_blob(Parser *p, Object *o, const Token *open);

/* parse_expand.c: POV-Ray objects built of others (sphere_sweep, bicubic_patch) */
void parse_sphere_sweep(Parser *p, Object *o, const Token *open);
void parse_bicubic_patch(Parser *p, Object *o, const Token *open);
void object_init(Object *o, ObjectKind kind);
/* A finished top-level object's members without a texture wear their union's (POV-Ray's
 * rule), the outermost the default texture (tex NULL). */
void fill_texture(Parser *p, Object *o, Texture *tex);
void inherit_hollow(Object *o, bool given, bool hollow);

/* parse_texture.c */
Texture default_texture(void);
Finish default_finish(void);
/* The next token's symbol if it is an identifier of that kind; else the token is left. */
Symbol *ident_of_kind(Parser *p, SymKind kind);
void parse_pigment(Parser *p, Pigment *pig);
void parse_normal(Parser *p, Normal *n);
/* parse.c: a sky_sphere's block, after its keyword (sky starts afresh) */
void parse_sky_sphere(Parser *p, Sky *sky);
/* Moves the texture under a fresh default one: POV-Ray's texture { } texture { } layering. */
void push_texture_layer(Parser *p, Texture *top);
/* A pattern modifier (turbulence, frequency, wave, warp, ...) given keyword k, already read:
 * false when k is none. xf is the pattern's transform so far (a warp splits it). */
bool parse_pattern_mod(Parser *p, const Token *k, Pattern *pat, Xform *xf);
/* Functions read so that calling what nullray lacks leaves their user out instead of failing
 * (fn_soft): begin, read them, then end, which says what was missing (NULL: nothing) and
 * where (parse_shape.c). */
typedef struct SoftFunctions {
    bool soft;
    const char *missing;
} SoftFunctions;
SoftFunctions soft_begin(Parser *p);
const char *soft_end(Parser *p, SoftFunctions saved, Token *at);
/* The pattern a keyword names (PAT_NONE: none), and its own arguments after it. */
PatternKind pattern_keyword(Keyword kw);
void parse_pattern_arguments(Parser *p, const Token *at, Pattern *pat, PatternKind kind);
void parse_finish(Parser *p, Finish *fin);
void parse_texture(Parser *p, Texture *tex);
ColourMap *parse_colour_map(Parser *p, const char *what);

/* parse_media.c */
void media_init(Media *m);
Media *copy_media_array(Parser *p, const Media *src, int n);
void parse_media(Parser *p, Media *m);
void parse_interior(Parser *p, Interior *in);
void parse_density(Parser *p, Density *d);
bool parse_fog(Parser *p, Media *m);

/* parse_camera.c */
void parse_light(Parser *p, Light *l);
/* Moves a light (and its looks_like object, copied: p may be NULL only without one) by t. */
void light_transform(Parser *p, Light *l, const Affine *t, const Affine *ti);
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
/* A string expression (the text lives until the parse ends); `what` names the context. */
const char *parse_string_expr(Parser *p, const char *what);
/* function [ '(' params ')' ] '{' expr '}' (the FUNCTION keyword already read) */
FuncDef *parse_function_def(Parser *p);
/* function '{' expr '}' as a density pattern: body compiled with parameters x y z */
const Program *parse_function_pattern(Parser *p);

#endif
