/* yaml_read.c: typed readers on the YAML tree of yaml_doc.c (numbers,
 * integers, booleans, strings, lists, key checks), each reporting
 * "FILE:LINE:COL: PATH: message".
 *
 * Only the public node accessors are used here, so the readers work the same
 * for any module. Scalars follow the YAML 1.2 core schema: numbers, booleans
 * and null are plain (unquoted) scalars; a quoted "1.5" is a string.
 * Numbers are converted with strtod after a syntax check, with '.' mapped to
 * the current locale's decimal point, so a program's setlocale() does not
 * change how files are read.
 */
#include <errno.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tdcr_yaml.h"
#include "yaml_internal.h"

#define SHOW_MAX 40 /* longest scalar quoted in a message */

/* "PATH: " or "" at the root (for messages) */
static const char* pre(const tdcr_ynode* n, char* buf, size_t sz) {
  const char* p = tdcr_ynode_path(n);
  if (!*p) return "";
  snprintf(buf, sz, "%s: ", p);
  return buf;
}

/* How a node looks, for "got ...": a quoted scalar, "null", "a list" */
static const char* show(const tdcr_ynode* n, char* buf, size_t sz) {
  switch (tdcr_ynode_kind(n)) {
    case TDCR_YSEQUENCE:
      return "a list";
    case TDCR_YMAPPING:
      return "a mapping";
    default:
      break;
  }
  const char* t = tdcr_ynode_text(n);
  if (tdcr_ynode_is_null(n)) return *t ? "null" : "an empty value";
  const char* kind = tdcr_ynode_quoted(n) ? "a quoted string " : "";
  if (strlen(t) > SHOW_MAX)
    snprintf(buf, sz, "%s\"%.*s...\"", kind, SHOW_MAX, t);
  else
    snprintf(buf, sz, "%s\"%s\"", kind, t);
  return buf;
}

/* "FILE:LINE:COL: PATH: expected WHAT, got SHOWN" */
static tdcr_status expected(const tdcr_ynode* n, tdcr_status s, const char* what, char* err,
                            size_t err_sz) {
  char p[256], g[SHOW_MAX + 32];
  return tdcr_ynode_error(n, s, err, err_sz, "%sexpected %s, got %s", pre(n, p, sizeof p), what,
                          show(n, g, sizeof g));
}

/* same for a number out of range, shown as written */
static tdcr_status out_of_range(const tdcr_ynode* n, const char* what, char* err, size_t err_sz) {
  char p[256];
  return tdcr_ynode_error(n, TDCR_EINVAL, err, err_sz, "%sexpected %s, got %s", pre(n, p, sizeof p),
                          what, tdcr_ynode_text(n));
}

static int match(const char* t, const char* a, const char* b, const char* c) {
  return !strcmp(t, a) || !strcmp(t, b) || !strcmp(t, c);
}

static const char* digits(const char* s) {
  while (*s >= '0' && *s <= '9') s++;
  return s;
}

/* YAML 1.2 core float or int: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?,
 * [-+]?.inf, .nan. Returns 0 and *v on success, -1 if t is not a number. */
static int parse_number(const char* t, double* v) {
  const char* s = t;
  int neg = *s == '-';
  if (*s == '-' || *s == '+') s++;
  if (match(s, ".inf", ".Inf", ".INF")) {
    *v = neg ? -HUGE_VAL : HUGE_VAL;
    return 0;
  }
  if (s == t && match(s, ".nan", ".NaN", ".NAN")) {
    *v = nan("");
    return 0;
  }
  const char* d = digits(s);
  int mant = d > s;
  if (*d == '.') {
    const char* f = digits(d + 1);
    mant = mant || f > d + 1;
    d = f;
  }
  if (!mant) return -1;
  if (*d == 'e' || *d == 'E') {
    const char* e = d + 1;
    if (*e == '-' || *e == '+') e++;
    d = digits(e);
    if (d == e) return -1;
  }
  if (*d) return -1;
  char buf[128];
  size_t len = strlen(t);
  if (len >= sizeof buf) return -1;
  memcpy(buf, t, len + 1);
  char dp = *localeconv()->decimal_point;
  char* dot = strchr(buf, '.');
  if (dot && dp) *dot = dp;
  *v = strtod(buf, NULL); /* overflow gives +-HUGE_VAL: reported as not finite */
  return 0;
}

