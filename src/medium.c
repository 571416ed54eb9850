/* medium.c: media at a point (see medium.h). Pattern formulas and the value wrap are
 * POV-Ray 3.7's (shared docs, povray-media-facts section 5); phase functions are normalised
 * versions of POV-Ray's (section 3). Pure functions of the scene: no tracing, no state. */
#include "config.h"

#include "medium.h"

#include "noise.h"
#include "pattern.h"
#include "sparsegrid.h"

#include <math.h>

static Col col_rgb(Rgb c)
{
    return (Col){{c.r, c.g, c.b}};
}

/* Entries that are densities nest; deeper than this they count as 0 (a density cannot hold
 * itself, so only a scene written to be absurd gets there). */
enum { MAX_DENSITY_NESTING = 16 };

static Col density_max_at(const Density *d, int depth);

/* The largest value a map entry takes, per channel. */
static Col entry_max(const MapEntry *e, int depth)
{
    if (!e->density)
        return col_rgb(e->colour);
    return depth < MAX_DENSITY_NESTING ? density_max_at(e->density, depth + 1) : (Col){{0, 0, 0}};
}

static Col density_max_at(const Density *d, int depth)
{
    if (d->pattern == DENSITY_CONSTANT)
        return col_rgb(d->constant);
    if (d->n_map == 0 && d->pattern == DENSITY_VDB)
        return (Col){{d->grid->max, d->grid->max, d->grid->max}};
    if (d->n_map == 0)
        return (Col){{1.00001, 1.00001, 1.00001}}; /* the wrap keeps values below this */
    Col m = {{0, 0, 0}};
    for (int i = 0; i < d->n_map; i++) {
        Col c = entry_max(&d->map[i], depth);
        for (int k = 0; k < 3; k++)
            m.v[k] = num_max(m.v[k], c.v[k]);
    }
    return m;
}

/* The largest value a density can take, per channel. */
static Col density_max(const Density *d)
{
    return density_max_at(d, 0);
}

void medium_prepare(const Media *m, MediumModel *out)
{
    out->fog = m->fog;
    out->segmented = false; /* world_build decides for atmospheres */
    out->media = m;
    out->sigma_a = col_rgb(m->absorption);
    out->sigma_s = col_rgb(m->scattering);
    out->emission = col_rgb(m->emission);
    out->homogeneous = true;
    Col dmax = {{1, 1, 1}};
    for (int i = 0; i < m->n_density; i++) {
        Col c = density_max(&m->density[i]);
        for (int k = 0; k < 3; k++)
            dmax.v[k] *= num_max(c.v[k], 0.0);
        if (m->density[i].pattern != DENSITY_CONSTANT)
            out->homogeneous = false;
    }
    out->density_constant = dmax; /* exact when homogeneous: constants are their own max */
    out->grid = NULL;
    out->emission_floor = 0;
    out->emits = false;
    for (int k = 0; k < 3; k++) {
        out->sigma_t.v[k] = out->sigma_a.v[k] + m->extinction * out->sigma_s.v[k];
        /* Scattering is sampled at its own rate, so the bound covers sigma_a + sigma_s; with
         * extinction < 1 it also leaves room for null events, whose weight (sigma_maj -
         * sigma_t) is then positive and must keep a positive probability. */
        double excess = m->extinction < 1 ? (1 - m->extinction) * out->sigma_s.v[k] : 0;
        out->sigma_bound.v[k] = num_max(
            0.0, num_max(out->sigma_t.v[k], out->sigma_a.v[k] + out->sigma_s.v[k] + excess));
        out->majorant.v[k] = out->sigma_bound.v[k] * dmax.v[k];
        if (m->majorant > 0)
            out->majorant.v[k] = m->majorant; /* the user's bound, checked like any other */
        if (out->emission.v[k] != 0 && dmax.v[k] > 0)
            out->emits = true;
    }
}

