/* test_parse.c: what a parsed scene means: transforms in order and with exact inverses,
 * POV-Ray's camera rules, light defaults, texture and hollow inheritance in CSG, declared
 * objects copied on use, densities that move with their container only when declared before
 * the transform, directives (#if family, #local scope, #include search, #default). */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "stats.h"
#include "support.h"

static void assert_inverse(const Xform *x)
{
    Affine id = affine_mul(&x->fwd, &x->inv);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            assert_true(fabs(id.m[i][j] - (i == j)) < 1e-12);
}

static void transforms_apply_in_order(void **state)
{
    (void)state;
    Scene *s = parse_ok("sphere { 0, 1 translate x scale 2 }\n"
                        "sphere { 0, 1 scale 2 translate x }\n"
                        "sphere { 0, 1 rotate <90, 0, 0> }\n"
                        "sphere { 0, 1 rotate <0, 90, 0> }\n"
                        "sphere { 0, 1 rotate <0, 0, 90> }\n"
                        "sphere { 0, 1 matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 2, 3> }\n"
                        "sphere { 0, 1 rotate <30, 40, 50> scale <1, 2, 3> translate -y "
                        "matrix <1, 0.5, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> }\n"
                        "sphere { 0, 1 matrix <1, 0.5, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> }\n");
    assert_vec(affine_point(&s->objects[0].xform.fwd, v3(0, 0, 0)), 2, 0, 0);
    assert_vec(affine_point(&s->objects[1].xform.fwd, v3(0, 0, 0)), 1, 0, 0);
    /* rotations by the right-hand rule about each axis, as POV-Ray's matrices do */
    assert_vec(affine_vector(&s->objects[2].xform.fwd, v3(0, 1, 0)), 0, 0, 1);
    assert_vec(affine_vector(&s->objects[3].xform.fwd, v3(0, 0, 1)), 1, 0, 0);
    assert_vec(affine_vector(&s->objects[4].xform.fwd, v3(1, 0, 0)), 0, 1, 0);
    /* matrix rows are POV-Ray's: the last row is the translation, p' = p * M */
    assert_vec(affine_point(&s->objects[5].xform.fwd, v3(1, 1, 1)), 2, 3, 4);
    /* the shear's first row <1, 0.5, 0> sends x to x + 0.5 y (and leaves y and z), and the
     * composite moves a point where POV-Ray 3.7.0.10 moves it, recorded with
     *   #include "transforms.inc"
     *   #declare P = vtransform(<0.3, -0.2, 0.7>, transform { rotate <30, 40, 50>
     *       scale <1, 2, 3> translate -y matrix <1, 0.5, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> });
     *   #debug concat(vstr(3, P, ", ", 0, 12), "\n")      (povray +Ixf.pov -D +W2 +H2) */
    assert_vec(affine_point(&s->objects[7].xform.fwd, v3(1, 0, 0)), 1, 0.5, 0);
    assert_vec(affine_point(&s->objects[7].xform.fwd, v3(0, 1, 0)), 0, 1, 0);
    assert_vec(affine_point(&s->objects[7].xform.fwd, v3(0, 0, 1)), 0, 0, 1);
    Vec3 p = affine_point(&s->objects[6].xform.fwd, v3(0.3, -0.2, 0.7));
    assert_true(fabs(p.x - 0.757676501272) < 1e-11 && fabs(p.y + 0.443159585470) < 1e-11 &&
                fabs(p.z - 0.584847109501) < 1e-11);
    for (int i = 0; i < s->n_objects; i++)
        assert_inverse(&s->objects[i].xform);
    scene_free(s);
}

/* POV-Ray normalises a plane's normal and keeps its distance: the plane is n.p = d with |n| = 1.
 * POV-Ray 3.7.0.10's trace() from <0, 5, 0> along -y, recorded with
 *   #declare Q = plane { <0, 4, 0>, 3 };
 *   #debug concat(vstr(3, trace(Q, <0, 5, 0>, -y), ", ", 0, 6), "\n")   (povray -D +W2 +H2)
 * hits <0, 3, 0>, and plane { <0, 0.5, 0>, 1 } at <0, 1, 0>. */
