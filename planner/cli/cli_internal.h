/* cli_internal.h: declarations shared by the files of the command-line
 * program `lockplan` (planner/cli/). Nothing outside planner/cli/ includes it.
 *
 * The program is the only part of the project that prints, parses argv or
 * calls exit(). Each subcommand is a function `int cli_<name>_main(argc, argv)`
 * (argv[0] is the subcommand's name) returning one of the exit codes below.
 * Small reports are built as one jansson tree (output.c) and rendered at the
 * end; the reports of solve and evaluate are streamed step by step
 * (report_stream.c). Either way they go into a temporary file that replaces
 * the destination only when complete (atomic_write.c).
 */
#ifndef LOCKPLAN_CLI_INTERNAL_H
#define LOCKPLAN_CLI_INTERNAL_H

#include <stddef.h>
#include <stdio.h>

#include <jansson.h>

#include "tdcr_math.h"
#include "tdcr_model.h"
#include "tdcr_cosserat.h"
#include "tdcr_stiffness.h"
#include "tdcr_draw.h"
#include "tdcr_version.h"
#include "tdcr_clock.h"

/* the version of project(VERSION) in CMakeLists.txt, through tdcr_version.h */
#define LOCKPLAN_VERSION TDCR_VERSION_STRING

/* ------------------------------------------------------------ exit codes */

enum {
  CLI_EXIT_OK = 0,       /* every step converged */
  CLI_EXIT_NOCONV = 1,   /* a step did not converge (its report is still written) */
  CLI_EXIT_INPUT = 2,    /* bad argv or bad input file */
  CLI_EXIT_IO = 3,       /* output could not be written (or no memory) */
  CLI_EXIT_UNREACHED = 4 /* plan: goal not reached (the closest plan is still written) */
};

/* ------------------------------------------------------------ subcommands */

/* One option of a subcommand: the single source of its parsing
 * (cli_args.c), its --help and usage lines (cli_help.c), the man page and
 * the bash completion (cli_man.c). A table ends with an entry whose name is
 * NULL. */
typedef struct cli_option {
  const char* name;     /* "--output" */
  char letter;          /* 'o': also -o VALUE and -oVALUE; 0: none */
  const char* arg;      /* the value's placeholder ("FILE"); NULL: a flag (no value) */
  const char* help;     /* --help text, filled to 79 columns ('~' is a space that does not
                           break); "@key@" is the command's help_value(key) */
  const char* complete; /* bash completion of the value: NULL none (a number), "file" any
                           file, "file EXT..." files with those extensions, "words W..." */
  const char* alias_of; /* non-NULL: another name of that option (arg, complete unused) */
  int required;         /* shown without brackets in the usage line */
} cli_option;

/* --max-steps N: a table entry of every subcommand that reads a sequence
 * (the limit is checked in cli_load_inputs; cli_args.c sets it). */
/* clang-format off */
#define CLI_OPTION_MAX_STEPS \
  {"--max-steps", 0, "N", "refuse a sequence of more than N steps (default:~@max_steps@)", \
   NULL, NULL, 0}
/* The limits of what an input file holds (limits.c, docs/limits.md), each
 * checked while the file is read; cli_args.c sets them. */
#define CLI_OPTION_MAX_OBSTACLES \
  {"--max-obstacles", 0, "N", "refuse a scene of more than N obstacles (default:~@max_obstacles@)", \
   NULL, NULL, 0}
#define CLI_OPTION_MAX_WAYPOINTS \
  {"--max-waypoints", 0, "N", \
   "refuse a tension path of more than N waypoints (default:~@max_waypoints@)", NULL, NULL, 0}
#define CLI_OPTION_MAX_READINGS \
  {"--max-readings", 0, "N", \
   "refuse a measurements file of more than N readings (default:~@max_readings@)", NULL, NULL, 0}
#define CLI_OPTION_MAX_INPUT_MB \
  {"--max-input-mb", 0, "MB", \
   "refuse an input file larger than MB, or whose YAML tree is (default:~@max_input_mb@, more " \
   "when a list limit is raised)", NULL, NULL, 0}
/* clang-format on */

/* An exit code and what it means for a subcommand. Lists end with text NULL. */
typedef struct cli_exit {
  int code;
  const char* text;
} cli_exit;

/* A subcommand: its documentation (--help, man page, completion) and how it
 * runs and reads its options. */
