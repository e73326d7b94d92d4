/* kinematics.c: piecewise constant curvature with twist (paper eqs. 1-7).
 *
 * A subsegment with configuration (kappa_x, kappa_y, epsilon) is a circular
 * arc bending towards the direction (kappa_x, kappa_y) whose material frame
 * twists uniformly about the tangent: eq. (4),
 *   R = Rz(phi) Ry(kappa l) Rz(epsilon l - phi) = Rarc * Rz(epsilon l),
 * with Rarc the rotation by the vector l (-kappa_y, kappa_x, 0). Written in
 * that form, every quantity is a function of kappa^2 through sin(t)/t and
 * (1 - cos t)/t^2, evaluated by series near t = 0: nothing divides by a
 * curvature, so the straight robot is an ordinary point.
 *
 * Backbone lengths: a passive backbone at pitch radius r and angle psi sits,
 * at arc length s, at angle psi + epsilon s in the untwisted arc frame; its
 * speed is sqrt((r eps)^2 + (1 - r (kx cos a + ky sin a))^2), a = psi + eps s.
 * Gauss-Legendre quadrature of that speed is the exact arc length of the
 * model's curve (default); the chord sum of eq. (15) is kept as an option,
 * with the index fixed to m = 0..w-1 (as printed, m = 1..w overruns the
 * subsegment by one chord).
 */
#include <assert.h>
#include <math.h>
#include <string.h>

#include "model_internal.h"
#include "series.h"

#define PI 3.14159265358979323846

/* Below this tt = t^2 the arc coefficients are their series (8 terms,
 * series.h): the first omitted terms are tt^8/17! = 1.1e-17 relative to a
 * and smaller for the others at tt = 0.5 (t = 0.71 rad, a subsegment bent
 * far beyond any tendon's reach); above it, the closed forms. */
#define ARC_SERIES_MAX 0.5

/* sin(t)/t and (1-cos t)/t^2 as functions of tt = t^2. */
static void arc_coeffs(double tt, double* a, double* b) {
  static const double ca[8] = {1.0,
                               -1.0 / 6.0,
                               1.0 / 120.0,
                               -1.0 / 5040,
                               1.0 / 362880.0,
                               -1.0 / 39916800.0,
                               1.0 / 6227020800.0,
                               -1.0 / 1307674368000.0};
  static const double cb[8] = {
      1.0 / 2.0,       -1.0 / 24.0,        1.0 / 720.0,         -1.0 / 40320.0,
      1.0 / 3628800.0, -1.0 / 479001600.0, 1.0 / 87178291200.0, -1.0 / 20922789888000.0};
  if (tt < ARC_SERIES_MAX) {
    *a = series_poly8(ca, tt);
    *b = series_poly8(cb, tt);
  } else {
    double t = sqrt(tt);
    double sh = sin(0.5 * t);
    *a = sin(t) / t;
    *b = 2.0 * sh * sh / tt; /* 1 - cos t = 2 sin^2(t/2): no cancellation */
  }
}

void model_subsegment(double R[9], double p[3], const double k[3], double l) {
  double wx = -k[1] * l, wy = k[0] * l; /* rotation vector of the arc */
  double tt = wx * wx + wy * wy;
  double a, b;
  arc_coeffs(tt, &a, &b);
  /* Rodrigues: Rarc = I + a [w]x + b [w]x^2, with w = (wx, wy, 0) */
  double Ra[9] = {1.0 - b * wy * wy, b * wx * wy, a * wy, b * wx * wy, 1.0 - b * wx * wx,
                  -a * wx,           -a * wy,     a * wx, 1.0 - b * tt};
  double ct, st;
  series_sincos(k[2] * l, &st, &ct);
  /* R = Rarc Rz(eps l) */
  for (int i = 0; i < 3; i++) {
    R[3 * i + 0] = Ra[3 * i + 0] * ct + Ra[3 * i + 1] * st;
    R[3 * i + 1] = -Ra[3 * i + 0] * st + Ra[3 * i + 1] * ct;
    R[3 * i + 2] = Ra[3 * i + 2];
  }
  /* eq. (3): x = kx l^2 (1-cos)/t^2, z = l sin(t)/t */
  p[0] = k[0] * l * l * b;
  p[1] = k[1] * l * l * b;
  p[2] = l * a;
}

