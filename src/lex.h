/* lex.h: the .nsc lexer. Turns one source text into tokens: numbers, strings, identifiers,
 * keywords, punctuation and directives (`#declare`, ...).
 *
 * The lexer knows nothing of grammar, scopes or files other than the one it reads; it never
 * reports errors itself (an error is a TK_ERROR token carrying the message), so the parser
 * decides how to unwind. */
#ifndef NR_LEX_H
#define NR_LEX_H

#include <stddef.h>

/* Every keyword nullray's language has, sorted by spelling (lex_keyword looks them up by binary
 * search; a unit test checks the order). X(enum suffix, spelling). */
#define NR_KEYWORDS(ROW)                                                                           \
    ROW(AA_LEVEL, "aa_level")                                                                      \
    ROW(AA_THRESHOLD, "aa_threshold")                                                              \
    ROW(ABS, "abs")                                                                                \
    ROW(ABSORPTION, "absorption")                                                                  \
    ROW(ACCURACY, "accuracy")                                                                      \
    ROW(ACOS, "acos")                                                                              \
    ROW(ACOSH, "acosh")                                                                            \
    ROW(ADAPTIVE, "adaptive")                                                                      \
    ROW(AGATE, "agate")                                                                            \
    ROW(AGATE_TURB, "agate_turb")                                                                  \
    ROW(ALBEDO, "albedo")                                                                          \
    ROW(ALL, "all")                                                                                \
    ROW(ALL_INTERSECTIONS, "all_intersections")                                                    \
    ROW(ALTITUDE, "altitude")                                                                      \
    ROW(AMBIENT, "ambient")                                                                        \
    ROW(AMBIENT_LIGHT, "ambient_light")                                                            \
    ROW(ANGLE, "angle")                                                                            \
    ROW(APERTURE, "aperture")                                                                      \
    ROW(APPEND, "append")                                                                          \
    ROW(AREA_ILLUMINATION, "area_illumination")                                                    \
    ROW(AREA_LIGHT, "area_light")                                                                  \
    ROW(ARRAY, "array")                                                                            \
    ROW(ASC, "asc")                                                                                \
    ROW(ASIN, "asin")                                                                              \
    ROW(ASINH, "asinh")                                                                            \
    ROW(ASSUMED_GAMMA, "assumed_gamma")                                                            \
    ROW(ATAN, "atan")                                                                              \
    ROW(ATAN2, "atan2")                                                                            \
    ROW(ATANH, "atanh")                                                                            \
    ROW(AVERAGE, "average")                                                                        \
    ROW(B_SPLINE, "b_spline")                                                                      \
    ROW(BACKGROUND, "background")                                                                  \
    ROW(BEZIER_SPLINE, "bezier_spline")                                                            \
    ROW(BICUBIC_PATCH, "bicubic_patch")                                                            \
    ROW(BITWISE_AND, "bitwise_and")                                                                \
    ROW(BITWISE_OR, "bitwise_or")                                                                  \
    ROW(BITWISE_XOR, "bitwise_xor")                                                                \
    ROW(BLOB, "blob")                                                                              \
    ROW(BLUE, "blue")                                                                              \
    ROW(BLUR_SAMPLES, "blur_samples")                                                              \
    ROW(BMP, "bmp")                                                                                \
    ROW(BOKEH, "bokeh")                                                                            \
    ROW(BOUNDED_BY, "bounded_by")                                                                  \
    ROW(BOX, "box")                                                                                \
    ROW(BOXED, "boxed")                                                                            \
    ROW(BOZO, "bozo")                                                                              \
    ROW(BREAK, "break")                                                                            \
    ROW(BRICK, "brick")                                                                            \
    ROW(BRICK_SIZE, "brick_size")                                                                  \
    ROW(BRILLIANCE, "brilliance")                                                                  \
    ROW(BUMP_MAP, "bump_map")                                                                      \
    ROW(BUMP_SIZE, "bump_size")                                                                    \
    ROW(BUMPS, "bumps")                                                                            \
    ROW(CAMERA, "camera")                                                                          \
    ROW(CASE, "case")                                                                              \
    ROW(CAUSTICS, "caustics")                                                                      \
    ROW(CEIL, "ceil")                                                                              \
    ROW(CELLS, "cells")                                                                            \
    ROW(CHECKER, "checker")                                                                        \
    ROW(CHR, "chr")                                                                                \
    ROW(CIRCULAR, "circular")                                                                      \
    ROW(CLIPPED_BY, "clipped_by")                                                                  \
    ROW(CLOCK, "clock")                                                                            \
    ROW(CLOCK_ON, "clock_on")                                                                      \
    ROW(COLOR, "color")                                                                            \
    ROW(COLOR_MAP, "color_map")                                                                    \
    ROW(COLOUR, "colour")                                                                          \
    ROW(COLOUR_MAP, "colour_map")                                                                  \
    ROW(COMPONENT, "component")                                                                    \
    ROW(CONCAT, "concat")                                                                          \
    ROW(CONE, "cone")                                                                              \
    ROW(CONFIDENCE, "confidence")                                                                  \
    ROW(CONIC_SWEEP, "conic_sweep")                                                                \
    ROW(CONSERVE_ENERGY, "conserve_energy")                                                        \
    ROW(CONTAINED_BY, "contained_by")                                                              \
    ROW(CONTROL0, "control0")                                                                      \
    ROW(CONTROL1, "control1")                                                                      \
    ROW(COS, "cos")                                                                                \
    ROW(COSH, "cosh")                                                                              \
    ROW(CRACKLE, "crackle")                                                                        \
    ROW(CRAND, "crand")                                                                            \
    ROW(CUBIC, "cubic")                                                                            \
    ROW(CUBIC_SPLINE, "cubic_spline")                                                              \
    ROW(CUBIC_WAVE, "cubic_wave")                                                                  \
    ROW(CYLINDER, "cylinder")                                                                      \
    ROW(CYLINDRICAL, "cylindrical")                                                                \
    ROW(DATETIME, "datetime")                                                                      \
    ROW(DEBUG, "debug")                                                                            \
    ROW(DECLARE, "declare")                                                                        \
    ROW(DEFAULT, "default")                                                                        \
    ROW(DEFINED, "defined")                                                                        \
    ROW(DEGREES, "degrees")                                                                        \
    ROW(DENSITY, "density")                                                                        \
    ROW(DENSITY_FILE, "density_file")                                                              \
    ROW(DENSITY_MAP, "density_map")                                                                \
    ROW(DENTS, "dents")                                                                            \
    ROW(DEPRECATED, "deprecated")                                                                  \
    ROW(DF3, "df3")                                                                                \
    ROW(DIFFERENCE, "difference")                                                                  \
    ROW(DIFFUSE, "diffuse")                                                                        \
    ROW(DIMENSION_SIZE, "dimension_size")                                                          \
    ROW(DIMENSIONS, "dimensions")                                                                  \
    ROW(DIRECTION, "direction")                                                                    \
    ROW(DISC, "disc")                                                                              \
    ROW(DISPERSION, "dispersion")                                                                  \
    ROW(DIST_EXP, "dist_exp")                                                                      \
    ROW(DISTANCE, "distance")                                                                      \
    ROW(DIV, "div")                                                                                \
    ROW(DOUBLE_ILLUMINATE, "double_illuminate")                                                    \
    ROW(ECCENTRICITY, "eccentricity")                                                              \
    ROW(ELSE, "else")                                                                              \
    ROW(ELSEIF, "elseif")                                                                          \
    ROW(EMISSION, "emission")                                                                      \
    ROW(END, "end")                                                                                \
    ROW(ERROR, "error")                                                                            \
    ROW(EVALUATE, "evaluate")                                                                      \
    ROW(EXP, "exp")                                                                                \
    ROW(EXPONENT, "exponent")                                                                      \
    ROW(EXR, "exr")                                                                                \
    ROW(EXTERIOR, "exterior")                                                                      \
    ROW(EXTINCTION, "extinction")                                                                  \
    ROW(FACE_INDICES, "face_indices")                                                              \
    ROW(FADE_COLOR, "fade_color")                                                                  \
    ROW(FADE_COLOUR, "fade_colour")                                                                \
    ROW(FADE_DISTANCE, "fade_distance")                                                            \
    ROW(FADE_POWER, "fade_power")                                                                  \
    ROW(FALLOFF, "falloff")                                                                        \
    ROW(FALSE, "false")                                                                            \
    ROW(FCLOSE, "fclose")                                                                          \
    ROW(FILE_EXISTS, "file_exists")                                                                \
    ROW(FILTER, "filter")                                                                          \
    ROW(FINISH, "finish")                                                                          \
    ROW(FISHEYE, "fisheye")                                                                        \
    ROW(FLATNESS, "flatness")                                                                      \
    ROW(FLIP, "flip")                                                                              \
    ROW(FLOOR, "floor")                                                                            \
    ROW(FOCAL_POINT, "focal_point")                                                                \
    ROW(FOG, "fog")                                                                                \
    ROW(FOG_ALT, "fog_alt")                                                                        \
    ROW(FOG_OFFSET, "fog_offset")                                                                  \
    ROW(FOG_TYPE, "fog_type")                                                                      \
    ROW(FOPEN, "fopen")                                                                            \
    ROW(FOR, "for")                                                                                \
    ROW(FORM, "form")                                                                              \
    ROW(FREQUENCY, "frequency")                                                                    \
    ROW(FRESNEL, "fresnel")                                                                        \
    ROW(FUNCTION, "function")                                                                      \
    ROW(GAMMA, "gamma")                                                                            \
    ROW(GIF, "gif")                                                                                \
    ROW(GLOBAL_SETTINGS, "global_settings")                                                        \
    ROW(GRADIENT, "gradient")                                                                      \
    ROW(GRANITE, "granite")                                                                        \
    ROW(GRAY, "gray")                                                                              \
    ROW(GREEN, "green")                                                                            \
    ROW(GRID, "grid")                                                                              \
    ROW(HDR, "hdr")                                                                                \
    ROW(HEIGHT_FIELD, "height_field")                                                              \
    ROW(HEXAGON, "hexagon")                                                                        \
    ROW(HIERARCHY, "hierarchy")                                                                    \
    ROW(HOLLOW, "hollow")                                                                          \
    ROW(IF, "if")                                                                                  \
    ROW(IFDEF, "ifdef")                                                                            \
    ROW(IFF, "iff")                                                                                \
    ROW(IFNDEF, "ifndef")                                                                          \
    ROW(IMAGE_HEIGHT, "image_height")                                                              \
    ROW(IMAGE_MAP, "image_map")                                                                    \
    ROW(IMAGE_WIDTH, "image_width")                                                                \
    ROW(IMPORT, "import")                                                                          \
    ROW(INCLUDE, "include")                                                                        \
    ROW(INSIDE, "inside")                                                                          \
    ROW(INSIDE_VECTOR, "inside_vector")                                                            \
    ROW(INT, "int")                                                                                \
    ROW(INTERIOR, "interior")                                                                      \
    ROW(INTERNAL, "internal")                                                                      \
    ROW(INTERPOLATE, "interpolate")                                                                \
    ROW(INTERSECTION, "intersection")                                                              \
    ROW(INTERVALS, "intervals")                                                                    \
    ROW(INVERSE, "inverse")                                                                        \
    ROW(IOR, "ior")                                                                                \
    ROW(IRID, "irid")                                                                              \
    ROW(ISOSURFACE, "isosurface")                                                                  \
    ROW(JITTER, "jitter")                                                                          \
    ROW(JPEG, "jpeg")                                                                              \
    ROW(JULIA, "julia")                                                                            \
    ROW(LAMBDA, "lambda")                                                                          \
    ROW(LATHE, "lathe")                                                                            \
    ROW(LEOPARD, "leopard")                                                                        \
    ROW(LIGHT_SOURCE, "light_source")                                                              \
    ROW(LINEAR_SPLINE, "linear_spline")                                                            \
    ROW(LINEAR_SWEEP, "linear_sweep")                                                              \
    ROW(LN, "ln")                                                                                  \
    ROW(LOCAL, "local")                                                                            \
    ROW(LOCATION, "location")                                                                      \
    ROW(LOG, "log")                                                                                \
    ROW(LOOK_AT, "look_at")                                                                        \
    ROW(LOOKS_LIKE, "looks_like")                                                                  \
    ROW(MACRO, "macro")                                                                            \
    ROW(MAGNET, "magnet")                                                                          \
    ROW(MAJOR_RADIUS, "major_radius")                                                              \
    ROW(MAJORANT, "majorant")                                                                      \
    ROW(MANDEL, "mandel")                                                                          \
    ROW(MAP_TYPE, "map_type")                                                                      \
    ROW(MARBLE, "marble")                                                                          \
    ROW(MATERIAL, "material")                                                                      \
    ROW(MATRIX, "matrix")                                                                          \
    ROW(MAX, "max")                                                                                \
    ROW(MAX_EXTENT, "max_extent")                                                                  \
    ROW(MAX_GRADIENT, "max_gradient")                                                              \
    ROW(MAX_TRACE, "max_trace")                                                                    \
    ROW(MAX_TRACE_LEVEL, "max_trace_level")                                                        \
    ROW(MEDIA, "media")                                                                            \
    ROW(MEDIA_ATTENUATION, "media_attenuation")                                                    \
    ROW(MEDIA_INTERACTION, "media_interaction")                                                    \
    ROW(MERGE, "merge")                                                                            \
    ROW(MESH, "mesh")                                                                              \
    ROW(MESH2, "mesh2")                                                                            \
    ROW(METALLIC, "metallic")                                                                      \
    ROW(METHOD, "method")                                                                          \
    ROW(METRIC, "metric")                                                                          \
    ROW(MIN, "min")                                                                                \
    ROW(MIN_EXTENT, "min_extent")                                                                  \
    ROW(MOD, "mod")                                                                                \
    ROW(MORTAR, "mortar")                                                                          \
    ROW(NATURAL_SPLINE, "natural_spline")                                                          \
    ROW(NO, "no")                                                                                  \
    ROW(NO_IMAGE, "no_image")                                                                      \
    ROW(NO_REFLECTION, "no_reflection")                                                            \
    ROW(NO_SHADOW, "no_shadow")                                                                    \
    ROW(NOISE_GENERATOR, "noise_generator")                                                        \
    ROW(NORMAL, "normal")                                                                          \
    ROW(NORMAL_INDICES, "normal_indices")                                                          \
    ROW(NORMAL_MAP, "normal_map")                                                                  \
    ROW(NORMAL_VECTORS, "normal_vectors")                                                          \
    ROW(NOW, "now")                                                                                \
    ROW(NULLRAY_LIGHTS, "nullray_lights")                                                          \
    ROW(OBJECT, "object")                                                                          \
    ROW(OCTAVES, "octaves")                                                                        \
    ROW(OFF, "off")                                                                                \
    ROW(OFFSET, "offset")                                                                          \
    ROW(OMEGA, "omega")                                                                            \
    ROW(ON, "on")                                                                                  \
    ROW(ONCE, "once")                                                                              \
    ROW(ONION, "onion")                                                                            \
    ROW(OPEN, "open")                                                                              \
    ROW(ORIENT, "orient")                                                                          \
    ROW(ORIENTATION, "orientation")                                                                \
    ROW(ORTHOGRAPHIC, "orthographic")                                                              \
    ROW(OVUS, "ovus")                                                                              \
    ROW(PANORAMIC, "panoramic")                                                                    \
    ROW(PARALLEL, "parallel")                                                                      \
    ROW(PARAMETRIC, "parametric")                                                                  \
    ROW(PATTERN, "pattern")                                                                        \
    ROW(PERSPECTIVE, "perspective")                                                                \
    ROW(PGM, "pgm")                                                                                \
    ROW(PHASE, "phase")                                                                            \
    ROW(PHONG, "phong")                                                                            \
    ROW(PHONG_SIZE, "phong_size")                                                                  \
    ROW(PI, "pi")                                                                                  \
    ROW(PIGMENT, "pigment")                                                                        \
    ROW(PIGMENT_MAP, "pigment_map")                                                                \
    ROW(PIGMENT_PATTERN, "pigment_pattern")                                                        \
    ROW(PLANAR, "planar")                                                                          \
    ROW(PLANE, "plane")                                                                            \
    ROW(PNG, "png")                                                                                \
    ROW(POINT_AT, "point_at")                                                                      \
    ROW(POLY, "poly")                                                                              \
    ROW(POLY_WAVE, "poly_wave")                                                                    \
    ROW(POLYGON, "polygon")                                                                        \
    ROW(POT, "pot")                                                                                \
    ROW(POW, "pow")                                                                                \
    ROW(PPM, "ppm")                                                                                \
    ROW(PRECOMPUTE, "precompute")                                                                  \
    ROW(PREMULTIPLIED, "premultiplied")                                                            \
    ROW(PRISM, "prism")                                                                            \
    ROW(QUADRATIC_SPLINE, "quadratic_spline")                                                      \
    ROW(QUADRIC, "quadric")                                                                        \
    ROW(QUARTIC, "quartic")                                                                        \
    ROW(QUICK_COLOR, "quick_color")                                                                \
    ROW(QUICK_COLOUR, "quick_colour")                                                              \
    ROW(QUILTED, "quilted")                                                                        \
    ROW(RADIAL, "radial")                                                                          \
    ROW(RADIANS, "radians")                                                                        \
    ROW(RADIUS, "radius")                                                                          \
    ROW(RAMP_WAVE, "ramp_wave")                                                                    \
    ROW(RAND, "rand")                                                                              \
    ROW(RANGE, "range")                                                                            \
    ROW(RATIO, "ratio")                                                                            \
    ROW(READ, "read")                                                                              \
    ROW(RED, "red")                                                                                \
    ROW(REFLECTION, "reflection")                                                                  \
    ROW(REFLECTION_EXPONENT, "reflection_exponent")                                                \
    ROW(REFRACTION, "refraction")                                                                  \
    ROW(RENDER, "render")                                                                          \
    ROW(REPEAT, "repeat")                                                                          \
    ROW(RGB, "rgb")                                                                                \
    ROW(RGBF, "rgbf")                                                                              \
    ROW(RGBFT, "rgbft")                                                                            \
    ROW(RGBT, "rgbt")                                                                              \
    ROW(RIGHT, "right")                                                                            \
    ROW(RIPPLES, "ripples")                                                                        \
    ROW(ROTATE, "rotate")                                                                          \
    ROW(ROUGHNESS, "roughness")                                                                    \
    ROW(SAMPLES, "samples")                                                                        \
    ROW(SCALE, "scale")                                                                            \
    ROW(SCALLOP_WAVE, "scallop_wave")                                                              \
    ROW(SCATTERING, "scattering")                                                                  \
    ROW(SEED, "seed")                                                                              \
    ROW(SELECT, "select")                                                                          \
    ROW(SHADOWLESS, "shadowless")                                                                  \
    ROW(SIN, "sin")                                                                                \
    ROW(SINE_WAVE, "sine_wave")                                                                    \
    ROW(SINH, "sinh")                                                                              \
    ROW(SINT16BE, "sint16be")                                                                      \
    ROW(SINT16LE, "sint16le")                                                                      \
    ROW(SINT32BE, "sint32be")                                                                      \
    ROW(SINT32LE, "sint32le")                                                                      \
    ROW(SINT8, "sint8")                                                                            \
    ROW(SKY, "sky")                                                                                \
    ROW(SKY_SPHERE, "sky_sphere")                                                                  \
    ROW(SLOPE, "slope")                                                                            \
    ROW(SMOOTH, "smooth")                                                                          \
    ROW(SMOOTH_TRIANGLE, "smooth_triangle")                                                        \
    ROW(SOLID, "solid")                                                                            \
    ROW(SOR, "sor")                                                                                \
    ROW(SPECULAR, "specular")                                                                      \
    ROW(SPHERE, "sphere")                                                                          \
    ROW(SPHERE_SWEEP, "sphere_sweep")                                                              \
    ROW(SPHERICAL, "spherical")                                                                    \
    ROW(SPIRAL1, "spiral1")                                                                        \
    ROW(SPIRAL2, "spiral2")                                                                        \
    ROW(SPLINE, "spline")                                                                          \
    ROW(SPOTLIGHT, "spotlight")                                                                    \
    ROW(SPOTTED, "spotted")                                                                        \
    ROW(SQRT, "sqrt")                                                                              \
    ROW(STATISTICS, "statistics")                                                                  \
    ROW(STR, "str")                                                                                \
    ROW(STRCMP, "strcmp")                                                                          \
    ROW(STRENGTH, "strength")                                                                      \
    ROW(STRLEN, "strlen")                                                                          \
    ROW(STRLWR, "strlwr")                                                                          \
    ROW(STRUPR, "strupr")                                                                          \
    ROW(STURM, "sturm")                                                                            \
    ROW(SUBSTR, "substr")                                                                          \
    ROW(SUPERELLIPSOID, "superellipsoid")                                                          \
    ROW(SWITCH, "switch")                                                                          \
    ROW(SYS, "sys")                                                                                \
    ROW(T, "t")                                                                                    \
    ROW(TAN, "tan")                                                                                \
    ROW(TANH, "tanh")                                                                              \
    ROW(TEXT, "text")                                                                              \
    ROW(TEXTURE, "texture")                                                                        \
    ROW(TEXTURE_LIST, "texture_list")                                                              \
    ROW(TEXTURE_MAP, "texture_map")                                                                \
    ROW(TGA, "tga")                                                                                \
    ROW(THRESHOLD, "threshold")                                                                    \
    ROW(TIFF, "tiff")                                                                              \
    ROW(TIGHTNESS, "tightness")                                                                    \
    ROW(TILE2, "tile2")                                                                            \
    ROW(TILES, "tiles")                                                                            \
    ROW(TOLERANCE, "tolerance")                                                                    \
    ROW(TOROIDAL, "toroidal")                                                                      \
    ROW(TORUS, "torus")                                                                            \
    ROW(TRACE, "trace")                                                                            \
    ROW(TRANSFORM, "transform")                                                                    \
    ROW(TRANSLATE, "translate")                                                                    \
    ROW(TRANSMIT, "transmit")                                                                      \
    ROW(TRIANGLE, "triangle")                                                                      \
    ROW(TRIANGLE_WAVE, "triangle_wave")                                                            \
    ROW(TRUE, "true")                                                                              \
    ROW(TTF, "ttf")                                                                                \
    ROW(TURB_DEPTH, "turb_depth")                                                                  \
    ROW(TURBULENCE, "turbulence")                                                                  \
    ROW(TYPE, "type")                                                                              \
    ROW(U, "u")                                                                                    \
    ROW(U_STEPS, "u_steps")                                                                        \
    ROW(UINT16BE, "uint16be")                                                                      \
    ROW(UINT16LE, "uint16le")                                                                      \
    ROW(UINT8, "uint8")                                                                            \
    ROW(ULTRA_WIDE_ANGLE, "ultra_wide_angle")                                                      \
    ROW(UNDEF, "undef")                                                                            \
    ROW(UNION, "union")                                                                            \
    ROW(UP, "up")                                                                                  \
    ROW(USE_ALPHA, "use_alpha")                                                                    \
    ROW(USE_COLOR, "use_color")                                                                    \
    ROW(USE_COLOUR, "use_colour")                                                                  \
    ROW(USE_INDEX, "use_index")                                                                    \
    ROW(UV_INDICES, "uv_indices")                                                                  \
    ROW(UV_MAPPING, "uv_mapping")                                                                  \
    ROW(UV_VECTORS, "uv_vectors")                                                                  \
    ROW(V, "v")                                                                                    \
    ROW(V_STEPS, "v_steps")                                                                        \
    ROW(VAL, "val")                                                                                \
    ROW(VARIANCE, "variance")                                                                      \
    ROW(VAXIS_ROTATE, "vaxis_rotate")                                                              \
    ROW(VCROSS, "vcross")                                                                          \
    ROW(VDB, "vdb")                                                                                \
    ROW(VDOT, "vdot")                                                                              \
    ROW(VERSION, "version")                                                                        \
    ROW(VERTEX_VECTORS, "vertex_vectors")                                                          \
    ROW(VLENGTH, "vlength")                                                                        \
    ROW(VNORMALIZE, "vnormalize")                                                                  \
    ROW(VROTATE, "vrotate")                                                                        \
    ROW(VSTR, "vstr")                                                                              \
    ROW(VTURBULENCE, "vturbulence")                                                                \
    ROW(WARNING, "warning")                                                                        \
    ROW(WARP, "warp")                                                                              \
    ROW(WATER_LEVEL, "water_level")                                                                \
    ROW(WAVES, "waves")                                                                            \
    ROW(WHILE, "while")                                                                            \
    ROW(WOOD, "wood")                                                                              \
    ROW(WRINKLES, "wrinkles")                                                                      \
    ROW(WRITE, "write")                                                                            \
    ROW(X, "x")                                                                                    \
    ROW(Y, "y")                                                                                    \
    ROW(YES, "yes")                                                                                \
    ROW(Z, "z")

