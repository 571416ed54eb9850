/* scene.h: the scene in memory, the contract between the front end and the renderer.
 *
 * Plain data only: numbers, small enums, arrays. No tokens, identifiers, file names or parser
 * state survive into these structs; everything a ray would otherwise recompute (world
 * transforms and their inverses, compiled density programs) is already here. All memory
 * belongs to the scene's arena and goes with scene_free.
 *
 * Conventions are POV-Ray's: left-handed, y up, colours linear, angles in degrees as given. */
#ifndef NR_SCENE_H
#define NR_SCENE_H

#include <stdbool.h>
#include <stdio.h>

#include "arena.h"
#include "bvh.h"
#include "expr.h"
#include "pattern.h"
#include "vecmath.h"

/* A colour as POV-Ray writes it: rgb plus filter and transmit. */
typedef struct Colour {
    double r, g, b, filter, transmit;
} Colour;

/* fwd maps this thing's own space to world space; inv is world to own space. */
typedef struct Xform {
    Affine fwd, inv;
} Xform;

typedef enum DensityPattern {
    DENSITY_CONSTANT, /* density { rgb C } */
    DENSITY_SPHERICAL,
    DENSITY_BOXED,
    DENSITY_CYLINDRICAL,
    DENSITY_PLANAR,
    DENSITY_GRADIENT,
    DENSITY_FUNCTION,
    DENSITY_BOZO,      /* smooth noise (noise.h), POV-Ray's bozo / spotted / bumps */
    DENSITY_DF3,       /* a voxel grid read from a POV-Ray df3 file */
    DENSITY_VDB,       /* a float grid read from an OpenVDB file (nullray), in `grid` */
    DENSITY_PATTERN,   /* any other of POV-Ray's patterns (pattern.h), in `pattern` */
    DENSITY_GROUND_FOG /* POV-Ray's fog_type 2: 1 below fog_offset along up, 1 / (1 + h^2) above,
                        * h the height over it in units of fog_alt */
} DensityPattern;

/* A df3 voxel grid, values normalised to [0, 1], x fastest; it occupies [0, 1)^3. */
typedef struct Voxels {
    int nx, ny, nz;
    float *value;
    float max;
} Voxels;

typedef struct MapEntry {
    double value;
    Rgb colour;
    /* POV-Ray's density_map of densities: this entry is a density, evaluated at the point in
     * the map's own space (its transforms apply within that); NULL: the colour */
    const struct Density *density;
} MapEntry;

typedef struct Density {
    DensityPattern pattern;
    Rgb constant;                  /* DENSITY_CONSTANT */
    Vec3 gradient;                 /* DENSITY_GRADIENT */
    const Program *function;       /* DENSITY_FUNCTION, arguments x y z */
    int n_map;                     /* 0: POV-Ray's default grey ramp, density = pattern value */
    MapEntry *map;                 /* values ascending */
    Xform xform;                   /* density space (the pattern's own) to world */
    const Voxels *voxels;          /* DENSITY_DF3 */
    const struct SparseGrid *grid; /* DENSITY_VDB: sparsegrid.h; its values unwrapped */
    int interpolate;               /* DENSITY_DF3: 0 nearest voxel, 1 trilinear (POV-Ray's) */
    Vec3 turbulence;               /* displacement amplitude per axis; zero: none */
    int octaves;                   /* turbulence: 6, 0.5, 2 unless the scene says */
    double fog_offset, fog_alt;    /* DENSITY_GROUND_FOG, whose up is `gradient` (unit) */
    Pattern pat;                   /* DENSITY_PATTERN: with its own turbulence and warps */
    double omega, lambda;
} Density;

/* POV-Ray's media sampling settings. nullray's estimators are unbiased and ignore them; they
 * are kept so that a scene exported back to POV-Ray says what the user wrote. */
