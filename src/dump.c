/* dump.c: scene_dump (scene.h), the stable text form of a Scene that golden tests compare.
 * Numbers print with %.6g after rounding away noise below 1e-12 (so cos 90 degrees is 0 on
 * every machine). Reads the scene only. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scene.h"
#include "sparsegrid.h"
#include "shape.h"

static double clean(double v)
{
    return fabs(v) < 1e-12 ? 0.0 : v;
}

static void num(FILE *out, double v)
{
    fprintf(out, "%.6g", clean(v));
}

static void vec(FILE *out, Vec3 v)
{
    fputc('<', out);
    num(out, v.x);
    fputs(", ", out);
    num(out, v.y);
    fputs(", ", out);
    num(out, v.z);
    fputc('>', out);
}

static void rgb(FILE *out, Rgb c)
{
    vec(out, v3(c.r, c.g, c.b));
}

static void colour(FILE *out, Colour c)
{
    fputc('<', out);
    double v[5] = {c.r, c.g, c.b, c.filter, c.transmit};
    for (int i = 0; i < 5; i++) {
        if (i)
            fputs(", ", out);
        num(out, v[i]);
    }
    fputc('>', out);
}

static const char *yes(bool b)
{
    return b ? "yes" : "no";
}

static void indent(FILE *out, int depth)
{
    for (int i = 0; i < depth; i++)
        fputs("  ", out);
}

static void xform(FILE *out, int depth, const char *label, const Xform *x)
{
    indent(out, depth);
    fprintf(out, "%s", label);
    const Affine id = affine_identity();
    bool is_id = true;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            if (clean(x->fwd.m[i][j] - id.m[i][j]) != 0.0)
                is_id = false;
    if (is_id) {
        fputs(" identity\n", out);
        return;
    }
    for (int i = 0; i < 3; i++) {
        fputs(" [", out);
        for (int j = 0; j < 4; j++) {
            if (j)
                fputc(' ', out);
            num(out, x->fwd.m[i][j]);
        }
        fputc(']', out);
    }
    fputc('\n', out);
}

static void density(FILE *out, int depth, int index, const Density *d)
{
    static const char *const names[] = {"constant", "spherical", "boxed",    "cylindrical",
                                        "planar",   "gradient",  "function", "bozo",
                                        "df3",      "vdb",       "pattern",  "ground_fog"};
    indent(out, depth);
    fprintf(out, "density %d %s", index, names[d->pattern]);
    if (d->pattern == DENSITY_CONSTANT) {
        fputc(' ', out);
        rgb(out, d->constant);
    } else if (d->pattern == DENSITY_GRADIENT) {
        fputc(' ', out);
        vec(out, d->gradient);
    }
    fputc('\n', out);
    if (d->n_map) {
        indent(out, depth + 1);
        fputs("map", out);
        for (int i = 0; i < d->n_map; i++) {
            fputs(" [", out);
            num(out, d->map[i].value);
            fputc(' ', out);
            if (d->map[i].density)
                fprintf(out, "density (below, entry %d)", i);
            else
                rgb(out, d->map[i].colour);
            fputc(']', out);
        }
        fputc('\n', out);
        for (int i = 0; i < d->n_map && depth < 16; i++)
            if (d->map[i].density)
                density(out, depth + 2, i, d->map[i].density);
    }
    xform(out, depth + 1, "transform", &d->xform);
    if (d->turbulence.x != 0 || d->turbulence.y != 0 || d->turbulence.z != 0) {
        indent(out, depth + 1);
        fputs("turbulence ", out);
        vec(out, d->turbulence);
        fprintf(out, " octaves %d omega %.6g lambda %.6g\n", d->octaves, d->omega, d->lambda);
    }
    if (d->pattern == DENSITY_VDB) {
        const SparseGrid *g = d->grid;
        indent(out, depth + 1);
        fprintf(out,
                "vdb grid \"%s\" bricks %d of 8^3 directory %d x %d x %d constants %d "
                "active voxels %zu values ",
                g->name ? g->name : "", g->n_bricks, g->nb[0], g->nb[1], g->nb[2], g->n_constants,
                g->active_voxels);
        num(out, g->min);
        fputc(' ', out);
        num(out, g->max);
        fprintf(out, " bytes %zu\n", g->bytes);
    }
    if (d->pattern == DENSITY_DF3) {
        indent(out, depth + 1);
        fprintf(out, "voxels %d x %d x %d max %.6g interpolate %d\n", d->voxels->nx, d->voxels->ny,
                d->voxels->nz, d->voxels->max, d->interpolate);
    }
    if (d->pattern == DENSITY_FUNCTION) {
        indent(out, depth + 1);
        fprintf(out, "program %d ops, %d slots, stack %d\n", d->function->n_ops,
                d->function->n_slots, d->function->max_stack);
        char pad[64];
        snprintf(pad, sizeof pad, "%*s", 2 * (depth + 2), "");
        program_dump(d->function, out, pad);
    }
}

static void media(FILE *out, int depth, const char *label, int index, const Media *m)
{
    indent(out, depth);
    fprintf(out, "%s %d\n", label, index);
    indent(out, depth + 1);
    fputs("absorption ", out);
    rgb(out, m->absorption);
    fputs(" emission ", out);
    rgb(out, m->emission);
    fputs(" scattering ", out);
    rgb(out, m->scattering);
    fputc('\n', out);
    indent(out, depth + 1);
    fprintf(out, "phase %d eccentricity ", (int)m->phase);
    num(out, m->eccentricity);
    fputs(" extinction ", out);
    num(out, m->extinction);
    if (m->majorant > 0) {
        fputs(" majorant ", out);
        num(out, m->majorant);
    }
    fputc('\n', out);
    const MediaSampling *s = &m->sampling;
    indent(out, depth + 1);
    fprintf(out,
            "sampling method %d intervals %d samples %d,%d aa_level %d aa_threshold %.6g "
            "confidence %.6g variance %.6g ratio %.6g jitter %.6g given 0x%x\n",
            s->method, s->intervals, s->samples_min, s->samples_max, s->aa_level, s->aa_threshold,
            s->confidence, s->variance, s->ratio, s->jitter, s->given);
    for (int i = 0; i < m->n_density; i++)
        density(out, depth + 1, i + 1, &m->density[i]);
}

/* A pattern's settings where they differ from a fresh one's. */
static void pattern_settings(FILE *out, const Pattern *pat)
{
    Pattern d;
    pattern_init(&d, pat->kind);
    if (pat->kind == PAT_GRADIENT || pat->kind == PAT_BRICK)
        fputs(pat->kind == PAT_BRICK ? " size " : " ", out), vec(out, pat->vector);
    if (pat->a != d.a)
        fputs(" a ", out), num(out, pat->a);
    if (pat->b != d.b)
        fputs(" b ", out), num(out, pat->b);
    if (pat->kind == PAT_CRACKLE)
        fputs(" form ", out), vec(out, pat->form), fputs(pat->solid ? " solid" : "", out);
    if (pat->frequency != 1)
        fputs(" frequency ", out), num(out, pat->frequency);
    if (pat->phase != 0)
        fputs(" phase ", out), num(out, pat->phase);
    static const char *const waves[] = {"ramp", "sine", "triangle", "scallop", "cubic", "poly"};
    if (pat->wave_given) {
        fprintf(out, " wave %s", waves[pat->wave]);
        if (pat->wave == WAVE_POLY)
            fputc(' ', out), num(out, pat->wave_exponent);
    }
    if (pat->turbulence.x != 0 || pat->turbulence.y != 0 || pat->turbulence.z != 0) {
        fputs(" turbulence ", out), vec(out, pat->turbulence);
        fprintf(out, " octaves %d omega ", pat->octaves), num(out, pat->omega);
        fputs(" lambda ", out), num(out, pat->lambda);
    }
    if (pat->kind == PAT_MANDEL || pat->kind == PAT_JULIA || pat->kind == PAT_MAGNET) {
        const Fractal *f = &pat->fractal;
        fprintf(out, " iterations %d exponent %d interior %d ", f->iterations, f->exponent,
                f->interior_type);
        num(out, f->ifactor);
        fprintf(out, " exterior %d ", f->exterior_type);
        num(out, f->efactor);
        if (pat->kind == PAT_MAGNET)
            fprintf(out, " magnet %d%s", f->magnet, f->julia ? " julia" : "");
        if (pat->kind == PAT_JULIA || f->julia)
            fputs(" c ", out), num(out, f->cr), fputc(' ', out), num(out, f->ci);
    }
    if (pat->kind == PAT_SLOPE) {
        const Slope *sl = &pat->slope;
        fputs(sl->point_at ? " point_at " : " direction ", out), vec(out, sl->direction);
        fputs(" range ", out), num(out, sl->lo), fputc(' ', out), num(out, sl->range);
        if (sl->weight < 1) {
            fputs(" altitude ", out), vec(out, sl->altitude);
            fputs(" range ", out), num(out, sl->alt_lo), fputc(' ', out), num(out, sl->alt_range);
            fputs(" weight ", out), num(out, sl->weight);
        }
    }
    if (pat->n_warps) {
        static const char *const kinds[] = {"turbulence",  "repeat",    "planar",
                                            "cylindrical", "spherical", "toroidal"};
        fputs(" warps", out);
        for (int i = 0; i < pat->n_warps; i++)
            fprintf(out, " %s", kinds[pat->warps[i].kind]);
    }
}

