/* shape_heightfield.c: POV-Ray's height field, a grid of heights drawn as two triangles a
 * cell (the cell's diagonal from (x+1, z) to (x, z+1), as POV-Ray splits it), walked cell by
 * cell along the ray (Amanatides and Woo's grid traversal, 1987) so that a ray pays only for
 * the cells it crosses, and a cell whose heights the ray passes above or below costs two
 * comparisons. Works in grid units (x and z in cells, y in POV-Ray's 16-bit height units);
 * normals are POV-Ray's: the triangle's, or for smooth fields its vertex normals blended
 * bilinearly across the cell. Object space only; never allocates. */
#include "config.h"

#include <math.h>

#include "shape.h"

/* POV-Ray's HFIELD_OFFSET: its box reaches this far (in height units) past the heights */
#define HF_OFFSET 0.001

static double height_at(const Object *o, int x, int z)
{
    return o->shape.hf.height[(size_t)z * o->shape.hf.w + x];
}

/* Grid units to object space and back: the unit cube. */
static Vec3 grid_scale(const Object *o)
{
    return v3(o->shape.hf.w - 1, 65536.0, o->shape.hf.h - 1);
}

/* The ray against triangle a b c: t in (t_min, best). */
static bool triangle(Vec3 ro, Vec3 rd, Vec3 a, Vec3 b, Vec3 c, double t_min, double best, double *t)
{
    double u, w;
    return shape_ray_triangle(ro, rd, a, b, c, t_min, best, t, &u, &w);
}

/* The normal at grid point (gx, gz) of cell (i, j), in object space. */
static Vec3 cell_normal(const Object *o, int i, int j, double gx, double gz, bool lower)
{
    Vec3 s = grid_scale(o);
    double x = gx - i, z = gz - j;
    if (o->shape.hf.normal) {
        /* POV-Ray blends the corners' normals in world space, each made unit there: so do
         * that, and hand back the object-space normal whose world normal is the blend (the
         * world normal of n is inv^T n, so that is fwd^T of the blend) */
        const Affine *inv = &o->xform.inv, *fwd = &o->xform.fwd;
        Vec3 n[4];
        for (int k = 0; k < 4; k++) {
            const float *c =
                &o->shape.hf.normal[3 * ((size_t)(j + (k >> 1)) * o->shape.hf.w + i + (k & 1))];
            Vec3 a = v3(c[0] * s.x, c[1] * s.y, c[2] * s.z);
            n[k] = v3_normalize(v3(inv->m[0][0] * a.x + inv->m[1][0] * a.y + inv->m[2][0] * a.z,
                                   inv->m[0][1] * a.x + inv->m[1][1] * a.y + inv->m[2][1] * a.z,
                                   inv->m[0][2] * a.x + inv->m[1][2] * a.y + inv->m[2][2] * a.z));
        }
        double u = 1 - x, v = 1 - z;
        Vec3 w = v3_add(v3_scale(v3_add(v3_scale(n[0], u), v3_scale(n[1], x)), v),
                        v3_scale(v3_add(v3_scale(n[2], u), v3_scale(n[3], x)), z));
        return v3(fwd->m[0][0] * w.x + fwd->m[1][0] * w.y + fwd->m[2][0] * w.z,
                  fwd->m[0][1] * w.x + fwd->m[1][1] * w.y + fwd->m[2][1] * w.z,
                  fwd->m[0][2] * w.x + fwd->m[1][2] * w.y + fwd->m[2][2] * w.z);
    }
    Vec3 g;
    if (lower) {
        double y1 = height_at(o, i, j), y2 = height_at(o, i + 1, j), y3 = height_at(o, i, j + 1);
        g = v3(y1 - y2, 1, y1 - y3);
    } else {
        double y1 = height_at(o, i + 1, j + 1), y2 = height_at(o, i, j + 1),
               y3 = height_at(o, i + 1, j);
        g = v3(y2 - y1, 1, y3 - y1);
    }
    return v3(g.x * s.x, g.y * s.y, g.z * s.z); /* normals take the inverse transpose */
}

/* The two triangles of cell (i, j): the nearer hit in (t_min, *best). */
static bool cell_hit(const Object *o, int i, int j, Vec3 ro, Vec3 rd, double t_min, double *best,
                     Vec3 *n)
{
    double h00 = height_at(o, i, j), h10 = height_at(o, i + 1, j), h01 = height_at(o, i, j + 1),
           h11 = height_at(o, i + 1, j + 1), water = o->shape.hf.water;
    bool found = false;
    double t;
    /* a triangle wholly under water is not drawn (POV-Ray's) */
    if (fmax(h00, fmax(h10, h01)) >= water &&
        triangle(ro, rd, v3(i, h00, j), v3(i + 1, h10, j), v3(i, h01, j + 1), t_min, *best, &t)) {
        Vec3 p = v3_add(ro, v3_scale(rd, t));
        *best = t;
        *n = cell_normal(o, i, j, p.x, p.z, true);
        found = true;
    }
    if (fmax(h11, fmax(h01, h10)) >= water &&
        triangle(ro, rd, v3(i + 1, h11, j + 1), v3(i, h01, j + 1), v3(i + 1, h10, j), t_min, *best,
                 &t)) {
        Vec3 p = v3_add(ro, v3_scale(rd, t));
        *best = t;
        *n = cell_normal(o, i, j, p.x, p.z, false);
        found = true;
    }
    return found;
}

