/* study_io.c: reading study files (configs/studies/README.md).
 *
 * A study names a robot, the designs to compare (listed placements and/or
 * every placement of k mechanisms on disks 0..n), the targets (goal files
 * and/or shapes sampled from the workspace, study_sample.c), the
 * objectives, the limits and search settings every plan gets, and what the
 * summary shows. It is read with the model's YAML document API, as goal
 * files are, so every error is "FILE:LINE:COL: PATH: message". Designs and
 * sampled targets are counted here and made when a plan needs them
 * (study_lazy.c): a design is a copy of the study's robot with its
 * mechanisms moved (their mass moves with them). A study whose designs
 * cannot be indexed (more than INT_MAX) is refused at designs.every.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

static const char* const TOP_KEYS[] = {"name",    "description", "robot",   "designs",
                                       "targets", "objectives",  "measure", "limits",
                                       "search",  "summary",     NULL};
static const char* const DESIGN_KEYS[] = {"placements", "every", NULL};
static const char* const TARGET_KEYS[] = {"goals", "sample", NULL};
static const char* const LIMIT_KEYS[] = {"steps", "tension_max", NULL};
static const char* const SEARCH_KEYS[] = {"seed",   "time_limit_s", "beam_width",
                                          "refine", "max_solves",   NULL};
static const char* const SUMMARY_KEYS[] = {"quantiles", "mark", NULL};

static const tdcr_yrange UNIT = {0.0, 1.0, 0};

/* ------------------------------------------------------------ lifecycle */

void tdcr_study_destroy(tdcr_study* s) {
  if (!s) return;
  for (int i = 0; i < s->n_goal; i++) tdcr_goal_destroy(s->target[i].goal);
  free(s->placement);
  free(s->skip);
  study_lazy_destroy(s->lazy);
  free(s->target);
  tdcr_robot_destroy(s->robot);
  free(s->path);
  free(s->name);
  free(s->fingerprint);
  free(s);
}

static tdcr_status sub_map(const tdcr_ynode* map, const char* key, const char* const* allowed,
                           const tdcr_ynode** out, char* err, size_t err_sz) {
  *out = tdcr_ynode_get(map, key);
  if (!*out) return TDCR_OK;
  return tdcr_ymap_check_keys(*out, allowed, err, err_sz);
}

/* ------------------------------------------------------------ designs */

static int same_design(const tdcr_study_design* d, const int* lock, int n) {
  return d->n_lock == n && memcmp(d->lock, lock, (size_t)n * sizeof *lock) == 0;
}

/* Append a placement unless it is already there (the listed ones are as
 * many as the file holds: a linear search). */
static tdcr_status add_design(tdcr_study* s, int* cap, const int* lock, int n) {
  for (int i = 0; i < s->n_placement; i++)
    if (same_design(&s->placement[i], lock, n)) return TDCR_OK;
  if (s->n_placement == *cap) {
    int nc = *cap ? 2 * *cap : 64;
    tdcr_study_design* p = realloc(s->placement, (size_t)nc * sizeof *p);
    if (!p) return TDCR_ENOMEM;
    s->placement = p;
    *cap = nc;
  }
  tdcr_study_design* d = &s->placement[s->n_placement];
  memset(d, 0, sizeof *d);
  d->n_lock = n;
  memcpy(d->lock, lock, (size_t)n * sizeof *lock);
  s->n_placement++;
  return TDCR_OK;
}

static int cmp_long(const void* a, const void* b) {
  long x = *(const long*)a, y = *(const long*)b;
  return (x > y) - (x < y);
}

/* every: k, counted: C(n + 1, k) subsets, less the listed placements of k
 * disks (whose ranks go to skip). */
