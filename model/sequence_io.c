/* sequence_io.c: reading and checking lock sequences {(D_e, tau_e)}.
 *
 * A sequence file names its robot (a path relative to the file), an
 * optional gravity vector and the steps. Each step's lock set is sorted
 * (any order is accepted in the file; a disk given twice is an error),
 * tensions in grams of hanging weight are converted to N, and gravity is
 * copied into every step. When the caller passes the robot, every step is
 * checked against it while the node positions are known, so errors carry
 * FILE:LINE:COL; tdcr_sequence_check is the same check on a loaded
 * sequence, reporting only the step's line. A step may carry a tension
 * path (`path:`, waypoints from the previous step's tensions to its own),
 * checked at parsing only.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tdcr_yaml.h"
#include "yaml_internal.h"

/* "plan" is the report block of a plan written by `lockplan plan`: a plan is
 * itself a sequence file, and the loader ignores that block. "obstacles",
 * "clearance" and "workspace" are the scene of the tension-path planner,
 * which reads them with its own parser (planner/). */
static const char* const TOP_KEYS[] = {"name",      "description", "robot",     "gravity",
                                       "steps",     "plan",        "obstacles", "clearance",
                                       "workspace", "model",       NULL};
static const char* const STEP_KEYS[] = {
    "lock",  "tension", "tension_g", "displacement", "displacement_mm", "friction_direction",
    "loads", "path",    NULL};
static const char* const LOAD_KEYS[] = {"disk", "force", "moment", NULL};
static const char* const WAYPOINT_KEYS[] = {"tension", "tip", NULL};

void tdcr_path_release(tdcr_path* p) {
  if (!p) return;
  free(p->tension);
  free(p->tip);
  memset(p, 0, sizeof *p);
}

void tdcr_sequence_destroy(tdcr_sequence* s) {
  if (!s) return;
  for (int k = 0; s->paths && k < s->n_step; k++) tdcr_path_release(&s->paths[k]);
  free(s->paths);
  free(s->path);
  free(s->robot_path);
  tdcr_robot_destroy(s->robot);
  free(s->step);
  free(s);
}

/* ------------------------------------------------------------- steps */

/* lock: disks in any order, sorted into st->lock; on the robot's
 * mechanisms when r is non-NULL */
static tdcr_status parse_locks(const tdcr_ynode* step, int k, const tdcr_robot* r, tdcr_step* st,
                               char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(step, "lock");
  const tdcr_ynode* at = v ? v : step;
  if (!v || tdcr_ynode_size(v) == 0)
    return tdcr_ynode_error(at, TDCR_EINVAL, err, err_sz,
                            "steps[%d]: at least one lock must be engaged%s", k,
                            v ? "" : " (no 'lock' key)");
  int n_max = r ? r->n_disk : TDCR_MAX_DISKS;
  tdcr_status s =
      tdcr_ynode_ints(v, 1, TDCR_MAX_LOCKS, 0, n_max, st->lock, &st->n_lock, err, err_sz);
  if (s) return s;
  for (int i = 0; i < st->n_lock; i++) {
    const tdcr_ynode* d = tdcr_ynode_item(v, i);
    for (int j = 0; j < i; j++)
      if (st->lock[j] == st->lock[i])
        return tdcr_ynode_error(d, TDCR_EINVAL, err, err_sz, "steps[%d]: disk %d is locked twice",
                                k, st->lock[i]);
    if (r && !tdcr_robot_has_lock(r, st->lock[i])) {
      char list[512] = "";
      size_t len = 0;
      for (int m = 0; m < r->n_lock && len < sizeof list; m++)
        len +=
            (size_t)snprintf(list + len, sizeof list - len, "%s%d", m ? ", " : "", r->lock_disk[m]);
      return tdcr_ynode_error(
          d, TDCR_EINVAL, err, err_sz,
          "steps[%d]: disk %d has no locking mechanism (mechanisms on disks %s)", k, st->lock[i],
          list);
    }
  }
  for (int i = 1; i < st->n_lock; i++) /* insertion sort: at most TDCR_MAX_LOCKS */
    for (int j = i; j > 0 && st->lock[j - 1] > st->lock[j]; j--) {
      int t = st->lock[j];
      st->lock[j] = st->lock[j - 1];
      st->lock[j - 1] = t;
    }
  return TDCR_OK;
}

/* displacement (m) or displacement_mm (mm): how far each tendon is pulled
 * in, within the plausible range and, with the robot, within its length */