static void pigment(FILE *out, int depth, const Pigment *pig, int level)
{
    indent(out, depth);
    switch (pig->kind) {
    case PIGMENT_SOLID:
        fputs("pigment solid ", out);
        colour(out, pig->colour[0]);
        break;
    case PIGMENT_LIST:
        fprintf(out, "pigment %s ", pattern_name(pig->pattern.kind));
        colour(out, pig->colour[0]);
        fputc(' ', out);
        colour(out, pig->colour[1]);
        if (pig->pattern.kind == PAT_HEXAGON)
            fputc(' ', out), colour(out, pig->colour[2]);
        pattern_settings(out, &pig->pattern);
        break;
    case PIGMENT_MAP:
        fprintf(out, "pigment %s", pattern_name(pig->pattern.kind));
        pattern_settings(out, &pig->pattern);
        fprintf(out, " colour_map %d%s", pig->n_map, pig->n_map ? "" : " (POV-Ray's default)");
        for (int i = 0; i < pig->n_map; i++) {
            fputc('\n', out);
            indent(out, depth + 1);
            fputs("entry ", out), num(out, pig->map[i].value);
            fputc(' ', out), colour(out, pig->map[i].colour);
        }
        break;
    case PIGMENT_IMAGE: {
        const ImageMap *im = pig->image;
        fprintf(out, "pigment image_map %dx%d map_type %d interpolate %d%s filter ", im->width,
                im->height, im->map_type, im->interpolate, im->once ? " once" : "");
        num(out, im->filter_all);
        fputs(" transmit ", out);
        num(out, im->transmit_all);
        const char *base = strrchr(im->path, '/');
        fprintf(out, " file %s", base ? base + 1 : im->path);
    } break;
    case PIGMENT_PIGMENT_MAP:
    case PIGMENT_AVERAGE:
        if (pig->kind == PIGMENT_AVERAGE) {
            fputs("pigment average", out);
        } else {
            fprintf(out, "pigment %s", pattern_name(pig->pattern.kind));
            pattern_settings(out, &pig->pattern);
        }
        fprintf(out, " pigment_map %d", pig->n_pigments);
        for (int i = 0; i < pig->n_pigments && level < 16; i++) {
            fputc('\n', out);
            indent(out, depth + 1);
            fputs("entry ", out), num(out, pig->values[i]);
            fputc('\n', out);
            pigment(out, depth + 2, &pig->pigments[i], level + 1);
        }
        break;
    }
    if (pig->uv) /* only where given: older dumps stay as they were */
        fputs(" uv_mapping", out);
    fputc('\n', out);
    xform(out, depth + 1, "transform", &pig->xform);
}

