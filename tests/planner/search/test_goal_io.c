/* test_goal_io.c: goal files (planner/goal_io.c): the shipped goals load;
 * defaults; degrees become radians; every error carries FILE:LINE:COL at
 * the offending node, with and without the robot; tdcr_goal_check fills
 * the robot-dependent defaults. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_planner.h"

#define PI 3.14159265358979323846

static const char* src_dir(void) {
  const char* s = getenv("TDCR_SOURCE_DIR");
  return s ? s : ".";
}

static tdcr_robot* paper_a(void) {
  char path[1024], err[512];
  snprintf(path, sizeof path, "%s/configs/robots/paper-a.yaml", src_dir());
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  if (!r) fprintf(stderr, "%s\n", err);
  return r;
}

/* The goal text must fail with a message starting "goal.yaml:LINE:COL: " and
 * containing `what`. */
static void expect_error(const tdcr_robot* r, const char* yaml, int line, int col,
                         const char* what) {
  char err[1024] = "", prefix[64];
  tdcr_goal* g = tdcr_goal_load_string(yaml, "goal.yaml", r, err, sizeof err);
  CHECK(g == NULL);
  tdcr_goal_destroy(g);
  snprintf(prefix, sizeof prefix, "goal.yaml:%d:%d: ", line, col);
  int ok = strncmp(err, prefix, strlen(prefix)) == 0 && strstr(err, what) != NULL;
  if (!ok) fprintf(stderr, "  expected %s...%s, got: %s\n", prefix, what, err);
  CHECK(ok);
}

static void test_shipped(const tdcr_robot* a) {
  const char* names[] = {"s-shape-stiff", "c-shape", "three-curvature", "unreachable"};
  for (int i = 0; i < 4; i++) {
    char path[1024], err[1024] = "";
    snprintf(path, sizeof path, "%s/configs/goals/%s.yaml", src_dir(), names[i]);
    tdcr_goal* g = tdcr_goal_load(path, NULL, err, sizeof err);
    if (!g) fprintf(stderr, "  %s\n", err);
    CHECK(g != NULL);
    if (!g) continue;
    tdcr_robot* r = tdcr_robot_load(g->robot_path, err, sizeof err);
    CHECK(r != NULL);
    if (r) CHECK(tdcr_goal_check(g, r, err, sizeof err) == TDCR_OK);
    CHECK(g->n_mechanism >= 2 && g->max_steps >= 1);
    tdcr_robot_destroy(r);
    tdcr_goal_destroy(g);
  }
  (void)a;
}

