/* sweep_file.c: the reader of sweep files (format: configs/sweeps/README.md).
 *
 * A sweep is a set of cases (lock sequences whose disks may be written d,
 * n, d+K, n-K) and a grid of parameters: the lock disk d and any of
 * tension_scale, youngs_modulus, length, disks, friction, pretension. The
 * file is read with the model's tdcr_ydoc layer (only model/ calls libyaml),
 * so every error names FILE:LINE:COL and the key path. Values are checked
 * here as far as they do not depend on the robot; what does (tendon count,
 * d in range for each n) is checked when the sweep runs.
 */
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stiffness_internal.h"

static const char* const TOP_KEYS[] = {
    "name", "description", "robot", "tension_unit", "gravity", "grid", "chart", "cases", NULL};
static const char* const GRID_KEYS[] = {"d",     "tension_scale", "youngs_modulus", "length",
                                        "disks", "friction",      "pretension",     NULL};
static const char* const RANGE_KEYS[] = {"from", "to", "count", "spacing", NULL};
static const char* const INT_RANGE_KEYS[] = {"from", "to", "step", NULL};
static const char* const CHART_KEYS[] = {"cmi", "title", NULL};
static const char* const CASE_KEYS[] = {"name", "configuration", "shape", "steps", NULL};
static const char* const STEP_KEYS[] = {"lock", "tension", "loads", NULL};
static const char* const LOAD_KEYS[] = {"disk", "force", "moment", NULL};

typedef struct var_info {
  const char* name;
  sweep_var_kind kind;
  tdcr_yrange range;
  const tdcr_yquantity* q; /* a physical quantity: the robot files' range (model/plausible.c) */
} var_info;

static const var_info VARS[] = {
    {"tension_scale", SWEEP_TENSION_SCALE, {0.0, HUGE_VAL, 0}, NULL},
    {"youngs_modulus", SWEEP_YOUNGS, {0.0, HUGE_VAL, TDCR_YOPEN_LO}, &tdcr_yq_modulus},
    {"length", SWEEP_LENGTH, {0.0, HUGE_VAL, TDCR_YOPEN_LO}, &tdcr_yq_length},
    {"disks", SWEEP_DISKS, {1.0, TDCR_MAX_DISKS, 0}, NULL},
    {"friction", SWEEP_FRICTION, {0.0, 2.0, 0}, NULL},
    {"pretension", SWEEP_PRETENSION, {0.0, HUGE_VAL, 0}, &tdcr_yq_force},
};

/* one value of variable vi at n */
static tdcr_status var_value(const tdcr_ynode* n, const var_info* vi, double* out, char* err,
                             size_t err_sz) {
  if (vi->q) return tdcr_ynode_quantity(n, vi->q, out, err, err_sz);
  return tdcr_ynode_double(n, &vi->range, out, err, err_sz);
}
enum { N_VARS = sizeof VARS / sizeof VARS[0] };

static sweep_pos pos_of(const tdcr_ynode* n) {
  sweep_pos p = {tdcr_ynode_line(n), tdcr_ynode_col(n)};
  return p;
}

static char* dup(const char* s) {
  if (!s) return NULL;
  size_t n = strlen(s) + 1;
  char* c = malloc(n);
  if (c) memcpy(c, s, n);
  return c;
}

/* "FILE:LINE:COL: PATH: message" */
#if defined(__GNUC__)
__attribute__((format(printf, 5, 6)))
#endif
static tdcr_status
node_err(const tdcr_ynode* n, tdcr_status st, char* err, size_t err_sz, const char* fmt, ...) {
  char msg[400];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  const char* path = tdcr_ynode_path(n);
  if (path && *path) return tdcr_ynode_error(n, st, err, err_sz, "%s: %s", path, msg);
  return tdcr_ynode_error(n, st, err, err_sz, "%s", msg);
}

/* ------------------------------------------------------------ disk expressions */

