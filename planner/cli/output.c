/* output.c: the report of `lockplan solve` as one jansson tree, and its
 * three renderings (JSON, YAML, CSV).
 *
 * The tree is the single source of every format: JSON is jansson's layout
 * with the shortest reals (json_write.c), YAML walks the same tree in block
 * style, CSV reads the disks back out of it.
 * Each part of the tree is built by its own function, so a later module adds
 * a part (e.g. steps[i].compliance) without touching the others.
 *
 * Invariants: every number is SI (the report's `units` block says so);
 * a non-finite number becomes null (JSON has no NaN); a step that did not
 * converge never carries a shape (`disks`, `portions`), as docs/conventions.md
 * requires. YAML strings go through jansson's encoder (a JSON double-quoted
 * string is a valid YAML scalar), so there is no hand-written escaping.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli_internal.h"

int cli_format_parse(const char* name, cli_format* fmt) {
  static const char* const names[] = {"yaml", "json", "csv"};
  for (int i = 0; i < 3; i++) {
    if (strcmp(name, names[i]) == 0) {
      *fmt = (cli_format)i;
      return 0;
    }
  }
  return -1;
}

/* ---------------------------------------------------------------- tree helpers */

/* Set o[key] = v (reference stolen). Returns 0, or 1 when v is NULL or the
 * set failed, so callers can OR the results and test once. */
/* A string node; a path that is not valid UTF-8 (jansson refuses those) is
 * kept with its non-ASCII bytes replaced by '?'. */
static json_t* ivec(const int* x, int n) {
  json_t* a = json_array();
  for (int i = 0; a && i < n; i++) {
    if (json_array_append_new(a, json_integer(x[i])) != 0) {
      json_decref(a);
      return NULL;
    }
  }
  return a;
}

/* Row-major 3x3 as a list of three rows. */
/* Finish a builder: o on success, NULL (and o freed) if any put failed. */
/* ---------------------------------------------------------------- report header */

static json_t* tool_part(void) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "name", json_string("lockplan"));
  bad |= cli_put(o, "version", json_string(LOCKPLAN_VERSION));
  return cli_done(o, bad);
}

static json_t* sequence_part(const cli_run_info* info, const tdcr_sequence* seq) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "path", cli_str(info->sequence_path));
  bad |= cli_put(o, "n_step", json_integer(seq->n_step));
  bad |= cli_put(o, "gravity", cli_vec(seq->gravity, 3));
  return cli_done(o, bad);
}

static json_t* robot_part(const cli_run_info* info, const tdcr_robot* r) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "path", cli_str(info->robot_path));
  bad |= cli_put(o, "length", cli_num(r->length));
  bad |= cli_put(o, "n_disk", json_integer(r->n_disk));
  bad |= cli_put(o, "n_tendon", json_integer(r->n_tendon));
  bad |= cli_put(o, "n_backbone", json_integer(r->n_backbone));
  bad |= cli_put(o, "lock_disks", ivec(r->lock_disk, r->n_lock));
  bad |= cli_put(o, "pretension", cli_num(r->pretension));
  return cli_done(o, bad);
}

static json_t* units_part(void) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "length", json_string("m"));
  bad |= cli_put(o, "force", json_string("N"));
  bad |= cli_put(o, "moment", json_string("N*m"));
  bad |= cli_put(o, "angle", json_string("rad"));
  bad |= cli_put(o, "time", json_string("s"));
  return cli_done(o, bad);
}

static json_t* length_method_part(const tdcr_solve_opts* opts) {
  json_t* o = json_object();
  if (!o) return NULL;
  int chord = opts->length_method == TDCR_LENGTH_CHORD;
  int bad = cli_put(o, "method", json_string(chord ? "chord" : "quadrature"));
  bad |= cli_put(o, "points", json_integer(chord ? opts->chord_points : opts->quad_points));
  return cli_done(o, bad);
}

