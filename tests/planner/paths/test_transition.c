/* test_transition.c: tension paths between steps (planner/path_check.c,
 * planner/transition.c) on the paper-a robot.
 *
 * - configs/sequences/obstacle-demo.yaml: the straight interpolation from
 *   step 1 to step 2 hits the ball; the OMPL path is valid at every waypoint
 *   (checked here waypoint by waypoint with the model and the scene, apart
 *   from the library's own replay) and ends at step 2;
 * - a lock holding limit below the largest moment of the straight path: the
 *   planned path stays under it;
 * - a trap (a ball over the upright tip, walls on both sides of the x-z
 *   plane): no valid path within the budget, reported as such;
 * - the same seed gives the same path; nothing reaches stdout;
 * - replay errors and tdcr_paths_connect.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_paths.h"

static const char* src_dir(void) {
  const char* d = getenv("TDCR_SOURCE_DIR");
  return d && *d ? d : ".";
}

typedef struct demo {
  tdcr_robot* r;
  tdcr_sequence* seq;
  tdcr_scene* sc;
} demo;

static int demo_load(demo* x) {
  char path[1024], err[1024] = "";
  memset(x, 0, sizeof *x);
  snprintf(path, sizeof path, "%s/configs/sequences/obstacle-demo.yaml", src_dir());
  x->seq = tdcr_sequence_load(path, NULL, err, sizeof err);
  if (x->seq) x->r = tdcr_robot_load(x->seq->robot_path, err, sizeof err);
  if (x->r) x->sc = tdcr_scene_load(path, err, sizeof err);
  if (!x->sc) fprintf(stderr, "  %s\n", err);
  return x->sc != NULL;
}

static void demo_free(demo* x) {
  tdcr_scene_destroy(x->sc);
  tdcr_sequence_destroy(x->seq);
  tdcr_robot_destroy(x->r);
}

static void opts(tdcr_path_opts* o) {
  tdcr_path_opts_default(o);
  /* The budget is counted in validity checks, not seconds, so a loaded
   * machine or a sanitizer build gets the same outcome: RRTConnect finds
   * the demo's way round the ball in about 1,300 checks and stops there.
   * The time limit is a safety net, never the one that stops a run. */
  o->time_s = 600.0;
  o->max_checks = 20000;
}

/* d at step k's equilibrium, reached through straight transitions */
static int solve_to(const demo* x, tdcr_data* d, int k) {
  tdcr_data_reset(x->r, d);
  for (int i = 0; i <= k; i++)
    if (tdcr_solve_step(x->r, d, &x->seq->step[i]) != TDCR_OK) return 0;
  return 1;
}

/* the path, waypoint by waypoint with tdcr_solve_step, from d: every
 * waypoint converges and clears the scene; d ends at the last waypoint */
static void check_waypoints(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc,
                            const tdcr_step* to, const tdcr_path* p) {
  tdcr_step s = *to;
  for (int i = 0; i < p->n_point; i++) {
    memcpy(s.tension, p->tension + (size_t)i * TDCR_MAX_TENDONS, sizeof s.tension);
    CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
    CHECK(tdcr_scene_clearance(r, d, sc, NULL) >= 0.0);
    for (int c = 0; c < 3; c++) CHECK_NEAR(p->tip[3 * i + c], d->pos[3 * r->n_disk + c], 1e-6);
  }
}