typedef struct cli_command {
  const char* name;        /* "solve" */
  const char* summary;     /* one line for `lockplan --help` and the man page */
  const char* input;       /* the positional argument, e.g. "SEQUENCE.yaml" */
  const char* description; /* prose between usage and options; lines that start with two
                              spaces are examples (kept as they are in the man page) */
  const cli_option* options;
  int help_column;   /* column where an option's text starts in --help */
  const char* notes; /* prose after the options, or NULL */
  const cli_exit* exits;
  /* the text of "@key@" in help texts (NULL: not a key of this command);
     nullable. buf has room for n characters. */
  const char* (*help_value)(const char* key, char* buf, size_t n);
  int (*run)(int argc, char** argv); /* argv[0] is the subcommand's name */
  /* set an option with its value (never NULL); returns 0, or -1 after printing why */
  int (*set_option)(void* args, const char* name, const char* value);
  /* set a flag of the table; returns 1 (nullable when the table has no flag) */
  int (*flag)(void* args, const char* name);
} cli_command;

/* Every subcommand, in the order of `lockplan --help` (main.c). */
extern const cli_command cli_solve_command;     /* solve.c */
extern const cli_command cli_evaluate_command;  /* cmd_evaluate.c */
extern const cli_command cli_sweep_command;     /* cmd_sweep.c */
extern const cli_command cli_plan_command;      /* cmd_plan.c */
extern const cli_command cli_path_command;      /* cmd_path.c */
extern const cli_command cli_draw_command;      /* cmd_draw.c */
extern const cli_command cli_calibrate_command; /* cmd_calibrate.c */
extern const cli_command cli_study_command;     /* cmd_study.c */
extern const cli_command cli_serve_command;     /* planner/serve/cmd_serve.c */

int cli_solve_main(int argc, char** argv);
int cli_evaluate_main(int argc, char** argv);
int cli_sweep_main(int argc, char** argv);
int cli_plan(int argc, char** argv);
int cli_path_main(int argc, char** argv);
int cli_draw_main(int argc, char** argv);
int cli_calibrate_main(int argc, char** argv);
int cli_study_main(int argc, char** argv);
int cli_serve_main(int argc, char** argv);

/* ------------------------------------------------------------ help (cli_help.c) */

/* The exit codes of the program (`lockplan --help`, the man page). */
extern const cli_exit cli_exit_codes[];
extern const char cli_exit_note[]; /* what a signal leaves behind */

/* `lockplan CMD --help`, to f. */
void cli_help(FILE* f, const cli_command* c);

/* The usage line(s) and "Run 'lockplan CMD --help' for details.", to f
 * (after bad arguments, on stderr). */
void cli_usage(FILE* f, const cli_command* c);

/* text with every "@key@" replaced by c's help_value (or the common keys:
 * max_steps), into buf. Returns buf. */
char* cli_help_expand(const cli_command* c, const char* text, char* buf, size_t n);

/* The option an alias names (o itself when it is no alias). */
const cli_option* cli_option_canonical(const cli_option* table, const cli_option* o);

/* ------------------------------------------------------------ generated files (cli_man.c) */

/* The man page lockplan(1) in roff: every command's section from its table,
 * exit codes, environment, files (under datadir, the installed share
 * directory; NULL: "share"). Returns 0, or -1 if a write failed. */
int cli_write_man(FILE* f, const cli_command* const* cmds, int n, const char* datadir);

/* The bash completion script of every command's options and values.
 * Returns 0, or -1 if a write failed. */
int cli_write_completion(FILE* f, const cli_command* const* cmds, int n);

/* ------------------------------------------------------------ report tree (output.c) */

typedef enum cli_format {
  CLI_FORMAT_AUTO = -1, /* not given: from the output's extension (format_infer.c) */
  CLI_FORMAT_YAML = 0,
  CLI_FORMAT_JSON,
  CLI_FORMAT_CSV
} cli_format;

/* given, or when CLI_FORMAT_AUTO the format of output's extension (.json,
 * .csv; else YAML). Nullable: output. */
cli_format cli_format_resolve(cli_format given, const char* output);

/* Parse "yaml", "json" or "csv". Returns 0, or -1 on another name. */
int cli_format_parse(const char* name, cli_format* fmt);

/* What the run was asked to do, for the report's header. */
typedef struct cli_run_info {
  const char* sequence_path; /* as given on the command line */
  const char* robot_path;    /* robot actually used */
  int repeat;                /* solves per step (median time reported) */
} cli_run_info;

