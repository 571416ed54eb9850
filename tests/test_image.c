/* test_image.c: image files and comparison. Float files (EXR, PFM) round-trip bit for bit at
 * odd sizes; half-float EXR such as POV-Ray writes reads within half precision; PNG bytes are
 * the sRGB curve of the stated values; a failed write leaves the old file as it was and no
 * temporary behind; the comparison numbers match a hand computation.
 *
 * Everything is written in a fresh folder test_image.XXXXXX under the current (build) folder,
 * removed at the end; nothing goes in the source tree. */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <limits.h>
#include <math.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>
#include <openexr.h>
#include <png.h>

#include "image.h"
#include "stats.h"
#include "support.h"

enum { PATH_CAP = 4096, ERR_CAP = 512 };

typedef struct Fixture {
    char dir[PATH_CAP];
} Fixture;

/* folder/name into out; a path that does not fit fails the test rather than being cut */
static void join(const char *folder, const char *name, char out[PATH_CAP])
{
    if (snprintf(out, PATH_CAP, "%s/%s", folder, name) >= PATH_CAP)
        fail_msg("path too long: %s/%s", folder, name);
}

static void path_in(const Fixture *f, const char *name, char out[PATH_CAP])
{
    join(f->dir, name, out);
}

static int setup_dir(void **state)
{
    Fixture *f = calloc(1, sizeof *f);
    if (!f)
        return -1;
    snprintf(f->dir, sizeof f->dir, "test_image.XXXXXX");
    if (!mkdtemp(f->dir)) {
        free(f);
        return -1;
    }
    *state = f;
    return 0;
}

static int remove_entry(const char *path, const struct stat *st, int type, struct FTW *ftw)
{
    (void)st;
    (void)type;
    (void)ftw;
    return remove(path);
}

static int teardown_dir(void **state)
{
    Fixture *f = *state;
    char readonly[PATH_CAP];
    path_in(f, "readonly", readonly);
    chmod(readonly, 0755); /* in case a failed assertion left it read-only */
    nftw(f->dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
    free(f);
    return 0;
}

/* A repeatable spread of values: signs, magnitudes from 1e-30 to 3e38, a denormal, -0.0 and,
 * because the float formats must carry whatever a buggy render produces, NaN and both
 * infinities. */
static void fill(float *v, size_t n, uint32_t seed)
{
    static const float special[] = {0.0f, -0.0f, 1e-30f, 1e-40f, 3e38f, -7.5f, 1.0f};
    uint32_t s = seed * 2654435761u + 1;
    for (size_t i = 0; i < n; i++) {
        s = s * 1664525u + 1013904223u;
        v[i] = (float)(s >> 8) / (float)(1u << 24) * 8.0f - 2.0f;
        if (i % 11 == 5)
            v[i] = special[(i / 11) % (sizeof special / sizeof *special)];
    }
    if (n > 20) {
        v[3] = NAN;
        v[n - 2] = INFINITY;
        v[n / 2] = -INFINITY;
    }
}

static Image *make_image(int w, int h, int with_variance, uint32_t seed)
{
    Image *img = image_new(w, h, with_variance);
    assert_non_null(img);
    size_t n = (size_t)w * h * 3;
    fill(img->rgb, n, seed);
    if (with_variance)
        fill(img->variance, n, seed + 100);
    return img;
}

/* Bitwise, so that NaN compares equal to itself and -0.0 differs from 0.0: "exact" means the
 * file gave back the very bits. */
static void assert_same_floats(const float *got, const float *want, size_t n, const char *what)
{
    for (size_t i = 0; i < n; i++) {
        if (memcmp(&got[i], &want[i], sizeof(float)) != 0) {
            print_error("%s: value %zu is %.9g, expected %.9g\n", what, i, got[i], want[i]);
            fail();
        }
    }
}

static Image *read_ok(const char *path)
{
    char err[ERR_CAP] = "";
    Image *img = image_read(path, err, sizeof err);
    if (!img) {
        print_error("image_read(%s): %s\n", path, err);
        fail();
    }
    return img;
}

static void write_ok(const Image *img, const char *path, double exposure)
{
    char err[ERR_CAP] = "";
    if (image_write(img, path, exposure, err, sizeof err) != 0) {
        print_error("image_write(%s): %s\n", path, err);
        fail();
    }
}

static void write_bytes(const char *path, const void *data, size_t n)
{
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    assert_int_equal(fwrite(data, 1, n, fp), n);
    assert_int_equal(fclose(fp), 0);
}

/* The whole file, for "untouched" checks; *n gets its length. */
static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    unsigned char *buf = NULL;
    size_t len = 0, cap = 0;
    for (;;) {
        if (len == cap) {
            cap = cap ? 2 * cap : 4096;
            buf = realloc(buf, cap);
            assert_non_null(buf);
        }
        size_t got = fread(buf + len, 1, cap - len, fp);
        len += got;
        if (got == 0)
            break;
    }
    fclose(fp);
    *n = len;
    return buf;
}

/* How many names in folder contain ".tmp": the writer's temporaries must never outlive it. */
static int count_temporaries(const char *folder)
{
    DIR *d = opendir(folder);
    assert_non_null(d);
    int n = 0;
    for (struct dirent *e; (e = readdir(d));)
        if (strstr(e->d_name, ".tmp"))
            n++;
    closedir(d);
    return n;
}

