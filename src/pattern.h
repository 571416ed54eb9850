/* pattern.h: POV-Ray's patterns, one implementation for pigments, normals and densities: a
 * pattern maps a point of its own space to a value (povray-surface-facts 4), after POV-Ray's
 * warps, turbulence, frequency, phase and wave. Formulas are POV-Ray 3.7's; the noise under
 * bozo, granite, agate, wrinkles, marble and wood turbulence is nullray's own (noise.h), so
 * those match POV-Ray statistically, not point by point. Pure functions; no state. */
#ifndef NR_PATTERN_H
#define NR_PATTERN_H

#include <stdbool.h>

#include "vecmath.h"

typedef struct Program Program;

typedef enum PatternKind {
    PAT_NONE, /* a plain colour */
    /* list patterns: their value picks an entry (0, 1, 2), no frequency or wave */
    PAT_CHECKER,
    PAT_HEXAGON,
    PAT_BRICK,
    /* continuous patterns: a value in [0, 1] before the wave */
    PAT_GRADIENT,
    PAT_BOZO, /* spotted, and bumps in a pigment */
    PAT_DENTS,
    PAT_GRANITE,
    PAT_WRINKLES,
    PAT_MARBLE,
    PAT_WOOD,
    PAT_AGATE,
    PAT_LEOPARD,
    PAT_ONION,
    PAT_RADIAL,
    PAT_SPHERICAL,
    PAT_BOXED,
    PAT_CYLINDRICAL,
    PAT_PLANAR,
    PAT_SPIRAL1,
    PAT_SPIRAL2,
    PAT_RIPPLES,
    PAT_WAVES,
    PAT_QUILTED,
    PAT_CELLS,
    PAT_CRACKLE,
    PAT_MANDEL,
    PAT_FUNCTION,
    PAT_PIGMENT_PATTERN, /* the grey of a pigment (host) */
    PAT_OBJECT,          /* a list pattern: 1 inside an object, 0 outside (host) */
    PAT_SLOPE,           /* the surface's slope (and altitude): only at a surface hit */
    PAT_JULIA,           /* the fractals: mandel above, julia and magnet (Fractal) */
    PAT_MAGNET,
    PAT_COUNT
} PatternKind;

typedef enum WaveType {
    WAVE_RAMP,
    WAVE_SINE,
    WAVE_TRIANGLE,
    WAVE_SCALLOP,
    WAVE_CUBIC,
    WAVE_POLY
} WaveType;

/* POV-Ray's warps (warps.cpp Warp_EPoint): turbulence displaces the point; repeat copies one
 * slab of the pattern along an axis; planar, cylindrical, spherical and toroidal map the
 * point to (u, v, distance) coordinates of that shape (black_hole and cubic are read with a
 * warning). */
typedef enum WarpKind {
    WARP_TURBULENCE,
    WARP_REPEAT,
    WARP_PLANAR,
    WARP_CYLINDRICAL,
    WARP_SPHERICAL,
    WARP_TOROIDAL
} WarpKind;

typedef struct Warp {
    WarpKind kind;
    Affine before; /* the pattern's transforms written before the warp, as world-to-pattern */
    Vec3 turbulence;
    int octaves;
    double omega, lambda;
    int axis;            /* repeat: 0, 1, 2 */
    double width;        /* repeat: the slab's width along the axis (signed, as written) */
    Vec3 offset, flip;   /* repeat: shift per slab; flip: -1 mirrors odd slabs on that axis */
    Vec3 orientation;    /* mapping warps: unit, <0, 0, 1> by default */
    double dist_exp;     /* cylindrical, spherical, toroidal: u, v scaled by distance^dist_exp */
    double major_radius; /* toroidal (1) */
    double plane_offset; /* planar: the distance the flattened point is placed at */
} Warp;

/* POV-Ray's slope: the angle of the surface normal to a direction (or to a point), and the
 * height along another, each mapped onto [0, 1] by its range and weighted by its vector's
 * length (pattern.cpp slope_pattern). */
typedef struct Slope {
    Vec3 direction; /* unit; with point_at, the point (world) */
    bool point_at;
    double lo, range; /* the slope's [0, 1] value becomes (value - lo) / range (range 0: kept) */
    Vec3 altitude;    /* unit, or zero: none */
    double alt_lo, alt_range;
    double weight; /* the slope's share; the altitude's is 1 - weight */
} Slope;

