/* cmd_plan.c: `lockplan plan`: find a lock-and-tension sequence that
 * reaches a goal (planner/tdcr_planner.h) and write it as a sequence file.
 *
 * The output is itself a sequence (name, description, robot, gravity,
 * steps: what `lockplan solve` reads) with one more top-level block, plan:,
 * that the sequence loader ignores: whether the goal was reached, the shape
 * error of every target term, the CMI (both kinds, with units), the
 * objective, model solves and time, and the ranked table of alternatives
 * (structure, tensions, shape error, CMI, the reversed-order pair). Each
 * step is a plain sequence step (lock, tension in N, loads) and carries the
 * tension path into it (path:, the sequence format's waypoints) when the
 * plan has one, so the path planner's output slots into the same file. The
 * robot path is written relative to the output file, so the plan replays
 * from wherever it is written.
 *
 * Order of work: arguments, goal and robot (a bad goal is exit 2 with
 * FILE:LINE:COL and nothing written), the plan (progress on stderr when it
 * is a terminal), then the document is rendered and written atomically.
 * Exit codes: 0 reached, 4 not reached (the closest plan is still written,
 * marked reached: false), 1 no candidate converged (nothing written),
 * 2 bad input, 3 output not written.
 */
#define _XOPEN_SOURCE 700 /* realpath */

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli_internal.h"
#include "tdcr_planner.h"
#include "tdcr_clock.h"

#define DEG (180.0 / 3.14159265358979323846)

typedef struct plan_args {
  const char* goal;
  const char* robot;  /* --robot, overrides the goal's robot:; NULL: the goal's */
  const char* output; /* NULL: stdout */
  cli_format format;
  long seed;           /* --seed, overrides the goal's search.seed; < 0: the goal's */
  double time_limit_s; /* --time-limit, overrides search.time_limit_s; <= 0: the goal's */
  const char* draw;    /* --draw: picture of the plan and its counterpart, or NULL */
} plan_args;

static const char description[] =
    "Search lock-and-tension sequences that reach the goal's target shape (disk\n"
    "positions, tip direction, portion bends, within its tolerance) with a minimum\n"
    "or maximum CMI, within its limits (mechanisms, steps, tension bounds); the\n"
    "reversed-order counterpart (paper VI-B) of every refined candidate is also\n"
    "evaluated. Every plan is verified by replaying it with the full model.\n"
    "The best plan is written as a sequence file that `lockplan solve` replays,\n"
    "with a plan: block (reached, shape errors, CMI, objective, solves, time and\n"
    "the ranked alternatives). Goal format: configs/goals/README.md.\n"
    "A CMI below the numerical floor of its computation is null with\n"
    "cmi6_below_floor / cmi3_below_floor true and cmi6_floor / cmi3_floor; range\n"
    "names the stiffest and the most compliant reached alternatives and their\n"
    "ratio (objective range asks for both); whole_backbone_locked says that the\n"
    "last step locks disk 0 to the tip (limits.full_lock: false excludes it).";

static const cli_option options[] = {
    {"--robot", 0, "ROBOT.yaml", "robot file, overrides the goal's robot:", "file yaml yml", NULL,
     0},
    {"--output", 'o', "FILE", "write the plan to FILE atomically (default~or~-:~stdout)", "file",
     NULL, 0},
    {"--format", 0, "yaml|json",
     "output format (default:~json for -o FILE.json, else yaml; both are read by solve)",
     "words yaml json", NULL, 0},
    {"--seed", 0, "N", "random seed, 0..4294967295, overrides the goal's search.seed", NULL, NULL,
     0},
    {"--time-limit", 0, "S", "wall-clock cap in s, overrides search.time_limit_s", NULL, NULL, 0},
    {"--time", 0, NULL, NULL, NULL, "--time-limit", 0},
    {"--draw", 0, "FILE",
     "also draw the plan (front view) beside its reversed-order counterpart, with the caption "
     "(reached, errors, CMI); .png, .svg or .html (other views: lockplan draw PLAN.yaml)",
     "file png svg html", NULL, 0},
    {"--max-solves", 0, "N", "refuse a goal whose search.max_solves exceeds N (default:~1000000)",
     NULL, NULL, 0},
    {"--max-structures", 0, "N",
     "refuse a search that may score more than N lock-sequence structures (default:~100000)", NULL,
     NULL, 0},
    CLI_OPTION_MAX_OBSTACLES,
    CLI_OPTION_MAX_INPUT_MB,
    {NULL, 0, NULL, NULL, NULL, NULL, 0}};

static const char notes[] =
    "Progress goes to stderr when it is a terminal. With -o FILE one line on\n"
    "stderr says what was written (goal reached: STRUCTURE written to FILE, model\n"
    "solves, time), whether or not stderr is a terminal.";

static const cli_exit exits[] = {
    {0, "the goal was reached"},
    {4, "not reached (the closest plan is written, marked reached: false)"},
    {1, "no candidate converged (nothing written)"},
    {2, "bad arguments or input"},
    {3, "output could not be written"},
    {0, NULL}};

/* ---------------------------------------------------------------- arguments */

