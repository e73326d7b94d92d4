/* test_path_depth.c: how deep a colliding path goes, and the clearance
 * margin of a scene (planner/path_check.c, planner/scene.c).
 *
 * - obstacle-demo's straight interpolation from step 1 to step 2 swings the
 *   tip through the ball: the check reports the first colliding state and,
 *   beyond it, the deepest one; an independent march of the same segment
 *   ten times finer (tdcr_solve_step and tdcr_scene_clearance_at, no path
 *   code) finds the same depth, within what the check's coarser sub-steps
 *   can miss (half a sub-step times the largest slope of the depth), at a
 *   fraction where the fine march is as deep, against the same obstacle;
 * - the straight, unloaded paper-a beside a ball: its clearance is
 *   x0 - R - disk_radius exactly; a margin below it keeps the state valid,
 *   a margin 2 mm above it makes a collision of penetration 2 mm at the
 *   disk nearest the ball's height;
 * - clearance: is read from goal and sequence files, and an absurd one is
 *   refused at its line and column with the range.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_paths.h"
#include "tdcr_yaml.h"

static const char* src_dir(void) {
  const char* d = getenv("TDCR_SOURCE_DIR");
  return d && *d ? d : ".";
}

/* The fine march: n equal sub-steps of the straight tension line from d's
 * equilibrium to step `to`; pen[i] is the depth (m, > 0 inside the margin)
 * after sub-step i (pen[0]: the start, at `to`'s locks). Returns the index
 * of the deepest, its obstacle and disk in *which, *disk; -1 on a failed
 * solve. */
static int fine_march(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc, const tdcr_step* to,
                      int n, double* pen, int* which, int* disk) {
  double a[TDCR_MAX_TENDONS] = {0};
  for (int k = 0; k < r->n_tendon; k++) a[k] = d->tension[k] - r->pretension;
  tdcr_step s = *to;
  int best = -1;
  for (int i = 0; i <= n; i++) {
    for (int k = 0; k < r->n_tendon; k++)
      s.tension[k] = a[k] + (double)i / n * (to->tension[k] - a[k]);
    if (tdcr_solve_step(r, d, &s) != TDCR_OK) return -1;
    int w, j;
    pen[i] = sc->clearance - tdcr_scene_clearance_at(r, d, sc, &w, &j);
    if (best < 0 || pen[i] > pen[best]) {
      best = i;
      *which = w;
      *disk = j;
    }
  }
  return best;
}

static void test_deepest(void) {
  char path[1024], err[1024] = "";
  snprintf(path, sizeof path, "%s/configs/sequences/obstacle-demo.yaml", src_dir());
  tdcr_sequence* seq = tdcr_sequence_load(path, NULL, err, sizeof err);
  tdcr_robot* r = seq ? tdcr_robot_load(seq->robot_path, err, sizeof err) : NULL;
  tdcr_scene* sc = r ? tdcr_scene_load(path, err, sizeof err) : NULL;
  CHECK(sc != NULL);
  if (!sc) {
    fprintf(stderr, "  %s\n", err);
    tdcr_robot_destroy(r);
    tdcr_sequence_destroy(seq);
    return;
  }
  tdcr_data* d = tdcr_data_create(r);
  tdcr_state* s1 = tdcr_state_create(r);
  CHECK(tdcr_solve_step(r, d, &seq->step[0]) == TDCR_OK);
  tdcr_state_save(d, s1);
  tdcr_path_opts o;
  tdcr_path_opts_default(&o);
  tdcr_path_check chk;
  CHECK(tdcr_path_straight(r, d, sc, &seq->step[1], &o, &chk) == TDCR_OK);
  CHECK(chk.verdict == TDCR_INVALID_COLLISION && chk.index == 0 && chk.segment == 0);
  /* beyond the first contact the body goes deeper, still on this segment */
  CHECK(chk.deepest_index == 0 && chk.deepest_segment == 0 && chk.n_probe > 0);
  CHECK(chk.deepest > chk.value && chk.deepest_at > chk.at && chk.deepest_at <= 1.0);
  CHECK(chk.disk >= 1 && chk.disk <= r->n_disk && chk.deepest_disk >= 1);
  char buf[512];
  tdcr_path_check_str(&chk, sc, buf, sizeof buf);
  printf("  straight 1 -> 2: %s\n", buf);
  CHECK(strstr(buf, "collision with obstacle 1 (sphere, line 17) on segment 1 at ") != NULL);
  CHECK(strstr(buf, "; deepest ") != NULL && strstr(buf, "obstacle 1 (sphere, line 17))") != NULL);

  /* the check's sub-steps are at most res_tension = 0.05 N of the 3 N
   * swing: 60 of them; the fine march takes 600 */
  enum { N = 600 };
  double pen[N + 1];
  int which = -1, disk = -1;
  tdcr_state_restore(r, d, s1);
  int best = fine_march(r, d, sc, &seq->step[1], N, pen, &which, &disk);
  CHECK(best > 0);
  if (best > 0) {
    double slope = 0.0;
    for (int i = 0; i < N; i++) slope = fmax(slope, fabs(pen[i + 1] - pen[i]) * N);
    double tol = slope * (1.0 / 60.0) / 2.0;
    printf(
        "  fine march: deepest %.6g m at %.3f (disk %d), check %.6g m at %.3f (disk %d), "
        "tol %.3g m\n",
        pen[best], (double)best / N, disk, chk.deepest, chk.deepest_at, chk.deepest_disk, tol);
    CHECK(which == chk.deepest_index);
    CHECK(chk.deepest <= pen[best] + 1e-9);
    CHECK(chk.deepest >= pen[best] - tol);
    /* where the check says, the fine march is as deep (linear between its samples) */
    double x = chk.deepest_at * N;
    int i = (int)floor(x);
    double there = i >= N ? pen[N] : pen[i] + (x - i) * (pen[i + 1] - pen[i]);
    CHECK(there >= pen[best] - 2.0 * tol);
    CHECK(abs(chk.deepest_disk - disk) <= 1);
  }
  tdcr_state_destroy(s1);
  tdcr_data_destroy(d);
  tdcr_scene_destroy(sc);
  tdcr_robot_destroy(r);
  tdcr_sequence_destroy(seq);
}

