/* test_paper_eqs.c: the residual is the paper's section IV as printed.
 *
 * 1. The residual of tdcr_residual equals a direct transcription of the
 *    printed equations, written here with explicit Rz/Ry matrices and no
 *    model code: eqs. (3)-(5) for frames and holes, eq. (10)-(12) for the
 *    elastic moment, eq. (14) for the internal moment of a locked portion,
 *    and the partially constrained tendon force (the paper's ref. [18]: at a
 *    disk the tendon passes through only the in-plane part of the net force
 *    acts; with friction the capstan drop T_in - T_out acts along the disk's
 *    normal, the decision documented in statics.c). Random states on a
 *    4-disk robot, unlocked and locked, with and without friction. Both are
 *    double-precision sums of O(1e-2) N*m terms: agreement to 1e-13 N*m,
 *    plus, with friction, the documented smoothing of the wrap angle.
 * 2. The published implementation of the paper's ref. [18] (tdcr-modeling,
 *    its PCC model's example robot: two 0.2 m segments of 10 disks, E = 54
 *    GPa, solid 0.7 mm backbone, G = E / 2.6, 10 mm pitch radius, tendons at
 *    90, -30, 210 deg ending at disks 10 and 20, 4 N on tendon 1 and 2 N on
 *    tendon 5) puts the tip at (0.127542, 0.143276, 0.336556) m, printed to
 *    1e-6 m: we must agree within 5e-6 m (rounding plus the negligible
 *    passive rods this robot needs, 1 um radius).
 * 3. What the `base-cut` formulation changes: nothing without twist or
 *    locks (a planar unlocked robot under gravity is the same shape to the
 *    solver's tolerance, 1e-9 m), and a tip force out of the bending plane
 *    (twist) moves the tip by more than 0.01 mm.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "robot_fixture.h"

static void rz(double R[9], double a) {
  double c = cos(a), s = sin(a), M[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  memcpy(R, M, sizeof M);
}

static void ry(double R[9], double a) {
  double c = cos(a), s = sin(a), M[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  memcpy(R, M, sizeof M);
}

static void mul(double C[9], const double A[9], const double B[9]) {
  double T[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      T[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
  memcpy(C, T, sizeof T);
}

static void mv(double y[3], const double A[9], const double x[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = A[3 * i] * x[0] + A[3 * i + 1] * x[1] + A[3 * i + 2] * x[2];
  memcpy(y, t, sizeof t);
}

static void mtv(double y[3], const double A[9], const double x[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = A[i] * x[0] + A[3 + i] * x[1] + A[6 + i] * x[2];
  memcpy(y, t, sizeof t);
}

static void cross(double c[3], const double a[3], const double b[3]) {
  double t[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  memcpy(c, t, sizeof t);
}

static double dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* eq. (4): rotation Rz(phi) Ry(kappa l) Rz(eps l - phi); eq. (3): p(l) */
static void subsegment(const double k[3], double l, double R[9], double p[3]) {
  double kap = hypot(k[0], k[1]), phi = atan2(k[1], k[0]), A[9], B[9];
  rz(A, phi);
  ry(B, kap * l);
  mul(R, A, B);
  rz(B, k[2] * l - phi);
  mul(R, R, B);
  p[0] = cos(phi) / kap * (1 - cos(kap * l));
  p[1] = sin(phi) / kap * (1 - cos(kap * l));
  p[2] = sin(kap * l) / kap;
}

#define ND 4 /* disks of the test robot */

/* The printed model's residual (moment rows only; the constraint rows are
 * the project's documented decision, checked by test_solve). */