typedef enum Keyword {
    KW_NONE = 0,
#define NR_KW_ENUM(name, spelling) KW_##name,
    NR_KEYWORDS(NR_KW_ENUM)
#undef NR_KW_ENUM
        KW_COUNT
} Keyword;

typedef enum TokKind {
    TK_EOF,
    TK_ERROR,       /* text holds the message; start/len the offending span */
    TK_NUMBER,      /* num */
    TK_STRING,      /* text = decoded contents */
    TK_IDENT,       /* a user identifier */
    TK_KEYWORD,     /* kw */
    TK_UNSUPPORTED, /* a POV-Ray keyword nullray does not implement */
    TK_DIRECTIVE,   /* '#' word: kw is the directive (KW_NONE for an unknown word) */
    TK_LBRACE,
    TK_RBRACE,
    TK_LPAREN,
    TK_RPAREN,
    TK_LBRACKET,
    TK_RBRACKET,
    TK_LT,
    TK_GT,
    TK_LE,
    TK_GE,
    TK_EQ,
    TK_NE,
    TK_COMMA,
    TK_SEMI,
    TK_DOT,
    TK_COLON,
    TK_QUESTION,
    TK_PLUS,
    TK_MINUS,
    TK_STAR,
    TK_SLASH,
    TK_CARET,
    TK_AMP,
    TK_BAR,
    TK_BANG,
    TK_KIND_COUNT
} TokKind;