enum {
    SAMPLING_METHOD = 1 << 0,
    SAMPLING_INTERVALS = 1 << 1,
    SAMPLING_SAMPLES = 1 << 2,
    SAMPLING_CONFIDENCE = 1 << 3,
    SAMPLING_VARIANCE = 1 << 4,
    SAMPLING_RATIO = 1 << 5,
    SAMPLING_JITTER = 1 << 6,
    SAMPLING_AA_LEVEL = 1 << 7,
    SAMPLING_AA_THRESHOLD = 1 << 8
};

typedef struct MediaSampling {
    unsigned given; /* SAMPLING_* bits the scene set */
    int method, intervals, samples_min, samples_max, aa_level;
    double confidence, variance, ratio, jitter, aa_threshold;
} MediaSampling;

typedef enum PhaseType {
    PHASE_ISOTROPIC = 1,
    PHASE_MIE_HAZY = 2,
    PHASE_MIE_MURKY = 3,
    PHASE_RAYLEIGH = 4,
    PHASE_HENYEY_GREENSTEIN = 5
} PhaseType;

/* A POV-Ray fog as POV-Ray computes it per ray (trace.cpp ComputeFog): its colour, its
 * distance; its turbulence thins it near the eye, its transmit bounds its transmittance
 * below, its filter tints what lies behind it. */
typedef struct FogLook {
    double distance;
    Colour colour;
    Vec3 turbulence; /* 0: none */
    double turb_depth;
    int octaves;
    double omega, lambda;
} FogLook;

typedef struct Media {
    Rgb absorption; /* 1/length */
    Rgb emission;   /* radiance per unit length, POV-Ray's meaning */
    Rgb scattering; /* 1/length */
    PhaseType phase;
    double eccentricity; /* Henyey-Greenstein g */
    double extinction;   /* sigma_t = absorption + extinction * scattering, times density */
    int n_density;       /* several densities multiply */
    Density *density;
    double majorant; /* nullray's `majorant F`: a constant bound forced by the user; 0 = none */
    bool fog;        /* a POV-Ray fog: shadow rays of lights without media_attenuation
                      * pass it, as in POV-Ray */
    const FogLook *fog_look; /* a fog: what the renderer computes it from (NULL: media) */
    MediaSampling sampling;
} Media;

typedef struct Interior {
    double ior;
    /* POV-Ray's fade of light travelling inside: off while fade_distance is 0 */
    double fade_distance, fade_power;
    Rgb fade_colour;
    double caustics, dispersion; /* read and kept for --to-pov; not rendered */
    int n_media;
    Media *media;
} Interior;

/* One entry of a colour map: at pattern value `value`, this colour. */
typedef struct ColourEntry {
    double value;
    Colour colour;
} ColourEntry;

typedef enum PigmentKind {
    PIGMENT_SOLID,       /* colour[0] */
    PIGMENT_LIST,        /* a list pattern (checker, hexagon, brick) picking colour[value] */
    PIGMENT_MAP,         /* a pattern through its colour map (or POV-Ray's default one) */
    PIGMENT_PIGMENT_MAP, /* a pattern blending the pigments of its pigment_map */
    PIGMENT_IMAGE,       /* an image_map */
    PIGMENT_AVERAGE      /* the weighted mean of its pigment_map's pigments (values: weights) */
} PigmentKind;

/* POV-Ray's image_map: a picture on the pattern space (povray-surface-facts 4), planar on the
 * unit square of the x-y plane, or spherical, cylindrical or toroidal about y. */
/* An image_map's filter or transmit for one palette index (kept for --to-pov). */
typedef struct IndexAmount {
    int index;
    bool transmit; /* else filter */
    double amount;
} IndexAmount;

typedef struct ImageMap {
    int width, height;
    const float *texels; /* r, g, b (decoded, linear), filter, transmit each; row 0 the top */
    int map_type;        /* 0 planar, 1 spherical, 2 cylindrical, 5 torus */
    int interpolate;     /* 0 none (the nearest texel), 2 bilinear, 3 bicubic */
    bool once;           /* no repeats: outside, clear (transmit 1) */
    double filter_all, transmit_all; /* in the texels already; kept for --to-pov */
    int n_index_amounts;
    const IndexAmount *index_amounts; /* likewise */
    const char *path;                 /* the file read, for --to-pov */
    double gamma_used; /* for --to-pov: the decoding gamma the scene gave (0: the file's) */
} ImageMap;

