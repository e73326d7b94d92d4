/* bench_plan.c: success rate, time and model solves per plan of the planner
 * on random reachable targets (tests/planner/search/plan_fixture.h): for each
 * prototype of the paper (paper-a, paper-b) and 2 or 3 mechanisms, N random
 * lock sequences (2-3 steps, gravity on) give target shapes at disks 4, 8,
 * 12, 16 within 2 mm, and lockplan's planner is run on each.
 *
 * usage: bench_plan [N] [OBJECTIVE] [SOURCE_DIR]
 *   N          targets per (prototype, mechanism count), default 50
 *   OBJECTIVE  none | min_cmi | max_cmi (measure cmi3), default none
 *   SOURCE_DIR the repository (default $TDCR_SOURCE_DIR or .)
 * Prints one line per configuration and one per target that was not
 * reached, the summary over the prototypes, then a scaling line: paper-a
 * with eight mechanisms (disks 0, 2, 5, 7, 9, 11, 14, 16), N/5 targets.
 * BENCH_DUMP=DIR writes the goal of every target not reached to DIR.
 * Exit code 0 (correctness belongs to the tests).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "planner/search/plan_fixture.h"
#include "bench_util.h"

/* BENCH_DUMP=DIR: the goal of a target that was not reached, with the
 * sequence that made it as comments, to DIR/LABEL-MECH-TARGET.yaml */
static void dump_goal(const char* label, int nm, int t, const char* yaml, const tdcr_step* s, int k,
                      int nt) {
  char name[256];
  snprintf(name, sizeof name, "%s-%d-%d.yaml", label, nm, t);
  FILE* f = bench_dump_open(name);
  if (!f) return;
  fprintf(f, "# target made by %d steps:\n", k);
  for (int i = 0; i < k; i++) {
    fprintf(f, "#   lock [");
    for (int j = 0; j < s[i].n_lock; j++) fprintf(f, "%s%d", j ? ", " : "", s[i].lock[j]);
    fprintf(f, "], tension [");
    for (int j = 0; j < nt; j++) fprintf(f, "%s%.17g", j ? ", " : "", s[i].tension[j]);
    fprintf(f, "]\n");
  }
  fputs(yaml, f);
  fclose(f);
}

typedef struct stats {
  int n, reached, failed;
  double *time, *solves;
} stats;

/* The robot file, or with locks != NULL the same robot with its mechanisms
 * moved to the disks listed (e.g. "[0, 2, 5]"); path gets a file to name in
 * goals (the robot's, whose other parameters are the same). */
static tdcr_robot* bench_robot(const char* path, const char* locks, char* err, size_t err_sz) {
  if (!locks) return tdcr_robot_load(path, err, err_sz);
  char text[8192];
  FILE* f = fopen(path, "r");
  size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
  if (f) fclose(f);
  text[n] = '\0';
  char* at = strstr(text, "disks: [0, 8, 16]");
  if (!at) {
    snprintf(err, err_sz, "robot file: no 'disks: [0, 8, 16]' to replace");
    return NULL;
  }
  char yaml[8192];
  snprintf(yaml, sizeof yaml, "%.*sdisks: %s%s", (int)(at - text), text, locks,
           at + strlen("disks: [0, 8, 16]"));
  return tdcr_robot_load_string(yaml, path, err, err_sz);
}

