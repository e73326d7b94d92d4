/* test_measure_plausible.c: a measurements file's gravity and measured
 * positions go through the plausibility table of model/plausible.c, as a
 * sequence's and a goal's do (issue 23, item 5; they were any finite
 * number), a position in mm being said to look like one. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "tdcr_calibrate.h"

static char robot_a[1024];

static void refused(const char* head, const char* point, const char* want) {
  char yaml[2048], err[1024] = "";
  snprintf(yaml, sizeof yaml,
           "robot: %s\n%sreadings:\n  - steps:\n      - {lock: [0], tension_g: [250, 0, 0]}\n"
           "    measured:\n      - {disk: 16, position: %s}\n",
           robot_a, head, point);
  tdcr_measurements* m = tdcr_measurements_load_string(yaml, "m.yaml", err, sizeof err);
  CHECK(m == NULL);
  if (strncmp(err, want, strlen(want)) != 0) {
    fprintf(stderr, "  message: %s\n  wanted:  %s...\n", err, want);
    CHECK(0);
  }
  tdcr_measurements_destroy(m);
}

int main(void) {
  const char* src = getenv("TDCR_SOURCE_DIR");
  snprintf(robot_a, sizeof robot_a, "%s/configs/robots/paper-a.yaml", src ? src : ".");
  refused("gravity: [0, 0, -981]\n", "[0.04, 0.02, 0.23]",
          "m.yaml:2:17: gravity[2]: -981 m/s^2 is outside the plausible range [-100, 100] m/s^2");
  refused("", "[40.2, 18.7, 233.9]",
          "m.yaml:6:31: readings[0].measured[0].position[0]: 40.2 m is outside the plausible "
          "range [-10, 10] m; it looks like a value in mm: 0.0402 m?");
  return check_report("test_measure_plausible");
}