static json_t* solver_part(const cli_run_info* info, const tdcr_solve_opts* opts) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "tol_residual", cli_num(opts->tol_residual));
  bad |= cli_put(o, "max_iter", json_integer(opts->max_iter));
  bad |= cli_put(o, "max_halvings", json_integer(opts->max_halvings));
  bad |=
      cli_put(o, "jacobian",
              json_string(opts->jacobian == TDCR_JAC_ANALYTIC ? "analytic" : "finite_difference"));
  bad |= cli_put(o, "length_method", length_method_part(opts));
  bad |= cli_put(o, "model", json_string(tdcr_model_kind_str(opts->model)));
  bad |= cli_put(o, "repeat", json_integer(info->repeat));
  return cli_done(o, bad);
}

json_t* cli_report_create(const cli_run_info* info, const tdcr_robot* r, const tdcr_sequence* seq,
                          const tdcr_solve_opts* opts) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "tool", tool_part());
  bad |= cli_put(o, "sequence", sequence_part(info, seq));
  bad |= cli_put(o, "robot", robot_part(info, r));
  bad |= cli_put(o, "units", units_part());
  bad |= cli_put(o, "solver", solver_part(info, opts));
  return cli_done(o, bad);
}

/* ---------------------------------------------------------------- one step */

/* Which step this is and what it asked for: locks and base tensions. A
 * converged step reports the tensions of its equilibrium (d->tension,
 * pretension included); a failed one the requested tensions plus pretension,
 * so both mean the same physical quantity. */
static int step_inputs(json_t* o, const tdcr_robot* r, const tdcr_data* d, const tdcr_step* s,
                       int index, int converged) {
  double tension[TDCR_MAX_TENDONS], disp[TDCR_MAX_TENDONS];
  int by_disp = s->input == TDCR_INPUT_DISPLACEMENT;
  for (int i = 0; i < r->n_tendon; i++) {
    /* a failed step reports what it asked for; what it did not ask for
       (tensions of a displacement-driven step, displacements of a
       tension-driven one) is unknown: null */
    tension[i] = converged ? d->tension[i] : by_disp ? (double)NAN : s->tension[i] + r->pretension;
    disp[i] = converged ? d->displacement[i] : by_disp ? s->displacement[i] : (double)NAN;
  }
  int bad = cli_put(o, "index", json_integer(index));
  bad |= cli_put(o, "step", json_integer(index + 1));
  if (s->line > 0) bad |= cli_put(o, "line", json_integer(s->line));
  bad |= cli_put(o, "locks", ivec(s->lock, s->n_lock));
  bad |= cli_put(o, "tensions", cli_vec(tension, r->n_tendon));
  /* each tendon's displacement (path-length change from the straight robot
     plus stretch, m; docs/displacement.md), whichever input drove the step */
  bad |= cli_put(o, "input", json_string(by_disp ? "displacement" : "tension"));
  bad |= cli_put(o, "displacements", cli_vec(disp, r->n_tendon));
  if (by_disp) bad |= cli_put(o, "displacement_input", cli_vec(s->displacement, r->n_tendon));
  /* the friction state (+1 loading, -1 unloading): a displacement-driven
     replay pins it to take the same branch (docs/displacement.md) */
  if (converged) bad |= cli_put(o, "friction_directions", ivec(d->fric_dir, r->n_tendon));
  return bad;
}

/* How the solve went. */
static int step_solver(json_t* o, const tdcr_data* d, const cli_step_result* res) {
  int converged = res->status == TDCR_OK;
  int bad = cli_put(o, "converged", json_boolean(converged));
  bad |= cli_put(o, "status", json_string(tdcr_status_str(res->status)));
  bad |= cli_put(o, "iterations", json_integer(d->iterations));
  bad |= cli_put(o, "evaluations", json_integer(d->n_eval));
  bad |= cli_put(o, "residual", cli_num(d->residual));
  bad |= cli_put(o, "constraint_residual", cli_num(d->constraint_residual));
  /* the locked lengths can drift at second order when twist redistributes
   * inside a portion (docs/model.md, "Locked portions and torsion"): a step beyond
   * the documented bound is flagged, never hidden */
  if (converged)
    bad |= cli_put(o, "constraint_within_tolerance",
                   json_boolean(!(d->constraint_residual > CLI_CONSTRAINT_TOL_M)));
  bad |= cli_put(o, "solve_time_s", cli_num(res->time_s));
  bad |= cli_put(o, "repetitions", json_integer(res->repeat_done));
  bad |= cli_put(o, "length_method", length_method_part(&d->opts));
  /* which model ran: the model form (pcc | cosserat) and, for PCC, its
     reduction (planar | full) */
  bad |= cli_put(o, "model_form", json_string(res->cosserat ? "cosserat" : "pcc"));
  if (converged)
    bad |= cli_put(o, "model",
                   json_string(res->cosserat ? "cosserat" : tdcr_model_kind_str(d->model_used)));
  if (!converged) {
    bad |= cli_put(o, "message", cli_str(d->errmsg[0] ? d->errmsg : tdcr_status_str(res->status)));
  }
  return bad;
}

