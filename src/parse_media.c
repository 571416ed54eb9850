/* parse_media.c: media, their densities (patterns, maps, df3 files), interiors and fog.
 * Never renders; never allocates image memory. */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "parse_int.h"
#include "shim_vdb.h"
/* ---- density and media ---- */

static void density_init(Density *d)
{
    memset(d, 0, sizeof *d);
    d->pattern = DENSITY_CONSTANT;
    d->constant = (Rgb){1, 1, 1};
    xform_identity(&d->xform);
    d->octaves = 6; /* POV-Ray's turbulence defaults */
    d->omega = 0.5;
    d->lambda = 2;
}

void expect_kw(Parser *p, Keyword kw, const char *context)
{
    Token *t = next(p);
    if (t->kind != TK_KEYWORD || t->kw != kw)
        perr(p, t, "'%s' expected after %s, found %s", lex_keyword_name(kw), context,
             describe(p, t));
}

static void *arena_zeroed(void *arena, size_t size)
{
    return arena_alloc(arena, size);
}

/* nullray's OpenVDB density: the float grid's values as they are (no wrap into [0, 1]), in
 * the grid's own space (its voxel size and placement), sampled trilinearly. */
/* vdb_file -> 'vdb' string ['grid' string]   (* nullray *) */
static void parse_vdb(Parser *p, Density *d)
{
    Token nt = *peek(p);
    const char *name = parse_string_expr(p, "the VDB file's name");
    const char *grid = NULL;
    if (accept_kw(p, KW_GRID))
        grid = parse_string_expr(p, "the grid's name");
    const char *path = find_include(p, name);
    if (!path || !is_file(p, path))
        perr(p, &nt, "cannot find the VDB file '%s'", name);
    require_disk_file(p, &nt, path, "VDB file");
    SparseGrid *g = keep_alloc(p, sizeof *g);
    char err[512];
    if (!shim_vdb_read(path, grid, arena_zeroed, &p->scene->arena, g, err, sizeof err))
        perr(p, &nt, "cannot read the VDB file '%s': %s", path, err);
    g->name =
        arena_strndup(&p->scene->arena, grid ? grid : "density", strlen(grid ? grid : "density"));
    d->pattern = DENSITY_VDB;
    d->grid = g;
}

/* density_file -> 'density_file' ('df3' STRING ['interpolate' int] | vdb_file) */
/* POV-Ray's df3: three big-endian 16-bit sizes, then the voxels, x fastest, 1, 2 or 4 bytes
 * each (the file size says which), big-endian, normalised by 255, 65535 or 4294967295. */
static void parse_density_file(Parser *p, Density *d)
{
    if (accept_kw(p, KW_VDB)) {
        parse_vdb(p, d);
        return;
    }
    expect_kw(p, KW_DF3, "'density_file'");
    Token nt = *next(p);
    if (nt.kind != TK_STRING)
        perr(p, &nt, "file name (a string) expected after 'density_file df3', found %s",
             describe(p, &nt));
    size_t len = strlen(nt.text);
    char *name = tmp_alloc(p, len + 1);
    memcpy(name, nt.text, len + 1);
    const char *path = find_include(p, name);
    if (!path || !is_file(p, path))
        perr(p, &nt, "cannot find df3 file '%s'", name);
    size_t size = 0;
    unsigned char *data = (unsigned char *)read_input(p, path, &size);
    if (!data)
        perr(p, &nt, "cannot read df3 file '%s': %s", path, strerror(errno));
    if (size < 6)
        perr(p, &nt, "df3 file '%s' is too short for its header (%zu bytes)", path, size);
    int nx = data[0] << 8 | data[1], ny = data[2] << 8 | data[3], nz = data[4] << 8 | data[5];
    size_t voxels = (size_t)nx * ny * nz, body = size - 6;
    if (voxels == 0 || body % voxels != 0 ||
        (body / voxels != 1 && body / voxels != 2 && body / voxels != 4))
        perr(p, &nt, "df3 file '%s': %d x %d x %d voxels do not match its %zu bytes of data", path,
             nx, ny, nz, body);
    int bytes = (int)(body / voxels);
    Voxels *v = keep_alloc(p, sizeof *v);
    v->nx = nx, v->ny = ny, v->nz = nz;
    v->value = keep_alloc(p, voxels * sizeof *v->value);
    double scale = bytes == 1 ? 255.0 : bytes == 2 ? 65535.0 : 4294967295.0;
    const unsigned char *q = data + 6;
    for (size_t i = 0; i < voxels; i++, q += bytes) {
        uint32_t u = 0;
        for (int b = 0; b < bytes; b++)
            u = u << 8 | q[b];
        v->value[i] = (float)(u / scale);
        if (v->value[i] > v->max)
            v->max = v->value[i];
    }
    d->pattern = DENSITY_DF3;
    d->voxels = v;
    d->interpolate = 0;
    if (accept_kw(p, KW_INTERPOLATE)) {
        Token it = *peek(p);
        d->interpolate = parse_int(p, "interpolate");
        if (d->interpolate < 0 || d->interpolate > 2)
            perr(p, &it, "interpolate must be 0, 1 or 2");
    }
}