static void test_sphere(void) {
  demo x;
  CHECK(demo_load(&x));
  if (!x.sc) {
    demo_free(&x);
    return;
  }
  tdcr_data* d = tdcr_data_create(x.r);
  tdcr_path_opts o;
  opts(&o);
  tdcr_path_result res;
  tdcr_path_check chk;
  /* from the straight start to step 1: the straight interpolation is valid */
  CHECK(tdcr_path_plan(x.r, d, x.sc, &x.seq->step[0], &o, &res) == TDCR_OK);
  CHECK(res.straight && !res.planned && res.path.n_point == 2);
  tdcr_path_result_release(&res);
  tdcr_state* s1 = tdcr_state_create(x.r);
  tdcr_state_save(d, s1);
  /* step 1 -> 2 straight: hits the ball (obstacle 1) */
  CHECK(tdcr_path_straight(x.r, d, x.sc, &x.seq->step[1], &o, &chk) == TDCR_OK);
  CHECK(chk.verdict == TDCR_INVALID_COLLISION && chk.index == 0 && chk.segment == 0);
  CHECK(chk.at > 0.1 && chk.at < 0.9);
  CHECK_NEAR(d->tension[0] - x.r->pretension, 3.0, 1e-12); /* d left at step 1 */
  /* OMPL's path */
  CHECK(tdcr_path_plan(x.r, d, x.sc, &x.seq->step[1], &o, &res) == TDCR_OK);
  CHECK(!res.straight && res.straight_check.verdict == TDCR_INVALID_COLLISION);
  CHECK(res.planned && res.exact && res.attempts >= 1 && res.n_check > 0);
  CHECK(res.path.n_point >= 3 && res.check.verdict == TDCR_VALID);
  CHECK(res.check.min_clearance >= 0.0);
  if (res.path.n_point >= 2) {
    const double* first = res.path.tension;
    const double* last = res.path.tension + (size_t)(res.path.n_point - 1) * TDCR_MAX_TENDONS;
    for (int k = 0; k < x.r->n_tendon; k++) {
      CHECK_NEAR(first[k], x.seq->step[0].tension[k], 1e-12);
      CHECK_NEAR(last[k], x.seq->step[1].tension[k], 0.0);
      /* d is at step 2 */
      CHECK_NEAR(d->tension[k], x.seq->step[1].tension[k] + x.r->pretension, 1e-12);
    }
    CHECK(d->n_engaged == x.seq->step[1].n_lock && d->converged);
    CHECK(tdcr_scene_clearance(x.r, d, x.sc, NULL) >= 0.0);
    /* every waypoint valid on its own, and the library's replay agrees */
    tdcr_state_restore(x.r, d, s1);
    check_waypoints(x.r, d, x.sc, &x.seq->step[1], &res.path);
    tdcr_state_restore(x.r, d, s1);
    CHECK(tdcr_path_replay(x.r, d, x.sc, &x.seq->step[1], &o, &res.path, &chk) == TDCR_OK);
    CHECK(chk.verdict == TDCR_VALID);
  }
  tdcr_path_result_release(&res);
  tdcr_state_destroy(s1);
  tdcr_data_destroy(d);
  demo_free(&x);
}

/* paper-a with a holding moment (N*m) */
static tdcr_robot* robot_holding(double holding) {
  char yaml[2048], extra[64] = "", err[512] = "";
  if (holding > 0) snprintf(extra, sizeof extra, ", holding_moment: %.17g", holding);
  snprintf(yaml, sizeof yaml,
           "robot:\n"
           "  length: 0.240\n"
           "  disks: 16\n"
           "  disk_mass: 1.0e-3\n"
           "  disk_radius: 6.0e-3\n"
           "  youngs_modulus: 60.0e9\n"
           "  poisson_ratio: 0.33\n"
           "  central_backbone: {radius: 0.5e-3, inner_radius: 0.0}\n"
           "  passive_backbones: {radius: 0.25e-3, pitch_radius: 4.25e-3,"
           " angles_deg: [60, 180, 300]}\n"
           "  tendons: {pitch_radius: 4.25e-3, angles_deg: [0, 120, 240], end_disk: 16,"
           " friction: 0.1, pretension_g: 50}\n"
           "  locks: {disks: [0, 8, 16], mass: 2.0e-3%s}\n",
           extra);
  tdcr_robot* r = tdcr_robot_load_string(yaml, "holding.yaml", err, sizeof err);
  if (!r) fprintf(stderr, "  %s\n", err);
  return r;
}

/* lock disk 8 at A, then go to B: the largest internal moment of the
 * straight path is M; with a holding moment of 0.9 M the planned path must
 * stay under it (friction lets the tensions reach B from other sides) */
