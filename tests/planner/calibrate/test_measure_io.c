/* test_measure_io.c: measurements files (planner/measure_io.c): a small
 * file loads with its defaults, units (grams to N) and sorted disks; every
 * error carries FILE:LINE:COL at the offending node (unknown and duplicate
 * keys, bad steps through the model's step reader, measured disks, the
 * calibration block, a missing robot file); a reading may name a robot of
 * its own; the writer's output reads back to the same readings. */
#define _POSIX_C_SOURCE 200809L /* mkstemp, fdopen */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_calibrate.h"

static char robot_a[1024], robot_b[1024];

static const char* src_dir(void) {
  const char* s = getenv("TDCR_SOURCE_DIR");
  return s ? s : ".";
}

/* header + body as a file text (robot: absolute) */
static void make(char* out, size_t sz, const char* body) {
  snprintf(out, sz, "robot: %s\nreadings:\n%s", robot_a, body);
}

static const char* GOOD =
    "  - label: case1\n"
    "    steps:\n"
    "      - {lock: [0], tension_g: [250, 0, 0]}\n"
    "      - {lock: [0, 8], tension_g: [0, 300, 0]}\n"
    "    measured:\n"
    "      - {disk: 16, position: [0.0402, 0.0187, 0.2339]}\n"
    "      - {disk: 4, position: [0.0031, 0.0002, 0.0598]}\n";

/* body must fail with "m.yaml:LINE:COL: " (line counted from the file's
 * first line: the body starts on line 3) and a message containing what */
static void expect_error(const char* body, int line, int col, const char* what) {
  char yaml[4096], err[1024] = "", prefix[64];
  make(yaml, sizeof yaml, body);
  tdcr_measurements* m = tdcr_measurements_load_string(yaml, "m.yaml", err, sizeof err);
  CHECK(m == NULL);
  tdcr_measurements_destroy(m);
  snprintf(prefix, sizeof prefix, "m.yaml:%d:%d: ", line, col);
  int ok = strncmp(err, prefix, strlen(prefix)) == 0 && strstr(err, what) != NULL;
  if (!ok) fprintf(stderr, "  expected %s...%s, got: %s\n", prefix, what, err);
  CHECK(ok);
}

static void test_good(void) {
  char yaml[4096], err[1024] = "";
  make(yaml, sizeof yaml, GOOD);
  tdcr_measurements* m = tdcr_measurements_load_string(yaml, "m.yaml", err, sizeof err);
  if (!m) fprintf(stderr, "%s\n", err);
  CHECK(m != NULL);
  if (!m) return;
  CHECK(m->n_reading == 1 && m->n_robot == 1);
  const tdcr_reading* rd = &m->reading[0];
  CHECK(!strcmp(rd->label, "case1") && rd->n_step == 2 && rd->n_point == 2 && rd->line == 3);
  CHECK_NEAR(rd->step[0].tension[0], 0.250 * 9.80665, 1e-12);
  CHECK(rd->step[1].n_lock == 2 && rd->step[1].lock[1] == 8);
  CHECK(rd->point[0].disk == 4 && rd->point[1].disk == 16); /* sorted */
  CHECK_NEAR(rd->point[1].position[2], 0.2339, 0.0);
  tdcr_calib_opts d;
  tdcr_calib_opts_default(&d);
  CHECK(m->calib.params == d.params && m->calib.train == 25 && m->calib.seed == 1);
  CHECK(m->calib.algorithm == TDCR_CAL_NELDERMEAD && m->calib.objective == TDCR_CAL_TIP);
  tdcr_measurements_destroy(m);

  /* calibration block, gravity, a second robot */
  char body[2048];
  snprintf(body, sizeof body,
           "%s  - robot: %s\n    steps: [{lock: [0, 4], tension: [1, 0, 0]}]\n"
           "    measured: [{disk: 12, position: [0, 0, 0.18]}]\n"
           "calibration: {parameters: [friction, youngs_modulus], objective: disks, train: all,"
           " seed: 7, algorithm: lm}\n"
           "gravity: [0, 0, -9.81]\n",
           GOOD, robot_b);
  make(yaml, sizeof yaml, body);
  m = tdcr_measurements_load_string(yaml, "m.yaml", err, sizeof err);
  if (!m) fprintf(stderr, "%s\n", err);
  CHECK(m != NULL);
  if (!m) return;
  CHECK(m->n_robot == 2 && m->reading[1].robot == 1 && !strcmp(m->reading[1].label, "reading2"));
  CHECK(m->calib.params == (TDCR_CAL_FRICTION | TDCR_CAL_YOUNGS));
  CHECK(m->calib.objective == TDCR_CAL_DISKS && m->calib.train == -1 && m->calib.seed == 7);
  CHECK(m->calib.algorithm == TDCR_CAL_LM);
  CHECK_NEAR(m->reading[1].step[0].gravity[2], -9.81, 0.0);

  /* the writer reads back to the same readings */
  char path[] = "/tmp/test_measure_io_XXXXXX";
  int fd = mkstemp(path);
  FILE* f = fd >= 0 ? fdopen(fd, "w") : NULL;
  CHECK(f != NULL);
  if (f) {
    CHECK(tdcr_measurements_write(f, m, robot_a, "# test\n") == TDCR_OK);
    fclose(f);
    tdcr_measurements* back = tdcr_measurements_load(path, err, sizeof err);
    if (!back) fprintf(stderr, "%s\n", err);
    CHECK(back != NULL && back->n_reading == 2 && back->n_robot == 2);
    if (back) {
      CHECK(back->calib.params == m->calib.params && back->calib.train == -1);
      for (int i = 0; i < 2; i++) {
        CHECK(back->reading[i].n_step == m->reading[i].n_step);
        CHECK_NEAR(back->reading[i].step[0].tension[0], m->reading[i].step[0].tension[0], 1e-9);
        CHECK_NEAR(back->reading[i].point[0].position[2], m->reading[i].point[0].position[2], 1e-9);
      }
    }
    tdcr_measurements_destroy(back);
    remove(path);
  }
  tdcr_measurements_destroy(m);
}

