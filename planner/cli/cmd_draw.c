/* cmd_draw.c: `lockplan draw`: a picture of a sequence, a plan (the output
 * of `lockplan plan`, whose plan: block becomes the caption) or a sequence
 * with tension paths (the output of `lockplan path`, or any sequence with
 * path: lists), as PNG, SVG or an interactive HTML page (planner/draw/).
 *
 * Order of work: arguments (-o is required, its extension is the format),
 * the robot, the sequence, its scene and caption (a bad file is exit 2 with
 * FILE:LINE:COL, nothing written), then every step is solved from the
 * straight start with its path replayed first (tdcr_draw_replay), then the
 * picture is written atomically. A step that does not converge is named in
 * the picture's legend and on stderr, is not drawn, and ends the replay:
 * the steps before it are drawn and the exit code is 1 (as `lockplan
 * solve` still writes the steps before a failed one).
 *
 * A measurements file (`lockplan calibrate`'s input, recognised by its
 * readings: key) is drawn with tdcr_draw_measurements: one "step" per
 * reading, solved as calibrate evaluates it, with the measured points
 * against the model's disks; --robot replaces the file's robot: (e.g. by a
 * robot that `lockplan calibrate -o` wrote). Readings are independent, so
 * one that does not converge is named in the legend and on stderr and the
 * others are still drawn (exit 1); --step K of such a reading writes
 * nothing.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_internal.h"

typedef struct draw_args {
  const char* input;
  const char* robot;  /* NULL: the file's robot: */
  const char* output; /* required */
  tdcr_draw_opts o;
} draw_args;

static const char description[] =
    "Draw the robot in the equilibria of a sequence, a plan (the output of\n"
    "`lockplan plan`: its plan: block is the caption) or a sequence with tension\n"
    "paths (the output of `lockplan path`): every step is solved from the straight\n"
    "start, each path replayed before its step. A measurements file (the input of\n"
    "`lockplan calibrate`) is drawn one reading per step: the model's shape after\n"
    "the reading's sequence, the measured points as diamonds with a thin line to\n"
    "their model disk, the error per disk in the legend and the RMS and largest\n"
    "error in the caption. In true proportions, with a scale bar in mm and the\n"
    "base-frame axes: the backbone as the model's arcs (locked portions in red),\n"
    "every disk as the ellipse of its circle, engaged mechanisms (filled\n"
    "squares), tendons and their tensions, gravity, external forces\n"
    "(arrows) and moments (double arrows along the axis, an arc for the sense),\n"
    "obstacles and the workspace box, the tip's trail along each path with its\n"
    "waypoints and a few shapes on it faded. Earlier steps are drawn lighter.\n"
    "OUT.html is one self-contained page (no network): the same scene in 3D, drag\n"
    "to rotate, wheel to zoom, a slider and play button through the steps and path\n"
    "points; OUT.html#step=K opens at step K, #step=K&point=P at waypoint P of\n"
    "the path into step K.";

static const cli_option options[] = {
    {"--output", 'o', "OUT.png|OUT.svg|OUT.html",
     "the picture, written atomically; .png, .svg or .html", "file png svg html", NULL, 1},
    {"--step", 0, "K|all|each",
     "draw step K (1-based; of a measurements file: reading K), every step overlaid "
     "(default:~all), or each step in a panel of its own, the earlier ones grey behind it",
     "words all each", NULL, 0},
    {"--view", 0, "iso|front|side|top|grid",
     "orthographic view (default:~iso); front looks along +y, side along -x, top along -z; "
     "grid: all four on one page",
     "words iso front side top grid", NULL, 0},
    {"--size", 0, "WxH", "page size in px (default:~1000x750)", NULL, NULL, 0},
    {"--robot", 0, "ROBOT.yaml",
     "robot file (default:~the file's robot:; for a measurements file e.g. the one `lockplan "
     "calibrate -o` wrote)",
     "file yaml yml", NULL, 0},
    {"--no-tendons", 0, NULL, "leave the tendons out", NULL, NULL, 0},
    CLI_OPTION_MAX_STEPS,
    CLI_OPTION_MAX_OBSTACLES,
    CLI_OPTION_MAX_WAYPOINTS,
    CLI_OPTION_MAX_READINGS,
    CLI_OPTION_MAX_INPUT_MB,
    {NULL, 0, NULL, NULL, NULL, NULL, 0}};

