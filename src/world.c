/* world.c: building the World (see world.h) from a Scene: flattening object trees (csg.h),
 * assigning primitives to the container whose interior they bound, preparing media and lights. Runs
 * once per render; never traces rays. */
#include "config.h"

#include "world.h"

#include "majorant.h"
#include "material.h"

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
    int cap_containers, cap_media, cap_lights;
    int *container_at;          /* per walk depth: the container its node is in, or -1 */
    unsigned *hidden_at;        /* per walk depth: the HIDDEN_FROM_* bits of it and its ancestors */
    bool *double_at;            /* per walk depth: double_illuminate on it or an ancestor */
    const Object **interior_at; /* per walk depth: the nearest node with an interior, or NULL */
    int cap_interior;
    int cap_double;
    int cap_depth, cap_hidden;
    /* POV-Ray computes no media inside a non-hollow object: where the scene has media, such
     * objects that rays can enter (light passes their surface, or the eye is inside) become
     * containers that block */
    bool find_blockers;
    Vec3 eye;
    bool *blocker_at; /* per walk depth: it or an ancestor blocks */
    int cap_blocker;
    /* containers' condition offsets while the array may still move (pointers set at the end) */
    int *container_conditions;
    int cap_container_conditions;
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
    return o->has_interior && o->interior.n_media > 0 && o->hollow; /* object_shows_media's */
}

static bool tree_passes_light(const Object *o)
{
    if (!object_is_csg(o->kind)) {
        if (o->kind == OBJECT_MESH) /* its triangles' own textures */
            for (int i = 0; i < o->shape.mesh->n_textures; i++)
                if (texture_passes_light(&o->shape.mesh->textures[i]))
                    return true;
        return o->texture && texture_passes_light(o->texture);
    }
    for (int i = 0; i < o->n_children; i++)
        if (tree_passes_light(&o->children[i]))
            return true;
    return false;
}

/* A node that may hold a stretch of a path: one with an inside that light enters, or that
 * holds the eye. */
static bool may_be_entered(const Builder *b, const CsgVisit *v)
{
    const Object *o = v->object;
    if (object_is_flat(o))
        return false;
    return tree_passes_light(o) ||
           (object_inside(o, b->eye) && conditions_hold(v->conditions, v->n_conditions, b->eye));
}