/* [-+]?[0-9]+ fitting an int */
static int parse_int(const char* t, int* v) {
  const char* s = t;
  if (*s == '-' || *s == '+') s++;
  const char* d = digits(s);
  if (d == s || *d) return -1;
  errno = 0;
  long x = strtol(t, NULL, 10);
  if (errno == ERANGE || x < INT_MIN || x > INT_MAX) return -1;
  *v = (int)x;
  return 0;
}

static int in_range(double x, const tdcr_yrange* r) {
  int lo_ok = (r->open & TDCR_YOPEN_LO) ? x > r->lo : x >= r->lo;
  int hi_ok = (r->open & TDCR_YOPEN_HI) ? x < r->hi : x <= r->hi;
  return lo_ok && hi_ok;
}

/* "a number > 0", "a number in [0, 0.5)" */
static void range_text(const tdcr_yrange* r, char* buf, size_t sz) {
  int has_lo = r->lo > -HUGE_VAL, has_hi = r->hi < HUGE_VAL;
  if (has_lo && has_hi)
    snprintf(buf, sz, "a number in %c%g, %g%c", (r->open & TDCR_YOPEN_LO) ? '(' : '[', r->lo, r->hi,
             (r->open & TDCR_YOPEN_HI) ? ')' : ']');
  else if (has_lo)
    snprintf(buf, sz, "a number %s %g", (r->open & TDCR_YOPEN_LO) ? ">" : ">=", r->lo);
  else if (has_hi)
    snprintf(buf, sz, "a number %s %g", (r->open & TDCR_YOPEN_HI) ? "<" : "<=", r->hi);
  else
    snprintf(buf, sz, "a finite number");
}

/* ------------------------------------------------------------ scalars */

/* text of a plain, non-null scalar, else NULL */
static const char* plain_text(const tdcr_ynode* n) {
  if (tdcr_ynode_kind(n) != TDCR_YSCALAR || tdcr_ynode_quoted(n) || tdcr_ynode_is_null(n))
    return NULL;
  return tdcr_ynode_text(n);
}

tdcr_status tdcr_ynode_double(const tdcr_ynode* n, const tdcr_yrange* range, double* out, char* err,
                              size_t err_sz) {
  double v = 0.0;
  const char* t = plain_text(n);
  if (!t || parse_number(t, &v)) return expected(n, TDCR_EPARSE, "a finite number", err, err_sz);
  if (!isfinite(v)) return expected(n, TDCR_EINVAL, "a finite number", err, err_sz);
  if (range && !in_range(v, range)) {
    char what[96];
    range_text(range, what, sizeof what);
    return out_of_range(n, what, err, err_sz);
  }
  *out = v;
  return TDCR_OK;
}

tdcr_status tdcr_ynode_int(const tdcr_ynode* n, int lo, int hi, int* out, char* err,
                           size_t err_sz) {
  int v = 0;
  const char* t = plain_text(n);
  if (!t || parse_int(t, &v)) return expected(n, TDCR_EPARSE, "an integer", err, err_sz);
  if (v < lo || v > hi) {
    char what[64];
    if (lo > INT_MIN && hi < INT_MAX)
      snprintf(what, sizeof what, "an integer in %d..%d", lo, hi);
    else if (lo > INT_MIN)
      snprintf(what, sizeof what, "an integer >= %d", lo);
    else
      snprintf(what, sizeof what, "an integer <= %d", hi);
    return out_of_range(n, what, err, err_sz);
  }
  *out = v;
  return TDCR_OK;
}

