/* test_kinematics.c: eqs. (3)-(7) and the backbone lengths (kinematics.c).
 * White-box: uses model_internal.h for the subsegment transform. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "model_internal.h"
#include "tdcr_math.h"
#include "robot_fixture.h"

#define PI 3.14159265358979323846

static void rz(double R[9], double a) {
  double c = cos(a), s = sin(a);
  double M[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  memcpy(R, M, sizeof M);
}
static void ry(double R[9], double a) {
  double c = cos(a), s = sin(a);
  double M[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  memcpy(R, M, sizeof M);
}

/* eq. (4) and eq. (3) as printed, for kappa away from 0 */
static void paper_transform(double R[9], double p[3], const double k[3], double l) {
  double kap = hypot(k[0], k[1]), phi = atan2(k[1], k[0]), A[9], B[9], C[9], T[9];
  rz(A, phi);
  ry(B, kap * l);
  rz(C, k[2] * l - phi);
  model_mat_mul(T, A, B);
  model_mat_mul(R, T, C);
  p[0] = cos(phi) / kap * (1 - cos(kap * l));
  p[1] = sin(phi) / kap * (1 - cos(kap * l));
  p[2] = sin(kap * l) / kap;
}

static void test_against_paper(void) {
  double ks[4][3] = {{3.0, 0.0, 0.0}, {-2.0, 5.0, 1.5}, {40.0, -30.0, -8.0}, {0.3, 0.2, 20.0}};
  for (int t = 0; t < 4; t++) {
    double R1[9], p1[3], R2[9], p2[3];
    model_subsegment(R1, p1, ks[t], 0.015);
    paper_transform(R2, p2, ks[t], 0.015);
    for (int i = 0; i < 9; i++) CHECK_NEAR(R1[i], R2[i], 1e-14);
    for (int i = 0; i < 3; i++) CHECK_NEAR(p1[i], p2[i], 1e-16);
  }
}

/* straight limit: identity, p = (0, 0, l); and continuity across the series
   switch of the arc coefficients (ARC_SERIES_MAX: tt = 0.5 for l = 0.015 at
   kappa = sqrt(0.5)/0.015), and at the former switch tt = 1e-3 */
static void test_straight_limit(void) {
  double k0[3] = {0, 0, 0}, R[9], p[3];
  model_subsegment(R, p, k0, 0.015);
  for (int i = 0; i < 9; i++) CHECK(R[i] == (i % 4 == 0 ? 1.0 : 0.0));
  CHECK(p[0] == 0.0 && p[1] == 0.0 && p[2] == 0.015);
  const double tts[2] = {0.5, 1e-3};
  for (int s = 0; s < 2; s++) {
    double kc = sqrt(tts[s]) / 0.015;
    double ks[2][3] = {{kc * (1 - 1e-9), 0.0, 0.0}, {kc * (1 + 1e-9), 0.0, 0.0}};
    /* both sides against eq. (4); the printed (1 - cos)/kappa itself loses
       eps / (kappa l)^2 (2e-13 of p's 2.4e-4 m at tt = 1e-3), hence 1e-16 m */
    for (int t = 0; t < 2; t++) {
      double Ra[9], pa[3], Rb[9], pb[3];
      model_subsegment(Ra, pa, ks[t], 0.015);
      paper_transform(Rb, pb, ks[t], 0.015);
      for (int i = 0; i < 9; i++) CHECK_NEAR(Ra[i], Rb[i], 1e-15);
      for (int i = 0; i < 3; i++) CHECK_NEAR(pa[i], pb[i], 1e-16);
    }
  }
  /* tiny curvature: p_x = kappa l^2 / 2 to first order */
  double kt[3] = {1e-12, -2e-12, 0}, Rt[9], pt[3];
  model_subsegment(Rt, pt, kt, 0.015);
  CHECK_NEAR(pt[0], 1e-12 * 0.015 * 0.015 / 2, 1e-30);
  CHECK_NEAR(pt[1], -2e-12 * 0.015 * 0.015 / 2, 1e-30);
  CHECK_NEAR(Rt[2], 1e-12 * 0.015, 1e-28);
}

/* derivatives of the transform against central differences */
static void test_transform_diff(void) {
  double ks[3][3] = {{0, 0, 0}, {1e-4, -2e-4, 0.5}, {25.0, -12.0, 4.0}};
  for (int t = 0; t < 3; t++) {
    double dpsi[9], dp[9], R0[9], p0[3];
    model_subsegment_diff(dpsi, dp, ks[t], 0.015);
    model_subsegment(R0, p0, ks[t], 0.015);
    for (int a = 0; a < 3; a++) {
      double kp[3], km[3], Rp[9], pp[3], Rm[9], pm[3], Rt[9], D[9], w[3], h = 1e-5;
      memcpy(kp, ks[t], sizeof kp);
      memcpy(km, ks[t], sizeof km);
      kp[a] += h;
      km[a] -= h;
      model_subsegment(Rp, pp, kp, 0.015);
      model_subsegment(Rm, pm, km, 0.015);
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) Rt[3 * i + j] = Rm[3 * j + i];
      model_mat_mul(D, Rp, Rt);
      tdcr_rot_log(w, D);
      for (int i = 0; i < 3; i++) {
        CHECK_NEAR(dpsi[3 * a + i], w[i] / (2 * h), 1e-10);
        CHECK_NEAR(dp[3 * a + i], (pp[i] - pm[i]) / (2 * h), 1e-11);
      }
    }
  }
}

