/* export.c: --to-pov (see export.h). Every transform is written as POV-Ray's `matrix` with
 * the world transform nullray holds, and textures and interiors are written after the
 * object's own matrix, so POV-Ray applies each one exactly once. Density functions are
 * decompiled from their programs into POV-Ray's function syntax. Media sampling is set to
 * what makes POV-Ray's answer converge (method 2, jitter 0: its default method 3 is biased),
 * and lights attenuate in atmospheric media as nullray's always do. */
#include "config.h"

#include "export.h"

#include "shape.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

static double clean(double v)
{
    return fabs(v) < 1e-15 ? 0.0 : v;
}

static void vec(FILE *out, Vec3 v)
{
    fprintf(out, "<%.17g, %.17g, %.17g>", clean(v.x), clean(v.y), clean(v.z));
}

static void rgb(FILE *out, Rgb c)
{
    fprintf(out, "rgb <%.17g, %.17g, %.17g>", c.r, c.g, c.b);
}

static void colour(FILE *out, Colour c)
{
    fprintf(out, "rgbft <%.17g, %.17g, %.17g, %.17g, %.17g>", c.r, c.g, c.b, c.filter, c.transmit);
}

/* POV-Ray multiplies row vectors: its matrix rows are our columns, translation last. */
static void matrix(FILE *out, const Affine *a)
{
    fputs("matrix <", out);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 3; i++)
            fprintf(out, "%.17g%s", clean(a->m[i][j]), (j == 3 && i == 2) ? "" : ", ");
    fputc('>', out);
}

/* ---- functions: the stack program back into an expression ---- */

typedef struct Str {
    char *s;
    size_t n;
} Str;

static char *str_printf(const char *fmt, const char *a, const char *b, const char *c)
{
    size_t n = strlen(fmt) + strlen(a) + (b ? strlen(b) : 0) + (c ? strlen(c) : 0) + 1;
    char *s = malloc(n);
    if (s)
        snprintf(s, n, fmt, a, b ? b : "", c ? c : "");
    return s;
}

static void pigment_body(FILE *out, const Pigment *pig, int depth);
static void pattern(FILE *out, const Pattern *pat, const Colour *list, const char *name);
static int object(FILE *out, const Object *o, const ExportOptions *opt, int depth, FILE *warn);

/* A program in POV-Ray's function syntax. The pigment functions it calls are declared on out
 * first (#declare nr_pigment_K = function { pigment { ... } }, after an #undef: POV-Ray
 * refuses to redeclare a function): POV-Ray reads directives anywhere, and binds a function's
 * calls when it reads the function. */
static char *decompile(FILE *out, const Program *p)
{
    enum { MAX = PROGRAM_MAX_STACK };
    char *stack[MAX] = {0}, *slot[PROGRAM_MAX_SLOTS] = {0};
    static const char *const args[3] = {"x", "y", "z"};
    int sp = 0;
    for (int i = 0; i < 3 && i < p->n_params; i++)
        slot[i] = str_printf("%s", args[i], NULL, NULL);
    for (int i = 0; i < p->n_ops; i++) {
        const Op *op = &p->ops[i];
        char buf[64], *r = NULL;
        switch ((OpCode)op->code) {
        case OP_HOST:
            if (p->hosts[op->arg].kind == HOST_PATTERN) { /* a pattern function */
                const Pigment *pig = p->hosts[op->arg].data;
                fprintf(out, "\n#ifdef (nr_pattern_%d) #undef nr_pattern_%d #end\n", op->arg,
                        op->arg);
                fprintf(out, "#declare nr_pattern_%d = function { pattern { ", op->arg);
                pattern(out, &pig->pattern, NULL, NULL);
                fputc(' ', out);
                matrix(out, &pig->xform.fwd);
                fputs(" } }\n", out);
                char *abc = str_printf("%s, %s, %s", stack[sp - 3], stack[sp - 2], stack[sp - 1]);
                snprintf(buf, sizeof buf, "nr_pattern_%d(%%s)", op->arg);
                r = str_printf(buf, abc, NULL, NULL);
                free(abc);
                break;
            }
            { /* a pigment function's component */
                const PigmentCall *pc = p->hosts[op->arg].data;
                static const char *const comp[] = {"red",    "green",    "blue",
                                                   "filter", "transmit", "gray"};
                fprintf(out, "\n#ifdef (nr_pigment_%d) #undef nr_pigment_%d #end\n", op->arg,
                        op->arg);
                fprintf(out, "#declare nr_pigment_%d = function { pigment { ", op->arg);
                pigment_body(out, pc->pigment, 0);
                fputs(" } }\n", out);
                char *abc = str_printf("%s, %s, %s", stack[sp - 3], stack[sp - 2], stack[sp - 1]);
                snprintf(buf, sizeof buf, "nr_pigment_%d(%%s).%s", op->arg,
                         comp[pc->component >= 0 && pc->component <= 5 ? pc->component : 5]);
                r = str_printf(buf, abc, NULL, NULL);
                free(abc);
            }
            break;
        case OP_CONST:
            snprintf(buf, sizeof buf, "(%.17g)", p->consts[op->arg]);
            r = str_printf("%s", buf, NULL, NULL);
            break;
        case OP_LOAD:
            r = str_printf("%s", slot[op->arg] ? slot[op->arg] : "0", NULL, NULL);
            break;
        case OP_STORE:
            free(slot[op->arg]);
            slot[op->arg] = stack[--sp];
            continue;
        case OP_NEG:
            r = str_printf("(-%s)", stack[sp - 1], NULL, NULL);
            break;
        case OP_NOT:
            r = str_printf("(%s = 0)", stack[sp - 1], NULL, NULL);
            break;
        case OP_SQR:
            r = str_printf("(%s*%s)", stack[sp - 1], stack[sp - 1], NULL);
            break;
        case OP_COND: /* POV-Ray functions have no ?: ; select does it on a 0/1 condition */
            r = str_printf("select(-abs(%s), %s, %s)", stack[sp - 3], stack[sp - 2], stack[sp - 1]);
            break;
        case OP_SELECT3:
            r = str_printf("select(%s, %s, %s)", stack[sp - 3], stack[sp - 2], stack[sp - 1]);
            break;
        case OP_SELECT4: {
            char *inner = str_printf("%s, %s, %s", stack[sp - 3], stack[sp - 2], stack[sp - 1]);
            r = str_printf("select(%s, %s)", stack[sp - 4], inner, NULL);
            free(inner);
        } break;
        case OP_CALL: {
            int n = builtin_arity((BuiltinId)op->arg);
            const char *name = builtin_name((BuiltinId)op->arg);
            char fn[32];
            snprintf(fn, sizeof fn, "%s(", name);
            if (n == 1)
                r = str_printf("%s%s)", fn, stack[sp - 1], NULL);
            else if (n == 2) {
                char *ab = str_printf("%s, %s", stack[sp - 2], stack[sp - 1], NULL);
                r = str_printf("%s%s)", fn, ab, NULL);
                free(ab);
            } else {
                char *abc = str_printf("%s, %s, %s", stack[sp - 3], stack[sp - 2], stack[sp - 1]);
                r = str_printf("%s%s)", fn, abc, NULL);
                free(abc);
            }
        } break;
        default: {
            static const char *const sym[OP_COUNT] = {
                [OP_ADD] = "+", [OP_SUB] = "-", [OP_MUL] = "*", [OP_DIV] = "/",
                [OP_LT] = "<",  [OP_LE] = "<=", [OP_GT] = ">",  [OP_GE] = ">=",
                [OP_EQ] = "=",  [OP_NE] = "!=", [OP_AND] = "&", [OP_OR] = "|"};
            const char *s = op->code == OP_POW ? NULL : sym[op->code];
            if (s) {
                char mid[8];
                snprintf(mid, sizeof mid, " %s ", s);
                char *lhs = str_printf("(%s%s", stack[sp - 2], mid, NULL);
                r = str_printf("%s%s)", lhs, stack[sp - 1], NULL);
                free(lhs);
            } else {
                r = str_printf("pow(%s, %s)", stack[sp - 2], stack[sp - 1], NULL);
            }
        } break;
        }
        int pops = op->code == OP_CONST || op->code == OP_LOAD                      ? 0
                   : op->code == OP_NEG || op->code == OP_NOT || op->code == OP_SQR ? 1
                   : op->code == OP_COND || op->code == OP_SELECT3                  ? 3
                   : op->code == OP_SELECT4                                         ? 4
                   : op->code == OP_CALL ? builtin_arity((BuiltinId)op->arg)
                   : op->code == OP_HOST ? p->hosts[op->arg].n_args
                                         : 2;
        for (int k = 0; k < pops; k++)
            free(stack[--sp]);
        stack[sp++] = r;
    }
    char *result = sp > 0 ? stack[sp - 1] : str_printf("0", "", NULL, NULL);
    for (int i = 0; i < sp - 1; i++)
        free(stack[i]);
    for (int i = 0; i < PROGRAM_MAX_SLOTS; i++)
        free(slot[i]);
    return result;
}