static const cli_exit exits[] = {{0, "written"},
                                 {1,
                                  "a step did not converge (the steps before it are drawn; of a "
                                  "measurements file: the other readings are)"},
                                 {2, "bad arguments or input"},
                                 {3, "output could not be written"},
                                 {0, NULL}};

/* ---------------------------------------------------------------- arguments */

static int parse_size(const char* s, int* w, int* h) {
  char* end;
  errno = 0;
  long a = strtol(s, &end, 10);
  if (errno || end == s || (*end != 'x' && *end != 'X')) return -1;
  const char* t = end + 1;
  long b = strtol(t, &end, 10);
  if (errno || end == t || *end || a < 200 || a > 8000 || b < 150 || b > 8000) return -1;
  *w = (int)a;
  *h = (int)b;
  return 0;
}

static int set_option(draw_args* a, const char* name, const char* value) {
  if (!value) {
    fprintf(stderr, "lockplan draw: option '%s' needs a value\n", name);
    return -1;
  }
  int bad = 0;
  if (strcmp(name, "-o") == 0 || strcmp(name, "--output") == 0) {
    tdcr_draw_format fmt;
    a->output = value;
    if (tdcr_draw_format_from_path(value, &fmt) != 0) {
      fprintf(stderr, "lockplan draw: '%s': the output's name ends in .png, .svg or .html\n",
              value);
      return -1;
    }
  } else if (strcmp(name, "--robot") == 0) {
    a->robot = value;
  } else if (strcmp(name, "--step") == 0) {
    char* end;
    long k = strtol(value, &end, 10);
    if (strcmp(value, "all") == 0)
      a->o.step = 0;
    else if (strcmp(value, "each") == 0)
      a->o.step = TDCR_DRAW_STEPS_APART;
    else if (end != value && !*end && k >= 1 && k <= 100000)
      a->o.step = (int)k;
    else
      bad = 1;
  } else if (strcmp(name, "--view") == 0) {
    bad = tdcr_view_parse(value, &a->o.view) != 0;
  } else if (strcmp(name, "--size") == 0) {
    bad = parse_size(value, &a->o.width, &a->o.height) != 0;
  } else {
    fprintf(stderr, "lockplan draw: unknown option '%s'\n", name);
    return -1;
  }
  if (bad) fprintf(stderr, "lockplan draw: bad value '%s' for %s\n", value, name);
  return bad ? -1 : 0;
}

static int set_option_cb(void* a, const char* name, const char* value) {
  return set_option(a, name, value);
}

static int flag_cb(void* args, const char* name) {
  draw_args* a = args;
  if (strcmp(name, "--no-tendons") != 0) return 0;
  a->o.tendons = 0;
  return 1;
}

const cli_command cli_draw_command = {
    .name = "draw",
    .summary = "pictures of a sequence, plan or tension path: PNG, SVG or interactive HTML",
    .input = "FILE",
    .description = description,
    .options = options,
    .help_column = 25,
    .exits = exits,
    .run = cli_draw_main,
    .set_option = set_option_cb,
    .flag = flag_cb};

static int parse_args(int argc, char** argv, draw_args* a) {
  memset(a, 0, sizeof *a);
  tdcr_draw_opts_default(&a->o);
  int rc = cli_parse_args(&cli_draw_command, argc, argv, a, &a->input);
  if (rc == 0 && !a->output) {
    fputs("lockplan draw: missing -o OUT.png|OUT.svg|OUT.html\n", stderr);
    return -1;
  }
  return rc;
}

/* ---------------------------------------------------------------- caption */

static double ynum(const tdcr_ynode* map, const char* key) {
  double x;
  const tdcr_ynode* n = tdcr_ynode_get(map, key);
  return n && tdcr_ynode_double(n, NULL, &x, NULL, 0) == TDCR_OK ? x : (double)NAN;
}

static const char* ystr(const tdcr_ynode* map, const char* key) {
  const tdcr_ynode* n = tdcr_ynode_get(map, key);
  return n && tdcr_ynode_kind(n) == TDCR_YSCALAR ? tdcr_ynode_text(n) : NULL;
}

