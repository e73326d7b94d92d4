/* test_displacement.c: tendon displacement as an input (tendon_length.c and
 * the displacement-driven solve of solve.c).
 *
 * - The round trip: every step of a tension-driven sequence reports each
 *   tendon's displacement; replaying the sequence by those displacements must
 *   give the same shape (every disk within 1e-9 m) and tensions (1e-6
 *   relative), on Cases 1-3 of the paper (configs/sequences, with their locks
 *   and gravity) and on a random scene with friction, gravity and tip loads.
 *   Both solves stop at a residual of 1e-10 N*m, i.e. a curvature error of
 *   ~1e-10 / EI ~ 1e-8 1/m and a shape error ~l^2 / 2 of that, ~3e-10 m: the
 *   1e-9 m bound is above what the tolerance allows and far below any
 *   modelling difference (a friction direction flipped moves the tip by mm).
 * - A tendon paid out further than its path needs stays slack: tension
 *   exactly 0, the other tendons and the shape as the tension-driven solve
 *   with that tendon at 0.
 * - Elastic tendons: a fully locked (rigid, straight) robot pulled by one
 *   tendon by d must carry T = EA d / L (the whole displacement is stretch),
 *   and on a bending robot d = (L0 - L) + T L / EA, with L0 - L taken from an
 *   inextensible robot solved at the same tensions.
 * - The new Jacobian blocks (tension columns, length rows) against central
 *   differences of the residual, with friction, gravity, locks and EA.
 * - Parse errors of the displacement keys at FILE:LINE:COL.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "model_internal.h"
#include "robot_fixture.h"

#define MAX_STEP 16

typedef struct run {
  int n_step;
  double pos[MAX_STEP][3 * (TDCR_MAX_DISKS + 1)];
  double tension[MAX_STEP][TDCR_MAX_TENDONS];
  double disp[MAX_STEP][TDCR_MAX_TENDONS];
  int fric[MAX_STEP][TDCR_MAX_TENDONS];
  int n_active[MAX_STEP];
} run;

static run run_a, run_b; /* large: not on the stack */

/* Solve steps in order on a fresh data; 0 on success. */
static int solve_all(const tdcr_robot* r, const tdcr_step* steps, int n, run* out) {
  tdcr_data* d = tdcr_data_create(r);
  if (!d) return -1;
  int bad = 0;
  out->n_step = n;
  for (int k = 0; k < n && !bad; k++) {
    tdcr_status st = tdcr_solve_step(r, d, &steps[k]);
    if (st != TDCR_OK) {
      fprintf(stderr, "step %d (%s): %s %s\n", k,
              steps[k].input == TDCR_INPUT_DISPLACEMENT ? "displacement" : "tension",
              tdcr_status_str(st), d->errmsg);
      bad = 1;
      break;
    }
    memcpy(out->pos[k], d->pos, 3 * (r->n_disk + 1) * sizeof(double));
    memcpy(out->tension[k], d->tension, sizeof out->tension[k]);
    memcpy(out->disp[k], d->displacement, sizeof out->disp[k]);
    out->n_active[k] = d->n_active;
    memcpy(out->fric[k], d->fric_dir, sizeof out->fric[k]);
  }
  tdcr_data_destroy(d);
  return bad ? -1 : 0;
}

static double shape_diff(const tdcr_robot* r, const run* a, const run* b, int k) {
  double worst = 0.0;
  for (int j = 0; j <= r->n_disk; j++) {
    const double* p = a->pos[k] + 3 * j;
    const double* q = b->pos[k] + 3 * j;
    worst = fmax(worst, hypot(hypot(p[0] - q[0], p[1] - q[1]), p[2] - q[2]));
  }
  return worst;
}

/* The round trip on steps (tension-driven); returns the worst shape
 * difference (m) and relative tension difference through *ws, *wt. pin:
 * the replay pins each tendon's friction direction to the reported one
 * (friction_dir), as it must with friction: inside a tendon's friction band
 * both directions can hold the same displacements. Without exact
 * (inextensible tendons, or friction unpinned) only the complementarity of
 * the replay is checked: every taut tendon meets its displacement, every
 * slack one has tension 0 and a path no longer than its displacement
 * allows. */
