/* vecmath.h: small vector, colour and affine-transform helpers shared by every layer.
 * Header-only and pure: no state, no allocation. */
#ifndef NR_VECMATH_H
#define NR_VECMATH_H

#include <math.h>

typedef struct Vec3 {
    double x, y, z;
} Vec3;

typedef struct Rgb {
    double r, g, b;
} Rgb;

/* Column-vector affine map: p' = M[:, 0..2] p + M[:, 3]. */
typedef struct Affine {
    double m[3][4];
} Affine;

/* fmax and fmin as comparisons: at -O2 the library's are calls (their NaN rules stop the
 * compiler from using one instruction), which the grid walk and the density lookups make per
 * cell. Same results: a NaN argument gives the other one. */
static inline double num_max(double a, double b)
{
    return a > b || isnan(b) ? a : b;
}
static inline double num_min(double a, double b)
{
    return a < b || isnan(b) ? a : b;
}

static inline Vec3 v3(double x, double y, double z)
{
    return (Vec3){x, y, z};
}
static inline Vec3 v3_add(Vec3 a, Vec3 b)
{
    return v3(a.x + b.x, a.y + b.y, a.z + b.z);
}
static inline Vec3 v3_sub(Vec3 a, Vec3 b)
{
    return v3(a.x - b.x, a.y - b.y, a.z - b.z);
}
static inline Vec3 v3_scale(Vec3 a, double s)
{
    return v3(a.x * s, a.y * s, a.z * s);
}
static inline double v3_dot(Vec3 a, Vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
static inline Vec3 v3_cross(Vec3 a, Vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double v3_length(Vec3 a)
{
    return sqrt(v3_dot(a, a));
}
static inline Vec3 v3_normalize(Vec3 a)
{
    double l = v3_length(a);
    return l > 0 ? v3_scale(a, 1.0 / l) : a;
}

/* Two unit vectors that make an orthonormal frame with unit vector n. */
static inline void v3_basis(Vec3 n, Vec3 *a, Vec3 *b)
{
    Vec3 t = fabs(n.x) > 0.5 ? v3(0, 1, 0) : v3(1, 0, 0);
    *a = v3_normalize(v3_cross(n, t));
    *b = v3_cross(n, *a);
}

static inline Affine affine_identity(void)
{
    return (Affine){{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
}

/* a ∘ b: first b, then a. */
static inline Affine affine_mul(const Affine *a, const Affine *b)
{
    Affine r;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 4; j++) {
            double s = j == 3 ? a->m[i][3] : 0.0;
            for (int k = 0; k < 3; k++)
                s += a->m[i][k] * b->m[k][j];
            r.m[i][j] = s;
        }
    }
    return r;
}

static inline Vec3 affine_point(const Affine *a, Vec3 p)
{
    return v3(a->m[0][0] * p.x + a->m[0][1] * p.y + a->m[0][2] * p.z + a->m[0][3],
              a->m[1][0] * p.x + a->m[1][1] * p.y + a->m[1][2] * p.z + a->m[1][3],
              a->m[2][0] * p.x + a->m[2][1] * p.y + a->m[2][2] * p.z + a->m[2][3]);
}

static inline Vec3 affine_vector(const Affine *a, Vec3 p)
{
    return v3(a->m[0][0] * p.x + a->m[0][1] * p.y + a->m[0][2] * p.z,
              a->m[1][0] * p.x + a->m[1][1] * p.y + a->m[1][2] * p.z,
              a->m[2][0] * p.x + a->m[2][1] * p.y + a->m[2][2] * p.z);
}

/* Inverse of an affine map; returns 0 (and leaves *out alone) when it is singular. */
static inline int affine_inverse(const Affine *a, Affine *out)
{
    const double(*m)[4] = a->m;
    double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    if (!(fabs(det) > 1e-300) || !isfinite(det))
        return 0;
    double id = 1.0 / det;
    Affine r;
    r.m[0][0] = c00 * id;
    r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * id;
    r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * id;
    r.m[1][0] = c01 * id;
    r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * id;
    r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * id;
    r.m[2][0] = c02 * id;
    r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * id;
    r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * id;
    for (int i = 0; i < 3; i++)
        r.m[i][3] = -(r.m[i][0] * m[0][3] + r.m[i][1] * m[1][3] + r.m[i][2] * m[2][3]);
    *out = r;
    return 1;
}

#endif
