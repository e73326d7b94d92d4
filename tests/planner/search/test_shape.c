/* test_shape.c: target terms (planner/shape.c): errors on the straight robot
 * and on bent ones, agreement of the scaled residual with the reported
 * errors (a term is within tolerance iff its residual norm is <= 1), and
 * the sensitivity of the residual to the last step's tensions from the
 * model's linearisation against central differences of re-solves, on a
 * locked sequence with gravity and friction. Uses the planner's internal
 * header: the sensitivity is not public. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "search_internal.h"

#define PI 3.14159265358979323846

static tdcr_robot* load_robot(const char* name) {
  char path[1024], err[512];
  const char* src = getenv("TDCR_SOURCE_DIR");
  snprintf(path, sizeof path, "%s/configs/robots/%s.yaml", src ? src : ".", name);
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  if (!r) fprintf(stderr, "%s\n", err);
  return r;
}

static tdcr_goal* goal(const tdcr_robot* r, const char* yaml) {
  char err[1024];
  tdcr_goal* g = tdcr_goal_load_string(yaml, "goal.yaml", r, err, sizeof err);
  if (!g) fprintf(stderr, "%s\n", err);
  return g;
}

static void test_straight(const tdcr_robot* r) {
  tdcr_goal* g = goal(r,
                      "robot: x.yaml\n"
                      "target:\n"
                      "  disks: [{disk: 8, position: [0.003, 0.004, 0.12]},\n"
                      "          {disk: 16, position: [0.0, 0.0, 0.24]}]\n"
                      "  tip_direction: [0, 1, 1]\n"
                      "  portions: [{from: 0, to: 8, bend_deg: 10, plane_deg: 30}]\n"
                      "  tolerance: 0.004\n  tolerance_deg: 20\n");
  CHECK(g != NULL);
  if (!g) return;
  tdcr_data* d = tdcr_data_create(r);
  tdcr_term_error t[TDCR_GOAL_MAX_TERMS];
  double worst;
  int n = tdcr_goal_errors(g, d, t, &worst);
  CHECK(n == 4);
  CHECK(t[0].kind == TDCR_TERM_DISK && t[0].index == 0);
  CHECK_NEAR(t[0].error, 0.005, 1e-12); /* 3-4-5 */
  CHECK(!t[0].within);
  CHECK_NEAR(t[1].error, 0.0, 1e-12);
  CHECK(t[1].within);
  CHECK(t[2].kind == TDCR_TERM_TIP_DIRECTION);
  CHECK_NEAR(t[2].error, PI / 4, 1e-12);
  CHECK(!t[2].within);
  CHECK(t[3].kind == TDCR_TERM_PORTION);
  CHECK_NEAR(t[3].error, 10.0 * PI / 180.0, 1e-12);
  CHECK(t[3].within);
  CHECK_NEAR(t[3].actual[0], 0.0, 1e-12); /* bend of a straight stretch */
  CHECK_NEAR(worst, (PI / 4) / (20.0 * PI / 180.0), 1e-9);

  /* the scaled residual has the same verdict per term */
  double e[3 * TDCR_GOAL_MAX_TERMS];
  CHECK(planner_n_residual(g) == 12);
  planner_residual(g, d->pos, d->rot, r->n_disk, e);
  for (int i = 0; i < n; i++) {
    double s =
        sqrt(e[3 * i] * e[3 * i] + e[3 * i + 1] * e[3 * i + 1] + e[3 * i + 2] * e[3 * i + 2]);
    CHECK((s <= 1.0) == t[i].within);
  }
  CHECK_NEAR(e[0], -0.003 / 0.004, 1e-12); /* (position - target) / tolerance */
  tdcr_data_destroy(d);
  tdcr_goal_destroy(g);
}

/* A bend in the y direction (tendon 2 and 3 pulled equally bend towards
 * -x; tendon at 120 deg alone towards 120 deg): the portion bend and
 * plane measured in the base disk's frame match the tip direction. */
static void test_bent(const tdcr_robot* r) {
  tdcr_goal* g = goal(r,
                      "robot: x.yaml\n"
                      "target:\n"
                      "  tip_direction: [0, 0, 1]\n"
                      "  portions: [{from: 0, to: 16, bend_deg: 0}]\n");
  CHECK(g != NULL);
  if (!g) return;
  tdcr_data* d = tdcr_data_create(r);
  tdcr_step s = {0};
  s.n_lock = 1;
  s.lock[0] = 0;
  s.tension[1] = 2.0;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  tdcr_term_error t[TDCR_GOAL_MAX_TERMS];
  int n = tdcr_goal_errors(g, d, t, NULL);
  CHECK(n == 2);
  CHECK(t[0].error > 0.3);
  CHECK_NEAR(t[1].error, t[0].error, 1e-9); /* base frame = disk 0 frame */
  CHECK_NEAR(t[1].actual[0], t[0].error, 1e-9);
  CHECK_NEAR(t[1].actual[1], 120.0 * PI / 180.0, 1e-6); /* bends towards tendon 2 */
  tdcr_data_destroy(d);
  tdcr_goal_destroy(g);
}

