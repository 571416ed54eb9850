/* render.c: the integrators. A path's life is radiance(); free flights and events follow
 * delta tracking, shadow rays ratio tracking, and the two are combined by the balance
 * heuristic on the null-scattering path space (Miller, Georgiev and Jarosz 2019) with the
 * ratio state of ns-mis-design section 1.5: beta = f/q, r_u = p_uni/q, r_l = p_nee/q per
 * channel, q being the pdf of what the hero channel actually did. Equation tags (D1)...(D13)
 * are that note's. Three refinements keep that single code path and its pdfs: homogeneous
 * stretches in closed form (closed_form), residual ratio tracking against the grid's lower
 * bounds (ratio_track), and equiangular vertices toward point-like lights as a second distance
 * technique, tracked by r_chain and r_e on the Flight (equiangular_vertices). mis guides its
 * scattering directions (guide.h, trained before the image on paths of its own): the guided
 * mixture's pdf is the direction pdf everywhere, and a weight window roulettes and splits the
 * guided paths (scatter).
 *
 * Never parses, never writes files; per-thread counters are summed at the end, and the hot
 * path takes no lock and allocates nothing (but for a training path's samples, appended to
 * its tile's buffer, which grows to a bound). */
#include "config.h"

#include "render.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "geometry.h"
#include "guide.h"
#include "lightdepth.h"
#include "light.h"
#include "majorant.h"
#include "material.h"
#include "noise.h"
#include "medium.h"
#include "sampler.h"
#include "world.h"

enum {
    TILE = 16,
    MAX_COLLISIONS = 1 << 20, /* per flight: beyond this the path is dropped and counted */
};
#define RAY_EPSILON 1e-7 /* relative offset that keeps a ray off the surface it leaves */
#define MAJORANT_TOLERANCE 1e-6

const char *integrator_name(Integrator i)
{
    static const char *const names[INTEGRATOR_COUNT] = {"mis", "uni", "nee", "single", "dirmis"};
    return names[i];
}

/* Aligned to a cache line each, so that threads counting never share one. */
typedef struct Counters {
    _Alignas(64) uint64_t density_lookups, null_collisions, real_collisions, majorant_violations;
    uint64_t nan_discarded, zero_pdf, null_loop_capped, samples_clamped, marched;
    uint64_t guided; /* scattering vertices whose direction the guide's mixture chose */
    uint64_t split_copies, window_kills; /* weight_window's */
    uint64_t nee_rouletted;              /* connect_light's, by nee_keep */
    uint64_t camera_paths;               /* the image's paths, pixel_paths' included */
    double worst_violation;
    const MediumModel *worst_medium;
} Counters;

typedef struct Ctx {
    const World *w;
    Integrator integrator;
    int max_depth;
    bool use_grids;
    bool closed_forms;      /* homogeneous media in closed form (all but dirmis) */
    int n_equi;             /* lights the equiangular technique samples; 0 = off */
    const int *equi_lights; /* their indices in w->lights */
    int equi_strata;        /* equiangular vertices per camera ray through a medium */
    bool equi_covers_media; /* every light that lights media is one of them */
    Counters *count;
    Sampler *s;
    const Guide *guide;        /* NULL: phase sampling alone */
    struct GuideTrace *trace;  /* a training path's record of its vertices, or NULL */
    double pixel_estimate;     /* the training's estimate of this pixel; 0: no weight window */
    const LightDepths *depths; /* NULL, or depths to the lights (nee_keep) */
    int *splits_left;          /* copies the camera path's splits may still make */
} Ctx;

/* The weight window of weight_window: rouletted below centre / WEIGHT_WINDOW, split above
 * centre x WEIGHT_WINDOW, into MAX_SPLIT copies at most, SPLIT_BUDGET per camera path. */
#define WEIGHT_WINDOW 4.0
enum { MAX_SPLIT = 8, SPLIT_BUDGET = 64 };
/* NEE from a medium vertex whose connection promises less than NEE_ROULETTE x the pixel's
 * estimate, by the light-depth grid's transmittance, is rouletted before its shadow ray, kept
 * with its promise over that (NEE_MIN_KEEP at least, so that a grid that overestimates the
 * depth costs at most 1 / NEE_MIN_KEEP in that connection's variance). */
#define NEE_ROULETTE 0.3
#define NEE_MIN_KEEP 0.02

/* The share of guided scattering directions drawn from the guide (the rest from the phase
 * function): the defensive mixture that keeps a direction's weight f/p within 1 / (1 -
 * GUIDE_PROBABILITY) of phase sampling's, whatever the guide learned. */
#define GUIDE_PROBABILITY 0.75
/* The least Henyey-Greenstein g for which the guide gets a light component (guide_anchor_light). */
#define GUIDE_LIGHT_MIN_G 0.5

/* A training path's medium vertices: where it scattered, which way it left, and what its
 * estimate held then, so that the radiance it brought back along that direction is known at
 * its end (guide_record). */
typedef struct GuideVertex {
    Vec3 x, dir;
    double throughput; /* the path's MIS-aware weight on what arrives along dir */
    double L_before;   /* its estimate, NEE from this vertex included */
    double pdf;        /* of dir */
} GuideVertex;

typedef struct GuideTrace {
    int n;
    GuideVertex v[GUIDE_PATH_VERTICES];
} GuideTrace;

/* ---- small colour helpers ---- */

static Col col(double a, double b, double c)
{
    return (Col){{a, b, c}};
}
static Col col_all(double a)
{
    return col(a, a, a);
}
/* avg over the hero-channel choice, uniform c_k = 1/3 (ns-mis-design section 0) */
static double avg(Col c)
{
    return (c.v[0] + c.v[1] + c.v[2]) / 3.0;
}
static bool col_zero(Col c)
{
    return c.v[0] == 0 && c.v[1] == 0 && c.v[2] == 0;
}

/* Mitsuba's sanitising: a ratio that is not finite carries no information; 0, never NaN. */
static double finite_or_zero(double v)
{
    return isfinite(v) ? v : 0.0;
}

/* Off the surface a ray leaves: past the rounding of the hit point (relative to its distance
 * from the origin), but never past a thousandth of the object's box, so that a small object
 * far out is not stepped over (its far side, the medium inside it). */
static Vec3 offset(const World *w, const Hit *h, Vec3 dir)
{
    Vec3 p = h->p;
    double scale = 1 + num_max(fabs(p.x), num_max(fabs(p.y), fabs(p.z)));
    double eps = RAY_EPSILON * scale;
    const Prim *pr = &w->prims[h->prim];
    if (pr->bounded)
        eps = num_max(num_min(eps, 1e-3 * v3_length(v3_sub(pr->hi, pr->lo))), 1e-13 * scale);
    return v3_add(p, v3_scale(dir, eps));
}

/* ---- surfaces ---- */

enum { MAX_NESTED = 8 }; /* solids a path can be inside at once, for their iors */

/* The solids a ray is inside, innermost last, with their iors (POV-Ray's interior list: a
 * solid entered inside another counts as outside it, so entering B in A goes from A's ior
 * to B's). */
typedef struct Inside {
    int n;
    const void *solid[MAX_NESTED];
    double ior[MAX_NESTED];
} Inside;

static double ior_here(const Inside *in)
{
    return in->n > 0 ? in->ior[in->n - 1] : 1.0;
}

/* The ior beyond the surface of solid when leaving it: of the solid entered before it. */
static double ior_beyond(const Inside *in, const void *solid)
{
    for (int i = in->n - 1; i >= 0; i--)
        if (in->solid[i] != solid)
            return in->ior[i];
    return 1.0;
}

static bool is_inside(const Inside *in, const void *solid)
{
    for (int i = 0; i < in->n; i++)
        if (in->solid[i] == solid)
            return true;
    return false;
}

static void cross_surface(Inside *in, const Prim *pr, bool entering)
{
    if (!pr->solid)
        return;
    if (entering) {
        if (in->n == MAX_NESTED) /* deeper nesting forgets the outermost */
            memmove(in->solid, in->solid + 1, sizeof in->solid[0] * (MAX_NESTED - 1)),
                memmove(in->ior, in->ior + 1, sizeof in->ior[0] * (MAX_NESTED - 1)), in->n--;
        in->solid[in->n] = pr->solid;
        in->ior[in->n++] = pr->ior;
        return;
    }
    for (int i = in->n - 1; i >= 0; i--)
        if (in->solid[i] == pr->solid) {
            for (int k = i + 1; k < in->n; k++)
                in->solid[k - 1] = in->solid[k], in->ior[k - 1] = in->ior[k];
            in->n--;
            return;
        }
}

/* What a ray arriving at a surface does next, POV-Ray's three additive terms as branches
 * chosen at random (povray-surface-facts 2): pass through (straight, refracted, or totally
 * reflected) with weight `pass`, mirror reflection with weight `mirror`, or the lobes of the
 * surface's own shading; each with probability in proportion to its mean weight. */
typedef struct Branches {
    Col pass, mirror;
    double q_pass, q_mirror, q_lobe;
    bool bends;    /* the pass changes direction: refraction or total internal reflection */
    bool tir;      /* total internal reflection */
    Vec3 pass_dir; /* the direction after passing */
} Branches;

/* Whether rays bend between media of these indices of refraction. */
static bool bends(double n_from, double n_to)
{
    return fabs(n_from - n_to) > 1e-12 * n_to;
}

static void branches(const Surface *s, const Finish *fin, Col fade, Vec3 d, Vec3 n, double n_from,
                     double n_to, bool can_bounce, bool lobes, Branches *b)
{
    double cos_i = -v3_dot(d, n);
    Col R = col_all(0);
    if (s->mirrors)
        R = surface_reflectivity(s, cos_i, n_to / n_from);
    Col pass;
    for (int j = 0; j < 3; j++) {
        pass.v[j] = s->pass.v[j] * fin->refraction;
        if (s->conserve_energy) /* reflection takes its share of what lies behind */
            pass.v[j] *= num_max(0.0, 1 - R.v[j]);
    }
    b->tir = false;
    b->pass_dir = d;
    b->bends = bends(n_from, n_to);
    if (b->bends && avg(pass) > 0 && !refract_dir(d, n, n_from / n_to, &b->pass_dir)) {
        b->tir = true; /* POV-Ray: reflected, unfiltered, instead of the mirror term */
        b->pass_dir = reflect_dir(d, n);
        pass = col_all(1);
        R = col_all(0);
    }
    for (int j = 0; j < 3; j++)
        pass.v[j] *= fade.v[j];
    if (!can_bounce) { /* max_trace_level reached: POV-Ray's exhausted rays are black */
        R = col_all(0);
        if (b->bends)
            pass = col_all(0);
    }
    b->pass = pass;
    b->mirror = R;
    double wp = avg(pass), wr = avg(R), wl = lobes ? surface_lobe_weight(s) : 0;
    double total = wp + wr + wl;
    b->q_pass = total > 0 ? wp / total : 0;
    b->q_mirror = total > 0 ? wr / total : 0;
    b->q_lobe = total > 0 ? wl / total : 0;
}

/* ---- media at a point ---- */

typedef struct Coeffs {
    Col sigma_a, sigma_s, sigma_sx, emission; /* sigma_sx = extinction * sigma_s */
} Coeffs;

static Coeffs coefficients(const Ctx *c, const ActiveMedia *am, Vec3 x, const Col *majorant)
{
    Coeffs k = {col_all(0), col_all(0), col_all(0), col_all(0)};
    for (int i = 0; i < am->n; i++) {
        const MediumModel *m = am->m[i];
        Col rho = m->density_constant;
        if (!m->homogeneous) {
            rho = medium_density(m, x);
            c->count->density_lookups++;
        }
        double ext = m->media->extinction;
        for (int j = 0; j < 3; j++) {
            k.sigma_a.v[j] += rho.v[j] * m->sigma_a.v[j];
            k.sigma_s.v[j] += rho.v[j] * m->sigma_s.v[j];
            k.sigma_sx.v[j] += rho.v[j] * ext * m->sigma_s.v[j];
            k.emission.v[j] += rho.v[j] * m->emission.v[j];
        }
    }
    for (int j = 0; j < 3; j++) {
        double st = num_max(k.sigma_a.v[j] + k.sigma_sx.v[j], k.sigma_a.v[j] + k.sigma_s.v[j]);
        double maj = majorant->v[j];
        if (st > maj * (1 + MAJORANT_TOLERANCE) + 1e-300) {
            c->count->majorant_violations++;
            if (!(maj > 0) || st / maj > c->count->worst_violation) {
                c->count->worst_violation = maj > 0 ? st / maj : INFINITY;
                c->count->worst_medium = am->n == 1 ? am->m[0] : NULL;
            }
        }
    }
    return k;
}

/* The null coefficient sigma_maj - sigma_t weighs a null event; the chance of choosing one is
 * 1 - P_a - P_s, i.e. (sigma_maj - sigma_a - sigma_s) / sigma_maj. They differ only when a
 * POV-Ray media has extinction != 1 (sigma_t = sigma_a + extinction * sigma_s), and then the
 * ratio between them carries the difference, so scattering is still sampled at its own rate
 * (extinction 0 keeps its scattering) and the estimate stays unbiased. */
static double null_coefficient(const Coeffs *k, double maj, int j)
{
    return num_max(0.0, maj - k->sigma_a.v[j] - k->sigma_sx.v[j]);
}

/* Not a probability itself: the coefficient that sets it; divided by maj it is the chance. */
static double null_probability(const Coeffs *k, double maj, int j)
{
    return num_max(0.0, maj - k->sigma_a.v[j] - k->sigma_s.v[j]);
}

/* The phase function of overlapping media is their sigma_s-weighted mixture. Directions are
 * drawn with channel-independent weights (the channel mean of each medium's sigma_s), so that
 * p_dir is the same for every channel (ns-mis-design, the direction row of section 1.5). */
static double mixture_weight(const ActiveMedia *am, int i, Vec3 x, const Ctx *c, Col *ss_i)
{
    const MediumModel *m = am->m[i];
    Col rho = m->homogeneous ? m->density_constant : medium_density(m, x);
    (void)c;
    for (int j = 0; j < 3; j++)
        ss_i->v[j] = rho.v[j] * m->sigma_s.v[j];
    return avg(*ss_i);
}

/* f_k(w) = sum_m sigma_s,m,k p_m / sigma_s,k and the direction pdf, for direction w given the
 * path's direction d. */
static double phase_at(const ActiveMedia *am, Vec3 x, Vec3 d, Vec3 w, const Coeffs *k, const Ctx *c,
                       Col *f)
{
    double cos_t = v3_dot(w, d), total = 0, pdf = 0;
    if (am->n == 1) { /* f is the phase function itself: no density to look up at x */
        const Media *m = am->m[0]->media;
        double p = phase_eval(m->phase, m->eccentricity, cos_t);
        for (int j = 0; j < 3; j++)
            f->v[j] = k->sigma_s.v[j] > 0 ? p : 0;
        return p;
    }
    Col num = col_all(0);
    for (int i = 0; i < am->n; i++) {
        Col ss;
        double wt = mixture_weight(am, i, x, c, &ss);
        if (wt <= 0)
            continue;
        const Media *m = am->m[i]->media;
        double p = phase_eval(m->phase, m->eccentricity, cos_t); /* phase_sample's pdf too */
        total += wt;
        pdf += wt * p;
        for (int j = 0; j < 3; j++)
            num.v[j] += ss.v[j] * p;
    }
    for (int j = 0; j < 3; j++)
        f->v[j] = k->sigma_s.v[j] > 0 ? num.v[j] / k->sigma_s.v[j] : 0;
    return total > 0 ? pdf / total : 0;
}

static bool phase_pick(const ActiveMedia *am, Vec3 x, Vec3 d, const Ctx *c, Vec3 *w)
{
    if (am->n == 1) { /* one medium: nothing to choose, no density to look up */
        double u1 = sampler_next(c->s), u2 = sampler_next(c->s);
        phase_sample(am->m[0]->media->phase, am->m[0]->media->eccentricity, d, u1, u2, w);
        return true;
    }
    double weights[MAX_ACTIVE_MEDIA], total = 0;
    for (int i = 0; i < am->n; i++) {
        Col ss;
        weights[i] = mixture_weight(am, i, x, c, &ss);
        total += weights[i];
    }
    if (!(total > 0))
        return false;
    double u = sampler_next(c->s) * total;
    int pick = am->n - 1;
    for (int i = 0; i < am->n; i++) {
        if (u < weights[i]) {
            pick = i;
            break;
        }
        u -= weights[i];
    }
    const Media *m = am->m[pick]->media;
    double u1 = sampler_next(c->s), u2 = sampler_next(c->s);
    phase_sample(m->phase, m->eccentricity, d, u1, u2, w);
    return true;
}

