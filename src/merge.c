/* merge.c: see merge.h. Reads the pieces one at a time, checking each against those before it
 * and adding its exact sums into sums of the whole picture; then checks that the regions tile
 * a rectangle with the same samples everywhere, and writes the image of the sums as a render
 * would. */
#include "config.h"

#include "merge.h"

#include <malloc.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"
#include "image.h"
#include "render.h"

enum { EXIT_REFUSED = 2, MAX_RUNS = 4096 };

/* The pieces of one crop window: its samples so far, sorted, touching runs joined. */
typedef struct Group {
    RenderRegion r;
    SampleRun *runs;
    int n_runs;
    const char *path; /* its first piece */
} Group;

typedef struct Merge {
    const MergeOptions *opt;
    char *settings;               /* the first piece's */
    const char *first_path;       /* and its name */
    int width, height;            /* the picture's */
    ExactSum *sums[IMAGE_N_SUMS]; /* the whole picture's, width x height x 3 each */
    Group *groups;
    int n_groups;
} Merge;

/* The message (printf-style) on stderr; the exit status of a refusal. */
static int refuse(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int refuse(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("nullray merge: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    return EXIT_REFUSED;
}

static bool overlaps(const RenderRegion *a, const RenderRegion *b)
{
    return a->x0 < b->x1 && b->x0 < a->x1 && a->y0 < b->y1 && b->y0 < a->y1;
}

static bool same_region(const RenderRegion *a, const RenderRegion *b)
{
    return a->x0 == b->x0 && a->y0 == b->y0 && a->x1 == b->x1 && a->y1 == b->y1;
}

static void region_text(const RenderRegion *r, char *buf, size_t n)
{
    snprintf(buf, n, "%d,%d,%d,%d", r->x0, r->y0, r->x1, r->y1);
}

static int compare_runs(const void *a, const void *b)
{
    return ((const SampleRun *)a)->first - ((const SampleRun *)b)->first;
}

/* Adds runs to the group's, which must not overlap them: false (with the first shared run in
 * *shared) if they do. */
static bool add_runs(Group *g, const SampleRun *runs, int n, SampleRun *shared)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < g->n_runs; j++) {
            int lo = runs[i].first > g->runs[j].first ? runs[i].first : g->runs[j].first;
            int a = runs[i].first + runs[i].count, b = g->runs[j].first + g->runs[j].count;
            int hi = a < b ? a : b;
            if (lo < hi) {
                *shared = (SampleRun){lo, hi - lo};
                return false;
            }
        }
    for (int i = 0; i < n; i++)
        g->runs[g->n_runs++] = runs[i];
    qsort(g->runs, (size_t)g->n_runs, sizeof *g->runs, compare_runs);
    int k = 0;
    for (int i = 1; i < g->n_runs; i++) {
        if (g->runs[k].first + g->runs[k].count == g->runs[i].first)
            g->runs[k].count += g->runs[i].count;
        else
            g->runs[++k] = g->runs[i];
    }
    g->n_runs = k + 1;
    return true;
}

static bool same_runs(const Group *a, const Group *b)
{
    if (a->n_runs != b->n_runs)
        return false;
    for (int i = 0; i < a->n_runs; i++)
        if (a->runs[i].first != b->runs[i].first || a->runs[i].count != b->runs[i].count)
            return false;
    return true;
}

/* The field of a settings string after "; name " (for the sampler and the gamma). */
static const char *setting(const char *settings, const char *name)
{
    char key[64];
    snprintf(key, sizeof key, "; %s ", name);
    const char *at = strstr(settings, key);
    return at ? at + strlen(key) : "";
}