static int add_container(Builder *b, const CsgVisit *v, bool blocks)
{
    World *w = b->w;
    const Object *o = v->object;
    w->containers = grow(w->containers, &b->cap_containers, w->n_containers + 1, sizeof(Container));
    b->container_conditions = grow(b->container_conditions, &b->cap_container_conditions,
                                   w->n_containers + 1, sizeof(int));
    Container *c = &w->containers[w->n_containers];
    memset(c, 0, sizeof *c);
    c->object = o;
    c->n_conditions = v->n_conditions;
    b->container_conditions[w->n_containers] = prim_list_keep_conditions(&w->leaves, v);
    c->bounded = v->bounded;
    c->lo = v->lo;
    c->hi = v->hi;
    c->blocks = blocks;
    c->first_medium = w->n_media;
    c->n_media = blocks ? 0 : o->interior.n_media;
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

/* One node of a top-level object's tree: a container when it holds media, a primitive when
 * it is a leaf (and an area light when it glows and is a sphere). */
static void visit_node(void *ctx, const CsgVisit *v)
{
    Builder *b = ctx;
    World *w = b->w;
    const Object *o = v->object;
    b->container_at = grow(b->container_at, &b->cap_depth, v->depth + 1, sizeof(int));
    int container = v->depth > 0 ? b->container_at[v->depth - 1] : -1;
    if (has_media(o))
        container = add_container(b, v, false);
    b->container_at[v->depth] = container;
    b->blocker_at = grow(b->blocker_at, &b->cap_blocker, v->depth + 1, sizeof(bool));
    bool blocked = v->depth > 0 && b->blocker_at[v->depth - 1];
    if (b->find_blockers && !blocked && !o->hollow && may_be_entered(b, v)) {
        add_container(b, v, true);
        blocked = true;
    }
    b->blocker_at[v->depth] = blocked;
    b->hidden_at = grow(b->hidden_at, &b->cap_hidden, v->depth + 1, sizeof(unsigned));
    unsigned hidden =
        (v->depth > 0 ? b->hidden_at[v->depth - 1] : 0) | (o->no_shadow ? HIDDEN_FROM_SHADOWS : 0) |
        (o->no_image ? HIDDEN_FROM_CAMERA : 0) | (o->no_reflection ? HIDDEN_FROM_REFLECTIONS : 0);
    b->hidden_at[v->depth] = hidden; /* a CSG's flags are its members' (POV-Ray's) */
    b->double_at = grow(b->double_at, &b->cap_double, v->depth + 1, sizeof(bool));
    bool twice = (v->depth > 0 && b->double_at[v->depth - 1]) || o->double_illuminate;
    b->double_at[v->depth] = twice;
    b->interior_at = grow(b->interior_at, &b->cap_interior, v->depth + 1, sizeof(const Object *));
    const Object *inside = o->has_interior ? o : v->depth > 0 ? b->interior_at[v->depth - 1] : NULL;
    b->interior_at[v->depth] = inside;
    if (object_is_csg(o->kind))
        return;
    int index = prim_list_add(&w->leaves, v);
    if (index < 0)
        return; /* world_build reports it */
    Prim *p = &w->leaves.prims[index];
    p->texture = o->texture;
    p->container = container;
    p->hidden = hidden;
    p->double_illuminate = twice;
    bool flat = object_is_flat(o);
    p->interior = inside && !flat ? &inside->interior : NULL;
    p->solid = flat ? NULL : inside ? (const void *)inside : (const void *)o;
    p->ior = inside && !flat ? inside->interior.ior : 1.0;
    if (!flat && p->ior == 1.0 && o->texture->finish.ior > 0) /* POV-Ray's old finish ior */
        p->ior = o->texture->finish.ior;
    p->emissive = texture_emits(o->texture);
    if (o->kind == OBJECT_MESH && o->shape.mesh->tri_texture) {
        /* its triangles' textures, moved as the mesh was after they were given */
        const Mesh *m = o->shape.mesh;
        Texture *own = arena_alloc(&w->arena, (size_t)m->n_textures * sizeof *own);
        if (!own) {
            w->leaves.failed = true; /* world_build reports it */
            return;
        }
        for (int i = 0; i < m->n_textures; i++) {
            own[i] = m->textures[i];
            texture_transform(&own[i], &o->xform.fwd, &o->xform.inv);
            p->emissive = p->emissive || texture_emits(&own[i]);
        }
        p->part_textures = own;
        p->part_texture = m->tri_texture;
    }
    p->clear = !p->emissive && !p->part_textures &&
               !(p->interior && p->interior->fade_distance > 0) &&
               texture_clear(o->texture, w->scene->ambient_light, w->scene->version);
    p->light = -1;
    double scale;
    /* a whole sphere only: a CSG member's light is not all of its surface */
    if (p->emissive && o->kind == OBJECT_SPHERE && v->n_conditions == 0 && !o->inverse &&
        !o->texture->map && o->texture->pigment.kind == PIGMENT_SOLID && /* one colour */
        similarity_radius(&o->xform.fwd, &scale)) {
        w->lights = grow(w->lights, &b->cap_lights, w->n_lights + 1, sizeof(RenderLight));
        RenderLight *l = &w->lights[w->n_lights];
        memset(l, 0, sizeof *l);
        l->type = LIGHTTYPE_SPHERE;
        l->center = affine_point(&o->xform.fwd, o->shape.sphere.center);
        l->radius = o->shape.sphere.radius * scale;
        /* visible radiance: pigment times emission (povray-media-facts 13.2) */
        const Colour *pc = &o->texture->pigment.colour[0];
        const Rgb *e = &o->texture->finish.emission;
        double opacity = fmin(1.0, fmax(0.0, 1 - pc->filter - pc->transmit));
        l->radiance =
            (Col){{pc->r * e->r * opacity, pc->g * e->g * opacity, pc->b * e->b * opacity}};
        l->prim = index;
        l->lights_media = l->casts_shadows = true;
        p->light = w->n_lights++;
    }
}

static bool needs_grid(const MediumModel *m)
{
    return !m->homogeneous && m->media->majorant <= 0;
}

/* A majorant grid over each container's box, for media whose density varies; coarser for all
 * when at `cells` they would take more than grid_mib MiB. */
static void build_grids(World *w, int cells, int grid_mib)
{
    size_t n = 0;
    for (int c = 0; c < w->n_containers; c++)
        for (int i = 0; w->containers[c].bounded && i < w->containers[c].n_media; i++)
            n += needs_grid(&w->media[w->containers[c].first_medium + i]);
    const double cell_bytes = 2 * sizeof(Col); /* the majorant and the control */
    double budget = (double)grid_mib * (1 << 20);
    while (cells > 1 && (double)n * cells * cells * cells * cell_bytes > budget)
        cells--;
    w->grid_cells = cells;
    for (int c = 0; c < w->n_containers; c++) {
        const Container *ct = &w->containers[c];
        if (!ct->bounded)
            continue;
        Vec3 lo = ct->lo, hi = ct->hi;
        for (int i = 0; i < ct->n_media; i++) {
            MediumModel *m = &w->media[ct->first_medium + i];
            if (needs_grid(m) && (m->grid = majorant_grid_build(m, lo, hi, cells)) != NULL)
                w->n_grids++;
        }
    }
}

/* Containment queries go through a BVH of the containers' boxes (a scene of many lamps or
 * smoke puffs asks it at every ray segment). */
static bool build_container_bvh(World *w)
{
    int n = w->n_containers;
    Vec3 *lo = malloc((size_t)(n + 1) * sizeof *lo), *hi = malloc((size_t)(n + 1) * sizeof *hi);
    int *ids = malloc((size_t)(n + 1) * sizeof *ids);
    w->unbounded_containers = malloc((size_t)(n + 1) * sizeof(int));
    bool ok = lo && hi && ids && w->unbounded_containers;
    if (ok) {
        int k = 0;
        for (int i = 0; i < n; i++) {
            const Container *c = &w->containers[i];
            if (c->bounded)
                lo[k] = c->lo, hi[k] = c->hi, ids[k++] = i;
            else
                w->unbounded_containers[w->n_unbounded_containers++] = i;
        }
        ok = bvh_build(&w->container_bvh, lo, hi, ids, k);
    }
    free(lo);
    free(hi);
    free(ids);
    return ok;
}

World *world_build(const Scene *s, int grid_cells, int grid_mib)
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
    w->n_pov_lights = w->n_lights;
    b.find_blockers = s->n_atmosphere > 0;
    for (int i = 0; i < s->n_objects && !b.find_blockers; i++)
        b.find_blockers = object_shows_media(&s->objects[i]);
    b.eye = s->camera.location;
    for (int i = 0; i < s->n_objects; i++) {
        b.object = i;
        if (!csg_walk(&s->objects[i], visit_node, &b))
            w->leaves.failed = true;
    }
    bool built = prim_list_finish(&w->leaves);
    w->prims = w->leaves.prims;
    w->n_prims = w->leaves.n;
    for (int i = 0; i < w->n_containers && built; i++)
        w->containers[i].conditions = w->leaves.conditions + b.container_conditions[i];
    free(b.container_conditions);
    free(b.container_at);
    free(b.hidden_at);
    free(b.double_at);
    free(b.interior_at);
    free(b.blocker_at);
    if (!built || !geometry_build(&w->geometry, w->prims, w->n_prims) || !build_container_bvh(w)) {
        world_free(w);
        return NULL;
    }
    w->first_atmosphere = w->n_media;
    w->n_atmosphere = s->n_atmosphere;
    w->media = grow(w->media, &b.cap_media, w->n_media + s->n_atmosphere, sizeof(MediumModel));
    for (int i = 0; i < s->n_atmosphere; i++) {
        MediumModel *m = &w->media[w->n_media++];
        medium_prepare(&s->atmosphere[i], m);
        snprintf(m->label, sizeof m->label, "atmospheric media %d", i + 1);
        /* no box holds it: a varying atmosphere is bounded segment by segment along rays */
        m->segmented = !m->homogeneous;
    }
    if (grid_cells > 0)
        build_grids(w, grid_cells, grid_mib);
    w->background = (Col){{s->background.r, s->background.g, s->background.b}};
    w->background_light = -1;
    if (s->sky.n_pigments > 0) {
        w->lights = grow(w->lights, &b.cap_lights, w->n_lights + 1, sizeof(RenderLight));
        RenderLight *l = &w->lights[w->n_lights];
        memset(l, 0, sizeof *l);
        l->prim = -1;
        l->lights_media = l->casts_shadows = true;
        if (!sky_light_build(l, s)) {
            world_free(w);
            return NULL;
        }
        w->background_light = w->n_lights++;
    } else if (!is_black((Rgb){s->background.r, s->background.g, s->background.b})) {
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
    geometry_free(&w->geometry);
    bvh_free(&w->container_bvh);
    free(w->unbounded_containers);
    free(w->containers);
    prim_list_free(&w->leaves);
    for (int i = 0; i < w->n_media; i++)
        majorant_grid_free(w->media[i].grid);
    free(w->media);
    arena_free(&w->arena);
    for (int i = 0; i < w->n_lights; i++)
        free(w->lights[i].sky);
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

typedef struct MediaQuery {
    const World *w;
    Vec3 p;
    ActiveMedia *out;
    bool blocked;
} MediaQuery;

static bool add_if_inside(void *ctx, int c)
{
    MediaQuery *q = ctx;
    const Container *ct = &q->w->containers[c];
    if (object_inside(ct->object, q->p) &&
        conditions_hold(ct->conditions, ct->n_conditions, q->p)) {
        q->blocked |= ct->blocks;
        for (int i = 0; i < ct->n_media; i++)
            add_medium(q->out, &q->w->media[ct->first_medium + i]);
    }
    return q->blocked; /* every container that holds p adds its media, unless one blocks */
}

void world_media_at(const World *w, Vec3 p, ActiveMedia *out)
{
    out->n = 0;
    out->majorant = (Col){{0, 0, 0}};
    MediaQuery q = {w, p, out, false};
    for (int i = 0; i < w->n_unbounded_containers && !q.blocked; i++)
        add_if_inside(&q, w->unbounded_containers[i]);
    if (!q.blocked)
        bvh_point(&w->container_bvh, p, add_if_inside, &q);
    if (q.blocked) {
        out->n = 0;
        out->majorant = (Col){{0, 0, 0}};
        return;
    }
    for (int i = 0; i < w->n_atmosphere; i++) /* POV-Ray's atmosphere fills containers too */
        add_medium(out, &w->media[w->first_atmosphere + i]);
}
