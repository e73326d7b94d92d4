/* test_plan_objective.c: the stiffness objectives of the planner
 * (planner/plan.c, refine.c) on the S-shape of configs/goals (paper-a, three
 * mechanisms, up to three steps, cmi6) and one random reachable target.
 *
 *  - Never worse than none, by construction: min_cmi <= none <= max_cmi in
 *    the goal's measure (the stiffness plans contain the baseline pass).
 *  - range: alt[0] is the stiffest reached alternative, range_max the most
 *    compliant, range_ratio their measure ratio (>= 1); the stiffest is at
 *    least as stiff as the min_cmi plan (range runs the same passes first).
 *  - limits.full_lock: with three steps the whole S can be locked
 *    ({0} -> {0,8} -> {0,8,16}): by default such alternatives are allowed
 *    and flagged whole_locked (exactly when the last step locks 0 and 16);
 *    full_lock: false leaves none of them, and every free length is > 0.
 *  - search.exhaustive: the oracle refines every structure it scores (or
 *    reaches it as a counterpart) and reaches the goal.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "plan_fixture.h"

static const char* src_dir(void) {
  const char* s = getenv("TDCR_SOURCE_DIR");
  return s ? s : ".";
}

static tdcr_plan* plan(const tdcr_robot* r, const tdcr_goal* g) {
  char err[1024] = "";
  tdcr_plan* p = NULL;
  tdcr_status st = tdcr_plan_run(r, g, NULL, &p, err, sizeof err);
  if (st) fprintf(stderr, "  plan: %s: %s\n", tdcr_status_str(st), err);
  CHECK(st == TDCR_OK && p != NULL && p->n_alt >= 1);
  return st ? NULL : p;
}

/* the goal's measure of alt[i], a value below the floor counting as it */
static double measure(const tdcr_goal* g, const tdcr_plan* p, int i) {
  const tdcr_cmi* c = &p->alt[i].cmi;
  int c3 = g->measure == TDCR_MEASURE_CMI3;
  double v = c3 ? c->cmi3_si : c->cmi6_si;
  return c->has_floor ? fmax(v, c3 ? c->cmi3_floor : c->cmi6_floor) : v;
}

/* none <= objective ordering of the three plans of g */
static void check_order(const tdcr_robot* r, tdcr_goal* g, const char* what) {
  g->objective = TDCR_OBJECTIVE_NONE;
  tdcr_plan* pn = plan(r, g);
  g->objective = TDCR_OBJECTIVE_MIN_CMI;
  tdcr_plan* lo = plan(r, g);
  g->objective = TDCR_OBJECTIVE_MAX_CMI;
  tdcr_plan* hi = plan(r, g);
  g->objective = TDCR_OBJECTIVE_RANGE;
  tdcr_plan* rg = plan(r, g);
  if (pn && lo && hi && rg) {
    CHECK(pn->reached && lo->reached && hi->reached && rg->reached);
    double mn = measure(g, pn, 0), ml = measure(g, lo, 0), mh = measure(g, hi, 0);
    printf("  %s: min %.4g <= none %.4g <= max %.4g\n", what, ml, mn, mh);
    CHECK(ml <= mn);
    CHECK(mn <= mh);
    /* range */
    CHECK(rg->range_min == 0 && rg->range_max >= 0 && rg->range_max < rg->n_alt);
    double a = measure(g, rg, rg->range_min), b = measure(g, rg, rg->range_max);
    CHECK_NEAR(rg->range_ratio, b / a, 1e-9 * rg->range_ratio);
    CHECK(rg->range_ratio >= 1.0);
    for (int i = 0; i < rg->n_alt; i++)
      if (rg->alt[i].reached) CHECK(measure(g, rg, i) >= a && measure(g, rg, i) <= b);
    CHECK(a <= ml);
    CHECK(b >= mn);
    printf("  %s: range %.4g .. %.4g, ratio %.3g\n", what, a, b, rg->range_ratio);
    /* the baseline pass is in the table, marked */
    int base = 0;
    for (int i = 0; i < lo->n_alt; i++) base += lo->alt[i].found_for == TDCR_OBJECTIVE_NONE;
    CHECK(base >= 1);
  }
  tdcr_plan_destroy(pn);
  tdcr_plan_destroy(lo);
  tdcr_plan_destroy(hi);
  tdcr_plan_destroy(rg);
}