static void test_defaults_and_units(const tdcr_robot* r) {
  char err[1024] = "";
  const char* yaml =
      "robot: ../robots/paper-a.yaml\n"
      "target:\n"
      "  disks: [{disk: 16, position: [0.1, 0.0, 0.2]}]\n"
      "  portions: [{from: 0, to: 8, bend_deg: 90, plane_deg: 180}]\n"
      "  tip_direction: [0, 0, 2]\n";
  tdcr_goal* g = tdcr_goal_load_unchecked_string(yaml, "configs/goals/x.yaml", err, sizeof err);
  CHECK(g != NULL);
  if (!g) return;
  CHECK(strcmp(g->robot_path, "configs/goals/../robots/paper-a.yaml") == 0);
  CHECK(g->robot_line == 1 && g->robot_col == 8);
  CHECK_NEAR(g->tolerance, 0.002, 1e-15);
  CHECK_NEAR(g->tolerance_angle, 2.0 * PI / 180.0, 1e-15);
  CHECK(g->objective == TDCR_OBJECTIVE_NONE && g->measure == TDCR_MEASURE_CMI6);
  CHECK(g->max_steps == 3 && g->allow_release == 0 && g->seed == 1);
  CHECK(g->full_lock == 1 && g->exhaustive == 0 && g->multistart == 4);
  CHECK(g->n_mechanism == 0 && g->n_tension_max == 0); /* until checked against a robot */
  CHECK_NEAR(g->portion[0].bend, PI / 2, 1e-15);
  CHECK_NEAR(g->portion[0].plane, PI, 1e-15);
  CHECK_NEAR(g->tip_direction[2], 1.0, 1e-15); /* normalised */
  CHECK(g->gravity[0] == 0.0 && g->gravity[2] == 0.0 && isinf(g->cmi_max));
  CHECK(tdcr_goal_check(g, r, err, sizeof err) == TDCR_OK);
  CHECK(g->n_mechanism == 3 && g->mechanism[0] == 0 && g->mechanism[2] == 16);
  CHECK_NEAR(g->tension_max[0], 2.0 * tdcr_tau_quarter(r), 1e-12);
  CHECK(g->tension_max[3] == 0.0);
  tdcr_goal_destroy(g);

  const char* full =
      "name: n\ndescription: d\nrobot: r.yaml\ngravity: [0, 0, -9.81]\n"
      "loads: [{disk: 16, force: [0, 0, -0.01]}]\n"
      "target: {disks: [{disk: 8, position: [0, 0, 0.12]}], tolerance: 0.003, tolerance_deg: 5}\n"
      "stiffness: {objective: max_cmi, measure: cmi3, cmi_min: 1e-6, cmi_max: 1.0}\n"
      "limits: {mechanisms: [16, 0], steps: 2, tension_max: 4.5, allow_release: true,\n"
      "         full_lock: false}\n"
      "search: {seed: 7, time_limit_s: 2.5, beam_width: 3, refine: 2, max_solves: 500,\n"
      "         exhaustive: true, multistart: 6}\n";
  g = tdcr_goal_load_string(full, "g.yaml", r, err, sizeof err);
  if (!g) fprintf(stderr, "  %s\n", err);
  CHECK(g != NULL);
  if (!g) return;
  CHECK(strcmp(g->name, "n") == 0 && strcmp(g->description, "d") == 0);
  CHECK(g->n_load == 1 && g->load[0].disk == 16);
  CHECK(g->objective == TDCR_OBJECTIVE_MAX_CMI && g->measure == TDCR_MEASURE_CMI3);
  CHECK_NEAR(g->cmi_min, 1e-6, 1e-20);
  CHECK(g->n_mechanism == 2 && g->mechanism[0] == 0 && g->mechanism[1] == 16);
  CHECK(g->max_steps == 2 && g->allow_release == 1);
  CHECK(g->tension_max[0] == 4.5 && g->tension_max[2] == 4.5 && g->n_tension_max == -1);
  CHECK(g->seed == 7 && g->beam_width == 3 && g->refine == 2 && g->max_solves == 500);
  CHECK(g->full_lock == 0 && g->exhaustive == 1 && g->multistart == 6);
  CHECK_NEAR(g->time_limit_s, 2.5, 1e-15);
  CHECK_NEAR(g->tolerance_angle, 5.0 * PI / 180.0, 1e-15);
  CHECK(strcmp(tdcr_objective_name(g->objective), "max_cmi") == 0);
  CHECK(strcmp(tdcr_measure_name(g->measure), "cmi3") == 0);
  tdcr_goal_destroy(g);
}

