/* limits.c: the total work a run may ask for, checked before any solving.
 *
 * A sequence longer than the step limit is refused while it is read, at
 * steps[N] (the loaders, with cli_input_limits below); cli_limit_check_steps
 * stays as the check of a loaded sequence, with the estimated report size
 * and memory (--max-steps, accepted by every subcommand through
 * cli_args.c). The reports of solve and evaluate are streamed
 * (report_stream.c), so what still grows with the steps is the report file
 * and the loaded sequence, not the report in memory.
 *
 * The input limits (--max-obstacles, --max-waypoints, --max-readings,
 * --max-input-mb, and the deadline of a time limit) are handed to the
 * loaders as a tdcr_input_limits (cli_input_limits), which enforce them
 * while the file is read: a sequence of 10^6 steps is refused at
 * steps[10000] after reading 0.4 MB of it.
 *
 * The limits are process-wide settings of the program, set once while argv
 * is read and read while loading; like the signal registry they live here
 * and nowhere in the library.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_internal.h"
#include "tdcr_clock.h"
#include "tdcr_planner.h"
#include "tdcr_study.h"

/* Measured on a 16-disk robot (paper-a), release build, /usr/bin/time -v:
 * the YAML report of `lockplan solve` is 355 bytes per disk frame and step
 * (JSON 640, CSV 230): 60 MB for 10,000 steps. Peak memory is 12.6 MB plus
 * 3.1 kB per step, whatever the robot: the sequence as read (its YAML tree
 * and tdcr_step array); the solve itself adds nothing per step (2,000
 * steps: 18.8 MB; 10,000: 43.9 MB; 100,000 refused: 324 MB). */
#define REPORT_BYTES_PER_DISK_STEP 355.0
#define MEMORY_BYTES_BASE 12.6e6
#define MEMORY_BYTES_PER_STEP 3.1e3

static long max_steps = CLI_DEFAULT_MAX_STEPS;

int cli_limit_set_steps(const char* cmd, const char* value) {
  char* end = NULL;
  long v = value ? strtol(value, &end, 10) : 0;
  if (!value || end == value || *end || v < 1) {
    fprintf(stderr, "lockplan %s: --max-steps expects a positive integer, got '%s'\n", cmd,
            value ? value : "");
    return -1;
  }
  max_steps = v;
  return 0;
}

int cli_limit_check_steps(const char* path, const tdcr_sequence* seq, const tdcr_robot* r) {
  return cli_limit_check_steps_to(stderr, path, seq, r);
}

int cli_limit_check_steps_to(FILE* f, const char* path, const tdcr_sequence* seq,
                             const tdcr_robot* r) {
  if (seq->n_step <= max_steps) return CLI_EXIT_OK;
  double report = REPORT_BYTES_PER_DISK_STEP * (double)(r->n_disk + 1) * (double)seq->n_step;
  double memory = MEMORY_BYTES_BASE + MEMORY_BYTES_PER_STEP * (double)seq->n_step;
  const tdcr_step* first = &seq->step[max_steps];
  fprintf(f,
          "%s:%d:%d: steps[%ld]: %d steps exceed the limit of %ld (about %.0f MB of YAML report, "
          "%.0f MB of memory); --max-steps %d raises it\n",
          path ? path : "<sequence>", first->line, first->col, max_steps, seq->n_step, max_steps,
          report / 1e6, memory / 1e6, seq->n_step);
  return CLI_EXIT_INPUT;
}

/* ---------------------------------------------------------------- inputs */

/* The limits of every input file (tdcr_input_limits, docs/limits.md), which
 * the loaders enforce while they read. The tree budget, unless
 * --max-input-mb sets it, grows with the list limits raised beyond their
 * defaults, so that raising --max-steps alone lets the longer sequence in. */
static long max_obstacles = TDCR_DEFAULT_MAX_OBSTACLES;
static long max_waypoints = TDCR_DEFAULT_MAX_WAYPOINTS;
static long max_readings = TDCR_DEFAULT_MAX_READINGS;
static double max_input_mb = 0.0; /* 0: derived */
static double read_deadline = 0.0;
static char deadline_what[64];

static int count_option(const char* cmd, const char* opt, const char* value, long* out) {
  char* end = NULL;
  long v = value ? strtol(value, &end, 10) : 0;
  if (!value || end == value || *end || v < 1 || v > 1000000000L) {
    fprintf(stderr, "lockplan %s: %s expects an integer in [1, 1000000000], got '%s'\n", cmd, opt,
            value ? value : "");
    return -1;
  }
  *out = v;
  return 0;
}

