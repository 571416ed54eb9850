/* shape.c: the table behind shape.h: which family answers for each primitive kind, and a
 * primitive's box in world space. Never traces a ray. */
#include "config.h"

#include "shape.h"

#include <math.h>

const ShapeOps *shape_ops(ObjectKind kind)
{
    switch (kind) {
    case OBJECT_SPHERE:
    case OBJECT_BOX:
    case OBJECT_PLANE:
    case OBJECT_CYLINDER:
    case OBJECT_CONE:
    case OBJECT_DISC:
    case OBJECT_TRIANGLE:
        return &shape_basic_ops;
    case OBJECT_TORUS:
        return &shape_torus_ops;
    case OBJECT_OVUS:
        return &shape_ovus_ops;
    case OBJECT_QUADRIC:
    case OBJECT_POLY:
        return &shape_poly_ops;
    case OBJECT_POLYGON:
        return &shape_polygon_ops;
    case OBJECT_ISOSURFACE:
        return &shape_isosurface_ops;
    case OBJECT_PRISM:
    case OBJECT_TEXT:
        return &shape_sweep_ops;
    case OBJECT_LATHE:
        return &shape_lathe_ops;
    case OBJECT_SOR:
        return &shape_sor_ops;
    case OBJECT_HEIGHT_FIELD:
        return &shape_heightfield_ops;
    case OBJECT_PARAMETRIC:
        return &shape_parametric_ops;
    case OBJECT_MESH:
        return &shape_mesh_ops;
    default:
        return NULL;
    }
}

bool shape_world_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    const ShapeOps *ops = shape_ops(o->kind);
    Vec3 a, b;
    if (!ops || !ops->bounds(o, &a, &b))
        return false;
    /* the object-space box through the transform: the bounding box of its corners */
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int c = 0; c < 8; c++) {
        Vec3 p = affine_point(&o->xform.fwd,
                              v3(c & 1 ? b.x : a.x, c & 2 ? b.y : a.y, c & 4 ? b.z : a.z));
        *lo = v3(fmin(lo->x, p.x), fmin(lo->y, p.y), fmin(lo->z, p.z));
        *hi = v3(fmax(hi->x, p.x), fmax(hi->y, p.y), fmax(hi->z, p.z));
    }
    return true;
}