/* ---- scene parts ---- */

/* A pattern with its arguments and modifiers (below, with the pigments). */
static void density_body(FILE *out, const Density *d, const char *pad);

static void density(FILE *out, const Density *d, const char *pad)
{
    fprintf(out, "%sdensity {\n", pad);
    density_body(out, d, pad);
    fprintf(out, "%s}\n", pad);
}

/* What stands inside density { }, and alone in a density_map entry (POV-Ray's syntax). */
static void density_body(FILE *out, const Density *d, const char *pad)
{
    fprintf(out, "%s  ", pad);
    switch (d->pattern) {
    case DENSITY_CONSTANT:
        rgb(out, d->constant);
        break;
    case DENSITY_SPHERICAL:
        fputs("spherical", out);
        break;
    case DENSITY_BOXED:
        fputs("boxed", out);
        break;
    case DENSITY_CYLINDRICAL:
        fputs("cylindrical", out);
        break;
    case DENSITY_PLANAR:
        fputs("planar", out);
        break;
    case DENSITY_GRADIENT:
        fputs("gradient ", out);
        vec(out, d->gradient);
        break;
    case DENSITY_FUNCTION: {
        char *body = decompile(out, d->function);
        fprintf(out, "function { %s }", body ? body : "0");
        free(body);
    } break;
    case DENSITY_BOZO:
        fputs("bozo /* POV-Ray's own noise: the same statistics, not the same values */", out);
        break;
    case DENSITY_DF3:
        fputs("rgb 0 /* df3 data cannot be embedded: see the warning */", out);
        break;
    case DENSITY_VDB:
        fputs("rgb 0 /* POV-Ray reads no OpenVDB file: see the warning */", out);
        break;
    case DENSITY_PATTERN:
        pattern(out, &d->pat, NULL, NULL);
        break;
    case DENSITY_GROUND_FOG: /* exported as the fog it came from, never as a density */
        fputs("rgb 1", out);
        break;
    }
    fputc('\n', out);
    if (d->n_map) {
        char inner[96];
        snprintf(inner, sizeof inner, "%s    ", pad);
        fprintf(out, "%s  density_map {", pad);
        for (int i = 0; i < d->n_map; i++) {
            fprintf(out, " [%.17g ", d->map[i].value);
            if (d->map[i].density && strlen(pad) < 64) { /* a density of the map's space */
                fputc('\n', out);
                density_body(out, d->map[i].density, inner);
                fputs(inner, out);
            } else {
                rgb(out, d->map[i].colour);
            }
            fputc(']', out);
        }
        fputs(" }\n", out);
    }
    if (d->turbulence.x != 0 || d->turbulence.y != 0 || d->turbulence.z != 0) {
        fprintf(out, "%s  turbulence ", pad);
        vec(out, d->turbulence);
        fprintf(out, " octaves %d omega %.17g lambda %.17g\n", d->octaves, d->omega, d->lambda);
    }
    if (d->pattern != DENSITY_CONSTANT) {
        fprintf(out, "%s  ", pad);
        matrix(out, &d->xform.fwd);
        fputc('\n', out);
    }
}

static int media(FILE *out, const Media *m, const ExportOptions *opt, const char *pad, FILE *warn)
{
    int dropped = 0;
    if (m->fog_look) { /* a fog, as the fog it came from */
        const FogLook *fl = m->fog_look;
        bool ground = m->n_density == 1 && m->density[0].pattern == DENSITY_GROUND_FOG;
        fprintf(out, "%sfog {\n%s  fog_type %d distance %.17g", pad, pad, ground ? 2 : 1,
                fl->distance);
        if (ground) {
            const Density *d = &m->density[0];
            fprintf(out, " fog_offset %.17g fog_alt %.17g up ", d->fog_offset, d->fog_alt);
            vec(out, d->gradient);
        }
        fprintf(out, "\n%s  color ", pad);
        colour(out, fl->colour);
        if (fl->turbulence.x != 0 || fl->turbulence.y != 0 || fl->turbulence.z != 0) {
            fprintf(out, "\n%s  turbulence ", pad);
            vec(out, fl->turbulence);
            fprintf(out, " turb_depth %.17g octaves %d omega %.17g lambda %.17g", fl->turb_depth,
                    fl->octaves, fl->omega, fl->lambda);
        }
        fprintf(out, "\n%s}\n", pad);
        return 0;
    }
    fprintf(out, "%smedia {\n%s  absorption ", pad, pad);
    rgb(out, m->absorption);
    fprintf(out, "\n%s  emission ", pad);
    rgb(out, m->emission);
    fprintf(out, "\n%s  scattering { %d, ", pad, (int)m->phase);
    rgb(out, m->scattering);
    if (m->phase == PHASE_HENYEY_GREENSTEIN)
        fprintf(out, " eccentricity %.17g", m->eccentricity);
    fprintf(out, " extinction %.17g }\n", m->extinction);
    /* POV-Ray's converged answer: deterministic midpoint sampling of many intervals */
    /* a varying density costs POV-Ray a lookup per sample: half the intervals, half the
     * samples there, still within its quadrature error of 1e-3 on smooth densities */
    bool varies = false;
    for (int i = 0; i < m->n_density; i++)
        varies = varies || m->density[i].pattern != DENSITY_CONSTANT;
    int intervals = varies ? (opt->intervals + 1) / 2 : opt->intervals;
    int samples = varies ? (opt->samples + 1) / 2 : opt->samples;
    fprintf(out, "%s  method 2 jitter 0 intervals %d samples %d, %d\n", pad, intervals, samples,
            samples);
    char inner[80];
    snprintf(inner, sizeof inner, "%s  ", pad);
    for (int i = 0; i < m->n_density; i++) {
        if (m->density[i].pattern == DENSITY_DF3 && warn) {
            fputs("nullray: warning: --to-pov: a df3 density_file is written as zero density "
                  "(its file name is not kept)\n",
                  warn);
            dropped++;
        }
        if (m->density[i].pattern == DENSITY_VDB && warn) {
            fputs("nullray: warning: --to-pov: a VDB density (nullray's) is written as zero "
                  "density: POV-Ray cannot read it\n",
                  warn);
            dropped++;
        }
        density(out, &m->density[i], inner);
    }
    fprintf(out, "%s}\n", pad);
    return dropped;
}