static void assert_contains(const char *haystack, const char *needle)
{
    if (!strstr(haystack, needle)) {
        print_error("message \"%s\" does not contain \"%s\"\n", haystack, needle);
        fail();
    }
}

/* ---------------------------------------------------------------- OpenEXR */

static void exr_float_round_trip_is_exact(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "round_trip.exr", path);
    /* 1x1; 19x45 (odd, 45 = two full ZIP chunks of 16 lines and a short one); 37x16 exactly one
     * chunk; 64x17 one line into the second */
    const int sizes[][2] = {{19, 45}, {1, 1}, {37, 16}, {64, 17}};
    for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
        for (int with_variance = 0; with_variance <= 1; with_variance++) {
            const int w = sizes[s][0], h = sizes[s][1];
            Image *img = make_image(w, h, with_variance, (uint32_t)(s * 2 + with_variance));
            write_ok(img, path, 0.0);
            Image *back = read_ok(path);
            assert_int_equal(back->width, w);
            assert_int_equal(back->height, h);
            assert_same_floats(back->rgb, img->rgb, (size_t)w * h * 3, "rgb");
            if (with_variance) {
                assert_non_null(back->variance);
                assert_same_floats(back->variance, img->variance, (size_t)w * h * 3, "variance");
            } else {
                assert_null(back->variance);
            }
            image_free(back);
            image_free(img);
        }
    }
    assert_int_equal(count_temporaries(f->dir), 0);
}

/* The samples per pixel go into the EXR header and come back (an interrupted render's
 * record of how far it got); an image without them reads back as 0. */
static void exr_keeps_the_samples_per_pixel(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "spp.exr", path);
    Image *img = make_image(5, 3, 1, 7);
    img->spp = 37;
    write_ok(img, path, 0.0);
    Image *back = read_ok(path);
    assert_int_equal(back->spp, 37);
    image_free(back);
    img->spp = 0;
    write_ok(img, path, 0.0);
    back = read_ok(path);
    assert_int_equal(back->spp, 0);
    image_free(back);
    image_free(img);
}

/* A checkpoint's sums come back bit for bit, every 128-bit integer of each of the three arrays
 * (with words of every kind: -1, the extremes, each word's top bit alone, and values whose
 * words differ), and its settings and samples strings with them; other formats leave the sums
 * out, and an image without them reads back without. */
static void exr_keeps_the_sums_bit_for_bit(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "sums.exr", path);
    Image *img = make_image(7, 5, 1, 3);
    assert_int_equal(image_add_sums(img), 0);
    size_t n = 7 * 5 * 3;
    const ExactSum one = 1, max = (ExactSum)(~(unsigned __int128)0 >> 1);
    const ExactSum special[] = {-1, max, -max - 1, one << 31, one << 63, one << 95, one << 126};
    for (int k = 0; k < IMAGE_N_SUMS; k++)
        for (size_t i = 0; i < n; i++)
            img->sums[k][i] = i % 9 < 7 ? special[i % 9] ^ k
                                        : (ExactSum)(i * 0x9e3779b97f4a7c15ull) << (i % 64) ^ k;
    img->settings = strdup("nullray test; seed 9");
    img->samples = strdup("4:8,16:4");
    img->spp = 12;
    write_ok(img, path, 0.0);
    Image *back = read_ok(path);
    for (int k = 0; k < IMAGE_N_SUMS; k++) {
        assert_non_null(back->sums[k]);
        assert_memory_equal(back->sums[k], img->sums[k], n * sizeof(ExactSum));
    }
    assert_string_equal(back->settings, "nullray test; seed 9");
    assert_string_equal(back->samples, "4:8,16:4");
    assert_memory_equal(back->rgb, img->rgb, n * sizeof(float));
    image_free(back);
    path_in(f, "sums.pfm", path);
    write_ok(img, path, 0.0);
    back = read_ok(path);
    assert_null(back->sums[0]);
    assert_null(back->settings);
    image_free(back);
    image_free(img);
}

/* A crop keeps its place: an EXR's data window inside its display window, read back as the
 * crop it was; PNG and PFM write the whole picture, the crop's pixels in place and black
 * around them. */
static void a_crop_keeps_its_place(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "crop.exr", path);
    Image *img = make_image(3, 2, 1, 5);
    img->display_width = 8, img->display_height = 6;
    img->origin_x = 4, img->origin_y = 3;
    write_ok(img, path, 0.0);
    Image *back = read_ok(path);
    assert_int_equal(back->width, 3);
    assert_int_equal(back->height, 2);
    assert_int_equal(back->display_width, 8);
    assert_int_equal(back->display_height, 6);
    assert_int_equal(back->origin_x, 4);
    assert_int_equal(back->origin_y, 3);
    assert_memory_equal(back->rgb, img->rgb, 3 * 2 * 3 * sizeof(float));
    image_free(back);
    path_in(f, "crop.pfm", path);
    write_ok(img, path, 0.0);
    back = read_ok(path);
    assert_int_equal(back->width, 8);
    assert_int_equal(back->height, 6);
    assert_int_equal(back->display_width, 0);
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 8; x++)
            for (int c = 0; c < 3; c++) {
                bool inside = x >= 4 && x < 7 && y >= 3 && y < 5;
                float want = inside ? img->rgb[((y - 3) * 3 + (x - 4)) * 3 + c] : 0.0f;
                assert_float_equal(back->rgb[(y * 8 + x) * 3 + c], want, 0);
            }
    image_free(back);
    image_free(img);
}

