/* solve.c: one step of a lock/tension sequence.
 *
 * tdcr_solve_step moves the data from one equilibrium to the next:
 * it engages and releases locks at the current equilibrium (docs/conventions.md,
 * Locking), sets each tendon's friction direction from its tension change,
 * then solves the residual of statics.c with GSL's hybridsj (Powell's
 * dogleg, the family of the paper's MATLAB fsolve). If the direct solve from
 * the previous equilibrium fails, it continues from that equilibrium by load
 * stepping: the scene (tensions, gravity, loads) is blended from the previous
 * step's to the new one, and a blend step that fails is halved, up to
 * opts.max_halvings times. On failure the data is restored to the previous
 * equilibrium and TDCR_ENOCONV returned with the best residual reached.
 */
#include <assert.h>
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>

#include "model_internal.h"
#include "tdcr_math.h"

typedef struct solve_ctx {
  const tdcr_robot* r;
  tdcr_data* d;
} solve_ctx;

static int cb_f(const gsl_vector* x, void* p, gsl_vector* f) {
  solve_ctx* c = p;
  return model_residual(c->r, c->d, x->data, f->data);
}

static int cb_df(const gsl_vector* x, void* p, gsl_matrix* J) {
  solve_ctx* c = p;
  model_work* wk = c->d->work;
  int N = (int)x->size;
  int st = model_jacobian(c->r, c->d, x->data, wk->J);
  if (st) return st;
  for (int i = 0; i < N; i++) memcpy(J->data + i * J->tda, wk->J + i * N, N * sizeof(double));
  return GSL_SUCCESS;
}

static int cb_fdf(const gsl_vector* x, void* p, gsl_vector* f, gsl_matrix* J) {
  int st = cb_f(x, p, f);
  return st ? st : cb_df(x, p, J);
}

/* GSL's hybridsj on the full model from x (updated in place). */
static int solve_dogleg(const tdcr_robot* r, tdcr_data* d, double* x, double* res) {
  model_work* wk = d->work;
  int N = tdcr_n_unknown(r, d);
  solve_ctx ctx = {r, d};
  gsl_multiroot_fdfsolver* s = wk->solver[d->n_portion];
  gsl_multiroot_function_fdf fdf = {cb_f, cb_df, cb_fdf, (size_t)N, &ctx};
  gsl_vector_view xv = gsl_vector_view_array(x, N);
  if (gsl_multiroot_fdfsolver_set(s, &fdf, &xv.vector) != GSL_SUCCESS) return 0;
  int ok = 0;
  for (int it = 0; it < d->opts.max_iter; it++) {
    int st = gsl_multiroot_fdfsolver_iterate(s);
    d->iterations++;
    double rn = tdcr_norm_inf(s->f->data, N);
    if (rn < *res) {
      *res = rn;
      memcpy(x, s->x->data, N * sizeof(double));
    }
    if (rn <= d->opts.tol_residual) {
      ok = 1;
      break;
    }
    if (st != GSL_SUCCESS) break; /* GSL_ENOPROG(J) or a bad evaluation */
  }
  return ok;
}

/* Solve the current scene from x (updated in place): the reduced model the
 * scene allows, else full Newton, else the dogleg. Returns 1 if the full
 * residual reached tol_residual; *res gets the final residual and
 * d->model_used the model that solved it. */
