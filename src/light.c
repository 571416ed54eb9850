/* light.c: light sampling (see light.h). POV-Ray's attenuation factors are its 3.7 rules
 * (povray-media-facts section 4); the sphere's cone sampling keeps 1 - cos(theta_max) accurate
 * for tiny lights (ns-mis-design, pitfall 7). */
#include "config.h"

#include "light.h"

#include <math.h>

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
        double scale = 4 * M_PI * a; /* povray-media-facts 13.1 */
        s->radiance = (Col){{p->colour.r * scale, p->colour.g * scale, p->colour.b * scale}};
        return true;
    }
    case LIGHTTYPE_SPHERE: {
        Vec3 to = v3_sub(l->center, x);
        double dc2 = v3_dot(to, to), r2 = l->radius * l->radius;
        if (dc2 <= r2)
            return false;
        double dc = sqrt(dc2);
        double sin2 = r2 / dc2, cos_max = sqrt(fmax(0.0, 1 - sin2));
        double one_minus = sin2 / (1 + cos_max); /* 1 - cos(theta_max) without cancellation */
        double cos_t = 1 - u1 * one_minus;
        double sin_t = sqrt(fmax(0.0, 1 - cos_t * cos_t));
        Vec3 w = v3_scale(to, 1.0 / dc), a, b;
        Vec3 t = fabs(w.x) > 0.5 ? v3(0, 1, 0) : v3(1, 0, 0);
        a = v3_normalize(v3_cross(w, t));
        b = v3_cross(w, a);
        double phi = 2 * M_PI * u2;
        s->wi = v3_normalize(v3_add(v3_scale(w, cos_t), v3_add(v3_scale(a, sin_t * cos(phi)),
                                                               v3_scale(b, sin_t * sin(phi)))));
        /* distance to the sphere's near surface along wi */
        double bq = v3_dot(s->wi, to), disc = bq * bq - (dc2 - r2);
        s->dist = bq - sqrt(fmax(0.0, disc));
        s->pdf = 1.0 / (2 * M_PI * one_minus);
        s->radiance = l->radiance;
        s->delta = false;
        return s->dist > 0;
    }
    case LIGHTTYPE_BACKGROUND: {
        double z = 1 - 2 * u1, r = sqrt(fmax(0.0, 1 - z * z)), phi = 2 * M_PI * u2;
        s->wi = v3(r * cos(phi), r * sin(phi), z);
        s->dist = INFINITY;
        s->pdf = 1.0 / (4 * M_PI);
        s->radiance = l->radiance;
        s->delta = false;
        return true;
    }
    }
    return false;
}

double light_pdf(const RenderLight *l, Vec3 x, Vec3 wi)
{
    switch (l->type) {
    case LIGHTTYPE_POV:
        return 0;
    case LIGHTTYPE_SPHERE: {
        Vec3 to = v3_sub(l->center, x);
        double dc2 = v3_dot(to, to), r2 = l->radius * l->radius;
        if (dc2 <= r2)
            return 0;
        double sin2 = r2 / dc2, cos_max = sqrt(fmax(0.0, 1 - sin2));
        double one_minus = sin2 / (1 + cos_max);
        double c = v3_dot(wi, to) / sqrt(dc2);
        if (c < 1 - one_minus)
            return 0;
        return 1.0 / (2 * M_PI * one_minus);
    }
    case LIGHTTYPE_BACKGROUND:
        return 1.0 / (4 * M_PI);
    }
    return 0;
}