static bool hf_hit(const Object *o, Vec3 ro_obj, Vec3 rd_obj, double t_min, double t_max, double *t,
                   Vec3 *n)
{
    int W = o->shape.hf.w, H = o->shape.hf.h;
    if (W < 2 || H < 2)
        return false;
    Vec3 s = grid_scale(o);
    Vec3 ro = v3(ro_obj.x * s.x, ro_obj.y * s.y, ro_obj.z * s.z);
    Vec3 rd = v3(rd_obj.x * s.x, rd_obj.y * s.y, rd_obj.z * s.z);
    /* the grid's box */
    /* POV-Ray's box: nothing of the field under the water is seen */
    const double lo[3] = {0, fmax(o->shape.hf.min_h, o->shape.hf.water) - HF_OFFSET, 0};
    const double hi[3] = {W - 1, o->shape.hf.max_h + HF_OFFSET, H - 1};
    const double org[3] = {ro.x, ro.y, ro.z}, dir[3] = {rd.x, rd.y, rd.z};
    double ta = t_min, tb = t_max;
    for (int k = 0; k < 3; k++) {
        if (dir[k] == 0) {
            if (org[k] < lo[k] || org[k] > hi[k])
                return false;
            continue;
        }
        double u = (lo[k] - org[k]) / dir[k], v = (hi[k] - org[k]) / dir[k];
        ta = fmax(ta, fmin(u, v));
        tb = fmin(tb, fmax(u, v));
    }
    if (!(ta <= tb))
        return false;
    /* walk the cells from where the ray enters */
    Vec3 p = v3_add(ro, v3_scale(rd, ta));
    int i = (int)floor(p.x), j = (int)floor(p.z);
    i = i < 0 ? 0 : i > W - 2 ? W - 2 : i;
    j = j < 0 ? 0 : j > H - 2 ? H - 2 : j;
    int step_i = rd.x > 0 ? 1 : -1, step_j = rd.z > 0 ? 1 : -1;
    double next_i = rd.x != 0 ? ((i + (rd.x > 0)) - ro.x) / rd.x : INFINITY;
    double next_j = rd.z != 0 ? ((j + (rd.z > 0)) - ro.z) / rd.z : INFINITY;
    double delta_i = rd.x != 0 ? 1 / fabs(rd.x) : INFINITY,
           delta_j = rd.z != 0 ? 1 / fabs(rd.z) : INFINITY;
    double best = tb * (1 + 1e-12) + 1e-12, t_in = ta;
    bool found = false;
    for (int steps = 0; steps < 2 * (W + H) + 4; steps++) {
        double t_out = fmin(fmin(next_i, next_j), tb);
        /* the ray's heights over this cell against the cell's */
        double y0 = ro.y + t_in * rd.y, y1 = ro.y + t_out * rd.y;
        double cmax = fmax(fmax(height_at(o, i, j), height_at(o, i + 1, j)),
                           fmax(height_at(o, i, j + 1), height_at(o, i + 1, j + 1)));
        double cmin = fmin(fmin(height_at(o, i, j), height_at(o, i + 1, j)),
                           fmin(height_at(o, i, j + 1), height_at(o, i + 1, j + 1)));
        double slack = 1e-9 * (1 + fabs(cmax));
        if (!(fmin(y0, y1) > cmax + slack || fmax(y0, y1) < cmin - slack) &&
            cell_hit(o, i, j, ro, rd, t_min, &best, n))
            found = true;
        if (found && best <= t_out * (1 + 1e-12) + 1e-12)
            break; /* nothing in a later cell can be nearer */
        if (t_out >= tb)
            break;
        if (next_i < next_j) {
            i += step_i;
            t_in = next_i;
            next_i += delta_i;
        } else {
            j += step_j;
            t_in = next_j;
            next_j += delta_j;
        }
        if (i < 0 || i > W - 2 || j < 0 || j > H - 2)
            break;
    }
    if (!found || !(best < t_max))
        return false;
    *t = best;
    return true;
}

static bool hf_inside(const Object *o, Vec3 po)
{
    int W = o->shape.hf.w, H = o->shape.hf.h;
    Vec3 s = grid_scale(o);
    Vec3 p = v3(po.x * s.x, po.y * s.y, po.z * s.z);
    double water = o->shape.hf.water;
    if (W < 2 || H < 2 || p.x < 0 || p.x >= W - 1 || p.z < 0 || p.z >= H - 1)
        return false;
    if (p.y >= o->shape.hf.max_h + HF_OFFSET)
        return false;
    if (p.y < water)
        return true;
    int i = (int)p.x, j = (int)p.z;
    i = i > W - 2 ? W - 2 : i;
    j = j > H - 2 ? H - 2 : j;
    double x = p.x - i, z = p.z - j;
    /* below the cell's triangle, each corner raised to the water (POV-Ray's Inside) */
    if (x + z < 1) {
        double y1 = fmax(height_at(o, i, j), water), y2 = fmax(height_at(o, i + 1, j), water),
               y3 = fmax(height_at(o, i, j + 1), water);
        return p.y < y1 + (y2 - y1) * x + (y3 - y1) * z;
    }
    double y1 = fmax(height_at(o, i + 1, j + 1), water), y2 = fmax(height_at(o, i, j + 1), water),
           y3 = fmax(height_at(o, i + 1, j), water);
    return p.y < y1 + (y2 - y1) * (1 - x) + (y3 - y1) * (1 - z);
}

static bool hf_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
    *lo = v3(0, (fmax(o->shape.hf.min_h, o->shape.hf.water) - HF_OFFSET) / 65536.0, 0);
    *hi = v3(1, (o->shape.hf.max_h + HF_OFFSET) / 65536.0, 1);
    return true;
}

const ShapeOps shape_heightfield_ops = {hf_hit, hf_inside, hf_bounds};