/* One piece: checked against the pieces before it, its sums added. 0, or the exit status. */
static int add_piece(Merge *m, const char *path)
{
    char err[600];
    Image *img = image_read(path, err, sizeof err);
    if (!img) { /* a piece that cannot be read is bad input, as an image compare cannot read */
        fprintf(stderr, "nullray merge: %s\n", err);
        return EXIT_REFUSED;
    }
    int status = 0;
    SampleRun runs[MAX_RUNS];
    int n_runs = img->samples ? sample_runs_parse(img->samples, runs, MAX_RUNS) : -1;
    int total = 0;
    for (int i = 0; i < n_runs; i++)
        total += runs[i].count;
    int width = img->display_width > 0 ? img->display_width : img->width,
        height = img->display_width > 0 ? img->display_height : img->height;
    RenderRegion r = {img->origin_x, img->origin_y, img->origin_x + img->width,
                      img->origin_y + img->height};
    char a[256], b[256], text[64];
    if (!img->sums[0] || !img->settings || !img->samples) {
        status = refuse("'%s' is not a piece: nullray writes one to .exr with --samples, "
                        "--region or --checkpoint",
                        path);
    } else if (n_runs < 0 || total != img->spp) {
        status =
            refuse("'%s': its samples '%s' do not hold its samples per pixel", path, img->samples);
    } else if (!*setting(img->settings, "gamma") || !*setting(img->settings, "sampler")) {
        status = refuse("'%s' is a piece of another version of nullray (its settings: %s)", path,
                        img->settings);
    } else if (!m->settings) {
        m->settings = strdup(img->settings);
        m->first_path = path;
        m->width = width, m->height = height;
        size_t n = (size_t)width * (size_t)height * 3;
        for (int k = 0; k < IMAGE_N_SUMS; k++)
            if (!(m->sums[k] = calloc(n, sizeof(ExactSum))))
                status = 1;
        if (!m->settings || status) {
            fputs("nullray merge: out of memory for the merged sums\n", stderr);
            status = 1;
        }
    } else if (!checkpoint_same_settings(img->settings, m->settings, a, b, sizeof a)) {
        if (checkpoint_other_scene(a, b))
            status = refuse("'%s' and '%s' are renders of different scenes (or of one whose "
                            "files changed between them)",
                            path, m->first_path);
        else
            status =
                refuse("'%s' was rendered with %s, and '%s' with %s", path, a, m->first_path, b);
    } else if (width != m->width || height != m->height || r.x1 > width || r.y1 > height) {
        snprintf(a, sizeof a, "%dx%d", width, height);
        status = refuse("'%s' is a piece of a %s picture, not of the picture of '%s'", path, a,
                        m->first_path);
    }
    Group *g = NULL;
    for (int i = 0; i < m->n_groups && !status; i++) {
        Group *h = &m->groups[i];
        region_text(&r, a, sizeof a);
        region_text(&h->r, b, sizeof b);
        if (same_region(&r, &h->r)) {
            g = h;
        } else if (overlaps(&r, &h->r)) {
            status = refuse("the region %s of '%s' overlaps the region %s of '%s' without being "
                            "the same: merge the pieces of each region first",
                            a, path, b, h->path);
        }
    }
    if (!status && !g) {
        g = &m->groups[m->n_groups++];
        *g = (Group){r, malloc(MAX_RUNS * sizeof(SampleRun)), 0, path};
        if (!g->runs) {
            fputs("nullray merge: out of memory\n", stderr);
            status = 1;
        }
    }
    SampleRun shared;
    if (!status && g->n_runs + n_runs > MAX_RUNS) {
        status = refuse("'%s': the pieces of one region hold more than 4096 runs of samples", path);
    } else if (!status && !add_runs(g, runs, n_runs, &shared)) {
        snprintf(text, sizeof text, "%d:%d", shared.first, shared.count);
        region_text(&r, a, sizeof a);
        status = refuse("'%s' and an earlier piece of the region %s (first '%s') both hold the "
                        "samples %s",
                        path, a, g->path, text);
    }
    if (!status) { /* exact, so the order of the pieces does not matter */
        for (int y = 0; y < img->height; y++)
            for (int x = 0; x < img->width * 3; x++) {
                size_t from = (size_t)y * (size_t)img->width * 3 + (size_t)x,
                       to = ((size_t)(y + r.y0) * (size_t)m->width + (size_t)r.x0) * 3 + (size_t)x;
                for (int k = 0; k < IMAGE_N_SUMS; k++)
                    m->sums[k][to] = exact_add(m->sums[k][to], img->sums[k][from]);
            }
    }
    image_free(img);
    return status;
}

/* After the last piece: every region holds the same samples, and the regions tile their
 * bounding box (into *box). 0, or the exit status. */
