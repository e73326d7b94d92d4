/* goal_io.c: reading and checking goal files (configs/goals/README.md).
 *
 * A goal names its robot (a path relative to the goal file) and says what
 * is wanted: target terms (disk positions, tip direction, portion bends)
 * with tolerances, a stiffness objective, limits on the plan and search
 * settings. It is read with the model's YAML document API (only model/
 * calls libyaml), so every error is "FILE:LINE:COL: PATH: message".
 * Degrees are converted to radians here, once. When the caller passes the
 * robot, robot-dependent checks (disk ranges, mechanisms, tendon counts)
 * run while the node positions are known; tdcr_goal_check repeats them on
 * a loaded goal without positions. Unset robot-dependent limits are marked
 * (n_mechanism 0, n_tension_max 0) and filled by the check.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "search_internal.h"

#define DEG (TDCR_PI / 180.0)

static const char* const TOP_KEYS[] = {"name",      "description", "robot",  "gravity", "loads",
                                       "target",    "stiffness",   "limits", "search",  "obstacles",
                                       "clearance", "workspace",   "model",  NULL};
static const char* const TARGET_KEYS[] = {"disks",     "tip_direction", "portions",
                                          "tolerance", "tolerance_deg", NULL};
static const char* const DISK_KEYS[] = {"disk", "position", NULL};
static const char* const PORTION_KEYS[] = {"from", "to", "bend_deg", "plane_deg", NULL};
static const char* const STIFF_KEYS[] = {"objective", "measure", "cmi_min", "cmi_max", NULL};
static const char* const LIMIT_KEYS[] = {"mechanisms",    "steps",     "tension_max",
                                         "allow_release", "full_lock", NULL};
static const char* const SEARCH_KEYS[] = {"seed",       "time_limit_s", "beam_width", "refine",
                                          "max_solves", "exhaustive",   "multistart", NULL};
static const char* const LOAD_KEYS[] = {"disk", "force", "moment", NULL};

/* Plausible goal quantities (configs/goals/README.md, "Plausible values"),
 * beside the robot's shared ones (gravity, loads, tensions: model/plausible.c).
 * A target position or a tolerance in mm falls outside them and is said to
 * look like one. With the robot, a target further from the base than twice
 * the robot's length, and a tolerance not below that length, are refused
 * too: neither asks for a shape. */
#define Q_POSITION tdcr_yq_position /* shared with studies and measurements */
#define Q_TOLERANCE tdcr_yq_tolerance
#define Q_TOLERANCE_DEG tdcr_yq_tolerance_deg
static const tdcr_yquantity Q_BEND_DEG = {{0.0, 180.0, 0}, "deg", 0.0, NULL};
static const tdcr_yquantity Q_PLANE_DEG = {{-360.0, 360.0, 0}, "deg", 0.0, NULL};
/* the CMIs of robots from a 1 mm catheter to a metre-scale arm; cmi3 given
 * in mm^3/N^3 is 1e9 times its SI value (cmi6 has no length unit in it) */
static const tdcr_yquantity Q_CMI6 = {{0.0, 1e20, 0}, "rad^3/N^6", 0.0, NULL};
static const tdcr_yquantity Q_CMI3 = {{0.0, 1e6, 0}, "m^3/N^3", 1e-9, "mm^3/N^3"};

void tdcr_goal_destroy(tdcr_goal* g) {
  if (!g) return;
  free(g->path);
  free(g->robot_path);
  free(g->name);
  free(g->description);
  tdcr_scene_destroy(g->scene);
  tdcr_robot_destroy(g->robot);
  free(g);
}

tdcr_robot* tdcr_goal_take_robot(tdcr_goal* g) {
  tdcr_robot* r = g->robot;
  g->robot = NULL;
  return r;
}

const char* tdcr_objective_name(tdcr_objective o) {
  switch (o) {
    case TDCR_OBJECTIVE_MIN_CMI:
      return "min_cmi";
    case TDCR_OBJECTIVE_MAX_CMI:
      return "max_cmi";
    case TDCR_OBJECTIVE_RANGE:
      return "range";
    default:
      return "none";
  }
}

