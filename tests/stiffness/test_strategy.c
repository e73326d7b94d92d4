/* test_strategy.c: the reversed-order strategy (stiffness/strategy.c).
 *
 * - counterparts of 1-, 2- and 3-step sequences from either end, the round
 *   trip, loads of the last step, and every "no counterpart" reason;
 * - the paper's VI-B example on the ideal robot (configs/robots/ideal-16):
 *   the pair reaches the same shape with different CMIs. Without friction
 *   and gravity a portion locked uniformly stays uniformly bent whatever the
 *   later tensions (its internal moment takes the difference), and a free
 *   portion is uniformly bent by tendons ending at the tip, EXCEPT for one
 *   force of the partially constrained tendons: at the junction disk of two
 *   portions bent by different amounts, the tendon's two pieces make
 *   different angles (half of each subsegment's bend) with the disk normal,
 *   and the normal part of its pull, removed there, is T (theta_a^2 -
 *   theta_b^2) / 8: second order in the bend per subsegment. So pairs whose
 *   portions bend equally (the C-shape, the 3-lock case) agree up to the
 *   solver: residual 1e-10 N*m, EI ~ 3.5e-3 N*m^2, a curvature error of
 *   ~3e-8 1/m, a tip error of at most ~2e-9 m; the tolerance 1e-8 m is five
 *   times that. The S-shape (distal bend twice the proximal) differs by a
 *   discretisation effect that must vanish as 1/n^2 with the disk count n:
 *   successive doublings from 32 to 128 disks must shrink it by 4 within
 *   the next order's relative share at these n, O(1/n^2) < 10 %.
 * - with gravity, disk masses and friction the pair no longer agrees
 *   exactly; the difference is reported.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_model.h"
#include "tdcr_stiffness.h"

#define TOL_SHAPE 1e-8 /* m: same shape of a reversed-order pair, see above */

static tdcr_step step(int n_lock, const int* lock, double t0, double t1, double t2) {
  tdcr_step s;
  memset(&s, 0, sizeof s);
  s.n_lock = n_lock;
  for (int i = 0; i < n_lock; i++) s.lock[i] = lock[i];
  s.tension[0] = t0;
  s.tension[1] = t1;
  s.tension[2] = t2;
  return s;
}

static int locks_are(const tdcr_step* s, int n, const int* lock) {
  if (s->n_lock != n) return 0;
  for (int i = 0; i < n; i++)
    if (s->lock[i] != lock[i]) return 0;
  return 1;
}

static tdcr_robot* load_robot(const char* rel) {
  const char* src = getenv("TDCR_SOURCE_DIR");
  char path[1024], err[512];
  snprintf(path, sizeof path, "%s/%s", src ? src : ".", rel);
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  if (!r) fprintf(stderr, "%s\n", err);
  return r;
}

static void test_counterpart_forms(const tdcr_robot* r) {
  tdcr_step out[4];
  tdcr_counterpart_info info;
  int a0[] = {0}, a05[] = {0, 5}, a16[] = {16}, a516[] = {5, 16};

  /* Z1 = {({0},t1), ({0,5},t2)} -> Z2 = {({16},t2), ({5,16},t1)} */
  tdcr_step z1[2] = {step(1, a0, 1.0, 0.0, 0.0), step(2, a05, 0.0, 2.0, 3.0)};
  z1[0].line = 10;
  z1[1].line = 12;
  CHECK(tdcr_counterpart(r, z1, 2, out, &info) == TDCR_OK);
  CHECK(info.found == 1 && info.start_disk == 0);
  CHECK(locks_are(out + 0, 1, a16) && out[0].tension[1] == 2.0 && out[0].tension[2] == 3.0);
  CHECK(locks_are(out + 1, 2, a516) && out[1].tension[0] == 1.0 && out[1].tension[1] == 0.0);
  CHECK(out[0].line == 12 && out[1].line == 10);

  /* round trip: the counterpart of the counterpart is the original */
  tdcr_step back[2];
  CHECK(tdcr_counterpart(r, out, 2, back, &info) == TDCR_OK);
  CHECK(info.found == 1 && info.start_disk == 16);
  CHECK(locks_are(back + 0, 1, a0) && back[0].tension[0] == 1.0);
  CHECK(locks_are(back + 1, 2, a05) && back[1].tension[2] == 3.0);

  /* three steps: {0}, {0,4}, {0,4,12} with t1, t2, t3 ->
   * {16} t3, {12,16} t2, {4,12,16} t1 */
  int b1[] = {0}, b2[] = {0, 4}, b3[] = {0, 4, 12};
  int c1[] = {16}, c2[] = {12, 16}, c3[] = {4, 12, 16};
  tdcr_step z3[3] = {step(1, b1, 1.0, 0, 0), step(2, b2, 0, 2.0, 0), step(3, b3, 0, 0, 3.0)};
  z3[2].n_load = 1;
  z3[2].load[0].disk = 16;
  z3[2].load[0].force[0] = 0.01;
  CHECK(tdcr_counterpart(r, z3, 3, out, &info) == TDCR_OK && info.found);
  CHECK(locks_are(out + 0, 1, c1) && out[0].tension[2] == 3.0 && out[0].n_load == 0);
  CHECK(locks_are(out + 1, 2, c2) && out[1].tension[1] == 2.0 && out[1].n_load == 0);
  CHECK(locks_are(out + 2, 3, c3) && out[2].tension[0] == 1.0);
  /* loads of the final scene stay on the final step */
  CHECK(out[2].n_load == 1 && out[2].load[0].disk == 16 && out[2].load[0].force[0] == 0.01);

  /* one step: lock 0 <-> lock n */
  CHECK(tdcr_counterpart(r, z1, 1, out, &info) == TDCR_OK && info.found);
  CHECK(locks_are(out, 1, a16) && out[0].tension[0] == 1.0);
}