static int solve_scene(const tdcr_robot* r, tdcr_data* d, double* x, double* res) {
  model_work* wk = d->work;
  int N = tdcr_n_unknown(r, d);
  if (model_residual(r, d, x, wk->f2) != GSL_SUCCESS) {
    *res = (double)INFINITY;
    return 0;
  }
  *res = tdcr_norm_inf(wk->f2, N);
  double alpha = 0.0, r2 = *res;
  /* a displacement-driven scene has the tensions among its unknowns: no
     reduced basis and no GSL solver are sized for them, so full Newton only
     (continuation still backs it up) */
  int planar =
      !wk->disp_mode && d->opts.model == TDCR_MODEL_AUTO && model_planar_scene(r, d, &alpha);
  d->model_used = planar ? TDCR_MODEL_PLANAR : TDCR_MODEL_FULL;
  if (*res <= d->opts.tol_residual) return 1;
  memcpy(wk->xc, x, N * sizeof(double));
  if (planar && model_newton(r, d, TDCR_MODEL_PLANAR, alpha, wk->xc, wk->f2, &r2)) {
    memcpy(x, wk->xc, N * sizeof(double));
    *res = r2;
    return 1;
  }
  d->model_used = TDCR_MODEL_FULL;
  memcpy(wk->xc, x, N * sizeof(double));
  /* without a planar attempt, the frames and f2 are still those of x */
  if (model_newton(r, d, TDCR_MODEL_FULL, 0.0, wk->xc, planar ? NULL : wk->f2, &r2)) {
    memcpy(x, wk->xc, N * sizeof(double));
    *res = r2;
    return 1;
  }
  if (wk->disp_mode) {
    *res = r2;
    return 0;
  }
  return solve_dogleg(r, d, x, res);
}

/* ---------------------------------------------------------------- locks */

static int find_engaged(const tdcr_data* d, int disk) {
  for (int i = 0; i < d->n_engaged; i++)
    if (d->engaged[i] == disk) return i;
  return -1;
}

/* Portions of the new lock set: a pair of consecutive engaged disks that
 * was already a portion keeps its recorded values; any other pair (newly
 * engaged, or merged by a release) records the current configuration. */
static void update_portions(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s) {
  tdcr_portion fresh[TDCR_MAX_LOCKS];
  int n = 0;
  for (int i = 0; i + 1 < s->n_lock; i++) {
    int p = s->lock[i], q = s->lock[i + 1], old = -1;
    int a = find_engaged(d, p), b = find_engaged(d, q);
    if (a >= 0 && b == a + 1)
      for (int k = 0; k < d->n_portion; k++)
        if (d->portion[k].p == p && d->portion[k].q == q) old = k;
    if (old >= 0) {
      fresh[n++] = d->portion[old];
      continue;
    }
    tdcr_portion* po = fresh + n++;
    memset(po, 0, sizeof *po);
    po->p = p;
    po->q = q;
    model_portion_lengths(r, d, d->q, p, q, po->recorded);
    memcpy(po->current, po->recorded, sizeof po->current);
    model_portion_measure(r, po->recorded, d->q, p, q, po->target);
    po->recorded_twist = po->target[2];
  }
  memcpy(d->portion, fresh, n * sizeof(tdcr_portion));
  d->n_portion = n;
  d->n_engaged = s->n_lock;
  memcpy(d->engaged, s->lock, s->n_lock * sizeof(int));
  model_update_portion_map(r, d);
}

tdcr_status tdcr_step_check(const tdcr_robot* r, const tdcr_step* s, char* err, size_t err_sz) {
  if (s->n_lock < 1 || s->n_lock > TDCR_MAX_LOCKS)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "a step must engage at least one lock");
  for (int i = 0; i < s->n_lock; i++) {
    if (!tdcr_robot_has_lock(r, s->lock[i]))
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "disk %d has no locking mechanism", s->lock[i]);
    if (i > 0 && s->lock[i] <= s->lock[i - 1])
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "locks must be strictly ascending");
  }
  if (s->input != TDCR_INPUT_TENSION && s->input != TDCR_INPUT_DISPLACEMENT)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "a step's input is tensions or displacements");
  for (int k = 0; k < r->n_tendon; k++) {
    if (!isfinite(s->tension[k]) || s->tension[k] < 0.0)
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "tendon %d: tension must be finite and >= 0",
                       k + 1);
    if (s->input == TDCR_INPUT_DISPLACEMENT && !isfinite(s->displacement[k]))
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "tendon %d: displacement must be finite", k + 1);
    if (s->friction_dir[k] < -1 || s->friction_dir[k] > 1 ||
        (s->friction_dir[k] && s->input != TDCR_INPUT_DISPLACEMENT))
      return tdcr_errf(TDCR_EINVAL, err, err_sz,
                       "tendon %d: a friction direction (-1, 0, 1) is given with displacements",
                       k + 1);
  }
  if (s->n_load < 0 || s->n_load > TDCR_MAX_STEP_LOADS)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "too many loads in a step");
  for (int l = 0; l < s->n_load; l++) {
    if (s->load[l].disk < 1 || s->load[l].disk > r->n_disk)
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "load on disk %d: disks are 1..%d",
                       s->load[l].disk, r->n_disk);
    for (int c = 0; c < 3; c++)
      if (!isfinite(s->load[l].force[c]) || !isfinite(s->load[l].moment[c]))
        return tdcr_errf(TDCR_EINVAL, err, err_sz, "load on disk %d is not finite",
                         s->load[l].disk);
  }
  for (int c = 0; c < 3; c++)
    if (!isfinite(s->gravity[c]))
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "gravity is not finite");
  if (s->n_lock > 1) {
    double len[TDCR_MAX_BACKBONES] = {1.0, 1.0, 1.0}, c[3];
    if (r->n_backbone < 3)
      return tdcr_errf(TDCR_EINVAL, err, err_sz,
                       "locking a portion needs at least 3 passive backbones");
    model_portion_measure(r, len, NULL, 0, 0, c);
    if (!isfinite(c[0]) || !isfinite(c[1]))
      return tdcr_errf(TDCR_EINVAL, err, err_sz,
                       "passive backbones are collinear: cannot lock bending");
  }
  return TDCR_OK;
}