static const char *const splines[] = {"linear_spline", "quadratic_spline", "cubic_spline",
                                      "bezier_spline"};

/* A prism's, lathe's or sor's 2-D points, four a line, and "open" where it is. */
static void points_2d(FILE *out, const double *pt, int n, bool open)
{
    for (int i = 0; i < n; i++)
        fprintf(out, "%s<%.17g, %.17g>", i % 4 ? ", " : ",\n  ", pt[2 * i], pt[2 * i + 1]);
    fprintf(out, "%s\n", open ? " open" : "");
}

static const char *const wave_names[] = {"ramp_wave",    "sine_wave",  "triangle_wave",
                                         "scallop_wave", "cubic_wave", "poly_wave"};

/* warp { ... } as POV-Ray reads it. */
static void warp(FILE *out, const Warp *w)
{
    static const char *const mapping[] = {[WARP_CYLINDRICAL] = "cylindrical",
                                          [WARP_SPHERICAL] = "spherical",
                                          [WARP_TOROIDAL] = "toroidal"};
    fputs(" warp { ", out);
    switch (w->kind) {
    case WARP_TURBULENCE:
        fputs("turbulence ", out), vec(out, w->turbulence);
        fprintf(out, " octaves %d omega %.17g lambda %.17g", w->octaves, w->omega, w->lambda);
        break;
    case WARP_REPEAT:
        fputs("repeat ", out);
        vec(out, v3(w->axis == 0 ? w->width : 0, w->axis == 1 ? w->width : 0,
                    w->axis == 2 ? w->width : 0));
        fputs(" offset ", out), vec(out, w->offset);
        fputs(" flip ", out);
        vec(out, v3(w->flip.x < 0, w->flip.y < 0, w->flip.z < 0));
        break;
    case WARP_PLANAR:
        fputs("planar ", out), vec(out, w->orientation);
        fprintf(out, ", %.17g", w->plane_offset);
        break;
    case WARP_CYLINDRICAL:
    case WARP_SPHERICAL:
    case WARP_TOROIDAL:
        fprintf(out, "%s orientation ", mapping[w->kind]), vec(out, w->orientation);
        fprintf(out, " dist_exp %.17g", w->dist_exp);
        if (w->kind == WARP_TOROIDAL)
            fprintf(out, " major_radius %.17g", w->major_radius);
        break;
    }
    fputs(" }", out);
}

/* A pattern with its arguments and modifiers, the transforms between its warps included;
 * a list pattern's entries (list, if any) right after its name, where POV-Ray wants them. */
static void pattern(FILE *out, const Pattern *pat, const Colour *list, const char *name)
{
    /* a function's declarations (pigment functions it calls) come before its word */
    char *function_body = pat->kind == PAT_FUNCTION ? decompile(out, pat->function) : NULL;
    fputs(name ? name : pattern_name(pat->kind), out);
    if (pat->kind == PAT_OBJECT) { /* its entries go inside: close_entries ends it */
        fputs(" {\n", out);
        const ExportOptions shape_only = {0};
        object(out, pat->host_ctx, &shape_only, 1, stderr);
    }
    for (int i = 0; list && i < (pat->kind == PAT_HEXAGON ? 3 : 2); i++) {
        fputs(i ? ", " : " ", out);
        colour(out, list[i]);
    }
    if (list && pat->kind == PAT_OBJECT)
        fputs(" }", out);
    switch (pat->kind) {
    case PAT_GRADIENT:
        fputc(' ', out), vec(out, pat->vector);
        break;
    case PAT_SPIRAL1:
    case PAT_SPIRAL2:
        fprintf(out, " %.17g", pat->a);
        break;
    case PAT_MANDEL:
    case PAT_JULIA:
    case PAT_MAGNET: {
        const Fractal *f = &pat->fractal;
        if (pat->kind == PAT_MAGNET)
            fprintf(out, " %d %s", f->magnet, f->julia ? "julia" : "mandel");
        if (pat->kind == PAT_JULIA || (pat->kind == PAT_MAGNET && f->julia))
            fprintf(out, " <%.17g, %.17g>,", f->cr, f->ci);
        fprintf(out, " %d", f->iterations);
        if (pat->kind != PAT_MAGNET)
            fprintf(out, " exponent %d", f->exponent);
        fprintf(out, " interior %d, %.17g exterior %d, %.17g", f->interior_type, f->ifactor,
                f->exterior_type, f->efactor);
    } break;
    case PAT_FUNCTION:
        fprintf(out, " { %s }", function_body ? function_body : "0");
        break;
    case PAT_BRICK:
        fputs(" brick_size ", out), vec(out, pat->vector);
        fprintf(out, " mortar %.17g", pat->a);
        break;
    case PAT_QUILTED:
        fprintf(out, " control0 %.17g control1 %.17g", pat->a, pat->b);
        break;
    case PAT_CRACKLE:
        fprintf(out, " metric %.17g offset %.17g form ", pat->a, pat->b);
        vec(out, pat->form);
        if (pat->solid)
            fputs(" solid", out);
        break;
    case PAT_AGATE:
        fprintf(out, " agate_turb %.17g", pat->a);
        break;
    case PAT_PIGMENT_PATTERN:
        fputs(" { ", out);
        pigment_body(out, pat->host_ctx, 1);
        fputs(" }", out);
        break;
    case PAT_SLOPE: { /* the weights as the vectors' lengths, which POV-Ray normalises */
        const Slope *sl = &pat->slope;
        fputs(sl->point_at ? " { point_at " : " { ", out);
        vec(out, sl->point_at ? sl->direction : v3_scale(sl->direction, sl->weight));
        fprintf(out, ", %.17g, %.17g", sl->lo, sl->lo + sl->range);
        if (!sl->point_at && sl->weight < 1) {
            fputs(" altitude ", out);
            vec(out, v3_scale(sl->altitude, 1 - sl->weight));
            fprintf(out, ", %.17g, %.17g", sl->alt_lo, sl->alt_lo + sl->alt_range);
        }
        fputs(" }", out);
    } break;
    default:
        break;
    }
    if (!pattern_is_list(pat->kind)) {
        fprintf(out, " frequency %.17g phase %.17g", pat->frequency, pat->phase);
        if (pat->wave_given) {
            fprintf(out, " %s", wave_names[pat->wave]);
            if (pat->wave == WAVE_POLY)
                fprintf(out, " %.17g", pat->wave_exponent);
        }
    }
    if (pat->turbulence.x != 0 || pat->turbulence.y != 0 || pat->turbulence.z != 0) {
        fputs(" turbulence ", out), vec(out, pat->turbulence);
        fprintf(out, " octaves %d omega %.17g lambda %.17g", pat->octaves, pat->omega, pat->lambda);
    }
    for (int i = 0; i < pat->n_warps; i++) {
        const Warp *w = &pat->warps[i];
        Affine fwd;
        if (affine_inverse(&w->before, &fwd)) {
            fputc(' ', out);
            matrix(out, &fwd);
        }
        warp(out, w);
    }
    free(function_body);
}