typedef struct Pigment {
    PigmentKind kind;
    Colour colour[3];
    Pattern pattern;
    int n_map; /* PIGMENT_MAP; values ascending */
    const ColourEntry *map;
    int n_pigments; /* PIGMENT_PIGMENT_MAP: at values[i], pigments[i] (in this one's space) */
    const struct Pigment *pigments;
    const double *values;
    const ImageMap *image; /* PIGMENT_IMAGE */
    Xform xform;           /* pattern space to world */
    /* POV-Ray's uv_mapping: evaluated at the surface's (u, v, 0) through its own transforms
     * alone (xform then maps pattern space to uv space: no transform from outside moves it) */
    bool uv;
} Pigment;

/* POV-Ray's reflection block: reflectivity between min (head on) and max (grazing), by
 * (1 - cos)^falloff or by the dielectric Fresnel curve of the interior's ior. */
typedef struct Reflection {
    Rgb min, max;
    bool fresnel;
    double falloff;  /* 1 */
    double exponent; /* 1; others are read, kept for --to-pov and not rendered */
    double metallic; /* 0: the reflection is tinted by the pigment towards head-on */
} Reflection;

/* POV-Ray's finish with its defaults (texture.cpp Create_Finish; povray-surface-facts 1). */
typedef struct Finish {
    Rgb ambient;                  /* 0.1: seen by camera, mirror and refraction rays only */
    double diffuse, diffuse_back; /* 0.6 and 0: POV-Ray's `diffuse A, B` */
    double brilliance;            /* 1 */
    double phong, phong_size;     /* 0 and 40 */
    double specular, roughness;   /* 0 and 0.05 */
    double metallic;              /* 0: highlights tinted by the pigment */
    double crand, irid;           /* read and kept for --to-pov; not rendered */
    Rgb emission;
    Reflection reflection;
    bool conserve_energy; /* reflection takes its share from what passes through */
    double ior;           /* POV-Ray's old finish ior, used by the interior: 0 when not given */
    double refraction;    /* POV-Ray's old refraction: scales what passes through (1) */
} Finish;

/* POV-Ray's normal: the shading normal perturbed by a pattern (povray-surface-facts 5). */
typedef struct Normal {
    Pattern pattern; /* PAT_NONE: no normal */
    double amount;   /* bump_size, 0.5 */
    double accuracy; /* the finite differences' step for patterns without their own slope */
    bool bumps;      /* bozo as POV-Ray's bumps: the noise's own gradient */
    const struct ImageMap *bump_image; /* a bump_map's picture (undecoded), or NULL */
    /* a normal_map: its entries' perturbed normals blended by the pattern's value (entries
     * in this normal's pattern space; values ascending) */
    int n_map;
    const struct Normal *map;
    const double *map_values;
    bool map_average; /* POV-Ray's average: the entries' normals weighted by their values */
    Xform xform;      /* pattern space to world */
} Normal;

/* POV-Ray's patterned texture (texture_map, or checker, hexagon and brick with textures,
 * tiles): at a point of the map's space the pattern's value picks a texture, or blends the
 * two entries it lies between; the entries are evaluated at that point (POV-Ray's Warp_EPoint
 * without the pattern's turbulence and warps, as nullray's pigment maps do). */
typedef struct TextureMap {
    Pattern pattern;
    bool list;    /* the value (0, 1, 2) is the entry's index */
    bool average; /* POV-Ray's average: an entry chosen by its weight (values) alone */
    int n;
    const struct Texture *textures;
    const double *values; /* ascending; unused for a list */
} TextureMap;

typedef struct Texture {
    Pigment pigment;
    Finish finish;
    Normal normal;
    /* POV-Ray's layered texture: the layers under this one (NULL: none), seen through it by
     * its filter and transmit, in the space below_xform maps to the world (the transforms
     * written after the layering) */
    const struct Texture *below;
    Xform below_xform;
    /* a patterned texture (NULL: a plain one, its pigment, finish and normal), in the space
     * map_xform maps to the world */
    const TextureMap *map;
    Xform map_xform;
} Texture;