void model_forward(const tdcr_robot* r, const double* q, double* pos, double* rot) {
  static const double eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  memset(pos, 0, 3 * sizeof(double));
  memcpy(rot, eye, sizeof eye);
  for (int j = 1; j <= r->n_disk; j++) {
    double Rs[9], ps[3], dp[3];
    model_subsegment(Rs, ps, q + 3 * (j - 1), r->seg_length);
    const double* Rp = rot + 9 * (j - 1);
    model_mat_mul(rot + 9 * j, Rp, Rs);
    model_mat_vec(dp, Rp, ps);
    for (int i = 0; i < 3; i++) pos[3 * j + i] = pos[3 * (j - 1) + i] + dp[i];
  }
}

/* Gauss-Legendre nodes and weights on [0, 1] for n = 2..20 points, computed
 * by Newton iteration on the Legendre polynomial. Called when the node count
 * changes, not per evaluation (the result is cached in the data's work). */
static void gauss_legendre(int n, double* x, double* w) {
  for (int i = 0; i < (n + 1) / 2; i++) {
    double z = cos(PI * (i + 0.75) / (n + 0.5)), pp = 1.0;
    for (int it = 0; it < 100; it++) {
      double p1 = 1.0, p2 = 0.0;
      for (int j = 1; j <= n; j++) {
        double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
      }
      pp = n * (z * p1 - p2) / (z * z - 1.0);
      double dz = p1 / pp;
      z -= dz;
      if (fabs(dz) < 1e-16) break;
    }
    double wi = 2.0 / ((1.0 - z * z) * pp * pp);
    x[i] = 0.5 * (1.0 - z);
    x[n - 1 - i] = 0.5 * (1.0 + z);
    w[i] = w[n - 1 - i] = 0.5 * wi;
  }
}

static double speed(const double k[3], double rb, double psi, double s) {
  double a = psi + k[2] * s;
  double radial = 1.0 - rb * (k[0] * cos(a) + k[1] * sin(a));
  double tang = rb * k[2];
  return sqrt(radial * radial + tang * tang);
}

/* point of the backbone at arc s, subsegment base frame (eq. 6-7) */
static void backbone_point(double P[3], const double k[3], double s, double rb, double psi) {
  double R[9], p[3], b[3] = {rb * cos(psi), rb * sin(psi), 0.0}, Rb[3];
  model_subsegment(R, p, k, s);
  model_mat_vec(Rb, R, b);
  for (int i = 0; i < 3; i++) P[i] = p[i] + Rb[i];
}

double model_backbone_length(const tdcr_data* d, const double k[3], double l, double rb,
                             double psi) {
  const tdcr_solve_opts* o = &d->opts;
  const model_work* wk = d->work;
  if (o->length_method == TDCR_LENGTH_CHORD) {
    int w = o->chord_points > 0 ? o->chord_points : 1;
    double sum = 0.0, P0[3], P1[3];
    backbone_point(P0, k, 0.0, rb, psi);
    for (int m = 0; m < w; m++) { /* eq. (15) with m = 0..w-1 */
      backbone_point(P1, k, (m + 1) * l / w, rb, psi);
      double dx = P1[0] - P0[0], dy = P1[1] - P0[1], dz = P1[2] - P0[2];
      sum += sqrt(dx * dx + dy * dy + dz * dz);
      memcpy(P0, P1, sizeof P0);
    }
    return sum;
  }
  double sum = 0.0;
  for (int i = 0; i < wk->gl_n; i++) sum += wk->gl_w[i] * speed(k, rb, psi, wk->gl_x[i] * l);
  return sum * l;
}

