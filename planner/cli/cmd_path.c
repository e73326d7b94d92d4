/* cmd_path.c: `lockplan path`: plan the tension path of every transition
 * of a sequence (planner/transition.c, OMPL) and write the sequence with
 * the paths in it.
 *
 * The output is the input document itself, key for key (name, description,
 * gravity, obstacles, workspace, a plan: block, steps with their loads),
 * read as a tree and written back in block style, with each step's path:
 * list (waypoint tensions in N and the tip at each) set or replaced, and
 * robot: rewritten relative to the output file, so `lockplan solve` replays
 * it from wherever it is written. Comments are not kept. The scene is the
 * file's obstacles: and workspace:.
 *
 * Order of work: arguments, robot, sequence and scene (a bad file is exit 2
 * with FILE:LINE:COL, nothing written), then the transitions in order, each
 * from the equilibrium the previous one reached (a one-line summary of each
 * on stderr unless --quiet), then the document, written atomically. A
 * transition with no valid path within the budget ends the run with exit
 * code 1 and writes nothing: OMPL's approximate solutions never count.
 */
#define _XOPEN_SOURCE 700 /* realpath */

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli_internal.h"

#include "tdcr_planner.h"
#include "tdcr_paths.h"
#include "tdcr_yaml.h"

typedef struct path_args {
  const char* sequence;
  const char* robot;  /* NULL: the sequence's robot: */
  const char* output; /* NULL: stdout */
  const char* draw;   /* --draw: picture of the paths, or NULL */
  int verbose, quiet;
  tdcr_path_opts o;
} path_args;

static const char description[] =
    "Plan a continuous tension path for every transition of a sequence: from the\n"
    "straight start to step 1, and from each step to the next, the lock set is the\n"
    "later step's and the tensions move through waypoints while the robot passes\n"
    "quasi-statically through every equilibrium. A path is valid when the model\n"
    "converges all along it, the robot body (disk radius) clears the obstacles,\n"
    "every locked portion's internal moment stays within the robot's\n"
    "locks.holding_moment and the tip stays in the workspace box. The straight\n"
    "interpolation is kept when it is valid; otherwise OMPL plans in the box of\n"
    "tensions, and the simplified path is replayed in its order from the previous\n"
    "equilibrium (friction makes each equilibrium depend on it) before it is\n"
    "accepted. The scene is the sequence file's obstacles: and workspace:\n"
    "(base frame, m):\n"
    "  obstacles: [{sphere: {center: [x, y, z], radius: r}},\n"
    "              {box: {center: [..], size: [sx, sy, sz]}},\n"
    "              {cylinder: {center: [..], radius: r, length: h, axis: [0, 0, 1]}}]\n"
    "  workspace: {min: [x, y, z], max: [x, y, z]}\n"
    "The sequence is written back with a path: list in every step (waypoint\n"
    "tension in N, tip position in m); `lockplan solve` replays it.";

static const cli_option options[] = {
    {"--robot", 0, "ROBOT.yaml", "robot file (default:~the sequence's robot:)", "file yaml yml",
     NULL, 0},
    {"--output", 'o', "FILE", "write the sequence to FILE atomically (default~or~-:~stdout)",
     "file", NULL, 0},
    {"--planner", 0, "NAME", "OMPL planner (default:~@planner@); one of: @planners@",
     "words @planners_words@", NULL, 0},
    {"--time-limit", 0, "S", "budget per transition, s (default:~@time@)", NULL, NULL, 0},
    {"--time", 0, NULL, NULL, NULL, "--time-limit", 0},
    {"--max-checks", 0, "N",
     "budget of OMPL validity checks per transition, with --time-limit whichever ends first "
     "(default:~0, none); a budget in checks gives the same result on any machine",
     NULL, NULL, 0},
    {"--simplify", 0, "N", "rounds of shortcutting each OMPL path; 0: none (default:~@simplify@)",
     NULL, NULL, 0},
    {"--seed", 0, "N",
     "OMPL's seed, 0..4294967295 (default:~@seed@); the same seed gives the same paths; 0 and "
     "4294967295 are one seed (OMPL's are 1..4294967295)",
     NULL, NULL, 0},
    {"--attempts", 0, "N",
     "OMPL runs per transition when a path fails its replay (default:~"
     "@attempts@)",
     NULL, NULL, 0},
    {"--tension-max", 0, "T[,T..]",
     "upper bound of the applied tensions, N, one for all tendons or one each (default:~1.5 x "
     "the largest tension of the transition, at least 1 N)",
     NULL, NULL, 0},
    {"--res-tension", 0, "N",
     "largest tension change between checked states, N (default:~"
     "@res_tension@)",
     NULL, NULL, 0},
    {"--res-tip", 0, "M",
     "largest tip displacement between checked states, m (default:~"
     "@res_tip@)",
     NULL, NULL, 0},
    {"--draw", 0, "FILE",
     "also draw the steps, the tip's trail along every path and a few shapes on it (iso view); "
     ".png, .svg or .html",
     "file png svg html", NULL, 0},
    {"--optimize", 0, NULL, "optimising planners use the whole budget", NULL, NULL, 0},
    {"--always-plan", 0, NULL, "run OMPL even where the straight interpolation is valid", NULL,
     NULL, 0},
    {"--verbose", 0, NULL, "OMPL's messages on stderr", NULL, NULL, 0},
    {"--quiet", 0, NULL, "no summary of each transition on stderr", NULL, NULL, 0},
    CLI_OPTION_MAX_STEPS,
    CLI_OPTION_MAX_OBSTACLES,
    CLI_OPTION_MAX_WAYPOINTS,
    CLI_OPTION_MAX_INPUT_MB,
    {NULL, 0, NULL, NULL, NULL, NULL, 0}};

