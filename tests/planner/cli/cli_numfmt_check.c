/* cli_numfmt_check.c: cli_shortest (planner/cli/numfmt.c, exact digits with
 * big integers) gives the same text, byte for byte, as the snprintf and
 * strtod search it replaces (old_shortest below: the code of numfmt.c
 * before, which skipped the lengths that provably cannot read back, itself
 * checked against trying every length), and that text reads back to the
 * same double bit for bit. Doubles (fixed seed, 4,000,000 by default or
 * argv[1]):
 *  - random bit patterns (every magnitude, subnormals, both signs);
 *  - short decimals k / 10^j and k 10^j (the lengths 1 to 16 win);
 *  - the neighbours of powers of two (where the gap below halves) and of
 *    powers of ten (where %g's exponent and the digit count change);
 *  - decimal halfway cases: a p-digit decimal plus half a unit of its last
 *    digit, and the doubles next to it (%g rounds ties to even, strtod
 *    rounds ties to the even mantissa);
 *  - dyadic ties k / 2^j (exact, so %.*g meets a true tie);
 *  - integers near 1e15 and 2^53 (the integer part's digits, %g's switch
 *    to e+15);
 *  - subnormals and their boundary with the normals;
 *  - the edges: 0, -0, DBL_MIN, DBL_TRUE_MIN, DBL_MAX, 1, 0.1, 1e22, ...
 * Every mismatch is printed (the first 10). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cli_internal.h"

/* numfmt.c before the exact digits, unchanged */
static int may_read_back(const int dig[17], int p, double bound) {
  long long t = 0, scale = 1;
  for (int i = p; i < 17; i++) {
    t = 10 * t + dig[i];
    scale *= 10;
  }
  long long dist = t < scale - t ? t : scale - t;
  return (double)dist <= bound;
}

static void old_shortest(char* buf, size_t sz, double x) {
  double a = fabs(x);
  int dig[17];
  double bound = HUGE_VAL; /* no length skipped */
  if (isfinite(a) && a > 0.0) {
    char d17[40];
    snprintf(d17, sizeof d17, "%.16e", a); /* "d.dddddddddddddddde+XX" */
    int e10 = atoi(d17 + 19);
    double u = pow(10.0, (double)(e10 - 16));
    if (u >= DBL_MIN && isfinite(u)) {
      dig[0] = d17[0] - '0';
      for (int i = 1; i < 17; i++) dig[i] = d17[i + 1] - '0';
      bound = (nextafter(a, HUGE_VAL) - a) / u + 2.0;
    }
  }
  int p = 1;
  for (; p < 17; p++) {
    if (bound < HUGE_VAL && !may_read_back(dig, p, bound)) continue;
    snprintf(buf, sz, "%.*g", p, x);
    if (strtod(buf, NULL) == x) break;
  }
  if (isfinite(a) && a >= 1.0 && a < 1e15) {
    int whole = (int)floor(log10(a)) + 1; /* digits before the point */
    if (whole > p) p = whole;
  }
  snprintf(buf, sz, "%.*g", p, x);
}