/* A blob's component: a sphere (centre a) or a cylinder (axis a to b, round ends) of field
 * strength * (1 - (d / radius)^2)^2 within radius of it, in its own space (xform: to the
 * blob's). */
typedef struct BlobComponent {
    bool cylinder;
    Vec3 a, b;
    double radius, strength;
    Xform xform;
} BlobComponent;

/* One piece of a 2-D outline: u(t) = a[0] t^3 + b[0] t^2 + c[0] t + d[0], v(t) likewise with
 * index 1, for t in [0, 1] (POV-Ray's prism segments; every spline kind becomes these). */
typedef struct Segment2 {
    double a[2], b[2], c[2], d[2];
} Segment2;

/* Segments [first, first + n) of a sweep's outline, inside the box [umin, umax] x [vmin,
 * vmax]: one glyph of a text, tested only where a ray can meet its box. */
typedef struct SweepPiece {
    int first, n;
    double umin, umax, vmin, vmax;
} SweepPiece;

/* A triangle mesh in its own space (POV-Ray's mesh and mesh2, or a file read through
 * OpenMesh), built once when its block closes and shared, never copied, by every object made
 * from it. Triangle i has corners vertices[tri[3i..3i+2]]; its normal is POV-Ray's
 * (c - a) x (b - a), or the corners' normals interpolated where it is smooth. */
typedef struct Mesh {
    int n_vertices, n_normals, n_uvs, n_triangles, n_textures;
    const Vec3 *vertices;
    const Vec3 *normals;    /* unit */
    const double *uvs;      /* u, v pairs: the corners' surface coordinates for uv_mapping */
    const int *tri;         /* 3 vertex indices per triangle */
    const int *tri_normals; /* 3 normal indices per triangle, -1 for a flat one; NULL: all flat */
    const int *tri_uvs;     /* 3 uv indices per triangle; NULL: none */
    const int *tri_texture; /* index into textures, -1 for the object's own; NULL: all its own */
    const struct Texture *textures; /* in the mesh's space: they move with its transforms */
    bool has_inside; /* an inside_vector was given: a point is inside when a ray from it along
                      * the vector crosses the triangles an odd number of times */
    Vec3 inside_vector;
    /* with an inside, +1 where the triangle's normal points out of the mesh, -1 where it
     * points in (mesh.c works it out; NULL without an inside) */
    const signed char *outward;
    /* edges of one triangle only, and of more than two: either way not a closed surface */
    int open_edges, nonmanifold_edges;
    int dropped;        /* degenerate triangles left out */
    Vec3 lo, hi;        /* the vertices' box */
    Bvh bvh;            /* over the triangles; its arrays belong to the scene's arena */
    const char *source; /* the file it was read from (the nullray extension), or NULL */
} Mesh;

typedef enum SweepSpline { SWEEP_LINEAR, SWEEP_QUADRATIC, SWEEP_CUBIC, SWEEP_BEZIER } SweepSpline;

typedef enum ObjectKind {
    OBJECT_SPHERE,
    OBJECT_BOX,
    OBJECT_PLANE,
    OBJECT_CYLINDER,
    OBJECT_CONE,
    OBJECT_DISC,
    OBJECT_TRIANGLE,
    OBJECT_TORUS,
    OBJECT_QUADRIC, /* a polynomial of order 2, written as POV-Ray's quadric */
    OBJECT_POLY,    /* poly, cubic, quartic: a polynomial of order 2 to 7 */
    OBJECT_POLYGON,
    OBJECT_ISOSURFACE,
    OBJECT_PRISM,
    OBJECT_TEXT, /* a sweep of glyph outlines; its xform carries the swap of y and z */
    OBJECT_LATHE,
    OBJECT_SOR,
    OBJECT_HEIGHT_FIELD,
    OBJECT_OVUS,
    OBJECT_PARAMETRIC,
    OBJECT_MESH, /* mesh, mesh2 and meshes read from files: shape.mesh */
    /* CSG: children in `children` */
    OBJECT_UNION,
    OBJECT_MERGE,        /* a union without the surfaces inside it */
    OBJECT_INTERSECTION, /* inside all children */
    OBJECT_DIFFERENCE    /* inside the first child and outside the rest */
} ObjectKind;

