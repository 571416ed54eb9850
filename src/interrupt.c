/* interrupt.c: the signal watcher (see interrupt.h). */
#include "config.h"

#include "interrupt.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

static void say(const char *text)
{
    /* write(2), not stdio: the main thread may be printing progress */
    ssize_t n = write(STDERR_FILENO, text, strlen(text));
    (void)n;
}

static void *watch(void *arg)
{
    Interrupt *in = arg;
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    for (;;) {
        int sig = 0;
        if (sigwait(&set, &sig) != 0)
            continue;
        int expected = 0;
        if (atomic_compare_exchange_strong(&in->signal, &expected, sig)) {
            if (!in->quiet)
                say(sig == SIGINT ? "\nnullray: interrupted (SIGINT): finishing the pass in "
                                    "flight to write the image so far; again to stop at once\n"
                                  : "\nnullray: terminated (SIGTERM): finishing the pass in "
                                    "flight to write the image so far; again to stop at once\n");
            continue;
        }
        say("\nnullray: stopped at once; no image written\n");
        _exit(128 + sig);
    }
    return NULL;
}

bool interrupt_start(Interrupt *in, bool quiet)
{
    atomic_init(&in->signal, 0);
    in->quiet = quiet;
    in->running = false;
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    if (pthread_sigmask(SIG_BLOCK, &set, &in->old_mask) != 0)
        return false;
    if (pthread_create(&in->watcher, NULL, watch, in) != 0) {
        pthread_sigmask(SIG_SETMASK, &in->old_mask, NULL);
        return false;
    }
    in->running = true;
    return true;
}

void interrupt_stop(Interrupt *in)
{
    if (!in->running)
        return;
    pthread_cancel(in->watcher); /* sigwait is a cancellation point */
    pthread_join(in->watcher, NULL);
    in->running = false;
    pthread_sigmask(SIG_SETMASK, &in->old_mask, NULL);
}

int interrupt_status(const Interrupt *in)
{
    int sig = atomic_load(&in->signal);
    return sig ? 128 + sig : 0;
}
