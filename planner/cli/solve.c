/* solve.c: `lockplan solve`: run a lock sequence on one tdcr_data and report
 * each step's equilibrium.
 *
 * Order of work, and why: arguments, then the robot and the sequence (any
 * problem there is bad input, exit 2, and nothing is written), then the
 * output is opened and every step in order is solved and written into it
 * at once (report_stream.c), so memory does not grow with the sequence; the
 * output is a temporary file that replaces the destination only when the
 * report is complete (atomic_write.c), so a file is never left half
 * written. With --repeat N
 * each step is solved N times from the same saved state; the first solve is
 * kept (so the report equals the one without --repeat) and the median wall
 * time is reported (solve_one says what the repetitions start from). The first step that fails is
 * reported without a shape and ends the run with exit code 1. With
 * --compliance every converged step also gets steps[i].compliance
 * (compliance_out.c), from one compliance work made beside the data. A
 * step with a tension path (`path:`) has its waypoints solved first, in
 * order at its lock set, and its report gets steps[i].path (path_out.c).
 *
 * The loading, stepping and writing parts are shared with `lockplan
 * evaluate` (cli_load_inputs, cli_run_steps, cli_write_report).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli_internal.h"

typedef struct solve_args {
  const char* sequence;
  const char* robot;     /* NULL: the sequence's robot: */
  const char* output;    /* NULL: stdout */
  const char* steps_csv; /* --steps-csv: one row per step, or NULL */
  cli_format format;
  int repeat;
  int compliance; /* --compliance */
  int strict;     /* --strict */
  int tol_given;  /* --tol was given (checked against the robot's floor) */
  int form;       /* --model pcc|cosserat: tdcr_model_form, -1: the sequence's model: */
  tdcr_solve_opts opts;
} solve_args;

static const char description[] =
    "Solve each step of a lock sequence in order, starting straight and unloaded,\n"
    "and report its equilibrium: disk positions and rotations, locked portions\n"
    "(recorded and current backbone lengths, internal moments), tensions,\n"
    "residuals and solve time. The robot is the sequence's 'robot:' unless\n"
    "--robot is given. A step that does not converge is reported without a\n"
    "shape and ends the run (exit code 1); the steps before it are reported.";

static const cli_option options[] = {
    {"--robot", 0, "ROBOT.yaml", "robot file (default:~the sequence's robot:)", "file yaml yml",
     NULL, 0},
    {"--format", 0, "yaml|json|csv",
     "report format (default:~from -o FILE's extension, .json or .csv; else yaml)",
     "words yaml json csv", NULL, 0},
    {"--output", 'o', "FILE", "write the report to FILE atomically (default~or~-:~stdout)", "file",
     NULL, 0},
    {"--steps-csv", 0, "FILE",
     "also write one row per step to FILE atomically (columns below); - is stdout when "
     "-o FILE is given",
     "file csv", NULL, 0},
    {"--repeat", 0, "N",
     "solve each step N times from the same state and report the median time; the report "
     "is the first solve's, as without --repeat (default:~1)",
     NULL, NULL, 0},
    {"--length", 0, "quadrature|chord", "backbone length method (default:~quadrature)",
     "words quadrature chord", NULL, 0},
    {"--quad-points", 0, "N", "Gauss-Legendre nodes per subsegment, 2..20 (default:~@quad_points@)",
     NULL, NULL, 0},
    {"--chord-points", 0, "W", "chords per subsegment for --length chord (default:~@chord_points@)",
     NULL, NULL, 0},
    {"--tol", 0, "T",
     "equilibrium residual tolerance, N*m (default:~@tol@); at least the robot's rounding floor "
     "2^-52~EI/L (EI/L: the moment that bends it by 1~rad)",
     NULL, NULL, 0},
    {"--model", 0, "auto|full|pcc|cosserat",
     "auto (= pcc): the PCC model, smallest form the scene allows (planar scenes solve one "
     "unknown per subsegment), verified on the full equations; full: always 3 per subsegment; "
     "cosserat: the Cosserat-rod model (docs/model-cosserat.md; no --repeat or paths) "
     "(default:~the sequence's model:, else pcc)",
     "words auto full pcc cosserat", NULL, 0},
    {"--jacobian", 0, "analytic|fd", "Jacobian of the equilibrium (default:~analytic)",
     "words analytic fd", NULL, 0},
    {"--compliance", 0, NULL,
     "add the tip compliance matrix and CMI of every converged step (yaml/json only)", NULL, NULL,
     0},
    {"--strict", 0, NULL,
     "a step outside the model's assumptions (bending strain past the material's limit, a disk "
     "below the base plane, disks overlapping) is an error: exit 2 after its report",
     NULL, NULL, 0},
    CLI_OPTION_MAX_STEPS,
    CLI_OPTION_MAX_OBSTACLES,
    CLI_OPTION_MAX_WAYPOINTS,
    CLI_OPTION_MAX_INPUT_MB,
    {NULL, 0, NULL, NULL, NULL, NULL, 0}};

