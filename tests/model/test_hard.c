/* test_hard.c: hard cases of the static model (solve.c, statics.c) from
 * issue 4: degenerate and extreme scenes that a solver tends to get wrong.
 *
 * Every scene here has an equilibrium, so a case passes only when each of
 * its steps converges (status TDCR_OK, converged 1, residual within
 * opts.tol_residual, finite shape). A step that does not converge must
 * still honour the TDCR_ENOCONV contract (converged 0, finite residual, the
 * previous equilibrium kept bit for bit); that is checked too, and the case
 * is reported as failed with its residual. Every case runs twice, with
 * opts.model auto (reduced models where the scene allows) and full; the
 * models the converged solves reported (d->model_used) are printed.
 *
 * Physical checks use public data only (q, pos, rot, portions) and the
 * model's laws written out again here: the elastic moment of eqs. (10)-(12),
 * the moment balance of eq. (14) at every cut for scenes whose loads are
 * weights and external forces, and at the tip subsegment with the tendon
 * tension from the capstan law along the solved shape. Tolerances come from
 * the residual tolerance 1e-10 N*m: over EI ~ 3.5e-3 N*m^2 it bounds a
 * curvature error by 3e-8 1/m, i.e. ~1e-9 m of tip position over 0.24 m.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "robot_fixture.h"

#define PI 3.14159265358979323846

static int cases_failed = 0;
static tdcr_model_kind case_model = TDCR_MODEL_AUTO; /* main runs every case with each */
static unsigned models_used = 0;                     /* bit per d->model_used seen */

/* data for r with the model option of this pass */
static tdcr_data* new_data(const tdcr_robot* r) {
  tdcr_data* d = tdcr_data_create(r);
  if (d) d->opts.model = case_model;
  return d;
}

/* ----------------------------------------------------------- physics */

static double ei_eff(const tdcr_robot* r) {
  return r->EI_c + r->n_backbone * r->EI_b;
}

static double disk_mass(const tdcr_robot* r, int i) {
  return r->disk_mass[i] + (tdcr_robot_has_lock(r, i) ? r->lock_mass : 0.0);
}

static void cross(double res[3], const double a[3], const double b[3]) {
  res[0] = a[1] * b[2] - a[2] * b[1];
  res[1] = a[2] * b[0] - a[0] * b[2];
  res[2] = a[0] * b[1] - a[1] * b[0];
}

/* eqs. (10)-(12) as printed: elastic moment of subsegment j in the frame of
 * its base disk, Rz(phi) Ry(theta) [0, EI kappa, GJ eps] = bending about the
 * bending axis plus GJ eps about the distal tangent t = R_{j-1}^T R_j e_z. */
static void elastic_moment(const tdcr_robot* r, const tdcr_data* d, int j, double m[3]) {
  const double* k = d->q + 3 * (j - 1);
  const double *Rp = d->rot + 9 * (j - 1), *Rd = d->rot + 9 * j;
  double ei = r->EI_c, t[3];
  for (int b = 0; b < r->n_backbone; b++) {
    double psi = r->backbone_angle[b];
    ei += r->EI_b / (1.0 - r->pitch_backbone * (k[0] * cos(psi) + k[1] * sin(psi)));
  }
  for (int c = 0; c < 3; c++) t[c] = Rp[c] * Rd[2] + Rp[3 + c] * Rd[5] + Rp[6 + c] * Rd[8];
  m[0] = -ei * k[1] + r->GJ * k[2] * t[0];
  m[1] = ei * k[0] + r->GJ * k[2] * t[1];
  m[2] = r->GJ * k[2] * t[2];
}

/* Worst moment-balance error (eq. 14) over the free subsegments, N*m, for a
 * scene without tendon tension: weights of the disks and the step's loads. */
static double body_balance(const tdcr_robot* r, const tdcr_data* d, const tdcr_step* s) {
  int n = r->n_disk;
  double worst = 0.0;
  for (int j = 1; j <= n; j++) {
    const double* O = d->pos + 3 * (j - 1);
    const double* R = d->rot + 9 * (j - 1);
    double M[3] = {0, 0, 0}, t[3];
    for (int i = j; i <= n; i++) {
      double arm[3], f[3];
      for (int c = 0; c < 3; c++) {
        arm[c] = d->pos[3 * i + c] - O[c];
        f[c] = disk_mass(r, i) * s->gravity[c];
      }
      cross(t, arm, f);
      for (int c = 0; c < 3; c++) M[c] += t[c];
    }
    for (int l = 0; l < s->n_load; l++) {
      const tdcr_load* ld = s->load + l;
      if (ld->disk < j) continue;
      double arm[3];
      for (int c = 0; c < 3; c++) arm[c] = d->pos[3 * ld->disk + c] - O[c];
      cross(t, arm, ld->force);
      for (int c = 0; c < 3; c++) M[c] += t[c] + ld->moment[c];
    }
    double mel[3];
    elastic_moment(r, d, j, mel);
    for (int c = 0; c < 3; c++) {
      double loc = R[c] * M[0] + R[3 + c] * M[1] + R[6 + c] * M[2]; /* R^T M */
      worst = fmax(worst, fabs(mel[c] - loc));
    }
  }
  return worst;
}

