/* test_structure.c: lock-sequence structures and their search
 * (planner/structure.c) and the decoupled surrogate (planner/surrogate.c):
 * every generated structure obeys the locking rules and the goal's limits,
 * equivalent structures appear once, the reversed-order form is the one
 * kept, releases appear only when allowed, the beam bounds the count for
 * 8 mechanisms; with gravity and friction off the surrogate fits a shape
 * of the full model closely with nearly the tensions that made it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "model/robot_fixture.h"
#include "check.h"
#include "search_internal.h"

static int has(const int* v, int n, int x) {
  for (int i = 0; i < n; i++)
    if (v[i] == x) return 1;
  return 0;
}

/* Rules: step 1 one lock; later steps keep the previous locks (or, with
 * release, all but one) and add at most two; at least two locks from step
 * 2 on; the lock set changes every step; only allowed mechanisms. */
static int obeys_rules(const tdcr_goal* g, const planner_structure* s) {
  if (s->n_step < 1 || s->n_step > g->max_steps || s->n_lock[0] != 1) return 0;
  for (int i = 0; i < s->n_step; i++) {
    for (int j = 0; j < s->n_lock[i]; j++) {
      if (!has(g->mechanism, g->n_mechanism, s->lock[i][j])) return 0;
      if (j > 0 && s->lock[i][j] <= s->lock[i][j - 1]) return 0;
    }
    if (i == 0) continue;
    if (s->n_lock[i] < 2) return 0;
    int kept = 0, added = 0;
    for (int j = 0; j < s->n_lock[i - 1]; j++)
      kept += has(s->lock[i], s->n_lock[i], s->lock[i - 1][j]);
    for (int j = 0; j < s->n_lock[i]; j++)
      added += !has(s->lock[i - 1], s->n_lock[i - 1], s->lock[i][j]);
    int dropped = s->n_lock[i - 1] - kept;
    if (i == 1 && dropped != 0) return 0; /* step 1's lock stays */
    if (dropped > (g->allow_release ? 1 : 0) || added > 2) return 0;
    if (added == 0 && dropped == 0) return 0;
  }
  return 1;
}

typedef struct search_out {
  planner_candidate* c;
  int n;
} search_out;

static search_out run_search(const tdcr_robot* r, const tdcr_goal* g) {
  search_out o = {NULL, 0};
  tdcr_plan_opts opts;
  tdcr_plan_opts_default(&opts);
  planner_runner run;
  planner_surrogate* sur = planner_surrogate_create(r, g);
  tdcr_rng rng;
  tdcr_rng_seed(&rng, 1);
  CHECK(sur != NULL);
  CHECK(planner_runner_init(&run, r, g, &opts) == TDCR_OK);
  CHECK(planner_search_structures(r, g, sur, &rng, &run, &o.c, &o.n) == TDCR_OK);
  CHECK(run.n_solve == 0); /* structures are scored without a model solve */
  planner_runner_release(&run);
  planner_surrogate_destroy(sur);
  return o;
}

static tdcr_goal* goal(const tdcr_robot* r, const char* limits) {
  char yaml[1024], err[1024];
  snprintf(yaml, sizeof yaml,
           "robot: x.yaml\n"
           "target: {disks: [{disk: 16, position: [0.05, 0.0, 0.23]}]}\n"
           "limits: %s\n",
           limits);
  tdcr_goal* g = tdcr_goal_load_string(yaml, "goal.yaml", r, err, sizeof err);
  if (!g) fprintf(stderr, "%s\n", err);
  return g;
}

static void check_all(const tdcr_goal* g, const search_out* o) {
  int bad = 0, dup = 0;
  for (int i = 0; i < o->n; i++) {
    bad += !obeys_rules(g, &o->c[i].st);
    for (int j = 0; j < i; j++) dup += planner_structure_same(&o->c[i].st, &o->c[j].st);
  }
  CHECK(bad == 0);
  CHECK(dup == 0);
}

static void test_three_mechanisms(const tdcr_robot* r) {
  tdcr_goal* g = goal(r, "{steps: 3}");
  CHECK(g != NULL);
  if (!g) return;
  search_out o = run_search(r, g);
  /* {0}; 4 two-step ({0,8} {0,16} {8,16} {0,8,16}); 3 three-step */
  CHECK(o.n == 8);
  check_all(g, &o);
  int counterpart_form = 0, free_len_ok = 1;
  for (int i = 0; i < o.n; i++) {
    const planner_structure* s = &o.c[i].st;
    /* step 1 locks the base when step 2 keeps it, else the tip */
    if (s->n_step >= 2) {
      int want = has(s->lock[1], s->n_lock[1], 0) ? 0 : 16;
      CHECK(s->lock[0][0] == want);
      counterpart_form +=
          s->n_step == 2 && s->lock[0][0] == 16 && s->n_lock[1] == 2 && s->lock[1][0] == 8;
    }
    int k = s->n_step - 1, m = s->n_lock[k];
    double fl = m < 2 ? 0.24 : (s->lock[k][0] + 16 - s->lock[k][m - 1]) * 0.015;
    free_len_ok &= fabs(o.c[i].free_len - fl) < 1e-12;
  }
  CHECK(counterpart_form == 1); /* {16} -> {8,16}, the pair of {0} -> {0,8} */
  CHECK(free_len_ok);
  free(o.c);
  tdcr_goal_destroy(g);

  g = goal(r, "{steps: 3, mechanisms: [0, 8]}");
  o = run_search(r, g);
  CHECK(o.n == 2); /* {0}, {0} -> {0,8} */
  check_all(g, &o);
  free(o.c);
  tdcr_goal_destroy(g);

  g = goal(r, "{steps: 3, allow_release: true}");
  o = run_search(r, g);
  check_all(g, &o);
  int releases = 0;
  for (int i = 0; i < o.n; i++)
    for (int k = 1; k < o.c[i].st.n_step; k++)
      releases += o.c[i].st.n_lock[k] < o.c[i].st.n_lock[k - 1] ||
                  (o.c[i].st.n_lock[k] == o.c[i].st.n_lock[k - 1]);
  CHECK(o.n > 8 && releases > 0);
  free(o.c);
  tdcr_goal_destroy(g);
}