/* Disk frames 0..n: centre (m) and rotation (rows), base frame. */
static json_t* disks_part(const tdcr_robot* r, const tdcr_data* d) {
  json_t* a = json_array();
  for (int j = 0; a && j <= r->n_disk; j++) {
    json_t* o = json_object();
    int bad = !o;
    if (o) {
      bad |= cli_put(o, "index", json_integer(j));
      bad |= cli_put(o, "position", cli_vec(d->pos + 3 * j, 3));
      bad |= cli_put(o, "rotation", cli_mat(d->rot + 9 * j, 3, 3));
    }
    if (bad || json_array_append_new(a, o) != 0) {
      if (bad) json_decref(o);
      json_decref(a);
      return NULL;
    }
  }
  return a;
}

/* Locked portions: recorded vs current passive-backbone lengths (m) and the
 * internal moment (N*m). Current lengths are recomputed here rather than read
 * from the portion, so they always match the reported shape. */
static json_t* portions_part(const tdcr_robot* r, tdcr_data* d) {
  json_t* a = json_array();
  for (int k = 0; a && k < d->n_portion; k++) {
    const tdcr_portion* p = &d->portion[k];
    double len[TDCR_MAX_BACKBONES];
    tdcr_backbone_lengths(r, d, p->p, p->q, len);
    json_t* o = json_object();
    int bad = !o;
    if (o) {
      bad |= cli_put(o, "from", json_integer(p->p));
      bad |= cli_put(o, "to", json_integer(p->q));
      bad |= cli_put(o, "recorded_lengths", cli_vec(p->recorded, r->n_backbone));
      bad |= cli_put(o, "current_lengths", cli_vec(len, r->n_backbone));
      bad |= cli_put(o, "recorded_twist", cli_num(p->recorded_twist));
      bad |= cli_put(o, "internal_moment", cli_vec(p->moment, 3));
    }
    if (bad || json_array_append_new(a, o) != 0) {
      if (bad) json_decref(o);
      json_decref(a);
      return NULL;
    }
  }
  return a;
}

json_t* cli_step_create(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s, int index,
                        const cli_step_result* res) {
  int converged = res->status == TDCR_OK;
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = step_inputs(o, r, d, s, index, converged);
  bad |= step_solver(o, d, res);
  if (converged) {
    bad |= cli_put(o, "disks", disks_part(r, d));
    bad |= cli_put(o, "portions", portions_part(r, d));
  }
  return cli_done(o, bad);
}

/* ---------------------------------------------------------------- JSON */

static int render_json(FILE* f, const json_t* report) {
  if (cli_json_write(f, report) != 0) return -1;
  fputc('\n', f);
  return 0;
}

/* v as JSON with every line after the first indented by `indent` more
 * spaces, so it nests inside a streamed container (report_stream.c).
 * Strings never hold a raw newline (JSON escapes it), so a line break is
 * always jansson's own. */
int cli_json_value(FILE* f, const json_t* v, int indent) {
  /* straight into f (through a memory stream and a character at a time,
   * the copy was a quarter of lockplan serve's CPU per answer) */
  if (cli_json_write_indent(f, v, indent) != 0) return -1;
  return ferror(f) ? -1 : 0;
}

/* ---------------------------------------------------------------- YAML */

/* A real in its shortest round-trip form (numfmt.c) that every YAML reader
 * takes as a float: YAML 1.1 (PyYAML) wants a '.' in the mantissa, so
 * "1e-05" becomes "1.0e-05" and "3" becomes "3.0". %g always signs the
 * exponent. */
