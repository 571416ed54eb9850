/* parse_camera.c: light sources and the camera, resolved in POV-Ray's order. Never renders;
 * never allocates image memory. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "parse_int.h"
/* ---- lights ---- */

void light_transform(Parser *p, Light *l, const Affine *t, const Affine *ti)
{
    if (l->looks_like && p) { /* a declared light's object stays as it was */
        Object *moved = keep_alloc(p, sizeof *moved);
        copy_object(p, moved, l->looks_like);
        transform_object(moved, t, ti);
        l->looks_like = moved;
    }
    l->position = affine_point(t, l->position);
    l->point_at = affine_point(t, l->point_at);
    l->area1 = affine_vector(t, l->area1);
    l->area2 = affine_vector(t, l->area2);
}

/* light_source -> 'light_source' '{' (LIGHT_ID | vector [','] colour) {light_mod} '}'
 * light_mod -> 'spotlight' | 'cylinder' | 'parallel' | 'point_at' vector | 'radius' float
 *            | 'falloff' float | 'tightness' float | 'fade_distance' float | 'fade_power' float
 *            | 'media_interaction' [bool] | 'media_attenuation' [bool] | 'shadowless'
 *            | 'area_light' vector ',' vector ',' int ',' int | 'adaptive' int | 'jitter'
 *            | 'circular' | 'orient' | 'area_illumination' [bool] | 'looks_like' object_list
 *            | transform | feature */
void parse_light(Parser *p, Light *l)
{
    Token open = open_block(p, "light_source");
    enter_level(p);
    Symbol *s = ident_of_kind(p, SYM_LIGHT);
    if (s) {
        *l = *s->u.light;
    } else {
        memset(l, 0, sizeof *l);
        l->kind = LIGHT_POINT;
        l->point_at = v3(0, 0, 1);
        l->media_interaction = true;
        l->adaptive = 100; /* POV-Ray 3.7: full subdivision */
        l->position = parse_vector(p);
        accept(p, TK_COMMA);
        l->colour = parse_rgb(p);
    }
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD) {
            switch (k->kw) {
            /* as in POV-Ray, the kind keyword sets that kind's defaults, so radius and
             * friends must follow it */
            case KW_SPOTLIGHT:
                l->kind = LIGHT_SPOT;
                l->radius = 30, l->falloff = 45, l->tightness = 0;
                continue;
            case KW_CYLINDER:
                l->kind = LIGHT_CYLINDER;
                l->radius = 0.75, l->falloff = 1, l->tightness = 0;
                continue;
            case KW_PARALLEL:
                l->parallel = true;
                continue;
            case KW_POINT_AT:
            case KW_RADIUS:
            case KW_FALLOFF:
            case KW_TIGHTNESS: {
                bool needs_spot = k->kw != KW_POINT_AT || !l->parallel;
                if (l->kind == LIGHT_POINT && needs_spot)
                    perr(p, &kt,
                         "'%s' needs a spotlight%s (write 'spotlight' or 'cylinder' "
                         "before it)",
                         lex_keyword_name(kt.kw),
                         kt.kw == KW_POINT_AT ? ", cylinder or parallel light"
                                              : " or cylinder light");
                if (kt.kw == KW_POINT_AT)
                    l->point_at = parse_vector(p);
                else if (kt.kw == KW_RADIUS)
                    l->radius = parse_float(p);
                else if (kt.kw == KW_FALLOFF)
                    l->falloff = parse_float(p);
                else
                    l->tightness = parse_float(p);
            }
                continue;
            case KW_FADE_DISTANCE:
                l->fade_distance = parse_float(p);
                if (l->fade_distance < 0)
                    perr(p, &kt, "fade_distance must not be negative");
                continue;
            case KW_FADE_POWER:
                l->fade_power = parse_float(p);
                if (l->fade_power < 0)
                    perr(p, &kt, "fade_power must not be negative");
                continue;
            case KW_MEDIA_INTERACTION:
                l->media_interaction = parse_bool_opt(p);
                continue;
            case KW_MEDIA_ATTENUATION:
                l->media_attenuation = parse_bool_opt(p);
                continue;
            case KW_SHADOWLESS:
                l->shadowless = true;
                continue;
            case KW_AREA_LIGHT:
                l->area = true;
                l->area1 = parse_vector(p);
                accept(p, TK_COMMA);
                l->area2 = parse_vector(p);
                accept(p, TK_COMMA);
                l->n1 = parse_int(p, "area_light size");
                accept(p, TK_COMMA);
                l->n2 = parse_int(p, "area_light size");
                if (l->n1 < 1 || l->n2 < 1)
                    perr(p, &kt, "an area_light needs at least 1 x 1 lights");
                continue;
            case KW_ADAPTIVE:
                l->adaptive = parse_int(p, "adaptive");
                continue;
            case KW_JITTER:
                l->jitter = true;
                continue;
            case KW_CIRCULAR:
                l->circular = true;
                continue;
            case KW_ORIENT:
                l->orient = l->circular = true; /* POV-Ray: orient makes it circular */
                continue;
            case KW_AREA_ILLUMINATION:
                l->area_illumination = parse_bool_opt(p);
                continue;
            case KW_LOOKS_LIKE: {
                int n;
                Object *list = parse_object_list(p, "looks_like", &n);
                if (n != 1)
                    perr(p, &kt, "looks_like takes one object, found %d", n);
                /* at the light, as POV-Ray puts it; the light's transforms move it after */
                Affine at = affine_identity(), at_inv = affine_identity();
                for (int i = 0; i < 3; i++) {
                    at.m[i][3] = (&l->position.x)[i];
                    at_inv.m[i][3] = -(&l->position.x)[i];
                }
                transform_object(&list[0], &at, &at_inv);
                list[0].no_shadow = true;
                l->looks_like = list;
                continue;
            }
            default:
                break;
            }
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            light_transform(p, l, &t, &ti);
            continue;
        }
        next(p);
        if (!unknown_item(p, &kt, "a light_source",
                          "ignored (the light is a point, spot or "
                          "cylinder light as far as nullray goes)"))
            unclosed(p, &open, "light_source");
    }
    if ((l->kind != LIGHT_POINT || l->parallel) &&
        v3_length(v3_sub(l->point_at, l->position)) < 1e-12)
        perr(p, &open, "point_at must differ from the light's position");
    if (l->kind == LIGHT_SPOT && (l->radius < 0 || l->falloff > 180 || l->radius > l->falloff))
        pwarn(p, &open,
              "spotlight radius %.6g and falloff %.6g: expected 0 <= radius <= "
              "falloff <= 180 degrees",
              l->radius, l->falloff);
    leave_level(p);
}