static const cli_exit exits[] = {{0, "every transition has a path"},
                                 {1, "a transition has none within the budget (nothing written)"},
                                 {2, "bad arguments or input"},
                                 {3, "output could not be written"},
                                 {0, NULL}};

/* the path planner's defaults in the help texts */
static const char* help_value(const char* key, char* buf, size_t n) {
  tdcr_path_opts o;
  tdcr_path_opts_default(&o);
  if (strcmp(key, "planner") == 0) {
    snprintf(buf, n, "%s", o.planner);
  } else if (strcmp(key, "planners") == 0) {
    snprintf(buf, n, "%s", tdcr_path_planner_names());
  } else if (strcmp(key, "planners_words") == 0) {
    /* "A, B, C" as completion words "A B C" */
    snprintf(buf, n, "%s", tdcr_path_planner_names());
    char* w = buf;
    for (char* c = buf; *c; c++)
      if (*c != ',') *w++ = *c;
    *w = '\0';
  } else if (strcmp(key, "time") == 0) {
    snprintf(buf, n, "%g", o.time_s);
  } else if (strcmp(key, "simplify") == 0) {
    snprintf(buf, n, "%d", o.simplify_rounds);
  } else if (strcmp(key, "seed") == 0) {
    snprintf(buf, n, "%lu", o.seed);
  } else if (strcmp(key, "attempts") == 0) {
    snprintf(buf, n, "%d", o.max_attempts);
  } else if (strcmp(key, "res_tension") == 0) {
    snprintf(buf, n, "%g", o.res_tension);
  } else if (strcmp(key, "res_tip") == 0) {
    snprintf(buf, n, "%g", o.res_tip);
  } else {
    return NULL;
  }
  return buf;
}

/* ---------------------------------------------------------------- arguments */

static int parse_num(const char* s, double lo, double* out) {
  char* end;
  errno = 0;
  double v = strtod(s, &end);
  if (errno || end == s || *end || !isfinite(v) || v < lo) return -1;
  *out = v;
  return 0;
}

static int parse_long(const char* s, long lo, long hi, long* out) {
  char* end;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (errno || end == s || *end || v < lo || v > hi) return -1;
  *out = v;
  return 0;
}

/* T or T1,T2,...: one value for every tendon, or one each */
static int parse_tension_max(const char* s, double* out) {
  char buf[512];
  int n = 0;
  snprintf(buf, sizeof buf, "%s", s);
  for (char* tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    if (n >= TDCR_MAX_TENDONS || parse_num(tok, 0.0, &out[n]) != 0 || !(out[n] > 0)) return -1;
    n++;
  }
  if (n == 0) return -1;
  if (n == 1)
    for (int k = 1; k < TDCR_MAX_TENDONS; k++) out[k] = out[0];
  return 0;
}

