/* test_plan.c: the planner end to end (planner/plan.c).
 *
 *  - Known shapes are recovered: random lock sequences of the full model
 *    (2 and 3 mechanisms, both prototypes, gravity and friction on) give
 *    targets; the planner reaches each within tolerance (perhaps with
 *    another sequence), and replaying its plan from the straight start
 *    gives exactly the shape it reports.
 *  - For one S-shape, min_cmi and max_cmi return plans whose CMIs are
 *    ordered as asked, and the reversed-order pair is in the table.
 *  - Limits hold (tension bounds, mechanisms, steps, the locking rules).
 *  - An unreachable target gives reached = 0 with its closest plan.
 *  - A fixed seed gives the same plan twice; a solve cap stops the search
 *    and says so; goal loads ride on the last step.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "model/robot_fixture.h"
#include "check.h"
#include "plan_fixture.h"

static const char* src_dir(void) {
  const char* s = getenv("TDCR_SOURCE_DIR");
  return s ? s : ".";
}

static tdcr_robot* load_robot(const char* name, char* path, size_t sz) {
  char err[512];
  snprintf(path, sz, "%s/configs/robots/%s.yaml", src_dir(), name);
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  if (!r) fprintf(stderr, "%s\n", err);
  return r;
}

static tdcr_goal* load_goal_file(const char* name, const tdcr_robot* r) {
  char path[1024], err[1024];
  snprintf(path, sizeof path, "%s/configs/goals/%s.yaml", src_dir(), name);
  tdcr_goal* g = tdcr_goal_load(path, r, err, sizeof err);
  if (!g) fprintf(stderr, "%s\n", err);
  return g;
}

static tdcr_plan* plan(const tdcr_robot* r, const tdcr_goal* g) {
  char err[1024] = "";
  tdcr_plan* p = NULL;
  tdcr_status st = tdcr_plan_run(r, g, NULL, &p, err, sizeof err);
  if (st) fprintf(stderr, "  plan: %s: %s\n", tdcr_status_str(st), err);
  CHECK(st == TDCR_OK && p != NULL && p->n_alt >= 1);
  return st ? NULL : p;
}

static int has(const int* v, int n, int x) {
  for (int i = 0; i < n; i++)
    if (v[i] == x) return 1;
  return 0;
}

/* Every alternative obeys the goal's limits and the locking rules. */
static int within_limits(const tdcr_robot* r, const tdcr_goal* g, const tdcr_plan* p) {
  for (int i = 0; i < p->n_alt; i++) {
    const tdcr_plan_alt* a = &p->alt[i];
    if (a->n_step < 1 || a->n_step > g->max_steps || a->step[0].n_lock != 1) return 0;
    for (int k = 0; k < a->n_step; k++) {
      const tdcr_step* s = &a->step[k];
      for (int t = 0; t < r->n_tendon; t++)
        if (!(s->tension[t] >= 0.0 && s->tension[t] <= g->tension_max[t])) return 0;
      for (int j = 0; j < s->n_lock; j++)
        if (!has(g->mechanism, g->n_mechanism, s->lock[j])) return 0;
      if (k > 0 && !g->allow_release)
        for (int j = 0; j < a->step[k - 1].n_lock; j++)
          if (!has(s->lock, s->n_lock, a->step[k - 1].lock[j])) return 0; /* no release */
      for (int c = 0; c < 3; c++)
        if (s->gravity[c] != g->gravity[c]) return 0;
    }
  }
  return 1;
}

/* Replay alt from the straight start; its reported terms must match. */
static int replays(const tdcr_robot* r, const tdcr_goal* g, const tdcr_plan_alt* a) {
  tdcr_data* d = tdcr_data_create(r);
  int ok = d != NULL;
  tdcr_term_error t[TDCR_GOAL_MAX_TERMS];
  for (int k = 0; ok && k < a->n_step; k++) ok = tdcr_solve_step(r, d, &a->step[k]) == TDCR_OK;
  if (ok) {
    double worst;
    int n = tdcr_goal_errors(g, d, t, &worst);
    ok = n == a->n_term && fabs(worst - a->worst) <= 1e-9;
    for (int i = 0; ok && i < n; i++) ok = fabs(t[i].error - a->term[i].error) <= 1e-9;
    ok = ok && fabs(d->pos[3 * r->n_disk] - a->tip[0]) <= 1e-12;
  }
  tdcr_data_destroy(d);
  return ok;
}

/* ------------------------------------------------------------ recovery */

