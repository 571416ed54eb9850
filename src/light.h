/* light.h: the lights the renderer samples: POV-Ray point, spot, cylinder and parallel
 * lights (delta lights), emissive spheres (area lights sampled by solid angle) and the
 * constant background (an infinite light sampled uniformly over the sphere).
 *
 * Units follow shared docs povray-media-facts section 13: a POV-Ray light of colour C gives
 * irradiance 4 pi C A(d) wherever it reaches, with POV-Ray's fade, spot and cylinder factor
 * A and no 1/d^2. Never traces rays. */
#ifndef NR_LIGHT_H
#define NR_LIGHT_H

#include <stdbool.h>

#include "medium.h"
#include "scene.h"

typedef enum LightType {
    LIGHTTYPE_POV,
    LIGHTTYPE_SPHERE,
    LIGHTTYPE_BACKGROUND,
    LIGHTTYPE_SKY /* a sky_sphere: sampled by a table of its brightness over directions */
} LightType;

/* A sky's sampling table: SKY_PHI x SKY_Z cells of equal solid angle (longitude, and z
 * uniform in [-1, 1]), each with its share of the sky's brightness, mixed with a uniform
 * share so that every direction has a positive pdf. */
enum { SKY_PHI = 64, SKY_Z = 32 };
typedef struct SkyTable {
    double cdf[SKY_PHI * SKY_Z + 1];
    double uniform; /* the uniform share of the mixture */
} SkyTable;

typedef struct RenderLight {
    LightType type;
    const Light *pov; /* LIGHTTYPE_POV */
    Vec3 center;      /* LIGHTTYPE_SPHERE, world space */
    double radius;
    Col radiance;       /* sphere and background */
    const Scene *scene; /* sky: its radiance */
    SkyTable *sky;      /* sky: owned by the world */
    int prim;           /* the sphere's primitive, to recognise hits */
    bool lights_media;  /* POV-Ray: shadowless and media_interaction off lights skip media */
    bool casts_shadows; /* POV-Ray: shadowless lights are never occluded */
} RenderLight;

/* A sampled connection from point x towards a light. */
typedef struct LightSample {
    Vec3 wi;       /* unit direction from x to the light (the shadow ray's) */
    Vec3 wi_shade; /* the direction POV-Ray shades with: an area light's centre (unless
                    * area_illumination), else wi */
    double dist;   /* distance to the light (INFINITY for background and parallel lights) */
    Col radiance;  /* incident radiance, or for delta lights the irradiance 4 pi C A */
    double pdf;    /* solid-angle pdf; 1 for delta lights */
    bool delta;
} LightSample;

/* Fills a sky light's table from the scene's sky (false: out of memory). */
bool sky_light_build(RenderLight *l, const Scene *scene);
/* false when the light cannot reach x at all (behind a spotlight, inside the sphere...). */
bool light_sample(const RenderLight *l, Vec3 x, double u1, double u2, LightSample *s);
/* Solid-angle pdf with which light_sample from x would pick direction wi (0 for delta lights
 * and directions that miss). */
double light_pdf(const RenderLight *l, Vec3 x, Vec3 wi);
/* A spherical light that x sees as a point, within LIGHT_POINT_LIKE_SIN2 of its centre's
 * direction (sin^2 of its angular radius): that direction, and what any of its samples
 * brings per unit of the receiver's f, radiance over pdf (its radiance times its solid
 * angle); false for every other light, or one seen wider, where only a sample can say. */
#define LIGHT_POINT_LIKE_SIN2 1e-3
bool light_point_like(const RenderLight *l, Vec3 x, Vec3 *wi, Col *radiance_over_pdf);

/* Equiangular sampling (Kulla and Fajardo 2012): a distance t on a ray's interval (0, t_end)
 * with density proportional to 1 / |x(t) - light|^2, for lights at a point (POV-Ray point and
 * spot lights). A spotlight's interval is first clipped to its falloff cone, outside which it
 * gives no light; the clip may keep more, never less. */
typedef struct Equiangular {
    double foot;             /* t of the ray point nearest the light */
    double height;           /* that point's distance from the light */
    double theta_a, theta_b; /* the angles, seen from the light, of the interval's ends */
} Equiangular;

/* Whether equiangular sampling applies to this light at all. */
bool light_has_position(const RenderLight *l);
/* false when it does not apply to this ray: the light on the ray's line, or its cone missed. */
bool equiangular_setup(const RenderLight *l, Vec3 o, Vec3 d, double t_end, Equiangular *e);
double equiangular_sample(const Equiangular *e, double u, double *pdf);
/* The density of equiangular_sample at t; 0 outside the (clipped) interval. */
double equiangular_pdf(const Equiangular *e, double t);

#endif
