/* cmd_sweep.c: `lockplan sweep`: run a sweep file (configs/sweeps/README.md)
 * and write its table as CSV and its chart(s) as PNG or SVG.
 *
 * Order of work: arguments (a chart name without .png or .svg is bad input
 * before anything runs), the sweep and its robot (bad input: exit 2 with
 * FILE:LINE:COL, nothing written), every run (tdcr_sweep_run, with a
 * progress bar on stderr when stderr is a terminal), then the CSV and each
 * chart, each written atomically (atomic_write.c), then a one-line summary
 * on stderr. A run that does not converge stays in the table flagged
 * (converged = 0, empty CMI), is listed on stderr and makes the exit code 1;
 * its point is a gap in the charts.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>
#include <unistd.h>

#include "cli_internal.h"
#include "tdcr_draw.h"
#include "tdcr_clock.h"

/* cairo's text comes from fontconfig, which keeps process-wide caches that
 * LeakSanitizer (debug build) reports at exit, turning a good run into exit
 * code 1; they are not leaks of this program. Without a sanitizer this hook
 * is never called. */
const char* __lsan_default_suppressions(void);
const char* __lsan_default_suppressions(void) {
  return "leak:libfontconfig\n";
}
const char* __lsan_default_options(void);
const char* __lsan_default_options(void) {
  return "print_suppressions=0";
}

#define MAX_CHARTS 8
#define MAX_FAILURES_LISTED 20

typedef struct sweep_args {
  const char* sweep;
  const char* robot;  /* NULL: the sweep's robot: */
  const char* output; /* CSV; NULL: stdout */
  int n_chart;
  const char* chart[MAX_CHARTS];
  tdcr_chart_format chart_fmt[MAX_CHARTS];
  int has_cmi; /* --cmi given */
  tdcr_cmi_kind cmi;
} sweep_args;

static const char description[] =
    "Run every case of a sweep file over its grid (lock disk d, tension scale,\n"
    "Young's modulus, length, disks, friction, pretension), compute the tip\n"
    "compliance and CMI of each run's final equilibrium, and write the table as\n"
    "CSV and the CMI against d as line charts. The file format is in\n"
    "configs/sweeps/README.md; configs/sweeps/fig7.yaml is the paper's Fig. 7:\n\n"
    "  lockplan sweep configs/sweeps/fig7.yaml -o fig7.csv --chart fig7.png \\\n"
    "      --chart fig7.svg";

static const cli_option options[] = {
    {"--robot", 0, "ROBOT.yaml", "base robot (default:~the sweep's robot:)", "file yaml yml", NULL,
     0},
    {"--output", 'o', "FILE", "write the CSV to FILE atomically (default~or~-:~stdout)", "file",
     NULL, 0},
    {"--chart", 0, "FILE.png|FILE.svg",
     "write a chart, PNG or SVG by the extension, atomically; may be given up to @charts@ times",
     "file png svg", NULL, 0},
    {"--cmi", 0, "KIND",
     "what the charts plot: cmi6_si (rad^3/N^6), cmi6_mm (the same number in mm, N, N*mm, rad), "
     "cmi3_si (m^3/N^3) or cmi3_mm (mm^3/N^3), as log10 (default:~the file's chart.cmi, else "
     "cmi6_si)",
     "words cmi6_si cmi6_mm cmi3_si cmi3_mm", NULL, 0},
    {"--max-runs", 0, "N", "refuse a sweep of more than N runs (default:~100000)", NULL, NULL, 0},
    {"--max-work", 0, "W",
     "refuse a sweep of more than W disk^2-steps of work (a step of an n-disk run counts n^2; "
     "default:~1e9)",
     NULL, NULL, 0},
    CLI_OPTION_MAX_INPUT_MB,
    {NULL, 0, NULL, NULL, NULL, NULL, 0}};

static const char notes[] =
    "CSV columns: d, configuration, shape, cmi6_si, cmi6_mm, cmi3_si, cmi3_mm,\n"
    "log10_* of the four, tip_x_m, tip_y_m, tip_z_m, converged, case, tau_N, one\n"
    "column per other grid variable (SI), status, residual_Nm. A run that did not\n"
    "converge has converged = 0 and empty CMI and tip fields.\n"
    "stderr: a progress bar when stderr is a terminal, each failed run, and a\n"
    "summary line (runs, failures, wall time).";