static const char notes[] =
    "report (json/yaml): tool, sequence, robot, units, solver, converged, steps[];\n"
    "each step: index (0-based), step (1-based), locks, tensions (N, with pretension),\n"
    "input (tension or displacement), displacements (m: each tendon's path-length\n"
    "change plus stretch, docs/displacement.md), displacement_input (m, if given),\n"
    "converged, status, iterations, residual (N*m), constraint_residual (m) and\n"
    "constraint_within_tolerance (constraint_residual <= 1e-5 m),\n"
    "solve_time_s, length_method, and when converged disks[j].position (m),\n"
    "disks[j].rotation (3x3, rows) for j = 0..n and portions[]; when not, message.\n"
    "Each converged step has validity: bending_strain (central, passive[k], max:\n"
    "r |kappa| of each backbone, 1; limit and material from the robot file),\n"
    "lowest_disk, lowest_z (m), disks_below_base, overlapping_pairs, valid; and\n"
    "warnings: [] (one text per broken assumption, also on stderr with a hint;\n"
    "docs/validity.md).\n"
    "With --compliance, each converged step has compliance: matrix (6x6, SI: tip\n"
    "wrench fx,fy,fz (N), mx,my,mz (N*m), base frame -> tip dx,dy,dz (m), rotation\n"
    "vector (rad)), cmi6 (rad^3/N^6), cmi3 (m^3/N^3), cmi6_mm, cmi3_mm (mm^3/N^3),\n"
    "log10_*, principal (sv3 m/N with u3 directions, sv6), time_s, and units\n"
    "naming the unit of every entry. A compliance that cannot be computed gives\n"
    "compliance: {status, message} and exit code 1.\n"
    "csv: one row per (step, disk): step,disk,converged,x_m,y_m,z_m,r11..r33.\n"
    "--steps-csv: one row per step: step, index, converged, status, iterations,\n"
    "evaluations, residual_Nm, constraint_residual_m, solve_time_s, repetitions,\n"
    "model, locks (disks, ';'-separated), tension_1_N .. tension_K_N (with\n"
    "pretension), displacement_1_m .. displacement_K_m, tip_x_m, tip_y_m, tip_z_m\n"
    "(the tip empty when the step did not converge).";

static const cli_exit exits[] = {
    {0, "all steps converged"},
    {1, "a step did not converge (or its compliance could not be computed)"},
    {2, "bad arguments or input, or with --strict a step outside the model's assumptions"},
    {3, "output could not be written"},
    {0, NULL}};

/* the solver's defaults in the help texts */
static const char* help_value(const char* key, char* buf, size_t n) {
  tdcr_solve_opts o;
  tdcr_solve_opts_default(&o);
  if (strcmp(key, "quad_points") == 0) {
    snprintf(buf, n, "%d", o.quad_points);
  } else if (strcmp(key, "chord_points") == 0) {
    snprintf(buf, n, "%d", o.chord_points);
  } else if (strcmp(key, "tol") == 0) {
    snprintf(buf, n, "%g", o.tol_residual);
  } else {
    return NULL;
  }
  return buf;
}

/* ---------------------------------------------------------------- arguments */