static uint64_t next(uint64_t* s) { /* splitmix64 */
  uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

static int n_done, n_differ, n_bad_trip;

static void compare(double x) {
  char a[64], b[64];
  n_done++;
  cli_shortest(a, sizeof a, x);
  old_shortest(b, sizeof b, x);
  if (strcmp(a, b) != 0 && n_differ++ < 10)
    fprintf(stderr, "  %a (%.17g): new %s, old %s\n", x, x, a, b);
  if (!isnan(x)) {
    double y = strtod(a, NULL);
    if (memcmp(&x, &y, sizeof x) != 0 && n_bad_trip++ < 10)
      fprintf(stderr, "  %a: %s reads back as %a\n", x, a, y);
  }
}

static double random_double(uint64_t* seed, int kind) {
  uint64_t r = next(seed);
  double x;
  int p = 1 + (int)(r % 17), j = (int)((r >> 8) % 40) - 20;
  switch (kind) {
    case 0: /* every bit pattern (NaNs included) */
      memcpy(&x, &r, sizeof x);
      return x;
    case 1: /* short decimals */
      return (double)(r % 100000) * pow(10.0, (double)((int)((r >> 20) % 40) - 25));
    case 2: /* next to a power of two */
      x = ldexp(1.0, (int)((r >> 4) % 2098) - 1074);
      if (r & 2) x = nextafter(x, (r & 4) ? 0.0 : HUGE_VAL);
      return x;
    case 3: /* next to a power of ten */
      x = pow(10.0, (double)((int)((r >> 4) % 630) - 323));
      if (r & 2) x = nextafter(x, (r & 4) ? 0.0 : HUGE_VAL);
      return x;
    case 4: { /* a p-digit decimal plus half a unit, and its neighbours */
      char t[64], ds[24];
      uint64_t digits = next(seed) % 100000000000000000ULL;
      snprintf(ds, sizeof ds, "%017llu", (unsigned long long)digits);
      ds[p] = '\0';
      snprintf(t, sizeof t, "%c.%s5e%d", ds[0] == '0' ? '1' : ds[0], ds + 1, j);
      x = strtod(t, NULL);
      if (r & 2) x = nextafter(x, (r & 4) ? 0.0 : HUGE_VAL);
      return x;
    }
    case 5: /* dyadic: exact ties for short lengths */
      return ldexp((double)(r % 100000 | 1), -(int)((r >> 20) % 30));
    case 6: /* integers near 1e15 and 2^53, and their halves */
      x = (r & 2) ? 1e15 : 9007199254740992.0;
      x += (double)((int64_t)((r >> 8) % 2001) - 1000) * ((r & 4) ? 0.5 : 1.0);
      return x;
    default: { /* subnormals, and the normals next to them */
      uint64_t b = (r >> 12) % ((uint64_t)1 << 53);
      memcpy(&x, &b, sizeof x);
      return x;
    }
  }
}

int main(int argc, char** argv) {
  long n = argc > 1 ? atol(argv[1]) : 4000000;
  uint64_t seed = 2026;
  for (long i = 0; i < n; i++) {
    double x = random_double(&seed, (int)(i % 8));
    if (next(&seed) & 1) x = -x;
    compare(x);
  }
  const double edge[] = {0.0,
                         -0.0,
                         DBL_MAX,
                         -DBL_MAX,
                         DBL_MIN,
                         DBL_TRUE_MIN,
                         nextafter(DBL_MIN, 0.0),
                         nextafter(DBL_MIN, 1.0),
                         1e-300,
                         2.5e-308,
                         1.0,
                         0.5,
                         0.25,
                         0.125,
                         2.5,
                         1e-4,
                         nextafter(1e-4, 0.0),
                         1e-5,
                         1e15,
                         nextafter(1e15, 0.0),
                         999999999999999.9,
                         1e16,
                         1e17,
                         1e21,
                         1e22,
                         1e23,
                         0.1,
                         0.2,
                         0.1 + 0.2,
                         0.24,
                         30.0,
                         123456789012345.6,
                         9.999999999999999e22,
                         5e-324,
                         1.7976931348623157e308,
                         9007199254740993.0,
                         4503599627370496.5,
                         HUGE_VAL,
                         -HUGE_VAL,
                         NAN};
  for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) compare(edge[i]);
  for (int e = -1074; e <= 1023; e++) compare(ldexp(1.0, e)); /* every power of two */
  for (int e = -323; e <= 308; e++) compare(pow(10.0, e));    /* every power of ten */
  CHECK(n_differ == 0);
  CHECK(n_bad_trip == 0);
  if (n_differ || n_bad_trip)
    fprintf(stderr, "  %d of %d differ from the old text, %d do not read back\n", n_differ, n_done,
            n_bad_trip);
  else
    printf("cli_numfmt_check: %d doubles, the same text as before, all read back\n", n_done);
  return check_report("cli_numfmt_check");
}
