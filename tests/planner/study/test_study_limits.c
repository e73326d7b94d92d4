/* test_study_limits.c: a study's size counted when it is read, its designs
 * and sampled targets made only when used (issue 23, item 3), and the
 * sample's settings range-checked at read time like a goal's (item 5).
 *
 * `designs: {every: 3}` on a 512-disk robot is C(513, 3) = 22,369,536
 * designs and `sample: {count: 1000000}` a million targets: both load
 * without making any (made up front they took 0.8-3.2 GB and more than a
 * minute), give the exact counts, and make design and target i from i.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "tdcr_study.h"

static char robot_path[1024], robot512[1024];

static int has_prefix(const char* err, const char* want) {
  if (strncmp(err, want, strlen(want)) == 0) return 1;
  fprintf(stderr, "  message: %s\n  wanted:  %s...\n", err, want);
  return 0;
}

static tdcr_study* load(const char* robot, const char* body, char* err, size_t sz) {
  char yaml[4096];
  snprintf(yaml, sizeof yaml, "robot: %s\n%s", robot, body);
  return tdcr_study_load_string(yaml, "inline.yaml", err, sz);
}

static void test_every_512(void) {
  char err[1024] = "";
  tdcr_study* s = load(robot512,
                       "designs: {every: 3}\ntargets: {sample: {count: 2}}\n"
                       "objectives: [none]\n",
                       err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  /* C(513, 3) = 513 * 512 * 511 / 6 */
  CHECK(s->n_design == 22369536);
  CHECK(tdcr_study_size(s) == 22369536L * 2);
  tdcr_study_cost z;
  tdcr_study_estimate(s, &z);
  CHECK(z.plans == 22369536.0 * 2);
  CHECK(z.run == z.plans);
  CHECK(z.line == 2 && z.col == 18 && strcmp(z.key, "designs.every") == 0);
  /* 0.23 s per plan at 16 disks, times (512 / 16)^2 */
  CHECK_NEAR(z.seconds, z.run * 0.23 * 1024.0, 1e-6 * z.seconds);
  tdcr_study_design d;
  CHECK(tdcr_study_design_at(s, s->n_design - 1, &d) == TDCR_OK);
  CHECK(d.n_lock == 3 && d.lock[0] == 510 && d.lock[1] == 511 && d.lock[2] == 512);
  /* design [0, 1, k]: rank k - 2; [1, 2, 3]: after the C(512, 2) subsets with 0 */
  CHECK(tdcr_study_design_at(s, 7, &d) == TDCR_OK);
  CHECK(d.lock[0] == 0 && d.lock[1] == 1 && d.lock[2] == 9);
  CHECK(tdcr_study_design_at(s, 512 * 511 / 2, &d) == TDCR_OK);
  CHECK(d.lock[0] == 1 && d.lock[1] == 2 && d.lock[2] == 3);
  int probe[3] = {100, 200, 300};
  int i = tdcr_study_design_find(s, probe, 3);
  CHECK(i >= 0 && tdcr_study_design_at(s, i, &d) == TDCR_OK && d.lock[0] == 100 &&
        d.lock[1] == 200 && d.lock[2] == 300);
  tdcr_robot* r = tdcr_study_design_robot(s, i);
  CHECK(r && r->n_disk == 512 && r->n_lock == 3 && r->lock_disk[1] == 200);
  tdcr_robot_destroy(r);
  /* --limit 1: one plan, one design run, its estimate one plan */
  s->limit = 1;
  CHECK(tdcr_study_size(s) == 1 && tdcr_study_designs_run(s) == 1);
  tdcr_study_estimate(s, &z);
  CHECK(z.run == 1.0 && z.plans == 22369536.0 * 2);
  tdcr_study_destroy(s);
  /* every: 5 would be C(513, 5) = 2.9e11 designs: more than a study can index */
  s = load(robot512, "designs: {every: 5}\ntargets: {sample: {count: 2}}\nobjectives: [none]\n",
           err, sizeof err);
  CHECK(s == NULL);
  CHECK(has_prefix(err, "inline.yaml:2:18: designs.every: C(513, 5) = 2.903e+11 designs exceed"));
  tdcr_study_destroy(s);
}