static int parse_int(const char* s, long lo, long hi, int* out) {
  char* end;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (errno || end == s || *end || v < lo || v > hi) return -1;
  *out = (int)v;
  return 0;
}

static int parse_positive(const char* s, double* out) {
  char* end;
  errno = 0;
  double v = strtod(s, &end);
  if (errno || end == s || *end || !isfinite(v) || v <= 0) return -1;
  *out = v;
  return 0;
}

/* One option with its value; `value` is NULL when argv ran out. Returns 0,
 * or -1 after printing what was wrong. */
static int set_option(solve_args* a, const char* name, const char* value) {
  if (!value) {
    fprintf(stderr, "lockplan solve: option '%s' needs a value\n", name);
    return -1;
  }
  int bad = 0;
  if (strcmp(name, "--robot") == 0) {
    a->robot = value;
  } else if (strcmp(name, "-o") == 0 || strcmp(name, "--output") == 0) {
    a->output = value;
  } else if (strcmp(name, "--steps-csv") == 0) {
    a->steps_csv = value;
  } else if (strcmp(name, "--format") == 0) {
    bad = cli_format_parse(value, &a->format);
  } else if (strcmp(name, "--repeat") == 0) {
    bad = parse_int(value, 1, 1000000, &a->repeat);
  } else if (strcmp(name, "--length") == 0) {
    if (strcmp(value, "quadrature") == 0) {
      a->opts.length_method = TDCR_LENGTH_QUADRATURE;
    } else if (strcmp(value, "chord") == 0) {
      a->opts.length_method = TDCR_LENGTH_CHORD;
    } else {
      bad = -1;
    }
  } else if (strcmp(name, "--quad-points") == 0) {
    bad = parse_int(value, 2, 20, &a->opts.quad_points);
  } else if (strcmp(name, "--chord-points") == 0) {
    bad = parse_int(value, 1, 10000, &a->opts.chord_points);
  } else if (strcmp(name, "--tol") == 0) {
    bad = parse_positive(value, &a->opts.tol_residual);
    a->tol_given = 1;
  } else if (strcmp(name, "--model") == 0) {
    if (strcmp(value, "auto") == 0 || strcmp(value, "pcc") == 0) {
      a->opts.model = TDCR_MODEL_AUTO;
      a->form = TDCR_MODEL_FORM_PCC;
    } else if (strcmp(value, "full") == 0) {
      a->opts.model = TDCR_MODEL_FULL;
      a->form = TDCR_MODEL_FORM_PCC;
    } else if (strcmp(value, "cosserat") == 0) {
      a->form = TDCR_MODEL_FORM_COSSERAT;
    } else {
      bad = -1;
    }
  } else if (strcmp(name, "--jacobian") == 0) {
    if (strcmp(value, "analytic") == 0) {
      a->opts.jacobian = TDCR_JAC_ANALYTIC;
    } else if (strcmp(value, "fd") == 0) {
      a->opts.jacobian = TDCR_JAC_FD;
    } else {
      bad = -1;
    }
  } else {
    fprintf(stderr, "lockplan solve: unknown option '%s'\n", name);
    return -1;
  }
  if (bad) fprintf(stderr, "lockplan solve: bad value '%s' for %s\n", value, name);
  return bad ? -1 : 0;
}

static int set_option_cb(void* a, const char* name, const char* value) {
  return set_option(a, name, value);
}

static int flag_cb(void* args, const char* name) {
  solve_args* a = args;
  if (strcmp(name, "--strict") == 0) return a->strict = 1;
  if (strcmp(name, "--compliance") != 0) return 0;
  a->compliance = 1;
  return 1;
}

const cli_command cli_solve_command = {
    .name = "solve",
    .summary = "solve a lock sequence step by step; report shapes and locked portions",
    .input = "SEQUENCE.yaml",
    .description = description,
    .options = options,
    .help_column = 28,
    .notes = notes,
    .exits = exits,
    .help_value = help_value,
    .run = cli_solve_main,
    .set_option = set_option_cb,
    .flag = flag_cb};

