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
 *    reaches it as a counterpart) and reaches the goal, and its plan is at
 *    least as stiff as the default's (it runs the default search first).
 *  - More mechanisms, no less compliant: a max_cmi plan with every
 *    mechanism is at least as compliant as the plan with a subset of them
 *    (whose structures are among its own), within 5 % (the refinements'
 *    tensions differ with their starts), on two targets where it once was
 *    not: paper-a with mechanisms on disks 0, 4, 8, 12, 16 against the base
 *    mechanism alone (the free robot {0}), and paper-b against [0, 4].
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
    /* identical alternatives are one row, every pass that found it in its set */
    for (int i = 0; i < lo->n_alt; i++) {
      CHECK(lo->alt[i].found_for_set & (1u << lo->alt[i].found_for));
      for (int j = 0; j < i; j++)
        CHECK(lo->alt[j].n_step != lo->alt[i].n_step || lo->alt[j].origin != lo->alt[i].origin ||
              memcmp(lo->alt[j].step[lo->alt[i].n_step - 1].tension,
                     lo->alt[i].step[lo->alt[i].n_step - 1].tension,
                     (size_t)r->n_tendon * sizeof(double)) != 0);
    }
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
    /* every structure, refined or reached as a counterpart, by the oracle's
       own round: n_refined counts the default round's refinements too, and
       those are exactly the default plan's (the same search, the same seed) */
    int n_cp = 0;
    for (int i = 0; i < po->n_alt; i++) n_cp += po->alt[i].origin == TDCR_ORIGIN_COUNTERPART;
    CHECK(po->n_refined > pd->n_refined);
    CHECK(po->n_refined - pd->n_refined + n_cp >= po->n_structure);
    /* the oracle runs the default search first (plan.c, round 0): it
       reaches wherever the default does, and its stiffest plan is at least
       as stiff, bit for bit (the default's alternatives are in its table,
       replayed from the same start) */
    if (pd->reached) CHECK(po->alt[0].reached && po->alt[0].measure <= pd->alt[0].measure);
    printf("  oracle measure %.17g, default %.17g\n", po->alt[0].measure, pd->alt[0].measure);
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

/* paper-a's robot file with its mechanisms on disks 0, 4, 8, 12, 16 */
static tdcr_robot* five_mechanisms(const char* path) {
  char text[8192], yaml[8192], err[1024];
  FILE* f = fopen(path, "r");
  size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
  if (f) fclose(f);
  text[n] = '\0';
  const char* key = "disks: [0, 8, 16]";
  char* at = strstr(text, key);
  CHECK(at != NULL);
  if (!at) return NULL;
  snprintf(yaml, sizeof yaml, "%.*sdisks: [0, 4, 8, 12, 16]%s", (int)(at - text), text,
           at + strlen(key));
  tdcr_robot* r = tdcr_robot_load_string(yaml, path, err, sizeof err);
  if (!r) fprintf(stderr, "  five mechanisms: %s\n", err);
  CHECK(r != NULL);
  return r;
}

/* Plan max_cmi (cmi6, up to 3 steps, 2 mm, gravity on) for the disk
 * targets given (YAML lines) with the mechanisms listed. */
static tdcr_plan* plan_max(const tdcr_robot* r, const char* path, const char* targets,
                           const char* mechanisms, tdcr_goal** g_out) {
  char yaml[4096], err[1024];
  snprintf(yaml, sizeof yaml,
           "robot: %s\ngravity: [0, 0, -9.81]\ntarget:\n  disks:\n%s  tolerance: 0.002\n"
           "stiffness: {objective: max_cmi, measure: cmi6}\n"
           "limits: {steps: 3, mechanisms: %s}\nsearch: {seed: 1}\n",
           path, targets, mechanisms);
  tdcr_goal* g = tdcr_goal_load_string(yaml, "max-cmi", r, err, sizeof err);
  if (!g) fprintf(stderr, "  goal: %s\n", err);
  CHECK(g != NULL);
  *g_out = g;
  return g ? plan(r, g) : NULL;
}

