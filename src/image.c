/* image.c: see image.h. Image memory, the three writers behind one safe-replace step, the two
 * readers behind one sniff of the first bytes, and the comparison the tests rely on.
 *
 * Must never print, exit, or leave a half-written file under the caller's name: every failure
 * is a message in the caller's buffer and a temporary file removed. Reading treats every file
 * as untrusted: sizes from a header are checked against IMAGE_MAX_PIXELS and the file's length
 * before anything is allocated or copied. */
#include "config.h"

#include "image.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <openexr.h>
#include <png.h>
#include <pthread.h>

/* The samples per pixel an EXR holds (Image.spp), and what made it (Image.settings): custom
 * header attributes. */
#define EXR_SPP_ATTR "nullray:spp"
#define EXR_SETTINGS_ATTR "nullray:settings"
#define EXR_SAMPLES_ATTR "nullray:samples"

static void set_err(char *err, size_t err_size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void set_err(char *err, size_t err_size, const char *fmt, ...)
{
    if (!err || err_size == 0)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_size, fmt, ap);
    va_end(ap);
}

/* ---------------------------------------------------------------- memory */

Image *image_new(int width, int height, int with_variance)
{
    if (width < 1 || height < 1 || (int64_t)width * height > IMAGE_MAX_PIXELS)
        return NULL;
    size_t n = (size_t)width * (size_t)height * 3;
    Image *img = calloc(1, sizeof *img);
    if (!img)
        return NULL;
    img->width = width;
    img->height = height;
    img->rgb = calloc(n, sizeof *img->rgb);
    if (with_variance)
        img->variance = calloc(n, sizeof *img->variance);
    if (!img->rgb || (with_variance && !img->variance)) {
        image_free(img);
        return NULL;
    }
    return img;
}

void image_free(Image *img)
{
    if (!img)
        return;
    free(img->rgb);
    free(img->variance);
    for (int i = 0; i < IMAGE_N_SUMS; i++)
        free(img->sums[i]);
    free(img->settings);
    free(img->samples);
    free(img);
}

int image_add_sums(Image *img)
{
    size_t n = (size_t)img->width * (size_t)img->height * 3;
    for (int i = 0; i < IMAGE_N_SUMS; i++)
        if (!img->sums[i] && !(img->sums[i] = calloc(n, sizeof(ExactSum))))
            return -1;
    return 0;
}

static size_t value_count(const Image *img)
{
    return (size_t)img->width * (size_t)img->height * 3;
}

/* A working-space value to linear, and the curve's slope there (for the variance). */
static double working_to_linear(double v, double gamma, double *slope)
{
    if (!(v > 0)) { /* 0, negatives and NaN pass unchanged: no curve is defined there */
        *slope = 1;
        return v;
    }
    if (gamma > 0) {
        *slope = gamma * pow(v, gamma - 1);
        return pow(v, gamma);
    }
    if (v <= 0.04045) {
        *slope = 1 / 12.92;
        return v / 12.92;
    }
    *slope = 2.4 / 1.055 * pow((v + 0.055) / 1.055, 1.4);
    return pow((v + 0.055) / 1.055, 2.4);
}

void image_working_to_linear(Image *img, double gamma)
{
    if (gamma == 1)
        return;
    for (size_t i = 0; i < value_count(img); i++) {
        double slope, v = working_to_linear(img->rgb[i], gamma, &slope);
        img->rgb[i] = (float)v;
        if (img->variance && isfinite(slope))
            img->variance[i] = (float)(img->variance[i] * slope * slope);
    }
}

/* ---------------------------------------------------------------- float bytes */

/* PFM stores IEEE floats in either byte order; going through uint32_t with shifts makes the
 * code the same on any host, with no endianness test to get wrong. */
static float float_from_bytes(const unsigned char *b, int little_endian)
{
    uint32_t u =
        little_endian
            ? (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24
            : (uint32_t)b[3] | (uint32_t)b[2] << 8 | (uint32_t)b[1] << 16 | (uint32_t)b[0] << 24;
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static void float_to_little_endian(float f, unsigned char *b)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    b[0] = (unsigned char)u;
    b[1] = (unsigned char)(u >> 8);
    b[2] = (unsigned char)(u >> 16);
    b[3] = (unsigned char)(u >> 24);
}

/* ---------------------------------------------------------------- safe replace */

typedef enum FileFormat { FORMAT_UNKNOWN, FORMAT_EXR, FORMAT_PNG, FORMAT_PFM } FileFormat;

static FileFormat format_from_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(slash ? slash + 1 : path, '.');
    if (!dot)
        return FORMAT_UNKNOWN;
    if (strcasecmp(dot, ".exr") == 0)
        return FORMAT_EXR;
    if (strcasecmp(dot, ".png") == 0)
        return FORMAT_PNG;
    if (strcasecmp(dot, ".pfm") == 0)
        return FORMAT_PFM;
    return FORMAT_UNKNOWN;
}

typedef struct TempFile {
    char *path;
    FILE *fp;
} TempFile;

/* A new file beside target, ".NAME.PID-N.tmp": in the same folder so that the final rename()
 * is atomic (a rename never crosses file systems), hidden so that a listing during a long
 * write shows no half image, and created with O_EXCL so that two writers never share one.
 * Mode 0666 lets the umask decide, as it would for any new file. */
static int temp_create(TempFile *t, const char *target, char *err, size_t err_size)
{
    const char *slash = strrchr(target, '/');
    int dir_len = slash ? (int)(slash - target) + 1 : 0;
    size_t cap = strlen(target) + 48;
    t->fp = NULL;
    t->path = malloc(cap);
    if (!t->path) {
        set_err(err, err_size, "cannot write '%s': out of memory", target);
        return -1;
    }
    int saved_errno = 0;
    for (int attempt = 0; attempt < 100; attempt++) {
        snprintf(t->path, cap, "%.*s.%s.%ld-%d.tmp", dir_len, target, target + dir_len,
                 (long)getpid(), attempt);
        int fd = open(t->path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            t->fp = fdopen(fd, "wb");
            if (t->fp)
                return 0;
            saved_errno = errno;
            close(fd);
            unlink(t->path);
            break;
        }
        saved_errno = errno;
        if (errno != EEXIST)
            break;
    }
    set_err(err, err_size, "cannot write '%s': %s", target, strerror(saved_errno));
    free(t->path);
    t->path = NULL;
    return -1;
}

static void temp_discard(TempFile *t)
{
    if (t->fp)
        fclose(t->fp);
    unlink(t->path);
    free(t->path);
    t->fp = NULL;
    t->path = NULL;
}

/* Flushed and synced before the rename: after a crash the name must hold either the old file
 * or the whole new one, never an empty file that the rename got to disk before the data. */