/* An EXR written straight through the C API, the way POV-Ray writes +FE files: channels of
 * the given type named in names (interleaved in values, n_channels per pixel), ZIP, and a
 * "creation" string attribute. The data window starts at (x0, y0), which POV-Ray leaves at
 * (0, 0) but other programs do not. */
static void write_exr_directly(const char *path, int w, int h, int x0, int y0,
                               const char *const *names, int n_channels, exr_pixel_type_t type,
                               const float *values)
{
    exr_context_t ctx = NULL;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    int part = 0;
    int32_t lines = 0;
    assert_int_equal(exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init), 0);
    assert_int_equal(exr_add_part(ctx, "", EXR_STORAGE_SCANLINE, &part), 0);
    assert_int_equal(exr_initialize_required_attr_simple(ctx, part, w, h, EXR_COMPRESSION_ZIP), 0);
    exr_attr_box2i_t window;
    window.min.x = x0;
    window.min.y = y0;
    window.max.x = x0 + w - 1;
    window.max.y = y0 + h - 1;
    assert_int_equal(exr_set_data_window(ctx, part, &window), 0);
    for (int c = 0; c < n_channels; c++)
        assert_int_equal(
            exr_add_channel(ctx, part, names[c], type, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1), 0);
    assert_int_equal(exr_attr_set_string(ctx, part, "creation", "2024-01-01 00:00:00Z"), 0);
    assert_int_equal(exr_write_header(ctx), 0);
    assert_int_equal(exr_get_scanlines_per_chunk(ctx, part, &lines), 0);
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    const int32_t stride = n_channels * (int32_t)sizeof(float);
    for (int y = y0; y < y0 + h; y += lines) {
        exr_chunk_info_t ci;
        assert_int_equal(exr_write_scanline_chunk_info(ctx, part, y, &ci), 0);
        if (y == y0)
            assert_int_equal(exr_encoding_initialize(ctx, part, &ci, &enc), 0);
        else
            assert_int_equal(exr_encoding_update(ctx, part, &ci, &enc), 0);
        for (int c = 0; c < enc.channel_count; c++) {
            int k = 0;
            while (k < n_channels && strcmp(names[k], enc.channels[c].channel_name) != 0)
                k++;
            assert_true(k < n_channels);
            /* float in, the library converts to the channel's half */
            enc.channels[c].user_data_type = EXR_PIXEL_FLOAT;
            enc.channels[c].user_bytes_per_element = 4;
            enc.channels[c].user_pixel_stride = stride;
            enc.channels[c].user_line_stride = stride * w;
            enc.channels[c].encode_from_ptr =
                (const uint8_t *)(values + (size_t)(ci.start_y - y0) * w * n_channels + k);
        }
        if (y == y0)
            assert_int_equal(exr_encoding_choose_default_routines(ctx, part, &enc), 0);
        assert_int_equal(exr_encoding_run(ctx, part, &enc), 0);
    }
    assert_int_equal(exr_encoding_destroy(ctx, &enc), 0);
    assert_int_equal(exr_finish(&ctx), 0);
}

static void exr_half_file_reads_within_half_precision(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "half.exr", path);
    const int w = 23, h = 17;
    const char *const names[] = {"R", "G", "B", "A", "Y"};
    float *rgbay = malloc((size_t)w * h * 5 * sizeof(float));
    assert_non_null(rgbay);
    for (int i = 0; i < w * h; i++) {
        rgbay[5 * i + 0] = 0.001f + 0.37f * (float)(i % 29) / 3.0f; /* 0.001 .. 3.5 */
        rgbay[5 * i + 1] = 0.25f * (float)(i % 7);                  /* exact in half */
        rgbay[5 * i + 2] = 1.0f / (float)(i + 3);
        /* alpha, and a luminance some programs add beside R, G, B: both must be skipped,
         * not land in a colour */
        rgbay[5 * i + 3] = 0.5f;
        rgbay[5 * i + 4] = 7.0f;
    }
    write_exr_directly(path, w, h, 0, 0, names, 5, EXR_PIXEL_HALF, rgbay);

    Image *img = read_ok(path);
    assert_int_equal(img->width, w);
    assert_int_equal(img->height, h);
    assert_null(img->variance);
    int inexact = 0;
    for (int i = 0; i < w * h; i++) {
        for (int k = 0; k < 3; k++) {
            double want = rgbay[5 * i + k], got = img->rgb[3 * i + k];
            /* round to nearest in half (11 significant bits) errs by at most half an ulp,
             * 2^-11 of the value; every value here is above half's smallest normal 6.1e-5 */
            if (!(fabs(got - want) <= ldexp(fabs(want), -11))) {
                print_error("pixel %d channel %d: %.9g, expected %.9g within half precision\n", i,
                            k, got, want);
                fail();
            }
            inexact += got != want;
        }
        assert_true(img->rgb[3 * i + 1] == rgbay[5 * i + 1]); /* multiples of 0.25 are exact */
    }
    /* the values did go through half: most of the non-dyadic ones changed */
    assert_true(inexact > w * h);
    image_free(img);
    free(rgbay);
}