/* All backbones through one subsegment by quadrature: cos/sin of eps s at
 * each node are shared by the backbones (angle addition). */
static void subsegment_lengths_quad(const tdcr_robot* r, const model_work* wk, const double* k,
                                    double* len) {
  double l = r->seg_length, rb = r->pitch_backbone;
  for (int b = 0; b < r->n_backbone; b++) len[b] = 0.0;
  for (int i = 0; i < wk->gl_n; i++) {
    double s = wk->gl_x[i] * l, ce, se, tang = rb * k[2];
    series_sincos(k[2] * s, &se, &ce);
    for (int b = 0; b < r->n_backbone; b++) {
      double ca = wk->cb[b] * ce - wk->sb[b] * se, sa = wk->sb[b] * ce + wk->cb[b] * se;
      double radial = 1.0 - rb * (k[0] * ca + k[1] * sa);
      len[b] += wk->gl_w[i] * sqrt(radial * radial + tang * tang);
    }
  }
  for (int b = 0; b < r->n_backbone; b++) len[b] *= l;
}

void model_portion_lengths(const tdcr_robot* r, tdcr_data* d, const double* q, int p, int qd,
                           double* len) {
  model_refresh_quadrature(d);
  const model_work* wk = d->work;
  for (int b = 0; b < r->n_backbone; b++) len[b] = 0.0;
  for (int j = p + 1; j <= qd; j++) {
    double part[TDCR_MAX_BACKBONES];
    if (d->opts.length_method == TDCR_LENGTH_QUADRATURE) {
      subsegment_lengths_quad(r, wk, q + 3 * (j - 1), part);
    } else {
      for (int b = 0; b < r->n_backbone; b++)
        part[b] = model_backbone_length(d, q + 3 * (j - 1), r->seg_length, r->pitch_backbone,
                                        r->backbone_angle[b]);
    }
    for (int b = 0; b < r->n_backbone; b++) len[b] += part[b];
  }
}

void tdcr_backbone_lengths(const tdcr_robot* r, tdcr_data* d, int p, int q, double* len) {
  model_portion_lengths(r, d, d->q, p, q, len);
}

void tdcr_forward(const tdcr_robot* r, tdcr_data* d) {
  assert(d->robot == r);
  model_forward(r, d->q, d->pos, d->rot);
}

void tdcr_subsegment_motion(const tdcr_robot* r, const tdcr_data* d, int c, double w[9],
                            double v[9]) {
  assert(d->robot == r && c >= 1 && c <= r->n_disk);
  double dpsi[9], dp[9];
  model_subsegment_diff(dpsi, dp, d->q + 3 * (c - 1), r->seg_length);
  const double* R = d->rot + 9 * (c - 1); /* dpsi, dp are in the frame of disk c-1 */
  for (int a = 0; a < 3; a++) {
    model_mat_vec(w + 3 * a, R, dpsi + 3 * a);
    model_mat_vec(v + 3 * a, R, dp + 3 * a);
  }
}

void model_refresh_quadrature(tdcr_data* d) {
  model_work* wk = d->work;
  int n = d->opts.quad_points;
  if (n < 2) n = 2;
  if (n > 20) n = 20;
  if (wk->gl_n != n) {
    gauss_legendre(n, wk->gl_x, wk->gl_w);
    wk->gl_n = n;
  }
}

/* (1 - a)/tt = (t - sin t)/t^3 and the derivatives of a and b w.r.t. tt
 * (series as arc_coeffs: omitted terms below 2e-19 relative at tt = 0.5). */
