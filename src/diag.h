/* diag.h: messages about the input, in the one format every tool understands:
 *
 *     In file included from scene.nsc:3:
 *     inc.inc:5:9: what is wrong
 *       sphere { <0,0,0>, <1,1,1> }
 *                         ^
 *
 * Knows sources and positions, nothing of grammar. */
#ifndef NR_DIAG_H
#define NR_DIAG_H

#include <stdarg.h>
#include <stdio.h>

#include "lex.h"

typedef struct Diag {
    FILE *out; /* NULL: count only */
    int errors, warnings;
    int quiet_warnings;
} Diag;

/* is_error selects "file:l:c: msg" (errors) or "file:l:c: warning: msg". */
void diag_vreport(Diag *d, int is_error, const Source *src, size_t offset, int line, int col,
                  const char *fmt, va_list ap);
void diag_report(Diag *d, int is_error, const Source *src, size_t offset, int line, int col,
                 const char *fmt, ...) __attribute__((format(printf, 7, 8)));
/* A message with no position (a file that cannot be opened from the command line, ...). */
void diag_plain(Diag *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#endif