static void expect_none(const tdcr_robot* r, const tdcr_step* s, int n, const char* what) {
  tdcr_step out[4];
  tdcr_counterpart_info info;
  CHECK(tdcr_counterpart(r, s, n, out, &info) == TDCR_OK);
  CHECK(info.found == 0);
  CHECK(strncmp(info.reason, "no counterpart: ", 16) == 0);
  CHECK(strstr(info.reason, what) != NULL);
  printf("  %s\n", info.reason);
}

static void test_no_counterpart(const tdcr_robot* r, const tdcr_robot* r08) {
  int a0[] = {0}, a8[] = {8}, a08[] = {0, 8}, a048[] = {0, 4, 8}, a0816[] = {0, 8, 16};
  int a016[] = {0, 16}, a04[] = {0, 4}, a4[] = {4};
  printf("no-counterpart reasons:\n");
  tdcr_step s1[] = {step(2, a08, 1, 0, 0)};
  expect_none(r, s1, 1, "steps[0] engages 2 locks");
  tdcr_step s2[] = {step(1, a8, 1, 0, 0)};
  expect_none(r, s2, 1, "not an end disk");
  tdcr_step s3[] = {step(1, a0, 1, 0, 0), step(3, a048, 0, 1, 0)};
  expect_none(r, s3, 2, "does not add exactly one lock");
  tdcr_step s4[] = {step(1, a0, 1, 0, 0), step(2, a08, 0, 1, 0), step(3, a048, 0, 0, 1)};
  expect_none(r, s4, 3, "not further inward");
  tdcr_step s5[] = {step(1, a0, 1, 0, 0), step(2, a016, 0, 1, 0)};
  expect_none(r, s5, 2, "opposite end disk 16");
  tdcr_step s6[] = {step(1, a0, 1, 0, 0), step(2, a08, 0, 1, 0)};
  s6[1].gravity[2] = -9.81;
  expect_none(r, s6, 2, "another gravity");
  tdcr_step s7[] = {step(1, a0, 1, 0, 0), step(2, a08, 0, 1, 0)};
  s7[0].n_load = 1;
  s7[0].load[0].disk = 16;
  expect_none(r, s7, 2, "steps[0] carries loads");
  /* releasing is not adding */
  tdcr_step s8[] = {step(1, a0, 1, 0, 0), step(3, a0816, 0, 1, 0), step(2, a08, 0, 0, 1)};
  expect_none(r, s8, 3, "steps[1] does not add");
  /* a robot without a mechanism at the far end: r08 has mechanisms at 0 and 8 */
  tdcr_step s9[] = {step(1, a0, 1, 0, 0), step(2, a04, 0, 1, 0)};
  expect_none(r08, s9, 2, "no mechanism at the opposite end disk 16");
  /* bad arguments */
  tdcr_step out[2];
  tdcr_counterpart_info info;
  CHECK(tdcr_counterpart(r, s9, 0, out, &info) == TDCR_EINVAL);
  tdcr_step bad[] = {step(2, a08, 1, 0, 0)};
  bad[0].lock[0] = 9; /* 9, 8: not ascending */
  CHECK(tdcr_counterpart(r, bad, 1, out, &info) == TDCR_EINVAL);
  CHECK(strstr(info.reason, "ascending") != NULL);
  tdcr_step far[] = {step(1, a4, 1, 0, 0)};
  far[0].lock[0] = 17;
  CHECK(tdcr_counterpart(r, far, 1, out, &info) == TDCR_EINVAL);
}