tdcr_status tdcr_ynode_bool(const tdcr_ynode* n, int* out, char* err, size_t err_sz) {
  const char* t = plain_text(n);
  if (t && match(t, "true", "True", "TRUE")) {
    *out = 1;
    return TDCR_OK;
  }
  if (t && match(t, "false", "False", "FALSE")) {
    *out = 0;
    return TDCR_OK;
  }
  return expected(n, TDCR_EPARSE, "true or false", err, err_sz);
}

tdcr_status tdcr_ynode_string(const tdcr_ynode* n, const char** out, char* err, size_t err_sz) {
  if (tdcr_ynode_kind(n) != TDCR_YSCALAR || tdcr_ynode_is_null(n))
    return expected(n, TDCR_EPARSE, "a string", err, err_sz);
  *out = tdcr_ynode_text(n);
  return TDCR_OK;
}

/* -------------------------------------------------------------- lists */

/* "a list of 3 numbers", "a list of 1 to 16 integers" */
static tdcr_status bad_count(const tdcr_ynode* n, int lo, int hi, const char* what, char* err,
                             size_t err_sz) {
  char w[96], p[256], g[SHOW_MAX + 32];
  if (lo == hi)
    snprintf(w, sizeof w, "a list of %d %s", lo, what);
  else
    snprintf(w, sizeof w, "a list of %d to %d %s", lo, hi, what);
  if (tdcr_ynode_kind(n) != TDCR_YSEQUENCE) return expected(n, TDCR_EPARSE, w, err, err_sz);
  int k = tdcr_ynode_size(n);
  if (k)
    snprintf(g, sizeof g, "a list of %d", k);
  else
    snprintf(g, sizeof g, "an empty list");
  return tdcr_ynode_error(n, TDCR_EPARSE, err, err_sz, "%sexpected %s, got %s", pre(n, p, sizeof p),
                          w, g);
}

tdcr_status tdcr_ynode_doubles(const tdcr_ynode* n, int min_count, int max_count,
                               const tdcr_yrange* range, double* out, int* n_out, char* err,
                               size_t err_sz) {
  int k = tdcr_ynode_size(n);
  if (tdcr_ynode_kind(n) != TDCR_YSEQUENCE || k < min_count || k > max_count)
    return bad_count(n, min_count, max_count, "numbers", err, err_sz);
  for (int i = 0; i < k; i++) {
    tdcr_status st = tdcr_ynode_double(tdcr_ynode_item(n, i), range, &out[i], err, err_sz);
    if (st) return st;
  }
  if (n_out) *n_out = k;
  return TDCR_OK;
}

tdcr_status tdcr_ynode_ints(const tdcr_ynode* n, int min_count, int max_count, int lo, int hi,
                            int* out, int* n_out, char* err, size_t err_sz) {
  int k = tdcr_ynode_size(n);
  if (tdcr_ynode_kind(n) != TDCR_YSEQUENCE || k < min_count || k > max_count)
    return bad_count(n, min_count, max_count, "integers", err, err_sz);
  for (int i = 0; i < k; i++) {
    tdcr_status st = tdcr_ynode_int(tdcr_ynode_item(n, i), lo, hi, &out[i], err, err_sz);
    if (st) return st;
  }
  if (n_out) *n_out = k;
  return TDCR_OK;
}

/* ----------------------------------------------------------- mappings */

static const char* kind_name(tdcr_ykind k) {
  return k == TDCR_YSCALAR ? "a scalar" : k == TDCR_YSEQUENCE ? "a list" : "a mapping";
}

tdcr_status tdcr_ynode_expect(const tdcr_ynode* n, tdcr_ykind kind, char* err, size_t err_sz) {
  if (tdcr_ynode_kind(n) == kind) return TDCR_OK;
  return expected(n, TDCR_EPARSE, kind_name(kind), err, err_sz);
}

