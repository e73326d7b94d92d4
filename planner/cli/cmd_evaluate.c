/* cmd_evaluate.c: `lockplan evaluate`: run a lock sequence, report its final
 * shape with the tip compliance and CMI, and compare it with its
 * reversed-order counterpart (paper VI-B) when the sequence has one.
 *
 * Order of work: arguments, robot and sequence (bad input: exit 2, nothing
 * written); the output is opened; the sequence on a fresh data, with
 * steps[i].compliance on every converged step (cli_run_steps, the code of
 * `lockplan solve --compliance`); the counterpart from tdcr_counterpart, run
 * on the same data after a reset. Both runs are streamed into the output
 * step by step (report_stream.c), so memory does not grow with the
 * sequence, and the summary, known only then, comes after them; the file
 * replaces the destination only when complete. The comparison (largest disk-centre
 * distance of the two final shapes, the CMIs side by side) is the one of
 * tdcr_evaluate_pair, computed here from the two runs that are reported,
 * so the sequences are solved once each. A sequence without a counterpart
 * is a normal outcome (exit 0) and says why.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_internal.h"

typedef struct evaluate_args {
  const char* sequence;
  const char* robot;  /* NULL: the sequence's robot: */
  const char* output; /* NULL: stdout */
  cli_format format;
} evaluate_args;

static const char description[] =
    "Solve a lock sequence from the straight start and report each step (as\n"
    "'lockplan solve --compliance' does) with the tip compliance matrix and the\n"
    "compliance manipulability index (CMI) of every converged step. When the\n"
    "sequence has the form of the reversed-order strategy (paper VI-B: step 1\n"
    "locks one end disk, each later step adds one lock further inward, and the\n"
    "robot has a mechanism at the other end), its counterpart - the same shape\n"
    "locked from the other end, tensions in reversed order - is built and run\n"
    "too, and the two final shapes and CMIs are compared. Otherwise the report\n"
    "says why there is no counterpart. The two shapes agree when friction and\n"
    "gravity are negligible (the paper's assumption); with them the report shows\n"
    "by how much they differ.";

static const cli_option options[] = {
    {"--robot", 0, "ROBOT.yaml", "robot file (default:~the sequence's robot:)", "file yaml yml",
     NULL, 0},
    {"--format", 0, "yaml|json", "report format (default:~json for -o FILE.json, else yaml)",
     "words yaml json", NULL, 0},
    {"--output", 'o', "FILE", "write the report to FILE atomically (default~or~-:~stdout)", "file",
     NULL, 0},
    CLI_OPTION_MAX_STEPS,
    CLI_OPTION_MAX_OBSTACLES,
    CLI_OPTION_MAX_WAYPOINTS,
    CLI_OPTION_MAX_INPUT_MB,
    {NULL, 0, NULL, NULL, NULL, NULL, 0}};

static const char notes[] =
    "report: tool, converged (every step of both runs), counterpart_found,\n"
    "counterpart_reason (when not found), max_disk_difference_m and\n"
    "max_disk_difference_pct (largest distance of a disk centre between the two\n"
    "final shapes, m and % of robot length; null without a counterpart),\n"
    "max_difference_disk, cmi {units, sequence, counterpart, ratio}: cmi6\n"
    "(rad^3/N^6, SI), cmi6_mm (mm, N, N*mm, rad), cmi3 (m^3/N^3), cmi3_mm\n"
    "(mm^3/N^3) of each final shape side by side; tip {sequence, counterpart} (m);\n"
    "sequence and counterpart: each a 'lockplan solve' report whose converged\n"
    "steps carry compliance {matrix, cmi6, cmi3, ...} (counterpart is null\n"
    "without one).";

static const cli_exit exits[] = {
    {0, "every step converged"},
    {1, "a step did not converge (or a compliance could not be computed)"},
    {2, "bad arguments or input"},
    {3, "output could not be written"},
    {0, NULL}};

/* ---------------------------------------------------------------- arguments */

static int set_option(evaluate_args* a, const char* name, const char* value) {
  if (!value) {
    fprintf(stderr, "lockplan evaluate: option '%s' needs a value\n", name);
    return -1;
  }
  if (strcmp(name, "--robot") == 0) {
    a->robot = value;
  } else if (strcmp(name, "-o") == 0 || strcmp(name, "--output") == 0) {
    a->output = value;
  } else if (strcmp(name, "--format") == 0) {
    if (cli_format_parse(value, &a->format) != 0 || a->format == CLI_FORMAT_CSV) {
      fprintf(stderr, "lockplan evaluate: bad value '%s' for %s (yaml or json)\n", value, name);
      return -1;
    }
  } else {
    fprintf(stderr, "lockplan evaluate: unknown option '%s'\n", name);
    return -1;
  }
  return 0;
}