static void yaml_real(FILE* f, double x) {
  char buf[40];
  cli_shortest(buf, sizeof buf, x);
  if (strchr(buf, '.')) {
    fputs(buf, f);
    return;
  }
  char* e = strchr(buf, 'e');
  if (e) {
    fprintf(f, "%.*s.0%s", (int)(e - buf), buf, e);
  } else {
    fprintf(f, "%s.0", buf);
  }
}

/* A string scalar, double-quoted by jansson's encoder. */
static int yaml_string(FILE* f, const json_t* v) {
  char* s = json_dumps(v, JSON_ENCODE_ANY);
  if (!s) {
    errno = ENOMEM;
    return -1;
  }
  fputs(s, f);
  free(s);
  return 0;
}

static int yaml_scalar(FILE* f, const json_t* v) {
  switch (json_typeof(v)) {
    case JSON_STRING:
      return yaml_string(f, v);
    case JSON_INTEGER:
      fprintf(f, "%" JSON_INTEGER_FORMAT, json_integer_value(v));
      return 0;
    case JSON_REAL:
      yaml_real(f, json_real_value(v));
      return 0;
    case JSON_TRUE:
      fputs("true", f);
      return 0;
    case JSON_FALSE:
      fputs("false", f);
      return 0;
    case JSON_NULL:
      fputs("null", f);
      return 0;
    case JSON_OBJECT:
      fputs("{}", f); /* only called for empty containers */
      return 0;
    case JSON_ARRAY:
      fputs("[]", f);
      return 0;
  }
  return 0;
}

static int is_scalar(const json_t* v) {
  return !json_is_object(v) && !json_is_array(v);
}

/* Written on one line: a scalar, an empty container, or a list of scalars
 * (vectors and matrix rows read better as [x, y, z]). */
static int is_flow(const json_t* v) {
  if (json_is_object(v)) return json_object_size(v) == 0;
  if (!json_is_array(v)) return 1;
  size_t i;
  json_t* item;
  json_array_foreach(v, i, item) {
    if (!is_scalar(item)) return 0;
  }
  return 1;
}

static int yaml_flow(FILE* f, const json_t* v) {
  if (!json_is_array(v) || json_array_size(v) == 0) return yaml_scalar(f, v);
  size_t i;
  json_t* item;
  fputc('[', f);
  json_array_foreach(v, i, item) {
    if (i > 0) fputs(", ", f);
    if (yaml_scalar(f, item) != 0) return -1;
  }
  fputc(']', f);
  return 0;
}

/* Keys are our own identifiers; anything else (or a word YAML 1.1 would read
 * as a boolean or null) is quoted by the encoder like any string. */
static int yaml_key(FILE* f, const char* key) {
  static const char* const special[] = {"y",   "n",    "yes",   "no",  "on",
                                        "off", "true", "false", "null"};
  int plain =
      (key[0] == '_' || (key[0] >= 'A' && key[0] <= 'Z') || (key[0] >= 'a' && key[0] <= 'z'));
  for (const char* c = key; plain && *c; c++) {
    plain = *c == '_' || (*c >= '0' && *c <= '9') || (*c >= 'A' && *c <= 'Z') ||
            (*c >= 'a' && *c <= 'z');
  }
  for (size_t i = 0; plain && i < sizeof special / sizeof special[0]; i++) {
    plain = strcasecmp(key, special[i]) != 0;
  }
  if (plain) {
    fputs(key, f);
    return 0;
  }
  json_t* k = cli_str(key);
  int rc = k ? yaml_string(f, k) : -1;
  json_decref(k);
  return rc;
}

static void indent_to(FILE* f, int n) {
  fprintf(f, "%*s", n, "");
}

/* A non-empty container in block style at column `indent`. With inl set,
 * the cursor already stands at that column after "- ", so the first line
 * is not indented again. */
static int yaml_block(FILE* f, const json_t* v, int indent, int inl);

/* "key: value" of a mapping at column indent; the cursor is already there
 * when inl is set. */
static int yaml_entry(FILE* f, const char* key, const json_t* val, int indent, int inl) {
  if (!inl) indent_to(f, indent);
  if (yaml_key(f, key) != 0) return -1;
  fputc(':', f);
  if (is_flow(val)) {
    fputc(' ', f);
    if (yaml_flow(f, val) != 0) return -1;
    fputc('\n', f);
    return 0;
  }
  fputc('\n', f);
  return yaml_block(f, val, indent + 2, 0);
}

