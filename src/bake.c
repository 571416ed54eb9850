/* bake.c: nullray bake-vdb (see bake.h). */
#include "config.h"

#include "bake.h"

#include <math.h>
#include <stdlib.h>

#include "csg.h"
#include "shim_vdb.h"
#include "world.h"

enum { MAX_BAKE_VOXELS = 1 << 28 };

int bake_vdb(const Scene *scene, const char *path, double voxel, FILE *log)
{
    World *w = world_build(scene, 0, 0);
    if (!w) {
        fputs("nullray: out of memory building the scene\n", log);
        return 1;
    }
    const Container *ct = NULL;
    const MediumModel *m = NULL;
    for (int c = 0; c < w->n_containers && !m; c++)
        if (w->containers[c].bounded && w->containers[c].n_media > 0) {
            ct = &w->containers[c];
            m = &w->media[ct->first_medium];
        }
    if (!m) {
        fputs("nullray: bake-vdb: the scene has no medium inside a bounded object\n", log);
        world_free(w);
        return 2;
    }
    Vec3 size = v3_sub(ct->hi, ct->lo);
    double longest = fmax(size.x, fmax(size.y, size.z));
    if (!(voxel > 0))
        voxel = longest / 128;
    double n[3] = {ceil(size.x / voxel), ceil(size.y / voxel), ceil(size.z / voxel)};
    if (!(n[0] * n[1] * n[2] <= MAX_BAKE_VOXELS)) {
        fprintf(log, "nullray: bake-vdb: %.0f x %.0f x %.0f voxels are too many (at most %d)\n",
                n[0], n[1], n[2], MAX_BAKE_VOXELS);
        world_free(w);
        return 2;
    }
    int nx = (int)fmax(n[0], 1), ny = (int)fmax(n[1], 1), nz = (int)fmax(n[2], 1);
    float *v = malloc((size_t)nx * ny * nz * sizeof *v);
    if (!v) {
        fputs("nullray: bake-vdb: out of memory for the voxels\n", log);
        world_free(w);
        return 1;
    }
    /* voxel centres half a voxel in from the box's corner */
    double origin[3] = {ct->lo.x + voxel / 2, ct->lo.y + voxel / 2, ct->lo.z + voxel / 2};
    bool grey = true;
    for (int k = 0; k < nz; k++)
        for (int j = 0; j < ny; j++)
            for (int i = 0; i < nx; i++) {
                Vec3 p = v3(origin[0] + voxel * i, origin[1] + voxel * j, origin[2] + voxel * k);
                /* the medium is there only inside its container: a mesh's fog volume */
                bool in = object_inside(ct->object, p) &&
                          conditions_hold(ct->conditions, ct->n_conditions, p);
                Col d = in ? medium_density(m, p) : (Col){{0, 0, 0}};
                grey = grey && d.v[0] == d.v[1] && d.v[1] == d.v[2];
                double mean = (d.v[0] + d.v[1] + d.v[2]) / 3;
                v[((size_t)k * ny + j) * nx + i] = isfinite(mean) ? (float)mean : 0.0f;
            }
    if (!grey)
        fprintf(log,
                "nullray: bake-vdb: warning: %s has a coloured density: the grid holds the "
                "mean of its channels\n",
                m->label);
    char err[512];
    int status = 0;
    if (!shim_vdb_write(path, v, nx, ny, nz, origin, voxel, err, sizeof err)) {
        fprintf(log, "nullray: cannot write '%s': %s\n", path, err);
        status = 1;
    } else {
        fprintf(log, "nullray: bake-vdb: %s as %d x %d x %d voxels of %g into %s\n", m->label, nx,
                ny, nz, voxel, path);
    }
    free(v);
    world_free(w);
    return status;
}