static void plane_distance_is_along_the_unit_normal(void **state)
{
    (void)state;
    Scene *s = parse_ok("plane { <0, 4, 0>, 3 }\nplane { <0, 0.5, 0>, 1 }\n");
    assert_vec(s->objects[0].shape.plane.normal, 0, 1, 0);
    assert_close(s->objects[0].shape.plane.offset, 3);
    assert_close(s->objects[1].shape.plane.offset, 1);
    scene_free(s);
}

static void camera_follows_pov_ray(void **state)
{
    (void)state;
    Scene *s = parse_ok("sphere { 0, 1 }\n");
    assert_vec(s->camera.location, 0, 0, 0);
    assert_vec(s->camera.direction, 0, 0, 1);
    assert_vec(s->camera.right, 1.33, 0, 0);
    assert_vec(s->camera.up, 0, 1, 0);
    scene_free(s);

    /* angle is the horizontal field of view: |direction| = |right| / (2 tan(angle/2)) */
    s = parse_ok("camera { location <0, 0, -5> look_at 0 angle 60 }\n");
    assert_vec(s->camera.location, 0, 0, -5);
    assert_vec(s->camera.direction, 0, 0, 0.5 * 1.33 / tan(M_PI / 6));
    assert_vec(s->camera.right, 1.33, 0, 0);
    scene_free(s);

    /* look_at keeps the lengths of direction, right and up */
    s = parse_ok("camera { location <0, 0, 0> right x * 2 up y * 3 direction z * 4 "
                 "look_at <10, 0, 0> }\n");
    assert_vec(s->camera.direction, 4, 0, 0);
    assert_vec(s->camera.right, 0, 0, -2);
    assert_vec(s->camera.up, 0, 3, 0);
    scene_free(s);

    /* a right-handed camera (right -x) keeps its handedness through look_at */
    s = parse_ok("camera { location <0, 0, -1> right -x look_at 0 }\n");
    assert_vec(s->camera.right, -1, 0, 0);
    scene_free(s);

    /* transforms come last and move the whole camera */
    s = parse_ok("camera { location <0, 0, -5> look_at 0 translate <1, 2, 3> rotate y * 90 }\n");
    assert_vec(s->camera.location, -2, 2, -1);
    assert_vec(s->camera.direction, 1, 0, 0);
    scene_free(s);
}

static void light_defaults_depend_on_kind(void **state)
{
    (void)state;
    Scene *s = parse_ok("light_source { <1, 2, 3>, rgb <1, 0.5, 0.25> }\n"
                        "light_source { 0, 1 spotlight point_at -y }\n"
                        "light_source { 0, 1 cylinder point_at -y }\n"
                        "light_source { 0, 1 spotlight radius 10 falloff 20 tightness 3 "
                        "point_at x translate y }\n"
                        "light_source { 0, 2 parallel point_at z fade_distance 2 fade_power 1 "
                        "media_interaction off media_attenuation shadowless }\n");
    Light *l = s->lights;
    assert_int_equal(s->n_lights, 5);
    assert_int_equal(l[0].kind, LIGHT_POINT);
    assert_close(l[0].colour.g, 0.5);
    assert_true(l[0].media_interaction && !l[0].media_attenuation && !l[0].shadowless);
    assert_close(l[1].radius, 30);
    assert_close(l[1].falloff, 45);
    assert_close(l[1].tightness, 0);
    assert_close(l[2].radius, 0.75);
    assert_close(l[2].falloff, 1);
    assert_close(l[3].radius, 10);
    assert_close(l[3].tightness, 3);
    assert_vec(l[3].position, 0, 1, 0);
    assert_vec(l[3].point_at, 1, 1, 0);
    assert_true(l[4].parallel);
    assert_close(l[4].fade_distance, 2);
    assert_true(!l[4].media_interaction && l[4].media_attenuation && l[4].shadowless);
    scene_free(s);
}