static tdcr_status check_step(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s) {
  return tdcr_step_check(r, s, d->errmsg, sizeof d->errmsg);
}

/* ------------------------------------------------------------- scenes */

typedef struct scene {
  double tension[TDCR_MAX_TENDONS];
  double disp[TDCR_MAX_TENDONS]; /* displacements, m (displacement-driven steps) */
  double fric[TDCR_MAX_TENDONS]; /* signed friction direction */
  double gravity[3];
  int n_load;
  tdcr_load load[2 * TDCR_MAX_STEP_LOADS];
} scene;

static void scene_from_data(scene* sc, const tdcr_data* d) {
  memcpy(sc->tension, d->tension, sizeof sc->tension);
  memcpy(sc->disp, d->displacement, sizeof sc->disp);
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) sc->fric[k] = d->fric_dir[k];
  memcpy(sc->gravity, d->gravity, sizeof sc->gravity);
  sc->n_load = d->n_load;
  memcpy(sc->load, d->load, sizeof sc->load);
}

/* d's scene = (1 - t) a + t b; loads of both are kept, scaled. */
static void set_blend(const tdcr_robot* r, tdcr_data* d, const scene* a, const scene* b, double t) {
  model_work* wk = d->work;
  for (int k = 0; k < r->n_tendon; k++) {
    if (wk->disp_mode) /* the tensions are unknowns; the displacements are blended */
      wk->disp_target[k] = (1 - t) * a->disp[k] + t * b->disp[k];
    else
      d->tension[k] = (1 - t) * a->tension[k] + t * b->tension[k];
    /* A tendon whose motion reverses does not flip its friction at once:
       while it sticks, the friction force passes through zero. Blending the
       signed coefficient lets continuation follow that. */
    wk->fric_signed[k] = (1 - t) * a->fric[k] + t * b->fric[k];
  }
  for (int c = 0; c < 3; c++) d->gravity[c] = (1 - t) * a->gravity[c] + t * b->gravity[c];
  d->n_load = 0;
  for (int pass = 0; pass < 2; pass++) {
    const scene* sc = pass ? b : a;
    double w = pass ? t : 1 - t;
    if (w == 0.0) continue;
    for (int l = 0; l < sc->n_load && d->n_load < 2 * TDCR_MAX_STEP_LOADS; l++) {
      tdcr_load* ld = d->load + d->n_load++;
      *ld = sc->load[l];
      for (int c = 0; c < 3; c++) {
        ld->force[c] *= w;
        ld->moment[c] *= w;
      }
    }
  }
}