/* The max_cmi plan with every mechanism is at least 0.95 times as compliant
 * as the plan with the subset listed (a subset's structures are the
 * full set's too). */
static void check_superset(const tdcr_robot* r, const char* path, const char* targets,
                           const char* all, const char* subset, const char* what) {
  tdcr_goal *ga = NULL, *gs = NULL;
  tdcr_plan* pa = plan_max(r, path, targets, all, &ga);
  tdcr_plan* ps = plan_max(r, path, targets, subset, &gs);
  if (pa && ps) {
    CHECK(pa->reached && ps->reached);
    double ma = measure(ga, pa, 0), ms = measure(gs, ps, 0);
    printf("  %s, max_cmi cmi6: mechanisms %s %.4g, %s %.4g\n", what, all, ma, subset, ms);
    CHECK(ma >= 0.95 * ms);
  }
  tdcr_plan_destroy(pa);
  tdcr_plan_destroy(ps);
  tdcr_goal_destroy(ga);
  tdcr_goal_destroy(gs);
}

/* Two targets of the gap benchmark (random 2-3 step sequences) where the
 * default search once returned a plan far stiffer than a subset's. */
static void test_superset(const char* dir) {
  char path[1024], err[1024];
  /* paper-a, mechanisms on 0, 4, 8, 12, 16 (5-mechanism row, target 0): the
     free robot {0} reaches it, and the surrogate ranked {0} beyond the
     refined candidates (the plan was {8} -> {8,12} at a quarter of {0}'s
     cmi6) */
  snprintf(path, sizeof path, "%s/configs/robots/paper-a.yaml", dir);
  tdcr_robot* r = five_mechanisms(path);
  if (r)
    check_superset(r, path,
                   "    - {disk: 4, position: [-0.0122834144918248, 0.00357675889093572, "
                   "0.0581524596034242]}\n"
                   "    - {disk: 8, position: [-0.0454831873699383, 0.0132368950046527, "
                   "0.106773011444917]}\n"
                   "    - {disk: 12, position: [-0.0917528604381707, 0.0266893684819226, "
                   "0.142217285498223]}\n"
                   "    - {disk: 16, position: [-0.142863051984473, 0.0421547497819015, "
                   "0.169556319889912]}\n",
                   "[0, 4, 8, 12, 16]", "[0]", "paper-a with 5 mechanisms, C-shape");
  tdcr_robot_destroy(r);
  /* paper-b (3-mechanism row, target 11): {0} -> {0,4} ends 8 tolerances
     off from the surrogate's start and reaches from a random one; the plan
     was {4} -> {4,12} -> {0,4,12} at 1/400 of its cmi6 (the near-miss
     polishing) */
  snprintf(path, sizeof path, "%s/configs/robots/paper-b.yaml", dir);
  r = tdcr_robot_load(path, err, sizeof err);
  CHECK(r != NULL);
  if (r)
    check_superset(r, path,
                   "    - {disk: 4, position: [-0.00374161985791851, 0.00830311955474812, "
                   "0.0590714336471571]}\n"
                   "    - {disk: 8, position: [-0.00650791887385387, 0.0259745187455886, "
                   "0.116274993159597]}\n"
                   "    - {disk: 12, position: [7.45524062009881e-05, 0.0448346471606922, "
                   "0.172789448714717]}\n"
                   "    - {disk: 16, position: [0.0153549748195021, 0.0630020406015165, "
                   "0.227838149382672]}\n",
                   "[0, 4, 12]", "[0, 4]", "paper-b, target 11");
  tdcr_robot_destroy(r);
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
  test_superset(src_dir());
  tdcr_goal_destroy(g);
  tdcr_robot_destroy(r);
  return check_report("test_plan_objective");
}