static int set_option(plan_args* a, const char* name, const char* value) {
  if (!value) {
    fprintf(stderr, "lockplan plan: option '%s' needs a value\n", name);
    return -1;
  }
  if (strcmp(name, "-o") == 0 || strcmp(name, "--output") == 0) {
    a->output = value;
    return 0;
  }
  if (strcmp(name, "--robot") == 0) {
    a->robot = value;
    return 0;
  }
  if (strcmp(name, "--draw") == 0) {
    tdcr_draw_format fmt;
    a->draw = value;
    if (tdcr_draw_format_from_path(value, &fmt) == 0) return 0;
    fprintf(stderr, "lockplan plan: --draw '%s': the name ends in .png, .svg or .html\n", value);
    return -1;
  }
  if (strcmp(name, "--format") == 0) {
    if (cli_format_parse(value, &a->format) == 0 && a->format != CLI_FORMAT_CSV) return 0;
    fprintf(stderr, "lockplan plan: bad value '%s' for --format (yaml or json)\n", value);
    return -1;
  }
  char* end = NULL;
  if (strcmp(name, "--seed") == 0) {
    long v = strtol(value, &end, 10);
    if (end != value && !*end && v >= 0 && v <= 4294967295L) {
      a->seed = v;
      return 0;
    }
    fprintf(stderr, "lockplan plan: bad value '%s' for --seed (0..4294967295)\n", value);
    return -1;
  }
  if (strcmp(name, "--max-solves") == 0) return cli_limit_set_solves("plan", value);
  if (strcmp(name, "--max-structures") == 0) return cli_limit_set_structures("plan", value);
  /* --time as in lockplan path */
  if (strcmp(name, "--time-limit") == 0 || strcmp(name, "--time") == 0) {
    double v = strtod(value, &end);
    if (end != value && !*end && isfinite(v) && v > 0.0) {
      a->time_limit_s = v;
      return 0;
    }
    fprintf(stderr, "lockplan plan: bad value '%s' for --time-limit (s, > 0)\n", value);
    return -1;
  }
  fprintf(stderr, "lockplan plan: unknown option '%s'\n", name);
  return -1;
}

static int set_option_cb(void* a, const char* name, const char* value) {
  return set_option(a, name, value);
}

const cli_command cli_plan_command = {.name = "plan",
                                      .summary = "find a lock sequence that reaches a goal",
                                      .input = "GOAL.yaml",
                                      .description = description,
                                      .options = options,
                                      .help_column = 22,
                                      .notes = notes,
                                      .exits = exits,
                                      .run = cli_plan,
                                      .set_option = set_option_cb};

/* Returns 0 to run, 1 for --help, -1 on bad arguments (message printed). */
static int parse_args(int argc, char** argv, plan_args* a) {
  memset(a, 0, sizeof *a);
  a->format = CLI_FORMAT_AUTO;
  a->seed = -1;
  const char* input = NULL;
  int rc = cli_parse_args(&cli_plan_command, argc, argv, a, &input);
  a->goal = input;
  if (rc != 0) return rc;
  a->format = cli_format_resolve(a->format, a->output);
  if (a->format == CLI_FORMAT_CSV) {
    fprintf(stderr, "lockplan plan: %s: no CSV plan (use .yaml or .json, or --format)\n",
            a->output);
    return -1;
  }
  return 0;
}

/* ---------------------------------------------------------------- inputs */

/* Goal, robot (--robot, else the goal's robot:), goal again with the robot
 * (so that robot-dependent errors carry FILE:LINE:COL). A goal's robot that
 * cannot be loaded is reported at its robot: key. Returns CLI_EXIT_OK or
 * CLI_EXIT_INPUT. */
static int load_inputs(const char* path, const char* robot_path, tdcr_goal** goal,
                       tdcr_robot** robot) {
  char err[1024] = "";
  *robot = NULL;
  if (robot_path && !(*robot = tdcr_robot_load(robot_path, err, sizeof err))) {
    fprintf(stderr, "%s\n", err[0] ? err : "lockplan plan: cannot load the robot");
    return CLI_EXIT_INPUT;
  }
  /* one parse: against --robot, or the loader loads the goal's own robot */
  err[0] = '\0';
  tdcr_input_limits lim;
  cli_input_limits(&lim);
  if (!(*goal = tdcr_goal_load_limited(path, *robot, &lim, err, sizeof err))) {
    cli_load_error("plan", path, err);
    tdcr_robot_destroy(*robot);
    *robot = NULL;
    return CLI_EXIT_INPUT;
  }
  if (!*robot && !(*robot = tdcr_goal_take_robot(*goal))) {
    fprintf(stderr, "%s:1:1: robot: missing: give one in the goal (robot:) or with --robot\n",
            path);
    tdcr_goal_destroy(*goal);
    *goal = NULL;
    return CLI_EXIT_INPUT;
  }
  return CLI_EXIT_OK;
}

/* ---------------------------------------------------------------- progress */

typedef struct progress_state {
  int on;
  double last;
  int shown;
} progress_state;

static int on_progress(void* user, const tdcr_plan_progress* p) {
  progress_state* s = user;
  double t = tdcr_clock_s();
  if (!s->on || t - s->last < 0.1) return 0;
  s->last = t;
  s->shown = 1;
  if (isfinite(p->best_worst)) {
    fprintf(stderr, "\rlockplan plan: %s %d/%d, %ld solves, %.1f s, best %.2f of tolerance%s   ",
            p->phase, p->done, p->total, p->n_solve, p->elapsed_s, p->best_worst,
            p->best_reached ? " (reached)" : "");
  } else {
    fprintf(stderr, "\rlockplan plan: %s %d/%d, %ld solves, %.1f s   ", p->phase, p->done, p->total,
            p->n_solve, p->elapsed_s);
  }
  fflush(stderr);
  return 0;
}