static void paper_residual(const tdcr_robot* r, const double* x, const double* T0, double mu,
                           const int* portion_of, double* f) {
  int n = r->n_disk, nt = r->n_tendon;
  double O[ND + 1][3] = {{0}}, R[ND + 1][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}}, Rl[ND + 1][9];
  for (int j = 1; j <= n; j++) {
    double p[3], dp[3];
    subsegment(x + 3 * (j - 1), r->seg_length, Rl[j], p);
    mul(R[j], R[j - 1], Rl[j]);
    mv(dp, R[j - 1], p);
    for (int i = 0; i < 3; i++) O[j][i] = O[j - 1][i] + dp[i];
  }
  double F[ND + 1][3] = {{0}}, M[ND + 1][3] = {{0}}; /* force on disk i, moment about 0 */
  for (int k = 0; k < nt; k++) {
    double h[ND + 1][3], u[ND + 2][3], T[ND + 2];
    for (int j = 0; j <= n; j++) { /* eq. (5) */
      double b[3] = {r->pitch_tendon * cos(r->tendon_angle[k]),
                     r->pitch_tendon * sin(r->tendon_angle[k]), 0},
             rb[3];
      mv(rb, R[j], b);
      for (int i = 0; i < 3; i++) h[j][i] = O[j][i] + rb[i];
    }
    for (int j = 1; j <= n; j++) {
      double L = 0;
      for (int i = 0; i < 3; i++) L += (h[j][i] - h[j - 1][i]) * (h[j][i] - h[j - 1][i]);
      for (int i = 0; i < 3; i++) u[j][i] = (h[j][i] - h[j - 1][i]) / sqrt(L);
    }
    T[1] = T0[k];
    for (int j = 1; j < n; j++) {
      double c[3];
      cross(c, u[j], u[j + 1]);
      /* the capstan law with the exact wrap angle */
      T[j + 1] = T[j] * exp(-mu * atan2(sqrt(dot(c, c)), dot(u[j], u[j + 1])));
    }
    for (int j = 1; j <= n; j++) {
      double fk[3];
      if (j < n) {
        double nrm[3] = {R[j][2], R[j][5], R[j][8]}, g[3];
        for (int i = 0; i < 3; i++) g[i] = T[j + 1] * u[j + 1][i] - T[j] * u[j][i];
        double gn = dot(g, nrm);
        for (int i = 0; i < 3; i++) fk[i] = g[i] - gn * nrm[i] - (T[j] - T[j + 1]) * nrm[i];
      } else {
        for (int i = 0; i < 3; i++) fk[i] = -T[j] * u[j][i];
      }
      double m[3];
      cross(m, h[j], fk);
      for (int i = 0; i < 3; i++) {
        F[j][i] += fk[i];
        M[j][i] += m[i];
      }
    }
  }
  for (int j = 1; j <= n; j++) {
    double Ms[3] = {0, 0, 0}, loc[3];
    for (int i = j; i <= n; i++) {
      double m[3];
      cross(m, O[j - 1], F[i]);
      for (int c = 0; c < 3; c++) Ms[c] += M[i][c] - m[c];
    }
    mtv(loc, R[j - 1], Ms);
    const double* k = x + 3 * (j - 1);
    double kap = hypot(k[0], k[1]), phi = atan2(k[1], k[0]), sum = r->EI_c * kap;
    for (int b = 0; b < r->n_backbone; b++) /* eq. (12) */
      sum += r->EI_b * kap / (1 - kap * r->pitch_backbone * cos(r->backbone_angle[b] - phi));
    double v[3] = {0, sum, r->GJ * k[2]}, Rz_[9], Ry_[9], Rm[9], mel[3], mint[3] = {0, 0, 0};
    rz(Rz_, phi);
    ry(Ry_, kap * r->seg_length);
    mul(Rm, Rz_, Ry_);
    mv(mel, Rm, v);                                                         /* eq. (10)-(11) */
    if (portion_of[j] >= 0) mv(mint, Rl[j], x + 3 * n + 3 * portion_of[j]); /* eq. (14) */
    for (int c = 0; c < 3; c++) f[3 * (j - 1) + c] = mel[c] + mint[c] - loc[c];
  }
}