/* One source text. `includer` links to the file (and position) that included it, for
 * messages; the text is NUL-terminated and owned by whoever made the Source. */
typedef struct Source {
    const char *name; /* as shown in messages */
    const char *dir;  /* folder searched first by its #include lines */
    const char *text;
    size_t len;
    const struct Source *includer;
    int include_line;
} Source;

typedef struct Token {
    TokKind kind;
    Keyword kw;
    const Source *src;
    size_t start, len; /* byte span in src->text */
    int line, col;     /* 1-based, col counts bytes */
    double num;
    const char *text; /* TK_STRING contents or TK_ERROR message; lives in the lexer's buffer */
    void *binding;    /* the parser's: an array element an identifier token stands for */
    unsigned char nested; /* the parser's: its bracket was counted in the nesting depth */
} Token;

typedef struct Lexer {
    const Source *src;
    size_t pos, line_start;
    int line;
    char buf[1024]; /* decoded string or error message of the last token */
} Lexer;

void lex_init(Lexer *lx, const Source *src);
Token lex_next(Lexer *lx);

/* A place in the text to come back to: loops and macros replay their bodies from one. */
typedef struct LexMark {
    size_t pos, line_start;
    int line;
} LexMark;

LexMark lex_mark(const Lexer *lx);
void lex_seek(Lexer *lx, LexMark m);

/* Keyword for an identifier spelling, KW_NONE if it is none of ours. */
Keyword lex_keyword(const char *s, size_t n);
const char *lex_keyword_name(Keyword kw);
/* Nonzero when s is a POV-Ray 3.7 reserved word that nullray's language lacks. */
int lex_is_pov_only_word(const char *s, size_t n);
/* "'{'", "number", "end of file", ... for messages. */
const char *lex_kind_name(TokKind kind);

#endif