/* planner_sensitivity against central differences of re-solves of the last
 * step from the snapshot before it. */
static void test_sensitivity(const tdcr_robot* r) {
  tdcr_goal* g = goal(r,
                      "robot: x.yaml\ngravity: [0, 0, -9.81]\n"
                      "target:\n"
                      "  disks: [{disk: 4, position: [0.01, 0, 0.06]}, {disk: 12, position: "
                      "[0.05, 0.01, 0.17]},\n"
                      "          {disk: 16, position: [0.06, 0.0, 0.22]}]\n"
                      "  tip_direction: [0.3, 0.1, 1]\n"
                      "  portions: [{from: 8, to: 16, bend_deg: 20, plane_deg: 150}]\n");
  CHECK(g != NULL);
  if (!g) return;
  tdcr_plan_opts o;
  tdcr_plan_opts_default(&o);
  planner_runner run;
  CHECK(planner_runner_init(&run, r, g, &o) == TDCR_OK);
  planner_structure st = {0};
  st.n_step = 2;
  st.n_lock[0] = 1;
  st.lock[0][0] = 0;
  st.n_lock[1] = 2;
  st.lock[1][0] = 0;
  st.lock[1][1] = 8;
  double tau[6] = {2.0, 0.3, 0.0, 0.4, 2.5, 1.5};
  tdcr_step steps[2];
  planner_make_steps(r, g, &st, tau, steps);
  CHECK(planner_run(&run, steps, 2) == TDCR_OK);
  int nr = run.n_res, nt = r->n_tendon;
  double S[3 * TDCR_GOAL_MAX_TERMS * TDCR_MAX_TENDONS];
  CHECK(planner_sensitivity(&run, S) == TDCR_OK);
  double ep[3 * TDCR_GOAL_MAX_TERMS], worst_rel = 0.0, scale = 0.0;
  long solves_before = run.n_solve;
  for (int t = 0; t < nt; t++) {
    double h = 1e-4;
    tau[3 + t] += h;
    planner_make_steps(r, g, &st, tau, steps);
    CHECK(planner_run(&run, steps, 2) == TDCR_OK);
    planner_eval_residual(&run);
    memcpy(ep, run.e, (size_t)nr * sizeof(double));
    tau[3 + t] -= 2 * h;
    planner_make_steps(r, g, &st, tau, steps);
    CHECK(planner_run(&run, steps, 2) == TDCR_OK);
    planner_eval_residual(&run);
    tau[3 + t] += h;
    for (int i = 0; i < nr; i++) {
      double fd = (ep[i] - run.e[i]) / (2 * h);
      if (fabs(fd) > scale) scale = fabs(fd);
      double diff = fabs(fd - S[i * nt + t]);
      if (diff > worst_rel) worst_rel = diff;
    }
  }
  /* the prefix (step 1) came from the cache every time: one solve per run */
  CHECK(run.n_solve - solves_before == 2 * nt);
  CHECK(scale > 1.0);
  CHECK(worst_rel <= 1e-4 * scale);
  if (worst_rel > 1e-4 * scale)
    fprintf(stderr, "  sensitivity: %g vs scale %g\n", worst_rel, scale);
  planner_runner_release(&run);
  tdcr_goal_destroy(g);
}

/* planner_chain_sensitivity (every step's tensions, by the chain rule
 * through the steps) against central differences of re-solves of the whole
 * sequence, on paper-a with gravity and friction: three steps that form,
 * keep and add portions, and a release that merges two portions. h = 1e-4 N:
 * truncation ~h^2 |e'''| ~ 1e-8 and the solver's residual over h ~ 1e-6 of
 * the scale, so 1e-4 of the largest entry separates a wrong term (a missing
 * chain term is of the order of the entry itself) from noise. */
