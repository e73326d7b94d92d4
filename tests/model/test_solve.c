/* test_solve.c: equilibria of the static model against physics (solve.c,
 * statics.c): straight limits, the small-deflection beam limit, locked
 * lengths, decoupling, the 120-degree symmetry, planar scenes, torsion on a
 * portion locked at zero twist, the conditioning of the locked system, and
 * a step solved from a guess (tdcr_solve_step_from). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "check.h"
#include "robot_fixture.h"

#define PI 3.14159265358979323846

static double ei_eff(const tdcr_robot* r) {
  return r->EI_c + r->n_backbone * r->EI_b;
}

static void test_zero_and_tiny_tension(const tdcr_robot* r) {
  tdcr_data* d = tdcr_data_create(r);
  int l0[1] = {0};
  tdcr_step s = fixture_step(1, l0, 0, 0, 0);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  for (int j = 0; j <= r->n_disk; j++) {
    CHECK_NEAR(d->pos[3 * j + 0], 0.0, 1e-12);
    CHECK_NEAR(d->pos[3 * j + 1], 0.0, 1e-12);
    CHECK_NEAR(d->pos[3 * j + 2], j * r->seg_length, 1e-12);
  }
  s.tension[0] = 1e-9;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  /* beam limit: kappa = tau r / EI, tip deflection kappa l^2 / 2 (3.5e-11 m);
     the residual tolerance 1e-10 N*m allows a curvature error of
     1e-10 / EI ~ 3e-8 1/m, i.e. 1e-9 m at the tip */
  double kap = 1e-9 * r->pitch_tendon / ei_eff(r);
  CHECK_NEAR(d->pos[3 * r->n_disk], kap * r->length * r->length / 2, 1e-9);
  for (int i = 0; i < 3 * (r->n_disk + 1); i++) CHECK(isfinite(d->pos[i]));
  tdcr_data_destroy(d);
}

/* Small planar tension: every subsegment's curvature is tau r / (E (I_c +
 * 3 I_b)). The PCC tendon pieces are chords, so the moment arm differs from r
 * by a factor cos(kappa l_j / 2) and eq. (12) adds O((r kappa)^2) to EI: at
 * tau = 0.01 N both are below 1e-8 relative, so 1e-7 is the tolerance. */
static void test_beam_limit(const tdcr_robot* r) {
  tdcr_data* d = tdcr_data_create(r);
  int l0[1] = {0};
  tdcr_step s = fixture_step(1, l0, 0.01, 0, 0);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  double kap = 0.01 * r->pitch_tendon / ei_eff(r);
  for (int j = 0; j < r->n_disk; j++) {
    CHECK_NEAR(d->q[3 * j] / kap, 1.0, 1e-7);
    CHECK_NEAR(d->q[3 * j + 1], 0.0, 1e-15);
    CHECK_NEAR(d->q[3 * j + 2], 0.0, 1e-15);
  }
  tdcr_data_destroy(d);
}

/* Case 1 without gravity and friction: the distal unlocked part, seen from
 * disk 8, takes the shape of the distal subsegments of the unlocked robot
 * under the second step's tension (the tendon loads beyond a cut depend only
 * on the geometry beyond it when friction is off). */
static void test_decoupling(const tdcr_robot* r) {
  tdcr_data* a = tdcr_data_create(r);
  tdcr_data* b = tdcr_data_create(r);
  int l0[1] = {0}, l08[2] = {0, 8};
  tdcr_step s1 = fixture_step(1, l0, 2.5, 0, 0), s2 = fixture_step(2, l08, 0, 3.0, 0.5);
  CHECK(tdcr_solve_step(r, a, &s1) == TDCR_OK);
  CHECK(tdcr_solve_step(r, a, &s2) == TDCR_OK);
  tdcr_step u = fixture_step(1, l0, 0, 3.0, 0.5);
  CHECK(tdcr_solve_step(r, b, &u) == TDCR_OK);
  for (int j = 8; j < 16; j++)
    for (int c = 0; c < 3; c++) CHECK_NEAR(a->q[3 * j + c], b->q[3 * j + c], 1e-7);
  /* positions relative to disk 8, in disk 8's frame */
  double worst = 0.0;
  for (int j = 8; j <= 16; j++) {
    double pa[3], pb[3];
    for (int i = 0; i < 3; i++) {
      pa[i] = pb[i] = 0.0;
      for (int k = 0; k < 3; k++) {
        pa[i] += a->rot[9 * 8 + 3 * k + i] * (a->pos[3 * j + k] - a->pos[3 * 8 + k]);
        pb[i] += b->rot[9 * 8 + 3 * k + i] * (b->pos[3 * j + k] - b->pos[3 * 8 + k]);
      }
      worst = fmax(worst, fabs(pa[i] - pb[i]));
    }
  }
  printf("decoupling: distal shape difference %.2e m\n", worst);
  CHECK(worst < 1e-10);
  /* the locked portion kept its recorded lengths */
  CHECK(a->n_portion == 1);
  for (int k = 0; k < 3; k++)
    CHECK_NEAR(a->portion[0].current[k], a->portion[0].recorded[k], 1e-12);
  tdcr_data_destroy(a);
  tdcr_data_destroy(b);
}