void medium_emission_floor(MediumModel *m, double floor)
{
    /* Emission is scored at tentative collisions (ns-mis-design 1.6): a medium that emits
     * but hardly extinguishes needs collisions all the same. Any majorant above sigma_t is
     * valid, so raising it costs null collisions, never correctness. */
    if (!m->emits)
        return;
    m->emission_floor = floor;
    for (int k = 0; k < 3; k++)
        m->majorant.v[k] = num_max(m->majorant.v[k], floor);
}

/* POV-Ray's wrap of a pattern value into [0, 1.00001). */
static double wrap(double v, bool fold_above_one)
{
    if (fold_above_one && v > 1.0)
        v = fmod(v, 1.0);
    v = fmod(v, 1.00001);
    if (v < 0)
        v -= floor(v);
    return v;
}

static double voxel_at(const Voxels *v, int i, int j, int k)
{
    return v->value[((size_t)k * v->ny + j) * v->nx + i];
}

/* Catmull-Rom through four samples at t in [0, 1] between the middle two (POV-Ray's tricubic
 * density_file interpolation has this form). */
static double cubic(double t, double fa, double fb, double fc, double fd)
{
    double b = (fc - fa) * 0.5, d = (fd - fb) * 0.5;
    double e = 2.0 * (fb - fc) + b + d, f = -3.0 * (fb - fc) - 2.0 * b - d;
    return ((e * t + f) * t + b) * t + fb;
}

/* Tricubic over the 4 x 4 x 4 voxels around the cell, indices wrapping as POV-Ray's do. */
static double voxel_tricubic(const Voxels *v, int i, int j, int k, double a, double b, double c)
{
    double plane[4];
    for (int dz = 0; dz < 4; dz++) {
        int kk = ((k + dz - 1) % v->nz + v->nz) % v->nz;
        double row[4];
        for (int dy = 0; dy < 4; dy++) {
            int jj = ((j + dy - 1) % v->ny + v->ny) % v->ny;
            double s[4];
            for (int dx = 0; dx < 4; dx++)
                s[dx] = voxel_at(v, ((i + dx - 1) % v->nx + v->nx) % v->nx, jj, kk);
            row[dy] = cubic(a, s[0], s[1], s[2], s[3]);
        }
        plane[dz] = cubic(b, row[0], row[1], row[2], row[3]);
    }
    return cubic(c, plane[0], plane[1], plane[2], plane[3]);
}

/* POV-Ray's df3 sampling: the grid fills [0, 1)^3 (0 outside); interpolate 0 takes voxel
 * floor(q n), interpolate 1 is trilinear with voxel i at q = i / n and the upper neighbour
 * index taken modulo n, as POV-Ray does. */
static double voxel_value(const Density *d, Vec3 p)
{
    const Voxels *v = d->voxels;
    if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1 && p.z >= 0 && p.z < 1))
        return 0;
    double fx = p.x * v->nx, fy = p.y * v->ny, fz = p.z * v->nz;
    int i = (int)fx, j = (int)fy, k = (int)fz;
    i = i >= v->nx ? v->nx - 1 : i;
    j = j >= v->ny ? v->ny - 1 : j;
    k = k >= v->nz ? v->nz - 1 : k;
    if (d->interpolate == 0)
        return voxel_at(v, i, j, k);
    double a = fx - i, b = fy - j, c = fz - k;
    if (d->interpolate == 2)
        return voxel_tricubic(v, i, j, k, a, b, c);
    int i1 = (i + 1) % v->nx, j1 = (j + 1) % v->ny, k1 = (k + 1) % v->nz;
    double c00 = voxel_at(v, i, j, k) * (1 - a) + voxel_at(v, i1, j, k) * a;
    double c10 = voxel_at(v, i, j1, k) * (1 - a) + voxel_at(v, i1, j1, k) * a;
    double c01 = voxel_at(v, i, j, k1) * (1 - a) + voxel_at(v, i1, j, k1) * a;
    double c11 = voxel_at(v, i, j1, k1) * (1 - a) + voxel_at(v, i1, j1, k1) * a;
    return (c00 * (1 - b) + c10 * b) * (1 - c) + (c01 * (1 - b) + c11 * b) * c;
}