const char* tdcr_measure_name(tdcr_cmi_measure m) {
  return m == TDCR_MEASURE_CMI3 ? "cmi3" : "cmi6";
}

/* The mapping under key (NULL when absent), with only allowed keys. */
static tdcr_status sub_map(const tdcr_ynode* map, const char* key, const char* const* allowed,
                           const tdcr_ynode** out, char* err, size_t err_sz) {
  *out = tdcr_ynode_get(map, key);
  if (!*out) return TDCR_OK;
  return tdcr_ymap_check_keys(*out, allowed, err, err_sz);
}

/* ------------------------------------------------------------ target */

static tdcr_status parse_disks(const tdcr_ynode* v, const tdcr_robot* r, tdcr_goal* g, char* err,
                               size_t err_sz) {
  tdcr_status s = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz);
  if (s) return s;
  if (tdcr_ynode_size(v) > TDCR_GOAL_MAX_DISKS)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: at most %d disk targets",
                            tdcr_ynode_path(v), TDCR_GOAL_MAX_DISKS);
  int n_max = r ? r->n_disk : TDCR_MAX_DISKS;
  for (int i = 0; i < tdcr_ynode_size(v); i++) {
    const tdcr_ynode* it = tdcr_ynode_item(v, i);
    tdcr_target_disk* t = &g->disk[i];
    const tdcr_ynode *dn, *pn;
    if ((s = tdcr_ymap_check_keys(it, DISK_KEYS, err, err_sz))) return s;
    if (!(dn = tdcr_ynode_get(it, "disk"))) return tdcr_ymap_missing(it, "disk", err, err_sz);
    if (!(pn = tdcr_ynode_get(it, "position")))
      return tdcr_ymap_missing(it, "position", err, err_sz);
    if ((s = tdcr_ynode_int(dn, 1, n_max, &t->disk, err, err_sz)) ||
        (s = tdcr_ynode_quantities(pn, 3, 3, &Q_POSITION, t->position, NULL, err, err_sz)))
      return s;
    double dist = tdcr_norm3(t->position);
    if (r && dist > 2.0 * r->length) {
      char hint[96] = "";
      /* in mm, a point of the robot's size (not one right at the base) */
      if (dist * 1e-3 <= 2.0 * r->length && dist * 1e-3 >= 0.05 * r->length)
        snprintf(hint, sizeof hint, "; it looks like a position in mm: %g m from the base?",
                 dist * 1e-3);
      return tdcr_ynode_error(pn, TDCR_EINVAL, err, err_sz,
                              "%s: %g m from the base is outside the plausible range [0, %g] m "
                              "(twice the robot's length)%s",
                              tdcr_ynode_path(pn), dist, 2.0 * r->length, hint);
    }
    for (int j = 0; j < i; j++)
      if (g->disk[j].disk == t->disk)
        return tdcr_ynode_error(dn, TDCR_EINVAL, err, err_sz, "%s: disk %d has two targets",
                                tdcr_ynode_path(dn), t->disk);
    g->n_disk++;
  }
  return TDCR_OK;
}