static void csg_members_inherit_texture_and_hollow(void **state)
{
    (void)state;
    Scene *s = parse_ok("union {\n"
                        "  sphere { 0, 1 }\n"
                        "  sphere { x, 1 pigment { rgb <1, 0, 0> } hollow off }\n"
                        "  union { box { -1, 1 } }\n"
                        "  pigment { rgb <0, 1, 0> }\n"
                        "  hollow\n"
                        "  translate y\n"
                        "}\n");
    Object *u = &s->objects[0];
    assert_int_equal(u->n_children, 3);
    assert_int_equal(scene_count_primitives(s), 3);
    assert_close(u->children[0].texture->pigment.colour[0].g, 1);
    assert_close(u->children[1].texture->pigment.colour[0].r, 1);
    assert_close(u->children[2].children[0].texture->pigment.colour[0].g, 1);
    assert_true(u->children[0].hollow);
    assert_false(u->children[1].hollow);
    assert_true(u->children[2].children[0].hollow);
    assert_vec(affine_point(&u->children[2].children[0].xform.fwd, v3(0, 0, 0)), 0, 1, 0);
    /* objects without any texture get the default one: black, ambient 0.1, diffuse 0.6 */
    scene_free(s);
    s = parse_ok("sphere { 0, 1 }\n#default { finish { ambient 0 diffuse 0.9 } }\n"
                 "sphere { 0, 1 }\n");
    assert_close(s->objects[0].texture->finish.diffuse, 0.6);
    assert_close(s->objects[0].texture->finish.ambient.r, 0.1);
    assert_close(s->objects[1].texture->finish.diffuse, 0.9);
    assert_close(s->objects[1].texture->pigment.colour[0].r, 0);
    scene_free(s);
}

static void declared_objects_are_copied(void **state)
{
    (void)state;
    Scene *s = parse_ok("#declare Ball = sphere { 0, 1 pigment { checker rgb 1, rgb 0 } }\n"
                        "object { Ball translate x }\n"
                        "object { Ball }\n"
                        "#declare Pair = union { object { Ball } object { Ball scale 2 } }\n"
                        "object { Pair translate z }\n");
    assert_vec(affine_point(&s->objects[0].xform.fwd, v3(0, 0, 0)), 1, 0, 0);
    assert_vec(affine_point(&s->objects[0].texture->pigment.xform.fwd, v3(0, 0, 0)), 1, 0, 0);
    assert_vec(affine_point(&s->objects[1].xform.fwd, v3(0, 0, 0)), 0, 0, 0);
    assert_int_equal(s->objects[1].texture->pigment.kind, PIGMENT_LIST);
    assert_int_equal(s->objects[1].texture->pigment.pattern.kind, PAT_CHECKER);
    assert_vec(affine_point(&s->objects[2].children[1].xform.fwd, v3(1, 0, 0)), 2, 0, 1);
    scene_free(s);
}

static void densities_move_with_what_came_before(void **state)
{
    (void)state;
    Scene *s = parse_ok("#declare M = media { absorption 1 density { spherical } translate x "
                        "density { boxed } }\n"
                        "sphere { 0, 1 hollow interior { media { M } } scale 2 }\n"
                        "sphere { 0, 1 hollow scale 2 interior { media { M } } }\n");
    const Media *a = &s->objects[0].interior.media[0], *b = &s->objects[1].interior.media[0];
    assert_int_equal(a->n_density, 2);
    assert_close(a->absorption.r, 1);
    /* media's translate moved only the density before it */
    assert_vec(affine_point(&b->density[0].xform.fwd, v3(0, 0, 0)), 1, 0, 0);
    assert_vec(affine_point(&b->density[1].xform.fwd, v3(0, 0, 0)), 0, 0, 0);
    /* the object's scale moved the interior given before it, not the one after */
    assert_vec(affine_point(&a->density[0].xform.fwd, v3(1, 0, 0)), 4, 0, 0);
    assert_vec(affine_point(&b->density[0].xform.fwd, v3(1, 0, 0)), 2, 0, 0);
    scene_free(s);
}