static void test_recovery(const char* proto, int n_mech, int n_target) {
  char path[1024], yaml[8192], err[1024];
  tdcr_robot* r = load_robot(proto, path, sizeof path);
  CHECK(r != NULL);
  if (!r) return;
  tdcr_data* d = tdcr_data_create(r);
  fixture_rng g = {0x9E3779B97F4A7C15ull + (unsigned long long)(31 * n_mech + proto[6])};
  int reached = 0, replayed = 0, limits = 0, done = 0;
  for (int t = 0; t < n_target; t++) {
    int mech[TDCR_MAX_LOCKS], nm = r->n_lock;
    memcpy(mech, r->lock_disk, (size_t)nm * sizeof(int));
    if (n_mech < nm) { /* drop one mechanism, a different one each time */
      int drop = t % nm;
      memmove(mech + drop, mech + drop + 1, (size_t)(nm - drop - 1) * sizeof(int));
      nm--;
    }
    tdcr_step s[TDCR_PLAN_MAX_STEPS];
    while (fixture_random_sequence(r, d, mech, nm, 3, -9.81, 0.6, &g, s) == 0) {
    }
    fixture_goal_yaml(yaml, sizeof yaml, path, r, d, mech, nm, -9.81, 0.002, "none", "cmi6", 3, 1);
    tdcr_goal* goal = tdcr_goal_load_string(yaml, "target", r, err, sizeof err);
    CHECK(goal != NULL);
    if (!goal) continue;
    tdcr_plan* p = plan(r, goal);
    if (p) {
      done++;
      reached += p->reached && p->alt[0].reached && p->alt[0].worst <= 1.0;
      replayed += replays(r, goal, &p->alt[0]);
      int lim = within_limits(r, goal, p);
      limits += lim;
      if (!lim) fprintf(stderr, "  %s, %d mechanisms, target %d: limits violated\n", proto, nm, t);
      if (!p->reached)
        fprintf(stderr, "  %s, %d mechanisms, target %d: not reached (%.2f of tolerance)\n", proto,
                nm, t, p->alt[0].worst);
    }
    tdcr_plan_destroy(p);
    tdcr_goal_destroy(goal);
  }
  CHECK(done == n_target);
  CHECK(reached == n_target);
  CHECK(replayed == n_target);
  CHECK(limits == n_target);
  printf("  %s, %d mechanisms: %d/%d targets reached\n", proto, n_mech, reached, n_target);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* ------------------------------------------------------------ stiffness */

static void test_min_max(void) {
  char path[1024];
  tdcr_robot* r = load_robot("paper-a", path, sizeof path);
  tdcr_goal* g = r ? load_goal_file("s-shape-stiff", r) : NULL;
  CHECK(g != NULL);
  if (!g) {
    tdcr_robot_destroy(r);
    return;
  }
  CHECK(g->measure == TDCR_MEASURE_CMI3);
  g->objective = TDCR_OBJECTIVE_MIN_CMI;
  tdcr_plan* lo = plan(r, g);
  g->objective = TDCR_OBJECTIVE_MAX_CMI;
  tdcr_plan* hi = plan(r, g);
  if (lo && hi) {
    CHECK(lo->reached && hi->reached);
    CHECK(lo->alt[0].measure < hi->alt[0].measure);
    CHECK(lo->alt[0].measure == lo->alt[0].cmi.cmi3_si);
    /* every reached alternative of the table is ordered as asked */
    for (int i = 1; i < lo->n_alt && lo->alt[i].reached; i++)
      CHECK(lo->alt[i].measure >= lo->alt[i - 1].measure);
    for (int i = 1; i < hi->n_alt && hi->alt[i].reached; i++)
      CHECK(hi->alt[i].measure <= hi->alt[i - 1].measure);
    /* the reversed-order pair: {0} -> {0,8} and {16} -> {8,16}, linked */
    for (int w = 0; w < 2; w++) {
      const tdcr_plan* p = w ? hi : lo;
      int pairs = 0;
      for (int i = 0; i < p->n_alt; i++) {
        const tdcr_plan_alt* a = &p->alt[i];
        if (a->origin != TDCR_ORIGIN_COUNTERPART) continue;
        CHECK(a->pair >= 0 && a->pair < p->n_alt && p->alt[a->pair].pair == i);
        const tdcr_plan_alt* b = &p->alt[a->pair];
        int fwd = b->step[0].lock[0] == 0 && b->step[1].n_lock == 2 && b->step[1].lock[1] == 8;
        int rev = a->step[0].lock[0] == 16 && a->step[1].n_lock == 2 && a->step[1].lock[0] == 8;
        int rev2 = a->step[0].lock[0] == 0 && a->step[1].lock[1] == 8;
        int fwd2 = b->step[0].lock[0] == 16 && b->step[1].lock[0] == 8;
        pairs += (fwd && rev) || (fwd2 && rev2);
      }
      CHECK(pairs >= 1);
      /* both halves of the paper's pair reach the S-shape */
      int prox = 0, dist = 0;
      for (int i = 0; i < p->n_alt; i++) {
        const tdcr_plan_alt* a = &p->alt[i];
        if (!a->reached || a->n_step != 2 || a->step[1].n_lock != 2) continue;
        prox |= a->step[1].lock[0] == 0 && a->step[1].lock[1] == 8;
        dist |= a->step[1].lock[0] == 8 && a->step[1].lock[1] == 16;
      }
      CHECK(prox && dist);
    }
    /* the paper's finding (VI-B, Fig. 7): proximal locking is the stiffer
     * (translational CMI) of the two */
    CHECK(lo->alt[0].step[1].lock[0] == 0);
    CHECK(hi->alt[0].step[1].lock[0] == 8);
    CHECK(within_limits(r, g, lo) && within_limits(r, g, hi));
    CHECK(replays(r, g, &lo->alt[0]) && replays(r, g, &hi->alt[0]));
  }
  tdcr_plan_destroy(lo);
  tdcr_plan_destroy(hi);
  tdcr_goal_destroy(g);
  tdcr_robot_destroy(r);
}

/* ------------------------------------------------------------ limits, failures */

static void test_limits(void) {
  char path[1024], err[1024];
  tdcr_robot* r = load_robot("paper-a", path, sizeof path);
  if (!r) return;
  /* tight bounds and two mechanisms: whatever comes back obeys them */
  char yaml[2048];
  snprintf(yaml, sizeof yaml,
           "robot: %s\ngravity: [0, 0, -9.81]\n"
           "target: {disks: [{disk: 16, position: [0.1, 0.0, 0.2]}, {disk: 8, position: [0.03, "
           "0.0, 0.11]}]}\n"
           "stiffness: {objective: max_cmi}\n"
           "limits: {mechanisms: [0, 16], steps: 2, tension_max: [1.5, 0.5, 0.0]}\n",
           path);
  tdcr_goal* g = tdcr_goal_load_string(yaml, "limits", r, err, sizeof err);
  CHECK(g != NULL);
  tdcr_plan* p = g ? plan(r, g) : NULL;
  if (p) {
    CHECK(within_limits(r, g, p));
    for (int i = 0; i < p->n_alt; i++)
      for (int k = 0; k < p->alt[i].n_step; k++) CHECK(p->alt[i].step[k].tension[2] == 0.0);
    CHECK(!p->reached || p->alt[0].worst <= 1.0);
  }
  tdcr_plan_destroy(p);
  tdcr_goal_destroy(g);

  /* unreachable: the closest plan, marked as not reached */
  g = load_goal_file("unreachable", r);
  p = g ? plan(r, g) : NULL;
  if (p) {
    CHECK(!p->reached && !p->alt[0].reached && !p->alt[0].shape_ok);
    CHECK(p->alt[0].worst > 1.0 && p->alt[0].converged);
    for (int i = 1; i < p->n_alt; i++)
      CHECK(!p->alt[i].converged || p->alt[i].worst >= p->alt[0].worst);
    CHECK(replays(r, g, &p->alt[0]));
  }
  tdcr_plan_destroy(p);

  /* a solve cap stops the search; the plan says so and claims nothing false */
  if (g) {
    g->max_solves = 30;
    g->objective = TDCR_OBJECTIVE_NONE;
    tdcr_plan* q = NULL;
    tdcr_status st = tdcr_plan_run(r, g, NULL, &q, err, sizeof err);
    CHECK(st == TDCR_OK || st == TDCR_ENOPLAN);
    if (q) {
      CHECK(q->stopped && strcmp(q->stopped_by, "max_solves") == 0);
      CHECK(!q->reached);
    }
    tdcr_plan_destroy(q);
  }
  tdcr_goal_destroy(g);

  /* a goal never checked against the robot is refused */
  g = tdcr_goal_load_unchecked_string("robot: x.yaml\ntarget: {tip_direction: [0, 0, 1]}\n", "x",
                                      err, sizeof err);
  CHECK(g != NULL);
  if (g) {
    tdcr_plan* q = NULL;
    CHECK(tdcr_plan_run(r, g, NULL, &q, err, sizeof err) == TDCR_EINVAL && q == NULL);
  }
  tdcr_goal_destroy(g);
  tdcr_robot_destroy(r);
}

static int same_plan(const tdcr_plan* a, const tdcr_plan* b) {
  if (a->n_alt != b->n_alt || a->n_solve != b->n_solve || a->reached != b->reached) return 0;
  for (int i = 0; i < a->n_alt; i++) {
    if (a->alt[i].n_step != b->alt[i].n_step) return 0;
    for (int k = 0; k < a->alt[i].n_step; k++)
      if (memcmp(a->alt[i].step[k].tension, b->alt[i].step[k].tension,
                 sizeof a->alt[i].step[k].tension) != 0 ||
          memcmp(a->alt[i].step[k].lock, b->alt[i].step[k].lock,
                 (size_t)a->alt[i].step[k].n_lock * sizeof(int)) != 0)
        return 0;
  }
  return 1;
}

static void test_determinism_and_loads(void) {
  char path[1024], err[1024];
  tdcr_robot* r = load_robot("paper-b", path, sizeof path);
  if (!r) return;
  tdcr_goal* g = load_goal_file("three-curvature", r);
  tdcr_plan *p = g ? plan(r, g) : NULL, *q = g ? plan(r, g) : NULL;
  if (p && q) {
    CHECK(p->reached);
    CHECK(same_plan(p, q));
    CHECK(p->alt[0].n_step == 3); /* three curvatures need all three mechanisms */
  }
  tdcr_plan_destroy(p);
  tdcr_plan_destroy(q);
  tdcr_goal_destroy(g);

  /* a tip load from the goal rides on the last step of every alternative */
  char yaml[2048];
  snprintf(yaml, sizeof yaml,
           "robot: %s\ngravity: [0, 0, -9.81]\n"
           "loads: [{disk: 16, force: [0, 0, -0.03]}]\n"
           "target: {disks: [{disk: 16, position: [0.08, 0.0, 0.21]}]}\n"
           "stiffness: {objective: min_cmi}\nlimits: {steps: 2}\n",
           path);
  g = tdcr_goal_load_string(yaml, "loads", r, err, sizeof err);
  CHECK(g != NULL);
  p = g ? plan(r, g) : NULL;
  if (p) {
    CHECK(p->reached);
    for (int i = 0; i < p->n_alt; i++) {
      const tdcr_plan_alt* a = &p->alt[i];
      CHECK(a->step[a->n_step - 1].n_load == 1 && a->step[a->n_step - 1].load[0].disk == 16);
      for (int k = 0; k + 1 < a->n_step; k++) CHECK(a->step[k].n_load == 0);
    }
    CHECK(replays(r, g, &p->alt[0]));
  }
  tdcr_plan_destroy(p);
  tdcr_goal_destroy(g);
  tdcr_robot_destroy(r);
}

/* Eight mechanisms: the beam keeps the search small, and it still plans. */
static void test_eight_mechanisms(void) {
  char yaml[8192], err[1024];
  tdcr_robot* r = fixture_robot(16, 1e-3, 0.1, "[0, 2, 5, 7, 9, 11, 14, 16]");
  tdcr_data* d = r ? tdcr_data_create(r) : NULL;
  CHECK(d != NULL);
  if (!d) {
    tdcr_robot_destroy(r);
    return;
  }
  fixture_rng g = {0x1234567ull};
  tdcr_step s[TDCR_PLAN_MAX_STEPS];
  int k;
  while ((k = fixture_random_sequence(r, d, r->lock_disk, 3, 3, -9.81, 0.6, &g, s)) == 0) {
  }
  fixture_goal_yaml(yaml, sizeof yaml, "robot.yaml", r, d, r->lock_disk, r->n_lock, -9.81, 0.002,
                    "none", "cmi6", 3, 1);
  tdcr_goal* goal = tdcr_goal_load_string(yaml, "eight", r, err, sizeof err);
  CHECK(goal != NULL);
  tdcr_plan* p = goal ? plan(r, goal) : NULL;
  if (p) {
    CHECK(p->reached);
    CHECK(p->n_structure > 50 && p->n_structure < 300);
    CHECK(within_limits(r, goal, p));
    CHECK(replays(r, goal, &p->alt[0]));
  }
  tdcr_plan_destroy(p);
  tdcr_goal_destroy(goal);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  test_recovery("paper-a", 2, 4);
  test_recovery("paper-a", 3, 4);
  test_recovery("paper-b", 2, 4);
  test_recovery("paper-b", 3, 4);
  test_min_max();
  test_limits();
  test_determinism_and_loads();
  test_eight_mechanisms();
  return check_report("test_plan");
}
