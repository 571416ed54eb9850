/* world.c: building the World (see world.h) from a Scene: flattening unions, assigning
 * primitives to the container whose interior they bound, preparing media and lights.
 * Runs once per render; never traces rays. */
#include "config.h"

#include "world.h"

#include "majorant.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The least majorant of an emitting medium inside a container, per unit length (see
 * medium_emission_floor). Atmospheres get none: without extinction their emission along an
 * escaping ray is infinite, as in POV-Ray, and no sampling can make that finite. */
#define EMISSION_MAJORANT_FLOOR 1.0

typedef struct Builder {
    World *w;
    int object; /* top-level object being flattened, for labels */
    int cap_prims, cap_containers, cap_media, cap_lights;
} Builder;

static void *grow(void *p, int *cap, int need, size_t elem)
{
    if (need <= *cap)
        return p;
    int ncap = *cap ? *cap * 2 : 16;
    while (ncap < need)
        ncap *= 2;
    void *q = realloc(p, (size_t)ncap * elem);
    if (!q)
        abort(); /* world building is small; running out here is not recoverable */
    *cap = ncap;
    return q;
}

static bool has_media(const Object *o)
{
    return o->has_interior && o->interior.n_media > 0 && o->hollow;
}

static int add_container(Builder *b, const Object *o)
{
    World *w = b->w;
    w->containers = grow(w->containers, &b->cap_containers, w->n_containers + 1, sizeof(Container));
    Container *c = &w->containers[w->n_containers];
    memset(c, 0, sizeof *c);
    c->first_medium = w->n_media;
    c->n_media = o->interior.n_media;
    w->media = grow(w->media, &b->cap_media, w->n_media + c->n_media, sizeof(MediumModel));
    for (int i = 0; i < c->n_media; i++) {
        MediumModel *m = &w->media[w->n_media++];
        medium_prepare(&o->interior.media[i], m);
        snprintf(m->label, sizeof m->label, "media %d of object %d", i + 1, b->object + 1);
        medium_emission_floor(m, EMISSION_MAJORANT_FLOOR);
    }
    return w->n_containers++;
}

static bool is_black(Rgb c)
{
    return c.r <= 0 && c.g <= 0 && c.b <= 0;
}

/* A sphere under rotation, uniform scale and translation stays a sphere: then it can be
 * sampled by solid angle. */
static bool similarity_radius(const Affine *a, double *scale)
{
    double s[3];
    for (int j = 0; j < 3; j++)
        s[j] = sqrt(a->m[0][j] * a->m[0][j] + a->m[1][j] * a->m[1][j] + a->m[2][j] * a->m[2][j]);
    for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++) {
            double d = a->m[0][i] * a->m[0][j] + a->m[1][i] * a->m[1][j] + a->m[2][i] * a->m[2][j];
            if (fabs(d) > 1e-9 * s[i] * s[j])
                return false;
        }
    *scale = s[0];
    return fabs(s[1] - s[0]) <= 1e-9 * s[0] && fabs(s[2] - s[0]) <= 1e-9 * s[0];
}

static void flatten(Builder *b, const Object *o, int container)
{
    if (has_media(o))
        container = add_container(b, o);
    if (o->kind == OBJECT_UNION) {
        for (int i = 0; i < o->n_children; i++)
            flatten(b, &o->children[i], container);
        return;
    }
    World *w = b->w;
    w->prims = grow(w->prims, &b->cap_prims, w->n_prims + 1, sizeof(Prim));
    int index = w->n_prims++;
    Prim *p = &w->prims[index];
    p->object = o;
    p->texture = &o->texture;
    p->container = container;
    p->emissive = !is_black(o->texture.finish.emission);
    p->light = -1;
    if (container >= 0) {
        Container *c = &w->containers[container];
        c->prims = realloc(c->prims, (size_t)(c->n_prims + 1) * sizeof(int));
        if (!c->prims)
            abort();
        c->prims[c->n_prims++] = index;
    }
    double scale;
    if (p->emissive && o->kind == OBJECT_SPHERE && similarity_radius(&o->xform.fwd, &scale)) {
        w->lights = grow(w->lights, &b->cap_lights, w->n_lights + 1, sizeof(RenderLight));
        RenderLight *l = &w->lights[w->n_lights];
        memset(l, 0, sizeof *l);
        l->type = LIGHTTYPE_SPHERE;
        l->center = affine_point(&o->xform.fwd, o->shape.sphere.center);
        l->radius = o->shape.sphere.radius * scale;
        /* visible radiance: pigment times emission (povray-media-facts 13.2) */
        const Colour *pc = &o->texture.pigment.colour[0];
        const Rgb *e = &o->texture.finish.emission;
        l->radiance = (Col){{pc->r * e->r, pc->g * e->g, pc->b * e->b}};
        l->prim = index;
        l->lights_media = l->casts_shadows = true;
        p->light = w->n_lights++;
    }
}

