/* study_sample.c: targets sampled from the workspace (targets.sample: of a
 * study file).
 *
 * Target k is the shape of a random lock sequence on a randomly drawn
 * design of the study, solved with the full model (gravity on, as the
 * sample says), so every target is reachable by at least one design within
 * two steps. Shapes alternate as listed:
 *   c  one step: one mechanism locked, one tendon pulled (0.3..1 of the
 *      tension range) and each other tendon with probability 1/3 a little
 *      (up to 0.3 of it): a C-shaped bend in a random plane;
 *   s  two steps: lock p, pull tendon a; then lock p and q > p and pull
 *      another tendon b, so the portion p..q keeps its bend and the rest
 *      bends the other way: an S. A design with one mechanism gives a C.
 * The tension range is tension_fraction x tau_quarter. The shape becomes a
 * goal: disk positions every `every` disks and/or the bends of the
 * stretches 0..every, every..2 every, .. (the last ends at the tip). Each
 * target draws from its own generator (splitmix64 of the sampling seed and
 * k), so target k does not depend on the others; a draw whose solve does
 * not converge is drawn again from the same generator.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

#define DEG (3.14159265358979323846 / 180.0)

static const char* const SAMPLE_KEYS[] = {
    "count",     "seed",          "shapes", "terms", "every", "gravity", "tension_fraction",
    "tolerance", "tolerance_deg", NULL};

static const tdcr_yrange FRACTION = {0.0, 2.0, TDCR_YOPEN_LO};

uint64_t study_mix(uint64_t x) {
  uint64_t z = x + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

typedef struct rng {
  uint64_t s;
} rng;

static double uniform(rng* g) {
  g->s = study_mix(g->s);
  return (double)(g->s >> 11) * (1.0 / 9007199254740992.0);
}

static int pick(rng* g, int n) {
  int i = (int)(uniform(g) * n);
  return i < n ? i : n - 1;
}

/* ------------------------------------------------------------ parsing */

static tdcr_status parse_names(const tdcr_ynode* v, study_sample_spec* sp, int shapes, char* err,
                               size_t err_sz) {
  tdcr_status st = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz);
  const char* text;
  if (st) return st;
  if (tdcr_ynode_size(v) < 1 || tdcr_ynode_size(v) > 2)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: expected one or two names",
                            tdcr_ynode_path(v));
  if (shapes)
    sp->n_shape = 0;
  else
    sp->disks = sp->portions = 0;
  for (int i = 0; i < tdcr_ynode_size(v); i++) {
    const tdcr_ynode* it = tdcr_ynode_item(v, i);
    if ((st = tdcr_ynode_string(it, &text, err, err_sz))) return st;
    if (shapes && (strcmp(text, "s") == 0 || strcmp(text, "c") == 0)) {
      sp->shape[sp->n_shape++] = text[0];
    } else if (!shapes && strcmp(text, "disks") == 0) {
      sp->disks = 1;
    } else if (!shapes && strcmp(text, "portions") == 0) {
      sp->portions = 1;
    } else {
      return tdcr_ynode_error(it, TDCR_EINVAL, err, err_sz, "%s: expected %s, got \"%s\"",
                              tdcr_ynode_path(it), shapes ? "s or c" : "disks or portions", text);
    }
  }
  return TDCR_OK;
}

