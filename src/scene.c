/* scene.c: the life of a Scene (see scene.h). Never parses, never renders. */
#include "config.h"

#include <math.h>

#include "scene.h"

#include "imagemap.h"

#include <stdlib.h>

void scene_free(Scene *scene)
{
    if (!scene)
        return;
    arena_free(&scene->arena);
    free(scene);
}

static int count_primitives(const Object *o, int n)
{
    int total = 0;
    for (int i = 0; i < n; i++)
        total += object_is_csg(o[i].kind) ? count_primitives(o[i].children, o[i].n_children) : 1;
    return total;
}

int scene_count_primitives(const Scene *scene)
{
    return count_primitives(scene->objects, scene->n_objects);
}

/* POV-Ray's colour maps for patterns written without one (pigment.cpp): grey from black to
 * white unless the pattern has its own. */
#define C(v, r, g, b)                                                                              \
    {                                                                                              \
        v,                                                                                         \
        {                                                                                          \
            r, g, b, 0, 0                                                                          \
        }                                                                                          \
    }
static const ColourEntry grey_map[] = {C(0, 0, 0, 0), C(1, 1, 1, 1)};
static const ColourEntry bozo_map[] = {C(0.4, 1, 1, 1), C(0.4, 0, 1, 0), C(0.6, 0, 1, 0),
                                       C(0.6, 0, 0, 1), C(0.8, 0, 0, 1), C(0.8, 1, 0, 0)};
static const ColourEntry wood_map[] = {C(0.6, 0.666, 0.312, 0.2), C(0.6, 0.4, 0.1333, 0.066)};
static const ColourEntry mandel_map[] = {C(0.001, 0, 0, 0), C(0.001, 0, 1, 1), C(0.012, 1, 1, 0),
                                         C(0.015, 1, 0, 1), C(0.1, 0, 1, 1)};
static const ColourEntry agate_map[] = {C(0, 1, 1, 1),         C(0.5, 0.95, 0.75, 0.5),
                                        C(0.5, 0.9, 0.7, 0.5), C(0.6, 0.9, 0.7, 0.4),
                                        C(0.6, 1, 0.7, 0.4),   C(1, 0.6, 0.3, 0)};
static const ColourEntry radial_map[] = {C(0, 0, 1, 1), C(0.333, 1, 1, 0), C(0.666, 1, 0, 1),
                                         C(1, 0, 1, 1)};
static const ColourEntry marble_map[] = {C(0, 0.9, 0.8, 0.8), C(0.9, 0.9, 0.08, 0.08),
                                         C(0.9, 0, 0, 0)};
#undef C

const ColourEntry *pigment_default_map(PatternKind kind, int *n)
{
#define MAP(m) (*n = (int)(sizeof m / sizeof m[0]), m)
    switch (kind) {
    case PAT_BOZO:
        return MAP(bozo_map);
    case PAT_WOOD:
        return MAP(wood_map);
    case PAT_MANDEL:
        return MAP(mandel_map);
    case PAT_AGATE:
        return MAP(agate_map);
    case PAT_RADIAL:
        return MAP(radial_map);
    case PAT_MARBLE:
        return MAP(marble_map);
    default:
        return MAP(grey_map);
    }
#undef MAP
}

/* POV-Ray's map lookup: the first entry below, the last above, linear between (all five
 * channels); equal values make a hard edge. */
Colour colour_map_lookup(const ColourEntry *e, int n, double v)
{
    if (n <= 0)
        return (Colour){0, 0, 0, 0, 0};
    if (v <= e[0].value)
        return e[0].colour;
    for (int i = 1; i < n; i++)
        if (v <= e[i].value) {
            double span = e[i].value - e[i - 1].value;
            double f = span > 0 ? (v - e[i - 1].value) / span : 1.0;
            Colour c;
            for (int k = 0; k < 5; k++)
                (&c.r)[k] =
                    (&e[i - 1].colour.r)[k] + f * ((&e[i].colour.r)[k] - (&e[i - 1].colour.r)[k]);
            return c;
        }
    return e[n - 1].colour;
}