/* Whether the kind is one of CSG's (its shape is its children). */
static inline bool object_is_csg(ObjectKind k)
{
    return k >= OBJECT_UNION;
}

typedef struct Object {
    ObjectKind kind;
    union {
        struct {
            Vec3 center;
            double radius;
        } sphere;
        struct {
            Vec3 lo, hi; /* lo <= hi per axis */
        } box;
        struct {
            Vec3 normal;   /* unit */
            double offset; /* plane: dot(normal, p) = offset */
        } plane;
        struct {
            Vec3 base, cap;
            double radius;
            bool open;
        } cylinder;
        struct {
            Vec3 base, cap;
            double base_radius, cap_radius; /* >= 0, not both 0 */
            bool open;
        } cone;
        struct {
            Vec3 center, normal; /* normal: unit */
            double radius, hole; /* the ring hole <= |p - center| <= radius */
        } disc;                  /* a flat ring: no inside, as in POV-Ray */
        struct {
            Vec3 v[3];
            Vec3 n[3]; /* smooth_triangle: the vertex normals (unit); else unused */
            bool smooth;
        } triangle; /* no inside, as in POV-Ray */
        struct {
            double major, minor; /* in the xz plane about y, as POV-Ray's */
        } torus;
        struct {
            /* POV-Ray's ovus: a sphere of radius bottom at the origin, one of radius top at
             * y = bottom, joined where bottom_y < y < top_y by the lemon of a spindle torus
             * (its circle of radius ring centred at r = -h, y = v) */
            double bottom, top, ring, h, v, bottom_y, top_y;
        } ovus;
        struct {
            /* POV-Ray's parametric surface: x, y, z = f0, f1, f2 of (u, v) (as a function's
             * x and y) over [u0, u1] x [v0, v1], within its container box; no inside */
            const Program *f[3];
            double u0, u1, v0, v1;
            Vec3 lo, hi;                   /* contained_by box (a sphere's box) */
            double accuracy, max_gradient; /* accuracy: the size at which a piece is solved */
        } param;
        struct {
            int order;
            /* (order+1)(order+2)(order+3)/6 coefficients in POV-Ray's poly order: x^i y^j z^k
             * for i from order down to 0, then j from order-i down, then k from order-i-j
             * down; inside where the polynomial is negative */
            const double *coef;
            bool sturm;  /* POV-Ray's choice of solver; nullray's is always the careful one */
            int written; /* the keyword the scene used: 2 quadric, 3 cubic, 4 quartic, 0 poly */
        } poly;
        struct {
            int n;         /* points, the closing repeats included */
            const Vec3 *v; /* in one plane */
            Vec3 normal;   /* unit */
            int axis;      /* the normal's largest component: the plane drops it */
        } polygon;         /* no inside, as in POV-Ray */
        struct {
            const Program *function; /* of x, y, z */
            double threshold;        /* the surface: function = threshold */
            bool open;               /* the container's faces are not part of it */
            bool sphere;             /* contained by the sphere (center, radius), else the box */
            Vec3 lo, hi;             /* the container box */
            Vec3 center;
            double radius;
            /* POV-Ray's search settings, kept for --to-pov: nullray finds every root by
             * interval bounds and needs none of them */
            double accuracy, max_gradient;
            int max_trace; /* 0: all_intersections */
            /* what the scene wrote, for --dump-scene and --to-pov: an isosurface, or a
             * superellipsoid { <e, n> } or blob whose field became the function */
            enum { WRITTEN_ISOSURFACE, WRITTEN_SUPERELLIPSOID, WRITTEN_BLOB } written;
            double e, n;      /* superellipsoid */
            int n_components; /* blob: the function is minus the sum of their fields, the
                               * threshold minus the blob's */
            const BlobComponent *components;
        } iso;
        struct {
            /* a region bounded by an outline, even-odd, swept along y between h1 and h2: the
             * outline in (x, z), or for a conic sweep scaled by y (its apex at the origin) */
            int n_segments;
            const Segment2 *segments;
            int n_pieces; /* 0: the segments are one piece */
            const SweepPiece *pieces;
            double h1, h2;    /* h1 <= h2 */
            bool conic, open; /* open: no end caps */
            SweepSpline spline;
            int n_points;         /* what the scene wrote, for --to-pov */
            const double *points; /* (x, z) pairs */
            bool sturm;
            /* text: what the scene wrote (the glyphs' outline lies in x, y, swept along z
             * through depth; the object's xform maps the sweep's y to z) */
            const char *font, *string;
            Vec3 offset;
        } sweep;
        struct {
            /* lathe: an outline in (r, y) turned about y, even-odd like a prism's; sor:
             * r^2 = A y^3 + B y^2 + C y + D on each segment's [y0, y1], closed by discs at
             * its lowest and highest y unless open */
            int n_segments;
            const Segment2 *segments; /* lathe */
            const double *sor;        /* sor: A, B, C, D, y0, y1 per segment */
            double ymin, ymax, rmax;
            double base_r2, cap_r2; /* sor's end discs */
            bool open;
            SweepSpline spline; /* lathe */
            int n_points;       /* what the scene wrote, for --to-pov */
            const double *points;
            bool sturm;
        } revolve;
        struct {
            /* POV-Ray's height field: a w x h grid of heights (its 16-bit values, 0 to
             * 65535), row z = 0 the picture's bottom row, two triangles a cell, in the unit
             * cube (the grid scaled by 1/(w-1), 1/65536, 1/(h-1)); inside below the surface */
            int w, h;
            const float *height;
            const float *normal; /* smooth: POV-Ray's vertex normals in grid units; else NULL */
            float water;         /* water_level times 65536: cells below it are not drawn */
            float min_h, max_h;
            const char *source;      /* the picture it came from, or NULL for a function */
            const Program *function; /* the float function it came from, for --to-pov */
        } hf;
        const Mesh *mesh; /* no inside unless it has one (Mesh.has_inside) */
    } shape;              /* in object space */
    Xform xform;          /* object space to world */
    bool has_texture;
    Texture *texture; /* the object's own (CSG members may share their union's once parsed) */
    bool has_interior;
    Interior interior;
    bool hollow, no_shadow;
    bool no_image, no_reflection; /* unseen by camera rays; by rays after a bounce */
    bool double_illuminate;       /* POV-Ray's lights reach its surface from behind too */
    bool hollow_set; /* hollow written on this object itself; CSG members inherit otherwise */
    bool inverse;    /* inside and outside swapped */
    int n_children;  /* CSG kinds */
    struct Object *children;
    int n_clip; /* clipped_by: only the parts inside all of these exist */
    struct Object *clip;
    int n_bound; /* bounded_by: a bound only, kept for --to-pov; nullray bounds by itself */
    struct Object *bound;
    /* CSG: the box POV-Ray computes when the CSG closes, carried through later transforms as
     * POV-Ray carries it (box corners), for min_extent and max_extent only */
    bool has_pov_box;
    Vec3 pov_lo, pov_hi;
    bool left_out; /* POV-Ray parts here that nullray does not render (for messages only) */
    /* light_sources inside it (a union's members, `object { LIGHT_ID }`), in world space,
     * moving with it; the parser hands them to the scene's lights when the object is done */
    int n_lights;
    struct Light *lights;
} Object;