/* ---------------------------------------------------------------- document */

static json_t* ivec(const int* x, int n) {
  json_t* a = json_array();
  for (int i = 0; a && i < n; i++)
    if (json_array_append_new(a, json_integer(x[i])) != 0) {
      json_decref(a);
      return NULL;
    }
  return a;
}

/* append v (stolen) to a; 1 on failure */
static int append(json_t* a, json_t* v) {
  if (!v) return 1;
  return json_array_append_new(a, v) != 0;
}

/* A tension path into a step, as the sequence loader reads it. */
static json_t* path_part(const tdcr_robot* r, const tdcr_path* p) {
  json_t* a = json_array();
  int bad = !a;
  for (int i = 0; a && i < p->n_point; i++) {
    json_t* w = json_object();
    int b = !w;
    if (w) {
      b |= cli_put(w, "tension", cli_vec(p->tension + (size_t)i * TDCR_MAX_TENDONS, r->n_tendon));
      if (p->tip && isfinite(p->tip[3 * i])) b |= cli_put(w, "tip", cli_vec(p->tip + 3 * i, 3));
    }
    bad |= append(a, cli_done(w, b));
  }
  return cli_done(a, bad);
}

/* One replayable step: lock, tension (N, applied), loads, and the tension
 * path into it when there is one. */
static json_t* step_part(const tdcr_robot* r, const tdcr_step* s, const tdcr_path* path) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "lock", ivec(s->lock, s->n_lock));
  bad |= cli_put(o, "tension", cli_vec(s->tension, r->n_tendon));
  if (s->n_load > 0) {
    json_t* loads = json_array();
    bad |= !loads;
    for (int l = 0; loads && l < s->n_load; l++) {
      json_t* lo = json_object();
      int b = !lo;
      if (lo) {
        b |= cli_put(lo, "disk", json_integer(s->load[l].disk));
        b |= cli_put(lo, "force", cli_vec(s->load[l].force, 3));
        b |= cli_put(lo, "moment", cli_vec(s->load[l].moment, 3));
      }
      bad |= append(loads, cli_done(lo, b));
    }
    bad |= cli_put(o, "loads", loads);
  }
  if (path->n_point > 0) bad |= cli_put(o, "path", path_part(r, path));
  return cli_done(o, bad);
}

static json_t* term_part(const tdcr_goal* g, const tdcr_robot* r, const tdcr_term_error* t) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = 0;
  if (t->kind == TDCR_TERM_DISK) {
    const tdcr_target_disk* td = &g->disk[t->index];
    bad |= cli_put(o, "term", json_string("disk"));
    bad |= cli_put(o, "disk", json_integer(td->disk));
    bad |= cli_put(o, "target", cli_vec(td->position, 3));
    bad |= cli_put(o, "position", cli_vec(t->actual, 3));
    bad |= cli_put(o, "error", cli_num(t->error));
    bad |= cli_put(o, "error_pct_length", cli_num(100.0 * t->error / r->length));
    bad |= cli_put(o, "tolerance", cli_num(t->tolerance));
  } else if (t->kind == TDCR_TERM_TIP_DIRECTION) {
    bad |= cli_put(o, "term", json_string("tip_direction"));
    bad |= cli_put(o, "target", cli_vec(g->tip_direction, 3));
    bad |= cli_put(o, "direction", cli_vec(t->actual, 3));
    bad |= cli_put(o, "error_deg", cli_num(t->error * DEG));
    bad |= cli_put(o, "tolerance_deg", cli_num(t->tolerance * DEG));
  } else {
    const tdcr_target_portion* tp = &g->portion[t->index];
    bad |= cli_put(o, "term", json_string("portion"));
    bad |= cli_put(o, "from", json_integer(tp->from));
    bad |= cli_put(o, "to", json_integer(tp->to));
    bad |= cli_put(o, "target_bend_deg", cli_num(tp->bend * DEG));
    bad |= cli_put(o, "target_plane_deg", cli_num(tp->plane * DEG));
    bad |= cli_put(o, "bend_deg", cli_num(t->actual[0] * DEG));
    bad |= cli_put(o, "plane_deg", cli_num(t->actual[1] * DEG));
    bad |= cli_put(o, "error_deg", cli_num(t->error * DEG));
    bad |= cli_put(o, "tolerance_deg", cli_num(t->tolerance * DEG));
  }
  bad |= cli_put(o, "within", json_boolean(t->within));
  return cli_done(o, bad);
}

/* The CMI of an alternative, both kinds, with units (docs/conventions.md: every
 * printed CMI names its units). */