/* ---- closed forms in homogeneous media ---- */

/* exp(-sigma t), and 1 for sigma 0 even at t = infinity (never 0 * inf) */
static double transmit(double sigma, double t)
{
    return sigma > 0 ? exp(-sigma * t) : 1.0;
}

static bool emits(const ActiveMedia *am)
{
    for (int i = 0; i < am->n; i++)
        if (am->m[i]->emits)
            return true;
    return false;
}

/* Media whose coefficients are the same all along an interval need no tracking: their
 * transmittance is exp(-sigma_t t) exactly (ns-mis-design 1.1). In closed form the NEE and
 * equiangular techniques make no null vertices there (pdf 1) and free flight samples only
 * scattering, at rate sigma_s (absorption is a weight), so neither returns the binary
 * estimates of tracking against a majorant equal to sigma_t. A medium that names its own
 * majorant asks to be tracked against it, and dirmis delta-tracks by definition. */
static bool closed_form(const Ctx *c, const ActiveMedia *am)
{
    if (!c->closed_forms)
        return false;
    for (int i = 0; i < am->n; i++)
        if (!am->m[i]->homogeneous || am->m[i]->media->majorant > 0)
            return false;
    return true;
}

static double extinction_of(const Coeffs *k, int j)
{
    return k->sigma_a.v[j] + k->sigma_sx.v[j];
}

/* The majorant segments of a stretch of ray: the medium's grid when it is alone there and has
 * one, else the constant sum of the media's majorants. */
static void walk_start(const Ctx *c, MajorantWalk *w, const ActiveMedia *am, const Ray *ray,
                       double t_end)
{
    const MediumModel *seg[MAX_ACTIVE_MEDIA];
    int n_seg = 0;
    Col rest = col_all(0);
    for (int i = 0; i < am->n; i++) {
        if (am->m[i]->segmented)
            seg[n_seg++] = am->m[i];
        else
            for (int j = 0; j < 3; j++)
                rest.v[j] += am->m[i]->majorant.v[j];
    }
    if (n_seg > 0) {
        majorant_walk_start_segments(w, seg, n_seg, rest, ray, t_end);
        return;
    }
    const MajorantGrid *g = (am->n == 1 && c->use_grids) ? am->m[0]->grid : NULL;
    majorant_walk_start(w, g, am->majorant, ray, t_end);
}

/* The optical depths a tracker keeps since its last tentative collision: of the majorant
 * (od) and of the rate it collides at (od_r, the residual rate maj - control, or maj). */
typedef struct Depths {
    Col od, od_r;
} Depths;

/* The rate a segment is tracked at: the residual maj - control where controls are used. */
static Col tracking_rate(Col maj, Col control, bool residual)
{
    Col r;
    for (int j = 0; j < 3; j++)
        r.v[j] = residual ? num_max(0.0, maj.v[j] - control.v[j]) : maj.v[j];
    return r;
}

static void depths_add(Depths *d, Col maj, Col rate, double len)
{
    for (int j = 0; j < 3; j++) { /* never 0 * inf */
        d->od.v[j] += maj.v[j] > 0 ? maj.v[j] * len : 0;
        d->od_r.v[j] += rate.v[j] > 0 ? rate.v[j] * len : 0;
    }
}

/* An optical depth drawn from the unit exponential: -ln(1 - u), log rather than log1p, for
 * 1 - u is exact for the sampler's u (multiples of 2^-53 below 1) and log is the faster. */
static double exp_depth(Sampler *s)
{
    return -log(1 - sampler_next(s));
}

static bool col_grey(Col c)
{
    return c.v[0] == c.v[1] && c.v[1] == c.v[2];
}

/* T_maj and T_rate from the last collision to one dt into the current segment; T_rate needs no
 * exponential of its own where no control was crossed (its depth is then T_maj's). */
static void depths_transmittance(const Depths *d, Col maj, Col rate, double dt, Col *T, Col *Tr)
{
    if (col_grey(maj) && col_grey(rate) && col_grey(d->od) && col_grey(d->od_r)) {
        /* a grey medium: the same depths in every channel, one channel's exponentials */
        double t = exp(-(d->od.v[0] + maj.v[0] * dt));
        bool same = d->od.v[0] == d->od_r.v[0] && maj.v[0] == rate.v[0];
        double tr = same ? t : exp(-(d->od_r.v[0] + rate.v[0] * dt));
        *T = col_all(t), *Tr = col_all(tr);
        return;
    }
    for (int j = 0; j < 3; j++) {
        T->v[j] = exp(-(d->od.v[j] + maj.v[j] * dt));
        bool same = d->od.v[j] == d->od_r.v[j] && maj.v[j] == rate.v[j];
        Tr->v[j] = same ? T->v[j] : exp(-(d->od_r.v[j] + rate.v[j] * dt));
    }
}

/* ---- shadow rays: ratio tracking (D4) with the MIS trackers of NEE step 3 ---- */

typedef struct ShadowResult {
    Col tr, a, b; /* transmittance estimate; p_nee/q and p_uni/q of the shadow path */
} ShadowResult;

static void ratio_track(const Ctx *c, const ActiveMedia *am, Ray ray, double t_end, int hero,
                        ShadowResult *sr)
{
    if (closed_form(c, am)) { /* a (NEE's pdf) is 1; b is free flight's chance to pass */
        Coeffs k = coefficients(c, am, ray.o, &am->majorant);
        for (int j = 0; j < 3; j++) {
            sr->tr.v[j] *= transmit(extinction_of(&k, j), t_end);
            sr->b.v[j] *= transmit(k.sigma_s.v[j], t_end);
        }
        return;
    }
    MajorantWalk walk;
    walk_start(c, &walk, am, &ray, t_end);
    /* Residual ratio tracking (Novak et al. 2014): where a grid cell's sigma_t is at least
     * its control, that much is taken in closed form and collisions come at the residual rate
     * maj - control only. The path's value is unchanged (T_maj sigma_n per null vertex, the
     * control being part of T_maj = T_control T_rate); only the tracker's pdf is the rate's.
     * Optical depths since the last tentative collision, of the majorant (od) and of the rate
     * (od_r): one exponential per collision, not per grid cell; the hero's target depth is
     * drawn once per flight (D1), which the exponential's memorylessness makes the same as
     * redrawing at every cell boundary. */
    Depths dep = {col_all(0), col_all(0)};
    double target = exp_depth(c->s);
    double t0, t1;
    Col maj, control;
    int n = 0;
    while (majorant_walk_next(&walk, &t0, &t1, &maj, &control)) {
        Col rate = tracking_rate(maj, control, c->closed_forms);
        double r_h = rate.v[hero], t = t0;
        for (;;) {
            double left = target - dep.od_r.v[hero];
            if (!(r_h > 0) || r_h * (t1 - t) < left) { /* no collision in this segment */
                depths_add(&dep, maj, rate, t1 - t);
                break;
            }
            if (++n >= MAX_COLLISIONS) {
                c->count->null_loop_capped++;
                sr->tr = col_all(0);
                return;
            }
            double dt = left / r_h;
            t += dt;
            Vec3 x = v3_add(ray.o, v3_scale(ray.d, t));
            Coeffs k = coefficients(c, am, x, &maj);
            Col T, Tr;
            depths_transmittance(&dep, maj, rate, dt, &T, &Tr);
            double q = Tr.v[hero] * r_h;
            if (c->integrator == INTEGRATOR_DIRMIS) {
                /* delta tracking (rate = maj): ratio tracking that ends at a real collision,
                 * the choice folded into q (next_event ignores a and b: directional MIS has no
                 * distance pdfs) */
                double P_null = null_probability(&k, r_h, hero) / r_h;
                if (!(sampler_next(c->s) < P_null)) {
                    sr->tr = col_all(0);
                    return;
                }
                q *= P_null;
            }
            for (int j = 0; j < 3; j++) {
                double sn = null_coefficient(&k, maj.v[j], j),
                       sn_p = null_probability(&k, maj.v[j], j);
                sr->tr.v[j] = finite_or_zero(sr->tr.v[j] * T.v[j] * sn / q); /* (D4) */
                sr->a.v[j] = finite_or_zero(sr->a.v[j] * Tr.v[j] * rate.v[j] / q);
                sr->b.v[j] = finite_or_zero(sr->b.v[j] * T.v[j] * sn_p / q);
            }
            dep = (Depths){col_all(0), col_all(0)};
            target = exp_depth(c->s);
            if (col_zero(sr->tr))
                return;
            /* roulette on the estimate only, never on a or b (NEE step 3) */
            Col ab = {{sr->a.v[0] + sr->b.v[0], sr->a.v[1] + sr->b.v[1], sr->a.v[2] + sr->b.v[2]}};
            double m = num_max(sr->tr.v[0], num_max(sr->tr.v[1], sr->tr.v[2])) / avg(ab);
            if (m < 0.05) {
                if (sampler_next(c->s) < 0.75) {
                    sr->tr = col_all(0);
                    return;
                }
                for (int j = 0; j < 3; j++)
                    sr->tr.v[j] /= 0.25;
            }
        }
    }
    /* the end of the tracked interval: the value T_maj,k over the pdf T_rate,h, infinite
     * depths giving 0, never NaN */
    for (int j = 0; j < 3; j++) {
        sr->tr.v[j] *= finite_or_zero(exp(dep.od_r.v[hero] - dep.od.v[j]));
        sr->a.v[j] *= finite_or_zero(exp(dep.od_r.v[hero] - dep.od_r.v[j]));
        sr->b.v[j] *= finite_or_zero(exp(dep.od_r.v[hero] - dep.od.v[j]));
    }
}

/* ---- transmittance by ray marching, for estimates no MIS weight looks into ---- */

/* Where a transmittance is a factor of the estimate alone (single scattering's equiangular
 * chain and its pass on through tracked media, whose distance pdfs are the light's and 1),
 * ratio tracking's null collisions are only a way to estimate it, and a noisy one: on a
 * function density most of a pixel's variance. This is the unbiased ray-marching estimator
 * of Kettunen et al. 2021 in its plainest form: T = exp(-tau) = exp(-tau_p) exp(tau_p - tau),
 * the pivot tau_p the integral of the majorant grid's cell midpoints (maj + control) / 2 along
 * the ray, exact and free; the second factor a power series sum_k (tau_p - tau)^k / k!, each
 * power a product of independent unbiased estimates X_i of tau_p - tau, summed to an order K
 * drawn by roulette and divided by P(K >= k). An estimate X marches N stratified points and
 * sums (mid - sigma_t) there, so |X| is at most the half-gap g = integral of (maj - control)
 * / 2 however the points fall. Every channel uses the same points and orders: no pdf depends
 * on the hero, so the trackers' ratios a and b stay 1. Estimates may be negative; their mean
 * is exact. Returns false (nothing done) where ratio tracking should go instead: a gap too
 * wide for a short series, or more cells than it keeps. */
enum { MARCH_CELLS = 128, MARCH_MAX_ORDER = 32 };
#define MARCH_MAX_GAP 2.0

typedef struct MarchCell {
    double t1; /* where the cell ends along the ray */
    Col mid;   /* (maj + control) / 2 */
} MarchCell;

static bool march_transmittance(const Ctx *c, const ActiveMedia *am, Ray ray, double t_end, Col *tr)
{
    MajorantWalk walk;
    walk_start(c, &walk, am, &ray, t_end);
    MarchCell cell[MARCH_CELLS];
    int n_cells = 0;
    Col pivot = col_all(0), gap = col_all(0);
    double t0, t1, start = 0, covered = 0;
    Col maj, control;
    while (majorant_walk_next(&walk, &t0, &t1, &maj, &control)) {
        if (n_cells == MARCH_CELLS || !isfinite(t1))
            return false;
        if (n_cells == 0) /* the grid may begin past the origin: no medium before it */
            start = covered = t0;
        double len = t1 - t0;
        cell[n_cells].t1 = t1;
        for (int j = 0; j < 3; j++) {
            double lo = num_min(control.v[j], maj.v[j]);
            cell[n_cells].mid.v[j] = 0.5 * (maj.v[j] + lo);
            pivot.v[j] += cell[n_cells].mid.v[j] * len;
            gap.v[j] += 0.5 * (maj.v[j] - lo) * len;
        }
        n_cells++;
        covered = t1;
        /* too loose already: give up before walking the rest (ratio tracking walks it) */
        if (!(num_max(gap.v[0], num_max(gap.v[1], gap.v[2])) <= MARCH_MAX_GAP))
            return false;
    }
    if (n_cells == 0) { /* the ray misses the grid: no medium of it on the way */
        c->count->marched++;
        return true;
    }
    double g = num_max(gap.v[0], num_max(gap.v[1], gap.v[2]));
    if (!(pivot.v[0] + pivot.v[1] + pivot.v[2] < INFINITY))
        return false;
    /* points per estimate: enough that one estimate's spread stays well under the gap */
    int n_points = 1 + (int)(4 * g);
    Col sum = col_all(1), term = col_all(1);
    double p_reach = 1; /* P(K >= k) */
    for (int k = 1; k <= MARCH_MAX_ORDER; k++) {
        /* orders 0 and 1 always; past them, on with chance min(1, 2g / k), which the terms'
         * bound g^k / k! makes small where they are */
        if (k >= 2) {
            double go_on = num_min(1.0, 2 * g / k);
            if (!(sampler_next(c->s) < go_on))
                break;
            p_reach *= go_on;
        }
        double u = sampler_next(c->s), dt = (covered - start) / n_points;
        Col x = col_all(0);
        int at = 0;
        for (int m = 0; m < n_points; m++) {
            double t = start + (m + u) * dt;
            while (at < n_cells - 1 && cell[at].t1 <= t)
                at++;
            Coeffs kc = coefficients(c, am, v3_add(ray.o, v3_scale(ray.d, t)), &am->majorant);
            for (int j = 0; j < 3; j++)
                x.v[j] += (cell[at].mid.v[j] - extinction_of(&kc, j)) * dt;
        }
        for (int j = 0; j < 3; j++) {
            term.v[j] *= x.v[j] / k; /* prod X_i / k! */
            sum.v[j] += term.v[j] / p_reach;
        }
        if (col_zero(term))
            break;
    }
    for (int j = 0; j < 3; j++)
        tr->v[j] *= finite_or_zero(exp(-pivot.v[j]) * sum.v[j]);
    c->count->marched++;
    return true;
}

/* The media but POV-Ray's fogs, their majorant sum recomputed. */
static void without_fog(ActiveMedia *am)
{
    int n = 0;
    Col maj = col_all(0);
    for (int i = 0; i < am->n; i++)
        if (!am->m[i]->fog) {
            am->m[n++] = am->m[i];
            for (int j = 0; j < 3; j++)
                maj.v[j] += am->m[i]->majorant.v[j];
        }
    if (n == am->n)
        return;
    am->n = n;
    am->majorant = maj;
}

/* A fog's optical depth over [0, width] of the ray as POV-Ray integrates it: width /
 * distance, for ground fog times the mean of its density 1 / (1 + h^2) (h over fog_offset in
 * units of fog_alt, 1 below) between the ends' heights (trace.cpp ComputeGroundFogColour). */
static double fog_depth(const MediumModel *m, Ray ray, double width, double distance)
{
    const Media *md = m->media;
    if (md->n_density != 1 || md->density[0].pattern != DENSITY_GROUND_FOG)
        return width / distance;
    const Density *d = &md->density[0];
    double y1 = v3_dot(ray.o, d->gradient), y2 = y1 + width * v3_dot(ray.d, d->gradient);
    double a = (y1 - d->fog_offset) / d->fog_alt, b = (y2 - d->fog_offset) / d->fog_alt;
    double mean;
    if (a <= 0 && b <= 0)
        mean = 1;
    else if (a <= 0)
        mean = (atan(b) - a) / (b - a);
    else if (b <= 0)
        mean = (atan(a) - b) / (a - b);
    else
        mean = fabs(a - b) > 1e-10 ? (atan(a) - atan(b)) / (a - b) : 1 / (a * a + 1);
    return width * mean / distance;
}