static int set_option_cb(void* a, const char* name, const char* value) {
  return set_option(a, name, value);
}

const cli_command cli_evaluate_command = {
    .name = "evaluate",
    .summary = "tip compliance and CMI of a sequence, and of its reversed-order counterpart",
    .input = "SEQUENCE.yaml",
    .description = description,
    .options = options,
    .help_column = 28,
    .notes = notes,
    .exits = exits,
    .run = cli_evaluate_main,
    .set_option = set_option_cb};

/* Returns 0 to run, 1 for --help, -1 on bad arguments (message printed). */
static int parse_args(int argc, char** argv, evaluate_args* a) {
  memset(a, 0, sizeof *a);
  a->format = CLI_FORMAT_AUTO;
  const char* input = NULL;
  int rc = cli_parse_args(&cli_evaluate_command, argc, argv, a, &input);
  a->sequence = input;
  a->format = cli_format_resolve(a->format, a->output);
  if (rc == 0 && a->format == CLI_FORMAT_CSV) {
    fprintf(stderr, "lockplan evaluate: %s: no CSV report (use .yaml or .json, or --format)\n",
            a->output);
    return -1;
  }
  if (rc != 0) return rc;
  return 0;
}

/* ---------------------------------------------------------------- comparison */

static json_t* copy(json_t* v) {
  return v ? json_deep_copy(v) : json_null();
}

/* cmi6, cmi6_mm, cmi3, cmi3_mm (with their floor flags, and whether the
 * compliance is singular, with its rank) of a final step (copied), or null.
 * A CMI below the floor is null, and so is a ratio with it. */
static json_t* cmi_of(json_t* last) {
  if (!last || !json_object_get(json_object_get(last, "compliance"), "matrix")) return json_null();
  static const char* const keys[] = {"cmi6",
                                     "cmi6_mm",
                                     "cmi3",
                                     "cmi3_mm",
                                     "log10_cmi6",
                                     "log10_cmi6_mm",
                                     "log10_cmi3",
                                     "log10_cmi3_mm",
                                     "cmi6_below_floor",
                                     "cmi6_floor",
                                     "cmi3_below_floor",
                                     "cmi3_floor",
                                     "singular",
                                     "rank",
                                     "singular3"};
  json_t* c = json_object_get(last, "compliance");
  json_t* o = json_object();
  int bad = !o;
  for (size_t i = 0; o && i < sizeof keys / sizeof keys[0]; i++) {
    bad |= cli_put(o, keys[i], copy(json_object_get(c, keys[i])));
  }
  if (bad) {
    json_decref(o);
    return NULL;
  }
  return o;
}

static double number(json_t* step, const char* key) {
  json_t* v = json_object_get(json_object_get(step, "compliance"), key);
  return json_is_number(v) ? json_number_value(v) : (double)NAN;
}

static json_t* cmi_units(void) {
  json_t* o = json_object();
  int bad = !o;
  if (o) {
    bad |= cli_put(o, "cmi6", json_string("rad^3/N^6 (SI)"));
    bad |= cli_put(o, "cmi6_mm", json_string("rad^3/N^6 (C in mm, N, N*mm, rad)"));
    bad |= cli_put(o, "cmi3", json_string("m^3/N^3"));
    bad |= cli_put(o, "cmi3_mm", json_string("mm^3/N^3"));
    bad |= cli_put(o, "ratio", json_string("counterpart / sequence, 1"));
  }
  if (bad) {
    json_decref(o);
    return NULL;
  }
  return o;
}

