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
    snprintf(buf, n,
             "nullray %s; scene %016llx; size %dx%d; integrator %s; lights %s; max-depth %d; "
             "majorant %s; sampler %s; equiangular %s; seed %llu%s",
             PACKAGE_VERSION, (unsigned long long)scene_identity(scene), r->width, r->height,
             integrator_name(r->integrator),
             scene->light_model == LIGHTS_PHYSICAL ? "physical" : "pov", r->max_depth,
             r->constant_majorant ? "constant" : "grid",
             r->sampler == SAMPLER_SOBOL ? "sobol" : "independent", equi,
             (unsigned long long)r->seed, clock);
}

/* The first field in which two settings differ, as "FIELD A" of a (into buf) and of b. */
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

/* The checkpoint's image, its sums taken over; NULL with the message printed. */
Image *checkpoint_read(const char *path, const char *settings)
{
    char err[512];
    Image *img = image_read(path, err, sizeof err);
    if (!img) {
        fprintf(stderr, "nullray: --resume: %s\n", err);
        return NULL;
    }
    if (!img->sums[0] || !img->settings || img->spp < 1) {
        fprintf(stderr,
                "nullray: cannot resume '%s': it is not a checkpoint (nullray writes one with "
                "--checkpoint, or when a render to .exr is interrupted)\n",
                path);
        image_free(img);
        return NULL;
    }
    if (strcmp(img->settings, settings) != 0) {
        char was[256], now[256];
        first_difference(img->settings, settings, was, now, sizeof was);
        if (!strncmp(was, "scene ", 6) && !strncmp(now, "scene ", 6))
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
    if (!img->variance &&
        !(img->variance = calloc((size_t)img->width * img->height * 3, sizeof *img->variance))) {
        fputs("nullray: out of memory for the image\n", stderr);
        image_free(img);
        return NULL;
    }
    return img;
}

/* The image of the sums so far, with them, under the output's name (atomically). */
static int write_checkpoint(Checkpoint *c, const RenderSums *sums, char *err, size_t err_size)
{
    Image *img = c->img;
    render_sums_image(sums, c->sampler, (size_t)img->width * img->height * 3, img->rgb,
                      img->variance);
    image_working_to_linear(img, c->gamma);
    img->spp = sums->passes;
    if (!img->settings && !(img->settings = strdup(c->settings))) {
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