static void test_backbone_lengths(void) {
  tdcr_robot* r = tdcr_robot_create(16, 3, 3, 2);
  CHECK(r != NULL);
  if (!r) return;
  CHECK(tdcr_robot_finalize(r, NULL, 0) == TDCR_OK);
  tdcr_data* d = tdcr_data_create(r);
  model_refresh_quadrature(d);
  double l = 0.015, rb = 4.25e-3;
  /* planar arc: the offset curve's length is l (1 - r kappa cos(psi - phi)) */
  double k[3] = {8.0, -3.0, 0.0}, psi = PI / 3;
  double exact = l * (1 - rb * (k[0] * cos(psi) + k[1] * sin(psi)));
  CHECK_NEAR(model_backbone_length(d, k, l, rb, psi), exact, 1e-16);
  /* pure twist: a helix, sqrt(1 + (r eps)^2) l */
  double kt[3] = {0.0, 0.0, 30.0};
  CHECK_NEAR(model_backbone_length(d, kt, l, rb, psi), l * sqrt(1 + rb * rb * 900.0), 1e-16);
  /* the chord sum of eq. (15) converges to the arc length as w grows, at O(1/w^2) */
  double kg[3] = {20.0, 10.0, 15.0}, q = model_backbone_length(d, kg, l, rb, psi), e_prev = 1.0;
  d->opts.length_method = TDCR_LENGTH_CHORD;
  for (int w = 2; w <= 32; w *= 2) {
    d->opts.chord_points = w;
    double e = q - model_backbone_length(d, kg, l, rb, psi);
    CHECK(e > 0.0);                  /* chords are shorter than the arc */
    CHECK(e < 0.3 * e_prev + 1e-18); /* ~4x smaller per doubling */
    e_prev = e;
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* tdcr_subsegment_motion against central differences of the forward
 * kinematics, at a bent and twisted 8-disk configuration: every disk's
 * position and frame for every component of every subsegment. h = 1e-5 /m
 * on curvatures of ~10 /m: O(h^2) truncation ~1e-10 relative, rounding
 * ~1e-16 / h = 1e-11 m; tolerance 1e-10 m and 1e-9 rad, against entries of
 * 1e-4..1e-2. */
static void test_subsegment_motion(void) {
  tdcr_robot* r = fixture_robot_full(8, 1e-3, 0.0, 0.0, 0.0, "[0]");
  tdcr_data* d = tdcr_data_create(r);
  CHECK(r && d);
  if (!r || !d) return;
  for (int j = 0; j < 8; j++) {
    d->q[3 * j] = 8.0 + j;
    d->q[3 * j + 1] = -3.0 + 0.7 * j;
    d->q[3 * j + 2] = 0.5 - 0.2 * j;
  }
  tdcr_forward(r, d);
  double pos[27], rot[81], worst = 0.0;
  memcpy(pos, d->pos, sizeof pos);
  memcpy(rot, d->rot, sizeof rot);
  for (int c = 1; c <= 8; c++) {
    double w[9], v[9];
    tdcr_subsegment_motion(r, d, c, w, v);
    for (int a = 0; a < 3; a++) {
      double q0 = d->q[3 * (c - 1) + a], h = 1e-5, Pp[27], Rp[81];
      d->q[3 * (c - 1) + a] = q0 + h;
      tdcr_forward(r, d);
      memcpy(Pp, d->pos, sizeof Pp);
      memcpy(Rp, d->rot, sizeof Rp);
      d->q[3 * (c - 1) + a] = q0 - h;
      tdcr_forward(r, d);
      d->q[3 * (c - 1) + a] = q0;
      for (int i = 0; i <= 8; i++) {
        const double* Oc = pos + 3 * c;
        double arm[3] = {pos[3 * i] - Oc[0], pos[3 * i + 1] - Oc[1], pos[3 * i + 2] - Oc[2]};
        double wx[3], Rt[9], D[9], lg[3];
        model_cross(wx, w + 3 * a, arm);
        for (int k = 0; k < 3; k++) {
          double fd = (Pp[3 * i + k] - d->pos[3 * i + k]) / (2 * h);
          double an = i >= c ? v[3 * a + k] + wx[k] : 0.0;
          CHECK_NEAR(an, fd, 1e-10);
          worst = fmax(worst, fabs(an - fd));
        }
        for (int x = 0; x < 3; x++) /* rotation vector of Rp Rm^T */
          for (int y = 0; y < 3; y++) Rt[3 * x + y] = d->rot[9 * i + 3 * y + x];
        model_mat_mul(D, Rp + 9 * i, Rt);
        tdcr_rot_log(lg, D);
        for (int k = 0; k < 3; k++) CHECK_NEAR(i >= c ? w[3 * a + k] : 0.0, lg[k] / (2 * h), 1e-9);
      }
      tdcr_forward(r, d); /* back to the configuration's frames for the next motion */
    }
  }
  printf("subsegment motion: worst position difference %.2e m\n", worst);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  test_subsegment_motion();
  test_against_paper();
  test_straight_limit();
  test_transform_diff();
  test_backbone_lengths();
  return check_report("test_kinematics");
}
