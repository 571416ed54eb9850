/* scene.c: the life of a Scene (see scene.h). Never parses, never renders. */
#include "config.h"

#include <math.h>

#include "scene.h"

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

Colour pigment_colour(const Pigment *pig, Vec3 world)
{
    if (pig->kind == PIGMENT_SOLID)
        return pig->colour[0];
    Vec3 p = affine_point(&pig->xform.inv, world);
    long parity = (long)(floor(p.x + 1e-9) + floor(p.y + 1e-9) + floor(p.z + 1e-9));
    return pig->colour[parity & 1];
}

const char *object_kind_name(ObjectKind kind)
{
    static const char *const names[] = {
        "sphere", "box",     "plane", "cylinder", "cone",  "disc",         "triangle",
        "torus",  "quadric", "poly",  "polygon",  "isosurface", "prism", "text", "lathe", "sor", "height_field", "ovus", "parametric", "union", "merge",
        "intersection", "difference"};
    return (unsigned)kind < sizeof names / sizeof *names ? names[kind] : "object";
}
