/* data.c: tdcr_data lifecycle and state snapshots, the solve options'
 * defaults. (The failure helper model_fail is in library.c, the work that
 * follows the engaged locks in data_sync.c: both sit below every pipeline
 * file, so that no file calls back into one that calls it.)
 *
 * All working memory of a solve is allocated here, sized from the robot
 * (MuJoCo's rule: no allocation after initialisation). The GSL solvers are
 * allocated once per possible unknown count (3n + 3k, k = 0..n_lock-1
 * portions) so that a lock-set change never allocates.
 */
#include <assert.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_multiroots.h>

#include "model_internal.h"

struct tdcr_state {
  int n_q;
  double* q;
  int n_engaged;
  int engaged[TDCR_MAX_LOCKS];
  int n_portion;
  tdcr_portion portion[TDCR_MAX_LOCKS];
  double tension[TDCR_MAX_TENDONS];
  double displacement[TDCR_MAX_TENDONS];
  int fric_dir[TDCR_MAX_TENDONS];
  double gravity[3];
  int n_load;
  tdcr_load load[2 * TDCR_MAX_STEP_LOADS];
  int has_equilibrium;
  /* the solver's factorisation at this state (newton.c), so that a step
     started from a restored state begins with chord steps instead of a
     fresh Jacobian; lu_cap = 0 in the solver's own rollback snapshot */
  int lu_cap; /* unknowns the buffers hold (n_max), 0: none kept */
  int lu_valid, lu_sig, lu_M, n_broyden;
  double lu_alpha;
  double* lu;  /* LU factors, lu_M x lu_M */
  int* perm;   /* (lu_M) */
  double* bro; /* Broyden updates: u then s, MODEL_BROYDEN_MAX x lu_M each */
};

/* ------------------------------------------------------------ options */

void tdcr_solve_opts_default(tdcr_solve_opts* o) {
  o->tol_residual = 1e-10;
  o->max_iter = 100;
  o->max_halvings = 12;
  o->length_method = TDCR_LENGTH_QUADRATURE;
  o->chord_points = 8;
  o->quad_points = 4; /* the speed is smooth on a subsegment: 4 nodes match 20 (bench) */
  o->jacobian = TDCR_JAC_ANALYTIC;
  o->model = TDCR_MODEL_AUTO;
}

const char* tdcr_model_kind_str(tdcr_model_kind k) {
  switch (k) {
    case TDCR_MODEL_AUTO:
      return "auto";
    case TDCR_MODEL_FULL:
      return "full";
    case TDCR_MODEL_PLANAR:
      return "planar";
  }
  return "unknown";
}

/* ------------------------------------------------------------ data */

static tdcr_state* state_alloc(const tdcr_robot* r, int with_factor);

static void* xcalloc(size_t n, size_t sz, int* ok) {
  void* p = calloc(n ? n : 1, sz);
  if (!p) *ok = 0;
  return p;
}