static void test_errors(const tdcr_robot* r) {
  const char* head = "robot: r.yaml\n";
  char y[1024];
  { /* robot: may be left out (the caller brings the robot): robot_path NULL */
    char e[1024] = "";
    tdcr_goal* g = tdcr_goal_load_string("target: {disks: [{disk: 1, position: [0, 0, 0.1]}]}\n",
                                         "goal.yaml", r, e, sizeof e);
    if (!g) fprintf(stderr, "  a goal without robot: %s\n", e);
    CHECK(g != NULL && g->robot_path == NULL);
    tdcr_goal_destroy(g);
  }
  expect_error(r, "robot: r.yaml\n", 1, 1, "missing top-level key 'target'");
  expect_error(r, "robot: r.yaml\nbogus: 1\ntarget: {}\n", 2, 1, "unknown top-level key 'bogus'");
  snprintf(y, sizeof y, "%starget: {tolerance: 0.001}\n", head);
  expect_error(r, y, 2, 9, "at least one of");
  snprintf(y, sizeof y, "%starget:\n  disks: [{disk: 1, position: [0, 0]}]\n", head);
  expect_error(r, y, 3, 31, "list of 3 numbers");
  snprintf(y, sizeof y, "%starget:\n  disks:\n    - {disk: 17, position: [0, 0, 0]}\n", head);
  expect_error(r, y, 4, 14, "integer in 1..16");
  snprintf(y, sizeof y,
           "%starget:\n  disks:\n    - {disk: 3, position: [0, 0, 0]}\n"
           "    - {disk: 3, position: [0, 0, 0.1]}\n",
           head);
  expect_error(r, y, 5, 14, "two targets");
  snprintf(y, sizeof y, "%starget:\n  portions: [{from: 8, to: 4, bend_deg: 10}]\n", head);
  expect_error(r, y, 3, 28, "greater than 'from'");
  snprintf(y, sizeof y, "%starget:\n  portions: [{from: 0, to: 4, bend_deg: 190}]\n", head);
  expect_error(r, y, 3, 41, "bend_deg");
  snprintf(y, sizeof y, "%starget:\n  tip_direction: [0, 0, 0]\n", head);
  expect_error(r, y, 3, 18, "nonzero");
  snprintf(y, sizeof y, "%starget:\n  tip_direction: [0, 0, 1]\n  tolerance: -1\n", head);
  expect_error(r, y, 4, 14, "tolerance");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nstiffness: {objective: stiffest}\n",
           head);
  expect_error(r, y, 3, 24, "min_cmi, max_cmi, range or none");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nstiffness: {measure: cmi5}\n", head);
  expect_error(r, y, 3, 22, "cmi6 or cmi3");
  snprintf(y, sizeof y,
           "%starget: {tip_direction: [0, 0, 1]}\nstiffness: {cmi_min: 2, cmi_max: 1}\n", head);
  expect_error(r, y, 3, 34, "below cmi_min");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nlimits: {mechanisms: [0, 4]}\n",
           head);
  expect_error(r, y, 3, 26, "no locking mechanism");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nlimits: {mechanisms: [0, 0]}\n",
           head);
  expect_error(r, y, 3, 26, "listed twice");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nlimits: {steps: 9}\n", head);
  expect_error(r, y, 3, 17, "limits.steps");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nlimits: {tension_max: [1, 2]}\n",
           head);
  expect_error(r, y, 3, 23, "tension_max");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nlimits: {tension_max: -1}\n", head);
  expect_error(r, y, 3, 23, "tension_max");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nlimits: {allow_release: maybe}\n",
           head);
  expect_error(r, y, 3, 25, "allow_release");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nlimits: {full_lock: 2}\n", head);
  expect_error(r, y, 3, 21, "full_lock");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nsearch: {multistart: 0}\n", head);
  expect_error(r, y, 3, 22, "search.multistart");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nsearch: {seed: -1}\n", head);
  expect_error(r, y, 3, 16, "search.seed");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nsearch: {frobs: 1}\n", head);
  expect_error(r, y, 3, 10, "unknown key 'frobs'");
  snprintf(y, sizeof y,
           "%starget: {tip_direction: [0, 0, 1]}\nloads: [{disk: 0, force: [0, 0, 1]}]\n", head);
  expect_error(r, y, 3, 16, "disk");
  expect_error(r, "robot: r.yaml\ntarget: [1, 2\n", 3, 1, "");

  /* a list of tension bounds of the wrong length, found only against the robot */
  char err[1024] = "";
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nlimits: {tension_max: [1, 2]}\n",
           head);
  tdcr_goal* g = tdcr_goal_load_unchecked_string(y, "goal.yaml", err, sizeof err);
  CHECK(g != NULL);
  if (g) {
    CHECK(tdcr_goal_check(g, r, err, sizeof err) == TDCR_EINVAL);
    CHECK(strstr(err, "tension_max") != NULL);
  }
  tdcr_goal_destroy(g);

  /* a missing file */
  CHECK(tdcr_goal_load("/nonexistent/goal.yaml", NULL, err, sizeof err) == NULL);
  CHECK(strstr(err, "/nonexistent/goal.yaml") != NULL);
}

/* Plausible goal quantities (configs/goals/README.md): each message names
 * the range, and a value that fits in mm (or mm^3/N^3) says so; with the
 * robot (paper-a, 0.24 m), a target beyond twice its length and a tolerance
 * not below it are refused at their node too, and by tdcr_goal_check
 * without positions. */