static tdcr_status parse_portions(const tdcr_ynode* v, const tdcr_robot* r, tdcr_goal* g, char* err,
                                  size_t err_sz) {
  tdcr_status s = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz);
  if (s) return s;
  if (tdcr_ynode_size(v) > TDCR_GOAL_MAX_PORTIONS)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: at most %d portion targets",
                            tdcr_ynode_path(v), TDCR_GOAL_MAX_PORTIONS);
  int n_max = r ? r->n_disk : TDCR_MAX_DISKS;
  for (int i = 0; i < tdcr_ynode_size(v); i++) {
    const tdcr_ynode* it = tdcr_ynode_item(v, i);
    tdcr_target_portion* t = &g->portion[i];
    const tdcr_ynode *fn, *tn, *bn, *pn;
    double bend = 0.0, plane = 0.0;
    if ((s = tdcr_ymap_check_keys(it, PORTION_KEYS, err, err_sz))) return s;
    if (!(fn = tdcr_ynode_get(it, "from"))) return tdcr_ymap_missing(it, "from", err, err_sz);
    if (!(tn = tdcr_ynode_get(it, "to"))) return tdcr_ymap_missing(it, "to", err, err_sz);
    if (!(bn = tdcr_ynode_get(it, "bend_deg")))
      return tdcr_ymap_missing(it, "bend_deg", err, err_sz);
    if ((s = tdcr_ynode_int(fn, 0, n_max - 1, &t->from, err, err_sz)) ||
        (s = tdcr_ynode_int(tn, 1, n_max, &t->to, err, err_sz)) ||
        (s = tdcr_ynode_quantity(bn, &Q_BEND_DEG, &bend, err, err_sz)))
      return s;
    if ((pn = tdcr_ynode_get(it, "plane_deg")) &&
        (s = tdcr_ynode_quantity(pn, &Q_PLANE_DEG, &plane, err, err_sz)))
      return s;
    if (t->to <= t->from)
      return tdcr_ynode_error(tn, TDCR_EINVAL, err, err_sz,
                              "%s: must be greater than 'from' (%d), got %d", tdcr_ynode_path(tn),
                              t->from, t->to);
    t->bend = bend * DEG;
    t->plane = plane * DEG;
    g->n_portion++;
  }
  return TDCR_OK;
}

static tdcr_status parse_target(const tdcr_ynode* root, const tdcr_robot* r, tdcr_goal* g,
                                char* err, size_t err_sz) {
  const tdcr_ynode *t, *v;
  tdcr_status s;
  double deg = g->tolerance_angle / DEG;
  if ((s = sub_map(root, "target", TARGET_KEYS, &t, err, err_sz))) return s;
  if (!t) return tdcr_ymap_missing(root, "target", err, err_sz);
  if ((v = tdcr_ynode_get(t, "disks")) && (s = parse_disks(v, r, g, err, err_sz))) return s;
  if ((v = tdcr_ynode_get(t, "portions")) && (s = parse_portions(v, r, g, err, err_sz))) return s;
  if ((v = tdcr_ynode_get(t, "tip_direction"))) {
    if ((s = tdcr_ynode_doubles(v, 3, 3, NULL, g->tip_direction, NULL, err, err_sz))) return s;
    double n = tdcr_norm3(g->tip_direction);
    if (!(n > 1e-9))
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: expected a nonzero vector",
                              tdcr_ynode_path(v));
    for (int c = 0; c < 3; c++) g->tip_direction[c] /= n;
    g->has_tip_direction = 1;
  }
  if ((v = tdcr_ynode_get(t, "tolerance"))) {
    if ((s = tdcr_ynode_quantity(v, &Q_TOLERANCE, &g->tolerance, err, err_sz))) return s;
    if (r && !(g->tolerance < r->length))
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                              "%s: %g m is outside the plausible range [1e-06, %g) m (below the "
                              "robot's length: every shape would be within it)",
                              tdcr_ynode_path(v), g->tolerance, r->length);
  }
  if ((v = tdcr_ynode_get(t, "tolerance_deg"))) {
    if ((s = tdcr_ynode_quantity(v, &Q_TOLERANCE_DEG, &deg, err, err_sz))) return s;
    g->tolerance_angle = deg * DEG;
  }
  if (g->n_disk + g->n_portion + g->has_tip_direction == 0)
    return tdcr_ynode_error(t, TDCR_EPARSE, err, err_sz,
                            "%s: expected at least one of 'disks', 'tip_direction', 'portions'",
                            tdcr_ynode_path(t));
  return TDCR_OK;
}

/* ------------------------------------------------------------ other blocks */

