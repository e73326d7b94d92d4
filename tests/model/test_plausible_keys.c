/* test_plausible_keys.c: every physical key of a sequence goes through the
 * plausibility table of model/plausible.c (issue 23, item 5): tensions in
 * grams and a tension path's waypoints were read as any number >= 0 (or any
 * number at all, for the tip) and are now refused at their node like a
 * tension in N. */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "tdcr_model.h"
#include "tdcr_yaml.h"

static const char* ROBOT =
    "robot:\n  length: 0.24\n  disks: 16\n  youngs_modulus: 5.4e10\n  poisson_ratio: 0.3\n"
    "  central_backbone: {radius: 0.0005}\n"
    "  passive_backbones: {radius: 0.0003, pitch_radius: 0.003}\n"
    "  tendons: {pitch_radius: 0.004}\n  locks: {disks: [0, 8, 16]}\n";

static void refused(const tdcr_robot* r, const char* yaml, const char* want) {
  char err[512] = "";
  tdcr_sequence* s = tdcr_sequence_load_string(yaml, "s.yaml", r, err, sizeof err);
  CHECK(s == NULL);
  if (strncmp(err, want, strlen(want)) != 0) {
    fprintf(stderr, "  message: %s\n  wanted:  %s...\n", err, want);
    CHECK(0);
  }
  tdcr_sequence_destroy(s);
}

int main(void) {
  char err[512] = "";
  tdcr_robot* r = tdcr_robot_load_string(ROBOT, "r.yaml", err, sizeof err);
  CHECK(r != NULL);
  if (!r) return check_report("test_plausible_keys");
  refused(r, "steps:\n  - {lock: [0], tension_g: [0, 1e9, 0]}\n",
          "s.yaml:2:32: steps[0].tension_g[1]: 1e9 g is outside the plausible range [0, "
          "1.01972e+06] g");
  refused(r,
          "steps:\n  - {lock: [0], tension: [1, 0, 0]}\n  - lock: [0]\n    tension: [2, 0, 0]\n"
          "    path:\n      - {tension: [1, 0, 0]}\n      - {tension: [1e9, 0, 0]}\n"
          "      - {tension: [2, 0, 0]}\n",
          "s.yaml:7:20: steps[1].path[1].tension[0]: 1e9 N is outside the plausible range [0, "
          "10000] N");
  refused(r,
          "steps:\n  - {lock: [0], tension: [1, 0, 0]}\n  - lock: [0]\n    tension: [2, 0, 0]\n"
          "    path:\n      - {tension: [1, 0, 0], tip: [0, 0, 1e6]}\n"
          "      - {tension: [2, 0, 0]}\n",
          "s.yaml:6:42: steps[1].path[0].tip[2]: 1e6 m is outside the plausible range [-10, 10] m");
  /* what is plausible still reads */
  tdcr_sequence* s = tdcr_sequence_load_string("steps:\n  - {lock: [0], tension_g: [0, 250, 0]}\n",
                                               "s.yaml", r, err, sizeof err);
  CHECK(s != NULL);
  tdcr_sequence_destroy(s);
  tdcr_robot_destroy(r);
  return check_report("test_plausible_keys");
}