int sweep_eval(sweep_expr e, int d, int n) {
  switch (e.base) {
    case SWEEP_D:
      return d + e.offset;
    case SWEEP_N:
      return n + e.offset;
    default:
      return e.offset;
  }
}

/* An integer, or d / n optionally followed by +K or -K. allow_d: whether d
 * may appear (not in the values of d itself). */
static tdcr_status read_expr(const tdcr_ynode* v, int allow_d, sweep_expr* e, char* err,
                             size_t err_sz) {
  if (tdcr_ynode_kind(v) != TDCR_YSCALAR || tdcr_ynode_is_null(v))
    return node_err(v, TDCR_EPARSE, err, err_sz, "expected a disk (an integer, d, n, d+K, n-K)");
  const char* t = tdcr_ynode_text(v);
  while (*t == ' ') t++;
  if (*t == 'd' || *t == 'n') {
    e->base = *t == 'd' ? SWEEP_D : SWEEP_N;
    if (e->base == SWEEP_D && !allow_d)
      return node_err(v, TDCR_EINVAL, err, err_sz, "d cannot be used here");
    t++;
    while (*t == ' ') t++;
    e->offset = 0;
    if (*t == '\0') return TDCR_OK;
    int sign = *t == '+' ? 1 : *t == '-' ? -1 : 0;
    if (sign) {
      t++;
      while (*t == ' ') t++;
      char* end;
      long k = strtol(t, &end, 10);
      while (*end == ' ') end++;
      if (end != t && *end == '\0' && k <= TDCR_MAX_DISKS && *t >= '0' && *t <= '9') {
        e->offset = sign * (int)k;
        return TDCR_OK;
      }
    }
    return node_err(v, TDCR_EPARSE, err, err_sz,
                    "expected a disk (an integer, d, n, d+K, n-K), "
                    "got \"%s\"",
                    tdcr_ynode_text(v));
  }
  e->base = SWEEP_CONST;
  if (!((*t >= '0' && *t <= '9') || *t == '-' || *t == '+'))
    return node_err(v, TDCR_EPARSE, err, err_sz,
                    "expected a disk (an integer, d, n, d+K, n-K), got \"%s\"", tdcr_ynode_text(v));
  return tdcr_ynode_int(v, 0, TDCR_MAX_DISKS, &e->offset, err, err_sz);
}

/* ------------------------------------------------------------ grid */

/* {from, to, step} of integers, or {from, to, count, spacing} of numbers */
static tdcr_status read_range(const tdcr_ynode* v, const var_info* vi, sweep_var* out, char* err,
                              size_t err_sz) {
  tdcr_status st;
  int integer = vi->kind == SWEEP_DISKS;
  const tdcr_ynode *f = tdcr_ynode_get(v, "from"), *t = tdcr_ynode_get(v, "to");
  if ((st = tdcr_ymap_check_keys(v, integer ? INT_RANGE_KEYS : RANGE_KEYS, err, err_sz))) return st;
  if (!f) return tdcr_ymap_missing(v, "from", err, err_sz);
  if (!t) return tdcr_ymap_missing(v, "to", err, err_sz);
  double a, b;
  if ((st = var_value(f, vi, &a, err, err_sz)) || (st = var_value(t, vi, &b, err, err_sz)))
    return st;
  if (integer) {
    int step = 1, ia = (int)a, ib = (int)b;
    const tdcr_ynode* s = tdcr_ynode_get(v, "step");
    if (s && (st = tdcr_ynode_int(s, 1, TDCR_MAX_DISKS, &step, err, err_sz))) return st;
    if (ia != a || ib != b || ib < ia)
      return node_err(v, TDCR_EINVAL, err, err_sz, "expected integers with from <= to");
    for (int k = ia; k <= ib; k += step) out->val[out->n++] = k;
    return TDCR_OK;
  }
  int count = 0, logsp = 0;
  const tdcr_ynode *c = tdcr_ynode_get(v, "count"), *sp = tdcr_ynode_get(v, "spacing");
  if (!c) return tdcr_ymap_missing(v, "count", err, err_sz);
  if ((st = tdcr_ynode_int(c, 1, SWEEP_MAX_VALUES, &count, err, err_sz))) return st;
  if (sp) {
    const char* txt;
    if ((st = tdcr_ynode_string(sp, &txt, err, err_sz))) return st;
    if (strcmp(txt, "log") == 0)
      logsp = 1;
    else if (strcmp(txt, "linear") != 0)
      return node_err(sp, TDCR_EINVAL, err, err_sz, "expected linear or log, got \"%s\"", txt);
    if (logsp && !(a > 0.0 && b > 0.0))
      return node_err(v, TDCR_EINVAL, err, err_sz, "log spacing needs from, to > 0");
  }
  for (int k = 0; k < count; k++) {
    double u = count == 1 ? 0.0 : (double)k / (count - 1);
    out->val[out->n++] = logsp ? a * pow(b / a, u) : a + (b - a) * u;
  }
  return TDCR_OK;
}