static int temp_commit(TempFile *t, const char *target, char *err, size_t err_size)
{
    int saved_errno = 0;
    errno = 0; /* ferror() sets no errno: a stale one must not name the wrong cause */
    if (fflush(t->fp) != 0 || ferror(t->fp) || fsync(fileno(t->fp)) != 0)
        saved_errno = errno ? errno : EIO;
    if (fclose(t->fp) != 0 && !saved_errno)
        saved_errno = errno;
    t->fp = NULL;
    if (!saved_errno && rename(t->path, target) != 0) {
        saved_errno = errno;
        set_err(err, err_size, "cannot replace '%s': %s", target, strerror(saved_errno));
        temp_discard(t);
        return -1;
    }
    if (saved_errno) {
        set_err(err, err_size, "cannot write '%s': %s", target, strerror(saved_errno));
        temp_discard(t);
        return -1;
    }
    free(t->path);
    t->path = NULL;
    return 0;
}

/* ---------------------------------------------------------------- OpenEXR, shared */

/* The file as the OpenEXR callbacks see it: our descriptor, so that the same safe-replace step
 * serves every format, and errno of the first failing call, so that a message can say why
 * ("File too large") and not only that the write failed. */
typedef struct ExrStream {
    int fd;
    int64_t size; /* -1 when unknown */
    int saved_errno;
} ExrStream;

