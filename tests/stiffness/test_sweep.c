/* test_sweep.c: sweep files, runs and CSV (stiffness/sweep_file.c,
 * stiffness/sweep.c; their charts: tests/planner/draw/test_chart.c), and the paper's qualitative
 * findings of section VI-C on the preset configs/sweeps/fig7.yaml:
 *
 *  1. locking lowers the CMI: every locked run is below the unlocked robot;
 *  2. configuration 1 (proximal portion locked): CMI falls as d grows;
 *     configuration 2 (distal portion locked): it rises. For the C-shape
 *     strictly at every d; for the S-shape as a trend (Spearman rank
 *     correlation with d below -0.5, resp. above 0.5, and the end values
 *     two decades apart): the S curves are not monotone in this model
 *     (configuration 1 rises again between d = 10 and 13, configuration 2
 *     has a hump at d = 4..5 and a dip at d = 9), which is printed;
 *  3. the two configurations are "close" when the locked part is 30-70 %
 *     of the length: at the same d (the x axis of Fig. 7), for d = 5..11
 *     (locked fractions d/16 and 1 - d/16 both in 31..69 %), the curves
 *     cross, and their log10 CMI6 differ by at most half the difference at
 *     the ends of the range (d = 1 and d = 15). The paper's statement is
 *     relative to a log plot spanning ~3 decades; "not significant" can only
 *     mean small against what the lock placement changes elsewhere, and
 *     half the end contrast is the loosest reading that still separates the
 *     band from the ends.
 * The unlocked C-shape CMI is printed in each unit system (the paper
 * reports 1.36 in unstated units).
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_model.h"
#include "tdcr_stiffness.h"

static char src_dir[900];

static void source_path(char* buf, size_t n, const char* rel) {
  snprintf(buf, n, "%s/%s", src_dir, rel);
}

typedef struct progress_log {
  int calls, last_done, total, stop_after;
} progress_log;

static int on_progress(void* user, int done, int total, const tdcr_sweep_row* row) {
  progress_log* p = user;
  CHECK(done == p->last_done + 1 && row != NULL && row->index == done - 1);
  p->calls++;
  p->last_done = done;
  p->total = total;
  return p->stop_after > 0 && done >= p->stop_after;
}

/* log10 CMI6 of configuration cfg and shape sh at d = 1..15 into v[1..15] */
static int curve(const tdcr_sweep_result* res, const char* cfg, const char* sh, double* v) {
  int n = 0;
  for (int i = 0; i < res->n_row; i++) {
    const tdcr_sweep_row* r = res->row + i;
    if (r->d < 1 || strcmp(r->configuration, cfg) || strcmp(r->shape, sh)) continue;
    CHECK(r->converged && r->status == TDCR_OK);
    v[r->d] = r->cmi.log10_cmi6_si;
    n++;
  }
  return n;
}

static double spearman(const double* v, int lo, int hi) {
  int n = hi - lo + 1;
  double s = 0.0;
  for (int i = lo; i <= hi; i++) {
    int rank = 0; /* rank of v[i] among v[lo..hi]; d's rank is i - lo */
    for (int j = lo; j <= hi; j++) rank += v[j] < v[i];
    s += (double)(rank - (i - lo)) * (rank - (i - lo));
  }
  return 1.0 - 6.0 * s / ((double)n * ((double)n * n - 1.0));
}

static void check_close_band(const char* shape, const double* c1, const double* c2) {
  double end = fmin(fabs(c1[1] - c2[1]), fabs(c1[15] - c2[15])), band = 0.0;
  int cross = 0;
  for (int d = 5; d <= 11; d++) {
    band = fmax(band, fabs(c1[d] - c2[d]));
    if (d < 11 && (c1[d] - c2[d]) * (c1[d + 1] - c2[d + 1]) <= 0.0) cross = 1;
  }
  printf(
      "%s-shape: configurations 1 and 2 differ by at most %.3f decades for d = 5..11, "
      "%.3f at d = 1, %.3f at d = 15 (close: <= half of %.3f)\n",
      shape, band, fabs(c1[1] - c2[1]), fabs(c1[15] - c2[15]), end);
  CHECK(cross);
  CHECK(band <= 0.5 * end);
}

