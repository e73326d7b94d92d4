/* bench_draw.c: time to draw the robot (planner/draw/), from solved shapes
 * to the bytes of the picture: one step of Case 3 and all three steps
 * overlaid (--step all), as PNG (cairo), SVG and HTML, iso and grid views,
 * at the default page size (1000 x 750). The solves are done once before
 * and timed apart (the replay line). Median of RUNS renders into a
 * temporary file. Built with -DTDCR_BUILD_BENCH=ON (preset bench), never
 * run by ctest. Usage: bench_draw [SOURCE_DIR] [RUNS]
 * The targets: one step under 20 ms, all three under 50 ms.
 * A measurements file of three readings (tdcr_measurements_synthesize on
 * paper-a: 2-3 steps each, four measured disks) is timed the same way:
 * tdcr_draw_measurements (its solves, as calibrate evaluates the readings)
 * apart, then the renders of all three readings.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "tdcr_draw.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU time of this process: what a render costs when other jobs share the cores */
static double cpu(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static void bench(const char* label, const tdcr_drawing* dr, tdcr_view view, int step,
                  tdcr_draw_format fmt, int runs) {
  double* t = calloc((size_t)runs, sizeof *t);
  double* c = calloc((size_t)runs, sizeof *c);
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = view;
  o.step = step;
  const tdcr_drawing* drs[1] = {dr};
  long bytes = 0;
  for (int i = 0; t && i < runs; i++) {
    FILE* f = tmpfile();
    double t0 = now(), c0 = cpu();
    tdcr_status st = tdcr_draw_write(drs, 1, &o, fmt, f, NULL, 0);
    fflush(f);
    t[i] = now() - t0;
    c[i] = cpu() - c0;
    bytes = ftell(f);
    fclose(f);
    if (st != TDCR_OK) {
      printf("%-34s failed: %s\n", label, tdcr_status_str(st));
      free(t);
      free(c);
      return;
    }
  }
  if (!t || !c) return;
  qsort(t, (size_t)runs, sizeof *t, cmp);
  qsort(c, (size_t)runs, sizeof *c, cmp);
  printf("%-34s wall median %7.2f ms min %7.2f ms, cpu median %7.2f ms (%ld bytes)\n", label,
         1e3 * t[runs / 2], 1e3 * t[0], 1e3 * c[runs / 2], bytes);
  free(t);
  free(c);
}

/* three synthetic readings on paper-a: solved into a drawing, then rendered */
static int bench_measurements(const char* src, int runs) {
  char rp[1024], err[1024] = "";
  snprintf(rp, sizeof rp, "%s/configs/robots/paper-a.yaml", src);
  tdcr_robot* r = tdcr_robot_load(rp, err, sizeof err);
  tdcr_synth_opts so;
  tdcr_synth_opts_default(&so);
  so.n_free = 3;
  so.n_weight = 0;
  tdcr_measurements* m = NULL;
  const tdcr_robot* robots[1] = {r};
  const char* paths[1] = {rp};
  if (!r || tdcr_measurements_synthesize(robots, paths, 1, &so, &m, err, sizeof err) != TDCR_OK) {
    fprintf(stderr, "bench_draw: measurements: %s\n", err);
    tdcr_robot_destroy(r);
    return 1;
  }
  double best = 1e9;
  tdcr_drawing* dr = NULL;
  for (int i = 0; i < runs; i++) { /* the fastest of the runs: solves from straight each time */
    tdcr_drawing_destroy(dr);
    dr = tdcr_drawing_create(m->robot[0]);
    double t0 = now();
    tdcr_status st = tdcr_draw_measurements(dr, m, NULL, err, sizeof err);
    best = fmin(best, now() - t0);
    if (st != TDCR_OK) {
      fprintf(stderr, "bench_draw: measurements: %s\n", err);
      break;
    }
  }
  int steps = 0;
  for (int i = 0; i < m->n_reading; i++) steps += m->reading[i].n_step;
  printf("\nMeasurements: %d synthetic readings (%d steps) on paper-a, 4 disks each\n",
         m->n_reading, steps);
  printf("%-34s %7.2f ms (min; the readings' solves)\n", "tdcr_draw_measurements", 1e3 * best);
  bench("PNG, iso, all 3 readings", dr, TDCR_VIEW_ISO, 0, TDCR_DRAW_PNG, runs);
  bench("PNG, iso, one reading", dr, TDCR_VIEW_ISO, 2, TDCR_DRAW_PNG, runs);
  bench("SVG, iso, all 3 readings", dr, TDCR_VIEW_ISO, 0, TDCR_DRAW_SVG, runs);
  bench("HTML, all 3 readings", dr, TDCR_VIEW_ISO, 0, TDCR_DRAW_HTML, runs);
  tdcr_drawing_destroy(dr);
  tdcr_measurements_destroy(m);
  tdcr_robot_destroy(r);
  return 0;
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  const char* src = argc > 1 ? argv[1] : ".";
  int runs = argc > 2 ? atoi(argv[2]) : 30;
  if (runs < 1) runs = 1;
  char rp[1024], sp[1024], err[1024] = "";
  snprintf(rp, sizeof rp, "%s/configs/robots/paper-b.yaml", src);
  snprintf(sp, sizeof sp, "%s/configs/sequences/case3.yaml", src);
  tdcr_robot* r = tdcr_robot_load(rp, err, sizeof err);
  tdcr_sequence* seq = r ? tdcr_sequence_load(sp, r, err, sizeof err) : NULL;
  if (!seq) {
    fprintf(stderr, "bench_draw: %s\n", err);
    return 1;
  }
  tdcr_data* d = tdcr_data_create(r);
  tdcr_drawing* dr = tdcr_drawing_create(r);
  double t0 = now();
  tdcr_status st = tdcr_draw_replay(dr, r, d, seq->step, NULL, seq->n_step, 0.05, 3, NULL);
  double t_replay = now() - t0;
  if (st != TDCR_OK) {
    fprintf(stderr, "bench_draw: replay: %s\n", d->errmsg);
    return 1;
  }
  printf("Case 3 (paper-b, 16 disks), 1000 x 750 px, %d runs\n", runs);
  printf("%-34s %7.2f ms (3 model solves, not part of drawing)\n", "replay of the sequence",
         1e3 * t_replay);
  bench("PNG, iso, one step (step 3)", dr, TDCR_VIEW_ISO, 3, TDCR_DRAW_PNG, runs);
  bench("PNG, iso, all 3 steps", dr, TDCR_VIEW_ISO, 0, TDCR_DRAW_PNG, runs);
  bench("PNG, grid (4 views), all 3 steps", dr, TDCR_VIEW_GRID, 0, TDCR_DRAW_PNG, runs);
  bench("SVG, iso, one step (step 3)", dr, TDCR_VIEW_ISO, 3, TDCR_DRAW_SVG, runs);
  bench("SVG, iso, all 3 steps", dr, TDCR_VIEW_ISO, 0, TDCR_DRAW_SVG, runs);
  bench("HTML, all 3 steps", dr, TDCR_VIEW_ISO, 0, TDCR_DRAW_HTML, runs);
  tdcr_drawing_destroy(dr);
  tdcr_data_destroy(d);
  tdcr_sequence_destroy(seq);
  tdcr_robot_destroy(r);
  return bench_measurements(src, runs);
}