/* "- item" of a list at column indent (inl: the cursor is already there). */
static int yaml_item(FILE* f, const json_t* item, int indent, int inl) {
  if (!inl) indent_to(f, indent);
  fputs("- ", f);
  if (!is_flow(item)) return yaml_block(f, item, indent + 2, 1);
  if (yaml_flow(f, item) != 0) return -1;
  fputc('\n', f);
  return 0;
}

static int yaml_block(FILE* f, const json_t* v, int indent, int inl) {
  int first = 1;
  if (json_is_object(v)) {
    const char* key;
    json_t* val;
    json_object_foreach((json_t*)v, key, val) {
      if (yaml_entry(f, key, val, indent, first && inl) != 0) return -1;
      first = 0;
    }
    return 0;
  }
  size_t i;
  json_t* item;
  json_array_foreach(v, i, item) {
    if (yaml_item(f, item, indent, first && inl) != 0) return -1;
    first = 0;
  }
  return 0;
}

int cli_yaml_entry(FILE* f, const char* key, const json_t* val, int indent) {
  return yaml_entry(f, key, val, indent, 0);
}

int cli_yaml_item(FILE* f, const json_t* item, int indent) {
  return yaml_item(f, item, indent, 0);
}

int cli_yaml_key(FILE* f, const char* key) {
  return yaml_key(f, key);
}

static int render_yaml(FILE* f, const json_t* report) {
  fputs("---\n", f);
  if (is_flow(report)) {
    if (yaml_flow(f, report) != 0) return -1;
    fputc('\n', f);
    return 0;
  }
  return yaml_block(f, report, 0, 0);
}

/* ---------------------------------------------------------------- CSV */

static void csv_num(FILE* f, const json_t* v) {
  fputc(',', f);
  if (json_is_number(v)) {
    char buf[40];
    cli_shortest(buf, sizeof buf, json_number_value(v));
    fputs(buf, f);
  }
}

void cli_csv_header(FILE* f) {
  fputs("step,disk,converged,x_m,y_m,z_m,r11,r12,r13,r21,r22,r23,r31,r32,r33\n", f);
}

/* One row per (step, disk); a step without a shape gets one row with
 * converged = 0 and the disk and shape fields empty. */
void cli_csv_step(FILE* f, const json_t* step) {
  json_int_t k = json_integer_value(json_object_get(step, "step"));
  json_t* disks = json_object_get(step, "disks");
  if (!json_is_true(json_object_get(step, "converged")) || !json_is_array(disks)) {
    fprintf(f, "%" JSON_INTEGER_FORMAT ",,0,,,,,,,,,,,,\n", k);
    return;
  }
  size_t j;
  json_t* disk;
  json_array_foreach(disks, j, disk) {
    fprintf(f, "%" JSON_INTEGER_FORMAT ",%zu,1", k, j);
    size_t c;
    json_t* x;
    json_array_foreach(json_object_get(disk, "position"), c, x) csv_num(f, x);
    size_t row;
    json_t* rv;
    json_array_foreach(json_object_get(disk, "rotation"), row, rv) {
      json_array_foreach(rv, c, x) csv_num(f, x);
    }
    fputc('\n', f);
  }
}

static int render_csv(FILE* f, const json_t* report) {
  cli_csv_header(f);
  size_t i;
  json_t* step;
  json_array_foreach(json_object_get(report, "steps"), i, step) cli_csv_step(f, step);
  return 0;
}

/* ---------------------------------------------------------------- dispatch */

int cli_render(FILE* f, const json_t* report, cli_format fmt) {
  int rc = 0;
  switch (fmt) {
    case CLI_FORMAT_JSON:
      rc = render_json(f, report);
      break;
    case CLI_FORMAT_AUTO: /* resolved while reading argv; YAML if not */
    case CLI_FORMAT_YAML:
      rc = render_yaml(f, report);
      break;
    case CLI_FORMAT_CSV:
      rc = render_csv(f, report);
      break;
  }
  if (rc == 0 && ferror(f)) rc = -1;
  return rc;
}