static void test_eight_mechanisms(void) {
  tdcr_robot* r = fixture_robot(16, 1e-3, 0.1, "[0, 2, 5, 7, 9, 11, 14, 16]");
  CHECK(r != NULL);
  if (!r) return;
  tdcr_goal* g = goal(r, "{steps: 3}");
  tdcr_goal* g2 = NULL;
  CHECK(g != NULL);
  if (!g) goto done;
  char yaml[512], err[512];
  snprintf(yaml, sizeof yaml,
           "robot: x.yaml\ntarget: {disks: [{disk: 16, position: [0.05, 0.0, 0.23]}]}\n"
           "limits: {steps: 3}\nsearch: {beam_width: 3}\n");
  g2 = tdcr_goal_load_string(yaml, "goal.yaml", r, err, sizeof err);
  CHECK(g2 != NULL);
  if (!g2) goto done;
  search_out o = run_search(r, g2);
  check_all(g2, &o);
  /* depth 2: C(8,2) + C(8,3) = 84; depth 3: at most 3 parents x (one or
   * two of the <= 6 others: 6 + 15) */
  CHECK(o.n > 85 && o.n <= 1 + 84 + 3 * 21);
  free(o.c);
done:
  tdcr_goal_destroy(g);
  tdcr_goal_destroy(g2);
  tdcr_robot_destroy(r);
}

/* Gravity and friction off: the surrogate's shape is the full model's to
 * within a fraction of a millimetre at moderate bends (paper VI-A), so
 * fitting it to a full-model shape recovers the tensions that made it. */
static void test_surrogate(void) {
  tdcr_robot* r = fixture_robot(16, 0.0, 0.0, "[0, 8, 16]");
  CHECK(r != NULL);
  if (!r) return;
  tdcr_data* d = tdcr_data_create(r);
  double tau[6] = {1.2, 0.0, 0.0, 0.0, 1.5, 1.5};
  planner_structure st = {0};
  st.n_step = 2;
  st.n_lock[0] = 1;
  st.lock[0][0] = 0;
  st.n_lock[1] = 2;
  st.lock[1][0] = 0;
  st.lock[1][1] = 8;
  char yaml[2048], err[512];
  tdcr_goal g0 = {0};
  g0.max_steps = 2;
  tdcr_step s[2];
  planner_make_steps(r, &g0, &st, tau, s);
  CHECK(tdcr_solve_step(r, d, &s[0]) == TDCR_OK);
  CHECK(tdcr_solve_step(r, d, &s[1]) == TDCR_OK);
  size_t n = (size_t)snprintf(yaml, sizeof yaml, "robot: x.yaml\ntarget:\n  disks:\n");
  for (int j = 4; j <= 16; j += 4)
    n += (size_t)snprintf(yaml + n, sizeof yaml - n,
                          "    - {disk: %d, position: [%.17g, %.17g, %.17g]}\n", j, d->pos[3 * j],
                          d->pos[3 * j + 1], d->pos[3 * j + 2]);
  snprintf(yaml + n, sizeof yaml - n, "  tolerance: 0.002\nlimits: {tension_max: 5}\n");
  tdcr_goal* g = tdcr_goal_load_string(yaml, "goal.yaml", r, err, sizeof err);
  CHECK(g != NULL);
  if (g) {
    planner_surrogate* sur = planner_surrogate_create(r, g);
    tdcr_rng rng;
    tdcr_rng_seed(&rng, 3);
    double fit[6] = {0}, worst = 0.0;
    planner_surrogate_fit(sur, &st, fit, 2, &rng, &worst);
    CHECK(worst < 0.5); /* within 1 mm of the full model's shape */
    /* the tensions that bend (common mode removed: tendons 2 and 3 of
     * step 2 equal, everything else near the generating values) */
    CHECK_NEAR(fit[0], tau[0], 0.15 * tau[0]);
    CHECK_NEAR(fit[1], 0.0, 0.05);
    CHECK_NEAR(fit[4], tau[4], 0.15 * tau[4]);
    CHECK_NEAR(fit[4], fit[5], 0.05);
    CHECK_NEAR(fit[3], 0.0, 0.05);
    planner_surrogate_destroy(sur);
  }
  tdcr_goal_destroy(g);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  tdcr_robot* r = fixture_robot(16, 1e-3, 0.1, "[0, 8, 16]");
  CHECK(r != NULL);
  if (!r) return check_report("test_structure");
  test_three_mechanisms(r);
  test_eight_mechanisms();
  test_surrogate();
  tdcr_robot_destroy(r);
  return check_report("test_structure");
}
