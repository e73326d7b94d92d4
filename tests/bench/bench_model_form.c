/* bench_model_form.c: speed against model-form error (issue 25, item 4):
 * the paper's PCC model against the Cosserat-rod model (model/cosserat/) on
 * the same robots and sequences. Built with -DTDCR_BUILD_BENCH=ON, never run
 * by ctest.
 *
 * Usage: bench_model_form [OUT.csv [SOURCE_DIR]]
 *   OUT.csv     one row per scene and step (default bench_model_form.csv)
 *   SOURCE_DIR  where configs/ is (default $TDCR_SOURCE_DIR, else the
 *               directory this file was compiled from)
 *
 * Scenes: Cases 1-3 and the tip-load variants (configs/sequences/), and 40
 * seeded random two-step sequences on robot paper-a (gravity, friction 0.1,
 * 50 g pretension): {0} then {0, 8}, or {16} then {8, 16}, one or two
 * tendons at 0..3 N per step, and in half of them a tip load of 0..0.05 N in
 * a random direction in the second step.
 * Columns: the difference of the two models' disk centres after each step
 * (tip and worst disk, mm and % of length), the tip's bend angle (the angle
 * between the tip's z and the base's, Cosserat), both models' solve times
 * per step (thread CPU time, median over repetitions of the whole sequence
 * from the straight robot, divided by its steps), and the Cosserat model's
 * own discretisation error (its default 2 RK4 steps per subsegment against
 * 16, tip, mm).
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "bench_form.h"

#ifndef TDCR_SOURCE_DIR_DEFAULT
#define TDCR_SOURCE_DIR_DEFAULT "."
#endif

static unsigned long long rng_state = 0x9e3779b97f4a7c15ULL;
static double urand(void) { /* xorshift64*, a fixed seed: the same scenes every run */
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  return (double)((rng_state * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}

static void random_tensions(tdcr_step* s) {
  int a = (int)(urand() * 3), b = (int)(urand() * 3);
  s->tension[a] = 3.0 * urand();
  if (urand() < 0.5) s->tension[b] += 3.0 * urand();
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  const char* out = argc > 1 ? argv[1] : "bench_model_form.csv";
  const char* src = argc > 2 ? argv[2] : getenv("TDCR_SOURCE_DIR");
  if (!src) src = TDCR_SOURCE_DIR_DEFAULT;
  form_row* rows = calloc(512, sizeof(form_row));
  int n_row = 0;
  char path[1024], err[512];
  const char* cases[] = {"case1", "case2", "case3", "case1-tipload", "case2-tipload"};
  for (int i = 0; i < 5; i++) {
    snprintf(path, sizeof path, "%s/configs/sequences/%s.yaml", src, cases[i]);
    tdcr_sequence* seq = tdcr_sequence_load(path, NULL, err, sizeof err);
    if (!seq) {
      fprintf(stderr, "%s\n", err);
      return 2;
    }
    tdcr_robot* r = tdcr_sequence_take_robot(seq);
    n_row += form_run_scene(cases[i], r, seq->step, seq->n_step, rows + n_row);
    tdcr_robot_destroy(r);
    tdcr_sequence_destroy(seq);
  }
  snprintf(path, sizeof path, "%s/configs/robots/paper-a.yaml", src);
  tdcr_robot* ra = tdcr_robot_load(path, err, sizeof err);
  if (!ra) {
    fprintf(stderr, "%s\n", err);
    return 2;
  }
  for (int i = 0; i < 40; i++) {
    tdcr_step st[2];
    memset(st, 0, sizeof st);
    int distal = i % 2;
    for (int k = 0; k < 2; k++) {
      st[k].gravity[2] = -9.81;
      random_tensions(st + k);
    }
    st[0].n_lock = 1;
    st[0].lock[0] = distal ? 16 : 0;
    st[1].n_lock = 2;
    st[1].lock[0] = distal ? 8 : 0;
    st[1].lock[1] = distal ? 16 : 8;
    if (i % 4 >= 2) {
      double th = acos(2 * urand() - 1), ph = 2 * 3.14159265358979 * urand(), f = 0.05 * urand();
      st[1].n_load = 1;
      st[1].load[0].disk = ra->n_disk;
      st[1].load[0].force[0] = f * sin(th) * cos(ph);
      st[1].load[0].force[1] = f * sin(th) * sin(ph);
      st[1].load[0].force[2] = f * cos(th);
    }
    char name[64];
    snprintf(name, sizeof name, "random%02d", i);
    n_row += form_run_scene(name, ra, st, 2, rows + n_row);
  }
  tdcr_robot_destroy(ra);

  char tmp[1100];
  snprintf(tmp, sizeof tmp, "%s.tmp", out);
  FILE* f = fopen(tmp, "w");
  if (f) {
    fprintf(f,
            "scene,step,pcc_converged,cosserat_converged,tip_diff_mm,worst_disk_diff_mm,"
            "tip_diff_pct_length,worst_disk_diff_pct_length,tip_bend_deg,pcc_time_s,"
            "cosserat_time_s,cosserat_rk_error_mm\n");
    for (int i = 0; i < n_row; i++) {
      const form_row* w = rows + i;
      fprintf(f, "%s,%d,%d,%d,%.6f,%.6f,%.5f,%.5f,%.3f,%.4e,%.4e,%.2e\n", w->scene, w->step,
              w->ok_p, w->ok_c, w->tip_mm, w->worst_mm, w->tip_pct, w->worst_pct, w->bend_deg,
              w->t_pcc, w->t_cos, w->rk_mm);
    }
    fclose(f);
    rename(tmp, out);
  }
  printf("%-15s %4s %9s %9s %7s %7s %8s %10s %10s %9s\n", "scene", "step", "tip mm", "worst mm",
         "tip %L", "wst %L", "bend deg", "PCC ms", "Coss ms", "RK err mm");
  int bins[4] = {0, 0, 0, 0}, nfail = 0;
  double bmax[4] = {0, 0, 0, 0}, rk_max = 0.0, ratio[512];
  int n_ratio = 0;
  for (int i = 0; i < n_row; i++) {
    const form_row* w = rows + i;
    if (!w->ok_p || !w->ok_c) {
      nfail++;
      printf("%-15s %4d  not converged (pcc %d, cosserat %d)\n", w->scene, w->step, w->ok_p,
             w->ok_c);
      continue;
    }
    if (i < 13 || i % 8 == 0)
      printf("%-15s %4d %9.3f %9.3f %7.3f %7.3f %8.1f %10.3f %10.3f %9.1e\n", w->scene, w->step,
             w->tip_mm, w->worst_mm, w->tip_pct, w->worst_pct, w->bend_deg, 1e3 * w->t_pcc,
             1e3 * w->t_cos, w->rk_mm);
    int b = w->bend_deg < 30 ? 0 : (w->bend_deg < 60 ? 1 : (w->bend_deg < 90 ? 2 : 3));
    bins[b]++;
    bmax[b] = fmax(bmax[b], w->worst_pct);
    rk_max = fmax(rk_max, w->rk_mm);
    if (w->step == 0) ratio[n_ratio++] = w->t_cos / w->t_pcc;
  }
  printf("\nworst-disk difference PCC - Cosserat by the tip's bend angle (%% of length):\n");
  const char* lab[4] = {"< 30 deg", "30-60 deg", "60-90 deg", ">= 90 deg"};
  for (int b = 0; b < 4; b++) printf("  %-10s %3d steps, max %.3f %%\n", lab[b], bins[b], bmax[b]);
  printf(
      "Cosserat time / PCC time per step: median %.2f over %d scenes; Cosserat RK4 error "
      "(2 vs 16 steps per subsegment) max %.1e mm; %d steps did not converge\n",
      bench_quantile(ratio, n_ratio, 0.5), n_ratio, rk_max, nfail);
  free(rows);
  return 0;
}
