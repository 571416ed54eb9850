/* font.h: a string's glyph outlines from a TrueType or OpenType font, through FreeType, laid
 * out as POV-Ray's text object lays them out (its truetype.cpp): in units of the font's em,
 * the first glyph's left edge at x = 0, each next one after the previous one's advance plus
 * the pair's kerning plus the scene's offset, the baseline at y = 0.
 *
 * Outlines become scene.h's Segment2 pieces, one SweepPiece per glyph, ready for the sweep
 * shape. Never renders; owns nothing after it returns (the arrays live in the caller's
 * arena). */
#ifndef NR_FONT_H
#define NR_FONT_H

#include "arena.h"
#include "scene.h"

typedef struct TextOutline {
    Segment2 *segments;
    int n_segments;
    SweepPiece *pieces; /* one per glyph with an outline (a space has none) */
    int n_pieces;
    int missing_glyphs; /* characters the font lacks: its .notdef glyph stands in, as in POV-Ray */
} TextOutline;

/* Lays out `text` (UTF-8; a byte that is not UTF-8 is read as Latin-1) in the font at path,
 * each character after the first moved by offset (x and y). Returns NULL, or what went wrong
 * ("cannot read the font ..."). */
const char *font_outline(const char *path, const char *text, double offset_x, double offset_y,
                         Arena *arena, TextOutline *out);

#endif