/* The largest voxel that sampling anywhere in the box can touch. */
static double voxel_bound(const Density *d, Vec3 lo, Vec3 hi)
{
    const Voxels *v = d->voxels;
    if (hi.x < 0 || hi.y < 0 || hi.z < 0 || lo.x >= 1 || lo.y >= 1 || lo.z >= 1)
        return 0;
    int n[3] = {v->nx, v->ny, v->nz}, a[3], b[3];
    double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
    bool wraps = false;
    /* tricubic reaches one voxel further on each side, and overshoots: Catmull-Rom weights
     * sum to at most 1.25 in absolute value per axis */
    int reach = d->interpolate == 2 ? 2 : d->interpolate;
    double overshoot = d->interpolate == 2 ? 1.25 * 1.25 * 1.25 : 1.0;
    for (int t = 0; t < 3; t++) {
        a[t] = (int)floor(num_max(0.0, l[t]) * n[t]) - (d->interpolate == 2 ? 1 : 0);
        if (a[t] < 0) {
            wraps = wraps || d->interpolate == 2;
            a[t] = 0;
        }
        b[t] = (int)floor(num_min(h[t], 1.0) * n[t]) + reach;
        a[t] = a[t] < 0 ? 0 : a[t] >= n[t] ? n[t] - 1 : a[t];
        if (b[t] >= n[t]) {
            wraps = wraps || d->interpolate; /* the upper neighbour wraps to index 0 */
            b[t] = n[t] - 1;
        }
    }
    if (wraps || (size_t)(b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1) > 1u << 20)
        return v->max * overshoot;
    double m = 0;
    for (int k = a[2]; k <= b[2]; k++)
        for (int j = a[1]; j <= b[1]; j++)
            for (int i = a[0]; i <= b[0]; i++)
                m = num_max(m, voxel_at(v, i, j, k));
    return m * overshoot * (1 + 1e-12);
}

static double density_pattern_value(const Density *d, Vec3 p)
{
    switch (d->pattern) {
    case DENSITY_SPHERICAL:
        return pattern_shape(PAT_SPHERICAL, d->gradient, p);
    case DENSITY_BOXED:
        return pattern_shape(PAT_BOXED, d->gradient, p);
    case DENSITY_CYLINDRICAL:
        return pattern_shape(PAT_CYLINDRICAL, d->gradient, p);
    case DENSITY_PLANAR:
        return pattern_shape(PAT_PLANAR, d->gradient, p);
    case DENSITY_GRADIENT:
        return pattern_shape(PAT_GRADIENT, d->gradient, p);
    case DENSITY_FUNCTION: {
        double args[3] = {p.x, p.y, p.z};
        return program_eval(d->function, args);
    }
    case DENSITY_BOZO:
        return pattern_shape(PAT_BOZO, d->gradient, p);
    case DENSITY_DF3:
        return voxel_value(d, p);
    case DENSITY_VDB:
        return sparse_grid_sample(d->grid, p);
    case DENSITY_PATTERN:
        return pattern_value(&d->pat, p);
    case DENSITY_GROUND_FOG: {
        double h = (v3_dot(p, d->gradient) - d->fog_offset) / d->fog_alt;
        return h <= 0 ? 1 : 1 / (1 + h * h);
    }
    case DENSITY_CONSTANT:
        break;
    }
    return 0;
}

static Col density_colour_at(const Density *d, Vec3 world, int depth);

/* A map entry's value at p of the map's space. */
static Col entry_colour(const MapEntry *e, Vec3 p, int depth)
{
    if (!e->density)
        return col_rgb(e->colour);
    return depth < MAX_DENSITY_NESTING ? density_colour_at(e->density, p, depth + 1)
                                       : (Col){{0, 0, 0}};
}

static Col density_colour(const Density *d, Vec3 world)
{
    return density_colour_at(d, world, 0);
}

