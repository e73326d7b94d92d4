/* bench_model.c: speed against error of the static model's solve options
 * (issue 4, part 3). Built with -DTDCR_BUILD_BENCH=ON (preset bench), never
 * run by ctest.
 *
 * Usage: bench_model [OUT.csv [SOURCE_DIR]] | bench_model --breakdown
 *   OUT.csv     table as CSV (default bench_model.csv in the working
 *               directory), written to OUT.csv.XXXXXX and renamed over it
 *   SOURCE_DIR  where configs/ is (default $TDCR_SOURCE_DIR, else the
 *               directory this file was compiled from)
 *
 * Rows: one option changed from the defaults (tdcr_solve_opts_default:
 * model auto, quadrature with 8 nodes, tolerance 1e-10 N*m, analytic
 * Jacobian): model full; chord sums w = 2..32 and quadrature with 4 or 20
 * nodes; tol_residual 1e-4..1e-12 N*m; finite-difference Jacobian.
 * Scenes: the paper's cases 1-3 (configs/sequences/case{1,2,3}.yaml, robots
 * paper-a/paper-b: gravity, friction 0.1, 50 g pretension) and 50 seeded
 * random sequences (16 disks, gravity and friction always on, see
 * random_sequence).
 *
 * Timings, each the median over repetitions (at least 5 and ~0.2 s per cell
 * and mode) with CLOCK_THREAD_CPUTIME_ID (see now()) around tdcr_solve_step
 * only:
 *   seq    a whole sequence from the straight robot (tdcr_data_reset);
 *          solve = seq / number of steps
 *   cold   the first step of a sequence from the straight robot
 *   warm   step k of a sequence started from the equilibrium of the same
 *          step (same locks) at 95 % of its applied tensions (pretension
 *          unchanged), i.e. a tracking step of 5 % more tension; a scene's
 *          figure is the median over its steps of each step's median (a
 *          pooled median of a two-step scene would sit between its steps
 *          and jump with their repetition counts)
 * Errors, in m and % of the length: every equilibrium computed in a cell
 * (each sequence step, each cold and warm solve) against the same solve
 * with the tightest options (tol 1e-12 N*m, quadrature with 20 nodes, full
 * model, analytic Jacobian); "tip" is the tip disk's centre, "disk" the
 * worst disk centre; the worst over the cell. A warm solve is compared with
 * the reference's warm solve, because its friction directions (all loading)
 * can differ from the sequence's.
 * iter: mean solver iterations (d->iterations, all attempts) of those
 * solves; model: every d->model_used reported by a converged solve.
 * Then the time per solve for n = 8..128 disks over the same 240 mm
 * (case 1 on a paper-a robot with mass per length kept) and the growth
 * factor per doubling of n.
 * Then where a warm step's time goes (default options, per scene): its
 * median time and its mean counts of residual evaluations, fresh
 * Jacobians, LU factorisations and Newton iterations (back-substitutions),
 * times the unit cost of each measured at the step's equilibrium; the rest
 * is bookkeeping (lock and scene set-up, line-search copies, Broyden
 * updates, the final frames and lengths). The snapshot restore that starts
 * a warm step (it copies the factorisation) is timed apart.
 * Last, model form: the PCC model against the Cosserat model on every
 * sequence of each scene (bench_form.h, as bench_model_form): tip (median,
 * max) and worst-disk differences in mm and % of length, both models' ms
 * per step; the CSV's option rows carry them as form_* columns, pcc_ms_step
 * and cosserat_ms_step (empty on the disk-count rows).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "bench_form.h"
#include "model/robot_fixture.h"
#include "tdcr_math.h"
#include "model_internal.h" /* unit costs of the breakdown: residual, Jacobian, LU */
#include "tdcr_model.h"

#define N_RANDOM 50
#define MAX_STEPS 3
#define CELL_SECONDS 0.2
#define MIN_REPS 5

/* ------------------------------------------------------------ helpers */

/* CPU time of this thread: a solve is single-threaded, so on an idle
 * machine this is its wall time, and on a loaded one it leaves out the time
 * other processes hold the core (cache effects remain) */