tdcr_status study_sample_parse(const tdcr_ynode* v, const tdcr_robot* r, study_sample_spec* sp,
                               char* err, size_t err_sz) {
  const tdcr_ynode* x;
  tdcr_status st;
  int seed = 1;
  memset(sp, 0, sizeof *sp);
  sp->seed = 1;
  sp->n_shape = 2;
  sp->shape[0] = 's';
  sp->shape[1] = 'c';
  sp->disks = 1;
  sp->every = 4;
  sp->tension_fraction = 0.6;
  sp->tolerance = 0.002;
  sp->tolerance_angle = 2.0 * DEG;
  if ((st = tdcr_ymap_check_keys(v, SAMPLE_KEYS, err, err_sz))) return st;
  sp->line = tdcr_ynode_line(v);
  sp->col = tdcr_ynode_col(v);
  if (!(x = tdcr_ynode_get(v, "count"))) return tdcr_ymap_missing(v, "count", err, err_sz);
  if ((st = tdcr_ynode_int(x, 1, 1000000, &sp->count, err, err_sz))) return st;
  if ((x = tdcr_ynode_get(v, "seed"))) {
    if ((st = tdcr_ynode_int(x, 0, 2147483647, &seed, err, err_sz))) return st;
    sp->seed = (unsigned long)seed;
  }
  if ((x = tdcr_ynode_get(v, "shapes")) && (st = parse_names(x, sp, 1, err, err_sz))) return st;
  if ((x = tdcr_ynode_get(v, "terms")) && (st = parse_names(x, sp, 0, err, err_sz))) return st;
  if ((x = tdcr_ynode_get(v, "every")) &&
      (st = tdcr_ynode_int(x, 1, TDCR_MAX_DISKS, &sp->every, err, err_sz)))
    return st;
  /* the plausible ranges of goals and sequences (model/plausible.c) */
  if ((x = tdcr_ynode_get(v, "gravity")) &&
      (st = tdcr_ynode_quantities(x, 3, 3, &tdcr_yq_gravity, sp->gravity, NULL, err, err_sz)))
    return st;
  if ((x = tdcr_ynode_get(v, "tension_fraction")) &&
      (st = tdcr_ynode_double(x, &FRACTION, &sp->tension_fraction, err, err_sz)))
    return st;
  if ((x = tdcr_ynode_get(v, "tolerance"))) {
    if ((st = tdcr_ynode_quantity(x, &tdcr_yq_tolerance, &sp->tolerance, err, err_sz))) return st;
    if (r && !(sp->tolerance < r->length))
      return tdcr_ynode_error(x, TDCR_EINVAL, err, err_sz,
                              "%s: %g m is outside the plausible range [1e-06, %g) m (below the "
                              "robot's length: every shape would be within it)",
                              tdcr_ynode_path(x), sp->tolerance, r->length);
  }
  if ((x = tdcr_ynode_get(v, "tolerance_deg"))) {
    if ((st = tdcr_ynode_quantity(x, &tdcr_yq_tolerance_deg, &sp->tolerance_angle, err, err_sz)))
      return st;
    sp->tolerance_angle *= DEG;
  }
  return TDCR_OK;
}

/* ------------------------------------------------------------ sampling */

/* Tensions of one step: tendon `main` 0.3..1 of the range, each other one
 * with probability 1/3 up to 0.3 of it. */
static void tensions(rng* g, int nt, int main_t, double range, double* tau) {
  for (int t = 0; t < nt; t++) {
    if (t == main_t)
      tau[t] = (0.3 + 0.7 * uniform(g)) * range;
    else
      tau[t] = uniform(g) < 1.0 / 3.0 ? 0.3 * range * uniform(g) : 0.0;
  }
}

/* One draw of a sequence on design robot r; returns its step count. */
static int draw_sequence(rng* g, const tdcr_robot* r, char shape, const double* grav, double range,
                         tdcr_step* s) {
  int nl = r->n_lock, nt = r->n_tendon;
  int two = shape == 's' && nl >= 2;
  int i = two ? pick(g, nl - 1) : pick(g, nl);
  int a = pick(g, nt);
  memset(s, 0, 2 * sizeof *s);
  s[0].n_lock = 1;
  s[0].lock[0] = r->lock_disk[i];
  tensions(g, nt, a, range, s[0].tension);
  memcpy(s[0].gravity, grav, 3 * sizeof(double));
  if (!two) return 1;
  int j = i + 1 + pick(g, nl - 1 - i);
  int b = (a + 1 + pick(g, nt - 1)) % nt;
  s[1].n_lock = 2;
  s[1].lock[0] = r->lock_disk[i];
  s[1].lock[1] = r->lock_disk[j];
  tensions(g, nt, b, range, s[1].tension);
  memcpy(s[1].gravity, grav, 3 * sizeof(double));
  return 2;
}

