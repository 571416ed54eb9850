/* parse_mesh.c: POV-Ray's triangle meshes, mesh and mesh2, and nullray's mesh read from a
 * file (`mesh { import "bunny.obj" }`, through OpenMesh: shim_mesh.h). Each becomes one
 * Mesh (mesh.h finishes it), shared by every copy of the object. Never traces a ray. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "mesh.h"
#include "parse_int.h"
#include "shim_mesh.h"

/* The most vertices or triangles a mesh file may bring (the scene's memory limit is
 * reached first for most meshes this big). */
enum { MESH_MAX_ITEMS = 1 << 24 };

/* The arrays a mesh block fills before mesh_finish: per triangle 3 vertex indices, 3 normal
 * indices (-1 flat), 3 uv indices, 1 texture index (-1 the object's own). */
typedef struct MeshLists {
    List vertices, normals, uvs, tri, tri_normals, tri_uvs, tri_texture, textures;
    bool any_smooth, any_uv, any_texture;
    bool zero_normal_warned;
} MeshLists;

static void lists_init(MeshLists *l)
{
    memset(l, 0, sizeof *l);
    l->vertices.size = l->normals.size = sizeof(Vec3);
    l->uvs.size = 2 * sizeof(double);
    l->tri.size = l->tri_normals.size = l->tri_uvs.size = 3 * sizeof(int);
    l->tri_texture.size = sizeof(int);
    l->textures.size = sizeof(Texture);
}

/* POV-Ray's rule for a zero normal: <1, 0, 0>, with one warning. */
static Vec3 mesh_normal(Parser *p, MeshLists *l, const Token *at, Vec3 n)
{
    if (fabs(n.x) < 1e-10 && fabs(n.y) < 1e-10 && fabs(n.z) < 1e-10) {
        if (!l->zero_normal_warned)
            pwarn(p, at,
                  "a normal vector in a mesh cannot be zero: it is taken as <1, 0, 0>, as "
                  "POV-Ray does");
        l->zero_normal_warned = true;
        return v3(1, 0, 0);
    }
    return v3_normalize(n);
}

/* A texture's index among the mesh's, the same one again when it repeats the last few (a
 * scene gives most triangles one of a handful of textures). */
static int add_texture(Parser *p, MeshLists *l, const Texture *t, const Token *at)
{
    Texture *have = l->textures.items;
    for (int i = l->textures.n - 1; i >= 0 && i >= l->textures.n - 8; i--)
        if (memcmp(&have[i], t, sizeof *t) == 0)
            return i;
    *(Texture *)list_push(p, &l->textures, at) = *t;
    return l->textures.n - 1;
}

/* Once per scene (feature_warning's rule). */
static void warn_corner_textures(Parser *p, const Token *at)
{
    feature_warning(p, at, "mesh corner textures",
                    "a mesh triangle with a texture per corner: nullray gives the whole "
                    "triangle its first corner's texture (POV-Ray blends them)");
}

/* The texture a triangle's block ends with. With POV-Ray's texture_list of three (one per
 * corner, blended), nullray takes the first corner's for the whole triangle and says so. */
/* mesh_texture -> 'texture' '{' texture_body '}'
 *               | 'texture_list' '{' 'texture' '{' texture_body '}' 'texture' '{' texture_body
 *                 '}' 'texture' '{' texture_body '}' '}' */
static int parse_mesh_texture(Parser *p, MeshLists *l)
{
    Token k = *peek(p);
    if (accept_kw(p, KW_TEXTURE)) {
        Texture t = p->default_texture;
        parse_texture(p, &t);
        l->any_texture = true;
        return add_texture(p, l, &t, &k);
    }
    if (!accept_kw(p, KW_TEXTURE_LIST))
        return -1;
    Token open = open_block(p, "texture_list");
    Texture t[3];
    for (int i = 0; i < 3; i++) {
        accept(p, TK_COMMA);
        expect_kw(p, KW_TEXTURE, "texture_list");
        t[i] = p->default_texture;
        parse_texture(p, &t[i]);
    }
    expect_close(p, TK_RBRACE, &open);
    warn_corner_textures(p, &k);
    l->any_texture = true;
    return add_texture(p, l, &t[0], &k);
}