/* cmi {units, sequence, counterpart, ratio{cmi6, cmi3}}. */
static json_t* cmi_part(json_t* fwd_last, json_t* rev_last) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "units", cmi_units());
  bad |= cli_put(o, "sequence", cmi_of(fwd_last));
  bad |= cli_put(o, "counterpart", cmi_of(rev_last));
  if (json_is_object(json_object_get(o, "sequence")) &&
      json_is_object(json_object_get(o, "counterpart"))) {
    json_t* ratio = json_object();
    bad |= !ratio;
    if (ratio) {
      bad |= cli_put(ratio, "cmi6", cli_num(number(rev_last, "cmi6") / number(fwd_last, "cmi6")));
      bad |= cli_put(ratio, "cmi3", cli_num(number(rev_last, "cmi3") / number(fwd_last, "cmi3")));
    }
    bad |= cli_put(o, "ratio", ratio);
  } else {
    bad |= cli_put(o, "ratio", json_null());
  }
  if (bad) {
    json_decref(o);
    return NULL;
  }
  return o;
}

/* A final step's tip position (copied), or null. */
static json_t* tip_of(json_t* last) {
  if (!last) return json_null();
  json_t* disks = json_object_get(last, "disks");
  json_t* tip = json_array_get(disks, json_array_size(disks) - 1);
  return copy(json_object_get(tip, "position"));
}

/* ---------------------------------------------------------------- runs */

typedef struct evaluation {
  cli_stream* s;  /* the report being written */
  cli_report fwd; /* the sequence's run (keeps its last step) */
  cli_report rev; /* the counterpart's run, when it has one */
  int has_rev;    /* 1: the counterpart was run */
  tdcr_counterpart_info info;
  double max_diff; /* m, NaN when not compared */
  int max_disk;    /* -1 when not compared */
  double* fwd_pos; /* final disk centres of the sequence (3(n+1)) */
  double deadline; /* > 0: no step started past it (cli_evaluate_stream) */
  int cut;         /* 1: a run stopped at the deadline */
} evaluation;

/* The final step of a run when every step of it converged; NULL otherwise. */
static json_t* final_step(const cli_report* rep, int n_step) {
  if (!rep->converged || rep->n_step != n_step) return NULL;
  return rep->last;
}

/* One run under key: its header (stolen; NULL: no memory), its steps, its
 * converged. Returns a CLI exit code (CLI_EXIT_IO: message printed). */
static int run_one(evaluation* ev, cli_report* rep, const char* key, json_t* header,
                   const cli_run_opts* ro, const tdcr_robot* r, tdcr_data* d,
                   const tdcr_step* steps, int n_step) {
  rep->keep_last = 1;
  if (cli_stream_open_map(ev->s, key) != 0) {
    json_decref(header);
    fprintf(stderr, "lockplan evaluate: report not written: %s\n", strerror(errno));
    return CLI_EXIT_IO;
  }
  if (cli_report_begin(rep, ev->s, header) != 0) {
    fprintf(stderr, "lockplan evaluate: report not written: %s\n", strerror(errno));
    return CLI_EXIT_IO;
  }
  int rc = cli_run_steps(ro, r, d, steps, n_step, rep);
  if (rc != CLI_EXIT_IO && (cli_report_end(rep) != 0 || cli_stream_close(ev->s) != 0)) {
    fprintf(stderr, "lockplan evaluate: report not written: %s\n", strerror(errno));
    rc = CLI_EXIT_IO;
  }
  return rc;
}

/* The largest distance of a disk centre between d's shape and the
 * sequence's final one, into ev. */
static void compare(const tdcr_robot* r, const tdcr_data* d, evaluation* ev) {
  ev->max_diff = 0.0;
  for (int i = 0; i <= r->n_disk; i++) {
    double e = 0.0;
    for (int c = 0; c < 3; c++) e += pow(d->pos[3 * i + c] - ev->fwd_pos[3 * i + c], 2);
    e = sqrt(e);
    if (e >= ev->max_diff) {
      ev->max_diff = e;
      ev->max_disk = i;
    }
  }
}

/* Run the counterpart of seq (when it has one) under "counterpart" (null
 * without one). Returns a CLI exit code. */