static int64_t exr_stream_write(exr_const_context_t ctxt, void *user, const void *buffer,
                                uint64_t size, uint64_t offset,
                                exr_stream_error_func_ptr_t error_cb)
{
    (void)ctxt;
    (void)error_cb;
    ExrStream *s = user;
    const unsigned char *p = buffer;
    uint64_t done = 0;
    while (done < size) {
        ssize_t n = pwrite(s->fd, p + done, (size_t)(size - done), (off_t)(offset + done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            if (!s->saved_errno)
                s->saved_errno = n < 0 ? errno : EIO;
            return -1;
        }
        done += (uint64_t)n;
    }
    return (int64_t)done;
}

/* A short count at the end of the file is allowed: the library asks for more than it needs
 * near the end and checks sizes itself. */
static int64_t exr_stream_read(exr_const_context_t ctxt, void *user, void *buffer, uint64_t size,
                               uint64_t offset, exr_stream_error_func_ptr_t error_cb)
{
    (void)ctxt;
    (void)error_cb;
    ExrStream *s = user;
    unsigned char *p = buffer;
    uint64_t done = 0;
    while (done < size) {
        ssize_t n = pread(s->fd, p + done, (size_t)(size - done), (off_t)(offset + done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            if (!s->saved_errno)
                s->saved_errno = errno;
            return -1;
        }
        if (n == 0)
            break;
        done += (uint64_t)n;
    }
    return (int64_t)done;
}

static int64_t exr_stream_size(exr_const_context_t ctxt, void *user)
{
    (void)ctxt;
    return ((ExrStream *)user)->size;
}

/* The C core prints to stderr unless given a handler, and image.c never prints. The handler
 * gets no user pointer, and asking the context for one from inside it can deadlock in
 * versions that hold the context's lock while reporting, so the messages are dropped and the
 * caller's message is built from the result code and the step that failed. */
static void exr_quiet(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    (void)ctxt;
    (void)code;
    (void)msg;
}

static exr_context_initializer_t exr_initializer(ExrStream *stream)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_quiet;
    init.user_data = stream;
    init.read_fn = exr_stream_read;
    init.size_fn = exr_stream_size;
    init.write_fn = exr_stream_write;
    return init;
}

static void exr_message(char *err, size_t err_size, const char *verb, const char *path,
                        const char *step, exr_result_t rv, const ExrStream *stream)
{
    if (stream->saved_errno)
        set_err(err, err_size, "cannot %s '%s': %s: %s", verb, path, step,
                strerror(stream->saved_errno));
    else
        set_err(err, err_size, "cannot %s '%s': %s: %s", verb, path, step,
                exr_get_default_error_message(rv));
}

/* The channels nullray writes and reads, and where each lives in an Image. The C core stores
 * channels sorted by name (B, G, R, ...) whatever order they were added in, so the pipelines
 * are always matched by name, never by index. A sums channel is one 32-bit word (0 the lowest)
 * of the 128-bit integers of one component of Image.sums[sums]. */
typedef enum ExrLayer { LAYER_COLOUR, LAYER_VARIANCE, LAYER_SUMS } ExrLayer;
#define EXR_SUMS_WORDS(layer, c, component, k)                                                     \
    {layer "." c ".0", LAYER_SUMS, component, k, 0},                                               \
        {layer "." c ".1", LAYER_SUMS, component, k, 1},                                           \
        {layer "." c ".2", LAYER_SUMS, component, k, 2},                                           \
    {                                                                                              \
        layer "." c ".3", LAYER_SUMS, component, k, 3                                              \
    }
#define EXR_SUMS_CHANNELS(layer, k)                                                                \
    EXR_SUMS_WORDS(layer, "R", 0, k), EXR_SUMS_WORDS(layer, "G", 1, k),                            \
        EXR_SUMS_WORDS(layer, "B", 2, k)
enum { EXR_WORDS = sizeof(ExactSum) / 4 };
static const struct {
    const char *name;
    ExrLayer layer;
    int component;
    int sums, word; /* LAYER_SUMS only */
} EXR_CHANNELS[] = {
    {"R", LAYER_COLOUR, 0, 0, 0},
    {"G", LAYER_COLOUR, 1, 0, 0},
    {"B", LAYER_COLOUR, 2, 0, 0},
    {"variance.R", LAYER_VARIANCE, 0, 0, 0},
    {"variance.G", LAYER_VARIANCE, 1, 0, 0},
    {"variance.B", LAYER_VARIANCE, 2, 0, 0},
    EXR_SUMS_CHANNELS("nullray.sum", 0),
    EXR_SUMS_CHANNELS("nullray.sum2", 1),
    EXR_SUMS_CHANNELS("nullray.sumodd", 2),
};
enum {
    EXR_N_CHANNELS = sizeof EXR_CHANNELS / sizeof EXR_CHANNELS[0],
    EXR_FIRST_SUMS = 6 /* the index of the first sums channel */
};
_Static_assert(EXR_N_CHANNELS == EXR_FIRST_SUMS + IMAGE_N_SUMS * 3 * EXR_WORDS,
               "every sums channel listed");
/* An integer's words in memory: the sums channels store them lowest first whatever the host. */
static const int HOST_IS_BIG_ENDIAN = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

/* Where a channel's values start in img (NULL: the image has no such layer), and the bytes
 * from one pixel's value to the next. */
static uint8_t *exr_channel_data(const Image *img, int i, int32_t *pixel_stride)
{
    int c = EXR_CHANNELS[i].component;
    switch (EXR_CHANNELS[i].layer) {
    case LAYER_COLOUR:
    case LAYER_VARIANCE: {
        float *layer = EXR_CHANNELS[i].layer == LAYER_COLOUR ? img->rgb : img->variance;
        *pixel_stride = 3 * (int32_t)sizeof(float);
        return layer ? (uint8_t *)(layer + c) : NULL;
    }
    case LAYER_SUMS: {
        ExactSum *sums = img->sums[EXR_CHANNELS[i].sums];
        int word = HOST_IS_BIG_ENDIAN ? EXR_WORDS - 1 - EXR_CHANNELS[i].word : EXR_CHANNELS[i].word;
        *pixel_stride = 3 * (int32_t)sizeof(ExactSum);
        return sums ? (uint8_t *)(sums + c) + 4 * word : NULL;
    }
    }
    return NULL;
}

static bool exr_has_sums(const Image *img)
{
    for (int k = 0; k < IMAGE_N_SUMS; k++)
        if (!img->sums[k])
            return false;
    return true;
}

static int exr_channel_index(const char *name)
{
    for (int i = 0; i < EXR_N_CHANNELS; i++)
        if (strcmp(EXR_CHANNELS[i].name, name) == 0)
            return i;
    return -1;
}

/* ---------------------------------------------------------------- OpenEXR, write */

static int write_exr(const Image *img, int fd, const char *path, char *err, size_t err_size)
{
    const int w = img->width, h = img->height;
    const bool with_sums = exr_has_sums(img);
    if (w > INT32_MAX / (3 * (int32_t)sizeof(ExactSum))) {
        set_err(err, err_size, "cannot write '%s': %d pixels is too wide for one OpenEXR line",
                path, w);
        return -1;
    }
    ExrStream stream = {fd, -1, 0};
    exr_context_initializer_t init = exr_initializer(&stream);
    exr_context_t ctx = NULL;
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    int have_enc = 0, part = 0;
    int32_t lines = 0;
    const char *step = "opening";
    /* EXR_WRITE_FILE_DIRECTLY: our write_fn writes to the temporary file, so the library's
     * own temporary-file mode has nothing to do. */
    exr_result_t rv = exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init);
    if (rv != EXR_ERR_SUCCESS)
        goto done;
    step = "header";
    rv = exr_add_part(ctx, "rgb", EXR_STORAGE_SCANLINE, &part);
    /* a crop keeps its place in the picture: the data window inside the display window */
    exr_attr_box2i_t data = {.min.x = img->origin_x,
                             .min.y = img->origin_y,
                             .max.x = img->origin_x + w - 1,
                             .max.y = img->origin_y + h - 1};
    exr_attr_box2i_t display = data;
    if (img->display_width > 0)
        display =
            (exr_attr_box2i_t){.max.x = img->display_width - 1, .max.y = img->display_height - 1};
    exr_attr_v2f_t centre = {.x = 0, .y = 0};
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_initialize_required_attr(ctx, part, &display, &data, 1.0f, &centre, 1.0f,
                                          EXR_LINEORDER_INCREASING_Y, EXR_COMPRESSION_ZIP);
    for (int i = 0; i < EXR_N_CHANNELS && rv == EXR_ERR_SUCCESS; i++) {
        ExrLayer layer = EXR_CHANNELS[i].layer;
        if ((layer == LAYER_VARIANCE && !img->variance) || (layer == LAYER_SUMS && !with_sums))
            continue;
        /* the perceptual flag steers only the lossy B44 codecs; colour is "logarithmic"
         * (perceptual) by OpenEXR's convention, the rest is plain data */
        rv = exr_add_channel(
            ctx, part, EXR_CHANNELS[i].name, layer == LAYER_SUMS ? EXR_PIXEL_UINT : EXR_PIXEL_FLOAT,
            layer == LAYER_COLOUR ? EXR_PERCEPTUALLY_LOGARITHMIC : EXR_PERCEPTUALLY_LINEAR, 1, 1);
    }
    if (rv == EXR_ERR_SUCCESS && img->spp > 0)
        rv = exr_attr_set_int(ctx, part, EXR_SPP_ATTR, img->spp);
    if (rv == EXR_ERR_SUCCESS && img->settings)
        rv = exr_attr_set_string(ctx, part, EXR_SETTINGS_ATTR, img->settings);
    if (rv == EXR_ERR_SUCCESS && img->samples)
        rv = exr_attr_set_string(ctx, part, EXR_SAMPLES_ATTR, img->samples);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_write_header(ctx);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_scanlines_per_chunk(ctx, part, &lines);
    if (rv != EXR_ERR_SUCCESS)
        goto done;
    step = "pixels";
    for (int y = data.min.y; y <= data.max.y; y += lines) {
        exr_chunk_info_t ci;
        rv = exr_write_scanline_chunk_info(ctx, part, y, &ci);
        if (rv != EXR_ERR_SUCCESS)
            goto done;
        if (have_enc) {
            rv = exr_encoding_update(ctx, part, &ci, &enc);
        } else {
            rv = exr_encoding_initialize(ctx, part, &ci, &enc);
            have_enc = rv == EXR_ERR_SUCCESS;
        }
        if (rv != EXR_ERR_SUCCESS)
            goto done;
        for (int c = 0; c < enc.channel_count; c++) {
            exr_coding_channel_info_t *ch = &enc.channels[c];
            int i = exr_channel_index(ch->channel_name);
            int32_t stride = 0;
            const uint8_t *src = i < 0 ? NULL : exr_channel_data(img, i, &stride);
            if (!src) { /* cannot happen: we added every channel there is */
                rv = EXR_ERR_INCORRECT_PART;
                goto done;
            }
            bool word = EXR_CHANNELS[i].layer == LAYER_SUMS;
            ch->user_data_type = word ? EXR_PIXEL_UINT : EXR_PIXEL_FLOAT;
            ch->user_bytes_per_element = 4;
            ch->user_pixel_stride = stride;
            ch->user_line_stride = stride * w;
            ch->encode_from_ptr =
                src + (size_t)(ci.start_y - data.min.y) * (size_t)w * (size_t)stride;
        }
        if (y == data.min.y)
            rv = exr_encoding_choose_default_routines(ctx, part, &enc);
        if (rv == EXR_ERR_SUCCESS)
            rv = exr_encoding_run(ctx, part, &enc);
        if (rv != EXR_ERR_SUCCESS)
            goto done;
    }
    step = "chunk table";
done:
    if (have_enc)
        exr_encoding_destroy(ctx, &enc);
    if (ctx) {
        /* exr_finish writes the chunk offset table, so its result matters as much as the
         * pixels' */
        exr_result_t finish_rv = exr_finish(&ctx);
        if (rv == EXR_ERR_SUCCESS)
            rv = finish_rv;
    }
    if (rv != EXR_ERR_SUCCESS) {
        exr_message(err, err_size, "write", path, step, rv, &stream);
        return -1;
    }
    return 0;
}

