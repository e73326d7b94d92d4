/* study_progress.c: the progress line of `lockplan study` on a terminal
 * (cmd_study.c and study_mpi.c show it; it calls neither). */
#include <math.h>
#include <stdio.h>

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