static void round_trip(const char* tag, const tdcr_robot* r, const tdcr_step* steps, int n,
                       int exact, int pin, double* ws, double* wt) {
  tdcr_step replay[MAX_STEP];
  *ws = *wt = (double)INFINITY;
  CHECK(n <= MAX_STEP);
  CHECK(solve_all(r, steps, n, &run_a) == 0);
  for (int k = 0; k < n; k++) {
    replay[k] = steps[k];
    memset(replay[k].tension, 0, sizeof replay[k].tension);
    replay[k].input = TDCR_INPUT_DISPLACEMENT;
    memcpy(replay[k].displacement, run_a.disp[k], sizeof replay[k].displacement);
    if (pin) memcpy(replay[k].friction_dir, run_a.fric[k], sizeof replay[k].friction_dir);
  }
  int ok = solve_all(r, replay, n, &run_b) == 0;
  CHECK(ok);
  if (!ok) return;
  double s = 0.0, t = 0.0, e = 0.0;
  for (int k = 0; k < n && getenv("TDCR_TEST_VERBOSE"); k++)
    printf("  step %d: A T (%.9g, %.9g, %.9g) B T (%.9g, %.9g, %.9g), taut %d, shape %.2e m\n", k,
           run_a.tension[k][0], run_a.tension[k][1], run_a.tension[k][2], run_b.tension[k][0],
           run_b.tension[k][1], run_b.tension[k][2], run_b.n_active[k],
           shape_diff(r, &run_a, &run_b, k));
  for (int k = 0; k < n; k++) {
    s = fmax(s, shape_diff(r, &run_a, &run_b, k));
    for (int i = 0; i < r->n_tendon; i++) {
      double ta = run_a.tension[k][i], tb = run_b.tension[k][i];
      t = fmax(t, fabs(ta - tb) / fmax(fabs(ta), 1e-300));
      /* the replay's own displacements are the ones it was given */
      double de = run_b.disp[k][i] - run_a.disp[k][i];
      if (exact || tb > 0.0) e = fmax(e, fabs(de));
      if (!exact) CHECK(tb >= 0.0 && (tb > 0.0 || de >= -1e-9));
    }
  }
  printf("%-28s %d steps: shape %.2e m, tensions %.2e rel, displacements %.2e m\n", tag, n, s, t,
         e);
  CHECK(e <= 1e-11);
  if (!exact) return;
  CHECK(s <= 1e-9);
  CHECK(t <= 1e-6);
  *ws = s;
  *wt = t;
}

static void round_trip_file(const char* root, const char* name, double ea) {
  char path[1024], err[1024];
  snprintf(path, sizeof path, "%s/configs/sequences/%s", root, name);
  tdcr_sequence* s0 = tdcr_sequence_load(path, NULL, err, sizeof err);
  CHECK(s0 != NULL);
  if (!s0) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  tdcr_robot* r = tdcr_robot_load(s0->robot_path, err, sizeof err);
  tdcr_sequence* s = r ? tdcr_sequence_load(path, r, err, sizeof err) : NULL;
  CHECK(s != NULL);
  if (s) {
    double ws, wt;
    char tag[128];
    r->tendon_stiffness = ea;
    snprintf(tag, sizeof tag, "%s, EA %g N", name, ea);
    /* friction 0.1 in these robots, yet the solve's own choice (keep each
       direction unless inconsistent) takes the tension-driven branch here */
    round_trip(tag, r, s->step, s->n_step, ea > 0.0, 0, &ws, &wt);
  }
  tdcr_sequence_destroy(s);
  tdcr_sequence_destroy(s0);
  tdcr_robot_destroy(r);
}

/* Case 2 with inextensible tendons: replayed by displacements, its second
 * step has no taut set consistent to the tolerances (the common tension is
 * hardly determined): a non-convergence that says so, the data left at the
 * previous equilibrium. */