static int run_counterpart(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                           const tdcr_sequence* seq, const char* robot_path, evaluation* ev) {
  tdcr_step* rev = calloc((size_t)seq->n_step, sizeof *rev);
  if (!rev) {
    fputs("lockplan evaluate: out of memory\n", stderr);
    return CLI_EXIT_IO;
  }
  int rc = CLI_EXIT_OK;
  if (tdcr_counterpart(r, seq->step, seq->n_step, rev, &ev->info) != TDCR_OK) {
    /* the loader accepted the steps, so this is a form the strategy does not
     * cover (e.g. more steps than locks): no counterpart, with the reason */
    char why[sizeof ev->info.reason];
    memcpy(why, ev->info.reason, sizeof why);
    snprintf(ev->info.reason, sizeof ev->info.reason, "no counterpart: %.200s", why);
    ev->info.found = 0;
  }
  if (!ev->info.found) {
    if (cli_stream_put(ev->s, "counterpart", json_null()) != 0) {
      fprintf(stderr, "lockplan evaluate: report not written: %s\n", strerror(errno));
      rc = CLI_EXIT_IO;
    }
    goto done;
  }
  tdcr_sequence cs = {.path = NULL, .robot_path = NULL, .n_step = seq->n_step, .step = rev};
  memcpy(cs.gravity, seq->gravity, sizeof cs.gravity);
  cli_run_info info = {NULL, robot_path, 1};
  json_t* header = cli_report_create(&info, r, &cs, &d->opts);
  if (header && json_object_set_new(header, "description",
                                    json_string("reversed-order counterpart (paper VI-B) of the "
                                                "sequence: locks from the other end, tensions in "
                                                "reversed order")) != 0) {
    json_decref(header);
    header = NULL;
  }
  tdcr_data_reset(r, d);
  ev->has_rev = 1;
  cli_run_opts ro = {"evaluate", NULL, "counterpart", 1, w, 0, NULL, ev->deadline, &ev->cut};
  rc = run_one(ev, &ev->rev, "counterpart", header, &ro, r, d, rev, seq->n_step);
  /* compare the shapes whenever both converged (a compliance failure does
   * not make a shape wrong) */
  if (rc != CLI_EXIT_IO && ev->rev.converged && ev->fwd_pos) compare(r, d, ev);
done:
  free(rev);
  return rc;
}

/* The summary, after the two runs: converged (every step of both),
 * counterpart_found (and why not), the largest disk difference, the CMIs
 * side by side and the two tips. */
static json_t* summary(const tdcr_robot* r, const tdcr_sequence* seq, const evaluation* ev) {
  json_t* o = json_object();
  if (!o) return NULL;
  json_t* fwd_last = final_step(&ev->fwd, seq->n_step);
  json_t* rev_last = ev->has_rev ? final_step(&ev->rev, seq->n_step) : NULL;
  int converged = ev->fwd.converged && (!ev->has_rev || ev->rev.converged);
  int bad = cli_put(o, "converged", json_boolean(converged));
  bad |= cli_put(o, "counterpart_found", json_boolean(ev->info.found));
  if (!ev->info.found) bad |= cli_put(o, "counterpart_reason", json_string(ev->info.reason));
  int compared = ev->max_disk >= 0;
  bad |= cli_put(o, "max_disk_difference_m", cli_num(compared ? ev->max_diff : (double)NAN));
  bad |= cli_put(o, "max_disk_difference_pct",
                 cli_num(compared ? 100.0 * ev->max_diff / r->length : (double)NAN));
  bad |= cli_put(o, "max_difference_disk", compared ? json_integer(ev->max_disk) : json_null());
  bad |= cli_put(o, "cmi", cmi_part(fwd_last, rev_last));
  json_t* tip = json_object();
  bad |= !tip;
  if (tip) {
    bad |= cli_put(tip, "sequence", tip_of(fwd_last));
    bad |= cli_put(tip, "counterpart", tip_of(rev_last));
  }
  bad |= cli_put(o, "tip", tip);
  return cli_done(o, bad);
}

static json_t* tool_part(void) {
  json_t* tool = json_object();
  int bad = !tool;
  if (tool) {
    bad |= cli_put(tool, "name", json_string("lockplan"));
    bad |= cli_put(tool, "version", json_string(LOCKPLAN_VERSION));
    bad |= cli_put(tool, "command", json_string("evaluate"));
  }
  return cli_done(tool, bad);
}

/* ---------------------------------------------------------------- main */

/* Both runs and the summary into ev->s, on the caller's data and work at
 * the straight start (warm: the service's) or, when d is NULL, on new ones.
 * Returns a CLI exit code. */
