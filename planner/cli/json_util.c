/* json_util.c: the small jansson builders every report of the CLI uses.
 * Builders return a new reference or NULL; cli_put steals its value and
 * returns 1 on failure, so a part is built as `bad |= cli_put(...)` and
 * finished by cli_done. Non-finite numbers are written as null. */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_internal.h"

int cli_put(json_t* o, const char* key, json_t* v) {
  return json_object_set_new(o, key, v) != 0;
}

json_t* cli_num(double x) {
  return isfinite(x) ? json_real(x) : json_null();
}

/* a value within rounding noise is never shown as a number (issue 13) */
json_t* cli_cmi_num(double x, int below_floor) {
  return below_floor ? json_null() : cli_num(x);
}

int cli_put_cmi_floor(json_t* o, const tdcr_cmi* m) {
  if (!m->has_floor) return 0;
  int bad = cli_put(o, "cmi6_below_floor", json_boolean(m->below_floor6));
  bad |= cli_put(o, "cmi6_floor", cli_num(m->cmi6_floor));
  bad |= cli_put(o, "cmi3_below_floor", json_boolean(m->below_floor3));
  bad |= cli_put(o, "cmi3_floor", cli_num(m->cmi3_floor));
  return bad;
}

/* A string that is not valid UTF-8 (a path, say) is written with '?' for
 * its non-ASCII bytes rather than dropped. */
json_t* cli_str(const char* s) {
  if (!s) return json_null();
  json_t* v = json_string(s);
  if (v) return v;
  char* copy = strdup(s);
  if (!copy) return NULL;
  for (char* c = copy; *c; c++)
    if ((unsigned char)*c >= 0x80) *c = '?';
  v = json_string(copy);
  free(copy);
  return v;
}

json_t* cli_vec(const double* x, int n) {
  json_t* a = json_array();
  for (int i = 0; a && i < n; i++) {
    if (json_array_append_new(a, cli_num(x[i])) != 0) {
      json_decref(a);
      return NULL;
    }
  }
  return a;
}

json_t* cli_mat(const double* m, int rows, int cols) {
  json_t* a = json_array();
  for (int i = 0; a && i < rows; i++) {
    if (json_array_append_new(a, cli_vec(m + cols * i, cols)) != 0) {
      json_decref(a);
      return NULL;
    }
  }
  return a;
}

json_t* cli_done(json_t* o, int bad) {
  if (o && !bad) return o;
  json_decref(o);
  return NULL;
}