static void media_settings_and_maps(void **state)
{
    (void)state;
    Scene *s = parse_ok(
        "media { emission rgb <1, 2, 3> scattering { 5, 0.5 eccentricity -0.3 extinction 0.5 }\n"
        "  method 2 intervals 10 samples 4, 8 jitter 0.5\n"
        "  density { gradient y color_map { [0 rgb 0] [0.5, rgb <1, 0, 0>] [1 rgb 1] } }\n"
        "  density { rgb <0.5, 0.25, 1> } }\n");
    assert_int_equal(s->n_atmosphere, 1);
    const Media *m = s->atmosphere;
    assert_close(m->emission.b, 3);
    assert_int_equal(m->phase, PHASE_HENYEY_GREENSTEIN);
    assert_close(m->eccentricity, -0.3);
    assert_close(m->extinction, 0.5);
    assert_int_equal(m->sampling.method, 2);
    assert_int_equal(m->sampling.intervals, 10);
    assert_int_equal(m->sampling.samples_max, 8);
    assert_true(m->sampling.given & SAMPLING_JITTER);
    assert_false(m->sampling.given & SAMPLING_RATIO);
    assert_int_equal(m->density[0].pattern, DENSITY_GRADIENT);
    assert_int_equal(m->density[0].n_map, 3);
    assert_close(m->density[0].map[1].value, 0.5);
    assert_close(m->density[0].map[1].colour.r, 1);
    assert_int_equal(m->density[1].pattern, DENSITY_CONSTANT);
    assert_close(m->density[1].constant.g, 0.25);
    scene_free(s);
}

