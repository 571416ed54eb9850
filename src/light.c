/* light.c: light sampling (see light.h). POV-Ray's attenuation factors are its 3.7 rules
 * (povray-media-facts section 4); the sphere's cone sampling keeps 1 - cos(theta_max) accurate
 * for tiny lights (ns-mis-design, pitfall 7). */
#include "config.h"

#include "light.h"

#include <math.h>
#include <stdlib.h>

static double smoothstep01(double t)
{
    return t <= 0 ? 0 : t >= 1 ? 1 : t * t * (3 - 2 * t);
}

/* POV-Ray's A(d) for the light as seen from x, with d the distance used by fade. */
static double pov_attenuation(const Light *l, Vec3 x, double d)
{
    double a = 1.0;
    if (l->fade_distance > 0 && l->fade_power > 0)
        a *= 2.0 / (1.0 + pow(d / l->fade_distance, l->fade_power));
    if (l->kind == LIGHT_SPOT) {
        Vec3 axis = v3_normalize(v3_sub(l->point_at, l->position));
        double c = v3_dot(axis, v3_normalize(v3_sub(x, l->position)));
        if (c <= 0)
            return 0;
        double cr = cos(l->radius * M_PI / 180), cf = cos(l->falloff * M_PI / 180);
        double s = c >= cr ? 1 : c <= cf ? 0 : smoothstep01((c - cf) / (cr - cf));
        a *= pow(c, l->tightness) * s;
    } else if (l->kind == LIGHT_CYLINDER) {
        Vec3 axis = v3_normalize(v3_sub(l->point_at, l->position));
        Vec3 q = v3_sub(x, l->position);
        double along = v3_dot(q, axis);
        if (along <= 0)
            return 0;
        double len = v3_length(v3_sub(q, v3_scale(axis, along)));
        if (len >= l->falloff)
            return 0;
        double f = 1 - len / l->falloff;
        a *= pow(f, l->tightness);
        if (len > l->radius)
            a *= smoothstep01(f / (1 - l->radius / l->falloff));
    }
    return a;
}

/* ---- the sky ---- */

static Vec3 sky_direction(double phi, double z)
{
    double r = sqrt(num_max(0.0, 1 - z * z));
    return v3(r * cos(phi), z, r * sin(phi));
}

static int sky_cell(Vec3 d)
{
    double phi = atan2(d.z, d.x);
    if (phi < 0)
        phi += 2 * M_PI;
    int i = (int)(phi / (2 * M_PI) * SKY_PHI), j = (int)((d.y + 1) / 2 * SKY_Z);
    i = i < 0 ? 0 : i >= SKY_PHI ? SKY_PHI - 1 : i;
    j = j < 0 ? 0 : j >= SKY_Z ? SKY_Z - 1 : j;
    return j * SKY_PHI + i;
}

bool sky_light_build(RenderLight *l, const Scene *scene)
{
    SkyTable *t = malloc(sizeof *t);
    if (!t)
        return false;
    l->type = LIGHTTYPE_SKY;
    l->scene = scene;
    l->sky = t;
    t->cdf[0] = 0;
    /* each cell's brightest channel from a 3 x 3 grid of directions in it */
    for (int j = 0; j < SKY_Z; j++)
        for (int i = 0; i < SKY_PHI; i++) {
            double w = 0;
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++) {
                    double phi = (i + (a + 0.5) / 3) * 2 * M_PI / SKY_PHI;
                    double z = -1 + (j + (b + 0.5) / 3) * 2.0 / SKY_Z;
                    Rgb c = sky_radiance(scene, sky_direction(phi, z));
                    w += num_max(c.r, num_max(c.g, c.b)) / 9;
                }
            int k = j * SKY_PHI + i;
            t->cdf[k + 1] = t->cdf[k] + (isfinite(w) ? w : 0);
        }
    double total = t->cdf[SKY_PHI * SKY_Z];
    t->uniform = total > 0 ? 0.1 : 1.0;
    for (int k = 0; k <= SKY_PHI * SKY_Z && total > 0; k++)
        t->cdf[k] /= total;
    return true;
}