static void test_plausible(const tdcr_robot* r) {
  const char* head = "robot: r.yaml\n";
  char y[1024];
  snprintf(y, sizeof y, "%starget:\n  disks: [{disk: 16, position: [150, 0, 160]}]\n", head);
  expect_error(r, y, 3, 33,
               "target.disks[0].position[0]: 150 m is outside the plausible range [-10, 10] m; "
               "it looks like a value in mm: 0.15 m?");
  snprintf(y, sizeof y, "%starget:\n  disks: [{disk: 16, position: [0.5, 0, 0.2]}]\n", head);
  expect_error(r, y, 3, 32,
               "target.disks[0].position: 0.538516 m from the base is outside the plausible "
               "range [0, 0.48] m (twice the robot's length)");
  snprintf(y, sizeof y, "%starget:\n  disks: [{disk: 16, position: [0.5, 0, 0.2]}]\n", head);
  char err[1024] = "";
  tdcr_goal* g = tdcr_goal_load_unchecked_string(y, "goal.yaml", err, sizeof err);
  CHECK(g != NULL && tdcr_goal_check(g, r, err, sizeof err) == TDCR_EINVAL);
  CHECK(strstr(err, "target.disks[0].position: 0.538516 m from the base") != NULL);
  tdcr_goal_destroy(g);
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1], tolerance: 2}\n", head);
  expect_error(r, y, 2, 47,
               "target.tolerance: 2 m is outside the plausible range [1e-06, 1] m; it looks "
               "like a value in mm: 0.002 m?");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1], tolerance: 0.3}\n", head);
  expect_error(r, y, 2, 47,
               "target.tolerance: 0.3 m is outside the plausible range [1e-06, 0.24) m");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1], tolerance_deg: 120}\n", head);
  expect_error(r, y, 2, 51,
               "target.tolerance_deg: 120 deg is outside the plausible range (0, 90] deg");
  snprintf(y, sizeof y, "%starget:\n  portions: [{from: 0, to: 4, bend_deg: 10, plane_deg: 720}]\n",
           head);
  expect_error(r, y, 3, 56, "plane_deg: 720 deg is outside the plausible range [-360, 360] deg");
  snprintf(y, sizeof y,
           "%starget: {tip_direction: [0, 0, 1]}\nstiffness: {measure: cmi3, cmi_max: 5e7}\n",
           head);
  expect_error(r, y, 3, 37,
               "stiffness.cmi_max: 5e7 m^3/N^3 is outside the plausible range [0, 1e+06] "
               "m^3/N^3; it looks like a value in mm^3/N^3: 0.05 m^3/N^3?");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nstiffness: {cmi_min: -1}\n", head);
  expect_error(r, y, 3, 22,
               "stiffness.cmi_min: -1 rad^3/N^6 is outside the plausible range [0, 1e+20] "
               "rad^3/N^6");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nstiffness: {cmi_max: 0}\n", head);
  expect_error(r, y, 3, 22, "stiffness.cmi_max: expected a bound > 0 rad^3/N^6, got 0");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\ngravity: [0, 0, -9810]\n", head);
  expect_error(r, y, 3, 17,
               "gravity[2]: -9810 m/s^2 is outside the plausible range [-100, 100] m/s^2");
  snprintf(y, sizeof y, "%starget: {tip_direction: [0, 0, 1]}\nlimits: {tension_max: 2e4}\n", head);
  expect_error(r, y, 3, 23,
               "limits.tension_max: 2e4 N is outside the plausible range [0, 10000] N");
  snprintf(y, sizeof y,
           "%starget: {tip_direction: [0, 0, 1]}\nloads: [{disk: 16, moment: [0, 5000, 0]}]\n",
           head);
  expect_error(r, y, 3, 32,
               "loads[0].moment[1]: 5000 N*m is outside the plausible range [-1000, 1000] N*m; "
               "it looks like a value in N*mm: 5 N*m?");
}

int main(void) {
  gsl_set_error_handler_off();
  tdcr_robot* r = paper_a();
  CHECK(r != NULL);
  if (!r) return check_report("test_goal_io");
  test_shipped(r);
  test_defaults_and_units(r);
  test_errors(r);
  test_plausible(r);
  tdcr_robot_destroy(r);
  return check_report("test_goal_io");
}