/* ---------------------------------------------------------------- OpenEXR, read */

/* Where channel name goes in img, or NULL to skip it (alpha, depth, anything else). With grey
 * set, Y fills the red slot (copied to green and blue afterwards) and R, G, B are ignored, so
 * that a stray R beside Y cannot overwrite it. */
static uint8_t *exr_destination(Image *img, const char *name, int grey, int32_t *stride)
{
    if (grey && strcmp(name, "Y") == 0) {
        *stride = 3 * (int32_t)sizeof(float);
        return (uint8_t *)img->rgb;
    }
    int i = exr_channel_index(name);
    if (i < 0 || (grey && EXR_CHANNELS[i].layer == LAYER_COLOUR))
        return NULL;
    return exr_channel_data(img, i, stride);
}

static const char *exr_compression_name(exr_compression_t c)
{
    static const char *const names[] = {"NONE",  "RLE", "ZIPS", "ZIP",  "PIZ",
                                        "PXR24", "B44", "B44A", "DWAA", "DWAB"};
    return (unsigned)c < sizeof names / sizeof *names ? names[c] : "unknown";
}

/* What the header says, once checked: the data window, the rows per chunk, and which of our
 * channels are there. */
typedef struct ExrLayout {
    exr_attr_box2i_t window, display;
    int width, height;
    int32_t lines;
    exr_compression_t compression;
    int grey;          /* no full R, G, B: Y alone fills all three */
    int with_variance; /* variance.R, .G and .B all present */
    int with_sums;     /* every sums channel present */
} ExrLayout;

/* 0, or -1 with a message (when *rv is still EXR_ERR_SUCCESS) or a failed library call's code
 * in *rv. */
static int exr_check_header(exr_context_t ctx, const char *path, ExrLayout *lay, exr_result_t *rv,
                            char *err, size_t err_size)
{
    exr_storage_t storage = EXR_STORAGE_SCANLINE;
    const exr_attr_chlist_t *channels = NULL;
    *rv = exr_get_storage(ctx, 0, &storage);
    if (*rv == EXR_ERR_SUCCESS)
        *rv = exr_get_compression(ctx, 0, &lay->compression);
    if (*rv == EXR_ERR_SUCCESS)
        *rv = exr_get_data_window(ctx, 0, &lay->window);
    if (*rv == EXR_ERR_SUCCESS)
        *rv = exr_get_display_window(ctx, 0, &lay->display);
    if (*rv == EXR_ERR_SUCCESS)
        *rv = exr_get_channels(ctx, 0, &channels);
    if (*rv != EXR_ERR_SUCCESS)
        return -1;
    /* before anything scanline-only: those calls fail on tiles with a less helpful message */
    if (storage != EXR_STORAGE_SCANLINE) {
        set_err(err, err_size, "cannot read '%s': only scanline OpenEXR images are read, not %s",
                path, storage == EXR_STORAGE_TILED ? "tiled ones" : "deep data");
        return -1;
    }
    /* The 3.1 C core has no DWA decoder at all (EXR_ERR_FEATURE_NOT_IMPLEMENTED deep in the
     * first chunk); say so up front, with the way out. */
    if (lay->compression == EXR_COMPRESSION_DWAA || lay->compression == EXR_COMPRESSION_DWAB) {
        set_err(err, err_size,
                "cannot read '%s': it uses %s compression, which the OpenEXR C library (3.1) "
                "cannot decode; save it again with ZIP or PIZ compression",
                path, exr_compression_name(lay->compression));
        return -1;
    }
    *rv = exr_get_scanlines_per_chunk(ctx, 0, &lay->lines);
    if (*rv != EXR_ERR_SUCCESS)
        return -1;
    const exr_attr_box2i_t *dw = &lay->window;
    int64_t w = (int64_t)dw->max.x - dw->min.x + 1, h = (int64_t)dw->max.y - dw->min.y + 1;
    if (w < 1 || h < 1 || w * h > IMAGE_MAX_PIXELS || w > INT32_MAX / 24 || lay->lines < 1) {
        set_err(err, err_size, "cannot read '%s': bad or too large data window %lldx%lld", path,
                (long long)w, (long long)h);
        return -1;
    }
    lay->width = (int)w;
    lay->height = (int)h;

    int found[EXR_N_CHANNELS] = {0}, found_y = 0;
    for (int i = 0; i < channels->num_channels; i++) {
        const exr_attr_chlist_entry_t *e = &channels->entries[i];
        int k = exr_channel_index(e->name.str);
        int is_y = strcmp(e->name.str, "Y") == 0;
        if (k < 0 && !is_y)
            continue;
        if (k >= 0 && EXR_CHANNELS[k].layer == LAYER_SUMS) {
            if (e->pixel_type != EXR_PIXEL_UINT) {
                set_err(err, err_size,
                        "cannot read '%s': channel %s must hold 32-bit words (UINT), the halves "
                        "of a checkpoint's sums",
                        path, e->name.str);
                return -1;
            }
        } else if (e->pixel_type != EXR_PIXEL_HALF && e->pixel_type != EXR_PIXEL_FLOAT) {
            set_err(err, err_size,
                    "cannot read '%s': channel %s holds 32-bit integers, not half or float", path,
                    e->name.str);
            return -1;
        }
        if (e->x_sampling != 1 || e->y_sampling != 1) {
            set_err(err, err_size, "cannot read '%s': channel %s is subsampled", path, e->name.str);
            return -1;
        }
        if (is_y)
            found_y = 1;
        else
            found[k] = 1;
    }
    lay->grey = !(found[0] && found[1] && found[2]);
    if (lay->grey && !found_y) {
        set_err(err, err_size, "cannot read '%s': it has no R, G and B channels (nor Y)", path);
        return -1;
    }
    lay->with_variance = found[3] && found[4] && found[5];
    lay->with_sums = 1;
    for (int i = EXR_FIRST_SUMS; i < EXR_N_CHANNELS; i++)
        lay->with_sums &= found[i];
    return 0;
}

/* Every chunk of the part into img, which has the layout's size. */
/* The chunks first, first + step, ... of the part into img, which has the layout's size. One
 * decoding pipeline of its own: the C core decodes different chunks of one context from
 * different threads. */
typedef struct ExrDecodeJob {
    exr_context_t ctx;
    const ExrLayout *lay;
    Image *img;
    int first, step;
    exr_result_t rv;
} ExrDecodeJob;

