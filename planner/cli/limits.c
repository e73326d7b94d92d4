/* limits.c: the total work a run may ask for, checked before any solving.
 *
 * The loaders cap each list (disks, locks, loads), but not the total. A
 * sequence longer than the step limit is refused with exit 2 and a located
 * message that gives the estimated report size and memory and the option
 * that raises the limit (--max-steps, accepted by every subcommand through
 * cli_args.c). The reports of solve and evaluate are streamed
 * (report_stream.c), so what still grows with the steps is the report file
 * and the loaded sequence, not the report in memory.
 *
 * The limits are process-wide settings of the program, set once while argv
 * is read and read while loading; like the signal registry they live here
 * and nowhere in the library.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli_internal.h"
#include "tdcr_planner.h"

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
