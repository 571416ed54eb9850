/* material.c: POV-Ray's finishes at a point, as the local model its lights use and as the
 * physical lobes other light uses (see material.h). The formulas are POV-Ray 3.7's
 * (trace.cpp ComputeDiffuseColour, ComputePhongColour, ComputeSpecularColour,
 * ComputeReflectivity; povray-surface-facts 1 and 2). Never traces rays. */
#include "config.h"

#include "material.h"

#include <math.h>

#include "imagemap.h"
#include "pattern.h"

static Col col3(double a, double b, double c)
{
    return (Col){{a, b, c}};
}

static double mean3(Col c)
{
    return (c.v[0] + c.v[1] + c.v[2]) / 3.0;
}

static double opacity_of(Colour c, double version)
{
    /* povray-surface-facts 0: before 3.7 filter counts with the pigment's largest channel */
    double opaque = version < 3.7 ? 1 - (c.filter * num_max(c.r, num_max(c.g, c.b)) + c.transmit)
                                  : 1 - c.filter - c.transmit;
    return num_min(1.0, num_max(0.0, opaque));
}

/* POV-Ray's layered texture (povray-surface-facts 2's per-layer loop): each layer under the
 * top one adds its pigment's diffuse, ambient and emission as far as the layers above let it
 * through (their pigment * filter + transmit); what passes the surface is what passes them
 * all. The highlights and the reflection stay the top layer's, unless it has no highlights:
 * then the first lower layer's count, dimmed by what lies above it. */
static void add_lower_layers(const Texture *top, Rgb ambient_light, double version, Vec3 p,
                             const PatternHit *hit, Surface *s)
{
    Col through = s->pass;
    const Texture *t = top;
    Vec3 q = p;
    bool highlights = s->phong > 0 || s->specular > 0;
    for (int depth = 0; t->below && depth < 16; depth++) {
        q = affine_point(&t->below_xform.inv, q);
        t = t->below;
        if (!(mean3(through) > 1.0 / 255)) /* POV-Ray's adc_bailout */
            break;
        const Finish *f = &t->finish;
        Colour c = pigment_colour_at(&t->pigment, q, hit);
        double att = opacity_of(c, version), pig[3] = {c.r, c.g, c.b};
        double above = mean3(through);
        for (int j = 0; j < 3; j++) {
            double w = through.v[j] * pig[j] * att;
            s->albedo.v[j] += w * f->diffuse;
            s->albedo_back.v[j] += w * f->diffuse_back;
            s->ambient.v[j] += w * (&f->ambient.r)[j] * (&ambient_light.r)[j];
            s->emission.v[j] += w * (&f->emission.r)[j];
            through.v[j] *= num_max(0.0, pig[j] * c.filter + c.transmit);
        }
        if (!highlights && (f->phong > 0 || f->specular > 0)) {
            s->phong = f->phong * above;
            s->phong_size = f->phong_size;
            s->specular = f->specular * above;
            s->spec_exp = f->roughness > 0 ? 1 / f->roughness : 1e6;
            s->metallic = f->metallic;
            highlights = true;
        }
        if (att >= 1)
            break; /* POV-Ray evaluates no layer under an opaque one */
    }
    s->pass = through;
}