static void inextensible_cycle(const char* root) {
  char path[1024], err[1024];
  snprintf(path, sizeof path, "%s/configs/sequences/case2.yaml", root);
  tdcr_sequence* s0 = tdcr_sequence_load(path, NULL, err, sizeof err);
  tdcr_robot* r = s0 ? tdcr_robot_load(s0->robot_path, err, sizeof err) : NULL;
  tdcr_sequence* s = r ? tdcr_sequence_load(path, r, err, sizeof err) : NULL;
  CHECK(s != NULL && s->n_step == 2);
  if (s && s->n_step == 2) {
    CHECK(solve_all(r, s->step, 2, &run_a) == 0);
    tdcr_data* d = tdcr_data_create(r);
    tdcr_step st[2] = {s->step[0], s->step[1]};
    for (int k = 0; k < 2; k++) {
      st[k].input = TDCR_INPUT_DISPLACEMENT;
      memcpy(st[k].displacement, run_a.disp[k], sizeof st[k].displacement);
    }
    CHECK(tdcr_solve_step(r, d, &st[0]) == TDCR_OK);
    double q0[3 * (TDCR_MAX_DISKS + 1)];
    memcpy(q0, d->pos, 3 * (r->n_disk + 1) * sizeof(double));
    tdcr_status rc = tdcr_solve_step(r, d, &st[1]);
    printf("inextensible case 2, step 2: %s: %s\n", tdcr_status_str(rc), d->errmsg);
    CHECK(rc == TDCR_ENOCONV);
    CHECK(strstr(d->errmsg, "tendons.axial_stiffness") != NULL);
    CHECK(d->converged == 0);
    CHECK(memcmp(q0, d->pos, 3 * (r->n_disk + 1) * sizeof(double)) == 0);
    tdcr_data_destroy(d);
  }
  tdcr_sequence_destroy(s);
  tdcr_sequence_destroy(s0);
  tdcr_robot_destroy(r);
}

/* --------------------------------------------------------------- random */

static double urand(unsigned long long* st) {
  *st = *st * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*st >> 11) / 9007199254740992.0;
}

static void random_scene(void) {
  /* friction 0.15, 2 g disks, 5 g locks, 50 g pretension, gravity sideways
     and down, a tip load: a non-planar, twisting scene */
  tdcr_robot* r = fixture_robot_full(16, 2e-3, 5e-3, 0.15, 50.0, "[0, 4, 8, 12, 16]");
  CHECK(r != NULL);
  if (!r) return;
  static const int sets[][4] = {{0}, {0, 8}, {0, 8, 16}, {8, 16}, {0, 4, 12}, {4}};
  static const int sizes[] = {1, 2, 3, 2, 3, 1};
  unsigned long long st = 12345;
  tdcr_step steps[6];
  for (int k = 0; k < 6; k++) {
    steps[k] =
        fixture_step(sizes[k], sets[k], 3.0 * urand(&st), 3.0 * urand(&st), 3.0 * urand(&st));
    double g[3] = {0.8, -0.5, -9.6};
    memcpy(steps[k].gravity, g, sizeof g);
    steps[k].n_load = 1;
    steps[k].load[0].disk = 16;
    steps[k].load[0].force[0] = 0.02 * (urand(&st) - 0.5);
    steps[k].load[0].force[1] = 0.02 * (urand(&st) - 0.5);
    steps[k].load[0].moment[2] = 2e-4 * (urand(&st) - 0.5);
  }
  double ws, wt;
  /* With friction a step can have two consistent friction branches (the
     tendon inside its friction band): pinned, the replay is exact; left to
     the solve, it may take the other branch, so only complementarity is
     checked (docs/displacement.md, "Friction") */
  r->tendon_stiffness = 3000.0;
  round_trip("random (friction, g), EA 3000", r, steps, 6, 1, 1, &ws, &wt);
  round_trip("random, friction unpinned", r, steps, 6, 0, 0, &ws, &wt);
  r->tendon_stiffness = 300.0;
  round_trip("random (friction, g), EA 300", r, steps, 6, 1, 1, &ws, &wt);
  r->friction = 0.0;
  round_trip("random (g, loads), no friction", r, steps, 6, 1, 0, &ws, &wt);
  tdcr_robot_destroy(r);
}

