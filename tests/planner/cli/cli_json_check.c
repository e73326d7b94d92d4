/* cli_json_check.c: the CLI's JSON writer (planner/cli/json_write.c)
 * against jansson, which reads every report back:
 *  1. a tree without reals (nested objects and arrays, empty ones, escaped
 *     and UTF-8 strings, a key that needs quoting, integers, booleans, null)
 *     is written byte for byte as json_dumps(JSON_INDENT(2)) writes it, so
 *     the layout of the reports is unchanged;
 *  2. every real, written and parsed back by jansson (strtod), is the same
 *     double bit for bit: edge values (signed zero, the smallest subnormal,
 *     the largest double, powers of two and ten) and 200,000 doubles from
 *     random bit patterns (fixed seed);
 *  3. the shortest forms: 0.24 (not 0.23999999999999999), 0.1 + 0.2 (17
 *     digits are needed there), 1e-5, 30.0, 1e20, -0.0, 5e-324;
 *  4. never more significant digits than jansson's 17, and for every random
 *     double no correctly rounded form with one digit fewer reads back to it;
 *  5. the lengths cli_shortest skips without trying them change nothing
 *     (1,000,000 doubles and edges against trying every length).
 * Built from the CLI's sources (tests/CMakeLists: not a library test). */
#define _POSIX_C_SOURCE 200809L /* open_memstream */

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cli_internal.h"

/* the text of v written by cli_json_write (malloc'd) */
static char* written(const json_t* v) {
  char* buf = NULL;
  size_t n = 0;
  FILE* f = open_memstream(&buf, &n);
  if (!f) return NULL;
  int rc = cli_json_write(f, v);
  fclose(f);
  if (rc != 0) {
    free(buf);
    return NULL;
  }
  return buf;
}

static void layout_matches_jansson(void) {
  const char* doc =
      "{\"tool\": {\"name\": \"lockplan\", \"version\": \"0.1\"}, \"n\": 3, \"neg\": -7,"
      " \"ok\": true, \"bad\": false, \"none\": null, \"empty\": {}, \"list\": [],"
      " \"rows\": [[1, 2], [3], [], [{\"a\": [true, null]}]],"
      " \"text\": \"quote \\\" back \\\\ tab \\t nl \\n ctl \\u0001 slash / utf8 \\u00e9\","
      " \"key with space\": 1, \"k\\u00e9y\": [\"x\"]}";
  json_error_t e;
  json_t* v = json_loads(doc, 0, &e);
  CHECK(v != NULL);
  if (!v) return;
  char* ours = written(v);
  char* theirs = json_dumps(v, JSON_INDENT(2));
  CHECK(ours && theirs && strcmp(ours, theirs) == 0);
  if (ours && theirs && strcmp(ours, theirs) != 0)
    fprintf(stderr, "ours:\n%s\njansson:\n%s\n", ours, theirs);
  free(ours);
  free(theirs);
  json_decref(v);
}

/* x written in a list and parsed back by jansson: the same bits */
static int round_trips(double x, char* text, size_t n) {
  json_t* a = json_array();
  json_array_append_new(a, json_real(x));
  char* s = written(a);
  json_decref(a);
  if (!s) return 0;
  json_error_t e;
  json_t* back = json_loads(s, 0, &e);
  double y = json_real_value(json_array_get(back, 0));
  int same = json_is_real(json_array_get(back, 0)) && memcmp(&x, &y, sizeof x) == 0;
  /* "[\n  0.24\n]" -> "0.24" */
  snprintf(text, n, "%.*s", (int)strcspn(s + 4, "\n"), s + 4);
  json_decref(back);
  free(s);
  return same;
}

/* significant digits of a decimal text ("-1.25e-5" has 3) */
static int digits(const char* t) {
  int n = 0, lead = 1, zeros = 0;
  for (const char* c = t; *c && *c != 'e'; c++) {
    if (*c < '0' || *c > '9') continue;
    if (lead && *c == '0') continue;
    lead = 0;
    if (*c == '0') {
      zeros++;
    } else {
      n += zeros + 1;
      zeros = 0;
    }
  }
  return n;
}

static void shortest_forms(void) {
  static const struct {
    double x;
    const char* text;
  } cases[] = {{0.24, "0.24"},       {0.1 + 0.2, "0.30000000000000004"},
               {1e-5, "1e-5"},       {30.0, "30.0"},
               {1e20, "1e20"},       {-0.0, "-0.0"},
               {5e-324, "5e-324"},   {1.0 / 3.0, "0.3333333333333333"},
               {9.80665, "9.80665"}, {-2.5e-9, "-2.5e-9"}};
  char text[64];
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    CHECK(round_trips(cases[i].x, text, sizeof text));
    CHECK(strcmp(text, cases[i].text) == 0);
    if (strcmp(text, cases[i].text) != 0) fprintf(stderr, "  %s, want %s\n", text, cases[i].text);
  }
  const double edge[] = {DBL_MAX,
                         -DBL_MAX,
                         DBL_MIN,
                         DBL_TRUE_MIN,
                         1.0,
                         0.5,
                         1024.0,
                         1e15,
                         1e16,
                         1e-4,
                         9.5367431640625e-07,
                         123456789012345.6};
  for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++)
    CHECK(round_trips(edge[i], text, sizeof text));
}