/* POV-Ray's fogs over [0, t_end] of the ray in closed form, as POV-Ray computes them
 * (trace.cpp ComputeFog): each fog's transmittance att_i (its turbulence, evaluated once at
 * the segment's middle, thinning it near the eye; its transmit bounding att_i below), the
 * colour they add, sum (1 - att_i) C_i, and the factor on what lies behind them,
 * prod att_i ((1 - f_i) + f_i C_i) with f_i the colour's filter. The fogs leave am (the media
 * left are tracked behind them: POV-Ray applies fog after media). False without fogs. */
static bool pov_fogs(ActiveMedia *am, Ray ray, double t_end, Col *add, Col *behind)
{
    *add = col_all(0);
    *behind = col_all(1);
    bool any = false;
    /* an escaping ray sees fog as far as majorant.c bounds rays */
    double width = isfinite(t_end)
                       ? t_end
                       : 1e7 * (1 + num_max(fabs(ray.o.x), num_max(fabs(ray.o.y), fabs(ray.o.z))));
    for (int i = 0; i < am->n; i++) {
        const MediumModel *m = am->m[i];
        const FogLook *fl = m->fog ? m->media->fog_look : NULL;
        if (!fl)
            continue;
        any = true;
        double tau = fog_depth(m, ray, width, fl->distance);
        Vec3 tv = fl->turbulence;
        if ((tv.x != 0 || tv.y != 0 || tv.z != 0) && isfinite(t_end)) {
            Vec3 q = v3_add(ray.o, v3_scale(ray.d, t_end / 2));
            double k = exp(-t_end / fl->distance); /* the farther, the less */
            double turb =
                turbulence1(q.x * tv.x, q.y * tv.y, q.z * tv.z, fl->octaves, fl->omega, fl->lambda);
            tau *= 1 - k * num_min(1.0, turb * fl->turb_depth);
        }
        double att = num_max(exp(-tau), fl->colour.transmit);
        for (int j = 0; j < 3; j++) {
            double c = (&fl->colour.r)[j];
            add->v[j] += (1 - att) * c;
            behind->v[j] *= att * (1 - fl->colour.filter + fl->colour.filter * c);
        }
    }
    if (any)
        without_fog(am);
    return any;
}

/* The plain texture a hit shows: a patterned texture's entry (two blended ones chosen at
 * random, a number drawn only then), *tp the point in its space, *to_world that space's map
 * to the world (set only for a patterned texture: a plain one's is the identity). */
/* The texture a hit shows: its mesh triangle's own, or the prim's. */
static const Texture *part_texture(const Prim *pr, int part)
{
    if (pr->part_textures && part >= 0 && pr->part_texture[part] >= 0)
        return &pr->part_textures[pr->part_texture[part]];
    return pr->texture;
}

static const Texture *hit_texture(const Ctx *c, const Texture *tex, const PatternHit *at, Vec3 *tp,
                                  Xform *to_world)
{
    if (!tex->map) {
        *tp = at->point;
        return tex;
    }
    return texture_pick(tex, at->point, at, sampler_next(c->s), tp, to_world);
}

/* POV-Ray's lights without media_attenuation shine through fog unattenuated. */
static bool fog_free(const RenderLight *l)
{
    return l->type == LIGHTTYPE_POV && !l->pov->media_attenuation;
}

/* One stretch of a shadow ray: whether a surface ends it before `remaining` (hit), where it
 * ends, and the media along it (those at its middle). */
static bool shadow_stretch(const World *w, const Ray *ray, double remaining, Hit *hit,
                           double *t_end, ActiveMedia *am)
{
    bool has_hit = geometry_intersect(&w->geometry, ray, 0, remaining, HIDDEN_FROM_SHADOWS, hit);
    *t_end = has_hit ? hit->t : remaining;
    world_media_at(w, v3_add(ray->o, v3_scale(ray->d, isinf(*t_end) ? 1.0 : 0.5 * *t_end)), am);
    return has_hit;
}

/* The shadow ray goes on past the surface it hit; false when nothing of it is left. The
 * offset moves the origin past the hit: it is counted, or the ray overshoots its end (and
 * hits the light it aims at) after a few crossings. */
static bool past_surface(const World *w, const Hit *hit, Ray *ray, double *remaining)
{
    Vec3 next_o = offset(w, hit, ray->d);
    *remaining -= v3_length(v3_sub(next_o, ray->o));
    ray->o = next_o;
    return *remaining > 0;
}

/* Transmittance from x towards a light sample, through interfaces and media. Transparent
 * surfaces pass the light straight through as POV-Ray's shadow rays do (povray-surface-facts
 * 3): for POV-Ray's lights, by filter and transmit even where the surface refracts; for
 * emitters and the sky, only where it does not bend rays (through glass they are reached by
 * refracted paths alone), by the weight and with the chance of the pass branch. */
/* marched: the transmittance is the estimate's alone (its a and b are not weighed against
 * another technique's), so it may be ray-marched (march_transmittance) */
static void shadow(const Ctx *c, Vec3 x, const LightSample *ls, bool through_fog, int hero,
                   bool marched, ShadowResult *sr)
{
    sr->tr = sr->a = sr->b = col_all(1);
    const World *w = c->w;
    const Scene *sc = w->scene;
    Ray ray = {x, ls->wi};
    double remaining = isinf(ls->dist) ? INFINITY : ls->dist * (1 - 1e-6);
    for (int crossings = 0; crossings < 1024; crossings++) {
        Hit hit;
        double t_end;
        ActiveMedia am;
        bool has_hit = shadow_stretch(w, &ray, remaining, &hit, &t_end, &am);
        Col fog_add, fog_behind;
        if (through_fog) /* POV-Ray: fog dims a light only with media_attenuation */
            without_fog(&am);
        else if (pov_fogs(&am, ray, t_end, &fog_add, &fog_behind))
            for (int j = 0; j < 3; j++)
                sr->tr.v[j] *= fog_behind.v[j];
        if (am.n > 0) {
            if (!marched || closed_form(c, &am) ||
                !march_transmittance(c, &am, ray, t_end, &sr->tr))
                ratio_track(c, &am, ray, t_end, hero, sr);
            if (col_zero(sr->tr))
                return;
        }
        if (!has_hit)
            return;
        const Prim *pr = &w->prims[hit.prim];
        if (pr->clear && (ls->delta || pr->ior == 1.0)) { /* passes all, as below */
            if (!past_surface(w, &hit, &ray, &remaining))
                return;
            continue;
        }
        Surface s;
        Vec3 tp;
        Xform to_world;
        bool front = v3_dot(hit.n, ray.d) < 0;
        PatternHit at = {hit.p, front ? hit.n : v3_scale(hit.n, -1), false, 0, 0};
        at.has_uv = geometry_hit_uv(&w->geometry, &hit, &at.u, &at.v);
        const Texture *tx = hit_texture(c, part_texture(pr, hit.part), &at, &tp, &to_world);
        surface_at(tx, sc->ambient_light, sc->version, tp, &at, &s);
        Col pass = s.pass;
        double q_pass = 1;
        if (!ls->delta) {
            if (pr->ior != 1.0) {
                sr->tr = col_all(0);
                return;
            }
            Branches br;
            branches(&s, &tx->finish, col_all(1), ray.d, front ? hit.n : v3_scale(hit.n, -1), 1, 1,
                     true, true, &br);
            pass = br.pass;
            q_pass = br.q_pass;
        }
        if (!(avg(pass) > 0) || !(q_pass > 0)) {
            sr->tr = col_all(0);
            return;
        }
        /* POV-Ray's fade of the chord inside (shadow rays: only with a fade_power) */
        Col fade = !front && pr->interior ? interior_fade(pr->interior, hit.t, true) : col_all(1);
        for (int j = 0; j < 3; j++) {
            sr->tr.v[j] *= pass.v[j] * fade.v[j];
            sr->b.v[j] *= q_pass; /* the unidirectional path would have chosen to pass */
        }
        if (!past_surface(w, &hit, &ray, &remaining))
            return;
    }
    sr->tr = col_all(0);
}

/* ---- the path ---- */

typedef struct Path {
    Col beta, r_u, r_l, L;
    int depth, hero;
    bool camera_or_specular; /* the next emitter hit uses (D11) */
    Vec3 last_vertex;        /* the last real vertex, where light pdfs are evaluated (D12) */
    bool reflected;  /* a mirror, lobe or phase function turned it: no longer a camera ray */
    int trace_level; /* mirror reflections and refractions so far (max_trace_level) */
    Inside inside;
    bool guided; /* a direction came from the guide's mixture: roulette by GUIDED_ROULETTE */
} Path;

/* The weight below which Russian roulette plays on a guided path (survive). */
#define GUIDED_ROULETTE 1e-3

/* Which lights NEE samples: all of them for mis and nee; only POV-Ray's point-like lights for
 * uni (which cannot hit them, so NEE is their only technique) and for single (POV-Ray
 * scatters light from its lights only). POV lights come first in the list. */
static int light_candidates(const Ctx *c)
{
    if (c->integrator == INTEGRATOR_MIS || c->integrator == INTEGRATOR_NEE ||
        c->integrator == INTEGRATOR_DIRMIS)
        return c->w->n_lights;
    return c->w->scene->n_lights;
}

/* The probability that NEE samples light l from a vertex. Every POV-Ray light is sampled at
 * every vertex, as POV-Ray shades with all of them (a scene of many spotlights would
 * otherwise mostly pick one that does not reach the point); of the other candidates
 * (emitters, the sky) one is picked uniformly. */
static double nee_light_prob(const Ctx *c, const RenderLight *l)
{
    int n_pov = c->w->n_pov_lights, others = light_candidates(c) - n_pov;
    return l - c->w->lights < n_pov ? 1.0 : others > 0 ? 1.0 / others : 0;
}

/* The interval of one free flight, with what the equiangular technique needs to weigh the
 * flight's own scattering vertex against it: the ratio p_E/q of the path so far, with the
 * interval's null vertices as ratio tracking would have made them (ns-mis-design 1.5 applied
 * to a second distance-sampling technique). */
typedef struct Flight {
    Vec3 o, d;
    double t_end;
    bool equiangular; /* the technique runs on this interval */
    Col r_chain;      /* r_u before the interval times p_E/q of its null vertices so far */
    int strata;       /* equiangular vertices on the interval, one per stratum */
    bool split;       /* closed form at the last vertex: free flight both scatters and passes */
    bool e_only;      /* tracked, at the last vertex: equiangular vertices alone, and pass on */
    Col p_scatter;    /* when split: each channel's chance of scattering on the interval */
    double t;         /* at the flight's real vertex: its distance */
    Col r_e;          /* at that vertex: p_E/q but for the distance pdf, which is the light's */
} Flight;

/* A vertex for NEE: in a medium (phase) or on a surface (diffuse). */
typedef struct Vertex {
    Vec3 x, d; /* position and the path's direction arriving there */
    bool in_medium;
    const ActiveMedia *am; /* in_medium */
    const Coeffs *k;
    const Flight *fl;           /* medium: the flight that made it, when equiangular ran there */
    const GuideMixture *guided; /* medium: the guide's product with the phase function, or
                                   NULL where directions come from the phase function alone */
    Vec3 n;                     /* surface: normal on the arriving side */
    const Surface *surf;
    bool double_illuminate; /* surface: POV-Ray's lights behind it light it too */
    Vec3 x_back;            /* surface: the point just behind it, where such light arrives */
    double choose_surface;  /* surface: probability the lobes were chosen */
    bool lobe_chosen;       /* surface: they were (NEE to emitters runs only then) */
} Vertex;

/* The defensive mixture's pdf at a guided vertex: the guide's product GUIDE_PROBABILITY of
 * the time, the phase function otherwise. */
static double guided_pdf(double p_guide, double p_phase)
{
    return GUIDE_PROBABILITY * p_guide + (1 - GUIDE_PROBABILITY) * p_phase;
}

static double vertex_eval(const Ctx *c, const Vertex *v, Vec3 wi, Col *f)
{
    if (v->in_medium) {
        double p_phase = phase_at(v->am, v->x, v->d, wi, v->k, c, f);
        if (!v->guided)
            return p_phase;
        return guided_pdf(guide_pdf(v->guided, wi), p_phase);
    }
    return v->choose_surface * surface_eval(v->surf, v->n, v->d, wi, f);
}

/* POV-Ray's local model for its light l from direction wi at a surface vertex, as f for a
 * light sample of irradiance 4 pi C: (POV-Ray's term per unit C) / 4 pi. */
static Col pov_local(const Vertex *v, const RenderLight *l, Vec3 wi)
{
    Col loc = surface_pov_light(v->surf, v->n, v->d, wi, l->casts_shadows, v->double_illuminate);
    for (int j = 0; j < 3; j++)
        loc.v[j] /= 4 * M_PI;
    return loc;
}

/* POV-Ray lights that shadowless or media_interaction off keep out of media (next_event). */
static bool lights_media(const RenderLight *l)
{
    return l->lights_media && l->casts_shadows;
}

/* Lights the equiangular technique can aim at: at a point, and lighting media. */
static bool equiangular_light(const RenderLight *l)
{
    return light_has_position(l) && lights_media(l);
}

/* p_E of distance t on the interval for light l (every such light is aimed at). */
static double equiangular_density(const RenderLight *l, const Flight *fl)
{
    Equiangular eq;
    if (!equiangular_light(l) || !equiangular_setup(l, fl->o, fl->d, fl->t_end, &eq))
        return 0;
    return fl->strata * equiangular_pdf(&eq, fl->t);
}

/* lightdepth.h's estimate: the optical depth from x to light's middle along the majorant
 * grid's cell midpoints (maj + control) / 2, march_transmittance's pivot, surfaces passed as
 * if clear and POV-Ray's fogs left out (an estimate only: too little depth keeps more shadow
 * rays, never a bias). No density lookups: about a microsecond a node. */
static double pivot_depth(const void *ctx, Vec3 x, int light)
{
    const Ctx *c = ctx;
    const RenderLight *l = &c->w->lights[light];
    LightSample ls;
    if (!l->lights_media || !l->casts_shadows || !light_sample(l, x, 0.5, 0.5, &ls))
        return 0;
    const World *w = c->w;
    Ray ray = {x, ls.wi};
    double remaining = isinf(ls.dist) ? INFINITY : ls.dist * (1 - 1e-6), tau = 0;
    for (int crossings = 0; crossings < 64; crossings++) {
        Hit hit;
        double t_end;
        ActiveMedia am;
        bool has_hit = shadow_stretch(w, &ray, remaining, &hit, &t_end, &am);
        without_fog(&am);
        if (am.n > 0 && isfinite(t_end)) {
            MajorantWalk walk;
            walk_start(c, &walk, &am, &ray, t_end);
            double t0, t1;
            Col maj, control;
            while (majorant_walk_next(&walk, &t0, &t1, &maj, &control))
                if (isfinite(t1))
                    tau += (avg(maj) + num_min(avg(control), avg(maj))) / 2 * (t1 - t0);
        }
        if (!has_hit || !past_surface(w, &hit, &ray, &remaining))
            break;
    }
    return tau;
}

/* The chance that NEE's connection from medium vertex v to light l goes on to its shadow
 * ray: 1, or where the light-depth grid's transmittance exp(-tau) says the light would bring
 * less than NEE_ROULETTE x the pixel's estimate (the connection's value with the trackers'
 * ratios a = b = 1), that promise over the threshold, NEE_MIN_KEEP at least. In a dense medium
 * the shadow rays from deep inside were half the time of all shadow rays and brought almost
 * nothing (tracking's own roulette ended them, but only after a few collisions). The value is
 * f times brought, the light's radiance over NEE's pdf of the direction, over share, the
 * light's chance P_L plus the MIS partner's pdf over NEE's (the balance heuristic's weight,
 * per unit of r_u). */
static double nee_keep(const Ctx *c, const Path *p, const Vertex *v, const RenderLight *l, Col f,
                       Col brought, double share)
{
    if (!(c->pixel_estimate > 0) || !l->casts_shadows)
        return 1;
    double tau = light_depths_at(c->depths, (int)(l - c->w->lights), v->x);
    if (tau < 0)
        return 1;
    double value = 0, pdf = 0;
    for (int j = 0; j < 3; j++) {
        value += p->beta.v[j] * f.v[j] * brought.v[j];
        pdf += p->r_u.v[j] * share;
    }
    double promise = pdf > 0 ? value / pdf * exp(-tau) : 0, bar = NEE_ROULETTE * c->pixel_estimate;
    return promise < bar ? num_max(NEE_MIN_KEEP, promise / bar) : 1;
}