static tdcr_status add_every(tdcr_study* s, const tdcr_ynode* v, int k, char* err, size_t err_sz) {
  int N = s->robot->n_disk + 1;
  double count = 1.0;
  for (int t = 1; t <= k; t++) count = count * (N - k + t) / t;
  if (count + s->n_placement > 2147483647.0)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                            "%s: C(%d, %d) = %.4g designs exceed the most a study can index "
                            "(2147483647): fewer mechanisms, or list the placements",
                            tdcr_ynode_path(v), N, k, count);
  s->every = k;
  s->skip = malloc(((size_t)s->n_placement + 1) * sizeof *s->skip);
  if (!s->skip) return tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "no memory");
  for (int i = 0; i < s->n_placement; i++) {
    if (s->placement[i].n_lock != k) continue;
    /* the rank of the placement among the k-subsets */
    long r = 0;
    int x = 0;
    for (int j = 0; j < k; j++) {
      for (; x < s->placement[i].lock[j]; x++) {
        long c = 1;
        int m = N - 1 - x, q = k - 1 - j;
        if (q > m - q) q = m - q;
        for (int t = 1; t <= q; t++) c = c * (m - q + t) / t;
        r += c;
      }
      x = s->placement[i].lock[j] + 1;
    }
    s->skip[s->n_skip++] = r;
  }
  qsort(s->skip, (size_t)s->n_skip, sizeof *s->skip, cmp_long);
  s->n_design = s->n_placement + (int)((long)count - s->n_skip);
  return TDCR_OK;
}

/* One placement: a strictly ascending list of disks in 0..n. */
static tdcr_status read_placement(const tdcr_ynode* v, int n_disk, int* lock, int* n, char* err,
                                  size_t err_sz) {
  tdcr_status st = tdcr_ynode_ints(v, 1, TDCR_MAX_LOCKS, 0, n_disk, lock, n, err, err_sz);
  if (st) return st;
  for (int i = 1; i < *n; i++)
    if (lock[i] <= lock[i - 1])
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                              "%s: disks must be strictly ascending (%d after %d)",
                              tdcr_ynode_path(v), lock[i], lock[i - 1]);
  return TDCR_OK;
}

static tdcr_status parse_designs(const tdcr_ynode* root, tdcr_study* s, char* err, size_t err_sz) {
  const tdcr_ynode *m, *v;
  tdcr_status st;
  int cap = 0, lock[TDCR_MAX_LOCKS], n;
  if ((st = sub_map(root, "designs", DESIGN_KEYS, &m, err, err_sz))) return st;
  if (!m) return tdcr_ymap_missing(root, "designs", err, err_sz);
  s->size_line = tdcr_ynode_line(m);
  s->size_col = tdcr_ynode_col(m);
  s->size_key = "designs";
  if ((v = tdcr_ynode_get(m, "placements"))) {
    if ((st = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz))) return st;
    for (int i = 0; i < tdcr_ynode_size(v); i++) {
      const tdcr_ynode* it = tdcr_ynode_item(v, i);
      if ((st = read_placement(it, s->robot->n_disk, lock, &n, err, err_sz))) return st;
      if ((st = add_design(s, &cap, lock, n)))
        return tdcr_ynode_error(it, st, err, err_sz, "%s: no memory", tdcr_ynode_path(it));
    }
  }
  s->n_design = s->n_placement;
  if ((v = tdcr_ynode_get(m, "every"))) {
    int k;
    int top = s->robot->n_disk + 1 < TDCR_MAX_LOCKS ? s->robot->n_disk + 1 : TDCR_MAX_LOCKS;
    if ((st = tdcr_ynode_int(v, 1, top, &k, err, err_sz))) return st;
    if ((st = add_every(s, v, k, err, err_sz))) return st;
    s->size_line = tdcr_ynode_line(v);
    s->size_col = tdcr_ynode_col(v);
    s->size_key = "designs.every";
  }
  if (s->n_design == 0)
    return tdcr_ynode_error(m, TDCR_EINVAL, err, err_sz,
                            "designs: expected placements: and/or every:");
  return TDCR_OK;
}

/* ------------------------------------------------------------ targets */