/* map -> ('density_map' | 'color_map' | 'colour_map') '{' { '[' float [','] (colour | DENSITY_ID
 *        | density) ']' } '}' */
static void parse_map(Parser *p, Density *d, const char *what)
{
    Token open = open_block(p, what);
    List entries = {.size = sizeof(MapEntry)};
    for (;;) {
        Token *t = next(p);
        if (t->kind == TK_RBRACE)
            break;
        if (t->kind != TK_LBRACKET) {
            if (t->kind == TK_EOF)
                unclosed(p, &open, what);
            perr(p, t, "'[' (a map entry) or '}' expected in %s, found %s", what, describe(p, t));
        }
        Token lb = *t;
        MapEntry *e = list_push(p, &entries, &lb);
        Token vt = *peek(p);
        e->value = parse_float(p);
        accept(p, TK_COMMA);
        Token it = *next(p);
        Symbol *ds = lookup(p, &it);
        if (ds && ds->kind == SYM_DENSITY) { /* POV-Ray's density_map of densities */
            e->density = ds->u.density;
        } else if (it.kind == TK_KEYWORD && it.kw == KW_DENSITY) {
            Density *inner = keep_alloc(p, sizeof *inner);
            parse_density(p, inner);
            e->density = inner;
        } else {
            push_token(p, &it);
            e->colour = parse_rgb(p);
        }
        Token *c = next(p);
        if (c->kind != TK_RBRACKET)
            perr(p, c, "']' expected (to close '[' at line %d), found %s", lb.line, describe(p, c));
        if (entries.n > 256)
            perr(p, &lb, "a map has at most 256 entries");
        if (e->colour.r < 0 || e->colour.g < 0 || e->colour.b < 0)
            pwarn(p, &lb, "a negative density is clamped to 0");
        if (entries.n > 1 && e->value < e[-1].value)
            perr(p, &vt, "map entries must be in ascending order (%.6g after %.6g)", e->value,
                 e[-1].value);
    }
    if (entries.n == 0)
        perr(p, &open, "empty %s", what);
    d->n_map = entries.n;
    d->map = list_keep(p, &entries);
}

/* A density of the kinds this file bounds itself (spherical, boxed, cylindrical, planar,
 * gradient, bozo) given a modifier only pattern.c has (a wave, frequency, phase, warp):
 * it becomes that pattern, its turbulence the pattern's classic one. */
static bool density_becomes_pattern(Density *d, const Token *k)
{
    static const struct {
        DensityPattern from;
        PatternKind to;
    } kinds[] = {{DENSITY_SPHERICAL, PAT_SPHERICAL},     {DENSITY_BOXED, PAT_BOXED},
                 {DENSITY_CYLINDRICAL, PAT_CYLINDRICAL}, {DENSITY_PLANAR, PAT_PLANAR},
                 {DENSITY_GRADIENT, PAT_GRADIENT},       {DENSITY_BOZO, PAT_BOZO}};
    if (k->kind != TK_KEYWORD)
        return false;
    switch (k->kw) {
    case KW_FREQUENCY:
    case KW_PHASE:
    case KW_RAMP_WAVE:
    case KW_SINE_WAVE:
    case KW_TRIANGLE_WAVE:
    case KW_SCALLOP_WAVE:
    case KW_CUBIC_WAVE:
    case KW_POLY_WAVE:
    case KW_WARP:
        break;
    default:
        return false;
    }
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        if (kinds[i].from == d->pattern) {
            pattern_init(&d->pat, kinds[i].to);
            d->pat.vector = d->gradient;
            d->pat.turbulence = d->turbulence;
            d->pat.octaves = d->octaves, d->pat.omega = d->omega, d->pat.lambda = d->lambda;
            d->turbulence = v3(0, 0, 0);
            d->pattern = DENSITY_PATTERN;
            return true;
        }
    return false;
}