/* Measurements of one step, made by the caller around tdcr_solve_step. */
typedef struct cli_step_result {
  tdcr_status status; /* of the last repetition */
  double time_s;      /* median wall time of one solve, s */
  int repeat_done;    /* repetitions actually run */
  int cosserat;       /* 1: the Cosserat model solved it (the report says so) */
} cli_step_result;

/* The header of a run's report: tool, sequence, robot, units, solver (the
 * steps and `converged` follow, cli_report_begin).
 * Returns a new reference, or NULL on no memory. */
json_t* cli_report_create(const cli_run_info* info, const tdcr_robot* r, const tdcr_sequence* seq,
                          const tdcr_solve_opts* opts);

/* One step's object, built from d right after tdcr_solve_step on step s
 * (index is 0-based). A converged step carries `disks` and `portions`; a
 * failed one carries `message` and no shape. d is not const because the
 * backbone lengths are recomputed in its scratch space.
 * Returns a new reference, or NULL on no memory. */
json_t* cli_step_create(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s, int index,
                        const cli_step_result* res);

/* The shortest "%.Ng" form of x that strtod reads back as x (numfmt.c). */
void cli_shortest(char* buf, size_t sz, double x);

/* x as a JSON real: the shortest form, always with a '.' or an exponent,
 * the exponent without '+' or leading zeros (json_write.c). */
void cli_json_real(char* buf, size_t sz, double x);

/* v as JSON text, laid out as json_dumpf(JSON_INDENT(2)) does, each real
 * in its shortest form (json_write.c). Returns 0, or -1 if a write failed. */
int cli_json_write(FILE* f, const json_t* v);
/* The same with every line after the first indent more spaces in. */
int cli_json_write_indent(FILE* f, const json_t* v, int indent);

/* Render the report to f in the given format. Returns 0, or -1 if a write
 * failed (check errno). */
int cli_render(FILE* f, const json_t* report, cli_format fmt);

/* The steps CSV of a solve report (steps_csv.c): its header, then one row
 * per step object of the report, the unit in every column's name. */
void cli_steps_csv_header(FILE* f, int n_tendon);
void cli_steps_csv_row(FILE* f, const json_t* step, int n_tendon);

/* The pieces of the renderings that a streamed report uses (output.c):
 * v as JSON, its later lines indented by indent more columns; a YAML
 * "key: value" at column indent; a YAML "- item" at column indent; a YAML
 * key, quoted when it must be; the CSV header and the rows of one step.
 * Each returns 0, or -1 when a write failed (check errno). */
int cli_json_value(FILE* f, const json_t* v, int indent);
int cli_yaml_entry(FILE* f, const char* key, const json_t* val, int indent);
int cli_yaml_item(FILE* f, const json_t* item, int indent);
int cli_yaml_key(FILE* f, const char* key);
void cli_csv_header(FILE* f);
void cli_csv_step(FILE* f, const json_t* step);

/* ------------------------------------------------------------ streamed reports (report_stream.c)
 */

/* A report written while it is produced: one top-level mapping whose
 * entries, nested mappings and lists are written in order, each value as
 * soon as it is given. CSV keeps only the items of the top-level `steps`
 * list (cli_csv_step). Values are stolen. Every call returns 0, or -1 once
 * a write or an allocation has failed (later calls then fail too). */
typedef struct cli_stream cli_stream;

/* A stream on f (a cli_output's file) in fmt. NULL on no memory. */
cli_stream* cli_stream_create(FILE* f, cli_format fmt);
int cli_stream_put(cli_stream* s, const char* key, json_t* v);
/* every entry of the mapping o, in order */
int cli_stream_put_all(cli_stream* s, json_t* o);
int cli_stream_open_map(cli_stream* s, const char* key);
int cli_stream_open_list(cli_stream* s, const char* key);
/* an item of the open list */
int cli_stream_item(cli_stream* s, json_t* v);
/* close the innermost open container */
int cli_stream_close(cli_stream* s);
/* close everything; the text is complete (the caller commits its output) */
int cli_stream_finish(cli_stream* s);
/* Nullable: s. */
void cli_stream_destroy(cli_stream* s);

/* A run's report in a stream: its header, `steps` (one item per solved
 * step), then `converged` (every step converged). */
typedef struct cli_report {
  cli_stream* s;
  int converged;   /* every step so far */
  int n_step;      /* steps written */
  int keep_last;   /* set before begin: keep a reference to the last step */
  json_t* last;    /* the last step written when keep_last, else NULL */
  FILE* steps_csv; /* set before begin, nullable: each step's row also goes here */
  int n_tendon;    /* with steps_csv: its tension columns */
} cli_report;