/* nee_keep before the light is sampled, for a light that v sees as a point: its centre's
 * direction stands for every sample's (the promise only decides where the time goes), and
 * a connection rouletted away costs no light sample, phase function or guide pdf (in the
 * dense cloud three in four). The MIS partner is left out: a point-like light is nearly all
 * NEE's. -1: not point-like, decide after sampling. */
static double nee_keep_early(const Ctx *c, const Path *p, const Vertex *v, const RenderLight *l)
{
    Vec3 wc;
    Col brought, f;
    if (!v->in_medium || !c->depths || !light_point_like(l, v->x, &wc, &brought))
        return -1;
    phase_at(v->am, v->x, v->d, wc, v->k, c, &f);
    return nee_keep(c, p, v, l, f, brought, nee_light_prob(c, l));
}

/* (D13): light l sampled from the vertex, weighted against the unidirectional technique. */
static void connect_light(const Ctx *c, Path *p, const Vertex *v, const RenderLight *l)
{
    double u1 = sampler_next(c->s), u2 = sampler_next(c->s);
    if (v->in_medium && !l->lights_media)
        return;
    double keep = nee_keep_early(c, p, v, l);
    if (keep >= 0 && keep < 1 && !(sampler_next(c->s) < keep)) {
        c->count->nee_rouletted++;
        return;
    }
    LightSample ls;
    if (!light_sample(l, v->x, u1, u2, &ls))
        return;
    bool surface = !v->in_medium;
    if (surface && !ls.delta && !v->lobe_chosen)
        return; /* emitters are sampled from the lobes' vertex only (their MIS partner) */
    bool pov = surface && ls.delta && c->w->scene->light_model == LIGHTS_POV;
    Col f;
    double p_v = pov ? 0 : vertex_eval(c, v, ls.wi, &f);
    if (pov)
        f = pov_local(v, l, ls.wi_shade);
    Vec3 from = v->x;
    if (surface && ls.delta && v3_dot(ls.wi_shade, v->n) < 1e-10 &&
        (pov ? !col_zero(f) : v->double_illuminate) && light_sample(l, v->x_back, u1, u2, &ls)) {
        /* POV-Ray's double_illuminate and back diffuse: its point-like lights behind the
         * surface light it (|cos|), seen from just behind it. Only delta lights, which every
         * technique reaches by NEE alone, so no estimator misses what this adds. */
        if (pov) {
            f = pov_local(v, l, ls.wi_shade);
        } else {
            double cos_t = -v3_dot(ls.wi, v->n);
            for (int j = 0; j < 3; j++)
                f.v[j] = cos_t > 0 ? v->surf->albedo.v[j] * v->surf->lobe_scale / M_PI * cos_t : 0;
        }
        p_v = 0;
        from = v->x_back;
    }
    if (col_zero(f))
        return;
    double P_L = nee_light_prob(c, l);
    bool uni_partner = !ls.delta && c->integrator != INTEGRATOR_NEE;
    if (keep < 0 && v->in_medium && c->depths && ls.pdf > 0) {
        Col brought;
        for (int j = 0; j < 3; j++)
            brought.v[j] = ls.radiance.v[j] / ls.pdf;
        keep = nee_keep(c, p, v, l, f, brought, P_L + (uni_partner ? p_v / ls.pdf : 0));
        if (keep < 1 && !(sampler_next(c->s) < keep)) {
            c->count->nee_rouletted++;
            return;
        }
    }
    keep = keep < 0 ? 1 : keep;
    ShadowResult sr = {col_all(1), col_all(1), col_all(1)};
    if (l->casts_shadows)
        /* tracked: marching these too (a point light's connection has no partner) makes
         * the cloud 1.4x slower for 3 % less error, multiple scattering's noise dominating */
        shadow(c, from, &ls, fog_free(l), p->hero, false, &sr);
    else if (v->in_medium)
        return;
    if (col_zero(sr.tr))
        return;
    /* at a surface NEE to emitters runs only when the lobes were chosen: that choice is part
     * of the NEE path's pdf as much as of the unidirectional one's; NEE to delta lights runs
     * at every surface vertex */
    double chosen = v->in_medium || ls.delta ? 1.0 : v->choose_surface;
    Col denom;
    bool directional = c->integrator == INTEGRATOR_DIRMIS; /* Kutz 2017: direction pdfs only */
    /* the same path with this vertex placed by the equiangular technique (ns-mis-design 1.5) */
    double p_e = v->fl ? equiangular_density(l, v->fl) : 0;
    for (int j = 0; j < 3; j++) {
        double A = (directional ? 1 : sr.a.v[j]) * p->r_u.v[j] * chosen * P_L * ls.pdf;
        double B = uni_partner ? (directional ? 1 : sr.b.v[j]) * p->r_u.v[j] * p_v : 0;
        double E = p_e > 0 ? sr.a.v[j] * v->fl->r_e.v[j] * p_e : 0;
        denom.v[j] = A + B + E;
    }
    double d = avg(denom);
    if (!(d > 0)) {
        c->count->zero_pdf++;
        return;
    }
    for (int j = 0; j < 3; j++)
        p->L.v[j] += p->beta.v[j] * f.v[j] * sr.tr.v[j] * ls.radiance.v[j] / (d * keep);
}

/* NEE from the vertex: every POV-Ray light, and one of the other candidates (nee_light_prob). */
static void next_event(const Ctx *c, Path *p, const Vertex *v)
{
    const World *w = c->w;
    int n = light_candidates(c), n_pov = w->n_pov_lights < n ? w->n_pov_lights : n;
    for (int i = 0; i < n_pov; i++)
        connect_light(c, p, v, &w->lights[i]);
    if (n > n_pov) {
        int li = n_pov + (int)(sampler_next(c->s) * (n - n_pov));
        connect_light(c, p, v, &w->lights[li < n ? li : n - 1]);
    }
}

/* An emitter found by the path: (D11) after the camera or a specular vertex, else (D12). */
static void emitter_hit(const Ctx *c, Path *p, Col Le, int light, Vec3 dir)
{
    if (col_zero(Le))
        return;
    bool nee_samples_it = light >= 0 && light < light_candidates(c);
    if (c->integrator == INTEGRATOR_NEE && nee_samples_it && !p->camera_or_specular)
        return; /* NEE alone: this light is reached by sampling it from the last vertex */
    if (c->integrator == INTEGRATOR_SINGLE && p->depth > 0)
        return; /* POV-Ray scatters light from its lights only */
    double d;
    if (p->camera_or_specular || !nee_samples_it || c->integrator == INTEGRATOR_UNI) {
        d = avg(p->r_u);
    } else {
        const RenderLight *l = &c->w->lights[light];
        double pl = light_pdf(l, p->last_vertex, dir) * nee_light_prob(c, l);
        Col s;
        for (int j = 0; j < 3; j++)
            s.v[j] = p->r_u.v[j] + p->r_l.v[j] * pl; /* r_l itself is not changed */
        d = avg(s);
    }
    if (!(d > 0))
        return;
    for (int j = 0; j < 3; j++)
        p->L.v[j] += p->beta.v[j] * Le.v[j] / d;
}

/* Russian roulette at real vertices on the MIS-aware throughput (ns-mis-design 1.7). */
static bool survive(const Ctx *c, Path *p)
{
    double ru = avg(p->r_u);
    if (!(ru > 0))
        return false;
    double m = num_max(p->beta.v[0], num_max(p->beta.v[1], p->beta.v[2])) / ru;
    /* a guided path's weight falls where the guide turns it toward the light, by design (the
     * zero-variance walk): rouletted at weight 1, its survivors would carry weight 1 into the
     * bright places again, every firefly guiding removes put back. Below GUIDED_ROULETTE its
     * survivors carry that weight, which bounds them all the same. */
    double floor = p->guided ? GUIDED_ROULETTE : 1;
    if (m < floor && p->depth > 1) {
        if (sampler_next(c->s) >= m / floor)
            return false;
        for (int j = 0; j < 3; j++)
            p->beta.v[j] *= floor / m;
    }
    return true;
}

/* After a direction with pdf p_dir and value f is chosen at a real vertex (D10). */
static bool new_direction(Path *p, Col f, double p_dir, double chosen)
{
    if (!(p_dir > 0))
        return false;
    for (int j = 0; j < 3; j++) {
        p->beta.v[j] *= f.v[j] / p_dir;
        p->r_l.v[j] = p->r_u.v[j] * chosen / p_dir; /* chosen: see next_event */
    }
    p->camera_or_specular = false;
    return !col_zero(p->beta);
}

typedef enum FlightEnd { FLIGHT_REACHED_END, FLIGHT_SCATTERED, FLIGHT_PATH_ENDS } FlightEnd;

/* The mean cosine of the phase functions at x, weighted as phase_at mixes them: the lobe
 * guide_product multiplies the guide by (Henyey-Greenstein's g; POV-Ray's other types are
 * taken as isotropic there, which only makes the product a rougher guess, never a bias). */
static double phase_mean_cosine(const ActiveMedia *am, Vec3 x, const Ctx *c)
{
    if (am->n == 1)
        return am->m[0]->media->phase == PHASE_HENYEY_GREENSTEIN ? am->m[0]->media->eccentricity
                                                                 : 0;
    double g = 0, total = 0;
    for (int i = 0; i < am->n; i++) {
        Col ss;
        double wt = mixture_weight(am, i, x, c, &ss);
        const Media *m = am->m[i]->media;
        total += wt;
        g += m->phase == PHASE_HENYEY_GREENSTEIN ? wt * m->eccentricity : 0;
    }
    return total > 0 ? g / total : 0;
}

/* A training path remembers the vertex it leaves along w (guide.h). */
static void trace_vertex(const Ctx *c, const Path *p, Vec3 x, Vec3 w, double p_dir)
{
    GuideTrace *t = c->trace;
    if (!t || t->n >= GUIDE_PATH_VERTICES) /* an image path: nothing to record */
        return;
    double ru = avg(p->r_u);
    if (!(ru > 0))
        return;
    t->v[t->n++] = (GuideVertex){x, w, avg(p->beta) / ru, avg(p->L), p_dir};
}

static void trace(const Ctx *c, Path *p, Ray ray);

/* A new direction from vertex v (in a medium): from the guide's product where v has one, the
 * share GUIDE_PROBABILITY of the time, else from the phase function; ray leaves along it. */
static FlightEnd leave_vertex(const Ctx *c, Path *p, const Vertex *v, Ray *ray)
{
    Vec3 w;
    Col f;
    double p_dir;
    if (v->guided && sampler_next(c->s) < GUIDE_PROBABILITY) {
        double u0 = sampler_next(c->s), u1 = sampler_next(c->s), u2 = sampler_next(c->s);
        double p_guide = guide_sample(v->guided, u0, u1, u2, &w);
        if (!(p_guide > 0))
            return FLIGHT_PATH_ENDS;
        /* vertex_eval's mixture, the guide's pdf being the one just computed */
        p_dir = guided_pdf(p_guide, phase_at(v->am, v->x, v->d, w, v->k, c, &f));
    } else if (phase_pick(v->am, v->x, ray->d, c, &w)) {
        p_dir = vertex_eval(c, v, w, &f);
    } else {
        return FLIGHT_PATH_ENDS;
    }
    if (!new_direction(p, f, p_dir, 1.0))
        return FLIGHT_PATH_ENDS;
    p->last_vertex = v->x;
    if (!survive(c, p))
        return FLIGHT_PATH_ENDS;
    trace_vertex(c, p, v->x, w, p_dir);
    ray->o = v->x;
    ray->d = w;
    return FLIGHT_SCATTERED;
}

/* The split path's other copies, each from vertex v to its end, their estimates added to
 * p's. */
static void split_path(const Ctx *c, Path *p, const Vertex *v, Ray ray, int copies)
{
    for (int i = 0; i < copies; i++) {
        Path q = *p;
        q.L = col_all(0);
        Ray r = ray;
        if (leave_vertex(c, &q, v, &r) == FLIGHT_SCATTERED)
            trace(c, &q, r);
        for (int j = 0; j < 3; j++)
            p->L.v[j] += q.L.v[j];
    }
}

/* Russian roulette and splitting by the guide's estimate (Vorba and Krivanek 2016, adjoint-
 * driven): a path at a guided vertex should weigh about pixel / expected, the pixel's
 * estimate over the radiance the guide expects the vertex to scatter on, so that what it
 * brings is about the pixel's value, neither a firefly nor a waste of time. Far below that
 * weight it is rouletted (survivors weigh that much); far above it is split into copies
 * that share its weight, each going on by itself. Returns the copies, 0 when the path ends
 * here. */
static int weight_window(const Ctx *c, Path *p, double expected)
{
    double ru = avg(p->r_u);
    if (!(c->pixel_estimate > 0) || !(expected > 0) || !(ru > 0))
        return 1;
    double weight = avg(p->beta) / ru, centre = c->pixel_estimate / expected;
    if (!isfinite(weight) || !isfinite(centre) || !(centre > 0))
        return 1; /* no window to hold it to */
    if (weight < centre / WEIGHT_WINDOW) {
        double q = weight / centre;
        if (sampler_next(c->s) >= q) {
            c->count->window_kills++;
            return 0;
        }
        for (int j = 0; j < 3; j++)
            p->beta.v[j] /= q;
        return 1;
    }
    if (weight <= centre * WEIGHT_WINDOW || *c->splits_left <= 0)
        return 1;
    int n = weight / centre < MAX_SPLIT ? (int)(weight / centre) : MAX_SPLIT;
    if (n > *c->splits_left + 1)
        n = *c->splits_left + 1;
    *c->splits_left -= n - 1;
    c->count->split_copies += (uint64_t)(n - 1);
    for (int j = 0; j < 3; j++)
        p->beta.v[j] /= n;
    return n;
}

/* A real scattering vertex at x, beta and r_u already updated for it (D8): NEE, then a new
 * direction from the phase function, or where the guide knows the place, from the defensive
 * mixture of the guide's product with it and the phase function itself. That mixture's pdf
 * is the direction's pdf everywhere the unidirectional technique is weighed: in r_l for the
 * emitter the path may hit (D10) and in NEE's weight at this vertex (connect_light). */
/* A guided vertex (the leaf of x learned where light comes from): NEE weighed against the
 * guided mixture, the weight window, and a direction from that mixture. */
static FlightEnd scatter_guided(const Ctx *c, Path *p, Vertex *v, const GuideMixture *learned,
                                Ray *ray)
{
    GuideMixture product;
    if (!guide_product(c->guide, learned, v->x, ray->d, phase_mean_cosine(v->am, v->x, c),
                       &product)) {
        next_event(c, p, v);
        return leave_vertex(c, p, v, ray);
    }
    v->guided = &product;
    next_event(c, p, v);
    p->guided = true;
    c->count->guided++;
    int copies = weight_window(c, p, product.radiance);
    if (copies < 1)
        return FLIGHT_PATH_ENDS;
    if (copies > 1)
        split_path(c, p, v, *ray, copies - 1);
    return leave_vertex(c, p, v, ray);
}

static FlightEnd scatter(const Ctx *c, Path *p, const ActiveMedia *am, Ray *ray, Vec3 x,
                         const Coeffs *k, const Flight *fl)
{
    p->depth++;
    c->count->real_collisions++;
    Vertex v = {.x = x,
                .d = ray->d,
                .in_medium = true,
                .am = am,
                .k = k,
                .fl = fl->equiangular ? fl : NULL};
    const GuideMixture *learned = c->guide ? guide_lookup(c->guide, x) : NULL;
    if (learned && c->integrator != INTEGRATOR_SINGLE)
        return scatter_guided(c, p, &v, learned, ray);
    next_event(c, p, &v);
    if (c->integrator == INTEGRATOR_SINGLE)
        return FLIGHT_PATH_ENDS;
    return leave_vertex(c, p, &v, ray);
}

/* One equiangular vertex at distance t, reached with the chain's estimate and trackers, lit by
 * l; p_e is its density over the choice of light and stratum. */
