/* bench_form.h: the model-form comparison of the benchmarks, shared by
 * bench_model_form.c (one row per step) and bench_model.c (its table's
 * model-form columns per scene): the paper's PCC model against the
 * Cosserat-rod model (model/cosserat/) on the same robot and sequence.
 * Static functions: each benchmark is one translation unit. */
#ifndef TDCR_BENCH_FORM_H
#define TDCR_BENCH_FORM_H

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "bench_util.h"
#include "tdcr_cosserat.h"
#include "tdcr_model.h"

static inline double form_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static inline double form_dist3(const double* a, const double* b) {
  double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return sqrt(dx * dx + dy * dy + dz * dz);
}

typedef struct form_row {
  char scene[64];
  int step;
  int ok_p, ok_c;
  double tip_mm, worst_mm, tip_pct, worst_pct, bend_deg, t_pcc, t_cos, rk_mm;
} form_row;

/* Solve a whole sequence with each model (default options: PCC's
 * tdcr_solve_opts_default, the Cosserat model's defaults) from the straight
 * robot; rows gets one row per step: the two models' disk-centre
 * differences (tip and worst disk, mm and % of length), the tip's bend
 * angle (Cosserat), both models' times per step (thread CPU time, median
 * over >= 7 repetitions and ~0.3 s of the whole sequence, divided by its
 * steps) and the Cosserat model's RK4 error (2 against 16 steps per
 * subsegment, tip, mm). Returns n_step. */
static inline int form_run_scene(const char* name, const tdcr_robot* r, const tdcr_step* steps,
                                 int n_step, form_row* rows) {
  tdcr_data* p = tdcr_data_create(r);
  tdcr_cosserat_data* c = tdcr_cosserat_data_create(r, NULL);
  tdcr_cosserat_opts o16;
  tdcr_cosserat_opts_default(&o16);
  o16.steps_per_subsegment = 16;
  tdcr_cosserat_data* c16 = tdcr_cosserat_data_create(r, &o16);
  int n = r->n_disk;
  for (int k = 0; k < n_step; k++) {
    form_row* w = rows + k;
    memset(w, 0, sizeof *w);
    snprintf(w->scene, sizeof w->scene, "%.63s", name);
    w->step = k;
    w->ok_p = tdcr_solve_step(r, p, steps + k) == TDCR_OK;
    w->ok_c = tdcr_cosserat_solve_step(r, c, steps + k) == TDCR_OK;
    int ok16 = tdcr_cosserat_solve_step(r, c16, steps + k) == TDCR_OK;
    if (!w->ok_p || !w->ok_c) continue;
    double worst = 0.0;
    for (int j = 1; j <= n; j++) worst = fmax(worst, form_dist3(p->pos + 3 * j, c->pos + 3 * j));
    w->tip_mm = 1e3 * form_dist3(p->pos + 3 * n, c->pos + 3 * n);
    w->worst_mm = 1e3 * worst;
    w->tip_pct = 100.0 * w->tip_mm * 1e-3 / r->length;
    w->worst_pct = 100.0 * worst / r->length;
    w->bend_deg = acos(fmin(1.0, fmax(-1.0, c->rot[9 * n + 8]))) * 180.0 / 3.14159265358979;
    w->rk_mm = ok16 ? 1e3 * form_dist3(c->pos + 3 * n, c16->pos + 3 * n) : (double)NAN;
  }
  /* times: whole sequences from straight, median of repetitions */
  double tp[64], tc[64];
  int rep = 0;
  double spent = 0.0;
  while (rep < 64 && (rep < 7 || spent < 0.3)) {
    double t0 = form_now();
    tdcr_data_reset(r, p);
    for (int k = 0; k < n_step; k++) tdcr_solve_step(r, p, steps + k);
    double t1 = form_now();
    tdcr_cosserat_data_reset(r, c);
    for (int k = 0; k < n_step; k++) tdcr_cosserat_solve_step(r, c, steps + k);
    double t2 = form_now();
    tp[rep] = (t1 - t0) / n_step;
    tc[rep] = (t2 - t1) / n_step;
    spent += t2 - t0;
    rep++;
  }
  double mp = bench_quantile(tp, rep, 0.5), mc = bench_quantile(tc, rep, 0.5);
  for (int k = 0; k < n_step; k++) {
    rows[k].t_pcc = mp;
    rows[k].t_cos = mc;
  }
  tdcr_cosserat_data_destroy(c16);
  tdcr_cosserat_data_destroy(c);
  tdcr_data_destroy(p);
  return n_step;
}

#endif