/* A list, one number, or a range (read_range). */
static tdcr_status read_values(const tdcr_ynode* v, const var_info* vi, sweep_var* out, char* err,
                               size_t err_sz) {
  tdcr_status st;
  out->n = 0;
  out->val = malloc(SWEEP_MAX_VALUES * sizeof(double));
  if (!out->val) return TDCR_ENOMEM;
  int integer = vi->kind == SWEEP_DISKS;
  if (tdcr_ynode_kind(v) == TDCR_YMAPPING) return read_range(v, vi, out, err, err_sz);
  if (tdcr_ynode_kind(v) == TDCR_YSCALAR) {
    out->n = 1;
    if (integer) {
      int k;
      if ((st = tdcr_ynode_int(v, 1, TDCR_MAX_DISKS, &k, err, err_sz))) return st;
      out->val[0] = k;
      return TDCR_OK;
    }
    return var_value(v, vi, out->val, err, err_sz);
  }
  if (integer) {
    int k[SWEEP_MAX_VALUES];
    if ((st = tdcr_ynode_ints(v, 1, SWEEP_MAX_VALUES, 1, TDCR_MAX_DISKS, k, &out->n, err, err_sz)))
      return st;
    for (int i = 0; i < out->n; i++) out->val[i] = k[i];
    return TDCR_OK;
  }
  if (vi->q)
    return tdcr_ynode_quantities(v, 1, SWEEP_MAX_VALUES, vi->q, out->val, &out->n, err, err_sz);
  return tdcr_ynode_doubles(v, 1, SWEEP_MAX_VALUES, &vi->range, out->val, &out->n, err, err_sz);
}

static tdcr_status read_d(tdcr_sweep* s, const tdcr_ynode* v, char* err, size_t err_sz) {
  tdcr_status st;
  s->has_d = 1;
  if (tdcr_ynode_kind(v) == TDCR_YMAPPING) {
    const tdcr_ynode *f = tdcr_ynode_get(v, "from"), *t = tdcr_ynode_get(v, "to");
    const tdcr_ynode* sp = tdcr_ynode_get(v, "step");
    if ((st = tdcr_ymap_check_keys(v, INT_RANGE_KEYS, err, err_sz))) return st;
    if (!f) return tdcr_ymap_missing(v, "from", err, err_sz);
    if (!t) return tdcr_ymap_missing(v, "to", err, err_sz);
    s->d_range = 1;
    s->d_step = 1;
    if ((st = read_expr(f, 0, &s->d_from, err, err_sz)) ||
        (st = read_expr(t, 0, &s->d_to, err, err_sz)))
      return st;
    if (sp && (st = tdcr_ynode_int(sp, 1, TDCR_MAX_DISKS, &s->d_step, err, err_sz))) return st;
    return TDCR_OK;
  }
  if (tdcr_ynode_kind(v) == TDCR_YSCALAR) {
    s->n_d_list = 1;
    s->d_list = malloc(sizeof *s->d_list);
    if (!s->d_list) return TDCR_ENOMEM;
    return read_expr(v, 0, s->d_list, err, err_sz);
  }
  int n = tdcr_ynode_size(v);
  if (n < 1 || n > SWEEP_MAX_VALUES)
    return node_err(v, TDCR_EPARSE, err, err_sz, "expected 1..%d values of d", SWEEP_MAX_VALUES);
  s->d_list = malloc((size_t)n * sizeof *s->d_list);
  if (!s->d_list) return TDCR_ENOMEM;
  for (int i = 0; i < n; i++, s->n_d_list++)
    if ((st = read_expr(tdcr_ynode_item(v, i), 0, s->d_list + i, err, err_sz))) return st;
  return TDCR_OK;
}

