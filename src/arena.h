/* arena.h: bump allocation for data that lives and dies together.
 *
 * The parser puts the whole scene (and, separately, its own temporary state) into arenas, so an
 * error can unwind with longjmp and one arena_free releases everything: nothing leaks and no
 * struct needs its own destructor. Never used on the render hot path. */
#ifndef NR_ARENA_H
#define NR_ARENA_H

#include <stddef.h>

typedef struct ArenaBlock ArenaBlock;

typedef struct Arena {
    ArenaBlock *head;
    size_t used;  /* bytes handed out, for the memory limit */
    size_t limit; /* 0 = no limit */
} Arena;

/* Zeroed memory, aligned for any type; returns NULL only when the limit or malloc fails. */
void *arena_alloc(Arena *a, size_t size);
/* The same, not zeroed: for memory the caller fills at once (copies, grown lists). */
void *arena_alloc_raw(Arena *a, size_t size);
/* A copy of n bytes of s, NUL-terminated. */
char *arena_strndup(Arena *a, const char *s, size_t n);
void *arena_memdup(Arena *a, const void *p, size_t size);
void arena_free(Arena *a);

/* Scratch use: everything allocated after a mark is given back by releasing it (marks nest
 * last in, first out). A big block allocated meanwhile may stay until arena_free. */
typedef struct ArenaMark {
    ArenaBlock *head;
    size_t off, used;
} ArenaMark;

ArenaMark arena_mark(const Arena *a);
void arena_release(Arena *a, ArenaMark m);

#endif