int cli_limit_option(const char* cmd, const char* name, const char* value) {
  if (strcmp(name, "--max-obstacles") == 0) return count_option(cmd, name, value, &max_obstacles);
  if (strcmp(name, "--max-waypoints") == 0) return count_option(cmd, name, value, &max_waypoints);
  if (strcmp(name, "--max-readings") == 0) return count_option(cmd, name, value, &max_readings);
  if (strcmp(name, "--max-input-mb") == 0) {
    char* end = NULL;
    double v = value ? strtod(value, &end) : 0.0;
    if (!value || end == value || *end || !(v >= 1.0) || !(v <= 1e6)) {
      fprintf(stderr, "lockplan %s: --max-input-mb expects a number in [1, 1000000], got '%s'\n",
              cmd, value ? value : "");
      return -1;
    }
    max_input_mb = v;
    return 0;
  }
  return 1;
}

void cli_limit_set_deadline(double seconds, const char* option) {
  read_deadline = tdcr_clock_s() + seconds;
  snprintf(deadline_what, sizeof deadline_what, "%s %g", option, seconds);
}

static double ratio(double v, double def) {
  return v > def ? v / def : 1.0;
}

void cli_input_limits(tdcr_input_limits* lim) {
  tdcr_input_limits_default(lim);
  lim->cli = 1;
  lim->max_steps = max_steps;
  lim->max_obstacles = max_obstacles;
  lim->max_waypoints = max_waypoints;
  lim->max_readings = max_readings;
  double scale = ratio((double)max_steps, TDCR_DEFAULT_MAX_STEPS);
  scale = fmax(scale, ratio((double)max_obstacles, TDCR_DEFAULT_MAX_OBSTACLES));
  scale = fmax(scale, ratio((double)max_waypoints, TDCR_DEFAULT_MAX_WAYPOINTS));
  scale = fmax(scale, ratio((double)max_readings, TDCR_DEFAULT_MAX_READINGS));
  lim->max_input_mb = max_input_mb > 0 ? max_input_mb : TDCR_DEFAULT_MAX_INPUT_MB * scale;
  lim->deadline = read_deadline;
  lim->time_what = read_deadline > 0 ? deadline_what : NULL;
}

/* ---------------------------------------------------------------- sweeps */

static double max_runs = CLI_DEFAULT_MAX_RUNS;
static double max_work = CLI_DEFAULT_MAX_WORK;

/* a positive number no larger than hi, written as an integer or in e-notation */
static int positive(const char* cmd, const char* opt, const char* value, double hi, double* out) {
  char* end = NULL;
  double v = value ? strtod(value, &end) : 0.0;
  if (!value || end == value || *end || !(v >= 1.0) || !(v <= hi)) {
    fprintf(stderr, "lockplan %s: %s expects a number in [1, %.0f], got '%s'\n", cmd, opt, hi,
            value ? value : "");
    return -1;
  }
  *out = v;
  return 0;
}

int cli_limit_set_runs(const char* cmd, const char* value) {
  return positive(cmd, "--max-runs", value, TDCR_SWEEP_MAX_RUNS, &max_runs);
}

int cli_limit_set_work(const char* cmd, const char* value) {
  return positive(cmd, "--max-work", value, 1e18, &max_work);
}

/* x rounded up to three significant digits, so that "%.3g" of it is >= x */
static double up3(double x) {
  if (!(x > 0)) return x;
  double p = pow(10.0, floor(log10(x)) - 2);
  return ceil(x / p * (1 - 1e-12)) * p;
}

/* "3.2 h", "41 min", "12 s" */
static void duration(char* buf, size_t n, double s) {
  if (s >= 7200) {
    snprintf(buf, n, "%.1f h", s / 3600);
  } else if (s >= 120) {
    snprintf(buf, n, "%.0f min", s / 60);
  } else {
    snprintf(buf, n, "%.0f s", s);
  }
}