static uint64_t next(uint64_t* s) { /* splitmix64 */
  uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static void random_doubles(void) {
  uint64_t seed = 10;
  int bad_trip = 0, longer = 0, not_shortest = 0, n = 0;
  char text[64], fewer[64];
  while (n < 200000) {
    uint64_t bits = next(&seed);
    double x;
    memcpy(&x, &bits, sizeof x);
    if (!isfinite(x)) continue;
    n++;
    if (!round_trips(x, text, sizeof text)) bad_trip++;
    int d = digits(text);
    if (d > 17) longer++;
    /* one digit fewer, correctly rounded, does not read back to x */
    if (d > 1) {
      snprintf(fewer, sizeof fewer, "%.*e", d - 2, x);
      if (strtod(fewer, NULL) == x) not_shortest++;
    }
  }
  CHECK(bad_trip == 0);
  CHECK(longer == 0);
  CHECK(not_shortest == 0);
  if (bad_trip || longer || not_shortest)
    fprintf(stderr, "  %d of %d did not round-trip, %d longer than 17 digits, %d not shortest\n",
            bad_trip, n, longer, not_shortest);
}

/* cli_shortest as it was before it skipped lengths (numfmt.c): every
 * length from 1 to 17 tried in turn */
static void reference_shortest(char* buf, size_t sz, double x) {
  int p = 1;
  for (; p < 17; p++) {
    snprintf(buf, sz, "%.*g", p, x);
    if (strtod(buf, NULL) == x) break;
  }
  double a = fabs(x);
  if (isfinite(a) && a >= 1.0 && a < 1e15) {
    int whole = (int)floor(log10(a)) + 1;
    if (whole > p) p = whole;
  }
  snprintf(buf, sz, "%.*g", p, x);
}

/* 5. the lengths cli_shortest skips change nothing: its text is the one of
 * trying every length, for doubles from random bit patterns, short
 * decimals (k / 10^j, whose short forms the filter must not skip), values
 * next to powers of two and ten (where the spacing of doubles changes) and
 * the edges. */
static void same_as_every_length(void) {
  uint64_t seed = 26;
  int differ = 0, n = 0;
  char a[64], b[64];
  for (int i = 0; i < 1000000; i++) {
    double x;
    uint64_t r = next(&seed);
    switch (i % 4) {
      case 0:
        memcpy(&x, &r, sizeof x);
        break;
      case 1:
        x = (double)(r % 100000) / pow(10.0, (double)(r >> 60));
        break;
      case 2:
        x = nextafter(ldexp(1.0, (int)(r % 2000) - 1000), (r >> 63) ? 0.0 : HUGE_VAL);
        break;
      default:
        x = nextafter(pow(10.0, (double)((int)(r % 600) - 300)), (r >> 63) ? 0.0 : HUGE_VAL);
    }
    if (r & 1) x = -x;
    n++;
    cli_shortest(a, sizeof a, x);
    reference_shortest(b, sizeof b, x);
    if (strcmp(a, b) != 0) {
      if (differ++ < 5) fprintf(stderr, "  %.17g: %s, every length gives %s\n", x, a, b);
    }
  }
  const double edge[] = {0.0,          -0.0,
                         DBL_MAX,      DBL_MIN,
                         DBL_TRUE_MIN, 1e-300,
                         2.5e-308,     1.0,
                         0.5,          1e15,
                         1e16,         1e22,
                         0.1,          9.999999999999999e22,
                         NAN,          HUGE_VAL,
                         0.24,         1e-5,
                         30.0,         123456789012345.6};
  for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) {
    cli_shortest(a, sizeof a, edge[i]);
    reference_shortest(b, sizeof b, edge[i]);
    if (strcmp(a, b) != 0 && differ++ < 10)
      fprintf(stderr, "  edge %.17g: %s vs %s\n", edge[i], a, b);
  }
  CHECK(differ == 0);
  if (differ) fprintf(stderr, "  %d of %d differ from trying every length\n", differ, n);
}

int main(void) {
  layout_matches_jansson();
  shortest_forms();
  random_doubles();
  same_as_every_length();
  return check_report("cli_json_check");
}