static void conditionals(void **state)
{
    (void)state;
    Scene *s = parse_ok("#declare N = 2;\n"
                        "#if (N = 1) sphere { 0, 1 }\n"
                        "#elseif (N = 2) sphere { 0, 2 }\n"
                        "#else sphere { 0, 3 }\n"
                        "#end\n"
                        "#ifdef (nullray) #declare R = 4; #else #declare R = 5; #end\n"
                        "#ifndef (Undeclared) sphere { 0, R } #end\n"
                        "#if (0) #if (1) sphere { 0, 9 } #end #while (1) #end #end\n"
                        "#declare T = 1; #undef T\n"
                        "#ifdef (T) sphere { 0, 9 } #end\n"
                        "sphere { 0, #if (N > 1) 6 #else 7 #end }\n");
    assert_int_equal(s->n_objects, 3);
    assert_close(s->objects[0].shape.sphere.radius, 2);
    assert_close(s->objects[1].shape.sphere.radius, 4);
    assert_close(s->objects[2].shape.sphere.radius, 6);
    scene_free(s);
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void includes_search_and_scope(void **state)
{
    (void)state;
    char dir[TEMP_DIR_CAP];
    temp_dir(dir, "nullray-inc");
    char path[512], libdir[TEMP_DIR_CAP + 8];
    snprintf(libdir, sizeof libdir, "%s/lib", dir);
    mkdir(libdir, 0755);
    snprintf(path, sizeof path, "%s/scene.nsc", dir);
    write_text(path, "#include \"near.inc\"\n#include \"far.inc\"\n"
                     "#ifdef (Hidden) sphere { 0, 9 } #end\n"
                     "sphere { 0, Near + Far }\n");
    snprintf(path, sizeof path, "%s/near.inc", dir);
    write_text(path, "#declare Near = 1;\n#local Hidden = 1;\n");
    snprintf(path, sizeof path, "%s/far.inc", libdir);
    write_text(path, "#declare Far = 2;\n");
    snprintf(path, sizeof path, "%s/scene.nsc", dir);

    const char *dirs[] = {libdir};
    ParseOptions opt = {0};
    opt.lib_dirs = dirs;
    opt.n_lib_dirs = 1;
    Scene *s = parse_file(path, &opt);
    assert_non_null(s);
    assert_int_equal(s->n_objects, 1); /* #local Hidden stayed inside near.inc */
    assert_close(s->objects[0].shape.sphere.radius, 3);
    scene_free(s);
    opt.n_lib_dirs = 0; /* without -L, far.inc is not found */
    opt.pov_include_dir = "/nonexistent";
    s = parse_file(path, &opt);
    assert_null(s);

    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

static void standard_colors_inc_loads(void **state)
{
    (void)state;
    char path[4096];
    if (access(pov_include_file(path, sizeof path, "colors.inc"), R_OK) != 0)
        skip(); /* povray-includes is not installed */
    Scene *s = parse_ok("#include \"colors.inc\"\nbackground { Gray20 }\n"
                        "sphere { 0, 1 pigment { DarkBrown } }\n");
    assert_close(s->background.r, 0.2);
    assert_close(s->objects[0].texture->pigment.colour[0].r, 0.36);
    assert_close(s->version, 3.7); /* colors.inc restores the version it changed */
    scene_free(s);
}

/* What review against the real POV-Ray showed: members of a declared union take the texture
 * and hollow given when it is used; a second interior adds media; a light's colour may follow
 * its position without a comma; a lookahead never runs the next directive early. */
static void pov_ray_semantics_of_reuse(void **state)
{
    (void)state;
    Scene *s = parse_ok(
        "#declare U = union { sphere { 0, 1 } sphere { x, 1 } pigment { rgb <1, 0, 0> } }\n"
        "object { U pigment { rgb <0, 1, 0> } }\n"
        "#declare H = union { box { -1, 1 } hollow off }\n"
        "object { H hollow }\n"
        "#declare O = box { -1, 1 hollow interior { ior 1.5 media { emission 0.1 } } }\n"
        "object { O interior { media { emission 0.2 } } }\n"
        "light_source { <0, 0, -10> <1, 0.5, 0.25> }\n"
        "#version 3.1\n#declare A = 1\n#declare A = 2;\n"
        "sphere { 0, A }\n");
    assert_close(s->objects[0].children[0].texture->pigment.colour[0].g, 1);
    assert_close(s->objects[0].children[1].texture->pigment.colour[0].r, 0);
    assert_true(s->objects[1].children[0].hollow);
    assert_int_equal(s->objects[2].interior.n_media, 2);
    assert_close(s->objects[2].interior.ior, 1.5);
    assert_close(s->objects[2].interior.media[1].emission.r, 0.2);
    assert_vec(s->lights[0].position, 0, 0, -10);
    assert_close(s->lights[0].colour.g, 0.5);
    assert_close(s->objects[3].shape.sphere.radius, 2);
    scene_free(s);
}

static void include_guards_allow_reentry(void **state)
{
    (void)state;
    char dir[TEMP_DIR_CAP];
    temp_dir(dir, "nullray-guard");
    char path[512];
    snprintf(path, sizeof path, "%s/ga.inc", dir);
    write_text(path, "#ifndef (GA_INC)\n#declare GA_INC = 1;\n#include \"gb.inc\"\n#end\n");
    snprintf(path, sizeof path, "%s/gb.inc", dir);
    write_text(path, "#include \"ga.inc\"\n#declare GB = 1;\n");
    snprintf(path, sizeof path, "%s/scene.nsc", dir);
    write_text(path, "#include \"ga.inc\"\nsphere { 0, GB + GA_INC }\n");
    ParseOptions opt = {0};
    Scene *s = parse_file(path, &opt);
    assert_non_null(s);
    assert_close(s->objects[0].shape.sphere.radius, 2);
    scene_free(s);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(transforms_apply_in_order),
        cmocka_unit_test(plane_distance_is_along_the_unit_normal),
        cmocka_unit_test(camera_follows_pov_ray),
        cmocka_unit_test(light_defaults_depend_on_kind),
        cmocka_unit_test(csg_members_inherit_texture_and_hollow),
        cmocka_unit_test(declared_objects_are_copied),
        cmocka_unit_test(densities_move_with_what_came_before),
        cmocka_unit_test(media_settings_and_maps),
        cmocka_unit_test(conditionals),
        cmocka_unit_test(includes_search_and_scope),
        cmocka_unit_test(standard_colors_inc_loads),
        cmocka_unit_test(pov_ray_semantics_of_reuse),
        cmocka_unit_test(include_guards_allow_reentry),
    };
    return run_test_group("parse", tests);
}