static tdcr_status parse_displacement(const tdcr_ynode* dm, const tdcr_ynode* dmm,
                                      const tdcr_robot* r, int lo, int hi, int* n_tension,
                                      tdcr_step* st, char* err, size_t err_sz) {
  static const tdcr_yrange MM = {-1000.0, 1000.0, 0};
  const tdcr_ynode* v = dm ? dm : dmm;
  tdcr_status s =
      dm ? model_physicals(dm, lo, hi, &MODEL_Q_DISPLACEMENT, st->displacement, n_tension, err,
                           err_sz)
         : tdcr_ynode_doubles(dmm, lo, hi, &MM, st->displacement, n_tension, err, err_sz);
  if (s) return s;
  st->input = TDCR_INPUT_DISPLACEMENT;
  for (int i = 0; i < *n_tension; i++) {
    if (dmm) st->displacement[i] *= 1e-3;
    if (r && fabs(st->displacement[i]) > r->length)
      return tdcr_ynode_error(tdcr_ynode_item(v, i), TDCR_EINVAL, err, err_sz,
                              "%s: a displacement of %g m is longer than the robot (%g m)",
                              tdcr_ynode_path(tdcr_ynode_item(v, i)), st->displacement[i],
                              r->length);
  }
  return TDCR_OK;
}

/* tension (N) or tension_g (g), or displacement (m) or displacement_mm
 * (mm): exactly one of them; *n_tension values, or any count up to the
 * maximum when *n_tension is 0 (then set) */
static tdcr_status parse_tension(const tdcr_ynode* step, const tdcr_robot* r, int* n_tension,
                                 tdcr_step* st, char* err, size_t err_sz) {
  const tdcr_ynode *tn, *tg, *dm, *dmm;
  int lo = *n_tension ? *n_tension : 1, hi = *n_tension ? *n_tension : TDCR_MAX_TENDONS;
  tdcr_status s =
      model_ymap_one_of(step, "displacement", "displacement_mm", 0, &dm, &dmm, err, err_sz);
  if (s) return s;
  if (dm || dmm) {
    const tdcr_ynode* both = tdcr_ynode_get(step, "tension");
    if (!both) both = tdcr_ynode_get(step, "tension_g");
    if (both)
      return tdcr_ynode_error(both, TDCR_EINVAL, err, err_sz,
                              "%s: a step gives tensions or displacements, not both",
                              tdcr_ynode_path(both));
    return parse_displacement(dm, dmm, r, lo, hi, n_tension, st, err, err_sz);
  }
  s = model_ymap_one_of(step, "tension", "tension_g", 1, &tn, &tg, err, err_sz);
  if (s) return s;
  if ((s = tn ? model_physicals(tn, lo, hi, &MODEL_Q_FORCE, st->tension, n_tension, err, err_sz)
              : model_physicals(tg, lo, hi, &tdcr_yq_force_g, st->tension, n_tension, err, err_sz)))
    return s;
  if (tg)
    for (int i = 0; i < *n_tension; i++) st->tension[i] *= MODEL_G0 / 1000.0;
  return TDCR_OK;
}

/* friction_direction: one of -1, 0, 1 per tendon, with displacements only */
static tdcr_status parse_friction_dir(const tdcr_ynode* step, int n_tension, tdcr_step* st,
                                      char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(step, "friction_direction");
  if (!v) return TDCR_OK;
  if (st->input != TDCR_INPUT_DISPLACEMENT)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                            "%s: a friction direction is given with displacements",
                            tdcr_ynode_path(v));
  return tdcr_ynode_ints(v, n_tension, n_tension, -1, 1, st->friction_dir, NULL, err, err_sz);
}

static tdcr_status parse_loads(const tdcr_ynode* step, int k, const tdcr_robot* r, tdcr_step* st,
                               char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(step, "loads");
  if (!v) return TDCR_OK;
  tdcr_status s = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz);
  if (s) return s;
  if (tdcr_ynode_size(v) > TDCR_MAX_STEP_LOADS)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                            "steps[%d]: too many loads (%d; at most %d per step)", k,
                            tdcr_ynode_size(v), TDCR_MAX_STEP_LOADS);
  int n_max = r ? r->n_disk : TDCR_MAX_DISKS;
  for (int i = 0; i < tdcr_ynode_size(v); i++) {
    const tdcr_ynode* l = tdcr_ynode_item(v, i);
    tdcr_load* ld = &st->load[i];
    const tdcr_ynode* f;
    if ((s = tdcr_ymap_check_keys(l, LOAD_KEYS, err, err_sz)) ||
        (s = model_ymap_int(l, "disk", 1, 1, n_max, &ld->disk, err, err_sz)))
      return s;
    if ((f = tdcr_ynode_get(l, "force")) &&
        (s = model_physicals(f, 3, 3, &MODEL_Q_LOAD_FORCE, ld->force, NULL, err, err_sz)))
      return s;
    if ((f = tdcr_ynode_get(l, "moment")) &&
        (s = model_physicals(f, 3, 3, &MODEL_Q_LOAD_MOMENT, ld->moment, NULL, err, err_sz)))
      return s;
    st->n_load++;
  }
  return TDCR_OK;
}