static int set_option(path_args* a, const char* name, const char* value) {
  if (!value) {
    fprintf(stderr, "lockplan path: option '%s' needs a value\n", name);
    return -1;
  }
  long v;
  int bad = 0;
  if (strcmp(name, "--robot") == 0) {
    a->robot = value;
  } else if (strcmp(name, "-o") == 0 || strcmp(name, "--output") == 0) {
    a->output = value;
  } else if (strcmp(name, "--draw") == 0) {
    tdcr_draw_format fmt;
    a->draw = value;
    bad = tdcr_draw_format_from_path(value, &fmt) != 0;
  } else if (strcmp(name, "--planner") == 0) {
    a->o.planner = value;
    if (!tdcr_path_planner_known(value)) {
      fprintf(stderr, "lockplan path: unknown planner '%s' (known: %s)\n", value,
              tdcr_path_planner_names());
      return -1;
    }
  } else if (strcmp(name, "--time-limit") == 0 || strcmp(name, "--time") == 0) {
    bad = parse_num(value, 0.0, &a->o.time_s) || !(a->o.time_s > 0);
  } else if (strcmp(name, "--max-checks") == 0) {
    bad = parse_long(value, 0, 2000000000L, &v);
    if (!bad) a->o.max_checks = v;
  } else if (strcmp(name, "--simplify") == 0) {
    bad = parse_long(value, 0, 100, &v);
    if (!bad) a->o.simplify_rounds = (int)v;
  } else if (strcmp(name, "--seed") == 0) {
    /* the same range as plan's; OMPL takes 1..2^32-1 (it ignores 0), and
     * its seeds count modulo 2^32-1 (transition.c: seed + attempt), so 0
     * is the seed 2^32-1 */
    bad = parse_long(value, 0, 4294967295L, &v);
    if (!bad) a->o.seed = v == 0 ? 4294967295UL : (unsigned long)v;
  } else if (strcmp(name, "--attempts") == 0) {
    bad = parse_long(value, 1, 1000, &v);
    if (!bad) a->o.max_attempts = (int)v;
  } else if (strcmp(name, "--tension-max") == 0) {
    bad = parse_tension_max(value, a->o.tension_max);
  } else if (strcmp(name, "--res-tension") == 0) {
    bad = parse_num(value, 0.0, &a->o.res_tension) || !(a->o.res_tension > 0);
  } else if (strcmp(name, "--res-tip") == 0) {
    bad = parse_num(value, 0.0, &a->o.res_tip) || !(a->o.res_tip > 0);
  } else {
    fprintf(stderr, "lockplan path: unknown option '%s'\n", name);
    return -1;
  }
  if (bad) fprintf(stderr, "lockplan path: bad value '%s' for %s\n", value, name);
  return bad ? -1 : 0;
}

static int flag(path_args* a, const char* arg) {
  if (strcmp(arg, "--optimize") == 0) {
    a->o.optimize = 1;
  } else if (strcmp(arg, "--always-plan") == 0) {
    a->o.try_straight = 0;
  } else if (strcmp(arg, "--verbose") == 0) {
    a->verbose = 1;
  } else if (strcmp(arg, "--quiet") == 0) {
    a->quiet = 1;
  } else {
    return 0;
  }
  return 1;
}

static int set_option_cb(void* a, const char* name, const char* value) {
  return set_option(a, name, value);
}

static int flag_cb(void* a, const char* name) {
  return flag(a, name);
}

const cli_command cli_path_command = {
    .name = "path",
    .summary = "plan tension paths between the steps of a sequence (obstacles, lock limits)",
    .input = "SEQUENCE.yaml",
    .description = description,
    .options = options,
    .help_column = 24,
    .exits = exits,
    .help_value = help_value,
    .run = cli_path_main,
    .set_option = set_option_cb,
    .flag = flag_cb};

/* Returns 0 to run, 1 for --help, -1 on bad arguments (message printed). */
static int parse_args(int argc, char** argv, path_args* a) {
  memset(a, 0, sizeof *a);
  tdcr_path_opts_default(&a->o);
  const char* input = NULL;
  int rc = cli_parse_args(&cli_path_command, argc, argv, a, &input);
  a->sequence = input;
  if (rc != 0) return rc;
  return 0;
}

/* ---------------------------------------------------------------- the document */

/* A YAML node as JSON: plain scalars become null, booleans, integers or
 * reals when they read as such (YAML 1.2 core schema, as the loaders read
 * them), everything else a string. NULL on no memory. */
static json_t* node_json(const tdcr_ynode* n) {
  if (tdcr_ynode_kind(n) == TDCR_YSEQUENCE) {
    json_t* a = json_array();
    for (int i = 0; a && i < tdcr_ynode_size(n); i++)
      if (json_array_append_new(a, node_json(tdcr_ynode_item(n, i))) != 0) {
        json_decref(a);
        return NULL;
      }
    return a;
  }
  if (tdcr_ynode_kind(n) == TDCR_YMAPPING) {
    json_t* o = json_object();
    for (int i = 0; o && i < tdcr_ynode_size(n); i++)
      if (json_object_set_new(o, tdcr_ynode_text(tdcr_ynode_key(n, i)),
                              node_json(tdcr_ynode_item(n, i))) != 0) {
        json_decref(o);
        return NULL;
      }
    return o;
  }
  int b, k;
  double x;
  if (!tdcr_ynode_quoted(n)) {
    if (tdcr_ynode_is_null(n)) return json_null();
    if (tdcr_ynode_bool(n, &b, NULL, 0) == TDCR_OK) return json_boolean(b);
    if (tdcr_ynode_int(n, INT_MIN, INT_MAX, &k, NULL, 0) == TDCR_OK) return json_integer(k);
    if (tdcr_ynode_double(n, NULL, &x, NULL, 0) == TDCR_OK) return json_real(x);
  }
  return json_string(tdcr_ynode_text(n));
}