static void test_errors(void) {
  expect_error("  - labl: x\n", 3, 5, "unknown key 'labl'");
  expect_error("  - steps: [{lock: [0], tension: [1, 0, 0]}]\n", 3, 5, "missing key 'measured'");
  expect_error("  - steps: [{lock: [3], tension: [1, 0, 0]}]\n    measured: []\n", 3, 21,
               "no locking mechanism");
  expect_error("  - steps: [{lock: [0], tension: [1, 0]}]\n    measured: []\n", 3, 34,
               "a list of 3 numbers");
  expect_error(
      "  - steps: [{lock: [0], tension: [1, 0, 0], path: []}]\n"
      "    measured: [{disk: 4, position: [0, 0, 0]}]\n",
      3, 51, "tension path");
  expect_error(
      "  - steps: [{lock: [0], tension: [1, 0, 0]}]\n"
      "    measured: [{disk: 17, position: [0, 0, 0]}]\n",
      4, 23, "0..16");
  expect_error(
      "  - steps: [{lock: [0], tension: [1, 0, 0]}]\n"
      "    measured: [{disk: 4, position: [0, 0, 0]}, {disk: 4, position: [0, 0, 0]}]\n",
      4, 55, "measured twice");
  expect_error(
      "  - steps: [{lock: [0], tension: [1, 0, 0]}]\n"
      "    measured: [{disk: 4, position: [0, 0]}]\n",
      4, 36, "a list of 3 numbers");
  expect_error(
      "  - steps: [{lock: [0], tension: [1, 0, 0]}]\n"
      "    steps: [{lock: [0], tension: [1, 0, 0]}]\n",
      4, 5, "duplicate");
  char body[1024];
  snprintf(body, sizeof body, "%scalibration: {parameters: [youngs, friction]}\n", GOOD);
  expect_error(body, 10, 28, "unknown parameter 'youngs'");
  snprintf(body, sizeof body, "%scalibration: {algorithm: bfgs}\n", GOOD);
  expect_error(body, 10, 26, "neldermead or lm");
  snprintf(body, sizeof body, "%scalibration: {train: 2}\n", GOOD);
  expect_error(body, 10, 22, "1..1");
  snprintf(body, sizeof body, "%scalibration: {seeds: 2}\n", GOOD);
  expect_error(body, 10, 15, "unknown key 'seeds'");
  snprintf(body, sizeof body, "%sextra: 1\n", GOOD);
  expect_error(body, 10, 1, "unknown top-level key 'extra'");
  expect_error("  - robot: no-such-robot.yaml\n", 3, 12, "no-such-robot.yaml");
}

int main(void) {
  gsl_set_error_handler_off();
  snprintf(robot_a, sizeof robot_a, "%s/configs/robots/paper-a.yaml", src_dir());
  snprintf(robot_b, sizeof robot_b, "%s/configs/robots/paper-b.yaml", src_dir());
  test_good();
  test_errors();
  return check_report("test_measure_io");
}