static tdcr_status parse_stiffness(const tdcr_ynode* root, tdcr_goal* g, char* err, size_t err_sz) {
  const tdcr_ynode *m, *v, *lo = NULL;
  const char* text;
  tdcr_status s;
  if ((s = sub_map(root, "stiffness", STIFF_KEYS, &m, err, err_sz)) || !m) return s;
  if ((v = tdcr_ynode_get(m, "objective"))) {
    if ((s = tdcr_ynode_string(v, &text, err, err_sz))) return s;
    if (strcmp(text, "none") == 0) {
      g->objective = TDCR_OBJECTIVE_NONE;
    } else if (strcmp(text, "min_cmi") == 0) {
      g->objective = TDCR_OBJECTIVE_MIN_CMI;
    } else if (strcmp(text, "max_cmi") == 0) {
      g->objective = TDCR_OBJECTIVE_MAX_CMI;
    } else if (strcmp(text, "range") == 0) {
      g->objective = TDCR_OBJECTIVE_RANGE;
    } else {
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                              "%s: expected min_cmi, max_cmi, range or none, got \"%s\"",
                              tdcr_ynode_path(v), text);
    }
  }
  if ((v = tdcr_ynode_get(m, "measure"))) {
    if ((s = tdcr_ynode_string(v, &text, err, err_sz))) return s;
    if (strcmp(text, "cmi6") == 0) {
      g->measure = TDCR_MEASURE_CMI6;
    } else if (strcmp(text, "cmi3") == 0) {
      g->measure = TDCR_MEASURE_CMI3;
    } else {
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: expected cmi6 or cmi3, got \"%s\"",
                              tdcr_ynode_path(v), text);
    }
  }
  /* the bounds are in the measure's SI unit */
  const tdcr_yquantity* q = g->measure == TDCR_MEASURE_CMI3 ? &Q_CMI3 : &Q_CMI6;
  if ((lo = tdcr_ynode_get(m, "cmi_min")) &&
      (s = tdcr_ynode_quantity(lo, q, &g->cmi_min, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "cmi_max"))) {
    if ((s = tdcr_ynode_quantity(v, q, &g->cmi_max, err, err_sz))) return s;
    if (!(g->cmi_max > 0.0))
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: expected a bound > 0 %s, got %s",
                              tdcr_ynode_path(v), q->unit, tdcr_ynode_text(v));
    if (g->cmi_max < g->cmi_min)
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: %g is below cmi_min (%g)",
                              tdcr_ynode_path(v), g->cmi_max, g->cmi_min);
  }
  return TDCR_OK;
}

static tdcr_status parse_mechanisms(const tdcr_ynode* v, const tdcr_robot* r, tdcr_goal* g,
                                    char* err, size_t err_sz) {
  int n_max = r ? r->n_disk : TDCR_MAX_DISKS;
  tdcr_status s =
      tdcr_ynode_ints(v, 1, TDCR_MAX_LOCKS, 0, n_max, g->mechanism, &g->n_mechanism, err, err_sz);
  if (s) return s;
  for (int i = 0; i < g->n_mechanism; i++) {
    const tdcr_ynode* it = tdcr_ynode_item(v, i);
    for (int j = 0; j < i; j++)
      if (g->mechanism[j] == g->mechanism[i])
        return tdcr_ynode_error(it, TDCR_EINVAL, err, err_sz, "%s: disk %d is listed twice",
                                tdcr_ynode_path(it), g->mechanism[i]);
    if (r && !tdcr_robot_has_lock(r, g->mechanism[i]))
      return tdcr_ynode_error(it, TDCR_EINVAL, err, err_sz,
                              "%s: disk %d has no locking mechanism on robot %s",
                              tdcr_ynode_path(it), g->mechanism[i], r->path ? r->path : "");
  }
  tdcr_sort_ints(g->mechanism, g->n_mechanism);
  return TDCR_OK;
}

static tdcr_status parse_tension_max(const tdcr_ynode* v, const tdcr_robot* r, tdcr_goal* g,
                                     char* err, size_t err_sz) {
  tdcr_status s;
  if (tdcr_ynode_kind(v) == TDCR_YSCALAR) {
    double t;
    if ((s = tdcr_ynode_quantity(v, &tdcr_yq_force, &t, err, err_sz))) return s;
    for (int k = 0; k < TDCR_MAX_TENDONS; k++) g->tension_max[k] = t;
    g->n_tension_max = -1;
    return TDCR_OK;
  }
  int lo = r ? r->n_tendon : 1, hi = r ? r->n_tendon : TDCR_MAX_TENDONS, n = 0;
  double t[TDCR_MAX_TENDONS];
  if ((s = tdcr_ynode_quantities(v, lo, hi, &tdcr_yq_force, t, &n, err, err_sz))) return s;
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) g->tension_max[k] = k < n ? t[k] : 0.0;
  g->n_tension_max = n;
  return TDCR_OK;
}

