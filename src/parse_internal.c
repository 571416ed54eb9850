/* parse_internal.c: POV-Ray's internal functions, the `function { internal(N) }` entries that
 * functions.inc declares (f_sphere, f_torus, f_rounded_box, ...), as bodies in nullray's own
 * function language. Each body is compiled like a scene's function, so it is inlined, folded
 * and bounded by interval arithmetic like any other (majorant grids stay conservative).
 *
 * Parameters: x, y, z, then P0, P1, ... as POV-Ray numbers them (povray-language-facts §7).
 * c(v) there, POV-Ray's clamp to +-10 of the algebraic surfaces, is written out as
 * min(10, max(v, -10)). A NULL body is an internal function nullray lacks: declaring it is
 * fine, calling it is an error at the call. tests/language/internal.pov checks every body
 * here against the values POV-Ray prints. Never renders; never allocates image memory. */
#include "config.h"

#include <stddef.h>

#include "parse_int.h"

#define C(v) "min(10, max(" v ", -10))"
#define R2 "(x*x + y*y + z*z)"
#define E1 "exp(-P1*(P0*x*x + P0*y*y + z*z))"
#define E2 "exp(-P1*(P0*x*x + y*y + P0*z*z))"
#define E3 "exp(-P1*(x*x + P0*y*y + P0*z*z))"
#define CUSHION                                                                                    \
    C("P0*(z*z*x*x - z*z*z*z - 2*z*x*x + 2*z*z*z + x*x - z*z - (x*x - z)*(x*x - z)"                \
      " - y*y*y*y - 2*x*x*y*y - y*y*z*z + 2*y*y*z + y*y)")

