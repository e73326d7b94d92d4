/* test_scene.c: the path planner's scene (planner/scene.c): reading
 * obstacles and the workspace, with FILE:LINE:COL errors, and the clearance
 * of the robot body (disk-centre polyline inflated by the disk radius and
 * the arc sagitta) against spheres, boxes and cylinders, checked against
 * distances worked out by hand for the straight robot.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_paths.h"
#include "tdcr_yaml.h"

static int has_prefix(const char* err, const char* want) {
  if (strncmp(err, want, strlen(want)) == 0) return 1;
  fprintf(stderr, "  message: %s\n  wanted:  %s...\n", err, want);
  return 0;
}

static tdcr_scene* parse(const char* yaml, char* err, size_t err_sz, tdcr_status* st) {
  tdcr_ydoc* doc = NULL;
  tdcr_scene* sc = NULL;
  *st = tdcr_ydoc_load_string(yaml, "g.yaml", &doc, err, err_sz);
  if (*st == TDCR_OK) *st = tdcr_scene_parse(tdcr_ydoc_root(doc), &sc, err, err_sz);
  tdcr_ydoc_destroy(doc);
  return sc;
}

static void test_read(void) {
  char err[512] = "";
  tdcr_status st;
  tdcr_scene* sc = parse(
      "name: x\n"
      "obstacles:\n"
      "  - sphere: {center: [0.1, 0, 0.2], radius: 0.02}\n"
      "  - box: {center: [0, 0.1, 0.1], size: [0.01, 0.02, 0.03]}\n"
      "  - cylinder: {center: [0, 0, 0.3], radius: 0.01, length: 0.1, axis: [0, 2, 0]}\n"
      "  - cylinder: {center: [0, 0, 0.3], radius: 0.01, length: 0.1}\n"
      "workspace: {min: [-0.2, -0.2, 0], max: [0.2, 0.2, 0.3]}\n",
      err, sizeof err, &st);
  CHECK(st == TDCR_OK && sc != NULL);
  if (!sc) return;
  CHECK(sc->n_obstacle == 4 && sc->has_workspace);
  CHECK(sc->obstacle[0].kind == TDCR_OBSTACLE_SPHERE && sc->obstacle[0].line == 3);
  CHECK_NEAR(sc->obstacle[0].radius, 0.02, 0.0);
  CHECK_NEAR(sc->obstacle[0].center[2], 0.2, 0.0);
  CHECK(sc->obstacle[1].kind == TDCR_OBSTACLE_BOX);
  CHECK_NEAR(sc->obstacle[1].size[2], 0.03, 0.0);
  CHECK(sc->obstacle[2].kind == TDCR_OBSTACLE_CYLINDER);
  CHECK_NEAR(sc->obstacle[2].axis[1], 1.0, 1e-15); /* normalised */
  CHECK_NEAR(sc->obstacle[3].axis[2], 1.0, 0.0);   /* default z */
  CHECK_NEAR(sc->workspace_max[2], 0.3, 0.0);
  tdcr_scene_destroy(sc);
  /* neither key: an empty scene */
  sc = parse("name: x\n", err, sizeof err, &st);
  CHECK(st == TDCR_OK && sc && sc->n_obstacle == 0 && !sc->has_workspace);
  tdcr_scene_destroy(sc);
  tdcr_scene_destroy(NULL);
}

static void fails(const char* yaml, tdcr_status want, const char* msg) {
  char err[512] = "";
  tdcr_status st;
  tdcr_scene* sc = parse(yaml, err, sizeof err, &st);
  CHECK(sc == NULL && st == want);
  CHECK(has_prefix(err, msg));
}

