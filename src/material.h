/* material.h: surfaces as the renderer shades them. A texture at a point becomes a Surface:
 * POV-Ray's local model for POV-Ray's own lights (povray-surface-facts 1), physical lobes for
 * all other light (a Lambertian lobe, and normalised Phong and Blinn lobes whose peaks are
 * POV-Ray's phong and specular highlights), and POV-Ray's reflection, filter and transmit
 * (povray-surface-facts 2) as the weights of the mirror and pass-through branches.
 *
 * Directions: n is the shading normal on the viewer's side, v the unit direction of the
 * arriving ray (eye to point), l and wi unit directions from the point outwards. Never
 * traces rays, never samples lights. */
#ifndef NR_MATERIAL_H
#define NR_MATERIAL_H

#include <stdbool.h>

#include "medium.h"
#include "scene.h"

typedef struct Surface {
    Col pigment;
    double opacity;    /* POV-Ray's att: 1 - filter - transmit (legacy rule before 3.7) */
    Col pass;          /* what passes straight through: rgb * filter + transmit */
    Col albedo;        /* the diffuse lobe: pigment * diffuse * opacity */
    Col albedo_back;   /* POV-Ray's back diffuse, for its lights behind the surface */
    double brilliance; /* POV-Ray's lights only: cos^brilliance */
    double phong, phong_size, specular, spec_exp, metallic;
    double k_phong, k_spec; /* the physical lobes' albedos (peak = POV-Ray's highlight) */
    double lobe_scale;      /* below 1 where the lobes together would reflect more than 1 */
    Col ambient;            /* seen by camera, mirror and refraction rays only */
    Col emission;           /* pigment * emission * opacity */
    const Reflection *reflection;
    bool mirrors; /* the reflection is not black */
    bool conserve_energy;
} Surface;

/* The surface of texture t at world point p; ambient_light scales its ambient, version is
 * the scene's #version (its opacity rule); hit is where on the surface (the slope pattern). */
void surface_at(const Texture *t, Rgb ambient_light, double version, Vec3 p, const PatternHit *hit,
                Surface *s);

/* The plain texture a patterned texture t shows at world point p (t itself when plain): the
 * entry its pattern picks, or of the two it blends one chosen by u in [0, 1) in proportion
 * to its weight (so the average is POV-Ray's blend of the two). *q is the point in that
 * texture's space, *to_world maps its space to the world. */
const Texture *texture_pick(const Texture *t, Vec3 p, const PatternHit *hit, double u, Vec3 *q,
                            Xform *to_world);

/* The shading normal at p: n (on the viewer's side of v) perturbed by the texture's normal
 * pattern, kept on the viewer's side. With to_world (a picked entry's), p is in the
 * texture's space and n, v and the result in the world's. */
Vec3 surface_normal(const Texture *t, Vec3 p, Vec3 n, Vec3 v, const Xform *to_world);
/* Unit direction d perturbed by normal nm at point p of its space, POV-Ray's Perturb_Normal
 * (a camera normal's use); d itself where the pattern gives nothing finite. */
Vec3 normal_perturb(const Normal *nm, Vec3 p, Vec3 d);

/* POV-Ray's local model for one of its lights of unit colour seen at direction l: diffuse
 * with brilliance, and with highlights (not for shadowless lights) phong, specular and
 * metallic. A light behind the surface gives the back diffuse, or with double_illuminate the
 * front one; never highlights. */
Col surface_pov_light(const Surface *s, Vec3 n, Vec3 v, Vec3 l, bool highlights,
                      bool double_illuminate);

/* The physical lobes: BRDF times cos toward wi in *f; returns the solid-angle pdf with which
 * surface_sample picks wi (0 below the surface). */
double surface_eval(const Surface *s, Vec3 n, Vec3 v, Vec3 wi, Col *f);
/* A direction from the lobes, each chosen in proportion to its albedo; false if none. */
bool surface_sample(const Surface *s, Vec3 n, Vec3 v, double u0, double u1, double u2, Vec3 *wi);
/* The lobes' albedo (how much light they can reflect at most), for branch choices. */
double surface_lobe_weight(const Surface *s);
/* Whether POV-Ray's lights show on it at all (diffuse, back diffuse or highlights). */
bool surface_shades(const Surface *s);
/* Whether plain texture t lets every ray through unchanged where rays do not bend: it passes
 * all light and reflects, shades, glows and shows nothing (a clear container's rgbt 1). Its
 * shading normal then changes nothing either. */
bool texture_clear(const Texture *t, Rgb ambient_light, double version);

/* POV-Ray's reflectivity for incidence cosine cos_i (> 0), eta = n_to / n_from at the
 * boundary (the interior's ior for fresnel). */
Col surface_reflectivity(const Surface *s, double cos_i, double eta);
/* The unpolarised dielectric Fresnel reflectance (POV-Ray's formula); 1 beyond the critical
 * angle. */
double fresnel_dielectric(double cos_i, double eta);
/* Refraction of v through normal n (on v's side) with ratio eta = n_from / n_to; false on
 * total internal reflection. */
bool refract_dir(Vec3 v, Vec3 n, double eta, Vec3 *t);
Vec3 reflect_dir(Vec3 v, Vec3 n);
/* POV-Ray's interior fade after distance d inside: one factor per channel (1 when off). */
Col interior_fade(const Interior *in, double d, bool shadow_ray);

#endif