/* density -> 'density' '{' [DENSITY_ID] [density_pattern | colour] [map] {density_mod | transform
 *            | feature} '}'
 * density_pattern -> 'spherical' | 'boxed' | 'cylindrical' | 'planar' | 'gradient' vector
 *          | 'function' body | 'bozo' | 'spotted' | 'bumps' | density_file | pattern {pattern_mod}
 * density_mod -> 'turbulence' vector | 'octaves' int | 'omega' float | 'lambda' float */
void parse_density(Parser *p, Density *d)
{
    Token open = open_block(p, "density");
    enter_level(p);
    density_init(d);
    Symbol *s = ident_of_kind(p, SYM_DENSITY);
    if (s)
        *d = *s->u.density;
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD) {
            switch (k->kw) {
            case KW_SPHERICAL:
                d->pattern = DENSITY_SPHERICAL;
                continue;
            case KW_BOXED:
                d->pattern = DENSITY_BOXED;
                continue;
            case KW_CYLINDRICAL:
                d->pattern = DENSITY_CYLINDRICAL;
                continue;
            case KW_PLANAR:
                d->pattern = DENSITY_PLANAR;
                continue;
            case KW_GRADIENT: {
                d->pattern = DENSITY_GRADIENT;
                d->gradient = parse_vector(p);
                if (v3_length(d->gradient) == 0.0)
                    perr(p, &kt, "gradient vector must not be zero");
                d->gradient = v3_normalize(d->gradient); /* POV-Ray's: only the direction counts */
            }
                continue;
            case KW_FUNCTION:
                d->pattern = DENSITY_FUNCTION;
                d->function = parse_function_pattern(p);
                continue;
            case KW_DENSITY_MAP:
                parse_map(p, d, "density_map");
                continue;
            case KW_BOZO:
            case KW_SPOTTED:
            case KW_BUMPS:
                d->pattern = DENSITY_BOZO;
                continue;
            case KW_DENSITY_FILE:
                parse_density_file(p, d);
                continue;
            case KW_TURBULENCE:
                if (d->pattern == DENSITY_PATTERN) /* the pattern's own, in POV-Ray's order */
                    break;
                d->turbulence = parse_vector(p);
                continue;
            case KW_OCTAVES:
                if (d->pattern == DENSITY_PATTERN)
                    break;
                d->octaves = parse_int(p, "octaves");
                if (d->octaves < 1 || d->octaves > 10)
                    perr(p, &kt, "octaves must be 1 to 10");
                continue;
            case KW_OMEGA:
                if (d->pattern == DENSITY_PATTERN)
                    break;
                d->omega = parse_float(p);
                continue;
            case KW_LAMBDA:
                if (d->pattern == DENSITY_PATTERN)
                    break;
                d->lambda = parse_float(p);
                continue;
            case KW_COLOR_MAP:
            case KW_COLOUR_MAP:
                parse_map(p, d, lex_keyword_name(k->kw));
                continue;
            default:
                break;
            }
            /* every other pattern POV-Ray has, through pattern.c, with its modifiers */
            PatternKind kind = pattern_keyword(k->kw);
            if (kind == PAT_OBJECT) { /* its entries would be densities */
                skip_feature(p, &kt, "a density", "ignored");
                continue;
            }
            if (kind != PAT_NONE) {
                if (d->pattern != DENSITY_PATTERN)
                    pattern_init(&d->pat, kind);
                parse_pattern_arguments(p, &kt, &d->pat, kind);
                d->pattern = DENSITY_PATTERN;
                continue;
            }
            if (d->pattern !=
                DENSITY_PATTERN) /* a wave or warp on spherical, bozo ...: pattern.c's */
                (void)density_becomes_pattern(d, &kt);
            if (d->pattern == DENSITY_PATTERN && parse_pattern_mod(p, &kt, &d->pat, &d->xform))
                continue;
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            xform_apply(&d->xform, &t, &ti);
            continue;
        }
        if (starts_expression(p, &kt)) {
            d->pattern = DENSITY_CONSTANT;
            d->constant = parse_rgb(p);
            continue;
        }
        next(p);
        if (!unknown_item(p, &kt, "a density", "ignored"))
            unclosed(p, &open, "density");
    }
    if (d->pattern == DENSITY_BOZO && d->n_map == 0)
        pwarn(p, &open,
              "a noise density without a density_map: nullray uses the grey ramp, "
              "POV-Ray its colourful default map (give a map to mean the same)");
    leave_level(p);
}