static void pack(const tdcr_robot* r, const tdcr_data* d, double* x) {
  const model_work* wk = d->work;
  int n3 = 3 * r->n_disk;
  memcpy(x, d->q, n3 * sizeof(double));
  for (int p = 0; p < d->n_portion; p++)
    memcpy(x + n3 + 3 * p, d->portion[p].moment, 3 * sizeof(double));
  if (wk->disp_mode) /* the taut tendons' tensions */
    for (int i = 0; i < wk->n_active; i++) x[n3 + 3 * d->n_portion + i] = d->tension[wk->active[i]];
}

static void unpack(const tdcr_robot* r, tdcr_data* d, const double* x) {
  int n3 = 3 * r->n_disk;
  memcpy(d->q, x, n3 * sizeof(double));
  for (int p = 0; p < d->n_portion; p++)
    memcpy(d->portion[p].moment, x + n3 + 3 * p, 3 * sizeof(double));
  model_tendon_set_tensions(r, d, x);
}

/* Continuation from the previous equilibrium (x) to scene b; each blend
 * step is solved in wk->xb, a buffer no solver uses. */
static int continuation(const tdcr_robot* r, tdcr_data* d, const scene* a, const scene* b,
                        double* x, double* res) {
  model_work* wk = d->work;
  int N = tdcr_n_unknown(r, d), halvings = 0;
  double t = 0.0, h = 0.5;
  while (t < 1.0) {
    double tt = t + h > 1.0 ? 1.0 : t + h;
    memcpy(wk->xb, x, N * sizeof(double));
    set_blend(r, d, a, b, tt);
    if (solve_scene(r, d, wk->xb, res)) {
      memcpy(x, wk->xb, N * sizeof(double));
      t = tt;
      h *= 2.0;
    } else {
      if (++halvings > d->opts.max_halvings) return 0;
      h *= 0.5;
    }
  }
  return 1;
}

static void finish(const tdcr_robot* r, tdcr_data* d, double res) {
  d->residual = res;
  d->converged = 1;
  d->has_equilibrium = 1;
  d->constraint_residual = 0.0;
  model_work* wk = d->work;
  size_t n3 = 3 * (size_t)r->n_disk;
  if (memcmp(wk->res_q, d->q, n3 * sizeof(double)) == 0) { /* the last residual's frames */
    memcpy(d->pos, wk->pos, (n3 + 3) * sizeof(double));
    memcpy(d->rot, wk->rot, 3 * (n3 + 3) * sizeof(double));
  } else {
    tdcr_forward(r, d);
  }
  for (int p = 0; p < d->n_portion; p++) {
    /* elastic locks stretch by design: their springs are rows of the
       residual, so there is no separate constraint to violate */
    if (r->lock_model == TDCR_LOCK_ELASTIC) break;
    tdcr_portion* po = d->portion + p;
    model_portion_lengths(r, d, d->q, po->p, po->q, po->current);
    for (int b = 0; b < r->n_backbone; b++) {
      double e = fabs(po->current[b] - po->recorded[b]);
      if (e > d->constraint_residual) d->constraint_residual = e;
    }
  }
  model_tendon_report(r, d);
}

/* A failed step: back to the previous equilibrium, with the counts and the
 * best residual of the attempt. */
static tdcr_status fail_step(const tdcr_robot* r, tdcr_data* d, double res, const char* what) {
  model_work* wk = d->work;
  int iters = d->iterations, nev = d->n_eval;
  tdcr_state_restore(r, d, wk->saved);
  d->converged = 0;
  d->iterations = iters;
  d->n_eval = nev;
  d->residual = res;
  if (strcmp(what, "no equilibrium") != 0) /* the solves converged; their sets did not */
    return model_fail(d, TDCR_ENOCONV, "%s (last residual %.3e N*m)", what, res);
  return model_fail(d, TDCR_ENOCONV, "%s to %.1e N*m (best residual %.3e N*m)", what,
                    d->opts.tol_residual, res);
}

/* ------------------------------------------------- displacement input */

#define DISP_MAX_PASS 12 /* slack-set and friction-direction passes of one step */