/* Tangent angle of every disk in the x-z plane, unwrapped from the base
 * (disk frames' z axis is column 2 of rot), rad. Returns the tip's. */
static double tip_angle_xz(const tdcr_robot* r, const tdcr_data* d) {
  double prev = 0.0;
  for (int j = 1; j <= r->n_disk; j++) {
    const double* R = d->rot + 9 * j;
    double a = atan2(R[2], R[8]);
    while (a - prev > PI) a -= 2 * PI;
    while (a - prev < -PI) a += 2 * PI;
    prev = a;
  }
  return prev;
}

static double max_abs_xy(const tdcr_robot* r, const tdcr_data* d) {
  double w = 0.0;
  for (int j = 0; j <= r->n_disk; j++)
    w = fmax(w, fmax(fabs(d->pos[3 * j]), fabs(d->pos[3 * j + 1])));
  return w;
}

/* Bending-angle vector of a portion from its backbone lengths (statics.c,
 * locked portion rows (a)): c = -G^{-1} sum_k g_k l_k / r_bb. */
static void bend_vector(const tdcr_robot* r, const double* len, double c[2]) {
  int nb = r->n_backbone;
  double cm = 0.0, sm = 0.0, G[4] = {0, 0, 0, 0}, v[2] = {0, 0};
  for (int b = 0; b < nb; b++) {
    cm += cos(r->backbone_angle[b]) / nb;
    sm += sin(r->backbone_angle[b]) / nb;
  }
  for (int b = 0; b < nb; b++) {
    double cb = cos(r->backbone_angle[b]), sb = sin(r->backbone_angle[b]);
    G[0] += (cb - cm) * cb;
    G[1] += (cb - cm) * sb;
    G[2] += (sb - sm) * cb;
    G[3] += (sb - sm) * sb;
    v[0] += (cb - cm) * len[b];
    v[1] += (sb - sm) * len[b];
  }
  double det = G[0] * G[3] - G[1] * G[2];
  c[0] = -(G[3] * v[0] - G[1] * v[1]) / (det * r->pitch_backbone);
  c[1] = -(-G[2] * v[0] + G[0] * v[1]) / (det * r->pitch_backbone);
}

static double portion_twist(const tdcr_robot* r, const tdcr_data* d, int p, int q) {
  double tw = 0.0;
  for (int j = p + 1; j <= q; j++) tw += d->q[3 * (j - 1) + 2] * r->seg_length;
  return tw;
}

/* Hole of tendon k on disk i, base frame. */
static void hole(const tdcr_robot* r, const tdcr_data* d, int i, int k, double h[3]) {
  const double* R = d->rot + 9 * i;
  double c = r->pitch_tendon * cos(r->tendon_angle[k]),
         sn = r->pitch_tendon * sin(r->tendon_angle[k]);
  for (int a = 0; a < 3; a++) h[a] = d->pos[3 * i + a] + c * R[3 * a] + sn * R[3 * a + 1];
}

/* Tendon k's tension on its last piece (into the tip disk) by the capstan
 * law T_tip = T exp(-dir mu sum beta_i) along the solved shape, beta_i the
 * angle between the straight pieces meeting at disk i; u gets the last
 * piece's direction. */
static double capstan_tip(const tdcr_robot* r, const tdcr_data* d, int k, double u[3]) {
  double sum = 0.0, prev[3] = {0, 0, 0}, h0[3], h1[3];
  hole(r, d, 0, k, h0);
  for (int i = 1; i <= r->n_disk; i++) {
    hole(r, d, i, k, h1);
    double nu = 0.0;
    for (int a = 0; a < 3; a++) u[a] = h1[a] - h0[a], nu += u[a] * u[a];
    for (int a = 0; a < 3; a++) u[a] /= sqrt(nu);
    if (i > 1) {
      double x[3];
      cross(x, prev, u);
      sum += atan2(sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]),
                   prev[0] * u[0] + prev[1] * u[1] + prev[2] * u[2]);
    }
    memcpy(prev, u, sizeof prev);
    memcpy(h0, h1, sizeof h0);
  }
  return d->tension[k] * exp(-d->fric_dir[k] * r->friction * sum);
}

/* Moment balance (eq. 14) of the last subsegment, whose distal loads are
 * all known: the tendons' termination forces -T_tip u at the tip holes
 * (capstan_tip), the tip disk's weight and the step's loads on the tip.
 * Returns the worst component error, N*m; *tol gets the bound it must meet:
 * the residual tolerance plus the wrap-angle smoothing of statics.c (below
 * 1e-8 rad per disk, i.e. T r mu (n - 1) 1e-8 per tendon). */