/* ---------------------------------------------------------------- slack */

static void slack_tendon(void) {
  tdcr_robot* r = fixture_robot(16, 0.0, 0.1, "[0, 8, 16]");
  CHECK(r != NULL);
  if (!r) return;
  int l0[] = {0}, l08[] = {0, 8};
  /* A: tensions, tendon 2 at 0 in step 2; B: step 2 by displacements with
     tendon 2 paid out 5 mm further than its path needs */
  tdcr_step a[2] = {fixture_step(1, l0, 1.0, 0.6, 0.8), fixture_step(2, l08, 0.3, 0.0, 2.0)};
  CHECK(solve_all(r, a, 2, &run_a) == 0);
  tdcr_step b[2] = {a[0], a[1]};
  b[1].input = TDCR_INPUT_DISPLACEMENT;
  memset(b[1].tension, 0, sizeof b[1].tension);
  memcpy(b[1].displacement, run_a.disp[1], sizeof b[1].displacement);
  b[1].displacement[1] -= 5e-3;
  CHECK(solve_all(r, b, 2, &run_b) == 0);
  double s = shape_diff(r, &run_a, &run_b, 1);
  printf("slack tendon 2: tension %.17g N, taut %d, shape %.2e m, T1 %.2e rel, T3 %.2e rel\n",
         run_b.tension[1][1], run_b.n_active[1], s, fabs(run_b.tension[1][0] - 0.3) / 0.3,
         fabs(run_b.tension[1][2] - 2.0) / 2.0);
  CHECK(run_b.tension[1][1] == 0.0); /* exactly: it is not an unknown */
  CHECK(run_b.n_active[1] == 2);
  CHECK_NEAR(run_b.tension[1][0], 0.3, 1e-6 * 0.3);
  CHECK_NEAR(run_b.tension[1][2], 2.0, 1e-6 * 2.0);
  CHECK(s <= 1e-9);
  /* the slack tendon's reported displacement is its path change, 5 mm more
     than it was given (the slack), i.e. the tension-driven one */
  CHECK_NEAR(run_b.disp[1][1], run_a.disp[1][1], 1e-11);
  tdcr_robot_destroy(r);
}

/* -------------------------------------------------------------- elastic */

static void elastic_straight(void) {
  /* locked at 0 and 16 while straight: rigid locks keep it straight under
     any one tendon's pull, so the path does not change and the whole
     displacement is stretch: T = EA d / L0, L0 = the robot's length */
  tdcr_robot* r = fixture_robot(16, 0.0, 0.0, "[0, 16]");
  CHECK(r != NULL);
  if (!r) return;
  double ea = 2000.0, dd = 1e-4;
  r->tendon_stiffness = ea;
  int l[] = {0, 16};
  tdcr_step st[2] = {fixture_step(2, l, 0.0, 0.0, 0.0), fixture_step(2, l, 0.0, 0.0, 0.0)};
  st[1].input = TDCR_INPUT_DISPLACEMENT;
  st[1].displacement[0] = dd;
  CHECK(solve_all(r, st, 2, &run_a) == 0);
  double T = ea * dd / r->length;
  double tip = hypot(run_a.pos[1][3 * 16], run_a.pos[1][3 * 16 + 1]);
  printf("elastic, straight: T1 %.15g N (EA d / L = %.15g), T2 %g, T3 %g, tip off axis %.1e m\n",
         run_a.tension[1][0], T, run_a.tension[1][1], run_a.tension[1][2], tip);
  CHECK_NEAR(run_a.tension[1][0], T, 1e-9 * T);
  /* tendons 2 and 3 stay just taut at zero tension (their paths do not
     change): 0 within the tension tolerance tol / r_d = 2.4e-8 N */
  CHECK(fabs(run_a.tension[1][1]) < 1e-9 && fabs(run_a.tension[1][2]) < 1e-9);
  CHECK(tip < 1e-12);
  tdcr_robot_destroy(r);
}

