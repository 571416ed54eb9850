/* interrupt.h: SIGINT and SIGTERM during a render. The signals are blocked in the process's
 * threads and taken by one watcher thread (sigwait), so no handler runs and no global is
 * written: the first one sets the flag the render reads between passes (RenderOptions.
 * interrupt), which then ends after the pass in flight so that the image so far can be
 * written; a second one ends the process at once. Never renders, never writes images. */
#ifndef NR_INTERRUPT_H
#define NR_INTERRUPT_H

#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdbool.h>

typedef struct Interrupt {
    atomic_int signal; /* 0, or the signal that asked the render to stop */
    bool quiet;        /* no message on stderr at the first signal */
    bool running;
    pthread_t watcher;
    sigset_t old_mask;
} Interrupt;

/* Blocks SIGINT and SIGTERM in the calling thread (and so in the threads it starts later)
 * and starts the watcher. False when the thread cannot be started (signals then act as
 * before: they end the process). */
bool interrupt_start(Interrupt *in, bool quiet);
/* Stops the watcher and restores the signal mask; a signal that arrived meanwhile stays in
 * in->signal. */
void interrupt_stop(Interrupt *in);
/* The exit status a shell expects after the signal: 128 + its number. */
int interrupt_status(const Interrupt *in);

#endif