/* What a finish sets beyond ambient, diffuse and emission, where it differs from
 * POV-Ray's defaults (so that dumps of scenes without them stay as they were). */
static void finish_extras(FILE *out, const Finish *f)
{
    const Finish d = {.brilliance = 1, .phong_size = 40, .roughness = 0.05, .refraction = 1};
    if (f->diffuse_back != 0)
        fputs(" diffuse_back ", out), num(out, f->diffuse_back);
    if (f->brilliance != d.brilliance)
        fputs(" brilliance ", out), num(out, f->brilliance);
    if (f->phong != 0) {
        fputs(" phong ", out), num(out, f->phong);
        fputs(" phong_size ", out), num(out, f->phong_size);
    }
    if (f->specular != 0) {
        fputs(" specular ", out), num(out, f->specular);
        fputs(" roughness ", out), num(out, f->roughness);
    }
    if (f->metallic != 0)
        fputs(" metallic ", out), num(out, f->metallic);
    const Reflection *r = &f->reflection;
    if (r->min.r != 0 || r->min.g != 0 || r->min.b != 0 || r->max.r != 0 || r->max.g != 0 ||
        r->max.b != 0) {
        fputs(" reflection ", out), rgb(out, r->min);
        fputc(' ', out), rgb(out, r->max);
        fprintf(out, " fresnel %s falloff ", r->fresnel ? "yes" : "no"), num(out, r->falloff);
        fputs(" exponent ", out), num(out, r->exponent);
        fputs(" metallic ", out), num(out, r->metallic);
    }
    if (f->conserve_energy)
        fputs(" conserve_energy", out);
    if (f->ior != 0)
        fputs(" ior ", out), num(out, f->ior);
    if (f->refraction != d.refraction)
        fputs(" refraction ", out), num(out, f->refraction);
}