/* A majorant grid over each container's box, for media whose density varies. */
static void build_grids(World *w, int cells)
{
    for (int c = 0; c < w->n_containers; c++) {
        const Container *ct = &w->containers[c];
        Vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
        bool bounded = ct->n_prims > 0;
        for (int i = 0; i < ct->n_prims && bounded; i++) {
            Vec3 a, b;
            bounded = geometry_bounds(&w->prims[ct->prims[i]], &a, &b);
            lo = v3(fmin(lo.x, a.x), fmin(lo.y, a.y), fmin(lo.z, a.z));
            hi = v3(fmax(hi.x, b.x), fmax(hi.y, b.y), fmax(hi.z, b.z));
        }
        if (!bounded)
            continue;
        for (int i = 0; i < ct->n_media; i++) {
            MediumModel *m = &w->media[ct->first_medium + i];
            if (!m->homogeneous && m->media->majorant <= 0)
                m->grid = majorant_grid_build(m, lo, hi, cells);
        }
    }
}

World *world_build(const Scene *s, int grid_cells)
{
    World *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    Builder b = {.w = w};
    w->scene = s;
    for (int i = 0; i < s->n_lights; i++) {
        w->lights = grow(w->lights, &b.cap_lights, w->n_lights + 1, sizeof(RenderLight));
        RenderLight *l = &w->lights[w->n_lights++];
        memset(l, 0, sizeof *l);
        l->type = LIGHTTYPE_POV;
        l->pov = &s->lights[i];
        l->prim = -1;
        l->lights_media = s->lights[i].media_interaction && !s->lights[i].shadowless;
        l->casts_shadows = !s->lights[i].shadowless;
    }
    for (int i = 0; i < s->n_objects; i++) {
        b.object = i;
        flatten(&b, &s->objects[i], -1);
    }
    w->first_atmosphere = w->n_media;
    w->n_atmosphere = s->n_atmosphere;
    w->media = grow(w->media, &b.cap_media, w->n_media + s->n_atmosphere, sizeof(MediumModel));
    for (int i = 0; i < s->n_atmosphere; i++) {
        MediumModel *m = &w->media[w->n_media++];
        medium_prepare(&s->atmosphere[i], m);
        snprintf(m->label, sizeof m->label, "atmospheric media %d", i + 1);
    }
    if (grid_cells > 0)
        build_grids(w, grid_cells);
    w->background = (Col){{s->background.r, s->background.g, s->background.b}};
    w->background_light = -1;
    if (!is_black((Rgb){s->background.r, s->background.g, s->background.b})) {
        w->lights = grow(w->lights, &b.cap_lights, w->n_lights + 1, sizeof(RenderLight));
        RenderLight *l = &w->lights[w->n_lights];
        memset(l, 0, sizeof *l);
        l->type = LIGHTTYPE_BACKGROUND;
        l->radiance = w->background;
        l->prim = -1;
        l->lights_media = l->casts_shadows = true;
        w->background_light = w->n_lights++;
    }
    return w;
}

void world_free(World *w)
{
    if (!w)
        return;
    for (int i = 0; i < w->n_containers; i++)
        free(w->containers[i].prims);
    free(w->containers);
    free(w->prims);
    for (int i = 0; i < w->n_media; i++)
        majorant_grid_free(w->media[i].grid);
    free(w->media);
    free(w->lights);
    free(w);
}

static void add_medium(ActiveMedia *a, const MediumModel *m)
{
    if (a->n == MAX_ACTIVE_MEDIA)
        return; /* more overlapping media than this is not a scene anyone writes */
    a->m[a->n++] = m;
    for (int k = 0; k < 3; k++)
        a->majorant.v[k] += m->majorant.v[k];
}

void world_media_at(const World *w, Vec3 p, ActiveMedia *out)
{
    out->n = 0;
    out->majorant = (Col){{0, 0, 0}};
    bool claimed = false;
    for (int c = 0; c < w->n_containers; c++) {
        const Container *ct = &w->containers[c];
        bool inside = false;
        for (int i = 0; i < ct->n_prims && !inside; i++)
            inside = geometry_inside(&w->prims[ct->prims[i]], p);
        if (inside) {
            claimed = true;
            for (int i = 0; i < ct->n_media; i++)
                add_medium(out, &w->media[ct->first_medium + i]);
        }
    }
    if (!claimed)
        for (int i = 0; i < w->n_atmosphere; i++)
            add_medium(out, &w->media[w->first_atmosphere + i]);
}