/* Returns 0 to run, 1 for --help, -1 on bad arguments (message printed). */
static int parse_args(int argc, char** argv, solve_args* a) {
  memset(a, 0, sizeof(*a));
  a->format = CLI_FORMAT_AUTO;
  a->repeat = 1;
  a->form = -1;
  tdcr_solve_opts_default(&a->opts);
  const char* input = NULL;
  int rc = cli_parse_args(&cli_solve_command, argc, argv, a, &input);
  a->sequence = input;
  if (rc != 0) return rc;
  a->format = cli_format_resolve(a->format, a->output);
  if (a->compliance && a->format == CLI_FORMAT_CSV) {
    fputs("lockplan solve: --compliance needs --format yaml or json (csv holds shapes only)\n",
          stderr);
    return -1;
  }
  int report_stdout = !a->output || strcmp(a->output, "-") == 0;
  if (a->steps_csv && strcmp(a->steps_csv, "-") == 0 && report_stdout) {
    fputs("lockplan solve: --steps-csv -: the report is on stdout too (give -o FILE)\n", stderr);
    return -1;
  }
  return 0;
}

/* ---------------------------------------------------------------- inputs */

/* The smallest residual tolerance double precision can resolve for robot r,
 * N*m: one rounding unit (2^-52) of EI/L, the moment that bends the whole
 * robot by one radian. Every residual row is a difference of moments of
 * that size (elastic moment against load moments; locked-portion rows are
 * scaled by EI/L_portion), so a residual below it is rounding noise that no
 * Newton step can reduce on purpose. It is a lower bound: sums over the
 * disks and the backbone lengths of locked portions round above it (Case 3
 * stalls near 20 times it), and a solve asked for that is reported as not
 * converged. */
static double tol_floor(const tdcr_robot* r) {
  return DBL_EPSILON * (r->EI_c + r->n_backbone * r->EI_b) / r->length;
}

/* CLI_EXIT_OK, or CLI_EXIT_INPUT with the floor when --tol is below it */
static int check_tol(const solve_args* a, const tdcr_robot* r) {
  double lo = tol_floor(r);
  if (!a->tol_given || a->opts.tol_residual >= lo) return CLI_EXIT_OK;
  fprintf(stderr,
          "lockplan solve: --tol %g N*m is below what double precision can resolve for this "
          "robot: the floor is %.2g N*m = 2^-52 x EI/L (EI/L = %.3g N*m, the moment that bends "
          "it by 1 rad); give --tol %.2g or more\n",
          a->opts.tol_residual, lo, lo / DBL_EPSILON, lo);
  return CLI_EXIT_INPUT;
}

static void print_load_error(const char* err, const char* path) {
  /* the loader's message already reads FILE:LINE:COL: ... */
  if (err[0]) {
    fprintf(stderr, "%s\n", err);
  } else {
    fprintf(stderr, "%s: cannot load\n", path);
  }
}

/* The sequence is read once: with --robot against that robot, else the
 * loader loads the file's own robot (reported at its robot: key when it
 * cannot) and validates the steps against it at their line:column. */
int cli_load_inputs(const char* cmd, const char* sequence_path, const char* robot_path,
                    tdcr_robot** robot, tdcr_sequence** seq, char** used_robot_path) {
  char err[1024] = "";
  int rc = CLI_EXIT_INPUT;
  *robot = NULL;
  *seq = NULL;
  *used_robot_path = NULL;
  if (robot_path && !(*robot = tdcr_robot_load(robot_path, err, sizeof err))) {
    print_load_error(err, robot_path);
    goto fail;
  }
  err[0] = '\0';
  tdcr_input_limits lim;
  cli_input_limits(&lim);
  if (!(*seq = tdcr_sequence_load_limited(sequence_path, *robot, &lim, err, sizeof err))) {
    cli_load_error(cmd, sequence_path, err);
    goto fail;
  }
  if (!*robot) *robot = tdcr_sequence_take_robot(*seq);
  if (!(*used_robot_path = strdup(robot_path ? robot_path : (*seq)->robot_path))) {
    fprintf(stderr, "lockplan %s: out of memory\n", cmd);
    rc = CLI_EXIT_IO;
    goto fail;
  }
  if (cli_limit_check_steps(sequence_path, *seq, *robot) != CLI_EXIT_OK) goto fail;
  return CLI_EXIT_OK;
fail:
  tdcr_sequence_destroy(*seq);
  tdcr_robot_destroy(*robot);
  free(*used_robot_path);
  *seq = NULL;
  *robot = NULL;
  *used_robot_path = NULL;
  return rc;
}