static json_t* cmi_part(const tdcr_cmi* c) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "cmi6", cli_cmi_num(c->cmi6_si, c->below_floor6));
  bad |= cli_put(o, "cmi6_unit", json_string("rad^3/N^6"));
  bad |= cli_put(o, "cmi6_mm", cli_cmi_num(c->cmi6_mm, c->below_floor6));
  bad |= cli_put(o, "cmi6_mm_unit", json_string("rad^3/N^6 (mm, N, N*mm, rad)"));
  bad |= cli_put(o, "cmi3", cli_cmi_num(c->cmi3_si, c->below_floor3));
  bad |= cli_put(o, "cmi3_unit", json_string("m^3/N^3"));
  bad |= cli_put(o, "cmi3_mm", cli_cmi_num(c->cmi3_mm, c->below_floor3));
  bad |= cli_put(o, "cmi3_mm_unit", json_string("mm^3/N^3"));
  bad |= cli_put(o, "log10_cmi6", cli_cmi_num(c->log10_cmi6_si, c->below_floor6));
  bad |= cli_put(o, "log10_cmi3", cli_cmi_num(c->log10_cmi3_si, c->below_floor3));
  bad |= cli_put_cmi_floor(o, c);
  return cli_done(o, bad);
}

static const char* measure_unit(tdcr_cmi_measure m) {
  return m == TDCR_MEASURE_CMI3 ? "m^3/N^3" : "rad^3/N^6";
}

static json_t* objective_part(const tdcr_goal* g, const tdcr_plan_alt* a) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "kind", json_string(tdcr_objective_name(g->objective)));
  bad |= cli_put(o, "measure", json_string(tdcr_measure_name(g->measure)));
  int below = g->measure == TDCR_MEASURE_CMI3 ? a->cmi.below_floor3 : a->cmi.below_floor6;
  bad |= cli_put(o, "value", cli_cmi_num(a->measure, below));
  bad |= cli_put(o, "below_floor", json_boolean(below));
  bad |= cli_put(o, "unit", json_string(measure_unit(g->measure)));
  bad |= cli_put(o, "cmi_min", g->cmi_min > 0.0 ? cli_num(g->cmi_min) : json_null());
  bad |= cli_put(o, "cmi_max", cli_num(g->cmi_max));
  bad |= cli_put(o, "within_bounds", json_boolean(a->cmi_ok));
  return cli_done(o, bad);
}

static json_t* shape_part(const tdcr_goal* g, const tdcr_robot* r, const tdcr_plan_alt* a) {
  json_t* o = json_object();
  json_t* terms = json_array();
  if (!o || !terms) {
    json_decref(o);
    json_decref(terms);
    return NULL;
  }
  int bad = cli_put(o, "within_tolerance", json_boolean(a->shape_ok));
  bad |= cli_put(o, "worst_ratio", cli_num(a->worst));
  bad |= cli_put(o, "worst_disk", cli_num(a->disk_error));
  bad |= cli_put(o, "worst_disk_pct_length", cli_num(100.0 * a->disk_error / r->length));
  for (int t = 0; t < a->n_term; t++) bad |= append(terms, term_part(g, r, &a->term[t]));
  bad |= cli_put(o, "terms", terms);
  return cli_done(o, bad);
}

/* The passes that found a's steps, in pass order: ["none", "min_cmi"] */
static json_t* found_for_part(const tdcr_plan_alt* a) {
  json_t* l = json_array();
  if (!l) return NULL;
  unsigned set = a->found_for_set ? a->found_for_set : 1u << a->found_for;
  int bad = 0;
  for (int k = TDCR_OBJECTIVE_NONE; k <= TDCR_OBJECTIVE_RANGE; k++)
    if (set & (1u << k)) bad |= append(l, json_string(tdcr_objective_name((tdcr_objective)k)));
  return cli_done(l, bad);
}

/* One row of the alternatives table (rank is 1-based). */
static json_t* alt_part(const tdcr_robot* r, const tdcr_plan* p, int i) {
  const tdcr_plan_alt* a = &p->alt[i];
  char buf[512];
  json_t* o = json_object();
  json_t* locks = json_array();
  json_t* tens = json_array();
  json_t* disps = json_array();
  if (!o || !locks || !tens || !disps) {
    json_decref(o);
    json_decref(locks);
    json_decref(tens);
    json_decref(disps);
    return NULL;
  }
  int bad = cli_put(o, "rank", json_integer(i + 1));
  bad |= cli_put(o, "structure", json_string(tdcr_plan_structure_str(a, buf, sizeof buf)));
  bad |= cli_put(o, "origin",
                 json_string(a->origin == TDCR_ORIGIN_COUNTERPART ? "counterpart" : "search"));
  bad |= cli_put(o, "pair_rank", a->pair >= 0 ? json_integer(a->pair + 1) : json_null());
  for (int k = 0; k < a->n_step; k++) {
    bad |= append(locks, ivec(a->step[k].lock, a->step[k].n_lock));
    bad |= append(tens, cli_vec(a->step[k].tension, r->n_tendon));
    bad |= append(disps, cli_vec(a->displacement[k], r->n_tendon));
  }
  bad |= cli_put(o, "locks", locks);
  bad |= cli_put(o, "tensions", tens);
  /* each step's tendon displacements (m, docs/displacement.md): the plan
     driven by motors instead of tensions */
  bad |= cli_put(o, "displacements", disps);
  bad |= cli_put(o, "status", json_string(tdcr_status_str(a->status)));
  bad |= cli_put(o, "reached", json_boolean(a->reached));
  bad |= cli_put(o, "shape_within_tolerance", json_boolean(a->shape_ok));
  bad |= cli_put(o, "worst_ratio", a->converged ? cli_num(a->worst) : json_null());
  bad |= cli_put(o, "worst_disk", a->converged ? cli_num(a->disk_error) : json_null());
  bad |= cli_put(o, "cmi6", cli_cmi_num(a->cmi.cmi6_si, a->cmi.below_floor6));
  bad |= cli_put(o, "cmi3", cli_cmi_num(a->cmi.cmi3_si, a->cmi.below_floor3));
  bad |= cli_put(o, "free_length", cli_num(a->free_len));
  bad |= cli_put(o, "whole_backbone_locked", json_boolean(a->whole_locked));
  bad |= cli_put(o, "found_for", found_for_part(a));
  bad |= cli_put(o, "optimizer", json_string(a->optimizer));
  if (a->violation_step >= 0) { /* only then: plans inside the model are written as before */
    json_t* out = json_object();
    if (out) {
      int b2 = cli_put(out, "step", json_integer(a->violation_step));
      b2 |= cli_put(out, "warnings", cli_validity_warnings(r, &a->validity));
      b2 |= cli_put(out, "validity", cli_validity_json(r, &a->validity));
      out = cli_done(out, b2);
    }
    bad |= cli_put(o, "outside_model", out);
  }
  return cli_done(o, bad);
}