static const cli_exit exits[] = {{0, "every run converged"},
                                 {1, "some run did not converge (it is in the CSV, flagged)"},
                                 {2, "bad arguments or input"},
                                 {3, "output could not be written"},
                                 {0, NULL}};

static const char* help_value(const char* key, char* buf, size_t n) {
  if (strcmp(key, "charts") != 0) return NULL;
  snprintf(buf, n, "%d", MAX_CHARTS);
  return buf;
}

/* ---------------------------------------------------------------- arguments */

/* Chart format from the file name's extension; -1 if neither. */
static int chart_format(const char* path, tdcr_chart_format* fmt) {
  size_t n = strlen(path);
  if (n < 5 || path[n - 5] == '/') return -1; /* a name is needed before the dot */
  if (strcasecmp(path + n - 4, ".png") == 0) {
    *fmt = TDCR_CHART_PNG;
  } else if (strcasecmp(path + n - 4, ".svg") == 0) {
    *fmt = TDCR_CHART_SVG;
  } else {
    return -1;
  }
  return 0;
}

static int set_option(sweep_args* a, const char* name, const char* value) {
  if (!value) {
    fprintf(stderr, "lockplan sweep: option '%s' needs a value\n", name);
    return -1;
  }
  if (strcmp(name, "--robot") == 0) {
    a->robot = value;
  } else if (strcmp(name, "-o") == 0 || strcmp(name, "--output") == 0) {
    a->output = value;
  } else if (strcmp(name, "--chart") == 0) {
    if (a->n_chart == MAX_CHARTS) {
      fprintf(stderr, "lockplan sweep: at most %d --chart options\n", MAX_CHARTS);
      return -1;
    }
    if (chart_format(value, &a->chart_fmt[a->n_chart]) != 0) {
      fprintf(stderr, "lockplan sweep: --chart '%s': the name must end in .png or .svg\n", value);
      return -1;
    }
    a->chart[a->n_chart++] = value;
  } else if (strcmp(name, "--cmi") == 0) {
    if (tdcr_cmi_kind_parse(value, &a->cmi) != 0) {
      fprintf(stderr,
              "lockplan sweep: bad value '%s' for --cmi (cmi6_si, cmi6_mm, cmi3_si, cmi3_mm)\n",
              value);
      return -1;
    }
    a->has_cmi = 1;
  } else if (strcmp(name, "--max-runs") == 0) {
    return cli_limit_set_runs("sweep", value);
  } else if (strcmp(name, "--max-work") == 0) {
    return cli_limit_set_work("sweep", value);
  } else {
    fprintf(stderr, "lockplan sweep: unknown option '%s'\n", name);
    return -1;
  }
  return 0;
}

static int set_option_cb(void* a, const char* name, const char* value) {
  return set_option(a, name, value);
}

const cli_command cli_sweep_command = {
    .name = "sweep",
    .summary = "CMI over a grid of lock disks and robot parameters: CSV and PNG/SVG charts",
    .input = "SWEEP.yaml",
    .description = description,
    .options = options,
    .help_column = 28,
    .notes = notes,
    .exits = exits,
    .help_value = help_value,
    .run = cli_sweep_main,
    .set_option = set_option_cb};

/* Returns 0 to run, 1 for --help, -1 on bad arguments (message printed). */
static int parse_args(int argc, char** argv, sweep_args* a) {
  memset(a, 0, sizeof *a);
  const char* input = NULL;
  int rc = cli_parse_args(&cli_sweep_command, argc, argv, a, &input);
  a->sweep = input;
  if (rc != 0) return rc;
  return 0;
}

/* ---------------------------------------------------------------- progress */

/* A bar on stderr, redrawn at most ten times a second and at the end. */
typedef struct progress {
  int on;
  double last;
} progress;

/* the whole line stays within 79 columns, so \r redraws it on an 80-column terminal */
enum { BAR_WIDTH = 20 };