static void test_errors(void) {
  fails("obstacles: {sphere: {}}\n", TDCR_EPARSE, "g.yaml:1:12: obstacles: expected a list");
  fails("obstacles:\n  - cone: {center: [0, 0, 0]}\n", TDCR_EPARSE,
        "g.yaml:2:5: unknown key 'cone' in obstacles[0] (allowed: sphere, box, cylinder)");
  fails("obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1}, box: {}}\n", TDCR_EPARSE,
        "g.yaml:2:5: obstacles[0]: an obstacle is one of");
  fails("obstacles:\n  - sphere: {center: [0, 0, 0]}\n", TDCR_EPARSE,
        "g.yaml:2:13: obstacles[0].sphere: missing key 'radius'");
  fails("obstacles:\n  - sphere: {center: [0, 0], radius: 1}\n", TDCR_EPARSE,
        "g.yaml:2:22: obstacles[0].sphere.center: expected a list of 3 numbers");
  fails("obstacles:\n  - sphere: {center: [0, 0, 0], radius: -1}\n", TDCR_EINVAL,
        "g.yaml:2:41: obstacles[0].sphere.radius: -1 m is outside the plausible range (0, 10] m");
  /* a scene written in mm says so (plausible geometry: within 10 m) */
  fails("obstacles:\n  - sphere: {center: [55, 0, 0], radius: 0.02}\n", TDCR_EINVAL,
        "g.yaml:2:23: obstacles[0].sphere.center[0]: 55 m is outside the plausible range "
        "[-10, 10] m; it looks like a value in mm: 0.055 m?");
  fails("obstacles:\n  - box: {center: [0, 0, 0], size: [1, 0, 1]}\n", TDCR_EINVAL,
        "g.yaml:2:40: obstacles[0].box.size[1]: 0 m is outside the plausible range (0, 10] m");
  fails("obstacles:\n  - sphere: {center: [0, 0, 0], radius: 1, size: 2}\n", TDCR_EPARSE,
        "g.yaml:2:44: unknown key 'size' in obstacles[0].sphere");
  fails("obstacles:\n  - cylinder: {center: [0, 0, 0], radius: 1, length: 1, axis: [0, 0, 0]}\n",
        TDCR_EINVAL, "g.yaml:2:63: obstacles[0].cylinder.axis: the axis must not be zero");
  fails("workspace: {min: [0, 0, 0], max: [1, 0, 1]}\n", TDCR_EINVAL,
        "g.yaml:1:34: workspace: max must exceed min");
  fails("workspace: {min: [0, 0, 0]}\n", TDCR_EPARSE, "g.yaml:1:12: workspace: missing key 'max'");
  char err[512] = "";
  CHECK(tdcr_scene_load("/nonexistent/scene.yaml", err, sizeof err) == NULL && err[0]);
}

