/* cosserat_solve.c: one step of a lock/tension sequence with the Cosserat
 * model, as tdcr_solve_step does it for the PCC model (CONVENTIONS.md,
 * Locking): new locks engage at the current equilibrium, each newly formed
 * portion records its held values (bending-angle vector from the passive
 * backbones' lengths and total twist) from that equilibrium, friction
 * directions follow each tendon's tension change, and the shooting is solved
 * warm-started from the previous equilibrium; if that fails, the scene is
 * blended from the previous one with step halving. */
#include <math.h>
#include <string.h>

#include "cosserat_internal.h"
#include "tdcr_math.h"

static int find_engaged(const tdcr_cosserat_data* d, int disk) {
  for (int i = 0; i < d->n_engaged; i++)
    if (d->engaged[i] == disk) return i;
  return -1;
}

/* portions of the new lock set; unchanged ones keep their values */
static void update_portions(const tdcr_robot* r, tdcr_cosserat_data* d, const tdcr_step* s) {
  cos_work* wk = d->work;
  tdcr_portion fresh[TDCR_MAX_LOCKS];
  double zl[3 * TDCR_MAX_LOCKS];
  int n = 0;
  for (int i = 0; i + 1 < s->n_lock; i++) {
    int p = s->lock[i], q = s->lock[i + 1], old = -1;
    int a = find_engaged(d, p), b = find_engaged(d, q);
    if (a >= 0 && b == a + 1)
      for (int k = 0; k < d->n_portion; k++)
        if (d->portion[k].p == p && d->portion[k].q == q) old = k;
    if (old >= 0) {
      memcpy(zl + 3 * n, d->z + 6 + 3 * old, 3 * sizeof(double));
      fresh[n++] = d->portion[old];
      continue;
    }
    tdcr_portion* po = fresh + n;
    memset(po, 0, sizeof *po);
    po->p = p;
    po->q = q;
    for (int j = p + 1; j <= q; j++)
      for (int c = 0; c < 3; c++) po->target[c] += wk->cseg[3 * j + c];
    po->recorded_twist = po->target[2];
    memset(zl + 3 * n, 0, 3 * sizeof(double));
    n++;
  }
  memcpy(d->portion, fresh, n * sizeof(tdcr_portion));
  memcpy(d->z + 6, zl, 3 * n * sizeof(double));
  d->n_portion = n;
  d->n_engaged = s->n_lock;
  memcpy(d->engaged, s->lock, s->n_lock * sizeof(int));
  cos_update_portion_map(r, d);
  wk->y_valid = 0;
}

/* The PCC model's checks of a step (tdcr_step_check), and tensions only:
 * displacement input is the PCC model's (docs/displacement.md). */
static tdcr_status check_step(const tdcr_robot* r, tdcr_cosserat_data* d, const tdcr_step* s) {
  if (s->input == TDCR_INPUT_DISPLACEMENT)
    return cos_fail(d, TDCR_EINVAL, "the Cosserat model takes tensions, not displacements");
  return tdcr_step_check(r, s, d->errmsg, sizeof d->errmsg);
}

typedef struct scene {
  double tension[TDCR_MAX_TENDONS];
  double fric[TDCR_MAX_TENDONS];
  double gravity[3];
  int n_load;
  tdcr_load load[2 * TDCR_MAX_STEP_LOADS];
} scene;