typedef enum LightKind { LIGHT_POINT, LIGHT_SPOT, LIGHT_CYLINDER } LightKind;

typedef struct Light {
    LightKind kind;
    /* POV-Ray's looks_like: an object at the light, casting no shadow (NULL: none); the
     * parser adds it to the scene's objects */
    struct Object *looks_like;
    bool parallel;
    Vec3 position, point_at;
    Rgb colour;
    double radius, falloff, tightness; /* spot: degrees; cylinder: world units */
    double fade_distance, fade_power;  /* fade applies when both are > 0 */
    bool media_interaction, media_attenuation, shadowless;
    /* area_light: the parallelogram (or with circular the ellipse) of axes area1, area2
     * centred at position, POV-Ray's total colour; sampled continuously (n1, n2, jitter and
     * adaptive, POV-Ray's grid, are kept for --to-pov) */
    bool area;
    Vec3 area1, area2;
    int n1, n2, adaptive;
    bool jitter, circular, orient;
    bool area_illumination; /* shading from the sampled point too (POV-Ray: only shadows) */
} Light;

/* The camera after POV-Ray's modifiers have been applied: a pixel at image coordinates (u, v)
 * in [-1/2, 1/2] looks along direction + u*right + v*up from location (perspective), or along
 * direction from location + u*right + v*up (orthographic). */