static void *exr_decode_chunks(void *arg)
{
    ExrDecodeJob *job = arg;
    const ExrLayout *lay = job->lay;
    exr_context_t ctx = job->ctx;
    const exr_attr_box2i_t *dw = &lay->window;
    const size_t w = (size_t)lay->width;
    exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
    int have_dec = 0, chosen = 0;
    exr_result_t rv = EXR_ERR_SUCCESS;
    for (int64_t y = dw->min.y + (int64_t)job->first * lay->lines;
         y <= dw->max.y && rv == EXR_ERR_SUCCESS; y += (int64_t)job->step * lay->lines) {
        exr_chunk_info_t ci;
        rv = exr_read_scanline_chunk_info(ctx, 0, (int)y, &ci);
        if (rv != EXR_ERR_SUCCESS)
            break;
        /* the decoder writes ci.height full rows from ci.start_y: both must lie inside the
         * image, whatever the file claims */
        if (ci.start_y < dw->min.y || ci.height < 1 || ci.width != lay->width ||
            (int64_t)ci.start_y + ci.height - 1 > dw->max.y) {
            rv = EXR_ERR_CORRUPT_CHUNK;
            break;
        }
        if (have_dec) {
            rv = exr_decoding_update(ctx, 0, &ci, &dec);
        } else {
            rv = exr_decoding_initialize(ctx, 0, &ci, &dec);
            have_dec = rv == EXR_ERR_SUCCESS;
        }
        if (rv != EXR_ERR_SUCCESS)
            break;
        size_t row = (size_t)(ci.start_y - dw->min.y);
        for (int c = 0; c < dec.channel_count; c++) {
            exr_coding_channel_info_t *ch = &dec.channels[c];
            int32_t stride = 0;
            uint8_t *dst = exr_destination(job->img, ch->channel_name, lay->grey, &stride);
            if (!dst) {
                ch->decode_to_ptr = NULL; /* skipped: alpha, depth, ... */
                continue;
            }
            /* the library converts half to float when asked for 4-byte floats; the sums'
             * words are UINT in the file (exr_check_header) and stay so */
            ch->user_data_type = ch->data_type == EXR_PIXEL_UINT ? EXR_PIXEL_UINT : EXR_PIXEL_FLOAT;
            ch->user_bytes_per_element = 4;
            ch->user_pixel_stride = stride;
            ch->user_line_stride = stride * (int32_t)w;
            ch->decode_to_ptr = dst + row * w * (size_t)stride;
        }
        if (!chosen) {
            rv = exr_decoding_choose_default_routines(ctx, 0, &dec);
            chosen = 1;
        }
        if (rv == EXR_ERR_SUCCESS)
            rv = exr_decoding_run(ctx, 0, &dec);
    }
    if (have_dec)
        exr_decoding_destroy(ctx, &dec);
    job->rv = rv;
    return NULL;
}

/* Every chunk of the part into img: decompression is most of a large file's reading (a
 * merge's pieces), so the chunks are shared by up to EXR_DECODE_THREADS threads. */
enum { EXR_DECODE_THREADS = 8 };
static exr_result_t exr_decode_rows(exr_context_t ctx, const ExrLayout *lay, Image *img)
{
    const size_t w = (size_t)lay->width;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    int chunks = (lay->height + lay->lines - 1) / lay->lines;
    int n = cores < 1 ? 1 : cores > EXR_DECODE_THREADS ? EXR_DECODE_THREADS : (int)cores;
    if (n > chunks / 4) /* small images: threads cost more than they save */
        n = chunks / 4 > 1 ? chunks / 4 : 1;
    ExrDecodeJob jobs[EXR_DECODE_THREADS];
    pthread_t tid[EXR_DECODE_THREADS];
    int started = 1;
    for (int t = 0; t < n; t++)
        jobs[t] = (ExrDecodeJob){ctx, lay, img, t, n, EXR_ERR_SUCCESS};
    for (int t = 1; t < n; t++) {
        if (pthread_create(&tid[t], NULL, exr_decode_chunks, &jobs[t]) != 0)
            break;
        started++;
    }
    for (int t = started; t < n; t++) /* threads that could not start: this one does theirs */
        exr_decode_chunks(&jobs[t]);
    exr_decode_chunks(&jobs[0]);
    exr_result_t rv = EXR_ERR_SUCCESS;
    for (int t = 1; t < n; t++) {
        if (t < started)
            pthread_join(tid[t], NULL);
        if (rv == EXR_ERR_SUCCESS)
            rv = jobs[t].rv;
    }
    if (jobs[0].rv != EXR_ERR_SUCCESS)
        rv = jobs[0].rv;
    if (rv == EXR_ERR_SUCCESS && lay->grey) {
        size_t n = w * (size_t)lay->height;
        for (size_t i = 0; i < n; i++)
            img->rgb[3 * i + 1] = img->rgb[3 * i + 2] = img->rgb[3 * i];
    }
    return rv;
}

/* A string attribute's copy, or NULL (not there, not a string, out of memory). */
static char *exr_string_attr(exr_const_context_t ctx, const char *name)
{
    int32_t len = 0;
    const char *value = NULL;
    char *copy = NULL;
    if (exr_attr_get_string(ctx, 0, name, &len, &value) == EXR_ERR_SUCCESS && value && len >= 0 &&
        (copy = malloc((size_t)len + 1))) {
        memcpy(copy, value, (size_t)len);
        copy[len] = '\0';
    }
    return copy;
}

/* A data window that is not the display window is a crop: where it lies in the picture (the
 * display window's corner its origin). One reaching outside the picture is read as a whole
 * picture of its own. */
static void exr_crop(const ExrLayout *lay, Image *img)
{
    const exr_attr_box2i_t *d = &lay->display, *w = &lay->window;
    int64_t dw = (int64_t)d->max.x - d->min.x + 1, dh = (int64_t)d->max.y - d->min.y + 1;
    bool same = d->min.x == w->min.x && d->min.y == w->min.y && d->max.x == w->max.x &&
                d->max.y == w->max.y;
    bool inside = w->min.x >= d->min.x && w->min.y >= d->min.y && w->max.x <= d->max.x &&
                  w->max.y <= d->max.y;
    if (same || !inside || dw * dh > IMAGE_MAX_PIXELS)
        return;
    img->display_width = (int)dw;
    img->display_height = (int)dh;
    img->origin_x = w->min.x - d->min.x;
    img->origin_y = w->min.y - d->min.y;
}