static tdcr_status add_target(tdcr_study* s, int* cap, tdcr_goal* g, const char* name) {
  if (s->n_goal == *cap) {
    int nc = *cap ? 2 * *cap : 64;
    tdcr_study_target* p = realloc(s->target, (size_t)nc * sizeof *p);
    if (!p) {
      tdcr_goal_destroy(g);
      return TDCR_ENOMEM;
    }
    s->target = p;
    *cap = nc;
  }
  tdcr_study_target* t = &s->target[s->n_goal++];
  s->n_target = s->n_goal;
  t->goal = g;
  snprintf(t->name, sizeof t->name, "%s", name);
  return TDCR_OK;
}

/* A goal file's target terms, gravity and loads, checked on the study's
 * robot (its own robot:, stiffness:, limits: and search: are replaced). */
static tdcr_status read_goal(tdcr_study* s, int* cap, const tdcr_ynode* v, const char* base,
                             char* err, size_t err_sz) {
  const char* text;
  tdcr_status st;
  if ((st = tdcr_ynode_string(v, &text, err, err_sz))) return st;
  char* path = tdcr_path_resolve(base, text);
  if (!path) return tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "no memory");
  tdcr_goal* g = tdcr_goal_load_unchecked(path, err, err_sz);
  free(path);
  if (!g) return TDCR_EINVAL;
  tdcr_goal probe = *g;
  probe.n_mechanism = 0;
  char why[512];
  if (tdcr_goal_check(&probe, s->robot, why, sizeof why)) {
    tdcr_goal_destroy(g);
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: %s", tdcr_ynode_path(v), why);
  }
  const char* slash = strrchr(text, '/');
  return add_target(s, cap, g, slash ? slash + 1 : text);
}

static tdcr_status parse_targets(const tdcr_ynode* root, const char* base, tdcr_study* s, char* err,
                                 size_t err_sz) {
  const tdcr_ynode *m, *v;
  tdcr_status st;
  int cap = 0;
  if ((st = sub_map(root, "targets", TARGET_KEYS, &m, err, err_sz))) return st;
  if (!m) return tdcr_ymap_missing(root, "targets", err, err_sz);
  if ((v = tdcr_ynode_get(m, "goals"))) {
    if ((st = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz))) return st;
    for (int i = 0; i < tdcr_ynode_size(v); i++)
      if ((st = read_goal(s, &cap, tdcr_ynode_item(v, i), base, err, err_sz))) return st;
  }
  study_sample_spec sp;
  int n_sample = 0;
  if ((v = tdcr_ynode_get(m, "sample"))) {
    if ((st = study_sample_parse(v, s->robot, &sp, err, err_sz))) return st;
    n_sample = sp.count;
    /* made when a plan needs them (tdcr_study_target_at) */
    if (s->n_goal + (double)n_sample > 2147483647.0)
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "targets: too many targets");
    const tdcr_ynode* c = tdcr_ynode_get(v, "count");
    if ((double)n_sample > (double)s->n_design) { /* the larger factor sets the size */
      s->size_line = tdcr_ynode_line(c);
      s->size_col = tdcr_ynode_col(c);
      s->size_key = "targets.sample.count";
    }
  }
  if ((st = study_lazy_create(s, n_sample ? &sp : NULL, n_sample)))
    return tdcr_ynode_error(m, st, err, err_sz, "no memory");
  s->n_target = s->n_goal + n_sample;
  if (s->n_target == 0)
    return tdcr_ynode_error(m, TDCR_EINVAL, err, err_sz, "targets: expected goals: and/or sample:");
  return TDCR_OK;
}

/* ------------------------------------------------------------ the rest */

