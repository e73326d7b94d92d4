/* test_study_threads.c: the plans of a study give bit-identical results on
 * one thread and on several, in any order: the same small study (two
 * placements, two sampled targets, objectives none and range: 12 planner
 * runs) is run serially in index order, then on 3 threads taking the plans
 * in reverse order, and every field but the wall time must be equal (==
 * on doubles, so NaN fields must be NaN in both). What this exercises at
 * the same time on separate data: the model (GSL solvers in each plan's
 * tdcr_data), the stiffness module, NLopt (SLSQP, BOBYQA; nlopt_srand is
 * thread-local) and the planner's own state. Also run under
 * ThreadSanitizer by hand (README, section Studies).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_study.h"

typedef struct collect {
  tdcr_study_result* res;
  long n, next, step;
} collect;

static long next_index(void* user) {
  collect* c = user;
  if (c->next < 0 || c->next >= c->n) return -1;
  long i = c->next;
  c->next += c->step;
  return i;
}

static int keep(void* user, const tdcr_study_result* r) {
  collect* c = user;
  c->res[r->index] = *r;
  return 0;
}

/* equal, NaN equal to NaN */
static int same(double a, double b) {
  return a == b || (isnan(a) && isnan(b));
}

static int same_result(const tdcr_study_result* a, const tdcr_study_result* b) {
  return a->index == b->index && a->design == b->design && a->target == b->target &&
         a->objective == b->objective && a->status == b->status && a->reached == b->reached &&
         same(a->worst, b->worst) && same(a->disk_error, b->disk_error) && same(a->cmi6, b->cmi6) &&
         same(a->cmi3, b->cmi3) && same(a->cmi_low, b->cmi_low) && same(a->cmi_high, b->cmi_high) &&
         same(a->range, b->range) && strcmp(a->structure, b->structure) == 0 &&
         strcmp(a->reason, b->reason) == 0 && a->steps == b->steps && a->solves == b->solves &&
         a->stopped_by == b->stopped_by;
}

int main(void) {
  gsl_set_error_handler_off(); /* process-global: before any thread */
  const char* src = getenv("TDCR_SOURCE_DIR");
  char yaml[2048], err[1024] = "";
  snprintf(yaml, sizeof yaml,
           "robot: %s/configs/robots/paper-a.yaml\n"
           "designs: {placements: [[0, 8, 16], [0, 4, 12]]}\n"
           "targets:\n"
           "  sample: {count: 2, seed: 3, shapes: [c, s], gravity: [0, 0, -9.81]}\n"
           "objectives: [none, range]\n"
           "search: {seed: 5, beam_width: 4, refine: 2, max_solves: 3000, time_limit_s: 600}\n",
           src ? src : ".");
  tdcr_study* s = tdcr_study_load_string(yaml, "threads.yaml", err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return check_report("test_study_threads");
  }
  long n = tdcr_study_size(s);
  CHECK(n == 8);
  tdcr_study_result* serial = calloc((size_t)n, sizeof *serial);
  tdcr_study_result* threaded = calloc((size_t)n, sizeof *threaded);
  collect a = {serial, n, 0, 1}, b = {threaded, n, n - 1, -1};
  CHECK(tdcr_study_pool(s, 1, NULL, next_index, keep, &a) == TDCR_OK);
  CHECK(tdcr_study_pool(s, 3, NULL, next_index, keep, &b) == TDCR_OK);
  int reached = 0, ranges = 0;
  for (long i = 0; i < n; i++) {
    CHECK(serial[i].index == i);
    CHECK(same_result(&serial[i], &threaded[i]));
    CHECK(serial[i].status == TDCR_OK);
    /* the solve cap or nothing: no clock involved */
    CHECK(serial[i].stopped_by == NULL || strcmp(serial[i].stopped_by, "max_solves") == 0);
    reached += serial[i].reached;
    if (isfinite(serial[i].range)) {
      ranges++;
      /* the most compliant plan is at least as compliant as the stiffest */
      CHECK(serial[i].range >= 1.0);
      CHECK(serial[i].range == serial[i].cmi_high / serial[i].cmi_low);
    }
  }
  /* the targets are shapes of real sequences: most are reached */
  CHECK(reached >= n / 2);
  CHECK(ranges >= 1);
  free(serial);
  free(threaded);
  tdcr_study_destroy(s);
  return check_report("test_study_threads");
}