static double sky_pdf(const SkyTable *t, Vec3 d)
{
    int k = sky_cell(d);
    double cell_sa = 4 * M_PI / (SKY_PHI * SKY_Z);
    double table = t->uniform < 1 ? (t->cdf[k + 1] - t->cdf[k]) / cell_sa : 0;
    return (1 - t->uniform) * table + t->uniform / (4 * M_PI);
}

static Vec3 sky_sample(const SkyTable *t, double u1, double u2)
{
    if (u1 < t->uniform) { /* the uniform share, u1 reused within it */
        double z = 1 - 2 * (u1 / t->uniform), r = sqrt(num_max(0.0, 1 - z * z));
        return v3(r * cos(2 * M_PI * u2), z, r * sin(2 * M_PI * u2));
    }
    double u = (u1 - t->uniform) / (1 - t->uniform);
    int lo = 0, hi = SKY_PHI * SKY_Z; /* the cell k with cdf[k] <= u < cdf[k + 1] */
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (t->cdf[mid] <= u)
            lo = mid;
        else
            hi = mid;
    }
    double span = t->cdf[lo + 1] - t->cdf[lo];
    double fu = span > 0 ? num_min(1.0, num_max(0.0, (u - t->cdf[lo]) / span)) : 0.5;
    int i = lo % SKY_PHI, j = lo / SKY_PHI;
    double phi = (i + fu) * 2 * M_PI / SKY_PHI, z = -1 + (j + u2) * 2.0 / SKY_Z;
    return sky_direction(phi, z);
}

/* The cone in which x sees sphere light l: the vector to its centre, that distance squared,
 * sin^2 of the cone's half-angle and 1 - its cosine (without cancellation); false when x is
 * inside the sphere. light_sample, light_pdf and light_point_like share it. */
static bool sphere_cone(const RenderLight *l, Vec3 x, Vec3 *to, double *dc2, double *sin2,
                        double *one_minus)
{
    *to = v3_sub(l->center, x);
    *dc2 = v3_dot(*to, *to);
    double r2 = l->radius * l->radius;
    if (*dc2 <= r2)
        return false;
    *sin2 = r2 / *dc2;
    *one_minus = *sin2 / (1 + sqrt(num_max(0.0, 1 - *sin2)));
    return true;
}