/* The plan: block of a plan file as caption lines (none without one). */
static tdcr_status plan_caption(tdcr_drawing* dr, const tdcr_ynode* root) {
  const tdcr_ynode* p = tdcr_ynode_get(root, "plan");
  if (!p || tdcr_ynode_kind(p) != TDCR_YMAPPING) return TDCR_OK;
  const tdcr_ynode* shape = tdcr_ynode_get(p, "shape_error");
  const tdcr_ynode* cmi = tdcr_ynode_get(p, "cmi");
  const tdcr_ynode* obj = tdcr_ynode_get(p, "objective");
  int reached = 0;
  const tdcr_ynode* r = tdcr_ynode_get(p, "reached");
  if (r) tdcr_ynode_bool(r, &reached, NULL, 0);
  cli_plan_summary s = {ystr(p, "structure"),
                        ystr(p, "origin"),
                        reached,
                        ynum(shape, "worst_disk"),
                        ynum(shape, "worst_disk_pct_length"),
                        ynum(cmi, "cmi3"),
                        ynum(cmi, "cmi6"),
                        ystr(obj, "kind"),
                        ystr(obj, "measure")};
  char buf[1024];
  cli_plan_caption(buf, sizeof buf, &s);
  return tdcr_drawing_set_caption(dr, buf);
}

/* ---------------------------------------------------------------- main */