/* Write header's entries (stolen) and open `steps`. keep_last is kept. */
int cli_report_begin(cli_report* rep, cli_stream* s, json_t* header);
/* One step's object (stolen). */
int cli_report_step(cli_report* rep, json_t* step);
/* Close `steps` and write `converged`. */
int cli_report_end(cli_report* rep);
/* Drop the reference to the last step. */
void cli_report_release(cli_report* rep);

struct cli_output;
/* Open path (NULL or "-": stdout) as a cli_output and a stream on it.
 * Returns CLI_EXIT_OK, or CLI_EXIT_IO (message printed with cmd; nothing
 * on disk). */
int cli_stream_begin(const char* cmd, const char* path, cli_format fmt, struct cli_output* out,
                     cli_stream** s);
/* ok: finish the stream and commit the output (the file appears whole);
 * !ok: abort it (nothing is left; the caller has said why). Destroys s.
 * Returns CLI_EXIT_OK or CLI_EXIT_IO (message printed). */
int cli_stream_end(const char* cmd, const char* path, struct cli_output* out, cli_stream* s,
                   int ok);

/* ------------------------------------------------------------ running a sequence (solve.c) */

/* Load the robot and the sequence, validated against each other: the robot
 * is robot_path, or the sequence's robot: when robot_path is NULL. cmd
 * names the subcommand in messages. Returns CLI_EXIT_OK, CLI_EXIT_INPUT
 * (bad file; "FILE:LINE:COL: message" printed) or CLI_EXIT_IO (no memory).
 * On success the caller owns *robot, *seq and *used_robot_path (an owned
 * copy of the robot file used). */
int cli_load_inputs(const char* cmd, const char* sequence_path, const char* robot_path,
                    tdcr_robot** robot, tdcr_sequence** seq, char** used_robot_path);

/* How cli_run_steps runs and labels a sequence. */
typedef struct cli_run_opts {
  const char* cmd;   /* subcommand, for messages */
  const char* path;  /* sequence file, for messages; NULL: use label */
  const char* label; /* what the steps are when path is NULL ("counterpart") */
  int repeat;        /* solves per step from the same state (median time) */
  /* Non-NULL: steps[i].compliance for every converged step, computed with
   * this work (made from the same robot; tdcr_compliance_work). */
  struct tdcr_compliance_work* work;
  int strict; /* --strict: a step outside the model (validity_out.c) is an error, exit 2 */
  /* Non-NULL: the steps are solved by the Cosserat model with this data (made
   * from the same robot); its results are copied into d for the report. */
  tdcr_cosserat_data* cosserat;
  /* > 0: no step is started past this time (tdcr_clock_s); the run stops
   * there with *cut set to 1 (lockplan serve's --timeout) */
  double deadline;
  int* cut;
} cli_run_opts;

/* "FILE:LINE:COL: " (or "lockplan CMD: LABEL: ") before a message about step s
 * (validity_out.c). */
void cli_step_where(const cli_run_opts* o, const tdcr_step* s);

/* ------------------------------------------------------------ validity (validity_out.c) */

/* The warnings of v as a JSON list of strings, and its figures as an object
 * (bending_strain {central, passive, max, limit, material}, lowest_disk,
 * lowest_z, disks_below_base, overlapping_pairs, valid). NULL: no memory. */
json_t* cli_validity_warnings(const tdcr_robot* r, const tdcr_validity* v);
json_t* cli_validity_json(const tdcr_robot* r, const tdcr_validity* v);

/* The hint for tensions implausibly large for r (over 10 tdcr_tau_quarter:
 * grams written as newtons?) into buf, or "". */
void cli_validity_hint(const tdcr_robot* r, const tdcr_step* s, char* buf, size_t sz);

/* steps[k].validity and steps[k].warnings of the converged equilibrium in d
 * into step, v filled, nothing printed (the service's answers). Returns the
 * number of warnings, or -1 on no memory. */
int cli_step_add_validity(const tdcr_robot* r, const tdcr_data* d, json_t* step, tdcr_validity* v);

/* Check the converged step k in d: steps[k].validity and steps[k].warnings
 * into step, each warning (and the hint) on stderr. Returns the number of
 * warnings, or -1 on no memory. */
int cli_step_validity(const cli_run_opts* o, const tdcr_robot* r, const tdcr_data* d,
                      const tdcr_step* s, int k, json_t* step);