static void set_blend(const tdcr_robot* r, tdcr_cosserat_data* d, const scene* a, const scene* b,
                      double t) {
  cos_work* wk = d->work;
  for (int k = 0; k < r->n_tendon; k++) {
    d->tension[k] = (1 - t) * a->tension[k] + t * b->tension[k];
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

/* The base wrench a scene's loads would need at d's current shape: with
 * tendons through the disks, a tendon (a free body pulled at the base hole
 * along the first piece) loads the rod with -T e_z and T (-r_y, r_x, 0)
 * whatever the shape (to the first piece's tilt); weights and point loads at
 * the current disk positions. Continuous tendons are inside the wrench's
 * cross-section: they add nothing. Used to move the start of a solve by the
 * change of scene, so that a cold solve starts close. */
static void scene_wrench(const tdcr_robot* r, const tdcr_cosserat_data* d, const scene* sc,
                         double w[6]) {
  memset(w, 0, 6 * sizeof(double));
  if (d->opts.tendons == TDCR_COSSERAT_DISCRETE)
    for (int k = 0; k < r->n_tendon; k++) {
      double T = sc->tension[k], rx = r->pitch_tendon * cos(r->tendon_angle[k]),
             ry = r->pitch_tendon * sin(r->tendon_angle[k]);
      w[2] -= T;
      w[3] -= T * ry;
      w[4] += T * rx;
    }
  for (int j = 1; j <= r->n_disk; j++) {
    double m = r->disk_mass[j] + (tdcr_robot_has_lock(r, j) ? r->lock_mass : 0.0), F[3];
    for (int c = 0; c < 3; c++) F[c] = m * sc->gravity[c];
    for (int l = 0; l < sc->n_load; l++)
      if (sc->load[l].disk == j)
        for (int c = 0; c < 3; c++) {
          F[c] += sc->load[l].force[c];
          w[3 + c] += sc->load[l].moment[c];
        }
    const double* p = d->pos + 3 * j;
    w[0] += F[0];
    w[1] += F[1];
    w[2] += F[2];
    w[3] += p[1] * F[2] - p[2] * F[1];
    w[4] += p[2] * F[0] - p[0] * F[2];
    w[5] += p[0] * F[1] - p[1] * F[0];
  }
}

static void predict(const tdcr_robot* r, const tdcr_cosserat_data* d, const scene* from,
                    const scene* to, double* z) {
  double a[6], b[6];
  scene_wrench(r, d, from, a);
  scene_wrench(r, d, to, b);
  for (int i = 0; i < 6; i++) z[i] += b[i] - a[i];
}

/* the scene (1 - t) a + t b, as set_blend makes it */
static void blend_scene(const scene* a, const scene* b, double t, scene* out) {
  *out = *b;
  for (int k = 0; k < TDCR_MAX_TENDONS; k++)
    out->tension[k] = (1 - t) * a->tension[k] + t * b->tension[k];
  for (int c = 0; c < 3; c++) out->gravity[c] = (1 - t) * a->gravity[c] + t * b->gravity[c];
  out->n_load = 0;
  for (int pass = 0; pass < 2; pass++) {
    const scene* sc = pass ? b : a;
    double w = pass ? t : 1 - t;
    for (int l = 0; l < sc->n_load && out->n_load < 2 * TDCR_MAX_STEP_LOADS; l++) {
      tdcr_load* ld = out->load + out->n_load++;
      *ld = sc->load[l];
      for (int c = 0; c < 3; c++) {
        ld->force[c] *= w;
        ld->moment[c] *= w;
      }
    }
  }
}

static void save(tdcr_cosserat_data* d) {
  cos_work* wk = d->work;
  memcpy(wk->zsave, d->z, COS_MAX_Z * sizeof(double));
  wk->s_n_engaged = d->n_engaged;
  memcpy(wk->s_engaged, d->engaged, sizeof d->engaged);
  wk->s_n_portion = d->n_portion;
  memcpy(wk->s_portion, d->portion, TDCR_MAX_LOCKS * sizeof(tdcr_portion));
  memcpy(wk->s_tension, d->tension, sizeof d->tension);
  memcpy(wk->s_fric, d->fric_dir, sizeof d->fric_dir);
  memcpy(wk->s_gravity, d->gravity, sizeof d->gravity);
  wk->s_n_load = d->n_load;
  memcpy(wk->s_load, d->load, sizeof d->load);
  wk->s_has_eq = d->has_equilibrium;
}

static void restore(const tdcr_robot* r, tdcr_cosserat_data* d) {
  cos_work* wk = d->work;
  memcpy(d->z, wk->zsave, COS_MAX_Z * sizeof(double));
  d->n_engaged = wk->s_n_engaged;
  memcpy(d->engaged, wk->s_engaged, sizeof d->engaged);
  d->n_portion = wk->s_n_portion;
  memcpy(d->portion, wk->s_portion, TDCR_MAX_LOCKS * sizeof(tdcr_portion));
  memcpy(d->tension, wk->s_tension, sizeof d->tension);
  memcpy(d->fric_dir, wk->s_fric, sizeof d->fric_dir);
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) wk->fric_signed[k] = d->fric_dir[k];
  memcpy(d->gravity, wk->s_gravity, sizeof d->gravity);
  d->n_load = wk->s_n_load;
  memcpy(d->load, wk->s_load, sizeof d->load);
  d->has_equilibrium = wk->s_has_eq;
  cos_update_portion_map(r, d);
  wk->y_valid = 0;
  /* the frames and held-value integrals of the restored equilibrium */
  cos_shoot(r, d, d->z, wk->f, NULL);
}

tdcr_status tdcr_cosserat_shoot(const tdcr_robot* r, tdcr_cosserat_data* d, const double* z,
                                double* f, double* J) {
  cos_update_portion_map(r, d);
  if (cos_shoot(r, d, z, f, J))
    return cos_fail(d, TDCR_ENUMERIC, "shooting: non-finite state or no disk balance");
  return TDCR_OK;
}

tdcr_status tdcr_cosserat_solve_step(const tdcr_robot* r, tdcr_cosserat_data* d,
                                     const tdcr_step* s) {
  cos_work* wk = d->work;
  d->iterations = 0;
  wk->n_eval = 0;
  d->errmsg[0] = '\0';
  tdcr_status st = check_step(r, d, s);
  if (st) return st;
  save(d);
  scene prev, target;
  memcpy(prev.tension, d->tension, sizeof prev.tension);
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) prev.fric[k] = d->fric_dir[k];
  memcpy(prev.gravity, d->gravity, sizeof prev.gravity);
  prev.n_load = d->n_load;
  memcpy(prev.load, d->load, sizeof prev.load);
  memset(&target, 0, sizeof target);
  for (int k = 0; k < r->n_tendon; k++) {
    target.tension[k] = s->tension[k] + r->pretension;
    double dt = target.tension[k] - d->tension[k];
    double eps = 1e-12 * (1.0 + fabs(d->tension[k]));
    if (dt > eps) d->fric_dir[k] = 1;
    if (dt < -eps) d->fric_dir[k] = -1;
  }
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) target.fric[k] = d->fric_dir[k];
  memcpy(target.gravity, s->gravity, sizeof target.gravity);
  target.n_load = s->n_load;
  memcpy(target.load, s->load, s->n_load * sizeof(tdcr_load));
  update_portions(r, d, s);
  int N = tdcr_cosserat_n_unknown(r, d);
  double res = (double)INFINITY, z0[COS_MAX_Z], zb[COS_MAX_Z];
  memcpy(z0, d->z, N * sizeof(double));
  set_blend(r, d, &prev, &target, 1.0);
  predict(r, d, &prev, &target, d->z);
  int ok = cos_newton(r, d, d->z, &res);
  if (!ok) { /* continuation from the previous equilibrium */
    memcpy(d->z, z0, N * sizeof(double));
    double t = 0.0, h = 0.5;
    int halvings = 0;
    ok = 1;
    cos_shoot(r, d, d->z, wk->f, NULL); /* frames of the previous equilibrium */
    while (t < 1.0) {
      double tt = t + h > 1.0 ? 1.0 : t + h;
      scene sa, sb;
      blend_scene(&prev, &target, t, &sa);
      blend_scene(&prev, &target, tt, &sb);
      memcpy(zb, d->z, N * sizeof(double));
      predict(r, d, &sa, &sb, zb);
      set_blend(r, d, &prev, &target, tt);
      wk->y_valid = 0;
      if (cos_newton(r, d, zb, &res)) {
        memcpy(d->z, zb, N * sizeof(double));
        t = tt;
        h *= 2.0;
      } else if (++halvings > d->opts.max_halvings) {
        ok = 0;
        break;
      } else {
        h *= 0.5;
        set_blend(r, d, &prev, &target, t);
        wk->y_valid = 0;
        cos_shoot(r, d, d->z, wk->f, NULL); /* frames of the last blend reached */
      }
    }
    set_blend(r, d, &prev, &target, 1.0);
    if (ok) {
      ok = cos_newton(r, d, d->z, &res); /* refresh frames at the final scene */
    }
  }
  d->n_eval = (int)wk->n_eval;
  if (!ok) {
    int iters = d->iterations, nev = d->n_eval;
    restore(r, d);
    d->converged = 0;
    d->iterations = iters;
    d->n_eval = nev;
    d->residual = res;
    return cos_fail(d, TDCR_ENOCONV, "no Cosserat equilibrium to %.1e N*m (best residual %.3e N*m)",
                    d->opts.tol_residual, res);
  }
  d->converged = 1;
  d->has_equilibrium = 1;
  d->residual = res;
  d->constraint_residual = 0.0;
  for (int p = 0; p < d->n_portion; p++) {
    tdcr_portion* po = d->portion + p;
    memcpy(po->moment, d->z + 6 + 3 * p, sizeof po->moment);
    for (int c = 0; c < 2; c++) {
      double e = fabs(wk->c[3 * p + c] - po->target[c]) * r->pitch_backbone;
      if (e > d->constraint_residual) d->constraint_residual = e;
    }
  }
  return TDCR_OK;
}

tdcr_status tdcr_cosserat_solve_sequence(const tdcr_robot* r, tdcr_cosserat_data* d,
                                         const tdcr_sequence* s, int* failed_step) {
  if (failed_step) *failed_step = -1;
  for (int i = 0; i < s->n_step; i++) {
    tdcr_status st = tdcr_cosserat_solve_step(r, d, s->step + i);
    if (st) {
      if (failed_step) *failed_step = i;
      return st;
    }
  }
  return TDCR_OK;
}