/* A file with Y alone (a grey EXR) fills R, G and B alike. Its data window starts at
 * (-3, 7), so the rows must be placed relative to the window, across two ZIP chunks. */
static void exr_luminance_only_reads_as_grey(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "grey.exr", path);
    enum { W = 5, H = 20 };
    const char *const names[] = {"Y"};
    float y[W * H];
    for (int i = 0; i < W * H; i++)
        y[i] = (float)i * 0.125f;
    write_exr_directly(path, W, H, -3, 7, names, 1, EXR_PIXEL_FLOAT, y);
    Image *img = read_ok(path);
    assert_int_equal(img->width, W);
    assert_int_equal(img->height, H);
    for (int i = 0; i < W * H; i++)
        for (int k = 0; k < 3; k++)
            assert_true(img->rgb[3 * i + k] == y[i]);
    image_free(img);
}

/* DWA: the C core of OpenEXR 3.1 cannot decode it, so the reader must say so instead of
 * failing deep in the first chunk. The C core cannot write DWA either, so the test writes a
 * ZIP file and changes the one byte of the compression attribute; the reader has to stop at
 * the header, before any chunk. */
static void exr_dwa_fails_cleanly(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "dwa.exr", path);
    static const unsigned char attr[] = "compression\0compression\0\1\0\0\0";
    const unsigned char dwa[] = {8, 9}; /* DWAA, DWAB */
    for (int i = 0; i < 2; i++) {
        Image *img = make_image(8, 40, 0, 7);
        write_ok(img, path, 0.0);
        image_free(img);
        size_t n = 0;
        unsigned char *bytes = slurp(path, &n);
        unsigned char *at = memmem(bytes, n, attr, sizeof attr - 1);
        assert_non_null(at);
        assert_int_equal(at[sizeof attr - 1], EXR_COMPRESSION_ZIP);
        at[sizeof attr - 1] = dwa[i];
        write_bytes(path, bytes, n);
        free(bytes);

        char err[ERR_CAP] = "";
        assert_null(image_read(path, err, sizeof err));
        assert_contains(err, i == 0 ? "DWAA compression" : "DWAB compression");
        assert_contains(err, path);
    }
}

static void bad_files_fail_with_a_message(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP], err[ERR_CAP];

    /* a truncated EXR: the header is fine, the chunks are not all there */
    path_in(f, "truncated.exr", path);
    Image *img = make_image(40, 40, 1, 3);
    write_ok(img, path, 0.0);
    image_free(img);
    size_t n = 0;
    unsigned char *bytes = slurp(path, &n);
    write_bytes(path, bytes, n * 6 / 10);
    err[0] = '\0';
    assert_null(image_read(path, err, sizeof err));
    assert_contains(err, "cannot read");

    /* the magic number, then junk */
    for (size_t i = 4; i < n; i++)
        bytes[i] = (unsigned char)(i * 37);
    write_bytes(path, bytes, n);
    err[0] = '\0';
    assert_null(image_read(path, err, sizeof err));
    assert_contains(err, path);
    free(bytes);

    path_in(f, "empty.exr", path);
    write_bytes(path, "", 0);
    assert_null(image_read(path, err, sizeof err));
    assert_contains(err, "neither an OpenEXR nor a PFM file");

    path_in(f, "missing.exr", path);
    assert_null(image_read(path, err, sizeof err));
    assert_contains(err, "No such file");

    path_in(f, "picture.png", path);
    img = make_image(2, 2, 0, 1);
    write_ok(img, path, 0.0);
    image_free(img);
    assert_null(image_read(path, err, sizeof err));
    assert_contains(err, "PNG is written, not read");
}

/* ---------------------------------------------------------------- PFM */

static void pfm_round_trip_is_exact_and_bottom_row_first(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "round_trip.pfm", path);
    const int sizes[][2] = {{19, 45}, {1, 1}};
    for (size_t s = 0; s < 2; s++) {
        const int w = sizes[s][0], h = sizes[s][1];
        Image *img = make_image(w, h, 0, (uint32_t)(40 + s));
        write_ok(img, path, 0.0);
        Image *back = read_ok(path);
        assert_int_equal(back->width, w);
        assert_int_equal(back->height, h);
        assert_same_floats(back->rgb, img->rgb, (size_t)w * h * 3, "pfm rgb");
        image_free(back);

        /* the bytes themselves: the header, then the bottom row's first pixel, little-endian */
        char header[64];
        int hl = snprintf(header, sizeof header, "PF\n%d %d\n-1.0\n", w, h);
        size_t n = 0;
        unsigned char *bytes = slurp(path, &n);
        assert_int_equal(n, (size_t)hl + (size_t)w * h * 12);
        assert_memory_equal(bytes, header, (size_t)hl);
        const float *bottom_left = img->rgb + (size_t)(h - 1) * w * 3;
        for (int k = 0; k < 3; k++) {
            uint32_t u;
            memcpy(&u, &bottom_left[k], 4);
            const unsigned char *b = bytes + hl + 4 * k;
            assert_int_equal(b[0] | b[1] << 8 | b[2] << 16 | (uint32_t)b[3] << 24, u);
        }
        free(bytes);
        image_free(img);
    }
}