static int evaluate(const char* sequence, const tdcr_robot* r, const tdcr_sequence* seq,
                    const char* robot_path, evaluation* ev, tdcr_data* d_warm,
                    tdcr_compliance_work* w_warm) {
  int rc = CLI_EXIT_IO, own = d_warm == NULL;
  tdcr_data* d = own ? tdcr_data_create(r) : d_warm;
  tdcr_compliance_work* w = own ? tdcr_compliance_work_create(r) : w_warm;
  if (!d || !w) {
    fputs("lockplan evaluate: out of memory\n", stderr);
    goto done;
  }
  if (cli_stream_put(ev->s, "tool", tool_part()) != 0) {
    fprintf(stderr, "lockplan evaluate: report not written: %s\n", strerror(errno));
    goto done;
  }
  cli_run_info info = {sequence, robot_path, 1};
  cli_run_opts ro = {"evaluate", sequence, NULL, 1, w, 0, NULL, ev->deadline, &ev->cut};
  int rc_fwd = run_one(ev, &ev->fwd, "sequence", cli_report_create(&info, r, seq, &d->opts), &ro, r,
                       d, seq->step, seq->n_step);
  if (rc_fwd == CLI_EXIT_IO) goto done;
  if (ev->cut) { /* at the deadline: the report stops unfinished */
    rc = rc_fwd;
    goto done;
  }
  if (ev->fwd.converged) {
    size_t n = 3 * (size_t)(r->n_disk + 1);
    ev->fwd_pos = malloc(n * sizeof(double));
    if (!ev->fwd_pos) {
      fputs("lockplan evaluate: out of memory\n", stderr);
      goto done;
    }
    memcpy(ev->fwd_pos, d->pos, n * sizeof(double));
  }
  int rc_rev = run_counterpart(r, d, w, seq, robot_path, ev);
  if (rc_rev == CLI_EXIT_IO) goto done;
  if (ev->cut) {
    rc = rc_rev;
    goto done;
  }
  if (cli_stream_put_all(ev->s, summary(r, seq, ev)) != 0) {
    fprintf(stderr, "lockplan evaluate: report not written: %s\n", strerror(errno));
    goto done;
  }
  rc = rc_fwd != CLI_EXIT_OK ? rc_fwd : rc_rev;
done:
  if (own) {
    tdcr_compliance_work_destroy(w);
    tdcr_data_destroy(d);
  }
  return rc;
}

int cli_evaluate_stream(cli_stream* s, const char* sequence, const char* robot, const tdcr_robot* r,
                        const tdcr_sequence* seq, tdcr_data* d, tdcr_compliance_work* w,
                        double deadline, int* cut) {
  evaluation ev;
  memset(&ev, 0, sizeof ev);
  ev.max_diff = (double)NAN;
  ev.max_disk = -1;
  ev.s = s;
  ev.deadline = deadline;
  int rc = evaluate(sequence, r, seq, robot, &ev, d, w);
  *cut = ev.cut;
  cli_report_release(&ev.fwd);
  cli_report_release(&ev.rev);
  free(ev.fwd_pos);
  return rc;
}

int cli_evaluate_main(int argc, char** argv) {
  evaluate_args a;
  int p = parse_args(argc, argv, &a);
  if (p == 1) {
    cli_help(stdout, &cli_evaluate_command);
    return CLI_EXIT_OK;
  }
  if (p != 0) {
    cli_usage(stderr, &cli_evaluate_command);
    return CLI_EXIT_INPUT;
  }
  if (cli_output_check("evaluate", "-o", a.output) != CLI_EXIT_OK) return CLI_EXIT_IO;
  tdcr_robot* r = NULL;
  tdcr_sequence* seq = NULL;
  char* robot_path = NULL;
  cli_output out;
  memset(&out, 0, sizeof out);
  evaluation ev;
  memset(&ev, 0, sizeof ev);
  ev.max_diff = (double)NAN;
  ev.max_disk = -1;
  int rc = cli_load_inputs("evaluate", a.sequence, a.robot, &r, &seq, &robot_path);
  if (rc != CLI_EXIT_OK) goto done;
  if ((rc = cli_stream_begin("evaluate", a.output, a.format, &out, &ev.s)) != CLI_EXIT_OK)
    goto done;
  rc = evaluate(a.sequence, r, seq, robot_path, &ev, NULL, NULL);
  /* a failed step still gets its report; only a failed write changes the code */
  if (cli_stream_end("evaluate", a.output, &out, ev.s, rc != CLI_EXIT_IO) != CLI_EXIT_OK)
    rc = CLI_EXIT_IO;
done:
  cli_report_release(&ev.fwd);
  cli_report_release(&ev.rev);
  free(ev.fwd_pos);
  tdcr_sequence_destroy(seq);
  tdcr_robot_destroy(r);
  free(robot_path);
  return rc;
}
