/* signals.c: SIGINT, SIGTERM, SIGHUP and SIGPIPE end the program without
 * leaving a temporary output file behind.
 *
 * An output file that is being written has no name where the file system
 * supports O_TMPFILE (atomic_write.c); it gets one only for the moment
 * between linkat() and rename(). Where it has a name (that moment, or
 * mkstemp's FILE.XXXXXX on file systems without O_TMPFILE), the name is
 * registered here, and the handler unlinks every registered name and ends
 * the process with exit code 128 + the signal number (130 for SIGINT, 143
 * for SIGTERM, 129 for SIGHUP, 141 for SIGPIPE), as a shell reports a
 * program killed by it. SIGPIPE is the reader of a pipe that closed early
 * (`lockplan solve X | head`): the write that finds it closed ends the
 * program at once, silently, as the default action would, but without a
 * named temporary file left (LOCKPLAN_NO_TMPFILE). A signal the parent
 * ignores stays ignored: an ignored SIGPIPE makes that write fail with
 * EPIPE instead ("write failed: Broken pipe", exit 3).
 *
 * The registry is the one piece of process-global mutable state in the
 * program: a signal handler can reach nothing else. Slots are plain
 * pointers published with a volatile sig_atomic_t flag after the string is
 * complete, so the handler only ever sees a finished name; it calls only
 * unlink() and _exit(), which are async-signal-safe.
 */
#define _POSIX_C_SOURCE 200809L

#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "cli_internal.h"

enum { N_SLOT = 16 };

static const char* volatile slot_name[N_SLOT];
static volatile sig_atomic_t slot_used[N_SLOT];

static void on_signal(int sig) {
  for (int i = 0; i < N_SLOT; i++)
    if (slot_used[i] && slot_name[i]) unlink(slot_name[i]);
  _exit(128 + sig);
}

void cli_signals_install(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigfillset(&sa.sa_mask); /* no second handler runs inside the first */
  const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
    struct sigaction old;
    /* a signal ignored by the parent (nohup, a background job's SIGINT) stays ignored */
    if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sigs[i], &sa, NULL);
  }
}

/* Block the handled signals around a change of the registry, so the
 * handler never sees a slot half updated. */
static void block(sigset_t* old) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  sigaddset(&set, SIGPIPE);
  sigprocmask(SIG_BLOCK, &set, old);
}

int cli_signals_track(const char* name) {
  sigset_t old;
  block(&old);
  int got = -1;
  for (int i = 0; i < N_SLOT && got < 0; i++) {
    if (!slot_used[i]) {
      slot_name[i] = name;
      slot_used[i] = 1;
      got = i;
    }
  }
  sigprocmask(SIG_SETMASK, &old, NULL);
  return got;
}

void cli_signals_untrack(int slot) {
  if (slot < 0 || slot >= N_SLOT) return;
  sigset_t old;
  block(&old);
  slot_used[slot] = 0;
  slot_name[slot] = NULL;
  sigprocmask(SIG_SETMASK, &old, NULL);
}