/* A copy of a list of index triples (normals and uvs indexed as the vertices are). */
static List copy_list(Parser *p, const List *l)
{
    List c = *l;
    c.items = tmp_alloc(p, (size_t)l->n * l->size);
    memcpy(c.items, l->items, (size_t)l->n * l->size);
    c.cap = l->n;
    return c;
}

static void push_triangle(Parser *p, MeshLists *l, const Token *at, const Vec3 v[3], const Vec3 *n,
                          const double uv[3][2], int texture)
{
    int *tri = list_push(p, &l->tri, at), *tn = list_push(p, &l->tri_normals, at);
    int *tu = list_push(p, &l->tri_uvs, at);
    for (int i = 0; i < 3; i++) {
        tri[i] = l->vertices.n;
        *(Vec3 *)list_push(p, &l->vertices, at) = v[i];
        tn[i] = -1;
        if (n) {
            tn[i] = l->normals.n;
            *(Vec3 *)list_push(p, &l->normals, at) = n[i];
        }
        tu[i] = l->uvs.n;
        double *u = list_push(p, &l->uvs, at);
        u[0] = uv[i][0], u[1] = uv[i][1];
    }
    *(int *)list_push(p, &l->tri_texture, at) = texture;
}

/* mesh_triangle -> 'triangle' '{' vector [','] vector [','] vector [mesh_uvs] [mesh_texture]
 *                  '}'
 *                | 'smooth_triangle' '{' vector [','] vector [','] vector [','] vector [',']
 *                  vector [','] vector [mesh_uvs] [mesh_texture] '}'
 * mesh_uvs -> 'uv_vectors' vector2 [','] vector2 [','] vector2 */
static void parse_mesh_triangle(Parser *p, MeshLists *l, bool smooth)
{
    Token open = open_block(p, smooth ? "smooth_triangle" : "triangle");
    Vec3 v[3], n[3];
    for (int i = 0; i < 3; i++) {
        if (i)
            accept(p, TK_COMMA);
        v[i] = parse_vector(p);
        if (smooth) {
            accept(p, TK_COMMA);
            Token nt = *peek(p);
            n[i] = mesh_normal(p, l, &nt, parse_vector(p));
        }
    }
    double uv[3][2] = {{0, 0}, {0, 0}, {0, 0}};
    if (accept_kw(p, KW_UV_VECTORS)) {
        for (int i = 0; i < 3; i++) {
            accept(p, TK_COMMA);
            Val u = parse_value(p);
            uv[i][0] = u.v[0], uv[i][1] = u.dim > 1 ? u.v[1] : u.v[0];
        }
        l->any_uv = true;
    }
    int texture = parse_mesh_texture(p, l);
    expect_close(p, TK_RBRACE, &open);
    /* POV-Ray keeps a smooth triangle whose three normals agree as a flat one */
    bool flat =
        !smooth || (v3_length(v3_sub(n[0], n[1])) < 1e-5 && v3_length(v3_sub(n[0], n[2])) < 1e-5);
    if (!flat)
        l->any_smooth = true;
    push_triangle(p, l, &open, v, flat ? NULL : n, uv, texture);
}

/* The lists as a Mesh in the scene's arena, finished. */
static Mesh *keep_mesh(Parser *p, MeshLists *l, const Token *open, const char *what, Vec3 inside)
{
    Mesh *m = keep_alloc(p, sizeof *m);
    /* POV-Ray: an inside_vector of zero is none */
    m->has_inside = fabs(inside.x) >= 1e-10 || fabs(inside.y) >= 1e-10 || fabs(inside.z) >= 1e-10;
    m->inside_vector = inside;
    m->n_vertices = l->vertices.n;
    m->vertices = list_keep(p, &l->vertices);
    m->n_normals = l->normals.n;
    m->normals = list_keep(p, &l->normals);
    m->n_triangles = l->tri.n;
    m->tri = list_keep(p, &l->tri);
    m->tri_normals = l->any_smooth ? list_keep(p, &l->tri_normals) : NULL;
    if (l->any_uv) {
        m->n_uvs = l->uvs.n;
        m->uvs = list_keep(p, &l->uvs);
        m->tri_uvs = list_keep(p, &l->tri_uvs);
    }
    if (l->any_texture) {
        m->n_textures = l->textures.n;
        m->textures = list_keep(p, &l->textures);
        m->tri_texture = list_keep(p, &l->tri_texture);
    }
    if (!mesh_finish(m, &p->scene->arena))
        perr(p, open, "out of memory building the %s", what);
    if (m->n_triangles == 0)
        perr(p, open, "no triangles in the %s (every one is degenerate)", what);
    if (m->dropped)
        pwarn(p, open, "%d degenerate triangle%s left out of the %s, as POV-Ray does", m->dropped,
              m->dropped == 1 ? "" : "s", what);
    return m;
}