typedef enum CameraType {
    CAMERA_PERSPECTIVE,
    CAMERA_ORTHOGRAPHIC,
    CAMERA_FISHEYE,          /* angle (degrees) across the circle inscribed in the image */
    CAMERA_ULTRA_WIDE_ANGLE, /* angle across, as sines of x and y angles */
    CAMERA_PANORAMIC,        /* 180 degrees across, tan of the height */
    CAMERA_CYLINDER,         /* cylinder 1 to 4 (cylinder_type): angle around up or right */
    CAMERA_SPHERICAL         /* angle across and v_angle up, as longitude and latitude */
} CameraType;

typedef struct Camera {
    Vec3 location, direction, right, up;
    bool orthographic;
    CameraType type; /* orthographic is CAMERA_ORTHOGRAPHIC too */
    double angle;    /* the wide types: degrees (POV-Ray's default 90; spherical 360) */
    double v_angle;  /* spherical: degrees up (angle / 2 unless given) */
    int cylinder_type;
    /* POV-Ray's focal_blur (perspective and orthographic): the eye spread over a disc of
     * radius aperture / 4 across the view (POV-Ray's sample grid spans half its radius),
     * sharp on the plane focal_distance along the direction; aperture 0: a pinhole */
    double aperture, focal_distance;
    /* POV-Ray's camera normal: each ray's direction perturbed like a surface normal by the
     * pattern at its image point (x0, y0, 0), x0, y0 in [-1/2, 1/2]; NULL: none */
    const struct Normal *normal;
    int blur_samples, blur_samples_min; /* POV-Ray's: blur only with blur_samples (kept for */
    double confidence, variance;        /* --to-pov; nullray integrates the lens) */
} Camera;

/* How POV-Ray's own lights (point, spot, cylinder, parallel) light surfaces. */
typedef enum LightModel {
    LIGHTS_POV,     /* POV-Ray's local model on surfaces, its media units in media (the look) */
    LIGHTS_PHYSICAL /* one physical light: irradiance 4 pi C everywhere, physical lobes */
} LightModel;

/* POV-Ray's sky_sphere: pigments layered last on top, each evaluated at the unit direction
 * of an escaping ray (taken as a point through the sky's inverse transform), over the
 * background. */
typedef struct Sky {
    int n_pigments; /* 0: no sky_sphere */
    const Pigment *pigments;
    Rgb emission; /* 1 */
    Xform xform;
} Sky;

typedef struct Scene {
    Arena arena;
    double version; /* #version in force at the end of the scene */
    /* POV-Ray's working gamma: the scene's colour numbers are linear values to the power
     * 1 / assumed_gamma, and output files get them back to linear (image_working_to_linear).
     * 1.0 unless the scene says otherwise; 0 for a scene before 3.7 without it (POV-Ray's
     * gamma handling off: the numbers are sRGB-encoded, as its display's) */
    double assumed_gamma;
    int max_trace_level; /* reflections and refractions a camera ray takes at most */
    Rgb ambient_light;   /* global_settings: scales every finish's ambient (1) */
    LightModel light_model;
    Camera camera;
    Colour background;
    Sky sky;
    int n_lights;
    Light *lights;
    int n_objects;
    Object *objects;
    int n_atmosphere; /* top-level media, filling space no object's interior claims */
    Media *atmosphere;
    /* FNV-1a over every file the parser read (the scene, its includes, data and df3 files),
     * in order: a checkpoint is resumed only for the scene it was made of (--resume) */
    uint64_t source_hash;
    /* The files the scene hands to libraries by path (meshes, VDB grids, pictures, fonts),
     * each once: --resume hashes their contents too, when it needs to */
    struct SceneFile {
        const char *path;
        struct SceneFile *next;
    } * library_files;
} Scene;