/* The end of a list pattern's entries written after pattern() without colours: the object
 * pattern holds them inside its braces. */
static void close_entries(FILE *out, const Pattern *pat)
{
    if (pat->kind == PAT_OBJECT)
        fputs(" }", out);
}

/* A pigment's body as POV-Ray reads it (inside `pigment { }` or a pigment_map entry). */
/* image_map { ... } or bump_map { ... } as POV-Ray reads them. */
static void picture_map(FILE *out, const char *block, const ImageMap *im)
{
    fprintf(out, "%s { \"", block);
    for (const char *c = im->path; *c; c++) /* POV-Ray strings take \\ and \" escaped */
        fprintf(out, *c == '"' || *c == '\\' ? "\\%c" : "%c", *c);
    fputc('"', out);
    bool bump = block[0] == 'b';
    if (!bump && im->gamma_used < 0)
        fputs(" gamma srgb", out);
    else if (!bump && im->gamma_used > 0)
        fprintf(out, " gamma %.17g", im->gamma_used);
    fprintf(out, " map_type %d", im->map_type);
    if (im->interpolate)
        fprintf(out, " interpolate %d", im->interpolate);
    if (im->once)
        fputs(" once", out);
    if (!bump && im->filter_all != 0) /* 0 written would clear a palette's tRNS */
        fprintf(out, " filter all %.17g", im->filter_all);
    if (!bump && im->transmit_all != 0)
        fprintf(out, " transmit all %.17g", im->transmit_all);
    for (int i = 0; !bump && i < im->n_index_amounts; i++)
        fprintf(out, " %s %d, %.17g", im->index_amounts[i].transmit ? "transmit" : "filter",
                im->index_amounts[i].index, im->index_amounts[i].amount);
    fputs(" }", out);
}

static void pigment_body(FILE *out, const Pigment *pig, int depth)
{
    if (pig->uv)
        fputs("uv_mapping ", out);
    switch (pig->kind) {
    case PIGMENT_SOLID:
        colour(out, pig->colour[0]);
        break;
    case PIGMENT_LIST:
        pattern(out, &pig->pattern, pig->colour, NULL);
        break;
    case PIGMENT_MAP: {
        pattern(out, &pig->pattern, NULL, NULL);
        int n = pig->n_map;
        const ColourEntry *m = n > 0 ? pig->map : pigment_default_map(pig->pattern.kind, &n);
        fputs(" color_map {", out);
        for (int i = 0; i < n; i++) {
            fprintf(out, " [%.17g ", m[i].value);
            colour(out, m[i].colour);
            fputc(']', out);
        }
        fputs(" }", out);
    } break;
    case PIGMENT_IMAGE:
        picture_map(out, "image_map", pig->image);
        break;
    case PIGMENT_PIGMENT_MAP:
    case PIGMENT_AVERAGE:
        if (pig->kind == PIGMENT_PIGMENT_MAP && pattern_is_list(pig->pattern.kind)) {
            pattern(out, &pig->pattern, NULL, NULL); /* its entries as a list */
            for (int i = 0; i < pig->n_pigments && depth < 16; i++) {
                fputs(i ? ", pigment { " : " pigment { ", out);
                pigment_body(out, &pig->pigments[i], depth + 1);
                fputs(" }", out);
            }
            close_entries(out, &pig->pattern);
            break;
        }
        if (pig->kind == PIGMENT_AVERAGE)
            fputs("average", out);
        else
            pattern(out, &pig->pattern, NULL, NULL);
        fputs(" pigment_map {", out);
        for (int i = 0; i < pig->n_pigments && depth < 16; i++) {
            fprintf(out, " [%.17g ", pig->values[i]);
            pigment_body(out, &pig->pigments[i], depth + 1);
            fputc(']', out);
        }
        fputs(" }", out);
        break;
    }
    if (pig->kind != PIGMENT_SOLID) {
        fputc(' ', out);
        matrix(out, &pig->xform.fwd);
    }
}

/* A finish as POV-Ray reads it. With nullray's physical lights (povray-media-facts 13.1)
 * POV-Ray's surfaces are lit 4 times dimmer than its media, and its ambient stands where
 * nullray computes indirect light: then the diffuse is written 4 times and ambient 0, so that
 * POV-Ray's direct light equals nullray's. */
static void finish(FILE *out, const Finish *f, bool physical)
{
    fputs("finish { ambient ", out);
    rgb(out, physical ? (Rgb){0, 0, 0} : f->ambient);
    fprintf(out, " diffuse %.17g", physical ? 4 * f->diffuse : f->diffuse);
    if (f->diffuse_back != 0)
        fprintf(out, ", %.17g", physical ? 4 * f->diffuse_back : f->diffuse_back);
    fputs(" emission ", out);
    rgb(out, f->emission);
    fprintf(out, " brilliance %.17g", f->brilliance);
    if (f->phong != 0)
        fprintf(out, " phong %.17g phong_size %.17g", physical ? 4 * f->phong : f->phong,
                f->phong_size);
    if (f->specular != 0)
        fprintf(out, " specular %.17g roughness %.17g", physical ? 4 * f->specular : f->specular,
                f->roughness);
    if (f->metallic != 0)
        fprintf(out, " metallic %.17g", f->metallic);
    const Reflection *r = &f->reflection;
    if (r->min.r != 0 || r->min.g != 0 || r->min.b != 0 || r->max.r != 0 || r->max.g != 0 ||
        r->max.b != 0) {
        fputs(" reflection { ", out);
        rgb(out, r->min);
        fputs(", ", out);
        rgb(out, r->max);
        fprintf(out, " fresnel %d falloff %.17g exponent %.17g metallic %.17g }", r->fresnel,
                r->falloff, r->exponent, r->metallic);
    }
    if (f->conserve_energy)
        fputs(" conserve_energy", out);
    if (f->crand != 0)
        fprintf(out, " crand %.17g", f->crand);
    if (f->refraction != 1)
        fprintf(out, " refraction %.17g", f->refraction);
    fputs(" }", out);
}