/* The mesh's inside needs a closed surface: say how far from one it is. */
static void warn_open(Parser *p, const Mesh *m, const Token *at, const char *what)
{
    if (m->has_inside && (m->open_edges || m->nonmanifold_edges))
        pwarn(p, at,
              "the %s has an inside_vector but is not closed (%d open edge%s, %d shared by more "
              "than two triangles): its inside, and media in it, follow the ray parity there",
              what, m->open_edges, m->open_edges == 1 ? "" : "s", m->nonmanifold_edges);
}

/* The file a nullray mesh reads, through OpenMesh, as the mesh's lists; returns its path. */
/* mesh_import -> 'import' string   (* nullray: an OBJ, PLY, OFF or STL file *) */
static const char *parse_mesh_import(Parser *p, MeshLists *l)
{
    Token at = *peek(p);
    const char *name = parse_string_expr(p, "the mesh file's name");
    const char *path = find_include(p, name);
    if (!path)
        perr(p, &at,
             "cannot find the mesh file '%s' (searched beside the scene, the -L folders and "
             "POV-Ray's include folder)",
             name);
    require_disk_file(p, &at, path, "mesh file");
    ShimMesh sm;
    char err[256];
    if (!shim_mesh_read(path, &sm, err, sizeof err))
        perr(p, &at, "cannot read the mesh file '%s': %s", path, err);
    if (sm.n_vertices > MESH_MAX_ITEMS || sm.n_triangles > MESH_MAX_ITEMS) {
        shim_mesh_free(&sm);
        perr(p, &at, "the mesh file '%s' has more than %d vertices or triangles", path,
             MESH_MAX_ITEMS);
    }
    /* straight into the scene's arena: no list growth for a file's hundred thousand items */
    l->vertices.n = l->vertices.cap = sm.n_vertices;
    l->vertices.items = tmp_alloc(p, (size_t)sm.n_vertices * sizeof(Vec3));
    l->tri.n = l->tri.cap = sm.n_triangles;
    l->tri.items = tmp_alloc(p, (size_t)sm.n_triangles * 3 * sizeof(int));
    Vec3 *v = l->vertices.items;
    for (int i = 0; i < sm.n_vertices; i++)
        v[i] = v3(sm.vertices[3 * i], sm.vertices[3 * i + 1], sm.vertices[3 * i + 2]);
    memcpy(l->tri.items, sm.triangles, (size_t)sm.n_triangles * 3 * sizeof(int));
    if (sm.normals) { /* the file's vertex normals: every triangle smooth */
        l->normals.n = l->normals.cap = sm.n_vertices;
        l->normals.items = tmp_alloc(p, (size_t)sm.n_vertices * sizeof(Vec3));
        Vec3 *n = l->normals.items;
        for (int i = 0; i < sm.n_vertices; i++) {
            Vec3 q = v3(sm.normals[3 * i], sm.normals[3 * i + 1], sm.normals[3 * i + 2]);
            n[i] = v3_length(q) > 0 && isfinite(v3_length(q)) ? v3_normalize(q) : v3(1, 0, 0);
        }
        l->tri_normals = copy_list(p, &l->tri);
        l->any_smooth = true;
    }
    shim_mesh_free(&sm);
    return arena_strndup(&p->scene->arena, path, strlen(path));
}

/* POV-Ray's `mesh { MESH_ID ... }` and `mesh2 { MESH_ID ... }`: a copy of the declared mesh
 * with more modifiers. True when the block started so (and is now parsed). */
