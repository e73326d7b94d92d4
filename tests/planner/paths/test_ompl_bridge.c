/* test_ompl_bridge.c: the C interface to OMPL (planner/ompl_bridge.cpp) on
 * toy problems in the unit square and cube: a disk or ball obstacle with an
 * exact solution, a wall with none (OMPL's approximate solution must not
 * pass as one), the same path for the same seed in one process, every
 * listed planner, bad problems as statuses, and nothing on stdout while
 * OMPL runs (its console prints there by default).
 *
 * Budgets are counts of validity checks, never times: the time limit of
 * every run (TIME_S) is a safety net that a loaded machine does not reach
 * before the check budget, so the outcome does not depend on its speed.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "ompl_bridge.h"

typedef struct toy {
  int dim;
  int wall;     /* 1: a wall x = 0.5 across the whole square (no path) */
  long n_valid; /* calls */
  int n_log;
} toy;

static int toy_valid(const double* q, void* user) {
  toy* t = user;
  t->n_valid++;
  if (t->wall) return fabs(q[0] - 0.5) > 0.05;
  double s = 0.0;
  for (int i = 0; i < t->dim; i++) s += (q[i] - 0.5) * (q[i] - 0.5);
  return sqrt(s) > 0.3;
}

static int toy_motion(const double* a, const double* b, double* last, void* user) {
  toy* t = user;
  double q[3];
  for (int i = 0; i <= 100; i++) {
    for (int k = 0; k < t->dim; k++) q[k] = a[k] + i / 100.0 * (b[k] - a[k]);
    if (!toy_valid(q, user)) {
      if (last) *last = i > 0 ? (i - 1) / 100.0 : 0.0;
      return 0;
    }
  }
  return 1;
}

static void toy_log(int level, const char* msg, void* user) {
  (void)level;
  (void)msg;
  ((toy*)user)->n_log++;
}

/* never the limit that stops a run: the check budgets are */
#define TIME_S 600.0
/* Budget of the runs that must find a path: RRTConnect needs a few dozen
 * checks here, the hungriest listed planners (FMT, PRMstar, SPARS) a few
 * thousand, which take milliseconds on the toys. */
#define CHECKS_SOLVE 100000L
#define CHECKS_LBTRRT 2000L
/* Budget of the runs that cannot find one (the wall) */
#define CHECKS_WALL 2000L

static const double LO[3] = {0, 0, 0}, HI[3] = {1, 1, 1};
static const double START[3] = {0.1, 0.1, 0.1}, GOAL[3] = {0.9, 0.9, 0.9};

static void problem(paths_ompl_problem* p, toy* t, int dim) {
  memset(t, 0, sizeof *t);
  t->dim = dim;
  paths_ompl_problem_default(p);
  p->dim = dim;
  p->lo = LO;
  p->hi = HI;
  p->start = START;
  p->goal = GOAL;
  p->valid = toy_valid;
  p->motion = toy_motion;
  p->user = t;
  p->time_s = TIME_S;
  p->max_checks = CHECKS_SOLVE;
}

/* every state valid, every segment clear of the obstacle, ends exact */
static void check_path(const paths_ompl_result* r, toy* t, int dim) {
  CHECK(r->n_point >= 2);
  if (r->n_point < 2) return;
  for (int k = 0; k < dim; k++) {
    CHECK_NEAR(r->path[k], START[k], 0.0);
    CHECK_NEAR(r->path[(r->n_point - 1) * dim + k], GOAL[k], 0.0);
  }
  for (int i = 0; i + 1 < r->n_point; i++)
    CHECK(toy_motion(r->path + i * dim, r->path + (i + 1) * dim, NULL, t));
}

static void test_exact(void) {
  paths_ompl_problem p;
  toy t;
  for (int dim = 2; dim <= 3; dim++) {
    problem(&p, &t, dim);
    p.simplify_rounds = 3;
    paths_ompl_result r;
    CHECK(paths_ompl_plan(&p, &r) == TDCR_OK);
    CHECK(r.status == TDCR_OK && r.exact == 1 && r.approximate == 0);
    check_path(&r, &t, dim);
    CHECK(t.n_valid > 0);
    paths_ompl_result_release(&r);
    paths_ompl_result_release(&r); /* released twice: still safe */
  }
}