static const InternalFunction internals[] = {
    {"f_algbr_cyl1", 5, NULL},
    {"f_algbr_cyl2", 5, NULL},
    {"f_algbr_cyl3", 5, NULL},
    {"f_algbr_cyl4", 5, NULL},
    {"f_bicorn", 2,
     C("P0*(y*y*(P1*P1 - x*x - z*z) - (x*x + z*z + 2*P1*y - P1*P1)*(x*x + z*z + 2*P1*y - "
       "P1*P1))")},
    {"f_bifolia", 2, C("-P0*(" R2 "*" R2 " - P1*(x*x + z*z)*y)")},
    {"f_blob", 5,
     "-(P1*(1 - min(1, P2*P2*((x + P0/2)*(x + P0/2) + y*y + z*z)))"
     "*(1 - min(1, P2*P2*((x + P0/2)*(x + P0/2) + y*y + z*z)))"
     " + P3*(1 - min(1, P4*P4*((x - P0/2)*(x - P0/2) + y*y + z*z)))"
     "*(1 - min(1, P4*P4*((x - P0/2)*(x - P0/2) + y*y + z*z))))"},
    {"f_blob2", 4, "P3 - P2*(exp(-P1*" R2 ") + exp(-P1*((x - P0)*(x - P0) + y*y + z*z)))"},
    {"f_boy_surface", 2, NULL},
    {"f_comma", 1, NULL},
    {"f_cross_ellipsoids", 4, "P3 - P2*max(" E1 ", " E2 ", " E3 ")"},
    {"f_crossed_trough", 1, C("P0*(x*x*z*z - y)")},
    {"f_cubic_saddle", 1, C("P0*(y*y*y - x*x*x + z)")},
    {"f_cushion", 1, CUSHION},
    {"f_devils_curve", 1, C("-P0*(x*x*x*x + 2*x*x*z*z - 0.36*x*x - y*y*y*y + 0.25*y*y + z*z*z*z)")},
    {"f_devils_curve_2d", 6, NULL},
    {"f_dupin_cyclid", 6, NULL},
    {"f_ellipsoid", 3, "sqrt(P0*P0*x*x + P1*P1*y*y + P2*P2*z*z)"},
    {"f_enneper", 1, NULL},
    {"f_flange_cover", 4, "P3 - P2*(" E1 " + " E2 " + " E3 ")"},
    {"f_folium_surface", 3, C("P0*((y*y + z*z)*(1 + (P2 - 4*P1)*x) + x*x*(1 + P2))")},
    {"f_folium_surface_2d", 6, NULL},
    {"f_glob", 1, C("P0*(0.5*x*x*x*x*x + 0.5*x*x*x*x - y*y - z*z)")},
    {"f_heart", 1,
     C("-P0*((2*x*x + y*y + z*z - 1)*(2*x*x + y*y + z*z - 1)*(2*x*x + y*y + z*z - 1)"
       " - 0.1*x*x*z*z*z - y*y*z*z*z)")},
    {"f_helical_torus", 10, NULL},
    {"f_helix1", 7, NULL},
    {"f_helix2", 7, NULL},
    {"f_hex_x", 1, NULL},
    {"f_hex_y", 1, NULL},
    {"f_hetero_mf", 6, NULL},
    {"f_hunt_surface", 1,
     C("-P0*(4*(" R2 " - 13)*(" R2 " - 13)*(" R2 " - 13)"
       " + 27*(3*x*x + y*y - 4*z*z - 12)*(3*x*x + y*y - 4*z*z - 12))")},
    {"f_hyperbolic_torus", 3,
     C("-P0*(x*x*x*x + 2*x*x*y*y - 2*x*x*z*z - 2*(P1*P1 + P2*P2)*x*x + y*y*y*y - 2*y*y*z*z"
       " + 2*(P1*P1 - P2*P2)*y*y + z*z*z*z + 2*(P1*P1 + P2*P2)*z*z"
       " + (P1*P1 - P2*P2)*(P1*P1 - P2*P2))")},
    {"f_isect_ellipsoids", 4, "P3 - P2*min(" E1 ", " E2 ", " E3 ")"},
    {"f_kampyle_of_eudoxus", 3, C("-P0*(y*y + z*z - P2*P2*x*x*x*x + P2*P2*P1*P1*x*x)")},
    {"f_kampyle_of_eudoxus_2d", 6, NULL},
    {"f_klein_bottle", 1, NULL},
    {"f_kummer_surface_v1", 1,
     C("-P0*(x*x*x*x + y*y*y*y + z*z*z*z - x*x - y*y - z*z - x*x*y*y - x*x*z*z - y*y*z*z"
       " + 1)")},
    {"f_kummer_surface_v2", 4,
     C("-P0*(x*x*x*x + y*y*y*y + z*z*z*z + P1*" R2 " + P2*(x*x*y*y + x*x*z*z + y*y*z*z)"
       " + P3*x*y*z - 1)")},
    {"f_lemniscate_of_gerono", 1, C("-P0*(x*x*x*x - x*x + y*y + z*z)")},
    {"f_lemniscate_of_gerono_2d", 6, NULL},
    {"f_mesh1", 5, NULL},
    {"f_mitre", 1, C("-P0*(4*x*x*" R2 " - y*y*(1 - y*y - z*z))")},
    {"f_nodal_cubic", 1, C("-P0*(y*y*y + z*z*z - 6*y*z)")},
    {"f_odd", 1, CUSHION},
    {"f_ovals_of_cassini", 4,
     C("-P0*((" R2 " + P1*P1)*(" R2 " + P1*P1) - P3*P1*P1*(x*x + z*z) - P2*P2)")},
    {"f_paraboloid", 1, C("-P0*(x*x - y + z*z)")},
    {"f_parabolic_torus", 3,
     C("-P0*(x*x*x*x + 2*x*x*y*y - 2*x*x*z - (P1*P1 + P2*P2)*x*x + y*y*y*y - 2*y*y*z"
       " + (P1*P1 - P2*P2)*y*y + z*z + (P1*P1 + P2*P2)*z + (P1*P1 - P2*P2)*(P1*P1 - P2*P2))")},
    {"f_ph", 0, "atan2(sqrt(x*x + z*z), y)"},
    {"f_pillow", 1, C("P0*(x*x*x*x + y*y*y*y + z*z*z*z - " R2 ")")},
    {"f_piriform", 1, C("P0*(x*x*x*x - x*x*x + y*y + z*z)")},
    {"f_piriform_2d", 7, NULL},
    {"f_poly4", 5, "sqrt(x*x + z*z) - max(-5, P0 + P1*y + P2*y*y + P3*y*y*y + P4*y*y*y*y)"},
    {"f_polytubes", 6, NULL},
    {"f_quantum", 1,
     "-0.1*((4*" R2 "*exp(-2*sqrt(" R2 ")/3)*(3*cos(atan2(sqrt(x*x + z*z), y))"
     "*cos(atan2(sqrt(x*x + z*z), y)) - 1))"
     "*(4*" R2 "*exp(-2*sqrt(" R2 ")/3)*(3*cos(atan2(sqrt(x*x + z*z), y))"
     "*cos(atan2(sqrt(x*x + z*z), y)) - 1)) - 12)"},
    {"f_quartic_paraboloid", 1, C("-P0*(x*x*x*x + z*z*z*z - y)")},
    {"f_quartic_saddle", 1, C("-P0*(x*x*x*x - z*z*z*z - y)")},
    {"f_quartic_cylinder", 3, C("-P0*((x*x + z*z)*y*y + P2*P2*(x*x + z*z) - P2*P2*P1*P1)")},
    {"f_r", 0, "sqrt(" R2 ")"},
    {"f_ridge", 6, NULL},
    {"f_ridged_mf", 6, NULL},
    {"f_rounded_box", 4,
     "sqrt(max(0, abs(x) - (P1 - P0))*max(0, abs(x) - (P1 - P0))"
     " + max(0, abs(y) - (P2 - P0))*max(0, abs(y) - (P2 - P0))"
     " + max(0, abs(z) - (P3 - P0))*max(0, abs(z) - (P3 - P0))) - P0 - 1e-6"},
    {"f_sphere", 1, "sqrt(" R2 ") - P0"},
    {"f_spikes", 5, "-P2*(P4*exp(-P3*" R2 ") - " E1 " - " E2 " - " E3 ")"},
    {"f_spikes_2d", 4, "y - P0*cos(P1*x)*cos(P2*z)*exp(-P3*(x*x + z*z))"},
    {"f_spiral", 6, NULL},
    {"f_steiners_roman", 1, C("-P0*(x*x*y*y + x*x*z*z + y*y*z*z + x*y*z)")},
    {"f_strophoid", 4, C("-P0*((P2 - x)*(y*y + z*z) - P3*P3*P1*x*x - P3*P3*x*x*x)")},
    {"f_strophoid_2d", 7, NULL},
    {"f_superellipsoid", 2,
     "1 - pow(pow(pow(abs(x), 2/P0) + pow(abs(y), 2/P0), P0/P1) + pow(abs(z), 2/P1), P1/2)"},
    {"f_th", 0, "atan2(x, z)"},
    {"f_torus", 2, "sqrt((sqrt(x*x + z*z) - P0)*(sqrt(x*x + z*z) - P0) + y*y) - P1"},
    {"f_torus2", 3,
     C("-P0*(" R2 "*" R2 " - 2*(P1*P1 + P2*P2)*x*x + 2*(P1*P1 - P2*P2)*y*y"
       " - 2*(P1*P1 + P2*P2)*z*z + (P1*P1 - P2*P2)*(P1*P1 - P2*P2))")},
    {"f_torus_gumdrop", 1,
     C("-P0*(4*(x*x*x*x + (y*y + z*z)*(y*y + z*z)) + 17*x*x*(y*y + z*z) - 20*" R2 " + 17)")},
    {"f_umbrella", 1, C("-P0*(x*x - y*z*z)")},
    {"f_witch_of_agnesi", 2, C("-P0*(P1*(y - 1) + (x*x + z*z)*y)")},
    {"f_witch_of_agnesi_2d", 6, NULL},
    {"f_noise3d", 0, "f_noise3d(x, y, z)"}, /* nullray's noise: POV-Ray's range, not its values */
    {"f_pattern", 0, NULL},
    {"f_noise_generator", 1, NULL},
};

const InternalFunction *internal_function(int n)
{
    if (n < 0 || n >= (int)(sizeof internals / sizeof *internals))
        return NULL;
    return &internals[n];
}