/* Which tendons are taut (act[k]) and which way their friction acts (dir)
 * after a solve at the active set of the work, at d's unpacked solution:
 * 0 when the solution is consistent, else 1 with act or dir changed. A
 * taut tendon must pull (T >= -tol_T; the most negative one is released
 * first), a slack one must not be needed (its path may not be longer than
 * its displacement allows: L0 - L >= d - tol_e; the worst one is taken up
 * first), and a taut tendon's friction follows its tension change, as in a
 * tension-driven step (loading +1, unloading -1, unchanged: either; the
 * largest mismatch is flipped first). */
static int disp_update(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s, const double* t_prev,
                       int* act, int* dir) {
  model_work* wk = d->work;
  double tol_T = d->opts.tol_residual / r->pitch_tendon; /* moment r_d T at the tolerance */
  double tol_e = 10.0 * d->opts.tol_residual / model_tendon_row_scale(r);
  int push = -1, need = -1;
  double worst_T = -tol_T, worst_e = -tol_e;
  tdcr_forward(r, d);
  for (int k = 0; k < r->n_tendon; k++) {
    double T = d->tension[k];
    if (act[k]) {
      if (T < worst_T) {
        worst_T = T;
        push = k;
      }
      continue;
    }
    double L, cl;
    model_tendon_path(r, d, d->pos, d->rot, k, &L, &cl);
    double e = r->tendon_end[k] * r->seg_length - L - wk->disp_target[k];
    if (e < worst_e) {
      worst_e = e;
      need = k;
    }
  }
  if (push >= 0 || need >= 0) {
    if (push >= 0)
      act[push] = 0; /* it would have to push: slack */
    else
      act[need] = 1; /* pulled further than its slack path allows: taut */
    return 1;
  }
  /* one flip per pass, the largest mismatch first: a wrong direction on
     one tendon shifts the others' tensions too */
  int flip = -1;
  double worst = 0.0;
  for (int k = 0; k < r->n_tendon && r->friction != 0.0; k++) {
    if (!act[k] || s->friction_dir[k] != 0) continue; /* pinned by the step */
    double dT = d->tension[k] - t_prev[k];
    int want = dT > tol_T ? 1 : dT < -tol_T ? -1 : dir[k];
    if (want != dir[k] && fabs(dT) > worst) {
      worst = fabs(dT);
      flip = k;
    }
  }
  if (flip < 0) return 0;
  dir[flip] = -dir[flip];
  return 1;
}

/* One solve at the active set act and friction directions dir: from d's
 * current point, else by continuation from the previous equilibrium (then
 * left in d if that fails too). */
static int disp_solve(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s, const scene* prev,
                      scene* target, const int* act, const int* dir, const double* t_prev,
                      double* res) {
  model_work* wk = d->work;
  double* x = wk->x;
  wk->n_active = 0;
  for (int k = 0; k < r->n_tendon; k++) {
    if (act[k]) wk->active[wk->n_active++] = k;
    d->fric_dir[k] = target->fric[k] = dir[k];
  }
  pack(r, d, x);
  set_blend(r, d, prev, target, 1.0);
  if (solve_scene(r, d, x, res)) return 1;
  /* back to the previous equilibrium (its portions re-formed as before) */
  wk->disp_mode = 0;
  tdcr_state_restore(r, d, wk->saved);
  update_portions(r, d, s);
  wk->disp_mode = 1;
  for (int k = 0; k < r->n_tendon; k++) d->fric_dir[k] = dir[k];
  pack(r, d, x);
  int ok = continuation(r, d, prev, target, x, res);
  set_blend(r, d, prev, target, 1.0);
  if (!ok) memcpy(d->tension, t_prev, sizeof d->tension); /* the evaluations wrote them */
  return ok;
}

/* The taut set and friction directions as one number (TDCR_MAX_TENDONS
 * = 16 bits each), to detect a cycle. */
static unsigned long disp_signature(const tdcr_robot* r, const int* act, const int* dir) {
  unsigned long sig = 0;
  for (int k = 0; k < r->n_tendon; k++)
    sig |= (unsigned long)(act[k] != 0) << k | (unsigned long)(dir[k] > 0) << (16 + k);
  return sig;
}

