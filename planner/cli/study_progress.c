/* study_progress.c: what the serial and the MPI runs of `lockplan study`
 * share (cmd_study.c and study_mpi.c call it; it calls neither): the
 * progress line on a terminal and the exit code of a results file that
 * cannot be opened. */
#include <math.h>
#include <stdio.h>

#include "cli_internal.h"
#include "study_cli.h"
#include "tdcr_clock.h"

static void clock_str(char* buf, size_t sz, double s) {
  if (!isfinite(s) || s < 0) {
    snprintf(buf, sz, "?");
  } else if (s < 3600) {
    snprintf(buf, sz, "%dm%02ds", (int)(s / 60), (int)fmod(s, 60));
  } else {
    snprintf(buf, sz, "%dh%02dm", (int)(s / 3600), (int)fmod(s / 60, 60));
  }
}

void study_progress_show(study_progress* p, long done, long total, int force) {
  double t = tdcr_clock_s();
  if (!p->on || (!force && t - p->last < 0.2)) return;
  p->last = t;
  p->shown = 1;
  double rate = (double)(done - p->resumed) / (t - p->t0);
  char left[32];
  clock_str(left, sizeof left, rate > 0 ? (double)(total - done) / rate : (double)NAN);
  fprintf(stderr, "\rlockplan study: %ld/%ld plans (%.1f %%), %.2f plans/s, %s left   ", done,
          total, 100.0 * (double)done / (double)total, rate, left);
}

void study_progress_cb(void* user, long done, long total, const tdcr_study_result* last) {
  (void)last;
  study_progress_show(user, done, total, 0);
}

int study_open_exit(tdcr_status st) {
  /* rows that are not this study's (another fingerprint, another file) are
   * bad input; a file that cannot be read or written, or no memory, is 3 */
  return st == TDCR_EINVAL || st == TDCR_EPARSE ? CLI_EXIT_INPUT : CLI_EXIT_IO;
}
