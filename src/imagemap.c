/* imagemap.c: image_map lookups (see imagemap.h). The picture's u runs along its columns,
 * v up its rows from the bottom, both in texels; a repeated picture wraps, a `once` one
 * clamps its interpolation to its edge texels. */
#include "config.h"

#include "imagemap.h"

#include <math.h>

static const double IMAGE_EPSILON = 1e-10; /* POV-Ray's nudge off texel boundaries */

static double wrap(double x, double n)
{
    double w = x - floor(x / n) * n;
    return w >= 0 && w < n ? w : 0; /* NaN and the rounding at n itself */
}

/* The angle about y from +x toward +z, in [0, 1) turns (POV-Ray's theta). */
static double turns_about_y(double x, double z)
{
    double len = sqrt(x * x + z * z);
    double theta = z == 0 ? (x > 0 ? 0 : M_PI) : acos(fmax(-1.0, fmin(1.0, x / len)));
    if (z < 0)
        theta = 2 * M_PI - theta;
    return theta / (2 * M_PI);
}

/* u, v in texels for point p; false where the picture does not reach (POV-Ray's map_pos). */
static bool map_position(const ImageMap *im, Vec3 p, double *u, double *v)
{
    double w = im->width, h = im->height;
    switch (im->map_type) {
    case 1: { /* spherical */
        double len = v3_length(p);
        if (len == 0)
            return false;
        Vec3 d = v3_scale(p, 1 / len);
        *v = (0.5 + asin(fmax(-1.0, fmin(1.0, d.y))) / M_PI) * h;
        *u = (d.x == 0 && d.z == 0 ? 0 : turns_about_y(d.x, d.z)) * w;
    } break;
    case 2: { /* cylindrical: v along y, unit height */
        if (im->once && (p.y < 0 || p.y > 1))
            return false;
        *v = fmod(p.y * h, h);
        double len = v3_length(p);
        if (len == 0 || (p.x == 0 && p.z == 0))
            return false;
        *u = turns_about_y(p.x / len, p.z / len) * w;
    } break;
    case 5: { /* torus of major radius 1 */
        double len = sqrt(p.x * p.x + p.z * p.z);
        if (len == 0)
            return false;
        double theta = -turns_about_y(p.x, p.z);
        double x = len - 1, r = sqrt(x * x + p.y * p.y);
        double phi = r > 0 ? acos(fmax(-1.0, fmin(1.0, -x / r))) : 0;
        if (p.y > 0)
            phi = 2 * M_PI - phi;
        *u = -theta * w;
        *v = phi / (2 * M_PI) * h;
    } break;
    default: /* planar: x along the columns, y up the rows */
        if (im->once && (p.x < 0 || p.x > 1 || p.y < 0 || p.y > 1))
            return false;
        *u = fmod(p.x * w, w);
        *v = fmod(p.y * h, h);
        break;
    }
    *u += IMAGE_EPSILON;
    *v += IMAGE_EPSILON;
    if (im->once && (*u >= w || *v >= h || *u < 0 || *v < 0))
        return false;
    *u = wrap(*u, w);
    *v = wrap(-*v, h); /* rows count from the top */
    return true;
}

/* One texel: clamped to the edge for a `once` picture, wrapped otherwise. */
static Colour texel(const ImageMap *im, double x, double y)
{
    int ix, iy;
    if (im->once) {
        ix = x < 0 ? 0 : x >= im->width ? im->width - 1 : (int)x;
        iy = y < 0 ? 0 : y >= im->height ? im->height - 1 : (int)y;
    } else {
        ix = (int)wrap(x, im->width);
        iy = (int)wrap(y, im->height);
    }
    const float *t = im->texels + 5 * ((size_t)iy * (size_t)im->width + (size_t)ix);
    return (Colour){t[0], t[1], t[2], t[3], t[4]};
}

static void add_scaled(Colour *sum, Colour c, double k)
{
    sum->r += k * c.r, sum->g += k * c.g, sum->b += k * c.b;
    sum->filter += k * c.filter, sum->transmit += k * c.transmit;
}

/* POV-Ray's cubic weights of the four texels about x (Catmull-Rom). */
static void cubic(double f[4], double x)
{
    double p = x - (int)x, q = 1 - p;
    f[0] = -0.5 * p * q * q;
    f[1] = 0.5 * q * (q * (3 * p + 1) + 1);
    f[2] = 0.5 * p * (p * (3 * q + 1) + 1);
    f[3] = -0.5 * q * p * p;
}

/* The picture at texel coordinates (u, v), interpolated as it asks. */
static Colour texel_lookup(const ImageMap *im, double u, double v)
{
    if (im->interpolate == 0)
        return texel(im, u, v);
    u += 0.5, v += 0.5; /* texel centres */
    int iu = (int)u, iv = (int)v;
    Colour c = {0, 0, 0, 0, 0};
    if (im->interpolate == 3) {
        double fu[4], fv[4];
        cubic(fu, u);
        cubic(fv, v);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                add_scaled(&c, texel(im, iu + i - 2, iv + j - 2), fu[i] * fv[j]);
        return c;
    }
    double a = u - iu, b = v - iv; /* bilinear */
    add_scaled(&c, texel(im, iu, iv), a * b);
    add_scaled(&c, texel(im, iu - 1, iv), (1 - a) * b);
    add_scaled(&c, texel(im, iu, iv - 1), a * (1 - b));
    add_scaled(&c, texel(im, iu - 1, iv - 1), (1 - a) * (1 - b));
    return c;
}

Colour image_map_colour(const ImageMap *im, Vec3 p)
{
    double u, v;
    if (im->width < 1 || im->height < 1 || !map_position(im, p, &u, &v))
        return (Colour){1, 1, 1, 0, 1};
    return texel_lookup(im, u, v);
}

static double grey(Colour c)
{
    return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; /* POV-Ray's GREY_SCALE */
}

Vec3 image_bump_normal(const ImageMap *im, double amount, Vec3 p, Vec3 n)
{
    double u, v;
    if (im->width < 1 || im->height < 1 || !map_position(im, p, &u, &v))
        return n;
    double w = im->width, h = im->height;
    double g1 = grey(texel_lookup(im, u, v));
    double u2 = u - 1 < 0 ? u - 1 + w : u - 1, v2 = v + 1 >= h ? v + 1 - h : v + 1;
    double g2 = grey(texel_lookup(im, u2, v2));
    double u3 = u2 + 2 >= w ? u2 + 2 - w : u2 + 2;
    double g3 = grey(texel_lookup(im, u3, v2));
    /* the triangle (0, a g1, 0), (-1, a g2, 1), (1, a g3, 1) */
    Vec3 xp = v3(1, amount * (g1 - g2), -1), yp = v3(2, amount * (g3 - g2), 0);
    Vec3 bump = v3_normalize(v3_cross(yp, xp));
    /* into n's frame: n up, the horizontal n x y across (POV-Ray's choice) */
    Vec3 up = n, across = v3_cross(n, v3(0, 1, 0));
    double len = v3_length(across);
    if (len < 1e-10) {
        up = fabs(n.y - 1) < 1e-10 ? v3(0, 1, 0) : v3(0, -1, 0);
        across = v3(1, 0, 0);
        len = 1;
    }
    across = v3_scale(across, 1 / len);
    Vec3 depth = v3_normalize(v3_cross(across, up));
    return v3_add(v3_add(v3_scale(across, bump.x), v3_scale(up, bump.y)), v3_scale(depth, -bump.z));
}
