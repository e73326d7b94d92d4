/* shape.c: the target terms of a goal at an equilibrium: their errors (for
 * reports), the scaled residual the optimisers minimise, and its
 * sensitivity to the last step's tensions.
 *
 * Scaling: a disk term contributes (O_i - target) / tolerance; a direction
 * term (tip direction, portion bend) contributes (z - z_target) / c_tol with
 * the chord tolerance c_tol = 2 sin(tol/2), because the chord |z - z*|
 * between unit vectors is 2 sin(angle/2): a term is within tolerance iff
 * the norm of its three entries is <= 1, and the residual stays smooth
 * (an angle is not differentiable at zero error).
 *
 * Sensitivity (the model's, not differences of re-solves): at an
 * equilibrium F(x, tau) = 0, so dx/dtau = -J^-1 dF/dtau. The residual is
 * affine in the tensions for fixed x and friction directions (every tendon
 * force is the tension times a factor of the geometry), so dF/dtau_k is the
 * exact difference of two residual evaluations. The kinematic part de/dq
 * is a central difference of the forward kinematics (no solve).
 */
#include <math.h>
#include <string.h>

#include "search_internal.h"

static const double* zaxis_col(const double* R, double z[3]) {
  z[0] = R[2];
  z[1] = R[5];
  z[2] = R[8];
  return z;
}

/* direction of disk `to`'s z axis in disk `from`'s frame */
static void portion_dir(const double* rot, int from, int to, double v[3]) {
  const double* Rf = rot + 9 * from;
  double z[3];
  zaxis_col(rot + 9 * to, z);
  for (int i = 0; i < 3; i++) v[i] = Rf[i] * z[0] + Rf[3 + i] * z[1] + Rf[6 + i] * z[2];
}

static void portion_target(const tdcr_target_portion* p, double v[3]) {
  v[0] = sin(p->bend) * cos(p->plane);
  v[1] = sin(p->bend) * sin(p->plane);
  v[2] = cos(p->bend);
}

static double chord_tol(const tdcr_goal* g) {
  return 2.0 * sin(0.5 * g->tolerance_angle);
}

int planner_n_residual(const tdcr_goal* g) {
  return 3 * (g->n_disk + g->has_tip_direction + g->n_portion);
}

void planner_residual(const tdcr_goal* g, const double* pos, const double* rot, int n_disk,
                      double* e) {
  double ct = chord_tol(g), v[3], t[3];
  int m = 0;
  for (int i = 0; i < g->n_disk; i++) {
    const double* p = pos + 3 * g->disk[i].disk;
    for (int c = 0; c < 3; c++) e[m++] = (p[c] - g->disk[i].position[c]) / g->tolerance;
  }
  if (g->has_tip_direction) {
    zaxis_col(rot + 9 * n_disk, v);
    for (int c = 0; c < 3; c++) e[m++] = (v[c] - g->tip_direction[c]) / ct;
  }
  for (int i = 0; i < g->n_portion; i++) {
    portion_dir(rot, g->portion[i].from, g->portion[i].to, v);
    portion_target(&g->portion[i], t);
    for (int c = 0; c < 3; c++) e[m++] = (v[c] - t[c]) / ct;
  }
}

double planner_residual_worst(const tdcr_goal* g, const double* e) {
  double w = 0.0;
  int n = planner_n_residual(g) / 3;
  for (int i = 0; i < n; i++) {
    double s =
        sqrt(e[3 * i] * e[3 * i] + e[3 * i + 1] * e[3 * i + 1] + e[3 * i + 2] * e[3 * i + 2]);
    if (!(s <= w)) w = s; /* NaN propagates as the worst */
  }
  return w;
}