/* step k (0-based) of the list; *n_tension is the tendon count so far */
static tdcr_status parse_step(const tdcr_ynode* v, int k, const tdcr_robot* r, int* n_tension,
                              tdcr_step* st, char* err, size_t err_sz) {
  tdcr_status s;
  memset(st, 0, sizeof *st);
  st->line = tdcr_ynode_line(v);
  st->col = tdcr_ynode_col(v);
  if ((s = tdcr_ymap_check_keys(v, STEP_KEYS, err, err_sz)) ||
      (s = parse_locks(v, k, r, st, err, err_sz)) ||
      (s = parse_tension(v, r, n_tension, st, err, err_sz)) ||
      (s = parse_friction_dir(v, *n_tension, st, err, err_sz)) ||
      (s = parse_loads(v, k, r, st, err, err_sz)))
    return s;
  return TDCR_OK;
}

/* path: waypoints {tension: [N...], tip: [m x3]} from the previous step's
 * tensions (prev) to this step's; on failure nothing stays allocated */
static int same_tension(const double* a, const double* b, int n) {
  for (int i = 0; i < n; i++)
    if (fabs(a[i] - b[i]) > 1e-9 * (1.0 + fabs(b[i]))) return 0;
  return 1;
}

static tdcr_status parse_waypoints(const tdcr_ynode* v, int k, int n_tension, const double* prev,
                                   const tdcr_step* st, tdcr_path* p, char* err, size_t err_sz) {
  tdcr_status s;
  int n = tdcr_ynode_size(v);
  for (int i = 0; i < n; i++) {
    const tdcr_ynode* w = tdcr_ynode_item(v, i);
    const tdcr_ynode* t;
    double* row = p->tension + (size_t)i * TDCR_MAX_TENDONS;
    if ((s = tdcr_ymap_check_keys(w, WAYPOINT_KEYS, err, err_sz))) return s;
    if (!(t = tdcr_ynode_get(w, "tension"))) return tdcr_ymap_missing(w, "tension", err, err_sz);
    if ((s = model_physicals(t, n_tension, n_tension, &MODEL_Q_FORCE, row, NULL, err, err_sz)))
      return s;
    if ((t = tdcr_ynode_get(w, "tip")) &&
        (s = model_physicals(t, 3, 3, &tdcr_yq_position, p->tip + 3 * i, NULL, err, err_sz)))
      return s;
    if (i == 0 && !same_tension(row, prev, n_tension))
      return tdcr_ynode_error(w, TDCR_EINVAL, err, err_sz,
                              "steps[%d]: a path starts at the %s tensions", k,
                              k ? "previous step's" : "straight start's (zero)");
    if (i == n - 1 && !same_tension(row, st->tension, n_tension))
      return tdcr_ynode_error(w, TDCR_EINVAL, err, err_sz,
                              "steps[%d]: a path ends at the step's own tensions", k);
  }
  return TDCR_OK;
}

static tdcr_status parse_path(const tdcr_ynode* step, int k, int n_tension, const double* prev,
                              int prev_by_displacement, const tdcr_step* st, tdcr_path* p,
                              char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(step, "path");
  if (!v) return TDCR_OK;
  tdcr_status s = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz);
  if (s) return s;
  if (st->input == TDCR_INPUT_DISPLACEMENT || prev_by_displacement)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                            "steps[%d]: a tension path runs between tension-driven steps", k);
  int n = tdcr_ynode_size(v);
  if (n < 2)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                            "steps[%d]: a path has at least two waypoints (got %d)", k, n);
  p->tension = calloc((size_t)n * TDCR_MAX_TENDONS, sizeof(double));
  p->tip = malloc((size_t)n * 3 * sizeof(double));
  if (!p->tension || !p->tip) {
    s = tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "out of memory");
    goto fail;
  }
  for (int i = 0; i < 3 * n; i++) p->tip[i] = (double)NAN;
  if ((s = parse_waypoints(v, k, n_tension, prev, st, p, err, err_sz))) goto fail;
  p->n_point = n;
  return TDCR_OK;