static Image *read_exr(int fd, const char *path, char *err, size_t err_size)
{
    struct stat st;
    ExrStream stream = {fd, -1, 0};
    if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode))
        stream.size = (int64_t)st.st_size;
    exr_context_initializer_t init = exr_initializer(&stream);
    exr_context_t ctx = NULL;
    ExrLayout lay = {0};
    Image *img = NULL;
    const char *step = "header";
    exr_result_t rv = exr_start_read(&ctx, path, &init);
    if (rv == EXR_ERR_SUCCESS && exr_check_header(ctx, path, &lay, &rv, err, err_size) == 0) {
        img = image_new(lay.width, lay.height, lay.with_variance);
        if (!img)
            set_err(err, err_size, "cannot read '%s': out of memory for %dx%d pixels", path,
                    lay.width, lay.height);
        else {
            int32_t spp = 0;
            if (exr_attr_get_int(ctx, 0, EXR_SPP_ATTR, &spp) == EXR_ERR_SUCCESS && spp > 0)
                img->spp = spp;
            img->settings = exr_string_attr(ctx, EXR_SETTINGS_ATTR);
            img->samples = exr_string_attr(ctx, EXR_SAMPLES_ATTR);
            exr_crop(&lay, img);
            step = "pixels";
            if (lay.with_sums && image_add_sums(img) != 0) {
                rv = EXR_ERR_OUT_OF_MEMORY;
                step = "memory for the sums";
            }
            if (rv == EXR_ERR_SUCCESS)
                rv = exr_decode_rows(ctx, &lay, img);
        }
    }
    if (ctx)
        exr_finish(&ctx);
    if (rv == EXR_ERR_FEATURE_NOT_IMPLEMENTED)
        set_err(err, err_size,
                "cannot read '%s': %s compression is not implemented in the OpenEXR C library",
                path, exr_compression_name(lay.compression));
    else if (rv != EXR_ERR_SUCCESS)
        exr_message(err, err_size, "read", path, step, rv, &stream);
    if (rv != EXR_ERR_SUCCESS || !img) {
        image_free(img);
        return NULL;
    }
    return img;
}

/* ---------------------------------------------------------------- PNG */

/* sRGB's transfer curve (IEC 61966-2-1), in double, rounded to nearest. Anything not above 0
 * is black, NaN included: the comparison is false for NaN, which must never reach the cast
 * (undefined behaviour); +Inf clamps to white like any value above 1. */
static unsigned char srgb_byte(float linear, double scale)
{
    double v = (double)linear * scale;
    if (!(v > 0.0))
        return 0;
    if (v >= 1.0)
        return 255;
    double e = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
    return (unsigned char)(e * 255.0 + 0.5);
}

static int write_png(const Image *img, FILE *fp, double exposure, const char *path, char *err,
                     size_t err_size)
{
    if (!isfinite(exposure)) {
        set_err(err, err_size, "cannot write '%s': exposure %g is not a finite number", path,
                exposure);
        return -1;
    }
    size_t n = value_count(img);
    unsigned char *bytes = malloc(n);
    if (!bytes) {
        set_err(err, err_size, "cannot write '%s': out of memory", path);
        return -1;
    }
    const double scale = exp2(exposure);
    for (size_t i = 0; i < n; i++)
        bytes[i] = srgb_byte(img->rgb[i], scale);

    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    pi.width = (png_uint_32)img->width;
    pi.height = (png_uint_32)img->height;
    pi.format = PNG_FORMAT_RGB; /* 8-bit, not linear: libpng stores our bytes as sRGB */
    errno = 0;
    int ok = png_image_write_to_stdio(&pi, fp, 0, bytes, 0, NULL);
    int saved_errno = errno;
    if (!ok)
        set_err(err, err_size, "cannot write '%s': libpng: %s%s%s", path, pi.message,
                saved_errno ? ": " : "", saved_errno ? strerror(saved_errno) : "");
    png_image_free(&pi);
    free(bytes);
    return ok ? 0 : -1;
}

/* ---------------------------------------------------------------- PFM */

/* "PF\nW H\n-1.0\n": a negative scale means little-endian; the raster runs bottom row first. */
static int write_pfm(const Image *img, FILE *fp, const char *path, char *err, size_t err_size)
{
    const int w = img->width, h = img->height;
    unsigned char *row = malloc((size_t)w * 12);
    if (!row) {
        set_err(err, err_size, "cannot write '%s': out of memory", path);
        return -1;
    }
    int ok = fprintf(fp, "PF\n%d %d\n-1.0\n", w, h) > 0;
    for (int r = 0; r < h && ok; r++) {
        const float *src = img->rgb + (size_t)(h - 1 - r) * (size_t)w * 3;
        for (size_t i = 0; i < (size_t)w * 3; i++)
            float_to_little_endian(src[i], row + 4 * i);
        ok = fwrite(row, 12, (size_t)w, fp) == (size_t)w;
    }
    free(row);
    if (!ok)
        set_err(err, err_size, "cannot write '%s': %s", path, strerror(errno ? errno : EIO));
    return ok ? 0 : -1;
}

/* One header field: skip whitespace, take what follows up to the next whitespace character,
 * and consume that one character too: PFM puts exactly one between the scale and the raster,
 * and the raster may itself start with bytes that look like whitespace. */
static int pfm_field(FILE *fp, char *buf, size_t cap)
{
    int c;
    do
        c = getc(fp);
    while (c != EOF && isspace(c));
    size_t n = 0;
    while (c != EOF && !isspace(c)) {
        if (n + 1 >= cap)
            return -1;
        buf[n++] = (char)c;
        c = getc(fp);
    }
    buf[n] = '\0';
    return n > 0 && c != EOF ? 0 : -1;
}

static int parse_dimension(const char *s, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || *end || v < 1 || v > INT32_MAX)
        return -1;
    *out = (int)v;
    return 0;
}