tdcr_data* tdcr_data_create(const tdcr_robot* r) {
  int ok = 1, n = r->n_disk;
  tdcr_data* d = calloc(1, sizeof *d);
  model_work* wk = calloc(1, sizeof *wk);
  if (!d || !wk) goto fail;
  d->robot = r;
  d->work = wk;
  tdcr_solve_opts_default(&d->opts);
  int n_lock = r->n_lock > 0 ? r->n_lock : 1;
  /* with the taut tendons' tensions of a displacement-driven solve */
  wk->n_max = 3 * n + 3 * (n_lock - 1) + r->n_tendon;
  d->q = xcalloc(3 * n, sizeof(double), &ok);
  d->pos = xcalloc(3 * (n + 1), sizeof(double), &ok);
  d->rot = xcalloc(9 * (n + 1), sizeof(double), &ok);
  d->portion = xcalloc(TDCR_MAX_LOCKS, sizeof(tdcr_portion), &ok);
  wk->x = xcalloc(wk->n_max, sizeof(double), &ok);
  wk->f = xcalloc(wk->n_max, sizeof(double), &ok);
  wk->f2 = xcalloc(wk->n_max, sizeof(double), &ok);
  wk->xh = xcalloc(wk->n_max, sizeof(double), &ok);
  wk->J = xcalloc((size_t)wk->n_max * wk->n_max, sizeof(double), &ok);
  wk->pos = xcalloc(3 * (n + 1), sizeof(double), &ok);
  wk->rot = xcalloc(9 * (n + 1), sizeof(double), &ok);
  wk->res_q = xcalloc(3 * (size_t)n + 1, sizeof(double), &ok);
  wk->hole = xcalloc(3 * (n + 1) * (r->n_tendon > 0 ? r->n_tendon : 1), sizeof(double), &ok);
  wk->fcum = xcalloc(3 * (n + 2), sizeof(double), &ok);
  wk->mcum = xcalloc(3 * (n + 2), sizeof(double), &ok);
  wk->len = xcalloc(TDCR_MAX_BACKBONES, sizeof(double), &ok);
  wk->portion_of = xcalloc(n + 1, sizeof(int), &ok);
  int nt = r->n_tendon > 0 ? r->n_tendon : 1;
  wk->piece_u = xcalloc(3 * (n + 1) * nt, sizeof(double), &ok);
  wk->piece_len = xcalloc((n + 1) * nt, sizeof(double), &ok);
  wk->piece_T = xcalloc((n + 1) * nt, sizeof(double), &ok);
  wk->piece_c = xcalloc((n + 1) * nt, sizeof(double), &ok);
  wk->fw = xcalloc(3 * (n + 2), sizeof(double), &ok);
  wk->mp = xcalloc(3 * (n + 2), sizeof(double), &ok);
  wk->jac_buf = xcalloc(model_jac_buf_size(r), sizeof(double), &ok);
  wk->wrap_g = xcalloc(6 * (n + 1) * nt, sizeof(double), &ok);
  size_t nn = (size_t)wk->n_max * wk->n_max;
  wk->Jr = xcalloc(nn, sizeof(double), &ok);
  double** vecs[] = {&wk->y,  &wk->yt, &wk->g,  &wk->gt, &wk->dy,
                     &wk->fa, &wk->xn, &wk->xt, &wk->xc, &wk->xb};
  for (size_t v = 0; v < sizeof vecs / sizeof vecs[0]; v++)
    *vecs[v] = xcalloc(wk->n_max, sizeof(double), &ok);
  wk->perm = xcalloc(wk->n_max, sizeof(int), &ok);
  wk->gprev = xcalloc(wk->n_max, sizeof(double), &ok);
  wk->yprev = xcalloc(wk->n_max, sizeof(double), &ok);
  wk->bro_u = xcalloc((size_t)MODEL_BROYDEN_MAX * wk->n_max, sizeof(double), &ok);
  wk->bro_s = xcalloc((size_t)MODEL_BROYDEN_MAX * wk->n_max, sizeof(double), &ok);
  wk->s_idx = xcalloc(2 * wk->n_max, sizeof(int), &ok);
  wk->w_idx = xcalloc(2 * wk->n_max, sizeof(int), &ok);
  wk->s_val = xcalloc(2 * wk->n_max, sizeof(double), &ok);
  wk->w_val = xcalloc(2 * wk->n_max, sizeof(double), &ok);
  for (int k = 0; k < r->n_tendon && k < TDCR_MAX_TENDONS; k++) {
    wk->ct[k] = cos(r->tendon_angle[k]);
    wk->st[k] = sin(r->tendon_angle[k]);
  }
  for (int b = 0; b < r->n_backbone && b < TDCR_MAX_BACKBONES; b++) {
    wk->cb[b] = cos(r->backbone_angle[b]);
    wk->sb[b] = sin(r->backbone_angle[b]);
  }
  wk->solver = xcalloc(n_lock, sizeof(void*), &ok);
  if (!ok) goto fail;
  for (int k = 0; k < n_lock; k++) {
    wk->solver[k] = gsl_multiroot_fdfsolver_alloc(gsl_multiroot_fdfsolver_hybridsj, 3 * n + 3 * k);
    if (!wk->solver[k]) goto fail;
  }
  wk->n_solver = n_lock;
  wk->saved = state_alloc(r, 0);
  if (!wk->saved) goto fail;
  tdcr_data_reset(r, d);
  return d;
fail:
  if (d && !d->work) free(wk);
  tdcr_data_destroy(d);
  return NULL;
}