/* A normal's body: its bump_map, or its pattern (with its normal_map), amount, transforms. */
static void normal_body(FILE *out, const Normal *nm, int depth)
{
    if (nm->bump_image) {
        picture_map(out, "bump_map", nm->bump_image);
        fprintf(out, " bump_size %.17g ", nm->amount);
    } else if (nm->pattern.kind != PAT_NONE || nm->map_average) {
        if (nm->map_average)
            fputs("average", out);
        else
            pattern(out, &nm->pattern, NULL, nm->bumps ? "bumps" : NULL);
        fprintf(out, " bump_size %.17g accuracy %.17g ", nm->amount, nm->accuracy);
        if (nm->n_map > 0 && depth < 16) {
            fputs("normal_map {", out);
            for (int i = 0; i < nm->n_map; i++) {
                fprintf(out, " [%.17g ", nm->map_values[i]);
                normal_body(out, &nm->map[i], depth + 1);
                fputc(']', out);
            }
            fputs(" } ", out);
        }
    }
    matrix(out, &nm->xform.fwd);
}

static void texture_body(FILE *out, const Texture *t, bool physical, const char *pad, int depth);

/* texture { ... } with its layers under it first (POV-Ray's order), each moved by outer
 * (NULL: none), the transforms the layering had after it. */
static void texture(FILE *out, const Texture *t, const Affine *outer, bool physical,
                    const char *pad, int depth)
{
    if (t->below && depth < 16) {
        Affine below = outer ? affine_mul(outer, &t->below_xform.fwd) : t->below_xform.fwd;
        texture(out, t->below, &below, physical, pad, depth + 1);
    }
    fprintf(out, "%stexture {\n", pad);
    texture_body(out, t, physical, pad, depth);
    if (outer) { /* after the body: POV-Ray moves the pigment and the normal by it */
        fprintf(out, "%s  ", pad);
        matrix(out, outer);
        fputc('\n', out);
    }
    fprintf(out, "%s}\n", pad);
}

/* A texture's body: pigment, normal and finish, or a pattern and its textures, the map's
 * transforms after them (POV-Ray's map entries are evaluated in the pattern's space). */
static void texture_body(FILE *out, const Texture *t, bool physical, const char *pad, int depth)
{
    char inner[80];
    snprintf(inner, sizeof inner, "%s  ", pad);
    const TextureMap *m = t->map;
    if (m && depth < 16) {
        fputs(inner, out);
        if (m->average)
            fputs("average", out);
        else
            pattern(out, &m->pattern, NULL, NULL);
        fputc('\n', out);
        if (!m->list)
            fprintf(out, "%stexture_map {\n", inner);
        for (int i = 0; i < m->n; i++) {
            if (m->list) {
                fprintf(out, "%stexture {\n", inner);
            } else {
                fprintf(out, "%s  [%.17g\n", inner, m->values[i]);
            }
            char deeper[96];
            snprintf(deeper, sizeof deeper, "%s%s", inner, m->list ? "" : "  ");
            texture_body(out, &m->textures[i], physical, deeper, depth + 1);
            fprintf(out, "%s%s\n", inner, m->list ? "}" : "  ]");
        }
        if (!m->list)
            fprintf(out, "%s}\n", inner);
        else
            close_entries(out, &m->pattern);
        fputs(inner, out);
        matrix(out, &t->map_xform.fwd);
        fputc('\n', out);
        return;
    }
    fprintf(out, "%spigment { ", inner);
    pigment_body(out, &t->pigment, 0);
    fprintf(out, " }\n%s", inner);
    const Normal *nm = &t->normal;
    if (nm->bump_image || nm->n_map > 0 || nm->pattern.kind != PAT_NONE) {
        fputs("normal { ", out);
        normal_body(out, nm, 0);
        fprintf(out, " }\n%s", inner);
    }
    finish(out, &t->finish, physical);
    fputc('\n', out);
}

/* Any mesh as POV-Ray's mesh2, its triangles' textures in its own space as given. A flat
 * triangle among smooth ones takes three equal normal indices (POV-Ray's sign of a flat one). */
static void mesh2(FILE *out, const Mesh *m, bool physical, const char *pad)
{
    fprintf(out, "%smesh2 {\n%s  vertex_vectors { %d", pad, pad, m->n_vertices);
    for (int i = 0; i < m->n_vertices; i++) {
        fputs(i % 4 ? ", " : ",\n    ", out);
        vec(out, m->vertices[i]);
    }
    fprintf(out, " }\n");
    if (m->tri_normals) {
        fprintf(out, "%s  normal_vectors { %d", pad, m->n_normals);
        for (int i = 0; i < m->n_normals; i++) {
            fputs(i % 4 ? ", " : ",\n    ", out);
            vec(out, m->normals[i]);
        }
        fprintf(out, " }\n");
    }
    if (m->tri_uvs) {
        fprintf(out, "%s  uv_vectors { %d", pad, m->n_uvs);
        for (int i = 0; i < m->n_uvs; i++)
            fprintf(out, "%s<%.17g, %.17g>", i % 4 ? ", " : ",\n    ", m->uvs[2 * i],
                    m->uvs[2 * i + 1]);
        fprintf(out, " }\n");
    }
    if (m->tri_texture) {
        char inner[80];
        snprintf(inner, sizeof inner, "%s    ", pad);
        fprintf(out, "%s  texture_list { %d,\n", pad, m->n_textures);
        for (int i = 0; i < m->n_textures; i++)
            texture(out, &m->textures[i], NULL, physical, inner, 0);
        fprintf(out, "%s  }\n", pad);
    }
    fprintf(out, "%s  face_indices { %d", pad, m->n_triangles);
    for (int i = 0; i < m->n_triangles; i++) {
        const int *t = &m->tri[3 * i];
        fprintf(out, "%s<%d, %d, %d>", i % 4 ? ", " : ",\n    ", t[0], t[1], t[2]);
        if (m->tri_texture && m->tri_texture[i] >= 0)
            fprintf(out, ", %d", m->tri_texture[i]);
    }
    fprintf(out, " }\n");
    if (m->tri_uvs) {
        fprintf(out, "%s  uv_indices { %d", pad, m->n_triangles);
        for (int i = 0; i < m->n_triangles; i++) {
            const int *t = &m->tri_uvs[3 * i];
            fprintf(out, "%s<%d, %d, %d>", i % 4 ? ", " : ",\n    ", t[0], t[1], t[2]);
        }
        fprintf(out, " }\n");
    }
    if (m->tri_normals) {
        fprintf(out, "%s  normal_indices { %d", pad, m->n_triangles);
        for (int i = 0; i < m->n_triangles; i++) {
            const int *t = &m->tri_normals[3 * i];
            int a = t[0] >= 0 ? t[0] : 0;
            fprintf(out, "%s<%d, %d, %d>", i % 4 ? ", " : ",\n    ", a, t[0] >= 0 ? t[1] : a,
                    t[0] >= 0 ? t[2] : a);
        }
        fprintf(out, " }\n");
    }
    if (m->has_inside) {
        fprintf(out, "%s  inside_vector ", pad);
        vec(out, m->inside_vector);
        fputc('\n', out);
    }
}