/* Solve steps[0..n_step-1] in order on d (from d's current state) and
 * write each step's object into report as soon as it is solved. The first
 * step that fails is reported without a shape and ends the run. Returns
 * CLI_EXIT_OK, CLI_EXIT_NOCONV (a step did not converge or, with a work,
 * its compliance could not be computed; message printed) or CLI_EXIT_IO
 * (no memory, or the report could not be written; message printed). */
int cli_run_steps(const cli_run_opts* o, const tdcr_robot* r, tdcr_data* d, const tdcr_step* steps,
                  int n_step, cli_report* report);

/* Same, replaying paths[k] before step k (paths nullable; n_point 0: none
 * for that step): a step with a path gets steps[k].path, and a waypoint that
 * does not converge fails its step. */
int cli_run_path_steps(const cli_run_opts* o, const tdcr_robot* r, tdcr_data* d,
                       const tdcr_step* steps, const tdcr_path* paths, int n_step,
                       cli_report* report);

/* ------------------------------------------------------------ tension paths (path_out.c) */

/* Solve the waypoints of p in order from d at s's lock set, loads and
 * gravity. *out gets the report's `path` list (tensions with pretension, N;
 * converged; tip, m), up to the first waypoint that fails; the caller owns
 * it (NULL on no memory). Returns TDCR_OK, the failed solve's status
 * (d->errmsg names the waypoint) or TDCR_ENOMEM. */
tdcr_status cli_path_replay(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s,
                            const tdcr_path* p, json_t** out);

/* The `path:` list of a sequence file: [{tension: [N x n_tendon] (applied),
 * tip: [m x 3]}]. Returns a new reference, or NULL on no memory. */
json_t* cli_path_list(const tdcr_path* p, int n_tendon);

/* Render a report tree (output.c) into path (NULL or "-": stdout)
 * atomically. Returns CLI_EXIT_OK or CLI_EXIT_IO (message printed, with cmd;
 * the destination is left as it was). */
int cli_write_report(const char* cmd, const char* path, const json_t* report, cli_format fmt);

/* ------------------------------------------------------------ compliance (compliance_out.c) */

/* The `compliance` object of a report: units, matrix (6x6 rows, SI), cmi6,
 * cmi3 (these three names are a contract), cmi6_mm, cmi3_mm, the log10 of
 * the four, principal compliances and directions, time_s.
 * Returns a new reference, or NULL on no memory. */
json_t* cli_compliance_part(const double C[36], const tdcr_cmi* m, double time_s, double length);

/* Numerical rank of C (6x6) and of its force->displacement block, in units
 * scaled by the robot's length (compliance_out.c); -1 when not computable. */
void cli_compliance_rank(const double C[36], double length, int* rank6, int* rank3);

/* Compute the compliance and CMI at d's converged equilibrium with w and
 * set step.compliance (on failure: {status, message} and no matrix; the
 * message is also in d->errmsg). *st gets the status of the computation.
 * Returns 0, or -1 on no memory. */
int cli_step_add_compliance(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                            json_t* step, tdcr_status* st);

/* The same for the Cosserat model's equilibrium in cd
 * (tdcr_cosserat_compliance, its floor, and the CMI of stiffness/). */
int cli_step_add_cosserat_compliance(const tdcr_robot* r, tdcr_cosserat_data* cd, json_t* step,
                                     tdcr_status* st);

/* ------------------------------------------------------------ atomic output (atomic_write.c) */

/* An output destination: stdout, or a temporary file next to `path` that
 * replaces `path` only when complete: an unnamed one (O_TMPFILE) where the
 * file system supports it, else FILE.XXXXXX, removed on SIGINT/SIGTERM. */
typedef struct cli_output {
  FILE* f;     /* where to write */
  char* path;  /* final path, or NULL for stdout (owned) */
  char* tmp;   /* named temporary path while open, or NULL (owned) */
  int special; /* 1: f is an existing non-regular file (device, FIFO) written in place */
  int unnamed; /* 1: f is an O_TMPFILE file, linked under a name only when complete */
  int slot;    /* 1 + the signals.c registry slot of tmp, 0: none (zero-filled is safe) */
} cli_output;

/* Check, before any work, that path (an output option's value; NULL or "-":
 * stdout) can be written: not a directory, in a directory that exists and
 * is writable, or an existing device or FIFO that is. Returns CLI_EXIT_OK,
 * or CLI_EXIT_IO with "lockplan CMD: OPTION PATH: why" printed. */
int cli_output_check(const char* cmd, const char* option, const char* path);