static Colour pigment_at(const Pigment *pig, Vec3 p, const PatternHit *hit, int depth)
{
    switch (pig->kind) {
    case PIGMENT_SOLID:
        return pig->colour[0];
    case PIGMENT_LIST: {
        int i = (int)pattern_value_at(&pig->pattern, p, hit);
        return pig->colour[i < 0 ? 0 : i > 2 ? 2 : i];
    }
    case PIGMENT_MAP: {
        double v = pattern_value_at(&pig->pattern, p, hit);
        int n = pig->n_map;
        const ColourEntry *m = n > 0 ? pig->map : pigment_default_map(pig->pattern.kind, &n);
        return colour_map_lookup(m, n, v);
    }
    case PIGMENT_IMAGE:
        return image_map_colour(pig->image, p);
    case PIGMENT_AVERAGE: {
        Colour c = {0, 0, 0, 0, 0};
        double total = 0;
        for (int i = 0; i < pig->n_pigments && depth <= 16; i++) {
            const Pigment *e = &pig->pigments[i];
            Colour ce = pigment_at(e, affine_point(&e->xform.inv, p), hit, depth + 1);
            for (int k = 0; k < 5; k++)
                (&c.r)[k] += pig->values[i] * (&ce.r)[k];
            total += pig->values[i];
        }
        if (total != 0)
            for (int k = 0; k < 5; k++)
                (&c.r)[k] /= total;
        return c;
    }
    case PIGMENT_PIGMENT_MAP: {
        int n = pig->n_pigments;
        if (n == 0 || depth > 16)
            return (Colour){0, 0, 0, 0, 0};
        double v = pattern_value_at(&pig->pattern, p, hit);
        /* entries are evaluated at the same point, in this pigment's space */
        int hi = 0;
        while (hi < n && v > pig->values[hi])
            hi++;
        if (hi == 0 || hi == n) {
            const Pigment *e = &pig->pigments[hi == 0 ? 0 : n - 1];
            return pigment_at(e, affine_point(&e->xform.inv, p), hit, depth + 1);
        }
        const Pigment *a = &pig->pigments[hi - 1], *b = &pig->pigments[hi];
        double span = pig->values[hi] - pig->values[hi - 1];
        double f = span > 0 ? (v - pig->values[hi - 1]) / span : 1.0;
        Colour ca = pigment_at(a, affine_point(&a->xform.inv, p), hit, depth + 1);
        Colour cb = pigment_at(b, affine_point(&b->xform.inv, p), hit, depth + 1);
        Colour c;
        for (int k = 0; k < 5; k++)
            (&c.r)[k] = (&ca.r)[k] + f * ((&cb.r)[k] - (&ca.r)[k]);
        return c;
    }
    }
    return pig->colour[0];
}

Colour pigment_colour(const Pigment *pig, Vec3 world)
{
    return pigment_colour_at(pig, world, NULL);
}

Colour pigment_colour_at(const Pigment *pig, Vec3 world, const PatternHit *hit)
{
    if (pig->kind == PIGMENT_SOLID)
        return pig->colour[0];
    if (pig->uv && hit && hit->has_uv) /* the surface's (u, v) instead of the point */
        world = v3(hit->u, hit->v, 0);
    return pigment_at(pig, affine_point(&pig->xform.inv, world), hit, 0);
}

static double component_of(Colour c, int component)
{
    return component == 5 ? 0.297 * c.r + 0.589 * c.g + 0.114 * c.b : (&c.r)[component];
}

double pigment_call_eval(const void *call, const double *xyz)
{
    const PigmentCall *pc = call;
    return component_of(pigment_colour(pc->pigment, v3(xyz[0], xyz[1], xyz[2])), pc->component);
}

double pigment_grey_value(const void *pigment, Vec3 q)
{
    return component_of(pigment_colour(pigment, q), 5);
}

double pattern_call_eval(const void *call, const double *xyz)
{
    const Pigment *pig = call;
    return pattern_value(&pig->pattern, affine_point(&pig->xform.inv, v3(xyz[0], xyz[1], xyz[2])));
}

static void widen(double v, double *lo, double *hi)
{
    *lo = fmin(*lo, v);
    *hi = fmax(*hi, v);
}

static void range_of(const Pigment *pig, int component, int depth, double *lo, double *hi)
{
    if (depth > 16) {
        *lo = -INFINITY, *hi = INFINITY;
        return;
    }
    switch (pig->kind) {
    case PIGMENT_SOLID:
        widen(component_of(pig->colour[0], component), lo, hi);
        return;
    case PIGMENT_LIST:
        for (int i = 0; i < (pig->pattern.kind == PAT_HEXAGON ? 3 : 2); i++)
            widen(component_of(pig->colour[i], component), lo, hi);
        return;
    case PIGMENT_MAP: { /* the map's entries and what lies linearly between them */
        int n = pig->n_map;
        const ColourEntry *m = n > 0 ? pig->map : pigment_default_map(pig->pattern.kind, &n);
        for (int i = 0; i < n; i++)
            widen(component_of(m[i].colour, component), lo, hi);
        return;
    }
    case PIGMENT_PIGMENT_MAP:
    case PIGMENT_AVERAGE: /* a mean or a blend lies within its entries' ranges */
        for (int i = 0; i < pig->n_pigments; i++)
            range_of(&pig->pigments[i], component, depth + 1, lo, hi);
        return;
    case PIGMENT_IMAGE: {
        const ImageMap *im = pig->image;
        widen(component_of((Colour){1, 1, 1, 0, 1}, component), lo, hi); /* outside `once` */
        for (size_t i = 0; i < (size_t)im->width * im->height; i++) {
            const float *t = im->texels + 5 * i;
            widen(component_of((Colour){t[0], t[1], t[2], t[3], t[4]}, component), lo, hi);
        }
        if (im->interpolate == 3) /* bicubic overshoots */
            *lo = -INFINITY, *hi = INFINITY;
        return;
    }
    }
    *lo = -INFINITY, *hi = INFINITY;
}

