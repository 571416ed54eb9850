/* checkpoint.c: see checkpoint.h. The settings a checkpoint records, reading one back for
 * --resume, and the periodic writes between passes. */
#include "config.h"

#include "checkpoint.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The scene's identity: the hash of the text the parser read, continued over the contents of
 * every file it handed to a library (a mesh, a VDB grid, a picture, a font). Read only when a
 * checkpoint needs it, since a VDB grid may be large. */
static uint64_t scene_identity(const Scene *scene)
{
    uint64_t h = scene->source_hash;
    unsigned char buf[16384];
    for (const struct SceneFile *f = scene->library_files; f; f = f->next) {
        FILE *fp = fopen(f->path, "rb");
        size_t got;
        while (fp && (got = fread(buf, 1, sizeof buf, fp)) > 0)
            for (size_t i = 0; i < got; i++)
                h = (h ^ buf[i]) * 0x100000001b3ull; /* FNV-1a, as the parser's */
        h = (h ^ (fp && !ferror(fp) ? 0xfe : 0xfd)) * 0x100000001b3ull; /* read, or not */
        if (fp)
            fclose(fp);
    }
    return h;
}

/* What decides a render's samples besides its pass count: a checkpoint records it, and
 * --resume goes on only under the same. "; "-separated fields, each named as its option. */
void checkpoint_settings(const Scene *scene, const RenderOptions *r, const ParseOptions *popt,
                         char *buf, size_t n)
{
    char equi[32] = "default", clock[96] = "";
    if (r->no_equiangular || r->equiangular_samples > 0)
        snprintf(equi, sizeof equi, "%d", r->no_equiangular ? 0 : r->equiangular_samples);
    if (popt->clock_on)
        snprintf(clock, sizeof clock, "; clock %.17g; frame %d", popt->clock, popt->frame_number);
    snprintf(
        buf, n,
        "nullray %s; scene %016llx; size %dx%d; integrator %s; lights %s; max-depth %d; "
        "majorant %s; sampler %s; equiangular %s; pixel %s; guiding %s; adaptive %s; seed %llu; "
        "gamma %.17g%s",
        PACKAGE_VERSION, (unsigned long long)scene_identity(scene), r->width, r->height,
        integrator_name(r->integrator), scene->light_model == LIGHTS_PHYSICAL ? "physical" : "pov",
        r->max_depth, r->constant_majorant ? "constant" : "grid",
        r->sampler == SAMPLER_SOBOL ? "sobol" : "independent", equi,
        r->pixel_centres ? "centre" : "jittered", r->no_guiding ? "off" : "on",
        r->uniform_pixels ? "off" : "on", (unsigned long long)r->seed, scene->assumed_gamma, clock);
}

/* The first field in which two settings differ, as "FIELD A" of a (into fa) and of b. */
static void first_difference(const char *a, const char *b, char *fa, char *fb, size_t n)
{
    for (;;) {
        size_t la = strcspn(a, ";"), lb = strcspn(b, ";");
        if (la != lb || strncmp(a, b, la) != 0 || !a[la] || !b[lb]) {
            snprintf(fa, n, "%.*s", (int)la, a);
            snprintf(fb, n, "%.*s", (int)lb, b);
            return;
        }
        a += la + 1 + (a[la + 1] == ' ');
        b += lb + 1 + (b[lb + 1] == ' ');
    }
}

bool checkpoint_same_settings(const char *a, const char *b, char *a_field, char *b_field, size_t n)
{
    if (!strcmp(a, b))
        return true;
    first_difference(a, b, a_field, b_field, n);
    return false;
}

bool checkpoint_other_scene(const char *a_field, const char *b_field)
{
    return !strncmp(a_field, "scene ", 6) && !strncmp(b_field, "scene ", 6);
}

int sample_runs_parse(const char *text, SampleRun *runs, int max)
{
    int n = 0;
    const char *p = text;
    while (p && *p) {
        char *end;
        long first = strtol(p, &end, 10), count;
        if (end == p || *end != ':' || first < 0)
            return -1;
        p = end + 1;
        count = strtol(p, &end, 10);
        if (end == p || count < 1 || first + count > EXACT_MAX_SAMPLES || n == max)
            return -1;
        runs[n++] = (SampleRun){(int)first, (int)count};
        if (*end == ',')
            end++;
        else if (*end)
            return -1;
        p = end;
    }
    return n > 0 ? n : -1;
}