void tdcr_data_destroy(tdcr_data* d) {
  if (!d) return;
  model_work* wk = d->work;
  if (wk) {
    for (int k = 0; wk->solver && k < wk->n_solver; k++)
      gsl_multiroot_fdfsolver_free(wk->solver[k]);
    free(wk->solver);
    tdcr_state_destroy(wk->saved);
    free(wk->x);
    free(wk->f);
    free(wk->f2);
    free(wk->xh);
    free(wk->J);
    free(wk->pos);
    free(wk->rot);
    free(wk->res_q);
    free(wk->hole);
    free(wk->fcum);
    free(wk->mcum);
    free(wk->len);
    free(wk->portion_of);
    free(wk->piece_u);
    free(wk->piece_len);
    free(wk->piece_T);
    free(wk->piece_c);
    free(wk->fw);
    free(wk->mp);
    free(wk->jac_buf);
    free(wk->wrap_g);
    double* vecs[] = {wk->Jr, wk->y,  wk->yt, wk->g,  wk->gt, wk->dy,
                      wk->fa, wk->xn, wk->xt, wk->xc, wk->xb};
    for (size_t v = 0; v < sizeof vecs / sizeof vecs[0]; v++) free(vecs[v]);
    free(wk->perm);
    free(wk->gprev);
    free(wk->yprev);
    free(wk->bro_u);
    free(wk->bro_s);
    free(wk->s_idx);
    free(wk->w_idx);
    free(wk->s_val);
    free(wk->w_val);
    free(wk);
  }
  free(d->q);
  free(d->pos);
  free(d->rot);
  free(d->portion);
  free(d);
}

void tdcr_data_reset(const tdcr_robot* r, tdcr_data* d) {
  /* debug builds: a data object is only ever used with the robot it was made for */
  assert(d->robot == r);
  ((model_work*)d->work)->lu_valid = 0; /* a reset data solves cold */
  memset(d->q, 0, 3 * r->n_disk * sizeof(double));
  d->n_engaged = 0;
  d->n_portion = 0;
  memset(d->tension, 0, sizeof d->tension);
  memset(d->displacement, 0, sizeof d->displacement); /* straight: every path as L0 */
  d->n_active = 0;
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) d->fric_dir[k] = 1;
  memset(d->gravity, 0, sizeof d->gravity);
  d->n_load = 0;
  d->has_equilibrium = 1; /* straight and unloaded is an equilibrium */
  d->converged = 1;
  d->iterations = 0;
  d->n_eval = 0;
  d->residual = 0.0;
  d->constraint_residual = 0.0;
  d->errmsg[0] = '\0';
  model_update_portion_map(r, d);
  model_sync_friction(r, d);
  tdcr_forward(r, d);
}

/* A snapshot; with_factor also makes room for the solver's factorisation
 * (about 8 (n_max^2 + 16 n_max) bytes). */
static tdcr_state* state_alloc(const tdcr_robot* r, int with_factor) {
  tdcr_state* s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->n_q = 3 * r->n_disk;
  s->q = calloc(s->n_q, sizeof(double));
  int ok = s->q != NULL;
  if (ok && with_factor) {
    int n_lock = r->n_lock > 0 ? r->n_lock : 1;
    int m = 3 * r->n_disk + 3 * (n_lock - 1) + r->n_tendon; /* as n_max */
    s->lu = calloc((size_t)m * m, sizeof(double));
    s->perm = calloc((size_t)m, sizeof(int));
    s->bro = calloc((size_t)2 * MODEL_BROYDEN_MAX * m, sizeof(double));
    ok = s->lu && s->perm && s->bro;
    s->lu_cap = m;
  }
  if (!ok) {
    tdcr_state_destroy(s);
    return NULL;
  }
  return s;
}

tdcr_state* tdcr_state_create(const tdcr_robot* r) {
  return state_alloc(r, 1);
}

void tdcr_state_destroy(tdcr_state* s) {
  if (!s) return;
  free(s->q);
  free(s->lu);
  free(s->perm);
  free(s->bro);
  free(s);
}

static void save_factor(const model_work* wk, tdcr_state* s) {
  s->lu_valid = wk->lu_valid && s->lu_cap >= wk->lu_M;
  if (!s->lu_valid) return;
  int M = wk->lu_M, B = MODEL_BROYDEN_MAX;
  s->lu_sig = wk->lu_sig;
  s->lu_M = M;
  s->lu_alpha = wk->lu_alpha;
  s->n_broyden = wk->n_broyden;
  memcpy(s->lu, wk->Jr, (size_t)M * M * sizeof(double));
  memcpy(s->perm, wk->perm, (size_t)M * sizeof(int));
  for (int k = 0; k < wk->n_broyden; k++) {
    memcpy(s->bro + (size_t)k * M, wk->bro_u + (size_t)k * wk->n_max, M * sizeof(double));
    memcpy(s->bro + (size_t)(B + k) * M, wk->bro_s + (size_t)k * wk->n_max, M * sizeof(double));
  }
}

