// shim_vdb.cc: OpenVDB behind shim_vdb.h. All of nullray's OpenVDB code is here (its
// templates take seconds to compile: one translation unit). Reading walks the tree once for
// its leaf nodes and once for its tiles; every exception is caught at the C boundary.
#include "config.h"

#include "shim_vdb.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Prune.h>

namespace
{

// The directory may hold this many bricks at most (a box of 2048^3 voxels).
const double MAX_ENTRIES = 16777216.0;

void say(char *err, size_t n, const std::string &what)
{
    std::snprintf(err, n, "%s", what.c_str());
}

bool read_grid(const char *path, const char *name, ShimAlloc alloc, void *ctx, SparseGrid *g,
               char *err, size_t n)
{
    openvdb::initialize();
    openvdb::io::File file(path);
    file.open(false);
    std::string want = name ? name : "";
    std::string names;
    openvdb::GridBase::Ptr base;
    for (auto it = file.beginName(); it != file.endName(); ++it)
        names += (names.empty() ? "" : ", ") + it.gridName();
    if (!want.empty()) {
        if (!file.hasGrid(want)) {
            say(err, n,
                "it has no grid named '" + want +
                    "' (its grids: " + (names.empty() ? "none" : names) + ")");
            return false;
        }
        base = file.readGrid(want);
    } else if (file.hasGrid("density")) {
        base = file.readGrid("density");
    } else {
        for (auto it = file.beginName(); it != file.endName() && !base; ++it) {
            openvdb::GridBase::Ptr meta = file.readGridMetadata(it.gridName());
            if (meta->valueType() == "float")
                base = file.readGrid(it.gridName());
        }
        if (!base) {
            say(err, n,
                "it has no float grid (its grids: " + (names.empty() ? "none" : names) + ")");
            return false;
        }
    }
    file.close();
    openvdb::FloatGrid::Ptr grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
    if (!grid) {
        say(err, n,
            "its grid '" + base->getName() + "' holds " + base->valueType() +
                " values, not float densities");
        return false;
    }
    const openvdb::math::Transform &xf = grid->transform();
    if (!xf.isLinear()) {
        say(err, n,
            "its grid '" + grid->getName() +
                "' has a frustum (non-linear) transform, which nullray does not read");
        return false;
    }
    // OpenVDB's matrices act on row vectors: world = index * M, the translation in row 3
    openvdb::math::Mat4d m = xf.baseMap()->getAffineMap()->getMat4();
    for (int j = 0; j < 3; j++) {
        for (int i = 0; i < 3; i++)
            g->to_space.m[j][i] = m(i, j);
        g->to_space.m[j][3] = m(3, j);
    }
    if (!affine_inverse(&g->to_space, &g->to_index)) {
        say(err, n, "its grid's transform cannot be inverted");
        return false;
    }

    const openvdb::FloatTree &tree = grid->tree();
    float background = tree.background();
    if (!std::isfinite(background)) {
        say(err, n, "its grid's background is not a finite number");
        return false;
    }
    // the box of everything that is not background: leaf nodes, and tiles of other values
    openvdb::CoordBBox box;
    size_t leaves = 0;
    for (auto leaf = tree.cbeginLeaf(); leaf; ++leaf, ++leaves)
        box.expand(leaf->getNodeBoundingBox());
    auto tiles = tree.cbeginValueAll();
    tiles.setMaxDepth(tree.treeDepth() - 2); // above the leaves: tiles only
    for (; tiles; ++tiles)
        if (tiles.isTileValue() && *tiles != background)
            box.expand(tiles.getBoundingBox());
    g->constants = (float *)alloc(ctx, sizeof(float));
    if (!g->constants)
        throw std::bad_alloc();
    g->constants[0] = background;
    g->n_constants = 1;
    g->min = g->max = background;
    g->active_voxels = (size_t)tree.activeVoxelCount();
    g->name = NULL;
    if (box.empty()) { // all background: an empty directory
        g->nb[0] = g->nb[1] = g->nb[2] = 0;
        return true;
    }
    double entries = 1;
    for (int a = 0; a < 3; a++) {
        g->b0[a] = box.min()[a] >> 3;
        g->nb[a] = (box.max()[a] >> 3) - g->b0[a] + 1;
        entries *= g->nb[a];
    }
    if (entries > MAX_ENTRIES || leaves > 0x7fffffff / BRICK_VOXELS) {
        say(err, n,
            "its grid spans more than nullray's " + std::to_string((long)MAX_ENTRIES) +
                " bricks of 8^3 voxels");
        return false;
    }
    size_t ne = (size_t)entries;
    g->dir = (int32_t *)alloc(ctx, ne * sizeof(int32_t));
    g->range = (float(*)[2])alloc(ctx, ne * sizeof(float[2]));
    g->bricks = (float *)alloc(ctx, (leaves ? leaves : 1) * BRICK_VOXELS * sizeof(float));
    if (!g->dir || !g->range || !g->bricks)
        throw std::bad_alloc();
    g->bytes = ne * (sizeof(int32_t) + sizeof(float[2])) + leaves * BRICK_VOXELS * sizeof(float);
    auto entry = [&](int x, int y, int z) -> size_t {
        return ((size_t)(z - g->b0[2]) * g->nb[1] + (y - g->b0[1])) * g->nb[0] + (x - g->b0[0]);
    };
    for (size_t e = 0; e < ne; e++) {
        g->dir[e] = -1;
        g->range[e][0] = g->range[e][1] = background;
    }
    // tiles, biggest first would not matter: leaves and tiles never overlap
    std::vector<float> constants(1, background);
    std::map<float, int> constant_of;
    constant_of[background] = 0;
    tiles = tree.cbeginValueAll();
    tiles.setMaxDepth(tree.treeDepth() - 2);
    for (; tiles; ++tiles) {
        if (!tiles.isTileValue() || *tiles == background)
            continue;
        float v = *tiles;
        if (!std::isfinite(v)) {
            say(err, n, "its grid has a tile whose value is not a finite number");
            return false;
        }
        auto found = constant_of.find(v);
        int c = found != constant_of.end() ? found->second : (int)constants.size();
        if (found == constant_of.end()) {
            constant_of[v] = c;
            constants.push_back(v);
        }
        openvdb::CoordBBox tb = tiles.getBoundingBox();
        for (int z = tb.min()[2] >> 3; z <= tb.max()[2] >> 3; z++)
            for (int y = tb.min()[1] >> 3; y <= tb.max()[1] >> 3; y++)
                for (int x = tb.min()[0] >> 3; x <= tb.max()[0] >> 3; x++) {
                    size_t e = entry(x, y, z);
                    g->dir[e] = -1 - c;
                    g->range[e][0] = g->range[e][1] = v;
                }
        g->min = std::fmin(g->min, v);
        g->max = std::fmax(g->max, v);
    }
    float *more = (float *)alloc(ctx, constants.size() * sizeof(float));
    if (!more)
        throw std::bad_alloc();
    std::memcpy(more, constants.data(), constants.size() * sizeof(float));
    g->constants = more;
    g->n_constants = (int)constants.size();
    // leaf nodes: their 512 values as they are stored (z fastest), their own min and max
    int b = 0;
    for (auto leaf = tree.cbeginLeaf(); leaf; ++leaf, ++b) {
        float *dst = g->bricks + (size_t)b * BRICK_VOXELS;
        float lo = INFINITY, hi = -INFINITY;
        for (openvdb::Index i = 0; i < (openvdb::Index)BRICK_VOXELS; i++) {
            float v = leaf->getValue(i);
            if (!std::isfinite(v)) {
                openvdb::Coord c = leaf->offsetToGlobalCoord(i);
                say(err, n,
                    "its voxel <" + std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " +
                        std::to_string(c.z()) + "> is not a finite number");
                return false;
            }
            dst[i] = v;
            lo = std::fmin(lo, v);
            hi = std::fmax(hi, v);
        }
        openvdb::Coord o = leaf->origin();
        size_t e = entry(o.x() >> 3, o.y() >> 3, o.z() >> 3);
        g->dir[e] = b;
        g->range[e][0] = lo;
        g->range[e][1] = hi;
        g->min = std::fmin(g->min, lo);
        g->max = std::fmax(g->max, hi);
    }
    g->n_bricks = b;
    return true;
}

} // namespace