void sample_runs_format(const SampleRun *runs, int n, char *buf, size_t size)
{
    size_t at = 0;
    buf[0] = '\0';
    for (int i = 0; i < n && at < size; i++)
        at += (size_t)snprintf(buf + at, size - at, "%s%d:%d", i ? "," : "", runs[i].first,
                               runs[i].count);
}

/* The checkpoint's image, its sums taken over; NULL with the message printed. */
Image *checkpoint_read(const char *path, const char *settings, const RenderRegion *region,
                       RenderSums *sums)
{
    char err[512];
    Image *img = image_read(path, err, sizeof err);
    if (!img) {
        fprintf(stderr, "nullray: --resume: %s\n", err);
        return NULL;
    }
    SampleRun run;
    if (!img->sums[0] || !img->settings || img->spp < 1 || !img->samples) {
        fprintf(stderr,
                "nullray: cannot resume '%s': it is not a checkpoint (nullray writes one with "
                "--checkpoint, or when a render to .exr is interrupted)\n",
                path);
        image_free(img);
        return NULL;
    }
    if (sample_runs_parse(img->samples, &run, 1) != 1 || run.count != img->spp) {
        fprintf(stderr,
                "nullray: cannot resume '%s': its samples (%s) are not one run, and a render goes "
                "on from the end of one\n",
                path, img->samples);
        image_free(img);
        return NULL;
    }
    char was[256], now[256];
    if (!checkpoint_same_settings(img->settings, settings, was, now, sizeof was)) {
        if (checkpoint_other_scene(was, now))
            fprintf(stderr,
                    "nullray: cannot resume '%s': it is a render of another scene, or of this "
                    "one before its files changed\n",
                    path);
        else
            fprintf(stderr,
                    "nullray: cannot resume '%s': it was rendered with %s, and this render "
                    "has %s\n",
                    path, was, now);
        image_free(img);
        return NULL;
    }
    int x0 = img->origin_x, y0 = img->origin_y;
    if (x0 != region->x0 || y0 != region->y0 || x0 + img->width != region->x1 ||
        y0 + img->height != region->y1) {
        fprintf(stderr,
                "nullray: cannot resume '%s': it holds the region %d,%d,%d,%d, and this render "
                "is of %d,%d,%d,%d\n",
                path, x0, y0, x0 + img->width, y0 + img->height, region->x0, region->y0, region->x1,
                region->y1);
        image_free(img);
        return NULL;
    }
    if (!img->variance &&
        !(img->variance = calloc((size_t)img->width * img->height * 3, sizeof *img->variance))) {
        fputs("nullray: out of memory for the image\n", stderr);
        image_free(img);
        return NULL;
    }
    *sums = (RenderSums){run.first,    run.count,    (run.first + run.count) / 2 - run.first / 2,
                         img->sums[0], img->sums[1], img->sums[2]};
    return img;
}

bool checkpoint_set_header(Image *img, const RenderSums *sums, const char *settings)
{
    char runs[64];
    SampleRun run = {sums->first, sums->passes};
    sample_runs_format(&run, 1, runs, sizeof runs);
    free(img->samples);
    img->samples = strdup(runs);
    if (!img->settings)
        img->settings = strdup(settings);
    img->spp = sums->passes;
    return img->samples && img->settings;
}

/* The image of the sums so far, with them, under the output's name (atomically). */
static int write_checkpoint(Checkpoint *c, const RenderSums *sums, char *err, size_t err_size)
{
    Image *img = c->img;
    render_sums_image(sums, c->sampler, (size_t)img->width * img->height * 3, img->rgb,
                      img->variance);
    image_working_to_linear(img, c->gamma);
    if (!checkpoint_set_header(img, sums, c->settings)) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    return image_write(img, c->path, 0, err, err_size);
}

/* Run between passes, every other thread waiting: the sums hold still. */
void checkpoint_pass(void *ctx, const PassReport *r)
{
    Checkpoint *c = ctx;
    if (c->inner)
        c->inner(c->inner_ctx, r);
    if (r->last || r->elapsed_s - c->last_s < c->every_s)
        return; /* the last pass's image is written by main, as without checkpoints */
    c->last_s = r->elapsed_s;
    char err[512];
    if (write_checkpoint(c, r->sums, err, sizeof err) != 0 && !c->failed) {
        fprintf(stderr, "\nnullray: warning: checkpoint not written (the render goes on): %s\n",
                err);
        c->failed = true; /* said once; the final write reports for itself */
    }
}