/* A displacement-driven step (tdcr_solve_step after its checks, with the
 * previous equilibrium saved in the work and its scene in prev). The
 * tensions of the taut tendons are unknowns and their length rows
 * residuals (tendon_length.c); which tendons are taut is found by an
 * active-set loop around the smooth solve: every tendon starts taut; a
 * solution that needs a tendon to push releases it, one whose slack tendon
 * would be stretched takes it up, one change per pass; a set that has no
 * solution at all releases the tendon pulled in least since the previous
 * equilibrium. So a slack tendon's tension is exactly 0, each inner solve
 * keeps Newton's quadratic convergence, and where tendons can be taut (a
 * replayed tension-driven step) they are. Returns 1 with d at the solution,
 * or 0 with *msg set. */
static int solve_displacement(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s,
                              const scene* prev, double* res, const char** msg) {
  model_work* wk = d->work;
  scene target;
  memset(&target, 0, sizeof target);
  double t_prev[TDCR_MAX_TENDONS];
  int act[TDCR_MAX_TENDONS], dir[TDCR_MAX_TENDONS], n_act = r->n_tendon;
  memcpy(t_prev, d->tension, sizeof t_prev);
  for (int k = 0; k < r->n_tendon; k++) {
    target.disp[k] = s->displacement[k];
    target.tension[k] = d->tension[k];
    /* first guess: each friction keeps its direction (a tendon that can
       hold either way sticks, as a tension-driven step keeps the direction
       of an unchanged tension); disp_update flips the inconsistent ones */
    dir[k] = s->friction_dir[k] ? s->friction_dir[k] : d->fric_dir[k];
    act[k] = 1;
  }
  memcpy(target.gravity, s->gravity, sizeof target.gravity);
  target.n_load = s->n_load;
  memcpy(target.load, s->load, s->n_load * sizeof(tdcr_load));
  update_portions(r, d, s);
  wk->disp_mode = 1;
  int ok = 0, settled = 0, cycle = 0, n_seen = 0;
  unsigned long seen[DISP_MAX_PASS + 1]; /* the (taut, friction) sets tried */
  *msg = "the slack tendons and friction directions did not settle";
  for (int pass = 0; pass < DISP_MAX_PASS && !settled && !cycle; pass++) {
    seen[n_seen++] = disp_signature(r, act, dir);
    if (!disp_solve(r, d, s, prev, &target, act, dir, t_prev, res)) {
      int drop = -1;
      for (int k = 0; k < r->n_tendon; k++)
        if (act[k] && (drop < 0 || s->displacement[k] - prev->disp[k] <
                                       s->displacement[drop] - prev->disp[drop]))
          drop = k;
      ok = 0;
      *msg = "no equilibrium";
      if (drop < 0 || n_act == 1) break; /* the last taut tendon stays: its set failed */
      act[drop] = 0;
      n_act--;
      continue;
    }
    ok = 1;
    unpack(r, d, wk->x);
    settled = !disp_update(r, d, s, t_prev, act, dir);
    n_act = 0;
    for (int k = 0; k < r->n_tendon; k++) n_act += act[k];
    unsigned long sig = disp_signature(r, act, dir);
    for (int i = 0; !settled && i < n_seen; i++) cycle |= seen[i] == sig;
  }
  wk->disp_mode = 0;
  if (!ok || !settled) {
    /* a cycle between taut sets: no set is consistent to the tolerances.
       With inextensible tendons that is the common tension the
       displacements hardly determine (tendon_length.c) */
    if (ok && cycle)
      *msg = r->tendon_stiffness > 0.0
                 ? "the slack tendons cycle"
                 : "the slack tendons cycle (inextensible tendons: the displacements hardly "
                   "determine their common tension; give tendons.axial_stiffness)";
    else if (ok)
      *msg = "the slack tendons and friction directions did not settle";
    return 0;
  }
  for (int k = 0; k < r->n_tendon; k++) {
    /* a taut tendon at zero tension within the tolerance is reported at 0 */
    if (d->tension[k] < 0.0) d->tension[k] = 0.0;
    double dT = d->tension[k] - t_prev[k], eps = 1e-12 * (1.0 + fabs(t_prev[k]));
    if (!act[k] && dT < -eps) d->fric_dir[k] = -1; /* slack: unloaded, no force */
  }
  model_sync_friction(r, d);
  d->n_active = wk->n_active;
  return 1;
}