tdcr_status tdcr_ymap_check_keys(const tdcr_ynode* map, const char* const* allowed, char* err,
                                 size_t err_sz) {
  tdcr_status st = tdcr_ynode_expect(map, TDCR_YMAPPING, err, err_sz);
  if (st) return st;
  for (int i = 0; i < tdcr_ynode_size(map); i++) {
    const tdcr_ynode* key = tdcr_ynode_key(map, i);
    const char* t = tdcr_ynode_text(key);
    const char* const* a = allowed;
    while (*a && strcmp(*a, t)) a++;
    if (*a) continue;
    char list[512] = "";
    size_t len = 0;
    for (a = allowed; *a && len < sizeof list; a++)
      len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", a == allowed ? "" : ", ", *a);
    /* the nearest allowed key, for every file kind at once */
    const char* near = tdcr_nearest_word(t, allowed, -1);
    char hint[TDCR_SUGGEST_MAX_LEN + 32] = "";
    if (near) snprintf(hint, sizeof hint, "; did you mean '%s'?", near);
    const char* where = tdcr_ynode_path(map);
    if (!*where)
      return tdcr_ynode_error(key, TDCR_EPARSE, err, err_sz,
                              "unknown top-level key '%s' (allowed: %s)%s", t, list, hint);
    return tdcr_ynode_error(key, TDCR_EPARSE, err, err_sz, "unknown key '%s' in %s (allowed: %s)%s",
                            t, where, list, hint);
  }
  return TDCR_OK;
}

tdcr_status tdcr_ymap_missing(const tdcr_ynode* map, const char* key, char* err, size_t err_sz) {
  if (!*tdcr_ynode_path(map))
    return tdcr_ynode_error(map, TDCR_EPARSE, err, err_sz, "missing top-level key '%s'", key);
  return tdcr_ynode_error(map, TDCR_EPARSE, err, err_sz, "%s: missing key '%s'",
                          tdcr_ynode_path(map), key);
}

/* ------------------------------------------- shared with the loaders */

tdcr_status model_ymap_double(const tdcr_ynode* map, const char* key, int required,
                              const tdcr_yrange* range, double* out, char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(map, key);
  if (!v) return required ? tdcr_ymap_missing(map, key, err, err_sz) : TDCR_OK;
  return tdcr_ynode_double(v, range, out, err, err_sz);
}

tdcr_status model_ymap_int(const tdcr_ynode* map, const char* key, int required, int lo, int hi,
                           int* out, char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(map, key);
  if (!v) return required ? tdcr_ymap_missing(map, key, err, err_sz) : TDCR_OK;
  return tdcr_ynode_int(v, lo, hi, out, err, err_sz);
}

tdcr_status model_ymap_one_of(const tdcr_ynode* map, const char* a, const char* b, int required,
                              const tdcr_ynode** na, const tdcr_ynode** nb, char* err,
                              size_t err_sz) {
  *na = tdcr_ynode_get(map, a);
  *nb = tdcr_ynode_get(map, b);
  char p[256];
  if (*na && *nb)
    return tdcr_ynode_error(*nb, TDCR_EPARSE, err, err_sz, "%sgive either '%s' or '%s', not both",
                            pre(*nb, p, sizeof p), a, b);
  if (required && !*na && !*nb) {
    const char* where = tdcr_ynode_path(map);
    return tdcr_ynode_error(map, TDCR_EPARSE, err, err_sz, "%s%smissing key '%s' (or '%s')", where,
                            *where ? ": " : "", a, b);
  }
  return TDCR_OK;
}

tdcr_status model_ymap_sub(const tdcr_ynode* map, const char* key, int required,
                           const char* const* allowed, const tdcr_ynode** out, char* err,
                           size_t err_sz) {
  *out = tdcr_ynode_get(map, key);
  if (!*out) return required ? tdcr_ymap_missing(map, key, err, err_sz) : TDCR_OK;
  return tdcr_ymap_check_keys(*out, allowed, err, err_sz);
}