static Col density_colour_at(const Density *d, Vec3 world, int depth)
{
    if (d->pattern == DENSITY_CONSTANT)
        return col_rgb(d->constant);
    Vec3 p = affine_point(&d->xform.inv, world), at = p; /* entries: before the turbulence */
    if (d->turbulence.x != 0 || d->turbulence.y != 0 || d->turbulence.z != 0) {
        double t[3];
        turbulence3(p.x, p.y, p.z, d->octaves, d->omega, d->lambda, t);
        p = v3(p.x + d->turbulence.x * t[0], p.y + d->turbulence.y * t[1],
               p.z + d->turbulence.z * t[2]);
    }
    double v = density_pattern_value(d, p);
    if (!isfinite(v))
        v = 0; /* a function that is undefined here gives no medium, never NaN */
    if (d->pattern != DENSITY_VDB) /* a VDB's values are densities, not POV-Ray pattern values */
        v = wrap(v, d->pattern == DENSITY_FUNCTION || d->pattern == DENSITY_GRADIENT);
    if (d->n_map == 0)
        return (Col){{v, v, v}};
    const MapEntry *e = d->map;
    if (v <= e[0].value)
        return entry_colour(&e[0], at, depth);
    for (int i = 1; i < d->n_map; i++) {
        if (v <= e[i].value) {
            double span = e[i].value - e[i - 1].value;
            double f = span > 0 ? (v - e[i - 1].value) / span : 1.0;
            Col a = f < 1 ? entry_colour(&e[i - 1], at, depth) : (Col){{0, 0, 0}};
            Col b = f > 0 ? entry_colour(&e[i], at, depth) : (Col){{0, 0, 0}};
            return (Col){{a.v[0] + f * (b.v[0] - a.v[0]), a.v[1] + f * (b.v[1] - a.v[1]),
                          a.v[2] + f * (b.v[2] - a.v[2])}};
        }
    }
    return entry_colour(&e[d->n_map - 1], at, depth);
}

Col medium_density(const MediumModel *m, Vec3 p)
{
    Col c = {{1, 1, 1}};
    for (int i = 0; i < m->media->n_density; i++) {
        Col d = density_colour(&m->media->density[i], p);
        for (int k = 0; k < 3; k++)
            c.v[k] *= num_max(d.v[k], 0.0); /* negative density has no meaning: none */
    }
    return c;
}

/* ---- bounds over boxes, for majorant grids ---- */

/* The box [lo, hi] mapped by an affine map, as the bounding box of its corners (conservative
 * for any affine map). */
static void map_box(const Affine *a, Vec3 lo, Vec3 hi, Vec3 *out_lo, Vec3 *out_hi)
{
    *out_lo = v3(INFINITY, INFINITY, INFINITY);
    *out_hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int c = 0; c < 8; c++) {
        Vec3 p = affine_point(a, v3(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z));
        *out_lo = v3(num_min(out_lo->x, p.x), num_min(out_lo->y, p.y), num_min(out_lo->z, p.z));
        *out_hi = v3(num_max(out_hi->x, p.x), num_max(out_hi->y, p.y), num_max(out_hi->z, p.z));
    }
}

/* The smallest and largest |coordinate| over [lo, hi] on one axis. */
static void abs_range(double lo, double hi, double *amin, double *amax)
{
    *amin = (lo <= 0 && hi >= 0) ? 0 : num_min(fabs(lo), fabs(hi));
    *amax = num_max(fabs(lo), fabs(hi));
}

