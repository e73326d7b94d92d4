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
 * solve` still writes the steps before a failed one). Measurement files
 * (`lockplan calibrate`) are not read yet.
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

void cli_draw_help(FILE* f) {
  fputs(
      "usage: lockplan draw FILE -o OUT.png|OUT.svg|OUT.html [options]\n\n"
      "Draw the robot in the equilibria of a sequence, a plan (the output of\n"
      "`lockplan plan`: its plan: block is the caption) or a sequence with tension\n"
      "paths (the output of `lockplan path`): every step is solved from the straight\n"
      "start, each path replayed before its step. In true proportions, with a scale\n"
      "bar in mm and the base-frame axes: the backbone as the model's arcs (locked\n"
      "portions in red), every disk as the ellipse of its circle, engaged mechanisms\n"
      "(filled squares), tendons and their tensions, gravity, external forces,\n"
      "obstacles and the workspace box, the tip's trail along each path with a few\n"
      "shapes on it faded. Earlier steps are drawn lighter.\n"
      "OUT.html is one self-contained page (no network): the same scene in 3D, drag\n"
      "to rotate, wheel to zoom, a slider and play button through the steps and path\n"
      "points; OUT.html#step=K opens at step K.\n\n"
      "options:\n"
      "  -o, --output FILE      the picture, written atomically; .png, .svg or .html\n"
      "  --step K|all           draw step K (1-based) or every step overlaid (default: all)\n"
      "  --view iso|front|side|top|grid\n"
      "                         orthographic view (default: iso); front looks along +y,\n"
      "                         side along -x, top along -z; grid: all four on one page\n"
      "  --size WxH             page size in px (default: 1000x750)\n"
      "  --robot ROBOT.yaml     robot file (default: the file's robot:)\n"
      "  --no-tendons           leave the tendons out\n"
      "  -h, --help             show this help\n\n"
      "exit codes: 0 written, 1 a step did not converge (the steps before it are\n"
      "            drawn), 2 bad arguments or input, 3 output could not be written.\n",
      f);
}

static void usage(void) {
  fputs(
      "usage: lockplan draw FILE -o OUT.png|OUT.svg|OUT.html [--step K|all]\n"
      "                     [--view iso|front|side|top|grid] [--size WxH] [--robot ROBOT.yaml]\n"
      "                     [--no-tendons]\n"
      "Run 'lockplan draw --help' for details.\n",
      stderr);
}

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

static int takes_value(const char* name) {
  static const char* const names[] = {"-o", "--output", "--robot", "--step", "--view", "--size"};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
    if (strcmp(name, names[i]) == 0) return 1;
  return 0;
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

static int parse_args(int argc, char** argv, draw_args* a) {
  memset(a, 0, sizeof *a);
  tdcr_draw_opts_default(&a->o);
  static const cli_argspec spec = {"draw", "FILE", takes_value, set_option_cb, flag_cb};
  int rc = cli_parse_args(&spec, argc, argv, a, &a->input);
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

/* a measurements file is recognised, to say it is not read yet */
static int is_measurements(const tdcr_ydoc* doc) {
  return tdcr_ynode_get(tdcr_ydoc_root(doc), "measurements") != NULL;
}

int cli_draw_main(int argc, char** argv) {
  draw_args a;
  int pa = parse_args(argc, argv, &a);
  if (pa == 1) {
    cli_draw_help(stdout);
    return CLI_EXIT_OK;
  }
  if (pa != 0) {
    usage();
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
  if (tdcr_ydoc_load(a.input, &doc, err, sizeof err) != TDCR_OK) {
    fprintf(stderr, "%s\n", err);
    goto done;
  }
  if (is_measurements(doc)) {
    fprintf(stderr, "%s: measurements files are not drawn yet (lockplan calibrate)\n", a.input);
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