static bool declared_mesh(Parser *p, Object *o, const Token *open, const char *what)
{
    if (peek(p)->kind != TK_IDENT)
        return false;
    Token *t = next(p);
    Symbol *s = lookup(p, t);
    if (!s || s->kind != SYM_OBJECT || s->u.object->kind != OBJECT_MESH) {
        unget(p);
        return false;
    }
    copy_object(p, o, s->u.object);
    parse_object_mods(p, o, open, what);
    return true;
}

/* mesh -> 'mesh' '{' (MESH_ID | mesh_triangle {mesh_triangle | mesh_option}
 *         | mesh_import {mesh_option}) object_mods
 * mesh_option -> 'inside_vector' vector | 'hierarchy' [bool] */
void parse_mesh(Parser *p, Object *o, const Token *open)
{
    if (declared_mesh(p, o, open, "mesh"))
        return;
    object_init(o, OBJECT_MESH);
    MeshLists l;
    lists_init(&l);
    Vec3 inside = v3(0, 0, 0);
    const char *source = NULL;
    for (;;) {
        Token k = *peek(p);
        if (k.kind != TK_KEYWORD)
            break;
        if (k.kw == KW_TRIANGLE || k.kw == KW_SMOOTH_TRIANGLE) {
            next(p);
            if (source)
                perr(p, &k, "a mesh read from a file takes no triangles of its own");
            parse_mesh_triangle(p, &l, k.kw == KW_SMOOTH_TRIANGLE);
        } else if (k.kw == KW_IMPORT) {
            next(p);
            if (source || l.tri.n)
                perr(p, &k, "a mesh reads one file, and then has no triangles of its own");
            source = parse_mesh_import(p, &l);
        } else if (k.kw == KW_INSIDE_VECTOR) {
            next(p);
            inside = parse_vector(p);
        } else if (k.kw == KW_HIERARCHY) {
            next(p);
            parse_bool_opt(p); /* POV-Ray's choice of bounding tree; nullray always has one */
        } else {
            break;
        }
    }
    if (l.tri.n == 0)
        perr(p, open, "no triangles in the mesh");
    Mesh *m = keep_mesh(p, &l, open, "mesh", inside);
    m->source = source;
    warn_open(p, m, open, "mesh");
    o->shape.mesh = m;
    parse_object_mods(p, o, open, "mesh");
}

/* A mesh2 block's count: a whole number of items, at least one where the block needs one. */
static int mesh2_count(Parser *p, const char *what)
{
    Token at = *peek(p);
    double c = parse_float(p);
    accept(p, TK_COMMA);
    if (!(c >= 0) || c > MESH_MAX_ITEMS)
        perr(p, &at, "the %s count must be 0 to %d, found %g", what, MESH_MAX_ITEMS, c);
    return (int)c;
}

/* An index vector's three indices, each in [0, n). */
static void mesh2_indices(Parser *p, Val v, const Token *at, int n, const char *what, int out[3])
{
    if (v.dim < 3)
        perr(p, at, "%s: a vector of three indices expected", what);
    for (int i = 0; i < 3; i++) {
        double x = v.v[i];
        if (!(x >= 0 && x < n))
            perr(p, at, "%s index %g out of range (0 to %d)", what, x, n - 1);
        out[i] = (int)x;
    }
}

/* mesh2_vectors -> '{' count {[','] vector} '}'   (* count vectors exactly *) */
static void parse_mesh2_vectors(Parser *p, List *l, const char *what, bool uv)
{
    Token open = open_block(p, what);
    int n = mesh2_count(p, what);
    l->n = 0;
    for (int i = 0; i < n; i++) {
        if (i)
            accept(p, TK_COMMA);
        Token at = *peek(p);
        Val v = parse_value(p);
        if (uv) {
            double *u = list_push(p, l, &at);
            u[0] = v.v[0], u[1] = v.dim > 1 ? v.v[1] : v.v[0];
        } else {
            *(Vec3 *)list_push(p, l, &at) =
                v.dim > 1 ? v3(v.v[0], v.v[1], v.v[2]) : v3(v.v[0], v.v[0], v.v[0]);
        }
    }
    accept(p, TK_COMMA);
    expect_close(p, TK_RBRACE, &open);
}