static void equiangular_connect(const Ctx *c, Path *p, const ActiveMedia *am, const Flight *fl,
                                const RenderLight *l, double t, double p_e,
                                const ShadowResult *chain)
{
    Vec3 x = v3_add(fl->o, v3_scale(fl->d, t));
    Coeffs k = coefficients(c, am, x, &am->majorant);
    LightSample ls;
    if (col_zero(k.sigma_s) || !light_sample(l, x, 0.5, 0.5, &ls))
        return;
    Vertex v = {.x = x, .d = fl->d, .in_medium = true, .am = am, .k = &k};
    Col f;
    vertex_eval(c, &v, ls.wi, &f);
    if (col_zero(f))
        return;
    ShadowResult sr = {col_all(1), col_all(1), col_all(1)};
    /* where free flight does not weigh in (e_only) and the light is a point, no other
     * technique reaches this connection: only its transmittance's value matters */
    shadow(c, x, &ls, fog_free(l), p->hero, fl->e_only && ls.delta, &sr);
    if (col_zero(sr.tr))
        return;
    double P_L = nee_light_prob(c, l);
    Col denom;
    for (int j = 0; j < 3; j++) {
        /* free flight's density of scattering at t, given that it scatters when split */
        double p_u = fl->e_only ? 0 : chain->b.v[j] * k.sigma_s.v[j];
        if (fl->split)
            p_u = fl->p_scatter.v[j] > 0 ? p_u / fl->p_scatter.v[j] : 0;
        denom.v[j] = sr.a.v[j] * p->r_u.v[j] * (chain->a.v[j] + p_u * P_L * ls.pdf / p_e);
    }
    double d = avg(denom);
    if (!(d > 0)) {
        c->count->zero_pdf++;
        return;
    }
    for (int j = 0; j < 3; j++)
        p->L.v[j] += p->beta.v[j] * chain->tr.v[j] * k.sigma_s.v[j] * f.v[j] * sr.tr.v[j] *
                     ls.radiance.v[j] / (p_e * d);
}

/* The equiangular technique on one interval (Kulla and Fajardo 2012): scattering vertices at
 * distances drawn toward each point-like light, reached by ratio tracking (or in closed form)
 * and connected to that light; weighed against free flight then NEE to the same light, with
 * both pdfs of the same null-scattering path: p_E = p_eq(t) T_maj sigma_maj per null vertex,
 * p_U = T_maj sigma_n per null vertex times sigma_s P_L at t. fl->strata vertices split the
 * light's distance cdf into equal strata, one shifted number placing all of them, so each has
 * density strata x p_eq on its own stratum; one tracking pass, resumed from vertex to vertex,
 * gives every chain (the tracker is memoryless). Adds to L; the path goes on. */
static void equiangular_toward(const Ctx *c, Path *p, const ActiveMedia *am, const Flight *fl,
                               const RenderLight *l)
{
    double u = sampler_next(c->s);
    Equiangular eq;
    if (!equiangular_setup(l, fl->o, fl->d, fl->t_end, &eq))
        return;
    ShadowResult chain = {col_all(1), col_all(1), col_all(1)};
    double tracked_to = 0;
    for (int k = 0; k < fl->strata; k++) {
        double pdf_t, t = equiangular_sample(&eq, (k + u) / fl->strata, &pdf_t);
        if (!(t > tracked_to && t < fl->t_end && pdf_t > 0 && isfinite(pdf_t)))
            continue;
        Ray from = {v3_add(fl->o, v3_scale(fl->d, tracked_to)), fl->d};
        /* the chain's transmittance is the estimate's alone where free flight does not weigh
         * in (e_only): marched; else tracked, for the pdfs the MIS weights need */
        if (!fl->e_only || !march_transmittance(c, am, from, t - tracked_to, &chain.tr))
            ratio_track(c, am, from, t - tracked_to, p->hero, &chain);
        tracked_to = t;
        if (col_zero(chain.tr))
            return; /* every later vertex would carry this zero */
        equiangular_connect(c, p, am, fl, l, t, fl->strata * pdf_t, &chain);
    }
}

static void equiangular_vertices(const Ctx *c, Path *p, const ActiveMedia *am, const Flight *fl)
{
    for (int i = 0; i < c->n_equi; i++)
        equiangular_toward(c, p, am, fl, &c->w->lights[c->equi_lights[i]]);
}

/* The split flight of single scattering: a vertex forced onto the interval, t drawn from
 * sigma_s,h exp(-sigma_s,h t) / P_h with P_h the hero's chance of scattering there, for NEE on
 * a copy of the path; and the path itself passes on with weight T(t_end) and pdf 1 (so r_u and
 * r_l stay as they are). Each channel's pdf of the forced vertex divides by its own P_j. */
static FlightEnd flight_split(const Ctx *c, Path *p, const ActiveMedia *am, Ray *ray, double t_end,
                              Flight *fl, const Coeffs *k, double u)
{
    const int h = p->hero;
    double ss_h = k->sigma_s.v[h], P_h = fl->p_scatter.v[h];
    double t = ss_h > 0 && P_h > 0 ? -log1p(-u * P_h) / ss_h : INFINITY;
    if (t < t_end) {
        Path s = *p;
        Ray r = *ray;
        double q = ss_h * exp(-ss_h * t) / P_h; /* (D8), conditioned on scattering */
        fl->t = t;
        for (int j = 0; j < 3; j++) {
            double ss = k->sigma_s.v[j], P = fl->p_scatter.v[j];
            fl->r_e.v[j] = finite_or_zero(fl->r_chain.v[j] / q);
            s.beta.v[j] = finite_or_zero(s.beta.v[j] * ss * transmit(extinction_of(k, j), t) / q);
            s.r_u.v[j] = P > 0 ? finite_or_zero(s.r_u.v[j] * ss * transmit(ss, t) / P / q) : 0;
        }
        scatter(c, &s, am, &r, v3_add(ray->o, v3_scale(ray->d, t)), k, fl);
        p->L = s.L;
    }
    for (int j = 0; j < 3; j++)
        p->beta.v[j] *= transmit(extinction_of(k, j), t_end);
    return col_zero(p->beta) ? FLIGHT_PATH_ENDS : FLIGHT_REACHED_END;
}

/* Free flight through homogeneous media in closed form: emission integrated exactly (D6),
 * scattering sampled at the hero's rate sigma_s, absorption and out-scattering by extinction
 * a weight; r_u carries each channel's chance of the same event, r_l that NEE's transmittance
 * has pdf 1 here (see closed_form). */
static FlightEnd flight_closed_form(const Ctx *c, Path *p, const ActiveMedia *am, Ray *ray,
                                    double t_end, Flight *fl, const Coeffs *coeffs)
{
    const int h = p->hero;
    const Coeffs k = *coeffs;
    if (!col_zero(k.emission) && p->depth < c->max_depth) {
        double ru = avg(p->r_u);
        for (int j = 0; j < 3; j++) {
            double st = extinction_of(&k, j);
            double along = st > 0 ? -expm1(-st * t_end) / st : t_end; /* int_0^t_end T dt */
            if (ru > 0)
                p->L.v[j] += finite_or_zero(p->beta.v[j] * k.emission.v[j] * along / ru);
        }
    }
    double ss_h = k.sigma_s.v[h], u = sampler_next(c->s);
    if (fl->split)
        return flight_split(c, p, am, ray, t_end, fl, &k, u);
    double t = ss_h > 0 ? -log1p(-u) / ss_h : INFINITY;
    if (!(t < t_end)) { /* (D9): no scattering on the interval */
        double q = transmit(ss_h, t_end);
        for (int j = 0; j < 3; j++) {
            p->beta.v[j] = finite_or_zero(p->beta.v[j] * transmit(extinction_of(&k, j), t_end) / q);
            p->r_u.v[j] = finite_or_zero(p->r_u.v[j] * transmit(k.sigma_s.v[j], t_end) / q);
            p->r_l.v[j] = finite_or_zero(p->r_l.v[j] / q);
        }
        return col_zero(p->beta) ? FLIGHT_PATH_ENDS : FLIGHT_REACHED_END;
    }
    if (p->depth >= c->max_depth)
        return FLIGHT_PATH_ENDS;
    double q = ss_h * exp(-ss_h * t); /* (D8) */
    fl->t = t;
    for (int j = 0; j < 3; j++) {
        fl->r_e.v[j] = finite_or_zero(fl->r_chain.v[j] / q);
        double ss = k.sigma_s.v[j];
        p->beta.v[j] = finite_or_zero(p->beta.v[j] * ss * transmit(extinction_of(&k, j), t) / q);
        p->r_u.v[j] = finite_or_zero(p->r_u.v[j] * ss * transmit(ss, t) / q);
    }
    return scatter(c, p, am, ray, v3_add(ray->o, v3_scale(ray->d, t)), &k, fl);
}

/* Delta tracking along [0, t_end) of ray through the media am: emission scored at every
 * tentative collision, then absorption, real scattering or a null event (D3). Before it, on
 * the same interval, the equiangular technique when a point-like light can be aimed at. */
static FlightEnd flight(const Ctx *c, Path *p, const ActiveMedia *am, Ray *ray, double t_end)
{
    const int h = p->hero;
    Flight fl = {.o = ray->o, .d = ray->d, .t_end = t_end};
    bool closed = closed_form(c, am);
    Coeffs k0;
    if (closed)
        k0 = coefficients(c, am, ray->o, &am->majorant);
    /* single scattering's one vertex ends the path, so the flight need not choose between
     * scattering and passing on (a binary estimate of what lies beyond): it does both */
    fl.split = closed && c->integrator == INTEGRATOR_SINGLE && p->depth + 1 == c->max_depth;
    for (int j = 0; fl.split && j < 3; j++)
        fl.p_scatter.v[j] = -expm1(-k0.sigma_s.v[j] * t_end);
    /* Tracked media: where every light that lights media can be aimed at, the equiangular
     * vertices alone cover single scattering's one vertex, and the flight only passes on, by
     * ratio tracking (no binary choice, no second connection). Not with emission, which free
     * flight scores (D6). */
    fl.e_only = !closed && c->integrator == INTEGRATOR_SINGLE && p->depth + 1 == c->max_depth &&
                c->equi_covers_media && !emits(am);
    if (c->n_equi > 0 && p->depth < c->max_depth) {
        fl.equiangular = true;
        fl.strata = p->depth == 0 ? c->equi_strata : 1;
        fl.r_chain = p->r_u;
        equiangular_vertices(c, p, am, &fl);
    }
    if (closed)
        return flight_closed_form(c, p, am, ray, t_end, &fl, &k0);
    if (fl.e_only) { /* the pass on, with the tracker's pdf for every channel (r_u) */
        ShadowResult pass = {col_all(1), col_all(1), col_all(1)};
        if (!march_transmittance(c, am, *ray, t_end, &pass.tr))
            ratio_track(c, am, *ray, t_end, h, &pass);
        for (int j = 0; j < 3; j++) {
            p->beta.v[j] *= pass.tr.v[j];
            p->r_u.v[j] *= pass.a.v[j];
        }
        return col_zero(p->beta) ? FLIGHT_PATH_ENDS : FLIGHT_REACHED_END;
    }
    MajorantWalk walk;
    walk_start(c, &walk, am, ray, t_end);
    /* optical depths since the last tentative collision, of the majorant and of the residual
     * rate at which NEE's and the equiangular technique's trackers would have made the same
     * null vertices (see ratio_track) */
    Depths dep = {col_all(0), col_all(0)};
    /* uni never weighs against those techniques: its rate stays the majorant (Tr = T) */
    bool residual = c->closed_forms && c->integrator != INTEGRATOR_UNI;
    double target = exp_depth(c->s); /* (D1) */
    double t0, t1;
    Col maj, control;
    int n = 0;
    while (majorant_walk_next(&walk, &t0, &t1, &maj, &control)) {
        Col rate = tracking_rate(maj, control, residual);
        double sm_h = maj.v[h], t = t0;
        for (;;) {
            double left = target - dep.od.v[h];
            if (!(sm_h > 0) || sm_h * (t1 - t) < left) { /* (D2): on to the next segment */
                depths_add(&dep, maj, rate, t1 - t);
                break;
            }
            if (++n >= MAX_COLLISIONS) {
                c->count->null_loop_capped++;
                return FLIGHT_PATH_ENDS;
            }
            double dt = left / sm_h;
            t += dt;
            Vec3 x = v3_add(ray->o, v3_scale(ray->d, t));
            Coeffs k = coefficients(c, am, x, &maj);
            Col T, Tr;
            depths_transmittance(&dep, maj, rate, dt, &T, &Tr);
            double Th = T.v[h];
            dep = (Depths){col_all(0), col_all(0)};
            target = exp_depth(c->s);

            if (!col_zero(k.emission) && p->depth < c->max_depth) { /* (D6) */
                double q = Th * sm_h;
                Col re;
                for (int j = 0; j < 3; j++)
                    re.v[j] = p->r_u.v[j] * T.v[j] * maj.v[j] / q;
                double d = avg(re);
                if (d > 0)
                    for (int j = 0; j < 3; j++)
                        p->L.v[j] += p->beta.v[j] * T.v[j] * k.emission.v[j] / (q * d);
            }

            double P_a = k.sigma_a.v[h] / sm_h, P_s = k.sigma_s.v[h] / sm_h; /* (D3) */
            double u = sampler_next(c->s);
            if (u < P_a)
                return FLIGHT_PATH_ENDS; /* absorption: its emission is already scored */
            if (u < P_a + P_s) {
                if (p->depth >= c->max_depth)
                    return FLIGHT_PATH_ENDS;
                double q = Th * k.sigma_s.v[h]; /* (D8) */
                fl.t = t;
                for (int j = 0; j < 3; j++) {
                    fl.r_e.v[j] = finite_or_zero(fl.r_chain.v[j] * Tr.v[j] / q);
                    p->beta.v[j] = finite_or_zero(p->beta.v[j] * T.v[j] * k.sigma_s.v[j] / q);
                    p->r_u.v[j] = finite_or_zero(p->r_u.v[j] * T.v[j] * k.sigma_s.v[j] / q);
                }
                return scatter(c, p, am, ray, x, &k, &fl);
            }
            c->count->null_collisions++; /* (D7) */
            double q = Th * null_probability(&k, sm_h, h);
            if (!(q > 0)) {
                c->count->zero_pdf++;
                return FLIGHT_PATH_ENDS;
            }
            for (int j = 0; j < 3; j++) {
                double sn = null_coefficient(&k, maj.v[j], j);
                double sn_p = null_probability(&k, maj.v[j], j);
                p->beta.v[j] = finite_or_zero(p->beta.v[j] * T.v[j] * sn / q);
                p->r_u.v[j] = finite_or_zero(p->r_u.v[j] * T.v[j] * sn_p / q);
                /* dirmis: r_l follows r_u, so that r_l / r_u stays chosen / p_dir */
                double l_pdf =
                    c->integrator == INTEGRATOR_DIRMIS ? T.v[j] * sn_p : Tr.v[j] * rate.v[j];
                p->r_l.v[j] = finite_or_zero(p->r_l.v[j] * l_pdf / q);
                fl.r_chain.v[j] = finite_or_zero(fl.r_chain.v[j] * Tr.v[j] * rate.v[j] / q);
            }
            if (col_zero(p->beta))
                return FLIGHT_PATH_ENDS;
        }
    }
    for (int j = 0; j < 3; j++) { /* (D9): the flight reaches the end of the interval */
        double r = j == h ? 1.0 : finite_or_zero(exp(dep.od.v[h] - dep.od.v[j]));
        p->beta.v[j] *= r, p->r_u.v[j] *= r;
        /* NEE's tracker would have passed with chance T_rate,j (T_maj for dirmis) */
        double od_l = c->integrator == INTEGRATOR_DIRMIS ? dep.od.v[j] : dep.od_r.v[j];
        p->r_l.v[j] *= finite_or_zero(exp(dep.od.v[h] - od_l));
    }
    return col_zero(p->beta) ? FLIGHT_PATH_ENDS : FLIGHT_REACHED_END;
}

/* A path from ray on, to its end: what it finds adds to p->L (ns-mis-design 1.8). A split
 * path's copies (split_path) go on through here too. */