/* ---- camera ---- */

void camera_spec_init(CameraSpec *c)
{
    memset(c, 0, sizeof *c);
    c->direction = v3(0, 0, 1);
    c->up = v3(0, 1, 0);
    c->right = v3(1.33, 0, 0);
    c->sky = v3(0, 1, 0);
    c->look_at = v3(0, 0, 1);
    c->xform = c->xform_inv = affine_identity();
    c->confidence = 0.9; /* POV-Ray's */
    c->variance = 1.0 / 128;
}

/* camera -> 'camera' '{' [CAMERA_ID] {camera_item} '}'
 * camera_item -> 'perspective' | 'orthographic' | 'fisheye' | 'ultra_wide_angle'
 *              | 'panoramic' | 'spherical' | 'cylinder' int
 *              | 'location' vector | 'look_at' vector | 'up' vector
 *              | 'right' vector | 'sky' vector | 'direction' vector | 'angle' float [',' float]
 *              | 'aperture' float | 'focal_point' vector | 'blur_samples' int [[','] int]
 *              | 'confidence' float | 'variance' float | normal
 *              | 'bokeh' '{' pigment '}' (* read with a warning *) | transform
 *              | feature */
void parse_camera(Parser *p, CameraSpec *c)
{
    Token open = open_block(p, "camera");
    Symbol *s = ident_of_kind(p, SYM_CAMERA);
    if (s)
        *c = *s->u.camera;
    else
        camera_spec_init(c);
    for (;;) {
        Affine t, ti;
        Token *k = next(p);
        Token kt = *k;
        if (k->kind == TK_RBRACE)
            break;
        if (k->kind == TK_KEYWORD) {
            switch (k->kw) {
            case KW_PERSPECTIVE:
            case KW_ORTHOGRAPHIC:
            case KW_FISHEYE:
            case KW_ULTRA_WIDE_ANGLE:
                c->orthographic = k->kw == KW_ORTHOGRAPHIC;
                c->type = k->kw == KW_PERSPECTIVE    ? CAMERA_PERSPECTIVE
                          : k->kw == KW_ORTHOGRAPHIC ? CAMERA_ORTHOGRAPHIC
                          : k->kw == KW_FISHEYE      ? CAMERA_FISHEYE
                                                     : CAMERA_ULTRA_WIDE_ANGLE;
                continue;
            case KW_SPHERICAL:
                c->orthographic = false;
                c->type = CAMERA_SPHERICAL;
                continue;
            case KW_PANORAMIC:
                c->orthographic = false;
                c->type = CAMERA_PANORAMIC;
                continue;
            case KW_CYLINDER: {
                Token at = *peek(p);
                c->orthographic = false;
                c->type = CAMERA_CYLINDER;
                c->cylinder_type = parse_int(p, "cylinder camera type");
                if (c->cylinder_type < 1 || c->cylinder_type > 4)
                    perr(p, &at, "a cylinder camera's type is 1, 2, 3 or 4");
            }
                continue;
            case KW_LOCATION:
                c->location = parse_vector(p);
                continue;
            case KW_LOOK_AT:
                c->look_at = parse_vector(p);
                c->has_look_at = true;
                continue;
            case KW_UP:
                c->up = parse_vector(p);
                c->has_up = true;
                continue;
            case KW_RIGHT:
                c->right = parse_vector(p);
                c->has_right = true;
                continue;
            case KW_SKY:
                c->sky = parse_vector(p);
                continue;
            case KW_DIRECTION:
                c->direction = parse_vector(p);
                continue;
            case KW_APERTURE: {
                Token at = *peek(p);
                c->aperture = parse_float(p);
                if (!(c->aperture >= 0))
                    perr(p, &at, "a camera's aperture must not be negative");
            }
                continue;
            case KW_FOCAL_POINT:
                c->focal_point = parse_vector(p);
                c->has_focal_point = true;
                continue;
            case KW_NORMAL: { /* in the image plane's own space: the camera's moves leave it */
                Normal *n = keep_alloc(p, sizeof *n);
                *n = p->default_texture.normal;
                parse_normal(p, n);
                c->normal = n;
            }
                continue;
            case KW_BLUR_SAMPLES: { /* a hint only: nullray integrates the lens */
                Token at = *peek(p);
                double n = parse_float(p), m = 0;
                if (accept(p, TK_COMMA) || starts_expression(p, peek(p)))
                    m = parse_float(p);
                if (!(n >= 1 && n <= 1e6) || !(m >= 0 && m <= 1e6) || (m > 0 && n > m))
                    perr(p, &at, "blur_samples takes [minimum,] samples, from 1 up");
                c->blur_samples = m > 0 ? (int)m : (int)n;
                c->blur_samples_min = m > 0 ? (int)n : 0;
            }
                continue;
            case KW_CONFIDENCE: /* POV-Ray's adaptive blur sampling: nothing to adapt */
            case KW_VARIANCE: {
                double v = parse_float(p);
                if (kt.kw == KW_VARIANCE)
                    c->variance = v;
                else if (v > 0 && v < 1) /* POV-Ray ignores others */
                    c->confidence = v;
            }
                continue;
            case KW_ANGLE:
                c->angle = parse_float(p);
                if (c->type == CAMERA_SPHERICAL && accept(p, TK_COMMA)) {
                    Token vt = *peek(p);
                    c->v_angle = parse_float(p);
                    if (!(c->v_angle > 0 && c->v_angle <= 360))
                        perr(p, &vt,
                             "a spherical camera's vertical angle must lie between 0 "
                             "and 360 degrees");
                }
                if (c->type >= CAMERA_FISHEYE) {
                    if (!(c->angle > 0 && c->angle <= 360))
                        perr(p, &kt,
                             "the camera's angle must lie between 0 and 360 degrees, "
                             "found %.6g",
                             c->angle);
                    c->has_angle = true;
                    continue;
                }
                if (!(c->angle > 0 && c->angle < 180))
                    perr(p, &kt, "camera angle must lie between 0 and 180 degrees, found %.6g",
                         c->angle);
                c->has_angle = true;
                continue;
            default:
                break;
            }
        }
        unget(p);
        if (parse_transform(p, &t, &ti)) {
            c->xform = affine_mul(&t, &c->xform);
            c->xform_inv = affine_mul(&c->xform_inv, &ti);
            continue;
        }
        next(p);
        if (!unknown_item(
                p, &kt, "a camera",
                "ignored (nullray's cameras: perspective, orthographic, fisheye, ultra_wide_angle, "
                "panoramic, spherical, cylinder)"))
            unclosed(p, &open, "camera");
        c->other_type = c->other_type || kt.kind == TK_UNSUPPORTED;
    }
}