/* An index block (uv_indices, normal_indices): count vectors, each three indices below n. */
/* mesh2_indices -> '{' count {[','] vector} '}' */
static void parse_mesh2_indices(Parser *p, List *l, int count_max, int n, const char *what)
{
    Token open = open_block(p, what);
    Token ct = *peek(p);
    int count = mesh2_count(p, what);
    if (count > count_max)
        perr(p, &ct, "%d %s for %d faces: at most one per face", count, what, count_max);
    for (int i = 0; i < count; i++) {
        if (i)
            accept(p, TK_COMMA);
        Token at = *peek(p);
        Val v = parse_value(p);
        mesh2_indices(p, v, &at, n, what, list_push(p, l, &at));
    }
    accept(p, TK_COMMA);
    expect_close(p, TK_RBRACE, &open);
}

/* mesh2 -> 'mesh2' '{' (MESH_ID | mesh2_data) object_mods
 * mesh2_data -> 'vertex_vectors' mesh2_vectors ['normal_vectors' mesh2_vectors] ['uv_vectors'
 *               mesh2_vectors] ['texture_list' '{' count {[','] 'texture' '{' texture_body
 *               '}'} '}'] 'face_indices' '{' count {[','] vector [[','] float [[','] float
 *               [','] float]]} '}' {'uv_indices' mesh2_indices | 'normal_indices'
 *               mesh2_indices} ['inside_vector' vector]
 * (POV-Ray's order; a face's floats are its texture, or one per corner) */