/* ---------------------------------------------------------------- stepping */

static int cmp_double(const void* x, const void* y) {
  double a = *(const double*)x, b = *(const double*)y;
  return (a > b) - (a < b);
}

static double median(double* t, int n) {
  if (n <= 0) return 0.0;
  qsort(t, (size_t)n, sizeof t[0], cmp_double);
  return n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}

/* One-line progress on stderr, only for a terminal and only for runs long
 * enough to want it; redrawn at most ten times a second. */
typedef struct progress {
  int on;
  double last;
  const char* cmd;
} progress;

static void progress_show(progress* p, int k, int n_step, int rep, int repeat) {
  if (!p->on) return;
  double t = tdcr_clock_s();
  if (t - p->last < 0.1 && rep > 0) return;
  p->last = t;
  if (repeat > 1) {
    fprintf(stderr, "\rlockplan %s: step %d/%d, repetition %d/%d   ", p->cmd, k + 1, n_step,
            rep + 1, repeat);
  } else {
    fprintf(stderr, "\rlockplan %s: step %d/%d   ", p->cmd, k + 1, n_step);
  }
  fflush(stderr);
}

static void progress_end(progress* p) {
  if (p->on) fprintf(stderr, "\r%60s\r", "");
  p->on = 0;
}

/* The results of a solve that tdcr_state does not hold. */
typedef struct solve_results {
  int converged, iterations, n_eval, n_jacobian, n_factor;
  tdcr_model_kind model_used;
  double residual, constraint_residual;
  char errmsg[sizeof((tdcr_data*)0)->errmsg];
} solve_results;

static void results_get(const tdcr_data* d, solve_results* o) {
  o->converged = d->converged;
  o->iterations = d->iterations;
  o->n_eval = d->n_eval;
  o->n_jacobian = d->n_jacobian;
  o->n_factor = d->n_factor;
  o->model_used = d->model_used;
  o->residual = d->residual;
  o->constraint_residual = d->constraint_residual;
  memcpy(o->errmsg, d->errmsg, sizeof o->errmsg);
}

static void results_set(tdcr_data* d, const solve_results* o) {
  d->converged = o->converged;
  d->iterations = o->iterations;
  d->n_eval = o->n_eval;
  d->n_jacobian = o->n_jacobian;
  d->n_factor = o->n_factor;
  d->model_used = o->model_used;
  d->residual = o->residual;
  d->constraint_residual = o->constraint_residual;
  memcpy(d->errmsg, o->errmsg, sizeof d->errmsg);
}

/* Solve step k `repeat` times and fill res (times has room for repeat).
 * The first solve is the one reported and the one the next step starts
 * from: the report is the same as without --repeat. Repetitions 2..N are
 * for the time only: each starts from the state saved before the first
 * (equilibrium, locks, tensions, loads; the solver's last factorisation
 * where the state had one, else the one the first solve left, which is why
 * their iterations and last digits may differ) and is then dropped: the
 * first solve's state (after) and results are put back. A failure is not
 * repeated (the solve is deterministic: repeating it measures nothing). */