void pigment_component_range(const Pigment *pig, int component, double *lo, double *hi)
{
    *lo = INFINITY, *hi = -INFINITY;
    range_of(pig, component, 0, lo, hi);
    if (!(*lo <= *hi))
        *lo = -INFINITY, *hi = INFINITY;
}

void xform_identity(Xform *x)
{
    x->fwd = x->inv = affine_identity();
}

void xform_apply(Xform *x, const Affine *t, const Affine *t_inv)
{
    x->fwd = affine_mul(t, &x->fwd);
    x->inv = affine_mul(&x->inv, t_inv);
}

void texture_transform(Texture *tex, const Affine *t, const Affine *t_inv)
{
    if (!tex->pigment.uv) /* a uv-mapped pigment lives on the surface: nothing moves it */
        xform_apply(&tex->pigment.xform, t, t_inv);
    xform_apply(&tex->normal.xform, t, t_inv);
    xform_apply(&tex->below_xform, t, t_inv);
    xform_apply(&tex->map_xform, t, t_inv);
}

static bool emits(const Texture *tex, int depth)
{
    if (depth > 16)
        return false;
    if (!tex->map)
        return tex->finish.emission.r > 0 || tex->finish.emission.g > 0 ||
               tex->finish.emission.b > 0;
    for (int i = 0; i < tex->map->n; i++)
        if (emits(&tex->map->textures[i], depth + 1))
            return true;
    return false;
}

bool texture_emits(const Texture *tex)
{
    return emits(tex, 0);
}

static bool passes_light(const Texture *tex, int depth)
{
    if (depth > 16)
        return true;
    if (tex->map) {
        for (int i = 0; i < tex->map->n; i++)
            if (passes_light(&tex->map->textures[i], depth + 1))
                return true;
        return false;
    }
    double lo, hi; /* the top layer decides: an opaque one hides the layers under it */
    pigment_component_range(&tex->pigment, 3, &lo, &hi);
    if (hi > 0)
        return true;
    pigment_component_range(&tex->pigment, 4, &lo, &hi);
    return hi > 0;
}

bool object_shows_media(const Object *o)
{
    if (o->has_interior && o->interior.n_media > 0 && o->hollow)
        return true;
    for (int i = 0; i < o->n_children; i++)
        if (object_shows_media(&o->children[i]))
            return true;
    return false;
}

bool texture_passes_light(const Texture *tex)
{
    return passes_light(tex, 0);
}

bool object_is_flat(const Object *o)
{
    ObjectKind kind = o->kind;
    return kind == OBJECT_DISC || kind == OBJECT_TRIANGLE || kind == OBJECT_POLYGON ||
           kind == OBJECT_PARAMETRIC || (kind == OBJECT_MESH && !o->shape.mesh->has_inside);
}

const char *object_kind_name(ObjectKind kind)
{
    static const char *const names[] = {
        "sphere",     "box",   "plane",   "cylinder", "cone",         "disc",
        "triangle",   "torus", "quadric", "poly",     "polygon",      "isosurface",
        "prism",      "text",  "lathe",   "sor",      "height_field", "ovus",
        "parametric", "mesh",  "union",   "merge",    "intersection", "difference"};
    return (unsigned)kind < sizeof names / sizeof *names ? names[kind] : "object";
}

Rgb sky_radiance(const Scene *scene, Vec3 d)
{
    const Sky *sky = &scene->sky;
    const Colour *bg = &scene->background;
    if (sky->n_pigments == 0)
        return (Rgb){bg->r, bg->g, bg->b};
    Vec3 q = affine_point(&sky->xform.inv, d);
    double out[3] = {0, 0, 0}, through[3] = {1, 1, 1};
    for (int i = sky->n_pigments - 1; i >= 0; i--) { /* the last written is on top */
        Colour c = pigment_colour(&sky->pigments[i], q);
        double opacity = fmin(1.0, fmax(0.0, 1 - c.filter - c.transmit));
        double rgb[3] = {c.r, c.g, c.b}, e[3] = {sky->emission.r, sky->emission.g, sky->emission.b};
        for (int k = 0; k < 3; k++) {
            out[k] += rgb[k] * opacity * through[k] * e[k];
            through[k] *= rgb[k] * c.filter + c.transmit;
        }
    }
    double b[3] = {bg->r, bg->g, bg->b};
    for (int k = 0; k < 3; k++)
        out[k] += through[k] * b[k];
    return (Rgb){fmax(0.0, out[0]), fmax(0.0, out[1]), fmax(0.0, out[2])};
}
