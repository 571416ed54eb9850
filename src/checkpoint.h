/* checkpoint.h: what --checkpoint writes and --resume reads. A checkpoint is an EXR image
 * (image.h) that also holds a render's exact sums (Image.sums, render.h's RenderSums) and the
 * settings that made them; since every sample is a function of the seed, its pixel and its
 * pass alone, a render given those sums goes on to the very bytes of one that never stopped.
 * Sits between the command line and the image files: never renders, never parses. */
#ifndef NR_CHECKPOINT_H
#define NR_CHECKPOINT_H

#include <stdbool.h>
#include <stddef.h>

#include "image.h"
#include "parse.h"
#include "render.h"
#include "scene.h"

/* What decides a render's samples besides its pass count, as "; "-separated fields named as
 * their options ("nullray 0.1.0; scene 89ab...; size 96x72; integrator mis; ... seed 0"):
 * nullray's version, the scene's identity (the hash of the text the parser read, continued
 * over the contents of every file handed to a library: meshes, VDB grids, pictures, fonts),
 * the size, the integrator, the lights, the depth, the majorant, the sampler, equiangular
 * sampling, the pixel sampling (--pixel-centres), the seed, the scene's working gamma (which turns
 * the sums into linear values), and the clock and frame when there are any. Neither the samples nor
 * the region: the pieces of one render differ in those alone. */
void checkpoint_settings(const Scene *scene, const RenderOptions *r, const ParseOptions *popt,
                         char *buf, size_t n);

/* Whether two settings strings are the same; if not, the first field that differs, as a and
 * as b have it ("seed 1" and "seed 2"), into a_field and b_field (n bytes each). */
bool checkpoint_same_settings(const char *a, const char *b, char *a_field, char *b_field, size_t n);
/* Whether those fields are the scene's identity (whose hashes say nothing to a person). */
bool checkpoint_other_scene(const char *a_field, const char *b_field);

/* The checkpoint at path, if it is one made under `settings` of this region: its sums (into
 * *sums, the arrays the image's), samples per pixel and a variance layer are there. NULL with
 * the reason on stderr (not a checkpoint, its samples not one run, the first setting that
 * differs, another region). */
Image *checkpoint_read(const char *path, const char *settings, const RenderRegion *region,
                       RenderSums *sums);

/* What an image of these sums records: its samples per pixel, its samples (Image.samples, one
 * run) and, where none are there yet, the settings. false when out of memory. */
bool checkpoint_set_header(Image *img, const RenderSums *sums, const char *settings);

/* Runs of sample indices, as Image.samples writes them ("0:16,32:16"): FIRST:COUNT each. */
typedef struct SampleRun {
    int first, count;
} SampleRun;
/* How many runs text holds (at most max), or -1 when it is not such a list or a run reaches
 * past EXACT_MAX_SAMPLES. */
int sample_runs_parse(const char *text, SampleRun *runs, int max);
void sample_runs_format(const SampleRun *runs, int n, char *buf, size_t size);

/* The periodic writes: a PassCallback (checkpoint_pass) with this as its context. */
typedef struct Checkpoint {
    double every_s, last_s;
    const char *path;
    Image *img; /* the render's sums are img->sums */
    const char *settings;
    double gamma;
    SamplerKind sampler;
    bool quiet, failed;
    PassCallback inner; /* the reporter's, or NULL */
    void *inner_ctx;
} Checkpoint;

/* Runs between passes, every other thread waiting: after inner, when every_s have passed
 * since the last write, writes the image of the sums so far with them to path (atomically).
 * The last pass's image is left to the caller. A failed write is a warning, said once. */
void checkpoint_pass(void *ctx, const PassReport *r);

#endif