/* Open path for writing (NULL or "-" means stdout; an existing device or
 * FIFO is written in place). On failure returns -1 with a message in err and
 * leaves nothing on disk. */
int cli_output_open(cli_output* out, const char* path, char* err, size_t err_sz);

/* Flush, fsync and close the temporary file, then rename it over the final
 * path (stdout: flush and check for errors). On failure returns -1 with a
 * message in err and removes the temporary file. The output is closed either
 * way. */
int cli_output_commit(cli_output* out, char* err, size_t err_sz);

/* Close and remove the temporary file without touching the final path.
 * Safe on an output that was never opened (zero-filled) or already closed. */
void cli_output_abort(cli_output* out);

/* Bound of a converged step's constraint_residual (m) in the report: above
 * it the step has constraint_within_tolerance: false (docs/file-formats.md, "Plausible
 * values and limits"). */
#define CLI_CONSTRAINT_TOL_M 1e-5

/* A note on stderr when path's sequence has obstacles or a workspace and
 * steps without a path: (solve does not check the scene; scene_note.c). */
void cli_note_unchecked_scene(const char* path, const tdcr_sequence* seq);

/* ------------------------------------------------------------ limits (limits.c) */

/* Steps a sequence may have unless --max-steps raises it. */
#define CLI_DEFAULT_MAX_STEPS TDCR_DEFAULT_MAX_STEPS

/* --max-obstacles, --max-waypoints, --max-readings, --max-input-mb VALUE
 * (cli_args.c, every subcommand whose table has them). Returns 0, -1 after
 * a message, or 1 when name is none of them. */
int cli_limit_option(const char* cmd, const char* name, const char* value);

/* Reading an input file must end within seconds from now (a time limit
 * that covers loading); option names it in messages ("--time-limit"). */
void cli_limit_set_deadline(double seconds, const char* option);

/* The limits of every input file the program reads: --max-steps and the
 * options above over tdcr_input_limits_default. */
void cli_input_limits(tdcr_input_limits* lim);

/* --max-steps VALUE (every subcommand). Returns 0, or -1 after a message. */
int cli_limit_set_steps(const char* cmd, const char* value);

/* CLI_EXIT_OK, or CLI_EXIT_INPUT with "FILE:LINE:COL: steps[N]: ... steps
 * exceed the limit" (and the estimated report size and memory) printed.
 * Nullable: path. */
int cli_limit_check_steps(const char* path, const tdcr_sequence* seq, const tdcr_robot* r);

/* Runs a sweep may make, and its work (tdcr_sweep_size.work, disk^2-steps:
 * about 25 min of solving), unless --max-runs / --max-work raise them. */
#define CLI_DEFAULT_MAX_RUNS 100000
#define CLI_DEFAULT_MAX_WORK 1e9

/* --max-runs VALUE, --max-work VALUE (sweep). Return 0, or -1 after a message. */
int cli_limit_set_runs(const char* cmd, const char* value);
int cli_limit_set_work(const char* cmd, const char* value);

/* CLI_EXIT_OK, or CLI_EXIT_INPUT with "FILE:LINE:COL: grid: N runs ...
 * exceed the limit ..." (runs, work, estimated time and memory, and the
 * option that raises it) printed, before anything runs. robot: the base
 * robot (NULL: the sweep's). */
int cli_limit_check_sweep(const char* path, const tdcr_sweep* s, const tdcr_robot* robot);

/* Plans a study may run (tdcr_study_estimate: after --limit) unless
 * --max-plans raises it: about 86 CPU-hours on paper-a. */
#define CLI_DEFAULT_MAX_PLANS 1e6
int cli_limit_set_plans(const char* cmd, const char* value);
struct tdcr_study;
/* CLI_EXIT_OK, or CLI_EXIT_INPUT with "FILE:LINE:COL: KEY: ... plans ...
 * exceed the limit" (designs, targets, objectives, the estimated CPU time
 * and memory, and the options) printed, before any plan. */
int cli_limit_check_study(const char* path, const struct tdcr_study* s);

/* A plan's budget of model solves (search.max_solves) and the lock-sequence
 * structures its search may score (tdcr_plan_estimate), unless
 * --max-solves / --max-structures raise them. */
#define CLI_DEFAULT_MAX_SOLVES 1000000
#define CLI_DEFAULT_MAX_STRUCTURES 100000

/* --max-solves VALUE, --max-structures VALUE (plan). 0, or -1 after a message. */
int cli_limit_set_solves(const char* cmd, const char* value);
int cli_limit_set_structures(const char* cmd, const char* value);