/* A texture: its layers under it, then its pigment, normal and finish, or its pattern and
 * entries. */
static void texture(FILE *out, int depth, const Texture *t, int level)
{
    if (level > 16)
        return;
    if (t->below) {
        indent(out, depth);
        fputs("layer under\n", out);
        texture(out, depth + 1, t->below, level + 1);
        xform(out, depth + 1, "transform", &t->below_xform);
    }
    if (t->map) {
        const TextureMap *m = t->map;
        indent(out, depth);
        fprintf(out, "texture_map %s%s", m->average ? "average" : pattern_name(m->pattern.kind),
                m->list ? " (list)" : "");
        pattern_settings(out, &m->pattern);
        fprintf(out, " entries %d\n", m->n);
        xform(out, depth + 1, "transform", &t->map_xform);
        for (int i = 0; i < m->n; i++) {
            indent(out, depth + 1);
            fputs("entry", out);
            if (!m->list)
                fputc(' ', out), num(out, m->values[i]);
            fputc('\n', out);
            texture(out, depth + 2, &m->textures[i], level + 1);
        }
        return;
    }
    pigment(out, depth, &t->pigment, 0);
    if (t->normal.bump_image) {
        const ImageMap *im = t->normal.bump_image;
        const char *base = strrchr(im->path, '/');
        indent(out, depth);
        fprintf(out, "normal bump_map %dx%d map_type %d interpolate %d%s file %s amount ",
                im->width, im->height, im->map_type, im->interpolate, im->once ? " once" : "",
                base ? base + 1 : im->path);
        num(out, t->normal.amount);
        fputc('\n', out);
        xform(out, depth + 1, "transform", &t->normal.xform);
    }
    if (t->normal.n_map > 0) {
        indent(out, depth);
        fprintf(out, "normal_map of %d entries at", t->normal.n_map);
        for (int i = 0; i < t->normal.n_map; i++)
            fputc(' ', out), num(out, t->normal.map_values[i]);
        fputc('\n', out);
    }
    if (t->normal.pattern.kind != PAT_NONE) {
        indent(out, depth);
        fprintf(out, "normal %s%s amount ", pattern_name(t->normal.pattern.kind),
                t->normal.bumps ? " (bumps)" : "");
        num(out, t->normal.amount);
        fputs(" accuracy ", out);
        num(out, t->normal.accuracy);
        pattern_settings(out, &t->normal.pattern);
        fputc('\n', out);
        xform(out, depth + 1, "transform", &t->normal.xform);
    }
    indent(out, depth);
    fputs("finish ambient ", out);
    rgb(out, t->finish.ambient);
    fputs(" diffuse ", out);
    num(out, t->finish.diffuse);
    fputs(" emission ", out);
    rgb(out, t->finish.emission);
    finish_extras(out, &t->finish);
    fputc('\n', out);
}