void media_init(Media *m)
{
    memset(m, 0, sizeof *m);
    m->phase = PHASE_ISOTROPIC;
    m->extinction = 1.0;
    m->sampling.method = 3; /* POV-Ray 3.7's defaults, kept for export */
    m->sampling.intervals = 1;
    m->sampling.samples_min = m->sampling.samples_max = 10;
    m->sampling.aa_level = 3;
    m->sampling.aa_threshold = 0.1;
    m->sampling.confidence = 0.9;
    m->sampling.variance = 1.0 / 128;
    m->sampling.ratio = 0.9;
}

Media *copy_media_array(Parser *p, const Media *src, int n)
{
    Media *m = keep_dup(p, src, (size_t)n * sizeof *m);
    for (int i = 0; i < n; i++)
        m[i].density = m[i].n_density
                           ? keep_dup(p, src[i].density, (size_t)src[i].n_density * sizeof(Density))
                           : NULL;
    return m;
}

/* scattering -> 'scattering' '{' float ',' colour {'eccentricity' float | 'extinction' float} '}'
 */
static void parse_scattering(Parser *p, Media *m)
{
    Token open = open_block(p, "scattering");
    Token tt = *peek(p);
    double type_value = parse_float(p);
    int type = fabs(type_value) < 100 ? (int)type_value : 0; /* POV-Ray truncates: 1.7 is 1 */
    if (type < 1 || type > 5) {
        pwarn(p, &tt,
              "unknown scattering type %.6g: isotropic (type 1) is used, as in POV-Ray "
              "(types: 1 isotropic, 2 Mie hazy, 3 Mie murky, 4 Rayleigh, "
              "5 Henyey-Greenstein)",
              type_value);
        type = PHASE_ISOTROPIC;
    }
    m->phase = (PhaseType)type;
    expect(p, TK_COMMA, "the scattering type");
    m->scattering = parse_rgb(p);
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_ECCENTRICITY) {
            if (m->phase != PHASE_HENYEY_GREENSTEIN)
                perr(p, &kt, "'eccentricity' is only allowed with scattering type 5");
            double g = parse_float(p);
            if (!(g > -1.0 && g < 1.0))
                perr(p, &kt, "eccentricity must lie strictly between -1 and 1, found %.6g", g);
            m->eccentricity = g;
        } else if (k->kind == TK_KEYWORD && k->kw == KW_EXTINCTION) {
            m->extinction = parse_float(p);
        } else {
            unclosed(p, &open, "scattering");
        }
    }
}

static void check_non_negative(Parser *p, const Token *at, const char *what, Rgb c)
{
    if (c.r < 0 || c.g < 0 || c.b < 0)
        perr(p, at, "%s must not be negative", what);
}

/* media -> 'media' '{' [MEDIA_ID] {'absorption' colour | 'emission' colour | scattering
 *          | density | sampling | transform | feature} '}'
 * sampling -> 'method' int | 'intervals' int | 'samples' int [',' int] | 'confidence' float
 *           | 'variance' float | 'ratio' float | 'jitter' float | 'aa_level' int
 *           | 'aa_threshold' float | 'majorant' float */