/* The values pattern_value takes over the pattern-space box. */
static Interval pattern_range(const Density *d, Vec3 lo, Vec3 hi)
{
    double xmin, xmax, ymin, ymax, zmin, zmax;
    abs_range(lo.x, hi.x, &xmin, &xmax);
    abs_range(lo.y, hi.y, &ymin, &ymax);
    abs_range(lo.z, hi.z, &zmin, &zmax);
    double dmin = 0, dmax = 0;
    switch (d->pattern) {
    case DENSITY_SPHERICAL:
        dmin = sqrt(xmin * xmin + ymin * ymin + zmin * zmin);
        dmax = sqrt(xmax * xmax + ymax * ymax + zmax * zmax);
        break;
    case DENSITY_BOXED:
        dmin = num_max(xmin, num_max(ymin, zmin));
        dmax = num_max(xmax, num_max(ymax, zmax));
        break;
    case DENSITY_CYLINDRICAL:
        dmin = sqrt(xmin * xmin + zmin * zmin);
        dmax = sqrt(xmax * xmax + zmax * zmax);
        break;
    case DENSITY_PLANAR:
        dmin = ymin;
        dmax = ymax;
        break;
    case DENSITY_GRADIENT: {
        Vec3 g = d->gradient;
        double a = (g.x > 0 ? g.x * lo.x : g.x * hi.x) + (g.y > 0 ? g.y * lo.y : g.y * hi.y) +
                   (g.z > 0 ? g.z * lo.z : g.z * hi.z);
        double b = (g.x > 0 ? g.x * hi.x : g.x * lo.x) + (g.y > 0 ? g.y * hi.y : g.y * lo.y) +
                   (g.z > 0 ? g.z * hi.z : g.z * lo.z);
        return (Interval){a - 1e-12 * fabs(a), b + 1e-12 * fabs(b), false};
    }
    case DENSITY_FUNCTION: {
        Interval args[3] = {{lo.x, hi.x, false}, {lo.y, hi.y, false}, {lo.z, hi.z, false}};
        return program_bound(d->function, args);
    }
    case DENSITY_BOZO: {
        Interval r = {0, 1, false};
        noise3_bound(lo.x, hi.x, lo.y, hi.y, lo.z, hi.z, &r.lo, &r.hi);
        return r;
    }
    case DENSITY_DF3: {
        /* tricubic overshoots below 0 too, and POV-Ray's wrap sends a small negative value
         * near 1: |value| <= the bound is all that is known then */
        double b = voxel_bound(d, lo, hi);
        return (Interval){d->interpolate == 2 ? -b : 0, b, false};
    }
    case DENSITY_VDB: { /* the bricks' own ranges (trilinear stays within its voxels') */
        double a, b;
        sparse_grid_range(d->grid, lo, hi, &a, &b);
        return (Interval){a, b, false};
    }
    case DENSITY_PATTERN: /* after frequency and wave every pattern lies in [0, 1] */
        return (Interval){0, 1.00001, false};
    case DENSITY_GROUND_FOG: { /* decreasing in the height: its least and largest over the box */
        Vec3 g = d->gradient;
        double a = (g.x > 0 ? g.x * lo.x : g.x * hi.x) + (g.y > 0 ? g.y * lo.y : g.y * hi.y) +
                   (g.z > 0 ? g.z * lo.z : g.z * hi.z);
        double b = (g.x > 0 ? g.x * hi.x : g.x * lo.x) + (g.y > 0 ? g.y * hi.y : g.y * lo.y) +
                   (g.z > 0 ? g.z * hi.z : g.z * lo.z);
        double ha = (a - d->fog_offset) / d->fog_alt, hb = (b - d->fog_offset) / d->fog_alt;
        double top = ha <= 0 ? 1 : 1 / (1 + ha * ha), bottom = hb <= 0 ? 1 : 1 / (1 + hb * hb);
        return (Interval){num_max(0.0, bottom * (1 - 1e-12)), top * (1 + 1e-12), false};
    }
    case DENSITY_CONSTANT:
        return (Interval){1, 1, false};
    }
    /* 1 - distance inside the unit shape, 0 outside: decreasing in the distance */
    double vmin = dmax <= 1 ? 1 - dmax : 0, vmax = dmin <= 1 ? 1 - dmin : 0;
    return (Interval){num_max(0.0, vmin - 1e-12), vmax + 1e-12, false}; /* sqrt rounds either way */
}

/* The least and largest colours of the density map over pattern values [a, b]. */
/* A map entry's bounds: its colour, or for a density 0 up to that density's largest value. */
static void entry_bounds(const MapEntry *e, Col *lo, Col *hi)
{
    *hi = entry_max(e, 0);
    *lo = e->density ? (Col){{0, 0, 0}} : *hi;
}

static void widen_col(Col *lo, Col *hi, Col a, Col b)
{
    for (int k = 0; k < 3; k++) {
        lo->v[k] = num_min(lo->v[k], a.v[k]);
        hi->v[k] = num_max(hi->v[k], b.v[k]);
    }
}

