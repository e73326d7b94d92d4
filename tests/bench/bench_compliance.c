/* bench_compliance.c: time of one tip compliance (tdcr_compliance +
 * tdcr_cmi_compute) against the finite-difference path and against one
 * solve, on configs/robots/ideal-16.yaml at a locked S-shape, and the time
 * of the fig7 sweep. Built with -DTDCR_BUILD_BENCH=ON (preset bench), never
 * run by ctest. Usage: bench_compliance [SOURCE_DIR]
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "tdcr_model.h"
#include "tdcr_stiffness.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  const char* src = argc > 1 ? argv[1] : ".";
  char path[1024], err[1024];
  snprintf(path, sizeof path, "%s/configs/robots/ideal-16.yaml", src);
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  if (!r) {
    fprintf(stderr, "%s\n", err);
    return 2;
  }
  tdcr_data* d = tdcr_data_create(r);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  double tau = tdcr_tau_quarter(r);
  tdcr_step s[2];
  memset(s, 0, sizeof s);
  s[0].n_lock = 1;
  s[0].tension[0] = tau;
  s[1].n_lock = 2;
  s[1].lock[1] = 8;
  s[1].tension[1] = s[1].tension[2] = 2 * tau;
  double t0 = now();
  int reps = 200;
  for (int i = 0; i < reps; i++) {
    tdcr_data_reset(r, d);
    tdcr_solve_step(r, d, s);
    tdcr_solve_step(r, d, s + 1);
  }
  double t_solve = (now() - t0) / (2 * reps);
  double C[36];
  tdcr_cmi m;
  t0 = now();
  for (int i = 0; i < reps; i++) {
    tdcr_compliance(r, d, w, C);
    tdcr_cmi_compute(C, &m);
  }
  double t_an = (now() - t0) / reps;
  t0 = now();
  for (int i = 0; i < reps / 10; i++) tdcr_compliance_fd(r, d, w, NULL, C);
  double t_fd = (now() - t0) / (reps / 10);
  printf("ideal-16, S-shape locked {0,8} (%d unknowns):\n", tdcr_n_unknown(r, d));
  printf("  solve step (mean of both steps)     %8.3f ms\n", 1e3 * t_solve);
  printf("  compliance + CMI (analytic)         %8.3f ms\n", 1e3 * t_an);
  printf("  compliance by finite differences    %8.3f ms (12 re-solves)\n", 1e3 * t_fd);

  snprintf(path, sizeof path, "%s/configs/sweeps/fig7.yaml", src);
  tdcr_sweep* sw = tdcr_sweep_load(path, err, sizeof err);
  tdcr_sweep_result* res = NULL;
  if (!sw || tdcr_sweep_run(sw, NULL, NULL, NULL, &res, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    return 2;
  }
  printf("fig7 sweep: %d runs in %.3f s\n", res->n_row, res->time_s);
  tdcr_sweep_result_destroy(res);
  tdcr_sweep_destroy(sw);
  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
  return 0;
}