void surface_at(const Texture *t, Rgb ambient_light, double version, Vec3 p, const PatternHit *hit,
                Surface *s)
{
    const Finish *f = &t->finish;
    Colour c = pigment_colour_at(&t->pigment, p, hit);
    s->pigment = col3(c.r, c.g, c.b);
    s->opacity = opacity_of(c, version);
    for (int j = 0; j < 3; j++) {
        double pig = s->pigment.v[j];
        s->pass.v[j] = num_max(0.0, pig * c.filter + c.transmit);
        s->albedo.v[j] = num_max(0.0, pig * f->diffuse * s->opacity);
        s->albedo_back.v[j] = num_max(0.0, pig * f->diffuse_back * s->opacity);
        s->ambient.v[j] =
            num_max(0.0, pig * (&f->ambient.r)[j] * (&ambient_light.r)[j] * s->opacity);
        s->emission.v[j] = num_max(0.0, pig * (&f->emission.r)[j] * s->opacity);
    }
    s->brilliance = f->brilliance;
    s->phong = num_max(0.0, f->phong);
    s->phong_size = num_max(0.0, f->phong_size);
    s->specular = num_max(0.0, f->specular);
    s->spec_exp = f->roughness > 0 ? 1 / f->roughness : 1e6;
    s->metallic = f->metallic;
    if (t->below)
        add_lower_layers(t, ambient_light, version, p, hit, s);
    /* a normalised Phong lobe k (n + 2) / 2 pi cos^n and Blinn lobe k (e + 8) / 8 pi cos^e:
     * their peaks are phong / pi and specular / pi, which under POV-Ray's surface irradiance
     * pi C are its highlights' peaks; capped so the lobes never reflect more than arrives */
    s->k_phong = num_min(1.0, 2 * s->phong / (s->phong_size + 2));
    s->k_spec = num_min(1.0, 8 * s->specular / (s->spec_exp + 8));
    double total = mean3(s->albedo) + s->k_phong + s->k_spec;
    s->lobe_scale = total > 1 ? 1 / total : 1;
    s->reflection = &f->reflection;
    const Reflection *r = &f->reflection;
    s->mirrors = r->min.r > 0 || r->min.g > 0 || r->min.b > 0 || r->max.r > 0 || r->max.g > 0 ||
                 r->max.b > 0;
    s->conserve_energy = f->conserve_energy;
}

/* POV-Ray's metallic tint of a highlight: from the pigment at normal incidence to the light's
 * colour at grazing, by its empirical Fresnel-like curve of the angle. */
static Col metallic_tint(const Surface *s, double cos_t)
{
    if (!(s->metallic > 0))
        return col3(1, 1, 1);
    double x = fabs(acos(num_max(-1.0, num_min(1.0, cos_t)))) / (M_PI / 2);
    double F = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    F = num_min(1.0, num_max(0.0, F));
    Col c;
    for (int j = 0; j < 3; j++)
        c.v[j] = 1 + s->metallic * (1 - F) * (s->pigment.v[j] - 1);
    return c;
}

Vec3 reflect_dir(Vec3 v, Vec3 n)
{
    return v3_sub(v, v3_scale(n, 2 * v3_dot(v, n)));
}

Col surface_pov_light(const Surface *s, Vec3 n, Vec3 v, Vec3 l, bool highlights,
                      bool double_illuminate)
{
    Col out = col3(0, 0, 0);
    double cos_l = v3_dot(n, l);
    Col albedo = s->albedo;
    if (cos_l < 1e-10) { /* POV-Ray's EPSILON: the light is behind */
        if (double_illuminate)
            albedo = s->albedo;
        else if (mean3(s->albedo_back) > 0)
            albedo = s->albedo_back;
        else
            return out;
        highlights = false;
    }
    double a = fabs(cos_l);
    double intensity = s->brilliance != 1 ? pow(a, s->brilliance) : a;
    for (int j = 0; j < 3; j++)
        out.v[j] = albedo.v[j] * intensity;
    if (!highlights || cos_l < 1e-10)
        return out;
    double h = 0;
    if (s->phong > 0) {
        double rl = v3_dot(reflect_dir(v, n), l);
        if (rl > 0 && (s->phong_size < 60 || rl > 0.0008))
            h += s->phong * pow(rl, s->phong_size);
    }
    if (s->specular > 0) {
        Vec3 half = v3_sub(l, v);
        double len = v3_length(half);
        double nh = len > 0 ? v3_dot(half, n) / len : 0;
        if (nh > 0)
            h += s->specular * pow(nh, s->spec_exp);
    }
    if (h > 0) {
        Col tint = metallic_tint(s, cos_l);
        for (int j = 0; j < 3; j++)
            out.v[j] += h * tint.v[j];
    }
    return out;
}

/* ---- normals ---- */

/* The transpose of an affine map's linear part applied to v: how normals move. */
static Vec3 transpose_vector(const Affine *a, Vec3 v)
{
    return v3(a->m[0][0] * v.x + a->m[1][0] * v.y + a->m[2][0] * v.z,
              a->m[0][1] * v.x + a->m[1][1] * v.y + a->m[2][1] * v.z,
              a->m[0][2] * v.x + a->m[1][2] * v.y + a->m[2][2] * v.z);
}