void parse_media(Parser *p, Media *m)
{
    Token open = open_block(p, "media");
    enter_level(p);
    media_init(m);
    Symbol *s = ident_of_kind(p, SYM_MEDIA);
    if (s)
        *m = *copy_media_array(p, s->u.media, 1);
    List dens = {.size = sizeof(Density)};
    for (int i = 0; i < m->n_density; i++)
        *(Density *)list_push(p, &dens, &open) = m->density[i];
    MediaSampling *ms = &m->sampling;
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD) {
            switch (k->kw) {
            case KW_ABSORPTION:
                m->absorption = parse_rgb(p);
                check_non_negative(p, &kt, "absorption", m->absorption);
                continue;
            case KW_EMISSION:
                m->emission = parse_rgb(p);
                continue;
            case KW_SCATTERING:
                parse_scattering(p, m);
                check_non_negative(p, &kt, "scattering", m->scattering);
                continue;
            case KW_DENSITY:
                parse_density(p, list_push(p, &dens, &kt));
                continue;
            case KW_METHOD:
                ms->method = parse_int(p, "method");
                if (ms->method < 1 || ms->method > 3)
                    perr(p, &kt, "method must be 1, 2 or 3");
                ms->given |= SAMPLING_METHOD;
                continue;
            case KW_INTERVALS:
                ms->intervals = parse_int(p, "intervals");
                if (ms->intervals < 1)
                    perr(p, &kt, "intervals must be at least 1");
                ms->given |= SAMPLING_INTERVALS;
                continue;
            case KW_SAMPLES:
                ms->samples_min = ms->samples_max = parse_int(p, "samples");
                if (accept(p, TK_COMMA))
                    ms->samples_max = parse_int(p, "samples");
                if (ms->samples_min < 1 || ms->samples_max < ms->samples_min)
                    perr(p, &kt, "samples must be at least 1 (and max at least min)");
                ms->given |= SAMPLING_SAMPLES;
                continue;
            case KW_CONFIDENCE:
                ms->confidence = parse_float(p);
                ms->given |= SAMPLING_CONFIDENCE;
                continue;
            case KW_VARIANCE:
                ms->variance = parse_float(p);
                ms->given |= SAMPLING_VARIANCE;
                continue;
            case KW_RATIO:
                ms->ratio = parse_float(p);
                ms->given |= SAMPLING_RATIO;
                continue;
            case KW_JITTER:
                ms->jitter = parse_float(p);
                ms->given |= SAMPLING_JITTER;
                continue;
            case KW_AA_LEVEL:
                ms->aa_level = parse_int(p, "aa_level");
                ms->given |= SAMPLING_AA_LEVEL;
                continue;
            case KW_AA_THRESHOLD:
                ms->aa_threshold = parse_float(p);
                ms->given |= SAMPLING_AA_THRESHOLD;
                continue;
            case KW_MAJORANT: /* nullray's own: write it inside #ifdef (nullray) */
                m->majorant = parse_float(p);
                if (!(m->majorant > 0))
                    perr(p, &kt, "majorant must be positive");
                continue;
            default:
                break;
            }
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) { /* moves the densities given so far */
            for (int i = 0; i < dens.n; i++)
                xform_apply(&((Density *)dens.items)[i].xform, &t, &ti);
            continue;
        }
        next(p);
        if (!unknown_item(p, &kt, "a media", "ignored"))
            unclosed(p, &open, "media");
    }
    m->n_density = dens.n;
    m->density = list_keep(p, &dens);
    leave_level(p);
}

/* interior -> 'interior' '{' [INTERIOR_ID] {media | 'ior' float | 'fade_distance' float
 *             | 'fade_power' float | ('fade_color' | 'fade_colour') colour | 'caustics' float
 *             | 'dispersion' float | feature} '}' */
void parse_interior(Parser *p, Interior *in)
{
    Token open = open_block(p, "interior");
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_INTERIOR);
    /* a second interior adds to the first, as in POV-Ray; an identifier replaces it */
    List media = {.size = sizeof(Media)};
    const Interior *from = s ? s->u.interior : in;
    in->ior = from->ior;
    in->fade_distance = from->fade_distance;
    in->fade_power = from->fade_power;
    in->fade_colour = from->fade_colour;
    in->caustics = from->caustics;
    in->dispersion = from->dispersion;
    if (from->n_media) {
        Media *copy = copy_media_array(p, from->media, from->n_media);
        for (int i = 0; i < from->n_media; i++)
            *(Media *)list_push(p, &media, &open) = copy[i];
    }
    for (;;) {
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD && k->kw == KW_MEDIA)
            parse_media(p, list_push(p, &media, &kt));
        else if (k->kind == TK_KEYWORD && k->kw == KW_IOR) {
            in->ior = parse_float(p);
            if (in->ior <= 0)
                perr(p, &kt, "ior must be positive");
        } else if (k->kind == TK_KEYWORD && k->kw == KW_FADE_DISTANCE) {
            in->fade_distance = parse_float(p);
        } else if (k->kind == TK_KEYWORD && k->kw == KW_FADE_POWER) {
            in->fade_power = parse_float(p);
        } else if (k->kind == TK_KEYWORD && (k->kw == KW_FADE_COLOR || k->kw == KW_FADE_COLOUR)) {
            in->fade_colour = parse_rgb(p);
        } else if (k->kind == TK_KEYWORD && k->kw == KW_CAUSTICS) {
            in->caustics = parse_float(p);
            if (in->caustics != 0)
                feature_warning(p, &kt, "caustics",
                                "caustics (POV-Ray's fake focusing in shadows) is not rendered by "
                                "nullray: shadows of glass are plain");
        } else if (k->kind == TK_KEYWORD && k->kw == KW_DISPERSION) {
            in->dispersion = parse_float(p);
            if (in->dispersion != 1)
                feature_warning(p, &kt, "dispersion",
                                "dispersion is not rendered by nullray: one ior for all colours");
        } else if (!unknown_item(p, &kt, "an interior", "ignored")) {
            unclosed(p, &open, "interior");
        }
    }
    in->n_media = media.n;
    in->media = list_keep(p, &media);
    leave_level(p);
}

