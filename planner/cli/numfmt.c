/* numfmt.c: the shortest decimal form of a double that reads back to the
 * same double, so that reports say 0.24 and not 0.23999999999999999 while
 * still round-tripping exactly (a plan replayed from its YAML gives the
 * same tensions bit for bit). Tried from 1 to 17 significant digits; 17
 * always round-trips (IEEE 754 binary64). Numbers from 1e-4 to 1e15 keep
 * %g's fixed notation (30, not 3e+01): as many digits as the integer part
 * needs. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli_internal.h"

void cli_shortest(char* buf, size_t sz, double x) {
  int p = 1;
  for (; p < 17; p++) {
    snprintf(buf, sz, "%.*g", p, x);
    if (strtod(buf, NULL) == x) break;
  }
  double a = fabs(x);
  if (isfinite(a) && a >= 1.0 && a < 1e15) {
    int whole = (int)floor(log10(a)) + 1; /* digits before the point */
    if (whole > p) p = whole;
  }
  snprintf(buf, sz, "%.*g", p, x);
}