/* Shifting the tensions by one tendon rotates the shape by 120 deg about z
 * (tendons and backbones are both 120-degree symmetric). */
static void test_symmetry(const tdcr_robot* r) {
  tdcr_data* a = tdcr_data_create(r);
  tdcr_data* b = tdcr_data_create(r);
  int l0[1] = {0}, l08[2] = {0, 8};
  tdcr_step a1 = fixture_step(1, l0, 2.0, 0.5, 0), a2 = fixture_step(2, l08, 0.3, 0, 1.5);
  tdcr_step b1 = fixture_step(1, l0, 0, 2.0, 0.5), b2 = fixture_step(2, l08, 1.5, 0.3, 0);
  CHECK(tdcr_solve_step(r, a, &a1) == TDCR_OK && tdcr_solve_step(r, a, &a2) == TDCR_OK);
  CHECK(tdcr_solve_step(r, b, &b1) == TDCR_OK && tdcr_solve_step(r, b, &b2) == TDCR_OK);
  double c = cos(2 * PI / 3), s = sin(2 * PI / 3), worst = 0.0;
  for (int j = 0; j <= r->n_disk; j++) {
    const double* p = a->pos + 3 * j;
    double x = c * p[0] - s * p[1], y = s * p[0] + c * p[1];
    worst = fmax(worst, fmax(fabs(x - b->pos[3 * j]), fabs(y - b->pos[3 * j + 1])));
    worst = fmax(worst, fabs(p[2] - b->pos[3 * j + 2]));
  }
  printf("symmetry: 120-degree rotation error %.2e m\n", worst);
  CHECK(worst < 1e-10);
  tdcr_data_destroy(a);
  tdcr_data_destroy(b);
}

/* Planar scene: tendon 1 and gravity in the x-z plane: no y, no twist.
 * The out-of-plane unknowns are zero up to the solver: residual tolerance
 * 1e-10 N*m over EI ~ 3.5e-3 N*m^2 bounds them by 3e-8 1/m; we ask 1e-9. */