bool light_sample(const RenderLight *l, Vec3 x, double u1, double u2, LightSample *s)
{
    switch (l->type) {
    case LIGHTTYPE_POV: {
        const Light *p = l->pov;
        s->delta = true;
        s->pdf = 1.0;
        double d;
        if (p->parallel || p->kind == LIGHT_CYLINDER) {
            /* parallel beams: one direction everywhere; fade uses the projected distance */
            s->wi = v3_normalize(v3_sub(p->position, p->point_at));
            d = v3_dot(v3_sub(p->position, x), s->wi);
            if (d <= 0)
                return false;
            s->dist = d;
        } else {
            Vec3 to = v3_sub(p->position, x);
            d = v3_length(to);
            if (!(d > 0))
                return false;
            s->wi = v3_scale(to, 1.0 / d);
            s->dist = d;
        }
        double a = pov_attenuation(p, x, d);
        if (!(a > 0))
            return false;
        s->wi_shade = s->wi;
        if (p->area && !(p->parallel || p->kind == LIGHT_CYLINDER)) {
            /* a point of the rectangle or ellipse the area light spans, uniformly (POV-Ray's
             * grid, refined to its continuous limit); POV-Ray shades from the centre */
            Vec3 a1 = p->area1, a2 = p->area2;
            if (p->orient) { /* two axes across the direction to the light, of |a1| */
                Vec3 t = fabs(s->wi.x) > 0.5 ? v3(0, 1, 0) : v3(1, 0, 0);
                double len = v3_length(p->area1);
                a1 = v3_scale(v3_normalize(v3_cross(s->wi, t)), len);
                a2 = v3_scale(v3_normalize(v3_cross(s->wi, a1)), len);
            }
            double su, sv;
            if (p->circular) {
                double r = 0.5 * sqrt(u1), phi = 2 * M_PI * u2;
                su = r * cos(phi), sv = r * sin(phi);
            } else {
                su = u1 - 0.5, sv = u2 - 0.5;
            }
            Vec3 at = v3_add(p->position, v3_add(v3_scale(a1, su), v3_scale(a2, sv)));
            Vec3 to = v3_sub(at, x);
            double dist = v3_length(to);
            if (!(dist > 0))
                return false;
            s->wi = v3_scale(to, 1 / dist);
            s->dist = dist;
            if (p->area_illumination) {
                s->wi_shade = s->wi;
                a = pov_attenuation(p, x, dist);
                if (!(a > 0))
                    return false;
            }
        }
        double scale = 4 * M_PI * a; /* povray-media-facts 13.1 */
        s->radiance = (Col){{p->colour.r * scale, p->colour.g * scale, p->colour.b * scale}};
        return true;
    }
    case LIGHTTYPE_SPHERE: {
        Vec3 to;
        double dc2, sin2, one_minus, r2 = l->radius * l->radius;
        if (!sphere_cone(l, x, &to, &dc2, &sin2, &one_minus))
            return false;
        double dc = sqrt(dc2);
        double cos_t = 1 - u1 * one_minus;
        double sin_t = sqrt(num_max(0.0, 1 - cos_t * cos_t));
        Vec3 w = v3_scale(to, 1.0 / dc), a, b;
        Vec3 t = fabs(w.x) > 0.5 ? v3(0, 1, 0) : v3(1, 0, 0);
        a = v3_normalize(v3_cross(w, t));
        b = v3_cross(w, a);
        double phi = 2 * M_PI * u2;
        s->wi = v3_normalize(v3_add(v3_scale(w, cos_t), v3_add(v3_scale(a, sin_t * cos(phi)),
                                                               v3_scale(b, sin_t * sin(phi)))));
        /* distance to the sphere's near surface along wi */
        double bq = v3_dot(s->wi, to), disc = bq * bq - (dc2 - r2);
        s->dist = bq - sqrt(num_max(0.0, disc));
        s->pdf = 1.0 / (2 * M_PI * one_minus);
        s->radiance = l->radiance;
        s->delta = false;
        s->wi_shade = s->wi;
        return s->dist > 0;
    }
    case LIGHTTYPE_SKY: {
        s->wi = sky_sample(l->sky, u1, u2);
        s->dist = INFINITY;
        s->pdf = sky_pdf(l->sky, s->wi);
        Rgb c = sky_radiance(l->scene, s->wi);
        s->radiance = (Col){{c.r, c.g, c.b}};
        s->delta = false;
        s->wi_shade = s->wi;
        return s->pdf > 0;
    }
    case LIGHTTYPE_BACKGROUND: {
        double z = 1 - 2 * u1, r = sqrt(num_max(0.0, 1 - z * z)), phi = 2 * M_PI * u2;
        s->wi = v3(r * cos(phi), r * sin(phi), z);
        s->dist = INFINITY;
        s->pdf = 1.0 / (4 * M_PI);
        s->radiance = l->radiance;
        s->delta = false;
        s->wi_shade = s->wi;
        return true;
    }
    }
    return false;
}

bool light_point_like(const RenderLight *l, Vec3 x, Vec3 *wi, Col *radiance_over_pdf)
{
    Vec3 to;
    double dc2, sin2, one_minus;
    if (l->type != LIGHTTYPE_SPHERE || !sphere_cone(l, x, &to, &dc2, &sin2, &one_minus) ||
        !(sin2 <= LIGHT_POINT_LIKE_SIN2))
        return false;
    *wi = v3_scale(to, 1 / sqrt(dc2));
    for (int j = 0; j < 3; j++)
        radiance_over_pdf->v[j] = l->radiance.v[j] * 2 * M_PI * one_minus;
    return true;
}

double light_pdf(const RenderLight *l, Vec3 x, Vec3 wi)
{
    switch (l->type) {
    case LIGHTTYPE_POV:
        return 0;
    case LIGHTTYPE_SPHERE: {
        Vec3 to;
        double dc2, sin2, one_minus;
        if (!sphere_cone(l, x, &to, &dc2, &sin2, &one_minus))
            return 0;
        double c = v3_dot(wi, to) / sqrt(dc2);
        if (c < 1 - one_minus)
            return 0;
        return 1.0 / (2 * M_PI * one_minus);
    }
    case LIGHTTYPE_BACKGROUND:
        return 1.0 / (4 * M_PI);
    case LIGHTTYPE_SKY:
        return sky_pdf(l->sky, wi);
    }
    return 0;
}

/* ---- equiangular sampling ---- */