static void put_float(unsigned char *b, float v, int big_endian)
{
    uint32_t u;
    memcpy(&u, &v, 4);
    for (int i = 0; i < 4; i++)
        b[big_endian ? 3 - i : i] = (unsigned char)(u >> (8 * i));
}

static void pfm_grey_written_by_hand(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "grey.pfm", path);
    /* 3x2 grey: the file's first row is the image's bottom row */
    const char header[] = "Pf\n3 2\n-1\n";
    const float file_order[6] = {1.5f, 2.5f, 3.5f, -4.0f, 5e-3f, 6e20f};
    unsigned char bytes[sizeof header - 1 + 24];
    memcpy(bytes, header, sizeof header - 1);
    for (int i = 0; i < 6; i++)
        put_float(bytes + sizeof header - 1 + 4 * i, file_order[i], 0);
    write_bytes(path, bytes, sizeof bytes);

    Image *img = read_ok(path);
    assert_int_equal(img->width, 3);
    assert_int_equal(img->height, 2);
    for (int x = 0; x < 3; x++)
        for (int k = 0; k < 3; k++) {
            assert_true(img->rgb[3 * x + k] == file_order[3 + x]); /* top row */
            assert_true(img->rgb[9 + 3 * x + k] == file_order[x]); /* bottom row */
        }
    image_free(img);
}

static void pfm_big_endian_written_by_hand(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "big.pfm", path);
    /* 2x2 colour, positive scale = big-endian; 0x3f800000 and friends are easy to check */
    const char header[] = "PF\n2 2\n1.0\n";
    float file_order[12];
    for (int i = 0; i < 12; i++)
        file_order[i] = (float)(i + 1) * 0.75f - 3.0f;
    unsigned char bytes[sizeof header - 1 + 48];
    memcpy(bytes, header, sizeof header - 1);
    for (int i = 0; i < 12; i++)
        put_float(bytes + sizeof header - 1 + 4 * i, file_order[i], 1);
    write_bytes(path, bytes, sizeof bytes);

    Image *img = read_ok(path);
    assert_int_equal(img->width, 2);
    assert_int_equal(img->height, 2);
    assert_same_floats(img->rgb, file_order + 6, 6, "top row (the file's second)");
    assert_same_floats(img->rgb + 6, file_order, 6, "bottom row (the file's first)");
    image_free(img);
}

static void pfm_bad_headers_and_short_data(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP], err[ERR_CAP];
    path_in(f, "bad.pfm", path);
    const struct {
        const char *text;
        const char *message;
    } cases[] = {
        {"PF\n0 5\n-1\n", "bad PFM header"},
        {"PF\n3 x\n-1\n", "bad PFM header"},
        {"PX\n3 3\n-1\n", "neither an OpenEXR nor a PFM file"},
        {"Pfx\n3 3\n-1\n", "bad PFM header"},
        {"PF\n2 2\n0\n", "bad PFM scale"},
        {"PF\n2 2\nnan\n", "bad PFM scale"},
        {"PF\n2 2\n-1\n\1\2\3", "truncated"},
        /* 10^10 pixels: refused on size, never allocated */
        {"PF\n100000 100000\n-1\n", "too large"},
        /* a big header with a tiny file: refused on the file's length, never allocated */
        {"PF\n16000 16000\n-1\n", "truncated"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        write_bytes(path, cases[i].text, strlen(cases[i].text));
        err[0] = '\0';
        assert_null(image_read(path, err, sizeof err));
        assert_contains(err, cases[i].message);
    }
}

/* ---------------------------------------------------------------- PNG */

static unsigned char *read_png_rgb(const char *path, int *w, int *h)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    assert_true(png_image_begin_read_from_file(&pi, path));
    pi.format = PNG_FORMAT_RGB;
    unsigned char *buf = malloc(PNG_IMAGE_SIZE(pi));
    assert_non_null(buf);
    assert_true(png_image_finish_read(&pi, NULL, buf, 0, NULL));
    *w = (int)pi.width;
    *h = (int)pi.height;
    png_image_free(&pi);
    return buf;
}