static void trace(const Ctx *c, Path *p, Ray ray)
{
    const World *w = c->w;
    /* The media along a stretch are those at its middle. From a scattering vertex, which lay
     * on the last stretch with no surface between, they are the last stretch's, unless the
     * surfaces the ray sees have changed (a camera ray's first vertex: no_image objects
     * appear, no_reflection ones vanish). */
    ActiveMedia am;
    unsigned media_for = 0; /* the hidden bits am was found for; 0: to be found */
    for (int bounces = 0; bounces < 1 << 16; bounces++) {
        Hit hit;
        /* POV-Ray's no_image and no_reflection: before the path's first vertex it is a camera
         * ray (passing through transparent surfaces), after it a reflection */
        unsigned hidden =
            p->depth == 0 && !p->reflected ? HIDDEN_FROM_CAMERA : HIDDEN_FROM_REFLECTIONS;
        bool has_hit = geometry_intersect(&w->geometry, &ray, 0, INFINITY, hidden, &hit);
        double t_end = has_hit ? hit.t : INFINITY;
        if (media_for != hidden) {
            Vec3 mid = v3_add(ray.o, v3_scale(ray.d, has_hit ? 0.5 * t_end : 1.0));
            world_media_at(w, mid, &am);
        }
        media_for = 0;
        Col fog_add, fog_behind;
        if (pov_fogs(&am, ray, t_end, &fog_add, &fog_behind)) {
            /* the fogs in front of the segment's media, as POV-Ray layers them */
            double ru = avg(p->r_u);
            for (int j = 0; j < 3 && ru > 0 && p->depth < c->max_depth; j++)
                p->L.v[j] += finite_or_zero(p->beta.v[j] * fog_add.v[j] / ru);
            for (int j = 0; j < 3; j++)
                p->beta.v[j] *= fog_behind.v[j];
            if (col_zero(p->beta))
                return;
        }
        if (am.n > 0) {
            FlightEnd e = flight(c, p, &am, &ray, t_end);
            if (e == FLIGHT_PATH_ENDS)
                return;
            if (e == FLIGHT_SCATTERED) {
                media_for = hidden;
                continue;
            }
        }
        if (!has_hit) {
            /* beta already holds the flight's transmittance to infinity: an absorbing
             * atmosphere hides the background, as in POV-Ray */
            Rgb sky = sky_radiance(w->scene, ray.d);
            emitter_hit(c, p, col(sky.r, sky.g, sky.b), w->background_light, ray.d);
            return;
        }
        const Prim *pr = &w->prims[hit.prim];
        const Scene *sc = w->scene;
        bool front = v3_dot(hit.n, ray.d) < 0;
        Vec3 n = front ? hit.n : v3_scale(hit.n, -1); /* on the arriving side */
        double n_from = front ? ior_here(&p->inside) : pr->ior;
        double n_to = !pr->solid ? n_from : front ? pr->ior : ior_beyond(&p->inside, pr->solid);
        if (pr->clear && !bends(n_from, n_to)) { /* branches' certain pass, unshaded */
            cross_surface(&p->inside, pr, front);
            ray.o = offset(w, &hit, ray.d);
            continue;
        }
        /* POV-Ray's fade of the stretch inside, which dims only what passes out through the
         * surface (trace.cpp), not the surface's shading or its reflection */
        Col fade = !front && pr->interior && is_inside(&p->inside, pr->solid)
                       ? interior_fade(pr->interior, hit.t, false)
                       : col_all(1);
        Surface s;
        Vec3 tp;
        Xform to_world;
        const Texture *base = part_texture(pr, hit.part);
        bool mapped = base->map != NULL;
        PatternHit at = {hit.p, n, false, 0, 0};
        at.has_uv = geometry_hit_uv(&w->geometry, &hit, &at.u, &at.v);
        const Texture *tx = hit_texture(c, base, &at, &tp, &to_world);
        surface_at(tx, sc->ambient_light, sc->version, tp, &at, &s);
        /* the shading normal: POV-Ray's normal pattern on top of the surface's own (offsets
         * keep to the geometric one) */
        Vec3 ns = surface_normal(tx, tp, n, ray.d, mapped ? &to_world : NULL);
        if (pr->emissive) /* both sides glow, as POV-Ray's finish emission does */
            emitter_hit(c, p, s.emission, pr->light, ray.d);
        if (sc->light_model == LIGHTS_POV && p->camera_or_specular && !col_zero(s.ambient)) {
            /* POV-Ray's ambient: seen by camera, mirror and refraction rays, lighting nothing */
            double d = avg(p->r_u);
            for (int j = 0; d > 0 && j < 3; j++)
                p->L.v[j] += p->beta.v[j] * s.ambient.v[j] / d;
        }
        Branches br;
        bool lobes = c->integrator != INTEGRATOR_SINGLE && p->depth < c->max_depth;
        branches(&s, &tx->finish, fade, ray.d, ns, n_from, n_to,
                 p->trace_level < sc->max_trace_level, lobes, &br);
        /* a number only where there is a choice: the low Sobol dimensions stay with the
         * decisions that vary (a clear container's wall takes none) */
        int n_branches = (br.q_pass > 0) + (br.q_mirror > 0) + (br.q_lobe > 0);
        double u = n_branches > 1 ? sampler_next(c->s) : 0.5;
        bool pass = br.q_pass > 0 && u < br.q_pass;
        bool mirror = !pass && br.q_mirror > 0 && u < br.q_pass + br.q_mirror;
        bool lobe = !pass && !mirror && br.q_lobe > 0;
        Vertex v = {.x = offset(w, &hit, n),
                    .d = ray.d,
                    .in_medium = false,
                    .n = ns,
                    .surf = &s,
                    .double_illuminate = pr->double_illuminate,
                    .x_back = offset(w, &hit, v3_scale(n, -1)),
                    .choose_surface = br.q_lobe,
                    .lobe_chosen = lobe};
        /* NEE from every surface vertex to POV-Ray's lights, to emitters from the lobes' */
        if (p->depth < c->max_depth && (lobe || (c->w->n_pov_lights > 0 && surface_shades(&s))))
            next_event(c, p, &v);
        if (pass) {
            for (int j = 0; j < 3; j++) {
                p->beta.v[j] *= br.pass.v[j] / br.q_pass;
                if (c->integrator != INTEGRATOR_DIRMIS)
                    p->r_l.v[j] /= br.q_pass; /* NEE passes without choosing */
            }
            if (col_zero(p->beta))
                return;
            if (br.bends) { /* a specular vertex: what it sees next is weighed by (D11) */
                p->trace_level++;
                p->camera_or_specular = true;
            }
            if (!br.tir)
                cross_surface(&p->inside, pr, front);
            ray.d = br.pass_dir;
            ray.o = offset(w, &hit, ray.d);
            continue;
        }
        if (mirror) {
            for (int j = 0; j < 3; j++)
                p->beta.v[j] *= br.mirror.v[j] / br.q_mirror;
            if (col_zero(p->beta))
                return;
            p->trace_level++;
            p->camera_or_specular = true;
            p->reflected = true;
            ray.d = reflect_dir(ray.d, ns);
            if (v3_dot(ray.d, n) <= 0) /* a bump turned it into the surface */
                ray.d = reflect_dir(ray.d, n);
            ray.o = offset(w, &hit, ray.d);
            continue;
        }
        if (!lobe)
            return;
        p->depth++;
        Vec3 wo;
        if (!surface_sample(&s, ns, ray.d, sampler_next(c->s), sampler_next(c->s),
                            sampler_next(c->s), &wo) ||
            v3_dot(wo, n) <= 0) /* below the geometric surface: the path ends there */
            return;
        Col f;
        double p_dir = vertex_eval(c, &v, wo, &f);
        if (!new_direction(p, f, p_dir, v.choose_surface))
            return;
        p->last_vertex = v.x;
        p->reflected = true;
        if (!survive(c, p))
            return;
        ray.o = v.x;
        ray.d = wo;
    }
    return;
}

/* The radiance arriving along ray at the camera. */
static Col radiance(const Ctx *c, Ray ray)
{
    Path p = {col_all(1), col_all(1), col_all(1), col_all(0), 0,   0,
              true,       ray.o,      false,      0,          {0}, false};
    p.hero = (int)(sampler_next(c->s) * 3);
    if (p.hero > 2)
        p.hero = 2;
    trace(c, &p, ray);
    return p.L;
}

/* The camera's ray through image point (x0, y0) in [-1/2, 1/2]^2, POV-Ray's for each type
 * (povray-surface-facts 10); false where the type has none (outside a fisheye's circle). */
static bool camera_ray(const Camera *cam, double x0, double y0, Ray *ray)
{
    Vec3 across = v3_add(v3_scale(cam->right, x0), v3_scale(cam->up, y0));
    Vec3 D = v3_normalize(cam->direction), R = v3_normalize(cam->right), U = v3_normalize(cam->up);
    double deg = M_PI / 180;
    switch (cam->type) {
    case CAMERA_ORTHOGRAPHIC:
        *ray = (Ray){v3_add(cam->location, across), D};
        return true;
    case CAMERA_FISHEYE: {
        double x = 2 * x0 * v3_length(cam->right), y = 2 * y0 * v3_length(cam->up);
        double r = sqrt(x * x + y * y);
        if (r > 1)
            return false;
        double theta = r * cam->angle / 2 * deg, phi = atan2(y, x);
        Vec3 side = v3_add(v3_scale(R, cos(phi)), v3_scale(U, sin(phi)));
        *ray = (Ray){cam->location,
                     v3_normalize(v3_add(v3_scale(D, cos(theta)), v3_scale(side, sin(theta))))};
        return true;
    }
    case CAMERA_ULTRA_WIDE_ANGLE: {
        double a = x0 * cam->angle * deg,
               b = y0 * cam->angle * v3_length(cam->up) / v3_length(cam->right) * deg;
        Vec3 d =
            v3_add(v3_add(v3_scale(R, sin(a)), v3_scale(U, sin(b))), v3_scale(D, cos(a) * cos(b)));
        if (!(v3_length(d) > 0))
            return false;
        *ray = (Ray){cam->location, v3_normalize(d)};
        return true;
    }
    case CAMERA_PANORAMIC: { /* 180 degrees across, tan of the height up */
        double az = (0.5 - x0) * M_PI, el = M_PI * y0;
        double ty = fabs(M_PI / 2 - fabs(el)) < 1e-10 ? copysign(1e10, el) : tan(el);
        /* POV-Ray's panoramic camera keeps the vectors' lengths */
        Vec3 d = v3_add(v3_add(v3_scale(cam->right, cos(az)), v3_scale(cam->up, ty)),
                        v3_scale(cam->direction, sin(az)));
        *ray = (Ray){cam->location, v3_normalize(d)};
        return true;
    }
    case CAMERA_CYLINDER: {
        /* POV-Ray's stretch along the straight axis: |up| for types 1 and 3, |right| else */
        double aspect = cam->cylinder_type == 1 || cam->cylinder_type == 3 ? v3_length(cam->up)
                                                                           : v3_length(cam->right);
        double a = x0 * cam->angle * deg, b = y0 * cam->angle * deg;
        Vec3 o = cam->location, d;
        switch (cam->cylinder_type) {
        case 1: /* around up, a fixed viewpoint */
            d = v3_add(v3_add(v3_scale(R, sin(a)), v3_scale(U, y0 * aspect)), v3_scale(D, cos(a)));
            break;
        case 2: /* around right */
            d = v3_add(v3_add(v3_scale(R, x0 * aspect), v3_scale(U, sin(b))), v3_scale(D, cos(b)));
            break;
        case 3: /* around up, the viewpoint moving along it */
            d = v3_add(v3_scale(R, sin(a)), v3_scale(D, cos(a)));
            o = v3_add(o, v3_scale(U, y0 * aspect));
            break;
        default: /* 4: around right, the viewpoint moving along it */
            d = v3_add(v3_scale(U, sin(b)), v3_scale(D, cos(b)));
            o = v3_add(o, v3_scale(R, x0 * aspect));
            break;
        }
        *ray = (Ray){o, v3_normalize(d)};
        return true;
    }
    case CAMERA_SPHERICAL: { /* longitude about up, latitude about right */
        double lon = x0 * cam->angle * deg, lat = y0 * cam->v_angle * deg;
        Vec3 d = v3_add(v3_scale(v3_add(v3_scale(D, cos(lon)), v3_scale(R, sin(lon))), cos(lat)),
                        v3_scale(U, sin(lat)));
        *ray = (Ray){cam->location, v3_normalize(d)};
        return true;
    }
    default:
        *ray = (Ray){cam->location, v3_normalize(v3_add(cam->direction, across))};
        return true;
    }
}

/* POV-Ray's focal blur (tracepixel.cpp JitterCameraRay): the eye moved across the view by a
 * uniform point of the disc of radius aperture / 4, the ray turned to meet the pinhole ray
 * on the focal plane, focal_distance along the direction. */
static void focal_blur(const Camera *cam, Vec3 raw_dir, double u1, double u2, Ray *ray)
{
    double r = 0.25 * cam->aperture * sqrt(u1), phi = 2 * M_PI * u2;
    Vec3 xp = v3_normalize(v3_cross(cam->up, cam->direction));
    Vec3 yp = v3_normalize(v3_cross(cam->direction, xp));
    Vec3 shift = v3_sub(v3_scale(xp, r * cos(phi)), v3_scale(yp, r * sin(phi)));
    Vec3 d = v3_scale(raw_dir, cam->focal_distance / v3_length(cam->direction));
    d = v3_sub(d, shift);
    if (!(v3_length(d) > 0))
        return;
    ray->o = v3_add(ray->o, shift);
    ray->d = v3_normalize(d);
}

/* ---- the image: passes of one sample per pixel, tiles shared by a thread pool ---- */

/* One pass is one sample in every pixel; the workers share its tiles, then meet at a barrier
 * where one of them closes the pass (progress, time limit). Passes never overlap, so every
 * pixel sums its samples in pass order whatever thread took them: same seed, same bytes. */
typedef struct Job {
    const World *w;
    const RenderOptions *opt;
    const Camera *cam;
    RenderSums *sums;     /* the caller's (RenderOptions.sums) or own */
    ExactSum *sum, *sum2; /* sums->sum, sums->sum2: per pixel and channel, samples, squares */
    ExactSum *sum_odd;    /* sums->sum_odd: per pixel and channel, the samples of odd index */
    size_t n_values;      /* the region's pixels x 3 */
    RenderRegion region;  /* the pixels rendered */
    int pass, n_tiles, tiles_x;
    int first_pass; /* the sums' passes when this render began (a checkpoint's) */
    int next_tile;  /* taken with __atomic */
    bool stop, progress;
    double start, elapsed;
    Counters *counters; /* one per thread */
    int n_equi;         /* lights for the equiangular technique, 0 when it is off */
    int *equi_lights;
    bool equi_covers_media;
    /* Path guiding: before the image's passes, training passes over a lattice of pixels
     * spread over the whole frame (whatever the region: every piece of an image learns the
     * same guide), of their own samples, never in the image; round r has 2^r passes and ends
     * with a fit. */
    Guide *guide;     /* NULL: no guiding */
    bool training;    /* the pass in flight is a training pass */
    int train_pass;   /* training passes done */
    int train_round;  /* fits done */
    int lattice_step; /* training pixels: every lattice_step-th in x and y */
    int lattice_w, lattice_h, train_tiles_x, n_train_tiles;
    double training_s; /* the training's time, of elapsed */
    double *lattice_L; /* per lattice pixel: its training samples' sum (their mean radiance) */
    double *last_L, *last_L2; /* per lattice pixel: the last round's samples' sum and squares */
    double *paths;       /* per lattice pixel, after the training: pixel_paths' average; NULL: 1 */
    double *estimate;    /* per lattice pixel, after the training: the weight window's pixel
                            estimate; NULL before, and without guiding */
    double *window;      /* estimate's storage */
    bool guide_useful;   /* after the training: some leaf guides */
    LightDepths *depths; /* after it: NULL, or nee_keep's */
    pthread_barrier_t barrier;
    pthread_mutex_t gate;
    pthread_cond_t open;
    bool started;
    int workers;
} Job;

typedef struct Worker {
    Job *job;
    int index;
} Worker;

/* The training lattice's point nearest pixel (x, y), as an index. */
static size_t lattice_point(const Job *job, int x, int y)
{
    int lx = x / job->lattice_step, ly = y / job->lattice_step;
    lx = lx < job->lattice_w ? lx : job->lattice_w - 1;
    ly = ly < job->lattice_h ? ly : job->lattice_h - 1;
    return (size_t)ly * (size_t)job->lattice_w + (size_t)lx;
}

/* The training's estimate of pixel (x, y) for the weight window: its lattice point's, 0
 * without one. */
static double pixel_estimate(const Job *job, int x, int y)
{
    return job->estimate ? job->estimate[lattice_point(job, x, y)] : 0;
}

