/* test_plan_size.c: the size of a plan's search is known before it runs
 * (tdcr_plan_estimate, planner/structure.c). For the oracle
 * (search.exhaustive) the count is exact: it equals the structures the
 * search then scores (plan.n_structure), with and without allow_release,
 * and by hand for m mechanisms and K = 3 steps it is
 * 1 + C(m,2) + C(m,3) + C(m,2) (m-2 + C(m-2,2)) + C(m,3) (m-3 + C(m-3,2)).
 * For the beam it is an upper bound of what the search scores. The size
 * keys are located for messages. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_planner.h"

static const char* src_dir(void) {
  const char* s = getenv("TDCR_SOURCE_DIR");
  return s ? s : ".";
}

static double choose(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; i++) c = c * (n - k + i) / i;
  return k < 0 || k > n ? 0.0 : c;
}

/* plan a goal with a tiny solve budget; the structures are all scored first */
static void compare(const tdcr_robot* r, const char* mech, int steps, int release, int exhaustive,
                    double by_hand) {
  char yaml[1024], err[1024] = "";
  snprintf(yaml, sizeof yaml,
           "robot: %s/configs/robots/ideal-16.yaml\ntarget: {tip_direction: [0.3, 0, 1]}\n"
           "limits: {mechanisms: %s, steps: %d, allow_release: %s}\n"
           "search: {exhaustive: %s, beam_width: 2, max_solves: 40, time_limit_s: 600}\n",
           src_dir(), mech, steps, release ? "true" : "false", exhaustive ? "true" : "false");
  tdcr_goal* g = tdcr_goal_load_string(yaml, "size.yaml", r, err, sizeof err);
  CHECK(g != NULL);
  if (!g) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  tdcr_plan_size z;
  tdcr_plan_estimate(r, g, &z);
  CHECK(z.bytes > z.structures * 1000.0);
  if (by_hand > 0) CHECK(z.structures == by_hand);
  tdcr_plan* p = NULL;
  tdcr_status st = tdcr_plan_run(r, g, NULL, &p, err, sizeof err);
  CHECK(st == TDCR_OK || st == TDCR_ENOPLAN);
  if (p) {
    printf("  %s, %d steps, release %d, %s: estimate %.0f, scored %d\n", mech, steps, release,
           exhaustive ? "oracle" : "beam 2", z.structures, p->n_structure);
    if (exhaustive) {
      CHECK(z.structures == p->n_structure);
    } else {
      CHECK(z.structures >= p->n_structure);
    }
  }
  /* "limits: {mechanisms: MECH, steps: K": the value K; "search: {... max_solves: 40" */
  int col = (int)(strlen("limits: {mechanisms: ") + strlen(mech) + strlen(", steps: ")) + 1;
  CHECK(g->size_line == 3 && g->size_col == col && strcmp(g->size_key, "limits.steps") == 0);
  col = (int)(strlen("search: {exhaustive: ") + strlen(exhaustive ? "true" : "false") +
              strlen(", beam_width: 2, max_solves: ")) +
        1;
  CHECK(g->solves_line == 4 && g->solves_col == col);
  tdcr_plan_destroy(p);
  tdcr_goal_destroy(g);
}

int main(void) {
  gsl_set_error_handler_off();
  char path[1024], err[512];
  snprintf(path, sizeof path, "%s/configs/robots/ideal-16.yaml", src_dir());
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  CHECK(r != NULL);
  if (!r) return check_report("test_plan_size");
  printf("structures of the search, estimated and scored:\n");
  int m = 6;
  double k3 = 1 + choose(m, 2) + choose(m, 3) + choose(m, 2) * (m - 2 + choose(m - 2, 2)) +
              choose(m, 3) * (m - 3 + choose(m - 3, 2));
  compare(r, "[0, 2, 4, 8, 12, 16]", 3, 0, 1, k3);
  compare(r, "[0, 2, 4, 8, 12, 16]", 3, 1, 1, 0);
  compare(r, "[0, 4, 8, 12, 16]", 4, 0, 1, 0);
  compare(r, "[0, 4, 8, 12, 16]", 4, 1, 0, 0);
  compare(r, "[0, 2, 4, 8, 12, 16]", 4, 0, 0, 0);
  tdcr_robot_destroy(r);
  return check_report("test_plan_size");
}