/* A state without a factorisation leaves the data's own in place: it may
 * still serve a nearby state, and newton.c refreshes it when it does not
 * contract. */
static void restore_factor(model_work* wk, const tdcr_state* s) {
  if (!s->lu_valid) return;
  int M = s->lu_M, B = MODEL_BROYDEN_MAX;
  memcpy(wk->Jr, s->lu, (size_t)M * M * sizeof(double));
  memcpy(wk->perm, s->perm, (size_t)M * sizeof(int));
  for (int k = 0; k < s->n_broyden; k++) {
    memcpy(wk->bro_u + (size_t)k * wk->n_max, s->bro + (size_t)k * M, M * sizeof(double));
    memcpy(wk->bro_s + (size_t)k * wk->n_max, s->bro + (size_t)(B + k) * M, M * sizeof(double));
  }
  wk->n_broyden = s->n_broyden;
  wk->lu_valid = 1;
  wk->lu_sig = s->lu_sig;
  wk->lu_M = M;
  wk->lu_alpha = s->lu_alpha;
}

void tdcr_state_save(const tdcr_data* d, tdcr_state* s) {
  memcpy(s->q, d->q, s->n_q * sizeof(double));
  s->n_engaged = d->n_engaged;
  memcpy(s->engaged, d->engaged, sizeof s->engaged);
  s->n_portion = d->n_portion;
  memcpy(s->portion, d->portion, d->n_portion * sizeof(tdcr_portion));
  memcpy(s->tension, d->tension, sizeof s->tension);
  memcpy(s->displacement, d->displacement, sizeof s->displacement);
  memcpy(s->fric_dir, d->fric_dir, sizeof s->fric_dir);
  memcpy(s->gravity, d->gravity, sizeof s->gravity);
  s->n_load = d->n_load;
  memcpy(s->load, d->load, sizeof s->load);
  s->has_equilibrium = d->has_equilibrium;
  if (s->lu_cap) save_factor(d->work, s);
}

int model_state_guess(const tdcr_data* d, const tdcr_state* g, double* x) {
  if (!g->has_equilibrium || g->n_engaged != d->n_engaged || g->n_portion != d->n_portion ||
      g->n_q != 3 * d->robot->n_disk)
    return 0;
  for (int i = 0; i < d->n_engaged; i++)
    if (g->engaged[i] != d->engaged[i]) return 0;
  for (int p = 0; p < d->n_portion; p++)
    if (g->portion[p].p != d->portion[p].p || g->portion[p].q != d->portion[p].q) return 0;
  memcpy(x, g->q, (size_t)g->n_q * sizeof(double));
  for (int p = 0; p < d->n_portion; p++)
    memcpy(x + g->n_q + 3 * p, g->portion[p].moment, 3 * sizeof(double));
  if (g->lu_cap) restore_factor(d->work, g);
  return 1;
}

void tdcr_state_restore(const tdcr_robot* r, tdcr_data* d, const tdcr_state* s) {
  assert(d->robot == r);
  memcpy(d->q, s->q, s->n_q * sizeof(double));
  d->n_engaged = s->n_engaged;
  memcpy(d->engaged, s->engaged, sizeof s->engaged);
  d->n_portion = s->n_portion;
  memcpy(d->portion, s->portion, s->n_portion * sizeof(tdcr_portion));
  memcpy(d->tension, s->tension, sizeof s->tension);
  memcpy(d->displacement, s->displacement, sizeof s->displacement);
  memcpy(d->fric_dir, s->fric_dir, sizeof s->fric_dir);
  memcpy(d->gravity, s->gravity, sizeof s->gravity);
  d->n_load = s->n_load;
  memcpy(d->load, s->load, sizeof s->load);
  d->has_equilibrium = s->has_equilibrium;
  if (s->lu_cap) restore_factor(d->work, s);
  model_update_portion_map(r, d);
  model_sync_friction(r, d);
  tdcr_forward(r, d);
}

int tdcr_n_unknown(const tdcr_robot* r, const tdcr_data* d) {
  assert(d->robot == r);
  return model_n_unknown(r, d);
}