const Texture *texture_pick(const Texture *t, Vec3 p, const PatternHit *hit, double u, Vec3 *q,
                            Xform *to_world)
{
    xform_identity(to_world);
    for (int depth = 0; t->map && depth < 16; depth++) {
        const TextureMap *m = t->map;
        if (m->n == 0)
            break;
        p = affine_point(&t->map_xform.inv, p);
        to_world->fwd = affine_mul(&to_world->fwd, &t->map_xform.fwd);
        to_world->inv = affine_mul(&t->map_xform.inv, &to_world->inv);
        double v = m->average ? 0 : pattern_value_at(&m->pattern, p, hit);
        int pick;
        if (m->average) { /* POV-Ray averages the shadings: one, by its weight */
            double total = 0;
            for (int i = 0; i < m->n; i++)
                total += num_max(0.0, m->values[i]);
            double x = u * total, f = 0;
            for (pick = 0; pick < m->n - 1; pick++) {
                double wi = num_max(0.0, m->values[pick]);
                if (x < wi) {
                    f = wi;
                    break;
                }
                x -= wi;
            }
            if (pick == m->n - 1)
                f = num_max(0.0, m->values[pick]);
            u = f > 0 ? num_min(x / f, 1 - 1e-12) : 0;
        } else if (m->list) {
            pick = (int)num_min(num_max(v, 0.0), (double)(m->n - 1));
        } else { /* POV-Ray's Search_Blend_Map: the first entry below, the last above */
            int hi = 0;
            while (hi < m->n && v > m->values[hi])
                hi++;
            pick = hi == 0 ? 0 : hi == m->n ? m->n - 1 : hi;
            if (hi > 0 && hi < m->n) {
                double span = m->values[hi] - m->values[hi - 1];
                double f = span > 0 ? (v - m->values[hi - 1]) / span : 1.0;
                if (u < f) { /* u stays uniform for a blend further down */
                    u = u / f;
                } else {
                    pick = hi - 1;
                    u = f < 1 ? (u - f) / (1 - f) : 0;
                }
            }
        }
        t = &m->textures[pick];
    }
    *q = p;
    return t;
}

/* n perturbed by the normal at p, both in the space the normal's transforms map to: into the
 * pattern's space (normals by the transpose of the forward map), perturbed there, back by the
 * transpose of the inverse (POV-Ray's Perturb_Normal); a normal_map blends its entries'
 * normals there, as POV-Ray does. Not normalised. */
static Vec3 perturbed(const Normal *nm, Vec3 p, Vec3 n, int depth)
{
    Vec3 q = affine_point(&nm->xform.inv, p);
    Vec3 np = v3_normalize(transpose_vector(&nm->xform.fwd, n));
    if (nm->n_map > 0 && depth < 16 && nm->map_average) { /* POV-Ray's Do_Average_Normals */
        Vec3 sum = v3(0, 0, 0);
        for (int i = 0; i < nm->n_map; i++)
            sum = v3_add(sum, v3_scale(v3_normalize(perturbed(&nm->map[i], q, np, depth + 1)),
                                       nm->map_values[i]));
        if (v3_length(sum) > 0)
            np = sum;
    } else if (nm->n_map > 0 && depth < 16) {
        double v = pattern_value(&nm->pattern, q);
        int hi = 0;
        while (hi < nm->n_map && v > nm->map_values[hi])
            hi++;
        if (hi == 0 || hi == nm->n_map) {
            np = perturbed(&nm->map[hi == 0 ? 0 : nm->n_map - 1], q, np, depth + 1);
        } else {
            double span = nm->map_values[hi] - nm->map_values[hi - 1];
            double f = span > 0 ? (v - nm->map_values[hi - 1]) / span : 1.0;
            Vec3 a = v3_normalize(perturbed(&nm->map[hi - 1], q, np, depth + 1));
            Vec3 b = v3_normalize(perturbed(&nm->map[hi], q, np, depth + 1));
            np = v3_add(v3_scale(a, 1 - f), v3_scale(b, f));
        }
    } else if (nm->bump_image) { /* POV-Ray's bump_map replaces the normal */
        np = image_bump_normal(nm->bump_image, nm->amount, q, np);
    } else if (nm->pattern.kind != PAT_NONE) {
        Vec3 slope = pattern_slope(&nm->pattern, nm->bumps, nm->accuracy, q);
        np = v3_add(np, v3_scale(slope, nm->amount));
    }
    return transpose_vector(&nm->xform.inv, np);
}

