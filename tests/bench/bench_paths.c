/* bench_paths.c: time per transition and validity checks per second of the
 * tension-path planner (planner/paths/transition.c), on
 * configs/sequences/obstacle-demo.yaml: the transition from step 1 to
 * step 2, planned with OMPL with the scene's obstacles (the straight
 * interpolation hits the ball) and without them (OMPL forced with
 * try_straight off), over several seeds; and the straight-line check of
 * the same transition. Built with -DTDCR_BUILD_BENCH=ON (preset bench),
 * never run by ctest. Usage: bench_paths [SOURCE_DIR] [RUNS]
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "tdcr_planner.h"
#include "tdcr_paths.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* plan step 1 -> 2 `runs` times with seeds 1..runs; print one line */
static void bench(const char* label, const tdcr_robot* r, tdcr_data* d, const tdcr_state* s1,
                  const tdcr_sequence* seq, const tdcr_scene* sc, const char* planner,
                  int try_straight, int runs) {
  double* t = calloc((size_t)runs, sizeof *t);
  long checks = 0;
  double total = 0.0, plan = 0.0;
  int ok = 0, waypoints = 0;
  for (int i = 0; t && i < runs; i++) {
    tdcr_path_opts o;
    tdcr_path_opts_default(&o);
    o.planner = planner;
    o.seed = (unsigned long)i + 1;
    o.try_straight = try_straight;
    tdcr_state_restore(r, d, s1);
    tdcr_path_result res;
    double t0 = now();
    tdcr_status st = tdcr_path_plan(r, d, sc, &seq->step[1], &o, &res);
    t[i] = now() - t0;
    total += t[i];
    plan += res.plan_time_s;
    checks += res.n_check;
    if (st == TDCR_OK) {
      ok++;
      waypoints += res.path.n_point;
    }
    tdcr_path_result_release(&res);
  }
  if (t) qsort(t, (size_t)runs, sizeof *t, cmp);
  printf(
      "%-22s %-11s %3d/%-3d  median %7.1f ms  mean %7.1f ms (OMPL %5.1f%%)  %8.0f checks/s  "
      "%4.1f waypoints\n",
      label, planner, ok, runs, t ? 1e3 * t[runs / 2] : 0.0, 1e3 * total / runs,
      100.0 * plan / total, (double)checks / total, ok ? (double)waypoints / ok : 0.0);
  free(t);
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  const char* src = argc > 1 ? argv[1] : ".";
  int runs = argc > 2 ? atoi(argv[2]) : 20;
  if (runs < 1) runs = 1;
  char path[1024], err[1024] = "";
  snprintf(path, sizeof path, "%s/configs/sequences/obstacle-demo.yaml", src);
  tdcr_sequence* seq = tdcr_sequence_load(path, NULL, err, sizeof err);
  tdcr_robot* r = seq ? tdcr_robot_load(seq->robot_path, err, sizeof err) : NULL;
  tdcr_scene* sc = r ? tdcr_scene_load(path, err, sizeof err) : NULL;
  tdcr_scene* empty = tdcr_scene_create();
  if (!sc || !empty) {
    fprintf(stderr, "%s\n", err);
    return 2;
  }
  tdcr_data* d = tdcr_data_create(r);
  tdcr_state* s1 = tdcr_state_create(r);
  if (tdcr_solve_step(r, d, &seq->step[0]) != TDCR_OK) {
    fprintf(stderr, "step 1 does not solve\n");
    return 1;
  }
  tdcr_state_save(d, s1);
  printf("bench_paths: %s, transition step 1 -> 2 (%d obstacles), %d seeds each\n", path,
         sc->n_obstacle, runs);

  /* the straight-line check alone */
  tdcr_path_opts o;
  tdcr_path_opts_default(&o);
  tdcr_path_check chk;
  int reps = 5 * runs;
  long solves = 0;
  double t0 = now();
  for (int i = 0; i < reps; i++) {
    tdcr_state_restore(r, d, s1);
    tdcr_path_straight(r, d, empty, &seq->step[1], &o, &chk);
    solves += chk.n_solve;
  }
  double dt = now() - t0;
  printf(
      "%-22s %-11s          %7.2f ms per check of the whole segment, %ld states, %8.0f "
      "checks/s\n",
      "straight, no obstacles", "-", 1e3 * dt / reps, solves / reps, solves / dt);

  bench("obstacles", r, d, s1, seq, sc, "RRTConnect", 1, runs);
  bench("no obstacles (forced)", r, d, s1, seq, empty, "RRTConnect", 0, runs);
  bench("obstacles", r, d, s1, seq, sc, "KPIECE1", 1, runs);
  bench("obstacles", r, d, s1, seq, sc, "BITstar", 1, runs);
  bench("obstacles", r, d, s1, seq, sc, "PRM", 1, runs);

  tdcr_state_destroy(s1);
  tdcr_data_destroy(d);
  tdcr_scene_destroy(empty);
  tdcr_scene_destroy(sc);
  tdcr_robot_destroy(r);
  tdcr_sequence_destroy(seq);
  return 0;
}