static void test_fig7(void) {
  char path[1024], err[1024];
  source_path(path, sizeof path, "configs/sweeps/fig7.yaml");
  tdcr_sweep* s = tdcr_sweep_load(path, err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  CHECK(tdcr_sweep_robot(s) != NULL && tdcr_sweep_robot(s)->n_disk == 16);
  CHECK(strstr(tdcr_sweep_robot_path(s), "ideal-16.yaml") != NULL);
  CHECK(tdcr_sweep_n_run(s, NULL) == 61); /* 4 cases x 15 values of d + the unlocked robot */
  tdcr_sweep_size z;
  CHECK(tdcr_sweep_estimate(s, NULL, &z) == TDCR_OK);
  /* 60 two-step runs and one one-step run of 16 disks: (120 + 1) x 16^2 */
  CHECK(z.runs == 61 && z.max_disks == 16 && z.work == 121.0 * 256.0);
  /* bytes and seconds are the estimate's cost model (no run is timed) */
  CHECK(z.bytes > 61.0 * sizeof(tdcr_sweep_row) && z.seconds > 0);
  CHECK(tdcr_sweep_chart_cmi(s) == TDCR_CMI6_SI);
  progress_log log = {0, 0, 0, 0};
  tdcr_sweep_result* res = NULL;
  CHECK(tdcr_sweep_run(s, NULL, on_progress, &log, &res, err, sizeof err) == TDCR_OK);
  if (!res) {
    fprintf(stderr, "%s\n", err);
    tdcr_sweep_destroy(s);
    return;
  }
  CHECK(res->n_row == 61 && res->n_failed == 0 && log.calls == 61 && log.total == 61);
  printf("fig7 sweep: %d runs in %.3f s (this build)\n", res->n_row, res->time_s);

  double c1C[16], c2C[16], c1S[16], c2S[16];
  CHECK(curve(res, "1", "C", c1C) == 15 && curve(res, "2", "C", c2C) == 15);
  CHECK(curve(res, "1", "S", c1S) == 15 && curve(res, "2", "S", c2S) == 15);
  const tdcr_sweep_row* u = NULL;
  for (int i = 0; i < res->n_row; i++)
    if (res->row[i].d < 0) u = res->row + i;
  CHECK(u != NULL && strcmp(u->configuration, "unlocked") == 0);
  if (!u) goto done;
  printf("unlocked C-shape (tau = %.6f N on tendon 1):\n", u->tau);
  printf("  cmi6 = %.6g rad^3/N^6 with C in SI (m, N, N*m, rad); log10 %.4f\n", u->cmi.cmi6_si,
         u->cmi.log10_cmi6_si);
  printf("  cmi6 = %.6g rad^3/N^6 with C in (mm, N, N*mm, rad); log10 %.4f\n", u->cmi.cmi6_mm,
         u->cmi.log10_cmi6_mm);
  printf("  cmi3 = %.6g m^3/N^3; log10 %.4f\n", u->cmi.cmi3_si, u->cmi.log10_cmi3_si);
  printf("  cmi3 = %.6g mm^3/N^3; log10 %.4f\n", u->cmi.cmi3_mm, u->cmi.log10_cmi3_mm);
  printf("  (the paper: 1.36, units not stated)\n");
  printf("log10 CMI6 (rad^3/N^6):\n   d  C/conf1  C/conf2  S/conf1  S/conf2\n");
  for (int d = 1; d <= 15; d++)
    printf("  %2d  %7.3f  %7.3f  %7.3f  %7.3f\n", d, c1C[d], c2C[d], c1S[d], c2S[d]);

  /* 1. locking lowers the CMI */
  for (int d = 1; d <= 15; d++) {
    CHECK(c1C[d] < u->cmi.log10_cmi6_si && c2C[d] < u->cmi.log10_cmi6_si);
    CHECK(c1S[d] < u->cmi.log10_cmi6_si && c2S[d] < u->cmi.log10_cmi6_si);
  }
  /* 2. configuration 1 falls with d, configuration 2 rises */
  for (int d = 1; d < 15; d++) {
    CHECK(c1C[d + 1] < c1C[d]);
    CHECK(c2C[d + 1] > c2C[d]);
  }
  double r1 = spearman(c1S, 1, 15), r2 = spearman(c2S, 1, 15);
  printf(
      "S-shape: Spearman rank correlation with d: configuration 1 %.3f, configuration 2 "
      "%.3f\n",
      r1, r2);
  CHECK(r1 < -0.5 && r2 > 0.5);
  CHECK(c1S[1] - c1S[15] > 2.0 && c2S[15] - c2S[1] > 2.0);
  CHECK(c1C[1] - c1C[15] > 2.0 && c2C[15] - c2C[1] > 2.0);
  /* 3. close in the 30-70 % band */
  check_close_band("C", c1C, c2C);
  check_close_band("S", c1S, c2S);

  /* CSV: header, one line per run */
  char* buf = NULL;
  size_t len = 0;
  FILE* f = open_memstream(&buf, &len);
  CHECK(f && tdcr_sweep_write_csv(res, f) == TDCR_OK);
  if (f) fclose(f);
  int lines = 0;
  for (size_t i = 0; i < len; i++) lines += buf[i] == '\n';
  CHECK(lines == 62);
  const char* header =
      "d,configuration,shape,cmi6_si,cmi6_mm,cmi3_si,cmi3_mm,log10_cmi6_si,log10_cmi6_mm,"
      "log10_cmi3_si,log10_cmi3_mm,tip_x_m,tip_y_m,tip_z_m,converged,case,tau_N,status,"
      "residual_Nm\n";
  CHECK(buf && strncmp(buf, header, strlen(header)) == 0);
  CHECK(buf && strstr(buf, "\n,unlocked,C,") != NULL); /* no d for the unlocked robot */
  CHECK(buf && strstr(buf, "\"C-shape, configuration 1\"") != NULL); /* quoted comma */
  free(buf);

  /* an unconverged row: no CMI or shape in the CSV */
  res->row[3].converged = 0;
  res->row[3].status = TDCR_ENOCONV;
  for (int c = 0; c < 3; c++) res->row[3].tip[c] = NAN;
  buf = NULL;
  len = 0;
  f = open_memstream(&buf, &len);
  CHECK(f && tdcr_sweep_write_csv(res, f) == TDCR_OK);
  if (f) fclose(f);
  CHECK(buf && strstr(buf, "\n4,1,C,,,,,,,,,,,,0,\"C-shape, configuration 1\",") != NULL);
  CHECK(buf && strstr(buf, "solve did not converge") != NULL);
  free(buf);
done:
  tdcr_sweep_result_destroy(res);
  tdcr_sweep_destroy(s);
}

static const char* GRID_YAML =
    "name: grid\n"
    "robot: ../robots/ideal-16.yaml\n"
    "grid:\n"
    "  youngs_modulus: [50.0e9, 70.0e9]\n"
    "  d: [4, n-4]\n"
    "  tension_scale: {from: 0.5, to: 1.0, count: 2}\n"
    "cases:\n"
    "  - name: proximal\n"
    "    configuration: 1\n"
    "    shape: C\n"
    "    steps:\n"
    "      - {lock: [0], tension: [1, 0, 0]}\n"
    "      - {lock: [0, d], tension: [0, 1, 0]}\n"
    "  - name: free\n"
    "    steps:\n"
    "      - {lock: [0], tension: [1, 0, 0]}\n";

static void test_grid(void) {
  char name[1024], err[1024];
  source_path(name, sizeof name, "configs/sweeps/grid-test.yaml"); /* resolves ../robots */
  tdcr_sweep* s = tdcr_sweep_load_string(GRID_YAML, name, err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  CHECK(strcmp(tdcr_sweep_var_name(s, 0), "youngs_modulus") == 0);
  CHECK(strcmp(tdcr_sweep_var_name(s, 1), "tension_scale") == 0);
  CHECK(tdcr_sweep_var_name(s, 2) == NULL);
  CHECK(tdcr_sweep_n_run(s, NULL) == 12); /* 2 x 2 points x (2 d + 1) */
  tdcr_sweep_result* res = NULL;
  CHECK(tdcr_sweep_run(s, NULL, NULL, NULL, &res, err, sizeof err) == TDCR_OK);
  if (!res) {
    fprintf(stderr, "%s\n", err);
    tdcr_sweep_destroy(s);
    return;
  }
  CHECK(res->n_row == 12 && res->n_failed == 0);
  /* order: youngs_modulus slowest, then tension_scale, then cases, then d */
  CHECK(res->row[0].var[0] == 50e9 && res->row[0].var[1] == 0.5 && res->row[0].d == 4);
  CHECK(res->row[1].d == 12 && res->row[2].d == -1 && res->row[3].var[1] == 1.0);
  CHECK(res->row[6].var[0] == 70e9);
  /* tensions in units of tau (proportional to E): the same shape, and
   * C ~ 1/E, so log10 cmi6 drops by 6 log10(1.4) and cmi3 by 3 log10(1.4) */
  for (int i = 0; i < 6; i++) {
    const tdcr_sweep_row *a = res->row + i, *b = res->row + i + 6;
    CHECK_NEAR(b->tau / a->tau, 1.4, 1e-12);
    CHECK_NEAR(b->cmi.log10_cmi6_si - a->cmi.log10_cmi6_si, -6.0 * log10(1.4), 1e-6);
    CHECK_NEAR(b->cmi.log10_cmi3_si - a->cmi.log10_cmi3_si, -3.0 * log10(1.4), 1e-6);
    for (int c = 0; c < 3; c++) CHECK_NEAR(b->tip[c], a->tip[c], 1e-9);
  }
  char* buf = NULL;
  size_t len = 0;
  FILE* f = open_memstream(&buf, &len);
  CHECK(f && tdcr_sweep_write_csv(res, f) == TDCR_OK);
  if (f) fclose(f);
  CHECK(buf && strstr(buf, ",tau_N,youngs_modulus,tension_scale,status,residual_Nm\n") != NULL);
  CHECK(buf && strstr(buf, "\n4,1,C,") != NULL && strstr(buf, "\n,,,") != NULL);
  free(buf);
  tdcr_sweep_result_destroy(res);

  /* early stop from the progress callback */
  progress_log log = {0, 0, 0, 3};
  CHECK(tdcr_sweep_run(s, NULL, on_progress, &log, &res, err, sizeof err) == TDCR_OK);
  CHECK(res && res->n_row == 3 && log.calls == 3 && log.total == 12);
  tdcr_sweep_result_destroy(res);
  tdcr_sweep_destroy(s);
}

static const char* DISKS_YAML =
    "robot: ../robots/ideal-16.yaml\n"
    "grid:\n"
    "  disks: [8, 16, 32]\n"
    "  d: [n-4]\n"
    "cases:\n"
    "  - name: distal\n"
    "    configuration: 2\n"
    "    steps:\n"
    "      - {lock: [n], tension: [0, 0.5, 0]}\n"
    "      - {lock: [d, n], tension: [0.5, 0, 0]}\n";

static void test_disks(void) {
  char name[1024], err[1024];
  source_path(name, sizeof name, "configs/sweeps/disks-test.yaml");
  tdcr_sweep* s = tdcr_sweep_load_string(DISKS_YAML, name, err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  tdcr_sweep_result* res = NULL;
  CHECK(tdcr_sweep_run(s, NULL, NULL, NULL, &res, err, sizeof err) == TDCR_OK);
  if (!res) {
    fprintf(stderr, "%s\n", err);
    tdcr_sweep_destroy(s);
    return;
  }
  CHECK(res->n_row == 3);
  for (int i = 0; i < res->n_row; i++) {
    const tdcr_sweep_row* r = res->row + i;
    CHECK(r->converged && r->n_disk == (8 << i) && r->d == r->n_disk - 4);
    printf("disks %2d, locks {%d, %d}: tip (%.5f, %.5f, %.5f) m, log10 cmi6 %.4f\n", r->n_disk,
           r->d, r->n_disk, r->tip[0], r->tip[1], r->tip[2], r->cmi.log10_cmi6_si);
  }
  tdcr_sweep_result_destroy(res);
  tdcr_sweep_destroy(s);
}

/* a sweep that must fail, at load (run = 0) or at run (run = 1) */
static void expect_error(const char* yaml, int run, tdcr_status want, const char* what) {
  char name[1024], err[1024] = "";
  source_path(name, sizeof name, "configs/sweeps/bad.yaml");
  tdcr_sweep* s = tdcr_sweep_load_string(yaml, name, err, sizeof err);
  if (!run) {
    CHECK(s == NULL);
  } else {
    CHECK(s != NULL);
    tdcr_sweep_result* res = (tdcr_sweep_result*)1;
    tdcr_status st = s ? tdcr_sweep_run(s, NULL, NULL, NULL, &res, err, sizeof err) : TDCR_OK;
    CHECK(st == want && res == NULL);
    want = TDCR_OK;
  }
  CHECK(strstr(err, what) != NULL);
  CHECK(strstr(err, "bad.yaml:") != NULL);
  if (!strstr(err, what)) fprintf(stderr, "got: %s\n", err);
  printf("  %s\n", err);
  tdcr_sweep_destroy(s);
  (void)want;
}

/* The size of a sweep is counted without running it: fig7's cases over
 * disks 500..512 make sum_n (4 (n - 1) + 1) runs (d = 1..n-1 for the four
 * locked cases, one unlocked run), and each step of an n-disk run weighs
 * n^2. tdcr_sweep_run refuses a grid beyond TDCR_SWEEP_MAX_RUNS before it
 * allocates a row, with the grid's position. */
static void test_estimate(void) {
  char err[1024] = "", name[1024];
  source_path(name, sizeof name, "configs/sweeps/big.yaml");
  tdcr_sweep* s = tdcr_sweep_load_string(
      "robot: ../robots/ideal-16.yaml\ngrid:\n  disks: {from: 500, to: 512}\n"
      "  d: {from: 1, to: n-1}\ncases:\n  - name: a\n    steps:\n"
      "      - {lock: [0], tension: [1, 0, 0]}\n      - {lock: [0, d], tension: [1, 0, 0]}\n"
      "  - name: u\n    steps:\n      - {lock: [0], tension: [1, 0, 0]}\n",
      name, err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  double runs = 0, work = 0;
  for (int n = 500; n <= 512; n++) {
    runs += (n - 1) + 1;
    work += (2.0 * (n - 1) + 1.0) * n * n;
  }
  tdcr_sweep_size z;
  CHECK(tdcr_sweep_estimate(s, NULL, &z) == TDCR_OK);
  CHECK(z.runs == runs && z.work == work && z.max_disks == 512);
  CHECK(z.line == 3 && z.col == 3); /* the grid's mapping */
  CHECK(tdcr_sweep_n_run(s, NULL) == (int)runs);
  tdcr_sweep_destroy(s);
  /* 1024 x 1024 points: beyond the library's ceiling, refused at once */
  s = tdcr_sweep_load_string(
      "robot: ../robots/ideal-16.yaml\ngrid:\n  tension_scale: {from: 1, to: 2, count: 1024}\n"
      "  friction: {from: 0, to: 0.1, count: 1024}\ncases:\n  - name: a\n    steps:\n"
      "      - {lock: [0], tension: [1, 0, 0]}\n",
      name, err, sizeof err);
  CHECK(s != NULL);
  if (!s) return;
  CHECK(tdcr_sweep_estimate(s, NULL, &z) == TDCR_OK && z.runs == 1024.0 * 1024.0);
  CHECK(tdcr_sweep_n_run(s, NULL) == -1);
  tdcr_sweep_result* res = (tdcr_sweep_result*)1;
  CHECK(tdcr_sweep_run(s, NULL, NULL, NULL, &res, err, sizeof err) == TDCR_EINVAL && !res);
  CHECK(strstr(err, "big.yaml:3:3: grid: 1048576 runs, more than 1000000") != NULL);
  tdcr_sweep_destroy(s);
}

static void test_errors(void) {
  printf("sweep errors:\n");
  expect_error("foo: 1\ncases: []\n", 0, TDCR_EPARSE, "1:1: unknown top-level key 'foo'");
  expect_error("cases:\n  - name: a\n    steps:\n      - {lock: [0, d], tension: [1, 0, 0]}\n", 0,
               TDCR_EINVAL, "uses d but grid has no d");
  expect_error(
      "grid: {d: [3]}\ncases:\n  - name: a\n    steps:\n      - {lock: [0, q], "
      "tension: [1, 0, 0]}\n",
      0, TDCR_EPARSE, "expected a disk");
  expect_error("tension_unit: kg\ncases: []\n", 0, TDCR_EINVAL, "expected tau or N");
  expect_error("grid: {d: [d]}\ncases: []\n", 0, TDCR_EINVAL, "d cannot be used here");
  expect_error("grid: {youngs_modulus: [-1]}\ncases: []\n", 0, TDCR_EINVAL, "youngs_modulus");
  expect_error(
      "robot: ../robots/none.yaml\ncases:\n  - name: a\n    steps:\n      - {lock: [0], "
      "tension: [1, 0, 0]}\n",
      0, TDCR_EINVAL, "none.yaml");
  expect_error(
      "robot: ../robots/ideal-16.yaml\ngrid: {d: [20]}\ncases:\n  - name: a\n    "
      "steps:\n      - {lock: [0, d], tension: [1, 0, 0]}\n",
      1, TDCR_EINVAL, "bad.yaml:6:20: case 'a' at d = 20: lock disk 20 is not in 0..16");
  expect_error(
      "robot: ../robots/ideal-16.yaml\ncases:\n  - name: b\n    steps:\n      - {lock: "
      "[0], tension: [1, 0]}\n",
      1, TDCR_EINVAL, "bad.yaml:5:30: case 'b': 2 tensions for a robot with 3 tendons");
  expect_error(
      "robot: ../robots/ideal-16.yaml\ngrid: {d: [0]}\ncases:\n  - name: c\n    "
      "steps:\n      - {lock: [0, d], tension: [1, 0, 0]}\n",
      1, TDCR_EINVAL, "disk 0 is locked twice");
  /* no robot: counted and run only with one given */
  char err[512];
  tdcr_sweep* s = tdcr_sweep_load_string(
      "cases:\n  - name: a\n    steps:\n      - {lock: [0], tension: [1, 0, 0]}\n", NULL, err,
      sizeof err);
  CHECK(s != NULL);
  if (!s) return;
  CHECK(tdcr_sweep_robot(s) == NULL && tdcr_sweep_n_run(s, NULL) == -1);
  tdcr_sweep_result* res = NULL;
  CHECK(tdcr_sweep_run(s, NULL, NULL, NULL, &res, err, sizeof err) == TDCR_EINVAL);
  CHECK(strstr(err, "names no robot") != NULL);
  tdcr_robot* r = tdcr_robot_create(10, 3, 3, 2);
  CHECK(r != NULL && tdcr_sweep_n_run(s, r) == 1);
  CHECK(tdcr_sweep_run(s, r, NULL, NULL, &res, err, sizeof err) == TDCR_OK);
  CHECK(res && res->n_row == 1 && res->row[0].converged && res->row[0].n_disk == 10);
  tdcr_sweep_result_destroy(res);
  tdcr_robot_destroy(r);
  tdcr_sweep_destroy(s);
  tdcr_cmi_kind k;
  CHECK(tdcr_cmi_kind_parse("cmi3_mm", &k) == 0 && k == TDCR_CMI3_MM);
  CHECK(tdcr_cmi_kind_parse("cmi9", &k) == -1);
}

int main(void) {
  gsl_set_error_handler_off();
  const char* src = getenv("TDCR_SOURCE_DIR");
  snprintf(src_dir, sizeof src_dir, "%s", src ? src : ".");
  test_estimate();
  test_errors();
  test_grid();
  test_disks();
  test_fig7();
  return check_report("test_sweep");
}
