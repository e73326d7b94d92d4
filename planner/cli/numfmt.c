/* numfmt.c: the shortest decimal form of a double that reads back to the
 * same double, so that reports say 0.24 and not 0.23999999999999999 while
 * still round-tripping exactly (a plan replayed from its YAML gives the
 * same tensions bit for bit). Tried from 1 to 17 significant digits; 17
 * always round-trips (IEEE 754 binary64). Numbers from 1e-4 to 1e15 keep
 * %g's fixed notation (30, not 3e+01): as many digits as the integer part
 * needs.
 *
 * Speed: trying a length costs a snprintf and a strtod, and most results
 * of a computation need 16 or 17 digits, so a report of 600 numbers spent
 * milliseconds here (lockplan serve's answers: docs/serve.md). A length p
 * is now skipped, without trying it, when it provably cannot read back:
 * x's 17 significant digits D (%.16e) lie within half a unit u of the 17th
 * digit of x, and a p-digit decimal that reads back lies within half an ulp
 * of x (the ulp above |x|, the larger of the two spacings), so D is within
 * (u + ulp) / 2 of a multiple of 10^(17-p) u; a length whose D is farther
 * (the digits of D after the p-th, as an integer T, with min(T, 10^(17-p) -
 * T) > ulp / u + 2, a margin for the rounding of ulp / u) is skipped. When
 * D carries into the next decade (9.99.. -> 1.00..e+1) it is a power of ten
 * and no length is skipped. The lengths tried are the same ones in the
 * same order minus those that could not succeed, so the text is the same
 * as trying every one (tests/planner/cli/cli_json_check.c compares both on
 * 1,000,000 doubles). The filter is off for zero, non-finite and tiny
 * numbers (u below DBL_MIN, where pow(10, .) is no longer exact enough). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli_internal.h"

/* 0 when no decimal of p significant digits can read back as the double
 * whose 17 digits are dig (17 values 0..9); bound in units of the 17th digit */
static int may_read_back(const int dig[17], int p, double bound) {
  long long t = 0, scale = 1;
  for (int i = p; i < 17; i++) {
    t = 10 * t + dig[i];
    scale *= 10;
  }
  long long dist = t < scale - t ? t : scale - t;
  return (double)dist <= bound;
}

void cli_shortest(char* buf, size_t sz, double x) {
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