static json_t* units_part(void) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "length", json_string("m"));
  bad |= cli_put(o, "force", json_string("N"));
  bad |= cli_put(o, "angle", json_string("deg where a key ends in _deg, else rad"));
  bad |= cli_put(o, "time", json_string("s"));
  bad |= cli_put(o, "cmi6", json_string("rad^3/N^6"));
  bad |= cli_put(o, "cmi3", json_string("m^3/N^3"));
  return cli_done(o, bad);
}

/* The stiffness range of the shape: the stiffest and the most compliant
 * reached alternatives (ranks, structures, measures) and their ratio. */
static json_t* range_part(const tdcr_goal* g, const tdcr_plan* p) {
  if (p->range_min < 0) return json_null();
  const tdcr_plan_alt *lo = &p->alt[p->range_min], *hi = &p->alt[p->range_max];
  int blo = g->measure == TDCR_MEASURE_CMI3 ? lo->cmi.below_floor3 : lo->cmi.below_floor6;
  int bhi = g->measure == TDCR_MEASURE_CMI3 ? hi->cmi.below_floor3 : hi->cmi.below_floor6;
  char b1[512], b2[512];
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "measure", json_string(tdcr_measure_name(g->measure)));
  bad |= cli_put(o, "unit", json_string(measure_unit(g->measure)));
  bad |= cli_put(o, "stiffest_rank", json_integer(p->range_min + 1));
  bad |= cli_put(o, "stiffest_structure", json_string(tdcr_plan_structure_str(lo, b1, sizeof b1)));
  bad |= cli_put(o, "stiffest_value", cli_cmi_num(lo->measure, blo));
  bad |= cli_put(o, "stiffest_below_floor", json_boolean(blo));
  bad |= cli_put(o, "compliant_rank", json_integer(p->range_max + 1));
  bad |= cli_put(o, "compliant_structure", json_string(tdcr_plan_structure_str(hi, b2, sizeof b2)));
  bad |= cli_put(o, "compliant_value", cli_cmi_num(hi->measure, bhi));
  bad |= cli_put(o, "ratio", cli_num(p->range_ratio));
  bad |= cli_put(o, "ratio_is_lower_bound", json_boolean(p->range_ratio_bound));
  return cli_done(o, bad);
}

/* plan.steps and plan.pcc of a plan re-solved with the Cosserat model */
static json_t* model_steps_part(const cli_plan_model* m) {
  json_t* l = json_array();
  if (!l) return NULL;
  int bad = 0;
  for (int k = 0; k < m->n_step; k++) {
    const cli_plan_model_step* s = &m->step[k];
    json_t* o = json_object();
    int b = !o;
    if (o) {
      b |= cli_put(o, "model_form", json_string("cosserat"));
      b |= cli_put(o, "status", json_string(tdcr_status_str(s->status)));
      b |= cli_put(o, "converged", json_boolean(s->converged));
      b |= cli_put(o, "iterations", json_integer(s->iterations));
      b |= cli_put(o, "residual", cli_num(s->residual));
      if (s->converged) b |= cli_put(o, "tip", cli_vec(s->tip, 3));
    }
    bad |= append(l, cli_done(o, b));
    if (s->status != TDCR_OK) break;
  }
  return cli_done(l, bad);
}

static json_t* model_pcc_part(const tdcr_robot* r, const cli_plan_model* m) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "model_form", json_string("pcc"));
  bad |= cli_put(o, "reached", json_boolean(m->pcc_reached));
  bad |= cli_put(o, "worst_ratio", m->pcc_converged ? cli_num(m->pcc_worst) : json_null());
  bad |= cli_put(o, "worst_disk", m->pcc_converged ? cli_num(m->pcc_disk_error) : json_null());
  bad |= cli_put(o, "worst_disk_pct_length",
                 m->pcc_converged ? cli_num(100.0 * m->pcc_disk_error / r->length) : json_null());
  bad |= cli_put(o, "cmi", cmi_part(&m->pcc_cmi));
  bad |= cli_put(o, "tip", cli_vec(m->pcc_tip, 3));
  return cli_done(o, bad);
}

