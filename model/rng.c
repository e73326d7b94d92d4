/* rng.c: the seeded random numbers and the small integer sort of
 * tdcr_math.h (splitmix64, so that a plan, a study's sample or a fit's
 * restarts never depend on rand() or on another library's generator). */

#include "tdcr_math.h"

void tdcr_sort_ints(int* v, int n) {
  for (int i = 1; i < n; i++)
    for (int j = i; j > 0 && v[j - 1] > v[j]; j--) {
      int t = v[j];
      v[j] = v[j - 1];
      v[j - 1] = t;
    }
}

void tdcr_rng_seed(tdcr_rng* g, unsigned long seed) {
  g->s = 0x9E3779B97F4A7C15ull ^ (uint64_t)seed;
}

double tdcr_rng_uniform(tdcr_rng* g) {
  uint64_t z = (g->s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}