static void png_bytes_are_srgb_of_the_exposed_values(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP];
    path_in(f, "srgb.png", path);
    /* Wanted bytes from IEC 61966-2-1, 255 * (1.055 v^(1/2.4) - 0.055) rounded to nearest:
     * 0.5 -> 187.516 -> 188; 0.25 -> 136.96 -> 137; 0.125 -> 99.09 -> 99;
     * 0.2140 -> 127.489 -> 127 and 0.2141 -> 127.52 -> 128 straddle the rounding point
     * (v = 0.214041 gives 127.5), which tells rounding from truncation; 0.002 is on the
     * linear segment: 12.92 * 0.002 * 255 = 6.59 -> 7. */
    const struct {
        double exposure;
        float value;
        int byte;
    } cases[] = {
        {0, 0.0f, 0},      {0, 1.0f, 255},  {0, 0.5f, 188},     {0, 0.2140f, 127},
        {0, 0.2141f, 128}, {0, 0.25f, 137}, {0, 0.002f, 7},     {0, 2.0f, 255},
        {0, -0.5f, 0},     {0, NAN, 0},     {0, INFINITY, 255}, {0, -INFINITY, 0},
        {1, 0.125f, 137},  {1, 0.25f, 188}, {1, 0.6f, 255},     {-1, 0.5f, 137},
        {-2, 1.0f, 137},   {1, NAN, 0},
    };
    const int n = sizeof cases / sizeof *cases;
    for (int i = 0; i < n; i++) {
        /* the value in one channel of a 3x2 image, the others black or far above white at any
         * exposure used here, so a channel mix-up shows */
        Image *img = image_new(3, 2, 0);
        assert_non_null(img);
        for (int j = 0; j < 18; j++)
            img->rgb[j] = 1e6f;
        img->rgb[3 * 4 + 1] = cases[i].value; /* pixel (1, 1), green */
        img->rgb[3 * 4 + 0] = 0.0f;
        write_ok(img, path, cases[i].exposure);
        int w = 0, h = 0;
        unsigned char *px = read_png_rgb(path, &w, &h);
        assert_int_equal(w, 3);
        assert_int_equal(h, 2);
        if (px[3 * 4 + 1] != cases[i].byte) {
            print_error("value %g at exposure %g gave %d, expected %d\n", (double)cases[i].value,
                        cases[i].exposure, px[3 * 4 + 1], cases[i].byte);
            fail();
        }
        assert_int_equal(px[3 * 4 + 0], 0);
        assert_int_equal(px[3 * 4 + 2], 255);
        assert_int_equal(px[0], 255);
        free(px);
        image_free(img);
    }

    char err[ERR_CAP] = "";
    Image *img = image_new(1, 1, 0);
    assert_int_equal(image_write(img, path, NAN, err, sizeof err), -1);
    assert_contains(err, "exposure");
    image_free(img);
}

/* ---------------------------------------------------------------- failed writes */

static void assert_write_fails(const Image *img, const char *path, const char *message)
{
    char err[ERR_CAP] = "";
    assert_int_equal(image_write(img, path, 0.0, err, sizeof err), -1);
    assert_contains(err, message);
}