static json_t* plan_block(const char* goal_path, const tdcr_robot* r, const tdcr_goal* g,
                          const tdcr_plan* p, const cli_plan_model* m) {
  const tdcr_plan_alt* a = &p->alt[0];
  char buf[512];
  json_t* o = json_object();
  json_t* table = json_array();
  json_t* search = json_object();
  if (!o || !table || !search) {
    json_decref(o);
    json_decref(table);
    json_decref(search);
    return NULL;
  }
  int bad = cli_put(o, "tool", json_string("lockplan " LOCKPLAN_VERSION));
  bad |= cli_put(o, "goal", cli_str(goal_path));
  bad |= cli_put(o, "reached", json_boolean(p->reached));
  if (m && m->form == TDCR_MODEL_FORM_COSSERAT) {
    /* only then: a plan without model: is written as before */
    bad |= cli_put(o, "model_form", json_string("cosserat"));
    bad |= cli_put(o, "steps", model_steps_part(m));
    if (m->message[0]) bad |= cli_put(o, "model_message", json_string(m->message));
    bad |= cli_put(o, "pcc", model_pcc_part(r, m));
  }
  bad |= cli_put(o, "structure", json_string(tdcr_plan_structure_str(a, buf, sizeof buf)));
  bad |= cli_put(o, "origin",
                 json_string(a->origin == TDCR_ORIGIN_COUNTERPART ? "counterpart" : "search"));
  bad |= cli_put(o, "pair_rank", a->pair >= 0 ? json_integer(a->pair + 1) : json_null());
  bad |= cli_put(o, "units", units_part());
  bad |= cli_put(o, "shape_error", shape_part(g, r, a));
  bad |= cli_put(o, "cmi", cmi_part(&a->cmi));
  bad |= cli_put(o, "objective", objective_part(g, a));
  bad |= cli_put(o, "whole_backbone_locked", json_boolean(a->whole_locked));
  if (a->whole_locked)
    bad |= cli_put(o, "note",
                   json_string("the whole backbone is locked (disk 0 to the tip): the paper's "
                               "compliance study disregards such shapes; limits: {full_lock: "
                               "false} excludes them"));
  bad |= cli_put(o, "range", range_part(g, p));
  bad |= cli_put(o, "tip", cli_vec(a->tip, 3));
  bad |= cli_put(o, "solves", json_integer(p->n_solve));
  bad |= cli_put(o, "time_s", cli_num(p->time_s));
  bad |= cli_put(o, "stopped_by", cli_str(p->stopped_by));
  bad |= cli_put(search, "seed", json_integer((json_int_t)g->seed));
  bad |= cli_put(search, "structures_scored", json_integer(p->n_structure));
  bad |= cli_put(search, "structures_refined", json_integer(p->n_refined));
  bad |= cli_put(search, "beam_width", json_integer(g->beam_width));
  bad |= cli_put(search, "exhaustive", json_boolean(g->exhaustive));
  if (g->exhaustive) bad |= cli_put(search, "multistart", json_integer(g->multistart));
  bad |= cli_put(search, "max_solves", json_integer(g->max_solves));
  bad |= cli_put(search, "time_limit_s", cli_num(g->time_limit_s));
  bad |= cli_put(o, "search", search);
  for (int i = 0; i < p->n_alt; i++) bad |= append(table, alt_part(r, p, i));
  bad |= cli_put(o, "alternatives", table);
  return cli_done(o, bad);
}

json_t* cli_plan_document(const char* goal, const char* robot, const tdcr_robot* r,
                          const tdcr_goal* g, const tdcr_plan* p, const cli_plan_model* m) {
  json_t* o = json_object();
  json_t* steps = json_array();
  char name[256];
  if (!o || !steps) {
    json_decref(o);
    json_decref(steps);
    return NULL;
  }
  snprintf(name, sizeof name, "plan for %s", g->name ? g->name : goal);
  int bad = cli_put(o, "name", json_string(name));
  bad |= cli_put(o, "description",
                 json_string(g->description ? g->description : "written by lockplan plan"));
  bad |= cli_put(o, "robot", cli_str(robot));
  bad |= cli_put(o, "gravity", cli_vec(g->gravity, 3));
  if (m && m->form == TDCR_MODEL_FORM_COSSERAT) /* lockplan solve replays it so */
    bad |= cli_put(o, "model", json_string("cosserat"));
  for (int k = 0; k < p->alt[0].n_step; k++)
    bad |= append(steps, step_part(r, &p->alt[0].step[k], &p->alt[0].path[k]));
  bad |= cli_put(o, "steps", steps);
  bad |= cli_put(o, "plan", plan_block(goal, r, g, p, m));
  return cli_done(o, bad);
}

static json_t* document(const plan_args* a, const tdcr_robot* r, const tdcr_goal* g,
                        const tdcr_plan* p, const cli_plan_model* m) {
  char* robot = cli_robot_ref(a->robot ? a->robot : g->robot_path, a->output);
  if (!robot) return NULL;
  json_t* o = cli_plan_document(a->goal, robot, r, g, p, m);
  free(robot);
  return o;
}