static tdcr_status read_grid(tdcr_sweep* s, const tdcr_ynode* g, char* err, size_t err_sz) {
  tdcr_status st;
  if ((st = tdcr_ymap_check_keys(g, GRID_KEYS, err, err_sz))) return st;
  /* file order: the first key varies slowest */
  for (int i = 0; i < tdcr_ynode_size(g); i++) {
    const char* key = tdcr_ynode_text(tdcr_ynode_key(g, i));
    const tdcr_ynode* v = tdcr_ynode_item(g, i);
    if (strcmp(key, "d") == 0) {
      if ((st = read_d(s, v, err, err_sz))) return st;
      continue;
    }
    for (int k = 0; k < N_VARS; k++) {
      if (strcmp(key, VARS[k].name) != 0) continue;
      sweep_var* sv = s->var + s->n_var++;
      sv->kind = VARS[k].kind;
      sv->name = VARS[k].name;
      sv->at = pos_of(v);
      if ((st = read_values(v, VARS + k, sv, err, err_sz))) return st;
    }
  }
  return TDCR_OK;
}

/* ------------------------------------------------------------ cases */

static tdcr_status read_loads(sweep_step* st_out, const tdcr_ynode* v, int* uses_d, char* err,
                              size_t err_sz) {
  tdcr_status st;
  if ((st = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz))) return st;
  int n = tdcr_ynode_size(v);
  if (n > TDCR_MAX_STEP_LOADS)
    return node_err(v, TDCR_EINVAL, err, err_sz, "at most %d loads per step", TDCR_MAX_STEP_LOADS);
  for (int i = 0; i < n; i++) {
    const tdcr_ynode* l = tdcr_ynode_item(v, i);
    sweep_load* ld = st_out->load + st_out->n_load++;
    memset(ld, 0, sizeof *ld);
    const tdcr_ynode *dk = tdcr_ynode_get(l, "disk"), *f = tdcr_ynode_get(l, "force"),
                     *m = tdcr_ynode_get(l, "moment");
    if ((st = tdcr_ymap_check_keys(l, LOAD_KEYS, err, err_sz))) return st;
    if (!dk) return tdcr_ymap_missing(l, "disk", err, err_sz);
    if ((st = read_expr(dk, 1, &ld->disk, err, err_sz))) return st;
    ld->at = pos_of(dk);
    if (ld->disk.base == SWEEP_D) *uses_d = 1;
    if (f &&
        (st = tdcr_ynode_quantities(f, 3, 3, &tdcr_yq_load_force, ld->force, NULL, err, err_sz)))
      return st;
    if (m &&
        (st = tdcr_ynode_quantities(m, 3, 3, &tdcr_yq_load_moment, ld->moment, NULL, err, err_sz)))
      return st;
  }
  return TDCR_OK;
}