static int check_cover(const Merge *m, RenderRegion *box)
{
    *box = m->groups[0].r;
    long long area = 0;
    for (int i = 0; i < m->n_groups; i++) {
        const RenderRegion *r = &m->groups[i].r;
        area += (long long)(r->x1 - r->x0) * (r->y1 - r->y0);
        box->x0 = r->x0 < box->x0 ? r->x0 : box->x0;
        box->y0 = r->y0 < box->y0 ? r->y0 : box->y0;
        box->x1 = r->x1 > box->x1 ? r->x1 : box->x1;
        box->y1 = r->y1 > box->y1 ? r->y1 : box->y1;
        if (!same_runs(&m->groups[i], &m->groups[0])) {
            char a[64], b[64], sa[256], sb[256];
            region_text(r, a, sizeof a);
            region_text(&m->groups[0].r, b, sizeof b);
            sample_runs_format(m->groups[i].runs, m->groups[i].n_runs, sa, sizeof sa);
            sample_runs_format(m->groups[0].runs, m->groups[0].n_runs, sb, sizeof sb);
            return refuse("the region %s holds the samples %s, and the region %s the samples %s: "
                          "every pixel of an image holds the same samples",
                          a, sa, b, sb);
        }
    }
    long long box_area = (long long)(box->x1 - box->x0) * (box->y1 - box->y0);
    if (area != box_area) { /* the regions are disjoint, so their areas add up */
        char a[64];
        region_text(box, a, sizeof a);
        return refuse("the pieces' regions leave %lld pixels of their bounding box %s uncovered: "
                      "merge the missing pieces too",
                      box_area - area, a);
    }
    return 0;
}

/* The sampler a settings string names (it decides how the variance layer is estimated). */
static SamplerKind sampler_of(const char *settings)
{
    return !strncmp(setting(settings, "sampler"), "independent", 11) ? SAMPLER_INDEPENDENT
                                                                     : SAMPLER_SOBOL;
}

/* The merged image of the box, as a render of it writes its file, and its relative standard
 * error; NULL when out of memory. */
static Image *merged_image(Merge *m, const RenderRegion *box, RenderSums *s, double *rel)
{
    int w = box->x1 - box->x0, h = box->y1 - box->y0;
    Image *img = image_new(w, h, 1);
    if (!img)
        return NULL;
    bool whole = w == m->width && h == m->height;
    for (int k = 0; k < IMAGE_N_SUMS; k++) {
        if (whole) { /* the picture's sums are the image's: no copy of 300 MB at 1920 x 1080 */
            img->sums[k] = m->sums[k];
            m->sums[k] = NULL;
            continue;
        }
        if (!(img->sums[k] = calloc((size_t)w * h * 3, sizeof(ExactSum)))) {
            image_free(img);
            return NULL;
        }
        for (int y = 0; y < h; y++)
            memcpy(img->sums[k] + (size_t)y * (size_t)w * 3,
                   m->sums[k] + ((size_t)(y + box->y0) * (size_t)m->width + (size_t)box->x0) * 3,
                   (size_t)w * 3 * sizeof(ExactSum));
    }
    if (!whole) {
        img->display_width = m->width, img->display_height = m->height;
        img->origin_x = box->x0, img->origin_y = box->y0;
    }
    const Group *g = &m->groups[0];
    *s = (RenderSums){
        g->n_runs == 1 ? g->runs[0].first : -1, 0, 0, img->sums[0], img->sums[1], img->sums[2]};
    for (int i = 0; i < g->n_runs; i++) {
        int a = g->runs[i].first, b = a + g->runs[i].count;
        s->passes += g->runs[i].count;
        s->odd += b / 2 - a / 2;
    }
    SamplerKind sampler = sampler_of(m->settings);
    double mean_var;
    render_sums_image(s, sampler, (size_t)w * h * 3, img->rgb, img->variance);
    *rel = render_sums_rel_stderr(s, sampler, (size_t)w * h * 3, &mean_var);
    image_working_to_linear(img, strtod(setting(m->settings, "gamma"), NULL));
    img->spp = s->passes;
    return img;
}