static tdcr_status parse_objectives(const tdcr_ynode* root, tdcr_study* s, char* err,
                                    size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(root, "objectives");
  const char* text;
  tdcr_status st;
  if (!v) return tdcr_ymap_missing(root, "objectives", err, err_sz);
  if ((st = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz))) return st;
  int n = tdcr_ynode_size(v);
  if (n < 1 || n > TDCR_STUDY_MAX_OBJECTIVES)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "objectives: expected 1..%d names",
                            TDCR_STUDY_MAX_OBJECTIVES);
  for (int i = 0; i < n; i++) {
    const tdcr_ynode* it = tdcr_ynode_item(v, i);
    if ((st = tdcr_ynode_string(it, &text, err, err_sz))) return st;
    if (tdcr_study_objective_parse(text, &s->objective[i]))
      return tdcr_ynode_error(it, TDCR_EINVAL, err, err_sz,
                              "%s: expected none, min_cmi, max_cmi or range, got \"%s\"",
                              tdcr_ynode_path(it), text);
    for (int j = 0; j < i; j++)
      if (s->objective[j] == s->objective[i])
        return tdcr_ynode_error(it, TDCR_EINVAL, err, err_sz, "%s: \"%s\" is listed twice",
                                tdcr_ynode_path(it), text);
  }
  s->n_objective = n;
  if ((v = tdcr_ynode_get(root, "measure"))) {
    if ((st = tdcr_ynode_string(v, &text, err, err_sz))) return st;
    if (strcmp(text, "cmi6") == 0)
      s->measure = TDCR_MEASURE_CMI6;
    else if (strcmp(text, "cmi3") == 0)
      s->measure = TDCR_MEASURE_CMI3;
    else
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                              "measure: expected cmi6 or cmi3, got \"%s\"", text);
  }
  return TDCR_OK;
}

static tdcr_status parse_limits(const tdcr_ynode* root, tdcr_study* s, char* err, size_t err_sz) {
  const tdcr_ynode *m, *v;
  tdcr_status st;
  if ((st = sub_map(root, "limits", LIMIT_KEYS, &m, err, err_sz)) || !m) return st;
  if ((v = tdcr_ynode_get(m, "steps")) &&
      (st = tdcr_ynode_int(v, 1, TDCR_PLAN_MAX_STEPS, &s->max_steps, err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(m, "tension_max")) &&
      (st = tdcr_ynode_quantity(v, &tdcr_yq_force, &s->tension_max, err, err_sz)))
    return st;
  if (v && !(s->tension_max > 0.0))
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: expected a tension > 0 N, got %s",
                            tdcr_ynode_path(v), tdcr_ynode_text(v));
  return TDCR_OK;
}