Vec3 normal_perturb(const Normal *nm, Vec3 p, Vec3 d)
{
    Vec3 out = v3_normalize(perturbed(nm, p, d, 0));
    return v3_dot(out, out) > 0 && isfinite(out.x + out.y + out.z) ? out : d;
}

Vec3 surface_normal(const Texture *t, Vec3 p, Vec3 n, Vec3 v, const Xform *to_world)
{
    const Normal *nm = &t->normal;
    if (nm->n_map == 0 && ((nm->pattern.kind == PAT_NONE && !nm->bump_image) || nm->amount == 0))
        return n;
    Vec3 out;
    if (to_world) /* through the entry's space, as POV-Ray unwarps a map's normals */
        out = v3_normalize(transpose_vector(
            &to_world->inv,
            perturbed(nm, p, v3_normalize(transpose_vector(&to_world->fwd, n)), 0)));
    else
        out = v3_normalize(perturbed(nm, p, n, 0));
    if (!(v3_dot(out, out) > 0) || !isfinite(out.x + out.y + out.z))
        return n;
    /* a normal turned away from the viewer would shade the surface from behind: keep it on
     * the viewer's side (POV-Ray leaves it; the lobes need a hemisphere) */
    double facing = -v3_dot(out, v);
    if (facing <= 1e-4)
        out = v3_normalize(v3_add(out, v3_scale(v, facing - 1e-4)));
    return out;
}

/* ---- the physical lobes ---- */

/* A direction about axis with density (e + 1) / 2 pi cos^e of the angle to it. */
static Vec3 power_cosine(Vec3 axis, double e, double u1, double u2)
{
    double c = pow(u1, 1 / (e + 1)), s = sqrt(num_max(0.0, 1 - c * c)), phi = 2 * M_PI * u2;
    Vec3 a, b;
    v3_basis(axis, &a, &b);
    return v3_normalize(
        v3_add(v3_scale(axis, c), v3_add(v3_scale(a, s * cos(phi)), v3_scale(b, s * sin(phi)))));
}

double surface_lobe_weight(const Surface *s)
{
    return s->lobe_scale * (mean3(s->albedo) + s->k_phong + s->k_spec);
}

bool surface_shades(const Surface *s)
{
    return mean3(s->albedo) > 0 || mean3(s->albedo_back) > 0 || s->phong > 0 || s->specular > 0;
}

bool texture_clear(const Texture *t, Rgb ambient_light, double version)
{
    if (t->map || t->below || t->pigment.kind != PIGMENT_SOLID || t->finish.refraction != 1)
        return false;
    Surface s;
    PatternHit at = {{0, 0, 0}, {0, 0, 1}, false, 0, 0};
    surface_at(t, ambient_light, version, at.point, &at, &s);
    for (int j = 0; j < 3; j++)
        if (s.pass.v[j] != 1 || s.emission.v[j] != 0 || s.ambient.v[j] != 0)
            return false;
    return !s.mirrors && !(surface_lobe_weight(&s) > 0) && !surface_shades(&s);
}

double surface_eval(const Surface *s, Vec3 n, Vec3 v, Vec3 wi, Col *f)
{
    double cos_i = v3_dot(n, wi);
    *f = col3(0, 0, 0);
    double total = mean3(s->albedo) + s->k_phong + s->k_spec;
    if (cos_i <= 0 || !(total > 0))
        return 0;
    double w_d = mean3(s->albedo) / total;
    double pdf = w_d * cos_i / M_PI;
    for (int j = 0; j < 3; j++)
        f->v[j] = s->albedo.v[j] / M_PI * cos_i;
    Col tint = metallic_tint(s, cos_i);
    if (s->k_phong > 0) {
        double c = v3_dot(reflect_dir(v, n), wi), n_ = s->phong_size;
        if (c > 0) {
            double lobe = pow(c, n_);
            double value = s->k_phong * (n_ + 2) / (2 * M_PI) * lobe * cos_i;
            for (int j = 0; j < 3; j++)
                f->v[j] += value * tint.v[j];
            pdf += s->k_phong / total * (n_ + 1) / (2 * M_PI) * lobe;
        }
    }
    if (s->k_spec > 0) {
        Vec3 half = v3_sub(wi, v);
        double len = v3_length(half);
        if (len > 0) {
            half = v3_scale(half, 1 / len);
            double nh = v3_dot(half, n), e = s->spec_exp, hv = v3_dot(half, wi);
            if (nh > 0 && hv > 0) {
                double lobe = pow(nh, e);
                double value = s->k_spec * (e + 8) / (8 * M_PI) * lobe * cos_i;
                for (int j = 0; j < 3; j++)
                    f->v[j] += value * tint.v[j];
                pdf += s->k_spec / total * (e + 1) / (2 * M_PI) * lobe / (4 * hv);
            }
        }
    }
    for (int j = 0; j < 3; j++)
        f->v[j] *= s->lobe_scale;
    return pdf;
}