/* the input document with robot: rewritten and every step's path: set */
json_t* cli_path_document(const tdcr_ydoc* doc, const char* robot, const tdcr_robot* r,
                          const tdcr_path* paths) {
  json_t* o = node_json(tdcr_ydoc_root(doc));
  json_t* steps = o ? json_object_get(o, "steps") : NULL;
  int bad = !json_is_array(steps) || json_object_set_new(o, "robot", json_string(robot)) != 0;
  for (size_t k = 0; !bad && k < json_array_size(steps); k++) {
    json_t* st = json_array_get(steps, k);
    const tdcr_path* p = &paths[k];
    /* a displacement-driven step is written as the tension-driven step its
       path ends at (the same equilibrium, docs/displacement.md): a path runs
       between tension-driven steps */
    if (p->n_point > 0 &&
        (json_object_get(st, "displacement") || json_object_get(st, "displacement_mm"))) {
      json_object_del(st, "displacement");
      json_object_del(st, "displacement_mm");
      json_object_del(st, "friction_direction");
      bad = json_object_set_new(st, "tension",
                                cli_vec(p->tension + (size_t)(p->n_point - 1) * TDCR_MAX_TENDONS,
                                        r->n_tendon)) != 0;
    }
    bad = bad || json_object_set_new(st, "path", cli_path_list(p, r->n_tendon)) != 0;
  }
  if (bad) {
    json_decref(o);
    return NULL;
  }
  return o;
}

/* ---------------------------------------------------------------- planning */

static void on_log(int level, const char* msg, void* user) {
  static const char* const names[] = {"debug", "info", "warning", "error"};
  (void)user;
  fprintf(stderr, "lockplan path: OMPL %s: %s\n",
          names[level < 0   ? 0
                : level > 3 ? 3
                            : level],
          msg);
}

static void summary(const path_args* a, const tdcr_scene* sc, int k, const tdcr_path_result* res) {
  char why[256];
  if (a->quiet) return;
  if (res->straight && !res->planned) {
    fprintf(stderr, "steps[%d]: straight interpolation (%ld solves, %.3g s)\n", k,
            res->check.n_solve, res->time_s);
    return;
  }
  fprintf(stderr, "steps[%d]: straight interpolation %s; %s; %ld validity checks in %.3g s", k,
          res->straight ? "valid" : "invalid", res->message, res->n_check, res->time_s);
  if (res->plan_time_s > 0) fprintf(stderr, " (%.0f checks/s)", (double)res->n_check / res->time_s);
  fputc('\n', stderr);
  if (!res->straight)
    fprintf(stderr, "  straight: %s\n",
            tdcr_path_check_str(&res->straight_check, sc, why, sizeof why));
}

/* Every transition in order; paths (n_step, zeroed) get the paths.
 * Returns CLI_EXIT_OK, CLI_EXIT_NOCONV (no path: message printed),
 * CLI_EXIT_INPUT or CLI_EXIT_IO. */
static int plan_all(const path_args* a, const tdcr_robot* r, tdcr_data* d, const tdcr_sequence* seq,
                    const tdcr_scene* sc, tdcr_path* paths) {
  for (int k = 0; k < seq->n_step; k++) {
    tdcr_path_result res;
    tdcr_status st = tdcr_path_plan(r, d, sc, &seq->step[k], &a->o, &res);
    if (st == TDCR_OK) {
      summary(a, sc, k, &res);
      paths[k] = res.path;
      continue;
    }
    fprintf(stderr, "%s:%d: steps[%d]: no tension path into it: %s\n", a->sequence,
            seq->step[k].line, k, res.message);
    tdcr_path_result_release(&res);
    if (st == TDCR_ENOMEM) return CLI_EXIT_IO;
    return st == TDCR_EINVAL ? CLI_EXIT_INPUT : CLI_EXIT_NOCONV;
  }
  return CLI_EXIT_OK;
}

/* ---------------------------------------------------------------- picture */