static void elastic_bending(void) {
  /* unlocked, no friction: d = (L0 - L) + T L / EA; L0 - L from the
     inextensible robot solved at the same tensions */
  tdcr_robot* r = fixture_robot(16, 0.0, 0.0, "[0, 16]");
  tdcr_robot* ri = fixture_robot(16, 0.0, 0.0, "[0, 16]");
  CHECK(r && ri);
  if (!r || !ri) return;
  double ea = 300.0;
  r->tendon_stiffness = ea;
  int l[] = {0};
  tdcr_step st = fixture_step(1, l, 0.0, 0.0, 0.0);
  st.input = TDCR_INPUT_DISPLACEMENT;
  st.displacement[0] = 8e-3;
  st.displacement[1] = -4.5e-3;
  st.displacement[2] = -3.5e-3;
  CHECK(solve_all(r, &st, 1, &run_a) == 0);
  tdcr_step ti = fixture_step(1, l, run_a.tension[0][0], run_a.tension[0][1], run_a.tension[0][2]);
  CHECK(solve_all(ri, &ti, 1, &run_b) == 0);
  double worst = 0.0;
  for (int k = 0; k < 3; k++) {
    double s = run_b.disp[0][k], T = run_a.tension[0][k];
    double L = r->length - s;                       /* the path length, inextensible robot */
    double want = T > 0.0 ? st.displacement[k] : s; /* slack: the path change */
    worst = fmax(worst, fabs(s + T * L / ea - want));
    CHECK_NEAR(s + T * L / ea, want, 1e-11);
  }
  printf(
      "elastic, bending: T = (%.6g, %.6g, %.6g) N, taut %d, |d - (dL + TL/EA)| %.2e m, "
      "shape vs inextensible %.2e m\n",
      run_a.tension[0][0], run_a.tension[0][1], run_a.tension[0][2], run_a.n_active[0], worst,
      shape_diff(r, &run_a, &run_b, 0));
  CHECK(shape_diff(r, &run_a, &run_b, 0) <= 1e-9);
  CHECK(run_a.tension[0][0] > 0.1); /* the test bends the robot */
  tdcr_robot_destroy(r);
  tdcr_robot_destroy(ri);
}

/* ------------------------------------------------------------- Jacobian */