static int object(FILE *out, const Object *o, const ExportOptions *opt, int depth, FILE *warn)
{
    char pad[64];
    snprintf(pad, sizeof pad, "%*s", 2 * depth, "");
    int dropped = 0;
    switch (o->kind) {
    case OBJECT_SPHERE:
        fprintf(out, "%ssphere { ", pad);
        vec(out, o->shape.sphere.center);
        fprintf(out, ", %.17g\n", o->shape.sphere.radius);
        break;
    case OBJECT_BOX:
        fprintf(out, "%sbox { ", pad);
        vec(out, o->shape.box.lo);
        fputs(", ", out);
        vec(out, o->shape.box.hi);
        fputc('\n', out);
        break;
    case OBJECT_PLANE:
        fprintf(out, "%splane { ", pad);
        vec(out, o->shape.plane.normal);
        fprintf(out, ", %.17g\n", o->shape.plane.offset);
        break;
    case OBJECT_CYLINDER:
        fprintf(out, "%scylinder { ", pad);
        vec(out, o->shape.cylinder.base);
        fputs(", ", out);
        vec(out, o->shape.cylinder.cap);
        fprintf(out, ", %.17g%s\n", o->shape.cylinder.radius,
                o->shape.cylinder.open ? " open" : "");
        break;
    case OBJECT_CONE:
        fprintf(out, "%scone { ", pad);
        vec(out, o->shape.cone.base);
        fprintf(out, ", %.17g, ", o->shape.cone.base_radius);
        vec(out, o->shape.cone.cap);
        fprintf(out, ", %.17g%s\n", o->shape.cone.cap_radius, o->shape.cone.open ? " open" : "");
        break;
    case OBJECT_TRIANGLE:
        fprintf(out, "%s%s { ", pad, o->shape.triangle.smooth ? "smooth_triangle" : "triangle");
        for (int i = 0; i < 3; i++) {
            if (i)
                fputs(", ", out);
            vec(out, o->shape.triangle.v[i]);
            if (o->shape.triangle.smooth) {
                fputs(", ", out);
                vec(out, o->shape.triangle.n[i]);
            }
        }
        fputc('\n', out);
        break;
    case OBJECT_DISC:
        fprintf(out, "%sdisc { ", pad);
        vec(out, o->shape.disc.center);
        fputs(", ", out);
        vec(out, o->shape.disc.normal);
        fprintf(out, ", %.17g, %.17g\n", o->shape.disc.radius, o->shape.disc.hole);
        break;
    case OBJECT_PARAMETRIC:
        fprintf(out, "%sparametric {\n", pad);
        for (int k = 0; k < 3; k++) {
            char *body = decompile(out, o->shape.param.f[k]);
            fprintf(out, "%s  function { %s }\n", pad, body ? body : "0");
            free(body);
        }
        fprintf(out, "%s  <%.17g, %.17g>, <%.17g, %.17g>\n%s  contained_by { box { ", pad,
                o->shape.param.u0, o->shape.param.v0, o->shape.param.u1, o->shape.param.v1, pad);
        vec(out, o->shape.param.lo);
        fputs(", ", out);
        vec(out, o->shape.param.hi);
        fprintf(out, " } }\n%s  max_gradient %.17g accuracy %.17g\n", pad,
                o->shape.param.max_gradient, o->shape.param.accuracy);
        break;
    case OBJECT_OVUS:
        fprintf(out, "%sovus { %.17g, %.17g\n", pad, o->shape.ovus.bottom, o->shape.ovus.top);
        break;
    case OBJECT_TORUS:
        fprintf(out, "%storus { %.17g, %.17g\n", pad, o->shape.torus.major, o->shape.torus.minor);
        break;
    case OBJECT_QUADRIC: {
        const double *c = o->shape.poly.coef; /* poly order back to A..J */
        fprintf(out, "%squadric { <%.17g, %.17g, %.17g>, <%.17g, %.17g, %.17g>,\n", pad, c[0], c[4],
                c[7], c[1], c[2], c[5]);
        fprintf(out, "%s  <%.17g, %.17g, %.17g>, %.17g\n", pad, c[3], c[6], c[8], c[9]);
    } break;
    case OBJECT_POLY: {
        int terms = shape_poly_terms(o->shape.poly.order);
        fprintf(out, "%spoly { %d, <", pad, o->shape.poly.order);
        for (int i = 0; i < terms; i++)
            fprintf(out, "%s%.17g", i ? ", " : "", o->shape.poly.coef[i]);
        fprintf(out, ">%s\n", o->shape.poly.sturm ? " sturm" : "");
    } break;
    case OBJECT_POLYGON:
        fprintf(out, "%spolygon { %d", pad, o->shape.polygon.n);
        for (int i = 0; i < o->shape.polygon.n; i++) {
            fputs(i % 4 ? ", " : ",\n  ", out);
            vec(out, o->shape.polygon.v[i]);
        }
        fputc('\n', out);
        break;
    case OBJECT_ISOSURFACE:
        if (o->shape.iso.written == WRITTEN_SUPERELLIPSOID) {
            fprintf(out, "%ssuperellipsoid { <%.17g, %.17g>\n", pad, o->shape.iso.e,
                    o->shape.iso.n);
            break;
        }
        if (o->shape.iso.written == WRITTEN_BLOB) {
            fprintf(out, "%sblob { threshold %.17g\n", pad, -o->shape.iso.threshold);
            for (int i = 0; i < o->shape.iso.n_components; i++) {
                const BlobComponent *c = &o->shape.iso.components[i];
                fprintf(out, "%s  %s { ", pad, c->cylinder ? "cylinder" : "sphere");
                vec(out, c->a);
                if (c->cylinder) {
                    fputs(", ", out);
                    vec(out, c->b);
                }
                fprintf(out, ", %.17g, %.17g ", c->radius, c->strength);
                matrix(out, &c->xform.fwd);
                fputs(" }\n", out);
            }
            break;
        }
        {
            char *body = decompile(out, o->shape.iso.function);
            fprintf(out, "%sisosurface { function { %s }\n%s  contained_by { ", pad,
                    body ? body : "0", pad);
            free(body);
            if (o->shape.iso.sphere) {
                fputs("sphere { ", out);
                vec(out, o->shape.iso.center);
                fprintf(out, ", %.17g } }\n", o->shape.iso.radius);
            } else {
                fputs("box { ", out);
                vec(out, o->shape.iso.lo);
                fputs(", ", out);
                vec(out, o->shape.iso.hi);
                fputs(" } }\n", out);
            }
            fprintf(out, "%s  threshold %.17g accuracy %.17g max_gradient %.17g", pad,
                    o->shape.iso.threshold, o->shape.iso.accuracy, o->shape.iso.max_gradient);
            if (o->shape.iso.max_trace > 0)
                fprintf(out, " max_trace %d", o->shape.iso.max_trace);
            else
                fputs(" all_intersections", out);
            fprintf(out, "%s\n", o->shape.iso.open ? " open" : "");
        }
        break;
    case OBJECT_HEIGHT_FIELD:
        if (o->shape.hf.source) {
            const char *dot = strrchr(o->shape.hf.source, '.');
            fprintf(out, "%sheight_field { %s \"%s\"", pad,
                    dot && !strcmp(dot, ".pgm")   ? "pgm"
                    : dot && !strcmp(dot, ".ppm") ? "ppm"
                                                  : "png",
                    o->shape.hf.source);
        } else if (o->shape.hf.function) {
            char *body = decompile(out, o->shape.hf.function);
            fprintf(out, "%sheight_field { function %d, %d { %s }", pad, o->shape.hf.w,
                    o->shape.hf.h, body ? body : "0");
            free(body);
        } else { /* a pigment function's is not kept: a flat field the same size */
            if (warn)
                fputs("nullray: warning: --to-pov: a height field made by a pigment function is "
                      "written flat (its pigment is not kept)\n",
                      warn);
            dropped++;
            fprintf(out, "%sheight_field { function %d, %d { 0 }", pad, o->shape.hf.w,
                    o->shape.hf.h);
        }
        fprintf(out, "%s water_level %.17g\n", o->shape.hf.normal ? " smooth" : "",
                o->shape.hf.water / 65536.0);
        break;
    case OBJECT_LATHE:
    case OBJECT_SOR: {
        fprintf(out, "%s%s { %s%s%d", pad, o->kind == OBJECT_LATHE ? "lathe" : "sor",
                o->kind == OBJECT_LATHE ? splines[o->shape.revolve.spline] : "",
                o->kind == OBJECT_LATHE ? " " : "", o->shape.revolve.n_points);
        points_2d(out, o->shape.revolve.points, o->shape.revolve.n_points, o->shape.revolve.open);
    } break;
    case OBJECT_TEXT:
        fprintf(out, "%stext { ttf \"%s\" \"%s\" %.17g, ", pad, o->shape.sweep.font,
                o->shape.sweep.string, o->shape.sweep.h2);
        vec(out, o->shape.sweep.offset);
        fputc('\n', out);
        break;
    case OBJECT_PRISM: {
        fprintf(out, "%sprism { %s %s %.17g, %.17g, %d", pad,
                o->shape.sweep.conic ? "conic_sweep" : "linear_sweep",
                splines[o->shape.sweep.spline], o->shape.sweep.h1, o->shape.sweep.h2,
                o->shape.sweep.n_points);
        points_2d(out, o->shape.sweep.points, o->shape.sweep.n_points, o->shape.sweep.open);
    } break;
    case OBJECT_MESH:
        mesh2(out, o->shape.mesh, opt->physical, pad);
        break;
    case OBJECT_UNION:
    case OBJECT_MERGE:
    case OBJECT_INTERSECTION:
    case OBJECT_DIFFERENCE:
        /* members carry their whole transforms and textures */
        fprintf(out, "%s%s {\n", pad, object_kind_name(o->kind));
        for (int i = 0; i < o->n_children; i++)
            dropped += object(out, &o->children[i], opt, depth + 1, warn);
        break;
    }
    if (!object_is_csg(o->kind)) {
        fprintf(out, "%s  ", pad);
        Affine placed = o->xform.fwd;
        if (o->kind == OBJECT_TEXT) { /* the scene's transforms, without the y-z swap */
            Affine swap = affine_identity();
            swap.m[1][1] = swap.m[2][2] = 0;
            swap.m[1][2] = swap.m[2][1] = 1;
            placed = affine_mul(&o->xform.fwd, &swap);
        }
        matrix(out, &placed);
        fputc('\n', out);
        if (o->has_texture) {
            char inner[80];
            snprintf(inner, sizeof inner, "%s  ", pad);
            texture(out, o->texture, NULL, opt->physical, inner, 0);
        }
    }
    if (o->has_interior) {
        const Interior *in = &o->interior;
        fprintf(out, "%s  interior {\n%s    ior %.17g\n", pad, pad, in->ior);
        if (in->fade_distance != 0 || in->fade_power != 0) {
            fprintf(out, "%s    fade_distance %.17g fade_power %.17g fade_color ", pad,
                    in->fade_distance, in->fade_power);
            rgb(out, in->fade_colour);
            fputc('\n', out);
        }
        if (in->caustics != 0)
            fprintf(out, "%s    caustics %.17g\n", pad, in->caustics);
        if (in->dispersion != 1)
            fprintf(out, "%s    dispersion %.17g\n", pad, in->dispersion);
        char inner[80];
        snprintf(inner, sizeof inner, "%s    ", pad);
        for (int i = 0; i < o->interior.n_media; i++)
            dropped += media(out, &o->interior.media[i], opt, inner, warn);
        fprintf(out, "%s  }\n", pad);
    }
    if (o->hollow_set || o->hollow)
        fprintf(out, "%s  hollow %s\n", pad, o->hollow ? "on" : "off");
    if (o->no_shadow)
        fprintf(out, "%s  no_shadow\n", pad);
    if (o->no_image)
        fprintf(out, "%s  no_image\n", pad);
    if (o->no_reflection)
        fprintf(out, "%s  no_reflection\n", pad);
    if (o->double_illuminate)
        fprintf(out, "%s  double_illuminate\n", pad);
    if (o->inverse)
        fprintf(out, "%s  inverse\n", pad);
    if (o->n_clip > 0) { /* after the matrix: the clip objects have their own, whole */
        fprintf(out, "%s  clipped_by {\n", pad);
        for (int i = 0; i < o->n_clip; i++)
            dropped += object(out, &o->clip[i], opt, depth + 2, warn);
        fprintf(out, "%s  }\n", pad);
    }
    fprintf(out, "%s}\n", pad);
    return dropped;
}

