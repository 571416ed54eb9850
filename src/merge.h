/* merge.h: `nullray merge`, the pieces of one render into one image.
 *
 * A piece is an EXR that nullray wrote with its sums (exact.h): a render of a range of sample
 * indices (--samples), of a crop window (--region), or both, or a checkpoint. Since the sums
 * are exact and every sample is a function of the seed, its pixel and its index alone, the
 * pieces of a render merge to the very bytes of one render of all their samples, in any order.
 * Reads and writes images; never parses a scene, never renders. */
#ifndef NR_MERGE_H
#define NR_MERGE_H

#include <stdbool.h>
#include <stdio.h>

typedef struct MergeOptions {
    const char *output;  /* .exr, .png or .pfm */
    double exposure;     /* PNG only, as the renderer's --exposure */
    bool keep_sums;      /* an .exr output keeps the sums, to be merged again or resumed; else it is
                            the image a render of all the samples writes */
    double target_error; /* 0, or say whether the merged image reaches it and, if not, about
                            how many more samples would */
    bool stats;          /* one line of key=value figures on stdout */
    bool quiet;          /* no summary, no warnings */
} MergeOptions;

/* Merges the pieces at paths. Pieces of different scenes or settings, overlapping sample
 * ranges of one region, regions that overlap without being the same, regions holding
 * different samples, or regions that leave part of their bounding box uncovered are refused
 * with a message naming the files, and so is a piece that cannot be read. Returns the exit
 * status: 0, 1 (writing failed, out of memory) or 2 (refused). */
int merge_pieces(const char *const *paths, int n, const MergeOptions *opt);

#endif