fail:
  tdcr_path_release(p);
  return s;
}

/* ---------------------------------------------------------- document */

/* name, description, robot path, gravity */
static tdcr_status parse_head(const tdcr_ydoc* doc, const tdcr_robot* r, tdcr_sequence* q,
                              char* err, size_t err_sz) {
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  const tdcr_ynode* v;
  const char* text;
  tdcr_status s;
  if ((s = tdcr_ymap_check_keys(root, TOP_KEYS, err, err_sz))) return s;
  if ((v = tdcr_ynode_get(root, "name")) && (s = tdcr_ynode_string(v, &text, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(root, "description")) && (s = tdcr_ynode_string(v, &text, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(root, "robot")) && r && tdcr_ynode_kind(v) == TDCR_YMAPPING) {
    /* an inline robot (lockplan serve), read by the caller into r */
    q->robot_line = tdcr_ynode_line(v);
    q->robot_col = tdcr_ynode_col(v);
  } else if (v) {
    if ((s = tdcr_ynode_string(v, &text, err, err_sz))) return s;
    if (!*text) return tdcr_ynode_error(v, TDCR_EPARSE, err, err_sz, "robot: expected a file path");
    if (!(q->robot_path = tdcr_path_resolve(tdcr_ydoc_name(doc), text)))
      return tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "out of memory");
    q->robot_line = tdcr_ynode_line(v);
    q->robot_col = tdcr_ynode_col(v);
  } else if (!r) {
    /* without a robot from the caller, the file must say which one */
    return tdcr_ymap_missing(root, "robot", err, err_sz);
  }
  if ((v = tdcr_ynode_get(root, "gravity")) &&
      (s = model_physicals(v, 3, 3, &MODEL_Q_GRAVITY, q->gravity, NULL, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(root, "model"))) { /* which model solves it: pcc (default) | cosserat */
    if ((s = tdcr_ynode_string(v, &text, err, err_sz))) return s;
    if (strcmp(text, "pcc") == 0)
      q->model_form = TDCR_MODEL_FORM_PCC;
    else if (strcmp(text, "cosserat") == 0)
      q->model_form = TDCR_MODEL_FORM_COSSERAT;
    else
      return tdcr_ynode_error(v, TDCR_EPARSE, err, err_sz,
                              "model: expected pcc or cosserat, got '%s'", text);
  }
  return TDCR_OK;
}

/* Without a robot from the caller, the file's own (robot:, resolved
 * relative to the file) is loaded here, in the one parse, and owned by the
 * sequence: every loader finds its robot this way (STYLE.md, section 1). */
static tdcr_status load_robot(const tdcr_ydoc* doc, tdcr_sequence* q, char* err, size_t err_sz) {
  char rerr[1024] = "";
  if (!(q->robot = tdcr_robot_load(q->robot_path, rerr, sizeof rerr))) {
    tdcr_ref_error(err, err_sz, tdcr_ydoc_name(doc), q->robot_line, q->robot_col, "robot",
                   q->robot_path, rerr);
    return TDCR_EINVAL;
  }
  return TDCR_OK;
}

static tdcr_status parse_sequence(const tdcr_ydoc* doc, const tdcr_robot* r, tdcr_sequence* q,
                                  char* err, size_t err_sz) {
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  const tdcr_ynode* steps;
  tdcr_status s;
  if ((s = parse_head(doc, r, q, err, err_sz))) return s;
  if (!r && (s = load_robot(doc, q, err, err_sz))) return s;
  if (!r) r = q->robot;
  if (!(steps = tdcr_ynode_get(root, "steps")))
    return tdcr_ymap_missing(root, "steps", err, err_sz);
  if ((s = tdcr_ynode_expect(steps, TDCR_YSEQUENCE, err, err_sz))) return s;
  if (tdcr_ynode_size(steps) == 0)
    return tdcr_ynode_error(steps, TDCR_EINVAL, err, err_sz, "steps: expected at least one step");
  q->step = calloc((size_t)tdcr_ynode_size(steps), sizeof *q->step);
  q->paths = calloc((size_t)tdcr_ynode_size(steps), sizeof *q->paths);
  if (!q->step || !q->paths)
    return tdcr_ynode_error(steps, TDCR_ENOMEM, err, err_sz, "out of memory");
  int n_tension = r ? r->n_tendon : 0;
  static const double ZERO[TDCR_MAX_TENDONS];
  for (int k = 0; k < tdcr_ynode_size(steps); k++) {
    tdcr_step* st = &q->step[k];
    const tdcr_ynode* v = tdcr_ynode_item(steps, k);
    if ((s = parse_step(v, k, r, &n_tension, st, err, err_sz)) ||
        (s = parse_path(v, k, n_tension, k ? q->step[k - 1].tension : ZERO,
                        k ? q->step[k - 1].input == TDCR_INPUT_DISPLACEMENT : 0, st, &q->paths[k],
                        err, err_sz)))
      return s;
    memcpy(st->gravity, q->gravity, sizeof st->gravity);
    q->n_step++;
  }
  return TDCR_OK;
}

/* The sequence of a document; NULL with a message. */
static tdcr_sequence* sequence_from_doc(const tdcr_ydoc* doc, const tdcr_robot* r, char* err,
                                        size_t err_sz) {
  tdcr_sequence* q = calloc(1, sizeof *q);
  if (!q) {
    tdcr_errf(TDCR_ENOMEM, err, err_sz, "%s: out of memory", tdcr_ydoc_name(doc));
    goto fail;
  }
  if (parse_sequence(doc, r, q, err, err_sz)) goto fail;
  if (!r) r = q->robot;
  if (r && tdcr_sequence_check(q, r, err, err_sz)) goto fail;
  return q;
fail:
  tdcr_sequence_destroy(q);
  return NULL;
}

tdcr_sequence* tdcr_sequence_load(const char* path, const tdcr_robot* r, char* err, size_t err_sz) {
  return tdcr_sequence_load_limited(path, r, NULL, err, err_sz);
}

tdcr_sequence* tdcr_sequence_load_limited(const char* path, const tdcr_robot* r,
                                          const tdcr_input_limits* lim, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_sequence* q = NULL;
  tdcr_yopts o;
  tdcr_yopts_from_limits(lim, &o);
  if (tdcr_ydoc_load_opts(path, &o, &doc, err, err_sz)) goto fail;
  if (!(q = sequence_from_doc(doc, r, err, err_sz))) goto fail;
  if (!(q->path = tdcr_strdup(path))) {
    tdcr_errf(TDCR_ENOMEM, err, err_sz, "%s: out of memory", path);
    goto fail;
  }
  tdcr_ydoc_destroy(doc);
  return q;
fail:
  tdcr_sequence_destroy(q);
  tdcr_ydoc_destroy(doc);
  return NULL;
}

tdcr_sequence* tdcr_sequence_load_string(const char* yaml, const char* name, const tdcr_robot* r,
                                         char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_sequence* q = NULL;
  if (!tdcr_ydoc_load_string(yaml, name, &doc, err, err_sz))
    q = sequence_from_doc(doc, r, err, err_sz);
  tdcr_ydoc_destroy(doc);
  return q;
}

/* -------------------------------------------------------------- check */

/* "[FILE:]LINE: steps[K]: message", K 0-based (what a loaded step still knows) */
#define BAD(...)                                                                               \
  do {                                                                                         \
    char msg_[256];                                                                            \
    snprintf(msg_, sizeof msg_, __VA_ARGS__);                                                  \
    if (s->path && st->line)                                                                   \
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s:%d: steps[%d]: %s", s->path, st->line, k, \
                       msg_);                                                                  \
    if (st->line)                                                                              \
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "line %d: steps[%d]: %s", st->line, k, msg_); \
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "steps[%d]: %s", k, msg_);                      \
  } while (0)

static int finite3(const double* v) {
  return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

static tdcr_status check_step(const tdcr_sequence* s, int k, const tdcr_robot* r, char* err,
                              size_t err_sz) {
  const tdcr_step* st = &s->step[k];
  if (st->n_lock < 1) BAD("at least one lock must be engaged");
  if (st->n_lock > TDCR_MAX_LOCKS) BAD("too many locks (%d)", st->n_lock);
  for (int i = 0; i < st->n_lock; i++) {
    if (!tdcr_robot_has_lock(r, st->lock[i])) BAD("disk %d has no locking mechanism", st->lock[i]);
    if (i > 0 && st->lock[i] <= st->lock[i - 1])
      BAD("locks must be strictly ascending (%d after %d)", st->lock[i], st->lock[i - 1]);
  }
  for (int t = 0; t < TDCR_MAX_TENDONS; t++) {
    double x = st->tension[t];
    if (t < r->n_tendon && !(x >= 0.0 && isfinite(x)))
      BAD("tension of tendon %d must be finite and >= 0 N (got %g)", t + 1, x);
    if (t >= r->n_tendon && x != 0.0)
      BAD("tension given for tendon %d, but the robot has %d tendons", t + 1, r->n_tendon);
  }
  if (st->n_load < 0 || st->n_load > TDCR_MAX_STEP_LOADS)
    BAD("load count must be in 0..%d (got %d)", TDCR_MAX_STEP_LOADS, st->n_load);
  for (int i = 0; i < st->n_load; i++) {
    const tdcr_load* l = &st->load[i];
    if (l->disk < 1 || l->disk > r->n_disk)
      BAD("load %d: disk %d is not in 1..%d", i + 1, l->disk, r->n_disk);
    if (!finite3(l->force) || !finite3(l->moment)) BAD("load %d is not finite", i + 1);
  }
  if (!finite3(st->gravity)) BAD("gravity is not finite");
  if (st->input != TDCR_INPUT_TENSION && st->input != TDCR_INPUT_DISPLACEMENT)
    BAD("input must be tensions or displacements (got %d)", st->input);
  for (int t = 0; st->input == TDCR_INPUT_DISPLACEMENT && t < TDCR_MAX_TENDONS; t++) {
    double x = st->displacement[t];
    if (t < r->n_tendon && !(isfinite(x) && fabs(x) <= r->length))
      BAD("displacement of tendon %d must be finite and within the robot's length %g m (got %g)",
          t + 1, r->length, x);
    if (t >= r->n_tendon && x != 0.0)
      BAD("displacement given for tendon %d, but the robot has %d tendons", t + 1, r->n_tendon);
  }
  for (int t = 0; t < TDCR_MAX_TENDONS; t++) {
    int f = st->friction_dir[t];
    if (f < -1 || f > 1 || (f != 0 && st->input != TDCR_INPUT_DISPLACEMENT) ||
        (f != 0 && t >= r->n_tendon))
      BAD("friction direction of tendon %d must be -1, 0 or 1, with displacements (got %d)", t + 1,
          f);
  }
  return TDCR_OK;
}

#undef BAD

tdcr_status tdcr_sequence_check(const tdcr_sequence* s, const tdcr_robot* r, char* err,
                                size_t err_sz) {
  if (s->n_step < 1 || !s->step)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s%sthe sequence has no steps",
                     s->path ? s->path : "", s->path ? ": " : "");
  for (int k = 0; k < s->n_step; k++) {
    tdcr_status st = check_step(s, k, r, err, err_sz);
    if (st) return st;
  }
  return TDCR_OK;
}

/* ------------------------------------------------------- steps of other files */

tdcr_status tdcr_steps_read(const tdcr_ynode* steps, const tdcr_robot* r, const double gravity[3],
                            tdcr_step* out, int max_step, int* n_out, char* err, size_t err_sz) {
  tdcr_status s = tdcr_ynode_expect(steps, TDCR_YSEQUENCE, err, err_sz);
  if (s) return s;
  int n = tdcr_ynode_size(steps), n_tension = r->n_tendon;
  if (n == 0)
    return tdcr_ynode_error(steps, TDCR_EINVAL, err, err_sz, "%s: expected at least one step",
                            tdcr_ynode_path(steps));
  if (n > max_step)
    return tdcr_ynode_error(steps, TDCR_EINVAL, err, err_sz, "%s: at most %d steps (got %d)",
                            tdcr_ynode_path(steps), max_step, n);
  for (int k = 0; k < n; k++) {
    const tdcr_ynode* v = tdcr_ynode_item(steps, k);
    const tdcr_ynode* p;
    if ((s = parse_step(v, k, r, &n_tension, &out[k], err, err_sz))) return s;
    if ((p = tdcr_ynode_get(v, "path")))
      return tdcr_ynode_error(p, TDCR_EPARSE, err, err_sz, "%s: a tension path is not allowed here",
                              tdcr_ynode_path(p));
    memcpy(out[k].gravity, gravity, sizeof out[k].gravity);
  }
  *n_out = n;
  return TDCR_OK;
}

tdcr_robot* tdcr_sequence_take_robot(tdcr_sequence* s) {
  tdcr_robot* r = s->robot;
  s->robot = NULL;
  return r;
}