static bool holds_media(const Object *o, int depth)
{
    if (o->has_interior && o->interior.n_media > 0)
        return true;
    for (int i = 0; i < o->n_children && depth < 64; i++)
        if (holds_media(&o->children[i], depth + 1))
            return true;
    return false;
}

static void light(FILE *out, const Light *l, bool fog_only)
{
    fputs("light_source {\n  ", out);
    vec(out, l->position);
    fputs(", ", out);
    rgb(out, l->colour);
    fputc('\n', out);
    if (l->kind == LIGHT_SPOT)
        fprintf(out, "  spotlight radius %.17g falloff %.17g tightness %.17g\n", l->radius,
                l->falloff, l->tightness);
    else if (l->kind == LIGHT_CYLINDER)
        fprintf(out, "  cylinder radius %.17g falloff %.17g tightness %.17g\n", l->radius,
                l->falloff, l->tightness);
    if (l->parallel)
        fputs("  parallel\n", out);
    if (l->kind != LIGHT_POINT || l->parallel) {
        fputs("  point_at ", out);
        vec(out, l->point_at);
        fputc('\n', out);
    }
    if (l->fade_distance > 0 && l->fade_power > 0)
        fprintf(out, "  fade_distance %.17g fade_power %.17g\n", l->fade_distance, l->fade_power);
    /* nullray attenuates shadow rays in every medium, in fog only with media_attenuation (as
     * POV-Ray does): POV-Ray's one flag says so but where fog and media meet */
    fprintf(out, "  media_interaction %s media_attenuation %s%s\n",
            l->media_interaction ? "on" : "off", l->media_attenuation || !fog_only ? "on" : "off",
            l->shadowless ? " shadowless" : "");
    if (l->area) {
        fputs("  area_light ", out);
        vec(out, l->area1);
        fputs(", ", out);
        vec(out, l->area2);
        fprintf(out, ", %d, %d adaptive %d%s%s%s%s\n", l->n1, l->n2, l->adaptive,
                l->jitter ? " jitter" : "", l->circular ? " circular" : "",
                l->orient ? " orient" : "", l->area_illumination ? " area_illumination on" : "");
    }
    fputs("}\n", out);
}