/* POV-Ray's fractal patterns (mandel, julia, magnet 1 and 2 of either kind): z iterated from
 * the point (mandel: z^e + p; julia: z^e + c; magnet: POV-Ray's two rational maps) until it
 * escapes, the value then by the exterior type, else by the interior type (pattern.cpp
 * fractal_exterior_color and fractal_interior_color, with their factors). */
typedef struct Fractal {
    int iterations;
    int exponent;                     /* mandel and julia: 2 to 33 */
    int magnet;                       /* PAT_MAGNET: 1 or 2 */
    bool julia;                       /* PAT_MAGNET: the julia form, c fixed */
    double cr, ci;                    /* julia's c */
    int interior_type, exterior_type; /* 0 to 6 (0: ifactor), 0 to 8 (1: the escape count) */
    double ifactor, efactor;
} Fractal;

/* Where a pattern is evaluated on a surface: the world point and the geometric normal facing
 * the arriving ray (POV-Ray's PNormal), for the patterns that depend on the surface. */
typedef struct PatternHit {
    Vec3 point, normal;
    bool has_uv; /* the surface's (u, v), for uv_mapping: a mesh's, interpolated */
    double u, v;
} PatternHit;

typedef struct Pattern {
    PatternKind kind;
    Vec3 vector;             /* gradient's direction (unit); brick's size */
    double a, b;             /* spiral: arms; brick: mortar; quilted: control0,
                              * control1; crackle: metric, offset; agate: agate_turb */
    Vec3 form;               /* crackle's form */
    bool solid;              /* crackle's solid */
    const Program *function; /* PAT_FUNCTION: of x, y, z */
    /* PAT_PIGMENT_PATTERN and PAT_OBJECT: a value the scene gives (the grey of a pigment, whether
     * the point is inside an object): host(host_ctx, q) at the pattern's point q */
    double (*host)(const void *ctx, Vec3 q);
    const void *host_ctx;
    Slope slope;     /* PAT_SLOPE */
    Fractal fractal; /* PAT_MANDEL, PAT_JULIA, PAT_MAGNET */
    double frequency, phase;
    WaveType wave;
    double wave_exponent; /* poly_wave */
    bool wave_given;      /* marble, wood and spirals default to the triangle wave */
    /* the classic turbulence, applied after every warp and transform (POV-Ray's order) */
    Vec3 turbulence;
    int octaves;
    double omega, lambda;
    int n_warps;
    const Warp *warps;
} Pattern;

void pattern_init(Pattern *pat, PatternKind kind);
/* Whether the kind's value picks a list entry (checker, hexagon, brick, object). */
bool pattern_is_list(PatternKind kind);
/* The pattern's value at point p of its space (after the transforms written after its last
 * warp): list patterns give 0, 1 or 2; the others a value in [0, 1] after frequency, phase
 * and wave. */
double pattern_value(const Pattern *pat, Vec3 p);
/* The same on a surface (hit NULL: off any surface, where slope is 0, as in POV-Ray). */
double pattern_value_at(const Pattern *pat, Vec3 p, const PatternHit *hit);
/* POV-Ray's normal perturbation of the pattern at p (before its amount), in the pattern's
 * space: the noise's gradient for bumps (bumps true), dents, wrinkles, ripples, waves and
 * quilted their own, any other pattern the slope of its value over a tetrahedron of size
 * accuracy (povray-surface-facts 5). */
Vec3 pattern_slope(const Pattern *pat, bool bumps, double accuracy, Vec3 p);
/* The raw formula at a point of the pattern's own space, before frequency and wave (the
 * density code bounds these itself). */
double pattern_formula(const Pattern *pat, Vec3 q);
/* The shapes the density code shares: gradient (along the unit direction), bozo,
 * spherical, boxed, cylindrical, planar; 0 for other kinds. */
double pattern_shape(PatternKind kind, Vec3 direction, Vec3 q);
/* POV-Ray's wave shapes applied to a wrapped value. */
double pattern_wave(WaveType wave, double exponent, double v);
/* The name of a kind as POV-Ray writes it. */
const char *pattern_name(PatternKind kind);

#endif