static void test_planar(void) {
  tdcr_robot* r = fixture_robot(16, 0.003, 0.2, "[0, 8, 16]");
  tdcr_data* d = tdcr_data_create(r);
  int l0[1] = {0}, l08[2] = {0, 8};
  tdcr_step s1 = fixture_step(1, l0, 3.0, 0, 0), s2 = fixture_step(2, l08, 1.0, 0, 0);
  s1.gravity[0] = s2.gravity[0] = 5.0;
  s1.gravity[2] = s2.gravity[2] = -8.0;
  CHECK(tdcr_solve_step(r, d, &s1) == TDCR_OK);
  CHECK(tdcr_solve_step(r, d, &s2) == TDCR_OK); /* unloading: friction reverses */
  CHECK(d->fric_dir[0] == -1);
  for (int j = 0; j < r->n_disk; j++) {
    CHECK_NEAR(d->q[3 * j + 1], 0.0, 1e-9);
    CHECK_NEAR(d->q[3 * j + 2], 0.0, 1e-9);
  }
  for (int j = 0; j <= r->n_disk; j++) CHECK_NEAR(d->pos[3 * j + 1], 0.0, 1e-11);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

static double cond_scaled(const tdcr_robot* r, tdcr_data* d, int literal) {
  int N = tdcr_n_unknown(r, d), n3 = 3 * r->n_disk;
  gsl_matrix* J = gsl_matrix_alloc(N, N);
  gsl_matrix* V = gsl_matrix_alloc(N, N);
  gsl_vector* S = gsl_vector_alloc(N);
  gsl_vector* w = gsl_vector_alloc(N);
  CHECK(tdcr_linearize(r, d, r->n_disk, J->data, NULL, NULL) == TDCR_OK);
  if (literal) {
    /* eq. (16) literally: the third row holds the sum of the three lengths
       (scaled by EI / (L r_bb), like the bending rows), by central differences */
    for (int p = 0; p < d->n_portion; p++) {
      int row = n3 + 3 * p + 2;
      double lp = (d->portion[p].q - d->portion[p].p) * r->seg_length;
      for (int c = 0; c < N; c++) gsl_matrix_set(J, row, c, 0.0);
      for (int c = 0; c < n3; c++) {
        double q0 = d->q[c], h = 1e-6, lpz[3], lmz[3], sp = 0, sm = 0;
        d->q[c] = q0 + h;
        tdcr_backbone_lengths(r, d, d->portion[p].p, d->portion[p].q, lpz);
        d->q[c] = q0 - h;
        tdcr_backbone_lengths(r, d, d->portion[p].p, d->portion[p].q, lmz);
        d->q[c] = q0;
        for (int k = 0; k < 3; k++) sp += lpz[k], sm += lmz[k];
        gsl_matrix_set(J, row, c, (sp - sm) / (2 * h) * ei_eff(r) / (lp * r->pitch_backbone));
      }
    }
  }
  /* unknowns in comparable units: moments divided by EI (1/m) */
  for (int c = n3; c < N; c++)
    for (int i = 0; i < N; i++) gsl_matrix_set(J, i, c, gsl_matrix_get(J, i, c) * ei_eff(r));
  gsl_linalg_SV_decomp(J, V, S, w);
  double smin = gsl_vector_get(S, N - 1),
         k = smin > 0 ? gsl_vector_get(S, 0) / smin : (double)INFINITY;
  gsl_matrix_free(J);
  gsl_matrix_free(V);
  gsl_vector_free(S);
  gsl_vector_free(w);
  return k;
}

/* A portion locked at zero twist, then a tip moment about z: the portion
 * holds its twist (total twist stays 0), the free part twists by about
 * M l_free / GJ; and the locked system is well conditioned, unlike the
 * literal third length equation. */
static void test_torsion_on_locked(const tdcr_robot* r) {
  tdcr_data* d = tdcr_data_create(r);
  int l0[1] = {0}, l08[2] = {0, 8};
  tdcr_step s1 = fixture_step(1, l0, 2.0, 0, 0), s2 = fixture_step(2, l08, 2.0, 0, 0);
  CHECK(tdcr_solve_step(r, d, &s1) == TDCR_OK);
  CHECK(tdcr_solve_step(r, d, &s2) == TDCR_OK);
  double kc = cond_scaled(r, d, 0), kl = cond_scaled(r, d, 1);
  printf("locked Jacobian condition number: %.3g (held twist), %.3g (literal eq. 16)\n", kc, kl);
  CHECK(kc < 1e4);
  CHECK(kl > 1e3 * kc);
  tdcr_step s3 = s2;
  s3.n_load = 1;
  s3.load[0] = (tdcr_load){16, {0, 0, 0}, {0, 0, 2e-3}};
  CHECK(tdcr_solve_step(r, d, &s3) == TDCR_OK);
  double tw_locked = 0.0, tw_free = 0.0;
  for (int j = 0; j < 8; j++) tw_locked += d->q[3 * j + 2] * r->seg_length;
  for (int j = 8; j < 16; j++) tw_free += d->q[3 * j + 2] * r->seg_length;
  printf("tip moment 2e-3 N*m about z: locked twist %.2e rad, free twist %.4f rad (~%.4f)\n",
         tw_locked, tw_free, 2e-3 * 0.12 / r->GJ);
  CHECK_NEAR(tw_locked, 0.0, 1e-9);
  /* the free part is bent, so only the component of M along each tangent
     twists it: the ratio lies between cos(tip bend angle) and 1 */
  double ratio = tw_free / (2e-3 * 0.12 / r->GJ), ctip = d->rot[9 * r->n_disk + 8];
  CHECK(ratio <= 1.0 && ratio >= ctip - 0.02);
  CHECK(fabs(d->portion[0].moment[2]) > 1e-4);
  tdcr_data_destroy(d);
}

/* Locking keeps the portion's bending: the lengths recorded at formation
 * hold after later steps to the solver tolerance. */
static void test_locked_lengths(const tdcr_robot* r) {
  tdcr_data* d = tdcr_data_create(r);
  int l0[1] = {0}, l04[2] = {0, 4}, l0412[3] = {0, 4, 12};
  tdcr_step s[3] = {fixture_step(1, l0, 2.0, 0, 0.4), fixture_step(2, l04, 0.2, 2.5, 0),
                    fixture_step(3, l0412, 0, 0.3, 3.0)};
  for (int i = 0; i < 3; i++) CHECK(tdcr_solve_step(r, d, s + i) == TDCR_OK);
  CHECK(d->n_portion == 2);
  for (int p = 0; p < d->n_portion; p++)
    for (int k = 0; k < 3; k++)
      CHECK_NEAR(d->portion[p].current[k], d->portion[p].recorded[k], 1e-9);
  printf("three-step sequence: worst locked length change %.2e m\n", d->constraint_residual);
  /* releasing the middle lock merges the portions at their current lengths */
  int l012[2] = {0, 12};
  tdcr_step rel = fixture_step(2, l012, 0, 0.3, 3.0);
  CHECK(tdcr_solve_step(r, d, &rel) == TDCR_OK);
  CHECK(d->n_portion == 1 && d->portion[0].p == 0 && d->portion[0].q == 12);
  tdcr_data_destroy(d);
}

/* A step that cannot converge reports TDCR_ENOCONV with its residual and
 * leaves the previous equilibrium in place. */
static void test_noconv(const tdcr_robot* r) {
  tdcr_data* d = tdcr_data_create(r);
  int l0[1] = {0};
  tdcr_step s = fixture_step(1, l0, 2.0, 0, 0);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  double x0 = d->pos[3 * r->n_disk];
  d->opts.tol_residual = 1e-30;
  d->opts.max_halvings = 2;
  s.tension[1] = 1.0;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_ENOCONV);
  CHECK(d->converged == 0);
  CHECK(d->residual > 0.0 && isfinite(d->residual));
  CHECK(d->pos[3 * r->n_disk] == x0);
  tdcr_data_destroy(d);
}

