/* test_calibrate.c: the calibration (planner/calibrate.c, calib_fit.c,
 * measure_synth.c) on readings made at test time from the current model,
 * so the recovery checks hold whatever the model's equations are:
 * - without noise, Nelder-Mead and LM recover E within 0.1 % and each base
 *   rotation angle within 0.01 deg from the robot file's values (E 60 GPa,
 *   no rotation); the fitted objective is at the solves' noise;
 * - with 0.3 mm noise, within 2 % and 0.2 deg; LM's standard errors are
 *   positive and the error of E is within 5 of them;
 * - at the true values (parameters: []) every error is below 1e-8 m, and the
 *   measured points after the fit are Rz(gamma) Ry(beta) Rx(alpha) p,
 *   recomputed here from three separate rotations;
 * - warm-started evaluations give the disk positions of cold solves;
 * - the statistics helper against a hand computation;
 * - a reading that does not converge is reported with the penalty;
 * - robot files take base_rotation_deg, and the calibrated robot text loads
 *   back with the fitted values, its comments kept.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_calibrate.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static const char* src_dir(void) {
  const char* s = getenv("TDCR_SOURCE_DIR");
  return s ? s : ".";
}

static tdcr_robot* load_robot(const char* name, char* path, size_t sz) {
  char err[512];
  snprintf(path, sz, "%s/configs/robots/%s", src_dir(), name);
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  if (!r) fprintf(stderr, "%s\n", err);
  return r;
}

/* 24 readings on paper-a and paper-b (16 free, 8 with a tip weight) */
static tdcr_measurements* synth(double noise, unsigned long seed) {
  char pa[1024], pb[1024], err[512];
  tdcr_robot* a = load_robot("paper-a.yaml", pa, sizeof pa);
  tdcr_robot* b = load_robot("paper-b.yaml", pb, sizeof pb);
  tdcr_measurements* m = NULL;
  if (a && b) {
    const tdcr_robot* rs[2] = {a, b};
    const char* ps[2] = {pa, pb};
    tdcr_synth_opts o;
    tdcr_synth_opts_default(&o);
    o.noise = noise;
    o.seed = seed;
    o.n_free = 16;
    o.n_weight = 8;
    if (tdcr_measurements_synthesize(rs, ps, 2, &o, &m, err, sizeof err))
      fprintf(stderr, "synthesize: %s\n", err);
  }
  tdcr_robot_destroy(a);
  tdcr_robot_destroy(b);
  return m;
}

static void check_recovery(const tdcr_calib_result* res, double e_rel, double angle_deg) {
  const double truth[3] = {1.5, -2.0, 3.0};
  CHECK_NEAR(res->youngs / 52e9, 1.0, e_rel);
  for (int k = 0; k < 3; k++) CHECK_NEAR(res->rotation[k] / DEG, truth[k], angle_deg);
  CHECK(res->n_unconverged == 0);
  CHECK(res->n_param == 4);
}

static void test_noise_free(void) {
  tdcr_measurements* m = synth(0.0, 3);
  CHECK(m != NULL);
  if (!m) return;
  for (int alg = 0; alg < 2; alg++) {
    tdcr_calib_opts o = m->calib;
    char err[512] = "";
    tdcr_calib_result res;
    o.train = 12;
    o.algorithm = alg ? TDCR_CAL_LM : TDCR_CAL_NELDERMEAD;
    CHECK(tdcr_calibrate(m, &o, &res, err, sizeof err) == TDCR_OK);
    check_recovery(&res, 1e-3, 0.01);
    CHECK(res.param[0].start == 60e9); /* from the robot file */
    CHECK(res.objective < 1e-6);       /* m: the fit is exact up to the solves */
    CHECK(res.n_solve > 0 && res.n_eval > 0 && res.n_warm > 0);
    if (alg) CHECK(res.param[0].std_error >= 0.0 && res.param[0].std_error < 1e-3 * 52e9);
    if (!alg) CHECK(isnan(res.param[0].std_error) && res.nlopt_result > 0);
    int n_train = 0;
    for (int i = 0; i < res.n_reading; i++) n_train += res.reading[i].train;
    CHECK(n_train == 12);
    tdcr_calib_result_release(&res);
  }
  tdcr_measurements_destroy(m);
}