static void test_holding(void) {
  tdcr_step a, b;
  memset(&a, 0, sizeof a);
  a.n_lock = 1;
  a.gravity[2] = -9.81;
  a.tension[0] = 2.08;
  a.tension[1] = 2.02;
  a.tension[2] = 3.66;
  b = a;
  b.n_lock = 2;
  b.lock[1] = 8;
  b.tension[0] = 3.39;
  b.tension[1] = 3.26;
  b.tension[2] = 3.95;
  tdcr_path_opts o;
  opts(&o);
  tdcr_path_check chk;
  tdcr_robot* free_r = robot_holding(0);
  CHECK(free_r != NULL);
  if (!free_r) return;
  double m_straight = 0;
  tdcr_data* d = tdcr_data_create(free_r);
  CHECK(tdcr_solve_step(free_r, d, &a) == TDCR_OK);
  CHECK(tdcr_path_straight(free_r, d, NULL, &b, &o, &chk) == TDCR_OK);
  CHECK(chk.verdict == TDCR_VALID);
  m_straight = chk.max_moment;
  CHECK(m_straight > 1e-3);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(free_r);

  double limit = 0.9 * m_straight;
  tdcr_robot* r = robot_holding(limit);
  CHECK(r && fabs(r->holding_moment - limit) < 1e-15);
  if (!r) return;
  d = tdcr_data_create(r);
  tdcr_state* sa = tdcr_state_create(r);
  CHECK(tdcr_solve_step(r, d, &a) == TDCR_OK);
  tdcr_state_save(d, sa);
  CHECK(tdcr_path_straight(r, d, NULL, &b, &o, &chk) == TDCR_OK);
  CHECK(chk.verdict == TDCR_INVALID_HOLDING && chk.index == 0 && chk.value > limit);
  tdcr_path_result res;
  tdcr_status st = tdcr_path_plan(r, d, NULL, &b, &o, &res);
  if (st) fprintf(stderr, "  holding: %s\n", res.message);
  CHECK(st == TDCR_OK && res.planned && res.exact);
  CHECK(res.check.verdict == TDCR_VALID && res.check.max_moment <= limit);
  CHECK(res.straight_check.verdict == TDCR_INVALID_HOLDING);
  CHECK(d->n_portion == 1 && sqrt(d->portion[0].moment[0] * d->portion[0].moment[0] +
                                  d->portion[0].moment[1] * d->portion[0].moment[1] +
                                  d->portion[0].moment[2] * d->portion[0].moment[2]) <= limit);
  for (int k = 0; k < 3; k++) CHECK_NEAR(d->tension[k], b.tension[k] + r->pretension, 1e-12);
  /* the replay from A agrees */
  tdcr_state_restore(r, d, sa);
  CHECK(tdcr_path_replay(r, d, NULL, &b, &o, &res.path, &chk) == TDCR_OK);
  CHECK(chk.verdict == TDCR_VALID && chk.max_moment <= limit);
  tdcr_path_result_release(&res);
  tdcr_state_destroy(sa);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* bent towards +x, then towards -x: a ball over the upright tip and walls
 * beside the x-z plane leave no way round */
static void test_no_path(void) {
  demo x;
  CHECK(demo_load(&x));
  if (!x.sc) {
    demo_free(&x);
    return;
  }
  tdcr_data* d = tdcr_data_create(x.r);
  CHECK(solve_to(&x, d, 0));
  tdcr_obstacle ob[3];
  memset(ob, 0, sizeof ob);
  ob[0].kind = TDCR_OBSTACLE_SPHERE;
  ob[0].center[2] = 0.245;
  ob[0].radius = 0.02;
  ob[1].kind = TDCR_OBSTACLE_BOX;
  ob[1].center[1] = 0.17;
  ob[1].center[2] = 0.1;
  ob[1].size[0] = 0.6;
  ob[1].size[1] = 0.3;
  ob[1].size[2] = 0.6;
  ob[2] = ob[1];
  ob[2].center[1] = -0.17;
  tdcr_scene trap = {3, ob, 0, {0, 0, 0}, {0, 0, 0}, 0.0};
  CHECK(tdcr_scene_clearance(x.r, d, &trap, NULL) > 0.0);
  tdcr_step to = x.seq->step[0];
  to.tension[0] = 0.0;
  to.tension[1] = to.tension[2] = 3.0;
  tdcr_path_opts o;
  opts(&o);
  o.max_checks = 1500;
  tdcr_path_result res;
  tdcr_status st = tdcr_path_plan(x.r, d, &trap, &to, &o, &res);
  CHECK(st == TDCR_ENOPLAN);
  CHECK(!res.exact && res.planned && res.path.n_point == 0 && res.path.tension == NULL);
  CHECK(res.straight_check.verdict == TDCR_INVALID_COLLISION);
  CHECK(strstr(res.message, "no valid path within 600 s or 1500 checks") != NULL);
  CHECK(strstr(res.message, "no exact solution") != NULL);
  /* the check budget ended it: all of it spent, in one OMPL run (another
   * seed gets no budget) */
  CHECK(res.attempts == 1 && res.n_check >= 1500);
  /* d unchanged */
  CHECK_NEAR(d->tension[0] - x.r->pretension, 3.0, 1e-12);
  CHECK_NEAR(d->tension[1] - x.r->pretension, 0.0, 1e-12);
  tdcr_path_result_release(&res);
  /* an invalid goal is said to be one, at once */
  to.tension[0] = 0.0;
  to.tension[1] = to.tension[2] = 0.0; /* upright: inside the ball */
  CHECK(tdcr_path_plan(x.r, d, &trap, &to, &o, &res) == TDCR_ENOPLAN);
  CHECK(strstr(res.message, "the goal state is invalid: collision with obstacle 1") != NULL);
  CHECK(!res.planned && res.attempts == 0); /* said before OMPL runs */
  tdcr_path_result_release(&res);
  tdcr_data_destroy(d);
  demo_free(&x);
}

static int plan_step2(const demo* x, unsigned long seed, tdcr_path* out) {
  tdcr_data* d = tdcr_data_create(x->r);
  tdcr_path_opts o;
  opts(&o);
  o.seed = seed;
  tdcr_path_result res;
  int ok = d && solve_to(x, d, 0) &&
           tdcr_path_plan(x->r, d, x->sc, &x->seq->step[1], &o, &res) == TDCR_OK;
  if (ok) {
    *out = res.path;
  } else {
    tdcr_path_result_release(&res);
  }
  tdcr_data_destroy(d);
  return ok;
}

static int same_path(const tdcr_path* a, const tdcr_path* b) {
  return a->n_point == b->n_point &&
         memcmp(a->tension, b->tension, (size_t)a->n_point * TDCR_MAX_TENDONS * sizeof(double)) ==
             0 &&
         memcmp(a->tip, b->tip, (size_t)a->n_point * 3 * sizeof(double)) == 0;
}

/* same seed, same path (another plan in between); nothing on stdout */
static void test_seed_and_stdout(void) {
  demo x;
  CHECK(demo_load(&x));
  if (!x.sc) {
    demo_free(&x);
    return;
  }
  fflush(stdout);
  char tmp[] = "/tmp/test_transition_XXXXXX";
  int fd = mkstemp(tmp);
  CHECK(fd >= 0);
  if (fd < 0) {
    demo_free(&x);
    return;
  }
  int saved = dup(STDOUT_FILENO);
  dup2(fd, STDOUT_FILENO);
  tdcr_path a = {0, NULL, NULL}, b = {0, NULL, NULL}, c = {0, NULL, NULL};
  int ok_a = plan_step2(&x, 5, &a);
  int ok_c = plan_step2(&x, 6, &c);
  int ok_b = plan_step2(&x, 5, &b);
  fflush(stdout);
  dup2(saved, STDOUT_FILENO);
  close(saved);
  off_t size = lseek(fd, 0, SEEK_END);
  close(fd);
  unlink(tmp);
  CHECK(ok_a && ok_b && ok_c);
  CHECK(same_path(&a, &b));
  CHECK(size == 0);
  tdcr_path_release(&a);
  tdcr_path_release(&b);
  tdcr_path_release(&c);
  demo_free(&x);
}

static void test_replay_errors(void) {
  demo x;
  CHECK(demo_load(&x));
  if (!x.sc) {
    demo_free(&x);
    return;
  }
  tdcr_data* d = tdcr_data_create(x.r);
  CHECK(solve_to(&x, d, 0));
  double w[3 * TDCR_MAX_TENDONS] = {0}, tip[9];
  tdcr_path p = {3, w, tip};
  tdcr_path_check chk;
  /* does not start at step 1's tensions */
  w[TDCR_MAX_TENDONS + 1] = 1.0;
  w[2 * TDCR_MAX_TENDONS + 1] = 3.0;
  CHECK(tdcr_path_replay(x.r, d, x.sc, &x.seq->step[1], NULL, &p, &chk) == TDCR_EINVAL);
  CHECK(strstr(d->errmsg, "does not start") != NULL);
  /* does not end at step 2's */
  w[0] = 3.0;
  w[2 * TDCR_MAX_TENDONS + 1] = 2.0;
  CHECK(tdcr_path_replay(x.r, d, x.sc, &x.seq->step[1], NULL, &p, &chk) == TDCR_EINVAL);
  CHECK(strstr(d->errmsg, "does not end") != NULL);
  /* through the ball's side: valid, with its tips; and the tension bound */
  w[2 * TDCR_MAX_TENDONS + 1] = 3.0;
  w[TDCR_MAX_TENDONS + 0] = 3.0;
  w[TDCR_MAX_TENDONS + 1] = 3.0;
  CHECK(tdcr_path_replay(x.r, d, x.sc, &x.seq->step[1], NULL, &p, &chk) == TDCR_OK);
  CHECK(chk.verdict == TDCR_VALID && chk.segment == 1 && chk.at == 1.0);
  CHECK(tip[8] > 0.1 && tip[8] < 0.2);
  CHECK_NEAR(d->tension[1] - x.r->pretension, 3.0, 1e-12);
  tdcr_path_opts o;
  opts(&o);
  o.tension_max[1] = 2.0; /* the goal is above it */
  tdcr_path_result res;
  CHECK(tdcr_path_plan(x.r, d, x.sc, &x.seq->step[2], &o, &res) == TDCR_EINVAL);
  CHECK(strstr(res.message, "tendon 2: tension 3 N is above tension_max 2 N") != NULL);
  opts(&o);
  o.planner = "NoSuchPlanner";
  CHECK(tdcr_path_plan(x.r, d, x.sc, &x.seq->step[2], &o, &res) == TDCR_EINVAL);
  CHECK(strstr(res.message, "unknown planner") != NULL);
  opts(&o);
  o.res_tip = 0;
  CHECK(tdcr_path_plan(x.r, d, x.sc, &x.seq->step[2], &o, &res) == TDCR_EINVAL);
  tdcr_path_result_release(&res);
  tdcr_data_destroy(d);
  demo_free(&x);
}

static void test_connect(void) {
  demo x;
  CHECK(demo_load(&x));
  if (!x.sc) {
    demo_free(&x);
    return;
  }
  tdcr_data* d = tdcr_data_create(x.r);
  tdcr_path_opts o;
  opts(&o);
  tdcr_path paths[3];
  memset(paths, 0, sizeof paths);
  int failed = 99;
  char err[512] = "";
  CHECK(x.seq->n_step == 3);
  CHECK(tdcr_paths_connect(x.r, d, x.sc, x.seq->step, 3, &o, paths, &failed, err, sizeof err) ==
        TDCR_OK);
  CHECK(failed == -1);
  CHECK(paths[0].n_point == 2 && paths[1].n_point >= 3 && paths[2].n_point == 2);
  CHECK_NEAR(d->tension[2] - x.r->pretension, 2.5, 1e-12);
  for (int i = 0; i < 3; i++) tdcr_path_release(&paths[i]);
  /* a step whose goal is in the ball: step 2 cannot be connected */
  tdcr_step steps[2] = {x.seq->step[0], x.seq->step[1]};
  tdcr_obstacle ball = x.sc->obstacle[0];
  ball.center[0] = -0.0764;
  ball.center[1] = 0.1324;
  ball.center[2] = 0.1628;
  tdcr_scene sc = {1, &ball, 0, {0, 0, 0}, {0, 0, 0}, 0.0};
  memset(paths, 0, sizeof paths);
  CHECK(tdcr_paths_connect(x.r, d, &sc, steps, 2, &o, paths, &failed, err, sizeof err) ==
        TDCR_ENOPLAN);
  CHECK(failed == 1);
  CHECK(strncmp(err, "steps[1]: the goal state is invalid", 35) == 0);
  CHECK(paths[0].n_point == 2 && paths[1].n_point == 0);
  tdcr_path_release(&paths[0]);
  tdcr_data_destroy(d);
  demo_free(&x);
}

int main(void) {
  gsl_set_error_handler_off();
  test_sphere();
  test_holding();
  test_no_path();
  test_seed_and_stdout();
  test_replay_errors();
  test_connect();
  return check_report("test_transition");
}