/* fog -> 'fog' '{' [FOG_ID] {'fog_type' int | 'distance' float | colour | 'fog_offset' float
 *        | 'fog_alt' float | 'up' vector | transform | 'turbulence' vector | 'turb_depth' float
 *        | 'octaves' int | 'omega' float | 'lambda' float | feature} '}' */
/* POV-Ray's constant fog blends towards its colour as 1 - exp(-d / distance): an atmosphere
 * that absorbs 1/distance and emits colour/distance, which is what it becomes for --to-pov,
 * --dump-scene and the atmosphere's bookkeeping. Ground fog (fog_type 2) has the density 1
 * below fog_offset (along up) and 1 / (1 + h^2) above, h the height in units of fog_alt.
 * POV-Ray computes fogs per ray in closed form (several fogs add their colours, each dimmed
 * only by itself; turbulence thins a fog per ray; transmit bounds it; filter tints what is
 * behind): the renderer does the same from the fog's FogLook, exactly, instead of tracking. */
bool parse_fog(Parser *p, Media *m)
{
    Token open = open_block(p, "fog");
    media_init(m);
    double distance = 0, offset = 0, alt = 0;
    int type = 1;
    Vec3 up = v3(0, 1, 0);
    Colour colour = {0, 0, 0, 0, 0};
    Token type_at = open;
    FogLook look = {.turb_depth = 0.5, .octaves = 6, .omega = 0.5, .lambda = 2}; /* POV-Ray's */
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        Keyword kw = k->kind == TK_KEYWORD ? k->kw : KW_COUNT;
        if (kw == KW_FOG_TYPE) {
            type_at = *peek(p);
            type = parse_int(p, "fog_type");
            if (type != 1 && type != 2)
                perr(p, &type_at, "fog_type must be 1 or 2");
        } else if (kw == KW_DISTANCE) {
            distance = parse_float(p);
            if (!(distance > 0))
                perr(p, &kt, "fog distance must be positive");
        } else if (kw == KW_FOG_OFFSET) {
            offset = parse_float(p);
        } else if (kw == KW_FOG_ALT) {
            alt = parse_float(p);
        } else if (kw == KW_UP) {
            up = parse_vector(p);
            if (v3_length(up) == 0)
                perr(p, &kt, "the fog's up vector must not be zero");
        } else if (kw == KW_TURBULENCE) {
            look.turbulence = parse_vector(p);
        } else if (kw == KW_TURB_DEPTH) {
            look.turb_depth = parse_float(p);
        } else if (kw == KW_OCTAVES) {
            Token at = *peek(p);
            look.octaves = parse_int(p, "octaves");
            if (look.octaves < 1 || look.octaves > 10)
                perr(p, &at, "octaves must be 1 to 10 (POV-Ray's range)");
        } else if (kw == KW_OMEGA) {
            look.omega = parse_float(p);
        } else if (kw == KW_LAMBDA) {
            look.lambda = parse_float(p);
        } else if (starts_expression(p, k)) {
            unget(p);
            colour = parse_colour(p);
        } else {
            unget(p);
            if (parse_transform(p, &t, &ti)) { /* POV-Ray: rotate and scale turn up */
                up = affine_vector(&t, up);
                continue;
            }
            next(p);
            if (!unknown_item(p, &kt, "a fog", "ignored"))
                unclosed(p, &open, "fog");
        }
    }
    if (!(distance > 0))
        perr(p, &open, "fog needs a distance");
    if (type == 2 && !(alt > 0))
        perr(p, &type_at, "ground fog (fog_type 2) needs a positive fog_alt");
    look.distance = distance;
    look.colour = colour;
    m->fog_look = keep_dup(p, &look, sizeof look);
    m->absorption = (Rgb){1 / distance, 1 / distance, 1 / distance};
    m->emission = (Rgb){colour.r / distance, colour.g / distance, colour.b / distance};
    m->fog = true;
    if (type == 2) {
        Density *d = keep_alloc(p, sizeof *d);
        density_init(d);
        d->pattern = DENSITY_GROUND_FOG;
        d->gradient = v3_normalize(up);
        d->fog_offset = offset;
        d->fog_alt = alt;
        m->n_density = 1;
        m->density = d;
    }
    return true;
}
