/* scene.c: the life of a Scene (see scene.h). Never parses, never renders. */
#include "config.h"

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
        total += o[i].kind == OBJECT_UNION ? count_primitives(o[i].children, o[i].n_children) : 1;
    return total;
}

int scene_count_primitives(const Scene *scene)
{
    return count_primitives(scene->objects, scene->n_objects);
}