static double tip_balance(const tdcr_robot* r, const tdcr_data* d, const tdcr_step* s,
                          double* tol) {
  int n = r->n_disk;
  const double* O = d->pos + 3 * (n - 1);
  const double* R = d->rot + 9 * (n - 1);
  double M[3] = {0, 0, 0}, arm[3], f[3], t[3], u[3], h[3];
  *tol = d->opts.tol_residual;
  for (int k = 0; k < r->n_tendon; k++) {
    CHECK(r->tendon_end[k] == n);
    double T = capstan_tip(r, d, k, u);
    hole(r, d, n, k, h);
    for (int a = 0; a < 3; a++) arm[a] = h[a] - O[a], f[a] = -T * u[a];
    cross(t, arm, f);
    for (int a = 0; a < 3; a++) M[a] += t[a];
    *tol += T * r->pitch_tendon * r->friction * (n - 1) * 1e-8;
  }
  for (int a = 0; a < 3; a++) arm[a] = d->pos[3 * n + a] - O[a];
  for (int a = 0; a < 3; a++) f[a] = disk_mass(r, n) * s->gravity[a];
  for (int l = 0; l < s->n_load; l++)
    if (s->load[l].disk == n)
      for (int a = 0; a < 3; a++) f[a] += s->load[l].force[a], M[a] += s->load[l].moment[a];
  cross(t, arm, f);
  double mel[3], worst = 0.0;
  elastic_moment(r, d, n, mel);
  for (int c = 0; c < 3; c++) {
    double loc = R[c] * (M[0] + t[0]) + R[3 + c] * (M[1] + t[1]) + R[6 + c] * (M[2] + t[2]);
    worst = fmax(worst, fabs(mel[c] - loc));
  }
  return worst;
}

/* Largest distance of a disk centre from the plane through the base axis
 * and the tip (0 for a planar bend), m. */
static double out_of_plane(const tdcr_robot* r, const tdcr_data* d) {
  const double* tip = d->pos + 3 * r->n_disk;
  double nx = -tip[1], ny = tip[0], nn = hypot(nx, ny), w = 0.0; /* z x tip */
  for (int j = 0; j <= r->n_disk; j++)
    w = fmax(w, fabs(d->pos[3 * j] * nx + d->pos[3 * j + 1] * ny) / nn);
  return w;
}

/* ------------------------------------------------------------- solving */