static void arc_coeffs_diff(double tt, double* c, double* da, double* db) {
  static const double cc[8] = {
      1.0 / 6.0,        -1.0 / 120.0,        1.0 / 5040.0,          -1.0 / 362880.0,
      1.0 / 39916800.0, -1.0 / 6227020800.0, 1.0 / 1307674368000.0, -1.0 / 355687428096000.0};
  static const double cda[8] = {
      -1.0 / 6.0,        2.0 / 120.0,        -3.0 / 5040.0,          4.0 / 362880.0,
      -5.0 / 39916800.0, 6.0 / 6227020800.0, -7.0 / 1307674368000.0, 8.0 / 355687428096000.0};
  static const double cdb[8] = {
      -1.0 / 24.0,        2.0 / 720.0,         -3.0 / 40320.0,          4.0 / 3628800.0,
      -5.0 / 479001600.0, 6.0 / 87178291200.0, -7.0 / 20922789888000.0, 8.0 / 6402373705728000.0};
  if (tt < ARC_SERIES_MAX) {
    *c = series_poly8(cc, tt);
    *da = series_poly8(cda, tt);
    *db = series_poly8(cdb, tt);
  } else {
    double a, b, t = sqrt(tt);
    arc_coeffs(tt, &a, &b);
    *c = (1.0 - a) / tt;
    *da = (cos(t) - a) / (2.0 * tt);
    *db = (0.5 * a - b) / tt;
  }
}

void model_subsegment_diff(double dpsi[9], double dp[9], const double k[3], double l) {
  double wx = -k[1] * l, wy = k[0] * l, tt = wx * wx + wy * wy;
  double a, b, c, da, db;
  arc_coeffs(tt, &a, &b);
  arc_coeffs_diff(tt, &c, &da, &db);
  /* left Jacobian of SO(3): dpsi = (I + b [w]x + c [w]x^2) dw, dw/dkx = (0, l, 0),
     dw/dky = (-l, 0, 0) */
  double Jl[9] = {1.0 - c * wy * wy, c * wx * wy, b * wy, c * wx * wy, 1.0 - c * wx * wx,
                  -b * wx,           -b * wy,     b * wx, 1.0 - c * tt};
  for (int i = 0; i < 3; i++) {
    dpsi[0 + i] = Jl[3 * i + 1] * l;  /* d/dkx */
    dpsi[3 + i] = -Jl[3 * i + 0] * l; /* d/dky */
  }
  /* d/deps: R = Rarc Rz(eps l) -> dpsi = l Rarc e_z */
  dpsi[6] = l * a * wy;
  dpsi[7] = -l * a * wx;
  dpsi[8] = l * (1.0 - b * tt);
  /* p = (kx l^2 b, ky l^2 b, l a), tt = l^2 (kx^2 + ky^2) */
  double l2 = l * l;
  for (int m = 0; m < 2; m++) {
    double dtt = 2.0 * l2 * k[m];
    dp[3 * m + 0] = k[0] * l2 * db * dtt + (m == 0 ? l2 * b : 0.0);
    dp[3 * m + 1] = k[1] * l2 * db * dtt + (m == 1 ? l2 * b : 0.0);
    dp[3 * m + 2] = l * da * dtt;
  }
  dp[6] = dp[7] = dp[8] = 0.0;
}

void model_backbone_length_diff(const tdcr_data* d, const double k[3], double l, double rb,
                                double psi, double g[3]) {
  const model_work* wk = d->work;
  double cp = cos(psi), sp = sin(psi);
  g[0] = g[1] = g[2] = 0.0;
  for (int i = 0; i < wk->gl_n; i++) {
    double s = wk->gl_x[i] * l, ce, se;
    series_sincos(k[2] * s, &se, &ce);
    double ca = cp * ce - sp * se, sa = sp * ce + cp * se; /* cos, sin of psi + eps s */
    double radial = 1.0 - rb * (k[0] * ca + k[1] * sa), tang = rb * k[2];
    double v = sqrt(radial * radial + tang * tang), w = wk->gl_w[i] * l / v;
    g[0] += w * radial * (-rb * ca);
    g[1] += w * radial * (-rb * sa);
    g[2] += w * (radial * (-rb * (-k[0] * sa + k[1] * ca) * s) + tang * rb);
  }
}