/* the file's scene, caption and title; CLI_EXIT_OK, _INPUT or _IO */
static int decorate(const draw_args* a, tdcr_drawing* dr, const tdcr_ydoc* doc) {
  char err[1024] = "";
  tdcr_scene* sc = NULL;
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  if (tdcr_scene_parse(root, &sc, err, sizeof err) != TDCR_OK) {
    fprintf(stderr, "%s\n", err);
    return CLI_EXIT_INPUT;
  }
  tdcr_status st = tdcr_drawing_set_scene(dr, sc);
  tdcr_scene_destroy(sc);
  const char* name = ystr(root, "name");
  if (st == TDCR_OK) st = tdcr_drawing_set_title(dr, name ? name : a->input);
  if (st == TDCR_OK) st = plan_caption(dr, root);
  if (st != TDCR_OK) {
    fputs("lockplan draw: out of memory\n", stderr);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

/* a measurements file has readings: (configs/measurements/README.md) */
static int is_measurements(const tdcr_ydoc* doc) {
  return tdcr_ynode_get(tdcr_ydoc_root(doc), "readings") != NULL;
}

/* the readings of a measurements file, solved and drawn; exit code */
static int draw_measurements(const draw_args* a, const tdcr_ydoc* doc) {
  char err[1024] = "";
  tdcr_input_limits lim;
  cli_input_limits(&lim);
  tdcr_measurements* m = tdcr_measurements_load_limited(a->input, &lim, err, sizeof err);
  tdcr_robot* rep = NULL;
  tdcr_drawing* dr = NULL;
  int rc = CLI_EXIT_INPUT;
  if (!m) {
    fprintf(stderr, "%s\n", err);
    goto done;
  }
  if (a->robot && !(rep = tdcr_robot_load(a->robot, err, sizeof err))) {
    fprintf(stderr, "%s\n", err);
    goto done;
  }
  if (a->o.step > m->n_reading) {
    fprintf(stderr, "lockplan draw: --step %d: %s has %d readings\n", a->o.step, a->input,
            m->n_reading);
    goto done;
  }
  rc = CLI_EXIT_IO;
  if (!(dr = tdcr_drawing_create(rep ? rep : m->robot[0]))) goto oom;
  const char* name = ystr(tdcr_ydoc_root(doc), "name");
  if (tdcr_drawing_set_title(dr, name ? name : a->input) != TDCR_OK) goto oom;
  tdcr_draw_meas_result res;
  tdcr_status st = tdcr_draw_measurements(dr, m, &res, err, sizeof err);
  if (st == TDCR_ENOMEM) goto oom;
  if (st != TDCR_OK) {
    fprintf(stderr, "%s: %s\n", a->input, err);
    rc = CLI_EXIT_INPUT;
    goto done;
  }
  for (int i = 0; i < tdcr_drawing_n_note(dr); i++)
    fprintf(stderr, "%s: %s\n", a->input, tdcr_drawing_note(dr, i));
  rc = CLI_EXIT_NOCONV;
  if (res.n_drawn == 0 || (a->o.step > 0 && !tdcr_drawing_has_step(dr, a->o.step)))
    goto done; /* nothing that was asked for converged: nothing written */
  const tdcr_drawing* drs[1] = {dr};
  rc = cli_draw_write("draw", a->output, drs, 1, &a->o);
  if (rc == CLI_EXIT_OK && res.first_failed >= 0) rc = CLI_EXIT_NOCONV;
  goto done;
oom:
  fputs("lockplan draw: out of memory\n", stderr);
done:
  tdcr_drawing_destroy(dr);
  tdcr_robot_destroy(rep);
  tdcr_measurements_destroy(m);
  return rc;
}

int cli_draw_main(int argc, char** argv) {
  draw_args a;
  int pa = parse_args(argc, argv, &a);
  if (pa == 1) {
    cli_help(stdout, &cli_draw_command);
    return CLI_EXIT_OK;
  }
  if (pa != 0) {
    cli_usage(stderr, &cli_draw_command);
    return CLI_EXIT_INPUT;
  }
  if (cli_output_check("draw", "-o", a.output) != CLI_EXIT_OK) return CLI_EXIT_IO;
  tdcr_ydoc* doc = NULL;
  tdcr_robot* r = NULL;
  tdcr_sequence* seq = NULL;
  tdcr_drawing* dr = NULL;
  tdcr_data* d = NULL;
  char *robot_path = NULL, err[1024] = "";
  int rc = CLI_EXIT_INPUT, failed = -1;
  tdcr_input_limits lim;
  tdcr_yopts yo;
  cli_input_limits(&lim);
  tdcr_yopts_from_limits(&lim, &yo);
  if (tdcr_ydoc_load_opts(a.input, &yo, &doc, err, sizeof err) != TDCR_OK) {
    fprintf(stderr, "%s\n", err);
    goto done;
  }
  if (is_measurements(doc)) {
    rc = draw_measurements(&a, doc);
    goto done;
  }
  rc = cli_load_inputs("draw", a.input, a.robot, &r, &seq, &robot_path);
  if (rc != CLI_EXIT_OK) goto done;
  rc = CLI_EXIT_INPUT;
  if (a.o.step > seq->n_step) {
    fprintf(stderr, "lockplan draw: --step %d: %s has %d steps\n", a.o.step, a.input, seq->n_step);
    goto done;
  }
  rc = CLI_EXIT_IO;
  if (!(dr = tdcr_drawing_create(r)) || !(d = tdcr_data_create(r))) {
    fputs("lockplan draw: out of memory\n", stderr);
    goto done;
  }
  if ((rc = decorate(&a, dr, doc)) != CLI_EXIT_OK) goto done;
  tdcr_draw_format fmt = TDCR_DRAW_PNG;
  tdcr_draw_format_from_path(a.output, &fmt);
  tdcr_status st =
      tdcr_draw_replay(dr, r, d, seq->step, seq->paths, seq->n_step, CLI_DRAW_RES_TENSION,
                       fmt == TDCR_DRAW_HTML ? CLI_DRAW_FADED_HTML : CLI_DRAW_FADED, &failed);
  if (st == TDCR_ENOMEM) {
    fputs("lockplan draw: out of memory\n", stderr);
    goto done;
  }
  if (st != TDCR_OK) {
    fprintf(stderr, "%s:%d: %s\n", a.input, seq->step[failed].line, d->errmsg);
    char note[600];
    snprintf(note, sizeof note, "step %d did not converge (residual %.2e N*m): not drawn",
             failed + 1, d->residual);
    if (tdcr_drawing_add_note(dr, note) != TDCR_OK) goto done;
    if (failed == 0 || (a.o.step > failed)) {
      rc = st == TDCR_EINVAL ? CLI_EXIT_INPUT : CLI_EXIT_NOCONV;
      goto done; /* nothing converged that was asked for: nothing written */
    }
  }
  const tdcr_drawing* drs[1] = {dr};
  rc = cli_draw_write("draw", a.output, drs, 1, &a.o);
  if (rc == CLI_EXIT_OK && st != TDCR_OK) rc = st == TDCR_EINVAL ? CLI_EXIT_INPUT : CLI_EXIT_NOCONV;
done:
  tdcr_data_destroy(d);
  tdcr_drawing_destroy(dr);
  tdcr_sequence_destroy(seq);
  tdcr_robot_destroy(r);
  free(robot_path);
  tdcr_ydoc_destroy(doc);
  return rc;
}