void scene_free(Scene *scene);
/* The pigment's colour at a world point (the renderer's, and POV-Ray's pigment functions'). */
Colour pigment_colour(const Pigment *pig, Vec3 world);
/* The same on a surface (the slope pattern needs it; NULL: pigment_colour). */
Colour pigment_colour_at(const Pigment *pig, Vec3 world, const PatternHit *hit);
void xform_identity(Xform *x);
/* x then t: t (inverse t_inv) applied after x. */
void xform_apply(Xform *x, const Affine *t, const Affine *t_inv);
/* A pigment function's component called inside a function (OP_HOST): the colour at
 * (x, y, z), component 0-4 (red, green, blue, filter, transmit) or 5 (POV-Ray's grey), and
 * the range every value lies in (lo, hi: from the pigment's colours). */
typedef struct PigmentCall {
    const Pigment *pigment;
    int component;
    double lo, hi;
} PigmentCall;
double pigment_call_eval(const void *call, const double *xyz);
/* A pattern function's value at (x, y, z) (call: the Pigment holding the pattern and its
 * transforms; its colours unused): POV-Ray's function { pattern { ... } }. */
double pattern_call_eval(const void *call, const double *xyz);
/* POV-Ray's pigment_pattern: the grey (0.297 r + 0.589 g + 0.114 b) of the pigment at q of
 * the pattern's space (Pattern.host). */
double pigment_grey_value(const void *pigment, Vec3 q);
/* The bounds of the component over all points (for PigmentCall.lo and hi). */
void pigment_component_range(const Pigment *pig, int component, double *lo, double *hi);

/* Applies t (inverse t_inv) after the texture's transforms: its pigment, normal, layers and
 * map move together (POV-Ray's Transform_Textures), a uv-mapped pigment excepted. */
void texture_transform(Texture *tex, const Affine *t, const Affine *t_inv);
/* Whether any texture the texture may show (its map's, recursively) has an emission. */
bool texture_emits(const Texture *tex);
/* Whether light may pass through the texture anywhere (some filter or transmit): rays can
 * enter an object only through such a surface. */
bool texture_passes_light(const Texture *tex);
/* Whether o or a member holds media POV-Ray shows: a hollow object with media in its
 * interior (a non-hollow one's are never seen). */
bool object_shows_media(const Object *o);
/* The radiance of the sky (or the background alone) in unit direction d (povray-surface-facts
 * 7, POV-Ray 3.7's layering). */
Rgb sky_radiance(const Scene *scene, Vec3 d);
/* POV-Ray's colour map for a pattern written without one. */
const ColourEntry *pigment_default_map(PatternKind kind, int *n);
/* A colour map at value v: clamped to its ends, linear between entries. */
Colour colour_map_lookup(const ColourEntry *e, int n, double v);
/* A stable, readable dump (the golden tests compare it): one item per line, numbers with
 * %.6g, transforms as matrices. */
void scene_dump(const Scene *scene, FILE *out);
/* Number of primitive (non-CSG) objects, counting CSG members. */
int scene_count_primitives(const Scene *scene);
/* Whether a primitive has no inside (POV-Ray's rule: disc, triangle, polygon, parametric, and
 * a mesh without an inside_vector): rays cross it without entering, media in it never show. */
bool object_is_flat(const Object *o);
/* POV-Ray's keyword for the kind ("sphere", "difference" ...; "triangle" for both kinds). */
const char *object_kind_name(ObjectKind kind);

#endif