static void solve_one(const tdcr_robot* r, tdcr_data* d, tdcr_cosserat_data* cd, tdcr_state* before,
                      tdcr_state* after, const tdcr_step* s, int repeat, double* times,
                      progress* pg, int k, int n_step, cli_step_result* res) {
  tdcr_state_save(d, before);
  progress_show(pg, k, n_step, 0, repeat);
  res->cosserat = cd != NULL;
  double t0 = tdcr_clock_s();
  if (cd) { /* one solve: the Cosserat data has no snapshot (cli_solve_main refuses --repeat) */
    res->status = tdcr_cosserat_solve_step(r, cd, s);
    times[0] = tdcr_clock_s() - t0;
    tdcr_cosserat_export(cd, d);
    if (res->status) snprintf(d->errmsg, sizeof d->errmsg, "%s", cd->errmsg);
    res->repeat_done = 1;
    res->time_s = times[0];
    return;
  }
  res->status = tdcr_solve_step(r, d, s);
  times[0] = tdcr_clock_s() - t0;
  res->repeat_done = 1;
  if (res->status == TDCR_OK && repeat > 1) {
    solve_results first;
    results_get(d, &first);
    tdcr_state_save(d, after);
    for (int rep = 1; rep < repeat; rep++) {
      progress_show(pg, k, n_step, rep, repeat);
      tdcr_state_restore(r, d, before);
      t0 = tdcr_clock_s();
      tdcr_solve_step(r, d, s);
      times[rep] = tdcr_clock_s() - t0;
      res->repeat_done = rep + 1;
    }
    tdcr_state_restore(r, d, after);
    results_set(d, &first);
  }
  res->time_s = median(times, res->repeat_done);
}

static void report_failure(const cli_run_opts* o, const tdcr_step* s, int k, const tdcr_data* d,
                           tdcr_status st) {
  cli_step_where(o, s);
  fprintf(stderr, "steps[%d] failed (%s, residual %.3g N*m after %d iterations)%s%s\n", k,
          tdcr_status_str(st), d->residual, d->iterations, d->errmsg[0] ? ": " : "", d->errmsg);
}

/* steps[k].compliance of a converged step. Returns CLI_EXIT_OK,
 * CLI_EXIT_NOCONV (not computable; message printed) or CLI_EXIT_IO. */
static int step_compliance(const cli_run_opts* o, const tdcr_robot* r, tdcr_data* d,
                           const tdcr_step* s, int k, json_t* step) {
  tdcr_status st;
  int bad = o->cosserat ? cli_step_add_cosserat_compliance(r, o->cosserat, step, &st)
                        : cli_step_add_compliance(r, d, o->work, step, &st);
  if (bad != 0) return CLI_EXIT_IO;
  if (st == TDCR_OK) return CLI_EXIT_OK;
  const char* msg = o->cosserat ? o->cosserat->errmsg : d->errmsg;
  cli_step_where(o, s);
  fprintf(stderr, "steps[%d]: compliance not computed (%s)%s%s\n", k, tdcr_status_str(st),
          msg[0] ? ": " : "", msg);
  return CLI_EXIT_NOCONV;
}