static void object(FILE *out, int depth, const char *prefix, int index, const Object *o)
{
    char path[256];
    snprintf(path, sizeof path, "%s%s%d", prefix, *prefix ? "." : "", index);
    indent(out, depth);
    fprintf(out, "object %s %s\n", path, object_kind_name(o->kind));
    indent(out, depth + 1);
    switch (o->kind) {
    case OBJECT_SPHERE:
        fputs("centre ", out);
        vec(out, o->shape.sphere.center);
        fputs(" radius ", out);
        num(out, o->shape.sphere.radius);
        break;
    case OBJECT_BOX:
        fputs("corners ", out);
        vec(out, o->shape.box.lo);
        fputc(' ', out);
        vec(out, o->shape.box.hi);
        break;
    case OBJECT_PLANE:
        fputs("normal ", out);
        vec(out, o->shape.plane.normal);
        fputs(" offset ", out);
        num(out, o->shape.plane.offset);
        break;
    case OBJECT_CYLINDER:
        fputs("base ", out);
        vec(out, o->shape.cylinder.base);
        fputs(" cap ", out);
        vec(out, o->shape.cylinder.cap);
        fputs(" radius ", out);
        num(out, o->shape.cylinder.radius);
        fprintf(out, " open %s", yes(o->shape.cylinder.open));
        break;
    case OBJECT_CONE:
        fputs("base ", out);
        vec(out, o->shape.cone.base);
        fputs(" radius ", out);
        num(out, o->shape.cone.base_radius);
        fputs(" cap ", out);
        vec(out, o->shape.cone.cap);
        fputs(" radius ", out);
        num(out, o->shape.cone.cap_radius);
        fprintf(out, " open %s", yes(o->shape.cone.open));
        break;
    case OBJECT_TRIANGLE:
        for (int i = 0; i < 3; i++) {
            fputs(i ? " " : "vertices ", out);
            vec(out, o->shape.triangle.v[i]);
        }
        if (o->shape.triangle.smooth)
            for (int i = 0; i < 3; i++) {
                fputs(i ? " " : " normals ", out);
                vec(out, o->shape.triangle.n[i]);
            }
        break;
    case OBJECT_DISC:
        fputs("centre ", out);
        vec(out, o->shape.disc.center);
        fputs(" normal ", out);
        vec(out, o->shape.disc.normal);
        fputs(" radius ", out);
        num(out, o->shape.disc.radius);
        fputs(" hole ", out);
        num(out, o->shape.disc.hole);
        break;
    case OBJECT_PARAMETRIC:
        fputs("u ", out);
        num(out, o->shape.param.u0);
        fputc(' ', out);
        num(out, o->shape.param.u1);
        fputs(" v ", out);
        num(out, o->shape.param.v0);
        fputc(' ', out);
        num(out, o->shape.param.v1);
        fputs(" contained_by box ", out);
        vec(out, o->shape.param.lo);
        fputc(' ', out);
        vec(out, o->shape.param.hi);
        fputs(" accuracy ", out);
        num(out, o->shape.param.accuracy);
        break;
    case OBJECT_OVUS:
        fputs("bottom ", out);
        num(out, o->shape.ovus.bottom);
        fputs(" top ", out);
        num(out, o->shape.ovus.top);
        break;
    case OBJECT_TORUS:
        fputs("major ", out);
        num(out, o->shape.torus.major);
        fputs(" minor ", out);
        num(out, o->shape.torus.minor);
        break;
    case OBJECT_QUADRIC:
    case OBJECT_POLY:
        fprintf(out, "order %d coefficients", o->shape.poly.order);
        for (int i = 0; i < shape_poly_terms(o->shape.poly.order); i++) {
            fputc(' ', out);
            num(out, o->shape.poly.coef[i]);
        }
        break;
    case OBJECT_POLYGON:
        fprintf(out, "points %d normal ", o->shape.polygon.n);
        vec(out, o->shape.polygon.normal);
        for (int i = 0; i < o->shape.polygon.n; i++) {
            fputc(' ', out);
            vec(out, o->shape.polygon.v[i]);
        }
        break;
    case OBJECT_ISOSURFACE:
        if (o->shape.iso.written == WRITTEN_SUPERELLIPSOID) {
            fputs("superellipsoid e ", out);
            num(out, o->shape.iso.e);
            fputs(" n ", out);
            num(out, o->shape.iso.n);
            fputs(" as ", out);
        } else if (o->shape.iso.written == WRITTEN_BLOB) {
            fprintf(out, "blob of %d components as ", o->shape.iso.n_components);
        }
        fputs("threshold ", out);
        num(out, o->shape.iso.threshold);
        if (o->shape.iso.sphere) {
            fputs(" contained_by sphere ", out);
            vec(out, o->shape.iso.center);
            fputc(' ', out);
            num(out, o->shape.iso.radius);
        } else {
            fputs(" contained_by box ", out);
            vec(out, o->shape.iso.lo);
            fputc(' ', out);
            vec(out, o->shape.iso.hi);
        }
        fprintf(out, " open %s accuracy ", yes(o->shape.iso.open));
        num(out, o->shape.iso.accuracy);
        fputs(" max_gradient ", out);
        num(out, o->shape.iso.max_gradient);
        fprintf(out, " max_trace %d\n", o->shape.iso.max_trace);
        indent(out, depth + 1);
        fprintf(out, "program %d ops, %d slots, stack %d", o->shape.iso.function->n_ops,
                o->shape.iso.function->n_slots, o->shape.iso.function->max_stack);
        break;
    case OBJECT_HEIGHT_FIELD:
        fprintf(out, "%d x %d from %s%s%s smooth %s water ", o->shape.hf.w, o->shape.hf.h,
                o->shape.hf.source ? "\"" : "",
                o->shape.hf.source ? o->shape.hf.source : "a function",
                o->shape.hf.source ? "\"" : "", yes(o->shape.hf.normal != NULL));
        num(out, o->shape.hf.water);
        fputs(" heights ", out);
        num(out, o->shape.hf.min_h);
        fputc(' ', out);
        num(out, o->shape.hf.max_h);
        break;
    case OBJECT_MESH: {
        const Mesh *m = o->shape.mesh;
        fprintf(out,
                "%s%s%s%d vertices %d triangles (%d degenerate left out) %d normals %d uvs "
                "%d textures smooth %s",
                m->source ? "from \"" : "", m->source ? m->source : "", m->source ? "\" " : "",
                m->n_vertices, m->n_triangles, m->dropped, m->n_normals, m->n_uvs, m->n_textures,
                yes(m->tri_normals != NULL));
        fprintf(out, " edges open %d non-manifold %d", m->open_edges, m->nonmanifold_edges);
        if (m->has_inside) {
            fputs(" inside_vector ", out);
            vec(out, m->inside_vector);
        }
        fputs(" box ", out);
        vec(out, m->lo);
        fputc(' ', out);
        vec(out, m->hi);
        fprintf(out, " bvh %d nodes", m->bvh.n_nodes);
    } break;
    case OBJECT_LATHE:
    case OBJECT_SOR:
        fprintf(out, "segments %d open %s y ", o->shape.revolve.n_segments,
                yes(o->shape.revolve.open));
        num(out, o->shape.revolve.ymin);
        fputc(' ', out);
        num(out, o->shape.revolve.ymax);
        fputs(" rmax ", out);
        num(out, o->shape.revolve.rmax);
        fputs(" points", out);
        for (int i = 0; i < o->shape.revolve.n_points; i++) {
            fputs(" <", out);
            num(out, o->shape.revolve.points[2 * i]);
            fputs(", ", out);
            num(out, o->shape.revolve.points[2 * i + 1]);
            fputc('>', out);
        }
        break;
    case OBJECT_TEXT:
        fprintf(out, "font \"%s\" string \"%s\" depth ", o->shape.sweep.font,
                o->shape.sweep.string);
        num(out, o->shape.sweep.h2);
        fputs(" offset ", out);
        vec(out, o->shape.sweep.offset);
        fprintf(out, " glyphs %d segments %d", o->shape.sweep.n_pieces, o->shape.sweep.n_segments);
        break;
    case OBJECT_PRISM: {
        static const char *const splines[] = {"linear", "quadratic", "cubic", "bezier"};
        fprintf(out, "%s sweep, %s spline, heights ", o->shape.sweep.conic ? "conic" : "linear",
                splines[o->shape.sweep.spline]);
        num(out, o->shape.sweep.h1);
        fputc(' ', out);
        num(out, o->shape.sweep.h2);
        fprintf(out, " open %s segments %d points", yes(o->shape.sweep.open),
                o->shape.sweep.n_segments);
        for (int i = 0; i < o->shape.sweep.n_points; i++) {
            fputs(" <", out);
            num(out, o->shape.sweep.points[2 * i]);
            fputs(", ", out);
            num(out, o->shape.sweep.points[2 * i + 1]);
            fputc('>', out);
        }
    } break;
    case OBJECT_UNION:
    case OBJECT_MERGE:
    case OBJECT_INTERSECTION:
    case OBJECT_DIFFERENCE:
        fprintf(out, "members %d", o->n_children);
        break;
    }
    fputc('\n', out);
    xform(out, depth + 1, "transform", &o->xform);
    indent(out, depth + 1);
    fprintf(out, "hollow %s no_shadow %s%s%s%s%s\n", yes(o->hollow), yes(o->no_shadow),
            o->no_image ? " no_image" : "", o->no_reflection ? " no_reflection" : "",
            o->double_illuminate ? " double_illuminate" : "", o->inverse ? " inverse" : "");
    if (o->has_texture)
        texture(out, depth + 1, o->texture, 0);
    if (o->has_interior) {
        const Interior *in = &o->interior;
        indent(out, depth + 1);
        fputs("interior ior ", out);
        num(out, in->ior);
        if (in->fade_distance != 0 || in->fade_power != 0) {
            fputs(" fade_distance ", out);
            num(out, in->fade_distance);
            fputs(" fade_power ", out);
            num(out, in->fade_power);
            fputs(" fade_colour ", out);
            rgb(out, in->fade_colour);
        }
        fputc('\n', out);
        for (int i = 0; i < o->interior.n_media; i++)
            media(out, depth + 2, "media", i + 1, &o->interior.media[i]);
    }
    for (int i = 0; i < o->n_children; i++)
        object(out, depth + 1, path, i + 1, &o->children[i]);
    char clip[sizeof path + 16];
    snprintf(clip, sizeof clip, "%s.clipped_by", path);
    for (int i = 0; i < o->n_clip; i++)
        object(out, depth + 1, clip, i + 1, &o->clip[i]);
}