static void bench_config(const char* src, const char* proto, const char* locks, int n_mech_used,
                         int n_target, const char* objective, stats* all) {
  char path[1024], err[1024], yaml[8192];
  snprintf(path, sizeof path, "%s/configs/robots/%s.yaml", src, proto);
  tdcr_robot* r = bench_robot(path, locks, err, sizeof err);
  char label[64];
  snprintf(label, sizeof label, "%s%s", proto, locks ? "/8" : "");
  if (!r) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  tdcr_data* d = tdcr_data_create(r);
  fixture_rng g = {0x2545F4914F6CDD1Dull ^ (unsigned long long)(n_mech_used * 7919 + proto[6])};
  stats st = {0, 0, 0, calloc((size_t)n_target, sizeof(double)),
              calloc((size_t)n_target, sizeof(double))};
  double gz = -9.81;
  for (int t = 0; t < n_target; t++) {
    int mech[TDCR_MAX_LOCKS], nm = r->n_lock;
    memcpy(mech, r->lock_disk, (size_t)nm * sizeof(int));
    while (nm > n_mech_used) { /* drop a random mechanism */
      int drop = (int)(fixture_uniform(&g) * nm);
      memmove(mech + drop, mech + drop + 1, (size_t)(nm - drop - 1) * sizeof(int));
      nm--;
    }
    tdcr_step s[TDCR_PLAN_MAX_STEPS];
    int k;
    while ((k = fixture_random_sequence(r, d, mech, nm, 3, gz, 0.6, &g, s)) == 0) {
    }
    fixture_goal_yaml(yaml, sizeof yaml, path, r, d, mech, nm, gz, 0.002, objective, "cmi3", 3, 1);
    tdcr_goal* goal = tdcr_goal_load_string(yaml, "bench", r, err, sizeof err);
    if (!goal) {
      fprintf(stderr, "bench goal: %s\n", err);
      exit(1);
    }
    tdcr_plan* p = NULL;
    tdcr_status rc = tdcr_plan_run(r, goal, NULL, &p, err, sizeof err);
    st.n++;
    if (rc) {
      st.failed++;
      printf("  %s %d mech target %d: plan failed: %s\n", label, nm, t, err);
    } else {
      st.time[st.n - 1 - st.failed] = p->time_s;
      st.solves[st.n - 1 - st.failed] = (double)p->n_solve;
      if (p->reached) {
        st.reached++;
      } else {
        char b[256];
        printf(
            "  %s %d mech target %d: not reached (worst %.2f of tolerance, disk error %.2f mm, "
            "%s; target from %d steps)\n",
            label, nm, t, p->alt[0].worst, 1e3 * p->alt[0].disk_error,
            tdcr_plan_structure_str(&p->alt[0], b, sizeof b), k);
        dump_goal(label, nm, t, yaml, s, k, r->n_tendon);
      }
    }
    tdcr_plan_destroy(p);
    tdcr_goal_destroy(goal);
  }
  int ok = st.n - st.failed;
  double tsum = 0, ssum = 0;
  for (int i = 0; i < ok; i++) {
    tsum += st.time[i];
    ssum += st.solves[i];
  }
  for (int i = 0; all && i < ok; i++) {
    all->time[all->n + i] = st.time[i];
    all->solves[all->n + i] = st.solves[i];
  }
  if (all) {
    all->n += ok;
    all->reached += st.reached;
    all->failed += st.failed;
  }
  double tmean = ok ? tsum / ok : (double)NAN, smean = ok ? ssum / ok : (double)NAN;
  double tmed = bench_quantile(st.time, ok, 0.5), t90 = bench_quantile(st.time, ok, 0.9);
  double tmax = bench_quantile(st.time, ok, 1.0), smed = bench_quantile(st.solves, ok, 0.5);
  printf(
      "bench_plan: %-9s %d mechanisms, objective %-7s: reached %d/%d (%.1f %%), time per plan "
      "median %.3f s, mean %.3f s, p90 %.3f s, max %.3f s; solves per plan median %.0f, "
      "mean %.0f\n",
      label, n_mech_used, objective, st.reached, st.n, 100.0 * st.reached / st.n, tmed, tmean, t90,
      tmax, smed, smean);
  fflush(stdout);
  free(st.time);
  free(st.solves);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  int n = argc > 1 ? atoi(argv[1]) : 50;
  const char* objective = argc > 2 ? argv[2] : "none";
  const char* src = argc > 3 ? argv[3] : getenv("TDCR_SOURCE_DIR");
  if (!src) src = ".";
  if (n < 1) n = 1;
  stats all = {0, 0, 0, calloc((size_t)(4 * n), sizeof(double)),
               calloc((size_t)(4 * n), sizeof(double))};
  const char* protos[2] = {"paper-a", "paper-b"};
  for (int p = 0; p < 2; p++)
    for (int m = 2; m <= 3; m++) bench_config(src, protos[p], NULL, m, n, objective, &all);
  double tmed = bench_quantile(all.time, all.n, 0.5), smed = bench_quantile(all.solves, all.n, 0.5);
  int total = all.n + all.failed;
  printf(
      "bench_plan: all: reached %d/%d (%.1f %%), median time per plan %.3f s, median solves "
      "per plan %.0f\n",
      all.reached, total, 100.0 * all.reached / total, tmed, smed);
  /* scaling: paper-a with eight mechanisms, not in the figures above */
  bench_config(src, "paper-a", "[0, 2, 5, 7, 9, 11, 14, 16]", 8, n / 5 > 5 ? n / 5 : 5, objective,
               NULL);
  free(all.time);
  free(all.solves);
  return 0;
}