/* paths: nullable; paths[k] is replayed before step k (path_out.c) */
static int run_steps(const cli_run_opts* o, const tdcr_robot* r, tdcr_data* d,
                     const tdcr_step* steps, const tdcr_path* paths, int n_step,
                     cli_report* report) {
  int rc = CLI_EXIT_IO;
  int repeat = o->repeat > 0 ? o->repeat : 1;
  tdcr_state* before = tdcr_state_create(r);
  tdcr_state* after = repeat > 1 ? tdcr_state_create(r) : NULL;
  double* times = malloc((size_t)repeat * sizeof(double));
  progress pg = {isatty(STDERR_FILENO) && (n_step > 3 || repeat > 1), 0.0, o->cmd};
  if (!before || !times || (repeat > 1 && !after)) goto done;
  rc = CLI_EXIT_OK;
  for (int k = 0; k < n_step; k++) {
    if (o->deadline > 0.0 && tdcr_clock_s() > o->deadline) {
      if (o->cut) *o->cut = 1;
      break;
    }
    const tdcr_step* s = &steps[k];
    cli_step_result res = {TDCR_OK, 0.0, 0, 0};
    json_t* path = NULL;
    if (paths && paths[k].n_point > 0) res.status = cli_path_replay(r, d, s, &paths[k], &path);
    if (res.status == TDCR_OK)
      solve_one(r, d, o->cosserat, before, after, s, repeat, times, &pg, k, n_step, &res);
    json_t* step = cli_step_create(r, d, s, k, &res);
    if (path && (!step || json_object_set_new(step, "path", path) != 0)) {
      json_decref(step);
      step = NULL;
    }
    int outside = 0; /* warnings of the model's validity checks */
    if (step && res.status == TDCR_OK && (outside = cli_step_validity(o, r, d, s, k, step)) < 0) {
      json_decref(step);
      step = NULL;
    }
    if (step && res.status == TDCR_OK && o->work) {
      int c = step_compliance(o, r, d, s, k, step);
      if (c == CLI_EXIT_IO) {
        json_decref(step);
        step = NULL;
      } else if (c != CLI_EXIT_OK) {
        rc = c;
      }
    }
    errno = step ? 0 : ENOMEM;
    if (cli_report_step(report, step) != 0) {
      rc = CLI_EXIT_IO;
      break;
    }
    if (res.status != TDCR_OK) {
      progress_end(&pg);
      report_failure(o, s, k, d, res.status);
      rc = CLI_EXIT_NOCONV;
      break;
    }
    if (outside > 0 && o->strict) { /* the report so far is written; the run ends here */
      progress_end(&pg);
      cli_step_where(o, s);
      fprintf(stderr, "steps[%d]: outside the model's assumptions (--strict)\n", k);
      rc = CLI_EXIT_INPUT;
      break;
    }
  }
done:
  progress_end(&pg);
  if (rc == CLI_EXIT_IO)
    fprintf(stderr, "lockplan %s: report not written: %s\n", o->cmd,
            strerror(errno ? errno : ENOMEM));
  free(times);
  tdcr_state_destroy(after);
  tdcr_state_destroy(before);
  return rc;
}

int cli_run_steps(const cli_run_opts* o, const tdcr_robot* r, tdcr_data* d, const tdcr_step* steps,
                  int n_step, cli_report* report) {
  return run_steps(o, r, d, steps, NULL, n_step, report);
}

int cli_run_path_steps(const cli_run_opts* o, const tdcr_robot* r, tdcr_data* d,
                       const tdcr_step* steps, const tdcr_path* paths, int n_step,
                       cli_report* report) {
  return run_steps(o, r, d, steps, paths, n_step, report);
}

/* ---------------------------------------------------------------- main */