struct tdcr_goal;
struct tdcr_plan;
/* The same two checks with their message written to f (stderr above;
 * lockplan serve answers with it). */
int cli_limit_check_steps_to(FILE* f, const char* path, const tdcr_sequence* seq,
                             const tdcr_robot* r);
int cli_limit_check_plan_to(FILE* f, const char* path, const tdcr_robot* r,
                            const struct tdcr_goal* g);

/* CLI_EXIT_OK, or CLI_EXIT_INPUT with "FILE:LINE:COL: KEY: ... exceed the
 * limit ..." (with the estimated memory and what allows it) printed, before
 * the search. g checked against r. */
int cli_limit_check_plan(const char* path, const tdcr_robot* r, const struct tdcr_goal* g);

/* ------------------------------------------------------------ signals (signals.c) */

/* Handle SIGINT, SIGTERM and SIGHUP (unless ignored by the parent): remove
 * every registered temporary file and exit with 128 + the signal number. */
void cli_signals_install(void);

/* Register a temporary file's name (the string must outlive the
 * registration). Returns a slot for cli_signals_untrack, or -1 when the
 * registry is full. */
int cli_signals_track(const char* name);

/* Forget a slot (-1: no-op). */
void cli_signals_untrack(int slot);

/* ---------------------------------------------------------------- argv */

/* Scan argv with c's option table (cli_args.c): "--opt VALUE",
 * "--opt=VALUE", "-oVALUE", flags, "-h"/"--help", "--" (ends the options),
 * --max-steps when the table has it, and exactly one positional argument.
 * Returns 0 to run, 1 for --help, -1 on bad arguments (message printed).
 * *positional gets the positional argument. */
int cli_parse_args(const cli_command* c, int argc, char** argv, void* args,
                   const char** positional);

/* ---------------------------------------------------------------- messages (messages.c) */

/* "lockplan CMD: unknown option 'TYPED'", with "; did you mean '--NAME'?"
 * when an option of c's table (or --help) is near it (tdcr_nearest_word). */
void cli_unknown_option(const cli_command* c, const char* typed);

/* The command line with argv[cmd_at] moved first ("  lockplan solve
 * --format json x"), each word quoted for a shell where needed. */
void cli_print_moved_command(FILE* f, int argc, char** argv, int cmd_at);

/* A loader's message err about the input path of cmd (or "PATH: cannot
 * load"), then, when it is about a top-level key and the file's top-level
 * keys make it another command's input (a goal given to solve), one line
 * naming its kind and the command to run. */
void cli_load_error(const char* cmd, const char* path, const char* err);

/* rc, or CLI_EXIT_IO with a message when what was written to stdout could
 * not be (checked with fflush and ferror at the end of main). */
int cli_stdout_finish(int rc);

/* ---------------------------------------------------------------- JSON builders */

/* json_util.c: builders return a new reference or NULL; cli_put steals v
 * and returns 1 on failure; cli_done returns o, or frees it and returns
 * NULL when bad. Non-finite numbers become null. */
int cli_put(json_t* o, const char* key, json_t* v);
json_t* cli_num(double x);
json_t* cli_str(const char* s);
json_t* cli_vec(const double* x, int n);
json_t* cli_mat(const double* m, int rows, int cols); /* row-major, list of rows */
json_t* cli_done(json_t* o, int bad);
/* A CMI value: null when it is below the numerical floor (tdcr_cmi). */
json_t* cli_cmi_num(double x, int below_floor);
/* The floor keys of a CMI into o: cmi6_below_floor, cmi6_floor, cmi3_...
 * (nothing when m has no floor). Returns 1 on failure. */
int cli_put_cmi_floor(json_t* o, const tdcr_cmi* m);

/* robot_ref.c: the robot file as seen from the output's directory, so the
 * written file replays from where it is (as given for stdout or a device).
 * Owned by the caller; NULL on no memory. */
char* cli_robot_ref(const char* robot, const char* output);

/* ---------------------------------------------------------------- pictures (draw_out.c) */

/* Write drawings[0..n-1] to path atomically, the format from its extension
 * (.png, .svg, .html). Returns CLI_EXIT_OK, CLI_EXIT_INPUT (bad name or
 * options; message printed, with cmd) or CLI_EXIT_IO (not written). */
int cli_draw_write(const char* cmd, const char* path, const tdcr_drawing* const* drs, int n,
                   const tdcr_draw_opts* o);