/* where node is, into *line, *col */
static void at(const tdcr_ynode* n, int* line, int* col) {
  *line = tdcr_ynode_line(n);
  *col = tdcr_ynode_col(n);
}

static tdcr_status parse_limits(const tdcr_ynode* root, const tdcr_robot* r, tdcr_goal* g,
                                char* err, size_t err_sz) {
  const tdcr_ynode *m, *v;
  tdcr_status s;
  if ((s = sub_map(root, "limits", LIMIT_KEYS, &m, err, err_sz)) || !m) return s;
  at(m, &g->size_line, &g->size_col);
  g->size_key = "limits";
  if ((v = tdcr_ynode_get(m, "steps"))) {
    at(v, &g->size_line, &g->size_col);
    g->size_key = "limits.steps";
  }
  if ((v = tdcr_ynode_get(m, "mechanisms")) && (s = parse_mechanisms(v, r, g, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "steps")) &&
      (s = tdcr_ynode_int(v, 1, TDCR_PLAN_MAX_STEPS, &g->max_steps, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "tension_max")) && (s = parse_tension_max(v, r, g, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "allow_release")) &&
      (s = tdcr_ynode_bool(v, &g->allow_release, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "full_lock")) && (s = tdcr_ynode_bool(v, &g->full_lock, err, err_sz)))
    return s;
  return TDCR_OK;
}

static tdcr_status parse_search(const tdcr_ynode* root, tdcr_goal* g, char* err, size_t err_sz) {
  const tdcr_ynode *m, *v;
  tdcr_status s;
  int seed = 0;
  if ((s = sub_map(root, "search", SEARCH_KEYS, &m, err, err_sz)) || !m) return s;
  /* limits.steps, when given, stays what sets the size */
  int by_steps = tdcr_ynode_get(tdcr_ynode_get(root, "limits"), "steps") != NULL;
  if (!by_steps && (v = tdcr_ynode_get(m, "beam_width"))) {
    at(v, &g->size_line, &g->size_col);
    g->size_key = "search.beam_width";
  }
  if (!by_steps && (v = tdcr_ynode_get(m, "exhaustive"))) {
    at(v, &g->size_line, &g->size_col);
    g->size_key = "search.exhaustive";
  }
  if ((v = tdcr_ynode_get(m, "max_solves"))) at(v, &g->solves_line, &g->solves_col);
  if ((v = tdcr_ynode_get(m, "seed"))) {
    if ((s = tdcr_ynode_int(v, 0, INT_MAX, &seed, err, err_sz))) return s;
    g->seed = (unsigned long)seed;
  }
  if ((v = tdcr_ynode_get(m, "time_limit_s")) &&
      (s = tdcr_ynode_quantity(v, &tdcr_yq_time, &g->time_limit_s, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "beam_width")) &&
      (s = tdcr_ynode_int(v, 1, 10000, &g->beam_width, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "refine")) &&
      (s = tdcr_ynode_int(v, 1, 10000, &g->refine, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "max_solves")) &&
      (s = tdcr_ynode_int(v, 1, INT_MAX, &g->max_solves, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "exhaustive")) &&
      (s = tdcr_ynode_bool(v, &g->exhaustive, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(m, "multistart")) &&
      (s = tdcr_ynode_int(v, 1, 64, &g->multistart, err, err_sz)))
    return s;
  return TDCR_OK;
}

static tdcr_status parse_loads(const tdcr_ynode* root, const tdcr_robot* r, tdcr_goal* g, char* err,
                               size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(root, "loads");
  if (!v) return TDCR_OK;
  tdcr_status s = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz);
  if (s) return s;
  if (tdcr_ynode_size(v) > TDCR_MAX_STEP_LOADS)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "loads: at most %d loads",
                            TDCR_MAX_STEP_LOADS);
  int n_max = r ? r->n_disk : TDCR_MAX_DISKS;
  for (int i = 0; i < tdcr_ynode_size(v); i++) {
    const tdcr_ynode *it = tdcr_ynode_item(v, i), *f;
    tdcr_load* ld = &g->load[i];
    if ((s = tdcr_ymap_check_keys(it, LOAD_KEYS, err, err_sz))) return s;
    if (!(f = tdcr_ynode_get(it, "disk"))) return tdcr_ymap_missing(it, "disk", err, err_sz);
    if ((s = tdcr_ynode_int(f, 1, n_max, &ld->disk, err, err_sz))) return s;
    if ((f = tdcr_ynode_get(it, "force")) &&
        (s = tdcr_ynode_quantities(f, 3, 3, &tdcr_yq_load_force, ld->force, NULL, err, err_sz)))
      return s;
    if ((f = tdcr_ynode_get(it, "moment")) &&
        (s = tdcr_ynode_quantities(f, 3, 3, &tdcr_yq_load_moment, ld->moment, NULL, err, err_sz)))
      return s;
    g->n_load++;
  }
  return TDCR_OK;
}