static void jacobian_fd(const char* tag, double friction, double ea) {
  tdcr_robot* r = fixture_robot_full(12, 2e-3, 4e-3, friction, 20.0, "[0, 6, 12]");
  CHECK(r != NULL);
  if (!r) return;
  r->tendon_stiffness = ea;
  tdcr_data* d = tdcr_data_create(r);
  int l0[] = {0}, l06[] = {0, 6};
  tdcr_step s1 = fixture_step(1, l0, 1.5, 0.2, 0.7), s2 = fixture_step(2, l06, 0.4, 1.8, 0.9);
  double g[3] = {0.5, 0.3, -9.7};
  memcpy(s1.gravity, g, sizeof g);
  memcpy(s2.gravity, g, sizeof g);
  s2.n_load = 1;
  s2.load[0].disk = 12;
  s2.load[0].force[1] = 0.01;
  CHECK(tdcr_solve_step(r, d, &s1) == TDCR_OK);
  CHECK(tdcr_solve_step(r, d, &s2) == TDCR_OK);
  /* the displacement system at this state, tendons 1 and 3 taut */
  model_work* wk = d->work;
  model_update_portion_map(r, d);
  model_sync_friction(r, d);
  model_refresh_quadrature(d);
  wk->disp_mode = 1;
  wk->n_active = 2;
  wk->active[0] = 0;
  wk->active[1] = 2;
  for (int k = 0; k < 3; k++) wk->disp_target[k] = d->displacement[k] + 1e-4;
  int N = tdcr_n_unknown(r, d), n3 = 3 * r->n_disk, b = n3 + 3 * d->n_portion;
  CHECK(N == b + 2);
  double* x = calloc(N, sizeof(double));
  double* J = calloc((size_t)N * N, sizeof(double));
  double* fp = calloc(N, sizeof(double));
  double* fm = calloc(N, sizeof(double));
  memcpy(x, d->q, n3 * sizeof(double));
  for (int p = 0; p < d->n_portion; p++)
    memcpy(x + n3 + 3 * p, d->portion[p].moment, 3 * sizeof(double));
  x[b] = d->tension[0] + 0.1;
  x[b + 1] = d->tension[2] + 0.2;
  CHECK(model_jacobian_analytic(r, d, x, J) == GSL_SUCCESS);
  double scale = 0.0, worst = 0.0, worst_new = 0.0;
  for (int i = 0; i < N * N; i++) scale = fmax(scale, fabs(J[i]));
  int fails = 0;
  for (int c = 0; c < N; c++) {
    double h = 1e-5, xc = x[c];
    x[c] = xc + h;
    CHECK(model_residual(r, d, x, fp) == GSL_SUCCESS);
    x[c] = xc - h;
    CHECK(model_residual(r, d, x, fm) == GSL_SUCCESS);
    x[c] = xc;
    for (int i = 0; i < N; i++) {
      double fd = (fp[i] - fm[i]) / (2 * h), an = J[i * N + c];
      double err = fabs(fd - an), tol = 1e-8 * scale + 1e-6 * fabs(fd);
      worst = fmax(worst, err);
      if (i >= b || c >= b) worst_new = fmax(worst_new, err);
      if (err > tol && fails++ < 5)
        fprintf(stderr, "%s: J[%d][%d] analytic %.12g fd %.12g\n", tag, i, c, an, fd);
    }
  }
  CHECK(fails == 0);
  /* the new blocks are there: a tension column and a length row */
  double tc = 0.0, lr = 0.0;
  for (int i = 0; i < b; i++) tc = fmax(tc, fabs(J[i * N + b]));
  for (int c = 0; c < n3; c++) lr = fmax(lr, fabs(J[b * N + c]));
  CHECK(tc > 1e-4 && lr > 1e-4);
  printf("%-28s N=%3d max |J_an - J_fd| = %.2e (new blocks %.2e; largest entry %.2e)\n", tag, N,
         worst, worst_new, scale);
  wk->disp_mode = 0;
  free(x);
  free(J);
  free(fp);
  free(fm);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* ---------------------------------------------------------------- parsing */

static const char* ROBOT_YAML =
    "robot:\n"
    "  length: 0.240\n"
    "  disks: 16\n"
    "  youngs_modulus: 60.0e9\n"
    "  poisson_ratio: 0.33\n"
    "  central_backbone: {radius: 0.5e-3}\n"
    "  passive_backbones: {radius: 0.25e-3, pitch_radius: 4.25e-3}\n"
    "  tendons: {pitch_radius: 4.25e-3, axial_stiffness: 800}\n"
    "  locks: {disks: [0, 8, 16]}\n";

static void parsing(void) {
  char err[1024];
  tdcr_robot* r = tdcr_robot_load_string(ROBOT_YAML, "robot.yaml", err, sizeof err);
  CHECK(r != NULL);
  if (!r) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  CHECK_NEAR(r->tendon_stiffness, 800.0, 0.0);
  tdcr_sequence* s = tdcr_sequence_load_string(
      "robot: r.yaml\n"
      "steps:\n"
      "  - lock: [0]\n"
      "    displacement: [0.002, -0.001, -0.001]\n"
      "  - lock: [0, 8]\n"
      "    displacement_mm: [3, -1.5, -1.5]\n"
      "    friction_direction: [1, 0, -1]\n",
      "ok.yaml", r, err, sizeof err);
  CHECK(s != NULL);
  if (s) {
    CHECK(s->step[0].input == TDCR_INPUT_DISPLACEMENT);
    CHECK_NEAR(s->step[0].displacement[1], -0.001, 0.0);
    CHECK_NEAR(s->step[1].displacement[0], 3e-3, 1e-18);
    CHECK(s->step[1].friction_dir[0] == 1 && s->step[1].friction_dir[1] == 0 &&
          s->step[1].friction_dir[2] == -1);
  }
  tdcr_sequence_destroy(s);
  struct {
    const char* yaml;
    const char* want;
  } bad[] = {
      /* a value in mm under the metre key: located, with the unit hint */
      {"robot: r.yaml\nsteps:\n  - lock: [0]\n    displacement: [0.002, 5, 0]\n",
       "bad.yaml:4:27: steps[0].displacement[1]: 5 m is outside the plausible range"},
      {"robot: r.yaml\nsteps:\n  - lock: [0]\n    displacement: [0.002, 0]\n", "bad.yaml:4:19:"},
      {"robot: r.yaml\nsteps:\n  - lock: [0]\n    tension: [1, 0, 0]\n    displacement: [0, 0, "
       "0]\n",
       "bad.yaml:4:14: steps[0].tension: a step gives tensions or displacements, not both"},
      {"robot: r.yaml\nsteps:\n  - lock: [0]\n    displacement_mm: [300, 0, 0]\n",
       "bad.yaml:4:23: steps[0].displacement_mm[0]: a displacement of 0.3 m is longer"},
      {"robot: r.yaml\nsteps:\n  - lock: [0]\n    displacement: [0.001, 0, 0]\n  - lock: [0]\n"
       "    tension: [1, 0, 0]\n    path: [{tension: [0, 0, 0]}, {tension: [1, 0, 0]}]\n",
       "bad.yaml:7:11: steps[1]: a tension path runs between tension-driven steps"},
      {"robot: r.yaml\nsteps:\n  - lock: [0]\n    tension: [1, 0, 0]\n    friction_direction: [1, "
       "1, "
       "1]\n",
       "bad.yaml:5:25: steps[0].friction_direction: a friction direction is given with "
       "displacements"},
      {"robot: r.yaml\nsteps:\n  - lock: [0]\n    displacement: [0, 0, 0]\n    friction_direction: "
       "[1, 2, 1]\n",
       "bad.yaml:5:29:"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    err[0] = '\0';
    tdcr_sequence* q = tdcr_sequence_load_string(bad[i].yaml, "bad.yaml", r, err, sizeof err);
    CHECK(q == NULL);
    int found = strstr(err, bad[i].want) != NULL;
    if (!found) fprintf(stderr, "case %zu: got \"%s\", want \"%s\"\n", i, err, bad[i].want);
    CHECK(found);
    tdcr_sequence_destroy(q);
  }
  /* the robot key's own range */
  char yaml[1024];
  snprintf(yaml, sizeof yaml, "%s", ROBOT_YAML);
  char* at = strstr(yaml, "axial_stiffness: 800");
  memcpy(at, "axial_stiffness: -10", 20);
  tdcr_robot* rb = tdcr_robot_load_string(yaml, "robot.yaml", err, sizeof err);
  CHECK(rb == NULL);
  CHECK(strstr(err, "robot.yaml:8:") != NULL && strstr(err, "axial_stiffness") != NULL);
  if (rb == NULL) printf("bad axial_stiffness: %s\n", err);
  tdcr_robot_destroy(rb);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  const char* root = getenv("TDCR_SOURCE_DIR");
  if (!root) root = ".";
  parsing();
  jacobian_fd("jacobian, frictionless", 0.0, 0.0);
  jacobian_fd("jacobian, friction + EA", 0.2, 400.0);
  /* EA 5000 N: e.g. a 0.3 mm braided line; the paper gives no tendon data */
  static const char* const cases[] = {"case1.yaml", "case2.yaml", "case3.yaml",
                                      "case1-tipload.yaml", "case2-tipload.yaml"};
  for (int i = 0; i < 5; i++) round_trip_file(root, cases[i], 5000.0);
  round_trip_file(root, cases[0], 0.0); /* inextensible: complementarity only */
  inextensible_cycle(root);
  random_scene();
  slack_tendon();
  elastic_straight();
  elastic_bending();
  return check_report("test_displacement");
}