static bool program_uses_noise(const Program *p)
{
    for (int i = 0; i < p->n_ops; i++)
        if (p->ops[i].code == OP_CALL && p->ops[i].arg == BUILTIN_F_NOISE3D)
            return true;
    return false;
}

static bool media_use_noise(const Media *m, int n)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m[i].n_density; j++)
            if (m[i].density[j].pattern == DENSITY_FUNCTION &&
                program_uses_noise(m[i].density[j].function))
                return true;
    return false;
}

static bool object_uses_noise(const Object *o)
{
    if (o->has_interior && media_use_noise(o->interior.media, o->interior.n_media))
        return true;
    if (o->kind == OBJECT_ISOSURFACE && program_uses_noise(o->shape.iso.function))
        return true;
    for (int i = 0; i < o->n_children; i++)
        if (object_uses_noise(&o->children[i]))
            return true;
    return false;
}

int export_pov(const Scene *s, const ExportOptions *opt, FILE *out, FILE *warn)
{
    int dropped = 0;
    fprintf(out,
            "// Written by nullray --to-pov for POV-Ray 3.7. Render with:\n"
            "//   povray +I<this file> +O<out>.exr +FE +W%d +H%d -A -D -V\n"
            "#version %.17g;\n"
            "global_settings { ",
            opt->width, opt->height, s->version < 3.7 ? s->version : 3.7);
    if (s->assumed_gamma > 0) /* 0: gamma handling off, which writing none keeps */
        fprintf(out, "assumed_gamma %.17g ", s->assumed_gamma);
    fprintf(out, "max_trace_level %d ambient_light ", s->max_trace_level);
    rgb(out, s->ambient_light);
    fputs(" }\n", out);
    bool noise = media_use_noise(s->atmosphere, s->n_atmosphere);
    for (int i = 0; i < s->n_objects && !noise; i++)
        noise = object_uses_noise(&s->objects[i]);
    if (noise) /* POV-Ray declares f_noise3d there */
        fputs("#include \"functions.inc\"\n", out);
    static const char *const types[] = {"perspective",      "orthographic", "fisheye",
                                        "ultra_wide_angle", "panoramic",    "cylinder",
                                        "spherical"};
    fprintf(out, "camera {\n  %s", types[s->camera.type]);
    if (s->camera.type == CAMERA_CYLINDER)
        fprintf(out, " %d", s->camera.cylinder_type);
    fputs("\n  location ", out);
    vec(out, s->camera.location);
    fputs("\n  direction ", out);
    vec(out, s->camera.direction);
    fputs("\n  right ", out);
    vec(out, s->camera.right);
    fputs("\n  up ", out);
    vec(out, s->camera.up);
    if (s->camera.type >= CAMERA_FISHEYE)
        fprintf(out, "\n  angle %.17g", s->camera.angle);
    if (s->camera.type == CAMERA_SPHERICAL)
        fprintf(out, ", %.17g", s->camera.v_angle);
    if (s->camera.aperture > 0) { /* the focal plane's point straight ahead */
        const Camera *c = &s->camera;
        fprintf(out, "\n  aperture %.17g focal_point ", c->aperture);
        vec(out, v3_add(c->location, v3_scale(v3_normalize(c->direction), c->focal_distance)));
        fprintf(out, "\n  blur_samples ");
        if (c->blur_samples_min > 0)
            fprintf(out, "%d, ", c->blur_samples_min);
        fprintf(out, "%d confidence %.17g variance %.17g", c->blur_samples, c->confidence,
                c->variance);
    }
    if (s->camera.normal) {
        fputs("\n  normal { ", out);
        normal_body(out, s->camera.normal, 0);
        fputs(" }", out);
    }
    fputs("\n}\nbackground { ", out);
    colour(out, s->background);
    fputs(" }\n", out);
    if (s->sky.n_pigments > 0) {
        fputs("sky_sphere {\n", out);
        for (int i = 0; i < s->sky.n_pigments; i++) {
            fputs("  pigment { ", out);
            pigment_body(out, &s->sky.pigments[i], 0);
            fputs(" }\n", out);
        }
        fputs("  emission ", out);
        rgb(out, s->sky.emission);
        fputs("\n  ", out);
        matrix(out, &s->sky.xform.fwd);
        fputs("\n}\n", out);
    }
    bool fog = false, other_media = false;
    for (int i = 0; i < s->n_atmosphere; i++) {
        fog = fog || s->atmosphere[i].fog;
        other_media = other_media || !s->atmosphere[i].fog;
    }
    for (int i = 0; i < s->n_objects && !other_media; i++)
        other_media = holds_media(&s->objects[i], 0);
    bool fog_only = fog && !other_media;
    for (int i = 0; i < s->n_lights; i++)
        light(out, &s->lights[i], fog_only);
    for (int i = 0; i < s->n_atmosphere; i++)
        dropped += media(out, &s->atmosphere[i], opt, "", warn);
    for (int i = 0; i < s->n_objects; i++)
        dropped += object(out, &s->objects[i], opt, 0, warn);
    return dropped;
}