static void check_residual(double friction, int locked, unsigned seed) {
  tdcr_robot* r = fixture_robot(ND, 0.0, friction, "[0, 1, 3, 4]");
  tdcr_data* d = tdcr_data_create(r);
  int l0[1] = {0}, l2[3] = {0, 1, 3};
  tdcr_step s = locked ? fixture_step(3, l2, 0.0, 0.0, 0.0) : fixture_step(1, l0, 0.0, 0.0, 0.0);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  int N = tdcr_n_unknown(r, d), portion_of[ND + 1] = {-1, -1, -1, -1, -1};
  if (locked) portion_of[1] = 0, portion_of[2] = 1, portion_of[3] = 1;
  double x[3 * ND + 6], f[3 * ND + 6], g[3 * ND + 6], T[3] = {1.7, 0.6, 2.3};
  srand(seed);
  for (int i = 0; i < N; i++) {
    double a = i < 3 * ND ? 6.0 : 2e-3; /* 1/m, N*m */
    x[i] = a * (2.0 * rand() / RAND_MAX - 1.0);
  }
  memcpy(d->tension, T, sizeof T);
  d->fric_dir[0] = d->fric_dir[1] = d->fric_dir[2] = 1;
  CHECK(tdcr_residual(r, d, x, f) == TDCR_OK);
  paper_residual(r, x, T, friction, portion_of, g);
  double worst = 0;
  for (int i = 0; i < 3 * ND; i++) worst = fmax(worst, fabs(f[i] - g[i]));
  printf("printed equations, mu = %.1f, %s: max |residual difference| = %.2e N*m\n", friction,
         locked ? "locked" : "unlocked", worst);
  /* statics.c smooths the wrap angle at a straight tendon, within eta =
     1e-8 rad per disk: tensions within mu (n - 1) eta relative, moments
     within that times sum T times the robot's length (the largest arm) */
  double bound = 1e-13 + friction * (ND - 1) * 1e-8 * (T[0] + T[1] + T[2]) * r->length;
  printf("  (bound %.1e N*m)\n", bound);
  CHECK(worst < bound);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

static tdcr_robot* load(const char* yaml) {
  char err[512];
  tdcr_robot* r = tdcr_robot_load_string(yaml, "test", err, sizeof err);
  if (!r) fprintf(stderr, "%s\n", err);
  return r;
}

static void check_published_example(void) {
  tdcr_robot* r = load(
      "robot:\n  length: 0.4\n  disks: 20\n  disk_mass: 0.0\n"
      "  youngs_modulus: 54.0e9\n  poisson_ratio: 0.3\n"
      "  central_backbone: {radius: 0.7e-3}\n"
      "  passive_backbones: {radius: 1.0e-6, pitch_radius: 10.0e-3}\n"
      "  tendons: {pitch_radius: 10.0e-3, angles_deg: [90, -30, 210, 90, -30, "
      "210], end_disk: [10, 10, 10, 20, 20, 20], friction: 0.0}\n"
      "  locks: {disks: [0]}\n");
  CHECK(r != NULL);
  if (!r) return;
  tdcr_data* d = tdcr_data_create(r);
  int l0[1] = {0};
  tdcr_step s = fixture_step(1, l0, 4.0, 0.0, 0.0);
  s.tension[4] = 2.0;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  const double want[3] = {0.127542, 0.143276, 0.336556}, *tip = d->pos + 3 * r->n_disk;
  double e = sqrt(pow(tip[0] - want[0], 2) + pow(tip[1] - want[1], 2) + pow(tip[2] - want[2], 2));
  printf("published PCC example: tip (%.6f, %.6f, %.6f) m, %.2e m from the published tip\n", tip[0],
         tip[1], tip[2], e);
  CHECK(e < 5e-6);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* tip of one unlocked step under both formulations; returns the distance */
static double formulation_gap(double disk_mass, const double grav[3], const double tip_force[3]) {
  double tip[2][3];
  for (int form = 0; form < 2; form++) {
    tdcr_robot* r = fixture_robot(16, disk_mass, 0.0, "[0, 8, 16]");
    r->formulation = form ? TDCR_FORM_BASE_CUT : TDCR_FORM_PAPER;
    tdcr_data* d = tdcr_data_create(r);
    d->opts.model = TDCR_MODEL_FULL;
    d->opts.tol_residual = 1e-12;
    int l0[1] = {0};
    tdcr_step s = fixture_step(1, l0, 2.5, 0.0, 0.0);
    memcpy(s.gravity, grav, 3 * sizeof(double));
    s.n_load = 1;
    s.load[0] = (tdcr_load){16, {tip_force[0], tip_force[1], tip_force[2]}, {0, 0, 0}};
    CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
    memcpy(tip[form], d->pos + 3 * 16, sizeof tip[form]);
    tdcr_data_destroy(d);
    tdcr_robot_destroy(r);
  }
  return sqrt(pow(tip[0][0] - tip[1][0], 2) + pow(tip[0][1] - tip[1][1], 2) +
              pow(tip[0][2] - tip[1][2], 2));
}

int main(void) {
  gsl_set_error_handler_off();
  check_residual(0.0, 0, 1);
  check_residual(0.0, 1, 2);
  check_residual(0.3, 0, 3);
  check_residual(0.3, 1, 4);
  check_published_example();
  double g[3] = {0, 0, -9.81}, none[3] = {0, 0, 0}, out[3] = {0, 0.025, 0};
  double planar = formulation_gap(0.002, g, none), twisted = formulation_gap(0.0, none, out);
  printf("paper vs base-cut tip: planar under gravity %.2e m, tip force out of plane %.2e m\n",
         planar, twisted);
  CHECK(planar < 1e-9);
  CHECK(twisted > 1e-5);
  return check_report("test_paper_eqs");
}
