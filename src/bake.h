/* bake.h: a scene's first medium in a bounded object, sampled at voxel centres over the
 * object's box (zero where the object does not hold them), written as an OpenVDB fog volume
 * (nullray bake-vdb): VDB inputs for the tests and benches made from nullray's own density
 * functions, a mesh's fog volume (a constant medium in a closed mesh), and a way to hand a
 * procedural cloud to other tools. Never renders. */
#ifndef NR_BAKE_H
#define NR_BAKE_H

#include <stdio.h>

#include "scene.h"

/* Bakes into path with voxels of size voxel (0: the box's longest side over 128). Returns 0,
 * or 2 with a message on log when the scene has no medium in a bounded object, or 1 when
 * the file cannot be written. */
int bake_vdb(const Scene *scene, const char *path, double voxel, FILE *log);

#endif
