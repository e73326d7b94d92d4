/* test_plan_scene.c: goals with a scene (planner/search/goal_io.c,
 * plan.c): obstacles and the clearance margin read from a goal file, and
 * a plan whose verification reaches each step through a valid tension
 * path (tdcr_paths) round an obstacle, or reaches nothing through it. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "tdcr_paths.h"
#include "tdcr_planner.h"

static const char* src_dir(void) {
  const char* d = getenv("TDCR_SOURCE_DIR");
  return d && *d ? d : ".";
}

static void test_goal_scene(void) {
  char yaml[1024], err[1024] = "";
  snprintf(yaml, sizeof yaml,
           "robot: %s/configs/robots/paper-a.yaml\n"
           "target: {tip_direction: [0, 0, 1]}\n"
           "obstacles: [{sphere: {center: [0.05, 0, 0.1], radius: 0.01}}]\n"
           "clearance: 0.001\n",
           src_dir());
  tdcr_goal* g = tdcr_goal_load_string(yaml, "g.yaml", NULL, err, sizeof err);
  CHECK(g && g->scene && g->scene->clearance == 0.001);
  tdcr_goal_destroy(g);
  snprintf(yaml, sizeof yaml,
           "robot: %s/configs/robots/paper-a.yaml\n"
           "target: {tip_direction: [0, 0, 1]}\n"
           "clearance: 5\n",
           src_dir());
  g = tdcr_goal_load_string(yaml, "g.yaml", NULL, err, sizeof err);
  CHECK(g == NULL && strstr(err,
                            "g.yaml:3:12: clearance: 5 m is outside the plausible range [0, 0.1] "
                            "m; it looks like a value in mm: 0.005 m?") != NULL);
  printf("  %s\n", err);
  tdcr_goal_destroy(g);
}

/* lockplan plan's verification (plan.c) reaches each step through a valid
 * tension path when the goal has a scene: a ball on the way from the
 * straight start to a one-step goal is gone round (the plan's shape is the
 * one at the path's end); with a ball on the goal tip no plan reaches it */
static tdcr_status plan_with_ball(const double* center, double radius, tdcr_plan** out) {
  char yaml[2048], err[1024] = "";
  snprintf(yaml, sizeof yaml,
           "robot: %s/configs/robots/paper-a.yaml\n"
           "gravity: [0, 0, -9.81]\n"
           "obstacles: [{sphere: {center: [%.17g, %.17g, %.17g], radius: %.17g}}]\n"
           "target:\n"
           "  disks: [{disk: 16, position: [0.1540, 0.0, 0.1610]}]\n"
           "  tolerance: 0.003\n"
           "limits: {steps: 1, mechanisms: [0], tension_max: [4, 4, 4]}\n"
           "search: {seed: 1, beam_width: 2, refine: 1, time_limit_s: 600}\n",
           src_dir(), center[0], center[1], center[2], radius);
  char rpath[1024];
  snprintf(rpath, sizeof rpath, "%s/configs/robots/paper-a.yaml", src_dir());
  tdcr_robot* r = tdcr_robot_load(rpath, err, sizeof err);
  tdcr_goal* g = r ? tdcr_goal_load_string(yaml, "ball-goal.yaml", r, err, sizeof err) : NULL;
  tdcr_status st = TDCR_EINVAL;
  *out = NULL;
  if (g) {
    CHECK(g->scene != NULL && g->scene->n_obstacle == 1);
    st = tdcr_plan_run(r, g, NULL, out, err, sizeof err);
  }
  if (st) fprintf(stderr, "  plan: %s\n", err);
  tdcr_goal_destroy(g);
  tdcr_robot_destroy(r);
  return st;
}

static void test_plan_paths(void) {
  const double on_the_way[3] = {0.085, 0.0, 0.22}, on_the_goal[3] = {0.154, 0.0, 0.161};
  tdcr_plan* p = NULL;
  CHECK(plan_with_ball(on_the_way, 0.012, &p) == TDCR_OK);
  if (p) {
    const tdcr_plan_alt* a = &p->alt[0];
    /* converged, and the shape reported is the one at the path's end (friction
     * on the way round may move it off the target: then reached is 0) */
    CHECK(a->n_step == 1 && a->converged);
    int last = a->path[0].n_point - 1;
    for (int c = 0; last > 0 && c < 3; c++)
      CHECK_NEAR(a->tip[c], a->path[0].tip[3 * last + c], 1e-6);
    CHECK(a->path[0].n_point >= 3); /* round the ball, not straight */
    tdcr_plan_destroy(p);
  }
  p = NULL;
  tdcr_status st = plan_with_ball(on_the_goal, 0.01, &p);
  /* no plan, or one that stops short of the target: none goes through the ball */
  CHECK(st == TDCR_ENOPLAN || (p && !p->reached));
  if (p && p->alt[0].converged) CHECK(p->alt[0].path[0].n_point >= 2);
  tdcr_plan_destroy(p);
}

int main(void) {
  tdcr_gsl_error_handler_off();
  test_goal_scene();
  test_plan_paths();
  return check_report("test_plan_scene");
}
