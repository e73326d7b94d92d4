/* input_limits.c: the limits every input file is read with (docs/limits.md):
 * one table of list lengths by key path, for every file kind of the
 * project, and the budget and deadline of the YAML tree (yaml_doc.c
 * enforces them while it reads).
 *
 * A key path names one list in one file kind; the file kinds do not share
 * a path with different meanings (a sequence's steps are "steps", a
 * reading's "readings[].steps", a sweep case's "cases[].steps"), so one
 * table serves every loader, and a generic document gets the same. Lists
 * whose length the loader checks anyway (loads, a goal's targets, a
 * reading's steps) are in the table too, so that they stop at once rather than
 * after the whole list is in memory. Short lists of numbers (tensions,
 * locks, vectors) are left to their loaders, whose messages give the
 * count; the tree's budget bounds them. The fixed limits are the arrays'
 * sizes of tdcr_model.h and the planner headers, repeated here as numbers
 * (the model library does not include the planner's headers); a test
 * (tests/model/test_input_limits.c) compares them.
 */
#include <stdio.h>
#include <string.h>

#include "tdcr_yaml.h"
#include "yaml_internal.h"

void tdcr_input_limits_default(tdcr_input_limits* lim) {
  memset(lim, 0, sizeof *lim);
  lim->max_steps = TDCR_DEFAULT_MAX_STEPS;
  lim->max_waypoints = TDCR_DEFAULT_MAX_WAYPOINTS;
  lim->max_obstacles = TDCR_DEFAULT_MAX_OBSTACLES;
  lim->max_readings = TDCR_DEFAULT_MAX_READINGS;
  lim->max_input_mb = TDCR_DEFAULT_MAX_INPUT_MB;
}

static void add(tdcr_yopts* o, const char* path, long max, const char* what, const char* raise) {
  if (o->n_limit == TDCR_YDOC_MAX_LIMITS) return;
  tdcr_ylimit* l = &o->limit[o->n_limit++];
  l->path = path;
  l->max = max;
  l->what = what;
  l->raise = raise;
}

void tdcr_yopts_from_limits(const tdcr_input_limits* lim, tdcr_yopts* o) {
  tdcr_input_limits def;
  if (!lim) {
    tdcr_input_limits_default(&def);
    lim = &def;
  }
  int cli = lim->cli;
  memset(o, 0, sizeof *o);
  /* sequences (and the steps of plans, which are sequences) */
  add(o, "steps", lim->max_steps, "steps", cli ? "--max-steps" : "input limit max_steps");
  add(o, "steps[].loads", TDCR_MAX_STEP_LOADS, "loads in a step", NULL);
  add(o, "steps[].path", lim->max_waypoints, "waypoints in a path",
      cli ? "--max-waypoints" : "input limit max_waypoints");
  /* scenes of sequences and goals */
  add(o, "obstacles", lim->max_obstacles, "obstacles",
      cli ? "--max-obstacles" : "input limit max_obstacles");
  /* goals: TDCR_MAX_STEP_LOADS loads, TDCR_GOAL_MAX_DISKS (64) and
   * TDCR_GOAL_MAX_PORTIONS (16) targets */
  add(o, "loads", TDCR_MAX_STEP_LOADS, "loads", NULL);
  add(o, "target.disks", 64, "disk targets", NULL);
  add(o, "target.portions", 16, "portion targets", NULL);
  /* measurements: TDCR_MEAS_MAX_STEPS (8) steps and TDCR_MEAS_MAX_POINTS
   * (32) measured disks per reading */
  add(o, "readings", lim->max_readings, "readings",
      cli ? "--max-readings" : "input limit max_readings");
  add(o, "readings[].steps", 8, "steps in a reading", NULL);
  add(o, "readings[].steps[].loads", TDCR_MAX_STEP_LOADS, "loads in a step", NULL);
  add(o, "readings[].measured", 32, "measured disks in a reading", NULL);
  /* sweeps: a case's steps as a sequence's */
  add(o, "cases[].steps", lim->max_steps, "steps in a case",
      cli ? "--max-steps" : "input limit max_steps");
  add(o, "cases[].steps[].loads", TDCR_MAX_STEP_LOADS, "loads in a step", NULL);
  o->max_bytes = lim->max_input_mb * 1e6;
  if (!(o->max_bytes > 0)) o->max_bytes = TDCR_DEFAULT_MAX_INPUT_MB * 1e6;
  o->bytes_what = cli ? "--max-input-mb" : "input limit max_input_mb";
  o->deadline = lim->deadline;
  o->time_what = lim->time_what;
}