int cli_write_report(const char* cmd, const char* path, const json_t* report, cli_format fmt) {
  char err[1024] = "";
  cli_output out;
  if (cli_output_open(&out, path, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan %s: %s\n", cmd, err);
    return CLI_EXIT_IO;
  }
  if (cli_render(out.f, report, fmt) != 0) {
    fprintf(stderr, "lockplan %s: %s: write failed: %s\n", cmd, path ? path : "stdout",
            strerror(errno));
    cli_output_abort(&out);
    return CLI_EXIT_IO;
  }
  if (cli_output_commit(&out, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan %s: %s\n", cmd, err);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

/* Commit (ok) or abort the steps CSV; CLI_EXIT_OK or CLI_EXIT_IO (message
 * printed). */
static int cli_finish_csv(const char* path, cli_output* csv, int ok) {
  char err[1024] = "";
  if (!ok || ferror(csv->f)) {
    if (ok) fprintf(stderr, "lockplan solve: %s: write failed\n", path);
    cli_output_abort(csv);
    return ok ? CLI_EXIT_IO : CLI_EXIT_OK;
  }
  if (cli_output_commit(csv, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan solve: %s\n", err);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

int cli_solve_main(int argc, char** argv) {
  solve_args a;
  int p = parse_args(argc, argv, &a);
  if (p == 1) {
    cli_help(stdout, &cli_solve_command);
    return CLI_EXIT_OK;
  }
  if (p != 0) {
    cli_usage(stderr, &cli_solve_command);
    return CLI_EXIT_INPUT;
  }
  if (cli_output_check("solve", "-o", a.output) != CLI_EXIT_OK ||
      cli_output_check("solve", "--steps-csv", a.steps_csv) != CLI_EXIT_OK)
    return CLI_EXIT_IO;
  tdcr_robot* r = NULL;
  tdcr_sequence* seq = NULL;
  tdcr_data* d = NULL;
  tdcr_cosserat_data* cd = NULL;
  struct tdcr_compliance_work* w = NULL;
  char* robot_path = NULL;
  cli_output out, csv;
  cli_stream* stream = NULL;
  cli_report rep = {0};
  memset(&out, 0, sizeof out);
  memset(&csv, 0, sizeof csv);
  cli_run_info info = {a.sequence, NULL, a.repeat};
  int rc = cli_load_inputs("solve", a.sequence, a.robot, &r, &seq, &robot_path);
  if (rc == CLI_EXIT_OK) rc = check_tol(&a, r);
  if (rc != CLI_EXIT_OK) goto done;
  cli_note_unchecked_scene(a.sequence, seq);
  rc = CLI_EXIT_IO;
  d = tdcr_data_create(r);
  /* the compliance work lives beside the data: one allocation for all steps */
  if (a.compliance) w = tdcr_compliance_work_create(r);
  if (!d || (a.compliance && !w)) {
    fputs("lockplan solve: out of memory\n", stderr);
    goto done;
  }
  d->opts = a.opts;
  info.robot_path = robot_path;
  if ((a.form >= 0 ? a.form : seq->model_form) == TDCR_MODEL_FORM_COSSERAT) {
    int has_path = 0, has_disp = 0;
    for (int k = 0; seq->paths && k < seq->n_step; k++) has_path |= seq->paths[k].n_point > 0;
    for (int k = 0; k < seq->n_step; k++) has_disp |= seq->step[k].input == TDCR_INPUT_DISPLACEMENT;
    if (a.repeat > 1 || has_path || has_disp) {
      fprintf(stderr, "lockplan solve: the Cosserat model takes no %s\n",
              a.repeat > 1 ? "--repeat"
                           : (has_path ? "tension paths" : "displacement input (tensions only)"));
      rc = CLI_EXIT_INPUT;
      goto done;
    }
    if (!(cd = tdcr_cosserat_data_create(r, NULL))) {
      fputs("lockplan solve: out of memory\n", stderr);
      goto done;
    }
  }
  if ((rc = cli_stream_begin("solve", a.output, a.format, &out, &stream)) != CLI_EXIT_OK) goto done;
  rc = CLI_EXIT_IO;
  if (a.steps_csv) { /* streamed beside the report, committed with it */
    char err[1024] = "";
    if (cli_output_open(&csv, a.steps_csv, err, sizeof err) != 0) {
      fprintf(stderr, "lockplan solve: %s\n", err);
      cli_stream_end("solve", a.output, &out, stream, 0);
      stream = NULL;
      goto done;
    }
    rep.steps_csv = csv.f;
    rep.n_tendon = r->n_tendon;
  }
  if (cli_report_begin(&rep, stream, cli_report_create(&info, r, seq, &a.opts)) != 0) {
    fprintf(stderr, "lockplan solve: report not written: %s\n", strerror(errno));
  } else {
    cli_run_opts ro = {"solve", a.sequence, NULL, a.repeat, w, a.strict, cd, 0.0, NULL};
    rc = cli_run_path_steps(&ro, r, d, seq->step, seq->paths, seq->n_step, &rep);
    if (rc != CLI_EXIT_IO && cli_report_end(&rep) != 0) rc = CLI_EXIT_IO;
  }
  /* a failed step still gets its report; only a failed write changes the code */
  if (csv.f && cli_finish_csv(a.steps_csv, &csv, rc != CLI_EXIT_IO) != CLI_EXIT_OK)
    rc = CLI_EXIT_IO;
  if (cli_stream_end("solve", a.output, &out, stream, rc != CLI_EXIT_IO) != CLI_EXIT_OK)
    rc = CLI_EXIT_IO;
done:
  if (csv.f) cli_output_abort(&csv); /* not committed: leave nothing */
  cli_report_release(&rep);
  tdcr_compliance_work_destroy(w);
  tdcr_cosserat_data_destroy(cd);
  tdcr_data_destroy(d);
  tdcr_sequence_destroy(seq);
  tdcr_robot_destroy(r);
  free(robot_path);
  return rc;
}
