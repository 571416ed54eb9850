/* arena.c: see arena.h. Blocks are chained; big requests get a block of their own. */
#include "config.h"

#include "arena.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

struct ArenaBlock {
    ArenaBlock *next;
    size_t size, off;
    max_align_t data[];
};

enum { BLOCK_BYTES = 64 * 1024 };

void *arena_alloc(Arena *a, size_t size)
{
    void *p = arena_alloc_raw(a, size);
    if (p)
        memset(p, 0, size);
    return p;
}

void *arena_alloc_raw(Arena *a, size_t size)
{
    const size_t align = sizeof(max_align_t);
    size = (size + align - 1) / align * align;
    if (size == 0)
        size = align;
    if (a->limit && (a->used + size > a->limit || a->used + size < a->used))
        return NULL;
    ArenaBlock *b = a->head;
    if (!b || b->size - b->off < size) {
        size_t cap = size > BLOCK_BYTES ? size : BLOCK_BYTES;
        b = malloc(sizeof *b + cap);
        if (!b)
            return NULL;
        b->size = cap;
        b->off = 0;
        if (a->head && size > BLOCK_BYTES) { /* keep filling the current block */
            b->next = a->head->next;
            a->head->next = b;
        } else {
            b->next = a->head;
            a->head = b;
        }
    }
    void *p = (char *)b->data + b->off;
    b->off += size;
    a->used += size;
    return p;
}

char *arena_strndup(Arena *a, const char *s, size_t n)
{
    char *d = arena_alloc(a, n + 1);
    if (d) {
        memcpy(d, s, n);
        d[n] = '\0';
    }
    return d;
}

void *arena_memdup(Arena *a, const void *p, size_t size)
{
    void *d = arena_alloc_raw(a, size);
    if (d && size)
        memcpy(d, p, size);
    return d;
}

void arena_free(Arena *a)
{
    for (ArenaBlock *b = a->head, *next; b; b = next) {
        next = b->next;
        free(b);
    }
    a->head = NULL;
    a->used = 0;
}

ArenaMark arena_mark(const Arena *a)
{
    return (ArenaMark){a->head, a->head ? a->head->off : 0, a->used};
}

void arena_release(Arena *a, ArenaMark m)
{
    while (a->head && a->head != m.head) {
        ArenaBlock *b = a->head;
        a->head = b->next;
        free(b);
    }
    if (a->head)
        a->head->off = m.off;
    a->used = m.used;
}