static void report(const char* label, const tdcr_pair_result* p) {
  printf("%s: max disk difference %.3e m = %.3e mm (%.2e %% of length, disk %d)\n", label,
         p->max_disk_diff, 1e3 * p->max_disk_diff, p->max_disk_diff_pct, p->max_disk);
  printf(
      "  forward:     log10 cmi6 %.4f (rad^3/N^6), log10 cmi3 %.4f (m^3/N^3), tip "
      "(%.5f, %.5f, %.5f) m\n",
      p->fwd.cmi.log10_cmi6_si, p->fwd.cmi.log10_cmi3_si, p->fwd.tip[0], p->fwd.tip[1],
      p->fwd.tip[2]);
  printf(
      "  counterpart: log10 cmi6 %.4f (rad^3/N^6), log10 cmi3 %.4f (m^3/N^3), tip "
      "(%.5f, %.5f, %.5f) m\n",
      p->rev.cmi.log10_cmi6_si, p->rev.cmi.log10_cmi3_si, p->rev.tip[0], p->rev.tip[1],
      p->rev.tip[2]);
}

/* tip difference of the VI-B S-shape pair on the ideal robot with n disks
 * and the middle lock at n/2 (tau does not depend on n) */
static double s_pair_gap(int n) {
  char yaml[1024], err[256];
  snprintf(yaml, sizeof yaml,
           "robot:\n  length: 0.240\n  disks: %d\n  disk_mass: 0.0\n"
           "  youngs_modulus: 60.0e9\n  poisson_ratio: 0.33\n"
           "  central_backbone: {radius: 0.5e-3}\n"
           "  passive_backbones: {radius: 0.25e-3, pitch_radius: 4.25e-3}\n"
           "  tendons: {pitch_radius: 4.25e-3, friction: 0.0}\n"
           "  locks: {disks: [0, %d, %d]}\n",
           n, n / 2, n);
  tdcr_robot* r = tdcr_robot_load_string(yaml, "junction", err, sizeof err);
  CHECK(r != NULL);
  if (!r) return NAN;
  tdcr_data* d = tdcr_data_create(r);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  double tau = tdcr_tau_quarter(r), gap = NAN;
  int a0[] = {0}, ah[] = {0, n / 2};
  tdcr_step s[] = {step(1, a0, tau, 0, 0), step(2, ah, 0, 2 * tau, 2 * tau)};
  tdcr_pair_result p;
  if (tdcr_evaluate_pair(r, d, w, s, 2, &p) == TDCR_OK && p.fwd.converged && p.rev.converged)
    gap = p.max_disk_diff;
  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
  return gap;
}

static void test_junction_convergence(void) {
  double g32 = s_pair_gap(32), g64 = s_pair_gap(64), g128 = s_pair_gap(128);
  printf("S-shape pair difference: n = 32 %.3e m, 64 %.3e m, 128 %.3e m (ratios %.2f, %.2f)\n", g32,
         g64, g128, g32 / g64, g64 / g128);
  CHECK(g32 / g64 > 3.6 && g32 / g64 < 4.4);
  CHECK(g64 / g128 > 3.6 && g64 / g128 < 4.4);
}

