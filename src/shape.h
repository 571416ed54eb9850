/* shape.h: the primitive shapes, each family in its own shape_*.c, all behind one table.
 *
 * Everything here works in the object's own space (scene.h's shape structs); geometry.c
 * takes rays there and back. A hit's t is measured along the object-space direction as given
 * (not renormalised), so it stays the world distance. Nothing here allocates or shades. */
#ifndef NR_SHAPE_H
#define NR_SHAPE_H

#include <stdbool.h>

#include "scene.h"

/* How far outside its edges (in barycentric units) a triangle still counts as hit: a ray
 * through a shared edge or corner of a mesh then meets one of the triangles, never neither
 * (rounding would otherwise let it slip between them). */
#define TRIANGLE_SLACK 1e-9

typedef struct ShapeOps {
    /* The smallest t in (t_min, t_max) where ro + t rd meets the surface, and the normal there
     * (object space, any length, pointing out of the shape; for flat shapes, which have no
     * inside, their own fixed side, as POV-Ray's trace() reports it). */
    bool (*hit)(const Object *o, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t, Vec3 *n);
    /* Whether object-space p is inside (POV-Ray's rule: flat shapes have no inside). */
    bool (*inside)(const Object *o, Vec3 p);
    /* An object-space box holding the shape; false when it is unbounded (a plane). */
    bool (*bounds)(const Object *o, Vec3 *lo, Vec3 *hi);
} ShapeOps;

/* The operations of a primitive kind; NULL for CSG kinds (shape.c). */
const ShapeOps *shape_ops(ObjectKind kind);
/* A world box holding a primitive (not CSG) object: its own box through its transform, corner
 * by corner; false for a plane or anything else unbounded (shape.c). */
bool shape_world_bounds(const Object *o, Vec3 *lo, Vec3 *hi);

/* The families: shape_basic.c (sphere, box, plane, cylinder, cone, disc, triangle),
 * shape_poly.c (torus, ovus; poly, cubic, quartic and quadric), shape_polygon.c,
 * shape_isosurface.c, shape_sweep.c (prism, text), shape_revolve.c (lathe, sor),
 * shape_heightfield.c, shape_parametric.c, shape_mesh.c. */
extern const ShapeOps shape_basic_ops;
extern const ShapeOps shape_torus_ops;
extern const ShapeOps shape_ovus_ops;
extern const ShapeOps shape_poly_ops;
extern const ShapeOps shape_polygon_ops;
extern const ShapeOps shape_isosurface_ops;
extern const ShapeOps shape_sweep_ops;
extern const ShapeOps shape_lathe_ops;
extern const ShapeOps shape_sor_ops;
extern const ShapeOps shape_heightfield_ops;
extern const ShapeOps shape_parametric_ops;
extern const ShapeOps shape_mesh_ops;

/* A mesh's nearest hit in (t_min, t_max) (shape_mesh.c): its t, normal (as ShapeOps.hit's),
 * which triangle it is and (w not NULL) its corners' weights there. */
bool mesh_hit(const Mesh *m, Vec3 ro, Vec3 rd, double t_min, double t_max, double *t, Vec3 *n,
              int *tri, double *w);
/* The surface's (u, v) on triangle tri at corner weights w: its corners' uv interpolated, or
 * POV-Ray's (0, 0) without uv_vectors. False for no triangle. */
bool mesh_uv(const Mesh *m, int tri, const double w[3], double *u, double *v);
/* Whether p is inside the mesh: false without an inside_vector (shape_mesh.c). */
bool mesh_inside(const Mesh *m, Vec3 p);
/* The triangle's geometric normal (not unit): POV-Ray's, or turned out of the mesh once
 * Mesh.outward says which way that is. */
Vec3 mesh_triangle_normal(const Mesh *m, int tri);

/* A ray against the triangle a b c (Moller-Trumbore, with TRIANGLE_SLACK): its t in (t_min,
 * t_max) and the barycentric u (towards b) and w (towards c); false when it misses. */
bool shape_ray_triangle(Vec3 ro, Vec3 rd, Vec3 a, Vec3 b, Vec3 c, double t_min, double t_max,
                        double *t, double *u, double *w);

/* The real roots of c[0] + c[1] t + ... + c[n] t^n (n <= 7) in (a, b), ascending, each
 * isolated between critical points and polished (shape_poly.c); returns how many. */
int shape_real_roots(const double *c, int n, double a, double b, double *out);

/* Whether the outline segment crosses the ray from (u, v) towards +u an odd number of times,
 * counting its t in [0, 1) so that a shared end counts once (shape_sweep.c). */
bool shape_segment_crosses(const Segment2 *s, double u, double v);

/* How many coefficients a polynomial of this order has (shape_poly.c). */
int shape_poly_terms(int order);

/* Real roots of a t^2 + 2 b t + c = 0 in ascending order; false if none (shared by the
 * quadratic families). */
bool solve_quadratic(double a, double b, double c, double *t0, double *t1);

#endif