void parse_mesh2(Parser *p, Object *o, const Token *open)
{
    if (declared_mesh(p, o, open, "mesh2"))
        return;
    object_init(o, OBJECT_MESH);
    MeshLists l;
    lists_init(&l);
    for (;;) { /* the vectors and textures, in any order, as POV-Ray reads them */
        Token k = *peek(p);
        if (k.kind != TK_KEYWORD)
            break;
        if (k.kw == KW_VERTEX_VECTORS) {
            next(p);
            parse_mesh2_vectors(p, &l.vertices, "vertex_vectors", false);
            if (l.vertices.n == 0)
                perr(p, &k, "no vertices in the mesh2");
        } else if (k.kw == KW_NORMAL_VECTORS) {
            next(p);
            parse_mesh2_vectors(p, &l.normals, "normal_vectors", false);
            Vec3 *n = l.normals.items;
            for (int i = 0; i < l.normals.n; i++)
                n[i] = mesh_normal(p, &l, &k, n[i]);
        } else if (k.kw == KW_UV_VECTORS) {
            next(p);
            parse_mesh2_vectors(p, &l.uvs, "uv_vectors", true);
        } else if (k.kw == KW_TEXTURE_LIST) {
            next(p);
            Token lo = open_block(p, "texture_list");
            int n = mesh2_count(p, "texture_list");
            for (int i = 0; i < n; i++) {
                accept(p, TK_COMMA);
                expect_kw(p, KW_TEXTURE, "texture_list");
                Texture *t = list_push(p, &l.textures, &lo);
                *t = p->default_texture;
                parse_texture(p, t);
            }
            accept(p, TK_COMMA);
            expect_close(p, TK_RBRACE, &lo);
            break; /* POV-Ray: the texture list closes this part */
        } else {
            break;
        }
    }
    if (l.vertices.n == 0)
        perr(p, open, "vertex_vectors expected in the mesh2 (before face_indices)");
    expect_kw(p, KW_FACE_INDICES, "mesh2 (after its vectors)");
    Token fo = open_block(p, "face_indices");
    Token ct = *peek(p);
    int n_faces = mesh2_count(p, "face_indices");
    if (n_faces == 0)
        perr(p, &ct, "no triangles in the mesh2");
    Val next_face; /* read while looking for a texture index: a vector is the next face */
    Token next_at;
    bool have_next = false;
    for (int i = 0; i < n_faces; i++) {
        if (i && !have_next)
            accept(p, TK_COMMA);
        Token at = have_next ? next_at : *peek(p);
        Val v = have_next ? next_face : parse_value(p);
        have_next = false;
        int *tri = list_push(p, &l.tri, &at);
        mesh2_indices(p, v, &at, l.vertices.n, "face_indices", tri);
        int textures[3], n_tex = 0;
        /* then up to three texture indices: floats, where the next face is a vector */
        while (n_tex < 3) {
            accept(p, TK_COMMA);
            if (!starts_expression(p, peek(p)) || peek(p)->kind == TK_LT)
                break;
            Token tt = *peek(p);
            Val x = parse_value(p);
            if (x.dim != 1) { /* an expression such as F1 + A: the next face */
                next_face = x, next_at = tt, have_next = true;
                break;
            }
            if (!(x.v[0] >= 0 && x.v[0] < l.textures.n))
                perr(p, &tt, "texture index %g out of range in the mesh2 (%d texture%s)", x.v[0],
                     l.textures.n, l.textures.n == 1 ? "" : "s");
            textures[n_tex++] = (int)x.v[0];
        }
        if (n_tex == 3)
            warn_corner_textures(p, &at);
        *(int *)list_push(p, &l.tri_texture, &at) = n_tex ? textures[0] : -1;
        if (n_tex)
            l.any_texture = true;
    }
    if (have_next)
        perr(p, &next_at, "more faces than face_indices' count of %d", n_faces);
    expect_close(p, TK_RBRACE, &fo);
    bool have_normal_indices = false, have_uv_indices = false;
    for (;;) {
        Token k = *peek(p);
        if (k.kind == TK_KEYWORD && k.kw == KW_UV_INDICES) {
            next(p);
            if (have_uv_indices)
                perr(p, &k, "only one uv_indices block in a mesh2");
            have_uv_indices = true;
            parse_mesh2_indices(p, &l.tri_uvs, n_faces, l.uvs.n, "uv_indices");
            if (l.tri_uvs.n != n_faces)
                perr(p, &k, "uv_indices needs one entry per face (%d)", n_faces);
        } else if (k.kind == TK_KEYWORD && k.kw == KW_NORMAL_INDICES) {
            next(p);
            if (have_normal_indices)
                perr(p, &k, "only one normal_indices block in a mesh2");
            have_normal_indices = true;
            parse_mesh2_indices(p, &l.tri_normals, n_faces, l.normals.n, "normal_indices");
        } else {
            break;
        }
    }
    Vec3 inside = v3(0, 0, 0);
    if (accept_kw(p, KW_INSIDE_VECTOR))
        inside = parse_vector(p);
    /* POV-Ray: without index blocks, normals and uvs follow the vertices when there is one
     * of each per vertex */
    if (!have_normal_indices && l.normals.n > 0) {
        if (l.normals.n != l.vertices.n)
            perr(p, open, "normal_indices expected in the mesh2 (%d normals for %d vertices)",
                 l.normals.n, l.vertices.n);
        l.tri_normals = copy_list(p, &l.tri);
    }
    if (!have_uv_indices && l.uvs.n > 1) {
        if (l.uvs.n != l.vertices.n)
            perr(p, open, "uv_indices expected in the mesh2 (%d uv vectors for %d vertices)",
                 l.uvs.n, l.vertices.n);
        l.tri_uvs = copy_list(p, &l.tri);
    }
    l.any_uv = l.tri_uvs.n > 0;
    /* a face past the normal indices is flat, as is one whose corners' normals agree */
    if (l.tri_normals.n > 0) {
        int given = l.tri_normals.n;
        for (int i = given; i < n_faces; i++) {
            int *tn = list_push(p, &l.tri_normals, open);
            tn[0] = tn[1] = tn[2] = -1;
        }
        int *tn = l.tri_normals.items;
        const Vec3 *nv = l.normals.items;
        for (int i = 0; i < given; i++) {
            int *c = &tn[3 * i];
            if (v3_length(v3_sub(nv[c[0]], nv[c[1]])) < 1e-5 &&
                v3_length(v3_sub(nv[c[0]], nv[c[2]])) < 1e-5)
                c[0] = c[1] = c[2] = -1;
            else
                l.any_smooth = true;
        }
    }
    Mesh *m = keep_mesh(p, &l, open, "mesh2", inside);
    warn_open(p, m, open, "mesh2");
    o->shape.mesh = m;
    parse_object_mods(p, o, open, "mesh2");
}
