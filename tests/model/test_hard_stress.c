/* test_hard_stress.c: seeded random lock/tension sequences through
 * tdcr_solve_step (issue 4, part 2).
 *
 * Sequence i draws everything from its own generator, seeded with
 * STRESS_SEED + i, so any sequence can be replayed alone:
 *   model_test_hard_stress FIRST [COUNT]
 * runs sequences FIRST..FIRST+COUNT-1 (COUNT 1 by default) and, for up to
 * 10 of them, prints every step; the rate is asserted only on runs of at
 * least 1,000 sequences.
 * A sequence is a 16-disk robot with random mechanisms (each of disks 0..16
 * with probability 0.3, at least one), friction 0..0.3, disk mass 0..3 g
 * (mechanisms weigh the same as a disk, as in robot_fixture.h), and 1..3
 * steps: the first engages one mechanism, each later step keeps the locks
 * and adds 0..2 more; tensions 0..8 N per tendon (each tendon slack with
 * probability 0.25); a tip force of 0..0.1 N in a random direction with
 * probability 0.5; gravity 9.81 m/s^2 in a random direction with
 * probability 0.5.
 *
 * Asserted: at least 99.9 % of the steps converge; every converged step has
 * residual <= tol and finite positions, rotations and portion moments;
 * every failure returns TDCR_ENOCONV with converged 0, a finite residual
 * and the previous equilibrium kept (the sequence then goes on from it).
 * Printed: the convergence rate, the worst residual of converged steps, and
 * each failure with its sequence index.
 *
 * Run time (2 cores, measured): the default 10,000 sequences (~19,900
 * steps) take 10-15 s in the debug (ASan/UBSan) build and 2-6 s in
 * release, well inside the 2-4 minute budget, so both builds run all
 * 10,000 and no sanitizer subset is needed. `model_test_hard_stress 0
 * 100000` runs ten times as many (~25 s in release).
 */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "robot_fixture.h"

#define STRESS_COUNT 10000

#define STRESS_SEED 20260412u
#define N_DISK 16
#define MAX_STEPS 3

/* ------------------------------------------------------ generator */

/* splitmix64: a small seeded generator owned by the caller */
typedef struct rng {
  uint64_t s;
} rng;