static void chain_case(const tdcr_robot* r, const tdcr_goal* g, const planner_structure* st,
                       double* tau, const char* tag) {
  tdcr_plan_opts o;
  tdcr_plan_opts_default(&o);
  planner_runner run;
  CHECK(planner_runner_init(&run, r, g, &o) == TDCR_OK);
  int n = st->n_step, nt = r->n_tendon, nr = run.n_res, nc = n * nt;
  tdcr_step steps[TDCR_PLAN_MAX_STEPS];
  planner_make_steps(r, g, st, tau, steps);
  CHECK(planner_run(&run, steps, n) == TDCR_OK);
  double S[3 * TDCR_GOAL_MAX_TERMS * TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
  planner_chain* chain = planner_chain_create(r);
  CHECK(chain != NULL);
  CHECK(planner_chain_sensitivity(chain, &run, steps, n, S) == TDCR_OK);
  planner_chain_destroy(chain);
  double ep[3 * TDCR_GOAL_MAX_TERMS], worst = 0.0, scale = 0.0;
  for (int j = 0; j < nc; j++) {
    double h = 1e-4;
    tau[j] += h;
    planner_make_steps(r, g, st, tau, steps);
    CHECK(planner_run(&run, steps, n) == TDCR_OK);
    planner_eval_residual(&run);
    memcpy(ep, run.e, (size_t)nr * sizeof(double));
    tau[j] -= 2 * h;
    planner_make_steps(r, g, st, tau, steps);
    CHECK(planner_run(&run, steps, n) == TDCR_OK);
    planner_eval_residual(&run);
    tau[j] += h;
    for (int i = 0; i < nr; i++) {
      double fd = (ep[i] - run.e[i]) / (2 * h);
      scale = fmax(scale, fabs(fd));
      worst = fmax(worst, fabs(fd - S[i * nc + j]));
    }
  }
  printf("chain sensitivity, %s: max |S - FD| = %.3g (largest entry %.3g)\n", tag, worst, scale);
  CHECK(scale > 1.0);
  CHECK(worst <= 1e-4 * scale);
  planner_runner_release(&run);
}

static void test_chain(const tdcr_robot* r) {
  tdcr_goal* g = goal(r,
                      "robot: x.yaml\ngravity: [0, 0, -9.81]\n"
                      "target:\n"
                      "  disks: [{disk: 4, position: [0.01, 0, 0.06]}, {disk: 12, position: "
                      "[0.05, 0.01, 0.17]},\n"
                      "          {disk: 16, position: [0.06, 0.0, 0.22]}]\n"
                      "  tip_direction: [0.3, 0.1, 1]\n");
  CHECK(g != NULL);
  if (!g) return;
  planner_structure st = {0};
  st.n_step = 3;
  st.n_lock[0] = 1;
  st.lock[0][0] = 0;
  st.n_lock[1] = 2;
  st.lock[1][0] = 0;
  st.lock[1][1] = 8;
  st.n_lock[2] = 3;
  st.lock[2][0] = 0;
  st.lock[2][1] = 8;
  st.lock[2][2] = 16;
  double tau[9] = {2.0, 0.3, 0.1, 0.4, 2.5, 1.5, 1.0, 0.2, 2.0};
  chain_case(r, g, &st, tau, "{0} -> {0,8} -> {0,8,16}");
  planner_structure rel = {0}; /* lock all three, then release 8: the portions merge */
  rel.n_step = 3;
  rel.n_lock[0] = 1;
  rel.lock[0][0] = 16;
  rel.n_lock[1] = 3;
  rel.lock[1][0] = 0;
  rel.lock[1][1] = 8;
  rel.lock[1][2] = 16;
  rel.n_lock[2] = 2;
  rel.lock[2][0] = 0;
  rel.lock[2][1] = 16;
  double tau2[9] = {1.5, 0.1, 0.5, 0.3, 2.0, 0.6, 0.8, 1.2, 0.4};
  chain_case(r, g, &rel, tau2, "{16} -> {0,8,16} -> {0,16}");
  tdcr_robot* el = tdcr_robot_copy(r); /* elastic locks: the targets enter through springs */
  CHECK(el != NULL);
  if (el) {
    el->lock_model = TDCR_LOCK_ELASTIC;
    el->torsion_rigidity = 1e-3;
    chain_case(el, g, &st, tau, "elastic, {0} -> {0,8} -> {0,8,16}");
    tdcr_robot_destroy(el);
  }
  tdcr_goal_destroy(g);
}

int main(void) {
  gsl_set_error_handler_off();
  tdcr_robot* r = load_robot("paper-a");
  CHECK(r != NULL);
  if (!r) return check_report("test_shape");
  test_straight(r);
  test_chain(r);
  test_bent(r);
  test_sensitivity(r);
  tdcr_robot_destroy(r);
  return check_report("test_shape");
}
