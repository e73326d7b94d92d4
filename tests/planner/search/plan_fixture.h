/* plan_fixture.h: random reachable targets for the planner's tests and
 * benchmark. A target is the shape of a random lock sequence solved with
 * the full model (gravity on), under the locking rules the planner follows:
 * step 1 locks one of the allowed mechanisms, every later step adds one.
 * The goal asks for the disks 4, 8, 12 and 16 (every fourth, as the paper
 * measured) within a tolerance; the planner may find another sequence. */
#ifndef TDCR_PLAN_FIXTURE_H
#define TDCR_PLAN_FIXTURE_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tdcr_planner.h"

/* xorshift-style generator, so targets do not depend on the C library */
typedef struct fixture_rng {
  unsigned long long s;
} fixture_rng;

static inline double fixture_uniform(fixture_rng* g) {
  g->s ^= g->s << 13;
  g->s ^= g->s >> 7;
  g->s ^= g->s << 17;
  return (double)(g->s >> 11) * (1.0 / 9007199254740992.0);
}

/* A random sequence of 2..min(n_mech, max_steps) steps over the mechanisms
 * mech[0..n_mech) (each tendon 0 with probability 1/3, else uniform in
 * [0, t_frac tau_q]), solved on d from the straight start. Returns the
 * number of steps, or 0 if a step did not converge (d is then anywhere). */
static inline int fixture_random_sequence(const tdcr_robot* r, tdcr_data* d, const int* mech,
                                          int n_mech, int max_steps, double gz, double t_frac,
                                          fixture_rng* g, tdcr_step* s) {
  int top = n_mech < max_steps ? n_mech : max_steps;
  int set[TDCR_MAX_LOCKS], ns = 0, k = 2 + (int)(fixture_uniform(g) * (top - 1));
  if (k > top) k = top;
  double tq = tdcr_tau_quarter(r);
  tdcr_data_reset(r, d);
  for (int i = 0; i < k; i++) {
    int c;
    for (;;) { /* a mechanism not locked yet */
      c = mech[(int)(fixture_uniform(g) * n_mech)];
      int dup = 0;
      for (int j = 0; j < ns; j++) dup |= set[j] == c;
      if (!dup) break;
    }
    set[ns++] = c;
    memset(&s[i], 0, sizeof s[i]);
    s[i].n_lock = ns;
    memcpy(s[i].lock, set, (size_t)ns * sizeof(int));
    for (int a = 1; a < ns; a++) /* ascending */
      for (int b = a; b > 0 && s[i].lock[b - 1] > s[i].lock[b]; b--) {
        int t = s[i].lock[b];
        s[i].lock[b] = s[i].lock[b - 1];
        s[i].lock[b - 1] = t;
      }
    for (int t = 0; t < r->n_tendon; t++)
      s[i].tension[t] = fixture_uniform(g) < 1.0 / 3.0 ? 0.0 : t_frac * tq * fixture_uniform(g);
    s[i].gravity[2] = gz;
    if (tdcr_solve_step(r, d, &s[i]) != TDCR_OK) return 0;
  }
  return k;
}

/* Goal YAML asking for the shape in d at disks 4, 8, .., n (every fourth),
 * on mechanisms mech, with objective and measure as given. */
static inline void fixture_goal_yaml(char* buf, size_t sz, const char* robot_path,
                                     const tdcr_robot* r, const tdcr_data* d, const int* mech,
                                     int n_mech, double gz, double tol, const char* objective,
                                     const char* measure, int steps, unsigned long seed) {
  size_t n = (size_t)snprintf(buf, sz, "robot: %s\ngravity: [0, 0, %.17g]\ntarget:\n  disks:\n",
                              robot_path, gz);
  for (int j = 4; j <= r->n_disk && n < sz; j += 4)
    n += (size_t)snprintf(buf + n, sz - n, "    - {disk: %d, position: [%.17g, %.17g, %.17g]}\n", j,
                          d->pos[3 * j], d->pos[3 * j + 1], d->pos[3 * j + 2]);
  if (n < sz)
    n += (size_t)snprintf(buf + n, sz - n,
                          "  tolerance: %.17g\nstiffness: {objective: %s, measure: %s}\n"
                          "limits:\n  steps: %d\n  mechanisms: [",
                          tol, objective, measure, steps);
  for (int i = 0; i < n_mech && n < sz; i++)
    n += (size_t)snprintf(buf + n, sz - n, "%s%d", i ? ", " : "", mech[i]);
  if (n < sz) snprintf(buf + n, sz - n, "]\nsearch: {seed: %lu}\n", seed);
}

#endif /* TDCR_PLAN_FIXTURE_H */