bool surface_sample(const Surface *s, Vec3 n, Vec3 v, double u0, double u1, double u2, Vec3 *wi)
{
    double total = mean3(s->albedo) + s->k_phong + s->k_spec;
    if (!(total > 0))
        return false;
    double w_d = mean3(s->albedo) / total, w_p = s->k_phong / total;
    if (u0 < w_d) {
        double r = sqrt(u1), phi = 2 * M_PI * u2;
        Vec3 a, b;
        v3_basis(n, &a, &b);
        *wi = v3_normalize(v3_add(v3_scale(n, sqrt(num_max(0.0, 1 - u1))),
                                  v3_add(v3_scale(a, r * cos(phi)), v3_scale(b, r * sin(phi)))));
    } else if (u0 < w_d + w_p) {
        *wi = power_cosine(reflect_dir(v, n), s->phong_size, u1, u2);
    } else {
        Vec3 half = power_cosine(n, s->spec_exp, u1, u2);
        *wi = reflect_dir(v, half);
    }
    return v3_dot(*wi, n) > 0;
}

/* ---- reflection and refraction ---- */

double fresnel_dielectric(double cos_i, double eta)
{
    double g2 = eta * eta + cos_i * cos_i - 1;
    if (g2 <= 0)
        return 1;
    double g = sqrt(g2), c = cos_i;
    double a = (g - c) / (g + c), b = (c * (g + c) - 1) / (c * (g - c) + 1);
    return num_min(1.0, 0.5 * a * a * (1 + b * b));
}

Col surface_reflectivity(const Surface *s, double cos_i, double eta)
{
    const Reflection *r = s->reflection;
    Col out;
    cos_i = num_min(1.0, num_max(0.0, cos_i));
    double frac = r->fresnel ? fresnel_dielectric(cos_i, eta) : pow(1 - cos_i, r->falloff);
    for (int j = 0; j < 3; j++)
        out.v[j] = num_max(0.0, frac * (&r->max.r)[j] + (1 - frac) * (&r->min.r)[j]);
    if (r->metallic > 0) {
        Surface m = *s;
        m.metallic = r->metallic;
        Col tint = metallic_tint(&m, cos_i);
        for (int j = 0; j < 3; j++)
            out.v[j] *= tint.v[j];
    }
    return out;
}

bool refract_dir(Vec3 v, Vec3 n, double eta, Vec3 *t)
{
    double c = -v3_dot(v, n);
    double k = 1 - eta * eta * (1 - c * c);
    if (k < 0)
        return false;
    *t = v3_normalize(v3_add(v3_scale(v, eta), v3_scale(n, eta * c - sqrt(k))));
    return true;
}

Col interior_fade(const Interior *in, double d, bool shadow_ray)
{
    Col out = col3(1, 1, 1);
    if (!(in->fade_distance > 0) || (shadow_ray && !(in->fade_power > 0)))
        return out;
    for (int j = 0; j < 3; j++) {
        double fc = (&in->fade_colour.r)[j];
        if (in->fade_power >= 1000)
            out.v[j] = exp(-(1 - fc) * d / in->fade_distance);
        else /* fade_power 0 gives POV-Ray's constant (1 + fade_colour) / 2 */
            out.v[j] = fc + (1 - fc) / (1 + pow(d / in->fade_distance, in->fade_power));
    }
    return out;
}