static tdcr_goal* s_shape(const tdcr_robot* r) {
  char path[1024], err[1024];
  snprintf(path, sizeof path, "%s/configs/goals/s-shape-stiff.yaml", src_dir());
  tdcr_goal* g = tdcr_goal_load(path, r, err, sizeof err);
  if (!g) fprintf(stderr, "%s\n", err);
  CHECK(g != NULL);
  if (g) {
    g->max_steps = 3;
    g->measure = TDCR_MEASURE_CMI6;
  }
  return g;
}

static void test_full_lock(const tdcr_robot* r, tdcr_goal* g) {
  g->objective = TDCR_OBJECTIVE_MIN_CMI;
  tdcr_plan* p = plan(r, g);
  int whole = 0;
  for (int i = 0; p && i < p->n_alt; i++) {
    const tdcr_plan_alt* a = &p->alt[i];
    const tdcr_step* last = &a->step[a->n_step - 1];
    int expect = last->n_lock >= 2 && last->lock[0] == 0 && last->lock[last->n_lock - 1] == 16;
    CHECK(a->whole_locked == expect);
    whole += a->whole_locked && a->reached;
    if (a->converged) CHECK((a->free_len < 1e-12) == a->whole_locked);
  }
  CHECK(whole >= 1);
  tdcr_plan_destroy(p);
  g->full_lock = 0;
  p = plan(r, g);
  if (p) {
    CHECK(p->reached);
    for (int i = 0; i < p->n_alt; i++) {
      CHECK(!p->alt[i].whole_locked);
      if (p->alt[i].converged) CHECK(p->alt[i].free_len > 0.0);
    }
  }
  tdcr_plan_destroy(p);
  g->full_lock = 1;
}

static void test_exhaustive(const tdcr_robot* r, tdcr_goal* g) {
  g->max_steps = 2;
  g->objective = TDCR_OBJECTIVE_MIN_CMI;
  tdcr_plan* pd = plan(r, g);
  g->exhaustive = 1;
  g->multistart = 2;
  tdcr_plan* po = plan(r, g);
  if (pd && po) {
    CHECK(po->reached);
    /* every structure, refined or reached as a counterpart */
    int n_cp = 0;
    for (int i = 0; i < po->n_alt; i++) n_cp += po->alt[i].origin == TDCR_ORIGIN_COUNTERPART;
    CHECK(po->n_refined + n_cp >= po->n_structure);
    printf("  oracle: %d of %d structures refined (default %d), %ld solves (default %ld)\n",
           po->n_refined, po->n_structure, pd->n_refined, po->n_solve, pd->n_solve);
  }
  tdcr_plan_destroy(pd);
  tdcr_plan_destroy(po);
  g->exhaustive = 0;
  g->max_steps = 3;
}

/* a random reachable target of paper-a (as the planner's benchmark makes) */
static void test_random(const tdcr_robot* r, const char* path) {
  char yaml[8192], err[1024];
  tdcr_data* d = tdcr_data_create(r);
  fixture_rng g = {0xABCDEF12345ull};
  tdcr_step s[TDCR_PLAN_MAX_STEPS];
  while (fixture_random_sequence(r, d, r->lock_disk, r->n_lock, 3, -9.81, 0.6, &g, s) == 0) {
  }
  fixture_goal_yaml(yaml, sizeof yaml, path, r, d, r->lock_disk, r->n_lock, -9.81, 0.002, "none",
                    "cmi6", 3, 1);
  tdcr_goal* goal = tdcr_goal_load_string(yaml, "random", r, err, sizeof err);
  CHECK(goal != NULL);
  if (goal) check_order(r, goal, "random target");
  tdcr_goal_destroy(goal);
  tdcr_data_destroy(d);
}

int main(void) {
  gsl_set_error_handler_off();
  char path[1024], err[1024];
  snprintf(path, sizeof path, "%s/configs/robots/paper-a.yaml", src_dir());
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  CHECK(r != NULL);
  if (!r) return check_report("test_plan_objective");
  tdcr_goal* g = s_shape(r);
  if (g) {
    check_order(r, g, "S-shape, 3 steps");
    test_full_lock(r, g);
    test_exhaustive(r, g);
  }
  test_random(r, path);
  tdcr_goal_destroy(g);
  tdcr_robot_destroy(r);
  return check_report("test_plan_objective");
}