static tdcr_status read_step(sweep_step* sp, const tdcr_ynode* v, int* uses_d, char* err,
                             size_t err_sz) {
  static const tdcr_yrange NONNEG = {0.0, HUGE_VAL, 0};
  tdcr_status st;
  memset(sp, 0, sizeof *sp);
  sp->line = tdcr_ynode_line(v);
  sp->at = pos_of(v);
  if ((st = tdcr_ymap_check_keys(v, STEP_KEYS, err, err_sz))) return st;
  const tdcr_ynode *lk = tdcr_ynode_get(v, "lock"), *t = tdcr_ynode_get(v, "tension");
  const tdcr_ynode* ld = tdcr_ynode_get(v, "loads");
  if (!lk) return tdcr_ymap_missing(v, "lock", err, err_sz);
  if (!t) return tdcr_ymap_missing(v, "tension", err, err_sz);
  if ((st = tdcr_ynode_expect(lk, TDCR_YSEQUENCE, err, err_sz))) return st;
  int n = tdcr_ynode_size(lk);
  if (n < 1 || n > TDCR_MAX_LOCKS)
    return node_err(lk, TDCR_EINVAL, err, err_sz, "a step engages 1..%d locks (got %d)",
                    TDCR_MAX_LOCKS, n);
  for (int i = 0; i < n; i++, sp->n_lock++) {
    if ((st = read_expr(tdcr_ynode_item(lk, i), 1, sp->lock + i, err, err_sz))) return st;
    sp->lock_at[i] = pos_of(tdcr_ynode_item(lk, i));
    if (sp->lock[i].base == SWEEP_D) *uses_d = 1;
  }
  sp->tension_at = pos_of(t);
  if ((st = tdcr_ynode_doubles(t, 1, TDCR_MAX_TENDONS, &NONNEG, sp->tension, &sp->n_tension, err,
                               err_sz)))
    return st;
  if (ld && (st = read_loads(sp, ld, uses_d, err, err_sz))) return st;
  return TDCR_OK;
}

static tdcr_status read_string(const tdcr_ynode* map, const char* key, int required, char** out,
                               char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(map, key);
  const char* txt = "";
  if (!v && required) return tdcr_ymap_missing(map, key, err, err_sz);
  if (v) {
    tdcr_status st = tdcr_ynode_string(v, &txt, err, err_sz);
    if (st) return st;
  }
  *out = dup(txt);
  return *out ? TDCR_OK : TDCR_ENOMEM;
}

static tdcr_status read_case(sweep_case* c, const tdcr_ynode* v, char* err, size_t err_sz) {
  tdcr_status st;
  c->line = tdcr_ynode_line(v);
  c->at = pos_of(v);
  if ((st = tdcr_ymap_check_keys(v, CASE_KEYS, err, err_sz)) ||
      (st = read_string(v, "name", 1, &c->name, err, err_sz)) ||
      (st = read_string(v, "configuration", 0, &c->configuration, err, err_sz)) ||
      (st = read_string(v, "shape", 0, &c->shape, err, err_sz)))
    return st;
  const tdcr_ynode* steps = tdcr_ynode_get(v, "steps");
  if (!steps) return tdcr_ymap_missing(v, "steps", err, err_sz);
  if ((st = tdcr_ynode_expect(steps, TDCR_YSEQUENCE, err, err_sz))) return st;
  int n = tdcr_ynode_size(steps);
  if (n < 1) return node_err(steps, TDCR_EINVAL, err, err_sz, "a case needs at least one step");
  c->step = calloc((size_t)n, sizeof *c->step);
  if (!c->step) return TDCR_ENOMEM;
  for (int i = 0; i < n; i++, c->n_step++)
    if ((st = read_step(c->step + i, tdcr_ynode_item(steps, i), &c->uses_d, err, err_sz)))
      return st;
  return TDCR_OK;
}

static tdcr_status read_cases(tdcr_sweep* s, const tdcr_ynode* v, char* err, size_t err_sz) {
  tdcr_status st;
  if ((st = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz))) return st;
  int n = tdcr_ynode_size(v);
  if (n < 1) return node_err(v, TDCR_EINVAL, err, err_sz, "a sweep needs at least one case");
  s->cases = calloc((size_t)n, sizeof *s->cases);
  if (!s->cases) return TDCR_ENOMEM;
  for (int i = 0; i < n; i++) {
    const tdcr_ynode* c = tdcr_ynode_item(v, i);
    s->n_case++; /* counted first, so that a half-read case is freed */
    if ((st = read_case(s->cases + i, c, err, err_sz))) return st;
    if (s->cases[i].uses_d && !s->has_d)
      return node_err(c, TDCR_EINVAL, err, err_sz, "case '%s' uses d but grid has no d",
                      s->cases[i].name);
  }
  return TDCR_OK;
}