static tdcr_status parse_search(const tdcr_ynode* root, tdcr_study* s, char* err, size_t err_sz) {
  const tdcr_ynode *m, *v;
  tdcr_status st;
  int seed;
  if ((st = sub_map(root, "search", SEARCH_KEYS, &m, err, err_sz)) || !m) return st;
  if ((v = tdcr_ynode_get(m, "seed"))) {
    if ((st = tdcr_ynode_int(v, 0, INT_MAX, &seed, err, err_sz))) return st;
    s->seed = (unsigned long)seed;
  }
  if ((v = tdcr_ynode_get(m, "time_limit_s")) &&
      (st = tdcr_ynode_quantity(v, &tdcr_yq_time, &s->time_limit_s, err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(m, "beam_width")) &&
      (st = tdcr_ynode_int(v, 1, 10000, &s->beam_width, err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(m, "refine")) &&
      (st = tdcr_ynode_int(v, 1, 10000, &s->refine, err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(m, "max_solves")) &&
      (st = tdcr_ynode_int(v, 1, INT_MAX, &s->max_solves, err, err_sz)))
    return st;
  return TDCR_OK;
}

/* summary.mark: placements that charts and the summary point out */
static tdcr_status parse_marks(const tdcr_ynode* v, tdcr_study* s, char* err, size_t err_sz) {
  tdcr_status st;
  int lock[TDCR_MAX_LOCKS], n;
  if ((st = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz))) return st;
  if (tdcr_ynode_size(v) > (int)(sizeof s->mark / sizeof s->mark[0]))
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: at most %d placements",
                            tdcr_ynode_path(v), (int)(sizeof s->mark / sizeof s->mark[0]));
  for (int i = 0; i < tdcr_ynode_size(v); i++) {
    const tdcr_ynode* it = tdcr_ynode_item(v, i);
    if ((st = read_placement(it, s->robot->n_disk, lock, &n, err, err_sz))) return st;
    int found = tdcr_study_design_find(s, lock, n);
    if (found < 0)
      return tdcr_ynode_error(it, TDCR_EINVAL, err, err_sz, "%s: not one of the study's designs",
                              tdcr_ynode_path(it));
    s->mark[s->n_mark++] = found;
  }
  return TDCR_OK;
}

static tdcr_status parse_summary(const tdcr_ynode* root, tdcr_study* s, char* err, size_t err_sz) {
  const tdcr_ynode *m, *v;
  tdcr_status st;
  if ((st = sub_map(root, "summary", SUMMARY_KEYS, &m, err, err_sz)) || !m) return st;
  if ((v = tdcr_ynode_get(m, "quantiles")) &&
      (st = tdcr_ynode_doubles(v, 1, TDCR_STUDY_MAX_QUANTILES, &UNIT, s->quantile, &s->n_quantile,
                               err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(m, "mark")) && (st = parse_marks(v, s, err, err_sz))) return st;
  return TDCR_OK;
}

static void set_defaults(tdcr_study* s) {
  memset(s, 0, sizeof *s);
  s->measure = TDCR_MEASURE_CMI3;
  s->max_steps = 3;
  s->seed = 1;
  s->time_limit_s = 60.0;
  s->beam_width = 8;
  s->refine = 8;
  s->max_solves = 20000;
  s->n_quantile = 3;
  s->quantile[0] = 0.1;
  s->quantile[1] = 0.5;
  s->quantile[2] = 0.9;
}

static tdcr_status parse_robot(const tdcr_ynode* root, const char* base, tdcr_study* s, char* err,
                               size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(root, "robot");
  const char* text;
  tdcr_status st;
  if (!v) return tdcr_ymap_missing(root, "robot", err, err_sz);
  if ((st = tdcr_ynode_string(v, &text, err, err_sz))) return st;
  char* path = tdcr_path_resolve(base, text);
  if (!path) return tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "no memory");
  char why[768] = "";
  s->robot = tdcr_robot_load(path, why, sizeof why);
  if (!s->robot)
    tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "robot: cannot load robot %s: %s", path, why);
  free(path);
  return s->robot ? TDCR_OK : TDCR_EINVAL;
}

static tdcr_study* study_from_doc(const tdcr_ydoc* doc, char* err, size_t err_sz) {
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  const char* base = tdcr_ydoc_name(doc);
  const tdcr_ynode* v;
  const char* text;
  tdcr_study* s = malloc(sizeof *s);
  if (!s) return NULL;
  set_defaults(s);
  if (tdcr_ynode_expect(root, TDCR_YMAPPING, err, err_sz) ||
      tdcr_ymap_check_keys(root, TOP_KEYS, err, err_sz))
    goto fail;
  if ((v = tdcr_ynode_get(root, "name"))) {
    if (tdcr_ynode_string(v, &text, err, err_sz) || !(s->name = tdcr_strdup(text))) goto fail;
  }
  if (!(s->path = tdcr_strdup(base))) goto fail;
  /* search: and limits: before the targets, which are sampled with them */
  if (parse_robot(root, base, s, err, err_sz) || parse_designs(root, s, err, err_sz) ||
      parse_objectives(root, s, err, err_sz) || parse_limits(root, s, err, err_sz) ||
      parse_search(root, s, err, err_sz) || parse_targets(root, base, s, err, err_sz) ||
      parse_summary(root, s, err, err_sz) || study_fingerprint(doc, s, err, err_sz))
    goto fail;
  return s;
fail:
  tdcr_study_destroy(s);
  return NULL;
}

tdcr_study* tdcr_study_load(const char* path, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_study* s = NULL;
  if (!tdcr_ydoc_load(path, &doc, err, err_sz)) s = study_from_doc(doc, err, err_sz);
  tdcr_ydoc_destroy(doc);
  return s;
}

tdcr_study* tdcr_study_load_string(const char* yaml, const char* name, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_study* s = NULL;
  if (!tdcr_ydoc_load_string(yaml, name, &doc, err, err_sz)) s = study_from_doc(doc, err, err_sz);
  tdcr_ydoc_destroy(doc);
  return s;
}