/* What the merge made, and how far it is from a target error. */
static void report(const Merge *m, int n, const Image *img, const RenderSums *s, double rel)
{
    const MergeOptions *opt = m->opt;
    char runs[256];
    sample_runs_format(m->groups[0].runs, m->groups[0].n_runs, runs, sizeof runs);
    /* the error falls as one over the root of the samples */
    double factor = opt->target_error > 0 && rel > 0
                        ? (rel / opt->target_error) * (rel / opt->target_error)
                        : 1;
    bool reached = rel <= opt->target_error;
    int more = reached ? 0 : (int)(s->passes * factor - s->passes + 0.999);
    if (!opt->quiet) {
        fprintf(stderr,
                "nullray merge: %d piece%s into %s: %d x %d pixels, samples %s (%d per pixel), "
                "relative standard error %.4g\n",
                n, n == 1 ? "" : "s", opt->output, img->width, img->height, runs, s->passes, rel);
        if (opt->target_error > 0 && reached)
            fprintf(stderr, "nullray merge: target error %g reached\n", opt->target_error);
        else if (opt->target_error > 0)
            fprintf(stderr,
                    "nullray merge: target error %g not reached: about %d more samples per pixel "
                    "(%.3gx in all) would reach it\n",
                    opt->target_error, more, factor);
        if (m->groups[0].n_runs > 1)
            fprintf(stderr,
                    "nullray merge: warning: the samples %s are not one run: pieces are missing "
                    "between them (the image is still unbiased, but no render continues it)\n",
                    runs);
    }
    if (opt->stats) {
        printf("pieces=%d width=%d height=%d spp=%d samples=%s rel_stderr=%.6g", n, img->width,
               img->height, s->passes, runs, rel);
        if (opt->target_error > 0)
            printf(" target_error=%g reached=%s more_spp=%d", opt->target_error,
                   reached ? "yes" : "no", more);
        putchar('\n');
    }
}

int merge_pieces(const char *const *paths, int n, const MergeOptions *opt)
{
    if (!image_type_known(opt->output)) {
        fprintf(stderr,
                "nullray merge: cannot write '%s': unknown image type (use .exr, .png or .pfm)\n",
                opt->output);
        return 1;
    }
#ifdef M_MMAP_THRESHOLD
    /* Every piece's arrays (350 MB at 1920 x 1080) are allocated and freed in turn: kept in
     * the heap instead of mapped afresh each time, they are not faulted in and zeroed by the
     * kernel for every piece again (a third of a merge's time) */
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
    Merge m = {opt, NULL, NULL, 0, 0, {NULL}, calloc((size_t)n, sizeof(Group)), 0};
    int status = m.groups ? 0 : 1;
    for (int i = 0; i < n && !status; i++)
        status = add_piece(&m, paths[i]);
    RenderRegion box;
    if (!status)
        status = check_cover(&m, &box);
    RenderSums s;
    double rel = 0;
    Image *img = status ? NULL : merged_image(&m, &box, &s, &rel);
    if (!status && !img) {
        fputs("nullray merge: out of memory for the merged image\n", stderr);
        status = 1;
    }
    if (!status) {
        char runs[64], err[600];
        if (opt->keep_sums && image_type_keeps_sums(opt->output)) {
            img->settings = strdup(m.settings);
        } else {
            for (int k = 0; k < IMAGE_N_SUMS; k++)
                free(img->sums[k]), img->sums[k] = NULL;
        }
        /* the samples are said where the file holds sums, or where they are not the first
         * spp samples that a plain render's spp stands for */
        snprintf(runs, sizeof runs, "0:%d", s.passes);
        char *all = malloc(MAX_RUNS * 24);
        if (all)
            sample_runs_format(m.groups[0].runs, m.groups[0].n_runs, all, MAX_RUNS * 24);
        if (all && (img->sums[0] || strcmp(all, runs) != 0))
            img->samples = all;
        else
            free(all);
        if (image_write(img, opt->output, opt->exposure, err, sizeof err) != 0) {
            fprintf(stderr, "nullray merge: %s\n", err);
            status = 1;
        } else {
            report(&m, n, img, &s, rel);
        }
    }
    image_free(img);
    for (int i = 0; i < m.n_groups; i++)
        free(m.groups[i].runs);
    free(m.groups);
    for (int k = 0; k < IMAGE_N_SUMS; k++)
        free(m.sums[k]);
    free(m.settings);
    return status;
}