/* ------------------------------------------------------------ top level */

static tdcr_status read_top(tdcr_sweep* s, const tdcr_ynode* root, char* err, size_t err_sz) {
  tdcr_status st;
  const tdcr_ynode* v;
  const char* txt;
  if ((st = tdcr_ynode_expect(root, TDCR_YMAPPING, err, err_sz)) ||
      (st = tdcr_ymap_check_keys(root, TOP_KEYS, err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(root, "name"))) {
    if ((st = tdcr_ynode_string(v, &txt, err, err_sz))) return st;
    if (!(s->name = dup(txt))) return TDCR_ENOMEM;
  }
  if ((v = tdcr_ynode_get(root, "description")) && (st = tdcr_ynode_string(v, &txt, err, err_sz)))
    return st;
  s->tension_tau = 1;
  if ((v = tdcr_ynode_get(root, "tension_unit"))) {
    if ((st = tdcr_ynode_string(v, &txt, err, err_sz))) return st;
    if (strcmp(txt, "N") == 0)
      s->tension_tau = 0;
    else if (strcmp(txt, "tau") != 0)
      return node_err(v, TDCR_EINVAL, err, err_sz, "expected tau or N, got \"%s\"", txt);
  }
  if ((v = tdcr_ynode_get(root, "gravity")) &&
      (st = tdcr_ynode_quantities(v, 3, 3, &tdcr_yq_gravity, s->gravity, NULL, err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(root, "grid"))) {
    s->grid_line = tdcr_ynode_line(v);
    s->grid_col = tdcr_ynode_col(v);
    if ((st = tdcr_ynode_expect(v, TDCR_YMAPPING, err, err_sz)) ||
        (st = read_grid(s, v, err, err_sz)))
      return st;
  }
  s->chart_cmi = TDCR_CMI6_SI;
  if ((v = tdcr_ynode_get(root, "chart"))) {
    const tdcr_ynode* c;
    if ((st = tdcr_ymap_check_keys(v, CHART_KEYS, err, err_sz))) return st;
    if ((c = tdcr_ynode_get(v, "cmi"))) {
      if ((st = tdcr_ynode_string(c, &txt, err, err_sz))) return st;
      if (tdcr_cmi_kind_parse(txt, &s->chart_cmi))
        return node_err(c, TDCR_EINVAL, err, err_sz,
                        "expected cmi6_si, cmi6_mm, cmi3_si or cmi3_mm, got \"%s\"", txt);
    }
    if ((c = tdcr_ynode_get(v, "title"))) {
      if ((st = tdcr_ynode_string(c, &txt, err, err_sz))) return st;
      if (!(s->chart_title = dup(txt))) return TDCR_ENOMEM;
    }
  }
  if (!(v = tdcr_ynode_get(root, "cases"))) return tdcr_ymap_missing(root, "cases", err, err_sz);
  if ((st = read_cases(s, v, err, err_sz))) return st;
  if ((v = tdcr_ynode_get(root, "robot"))) {
    if ((st = tdcr_ynode_string(v, &txt, err, err_sz))) return st;
    if (!(s->robot_path = tdcr_path_resolve(s->path, txt))) return TDCR_ENOMEM;
    char rerr[512] = "";
    s->robot = tdcr_robot_load(s->robot_path, rerr, sizeof rerr);
    if (!s->robot) {
      tdcr_ref_error(err, err_sz, s->path, tdcr_ynode_line(v), tdcr_ynode_col(v), "robot",
                     s->robot_path, rerr);
      return TDCR_EINVAL;
    }
  }
  return TDCR_OK;
}

static tdcr_sweep* load(const char* yaml, const char* name, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_sweep* s = calloc(1, sizeof *s);
  if (!s) goto fail;
  tdcr_status st = yaml ? tdcr_ydoc_load_string(yaml, name, &doc, err, err_sz)
                        : tdcr_ydoc_load(name, &doc, err, err_sz);
  if (st) goto fail;
  s->path = dup(name ? name : "<string>");
  if (!s->path) goto fail;
  if ((st = read_top(s, tdcr_ydoc_root(doc), err, err_sz))) goto fail;
  tdcr_ydoc_destroy(doc);
  return s;
fail:
  if (!s) tdcr_errf(TDCR_ENOMEM, err, err_sz, "out of memory");
  tdcr_ydoc_destroy(doc);
  tdcr_sweep_destroy(s);
  return NULL;
}

tdcr_sweep* tdcr_sweep_load(const char* path, char* err, size_t err_sz) {
  if (!path) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "sweep: no path");
    return NULL;
  }
  return load(NULL, path, err, err_sz);
}