static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* median of v (sorted in place); NAN when empty */
static double median(double* v, int n) {
  if (n <= 0) return (double)NAN;
  qsort(v, n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* a growable pool of timings, s */
typedef struct pool {
  double* v;
  int n, cap;
} pool;

static void pool_add(pool* p, double x) {
  if (p->n == p->cap) {
    int cap = p->cap ? 2 * p->cap : 256;
    double* v = realloc(p->v, cap * sizeof *v);
    if (!v) return;
    p->v = v;
    p->cap = cap;
  }
  p->v[p->n++] = x;
}

/* ------------------------------------------------------------ scenes */

/* A scene: one or more sequences, each with its own robot. */
typedef struct scene {
  char name[32];
  int n_seq;
  tdcr_robot* robot[N_RANDOM];
  int n_step[N_RANDOM];
  tdcr_step step[N_RANDOM][MAX_STEPS];
} scene;

/* the prototypes' geometry with 50 g pretension and 2 g mechanisms */
static tdcr_robot* paper_robot(int disks, double friction, double disk_mass, const char* locks) {
  return fixture_robot_full(disks, disk_mass, 2.0e-3, friction, 50.0, locks);
}

static int load_case(scene* sc, const char* src, const char* name) {
  char path[2048], err[1024];
  snprintf(path, sizeof path, "%s/configs/sequences/%s.yaml", src, name);
  tdcr_sequence* q = tdcr_sequence_load(path, NULL, err, sizeof err);
  tdcr_robot* r = q ? tdcr_robot_load(q->robot_path, err, sizeof err) : NULL;
  if (!r || tdcr_sequence_check(q, r, err, sizeof err) || q->n_step > MAX_STEPS) {
    fprintf(stderr, "%s: %s\n", path, q && q->n_step > MAX_STEPS ? "too many steps" : err);
    tdcr_robot_destroy(r);
    tdcr_sequence_destroy(q);
    return 0;
  }
  memset(sc, 0, sizeof *sc);
  snprintf(sc->name, sizeof sc->name, "%s", name);
  sc->n_seq = 1;
  sc->robot[0] = r;
  sc->n_step[0] = q->n_step;
  memcpy(sc->step[0], q->step, q->n_step * sizeof(tdcr_step));
  tdcr_sequence_destroy(q);
  return 1;
}

/* splitmix64 */
static uint64_t rng_next(uint64_t* s) {
  uint64_t z = (*s += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

static double rng_unif(uint64_t* s) {
  return (double)(rng_next(s) >> 11) * (1.0 / 9007199254740992.0);
}

/* Random sequence i: paper geometry, 16 disks, friction 0.05..0.3, disk
 * mass 0.5..3 g, mechanisms on disk 0 and on each other disk with
 * probability 0.3; 1..3 steps, the first locking one mechanism, later ones
 * adding up to two; tensions 0..8 N (each slack with probability 0.25);
 * gravity -z; a tip force up to 0.1 N with probability 0.5. */
static tdcr_robot* random_sequence(uint64_t seed, int* n_step, tdcr_step* step) {
  uint64_t s = seed;
  double fric = 0.05 + 0.25 * rng_unif(&s), mass = 0.5e-3 + 2.5e-3 * rng_unif(&s);
  int site[17] = {0}, n_site = 1, len = 0;
  for (int disk = 1; disk <= 16; disk++)
    if (rng_unif(&s) < 0.3) site[n_site++] = disk;
  char locks[128];
  len = snprintf(locks, sizeof locks, "[");
  for (int i = 0; i < n_site; i++)
    len += snprintf(locks + len, sizeof locks - len, "%s%d", i ? ", " : "", site[i]);
  snprintf(locks + len, sizeof locks - len, "]");
  int on[17] = {0};
  on[site[(int)(rng_unif(&s) * n_site)]] = 1;
  *n_step = 1 + (int)(rng_unif(&s) * MAX_STEPS);
  for (int k = 0; k < *n_step; k++) {
    tdcr_step* st = step + k;
    memset(st, 0, sizeof *st);
    for (int add = k ? (int)(rng_unif(&s) * 3) : 0; add > 0; add--)
      on[site[(int)(rng_unif(&s) * n_site)]] = 1;
    for (int disk = 0; disk <= 16; disk++)
      if (on[disk]) st->lock[st->n_lock++] = disk;
    for (int t = 0; t < 3; t++) st->tension[t] = rng_unif(&s) < 0.25 ? 0.0 : 8.0 * rng_unif(&s);
    st->gravity[2] = -9.81;
    if (rng_unif(&s) < 0.5) {
      double z = 2 * rng_unif(&s) - 1, a = 6.283185307179586 * rng_unif(&s), f = 0.1 * rng_unif(&s);
      st->n_load = 1;
      st->load[0].disk = 16;
      st->load[0].force[0] = f * sqrt(1 - z * z) * cos(a);
      st->load[0].force[1] = f * sqrt(1 - z * z) * sin(a);
      st->load[0].force[2] = f * z;
    }
  }
  return paper_robot(16, fric, mass, locks);
}

static void scene_release(scene* sc) {
  for (int i = 0; i < sc->n_seq; i++) tdcr_robot_destroy(sc->robot[i]);
  sc->n_seq = 0;
}

/* ------------------------------------------------------------ options */

typedef struct option {
  char name[32];
  tdcr_solve_opts o;
} option;

static int make_options(option* opt) {
  int n = 0;
  tdcr_solve_opts def;
  tdcr_solve_opts_default(&def);
  opt[n] = (option){"default (auto)", def};
  n++;
  opt[n] = (option){"model full", def};
  opt[n++].o.model = TDCR_MODEL_FULL;
  static const int w[] = {2, 4, 8, 16, 32};
  for (int i = 0; i < 5; i++) {
    opt[n].o = def;
    opt[n].o.length_method = TDCR_LENGTH_CHORD;
    opt[n].o.chord_points = w[i];
    snprintf(opt[n++].name, sizeof opt[0].name, "chord w=%d", w[i]);
  }
  static const int g[] = {4, 20};
  for (int i = 0; i < 2; i++) {
    opt[n].o = def;
    opt[n].o.quad_points = g[i];
    snprintf(opt[n++].name, sizeof opt[0].name, "quadrature %d", g[i]);
  }
  static const double tol[] = {1e-4, 1e-6, 1e-8, 1e-12};
  for (int i = 0; i < 4; i++) {
    opt[n].o = def;
    opt[n].o.tol_residual = tol[i];
    snprintf(opt[n++].name, sizeof opt[0].name, "tol %.0e", tol[i]);
  }
  opt[n] = (option){"jacobian FD", def};
  opt[n++].o.jacobian = TDCR_JAC_FD;
  return n;
}

static void reference_options(tdcr_solve_opts* o) {
  tdcr_solve_opts_default(o);
  o->tol_residual = 1e-12;
  o->length_method = TDCR_LENGTH_QUADRATURE;
  o->quad_points = 20;
  o->model = TDCR_MODEL_FULL;
  o->jacobian = TDCR_JAC_ANALYTIC;
}

/* ------------------------------------------------------------ running */

#define SCENE_DISKS 16
#define NP (3 * (SCENE_DISKS + 1))

/* Equilibria of one option on one scene (from the recording pass). */
typedef struct shapes {
  int seq_ok[N_RANDOM][MAX_STEPS], warm_ok[N_RANDOM][MAX_STEPS];
  double seq[N_RANDOM][MAX_STEPS][NP], warm[N_RANDOM][MAX_STEPS][NP];
} shapes;

typedef struct cell {
  double seq_us, solve_us, cold_us, warm_us; /* medians, us */
  double tip_err, disk_err;                  /* worst, m */
  int n_solve, n_conv;
  long n_iter, n_eval; /* solver iterations and residual evaluations, all solves */
  int n_counted;       /* solves in n_iter and n_eval */
  unsigned models;     /* bit per tdcr_model_kind used by a converged solve */
} cell;

static int solve(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s, cell* c) {
  int ok = tdcr_solve_step(r, d, s) == TDCR_OK;
  if (ok) c->models |= 1u << d->model_used;
  c->n_iter += d->iterations;
  c->n_eval += d->n_eval;
  c->n_counted++;
  return ok;
}

/* Warm start of step k: the sequence up to k-1, then step k at 95 % of its
 * applied tensions. Returns 1 if all converged. */
static int warm_start(const tdcr_robot* r, tdcr_data* d, const tdcr_step* steps, int k, cell* c) {
  tdcr_data_reset(r, d);
  for (int i = 0; i < k; i++)
    if (!solve(r, d, steps + i, c)) return 0;
  tdcr_step s = steps[k];
  for (int t = 0; t < r->n_tendon; t++) s.tension[t] *= 0.95;
  return solve(r, d, &s, c);
}

/* Recording pass: every equilibrium of the option into sh. */
static void record(const scene* sc, const tdcr_solve_opts* o, shapes* sh, cell* c) {
  for (int i = 0; i < sc->n_seq; i++) {
    const tdcr_robot* r = sc->robot[i];
    tdcr_data* d = tdcr_data_create(r);
    d->opts = *o;
    for (int k = 0; k < sc->n_step[i]; k++) {
      sh->seq_ok[i][k] = solve(r, d, sc->step[i] + k, c);
      memcpy(sh->seq[i][k], d->pos, NP * sizeof(double));
    }
    for (int k = 0; k < sc->n_step[i]; k++) {
      sh->warm_ok[i][k] = 0;
      cell prep = {0};
      if (warm_start(r, d, sc->step[i], k, &prep)) {
        sh->warm_ok[i][k] = solve(r, d, sc->step[i] + k, c);
        memcpy(sh->warm[i][k], d->pos, NP * sizeof(double));
      }
    }
    tdcr_data_destroy(d);
  }
}

static void compare(const double* a, const double* b, cell* c) {
  for (int j = 0; j <= SCENE_DISKS; j++) {
    double e = sqrt(pow(a[3 * j] - b[3 * j], 2) + pow(a[3 * j + 1] - b[3 * j + 1], 2) +
                    pow(a[3 * j + 2] - b[3 * j + 2], 2));
    c->disk_err = fmax(c->disk_err, e);
    if (j == SCENE_DISKS) c->tip_err = fmax(c->tip_err, e);
  }
}

/* Errors and convergence counts of sh against the reference (cold solves
 * are the sequences' first steps: counted there). */
static void score(const scene* sc, const shapes* sh, const shapes* ref, cell* c) {
  for (int i = 0; i < sc->n_seq; i++)
    for (int k = 0; k < sc->n_step[i]; k++) {
      c->n_solve += 2;
      c->n_conv += sh->seq_ok[i][k] + sh->warm_ok[i][k];
      if (sh->seq_ok[i][k] && ref->seq_ok[i][k]) compare(sh->seq[i][k], ref->seq[i][k], c);
      if (sh->warm_ok[i][k] && ref->warm_ok[i][k]) compare(sh->warm[i][k], ref->warm[i][k], c);
    }
}

/* Timed passes of one option on one scene (see the file comment). */
static void time_cell(const scene* sc, const tdcr_solve_opts* o, cell* c) {
  tdcr_data* d[N_RANDOM];
  tdcr_state* ws[N_RANDOM][MAX_STEPS];
  int wok[N_RANDOM][MAX_STEPS];
  cell scratch = {0};
  for (int i = 0; i < sc->n_seq; i++) {
    d[i] = tdcr_data_create(sc->robot[i]);
    d[i]->opts = *o;
    for (int k = 0; k < sc->n_step[i]; k++) {
      ws[i][k] = tdcr_state_create(sc->robot[i]);
      wok[i][k] = warm_start(sc->robot[i], d[i], sc->step[i], k, &scratch);
      tdcr_state_save(d[i], ws[i][k]);
    }
  }
  pool seq = {0}, per = {0}, cold = {0}, warm = {0};
  static pool wstep[N_RANDOM][MAX_STEPS]; /* each warm step's own times */
  memset(wstep, 0, sizeof wstep);
  for (int mode = 0; mode < 3; mode++) {
    double start = now();
    for (int rep = 0; rep < MIN_REPS || now() - start < CELL_SECONDS; rep++)
      for (int i = 0; i < sc->n_seq; i++) {
        const tdcr_robot* r = sc->robot[i];
        if (mode < 2) {
          tdcr_data_reset(r, d[i]);
          int n = mode == 0 ? sc->n_step[i] : 1;
          double t0 = now();
          for (int k = 0; k < n; k++) tdcr_solve_step(r, d[i], sc->step[i] + k);
          double t = now() - t0;
          if (mode == 0) pool_add(&seq, t), pool_add(&per, t / n);
          if (mode == 1) pool_add(&cold, t);
          continue;
        }
        for (int k = 0; k < sc->n_step[i]; k++) {
          if (!wok[i][k]) continue;
          tdcr_state_restore(r, d[i], ws[i][k]);
          double t0 = now();
          tdcr_solve_step(r, d[i], sc->step[i] + k);
          pool_add(&wstep[i][k], now() - t0);
        }
      }
  }
  for (int i = 0; i < sc->n_seq; i++)
    for (int k = 0; k < sc->n_step[i]; k++) {
      if (wstep[i][k].n) pool_add(&warm, median(wstep[i][k].v, wstep[i][k].n));
      free(wstep[i][k].v);
    }
  c->seq_us = 1e6 * median(seq.v, seq.n);
  c->solve_us = 1e6 * median(per.v, per.n);
  c->cold_us = 1e6 * median(cold.v, cold.n);
  c->warm_us = 1e6 * median(warm.v, warm.n);
  free(seq.v);
  free(per.v);
  free(cold.v);
  free(warm.v);
  for (int i = 0; i < sc->n_seq; i++) {
    for (int k = 0; k < sc->n_step[i]; k++) tdcr_state_destroy(ws[i][k]);
    tdcr_data_destroy(d[i]);
  }
}

/* ------------------------------------------------------------ breakdown */

typedef struct breakdown {
  double warm_us, restore_us, evals, jacs, lus, iters; /* medians (us), means per step */
  double res_us, jac_us, lu_us, sol_us;                /* unit costs, us */
} breakdown;

/* median time of expr over ~20 ms, us, in batches of 16 calls (the
 * thread CPU clock is a system call: timing single calls would add its
 * cost to each) */
#define UNIT_TIME(out, expr)                              \
  do {                                                    \
    pool p_ = {0};                                        \
    double s_ = now();                                    \
    for (int i_ = 0; i_ < 8 || now() - s_ < 0.02; i_++) { \
      double t_ = now();                                  \
      for (int k_ = 0; k_ < 16; k_++) expr;               \
      pool_add(&p_, (now() - t_) / 16);                   \
    }                                                     \
    (out) = 1e6 * median(p_.v, p_.n);                     \
    free(p_.v);                                           \
  } while (0)

/* unit costs at d's equilibrium, added to b (averaged by the caller) */
static void unit_costs(const tdcr_robot* r, tdcr_data* d, breakdown* b) {
  model_work* wk = d->work;
  int N = tdcr_n_unknown(r, d), n3 = 3 * r->n_disk;
  int M = d->model_used == TDCR_MODEL_PLANAR ? r->n_disk + d->n_portion : N;
  double* x = malloc(N * sizeof *x);
  double* f = malloc(N * sizeof *f);
  double* J = malloc((size_t)N * N * sizeof *J);
  double* A = malloc((size_t)N * N * sizeof *A);
  int* piv = malloc(N * sizeof *piv);
  memcpy(x, d->q, n3 * sizeof *x);
  for (int p = 0; p < d->n_portion; p++) memcpy(x + n3 + 3 * p, d->portion[p].moment, 24);
  if (tdcr_residual(r, d, x, f) != TDCR_OK) fprintf(stderr, "breakdown: residual failed\n");
  double res, both, lu, sol;
  UNIT_TIME(res, model_residual(r, d, x, f));
  UNIT_TIME(both, (model_residual(r, d, x, f), model_jacobian_fresh(r, d, x, J)));
  /* the LU of the system Newton factorises: the full N or the planar M */
  for (int i = 0; i < M; i++) memcpy(A + i * M, J + i * N, M * sizeof *A);
  memcpy(J, A, (size_t)M * M * sizeof *J);
  UNIT_TIME(lu, (memcpy(A, J, (size_t)M * M * sizeof *A), tdcr_lu_factor(A, M, piv)));
  UNIT_TIME(sol, tdcr_lu_solve(A, M, piv, f));
  b->res_us += res;
  b->jac_us += both - res;
  b->lu_us += lu;
  b->sol_us += sol;
  (void)wk;
  free(x);
  free(f);
  free(J);
  free(A);
  free(piv);
}

static void warm_breakdown(const scene* sc, breakdown* b) {
  memset(b, 0, sizeof *b);
  pool warm = {0}, rest = {0};
  int n = 0;
  for (int i = 0; i < sc->n_seq; i++) {
    const tdcr_robot* r = sc->robot[i];
    tdcr_data* d = tdcr_data_create(r);
    tdcr_state* st = tdcr_state_create(r);
    cell scratch = {0};
    for (int k = 0; k < sc->n_step[i]; k++) {
      if (!warm_start(r, d, sc->step[i], k, &scratch)) continue;
      tdcr_state_save(d, st);
      pool one = {0};
      for (int rep = 0; rep < 20; rep++) {
        double t0 = now();
        tdcr_state_restore(r, d, st);
        double t1 = now();
        tdcr_solve_step(r, d, sc->step[i] + k);
        pool_add(&one, now() - t1);
        pool_add(&rest, t1 - t0);
      }
      pool_add(&warm, median(one.v, one.n));
      free(one.v);
      b->evals += d->n_eval;
      b->jacs += d->n_jacobian;
      b->lus += d->n_factor;
      b->iters += d->iterations;
      if (!getenv("BENCH_NO_UNITS")) unit_costs(r, d, b);
      n++;
    }
    tdcr_state_destroy(st);
    tdcr_data_destroy(d);
  }
  b->warm_us = 1e6 * median(warm.v, warm.n);
  b->restore_us = 1e6 * median(rest.v, rest.n);
  double* v[] = {&b->evals,  &b->jacs,   &b->lus,   &b->iters,
                 &b->res_us, &b->jac_us, &b->lu_us, &b->sol_us};
  for (int j = 0; j < 8; j++) *v[j] /= n > 0 ? n : 1;
  free(warm.v);
  free(rest.v);
}

static void print_breakdown(const scene* scenes, int n_scene) {
  printf(
      "\nwhere a warm step goes (default options; counts are means per step, unit costs in us):\n");
  printf("%-9s %8s %6s %5s %5s %5s %8s %8s %8s %8s | %6s %6s %6s %6s %6s %8s\n", "scene", "warm_us",
         "evals", "jac", "lu", "iter", "res_us", "jac_us", "lu_us", "bsub_us", "=res", "=jac",
         "=lu", "=bsub", "=rest", "restore");
  for (int s = 0; s < n_scene; s++) {
    breakdown b;
    warm_breakdown(scenes + s, &b);
    double er = b.evals * b.res_us, ej = b.jacs * b.jac_us, el = b.lus * b.lu_us;
    double eb = b.iters * b.sol_us, rest = b.warm_us - er - ej - el - eb;
    printf(
        "%-9s %8.1f %6.2f %5.2f %5.2f %5.2f %8.2f %8.2f %8.2f %8.2f | %6.1f %6.1f %6.1f %6.1f "
        "%6.1f %8.1f\n",
        scenes[s].name, b.warm_us, b.evals, b.jacs, b.lus, b.iters, b.res_us, b.jac_us, b.lu_us,
        b.sol_us, er, ej, el, eb, rest, b.restore_us);
  }
}

/* ------------------------------------------------------------ model form */

/* PCC (default options) against the Cosserat model (its defaults) on every
 * sequence of a scene, by bench_form.h's form_run_scene: the disk-centre
 * differences after each step (over the steps where both converged) and
 * each model's time per step (median over the scene's sequences of each
 * sequence's median). */
typedef struct form_stat {
  int n_step, n_conv;               /* steps; steps both models converged */
  double tip_mm_med, tip_mm_max;    /* tip difference, mm */
  double disk_mm_max;               /* worst disk, mm */
  double tip_pct_max, disk_pct_max; /* the same, % of length */
  double pcc_ms, cos_ms;            /* ms per step */
} form_stat;

static void form_scene(const scene* sc, form_stat* fs) {
  form_row rows[MAX_STEPS];
  double tips[N_RANDOM * MAX_STEPS], tp[N_RANDOM], tc[N_RANDOM];
  int n_tip = 0;
  memset(fs, 0, sizeof *fs);
  for (int i = 0; i < sc->n_seq; i++) {
    int n = form_run_scene(sc->name, sc->robot[i], sc->step[i], sc->n_step[i], rows);
    for (int k = 0; k < n; k++) {
      fs->n_step++;
      if (!rows[k].ok_p || !rows[k].ok_c) continue;
      fs->n_conv++;
      tips[n_tip++] = rows[k].tip_mm;
      fs->tip_mm_max = fmax(fs->tip_mm_max, rows[k].tip_mm);
      fs->tip_pct_max = fmax(fs->tip_pct_max, rows[k].tip_pct);
      fs->disk_mm_max = fmax(fs->disk_mm_max, rows[k].worst_mm);
      fs->disk_pct_max = fmax(fs->disk_pct_max, rows[k].worst_pct);
    }
    tp[i] = 1e3 * rows[0].t_pcc;
    tc[i] = 1e3 * rows[0].t_cos;
  }
  fs->tip_mm_med = n_tip ? bench_quantile(tips, n_tip, 0.5) : (double)NAN;
  fs->pcc_ms = bench_quantile(tp, sc->n_seq, 0.5);
  fs->cos_ms = bench_quantile(tc, sc->n_seq, 0.5);
}

static void print_form(const scene* scenes, const form_stat* fs, int n_scene) {
  printf(
      "\nPCC against the Cosserat model (default options of each; tip and worst disk over the "
      "steps both converged):\n");
  printf("%-9s %9s %10s %10s %9s %11s %10s %8s %11s %7s\n", "scene", "conv", "tip_med_mm",
         "tip_max_mm", "tip_max_%L", "disk_max_mm", "disk_max_%L", "pcc_ms", "cosserat_ms",
         "ratio");
  for (int s = 0; s < n_scene; s++) {
    const form_stat* f = fs + s;
    char conv[16];
    snprintf(conv, sizeof conv, "%d/%d", f->n_conv, f->n_step);
    printf("%-9s %9s %10.3f %10.3f %9.3f %11.3f %10.3f %8.3f %11.3f %7.1f\n", scenes[s].name, conv,
           f->tip_mm_med, f->tip_mm_max, f->tip_pct_max, f->disk_mm_max, f->disk_pct_max, f->pcc_ms,
           f->cos_ms, f->cos_ms / f->pcc_ms);
  }
}

/* ------------------------------------------------------------ output */

typedef struct row {
  char section[8], option[32], scene[32];
  int n_disk;
  cell c;
  const form_stat* form;           /* the scene's model-form columns (option rows), or NULL */
  double growth_cold, growth_warm; /* t(n) / t(n/2), NAN if none */
} row;

static void models_str(unsigned m, char* out, size_t sz) {
  out[0] = '\0';
  for (int k = TDCR_MODEL_AUTO; k <= TDCR_MODEL_PLANAR; k++)
    if (m & (1u << k)) {
      size_t len = strlen(out);
      snprintf(out + len, sz - len, "%s%s", len ? "+" : "", tdcr_model_kind_str(k));
    }
  if (!out[0]) snprintf(out, sz, "-");
}

static void print_header(void) {
  printf("%-15s %-8s %-11s %6s %5s %9s %9s %9s %9s %10s %9s %10s %9s\n", "option", "scene", "model",
         "conv%", "iter", "seq_us", "solve_us", "cold_us", "warm_us", "tip_err_m", "tip_%L",
         "disk_err_m", "disk_%L");
}

static void print_row(const row* w, double length) {
  char m[64];
  models_str(w->c.models, m, sizeof m);
  double conv = w->c.n_solve ? 100.0 * w->c.n_conv / w->c.n_solve : (double)NAN;
  double it = w->c.n_counted ? (double)w->c.n_iter / w->c.n_counted : (double)NAN;
  printf("%-15s %-8s %-11s %6.1f %5.1f %9.1f %9.1f %9.1f %9.1f %10.2e %9.2e %10.2e %9.2e\n",
         w->option, w->scene, m, conv, it, w->c.seq_us, w->c.solve_us, w->c.cold_us, w->c.warm_us,
         w->c.tip_err, 100 * w->c.tip_err / length, w->c.disk_err, 100 * w->c.disk_err / length);
}

/* CSV into path.XXXXXX, then renamed over path: the file appears whole. */
static int write_csv(const char* path, const row* rows, int n_row, double length) {
  char tmp[1100];
  snprintf(tmp, sizeof tmp, "%s.XXXXXX", path);
  int fd = mkstemp(tmp);
  if (fd >= 0) (void)fchmod(fd, 0644); /* mkstemp's 0600 would surprise a reader */
  FILE* f = fd >= 0 ? fdopen(fd, "w") : NULL;
  if (!f) {
    fprintf(stderr, "%s: %s\n", tmp, strerror(errno));
    if (fd >= 0) close(fd), unlink(tmp);
    return 0;
  }
  fprintf(f,
          "section,option,scene,n_disk,model_used,n_solve,n_converged,iter_per_solve,"
          "eval_per_solve,seq_us,solve_us,cold_us,"
          "warm_us,tip_err_m,tip_err_pct_length,disk_err_m,disk_err_pct_length,growth_cold,"
          "growth_warm,form_converged,form_steps,form_tip_med_mm,form_tip_max_mm,"
          "form_tip_max_pct_length,form_disk_max_mm,form_disk_max_pct_length,pcc_ms_step,"
          "cosserat_ms_step\n");
  for (int i = 0; i < n_row; i++) {
    const row* w = rows + i;
    char m[64];
    models_str(w->c.models, m, sizeof m);
    double cnt = w->c.n_counted ? w->c.n_counted : (double)NAN;
    fprintf(f, "%s,%s,%s,%d,%s,%d,%d,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4e,%.4e,%.4e,%.4e,%.4g,%.4g,",
            w->section, w->option, w->scene, w->n_disk, m, w->c.n_solve, w->c.n_conv,
            (double)w->c.n_iter / cnt, (double)w->c.n_eval / cnt, w->c.seq_us, w->c.solve_us,
            w->c.cold_us, w->c.warm_us, w->c.tip_err, 100 * w->c.tip_err / length, w->c.disk_err,
            100 * w->c.disk_err / length, w->growth_cold, w->growth_warm);
    const form_stat* fs = w->form;
    if (fs)
      fprintf(f, "%d,%d,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g\n", fs->n_conv, fs->n_step,
              fs->tip_mm_med, fs->tip_mm_max, fs->tip_pct_max, fs->disk_mm_max, fs->disk_pct_max,
              fs->pcc_ms, fs->cos_ms);
    else
      fputs(",,,,,,,,\n", f);
  }
  int ok = !ferror(f);
  ok = (fclose(f) == 0) && ok;
  if (ok && rename(tmp, path) != 0) ok = 0;
  if (!ok) {
    fprintf(stderr, "%s: %s\n", path, strerror(errno));
    unlink(tmp);
  }
  return ok;
}

/* ------------------------------------------------------------ main */

/* configs/ lives in SOURCE_DIR: argv, $TDCR_SOURCE_DIR, or the directory
 * this file was compiled from (CMake passes absolute paths). */
static void source_dir(int argc, char** argv, char* out, size_t sz) {
  const char* env = getenv("TDCR_SOURCE_DIR");
  if (argc > 2) {
    snprintf(out, sz, "%s", argv[2]);
  } else if (env && env[0]) {
    snprintf(out, sz, "%s", env);
  } else {
    snprintf(out, sz, "%s", __FILE__);
    char* cut = strstr(out, "tests/bench/bench_model.c");
    if (cut && cut > out) {
      cut[-1] = '\0';
    } else {
      snprintf(out, sz, ".");
    }
  }
}

/* Time per solve against the number of disks: case 1 (lock 8 -> n/2) on a
 * paper-a robot with the disk mass scaled by 16/n. */
static int disk_rows(const scene* case1, row* rows) {
  static const int ns[] = {8, 16, 32, 64, 128};
  int n_row = 0;
  for (int i = 0; i < 5; i++) {
    int n = ns[i];
    char locks[64];
    snprintf(locks, sizeof locks, "[0, %d, %d]", n / 2, n);
    scene sc = {0};
    snprintf(sc.name, sizeof sc.name, "case1 n=%d", n);
    sc.n_seq = 1;
    sc.robot[0] = paper_robot(n, 0.1, 1e-3 * 16 / n, locks);
    if (!sc.robot[0]) return n_row;
    sc.n_step[0] = case1->n_step[0];
    memcpy(sc.step[0], case1->step[0], sizeof sc.step[0]);
    for (int k = 0; k < sc.n_step[0]; k++)
      for (int l = 0; l < sc.step[0][k].n_lock; l++)
        if (sc.step[0][k].lock[l] == 8) sc.step[0][k].lock[l] = n / 2;
    row* w = rows + n_row++;
    memset(w, 0, sizeof *w);
    snprintf(w->section, sizeof w->section, "disks");
    w->c.tip_err = w->c.disk_err = (double)NAN; /* timing only */
    snprintf(w->option, sizeof w->option, "default (auto)");
    memcpy(w->scene, sc.name, sizeof w->scene);
    w->n_disk = n;
    tdcr_solve_opts o;
    tdcr_solve_opts_default(&o);
    tdcr_data* d = tdcr_data_create(sc.robot[0]);
    for (int k = 0; d && k < sc.n_step[0]; k++) {
      w->c.n_solve++;
      w->c.n_conv += solve(sc.robot[0], d, sc.step[0] + k, &w->c);
    }
    tdcr_data_destroy(d);
    time_cell(&sc, &o, &w->c);
    w->growth_cold = w->growth_warm = (double)NAN;
    if (i > 0) {
      w->growth_cold = w->c.cold_us / w[-1].c.cold_us;
      w->growth_warm = w->c.warm_us / w[-1].c.warm_us;
    }
    scene_release(&sc);
  }
  return n_row;
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  const char* out = argc > 1 ? argv[1] : "bench_model.csv";
  char src[1024];
  source_dir(argc, argv, src, sizeof src);
  static scene scenes[4];
  static const char* cases[] = {"case1", "case2", "case3"};
  for (int i = 0; i < 3; i++)
    if (!load_case(scenes + i, src, cases[i])) return 2;
  scene* rnd = scenes + 3;
  snprintf(rnd->name, sizeof rnd->name, "random50");
  for (int i = 0; i < N_RANDOM; i++) {
    rnd->robot[i] = random_sequence(20260412u + (uint64_t)i, rnd->n_step + i, rnd->step[i]);
    if (!rnd->robot[i]) return 2;
    rnd->n_seq++;
  }
  double length = scenes[0].robot[0]->length;
  if (argc > 1 && !strcmp(argv[1], "--breakdown")) { /* the last table only */
    print_breakdown(scenes, 4);
    for (int s = 0; s < 4; s++) scene_release(scenes + s);
    return 0;
  }

  printf(
      "bench_model: %ld cores online; times are medians of >= %d repetitions and ~%.1f s per "
      "cell and mode, in us\n",
      sysconf(_SC_NPROCESSORS_ONLN), MIN_REPS, CELL_SECONDS);
  printf(
      "targets (issue 15): warm step <= 20 us, cold solve <= 60 us (n = 16, 3 tendons, gravity "
      "and friction on), at 1e-6 of the length (%.1e m) or better against the tightest "
      "solution (tol 1e-12 N*m, quadrature 20, full, analytic)\n\n",
      1e-6 * length);

  option opt[32];
  int n_opt = make_options(opt);
  static row rows[32 * 4 + 8];
  int n_row = 0;
  shapes* ref = calloc(4, sizeof *ref);
  shapes* sh = calloc(1, sizeof *sh);
  if (!ref || !sh) return 2;
  tdcr_solve_opts ro;
  reference_options(&ro);
  for (int s = 0; s < 4; s++) {
    cell scratch = {0};
    record(scenes + s, &ro, ref + s, &scratch);
  }
  static form_stat form[4];
  for (int s = 0; s < 4; s++) form_scene(scenes + s, form + s);
  print_header();
  for (int i = 0; i < n_opt; i++)
    for (int s = 0; s < 4; s++) {
      row* w = rows + n_row++;
      memset(w, 0, sizeof *w);
      w->form = form + s;
      snprintf(w->section, sizeof w->section, "option");
      memcpy(w->option, opt[i].name, sizeof w->option);
      memcpy(w->scene, scenes[s].name, sizeof w->scene);
      w->n_disk = SCENE_DISKS;
      w->growth_cold = w->growth_warm = (double)NAN;
      memset(sh, 0, sizeof *sh);
      record(scenes + s, &opt[i].o, sh, &w->c);
      score(scenes + s, sh, ref + s, &w->c);
      time_cell(scenes + s, &opt[i].o, &w->c);
      print_row(w, length);
      fflush(stdout);
    }

  printf("\ntime per solve against disk count (240 mm, default options):\n");
  printf("%-12s %5s %11s %9s %9s %12s %12s\n", "scene", "iter", "seq_us", "cold_us", "warm_us",
         "cold x/2n", "warm x/2n");
  int first_disk_row = n_row;
  n_row += disk_rows(scenes, rows + n_row);
  for (int i = first_disk_row; i < n_row; i++)
    printf("%-12s %5.1f %11.1f %9.1f %9.1f %12.2f %12.2f\n", rows[i].scene,
           (double)rows[i].c.n_iter / rows[i].c.n_counted, rows[i].c.seq_us, rows[i].c.cold_us,
           rows[i].c.warm_us, rows[i].growth_cold, rows[i].growth_warm);

  printf("\nagainst the targets (worst over the four scenes):\n");
  for (int i = 0; i < n_opt; i++) {
    double cold = 0, warm = 0, err = 0;
    int conv = 1;
    for (int s = 0; s < 4; s++) {
      const cell* c = &rows[4 * i + s].c;
      cold = fmax(cold, c->cold_us);
      warm = fmax(warm, c->warm_us);
      err = fmax(err, c->disk_err);
      conv &= c->n_conv == c->n_solve;
    }
    printf("%-15s cold %7.1f us %-4s warm %7.1f us %-4s disk error %.1e of L %-4s%s\n", opt[i].name,
           cold, cold <= 60 ? "ok" : "MISS", warm, warm <= 20 ? "ok" : "MISS", err / length,
           err <= 1e-6 * length ? "ok" : "MISS", conv ? "" : " (some solves failed)");
  }

  print_breakdown(scenes, 4);
  print_form(scenes, form, 4);

  int ok = write_csv(out, rows, n_row, length);
  if (ok) printf("\nwrote %s\n", out);
  free(ref);
  free(sh);
  for (int s = 0; s < 4; s++) scene_release(scenes + s);
  return ok ? 0 : 1;
}