static tdcr_status parse_head(const tdcr_ydoc* doc, const tdcr_robot* r, tdcr_goal* g, char* err,
                              size_t err_sz) {
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  const tdcr_ynode* v;
  const char* text;
  tdcr_status s;
  if ((s = tdcr_ynode_expect(root, TDCR_YMAPPING, err, err_sz)) ||
      (s = tdcr_ymap_check_keys(root, TOP_KEYS, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(root, "name"))) {
    if ((s = tdcr_ynode_string(v, &text, err, err_sz))) return s;
    if (!(g->name = tdcr_strdup(text)))
      return tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "no memory");
  }
  if ((v = tdcr_ynode_get(root, "description"))) {
    if ((s = tdcr_ynode_string(v, &text, err, err_sz))) return s;
    if (!(g->description = tdcr_strdup(text)))
      return tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "no memory");
  }
  /* robot: may be left out when the caller brings the robot (--robot, or
   * Python's robot=); robot_path is then NULL and the caller says so */
  if ((v = tdcr_ynode_get(root, "robot"))) {
    g->robot_line = tdcr_ynode_line(v);
    g->robot_col = tdcr_ynode_col(v);
  }
  if (v && r && tdcr_ynode_kind(v) == TDCR_YMAPPING) {
    /* an inline robot (lockplan serve), read by the caller into r */
  } else if (v) {
    if ((s = tdcr_ynode_string(v, &text, err, err_sz))) return s;
    if (!*text) return tdcr_ynode_error(v, TDCR_EPARSE, err, err_sz, "robot: expected a file path");
    if (!(g->robot_path = tdcr_path_resolve(tdcr_ydoc_name(doc), text)))
      return tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "out of memory");
  }
  if ((v = tdcr_ynode_get(root, "gravity")) &&
      (s = tdcr_ynode_quantities(v, 3, 3, &tdcr_yq_gravity, g->gravity, NULL, err, err_sz)))
    return s;
  /* the model the found plan is reported with: pcc (default) | cosserat
     (the search itself runs on the PCC model; configs/goals/README.md) */
  if ((v = tdcr_ynode_get(root, "model"))) {
    if ((s = tdcr_ynode_string(v, &text, err, err_sz))) return s;
    if (strcmp(text, "pcc") == 0)
      g->model_form = TDCR_MODEL_FORM_PCC;
    else if (strcmp(text, "cosserat") == 0)
      g->model_form = TDCR_MODEL_FORM_COSSERAT;
    else
      return tdcr_ynode_error(v, TDCR_EPARSE, err, err_sz,
                              "model: expected pcc or cosserat, got '%s'", text);
  }
  return TDCR_OK;
}

