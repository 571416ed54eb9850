/* csg.h: constructive solid geometry as POV-Ray 3.7 defines it (its csg.cpp), over the
 * scene's object trees: which points are inside an object, which of a member's surface
 * points belong to the whole, and the leaves the renderer intersects.
 *
 * union keeps every member's surface; merge drops the parts inside other members;
 * intersection keeps the parts inside all others; difference is an intersection with all
 * members after the first inverted. inverse swaps inside and outside (and, as in POV-Ray, an
 * inverted union becomes an intersection of inverted members, an inverted intersection a
 * merge). clipped_by keeps only what lies inside all the clipping objects. */
#ifndef NR_CSG_H
#define NR_CSG_H

#include <stdbool.h>

#include "scene.h"

/* One test a member's hit point must pass: about the siblings of the branch it comes from,
 * or about an object's clipping objects. */
typedef enum ConditionKind {
    CONDITION_INSIDE_OTHERS,  /* inside every other member (intersection) */
    CONDITION_OUTSIDE_OTHERS, /* inside no other member (merge) */
    CONDITION_INSIDE_CLIP     /* inside every clipped_by object of node */
} ConditionKind;

typedef struct Condition {
    const Object *node;
    int except; /* the member the hit comes from (the others are tested) */
    ConditionKind kind;
    bool flip_first; /* whether the members count inverted: the first, */
    bool flip_rest;  /* and the rest (a difference's subtracted members) */
} Condition;

/* What csg_walk tells its visitor about each node of a tree, parents before children. */
typedef struct CsgVisit {
    const Object *object;
    int depth; /* 0 for the walk's root */
    bool flip; /* an odd number of inversions above and on it: a leaf's normals turn in */
    const Condition *conditions; /* the tests of every node above, and its own clip */
    int n_conditions;
    bool bounded; /* lo, hi: where the node's surface can be, from it and its ancestors */
    Vec3 lo, hi;
} CsgVisit;

/* Visits o and every node below (clipping objects are tests, not visited). The visitor must
 * copy the conditions it keeps. Returns false when out of memory. */
bool csg_walk(const Object *o, void (*visit)(void *ctx, const CsgVisit *v), void *ctx);

/* Whether world point p is inside o (CSG, inverse and clipped_by included). */
bool object_inside(const Object *o, Vec3 p);
/* POV-Ray's object pattern (Pattern.host): 1 where q of the pattern's space is inside the
 * object, else 0. */
double object_pattern_value(const void *object, Vec3 q);
/* Whether world point p, on a member's surface, passes the conditions. */
bool conditions_hold(const Condition *c, int n, Vec3 p);
/* A world box holding o's inside and surface; false when there is none to give (a plane, an
 * inverted object). */
bool object_bounds(const Object *o, Vec3 *lo, Vec3 *hi);
/* An axis-aligned plane's inside as a box infinite on five sides (POV-Ray bounds an
 * intersection's planes so); false for any other object. */
bool plane_half_space(const Object *o, Vec3 *lo, Vec3 *hi);

#endif