/* clearances of the straight robot (backbone on the z axis, 0..l) */
static void test_clearance(void) {
  tdcr_robot* r = tdcr_robot_create(16, 3, 3, 3);
  tdcr_data* d = r ? tdcr_data_create(r) : NULL;
  CHECK(r && d);
  if (!d) {
    tdcr_robot_destroy(r);
    return;
  }
  double R = r->disk_radius, l = r->length;
  tdcr_scene* sc = tdcr_scene_create();
  tdcr_obstacle o[6];
  memset(o, 0, sizeof o);
  /* sphere beside the backbone */
  o[0].kind = TDCR_OBSTACLE_SPHERE;
  o[0].center[0] = 0.03;
  o[0].center[2] = 0.12;
  o[0].radius = 0.01;
  /* box above the tip */
  o[1].kind = TDCR_OBSTACLE_BOX;
  o[1].center[2] = l + 0.02;
  o[1].size[0] = o[1].size[1] = o[1].size[2] = 0.01;
  /* box beside it, its near face at x = 0.02 */
  o[2].kind = TDCR_OBSTACLE_BOX;
  o[2].center[0] = 0.03;
  o[2].center[2] = 0.1;
  o[2].size[0] = o[2].size[1] = o[2].size[2] = 0.02;
  /* cylinder along x, its axis 0.05 from the backbone */
  o[3].kind = TDCR_OBSTACLE_CYLINDER;
  o[3].center[1] = 0.05;
  o[3].center[2] = 0.1;
  o[3].axis[0] = 1.0;
  o[3].radius = 0.01;
  o[3].length = 0.2;
  /* cylinder along z beside the backbone */
  o[4].kind = TDCR_OBSTACLE_CYLINDER;
  o[4].center[0] = -0.04;
  o[4].center[2] = 0.1;
  o[4].axis[2] = 1.0;
  o[4].radius = 0.01;
  o[4].length = 0.05;
  /* cylinder along z above the tip: its end cap is nearest */
  o[5] = o[4];
  o[5].center[0] = 0.0;
  o[5].center[2] = l + 0.05;
  double want[6] = {0.03 - 0.01 - R, 0.015 - R, 0.02 - R, 0.04 - R, 0.03 - R, 0.025 - R};
  sc->obstacle = o;
  for (int i = 0; i < 6; i++) {
    int which = -2;
    sc->n_obstacle = 1;
    sc->obstacle = o + i;
    CHECK_NEAR(tdcr_scene_clearance(r, d, sc, &which), want[i], 1e-9);
    CHECK(which == 0);
  }
  /* all at once: the nearest wins */
  tdcr_obstacle all[6];
  memcpy(all, o, sizeof all);
  sc->obstacle = all;
  sc->n_obstacle = 6;
  int which;
  CHECK_NEAR(tdcr_scene_clearance(r, d, sc, &which), want[2] < want[1] ? want[2] : want[1], 1e-9);
  /* a sphere on the backbone: penetration R + radius */
  all[0].center[0] = 0.0;
  CHECK_NEAR(tdcr_scene_clearance(r, d, sc, &which), -(R + 0.01), 1e-12);
  CHECK(which == 0);
  sc->n_obstacle = 0;
  CHECK(tdcr_scene_clearance(r, d, sc, &which) == HUGE_VAL && which == -1);
  CHECK(tdcr_scene_clearance(r, d, NULL, NULL) == HUGE_VAL);

  /* a bent robot: every capsule grows by its sagitta kappa l_j^2 / 8, so a
   * sphere just touching the chord polyline from outside the bend is hit */
  tdcr_step s;
  memset(&s, 0, sizeof s);
  s.n_lock = 1;
  s.tension[0] = 2.0;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  double kappa = hypot(d->q[0], d->q[1]), lj = r->seg_length, sag = kappa * lj * lj / 8;
  CHECK(sag > 1e-6);
  /* midpoint of chord 8 (disks 7, 8), pushed outwards by R + sag/2 + radius */
  const double* a = d->pos + 3 * 7;
  const double* b = d->pos + 3 * 8;
  double m[3] = {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
  double t[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double nt = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  /* outward normal in the bending plane (x-z), perpendicular to the chord */
  double nrm[3] = {t[2] / nt, 0.0, -t[0] / nt};
  all[0].kind = TDCR_OBSTACLE_SPHERE;
  all[0].radius = 0.005;
  for (int c = 0; c < 3; c++) all[0].center[c] = m[c] - nrm[c] * (R + sag / 2 + 0.005);
  sc->n_obstacle = 1;
  CHECK_NEAR(tdcr_scene_clearance(r, d, sc, &which), -sag / 2, 1e-9);
  sc->obstacle = NULL;
  sc->n_obstacle = 0;
  tdcr_scene_destroy(sc);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* the shipped demo scene is readable from its sequence file */
static void test_config(void) {
  const char* dir = getenv("TDCR_SOURCE_DIR");
  char path[1024], err[512] = "";
  snprintf(path, sizeof path, "%s/configs/sequences/obstacle-demo.yaml", dir && *dir ? dir : ".");
  tdcr_scene* sc = tdcr_scene_load(path, err, sizeof err);
  if (!sc) fprintf(stderr, "  %s\n", err);
  CHECK(sc != NULL && sc->n_obstacle >= 1);
  tdcr_scene_destroy(sc);
}

int main(void) {
  gsl_set_error_handler_off();
  test_read();
  test_errors();
  test_clearance();
  test_config();
  return check_report("test_scene");
}