static Image *read_pfm(FILE *fp, const char *path, char *err, size_t err_size)
{
    char magic[8], fw[32], fh[32], fscale[64];
    int w = 0, h = 0;
    if (pfm_field(fp, magic, sizeof magic) || (strcmp(magic, "PF") && strcmp(magic, "Pf")) ||
        pfm_field(fp, fw, sizeof fw) || pfm_field(fp, fh, sizeof fh) ||
        pfm_field(fp, fscale, sizeof fscale) || parse_dimension(fw, &w) ||
        parse_dimension(fh, &h)) {
        set_err(err, err_size, "cannot read '%s': bad PFM header", path);
        return NULL;
    }
    /* only the sign of the scale matters (the byte order); its size is a unit some programs
     * record and none agree on, so the values are taken as they are stored */
    char *end;
    double scale = strtod(fscale, &end);
    if (*end || !isfinite(scale) || scale == 0.0) {
        set_err(err, err_size, "cannot read '%s': bad PFM scale '%s'", path, fscale);
        return NULL;
    }
    const int little_endian = scale < 0.0;
    const int channels = magic[1] == 'F' ? 3 : 1;
    if ((int64_t)w * h > IMAGE_MAX_PIXELS) {
        set_err(err, err_size, "cannot read '%s': %dx%d pixels is too large", path, w, h);
        return NULL;
    }
    /* check the length before allocating: a 20-byte file must not get a gigabyte */
    struct stat st;
    long here = ftell(fp);
    uint64_t need = (uint64_t)w * (uint64_t)h * (uint64_t)channels * 4;
    if (fstat(fileno(fp), &st) == 0 && S_ISREG(st.st_mode) && here >= 0 &&
        (uint64_t)st.st_size - (uint64_t)here < need) {
        set_err(err, err_size,
                "cannot read '%s': truncated: %dx%d pixels need %llu bytes, the "
                "file has %llu after the header",
                path, w, h, (unsigned long long)need,
                (unsigned long long)((uint64_t)st.st_size - (uint64_t)here));
        return NULL;
    }
    Image *img = image_new(w, h, 0);
    unsigned char *row = malloc((size_t)w * (size_t)channels * 4);
    if (!img || !row) {
        set_err(err, err_size, "cannot read '%s': out of memory for %dx%d pixels", path, w, h);
        goto fail;
    }
    for (int r = 0; r < h; r++) {
        if (fread(row, (size_t)channels * 4, (size_t)w, fp) != (size_t)w) {
            set_err(err, err_size, "cannot read '%s': %s", path,
                    ferror(fp) ? strerror(errno) : "truncated pixel data");
            goto fail;
        }
        float *dst = img->rgb + (size_t)(h - 1 - r) * (size_t)w * 3; /* bottom row first */
        for (size_t x = 0; x < (size_t)w; x++)
            for (int k = 0; k < 3; k++)
                dst[3 * x + k] = float_from_bytes(
                    row + 4 * (x * (size_t)channels + (channels == 3 ? (size_t)k : 0)),
                    little_endian);
    }
    free(row);
    return img;
fail:
    free(row);
    image_free(img);
    return NULL;
}

/* ---------------------------------------------------------------- entry points */

int image_type_known(const char *path)
{
    return path && format_from_name(path) != FORMAT_UNKNOWN;
}

int image_type_keeps_sums(const char *path)
{
    return path && format_from_name(path) == FORMAT_EXR;
}

Image *image_uncropped(const Image *img)
{
    if (img->display_width <= 0)
        return NULL;
    Image *whole = image_new(img->display_width, img->display_height, img->variance != NULL);
    if (!whole)
        return NULL;
    whole->spp = img->spp;
    for (int y = 0; y < img->height; y++) {
        size_t from = (size_t)y * (size_t)img->width * 3,
               to =
                   ((size_t)(y + img->origin_y) * (size_t)whole->width + (size_t)img->origin_x) * 3;
        memcpy(whole->rgb + to, img->rgb + from, (size_t)img->width * 3 * sizeof(float));
        if (img->variance)
            memcpy(whole->variance + to, img->variance + from,
                   (size_t)img->width * 3 * sizeof(float));
    }
    return whole;
}

int image_write(const Image *img, const char *path, double exposure, char *err, size_t err_size)
{
    if (!img || !img->rgb || img->width < 1 || img->height < 1 || !path || !*path) {
        set_err(err, err_size, "image_write: no image or no file name");
        return -1;
    }
    FileFormat format = format_from_name(path);
    if (format == FORMAT_UNKNOWN) {
        set_err(err, err_size, "cannot write '%s': unknown image type (use .exr, .png or .pfm)",
                path);
        return -1;
    }
    Image *whole = NULL; /* a crop, for a format without windows: the picture, black outside */
    if (format != FORMAT_EXR && img->display_width > 0) {
        whole = image_uncropped(img);
        if (!whole) {
            set_err(err, err_size, "cannot write '%s': out of memory for %dx%d pixels", path,
                    img->display_width, img->display_height);
            return -1;
        }
        img = whole;
    }
    TempFile t;
    if (temp_create(&t, path, err, err_size) != 0) {
        image_free(whole);
        return -1;
    }
    int rc = -1;
    switch (format) {
    case FORMAT_EXR:
        rc = write_exr(img, fileno(t.fp), path, err, err_size);
        break;
    case FORMAT_PNG:
        rc = write_png(img, t.fp, exposure, path, err, err_size);
        break;
    case FORMAT_PFM:
        rc = write_pfm(img, t.fp, path, err, err_size);
        break;
    case FORMAT_UNKNOWN:
        break;
    }
    image_free(whole);
    if (rc != 0) {
        temp_discard(&t);
        return -1;
    }
    return temp_commit(&t, path, err, err_size);
}

Image *image_read(const char *path, char *err, size_t err_size)
{
    if (!path || !*path) {
        set_err(err, err_size, "image_read: no file name");
        return NULL;
    }
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        set_err(err, err_size, "cannot open '%s': %s", path, strerror(errno));
        return NULL;
    }
    unsigned char magic[4] = {0};
    ssize_t n = pread(fd, magic, sizeof magic, 0);
    if (n < 0) {
        set_err(err, err_size, "cannot read '%s': %s", path, strerror(errno));
        close(fd);
        return NULL;
    }
    static const unsigned char exr_magic[4] = {0x76, 0x2f, 0x31, 0x01};
    static const unsigned char png_magic[4] = {0x89, 'P', 'N', 'G'};
    if (n == 4 && memcmp(magic, exr_magic, 4) == 0) {
        Image *img = read_exr(fd, path, err, err_size);
        close(fd);
        return img;
    }
    if (n >= 2 && magic[0] == 'P' && (magic[1] == 'F' || magic[1] == 'f')) {
        FILE *fp = fdopen(fd, "rb");
        if (!fp) {
            set_err(err, err_size, "cannot read '%s': %s", path, strerror(errno));
            close(fd);
            return NULL;
        }
        Image *img = read_pfm(fp, path, err, err_size);
        fclose(fp);
        return img;
    }
    if (n == 4 && memcmp(magic, png_magic, 4) == 0)
        set_err(err, err_size,
                "cannot read '%s': PNG is written, not read (8 bits lose the "
                "linear values); use OpenEXR or PFM",
                path);
    else
        set_err(err, err_size, "cannot read '%s': neither an OpenEXR nor a PFM file", path);
    close(fd);
    return NULL;
}

/* ---------------------------------------------------------------- comparison */

static int find_non_finite(const Image *img, const char *name, char *err, size_t err_size)
{
    size_t n = value_count(img);
    for (size_t i = 0; i < n; i++) {
        float v = img->rgb[i];
        if (isfinite(v))
            continue;
        size_t pixel = i / 3;
        set_err(err, err_size, "%s has %s at pixel (%d, %d)", name,
                isnan(v) ? "NaN"
                : v > 0  ? "+Inf"
                         : "-Inf",
                (int)(pixel % (size_t)img->width), (int)(pixel / (size_t)img->width));
        return -1;
    }
    return 0;
}