static int on_progress(void* user, int done, int total, const tdcr_sweep_row* row) {
  progress* p = user;
  if (!p->on) return 0;
  double t = tdcr_clock_s();
  if (t - p->last < 0.1 && done < total) return 0;
  p->last = t;
  char bar[BAR_WIDTH + 1];
  int fill = total > 0 ? (int)((long)BAR_WIDTH * done / total) : BAR_WIDTH;
  for (int i = 0; i < BAR_WIDTH; i++) bar[i] = i < fill ? '#' : '.';
  bar[BAR_WIDTH] = '\0';
  /* the case's labels (or its name), cut so that ", d = D" still fits in
   * 30 characters */
  char at[24] = "", name[64], what[64];
  if (row->d >= 0) snprintf(at, sizeof at, ", d = %d", row->d);
  if (row->shape && row->shape[0] && row->configuration && row->configuration[0]) {
    snprintf(name, sizeof name, "%.8s-shape, config %.12s", row->shape, row->configuration);
  } else {
    snprintf(name, sizeof name, "%.40s", row->case_name);
  }
  int room = 30 - (int)strlen(at);
  snprintf(what, sizeof what, "%.*s%.20s", room > 0 ? room : 0, name, at);
  fprintf(stderr, "\rlockplan sweep: [%s] %d/%d %-30s", bar, done, total, what);
  fflush(stderr);
  return 0;
}

static void progress_end(progress* p) {
  if (p->on) fprintf(stderr, "\r%*s\r", 79, "");
  p->on = 0;
}

/* ---------------------------------------------------------------- outputs */

/* List the runs that did not converge (at most MAX_FAILURES_LISTED), each
 * at its case's line:column. */
static void list_failures(const char* path, const tdcr_sweep_result* res) {
  int listed = 0;
  for (int i = 0; i < res->n_row; i++) {
    const tdcr_sweep_row* w = &res->row[i];
    if (w->converged) continue;
    if (listed++ == MAX_FAILURES_LISTED) {
      fprintf(stderr, "%s: ... and %d more runs that did not converge\n", path,
              res->n_failed - MAX_FAILURES_LISTED);
      return;
    }
    char at[32] = "";
    if (w->d >= 0) snprintf(at, sizeof at, " at d = %d", w->d);
    int line, col;
    tdcr_sweep_case_pos(res->sweep, w->case_index, &line, &col);
    fprintf(stderr,
            "%s:%d:%d: runs[%d] (case '%s'%s): steps[%d] did not converge (%s, residual %.3g "
            "N*m)\n",
            path, line, col, w->index, w->case_name, at, w->failed_step, tdcr_status_str(w->status),
            w->residual);
  }
}