/* a wall with no gap: OMPL returns an approximate solution as "solved" */
static void test_no_path(void) {
  paths_ompl_problem p;
  toy t;
  problem(&p, &t, 2);
  t.wall = 1;
  p.max_checks = CHECKS_WALL;
  paths_ompl_result r;
  CHECK(paths_ompl_plan(&p, &r) == TDCR_ENOPLAN);
  CHECK(r.exact == 0 && r.n_point == 0 && r.path == NULL && r.raw == NULL);
  CHECK(r.approximate == 1 && r.approx_gap > 0.05);
  CHECK(strstr(r.message, "no exact solution") != NULL);
  /* the check budget stopped it (plus the start and goal checks) */
  CHECK(r.n_checks >= CHECKS_WALL && t.n_valid >= CHECKS_WALL + 2);
  paths_ompl_result_release(&r);
  /* an invalid goal is told apart */
  problem(&p, &t, 2);
  double goal[2] = {0.5, 0.5};
  p.goal = goal;
  CHECK(paths_ompl_plan(&p, &r) == TDCR_ENOPLAN);
  CHECK(strstr(r.message, "the goal state is invalid") != NULL);
  paths_ompl_result_release(&r);
}

static int same_path(const paths_ompl_result* a, const paths_ompl_result* b, int dim) {
  if (a->n_point != b->n_point || a->n_raw != b->n_raw) return 0;
  return memcmp(a->path, b->path, (size_t)a->n_point * dim * sizeof(double)) == 0 &&
         memcmp(a->raw, b->raw, (size_t)a->n_raw * dim * sizeof(double)) == 0;
}

/* same seed, same path, whatever ran before; another seed, another path */
static void test_seed(void) {
  paths_ompl_problem p;
  toy t;
  paths_ompl_result a, b, c, e;
  problem(&p, &t, 3);
  p.simplify_rounds = 5;
  p.seed = 7;
  CHECK(paths_ompl_plan(&p, &a) == TDCR_OK);
  p.seed = 8;
  CHECK(paths_ompl_plan(&p, &c) == TDCR_OK);
  p.seed = 7;
  CHECK(paths_ompl_plan(&p, &b) == TDCR_OK);
  CHECK(same_path(&a, &b, 3));
  CHECK(!same_path(&a, &c, 3));
  p.planner = "KPIECE1"; /* an RNG-heavy planner with a projection */
  CHECK(paths_ompl_plan(&p, &e) == TDCR_OK);
  paths_ompl_result_release(&e);
  CHECK(paths_ompl_plan(&p, &e) == TDCR_OK);
  paths_ompl_result f;
  CHECK(paths_ompl_plan(&p, &f) == TDCR_OK);
  CHECK(same_path(&e, &f, 3));
  paths_ompl_result_release(&a);
  paths_ompl_result_release(&b);
  paths_ompl_result_release(&c);
  paths_ompl_result_release(&e);
  paths_ompl_result_release(&f);
}

/* every name in the list is known and solves the 2-D and 3-D toys */
static void test_planners(void) {
  char names[1024];
  snprintf(names, sizeof names, "%s", paths_ompl_names());
  int n = 0;
  for (char* s = strtok(names, ", "); s; s = strtok(NULL, ", ")) {
    n++;
    CHECK(paths_ompl_known(s));
    for (int dim = 2; dim <= 3; dim++) {
      paths_ompl_problem p;
      toy t;
      problem(&p, &t, dim);
      p.planner = s;
      /* LBTRRT ignores the exact-solution stop and spends its whole budget,
       * at a cost growing with the square of its tree; it has a path after a
       * few hundred checks */
      if (strcmp(s, "LBTRRT") == 0) p.max_checks = CHECKS_LBTRRT;
      /* SPARS and SPARStwo build their roadmap in a second thread and give
       * up after a number of failed insertions whose count depends on the
       * threads' timing (ompl_bridge.h): on a loaded machine one seed in a
       * few dozen ends without a path. Those two get three seeds; every
       * other planner is deterministic and gets one. */
      int tries = strncmp(s, "SPARS", 5) == 0 ? 3 : 1;
      paths_ompl_result r;
      tdcr_status st = TDCR_ENOPLAN;
      for (int k = 0; k < tries && st != TDCR_OK; k++) {
        if (k) paths_ompl_result_release(&r);
        p.seed = 1 + (unsigned long)k;
        st = paths_ompl_plan(&p, &r);
      }
      if (st != TDCR_OK) fprintf(stderr, "  %s (dim %d): %s\n", s, dim, r.message);
      CHECK(st == TDCR_OK && r.exact);
      if (st == TDCR_OK) check_path(&r, &t, dim);
      paths_ompl_result_release(&r);
    }
  }
  CHECK(n >= 20);
  CHECK(!paths_ompl_known("NoSuchPlanner") && !paths_ompl_known("") && !paths_ompl_known(NULL));
}

