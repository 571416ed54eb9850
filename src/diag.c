/* diag.c: see diag.h. Prints the include chain, the message, the source line and a caret. */
#include "config.h"

#include "diag.h"

#include <string.h>

static void print_include_chain(FILE *out, const Source *src)
{
    /* outermost first, as compilers do, so the user reads from their own file inwards */
    const Source *chain[64];
    int n = 0;
    for (const Source *s = src; s->includer && n < 64; s = s->includer)
        chain[n++] = s;
    /* a deep chain (an include cycle runs 31 files deep) keeps its two ends */
    for (int i = n - 1; i >= 0; i--) {
        if (n > 8 && i == n - 5) {
            fprintf(out, "... (%d more include levels) ...\n", n - 8);
            i = 3;
        }
        fprintf(out, "In file included from %s:%d:\n", chain[i]->includer->name,
                chain[i]->include_line);
    }
}

static void print_source_line(FILE *out, const Source *src, size_t offset, int col)
{
    if (!src->text || offset > src->len)
        return;
    size_t begin = offset;
    while (begin > 0 && src->text[begin - 1] != '\n')
        begin--;
    size_t end = offset;
    while (end < src->len && src->text[end] != '\n' && src->text[end] != '\r')
        end++;
    /* keep a long line readable: a window of at most 160 bytes around the caret */
    size_t caret = begin + (size_t)(col > 0 ? col - 1 : 0);
    if (caret > end)
        caret = end;
    if (caret - begin > 100)
        begin = caret - 80;
    if (end - begin > 160)
        end = begin + 160;
    fputs("  ", out);
    for (size_t i = begin; i < end; i++) {
        unsigned char c = (unsigned char)src->text[i];
        fputc((c == '\t' || (c >= 0x20 && c < 0x7f)) ? c : '?', out);
    }
    fputs("\n  ", out);
    for (size_t i = begin; i < caret; i++)
        fputc(src->text[i] == '\t' ? '\t' : ' ', out);
    fputs("^\n", out);
}

void diag_vreport(Diag *d, int is_error, const Source *src, size_t offset, int line, int col,
                  const char *fmt, va_list ap)
{
    if (is_error)
        d->errors++;
    else
        d->warnings++;
    if (!d->out || (!is_error && d->quiet_warnings))
        return;
    print_include_chain(d->out, src);
    fprintf(d->out, "%s:%d:%d: %s", src->name, line, col, is_error ? "" : "warning: ");
    vfprintf(d->out, fmt, ap);
    fputc('\n', d->out);
    print_source_line(d->out, src, offset, col);
}

void diag_report(Diag *d, int is_error, const Source *src, size_t offset, int line, int col,
                 const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_vreport(d, is_error, src, offset, line, col, fmt, ap);
    va_end(ap);
}

void diag_plain(Diag *d, const char *fmt, ...)
{
    d->errors++;
    if (!d->out)
        return;
    va_list ap;
    va_start(ap, fmt);
    fputs("nullray: ", d->out);
    vfprintf(d->out, fmt, ap);
    fputc('\n', d->out);
    va_end(ap);
}