/* POV-Ray 3.5+ applies the modifiers in a fixed order: angle, then look_at (keeping the
 * lengths of direction, right and up, and the handedness of right), then transforms. */
Camera resolve_camera(Parser *p, const CameraSpec *c, const Token *at)
{
    Camera cam = {.location = c->location,
                  .direction = c->direction,
                  .right = c->right,
                  .up = c->up,
                  .type = CAMERA_PERSPECTIVE,
                  .angle = 90,
                  .v_angle = 45,
                  .cylinder_type = 1};
    bool wide = c->type >= CAMERA_FISHEYE;
    if (v3_length(cam.direction) == 0 || v3_length(cam.right) == 0 || v3_length(cam.up) == 0)
        perr(p, at, "camera direction, right and up must not be zero");
    if (c->has_angle && !wide) /* a wide camera's angle is its own, not the direction's */
        cam.direction = v3_scale(v3_normalize(cam.direction),
                                 0.5 * v3_length(cam.right) / tan(c->angle * M_PI / 360.0));
    if (c->has_look_at) {
        double dl = v3_length(cam.direction), ul = v3_length(cam.up), rl = v3_length(cam.right);
        double handed = v3_dot(v3_cross(cam.up, cam.direction), cam.right);
        Vec3 d = v3_sub(c->look_at, c->location);
        if (v3_length(d) < 1e-12)
            perr(p, at, "camera look_at is the same point as its location");
        d = v3_normalize(d);
        Vec3 r = v3_cross(c->sky, d);
        if (v3_length(r) < 1e-12 * v3_length(c->sky) || v3_length(c->sky) == 0) {
            /* POV-Ray warns and keeps the given right vector */
            pwarn(p, at, "camera looks along its sky vector: the right vector is used as given");
            r = v3_sub(cam.right, v3_scale(d, v3_dot(cam.right, d)));
            if (v3_length(r) < 1e-12)
                perr(p, at, "camera right, sky and viewing direction are all parallel");
            handed = 1; /* r already carries the sign of right */
        }
        r = v3_normalize(r);
        Vec3 u = v3_normalize(v3_cross(d, r));
        cam.direction = v3_scale(d, dl);
        cam.up = v3_scale(u, ul);
        cam.right = v3_scale(r, handed >= 0 ? rl : -rl);
    }
    if (c->orthographic && ((!c->has_right && !c->has_up) || c->has_angle)) {
        /* POV-Ray's orthographic view: right and up scaled to the distance to look_at, so that
         * without angle it is 1.33 d by d, with angle A 2 d tan(A / 2) wide */
        double dist = v3_length(v3_sub(c->look_at, c->location)), dl = v3_length(cam.direction);
        if (c->has_look_at && dist > 0 && dl > 0) {
            cam.right = v3_scale(cam.right, dist / dl);
            cam.up = v3_scale(cam.up, dist / dl);
        }
    }
    cam.orthographic = c->orthographic;
    cam.type = c->orthographic ? CAMERA_ORTHOGRAPHIC : (CameraType)c->type;
    if (c->type == CAMERA_SPHERICAL) /* POV-Ray's defaults: 360 across, half of it up */
        cam.angle = 360;
    if (wide && c->has_angle)
        cam.angle = c->angle;
    cam.v_angle = c->v_angle > 0 ? c->v_angle : cam.angle / 2;
    cam.cylinder_type = c->cylinder_type;
    cam.location = affine_point(&c->xform, cam.location);
    cam.direction = affine_vector(&c->xform, cam.direction);
    cam.right = affine_vector(&c->xform, cam.right);
    cam.up = affine_vector(&c->xform, cam.up);
    cam.blur_samples = c->blur_samples;
    cam.blur_samples_min = c->blur_samples_min;
    cam.normal = c->normal;
    cam.confidence = c->confidence;
    cam.variance = c->variance;
    if (c->aperture > 0 && c->blur_samples > 0) { /* POV-Ray blurs only with both */
        if (cam.type != CAMERA_PERSPECTIVE && cam.type != CAMERA_ORTHOGRAPHIC) {
            feature_warning(p, at, "focal_blur",
                            "focal blur of a camera other than perspective and orthographic "
                            "is not rendered by nullray: the view is sharp");
        } else { /* POV-Ray's: in world units, the transforms' results */
            cam.aperture = c->aperture;
            cam.focal_distance = c->has_focal_point
                                     ? v3_length(v3_sub(c->focal_point, cam.location))
                                     : v3_length(cam.direction);
            if (!(cam.focal_distance > 0))
                cam.focal_distance = 1;
        }
    }
    return cam;
}