static int write_document(const plan_args* a, const json_t* doc) {
  char err[1024] = "";
  cli_output out;
  if (cli_output_open(&out, a->output, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan plan: %s\n", err);
    return CLI_EXIT_IO;
  }
  if (cli_render(out.f, doc, a->format) != 0) {
    fprintf(stderr, "lockplan plan: %s: write failed: %s\n", a->output ? a->output : "stdout",
            strerror(errno));
    cli_output_abort(&out);
    return CLI_EXIT_IO;
  }
  if (cli_output_commit(&out, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan plan: %s\n", err);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

/* ---------------------------------------------------------------- picture */

/* One alternative, replayed from the straight start, with its caption. */
static int draw_alt(const tdcr_robot* r, const tdcr_goal* g, const tdcr_plan_alt* a,
                    const char* title, tdcr_drawing* dr, tdcr_data* d) {
  char buf[512], cap[1024];
  tdcr_plan_structure_str(a, buf, sizeof buf);
  cli_plan_summary s = {buf,
                        a->origin == TDCR_ORIGIN_COUNTERPART ? "counterpart" : "search",
                        a->reached,
                        a->disk_error,
                        100.0 * a->disk_error / r->length,
                        a->cmi.cmi3_si,
                        a->cmi.cmi6_si,
                        tdcr_objective_name(g->objective),
                        tdcr_measure_name(g->measure)};
  cli_plan_caption(cap, sizeof cap, &s);
  if (tdcr_drawing_set_title(dr, title) || tdcr_drawing_set_caption(dr, cap) ||
      tdcr_drawing_set_scene(dr, g->scene))
    return CLI_EXIT_IO;
  int failed;
  tdcr_status st = tdcr_draw_replay(dr, r, d, a->step, a->path, a->n_step, CLI_DRAW_RES_TENSION,
                                    CLI_DRAW_FADED, &failed);
  if (st == TDCR_ENOMEM) return CLI_EXIT_IO;
  if (st != TDCR_OK) {
    fprintf(stderr, "lockplan plan: --draw: %s: %s\n", title, d->errmsg);
    return CLI_EXIT_NOCONV;
  }
  return CLI_EXIT_OK;
}

/* The alternative the counterpart panel shows (index into p->alt), its
 * title, and a note when it is not the plan's pair itself. The pair is the
 * plan's tensions reversed (paper VI-B), refined from there unless the
 * search had already reached its structure (plan.c): then it is only
 * evaluated and may miss the shape that a refined alternative of the same
 * structure reaches. The panel then shows the best-ranked alternative of
 * that structure that reaches the goal, and the note says how far the
 * reversed tensions alone miss (or, when none reaches it, says so). */
static int counterpart_shown(const tdcr_robot* r, const tdcr_plan* p, const char** title,
                             char* note, size_t n) {
  int pair = p->alt[0].pair;
  const tdcr_plan_alt* c = &p->alt[pair];
  char want[512], other[512];
  *title = "its reversed-order counterpart";
  note[0] = '\0';
  if (c->reached) return pair;
  tdcr_plan_structure_str(c, want, sizeof want);
  for (int i = 0; i < p->n_alt; i++) {
    tdcr_plan_structure_str(&p->alt[i], other, sizeof other);
    if (i == pair || !p->alt[i].reached || strcmp(want, other) != 0) continue;
    *title = "reversed-order counterpart, refined";
    snprintf(note, n,
             "the plan's tensions reversed (rank %d) miss the shape by %.1f mm; shown: "
             "%.200s refined, the best that reaches it (rank %d)",
             pair + 1, 1e3 * c->disk_error, want, i + 1);
    return i;
  }
  if (c->converged)
    snprintf(note, n,
             "the plan's tensions reversed miss the shape by %.1f mm (%.1f %% of length); no "
             "refined %.200s reaches it",
             1e3 * c->disk_error, 100.0 * c->disk_error / r->length, want);
  return pair;
}

/* the plan and, when it has one, its reversed-order counterpart side by side */
static int draw_plan(const plan_args* a, const tdcr_robot* r, const tdcr_goal* g,
                     const tdcr_plan* p) {
  tdcr_drawing* dr[2] = {NULL, NULL};
  tdcr_data* d = tdcr_data_create(r);
  int pair = p->alt[0].pair, n = pair >= 0 ? 2 : 1, rc = CLI_EXIT_IO;
  char note[640] = "";
  const char* cp_title = NULL;
  int shown = pair >= 0 ? counterpart_shown(r, p, &cp_title, note, sizeof note) : -1;
  for (int i = 0; i < n; i++)
    if (!(dr[i] = tdcr_drawing_create(r))) goto done;
  if (!d) goto done;
  for (int i = 0; i < n && (i == 0 || rc == CLI_EXIT_OK); i++) {
    const tdcr_plan_alt* alt = &p->alt[i == 0 ? 0 : shown];
    const char* title = i == 0 ? "plan" : cp_title;
    tdcr_data_reset(r, d);
    rc = draw_alt(r, g, alt, title, dr[i], d);
    if (rc == CLI_EXIT_OK && i == 1 && note[0] && tdcr_drawing_add_note(dr[i], note) != TDCR_OK)
      rc = CLI_EXIT_IO;
  }
  if (rc == CLI_EXIT_OK) {
    tdcr_draw_opts o;
    tdcr_draw_opts_default(&o);
    o.view = TDCR_VIEW_FRONT;
    const tdcr_drawing* drs[2] = {dr[0], dr[1]};
    rc = cli_draw_write("plan", a->draw, drs, n, &o);
  }
done:
  if (rc == CLI_EXIT_IO && !d) fputs("lockplan plan: out of memory\n", stderr);
  tdcr_drawing_destroy(dr[0]);
  tdcr_drawing_destroy(dr[1]);
  tdcr_data_destroy(d);
  return rc;
}

/* "; disk J lies beyond the robot's reach" for a target disk further from
 * the base than its inextensible backbone is long (j l / n): no plan can
 * reach it, whatever the search. */
static void print_beyond_reach(const tdcr_robot* r, const tdcr_goal* g) {
  for (int i = 0; i < g->n_disk; i++) {
    const double* p = g->disk[i].position;
    double dist = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    double reach = r->length * g->disk[i].disk / r->n_disk;
    if (dist > reach + g->tolerance)
      fprintf(stderr,
              "; the target of disk %d lies beyond the robot's reach (%.4g m from the base, its "
              "backbone is %.4g m long)",
              g->disk[i].disk, dist, reach);
  }
}

/* ---------------------------------------------------------------- main */

int cli_plan(int argc, char** argv) {
  plan_args a;
  int pa = parse_args(argc, argv, &a);
  if (pa == 1) {
    cli_help(stdout, &cli_plan_command);
    return CLI_EXIT_OK;
  }
  if (pa != 0) {
    cli_usage(stderr, &cli_plan_command);
    return CLI_EXIT_INPUT;
  }
  if (cli_output_check("plan", "-o", a.output) != CLI_EXIT_OK ||
      cli_output_check("plan", "--draw", a.draw) != CLI_EXIT_OK)
    return CLI_EXIT_IO;
  tdcr_goal* g = NULL;
  tdcr_robot* r = NULL;
  tdcr_plan* p = NULL;
  json_t* doc = NULL;
  /* --time-limit covers reading the goal and its robot too */
  if (a.time_limit_s > 0.0) cli_limit_set_deadline(a.time_limit_s, "--time-limit");
  int rc = load_inputs(a.goal, a.robot, &g, &r);
  if (rc != CLI_EXIT_OK) return rc;
  if ((rc = cli_limit_check_plan(a.goal, r, g)) != CLI_EXIT_OK) goto done;
  char err[1024] = "";
  if (cli_plan_model_check(r, g, err, sizeof err) != 0) {
    fprintf(stderr, "%s: %s\n", a.goal, err);
    rc = CLI_EXIT_INPUT;
    goto done;
  }
  if (a.seed >= 0) g->seed = (unsigned long)a.seed;
  if (a.time_limit_s > 0.0) g->time_limit_s = a.time_limit_s;
  progress_state ps = {isatty(STDERR_FILENO), 0.0, 0};
  tdcr_plan_opts o;
  tdcr_plan_opts_default(&o);
  o.progress = on_progress;
  o.user = &ps;
  tdcr_status st = tdcr_plan_run(r, g, &o, &p, err, sizeof err);
  if (ps.shown) fprintf(stderr, "\r%78s\r", "");
  if (st == TDCR_ENOMEM) {
    fputs("lockplan plan: out of memory\n", stderr);
    rc = CLI_EXIT_IO;
    goto done;
  }
  if (st != TDCR_OK) {
    fprintf(stderr, "%s: %s\n", a.goal, err[0] ? err : tdcr_status_str(st));
    rc = st == TDCR_EINVAL ? CLI_EXIT_INPUT : CLI_EXIT_NOCONV;
    goto done;
  }
  cli_plan_model m;
  if (cli_plan_model_apply(r, g, p, &m) != TDCR_OK || !(doc = document(&a, r, g, p, &m))) {
    fputs("lockplan plan: out of memory\n", stderr);
    rc = CLI_EXIT_IO;
    goto done;
  }
  rc = write_document(&a, doc);
  if (rc == CLI_EXIT_OK && p->reached && a.output && strcmp(a.output, "-") != 0) {
    /* one line, so a script or a log sees what was written */
    char buf[512];
    tdcr_plan_structure_str(&p->alt[0], buf, sizeof buf);
    fprintf(stderr, "%s: goal reached: %s written to %s (%ld model solves, %.2f s)\n", a.goal, buf,
            a.output, p->n_solve, p->time_s);
  }
  if (rc == CLI_EXIT_OK && a.draw) rc = draw_plan(&a, r, g, p);
  if (rc == CLI_EXIT_OK && !p->reached) {
    char buf[512];
    const tdcr_plan_alt* b = &p->alt[0];
    tdcr_plan_structure_str(b, buf, sizeof buf);
    if (b->shape_ok) {
      fprintf(stderr, "%s: goal not reached: the closest plan %s has its CMI outside the bounds",
              a.goal, buf);
    } else {
      fprintf(stderr,
              "%s: goal not reached: the closest plan %s is %.2f times the tolerance (worst "
              "disk %.2f mm)",
              a.goal, buf, b->worst, 1e3 * b->disk_error);
      print_beyond_reach(r, g);
    }
    fprintf(stderr, "%s%s\n", p->stopped ? "; search stopped by " : "",
            p->stopped ? p->stopped_by : "");
    rc = CLI_EXIT_UNREACHED;
  }
done:
  json_decref(doc);
  tdcr_plan_destroy(p);
  tdcr_goal_destroy(g);
  tdcr_robot_destroy(r);
  return rc;
}