/* tdcr_solve_step_from: started from the equilibrium of the same locks at
 * nearby tensions, a step reaches the equilibrium tdcr_solve_step reaches
 * from the previous one, in fewer Newton iterations; the step's physics
 * (portions recorded, friction directions) comes from the previous
 * equilibrium, not from the guess. Gravity and friction on, so the friction
 * directions matter. Tolerance: the residual tolerance 1e-10 N*m allows a
 * curvature error of about 1e-10 / EI ~ 3e-8 1/m per subsegment, 1e-8 m
 * over the 0.24 m backbone with its lever arms; a guess with other locks is
 * not used at all, so that solve is tdcr_solve_step's bit for bit. A solve
 * from a guess stops at 1/100 of the residual tolerance (solve.c). */
static void test_solve_from_guess(void) {
  tdcr_robot* r = fixture_robot(16, 0.002, 0.1, "[0, 4, 8, 12, 16]");
  if (!r) {
    CHECK(0);
    return;
  }
  tdcr_data* d = tdcr_data_create(r);
  tdcr_state *prev = tdcr_state_create(r), *near = tdcr_state_create(r);
  int l0[1] = {0}, l04[2] = {0, 4};
  tdcr_step s0 = fixture_step(1, l0, 2.0, 0, 0.4), s1 = fixture_step(2, l04, 0.2, 2.5, 0);
  for (int c = 0; c < 3; c++) s0.gravity[c] = s1.gravity[c] = c == 2 ? -9.81 : 0.0;
  CHECK(tdcr_solve_step(r, d, &s0) == TDCR_OK);
  tdcr_state_save(d, prev);
  CHECK(tdcr_solve_step(r, d, &s1) == TDCR_OK);
  tdcr_state_save(d, near);
  tdcr_step s2 = s1; /* nearby tensions: 3 % more on the loaded tendons */
  s2.tension[0] *= 1.03;
  s2.tension[1] *= 1.03;
  int n3 = 3 * (r->n_disk + 1);
  double* ref = malloc((size_t)n3 * sizeof(double));
  tdcr_state_restore(r, d, prev);
  CHECK(tdcr_solve_step(r, d, &s2) == TDCR_OK);
  memcpy(ref, d->pos, (size_t)n3 * sizeof(double));
  int it_ref = d->iterations, fric_ref = d->fric_dir[0];
  tdcr_state_restore(r, d, prev);
  CHECK(tdcr_solve_step_from(r, d, &s2, near) == TDCR_OK);
  double worst = 0.0;
  for (int i = 0; i < n3; i++) worst = fmax(worst, fabs(d->pos[i] - ref[i]));
  printf(
      "solve from a guess: %d Newton iterations (%d from the previous equilibrium), "
      "worst disk difference %.1e m\n",
      d->iterations, it_ref, worst);
  CHECK(worst < 1e-8);
  CHECK(d->iterations < it_ref);
  CHECK(d->residual <= 1e-2 * d->opts.tol_residual); /* a guessed solve's stricter stop */
  CHECK(d->fric_dir[0] == fric_ref && d->n_portion == 1);
  /* a guess with other locks is not used */
  tdcr_state_restore(r, d, prev);
  CHECK(tdcr_solve_step_from(r, d, &s2, prev) == TDCR_OK);
  CHECK(memcmp(d->pos, ref, (size_t)n3 * sizeof(double)) == 0 && d->iterations == it_ref);
  free(ref);
  tdcr_state_destroy(near);
  tdcr_state_destroy(prev);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  tdcr_robot* r = fixture_robot(16, 0.0, 0.0, "[0, 4, 8, 12, 16]");
  if (!r) return 1;
  test_zero_and_tiny_tension(r);
  test_beam_limit(r);
  test_decoupling(r);
  test_symmetry(r);
  test_planar();
  test_torsion_on_locked(r);
  test_locked_lengths(r);
  test_noconv(r);
  test_solve_from_guess();
  tdcr_robot_destroy(r);
  return check_report("test_solve");
}