tdcr_sweep* tdcr_sweep_load_string(const char* yaml, const char* name, char* err, size_t err_sz) {
  if (!yaml) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "sweep: no text");
    return NULL;
  }
  return load(yaml, name, err, err_sz);
}

void tdcr_sweep_destroy(tdcr_sweep* s) {
  if (!s) return;
  for (int i = 0; i < s->n_case; i++) {
    free(s->cases[i].name);
    free(s->cases[i].configuration);
    free(s->cases[i].shape);
    free(s->cases[i].step);
  }
  free(s->cases);
  for (int i = 0; i < s->n_var; i++) free(s->var[i].val);
  free(s->d_list);
  free(s->chart_title);
  tdcr_robot_destroy(s->robot);
  free(s->robot_path);
  free(s->name);
  free(s->path);
  free(s);
}

/* ------------------------------------------------------------ accessors */

const char* tdcr_sweep_robot_path(const tdcr_sweep* s) {
  return s->robot_path;
}

const tdcr_robot* tdcr_sweep_robot(const tdcr_sweep* s) {
  return s->robot;
}

const char* tdcr_sweep_var_name(const tdcr_sweep* s, int i) {
  return i >= 0 && i < s->n_var ? s->var[i].name : NULL;
}

void tdcr_sweep_case_pos(const tdcr_sweep* s, int i, int* line, int* col) {
  int ok = i >= 0 && i < s->n_case;
  *line = ok ? s->cases[i].at.line : 0;
  *col = ok ? s->cases[i].at.col : 0;
}

tdcr_cmi_kind tdcr_sweep_chart_cmi(const tdcr_sweep* s) {
  return s->chart_cmi;
}

const char* tdcr_sweep_chart_title(const tdcr_sweep* s) {
  return s->chart_title;
}

int tdcr_sweep_n_point(const tdcr_sweep* s) {
  return sweep_n_points(s);
}

int sweep_n_points(const tdcr_sweep* s) {
  long n = 1;
  for (int i = 0; i < s->n_var; i++) {
    n *= s->var[i].n;
    if (n > SWEEP_MAX_RUNS) return SWEEP_MAX_RUNS + 1;
  }
  return (int)n;
}

void sweep_point(const tdcr_sweep* s, int k, double* val) {
  for (int i = s->n_var - 1; i >= 0; i--) {
    val[i] = s->var[i].val[k % s->var[i].n];
    k /= s->var[i].n;
  }
}

int sweep_d_values(const tdcr_sweep* s, int n, int* out, int max) {
  int c = 0;
  if (!s->has_d) return 0;
  if (s->d_range) {
    int a = sweep_eval(s->d_from, 0, n), b = sweep_eval(s->d_to, 0, n);
    for (int k = a; k <= b; k += s->d_step) {
      if (c == max) return -1;
      out[c++] = k;
    }
    return c;
  }
  for (int i = 0; i < s->n_d_list; i++) {
    if (c == max) return -1;
    out[c++] = sweep_eval(s->d_list[i], 0, n);
  }
  return c;
}