bool light_has_position(const RenderLight *l)
{
    return l->type == LIGHTTYPE_POV && !l->pov->parallel &&
           (l->pov->kind == LIGHT_POINT || l->pov->kind == LIGHT_SPOT);
}

/* Narrows [*t0, *t1] to where the ray (o, d) is inside the convex cone at apex p with unit
 * axis a and half-angle cos_f: solving (x - p).a >= cos_f |x - p| for x = o + t d. The cone
 * meets the line in one interval (it is convex); the roots of the squared inequality bound it,
 * and which side is inside is read from a point, so no case analysis of signs is needed.
 * Returns false when the ray misses the cone. */
static bool clip_to_cone(Vec3 o, Vec3 d, Vec3 p, Vec3 a, double cos_f, double *t0, double *t1)
{
    Vec3 q = v3_sub(o, p);
    double qa = v3_dot(q, a), da = v3_dot(d, a), c2 = cos_f * cos_f;
    double A = da * da - c2, B = 2 * (qa * da - c2 * v3_dot(q, d)), C = qa * qa - c2 * v3_dot(q, q);
    double disc = B * B - 4 * A * C;
    if (!(disc > 0) || !(fabs(A) > 1e-12))
        return true; /* tangent or parallel to the surface: keep all (a superset is valid) */
    double s = sqrt(disc), r0 = (-B - s) / (2 * A), r1 = (-B + s) / (2 * A);
    if (r0 > r1) {
        double t = r0;
        r0 = r1, r1 = t;
    }
    /* the candidate pieces of the line, each tested at an inner point */
    double lo[3] = {-INFINITY, r0, r1}, hi[3] = {r0, r1, INFINITY};
    for (int i = 0; i < 3; i++) {
        double t = isinf(lo[i])   ? hi[i] - 1 - fabs(hi[i])
                   : isinf(hi[i]) ? lo[i] + 1 + fabs(lo[i])
                                  : 0.5 * (lo[i] + hi[i]);
        Vec3 x = v3_sub(v3_add(o, v3_scale(d, t)), p);
        double along = v3_dot(x, a);
        if (along > 0 && along * along >= c2 * v3_dot(x, x)) {
            /* widen by a relative margin against rounding in the roots */
            double pad = 1e-9 * (1 + fabs(lo[i]) + fabs(hi[i]));
            *t0 = num_max(*t0, lo[i] - pad);
            *t1 = num_min(*t1, hi[i] + pad);
            return *t0 < *t1;
        }
    }
    return false;
}

bool equiangular_setup(const RenderLight *l, Vec3 o, Vec3 d, double t_end, Equiangular *e)
{
    const Light *p = l->pov;
    double t0 = 0, t1 = t_end;
    if (p->kind == LIGHT_SPOT && p->falloff < 89.9) {
        Vec3 axis = v3_normalize(v3_sub(p->point_at, p->position));
        if (!clip_to_cone(o, d, p->position, axis, cos(p->falloff * M_PI / 180), &t0, &t1))
            return false;
    }
    Vec3 to = v3_sub(p->position, o);
    e->foot = v3_dot(to, d);
    double h2 = v3_dot(to, to) - e->foot * e->foot;
    e->height = sqrt(num_max(0.0, h2));
    /* on the ray's line the density is a delta: leave it to free-flight sampling */
    if (!(e->height > 1e-9 * (fabs(e->foot) + v3_length(to))))
        return false;
    e->theta_a = atan2(t0 - e->foot, e->height);
    e->theta_b = isinf(t1) ? M_PI / 2 : atan2(t1 - e->foot, e->height);
    return e->theta_b > e->theta_a;
}

double equiangular_sample(const Equiangular *e, double u, double *pdf)
{
    double theta = e->theta_a + u * (e->theta_b - e->theta_a);
    double c = cos(theta);
    *pdf = c * c / ((e->theta_b - e->theta_a) * e->height); /* h / (dtheta (h^2 + s^2)) */
    return e->foot + e->height * tan(theta);
}

double equiangular_pdf(const Equiangular *e, double t)
{
    double s = t - e->foot, theta = atan2(s, e->height);
    if (theta < e->theta_a || theta > e->theta_b)
        return 0;
    return e->height / ((e->theta_b - e->theta_a) * (e->height * e->height + s * s));
}