static int all_finite(const double* v, int n) {
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* The TDCR_ENOCONV contract: converged 0, a finite residual above the
 * tolerance, and the previous equilibrium (q0, p0, portion count) kept. */
static void check_noconv(const tdcr_robot* r, const tdcr_data* d, tdcr_status st, const double* q0,
                         const double* p0, int n_portion0) {
  CHECK(st == TDCR_ENOCONV);
  CHECK(d->converged == 0);
  CHECK(isfinite(d->residual) && d->residual > d->opts.tol_residual);
  CHECK(memcmp(q0, d->q, 3 * r->n_disk * sizeof(double)) == 0);
  CHECK(memcmp(p0, d->pos, 3 * (r->n_disk + 1) * sizeof(double)) == 0);
  CHECK(d->n_portion == n_portion0);
}

/* One step of a hard case; returns 1 if it converged (see the file
 * comment for what is checked either way). */
static int solve(const char* name, const tdcr_robot* r, tdcr_data* d, const tdcr_step* s) {
  int n3 = 3 * r->n_disk, np = 3 * (r->n_disk + 1);
  double* q0 = malloc(n3 * sizeof(double));
  double* p0 = malloc(np * sizeof(double));
  memcpy(q0, d->q, n3 * sizeof(double));
  memcpy(p0, d->pos, np * sizeof(double));
  int n_portion0 = d->n_portion;
  tdcr_status st = tdcr_solve_step(r, d, s);
  int ok = st == TDCR_OK;
  if (ok) {
    models_used |= 1u << d->model_used;
    CHECK(d->converged == 1);
    CHECK(d->residual <= d->opts.tol_residual);
    CHECK(all_finite(d->pos, np) && all_finite(d->rot, 9 * (r->n_disk + 1)));
    CHECK(all_finite(d->q, n3));
    for (int p = 0; p < d->n_portion; p++) CHECK(all_finite(d->portion[p].moment, 3));
  } else {
    check_noconv(r, d, st, q0, p0, n_portion0);
    fprintf(stderr,
            "HARD CASE FAILED (model option %s): %s: %s, %d iterations, residual %.3e N*m (%s)\n",
            tdcr_model_kind_str(case_model), name, tdcr_status_str(st), d->iterations, d->residual,
            d->errmsg);
    cases_failed++;
  }
  CHECK(ok); /* every scene here has an equilibrium */
  free(q0);
  free(p0);
  return ok;
}

static tdcr_step step_of(int n_lock, const int* locks, double t1, double t2, double t3) {
  return fixture_step(n_lock, locks, t1, t2, t3);
}

/* --------------------------------------------------------------- cases */

/* Zero tension, then 1e-9 N: the straight robot and the beam limit
 * (kappa = tau r / EI, tip deflection kappa l^2 / 2 = 3.5e-11 m), with
 * friction on so that the wrap-angle smoothing is exercised at straight. */
static void case_tiny(void) {
  tdcr_robot* r = fixture_robot(16, 0.0, 0.3, "[0, 8, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0};
  tdcr_step s = step_of(1, l0, 0, 0, 0);
  if (solve("zero tension", r, d, &s)) {
    CHECK(max_abs_xy(r, d) <= 1e-15);
    CHECK_NEAR(d->pos[3 * r->n_disk + 2], r->length, 1e-15);
  }
  s.tension[0] = 1e-9;
  if (solve("1e-9 N", r, d, &s)) {
    double kap = 1e-9 * r->pitch_tendon / ei_eff(r), want = kap * r->length * r->length / 2;
    printf("1e-9 N: tip x %.4e m (beam %.4e m), y %.1e m\n", d->pos[3 * r->n_disk], want,
           d->pos[3 * r->n_disk + 1]);
    CHECK_NEAR(d->pos[3 * r->n_disk], want, 1e-9);
    CHECK(fabs(d->pos[3 * r->n_disk + 1]) <= 1e-12);
  }
  /* the tendon moment at 1e-9 N (4e-12 N*m) is below the default tolerance,
     so the straight robot is accepted above; with a tolerance far below it
     the solve must resolve the deflection itself: relative error 1e-3 */
  tdcr_data_reset(r, d);
  d->opts.tol_residual = 1e-16;
  if (solve("1e-9 N, tolerance 1e-16 N*m", r, d, &s)) {
    double kap = 1e-9 * r->pitch_tendon / ei_eff(r), want = kap * r->length * r->length / 2;
    printf("1e-9 N at tolerance 1e-16 N*m: tip x %.6e m (beam %.6e m), %d iterations\n",
           d->pos[3 * r->n_disk], want, d->iterations);
    CHECK_NEAR(d->pos[3 * r->n_disk] / want, 1.0, 1e-3);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* Equal tension on all tendons: the moments of three tendons 120 deg apart
 * cancel, the robot stays straight and is only compressed axially (the
 * backbone is inextensible in the model). From straight, exactly straight
 * (1e-12 m); from a bent robot without friction it must come back to
 * straight within the tolerance bound (1e-8 m). */
static void case_equal(void) {
  tdcr_robot* r = fixture_robot(16, 0.0, 0.2, "[0, 8, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0};
  tdcr_step s = step_of(1, l0, 6.0, 6.0, 6.0);
  if (solve("equal tension from straight", r, d, &s)) {
    printf("equal tension 6 N: worst lateral offset %.2e m, tip z - l %.2e m\n", max_abs_xy(r, d),
           d->pos[3 * r->n_disk + 2] - r->length);
    CHECK(max_abs_xy(r, d) <= 1e-12);
    CHECK_NEAR(d->pos[3 * r->n_disk + 2], r->length, 1e-12);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);

  r = fixture_robot(16, 0.0, 0.0, "[0, 8, 16]");
  d = new_data(r);
  tdcr_step b = step_of(1, l0, 6.0, 0.0, 0.0);
  if (solve("bend before equal tension", r, d, &b) && solve("equal tension from bent", r, d, &s)) {
    printf("equal tension 6 N after a 6 N bend: worst lateral offset %.2e m\n", max_abs_xy(r, d));
    CHECK(max_abs_xy(r, d) <= 1e-8);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* One tendon bends the free robot past 270 degrees. The tendon pieces are
 * chords: the moment of the tip-terminated tendon about disk j-1 is
 * (h_{j-1} - O_{j-1}) x (-T u_j), of size T r cos(kappa l_j / 2), the same
 * for every subsegment, so the curvature is constant and solves
 * EI(kappa) kappa = T r cos(kappa l_j / 2) (EI(kappa) of eq. 12); to first
 * order kappa = T r / EI_eff (within (kappa l_j)^2 / 8 + O((r kappa)^2),
 * about 1.5 % here). */
static void case_270(void) {
  tdcr_robot* r = fixture_robot(16, 0.0, 0.0, "[0, 8, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0};
  double T = 18.0;
  tdcr_step s = step_of(1, l0, T, 0, 0);
  if (solve("past 270 degrees", r, d, &s)) {
    double ang = tip_angle_xz(r, d) * 180 / PI, k0 = T * r->pitch_tendon / ei_eff(r);
    double kmin = HUGE_VAL, kmax = 0.0, worst = 0.0;
    for (int j = 0; j < r->n_disk; j++) {
      const double* k = d->q + 3 * j;
      double m[3];
      elastic_moment(r, d, j + 1, m);
      kmin = fmin(kmin, k[0]);
      kmax = fmax(kmax, k[0]);
      worst = fmax(worst, fabs(m[1] - T * r->pitch_tendon * cos(k[0] * r->seg_length / 2)));
      CHECK(fabs(k[1]) <= 1e-9 && fabs(k[2]) <= 1e-9);
    }
    printf(
        "18 N on tendon 1: tip angle %.2f deg, kappa %.6f..%.6f 1/m (first order %.6f), "
        "|EI k - T r cos| <= %.2e N*m\n",
        ang, kmin, kmax, k0, worst);
    CHECK(ang > 270.0);
    CHECK(kmax / kmin - 1.0 <= 1e-6);
    CHECK(fabs(kmin / k0 - 1.0) <= 0.02);
    CHECK(worst <= 1e-9);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* Cold start from straight, in one step, into a strongly bent spatial
 * shape: two tendons, a lateral tip force and a tip moment about z (so the
 * shape twists out of any plane), gravity, friction. Every tendon is loaded
 * monotonically, so the friction directions are the same as on a 20-step
 * ramp to the same scene: both must reach the same equilibrium (1e-8 m),
 * and the last subsegment must balance its known loads. */
static void case_cold_3d(void) {
  tdcr_robot* r = fixture_robot(16, 0.002, 0.2, "[0, 8, 16]");
  tdcr_data* cold = new_data(r);
  tdcr_data* ramp = new_data(r);
  int l0[1] = {0};
  tdcr_step s = step_of(1, l0, 7.0, 2.5, 0.0);
  s.gravity[2] = -9.81;
  s.n_load = 1;
  s.load[0] = (tdcr_load){16, {0.0, 0.1, 0.0}, {0, 0, 0.015}};
  int ok = solve("cold start into 3D", r, cold, &s);
  for (int i = 1; i <= 20 && ok; i++) {
    tdcr_step si = s;
    for (int k = 0; k < 3; k++) si.tension[k] = s.tension[k] * i / 20.0;
    for (int c = 0; c < 3; c++) {
      si.load[0].force[c] = s.load[0].force[c] * i / 20.0;
      si.load[0].moment[c] = s.load[0].moment[c] * i / 20.0;
    }
    ok = solve("ramp into 3D", r, ramp, &si);
  }
  if (ok) {
    double diff = 0.0, tol, bal = tip_balance(r, cold, &s, &tol);
    for (int i = 0; i < 3 * (r->n_disk + 1); i++)
      diff = fmax(diff, fabs(cold->pos[i] - ramp->pos[i]));
    double bend = acos(cold->rot[9 * r->n_disk + 8]) * 180 / PI, oop = out_of_plane(r, cold);
    printf(
        "cold 3D: %d iterations, tip bend %.1f deg, out of plane %.5f m, cold vs ramp %.2e m, "
        "tip balance %.2e N*m (bound %.2e)\n",
        cold->iterations, bend, oop, diff, bal, tol);
    CHECK(bend > 90.0);
    CHECK(oop > 0.01);
    CHECK(diff <= 1e-8);
    CHECK(bal <= tol);
  }
  tdcr_data_destroy(cold);
  tdcr_data_destroy(ramp);
  tdcr_robot_destroy(r);
}

/* Locks on adjacent disks: a portion of one subsegment. Its three backbone
 * lengths fix its bending-angle vector and its twist is held, which are
 * exactly its three unknowns: the subsegment keeps its configuration while
 * the rest moves. Then every disk is locked (16 one-subsegment portions):
 * nothing may move under any tension. */
static void case_adjacent(void) {
  tdcr_robot* r =
      fixture_robot(16, 0.001, 0.1, "[0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0}, l056[3] = {0, 5, 6}, lall[17];
  for (int i = 0; i <= 16; i++) lall[i] = i;
  tdcr_step s1 = step_of(1, l0, 4.0, 0.5, 0), s2 = step_of(3, l056, 0, 4.0, 1.0);
  s1.gravity[2] = s2.gravity[2] = -9.81;
  if (solve("adjacent: bend", r, d, &s1)) {
    double k6[3];
    memcpy(k6, d->q + 3 * 5, sizeof k6);
    if (solve("adjacent: lock {0, 5, 6}", r, d, &s2)) {
      double dk = 0.0;
      for (int c = 0; c < 3; c++) dk = fmax(dk, fabs(d->q[3 * 5 + c] - k6[c]));
      double len[TDCR_MAX_BACKBONES], c[2], dl = 0.0;
      tdcr_backbone_lengths(r, d, 5, 6, len);
      for (int b = 0; b < 3; b++) dl = fmax(dl, fabs(len[b] - d->portion[1].recorded[b]));
      tdcr_backbone_lengths(r, d, 0, 5, len);
      bend_vector(r, len, c);
      printf(
          "adjacent locks {5, 6}: subsegment 6 changed by %.2e 1/m, its lengths by %.2e m; "
          "portion 0..5 bending vector off by %.2e rad\n",
          dk, dl, fmax(fabs(c[0] - d->portion[0].target[0]), fabs(c[1] - d->portion[0].target[1])));
      CHECK(d->n_portion == 2 && d->portion[1].p == 5 && d->portion[1].q == 6);
      CHECK(dk <= 1e-7);
      CHECK(dl <= 1e-12);
      CHECK_NEAR(c[0], d->portion[0].target[0], 1e-9);
      CHECK_NEAR(c[1], d->portion[0].target[1], 1e-9);
      CHECK_NEAR(portion_twist(r, d, 0, 5), d->portion[0].recorded_twist, 1e-9);
    }
  }
  tdcr_data_reset(r, d);
  if (solve("all adjacent: bend", r, d, &s1)) {
    double q0[48], p0[51];
    memcpy(q0, d->q, sizeof q0);
    memcpy(p0, d->pos, sizeof p0);
    tdcr_step s3 = step_of(17, lall, 0.0, 8.0, 3.0);
    s3.gravity[2] = -9.81;
    s3.n_load = 1;
    s3.load[0] = (tdcr_load){16, {0.05, 0.0, 0.0}, {0, 0, 1e-3}};
    if (solve("all adjacent: lock every disk, new tension", r, d, &s3)) {
      double dq = 0.0, dp = 0.0;
      for (int i = 0; i < 48; i++) dq = fmax(dq, fabs(d->q[i] - q0[i]));
      for (int i = 0; i < 51; i++) dp = fmax(dp, fabs(d->pos[i] - p0[i]));
      printf("every disk locked: 16 portions, q changed %.2e 1/m, shape %.2e m, %d iterations\n",
             dq, dp, d->iterations);
      CHECK(d->n_portion == 16);
      CHECK(dq <= 1e-7);
      CHECK(dp <= 1e-8);
    }
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* The whole robot locked (locks at 0 and n), then new tensions. The
 * constraint holds the portion's bending-angle vector and its total twist;
 * the curvature may redistribute inside the portion, but these three
 * numbers must stay at their values at formation. */
static void case_whole_locked(void) {
  tdcr_robot* r = fixture_robot(16, 0.001, 0.1, "[0, 8, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0}, l016[2] = {0, 16};
  tdcr_step s1 = step_of(1, l0, 3.0, 1.0, 0), s2 = step_of(2, l016, 3.0, 1.0, 0);
  s1.gravity[2] = s2.gravity[2] = -9.81;
  if (solve("whole locked: bend", r, d, &s1) && solve("whole locked: lock {0, 16}", r, d, &s2)) {
    double len[TDCR_MAX_BACKBONES], c0[2], c1[2], p0[51];
    tdcr_backbone_lengths(r, d, 0, 16, len);
    bend_vector(r, len, c0);
    double tw0 = portion_twist(r, d, 0, 16);
    memcpy(p0, d->pos, sizeof p0);
    tdcr_step s3 = step_of(2, l016, 0.0, 5.0, 2.0);
    s3.gravity[2] = -9.81;
    if (solve("whole locked: new tension", r, d, &s3)) {
      tdcr_backbone_lengths(r, d, 0, 16, len);
      bend_vector(r, len, c1);
      double tw1 = portion_twist(r, d, 0, 16), dp = 0.0;
      for (int i = 0; i < 51; i++) dp = fmax(dp, fabs(d->pos[i] - p0[i]));
      printf(
          "whole robot locked: bending vector (%.9f, %.9f) -> (%.9f, %.9f) rad, twist "
          "%.2e -> %.2e rad, shape moved %.2e m, M_int (%.3e, %.3e, %.3e) N*m\n",
          c0[0], c0[1], c1[0], c1[1], tw0, tw1, dp, d->portion[0].moment[0],
          d->portion[0].moment[1], d->portion[0].moment[2]);
      CHECK_NEAR(c1[0], c0[0], 1e-9);
      CHECK_NEAR(c1[1], c0[1], 1e-9);
      CHECK_NEAR(c1[0], d->portion[0].target[0], 1e-9);
      CHECK_NEAR(c1[1], d->portion[0].target[1], 1e-9);
      CHECK_NEAR(tw1, tw0, 1e-9);
      /* the lock carries the change of tendon moment (~ 3 N x 4.25 mm) */
      CHECK(hypot(d->portion[0].moment[0], d->portion[0].moment[1]) > 1e-3);
    }
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* A portion locked at zero twist on a bent robot (gravity, friction), then a
 * large moment about z at the tip: the portion's total twist stays 0 and
 * the lock carries the torsion (M_int z). The free part is bent through
 * about 90 degrees here, so M_z twists it only through its component along
 * each tangent: |free twist| <= M l_free / GJ; the tip subsegment balances
 * its known loads. */
static void case_twist_on_locked(void) {
  tdcr_robot* r = fixture_robot(16, 0.002, 0.2, "[0, 8, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0}, l08[2] = {0, 8};
  tdcr_step s1 = step_of(1, l0, 3.0, 0.5, 0), s2 = step_of(2, l08, 3.0, 0.5, 0);
  s1.gravity[2] = s2.gravity[2] = -9.81;
  if (solve("twist on locked: bend", r, d, &s1) && solve("twist on locked: lock", r, d, &s2)) {
    CHECK_NEAR(d->portion[0].recorded_twist, 0.0, 1e-12);
    tdcr_step s3 = s2;
    double Mz = 0.01;
    s3.n_load = 1;
    s3.load[0] = (tdcr_load){16, {0, 0, 0}, {0, 0, Mz}};
    if (solve("twist on locked: tip moment about z", r, d, &s3)) {
      double twl = portion_twist(r, d, 0, 8), twf = portion_twist(r, d, 8, 16), tol;
      double bound = Mz * 0.12 / r->GJ, bal = tip_balance(r, d, &s3, &tol);
      printf(
          "tip moment %.2g N*m about z on a portion locked at zero twist: locked twist "
          "%.2e rad, free twist %.4f rad (bound %.4f), M_int z %.3e N*m, tip balance %.2e "
          "N*m (bound %.2e)\n",
          Mz, twl, twf, bound, d->portion[0].moment[2], bal, tol);
      CHECK_NEAR(twl, 0.0, 1e-9);
      CHECK(fabs(twf) <= bound);
      CHECK(fabs(d->portion[0].moment[2]) > 0.1 * Mz);
      CHECK(bal <= tol);
    }
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* A large tip force (0.1 N: F l^2 / EI = 1.6, far from the small-deflection
 * range; the planar elastica's tip deflection is 0.30 l at 1.0 and 0.49 l
 * at 2.0) with a large twisting moment, in one step from straight. Without
 * tendon tension the loads are known, so eq. (14) is checked at every cut
 * with the elastic law. */
static void case_force_twist(void) {
  tdcr_robot* r = fixture_robot(16, 0.0, 0.1, "[0, 8, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0};
  tdcr_step s = step_of(1, l0, 0, 0, 0);
  s.n_load = 1;
  s.load[0] = (tdcr_load){16, {0.1, 0.0, 0.0}, {0, 0, 0.02}};
  if (solve("large tip force with large twist", r, d, &s)) {
    double tw = portion_twist(r, d, 0, 16), bal = body_balance(r, d, &s);
    const double* tip = d->pos + 3 * r->n_disk;
    printf(
        "tip force 0.1 N, moment 0.02 N*m about z: tip (%.4f, %.4f, %.4f) m, total twist "
        "%.3f rad, balance error %.2e N*m\n",
        tip[0], tip[1], tip[2], tw, bal);
    CHECK(tip[0] > 0.30 * r->length && tip[0] < 0.49 * r->length);
    CHECK(tw > 1.0);
    CHECK(bal <= 1e-9);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* A horizontal robot (gravity along -x) with heavy disks (5 g, the tip
 * angle passes -75 deg): the tip sags downward (towards -x), monotonically,
 * and each cut balances the weights distal to it (eq. 14). With 1 mg disks
 * it is a small-deflection cantilever: each subsegment takes the curvature
 * of the moment at its base, kappa_j = sum_{i>=j} W_i (x_i - x_{j-1}) / EI,
 * so the tip sags by sum_j kappa_j l_j (l - x_{j-1} - l_j / 2); the
 * continuous beam sum_i W_i x_i^2 (3 l - x_i) / (6 EI) differs from that by
 * the discretisation, O(1/n). */
static void case_gravity(void) {
  tdcr_robot* r = fixture_robot(16, 0.005, 0.1, "[0, 8, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0};
  tdcr_step s = step_of(1, l0, 0, 0, 0);
  s.gravity[0] = -9.81;
  if (solve("gravity dominant, horizontal", r, d, &s)) {
    const double* tip = d->pos + 3 * r->n_disk;
    double bal = body_balance(r, d, &s);
    int mono = 1;
    for (int j = 1; j <= r->n_disk; j++) mono &= d->pos[3 * j] < d->pos[3 * (j - 1)];
    printf(
        "horizontal, 5 g disks: tip (%.4f, %.1e, %.4f) m, tip angle %.1f deg, balance error "
        "%.2e N*m\n",
        tip[0], tip[1], tip[2], tip_angle_xz(r, d) * 180 / PI, bal);
    CHECK(tip[0] < -0.05);
    CHECK(mono);
    CHECK(fabs(tip[1]) <= 1e-12);
    CHECK(bal <= 1e-9);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);

  r = fixture_robot(16, 1e-6, 0.1, "[0, 8, 16]");
  d = new_data(r);
  if (solve("gravity, light disks", r, d, &s)) {
    double pcc = 0.0, beam = 0.0, lj = r->seg_length;
    for (int j = 1; j <= r->n_disk; j++) {
      double m = 0.0, x0 = (j - 1) * lj;
      for (int i = j; i <= r->n_disk; i++) m += disk_mass(r, i) * 9.81 * (i * lj - x0);
      pcc -= m / ei_eff(r) * lj * (r->length - x0 - lj / 2);
      double x = j * lj, W = disk_mass(r, j) * 9.81;
      beam -= W * x * x * (3 * r->length - x) / (6 * ei_eff(r));
    }
    printf(
        "horizontal, 1 mg disks: tip sag %.6e m, PCC small deflection %.6e m, continuous "
        "beam %.6e m\n",
        d->pos[3 * r->n_disk], pcc, beam);
    CHECK(fabs(d->pos[3 * r->n_disk] / pcc - 1.0) <= 1e-4);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* Friction with a loading/unloading reversal: 0 -> 4 N (loading), 6 N,
 * back to 4 N (unloading). Unloading reverses the friction direction, so
 * the tension rises towards the tip: the robot stays MORE bent at 4 N than
 * on the way up (hysteresis). The last subsegment balances the tip tendon
 * force with T_tip from the capstan law along the solved shape. */
static void case_friction(void) {
  tdcr_robot* r = fixture_robot(16, 0.0, 0.3, "[0, 8, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0};
  double up = 0.0, down = 0.0, T = 4.0, u[3];
  tdcr_step s = step_of(1, l0, T, 0, 0);
  for (int pass = 0; pass < 3; pass++) {
    s.tension[0] = pass == 1 ? 6.0 : T;
    if (!solve(pass == 2 ? "friction: unloading to 4 N" : "friction: loading", r, d, &s)) break;
    int dir = pass == 2 ? -1 : 1;
    CHECK(d->fric_dir[0] == dir);
    if (pass == 1) continue;
    double tol, bal = tip_balance(r, d, &s, &tol), tt = capstan_tip(r, d, 0, u);
    printf(
        "friction mu 0.3, %s to 4 N: tip tension %.4f N, tip angle %.2f deg, tip balance "
        "%.2e N*m (bound %.2e)\n",
        dir > 0 ? "loading" : "unloading", tt, tip_angle_xz(r, d) * 180 / PI, bal, tol);
    CHECK(bal <= tol);
    CHECK(dir > 0 ? tt < T : tt > T);
    if (pass == 0)
      up = tip_angle_xz(r, d);
    else
      down = tip_angle_xz(r, d);
  }
  if (up > 0.0 && down > 0.0) {
    printf("hysteresis: unloading tip angle - loading tip angle = %.3f deg\n",
           (down - up) * 180 / PI);
    CHECK(down > up + 1.0 * PI / 180);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* n = 128 disks: 384 unknowns, two steps with a lock in the middle. Free
 * robot under one tendon first: constant curvature as in case_270. */
static void case_n128(void) {
  int l0[1] = {0}, l064[2] = {0, 64};
  tdcr_step s1 = step_of(1, l0, 3.0, 0, 0), s2 = step_of(2, l064, 0, 3.0, 1.0);
  tdcr_robot* r = fixture_robot(128, 0.0, 0.0, "[0, 64, 128]");
  tdcr_data* d = new_data(r);
  if (solve("n = 128: free, one tendon", r, d, &s1)) {
    double kmin = HUGE_VAL, kmax = 0.0;
    for (int j = 0; j < 128; j++) {
      kmin = fmin(kmin, d->q[3 * j]);
      kmax = fmax(kmax, d->q[3 * j]);
    }
    double k0 = 3.0 * r->pitch_tendon / ei_eff(r);
    printf("n = 128, 3 N: kappa %.8f..%.8f 1/m, first order %.8f, %d iterations\n", kmin, kmax, k0,
           d->iterations);
    CHECK(kmax / kmin - 1.0 <= 1e-6);
    CHECK(fabs(kmin / k0 - 1.0) <= 1e-3);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);

  /* same total mass as 16 disks of 1 g */
  r = fixture_robot(128, 0.001 / 8, 0.1, "[0, 64, 128]");
  d = new_data(r);
  s1.gravity[2] = s2.gravity[2] = -9.81;
  if (solve("n = 128: bend", r, d, &s1) && solve("n = 128: lock {0, 64}", r, d, &s2)) {
    printf("n = 128, two steps: tip (%.4f, %.4f, %.4f) m, %d iterations, constraint %.1e m\n",
           d->pos[3 * 128], d->pos[3 * 128 + 1], d->pos[3 * 128 + 2], d->iterations,
           d->constraint_residual);
    CHECK(d->constraint_residual <= 1e-9);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* The failure path itself: the 270-degree step from straight with one
 * iteration and no continuation cannot converge; it must report so and
 * keep the straight robot. */
static void case_forced_noconv(void) {
  tdcr_robot* r = fixture_robot(16, 0.0, 0.0, "[0, 8, 16]");
  tdcr_data* d = new_data(r);
  int l0[1] = {0};
  tdcr_step s = step_of(1, l0, 18.0, 0, 0);
  double q0[48], p0[51];
  memcpy(q0, d->q, sizeof q0);
  memcpy(p0, d->pos, sizeof p0);
  d->opts.max_iter = 1;
  d->opts.max_halvings = 0;
  tdcr_status st = tdcr_solve_step(r, d, &s);
  printf("forced non-convergence: %s, residual %.3e N*m\n", tdcr_status_str(st), d->residual);
  check_noconv(r, d, st, q0, p0, 0);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  static const tdcr_model_kind models[2] = {TDCR_MODEL_AUTO, TDCR_MODEL_FULL};
  for (int m = 0; m < 2; m++) {
    case_model = models[m];
    printf("--- opts.model = %s\n", tdcr_model_kind_str(case_model));
    case_tiny();
    case_equal();
    case_270();
    case_cold_3d();
    case_adjacent();
    case_whole_locked();
    case_twist_on_locked();
    case_force_twist();
    case_gravity();
    case_friction();
    case_n128();
    case_forced_noconv();
    printf("--- opts.model = %s: converged solves used", tdcr_model_kind_str(case_model));
    for (int k = TDCR_MODEL_AUTO; k <= TDCR_MODEL_PLANAR; k++)
      if (models_used & (1u << k)) printf(" %s", tdcr_model_kind_str(k));
    printf("\n");
    models_used = 0;
  }
  if (cases_failed) fprintf(stderr, "%d hard-case steps did not converge\n", cases_failed);
  return check_report("test_hard");
}