static void set_defaults(tdcr_goal* g) {
  memset(g, 0, sizeof *g);
  g->tolerance = 0.002;
  g->tolerance_angle = 2.0 * DEG;
  g->objective = TDCR_OBJECTIVE_NONE;
  g->measure = TDCR_MEASURE_CMI6;
  g->cmi_min = 0.0;
  g->cmi_max = HUGE_VAL;
  g->max_steps = 3;
  g->seed = 1;
  g->time_limit_s = 10.0;
  g->beam_width = 8;
  g->refine = 8;
  g->max_solves = 20000;
  g->full_lock = 1;
  g->multistart = 4;
  g->solves_line = g->solves_col = g->size_line = g->size_col = 1;
  g->size_key = "goal";
}

/* The goal of a document. Without a robot from the caller, the file's own
 * (robot:) is loaded here, in the one parse, and owned by the goal, unless
 * own_robot is 0 (a caller that checks the terms against its own robot). */
static tdcr_goal* goal_from_doc(const tdcr_ydoc* doc, const tdcr_robot* r, int own_robot, char* err,
                                size_t err_sz) {
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  tdcr_goal* g = malloc(sizeof *g);
  if (!g) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: out of memory", tdcr_ydoc_name(doc));
    return NULL;
  }
  set_defaults(g);
  if (parse_head(doc, r, g, err, err_sz)) goto fail;
  if (!r && own_robot && g->robot_path) {
    char rerr[1024] = "";
    if (!(g->robot = tdcr_robot_load(g->robot_path, rerr, sizeof rerr))) {
      tdcr_ref_error(err, err_sz, tdcr_ydoc_name(doc), g->robot_line, g->robot_col, "robot",
                     g->robot_path, rerr);
      goto fail;
    }
    r = g->robot;
  }
  if (parse_loads(root, r, g, err, err_sz) || parse_target(root, r, g, err, err_sz) ||
      parse_stiffness(root, g, err, err_sz) || parse_limits(root, r, g, err, err_sz) ||
      parse_search(root, g, err, err_sz))
    goto fail;
  /* the scene of the tension paths (planner/scene.c) */
  if ((tdcr_ynode_get(root, "obstacles") || tdcr_ynode_get(root, "workspace") ||
       tdcr_ynode_get(root, "clearance")) &&
      tdcr_scene_parse(root, &g->scene, err, err_sz))
    goto fail;
  if (r && tdcr_goal_check(g, r, err, err_sz)) goto fail;
  return g;
fail:
  tdcr_goal_destroy(g);
  return NULL;
}

tdcr_goal* tdcr_goal_load(const char* path, const tdcr_robot* r, char* err, size_t err_sz) {
  return tdcr_goal_load_limited(path, r, NULL, err, err_sz);
}

tdcr_goal* tdcr_goal_load_limited(const char* path, const tdcr_robot* r,
                                  const tdcr_input_limits* lim, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_goal* g = NULL;
  tdcr_yopts o;
  tdcr_yopts_from_limits(lim, &o);
  if (tdcr_ydoc_load_opts(path, &o, &doc, err, err_sz)) goto fail;
  if (!(g = goal_from_doc(doc, r, 1, err, err_sz))) goto fail;
  if (!(g->path = tdcr_strdup(path))) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: out of memory", path);
    goto fail;
  }
  tdcr_ydoc_destroy(doc);
  return g;
fail:
  tdcr_goal_destroy(g);
  tdcr_ydoc_destroy(doc);
  return NULL;
}

tdcr_goal* tdcr_goal_load_unchecked(const char* path, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_goal* g = NULL;
  if (tdcr_ydoc_load(path, &doc, err, err_sz)) goto fail;
  if (!(g = goal_from_doc(doc, NULL, 0, err, err_sz))) goto fail;
  if (!(g->path = tdcr_strdup(path))) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: out of memory", path);
    goto fail;
  }
  tdcr_ydoc_destroy(doc);
  return g;
fail:
  tdcr_goal_destroy(g);
  tdcr_ydoc_destroy(doc);
  return NULL;
}

tdcr_goal* tdcr_goal_load_unchecked_string(const char* yaml, const char* name, char* err,
                                           size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_goal* g = NULL;
  if (!tdcr_ydoc_load_string(yaml, name, &doc, err, err_sz))
    g = goal_from_doc(doc, NULL, 0, err, err_sz);
  tdcr_ydoc_destroy(doc);
  return g;
}

