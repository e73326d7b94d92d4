/* test_sweep_plausible.c: a sweep's gravity and step loads go through the
 * plausibility table of model/plausible.c, as a sequence's do (issue 23,
 * item 5; the loads were any finite number). */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "tdcr_stiffness.h"

static void refused(const char* yaml, const char* want) {
  char err[1024] = "";
  tdcr_sweep* s = tdcr_sweep_load_string(yaml, "w.yaml", err, sizeof err);
  CHECK(s == NULL);
  if (strncmp(err, want, strlen(want)) != 0) {
    fprintf(stderr, "  message: %s\n  wanted:  %s...\n", err, want);
    CHECK(0);
  }
  tdcr_sweep_destroy(s);
}

int main(void) {
  refused(
      "gravity: [0, 0, 1e5]\ncases:\n  - name: a\n    steps: [{lock: [0], tension: [1, 0, 0]}]\n",
      "w.yaml:1:17: gravity[2]: 1e5 m/s^2 is outside the plausible range [-100, 100] m/s^2");
  refused(
      "cases:\n  - name: a\n    steps:\n      - lock: [0]\n        tension: [1, 0, 0]\n"
      "        loads: [{disk: 1, force: [0, 0, 1e9]}]\n",
      "w.yaml:6:41: cases[0].steps[0].loads[0].force[2]: 1e9 N is outside the plausible range "
      "[-10000, 10000] N");
  refused(
      "cases:\n  - name: a\n    steps:\n      - lock: [0]\n        tension: [1, 0, 0]\n"
      "        loads: [{disk: 1, moment: [5e3, 0, 0]}]\n",
      "w.yaml:6:36: cases[0].steps[0].loads[0].moment[0]: 5e3 N*m is outside the plausible "
      "range [-1000, 1000] N*m");
  /* grid values of physical quantities: the robot files' ranges */
  refused(
      "grid: {youngs_modulus: [60, 70]}\ncases:\n  - name: a\n    steps: [{lock: [0], "
      "tension: [1, 0, 0]}]\n",
      "w.yaml:1:25: grid.youngs_modulus[0]: 60 Pa is outside the plausible range [10000, 2e+12] "
      "Pa; it looks like a value in GPa: 6e+10 Pa?");
  refused(
      "grid: {length: {from: 100, to: 300, count: 3}}\ncases:\n  - name: a\n    steps: "
      "[{lock: [0], tension: [1, 0, 0]}]\n",
      "w.yaml:1:23: grid.length.from: 100 m is outside the plausible range [0.001, 10] m");
  return check_report("test_sweep_plausible");
}