static void test_pairs(const tdcr_robot* r) {
  tdcr_data* d = tdcr_data_create(r);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  CHECK(d && w);
  double tau = tdcr_tau_quarter(r);
  int a0[] = {0}, a08[] = {0, 8}, a04[] = {0, 4}, a0412[] = {0, 4, 12};
  tdcr_pair_result p;

  /* VI-B: S-shape, Z1 = {({0},[tau,0,0]), ({0,8},2[0,tau,tau])} */
  tdcr_step s[] = {step(1, a0, tau, 0, 0), step(2, a08, 0, 2 * tau, 2 * tau)};
  CHECK(tdcr_evaluate_pair(r, d, w, s, 2, &p) == TDCR_OK);
  CHECK(p.info.found && p.fwd.converged && p.rev.converged);
  report("VI-B S-shape, d = 8", &p);
  CHECK(p.max_disk_diff < 1e-3); /* discretisation, see test_junction_convergence */
  CHECK_NEAR(p.max_disk_diff_pct, 100.0 * p.max_disk_diff / r->length, 1e-12);
  /* different compliance: a factor 1.7 in cmi6 and 6 in cmi3 here */
  CHECK(fabs(p.fwd.cmi.log10_cmi6_si - p.rev.cmi.log10_cmi6_si) > 0.1);
  CHECK(fabs(p.fwd.cmi.log10_cmi3_si - p.rev.cmi.log10_cmi3_si) > 0.5);
  /* the tip really moved: this is an S, not the straight robot */
  CHECK(fabs(p.fwd.tip[0]) > 0.01 || fabs(p.fwd.tip[1]) > 0.01);

  /* a C-shape pair at d = 4 (t1 = t2): same shape, different CMI */
  tdcr_step c[] = {step(1, a0, tau, 0, 0), step(2, a04, tau, 0, 0)};
  CHECK(tdcr_evaluate_pair(r, d, w, c, 2, &p) == TDCR_OK);
  report("C-shape, d = 4", &p);
  CHECK(p.max_disk_diff < TOL_SHAPE);
  CHECK(fabs(p.fwd.cmi.log10_cmi6_si - p.rev.cmi.log10_cmi6_si) > 0.5);

  /* three locks, three tendons in turn (the paper's case 3 locks) */
  tdcr_step z3[] = {step(1, a0, 0.8 * tau, 0, 0), step(2, a04, 0, 0.8 * tau, 0),
                    step(3, a0412, 0, 0, 0.8 * tau)};
  CHECK(tdcr_evaluate_pair(r, d, w, z3, 3, &p) == TDCR_OK);
  report("3 locks {0},{0,4},{0,4,12}", &p);
  CHECK(p.max_disk_diff < TOL_SHAPE);

  /* no counterpart: the forward run is still reported */
  int a8[] = {8};
  tdcr_step m[] = {step(1, a8, tau, 0, 0)};
  CHECK(tdcr_evaluate_pair(r, d, w, m, 1, &p) == TDCR_EINVAL);
  CHECK(!p.info.found && p.fwd.converged && isnan(p.max_disk_diff));

  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
}

/* gravity with masses, friction, or both: the strategy is approximate */
static void pair_scene(const tdcr_robot* r0, int gravity, int friction) {
  tdcr_robot* r = tdcr_robot_copy(r0);
  CHECK(r != NULL);
  if (!r) return;
  for (int j = 1; j <= r->n_disk; j++) r->disk_mass[j] = gravity ? 2e-3 : 0.0;
  r->lock_mass = gravity ? 3e-3 : 0.0;
  r->friction = friction ? 0.1 : 0.0;
  r->pretension = friction ? 0.5 : 0.0;
  CHECK(tdcr_robot_finalize(r, NULL, 0) == TDCR_OK);
  tdcr_data* d = tdcr_data_create(r);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  double tau = tdcr_tau_quarter(r);
  int a0[] = {0}, a08[] = {0, 8};
  tdcr_step s[] = {step(1, a0, tau, 0, 0), step(2, a08, 0, 2 * tau, 2 * tau)};
  s[0].gravity[0] = s[1].gravity[0] = gravity ? -9.81 : 0.0;
  tdcr_pair_result p;
  CHECK(tdcr_evaluate_pair(r, d, w, s, 2, &p) == TDCR_OK);
  char label[160];
  snprintf(label, sizeof label, "S-shape d = 8%s%s", gravity ? ", gravity -x with 2 g disks" : "",
           friction ? ", friction 0.1 and 0.5 N pretension" : "");
  report(label, &p);
  CHECK(p.max_disk_diff > TOL_SHAPE); /* no longer exact */
  CHECK(p.max_disk_diff_pct < 50.0);
  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

static void test_pair_scenes(const tdcr_robot* r) {
  pair_scene(r, 1, 0);
  pair_scene(r, 0, 1);
  pair_scene(r, 1, 1);
}

int main(void) {
  gsl_set_error_handler_off();
  tdcr_robot* r = load_robot("configs/robots/ideal-16.yaml");
  tdcr_robot* r08 = tdcr_robot_create(16, 3, 3, 2);
  CHECK(r && r08);
  if (!r || !r08) return check_report("test_strategy");
  r08->lock_disk[1] = 8; /* mechanisms at 0 and 8 */
  CHECK(tdcr_robot_finalize(r08, NULL, 0) == TDCR_OK);
  CHECK(fabs(tdcr_tau_quarter(r) -
             3.14159265358979 / (2 * 0.24 * 4.25e-3) * (r->EI_c + 3 * r->EI_b)) < 1e-9);
  test_counterpart_forms(r);
  test_no_counterpart(r, r08);
  test_pairs(r);
  test_junction_convergence();
  test_pair_scenes(r);
  tdcr_robot_destroy(r08);
  tdcr_robot_destroy(r);
  return check_report("test_strategy");
}