/* the sequence replayed with its new paths, from the straight start */
static int draw_paths(const path_args* a, const tdcr_robot* r, const tdcr_sequence* seq,
                      const tdcr_scene* sc, const tdcr_path* paths, const tdcr_ydoc* doc) {
  tdcr_drawing* dr = tdcr_drawing_create(r);
  tdcr_data* d = tdcr_data_create(r);
  const tdcr_ynode* name = tdcr_ynode_get(tdcr_ydoc_root(doc), "name");
  int rc = CLI_EXIT_IO, failed;
  if (!dr || !d || tdcr_drawing_set_scene(dr, sc) ||
      tdcr_drawing_set_title(dr, name ? tdcr_ynode_text(name) : a->sequence)) {
    fputs("lockplan path: out of memory\n", stderr);
    goto done;
  }
  tdcr_status st = tdcr_draw_replay(dr, r, d, seq->step, paths, seq->n_step, CLI_DRAW_RES_TENSION,
                                    CLI_DRAW_FADED, &failed);
  if (st != TDCR_OK) {
    fprintf(stderr, "lockplan path: --draw: %s\n", st == TDCR_ENOMEM ? "out of memory" : d->errmsg);
    rc = st == TDCR_ENOMEM ? CLI_EXIT_IO : CLI_EXIT_NOCONV;
    goto done;
  }
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  const tdcr_drawing* drs[1] = {dr};
  rc = cli_draw_write("path", a->draw, drs, 1, &o);
done:
  tdcr_data_destroy(d);
  tdcr_drawing_destroy(dr);
  return rc;
}

/* ---------------------------------------------------------------- main */

int cli_path_main(int argc, char** argv) {
  path_args a;
  int p = parse_args(argc, argv, &a);
  if (p == 1) {
    cli_help(stdout, &cli_path_command);
    return CLI_EXIT_OK;
  }
  if (p != 0) {
    cli_usage(stderr, &cli_path_command);
    return CLI_EXIT_INPUT;
  }
  if (cli_output_check("path", "-o", a.output) != CLI_EXIT_OK ||
      cli_output_check("path", "--draw", a.draw) != CLI_EXIT_OK)
    return CLI_EXIT_IO;
  if (a.verbose) a.o.log = on_log;
  tdcr_robot* r = NULL;
  tdcr_sequence* seq = NULL;
  tdcr_ydoc* doc = NULL;
  tdcr_scene* sc = NULL;
  tdcr_data* d = NULL;
  tdcr_path* paths = NULL;
  json_t* out = NULL;
  char *robot_path = NULL, *robot = NULL, err[1024] = "";
  /* --time-limit (per transition) covers reading the sequence too */
  if (a.o.time_s > 0) cli_limit_set_deadline(a.o.time_s, "--time-limit");
  int rc = cli_load_inputs("path", a.sequence, a.robot, &r, &seq, &robot_path);
  if (rc != CLI_EXIT_OK) goto done;
  rc = CLI_EXIT_INPUT;
  tdcr_input_limits lim;
  tdcr_yopts yo;
  cli_input_limits(&lim);
  tdcr_yopts_from_limits(&lim, &yo);
  if (tdcr_ydoc_load_opts(a.sequence, &yo, &doc, err, sizeof err) ||
      tdcr_scene_parse(tdcr_ydoc_root(doc), &sc, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    goto done;
  }
  rc = CLI_EXIT_IO;
  d = tdcr_data_create(r);
  paths = calloc((size_t)seq->n_step, sizeof *paths);
  if (!d || !paths) {
    fputs("lockplan path: out of memory\n", stderr);
    goto done;
  }
  rc = plan_all(&a, r, d, seq, sc, paths);
  if (rc != CLI_EXIT_OK) goto done;
  rc = CLI_EXIT_IO;
  if (!(robot = cli_robot_ref(robot_path, a.output)) ||
      !(out = cli_path_document(doc, robot, r, paths))) {
    fputs("lockplan path: out of memory\n", stderr);
    goto done;
  }
  rc = cli_write_report("path", a.output, out, CLI_FORMAT_YAML);
  if (rc == CLI_EXIT_OK && a.draw) rc = draw_paths(&a, r, seq, sc, paths, doc);
done:
  for (int k = 0; paths && k < seq->n_step; k++) tdcr_path_release(&paths[k]);
  free(paths);
  json_decref(out);
  free(robot);
  tdcr_data_destroy(d);
  tdcr_scene_destroy(sc);
  tdcr_ydoc_destroy(doc);
  tdcr_sequence_destroy(seq);
  tdcr_robot_destroy(r);
  free(robot_path);
  return rc;
}