extern "C" bool shim_vdb_read(const char *path, const char *name, ShimAlloc alloc, void *alloc_ctx,
                              SparseGrid *g, char *err, size_t err_size)
{
    std::memset(g, 0, sizeof *g);
    try {
        if (access(path, R_OK) != 0) {
            say(err, err_size, "cannot open it");
            return false;
        }
        return read_grid(path, name, alloc, alloc_ctx, g, err, err_size);
    } catch (const std::bad_alloc &) {
        say(err, err_size, "out of memory reading it");
    } catch (const std::exception &e) {
        say(err, err_size, std::string("OpenVDB cannot read it: ") + e.what());
    } catch (...) {
        say(err, err_size, "OpenVDB cannot read it");
    }
    return false;
}

extern "C" bool shim_vdb_write(const char *path, const float *values, int nx, int ny, int nz,
                               const double origin[3], double voxel, char *err, size_t err_size)
{
    std::string tmp = std::string(path) + ".partial";
    try {
        openvdb::initialize();
        openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(0.0f);
        openvdb::math::Transform::Ptr xf = openvdb::math::Transform::createLinearTransform(voxel);
        xf->postTranslate(openvdb::Vec3d(origin[0], origin[1], origin[2]));
        grid->setTransform(xf);
        grid->setName("density");
        grid->setGridClass(openvdb::GRID_FOG_VOLUME);
        auto acc = grid->getAccessor();
        for (int k = 0; k < nz; k++)
            for (int j = 0; j < ny; j++)
                for (int i = 0; i < nx; i++) {
                    float v = values[((size_t)k * ny + j) * nx + i];
                    if (v != 0)
                        acc.setValue(openvdb::Coord(i, j, k), v);
                }
        openvdb::tools::prune(grid->tree());
        openvdb::io::File file(tmp);
        file.write({grid});
        file.close();
        if (std::rename(tmp.c_str(), path) != 0) {
            std::remove(tmp.c_str());
            say(err, err_size, "cannot move the written file into place");
            return false;
        }
        return true;
    } catch (const std::bad_alloc &) {
        say(err, err_size, "out of memory writing it");
    } catch (const std::exception &e) {
        say(err, err_size, std::string("OpenVDB cannot write it: ") + e.what());
    } catch (...) {
        say(err, err_size, "OpenVDB cannot write it");
    }
    std::remove(tmp.c_str());
    return false;
}