/* What a plan's caption says (strings nullable; numbers NaN when unknown). */
typedef struct cli_plan_summary {
  const char* structure; /* "{0} -> {0,8}" */
  const char* origin;    /* "search" or "counterpart" */
  int reached;
  double worst_disk;     /* m */
  double worst_disk_pct; /* % of the robot's length */
  double cmi3, cmi6;     /* m^3/N^3, rad^3/N^6 */
  const char* objective;
  const char* measure;
} cli_plan_summary;

/* A goal's model: cosserat (plan_model.c): the best plan re-solved with the
 * Cosserat model, and the search model's (PCC) verdict it replaced. */
typedef struct cli_plan_model_step {
  tdcr_status status;
  int converged, iterations;
  double residual; /* N*m */
  double tip[3];   /* m, base frame */
} cli_plan_model_step;

typedef struct cli_plan_model {
  int form;                    /* tdcr_model_form of the goal; PCC: nothing was re-solved */
  int n_step;                  /* steps re-solved */
  cli_plan_model_step step[8]; /* TDCR_PLAN_MAX_STEPS (asserted in plan_model.c) */
  char message[600];           /* why a re-solve failed, or "" */
  /* the PCC model's verdict on the same plan (the search's) */
  int pcc_reached, pcc_converged;
  double pcc_worst, pcc_disk_error, pcc_tip[3];
  tdcr_cmi pcc_cmi;
} cli_plan_model;

/* Refuse model: cosserat where the plan needs tension paths (obstacles, a
 * holding moment): -1 with the message in err, else 0. */
int cli_plan_model_check(const tdcr_robot* r, const struct tdcr_goal* g, char* err, size_t err_sz);

/* With g's model: cosserat, re-solve p's best alternative with the Cosserat
 * model and replace its shape errors, tip, CMI, measure and reach (and
 * p->reached) by the Cosserat model's, the PCC ones kept in m. Without it,
 * m->form is PCC and p is unchanged. Returns TDCR_OK (a failed re-solve is
 * an alternative that did not converge, with m->message), TDCR_EINVAL
 * (cli_plan_model_check's refusal, in m->message) or TDCR_ENOMEM. */
tdcr_status cli_plan_model_apply(const tdcr_robot* r, const struct tdcr_goal* g,
                                 struct tdcr_plan* p, cli_plan_model* m);

/* The document `lockplan plan` writes (cmd_plan.c): a sequence (name,
 * description, robot: the given text, gravity, steps with their paths) and
 * its plan: block; goal names the goal. m (nullable, or form PCC): the
 * plan was re-solved with the Cosserat model (cli_plan_model_apply); the
 * document then has model: cosserat, so that lockplan solve replays it with
 * that model, and plan.model_form, plan.steps and plan.pcc. Returns a new
 * reference, or NULL on no memory. */
json_t* cli_plan_document(const char* goal, const char* robot, const tdcr_robot* r,
                          const struct tdcr_goal* g, const struct tdcr_plan* p,
                          const cli_plan_model* m);

/* `lockplan evaluate`'s report of seq on r into s (cmd_evaluate.c): the
 * sequence's run, its counterpart's, the summary. sequence and robot label
 * the report. deadline > 0 (a tdcr_clock_s time): no step is started past
 * it; the report then stops there, unfinished, with *cut set to 1. d and
 * w (nullable, both or neither): data at the straight start and compliance
 * work of r to run on (the service's warm ones), else new ones are made.
 * Returns a CLI exit code (messages on stderr). */
int cli_evaluate_stream(cli_stream* s, const char* sequence, const char* robot, const tdcr_robot* r,
                        const tdcr_sequence* seq, tdcr_data* d, tdcr_compliance_work* w,
                        double deadline, int* cut);

struct tdcr_ydoc;
/* The document `lockplan path` writes (cmd_path.c): the input document doc
 * with robot: set to robot and each step's path: from paths (n_step of
 * them). Returns a new reference, or NULL on no memory. */
json_t* cli_path_document(const struct tdcr_ydoc* doc, const char* robot, const tdcr_robot* r,
                          const tdcr_path* paths);

/* The caption lines of a plan, with units, into buf. */
void cli_plan_caption(char* buf, size_t n, const cli_plan_summary* s);

/* The tension resolution of drawn paths (N) and the faded shapes on each. */
#define CLI_DRAW_RES_TENSION 0.05
#define CLI_DRAW_FADED 3
#define CLI_DRAW_FADED_HTML 12

#endif /* LOCKPLAN_CLI_INTERNAL_H */
