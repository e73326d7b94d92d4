/* cmd_calibrate.c: `lockplan calibrate`: fit a robot's parameters to
 * measured shapes (planner/tdcr_calibrate.h) and report the errors in the
 * layout of the paper's Tables I and II.
 *
 * Order of work: arguments, the measurements file and its robots (bad
 * input: exit 2 with FILE:LINE:COL, nothing written), the fit (a progress
 * line on stderr when it is a terminal), the report (YAML or JSON, to
 * --report or stdout, atomically), then with -o the calibrated robot file:
 * the original text with the fitted values in place (keys, order and
 * comments kept), checked by loading it back before it is written
 * atomically. A reading that did not converge is in the report flagged
 * with its message and makes the exit code 1.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "calib_cli.h"

typedef struct cal_args {
  const char* input;
  const char* output; /* calibrated robot */
  const char* report; /* NULL: stdout */
  cli_format fmt;
} cal_args;

static const char description[] =
    "Fit the robot's Young's modulus, the base rotation of the measured data\n"
    "(about the fixed x, y, z axes, x first), the tendon friction and the\n"
    "pretension (the file's calibration.parameters) to the measured disk\n"
    "positions of the training readings, then report the error of every reading\n"
    "in m and in % of the robot's length, per label and disk as the paper's\n"
    "Tables I and II. Nelder-Mead (NLopt) on the mean distance, or with\n"
    "calibration.algorithm: lm Levenberg-Marquardt (GSL) on the position\n"
    "differences, which also gives standard errors. parameters: [] evaluates the\n"
    "robot file as it is. Format: configs/measurements/README.md.";

static const cli_option options[] = {
    {"--output", 'o', "ROBOT.yaml",
     "write the calibrated robot file atomically: the original text with the fitted values, and "
     "the rotation as base_rotation_deg (-: stdout, with --report)",
     "file yaml yml", NULL, 0},
    {"--report", 0, "FILE", "write the report to FILE atomically (default~or~-:~stdout)", "file",
     NULL, 0},
    {"--format", 0, "yaml|json", "report format (default:~yaml)", "words yaml json", NULL, 0},
    CLI_OPTION_MAX_READINGS,
    CLI_OPTION_MAX_INPUT_MB,
    {NULL, 0, NULL, NULL, NULL, NULL, 0}};

static const char notes[] =
    "Report keys: parameters, train, test, statistics, readings, evaluations,\n"
    "solves, nlopt_result, time_s (see configs/measurements/README.md).";

static const cli_exit exits[] = {
    {0, "every reading converged"},
    {1, "some reading did not converge (it is in the report, flagged)"},
    {2, "bad arguments or input"},
    {3, "output could not be written"},
    {0, NULL}};

static int set_option(void* p, const char* name, const char* value) {
  cal_args* a = p;
  if (!value) {
    fprintf(stderr, "lockplan calibrate: %s needs a value\n", name);
    return -1;
  }
  if (!strcmp(name, "-o") || !strcmp(name, "--output")) {
    a->output = value;
  } else if (!strcmp(name, "--report")) {
    a->report = value;
  } else if (strcmp(name, "--format") != 0) {
    fprintf(stderr, "lockplan calibrate: unknown option '%s'\n", name);
    return -1;
  } else if (cli_format_parse(value, &a->fmt) != 0 || a->fmt == CLI_FORMAT_CSV) {
    fprintf(stderr, "lockplan calibrate: --format must be yaml or json (got '%s')\n", value);
    return -1;
  }
  return 0;
}

const cli_command cli_calibrate_command = {
    .name = "calibrate",
    .summary = "fit E, base rotation, friction, pretension to measured shapes (Tables I-II)",
    .input = "MEASUREMENTS.yaml",
    .description = description,
    .options = options,
    .help_column = 28,
    .notes = notes,
    .exits = exits,
    .run = cli_calibrate_main,
    .set_option = set_option};

/* ---------------------------------------------------------------- progress */

typedef struct progress_state {
  int tty;
  int shown;
} progress_state;

static int on_progress(int n_eval, double best, void* user) {
  progress_state* p = user;
  if (p->tty && n_eval % 10 == 0) {
    fprintf(stderr, "\rcalibrate: %d evaluations, best %.4f mm   ", n_eval, 1000.0 * best);
    p->shown = 1;
  }
  return 0;
}

/* ---------------------------------------------------------------- robot file */

static char* read_text(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  char* buf = NULL;
  long n = -1;
  if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
      (buf = malloc((size_t)n + 1)) && fread(buf, 1, (size_t)n, f) == (size_t)n) {
    buf[n] = '\0';
  } else {
    free(buf);
    buf = NULL;
  }
  fclose(f);
  return buf;
}