/* A solve from a guess stops at 1/100 of the residual tolerance. Its chord
 * iterations converge linearly and so stop just under the tolerance, while a
 * solve from the previous equilibrium (fresh Jacobians, quadratic at the
 * end) usually overshoots it by orders of magnitude; and two solves a
 * finite-difference step apart no longer share a Newton path, so their
 * errors do not cancel in the difference. The search's differences of
 * re-solves (the stiffness phase's gradient) need that margin: without it
 * the gap to the oracle grew (docs/performance.md). It costs about one
 * more chord iteration. */
#define GUESS_TOL_SCALE 0.01

static tdcr_status solve_step(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s,
                              const tdcr_state* guess) {
  /* debug builds: a data object is only ever used with the robot it was made for */
  assert(d->robot == r);
  model_work* wk = d->work;
  d->iterations = 0;
  wk->n_eval = 0;
  wk->n_jac = wk->n_lu = 0;
  d->errmsg[0] = '\0';
  tdcr_status st = check_step(r, d, s);
  if (st) return st;
  model_refresh_quadrature(d);
  tdcr_state_save(d, wk->saved);
  scene prev, target;
  scene_from_data(&prev, d); /* friction directions of the previous equilibrium */
  if (s->input == TDCR_INPUT_DISPLACEMENT) {
    double res = (double)INFINITY;
    const char* msg = "";
    int ok = solve_displacement(r, d, s, &prev, &res, &msg);
    d->n_eval = (int)wk->n_eval;
    d->n_jacobian = (int)wk->n_jac;
    d->n_factor = (int)wk->n_lu;
    if (!ok) return fail_step(r, d, res, msg);
    finish(r, d, res);
    d->model_used = TDCR_MODEL_FULL;
    return TDCR_OK;
  }
  d->n_active = 0;
  for (int k = 0; k < r->n_tendon; k++) {
    target.tension[k] = s->tension[k] + r->pretension;
    double dt = target.tension[k] - d->tension[k];
    double eps = 1e-12 * (1.0 + fabs(d->tension[k]));
    if (dt > eps) d->fric_dir[k] = 1;
    if (dt < -eps) d->fric_dir[k] = -1; /* unchanged: keep the previous direction */
  }
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) target.fric[k] = d->fric_dir[k];
  memcpy(target.gravity, s->gravity, sizeof target.gravity);
  target.n_load = s->n_load;
  memcpy(target.load, s->load, s->n_load * sizeof(tdcr_load));
  update_portions(r, d, s);

  double* x = wk->x;
  double res = (double)INFINITY;
  set_blend(r, d, &prev, &target, 1.0);
  int ok = 0;
  /* from the guess first: it is one of nearby inputs, so Newton needs a
     step or two instead of the whole way from the previous equilibrium */
  if (guess && model_state_guess(d, guess, x)) {
    wk->tol_scale = GUESS_TOL_SCALE;
    ok = solve_scene(r, d, x, &res);
    wk->tol_scale = 1.0;
  }
  if (!ok) {
    pack(r, d, x);
    ok = solve_scene(r, d, x, &res);
  }
  if (!ok) {
    pack(r, d, x); /* restart from the previous equilibrium */
    ok = continuation(r, d, &prev, &target, x, &res);
    set_blend(r, d, &prev, &target, 1.0);
  }
  d->n_eval = (int)wk->n_eval;
  d->n_jacobian = (int)wk->n_jac;
  d->n_factor = (int)wk->n_lu;
  if (!ok) return fail_step(r, d, res, "no equilibrium");
  unpack(r, d, x);
  tdcr_model_kind used = d->model_used;
  finish(r, d, res);
  d->model_used = used;
  return TDCR_OK;
}

tdcr_status tdcr_solve_step(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s) {
  return solve_step(r, d, s, NULL);
}

tdcr_status tdcr_solve_step_from(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s,
                                 const tdcr_state* guess) {
  return solve_step(r, d, s, s->input == TDCR_INPUT_DISPLACEMENT ? NULL : guess);
}