static void test_noisy(void) {
  tdcr_measurements* m = synth(0.3e-3, 5);
  CHECK(m != NULL);
  if (!m) return;
  for (int alg = 0; alg < 2; alg++) {
    tdcr_calib_opts o = m->calib;
    char err[512] = "";
    tdcr_calib_result res;
    o.train = 12;
    o.algorithm = alg ? TDCR_CAL_LM : TDCR_CAL_NELDERMEAD;
    CHECK(tdcr_calibrate(m, &o, &res, err, sizeof err) == TDCR_OK);
    check_recovery(&res, 0.02, 0.2);
    /* 0.3 mm per coordinate: a distance of about 0.3 * sqrt(3) * 0.92 mm */
    CHECK(res.objective > 0.1e-3 && res.objective < 1.0e-3);
    if (alg) {
      CHECK(res.param[0].std_error > 0.0);
      CHECK(fabs(res.youngs - 52e9) < 5.0 * res.param[0].std_error);
    }
    tdcr_calib_result_release(&res);
  }
  tdcr_measurements_destroy(m);
}

static void rot_x(double a, double R[9]) {
  double c = cos(a), s = sin(a), M[9] = {1, 0, 0, 0, c, -s, 0, s, c};
  memcpy(R, M, sizeof M);
}
static void rot_y(double a, double R[9]) {
  double c = cos(a), s = sin(a), M[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  memcpy(R, M, sizeof M);
}
static void rot_z(double a, double R[9]) {
  double c = cos(a), s = sin(a), M[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  memcpy(R, M, sizeof M);
}
static void apply(const double R[9], const double* p, double* out) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = R[3 * i] * p[0] + R[3 * i + 1] * p[1] + R[3 * i + 2] * p[2];
  memcpy(out, t, sizeof t);
}

/* parameters: [] at the true values: the model reproduces its own data */
static void test_truth(void) {
  tdcr_measurements* m = synth(0.0, 7);
  CHECK(m != NULL);
  if (!m) return;
  const double rot[3] = {1.5 * DEG, -2.0 * DEG, 3.0 * DEG};
  for (int k = 0; k < m->n_robot; k++) {
    CHECK(tdcr_robot_set_material(m->robot[k], 52e9, m->robot[k]->friction, m->robot[k]->pretension,
                                  NULL, 0) == TDCR_OK);
    memcpy(m->robot[k]->base_rotation, rot, sizeof rot);
  }
  tdcr_calib_opts o = m->calib;
  tdcr_calib_result res;
  char err[512] = "";
  o.params = 0;
  o.objective = TDCR_CAL_DISKS;
  CHECK(tdcr_calibrate(m, &o, &res, err, sizeof err) == TDCR_OK);
  CHECK(res.n_param == 0 && res.n_eval == 1);
  double worst = 0.0, Rx[9], Ry[9], Rz[9];
  rot_x(rot[0], Rx);
  rot_y(rot[1], Ry);
  rot_z(rot[2], Rz);
  for (int i = 0; i < res.n_reading; i++) {
    CHECK(res.reading[i].converged);
    for (int k = 0; k < m->reading[i].n_point; k++) {
      double p[3];
      worst = fmax(worst, res.reading[i].error[k]);
      apply(Rx, m->reading[i].point[k].position, p); /* x first, then y, then z */
      apply(Ry, p, p);
      apply(Rz, p, p);
      for (int a = 0; a < 3; a++) CHECK_NEAR(res.reading[i].measured[k][a], p[a], 1e-15);
    }
  }
  CHECK(worst < 1e-8);
  tdcr_calib_result_release(&res);
  tdcr_measurements_destroy(m);
}

/* The warm start changes the cost, not the shapes: after a few evaluations
 * at other values of E, the final evaluation's disk positions equal a cold
 * solve's at the fitted E to the solves' tolerance. */
static void test_warm_equals_cold(void) {
  tdcr_measurements* m = synth(0.3e-3, 11);
  CHECK(m != NULL);
  if (!m) return;
  tdcr_calib_opts o = m->calib;
  tdcr_calib_result warm, cold;
  char err[512] = "";
  o.params = TDCR_CAL_YOUNGS;
  o.max_eval = 6;
  o.train = -1;
  CHECK(tdcr_calibrate(m, &o, &warm, err, sizeof err) == TDCR_OK);
  CHECK(warm.n_warm > 0 && fabs(warm.youngs - 60e9) > 1e8); /* it moved */
  for (int k = 0; k < m->n_robot; k++)
    CHECK(tdcr_robot_set_material(m->robot[k], warm.youngs, m->robot[k]->friction,
                                  m->robot[k]->pretension, NULL, 0) == TDCR_OK);
  o.params = 0;
  CHECK(tdcr_calibrate(m, &o, &cold, err, sizeof err) == TDCR_OK);
  CHECK(cold.n_warm == 0);
  double worst = 0.0;
  for (int i = 0; i < m->n_reading; i++)
    for (int k = 0; k < m->reading[i].n_point; k++)
      for (int a = 0; a < 3; a++)
        worst =
            fmax(worst, fabs(warm.reading[i].predicted[k][a] - cold.reading[i].predicted[k][a]));
  CHECK(worst < 1e-8); /* m: a residual of 1e-10 N*m moves a disk by ~1e-9 m */
  tdcr_calib_result_release(&warm);
  tdcr_calib_result_release(&cold);
  tdcr_measurements_destroy(m);
}

static void test_stats(void) {
  const double x[5] = {3.0, 1.0, (double)NAN, 2.0, 10.0};
  double scratch[5];
  tdcr_err_stats s;
  tdcr_err_stats_compute(x, 5, scratch, &s);
  CHECK(s.count == 4);
  CHECK_NEAR(s.mean, 4.0, 1e-15);
  CHECK_NEAR(s.median, 2.5, 1e-15);
  CHECK_NEAR(s.min, 1.0, 0.0);
  CHECK_NEAR(s.max, 10.0, 0.0);
  tdcr_err_stats_compute(x, 3, scratch, &s);
  CHECK(s.count == 2);
  CHECK_NEAR(s.median, 2.0, 1e-15);
  tdcr_err_stats_compute(x + 2, 1, scratch, &s);
  CHECK(s.count == 0 && isnan(s.mean));
}

/* A reading whose step needs more than the allowed iterations: reported,
 * with the penalty in the objective, never dropped. */
static void test_unconverged(void) {
  char yaml[2048], err[1024] = "";
  snprintf(yaml, sizeof yaml,
           "robot: %s/configs/robots/paper-a.yaml\n"
           "gravity: [0, 0, -9.81]\n"
           "readings:\n"
           "  - label: straight\n"
           "    steps: [{lock: [0], tension_g: [0, 0, 0]}]\n"
           "    measured: [{disk: 16, position: [0, 0, 0.240]}]\n"
           "  - label: bent\n"
           "    steps: [{lock: [0], tension_g: [400, 0, 0]}]\n"
           "    measured: [{disk: 8, position: [0.01, 0, 0.1]}, {disk: 16, position: [0.05, 0, "
           "0.2]}]\n"
           "calibration: {parameters: [], train: all}\n",
           src_dir());
  tdcr_measurements* m = tdcr_measurements_load_string(yaml, "unconv.yaml", err, sizeof err);
  if (!m) fprintf(stderr, "%s\n", err);
  CHECK(m != NULL);
  if (!m) return;
  tdcr_calib_opts o = m->calib;
  o.solve.max_iter = 1;
  o.solve.max_halvings = 0;
  tdcr_calib_result res;
  CHECK(tdcr_calibrate(m, &o, &res, err, sizeof err) == TDCR_OK);
  CHECK(res.n_unconverged == 1);
  CHECK(res.reading[0].converged && !res.reading[1].converged);
  CHECK(res.reading[1].failed_step == 0 && res.reading[1].status == TDCR_ENOCONV);
  CHECK(isnan(res.reading[1].error[0]) && isnan(res.reading[1].error[1]));
  CHECK_NEAR(res.reading[1].objective, 0.240, 1e-15); /* the penalty: the length */
  /* straight robot: the tip is at (0, 0, l) up to the axial sag (< 1 um) */
  CHECK(res.reading[0].error[0] < 1e-6);
  CHECK_NEAR(res.objective, 0.5 * (res.reading[0].objective + 0.240), 1e-12);
  tdcr_calib_result_release(&res);
  tdcr_measurements_destroy(m);
}

/* ------------------------------------------------------------ robot files */

static void test_robot_rotation_key(void) {
  char err[512] = "";
  const char* yaml =
      "robot:\n"
      "  length: 0.24\n  disks: 16\n  youngs_modulus: 60e9\n  poisson_ratio: 0.33\n"
      "  central_backbone: {radius: 0.5e-3}\n"
      "  passive_backbones: {radius: 0.25e-3, pitch_radius: 4.25e-3}\n"
      "  tendons: {pitch_radius: 4.25e-3}\n"
      "  locks: {disks: [0, 8, 16]}\n"
      "  base_rotation_deg: [1, -2, 3]\n";
  tdcr_robot* r = tdcr_robot_load_string(yaml, "rot.yaml", err, sizeof err);
  CHECK(r != NULL);
  if (r) {
    CHECK_NEAR(r->base_rotation[0], 1.0 * DEG, 1e-15);
    CHECK_NEAR(r->base_rotation[1], -2.0 * DEG, 1e-15);
    CHECK_NEAR(r->base_rotation[2], 3.0 * DEG, 1e-15);
  }
  tdcr_robot_destroy(r);
  char bad[1024];
  snprintf(bad, sizeof bad, "%s", yaml);
  char* at = strstr(bad, "[1, -2, 3]");
  memcpy(at, "[1, -2, 300]", 13);
  r = tdcr_robot_load_string(bad, "rot.yaml", err, sizeof err);
  CHECK(r == NULL && strncmp(err, "rot.yaml:10:30: ", 15) == 0);
  tdcr_robot_destroy(r);
}

static char* slurp(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char* s = malloc((size_t)n + 1);
  if (s && fread(s, 1, (size_t)n, f) == (size_t)n) {
    s[n] = '\0';
  } else {
    free(s);
    s = NULL;
  }
  fclose(f);
  return s;
}

static int lines(const char* s) {
  int n = 0;
  for (; *s; s++) n += *s == '\n';
  return n;
}

static void test_robot_text(void) {
  char path[1024], err[512] = "";
  snprintf(path, sizeof path, "%s/configs/robots/paper-a.yaml", src_dir());
  char* text = slurp(path);
  CHECK(text != NULL);
  if (!text) return;
  tdcr_calib_result res;
  memset(&res, 0, sizeof res);
  res.n_param = 1;
  res.param[0].start = 60e9;
  res.youngs = 51.25e9;
  res.friction = 0.2;
  res.pretension = 0.75;
  res.rotation[0] = 1.25 * DEG;
  res.rotation[1] = -0.5 * DEG;
  res.rotation[2] = 2.0 * DEG;
  int all = TDCR_CAL_YOUNGS | TDCR_CAL_ROTATION | TDCR_CAL_FRICTION | TDCR_CAL_PRETENSION;
  char* out = tdcr_robot_text_update(text, "paper-a.yaml", &res, all, err, sizeof err);
  CHECK(out != NULL);
  if (out) {
    CHECK(strstr(out, "ASSUMPTIONS") != NULL);    /* comments kept */
    CHECK(strstr(out, "pretension_g: ") != NULL); /* the file's unit kept */
    tdcr_robot* r = tdcr_robot_load_string(out, "out.yaml", err, sizeof err);
    CHECK(r != NULL);
    if (r) {
      CHECK_NEAR(r->youngs, 51.25e9, 1.0);
      CHECK_NEAR(r->friction, 0.2, 1e-12);
      CHECK_NEAR(r->pretension, 0.75, 1e-8);
      for (int k = 0; k < 3; k++) CHECK_NEAR(r->base_rotation[k], res.rotation[k], 1e-8);
      CHECK_NEAR(r->shear / r->youngs, 1.0 / (2.0 * 1.33), 1e-12); /* poisson ratio kept */
    }
    tdcr_robot_destroy(r);
    /* again on the written file: base_rotation_deg is now rewritten in place */
    res.rotation[0] = -3.0 * DEG;
    char* again = tdcr_robot_text_update(out, "out.yaml", &res, all, err, sizeof err);
    CHECK(again != NULL && lines(again) == lines(out)); /* nothing added */
    r = again ? tdcr_robot_load_string(again, "again.yaml", err, sizeof err) : NULL;
    CHECK(r != NULL && fabs(r->base_rotation[0] + 3.0 * DEG) < 1e-8);
    tdcr_robot_destroy(r);
    free(again);
  }
  free(out);
  free(text);
  /* flow mappings: a missing friction goes before the closing brace */
  const char* flow =
      "robot:\n  length: 0.24\n  disks: 16\n  youngs_modulus: 60e9\n  shear_modulus: 20e9\n"
      "  central_backbone: {radius: 0.5e-3}\n"
      "  passive_backbones: {radius: 0.25e-3, pitch_radius: 4.25e-3}\n"
      "  tendons: {pitch_radius: 4.25e-3, angles_deg: [0, 120, 240]}  # three\n"
      "  locks: {disks: [0, 8, 16]}\n";
  res.youngs = 30e9;
  out = tdcr_robot_text_update(flow, "flow.yaml", &res, all, err, sizeof err);
  if (!out) fprintf(stderr, "%s\n", err);
  tdcr_robot* r = out ? tdcr_robot_load_string(out, "flow.yaml", err, sizeof err) : NULL;
  CHECK(r != NULL);
  if (r) {
    CHECK_NEAR(r->friction, 0.2, 1e-12);
    CHECK_NEAR(r->pretension, 0.75, 1e-12);
    CHECK_NEAR(r->shear, 10e9, 1.0); /* G keeps its ratio to E */
    CHECK(strstr(out, "# three") != NULL);
  }
  tdcr_robot_destroy(r);
  free(out);
}

static void test_shipped(void) {
  char path[1024], err[1024] = "";
  snprintf(path, sizeof path, "%s/configs/measurements/synthetic-60.yaml", src_dir());
  tdcr_measurements* m = tdcr_measurements_load(path, err, sizeof err);
  if (!m) fprintf(stderr, "%s\n", err);
  CHECK(m != NULL);
  if (!m) return;
  CHECK(m->n_reading == 60 && m->n_robot == 2);
  CHECK(m->calib.train == 25 && m->calib.params == TDCR_CAL_PARAMS_DEFAULT);
  int weighted = 0;
  for (int i = 0; i < m->n_reading; i++) weighted += strncmp(m->reading[i].label, "tip", 3) == 0;
  CHECK(weighted == 20);
  tdcr_measurements_destroy(m);
}

int main(void) {
  gsl_set_error_handler_off();
  test_stats();
  test_robot_rotation_key();
  test_robot_text();
  test_shipped();
  test_unconverged();
  test_truth();
  test_warm_equals_cold();
  test_noise_free();
  test_noisy();
  return check_report("test_calibrate");
}