static int write_robot(const tdcr_measurements* m, const tdcr_calib_opts* o,
                       const tdcr_calib_result* res, const char* path) {
  char err[1024] = "";
  char* text = read_text(m->robot_path);
  char* out =
      text ? tdcr_robot_text_update(text, m->robot_path, res, o->params, err, sizeof err) : NULL;
  tdcr_robot* back = out ? tdcr_robot_load_string(out, path, err, sizeof err) : NULL;
  int rc = CLI_EXIT_IO;
  cli_output w;
  if (!text) {
    fprintf(stderr, "lockplan calibrate: %s: cannot read the robot file\n", m->robot_path);
  } else if (!back) {
    fprintf(stderr, "lockplan calibrate: cannot write the calibrated robot: %s\n", err);
  } else if (cli_output_open(&w, path, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan calibrate: %s\n", err);
  } else if (fputs(out, w.f) < 0) {
    cli_output_abort(&w);
    fprintf(stderr, "lockplan calibrate: %s: write failed\n", path);
  } else if (cli_output_commit(&w, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan calibrate: %s\n", err);
  } else {
    rc = CLI_EXIT_OK;
  }
  tdcr_robot_destroy(back);
  free(out);
  free(text);
  return rc;
}

/* ---------------------------------------------------------------- main */

/* -o - and a report on stdout (no --report, or --report -) would mix */
static int both_stdout(const cal_args* a) {
  return a->output && strcmp(a->output, "-") == 0 && (!a->report || strcmp(a->report, "-") == 0);
}

int cli_calibrate_main(int argc, char** argv) {
  cal_args a = {NULL, NULL, NULL, CLI_FORMAT_YAML};
  int pr = cli_parse_args(&cli_calibrate_command, argc, argv, &a, &a.input);
  if (pr == 1) {
    cli_help(stdout, &cli_calibrate_command);
    return CLI_EXIT_OK;
  }
  if (pr == 0 && both_stdout(&a)) {
    fputs("lockplan calibrate: -o -: the report is on stdout too (give --report FILE)\n", stderr);
    pr = -1;
  }
  if (pr != 0) {
    cli_usage(stderr, &cli_calibrate_command);
    return CLI_EXIT_INPUT;
  }
  if (cli_output_check("calibrate", "-o", a.output) != CLI_EXIT_OK ||
      cli_output_check("calibrate", "--report", a.report) != CLI_EXIT_OK)
    return CLI_EXIT_IO;
  char err[1024] = "";
  tdcr_input_limits lim;
  cli_input_limits(&lim);
  tdcr_measurements* m = tdcr_measurements_load_limited(a.input, &lim, err, sizeof err);
  if (!m) {
    cli_load_error("calibrate", a.input, err);
    return CLI_EXIT_INPUT;
  }
  progress_state ps = {isatty(STDERR_FILENO), 0};
  tdcr_calib_opts o = m->calib;
  o.progress = on_progress;
  o.user = &ps;
  tdcr_calib_result res;
  tdcr_status st = tdcr_calibrate(m, &o, &res, err, sizeof err);
  if (ps.shown) fprintf(stderr, "\r%60s\r", "");
  int rc = CLI_EXIT_OK;
  json_t* report = NULL;
  if (st) {
    fprintf(stderr, "lockplan calibrate: %s\n", err[0] ? err : tdcr_status_str(st));
    rc = st == TDCR_EINVAL ? CLI_EXIT_INPUT : CLI_EXIT_IO;
    goto done;
  }
  if (!(report = cli_calib_report(a.input, m, &o, &res))) {
    fputs("lockplan calibrate: out of memory\n", stderr);
    rc = CLI_EXIT_IO;
    goto done;
  }
  if ((rc = cli_write_report("calibrate", a.report, report, a.fmt)) != CLI_EXIT_OK) goto done;
  if (a.output && (rc = write_robot(m, &o, &res, a.output)) != CLI_EXIT_OK) goto done;
  for (int k = 1; a.output && k < m->n_robot; k++)
    fprintf(stderr,
            "lockplan calibrate: %s is the calibrated %s; readings on %s share its values\n",
            a.output, m->robot_path, m->robot_paths[k]);
  for (int i = 0; i < res.n_reading; i++)
    if (!res.reading[i].converged)
      fprintf(stderr, "lockplan calibrate: reading %d (%s, line %d) did not converge at step %d\n",
              i + 1, m->reading[i].label, m->reading[i].line, res.reading[i].failed_step + 1);
  int n_train = 0;
  for (int i = 0; i < res.n_reading; i++) n_train += res.reading[i].train;
  fprintf(stderr,
          "calibrate: %d readings (%d train), objective %.4f mm on the training set, %d "
          "evaluations, %d solves, %.2f s\n",
          res.n_reading, n_train, 1000.0 * res.objective, res.n_eval, res.n_solve, res.time_s);
  if (res.n_unconverged) rc = CLI_EXIT_NOCONV;
done:
  json_decref(report);
  tdcr_calib_result_release(&res);
  tdcr_measurements_destroy(m);
  return rc;
}
