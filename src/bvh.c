/* bvh.c: building and walking the bounding volume hierarchy (see bvh.h). The build is binned
 * SAH (Wald 2007): 16 centroid bins per node, the cheapest split by surface area times item
 * count, a leaf when no split beats intersecting every item. Never traces a shape itself. */
#include "config.h"

#include "bvh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum {
    BINS = 16,
    MAX_LEAF = 4,   /* a leaf this small is always kept: splitting it saves nothing */
    MAX_DEPTH = 60, /* deeper than this only with degenerate input: make a leaf */
    STACK = 64      /* traversal stack; MAX_DEPTH + 1 entries at most are pending */
};

/* The cost of a node walk against one item test: SAH's constant. */
#define TRAVERSAL_COST 0.5

typedef struct Build {
    const Vec3 *lo, *hi;
    Vec3 *centroid;
    int *order; /* indices into lo/hi, permuted as the tree splits them */
    BvhNode *nodes;
    int n_nodes;
} Build;

static Vec3 vmin(Vec3 a, Vec3 b)
{
    return v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
}

static Vec3 vmax(Vec3 a, Vec3 b)
{
    return v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
}

static double axis_of(Vec3 v, int axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

static double half_area(Vec3 lo, Vec3 hi)
{
    Vec3 e = v3_sub(hi, lo);
    if (!(e.x >= 0 && e.y >= 0 && e.z >= 0))
        return 0;
    return e.x * e.y + e.y * e.z + e.z * e.x;
}

typedef struct Bin {
    Vec3 lo, hi;
    int n;
} Bin;

static Bin empty_bin(void)
{
    return (Bin){v3(INFINITY, INFINITY, INFINITY), v3(-INFINITY, -INFINITY, -INFINITY), 0};
}

/* Splits order[first, first + n) by the cheapest binned SAH plane; returns the size of the
 * left part, or 0 when a leaf is cheaper. */
static int sah_split(Build *b, int first, int n, double node_area)
{
    Vec3 clo = v3(INFINITY, INFINITY, INFINITY), chi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int i = first; i < first + n; i++) {
        clo = vmin(clo, b->centroid[b->order[i]]);
        chi = vmax(chi, b->centroid[b->order[i]]);
    }
    double best_cost = n; /* a leaf: every item tested */
    int best_axis = -1, best_bin = 0;
    for (int axis = 0; axis < 3; axis++) {
        double c0 = axis_of(clo, axis), extent = axis_of(chi, axis) - c0;
        if (!(extent > 0))
            continue;
        Bin bins[BINS];
        for (int k = 0; k < BINS; k++)
            bins[k] = empty_bin();
        for (int i = first; i < first + n; i++) {
            int item = b->order[i];
            int k = (int)((axis_of(b->centroid[item], axis) - c0) / extent * BINS);
            k = k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
            bins[k].lo = vmin(bins[k].lo, b->lo[item]);
            bins[k].hi = vmax(bins[k].hi, b->hi[item]);
            bins[k].n++;
        }
        /* the right side's area and count for each plane, then sweep from the left */
        double right_area[BINS];
        int right_n[BINS];
        Bin acc = empty_bin();
        for (int k = BINS - 1; k > 0; k--) {
            acc.lo = vmin(acc.lo, bins[k].lo);
            acc.hi = vmax(acc.hi, bins[k].hi);
            acc.n += bins[k].n;
            right_area[k] = half_area(acc.lo, acc.hi);
            right_n[k] = acc.n;
        }
        acc = empty_bin();
        for (int k = 1; k < BINS; k++) {
            acc.lo = vmin(acc.lo, bins[k - 1].lo);
            acc.hi = vmax(acc.hi, bins[k - 1].hi);
            acc.n += bins[k - 1].n;
            if (acc.n == 0 || right_n[k] == 0)
                continue;
            double cost =
                TRAVERSAL_COST +
                (half_area(acc.lo, acc.hi) * acc.n + right_area[k] * right_n[k]) / node_area;
            if (cost < best_cost)
                best_cost = cost, best_axis = axis, best_bin = k;
        }
    }
    if (best_axis < 0) {
        if (n <= MAX_LEAF)
            return 0;
        /* every centroid in one place (or no plane helps) yet too many items: halve */
        return n / 2;
    }
    double c0 = axis_of(clo, best_axis), extent = axis_of(chi, best_axis) - c0;
    int i = first, j = first + n - 1;
    while (i <= j) {
        int item = b->order[i];
        int k = (int)((axis_of(b->centroid[item], best_axis) - c0) / extent * BINS);
        k = k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
        if (k < best_bin) {
            i++;
        } else {
            b->order[i] = b->order[j];
            b->order[j--] = item;
        }
    }
    int left = i - first;
    return left > 0 && left < n ? left : n / 2;
}

static int build_node(Build *b, int first, int n, int depth)
{
    int index = b->n_nodes++;
    BvhNode *node = &b->nodes[index];
    node->lo = v3(INFINITY, INFINITY, INFINITY);
    node->hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int i = first; i < first + n; i++) {
        node->lo = vmin(node->lo, b->lo[b->order[i]]);
        node->hi = vmax(node->hi, b->hi[b->order[i]]);
    }
    double area = half_area(node->lo, node->hi);
    int left = n > 1 && depth < MAX_DEPTH && area > 0 ? sah_split(b, first, n, area) : 0;
    if (left == 0) {
        node->index = first;
        node->count = n;
        return index;
    }
    node->count = 0;
    build_node(b, first, left, depth + 1);
    int right = build_node(b, first + left, n - left, depth + 1);
    b->nodes[index].index = right; /* nodes may have moved: index again */
    return index;
}