static double angle_between(const double a[3], const double b[3]) {
  double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  return atan2(tdcr_norm3(c), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

int tdcr_goal_errors(const tdcr_goal* g, const tdcr_data* d, tdcr_term_error* terms,
                     double* worst) {
  int n = 0, nd = d->robot->n_disk;
  double w = 0.0, v[3], t[3];
  for (int i = 0; i < g->n_disk; i++, n++) {
    tdcr_term_error* te = &terms[n];
    const double* p = d->pos + 3 * g->disk[i].disk;
    double dv[3] = {p[0] - g->disk[i].position[0], p[1] - g->disk[i].position[1],
                    p[2] - g->disk[i].position[2]};
    te->kind = TDCR_TERM_DISK;
    te->index = i;
    te->error = tdcr_norm3(dv);
    te->tolerance = g->tolerance;
    memcpy(te->actual, p, sizeof te->actual);
  }
  if (g->has_tip_direction) {
    tdcr_term_error* te = &terms[n++];
    zaxis_col(d->rot + 9 * nd, v);
    te->kind = TDCR_TERM_TIP_DIRECTION;
    te->index = 0;
    te->error = angle_between(v, g->tip_direction);
    te->tolerance = g->tolerance_angle;
    memcpy(te->actual, v, sizeof te->actual);
  }
  for (int i = 0; i < g->n_portion; i++) {
    tdcr_term_error* te = &terms[n++];
    portion_dir(d->rot, g->portion[i].from, g->portion[i].to, v);
    portion_target(&g->portion[i], t);
    te->kind = TDCR_TERM_PORTION;
    te->index = i;
    te->error = angle_between(v, t);
    te->tolerance = g->tolerance_angle;
    te->actual[0] = atan2(sqrt(v[0] * v[0] + v[1] * v[1]), v[2]);
    te->actual[1] = atan2(v[1], v[0]);
    te->actual[2] = 0.0;
  }
  for (int i = 0; i < n; i++) {
    terms[i].within = terms[i].error <= terms[i].tolerance;
    double ratio = terms[i].error / terms[i].tolerance;
    if (!(ratio <= w)) w = ratio;
  }
  if (worst) *worst = w;
  return n;
}

/* ------------------------------------------------------------ sensitivity */

double planner_eval_residual(planner_runner* run) {
  planner_residual(run->g, run->d->pos, run->d->rot, run->r->n_disk, run->e);
  return planner_residual_worst(run->g, run->e);
}

/* highest disk a term looks at: subsegments beyond it do not move the terms */
static int max_term_disk(const tdcr_goal* g, int n_disk) {
  int m = 0;
  for (int i = 0; i < g->n_disk; i++)
    if (g->disk[i].disk > m) m = g->disk[i].disk;
  if (g->has_tip_direction) m = n_disk;
  for (int i = 0; i < g->n_portion; i++)
    if (g->portion[i].to > m) m = g->portion[i].to;
  return m;
}

/* Analytic: a change of subsegment c's configuration moves disks >= c
 * rigidly (tdcr_subsegment_motion). A disk term moves with its disk, the
 * tip direction turns with the tip, and a portion's relative direction
 * turns only while its `from` frame stays (from < c <= to). Exact, where
 * central differences of the kinematics cost 6n forward passes. */
void planner_kinematic_jacobian(planner_runner* run) {
  const tdcr_robot* r = run->r;
  const tdcr_goal* g = run->g;
  const tdcr_data* d = run->d;
  double* dedq = run->dedq;
  int n3 = 3 * r->n_disk, nr = run->n_res, top = max_term_disk(g, r->n_disk);
  double ct = chord_tol(g);
  memset(dedq, 0, (size_t)nr * (size_t)n3 * sizeof(double));
  for (int c = 1; c <= top; c++) {
    double w[9], v[9];
    tdcr_subsegment_motion(r, d, c, w, v);
    const double* Oc = d->pos + 3 * c;
    for (int a = 0; a < 3; a++) {
      const double* wa = w + 3 * a;
      double* col = dedq + 3 * (c - 1) + a; /* column, stride n3 */
      int m = 0;
      for (int i = 0; i < g->n_disk; i++, m += 3) {
        int D = g->disk[i].disk;
        if (D < c) continue;
        const double* O = d->pos + 3 * D;
        double arm[3] = {O[0] - Oc[0], O[1] - Oc[1], O[2] - Oc[2]};
        double dO[3] = {v[3 * a] + wa[1] * arm[2] - wa[2] * arm[1],
                        v[3 * a + 1] + wa[2] * arm[0] - wa[0] * arm[2],
                        v[3 * a + 2] + wa[0] * arm[1] - wa[1] * arm[0]};
        for (int k = 0; k < 3; k++) col[(m + k) * n3] = dO[k] / g->tolerance;
      }
      if (g->has_tip_direction) {
        double z[3];
        zaxis_col(d->rot + 9 * r->n_disk, z);
        double dz[3] = {wa[1] * z[2] - wa[2] * z[1], wa[2] * z[0] - wa[0] * z[2],
                        wa[0] * z[1] - wa[1] * z[0]};
        for (int k = 0; k < 3; k++) col[(m + k) * n3] = dz[k] / ct;
        m += 3;
      }
      for (int i = 0; i < g->n_portion; i++, m += 3) {
        int from = g->portion[i].from, to = g->portion[i].to;
        if (!(from < c && c <= to)) continue;
        const double* Rf = d->rot + 9 * from;
        double z[3];
        zaxis_col(d->rot + 9 * to, z);
        double dz[3] = {wa[1] * z[2] - wa[2] * z[1], wa[2] * z[0] - wa[0] * z[2],
                        wa[0] * z[1] - wa[1] * z[0]};
        for (int k = 0; k < 3; k++)
          col[(m + k) * n3] = (Rf[k] * dz[0] + Rf[3 + k] * dz[1] + Rf[6 + k] * dz[2]) / ct;
      }
    }
  }
}

tdcr_status planner_sensitivity(planner_runner* run, double* S) {
  const tdcr_robot* r = run->r;
  tdcr_data* d = run->d;
  int N = tdcr_n_unknown(r, d), n3 = 3 * r->n_disk, nt = r->n_tendon, nr = run->n_res;
  tdcr_status st = tdcr_linearize(r, d, r->n_disk, run->J, NULL, NULL);
  if (st) return st;
  memcpy(run->x, d->q, (size_t)n3 * sizeof(double));
  for (int p = 0; p < d->n_portion; p++)
    memcpy(run->x + n3 + 3 * p, d->portion[p].moment, 3 * sizeof(double));
  if ((st = tdcr_residual(r, d, run->x, run->f0))) return st;
  for (int k = 0; k < nt; k++) {
    double t0 = d->tension[k];
    d->tension[k] = t0 + 1.0; /* affine in tension: a unit step is exact */
    st = tdcr_residual(r, d, run->x, run->f1);
    d->tension[k] = t0;
    if (st) return st;
    for (int i = 0; i < N; i++) run->dfdt[k * N + i] = run->f1[i] - run->f0[i];
  }
  if (tdcr_lu_factor(run->J, N, run->piv) != 0) return TDCR_ENUMERIC;
  for (int k = 0; k < nt; k++) tdcr_lu_solve(run->J, N, run->piv, run->dfdt + k * N);
  planner_kinematic_jacobian(run);
  for (int i = 0; i < nr; i++)
    for (int k = 0; k < nt; k++) {
      double s = 0.0;
      for (int c = 0; c < n3; c++) s -= run->dedq[i * n3 + c] * run->dfdt[k * N + c];
      S[i * nt + k] = s;
    }
  return TDCR_OK;
}