static void map_range(const Density *d, double a, double b, Col *lo, Col *hi)
{
    if (d->n_map == 0) {
        *lo = (Col){{a, a, a}};
        *hi = (Col){{b, b, b}};
        return;
    }
    *lo = (Col){{INFINITY, INFINITY, INFINITY}};
    *hi = (Col){{-INFINITY, -INFINITY, -INFINITY}};
    const double probes[2] = {a, b};
    const MapEntry *e = d->map;
    for (int i = 0; i < 2; i++) {
        double v = probes[i];
        int j0, j1; /* the entries v lies between (the same one at the ends) */
        if (v <= e[0].value) {
            j0 = j1 = 0;
        } else if (v >= e[d->n_map - 1].value) {
            j0 = j1 = d->n_map - 1;
        } else {
            j1 = 1;
            while (j1 < d->n_map - 1 && v > e[j1].value)
                j1++;
            j0 = j1 - 1;
        }
        Col l0, h0, l1, h1;
        entry_bounds(&e[j0], &l0, &h0);
        entry_bounds(&e[j1], &l1, &h1);
        if (!e[j0].density && !e[j1].density && j0 != j1) { /* colours: exact, linear */
            double span = e[j1].value - e[j0].value, f = span > 0 ? (v - e[j0].value) / span : 1;
            Col c;
            for (int k = 0; k < 3; k++)
                c.v[k] = l0.v[k] + f * (l1.v[k] - l0.v[k]);
            widen_col(lo, hi, c, c);
        } else { /* a blend lies within its two entries' bounds */
            widen_col(lo, hi, l0, h0);
            widen_col(lo, hi, l1, h1);
        }
    }
    /* the map is linear between entries, so inner entries are the only other extremes */
    for (int i = 0; i < d->n_map; i++)
        if (e[i].value > a && e[i].value < b) {
            Col l, h;
            entry_bounds(&e[i], &l, &h);
            widen_col(lo, hi, l, h);
        }
}

static void density_range(const Density *d, Vec3 lo, Vec3 hi, Col *min, Col *max)
{
    if (d->pattern == DENSITY_CONSTANT) {
        *min = *max = col_rgb(d->constant);
        return;
    }
    Vec3 plo, phi;
    map_box(&d->xform.inv, lo, hi, &plo, &phi);
    /* turbulence moves points by at most |turbulence| * sum of omega^i per axis */
    double reach = turbulence_bound(d->octaves, d->omega);
    Vec3 grow = v3(fabs(d->turbulence.x) * reach, fabs(d->turbulence.y) * reach,
                   fabs(d->turbulence.z) * reach);
    plo = v3_sub(plo, grow);
    phi = v3_add(phi, grow);
    Interval v = pattern_range(d, plo, phi);
    /* POV-Ray's wrap leaves [0, 1] alone; anything else can land anywhere in [0, 1.00001). A
     * bound a rounding above 1 (widened interval arithmetic) may fold to near 0: include 0. */
    if (d->pattern != DENSITY_VDB) { /* a VDB's values are not wrapped */
        if (v.lo >= 0 && v.hi > 1 && v.hi <= 1 + 1e-9)
            v.lo = 0;
        else if (!(v.lo >= 0 && v.hi <= 1))
            v = (Interval){0, 1.00001, false};
    }
    map_range(d, v.lo, v.hi, min, max);
}

void medium_density_range(const MediumModel *m, Vec3 lo, Vec3 hi, Col *min, Col *max)
{
    *min = *max = (Col){{1, 1, 1}};
    for (int i = 0; i < m->media->n_density; i++) {
        Col a, b;
        density_range(&m->media->density[i], lo, hi, &a, &b);
        for (int k = 0; k < 3; k++) {
            min->v[k] *= num_max(a.v[k], 0.0);
            max->v[k] *= num_max(b.v[k], 0.0);
        }
    }
}

/* ---- phase functions ---- */

static double hg_denominator(double g, double cos_theta)
{
    /* ns-mis-design (D15): 1 + g^2 - 2 g cos, written without cancellation near cos = 1 */
    return g >= 0 ? (1 - g) * (1 - g) + 2 * g * (1 - cos_theta)
                  : (1 + g) * (1 + g) - 2 * g * (1 + cos_theta);
}

