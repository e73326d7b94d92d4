/* limits.c: the total work a run may ask for, checked before any solving.
 *
 * The loaders cap each list (disks, locks, loads), but not the total: a
 * sequence of 10^5 steps was accepted and took 48 s and 2.9 GB, because the
 * report of every step is kept until it is written. A sequence longer than
 * the step limit is refused with exit 2 and a located message that gives
 * the estimated memory and the option that raises the limit (--max-steps,
 * accepted by every subcommand through cli_args.c).
 *
 * The limit is a process-wide setting of the program, set once while argv is
 * read and read while loading; like the signal registry it lives here and
 * nowhere in the library.
 */
#include <stdio.h>
#include <stdlib.h>

#include "cli_internal.h"

/* About 3 kB per disk and step: the report tree (position, rotation, lengths
 * per disk as jansson objects) measured at 29 kB per step on a 16-disk
 * robot (a 2000-step solve peaks at 60 MB). */
#define BYTES_PER_DISK_STEP 1800.0

static long max_steps = CLI_DEFAULT_MAX_STEPS;

int cli_limit_set_steps(const char* cmd, const char* value) {
  char* end = NULL;
  long v = value ? strtol(value, &end, 10) : 0;
  if (!value || end == value || *end || v < 1) {
    fprintf(stderr, "lockplan %s: --max-steps expects a positive integer, got '%s'\n", cmd,
            value ? value : "");
    return -1;
  }
  max_steps = v;
  return 0;
}

int cli_limit_check_steps(const char* path, const tdcr_sequence* seq, const tdcr_robot* r) {
  if (seq->n_step <= max_steps) return CLI_EXIT_OK;
  double mb = BYTES_PER_DISK_STEP * (double)(r->n_disk + 1) * (double)seq->n_step / 1e6;
  const tdcr_step* first = &seq->step[max_steps];
  fprintf(stderr,
          "%s:%d: steps[%ld]: %d steps exceed the limit of %ld (about %.0f MB of report); "
          "--max-steps %d raises it\n",
          path ? path : "<sequence>", first->line, max_steps, seq->n_step, max_steps, mb,
          seq->n_step);
  return CLI_EXIT_INPUT;
}
