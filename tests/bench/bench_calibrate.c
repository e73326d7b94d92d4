/* bench_calibrate.c: time of `lockplan calibrate`'s fit on the shipped
 * synthetic measurements (configs/measurements/synthetic-60.yaml: 60
 * readings, 25 train, E and the three base rotation angles), for Nelder-Mead
 * and Levenberg-Marquardt, with and without the warm start: objective
 * evaluations, model solves (tdcr_solve_step calls), wall and CPU time, the
 * fitted values; then Table I's layout (error of disks 8 and 16 in % of the
 * length per label) from the Nelder-Mead fit.
 *
 *   cmake --preset bench && cmake --build --preset bench -j2
 *   ./build/bench/bench_bench_calibrate [MEASUREMENTS.yaml]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "tdcr_calibrate.h"

#define PI 3.14159265358979323846

static double cpu_now(void) {
  return (double)clock() / CLOCKS_PER_SEC;
}

static int run(const tdcr_measurements* m, tdcr_cal_algorithm alg, int cold,
               tdcr_calib_result* res) {
  tdcr_calib_opts o = m->calib;
  char err[512] = "";
  o.algorithm = alg;
  o.cold = cold;
  double c0 = cpu_now();
  if (tdcr_calibrate(m, &o, res, err, sizeof err)) {
    fprintf(stderr, "calibrate: %s\n", err);
    return -1;
  }
  printf("| %-19s | %-4s | %5d | %6d | %6d | %6.2f | %6.2f | %8.4f | %6.3f %6.3f %6.3f | %.3f |\n",
         alg == TDCR_CAL_LM ? "Levenberg-Marquardt" : "Nelder-Mead", cold ? "cold" : "warm",
         res->n_eval, res->n_solve, res->n_warm, res->time_s, cpu_now() - c0, res->youngs / 1e9,
         res->rotation[0] * 180 / PI, res->rotation[1] * 180 / PI, res->rotation[2] * 180 / PI,
         1000.0 * res->objective);
  return 0;
}

/* Table I: per label, disks 8 and 16: average, median, min, max (% of l) */
static void table(const tdcr_measurements* m, const tdcr_calib_result* res) {
  double* x = malloc((size_t)m->n_reading * sizeof *x);
  double* s = malloc((size_t)m->n_reading * sizeof *s);
  if (!x || !s) goto done;
  printf("\n| label | n | disk | average %% | median %% | min %% | max %% |\n");
  printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (int i = 0; i < m->n_reading; i++) {
    int first = 1;
    for (int j = 0; j < i; j++) first &= strcmp(m->reading[j].label, m->reading[i].label) != 0;
    if (!first) continue;
    for (int disk = 8; disk <= 16; disk += 8) {
      int n = 0;
      for (int j = 0; j < m->n_reading; j++)
        for (int k = 0;
             !strcmp(m->reading[j].label, m->reading[i].label) && k < m->reading[j].n_point; k++)
          if (m->reading[j].point[k].disk == disk) x[n++] = res->reading[j].error[k];
      tdcr_err_stats e;
      double L = 100.0 / m->robot[m->reading[i].robot]->length;
      tdcr_err_stats_compute(x, n, s, &e);
      printf("| %s | %d | %d | %.3f | %.3f | %.3f | %.3f |\n", m->reading[i].label, e.count, disk,
             e.mean * L, e.median * L, e.min * L, e.max * L);
    }
  }
done:
  free(x);
  free(s);
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  const char* path = argc > 1 ? argv[1] : "configs/measurements/synthetic-60.yaml";
  char err[1024] = "";
  tdcr_measurements* m = tdcr_measurements_load(path, err, sizeof err);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return 2;
  }
  printf("%s: %d readings, %d train\n\n", path, m->n_reading, m->calib.train);
  printf(
      "| algorithm | start | evaluations | solves | warm | wall s | cpu s | E GPa | alpha beta "
      "gamma deg | objective mm |\n");
  printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  tdcr_calib_result nm, other;
  int rc = run(m, TDCR_CAL_NELDERMEAD, 0, &nm);
  for (int alg = 0; !rc && alg < 2; alg++)
    for (int cold = !alg; !rc && cold < 2; cold++) {
      rc = run(m, alg ? TDCR_CAL_LM : TDCR_CAL_NELDERMEAD, cold, &other);
      tdcr_calib_result_release(&other);
    }
  if (!rc) table(m, &nm);
  tdcr_calib_result_release(&nm);
  tdcr_measurements_destroy(m);
  return rc ? 1 : 0;
}