double phase_eval(PhaseType type, double g, double c)
{
    const double inv4pi = 1.0 / (4 * M_PI);
    switch (type) {
    case PHASE_HENYEY_GREENSTEIN: {
        double den = hg_denominator(g, c);
        return inv4pi * (1 - g * g) / (den * sqrt(den));
    }
    case PHASE_RAYLEIGH:
        return 3.0 / (16 * M_PI) * (1 + c * c);
    case PHASE_MIE_HAZY: {
        /* POV-Ray's 1 + 9 ((1+c)/2)^8, whose mean over the sphere is 2 */
        double s = 0.5 * (1 + c), s2 = s * s, s4 = s2 * s2;
        return inv4pi * (1 + 9 * s4 * s4) / 2.0;
    }
    case PHASE_MIE_MURKY: {
        double s = 0.5 * (1 + c), s2 = s * s, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8;
        return inv4pi * (1 + 50 * s16 * s16) / (1 + 50.0 / 33.0);
    }
    case PHASE_ISOTROPIC:
        break;
    }
    return inv4pi;
}

/* Any unit vector perpendicular to n, and the third axis. */

double phase_sample(PhaseType type, double g, Vec3 forward, double u1, double u2, Vec3 *out)
{
    double cos_theta, sin_theta;
    if (type == PHASE_HENYEY_GREENSTEIN && g != 0) {
        /* ns-mis-design (D14): u = 1 - |cos| sampled without cancellation, also for |g| -> 1 */
        double ag = fabs(g);
        double w = 1 - ag + 2 * ag * u1;
        double u = 2 * (1 - ag) * (1 - ag) * (1 - u1) * (1 + ag * u1) / (w * w);
        cos_theta = g > 0 ? 1 - u : u - 1;
        sin_theta = sqrt(num_max(0.0, u * (2 - u)));
    } else if (type == PHASE_RAYLEIGH) {
        /* the cdf (3/8)(c + c^3/3 + 4/3) = u1 is the cubic c^3 + 3c + 4 - 8 u1 = 0, whose one
         * real root Cardano's formula gives */
        double q = 4 - 8 * u1, r = sqrt(q * q / 4 + 1);
        cos_theta = num_min(1.0, num_max(-1.0, cbrt(-q / 2 + r) + cbrt(-q / 2 - r)));
        sin_theta = sqrt(num_max(0.0, 1 - cos_theta * cos_theta));
    } else if (type == PHASE_MIE_HAZY || type == PHASE_MIE_MURKY) {
        /* 1 + k s^n with s = (1 + c) / 2 is a mixture of a uniform c (weight 2) and s = v^(1/(n+1))
         * (weight 2k / (n + 1)): pick the part with u1, reuse what is left of it */
        double n = type == PHASE_MIE_HAZY ? 8 : 32, k = type == PHASE_MIE_HAZY ? 9 : 50;
        double w_uniform = 2 / (2 + 2 * k / (n + 1));
        if (u1 < w_uniform) {
            cos_theta = 1 - 2 * (u1 / w_uniform);
        } else {
            double v = (u1 - w_uniform) / (1 - w_uniform);
            cos_theta = 2 * pow(v, 1 / (n + 1)) - 1;
        }
        cos_theta = num_min(1.0, num_max(-1.0, cos_theta));
        sin_theta = sqrt(num_max(0.0, 1 - cos_theta * cos_theta));
    } else {
        cos_theta = 1 - 2 * u1;
        sin_theta = sqrt(num_max(0.0, 1 - cos_theta * cos_theta));
    }
    double phi = 2 * M_PI * u2;
    Vec3 a, b;
    v3_basis(forward, &a, &b);
    *out = v3_normalize(
        v3_add(v3_scale(forward, cos_theta),
               v3_add(v3_scale(a, sin_theta * cos(phi)), v3_scale(b, sin_theta * sin(phi)))));
    return phase_eval(type, g, cos_theta);
}