tdcr_goal* tdcr_goal_load_string(const char* yaml, const char* name, const tdcr_robot* r, char* err,
                                 size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_goal* g = NULL;
  if (!tdcr_ydoc_load_string(yaml, name, &doc, err, err_sz))
    g = goal_from_doc(doc, r, 1, err, err_sz);
  tdcr_ydoc_destroy(doc);
  return g;
}

/* ------------------------------------------------------------ check */

tdcr_status tdcr_goal_check(tdcr_goal* g, const tdcr_robot* r, char* err, size_t err_sz) {
  const char* f = g->path ? g->path : "goal";
  int n = r->n_disk;
  for (int i = 0; i < g->n_disk; i++) {
    if (g->disk[i].disk < 1 || g->disk[i].disk > n)
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: target.disks[%d]: disk %d is not in 1..%d", f,
                       i, g->disk[i].disk, n);
    double dist = tdcr_norm3(g->disk[i].position);
    if (dist > 2.0 * r->length)
      return tdcr_errf(TDCR_EINVAL, err, err_sz,
                       "%s: target.disks[%d].position: %g m from the base is outside the "
                       "plausible range [0, %g] m (twice the robot's length)",
                       f, i, dist, 2.0 * r->length);
  }
  if (!(g->tolerance < r->length))
    return tdcr_errf(TDCR_EINVAL, err, err_sz,
                     "%s: target.tolerance: %g m is outside the plausible range [1e-06, %g) m "
                     "(below the robot's length)",
                     f, g->tolerance, r->length);
  for (int i = 0; i < g->n_portion; i++) {
    const tdcr_target_portion* p = &g->portion[i];
    if (p->from < 0 || p->to > n || p->from >= p->to)
      return tdcr_errf(TDCR_EINVAL, err, err_sz,
                       "%s: target.portions[%d]: %d..%d is not a stretch of 0..%d", f, i, p->from,
                       p->to, n);
  }
  for (int i = 0; i < g->n_load; i++)
    if (g->load[i].disk < 1 || g->load[i].disk > n)
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: loads[%d]: disk %d is not in 1..%d", f, i,
                       g->load[i].disk, n);
  if (g->n_mechanism == 0) {
    g->n_mechanism = r->n_lock;
    memcpy(g->mechanism, r->lock_disk, (size_t)r->n_lock * sizeof(int));
  }
  for (int i = 0; i < g->n_mechanism; i++)
    if (!tdcr_robot_has_lock(r, g->mechanism[i]))
      return tdcr_errf(TDCR_EINVAL, err, err_sz,
                       "%s: limits.mechanisms: disk %d has no locking mechanism", f,
                       g->mechanism[i]);
  if (g->n_tension_max > 0 && g->n_tension_max != r->n_tendon)
    return tdcr_errf(TDCR_EINVAL, err, err_sz,
                     "%s: limits.tension_max: %d values, the robot has %d tendons", f,
                     g->n_tension_max, r->n_tendon);
  if (g->n_tension_max == 0) {
    for (int k = 0; k < r->n_tendon; k++) g->tension_max[k] = 2.0 * tdcr_tau_quarter(r);
    g->n_tension_max = r->n_tendon;
  }
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) {
    if (k >= r->n_tendon) g->tension_max[k] = 0.0;
    if (!(g->tension_max[k] >= 0.0) || !isfinite(g->tension_max[k]))
      return tdcr_errf(TDCR_EINVAL, err, err_sz,
                       "%s: limits.tension_max: tendon %d: expected a finite "
                       "value >= 0 N",
                       f, k + 1);
  }
  if (g->max_steps < 1 || g->max_steps > TDCR_PLAN_MAX_STEPS)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: limits.steps: %d is not in 1..%d", f,
                     g->max_steps, TDCR_PLAN_MAX_STEPS);
  if (!(g->tolerance > 0.0) || !(g->tolerance_angle > 0.0))
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: target tolerances must be positive", f);
  return TDCR_OK;
}