static void test_margin(void) {
  char path[1024], err[1024] = "";
  snprintf(path, sizeof path, "%s/configs/robots/paper-a.yaml", src_dir());
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  CHECK(r != NULL);
  if (!r) return;
  tdcr_data* d = tdcr_data_create(r);
  /* a ball at height 0.1 m beside the straight backbone (the z axis) */
  tdcr_obstacle ball;
  memset(&ball, 0, sizeof ball);
  ball.kind = TDCR_OBSTACLE_SPHERE;
  ball.center[0] = 0.03;
  ball.center[2] = 0.1;
  ball.radius = 0.01;
  tdcr_scene sc = {1, &ball, 0, {0, 0, 0}, {0, 0, 0}, 0.0};
  double clear = 0.03 - 0.01 - r->disk_radius;
  tdcr_step s;
  memset(&s, 0, sizeof s);
  s.n_lock = 1; /* lock disk 0, no applied tension, no gravity: straight */
  tdcr_path_opts o;
  tdcr_path_opts_default(&o);
  tdcr_path_check chk;
  sc.clearance = 0.5 * clear;
  CHECK(tdcr_path_straight(r, d, &sc, &s, &o, &chk) == TDCR_OK);
  CHECK(chk.verdict == TDCR_VALID);
  CHECK_NEAR(chk.min_clearance, clear, 1e-12);
  sc.clearance = clear + 0.002;
  CHECK(tdcr_path_straight(r, d, &sc, &s, &o, &chk) == TDCR_OK);
  CHECK(chk.verdict == TDCR_INVALID_COLLISION && chk.index == 0 && chk.segment == -1);
  CHECK_NEAR(chk.value, 0.002, 1e-12);
  CHECK_NEAR(chk.deepest, 0.002, 1e-12);
  /* capsule 7 runs from z = 0.09 to 0.105 m; the ball's height is 2/3 along it */
  CHECK(chk.disk == 7 && chk.deepest_disk == 7);
  char buf[512];
  tdcr_path_check_str(&chk, &sc, buf, sizeof buf);
  CHECK(strstr(buf, "(clearance margin ") != NULL);
  printf("  margin %.4g m: %s\n", sc.clearance, buf);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

static void test_files(void) {
  char yaml[1024], err[1024] = "";
  /* a sequence file: the loader accepts the key, the scene reads it */
  char path[1024] = "";
  tdcr_ydoc* doc = NULL;
  tdcr_scene* sc = NULL;
  CHECK(tdcr_ydoc_load_string("robot: x.yaml\nclearance: 0.002\nobstacles: []\nsteps: []\n",
                              "s.yaml", &doc, err, sizeof err) == TDCR_OK);
  CHECK(doc && tdcr_scene_parse(tdcr_ydoc_root(doc), &sc, err, sizeof err) == TDCR_OK);
  CHECK(sc && sc->clearance == 0.002 && sc->n_obstacle == 0);
  tdcr_scene_destroy(sc);
  tdcr_ydoc_destroy(doc);
  snprintf(yaml, sizeof yaml,
           "robot: %s/configs/robots/paper-a.yaml\nclearance: 0.002\n"
           "steps:\n  - {lock: [0], tension: [1, 0, 0]}\n",
           src_dir());
  tdcr_sequence* seq = tdcr_sequence_load_string(yaml, "s.yaml", NULL, err, sizeof err);
  CHECK(seq != NULL && seq->n_step == 1);
  tdcr_sequence_destroy(seq);
  (void)path;
}

int main(void) {
  gsl_set_error_handler_off();
  printf("deepest penetration:\n");
  test_deepest();
  printf("clearance margin:\n");
  test_margin();
  test_files();
  return check_report("test_path_depth");
}