static int compare_doubles(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

int image_compare_named(const Image *a, const char *a_name, const Image *b, const char *b_name,
                        ImageDiff *out, char *err, size_t err_size)
{
    if (!a || !b || !out || !a->rgb || !b->rgb) {
        set_err(err, err_size, "image_compare: missing image");
        return -1;
    }
    if (!a_name)
        a_name = "a";
    if (!b_name)
        b_name = "b";
    if (a->width != b->width || a->height != b->height) {
        set_err(err, err_size, "%s is %dx%d but %s is %dx%d", a_name, a->width, a->height, b_name,
                b->width, b->height);
        return -1;
    }
    if (find_non_finite(a, a_name, err, err_size) || find_non_finite(b, b_name, err, err_size))
        return -1;
    size_t n = value_count(a);
    double sum_sq = 0, sum_rel = 0, sum_a = 0, sum_b = 0, maxabs = 0;
    for (size_t i = 0; i < n; i++) {
        double x = a->rgb[i], y = b->rgb[i], d = x - y;
        sum_sq += d * d;
        /* the 0.01 keeps black reference pixels from dividing by zero while leaving
         * the error relative wherever the reference is bright */
        sum_rel += d * d / (y * y + 0.01);
        sum_a += x;
        sum_b += y;
        if (fabs(d) > maxabs)
            maxabs = fabs(d);
    }
    out->rmse = sqrt(sum_sq / (double)n);
    out->relmse = sum_rel / (double)n;
    out->mean_a = sum_a / (double)n;
    out->mean_b = sum_b / (double)n;
    out->maxabs = maxabs;
    /* the largest relative difference of 8 x 8 block means, where b's block is not black */
    out->max_block_rel = 0;
    out->max_block_abs = 0;
    for (int by = 0; by < a->height; by += 8)
        for (int bx = 0; bx < a->width; bx += 8)
            for (int k = 0; k < 3; k++) {
                double da = 0, db = 0;
                for (int y = by; y < by + 8 && y < a->height; y++)
                    for (int x = bx; x < bx + 8 && x < a->width; x++) {
                        size_t i = ((size_t)y * a->width + x) * 3 + k;
                        da += a->rgb[i];
                        db += b->rgb[i];
                    }
                int m = (fmin(by + 8, a->height) - by) * (fmin(bx + 8, a->width) - bx);
                out->max_block_abs = fmax(out->max_block_abs, fabs(da - db) / m);
                if (db > 1e-3 * 64 * fmax(out->mean_b, 1e-12))
                    out->max_block_rel = fmax(out->max_block_rel, fabs(da - db) / db);
            }
    /* the per-pixel difference most pixels keep to (edges and noise make the rest) */
    size_t n_px = (size_t)a->width * a->height;
    double *px = malloc((n_px ? n_px : 1) * sizeof *px);
    if (!px) {
        set_err(err, err_size, "image_compare: out of memory");
        return -1;
    }
    for (size_t i = 0; i < n_px; i++) {
        double m = 0;
        for (int k = 0; k < 3; k++)
            m = fmax(m, fabs((double)a->rgb[i * 3 + k] - b->rgb[i * 3 + k]));
        px[i] = m;
    }
    qsort(px, n_px, sizeof *px, compare_doubles);
    out->p95_abs = n_px ? px[(size_t)(0.95 * (double)(n_px - 1))] : 0;
    out->p99_abs = n_px ? px[(size_t)(0.99 * (double)(n_px - 1))] : 0;
    free(px);
    out->z_rms = -1;
    if (a->variance) {
        /* over blocks of 8 x 8 pixels: a pixel's own variance estimate is 0 whenever all its
         * samples happened to be 0, a block's almost never is */
        double z2 = 0;
        int blocks = 0;
        for (int by = 0; by < a->height; by += 8)
            for (int bx = 0; bx < a->width; bx += 8)
                for (int k = 0; k < 3; k++) {
                    double da = 0, db = 0, var = 0;
                    int m = 0;
                    for (int y = by; y < by + 8 && y < a->height; y++)
                        for (int x = bx; x < bx + 8 && x < a->width; x++, m++) {
                            size_t i = ((size_t)y * a->width + x) * 3 + k;
                            da += a->rgb[i];
                            db += b->rgb[i];
                            var += fmax(a->variance[i], 0.0);
                        }
                    double d = (da - db) / m, tol = 1e-3 * fabs(db / m) + 1e-4;
                    z2 += d * d / (var / ((double)m * m) + tol * tol);
                    blocks++;
                }
        out->z_rms = sqrt(z2 / blocks);
    }
    return 0;
}

int image_compare(const Image *a, const Image *b, ImageDiff *out, char *err, size_t err_size)
{
    return image_compare_named(a, "a", b, "b", out, err, err_size);
}

/* sRGB-encoded stops of the false-colour ramp, from no error to the top of the scale. */
static const float error_ramp[][3] = {
    {0.00f, 0.00f, 0.00f}, {0.15f, 0.10f, 0.55f}, {0.70f, 0.15f, 0.55f},
    {0.95f, 0.45f, 0.10f}, {1.00f, 0.95f, 0.40f}, {1.00f, 1.00f, 1.00f},
};

static float srgb_to_linear(float c)
{
    return c <= 0.04045f ? c / 12.92f : powf((c + 0.055f) / 1.055f, 2.4f);
}

int image_error_map(const Image *a, const Image *b, Image *out, char *err, size_t err_size)
{
    if (!a || !b || !out || a->width != b->width || a->height != b->height ||
        out->width != a->width || out->height != a->height) {
        set_err(err, err_size, "error image: the images differ in size");
        return -1;
    }
    const int stops = (int)(sizeof error_ramp / sizeof error_ramp[0]);
    size_t pixels = (size_t)a->width * (size_t)a->height;
    for (size_t p = 0; p < pixels; p++) {
        double rel2 = 0;
        for (int k = 0; k < 3; k++) {
            double x = a->rgb[p * 3 + k], y = b->rgb[p * 3 + k], d = x - y;
            rel2 += d * d / (y * y + 0.01); /* the relmse of image_compare, per pixel */
        }
        double rel = sqrt(rel2 / 3);
        /* log scale: 1e-3 and below is black, 1 and above (or not finite) is white */
        double u = isfinite(rel) ? (log10(fmax(rel, 1e-3)) + 3) / 3 : 1;
        u = fmin(fmax(u, 0.0), 1.0) * (stops - 1);
        int i = (int)u < stops - 1 ? (int)u : stops - 2;
        float f = (float)(u - i);
        for (int k = 0; k < 3; k++)
            out->rgb[p * 3 + k] =
                srgb_to_linear(error_ramp[i][k] + f * (error_ramp[i + 1][k] - error_ramp[i][k]));
    }
    return 0;
}