/* Adaptive sampling, unbiased: a sample of a pixel whose training samples spread more is the
 * mean of more paths (Neyman's allocation, paths in proportion to their standard deviation):
 * PIXEL_PATHS_MEDIAN where the spread is the median lattice point's, at least 1 and at most
 * PIXEL_PATHS_MAX. The count comes from the training alone, never from the image's own
 * samples, so every sample is an unbiased mean of its paths whatever the count; a fractional
 * average alternates the counts around it (error diffusion from an offset of the pixel's),
 * the two samples of a pair alike, so that the odd-even variance (sampler.h) sees the paths'
 * spread and not the counts'. The spread is the samples' variance of the last round (the guide
 * nearest the image's), averaged over PIXEL_PATHS_RADIUS lattice points around: a point's own 16
 * samples of a heavy-tailed estimate would be mostly noise. */
#define PIXEL_PATHS_MEDIAN 3
#define PIXEL_PATHS_MAX 8
#define PIXEL_PATHS_RADIUS 3
#define PIXEL_PATHS_SEED 0x9e3779b97f4a7c15ULL

static int pixel_paths(const Job *job, int x, int y, uint64_t pixel, uint64_t sample)
{
    if (!job->paths)
        return 1;
    double a = job->paths[lattice_point(job, x, y)];
    if (!(a > 1))
        return 1;
    double offset =
        (double)(sampler_mix(job->opt->seed ^ PIXEL_PATHS_SEED ^ pixel) >> 11) * 0x1p-53;
    double pair = (double)(sample / 2);
    int n = (int)(floor(a * (pair + 1) + offset) - floor(a * pair + offset));
    return n < 1 ? 1 : n > PIXEL_PATHS_MAX ? PIXEL_PATHS_MAX : n;
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* pixel_paths' averages from the last round's samples (none when it had fewer than 2). */
static void plan_pixel_paths(Job *job, int n)
{
    int lw = job->lattice_w, lh = job->lattice_h, R = PIXEL_PATHS_RADIUS;
    size_t points = (size_t)lw * (size_t)lh;
    double *var = calloc(points, sizeof *var), *spread = calloc(points, sizeof *spread),
           *sorted = calloc(points, sizeof *sorted);
    job->paths = n >= 2 ? calloc(points, sizeof *job->paths) : NULL;
    if (!var || !spread || !sorted || !job->paths) {
        free(job->paths); /* out of memory: one path per sample, as without */
        job->paths = NULL;
        free(var), free(spread), free(sorted);
        return;
    }
    for (size_t i = 0; i < points; i++) {
        double mean = job->last_L[i] / n;
        var[i] = num_max(0, (job->last_L2[i] - n * mean * mean) / (n - 1));
    }
    size_t lit = 0;
    for (int y = 0; y < lh; y++)
        for (int x = 0; x < lw; x++) {
            double sum = 0;
            int k = 0;
            for (int v = y - R; v <= y + R; v++)
                for (int u = x - R; u <= x + R; u++)
                    if (u >= 0 && u < lw && v >= 0 && v < lh)
                        sum += var[(size_t)v * lw + u], k++;
            double sd = sqrt(sum / k);
            spread[(size_t)y * lw + x] = isfinite(sd) ? sd : 0;
            if (spread[(size_t)y * lw + x] > 0)
                sorted[lit++] = spread[(size_t)y * lw + x];
        }
    qsort(sorted, lit, sizeof *sorted, compare_doubles);
    double median = lit > 0 ? sorted[lit / 2] : 0;
    for (size_t i = 0; i < points; i++)
        job->paths[i] = median > 0 ? num_min(PIXEL_PATHS_MAX,
                                             num_max(1, PIXEL_PATHS_MEDIAN * spread[i] / median))
                                   : 1;
    free(var), free(spread), free(sorted);
}

/* One sample of pixel (x, y): its radiance, NaN and Inf already counted and zeroed. */
static Col pixel_sample(Job *job, Counters *count, Sampler *sampler, int x, int y,
                        GuideTrace *trace)
{
    int splits_left = SPLIT_BUDGET;
    const RenderOptions *opt = job->opt;
    Sampler s = *sampler;
    Ctx c = {job->w,
             opt->integrator,
             opt->integrator == INTEGRATOR_SINGLE ? 1 : opt->max_depth,
             !opt->constant_majorant,
             opt->integrator != INTEGRATOR_DIRMIS,
             job->n_equi,
             job->equi_lights,
             opt->equiangular_samples > 0 ? opt->equiangular_samples : RENDER_EQUIANGULAR_SAMPLES,
             job->equi_covers_media,
             count,
             &s,
             trace || job->guide_useful ? job->guide : NULL,
             trace,
             trace ? 0 : pixel_estimate(job, x, y),
             trace ? NULL : job->depths,
             &splits_left};
    /* POV-Ray's pixel mapping (povray-media-facts 8), jittered inside the pixel, or through its
     * centre (the two numbers still drawn, so that the rest of the sample is the same) */
    double jx = sampler_next(&s), jy = sampler_next(&s);
    if (opt->pixel_centres)
        jx = jy = 0.5;
    double x0 = (x + jx) / opt->width - 0.5;
    double y0 = 0.5 - (y + jy) / opt->height;
    const Camera *cam = job->cam;
    Ray ray;
    Col L = col_all(0);
    bool has_ray = camera_ray(cam, x0, y0, &ray);
    if (has_ray && cam->normal) /* POV-Ray perturbs before the lens (the focal point follows) */
        ray.d = normal_perturb(cam->normal, v3(x0, y0, 0), ray.d);
    if (has_ray && cam->aperture > 0) {
        Vec3 raw =
            cam->type == CAMERA_ORTHOGRAPHIC
                ? cam->direction
                : v3_add(cam->direction, v3_add(v3_scale(cam->right, x0), v3_scale(cam->up, y0)));
        if (cam->normal)
            raw = v3_scale(ray.d, v3_length(raw));
        double u1 = sampler_next(&s), u2 = sampler_next(&s);
        focal_blur(cam, raw, u1, u2, &ray);
    }
    if (has_ray)
        L = radiance(&c, ray);
    if (!isfinite(L.v[0]) || !isfinite(L.v[1]) || !isfinite(L.v[2])) {
        count->nan_discarded++;
        L = col_all(0);
    }
    return L;
}

static void render_pixel(Job *job, Counters *count, int x, int y)
{
    const RenderOptions *opt = job->opt;
    uint64_t pixel = (uint64_t)y * (uint64_t)opt->width + (uint64_t)x;
    uint64_t sample = (uint64_t)job->sums->first + (uint64_t)job->pass;
    Sampler s = sampler_start(opt->sampler, opt->seed, pixel, sample);
    Col L = pixel_sample(job, count, &s, x, y, NULL);
    int n = pixel_paths(job, x, y, pixel, sample);
    for (int i = 1; i < n; i++) { /* numbers of their own: a scrambling of their own each */
        Sampler more = sampler_start(opt->sampler, opt->seed ^ (PIXEL_PATHS_SEED * (uint64_t)i),
                                     pixel, sample);
        Col Li = pixel_sample(job, count, &more, x, y, NULL);
        for (int j = 0; j < 3; j++)
            L.v[j] += Li.v[j];
    }
    for (int j = 0; n > 1 && j < 3; j++)
        L.v[j] /= n;
    count->camera_paths += (uint64_t)n;
    /* the sums are exact (exact.h): any split of the samples adds up to the same bits */
    size_t at = ((size_t)(y - job->region.y0) * (size_t)(job->region.x1 - job->region.x0) +
                 (size_t)(x - job->region.x0)) *
                3;
    bool odd = (job->sums->first + job->pass) & 1;
    bool clamped = false;
    for (int j = 0; j < 3; j++) {
        double v = L.v[j];
        if (fabs(v) > EXACT_SAMPLE_LIMIT)
            v = copysign(EXACT_SAMPLE_LIMIT, v), clamped = true;
        ExactSum e = exact_from(v, EXACT_SUM_BITS);
        job->sum[at + j] = exact_add(job->sum[at + j], e);
        job->sum2[at + j] = exact_add(job->sum2[at + j], exact_from(v * v, EXACT_SQUARE_BITS));
        if (odd)
            job->sum_odd[at + j] = exact_add(job->sum_odd[at + j], e);
    }
    if (clamped)
        count->samples_clamped++;
}

/* Training samples have a seed of their own: they are never the image's samples. */
#define TRAINING_SEED 0x5ca1ab1e0ddba11ULL

/* One training sample of lattice point (lx, ly): a path whose medium vertices each become a
 * guide sample, the radiance that came back along the direction it left in (what the
 * estimate gained after the vertex, over the path's weight there) over that direction's pdf. */
static void train_pixel(Job *job, Counters *count, int lx, int ly, int tile)
{
    const RenderOptions *opt = job->opt;
    int x = lx * job->lattice_step + job->lattice_step / 2,
        y = ly * job->lattice_step + job->lattice_step / 2;
    if (x >= opt->width)
        x = opt->width - 1;
    if (y >= opt->height)
        y = opt->height - 1;
    uint64_t pixel = (uint64_t)y * (uint64_t)opt->width + (uint64_t)x;
    Sampler s =
        sampler_start(opt->sampler, opt->seed ^ TRAINING_SEED, pixel, (uint64_t)job->train_pass);
    GuideTrace trace = {0};
    Col L = pixel_sample(job, count, &s, x, y, &trace);
    double total = avg(L);
    size_t at = (size_t)ly * (size_t)job->lattice_w + (size_t)lx;
    job->lattice_L[at] += total;
    if (job->train_round == RENDER_GUIDE_ROUNDS - 1) {
        job->last_L[at] += total;
        job->last_L2[at] += total * total;
    }
    for (int i = 0; i < trace.n; i++) {
        const GuideVertex *v = &trace.v[i];
        double value = (total - v->L_before) / v->throughput, weight = value / v->pdf;
        if (!(weight >= 0) || !isfinite(weight))
            continue;
        GuideSample g = {{(float)v->x.x, (float)v->x.y, (float)v->x.z},
                         {(float)v->dir.x, (float)v->dir.y, (float)v->dir.z},
                         (float)weight,
                         (float)value};
        guide_record(job->guide, tile, &g);
    }
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void show_progress(const Job *job)
{
    const RenderOptions *opt = job->opt;
    /* the bar counts a resumed checkpoint's passes; the rate and the ETA this run's alone */
    int done = job->pass - job->first_pass, to_do = opt->spp - job->first_pass;
    double frac = (double)job->pass / opt->spp, run_frac = to_do > 0 ? (double)done / to_do : 1;
    if (opt->time_s > 0 && job->elapsed / opt->time_s > run_frac)
        frac = run_frac = num_min(1.0, job->elapsed / opt->time_s);
    double samples = (double)done * (double)job->n_values / 3;
    double rate = job->elapsed > 0 ? samples / job->elapsed : 0;
    double eta = run_frac > 0 ? job->elapsed / run_frac - job->elapsed : 0;
    fprintf(stderr, "\r[%-30.*s] %3d%%  %.2fM samples/s  ETA %.0fs ", (int)(frac * 30),
            "##############################", (int)(frac * 100), rate * 1e-6, eta);
    fflush(stderr);
}

/* The variance of pixel value i's mean of n samples. Independent samples: the unbiased sample
 * variance over n. Sobol samples: from the spread of the two replicates' means (sampler.h),
 * each weighted by its count, sum_r n_r (m_r - m)^2 / ((R - 1) n), a noisier estimate (one
 * degree of freedom per pixel, many over an image) but the only honest one; the sample
 * variance stands in when one replicate is missing (a merge of even samples alone). */
_Static_assert(SAMPLER_REPLICATES == 2, "variance_of_mean reads two replicates");
static double variance_of_mean(const RenderSums *s, SamplerKind sampler, size_t i)
{
    int n = s->passes, n1 = s->odd, n0 = n - n1; /* odd samples are replicate 1 */
    if (n < 2)
        return 0;
    double mean = render_sums_mean(s, i);
    if (sampler == SAMPLER_INDEPENDENT || n0 < 1 || n1 < 1) {
        double sum2 = exact_to(s->sum2[i], EXACT_SQUARE_BITS);
        return num_max((sum2 / n - mean * mean) * n / (n - 1), 0.0) / n;
    }
    double d0 = exact_to(exact_sub(s->sum[i], s->sum_odd[i]), EXACT_SUM_BITS) / n0 - mean,
           d1 = exact_to(s->sum_odd[i], EXACT_SUM_BITS) / n1 - mean;
    return (n0 * d0 * d0 + n1 * d1 * d1) / n;
}

double render_sums_mean(const RenderSums *s, size_t i)
{
    return s->passes > 0 ? exact_to(s->sum[i], EXACT_SUM_BITS) / s->passes : 0;
}

void render_sums_image(const RenderSums *s, SamplerKind sampler, size_t n_values, float *rgb,
                       float *variance)
{
    for (size_t i = 0; i < n_values; i++) {
        rgb[i] = (float)render_sums_mean(s, i);
        if (variance)
            variance[i] = (float)variance_of_mean(s, sampler, i);
    }
}

/* Also gives the mean variance, for LTUV; meaningless (and never used) below two passes. */
double render_sums_rel_stderr(const RenderSums *s, SamplerKind sampler, size_t n_values,
                              double *mean_variance)
{
    double total = 0, var_sum = 0;
    for (size_t i = 0; i < n_values && s->passes > 1; i++) {
        total += render_sums_mean(s, i);
        var_sum += variance_of_mean(s, sampler, i);
    }
    *mean_variance = n_values ? var_sum / (double)n_values : 0;
    return total > 0 ? sqrt(*mean_variance) / (total / (double)n_values) : 0;
}

static double relative_stderr(const Job *job, double *mean_variance)
{
    return render_sums_rel_stderr(job->sums, job->opt->sampler, job->n_values, mean_variance);
}

static uint64_t lookups_so_far(const Job *job)
{
    uint64_t n = 0;
    for (int i = 0; i < job->workers; i++)
        n += job->counters[i].density_lookups;
    return n;
}

/* The median of v[0..n), n at most 9 (insertion sort: v is reordered). */
static double median_of(double *v, int n)
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && v[j - 1] > v[j]; j--) {
            double t = v[j];
            v[j] = v[j - 1], v[j - 1] = t;
        }
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The weight window's pixel estimates from the training's lattice: the median of the means of
 * each point's 3 x 3 neighbourhood, at least a tenth of the image's mean (a dark pixel's
 * estimate would split every path that found a little light). A median, not a mean: 31
 * samples of a heavy-tailed estimate are noisy, and one training firefly made its nine
 * neighbours' mean four times the pixel, a window centred there rouletting paths that weigh
 * what they should into fireflies of its own (too low an estimate only splits more). None
 * where the training saw no light at all. */
static void window_estimates(Job *job)
{
    int lw = job->lattice_w, lh = job->lattice_h;
    double all = 0, n = (double)job->train_pass;
    for (int i = 0; i < lw * lh; i++)
        all += job->lattice_L[i];
    if (!(all > 0) || !isfinite(all))
        return;
    double floor = 0.1 * all / (n * lw * lh);
    for (int y = 0; y < lh; y++)
        for (int x = 0; x < lw; x++) {
            double near[9];
            int points = 0;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++)
                    if (x + dx >= 0 && x + dx < lw && y + dy >= 0 && y + dy < lh)
                        near[points++] = job->lattice_L[(y + dy) * lw + x + dx] / n;
            job->window[(size_t)y * lw + x] = num_max(floor, median_of(near, points));
        }
    job->estimate = job->window;
}

/* After a training pass: the fit at the end of each round (guide.h), the image's passes
 * after the last. An interrupt waits for the first image pass (the training is short: about
 * RENDER_GUIDE_PIXELS x 31 paths), so that an interrupted render always holds one. */