static void light(FILE *out, int index, const Light *l)
{
    static const char *const kinds[] = {"point", "spotlight", "cylinder"};
    fprintf(out, "light %d %s%s\n  position ", index, kinds[l->kind],
            l->parallel ? " parallel" : "");
    vec(out, l->position);
    fputs(" colour ", out);
    rgb(out, l->colour);
    fputc('\n', out);
    if (l->kind != LIGHT_POINT || l->parallel) {
        fputs("  point_at ", out);
        vec(out, l->point_at);
        fputs(" radius ", out);
        num(out, l->radius);
        fputs(" falloff ", out);
        num(out, l->falloff);
        fputs(" tightness ", out);
        num(out, l->tightness);
        fputc('\n', out);
    }
    fputs("  fade_distance ", out);
    num(out, l->fade_distance);
    fputs(" fade_power ", out);
    num(out, l->fade_power);
    fprintf(out, "\n  media_interaction %s media_attenuation %s shadowless %s\n",
            yes(l->media_interaction), yes(l->media_attenuation), yes(l->shadowless));
    if (l->area) {
        fputs("  area_light ", out);
        vec(out, l->area1);
        fputc(' ', out);
        vec(out, l->area2);
        fprintf(out, " %d x %d adaptive %d jitter %s circular %s orient %s area_illumination %s\n",
                l->n1, l->n2, l->adaptive, yes(l->jitter), yes(l->circular), yes(l->orient),
                yes(l->area_illumination));
    }
}

