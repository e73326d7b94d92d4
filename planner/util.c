/* util.c: small helpers of the planner: sorting and the seeded random
 * numbers (splitmix64, so a plan never depends on rand() or on another
 * library's generator). Messages, the clock, norms and the LU are the
 * model's (tdcr_math.h). */

#include "planner_internal.h"

void planner_sort_ints(int* v, int n) {
  for (int i = 1; i < n; i++)
    for (int j = i; j > 0 && v[j - 1] > v[j]; j--) {
      int t = v[j];
      v[j] = v[j - 1];
      v[j - 1] = t;
    }
}

void planner_rng_seed(planner_rng* g, unsigned long seed) {
  g->s = 0x9E3779B97F4A7C15ull ^ (uint64_t)seed;
}

double planner_rng_uniform(planner_rng* g) {
  uint64_t z = (g->s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}