static uint64_t rng_next(rng* g) {
  uint64_t z = (g->s += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

/* uniform in [0, 1) */
static double rng_unif(rng* g) {
  return (double)(rng_next(g) >> 11) * (1.0 / 9007199254740992.0);
}

static int rng_int(rng* g, int n) {
  return (int)(rng_unif(g) * n);
}

/* uniform direction on the sphere, scaled by len */
static void rng_dir(rng* g, double len, double v[3]) {
  double z = 2.0 * rng_unif(g) - 1.0, a = 2.0 * 3.14159265358979323846 * rng_unif(g);
  double s = sqrt(1.0 - z * z);
  v[0] = len * s * cos(a);
  v[1] = len * s * sin(a);
  v[2] = len * z;
}

/* ------------------------------------------------------ sequences */

typedef struct scenario {
  double friction, mass;
  int n_site, site[N_DISK + 1];
  int n_step;
  tdcr_step step[MAX_STEPS];
} scenario;

static int has(const int* v, int n, int x) {
  for (int i = 0; i < n; i++)
    if (v[i] == x) return 1;
  return 0;
}

/* the locks of a step from a set of disks (sorted, as a step needs) */
static void set_locks(tdcr_step* s, const int* set, int n) {
  s->n_lock = 0;
  for (int disk = 0; disk <= N_DISK; disk++)
    if (has(set, n, disk)) s->lock[s->n_lock++] = disk;
}

static void make_scenario(uint32_t index, scenario* sc) {
  rng g = {STRESS_SEED + (uint64_t)index};
  memset(sc, 0, sizeof *sc);
  sc->friction = 0.3 * rng_unif(&g);
  sc->mass = 3e-3 * rng_unif(&g);
  for (int disk = 0; disk <= N_DISK; disk++)
    if (rng_unif(&g) < 0.3) sc->site[sc->n_site++] = disk;
  if (sc->n_site == 0) sc->site[sc->n_site++] = rng_int(&g, N_DISK + 1);
  sc->n_step = 1 + rng_int(&g, MAX_STEPS);
  double grav[3] = {0, 0, 0};
  if (rng_unif(&g) < 0.5) rng_dir(&g, 9.81, grav);
  int locked[N_DISK + 1], n_locked = 0;
  locked[n_locked++] = sc->site[rng_int(&g, sc->n_site)];
  for (int k = 0; k < sc->n_step; k++) {
    tdcr_step* s = sc->step + k;
    if (k > 0)
      for (int add = rng_int(&g, 3); add > 0 && n_locked < sc->n_site; add--) {
        int disk = sc->site[rng_int(&g, sc->n_site)];
        if (!has(locked, n_locked, disk)) locked[n_locked++] = disk;
      }
    set_locks(s, locked, n_locked);
    for (int t = 0; t < 3; t++) s->tension[t] = rng_unif(&g) < 0.25 ? 0.0 : 8.0 * rng_unif(&g);
    memcpy(s->gravity, grav, sizeof grav);
    if (rng_unif(&g) < 0.5) {
      s->n_load = 1;
      s->load[0].disk = N_DISK;
      rng_dir(&g, 0.1 * rng_unif(&g), s->load[0].force);
    }
  }
}

static void print_scenario(uint32_t index, const scenario* sc) {
  printf("sequence %u: friction %.4f, disk mass %.5f kg, mechanisms", index, sc->friction,
         sc->mass);
  for (int i = 0; i < sc->n_site; i++) printf(" %d", sc->site[i]);
  printf("\n");
  for (int k = 0; k < sc->n_step; k++) {
    const tdcr_step* s = sc->step + k;
    printf("  step %d: locks", k + 1);
    for (int i = 0; i < s->n_lock; i++) printf(" %d", s->lock[i]);
    printf("; tension %.4f %.4f %.4f N; gravity (%.3f, %.3f, %.3f)", s->tension[0], s->tension[1],
           s->tension[2], s->gravity[0], s->gravity[1], s->gravity[2]);
    if (s->n_load)
      printf("; tip force (%.4f, %.4f, %.4f) N", s->load[0].force[0], s->load[0].force[1],
             s->load[0].force[2]);
    printf("\n");
  }
}

/* ------------------------------------------------------ running */

typedef struct tally {
  long steps, converged, bad_outputs, bad_failures;
  double worst_residual;
  uint32_t worst_index;
  int max_iter;
  int n_fail_listed;
} tally;

static int all_finite(const double* v, int n) {
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

static int outputs_finite(const tdcr_robot* r, const tdcr_data* d) {
  int ok = all_finite(d->pos, 3 * (r->n_disk + 1)) && all_finite(d->rot, 9 * (r->n_disk + 1)) &&
           all_finite(d->q, 3 * r->n_disk);
  for (int p = 0; p < d->n_portion; p++) ok = ok && all_finite(d->portion[p].moment, 3);
  return ok;
}

static void run_one(uint32_t index, int verbose, tally* t) {
  scenario sc;
  make_scenario(index, &sc);
  char locks[128];
  int len = snprintf(locks, sizeof locks, "[");
  for (int i = 0; i < sc.n_site; i++)
    len += snprintf(locks + len, sizeof locks - len, "%s%d", i ? ", " : "", sc.site[i]);
  snprintf(locks + len, sizeof locks - len, "]");
  tdcr_robot* r = fixture_robot(N_DISK, sc.mass, sc.friction, locks);
  tdcr_data* d = r ? tdcr_data_create(r) : NULL;
  CHECK(r && d);
  if (!d) {
    tdcr_robot_destroy(r);
    return;
  }
  if (verbose) print_scenario(index, &sc);
  double q0[3 * N_DISK], p0[3 * (N_DISK + 1)];
  for (int k = 0; k < sc.n_step; k++) {
    memcpy(q0, d->q, sizeof q0);
    memcpy(p0, d->pos, sizeof p0);
    int n_portion0 = d->n_portion;
    tdcr_status st = tdcr_solve_step(r, d, sc.step + k);
    t->steps++;
    if (d->iterations > t->max_iter) t->max_iter = d->iterations;
    if (verbose)
      printf("  step %d: %s, %d iterations, residual %.3e N*m\n", k + 1, tdcr_status_str(st),
             d->iterations, d->residual);
    if (st == TDCR_OK) {
      t->converged++;
      int good = d->converged == 1 && d->residual <= d->opts.tol_residual && outputs_finite(r, d);
      if (!good) {
        t->bad_outputs++;
        printf("BAD OUTPUT: sequence %u step %d: converged %d, residual %.3e\n", index, k + 1,
               d->converged, d->residual);
      }
      if (d->residual > t->worst_residual) {
        t->worst_residual = d->residual;
        t->worst_index = index;
      }
      continue;
    }
    int good = st == TDCR_ENOCONV && d->converged == 0 && isfinite(d->residual) &&
               memcmp(q0, d->q, sizeof q0) == 0 && memcmp(p0, d->pos, sizeof p0) == 0 &&
               d->n_portion == n_portion0;
    if (!good) t->bad_failures++;
    if (t->n_fail_listed++ < 50 || !good)
      printf("FAILURE: sequence %u step %d: %s, converged %d, residual %.3e N*m, %d iterations%s\n",
             index, k + 1, tdcr_status_str(st), d->converged, d->residual, d->iterations,
             good ? "" : "  (BROKEN CONTRACT)");
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  uint32_t first = 0, count = STRESS_COUNT;
  int verbose = 0;
  if (argc > 1) {
    first = (uint32_t)strtoul(argv[1], NULL, 10);
    count = argc > 2 ? (uint32_t)strtoul(argv[2], NULL, 10) : 1;
    verbose = count <= 10;
  }
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  tally t = {0};
  for (uint32_t i = first; i < first + count; i++) run_one(i, verbose, &t);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  double secs = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
  long failed = t.steps - t.converged;
  double rate = t.steps ? (double)t.converged / (double)t.steps : 0.0;
  printf("stress: sequences %u..%u (seed %u + index), %ld steps in %.1f s\n", first,
         first + count - 1, STRESS_SEED, t.steps, secs);
  printf(
      "stress: converged %ld / %ld = %.4f %%, failed %ld, worst residual of converged steps "
      "%.3e N*m (sequence %u), most iterations in a step %d\n",
      t.converged, t.steps, 100.0 * rate, failed, t.worst_residual, t.worst_index, t.max_iter);
  if (count >= 1000) CHECK(rate >= 0.999);
  CHECK(t.bad_outputs == 0);
  CHECK(t.bad_failures == 0);
  return check_report("test_hard_stress");
}