int cli_limit_check_sweep(const char* path, const tdcr_sweep* s, const tdcr_robot* robot) {
  tdcr_sweep_size z;
  if (tdcr_sweep_estimate(s, robot, &z) != TDCR_OK) return CLI_EXIT_OK; /* said by the run */
  int runs_over = z.runs > max_runs, work_over = z.work > max_work;
  if (!runs_over && !work_over) return CLI_EXIT_OK;
  char t[32];
  duration(t, sizeof t, z.seconds);
  fprintf(stderr,
          "%s:%d:%d: grid: %.0f runs of up to %d disks, %.3g disk^2-steps of work (estimated: "
          "about %s of solving, %.0f MB of memory) exceed the limit of ",
          path, z.line, z.col, z.runs, z.max_disks, z.work, t, z.bytes / 1e6);
  if (runs_over) fprintf(stderr, "%.0f runs", max_runs);
  if (runs_over && work_over) fputs(" and ", stderr);
  if (work_over) fprintf(stderr, "%.3g disk^2-steps", max_work);
  if (runs_over && z.runs > TDCR_SWEEP_MAX_RUNS) {
    fprintf(stderr, "; a sweep makes at most %d runs: split the grid\n", TDCR_SWEEP_MAX_RUNS);
    return CLI_EXIT_INPUT;
  }
  fputs(";", stderr);
  if (runs_over) fprintf(stderr, " --max-runs %.0f", z.runs);
  if (work_over) fprintf(stderr, " --max-work %.3g", up3(z.work));
  fputs(" raises it\n", stderr);
  return CLI_EXIT_INPUT;
}

/* ---------------------------------------------------------------- studies */

static double max_plans = CLI_DEFAULT_MAX_PLANS;

int cli_limit_set_plans(const char* cmd, const char* value) {
  return positive(cmd, "--max-plans", value, 1e15, &max_plans);
}

int cli_limit_check_study(const char* path, const tdcr_study* s) {
  tdcr_study_cost z;
  tdcr_study_estimate(s, &z);
  if (z.run <= max_plans) return CLI_EXIT_OK;
  char t[32];
  duration(t, sizeof t, z.seconds);
  fprintf(stderr,
          "%s:%d:%d: %s: %d designs x %d targets x %d objectives = %.4g plans (estimated: about "
          "%s of CPU time, %.0f MB of memory) exceed the limit of %.0f plans; --limit N runs the "
          "first N, --max-plans %.4g raises it\n",
          path, z.line, z.col, z.key ? z.key : "designs", s->n_design, s->n_target, s->n_objective,
          z.run, t, z.bytes / 1e6, max_plans, up3(z.run));
  return CLI_EXIT_INPUT;
}

/* ---------------------------------------------------------------- plans */

static double max_solves = CLI_DEFAULT_MAX_SOLVES;
static double max_structures = CLI_DEFAULT_MAX_STRUCTURES;

int cli_limit_set_solves(const char* cmd, const char* value) {
  return positive(cmd, "--max-solves", value, INT_MAX, &max_solves);
}

int cli_limit_set_structures(const char* cmd, const char* value) {
  return positive(cmd, "--max-structures", value, 1e15, &max_structures);
}

int cli_limit_check_plan(const char* path, const tdcr_robot* r, const tdcr_goal* g) {
  return cli_limit_check_plan_to(stderr, path, r, g);
}

int cli_limit_check_plan_to(FILE* f, const char* path, const tdcr_robot* r, const tdcr_goal* g) {
  if (g->max_solves > max_solves) {
    fprintf(f,
            "%s:%d:%d: search.max_solves: %d model solves exceed the limit of %.0f; "
            "--max-solves %d raises it\n",
            path, g->solves_line, g->solves_col, g->max_solves, max_solves, g->max_solves);
    return CLI_EXIT_INPUT;
  }
  tdcr_plan_size z;
  tdcr_plan_estimate(r, g, &z);
  if (z.structures <= max_structures) return CLI_EXIT_OK;
  fprintf(f,
          "%s:%d:%d: %s: %.4g lock-sequence structures of up to %d steps over %d mechanisms "
          "(estimated: %.3g MB of memory%s) exceed the limit of %.0f; fewer steps or "
          "mechanisms%s, or --max-structures %.4g, allow it\n",
          path, g->size_line, g->size_col, g->size_key ? g->size_key : "goal", z.structures,
          g->max_steps, g->n_mechanism, z.bytes / 1e6, g->exhaustive ? ", every one refined" : "",
          max_structures, g->exhaustive ? ", the beam instead of the oracle" : ", a narrower beam",
          up3(z.structures));
  return CLI_EXIT_INPUT;
}
