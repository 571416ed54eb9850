// shim_mesh.cc: OpenMesh behind shim_mesh.h. OpenMesh reads every format and fans polygons
// into triangles; this file checks what OpenMesh trusts (header counts against the file's
// size, the coordinates it returns) and catches every exception at the C boundary.
#include "config.h"

#include "shim_mesh.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>

// MeshIO before the kernel headers (build-facts: OpenMesh registers its readers so)
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

namespace
{

struct Traits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
typedef OpenMesh::TriMesh_ArrayKernelT<Traits> TriMesh;

void say(char *err, size_t n, const char *what)
{
    std::snprintf(err, n, "%s", what);
}

std::string lower_extension(const char *path)
{
    const char *dot = std::strrchr(path, '.');
    const char *slash = std::strrchr(path, '/');
    if (!dot || (slash && dot < slash))
        return "";
    std::string e(dot + 1);
    for (char &c : e)
        c = (char)std::tolower((unsigned char)c);
    return e;
}

// The first bytes of the file, where every format keeps its counts.
std::string head_of(const char *path, size_t n)
{
    std::string s;
    FILE *f = std::fopen(path, "rb");
    if (!f)
        return s;
    s.resize(n);
    s.resize(std::fread(&s[0], 1, n, f));
    std::fclose(f);
    return s;
}

// Whether the counts fit: every vertex and face takes at least this many bytes in any
// encoding of the format (OFF: "0 0 0\n" and "3 0 1 2\n"; PLY: three one-byte properties and
// a one-byte count with three one-byte indices).
bool counts_fit(double vertices, double faces, double v_bytes, double f_bytes, double size)
{
    return vertices >= 0 && faces >= 0 && vertices * v_bytes + faces * f_bytes <= size;
}

// OFF: "[ST][C][N][4][n]OFF", comments, then "vertices faces edges" (the first three numbers).
bool off_ok(const std::string &h, double size, char *err, size_t n)
{
    size_t i = h.find("OFF");
    if (i == std::string::npos) {
        say(err, n, "not an OFF file (no OFF header)");
        return false;
    }
    i += 3;
    double counts[2];
    int got = 0;
    while (got < 2 && i < h.size()) {
        if (h[i] == '#') {
            while (i < h.size() && h[i] != '\n')
                i++;
            continue;
        }
        if (std::isspace((unsigned char)h[i])) {
            i++;
            continue;
        }
        char *end;
        counts[got++] = std::strtod(h.c_str() + i, &end);
        if (end == h.c_str() + i) {
            say(err, n, "its OFF header has no vertex and face counts");
            return false;
        }
        i = (size_t)(end - h.c_str());
    }
    if (got < 2 || !counts_fit(counts[0], counts[1], 6, 8, size)) {
        say(err, n, "its OFF header claims more vertices and faces than the file holds");
        return false;
    }
    return true;
}

// PLY: "element vertex N" and "element face M" lines before "end_header".
bool ply_ok(const std::string &h, double size, char *err, size_t n)
{
    size_t end = h.find("end_header");
    if (h.compare(0, 3, "ply") != 0 || end == std::string::npos) {
        say(err, n, "not a PLY file (no ply ... end_header header)");
        return false;
    }
    double vertices = 0, faces = 0;
    for (const char *what : {"element vertex", "element face"}) {
        size_t i = h.find(what);
        if (i != std::string::npos && i < end)
            (what[8] == 'v' ? vertices : faces) = std::strtod(h.c_str() + i + std::strlen(what), 0);
    }
    if (!counts_fit(vertices, faces, 3, 4, size)) {
        say(err, n, "its PLY header claims more vertices and faces than the file holds");
        return false;
    }
    return true;
}

// STL: ASCII starts "solid" and has no counts; binary keeps a triangle count at byte 80,
// each triangle 50 bytes after the 84-byte header.
bool stl_ok(const std::string &h, double size, char *err, size_t n)
{
    if (h.compare(0, 5, "solid") == 0 && h.find("facet") != std::string::npos)
        return true;
    if (h.size() < 84) {
        say(err, n, "too short for a binary STL file");
        return false;
    }
    const unsigned char *b = (const unsigned char *)h.data() + 80;
    double count = b[0] + 256.0 * b[1] + 65536.0 * b[2] + 16777216.0 * b[3];
    if (84 + 50 * count > size) {
        say(err, n, "its binary STL header claims more triangles than the file holds");
        return false;
    }
    return true;
}

// OBJ has no counts, and OpenMesh drops a face whose index is out of range, or a vertex that
// is not a number, without a word: read the v and f lines first and say which line is wrong.
bool obj_ok(const char *path, char *err, size_t n)
{
    FILE *f = std::fopen(path, "r");
    if (!f) {
        say(err, n, "cannot open it");
        return false;
    }
    char line[4096];
    long vertices = 0, number = 0;
    bool ok = true;
    while (ok && std::fgets(line, sizeof line, f)) {
        number++;
        const char *c = line;
        while (*c == ' ' || *c == '\t')
            c++;
        if (c[0] == 'v' && (c[1] == ' ' || c[1] == '\t')) {
            char *end;
            const char *q = c + 1;
            for (int k = 0; k < 3 && ok; k++) {
                double x = std::strtod(q, &end);
                if (end == q || !std::isfinite(x)) {
                    std::snprintf(err, n, "the vertex on line %ld is not a finite point", number);
                    ok = false;
                }
                q = end;
            }
            vertices++;
        } else if (c[0] == 'f' && (c[1] == ' ' || c[1] == '\t')) {
            const char *q = c + 1;
            for (;;) {
                while (*q == ' ' || *q == '\t')
                    q++;
                if (!*q || *q == '\n' || *q == '\r' || *q == '#')
                    break;
                char *end;
                long i = std::strtol(q, &end, 10);
                if (end == q || i == 0 || i > vertices || -i > vertices) {
                    std::snprintf(err, n,
                                  "the face on line %ld names a vertex that is not there (%ld "
                                  "of %ld so far)",
                                  number, i, vertices);
                    ok = false;
                    break;
                }
                q = end;
                while (*q && *q != ' ' && *q != '\t' && *q != '\n' && *q != '\r')
                    q++; // the /texture/normal indices
            }
        }
    }
    std::fclose(f);
    return ok;
}

bool read_checked(const char *path, ShimMesh *m, char *err, size_t n)
{
    std::string ext = lower_extension(path);
    if (ext != "obj" && ext != "ply" && ext != "off" && ext != "stl") {
        say(err, n, "unknown mesh format (nullray reads .obj, .ply, .off and .stl)");
        return false;
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) {
        say(err, n, "cannot open it");
        return false;
    }
    if (st.st_size == 0) { // OpenMesh would read uninitialised counts (build-facts)
        say(err, n, "the file is empty");
        return false;
    }
    std::string h = head_of(path, 4096);
    double size = (double)st.st_size;
    if ((ext == "off" && !off_ok(h, size, err, n)) || (ext == "ply" && !ply_ok(h, size, err, n)) ||
        (ext == "stl" && !stl_ok(h, size, err, n)) || (ext == "obj" && !obj_ok(path, err, n)))
        return false;

    TriMesh mesh;
    mesh.request_vertex_normals();
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
    if (!OpenMesh::IO::read_mesh(mesh, path, opt)) {
        say(err, n, "OpenMesh could not read it (malformed or truncated)");
        return false;
    }
    if (mesh.n_faces() == 0) {
        say(err, n, "it holds no faces");
        return false;
    }
    if (mesh.n_vertices() > 0x7fffffff / 3 || mesh.n_faces() > 0x7fffffff / 3) {
        say(err, n, "too many vertices or faces");
        return false;
    }
    bool normals = opt.check(OpenMesh::IO::Options::VertexNormal);
    m->n_vertices = (int)mesh.n_vertices();
    m->n_triangles = (int)mesh.n_faces();
    m->vertices = (double *)std::malloc((size_t)m->n_vertices * 3 * sizeof(double));
    m->normals = normals ? (double *)std::malloc((size_t)m->n_vertices * 3 * sizeof(double)) : 0;
    m->triangles = (int *)std::malloc((size_t)m->n_triangles * 3 * sizeof(int));
    if (!m->vertices || !m->triangles || (normals && !m->normals))
        throw std::bad_alloc();
    for (auto v : mesh.vertices()) {
        const auto &p = mesh.point(v);
        for (int k = 0; k < 3; k++) {
            if (!std::isfinite(p[k])) {
                std::snprintf(err, n, "vertex %d is not a finite point", v.idx() + 1);
                return false;
            }
            m->vertices[3 * v.idx() + k] = p[k];
            if (normals)
                m->normals[3 * v.idx() + k] = mesh.normal(v)[k];
        }
    }
    for (auto f : mesh.faces()) {
        int k = 0;
        for (auto v : mesh.fv_range(f)) {
            if (k == 3 || v.idx() < 0 || v.idx() >= m->n_vertices) {
                say(err, n, "a face that is not a triangle of its vertices");
                return false;
            }
            m->triangles[3 * f.idx() + k++] = v.idx();
        }
        if (k != 3) {
            say(err, n, "a face that is not a triangle of its vertices");
            return false;
        }
    }
    return true;
}

} // namespace

extern "C" bool shim_mesh_read(const char *path, ShimMesh *m, char *err, size_t err_size)
{
    std::memset(m, 0, sizeof *m);
    bool ok = false;
    try {
        // OpenMesh's own messages would repeat ours on stderr, without a position
        omerr().disable();
        omlog().disable();
        omout().disable();
        ok = read_checked(path, m, err, err_size);
    } catch (const std::bad_alloc &) {
        say(err, err_size, "out of memory reading it");
    } catch (const std::exception &e) {
        std::snprintf(err, err_size, "OpenMesh failed reading it: %s", e.what());
    } catch (...) {
        say(err, err_size, "OpenMesh failed reading it");
    }
    if (!ok)
        shim_mesh_free(m);
    return ok;
}

extern "C" void shim_mesh_free(ShimMesh *m)
{
    std::free(m->vertices);
    std::free(m->normals);
    std::free(m->triangles);
    std::memset(m, 0, sizeof *m);
}