static int write_csv(const sweep_args* a, const tdcr_sweep_result* res) {
  char err[1024] = "";
  cli_output out;
  if (cli_output_open(&out, a->output, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan sweep: %s\n", err);
    return CLI_EXIT_IO;
  }
  if (tdcr_sweep_write_csv(res, out.f) != TDCR_OK) {
    fprintf(stderr, "lockplan sweep: %s: write failed: %s\n", a->output ? a->output : "stdout",
            strerror(errno));
    cli_output_abort(&out);
    return CLI_EXIT_IO;
  }
  if (cli_output_commit(&out, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan sweep: %s\n", err);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

/* One chart. Returns CLI_EXIT_OK, CLI_EXIT_NOCONV (no converged point to
 * draw; nothing written) or CLI_EXIT_IO. */
static int write_chart(const char* path, tdcr_chart_format fmt, const tdcr_sweep_result* res,
                       tdcr_cmi_kind kind) {
  char err[1024] = "";
  cli_output out;
  if (cli_output_open(&out, path, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan sweep: %s\n", err);
    return CLI_EXIT_IO;
  }
  tdcr_status st = tdcr_sweep_chart(res, kind, fmt, out.f);
  if (st != TDCR_OK) {
    if (st == TDCR_EINVAL) {
      fprintf(stderr, "lockplan sweep: %s: not written: no converged run to draw\n", path);
    } else {
      fprintf(stderr, "lockplan sweep: %s: %s\n", path,
              st == TDCR_EIO ? strerror(errno) : tdcr_status_str(st));
    }
    cli_output_abort(&out);
    return st == TDCR_EINVAL ? CLI_EXIT_NOCONV : CLI_EXIT_IO;
  }
  if (cli_output_commit(&out, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan sweep: %s\n", err);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

/* The worse of two exit codes: I/O over non-convergence over success. */
static int worse(int a, int b) {
  if (a == CLI_EXIT_IO || b == CLI_EXIT_IO) return CLI_EXIT_IO;
  return a != CLI_EXIT_OK ? a : b;
}

/* ---------------------------------------------------------------- main */

/* The base robot: --robot, else the sweep's. NULL with a message printed;
 * *owned gets what the caller must destroy. */
static const tdcr_robot* base_robot(const sweep_args* a, const tdcr_sweep* s, tdcr_robot** owned) {
  *owned = NULL;
  if (!a->robot) {
    const tdcr_robot* r = tdcr_sweep_robot(s);
    if (!r) {
      fprintf(stderr, "%s:1:1: robot: missing: give one in the sweep (robot:) or with --robot\n",
              a->sweep);
    }
    return r;
  }
  char err[1024] = "";
  *owned = tdcr_robot_load(a->robot, err, sizeof err);
  if (!*owned) fprintf(stderr, "%s\n", err[0] ? err : "lockplan sweep: cannot load the robot");
  return *owned;
}

static int run_sweep(const sweep_args* a, const tdcr_sweep* s, const tdcr_robot* robot,
                     tdcr_sweep_result** res) {
  /* a sweep beyond the limits was refused before (cli_limit_check_sweep) */
  (void)a;
  char err[1024] = "";
  progress pg = {isatty(STDERR_FILENO), 0.0};
  tdcr_status st = tdcr_sweep_run(s, robot, on_progress, &pg, res, err, sizeof err);
  progress_end(&pg);
  if (st == TDCR_OK) return CLI_EXIT_OK;
  fprintf(stderr, "%s\n", err[0] ? err : tdcr_status_str(st));
  return st == TDCR_ENOMEM ? CLI_EXIT_IO : CLI_EXIT_INPUT;
}

int cli_sweep_main(int argc, char** argv) {
  sweep_args a;
  int p = parse_args(argc, argv, &a);
  if (p == 1) {
    cli_help(stdout, &cli_sweep_command);
    return CLI_EXIT_OK;
  }
  if (p != 0) {
    cli_usage(stderr, &cli_sweep_command);
    return CLI_EXIT_INPUT;
  }
  if (cli_output_check("sweep", "-o", a.output) != CLI_EXIT_OK) return CLI_EXIT_IO;
  for (int i = 0; i < a.n_chart; i++)
    if (cli_output_check("sweep", "--chart", a.chart[i]) != CLI_EXIT_OK) return CLI_EXIT_IO;
  char err[1024] = "";
  tdcr_robot* owned = NULL;
  tdcr_sweep_result* res = NULL;
  int rc = CLI_EXIT_INPUT;
  tdcr_sweep* s = tdcr_sweep_load(a.sweep, err, sizeof err);
  if (!s) {
    /* the loader's message already reads FILE:LINE:COL: ... */
    cli_load_error("sweep", a.sweep, err);
    goto done;
  }
  const tdcr_robot* robot = base_robot(&a, s, &owned);
  if (!robot || cli_limit_check_sweep(a.sweep, s, robot) != CLI_EXIT_OK) goto done;
  double t0 = tdcr_clock_s();
  rc = run_sweep(&a, s, robot, &res);
  if (rc != CLI_EXIT_OK) goto done;
  if (res->n_failed > 0) {
    list_failures(a.sweep, res);
    rc = CLI_EXIT_NOCONV;
  }
  rc = worse(rc, write_csv(&a, res));
  tdcr_cmi_kind kind = a.has_cmi ? a.cmi : tdcr_sweep_chart_cmi(s);
  for (int i = 0; i < a.n_chart; i++)
    rc = worse(rc, write_chart(a.chart[i], a.chart_fmt[i], res, kind));
  fprintf(stderr, "lockplan sweep: %s: %d runs, %d did not converge, %.3f s (runs %.3f s)\n",
          a.sweep, res->n_row, res->n_failed, tdcr_clock_s() - t0, res->time_s);
done:
  tdcr_sweep_result_destroy(res);
  tdcr_robot_destroy(owned);
  tdcr_sweep_destroy(s);
  return rc;
}
