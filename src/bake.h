/* bake.h: a scene's first varying medium sampled at voxel centres over its container's box
 * and written as an OpenVDB fog volume (nullray bake-vdb): VDB inputs for the tests and
 * benches made from nullray's own density functions, and a way to hand a procedural cloud
 * to other tools. Never renders. */
#ifndef NR_BAKE_H
#define NR_BAKE_H

#include <stdio.h>

#include "scene.h"

/* Bakes into path with voxels of size voxel (0: the box's longest side over 128). Returns 0,
 * or 2 with a message on log when the scene has no varying medium in a bounded container,
 * or 1 when the file cannot be written. */
int bake_vdb(const Scene *scene, const char *path, double voxel, FILE *log);

#endif