/* The goal asking for d's shape with sp's terms. */
static tdcr_goal* shape_goal(const tdcr_robot* r, const tdcr_data* d, const study_sample_spec* sp) {
  tdcr_goal* g = calloc(1, sizeof *g);
  if (!g) return NULL;
  int n = r->n_disk;
  g->tolerance = sp->tolerance;
  g->tolerance_angle = sp->tolerance_angle;
  g->cmi_max = HUGE_VAL;
  memcpy(g->gravity, sp->gravity, sizeof g->gravity);
  for (int j = sp->every; sp->disks && j <= n && g->n_disk < TDCR_GOAL_MAX_DISKS; j += sp->every) {
    g->disk[g->n_disk].disk = j;
    memcpy(g->disk[g->n_disk++].position, d->pos + 3 * j, 3 * sizeof(double));
  }
  for (int p = 0; sp->portions && p < n && g->n_portion < TDCR_GOAL_MAX_PORTIONS; p += sp->every) {
    g->portion[g->n_portion].from = p;
    g->portion[g->n_portion++].to = p + sp->every < n ? p + sp->every : n;
  }
  /* the bends and planes are what tdcr_goal_errors measures at d */
  tdcr_term_error terms[TDCR_GOAL_MAX_TERMS];
  int nterm = tdcr_goal_errors(g, d, terms, NULL);
  for (int i = 0; i < nterm; i++)
    if (terms[i].kind == TDCR_TERM_PORTION) {
      g->portion[terms[i].index].bend = terms[i].actual[0];
      g->portion[terms[i].index].plane = terms[i].actual[1];
    }
  return g;
}

tdcr_status study_sample_target(const tdcr_study* s, const study_sample_spec* sp, int k,
                                tdcr_goal** out, char* name, size_t name_sz, char* err,
                                size_t err_sz) {
  rng g = {study_mix((uint64_t)sp->seed ^ study_mix((uint64_t)k + 1))};
  char shape = sp->shape[k % sp->n_shape];
  *out = NULL;
  for (int attempt = 0; attempt < 50; attempt++) {
    /* the design's robot, made for this draw (designs are made lazily) */
    tdcr_robot* r = tdcr_study_design_robot(s, pick(&g, s->n_design));
    if (!r) return TDCR_ENOMEM;
    tdcr_step st[2];
    int ns =
        draw_sequence(&g, r, shape, sp->gravity, sp->tension_fraction * tdcr_tau_quarter(r), st);
    tdcr_data* d = tdcr_data_create(r);
    if (!d) {
      tdcr_robot_destroy(r);
      return TDCR_ENOMEM;
    }
    int ok = 1;
    for (int i = 0; i < ns && ok; i++) ok = tdcr_solve_step(r, d, &st[i]) == TDCR_OK;
    if (ok) {
      *out = shape_goal(r, d, sp);
      tdcr_data_destroy(d);
      tdcr_robot_destroy(r);
      if (!*out) return TDCR_ENOMEM;
      snprintf(name, name_sz, "sample-%d-%c%s", k, ns == 2 ? 's' : 'c', "");
      return TDCR_OK;
    }
    tdcr_data_destroy(d);
    tdcr_robot_destroy(r);
  }
  if (err && err_sz)
    snprintf(err, err_sz,
             "%s:%d:%d: targets.sample: no converged shape for target %d (targets[%d]) in 50 "
             "draws: lower tension_fraction or the gravity",
             s->path ? s->path : "study", sp->line, sp->col, k, s->n_goal + k);
  return TDCR_ENOCONV;
}