bool bvh_build(Bvh *bvh, const Vec3 *lo, const Vec3 *hi, const int *ids, int n)
{
    memset(bvh, 0, sizeof *bvh);
    if (n <= 0)
        return true;
    Build b = {lo,
               hi,
               malloc((size_t)n * sizeof(Vec3)),
               malloc((size_t)n * sizeof(int)),
               malloc((size_t)(2 * n) * sizeof(BvhNode)),
               0};
    bvh->items = malloc((size_t)n * sizeof(int));
    if (!b.centroid || !b.order || !b.nodes || !bvh->items) {
        free(b.centroid), free(b.order), free(b.nodes), free(bvh->items);
        bvh->items = NULL;
        return false;
    }
    for (int i = 0; i < n; i++) {
        b.order[i] = i;
        b.centroid[i] = v3_scale(v3_add(lo[i], hi[i]), 0.5);
    }
    build_node(&b, 0, n, 0);
    for (int i = 0; i < n; i++)
        bvh->items[i] = ids ? ids[b.order[i]] : b.order[i];
    bvh->n_items = n;
    bvh->nodes = b.nodes;
    bvh->n_nodes = b.n_nodes;
    free(b.centroid);
    free(b.order);
    return true;
}

void bvh_free(Bvh *b)
{
    free(b->nodes);
    free(b->items);
    memset(b, 0, sizeof *b);
}

/* One axis of the slab test, narrowing [t0, t1]; false when the ray misses the slab. An axis
 * the ray runs parallel to (an infinite inverse) is tested by the origin alone: the product
 * 0 * inf would be NaN exactly when the origin lies on the box's face. Comparisons, not
 * fmin/fmax (library calls here): a NaN distance leaves the interval as it was, as they do. */
static inline bool slab(double lo, double hi, double o, double inv, double *t0, double *t1)
{
    if (isinf(inv))
        return o >= lo && o <= hi;
    double a = (lo - o) * inv, c = (hi - o) * inv;
    double near = a < c ? a : c, far = a < c ? c : a;
    *t0 = near > *t0 ? near : *t0;
    *t1 = far < *t1 ? far : *t1;
    return true;
}

/* The slab test: the entry distance into the box within (t_min, t_max), or INFINITY. */
static double box_entry(const BvhNode *n, Vec3 o, Vec3 inv, double t_min, double t_max)
{
    double t0 = t_min, t1 = t_max;
    if (!slab(n->lo.x, n->hi.x, o.x, inv.x, &t0, &t1) ||
        !slab(n->lo.y, n->hi.y, o.y, inv.y, &t0, &t1) ||
        !slab(n->lo.z, n->hi.z, o.z, inv.z, &t0, &t1))
        return INFINITY;
    return t0 <= t1 ? t0 : INFINITY;
}

void bvh_trace(const Bvh *b, Vec3 o, Vec3 d, double t_min, double t_max, BvhRayFn fn, void *ctx)
{
    if (b->n_nodes == 0)
        return;
    Vec3 inv = v3(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
    int stack[STACK], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode *n = &b->nodes[stack[--top]];
        if (box_entry(n, o, inv, t_min, t_max) == INFINITY)
            continue;
        if (n->count > 0) {
            for (int i = 0; i < n->count; i++)
                t_max = fn(ctx, b->items[n->index + i], t_max);
            continue;
        }
        int first = (int)(n - b->nodes) + 1, second = n->index;
        double t_first = box_entry(&b->nodes[first], o, inv, t_min, t_max);
        double t_second = box_entry(&b->nodes[second], o, inv, t_min, t_max);
        if (top + 2 > STACK) /* cannot happen below MAX_DEPTH; never overflow */
            continue;
        /* the farther child is pushed first so the nearer is walked first */
        if (t_first <= t_second) {
            if (t_second != INFINITY)
                stack[top++] = second;
            if (t_first != INFINITY)
                stack[top++] = first;
        } else {
            if (t_first != INFINITY)
                stack[top++] = first;
            stack[top++] = second;
        }
    }
}

static bool holds(const BvhNode *n, Vec3 p)
{
    return p.x >= n->lo.x && p.x <= n->hi.x && p.y >= n->lo.y && p.y <= n->hi.y && p.z >= n->lo.z &&
           p.z <= n->hi.z;
}

bool bvh_point(const Bvh *b, Vec3 p, BvhPointFn fn, void *ctx)
{
    if (b->n_nodes == 0)
        return false;
    int stack[STACK], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode *n = &b->nodes[stack[--top]];
        if (!holds(n, p))
            continue;
        if (n->count > 0) {
            for (int i = 0; i < n->count; i++)
                if (fn(ctx, b->items[n->index + i]))
                    return true;
            continue;
        }
        if (top + 2 > STACK)
            continue;
        stack[top++] = n->index;
        stack[top++] = (int)(n - b->nodes) + 1;
    }
    return false;
}