static void end_of_training_pass(Job *job)
{
    job->next_tile = 0;
    job->train_pass++;
    if (job->train_pass == (1 << (job->train_round + 1)) - 1) {
        guide_update(job->guide); /* out of memory: the last fit stays, still unbiased */
        job->train_round++;
        /* two rounds that fitted leaves and found nothing to guide: a scene where guiding has
         * nothing to win pays three training passes of about RENDER_GUIDE_PIXELS paths, not 31 */
        int fitted;
        if (job->train_round == 2 && guide_guiding_leaves(job->guide, &fitted) == 0 && fitted > 0)
            job->train_round = RENDER_GUIDE_ROUNDS;
    }
    job->elapsed = now_s() - job->start;
    if (job->train_round >= RENDER_GUIDE_ROUNDS) {
        job->training = false;
        window_estimates(job);
        int last = (1 << RENDER_GUIDE_ROUNDS) - (1 << (RENDER_GUIDE_ROUNDS - 1)); /* its passes */
        if (job->train_pass == (1 << RENDER_GUIDE_ROUNDS) - 1 && !job->opt->uniform_pixels)
            plan_pixel_paths(job, last);
        int fitted; /* a guide that guides nowhere: the image's paths do not even look it up */
        job->guide_useful = guide_guiding_leaves(job->guide, &fitted) > 0;
        Vec3 lo, hi;
        if (job->guide_useful && guide_bounds(job->guide, &lo, &hi)) {
            /* where the guide found paths scattering (out of memory: no roulette, no bias) */
            Ctx c = {.w = job->w, .use_grids = !job->opt->constant_majorant};
            job->depths = light_depths_new(lo, hi, job->w->n_lights, pivot_depth, &c);
        }
        job->training_s = job->elapsed = now_s() - job->start;
    }
}

/* Run by exactly one worker between two passes. */
static void end_of_pass(Job *job)
{
    const RenderOptions *opt = job->opt;
    if (job->training) {
        end_of_training_pass(job);
        return;
    }
    bool odd = (job->sums->first + job->pass) & 1;
    job->sums->passes = ++job->pass;
    job->sums->odd += odd;
    job->elapsed = now_s() - job->start;
    if (job->progress)
        show_progress(job);
    job->stop = job->pass >= opt->spp || (opt->time_s > 0 && job->elapsed >= opt->time_s) ||
                (opt->interrupt && atomic_load(opt->interrupt));
    if (opt->target_error > 0 || opt->on_pass) {
        double mean_var;
        double rel = relative_stderr(job, &mean_var);
        if (opt->target_error > 0 && job->pass >= RENDER_MIN_PASSES && rel <= opt->target_error)
            job->stop = true;
        if (opt->on_pass) {
            PassReport r = {job->pass, job->elapsed, lookups_so_far(job),
                            rel,       job->stop,    job->sums};
            opt->on_pass(opt->on_pass_ctx, &r);
        }
    }
    job->next_tile = 0;
}

static void *worker_main(void *arg)
{
    Worker *wk = arg;
    Job *job = wk->job;
    Counters *count = &job->counters[wk->index];
    pthread_mutex_lock(&job->gate); /* wait until the pool knows its size */
    while (!job->started)
        pthread_cond_wait(&job->open, &job->gate);
    pthread_mutex_unlock(&job->gate);
    for (;;) {
        if (job->stop) /* read after a barrier (or before any pass): every worker agrees */
            return NULL;
        while (job->training) {
            int tile = __atomic_fetch_add(&job->next_tile, 1, __ATOMIC_RELAXED);
            if (tile >= job->n_train_tiles)
                break;
            int tx = tile % job->train_tiles_x * TILE, ty = tile / job->train_tiles_x * TILE;
            for (int y = ty; y < ty + TILE && y < job->lattice_h; y++)
                for (int x = tx; x < tx + TILE && x < job->lattice_w; x++)
                    train_pixel(job, count, x, y, tile);
        }
        while (!job->training) {
            int tile = __atomic_fetch_add(&job->next_tile, 1, __ATOMIC_RELAXED);
            if (tile >= job->n_tiles)
                break;
            const RenderRegion *r = &job->region;
            int tx = r->x0 + tile % job->tiles_x * TILE, ty = r->y0 + tile / job->tiles_x * TILE;
            for (int y = ty; y < ty + TILE && y < r->y1; y++)
                for (int x = tx; x < tx + TILE && x < r->x1; x++)
                    render_pixel(job, count, x, y);
        }
        if (job->workers == 1) { /* alone: no one to wait for */
            end_of_pass(job);
        } else {
            if (pthread_barrier_wait(&job->barrier) == PTHREAD_BARRIER_SERIAL_THREAD)
                end_of_pass(job);
            pthread_barrier_wait(&job->barrier);
        }
    }
}

/* The light the guide gives a component of its own (guide_set_light): where the media
 * scatter forward (a first scattering medium's g at least GUIDE_LIGHT_MIN_G: the spike is
 * what lobes fitted per leaf miss), the light at a point (a sphere, a point or spot light)
 * that lights media brightest as seen from the middle of the first container with media. */
static void guide_anchor_light(const World *w, Guide *guide)
{
    double g = 0;
    Vec3 at = v3(0, 0, 0);
    bool found = false;
    for (int i = 0; i < w->n_media && !found; i++) {
        const MediumModel *m = &w->media[i];
        if (m->fog || !(avg(m->sigma_s) > 0))
            continue;
        g = m->media->phase == PHASE_HENYEY_GREENSTEIN ? m->media->eccentricity : 0;
        found = true;
    }
    for (int i = 0; i < w->n_containers; i++)
        if (w->containers[i].bounded && w->containers[i].n_media > 0) {
            at = v3_scale(v3_add(w->containers[i].lo, w->containers[i].hi), 0.5);
            break;
        }
    if (!found || g < GUIDE_LIGHT_MIN_G)
        return;
    int best = -1;
    double brightest = 0;
    for (int i = 0; i < w->n_lights; i++) {
        const RenderLight *l = &w->lights[i];
        LightSample ls;
        if (!(l->type == LIGHTTYPE_SPHERE || light_has_position(l)) || !l->lights_media ||
            !light_sample(l, at, 0.5, 0.5, &ls) || !(ls.pdf > 0))
            continue;
        double e = avg(ls.radiance) / ls.pdf;
        if (e > brightest)
            brightest = e, best = i;
    }
    if (best >= 0) {
        const RenderLight *l = &w->lights[best];
        guide_set_light(guide, l->type == LIGHTTYPE_SPHERE ? l->center : l->pov->position, g);
    }
}

/* Guiding where it can pay: mis (its MIS weighs the guided pdf), paths of more than one
 * vertex, and media that scatter. A scene without them pays nothing for it. */
static bool guiding_pays(const World *w, const RenderOptions *opt)
{
    if (opt->no_guiding || opt->integrator != INTEGRATOR_MIS || opt->max_depth < 2)
        return false;
    for (int i = 0; i < w->n_media; i++) {
        const MediumModel *m = &w->media[i];
        if (!m->fog && (m->sigma_s.v[0] > 0 || m->sigma_s.v[1] > 0 || m->sigma_s.v[2] > 0))
            return true;
    }
    return false;
}

int render(const Scene *scene, const RenderOptions *opt, float *rgb, float *variance,
           RenderStats *stats)
{
    RenderRegion region = opt->region;
    if (!region.x1 && !region.y1)
        region = (RenderRegion){0, 0, opt->width, opt->height};
    if (opt->spp < 1 || opt->width < 1 || opt->height < 1 || region.x0 < 0 || region.y0 < 0 ||
        region.x1 > opt->width || region.y1 > opt->height || region.x0 >= region.x1 ||
        region.y0 >= region.y1) {
        fputs("nullray: nothing to render (spp, width and height must be at least 1, and the "
              "region inside the image)\n",
              stderr);
        return -1;
    }
    if (opt->first_sample < 0 || opt->spp > EXACT_MAX_SAMPLES ||
        (opt->sums && opt->sums->first < 0) ||
        (opt->sums ? opt->sums->first : opt->first_sample) + (long)opt->spp > EXACT_MAX_SAMPLES) {
        fprintf(stderr, "nullray: a pixel's samples are numbered 0 to %d at most\n",
                EXACT_MAX_SAMPLES - 1);
        return -1;
    }
    double build_start = now_s();
    World *w = world_build(scene, opt->constant_majorant ? 0 : RENDER_GRID_CELLS, RENDER_GRID_MIB);
    if (!w) {
        fputs("nullray: out of memory\n", stderr);
        return -1;
    }
    double build_s = now_s() - build_start;
    int threads = opt->threads > 0 ? opt->threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (threads < 1)
        threads = 1;
    size_t n_pix = (size_t)(region.x1 - region.x0) * (size_t)(region.y1 - region.y0);
    Job job = {0};
    job.w = w;
    job.opt = opt;
    job.cam = &scene->camera;
    job.n_values = n_pix * 3;
    job.region = region;
    RenderSums own = {0};
    if (opt->sums) {
        job.sums = opt->sums;
    } else {
        own.first = opt->first_sample;
        own.sum = calloc(n_pix * 3, sizeof(ExactSum));
        own.sum2 = calloc(n_pix * 3, sizeof(ExactSum));
        own.sum_odd = calloc(n_pix * 3, sizeof(ExactSum));
        job.sums = &own;
    }
    job.sum = job.sums->sum, job.sum2 = job.sums->sum2, job.sum_odd = job.sums->sum_odd;
    job.pass = job.first_pass = job.sums->passes;
    /* on cache lines of their own (calloc aligns to 16 bytes only): a neighbour in the heap,
     * such as a majorant grid's header that every step of every thread reads, must not share
     * a line with the counts one thread writes at every lookup */
    job.counters = aligned_alloc(64, (size_t)threads * sizeof(Counters));
    if (job.counters)
        memset(job.counters, 0, (size_t)threads * sizeof(Counters));
    job.equi_lights = calloc((size_t)w->n_lights + 1, sizeof(int));
    pthread_t *tid = calloc((size_t)threads, sizeof(pthread_t));
    Worker *wk = calloc((size_t)threads, sizeof(Worker));
    if (!job.sum || !job.sum2 || !job.sum_odd || !job.counters || !job.equi_lights || !tid || !wk) {
        free(own.sum), free(own.sum2), free(own.sum_odd), free(job.counters), free(job.equi_lights),
            free(tid), free(wk);
        world_free(w);
        fputs("nullray: out of memory\n", stderr);
        return -1;
    }
    /* Equiangular sampling where NEE reaches point-like lights, and media are lit by them: by
     * default for single scattering, where it is most of the answer; on request for mis and
     * nee, where on multiple scattering (the shipped scenes) its extra connection per flight
     * costs more than the noise it takes away. uni and dirmis stay the plain techniques the
     * paper compares. */
    bool asked = opt->equiangular_samples > 0;
    bool equiangular =
        !opt->no_equiangular &&
        (opt->integrator == INTEGRATOR_SINGLE ||
         (asked && (opt->integrator == INTEGRATOR_MIS || opt->integrator == INTEGRATOR_NEE)));
    int lighting_media = 0; /* POV lights (single's candidates) that light media */
    for (int i = 0; equiangular && w->n_media > 0 && i < scene->n_lights; i++) {
        const RenderLight *l = &w->lights[i];
        lighting_media += lights_media(l);
        if (equiangular_light(l))
            job.equi_lights[job.n_equi++] = i;
    }
    job.equi_covers_media = job.n_equi > 0 && job.n_equi == lighting_media;
    if (guiding_pays(w, opt)) {
        /* the lattice: about RENDER_GUIDE_PIXELS pixels of the whole frame */
        int step = (int)ceil(sqrt((double)opt->width * opt->height / RENDER_GUIDE_PIXELS));
        job.lattice_step = step < 1 ? 1 : step;
        job.lattice_w = (opt->width + job.lattice_step - 1) / job.lattice_step;
        job.lattice_h = (opt->height + job.lattice_step - 1) / job.lattice_step;
        job.train_tiles_x = (job.lattice_w + TILE - 1) / TILE;
        job.n_train_tiles = job.train_tiles_x * ((job.lattice_h + TILE - 1) / TILE);
        size_t points = (size_t)job.lattice_w * (size_t)job.lattice_h;
        job.lattice_L = calloc(points, sizeof *job.lattice_L);
        job.last_L = calloc(points, sizeof *job.last_L);
        job.last_L2 = calloc(points, sizeof *job.last_L2);
        job.window = calloc(points, sizeof *job.window);
        if (job.lattice_L && job.last_L && job.last_L2 && job.window)
            job.guide =
                guide_new(job.n_train_tiles, opt->guide_everywhere ? 1 : RENDER_GUIDE_CONTRAST,
                          opt->guide_everywhere ? 0 : RENDER_GUIDE_VARIATION);
        for (int i = 0; job.guide && i < w->n_media; i++)
            if (w->media[i].media->phase == PHASE_HENYEY_GREENSTEIN)
                guide_fit_phase(job.guide, w->media[i].media->eccentricity);
        if (job.guide)
            guide_anchor_light(w, job.guide);
        if (!job.guide)
            fputs("nullray: not enough memory to guide paths: rendering without\n", stderr);
    }
    job.tiles_x = (region.x1 - region.x0 + TILE - 1) / TILE;
    job.n_tiles = job.tiles_x * ((region.y1 - region.y0 + TILE - 1) / TILE);
    job.progress = opt->progress && isatty(2);
    job.stop = job.pass >= opt->spp; /* a checkpoint that holds them all already */
    job.training = job.guide && !job.stop;
    pthread_mutex_init(&job.gate, NULL);
    pthread_cond_init(&job.open, NULL);
    /* the calling thread is worker 0; the others are started, then told the pool's size */
    int started = 1;
    for (int i = 1; i < threads; i++) {
        wk[i] = (Worker){&job, i};
        if (pthread_create(&tid[i], NULL, worker_main, &wk[i]) != 0)
            break;
        started++;
    }
    pthread_barrier_init(&job.barrier, NULL, (unsigned)started);
    job.workers = started;
    job.start = now_s();
    pthread_mutex_lock(&job.gate);
    job.started = true;
    pthread_cond_broadcast(&job.open);
    pthread_mutex_unlock(&job.gate);
    wk[0] = (Worker){&job, 0};
    worker_main(&wk[0]);
    for (int i = 1; i < started; i++)
        pthread_join(tid[i], NULL);
    pthread_barrier_destroy(&job.barrier);
    pthread_mutex_destroy(&job.gate);
    pthread_cond_destroy(&job.open);
    if (job.progress)
        fputc('\n', stderr);
    int pass = job.pass;
    memset(stats, 0, sizeof *stats);
    stats->time_s = now_s() - job.start;
    stats->build_s = build_s;
    stats->prims = w->n_prims;
    stats->majorant_grids = w->n_grids;
    stats->majorant_grid_cells = w->grid_cells;
    stats->spp = pass;
    stats->paths = 0; /* this run's */
    for (int i = 0; i < threads; i++) {
        const Counters *k = &job.counters[i];
        stats->density_lookups += k->density_lookups;
        stats->null_collisions += k->null_collisions;
        stats->real_collisions += k->real_collisions;
        stats->majorant_violations += k->majorant_violations;
        stats->nan_discarded += k->nan_discarded;
        stats->zero_pdf += k->zero_pdf;
        stats->null_loop_capped += k->null_loop_capped;
        stats->samples_clamped += k->samples_clamped;
        stats->transmittances_marched += k->marched;
        stats->guided_vertices += k->guided;
        stats->split_copies += k->split_copies;
        stats->window_kills += k->window_kills;
        stats->nee_rouletted += k->nee_rouletted;
        stats->paths += k->camera_paths;
        if (k->worst_violation > stats->worst_violation) {
            stats->worst_violation = k->worst_violation;
            snprintf(stats->worst_medium, sizeof stats->worst_medium, "%s",
                     k->worst_medium ? k->worst_medium->label : "overlapping media");
        }
    }
    if (job.guide) {
        GuideStats gs;
        guide_stats(job.guide, &gs);
        stats->guide_rounds = gs.rounds;
        stats->guide_leaves = gs.leaves;
        stats->guide_samples = gs.samples;
        stats->guide_samples_dropped = gs.samples_dropped;
        stats->guide_bytes = gs.bytes + light_depths_bytes(job.depths);
        stats->training_s = job.training_s;
    }
    double samples = (double)(pass - job.first_pass) * (double)n_pix;
    stats->pixel_paths = samples > 0 ? (double)stats->paths / samples : 0;
    stats->rel_stderr = relative_stderr(&job, &stats->mean_variance);
    stats->ltuv = (double)stats->density_lookups * stats->mean_variance;
    render_sums_image(job.sums, opt->sampler, n_pix * 3, rgb, variance);
    free(own.sum), free(own.sum2), free(own.sum_odd), free(job.counters), free(job.equi_lights),
        free(tid), free(wk);
    guide_free(job.guide);
    free(job.lattice_L), free(job.last_L), free(job.last_L2), free(job.paths), free(job.window);
    light_depths_free(job.depths);
    world_free(w);
    return 0;
}