void scene_dump(const Scene *s, FILE *out)
{
    fputs("nullray scene 1\nversion ", out);
    num(out, s->version);
    fputs("\nassumed_gamma ", out);
    num(out, s->assumed_gamma);
    static const char *const types[] = {"perspective",      "orthographic", "fisheye",
                                        "ultra_wide_angle", "panoramic",    "cylinder",
                                        "spherical"};
    fprintf(out, "\nmax_trace_level %d\n", s->max_trace_level);
    if (s->ambient_light.r != 1 || s->ambient_light.g != 1 || s->ambient_light.b != 1) {
        fputs("ambient_light ", out);
        rgb(out, s->ambient_light);
        fputc('\n', out);
    }
    if (s->light_model == LIGHTS_PHYSICAL)
        fputs("lights physical\n", out);
    fprintf(out, "camera %s\n  location ", types[s->camera.type]);
    vec(out, s->camera.location);
    fputs("\n  direction ", out);
    vec(out, s->camera.direction);
    fputs("\n  right ", out);
    vec(out, s->camera.right);
    fputs("\n  up ", out);
    vec(out, s->camera.up);
    if (s->camera.aperture > 0) {
        fputs("\n  focal_blur aperture ", out);
        num(out, s->camera.aperture);
        fputs(" focal_distance ", out);
        num(out, s->camera.focal_distance);
    }
    if (s->camera.normal) {
        const Normal *nm = s->camera.normal;
        fprintf(out, "\n  normal %s amount ", pattern_name(nm->pattern.kind));
        num(out, nm->amount);
        pattern_settings(out, &nm->pattern);
    }
    fputs("\nbackground ", out);
    colour(out, s->background);
    fputc('\n', out);
    if (s->sky.n_pigments > 0) {
        fprintf(out, "sky_sphere emission ");
        rgb(out, s->sky.emission);
        fputc('\n', out);
        xform(out, 1, "transform", &s->sky.xform);
        for (int i = 0; i < s->sky.n_pigments; i++)
            pigment(out, 1, &s->sky.pigments[i], 0);
    }
    for (int i = 0; i < s->n_lights; i++)
        light(out, i + 1, &s->lights[i]);
    for (int i = 0; i < s->n_atmosphere; i++)
        media(out, 0, "atmosphere", i + 1, &s->atmosphere[i]);
    for (int i = 0; i < s->n_objects; i++)
        object(out, 0, "", i + 1, &s->objects[i]);
}