static void failed_write_leaves_the_existing_file_untouched(void **state)
{
    const Fixture *f = *state;
    char path[PATH_CAP], sub[PATH_CAP];
    Image *small = make_image(3, 2, 0, 11);
    Image *big = make_image(128, 128, 1, 12); /* noise: 49 KB as PNG, ~400 KB as EXR */

    /* a folder that does not exist */
    path_in(f, "no_such_folder/x.exr", path);
    assert_write_fails(small, path, "No such file");

    /* unknown or missing extension: refused before any file is made */
    path_in(f, "x.tiff", path);
    assert_write_fails(small, path, "unknown image type");
    assert_int_equal(access(path, F_OK), -1);
    path_in(f, "noext", path);
    assert_write_fails(small, path, "unknown image type");

    /* The name is a directory (holding a file): the temporary is written, the rename over
     * the directory fails, and the rename's failure path must remove the temporary and leave
     * the directory and its content alone. */
    path_in(f, "folder.exr", sub);
    assert_int_equal(mkdir(sub, 0755), 0);
    join(sub, "inside.pfm", path);
    write_ok(small, path, 0.0);
    assert_write_fails(small, sub, "cannot replace");
    struct stat st;
    assert_int_equal(stat(sub, &st), 0);
    assert_true(S_ISDIR(st.st_mode));
    assert_int_equal(access(path, R_OK), 0);
    assert_int_equal(count_temporaries(f->dir), 0);

    /* A read-only folder: no temporary can be made beside the file. Root writes there all the
     * same, so as root this part cannot fail a write and is left out; the file size limit
     * below makes the writes themselves fail, which works for root too. */
    path_in(f, "readonly", sub);
    assert_int_equal(mkdir(sub, 0755), 0);
    join(sub, "keep.exr", path);
    write_ok(small, path, 0.0);
    if (geteuid() != 0) {
        size_t n0 = 0, n1 = 0;
        unsigned char *before = slurp(path, &n0);
        assert_int_equal(chmod(sub, 0555), 0);
        assert_write_fails(big, path, "Permission denied");
        assert_int_equal(chmod(sub, 0755), 0);
        unsigned char *after = slurp(path, &n1);
        assert_int_equal(n1, n0);
        assert_memory_equal(after, before, n0);
        free(before);
        free(after);
    } else {
        print_message("# running as root: read-only folder case left out, file size limit used\n");
    }
    assert_int_equal(count_temporaries(sub), 0);

    /* A file size limit (RLIMIT_FSIZE, which binds root as well): the new file cannot be
     * written past 4 KB, so each format's writer fails part way, after its temporary exists
     * and holds data. SIGXFSZ would kill the process; ignored, the write returns EFBIG. */
    const char *const names[] = {"keep.exr", "keep.png", "keep.pfm"};
    for (int i = 0; i < 3; i++) {
        path_in(f, names[i], path);
        write_ok(small, path, 0.0);
        size_t n0 = 0, n1 = 0;
        unsigned char *before = slurp(path, &n0);
        assert_true(n0 < 4096);

        struct rlimit old_limit, limit;
        assert_int_equal(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
        limit = old_limit;
        limit.rlim_cur = 4096;
        void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
        assert_int_equal(setrlimit(RLIMIT_FSIZE, &limit), 0);
        char err[ERR_CAP] = "";
        int rc = image_write(big, path, 0.0, err, sizeof err);
        setrlimit(RLIMIT_FSIZE, &old_limit);
        signal(SIGXFSZ, old_handler);

        assert_int_equal(rc, -1);
        assert_contains(err, "cannot write");
        assert_contains(err, path);
        unsigned char *after = slurp(path, &n1);
        assert_int_equal(n1, n0);
        assert_memory_equal(after, before, n0);
        free(before);
        free(after);
        assert_int_equal(count_temporaries(f->dir), 0);
    }
    image_free(small);
    image_free(big);
}

static void image_new_refuses_bad_sizes(void **state)
{
    (void)state;
    assert_null(image_new(0, 5, 0));
    assert_null(image_new(5, -1, 0));
    assert_null(image_new(INT_MAX, INT_MAX, 0));
    assert_null(image_new(1 << 15, 1 << 14, 1)); /* 2^29 pixels, above IMAGE_MAX_PIXELS */
    Image *img = image_new(4, 3, 1);
    assert_non_null(img);
    for (int i = 0; i < 36; i++) {
        assert_true(img->rgb[i] == 0.0f);
        assert_true(img->variance[i] == 0.0f);
    }
    image_free(img);
    image_free(NULL);
}

/* ---------------------------------------------------------------- comparison */

/* Exact double arithmetic on values of order one: a relative 1e-12 allows for summation
 * order, nothing else. */
#define assert_near(got, want)                                                                     \
    do {                                                                                           \
        double g_ = (got), w_ = (want);                                                            \
        if (!(fabs(g_ - w_) <= 1e-12 * (1.0 + fabs(w_)))) {                                        \
            print_error("%s = %.17g, expected %.17g\n", #got, g_, w_);                             \
            fail();                                                                                \
        }                                                                                          \
    } while (0)

static void compare_matches_a_hand_computation(void **state)
{
    (void)state;
    Image *a = image_new(2, 1, 0), *b = image_new(2, 1, 0);
    assert_non_null(a);
    assert_non_null(b);
    /* all values exact in binary, so the only rounding is in the formulas */
    const float av[6] = {1, 2, 3, 0, 0, 0.5f};
    const float bv[6] = {1, 1, 1, 0, 0.125f, 0};
    memcpy(a->rgb, av, sizeof av);
    memcpy(b->rgb, bv, sizeof bv);
    ImageDiff d;
    char err[ERR_CAP] = "";
    assert_int_equal(image_compare(a, b, &d, err, sizeof err), 0);
    /* a - b = 0, 1, 2, 0, -0.125, 0.5; squares 0, 1, 4, 0, 0.015625, 0.25, sum 5.265625 */
    assert_near(d.rmse, sqrt(5.265625 / 6));
    /* squares over (b^2 + 0.01): 0/1.01, 1/1.01, 4/1.01, 0/0.01, 0.015625/0.025625, 0.25/0.01 */
    assert_near(d.relmse, (5.0 / 1.01 + 0.015625 / 0.025625 + 25.0) / 6);
    assert_near(d.mean_a, 6.5 / 6);
    assert_near(d.mean_b, 3.125 / 6);
    assert_near(d.maxabs, 2.0);

    /* an image against itself: all error zero */
    assert_int_equal(image_compare(b, b, &d, err, sizeof err), 0);
    assert_true(d.rmse == 0 && d.relmse == 0 && d.maxabs == 0);
    image_free(a);
    image_free(b);
}

/* The block statistics, by hand: a 16 x 8 image is two 8 x 8 blocks. a is b except that the
 * first block's red is 1.125 instead of 1, and every pixel of a has variance 1/64, so a block
 * mean's variance is 64 (1/64) / 64^2 = 1/4096. z_rms (the POV-Ray suite's gate) is the rms
 * over 2 blocks x 3 channels of d / sqrt(var + tol^2), tol = 1e-3 |b| + 1e-4: one term
 * 0.125^2 / (1/4096 + 0.0011^2), five zeros. max_block_rel is 0.125 (64 x 0.125 over 64). */
static void compare_block_statistics_by_hand(void **state)
{
    (void)state;
    Image *a = image_new(16, 8, 1), *b = image_new(16, 8, 0);
    assert_non_null(a);
    assert_non_null(b);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 16; x++)
            for (int k = 0; k < 3; k++) {
                size_t i = ((size_t)y * 16 + x) * 3 + k;
                float v = x < 8 ? 1.0f : 2.0f;
                b->rgb[i] = v;
                a->rgb[i] = x < 8 && k == 0 ? 1.125f : v;
                a->variance[i] = 1.0f / 64;
            }
    ImageDiff d;
    char err[ERR_CAP] = "";
    assert_int_equal(image_compare(a, b, &d, err, sizeof err), 0);
    assert_near(d.z_rms, sqrt(0.125 * 0.125 / (1.0 / 4096 + 0.0011 * 0.0011) / 6));
    assert_near(d.max_block_rel, 0.125);
    /* without a variance layer there is no z_rms */
    assert_int_equal(image_compare(b, a, &d, err, sizeof err), 0);
    assert_near(d.z_rms, -1);
    assert_near(d.max_block_rel, 0.125 / 1.125);
    image_free(a);
    image_free(b);
}

static void compare_reports_size_mismatch_and_nan(void **state)
{
    (void)state;
    char err[ERR_CAP] = "";
    ImageDiff d;
    Image *wide = image_new(2, 1, 0), *tall = image_new(1, 2, 0);
    assert_int_equal(image_compare(wide, tall, &d, err, sizeof err), -1);
    assert_string_equal(err, "a is 2x1 but b is 1x2");
    image_free(wide);
    image_free(tall);

    Image *a = image_new(3, 4, 0), *b = image_new(3, 4, 0);
    b->rgb[3 * (2 * 3 + 1) + 2] = NAN; /* pixel (1, 2), blue */
    assert_int_equal(image_compare_named(a, "a.exr", b, "b.exr", &d, err, sizeof err), -1);
    assert_string_equal(err, "b.exr has NaN at pixel (1, 2)");
    a->rgb[3 * (3 * 3 + 2)] = NAN; /* pixel (2, 3): a is checked first */
    assert_int_equal(image_compare_named(a, "a.exr", b, "b.exr", &d, err, sizeof err), -1);
    assert_string_equal(err, "a.exr has NaN at pixel (2, 3)");
    a->rgb[1] = -INFINITY; /* pixel (0, 0), found before the NaN */
    assert_int_equal(image_compare(a, b, &d, err, sizeof err), -1);
    assert_string_equal(err, "a has -Inf at pixel (0, 0)");
    image_free(a);
    image_free(b);
}

/* ---------------------------------------------------------------- POV-Ray's own file */

static void reads_an_exr_that_povray_wrote(void **state)
{
    const Fixture *f = *state;
    char folder[PATH_CAP], path[PATH_CAP], cmd[2 * PATH_CAP + 200];
    snprintf(cmd, sizeof cmd, "command -v '%s' >/dev/null 2>&1", povray_command());
    if (system(cmd) != 0)
        skip(); /* povray is not installed */
    path_in(f, "povray", folder);
    assert_int_equal(mkdir(folder, 0755), 0);
    join(folder, "flat.pov", path);
    const char scene[] = "#version 3.7;\n"
                         "global_settings { assumed_gamma 1.0 }\n"
                         "camera { location <0, 0, -1> look_at <0, 0, 0> }\n"
                         "background { rgb <0.25, 0.5, 0.75> }\n";
    write_bytes(path, scene, strlen(scene));
    snprintf(cmd, sizeof cmd,
             "cd '%s' && '%s' -D +W4 +H3 +FE +Iflat.pov +Oflat.exr >povray.log 2>&1", folder,
             povray_command());
    if (system(cmd) != 0) {
        print_error("povray failed; see %s/povray.log\n", folder);
        fail();
    }
    join(folder, "flat.exr", path);
    Image *img = read_ok(path);
    assert_int_equal(img->width, 4);
    assert_int_equal(img->height, 3);
    /* 0.25, 0.5 and 0.75 are exact in half, and with assumed_gamma 1 POV-Ray writes the
     * background colour unchanged, so the values must be exact */
    const float want[3] = {0.25f, 0.5f, 0.75f};
    for (int i = 0; i < 12; i++)
        for (int k = 0; k < 3; k++)
            if (img->rgb[3 * i + k] != want[k]) {
                print_error("pixel %d channel %d is %.9g, expected %g\n", i, k,
                            (double)img->rgb[3 * i + k], (double)want[k]);
                fail();
            }
    image_free(img);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exr_float_round_trip_is_exact),
        cmocka_unit_test(exr_keeps_the_samples_per_pixel),
        cmocka_unit_test(exr_half_file_reads_within_half_precision),
        cmocka_unit_test(exr_luminance_only_reads_as_grey),
        cmocka_unit_test(exr_dwa_fails_cleanly),
        cmocka_unit_test(bad_files_fail_with_a_message),
        cmocka_unit_test(pfm_round_trip_is_exact_and_bottom_row_first),
        cmocka_unit_test(pfm_grey_written_by_hand),
        cmocka_unit_test(pfm_big_endian_written_by_hand),
        cmocka_unit_test(pfm_bad_headers_and_short_data),
        cmocka_unit_test(png_bytes_are_srgb_of_the_exposed_values),
        cmocka_unit_test(failed_write_leaves_the_existing_file_untouched),
        cmocka_unit_test(image_new_refuses_bad_sizes),
        cmocka_unit_test(compare_matches_a_hand_computation),
        cmocka_unit_test(compare_block_statistics_by_hand),
        cmocka_unit_test(compare_reports_size_mismatch_and_nan),
        cmocka_unit_test(reads_an_exr_that_povray_wrote),
        cmocka_unit_test(exr_keeps_the_sums_bit_for_bit),
        cmocka_unit_test(a_crop_keeps_its_place),
    };
    apply_test_filter();
    return cmocka_run_group_tests_name("image", tests, setup_dir, teardown_dir);
}