static void test_sample_million(void) {
  char err[1024] = "";
  tdcr_study* s = load(robot_path,
                       "designs: {placements: [[0, 8, 16]]}\n"
                       "targets: {sample: {count: 1000000, seed: 3, shapes: [c]}}\n"
                       "objectives: [none]\n",
                       err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  CHECK(s->n_target == 1000000 && s->n_goal == 0);
  tdcr_study_cost z;
  tdcr_study_estimate(s, &z);
  CHECK(z.plans == 1e6 && z.line == 3 && strcmp(z.key, "targets.sample.count") == 0);
  /* target 999999 made on its own, the same twice */
  const tdcr_study_target* t = tdcr_study_target_at(s, 999999, err, sizeof err);
  CHECK(t != NULL);
  if (t) {
    CHECK(strcmp(t->name, "sample-999999-c") == 0);
    CHECK(t->goal->n_disk == 4);
    CHECK(tdcr_study_target_at(s, 999999, NULL, 0) == t);
  }
  CHECK(tdcr_study_target_at(s, 1000000, err, sizeof err) == NULL);
  tdcr_study_destroy(s);
}

static void bad(const char* body, const char* want) {
  char err[1024] = "";
  tdcr_study* s = load(robot_path, body, err, sizeof err);
  CHECK(s == NULL);
  CHECK(has_prefix(err, want));
  tdcr_study_destroy(s);
}

/* item 5: the sample's gravity and tolerances through the goals' ranges */
static void test_sample_ranges(void) {
  const char* head = "designs: {placements: [[0, 8, 16]]}\nobjectives: [none]\n";
  char body[1024];
  snprintf(body, sizeof body, "%stargets: {sample: {count: 1, gravity: [1000, 0, 0]}}\n", head);
  bad(body,
      "inline.yaml:4:40: targets.sample.gravity[0]: 1000 m/s^2 is outside the plausible "
      "range [-100, 100] m/s^2");
  snprintf(body, sizeof body, "%stargets: {sample: {count: 1, gravity: [1e11, 0, 0]}}\n", head);
  bad(body, "inline.yaml:4:40: targets.sample.gravity[0]: 1e11 m/s^2 is outside");
  snprintf(body, sizeof body, "%stargets: {sample: {count: 1, tolerance: 1e3}}\n", head);
  bad(body,
      "inline.yaml:4:41: targets.sample.tolerance: 1e3 m is outside the plausible range "
      "[1e-06, 1] m");
  snprintf(body, sizeof body, "%stargets: {sample: {count: 1, tolerance: 1e-300}}\n", head);
  bad(body, "inline.yaml:4:41: targets.sample.tolerance: 1e-300 m is outside the plausible range");
  /* below 1 m but not below paper-a's 0.24 m: every shape would be within it */
  snprintf(body, sizeof body, "%stargets: {sample: {count: 1, tolerance: 0.5}}\n", head);
  bad(body,
      "inline.yaml:4:41: targets.sample.tolerance: 0.5 m is outside the plausible range "
      "[1e-06, 0.24) m");
  snprintf(body, sizeof body, "%stargets: {sample: {count: 1, tolerance_deg: 1e9}}\n", head);
  bad(body,
      "inline.yaml:4:45: targets.sample.tolerance_deg: 1e9 deg is outside the plausible "
      "range (0, 90] deg");
  /* the study's own tension and time limits too */
  bad("designs: {placements: [[0, 8, 16]]}\ntargets: {sample: {count: 1}}\nobjectives: [none]\n"
      "limits: {tension_max: 1e9}\n",
      "inline.yaml:5:23: limits.tension_max: 1e9 N is outside the plausible range [0, 10000] N");
  bad("designs: {placements: [[0, 8, 16]]}\ntargets: {sample: {count: 1}}\nobjectives: [none]\n"
      "search: {time_limit_s: 1e300}\n",
      "inline.yaml:5:24: search.time_limit_s: 1e300 s is outside the plausible range");
}

/* a sample that never converges (10 kg disks on a 10 kPa robot under 10 g
 * sideways): the failure is located at targets.sample, made when a plan
 * asks for the target */
static void test_sample_noconv(void) {
  const char* soft = "test_study_limits_soft.yaml";
  FILE* f = fopen(soft, "w");
  CHECK(f != NULL);
  if (!f) return;
  fputs(
      "robot:\n  length: 0.24\n  disks: 16\n  disk_mass: 10\n  youngs_modulus: 1e4\n"
      "  poisson_ratio: 0.3\n  central_backbone: {radius: 0.0005}\n"
      "  passive_backbones: {radius: 0.0003, pitch_radius: 0.003}\n"
      "  tendons: {pitch_radius: 0.004}\n  locks: {disks: [0, 8, 16]}\n",
      f);
  fclose(f);
  char err[1024] = "";
  tdcr_study* s = load(soft,
                       "designs: {placements: [[0, 8, 16]]}\n"
                       "targets: {sample: {count: 1, gravity: [100, 0, 0], tension_fraction: 2}}\n"
                       "objectives: [none]\n",
                       err, sizeof err);
  CHECK(s != NULL);
  if (s) {
    CHECK(tdcr_study_target_at(s, 0, err, sizeof err) == NULL);
    CHECK(has_prefix(err,
                     "inline.yaml:3:19: targets.sample: no converged shape for target 0 "
                     "(targets[0]) in 50 draws"));
  }
  tdcr_study_destroy(s);
  remove(soft);
}

int main(void) {
  const char* src = getenv("TDCR_SOURCE_DIR");
  snprintf(robot_path, sizeof robot_path, "%s/configs/robots/paper-a.yaml", src ? src : ".");
  snprintf(robot512, sizeof robot512, "test_study_limits_robot512.yaml");
  FILE* f = fopen(robot512, "w");
  CHECK(f != NULL);
  if (f) {
    fputs(
        "robot:\n  length: 0.24\n  disks: 512\n  youngs_modulus: 5.4e10\n  poisson_ratio: 0.3\n"
        "  central_backbone: {radius: 0.0005}\n"
        "  passive_backbones: {radius: 0.0003, pitch_radius: 0.003}\n"
        "  tendons: {pitch_radius: 0.004}\n  locks: {disks: [0, 256, 512]}\n",
        f);
    fclose(f);
  }
  test_every_512();
  test_sample_million();
  test_sample_ranges();
  test_sample_noconv();
  remove(robot512);
  return check_report("test_study_limits");
}