static void test_bad_problems(void) {
  paths_ompl_problem p;
  toy t;
  paths_ompl_result r;
  problem(&p, &t, 2);
  p.planner = "NoSuchPlanner";
  CHECK(paths_ompl_plan(&p, &r) == TDCR_EINVAL);
  CHECK(strstr(r.message, "unknown planner 'NoSuchPlanner'") != NULL);
  problem(&p, &t, 2);
  p.seed = 0;
  CHECK(paths_ompl_plan(&p, &r) == TDCR_EINVAL);
  problem(&p, &t, 2);
  double hi[2] = {1, 0};
  p.hi = hi;
  CHECK(paths_ompl_plan(&p, &r) == TDCR_EINVAL);
  problem(&p, &t, 2);
  double out[2] = {1.5, 0.5};
  p.goal = out;
  CHECK(paths_ompl_plan(&p, &r) == TDCR_EINVAL);
  problem(&p, &t, 2);
  p.valid = NULL;
  CHECK(paths_ompl_plan(&p, &r) == TDCR_EINVAL);
  problem(&p, &t, 2);
  p.time_s = 0;
  CHECK(paths_ompl_plan(&p, &r) == TDCR_EINVAL);
  problem(&p, &t, 2);
  p.max_checks = -1;
  CHECK(paths_ompl_plan(&p, &r) == TDCR_EINVAL);
  CHECK(r.path == NULL && r.n_point == 0);
  paths_ompl_result_release(&r);
}

/* OMPL's console prints to stdout by default: capture fd 1 around a run
 * that logs (KPIECE1 informs about its projection) and one that fails */
static void test_console(void) {
  fflush(stdout);
  char path[] = "/tmp/test_ompl_bridge_XXXXXX";
  int fd = mkstemp(path);
  CHECK(fd >= 0);
  if (fd < 0) return;
  int saved = dup(STDOUT_FILENO);
  dup2(fd, STDOUT_FILENO);
  paths_ompl_problem p;
  toy t;
  paths_ompl_result r;
  problem(&p, &t, 2);
  p.planner = "KPIECE1";
  tdcr_status s1 = paths_ompl_plan(&p, &r);
  paths_ompl_result_release(&r);
  problem(&p, &t, 2);
  t.wall = 1;
  p.max_checks = CHECKS_WALL / 4;
  tdcr_status s2 = paths_ompl_plan(&p, &r);
  paths_ompl_result_release(&r);
  problem(&p, &t, 2);
  p.log = toy_log;
  p.log_user = &t;
  tdcr_status s3 = paths_ompl_plan(&p, &r);
  paths_ompl_result_release(&r);
  fflush(stdout);
  dup2(saved, STDOUT_FILENO);
  close(saved);
  off_t size = lseek(fd, 0, SEEK_END);
  close(fd);
  unlink(path);
  CHECK(s1 == TDCR_OK && s2 == TDCR_ENOPLAN && s3 == TDCR_OK);
  CHECK(size == 0);
  CHECK(t.n_log > 0); /* the messages went to the callback instead */
}

int main(void) {
  test_exact();
  test_no_path();
  test_seed();
  test_planners();
  test_bad_problems();
  test_console();
  return check_report("test_ompl_bridge");
}
