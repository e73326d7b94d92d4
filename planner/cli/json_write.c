/* json_write.c: the JSON text of a report tree. The layout is jansson's
 * json_dumpf(JSON_INDENT(2)) byte for byte (tests/planner/cli/cli_json_check.c
 * compares them), but a real is the shortest decimal that reads back to the
 * same double (numfmt.c: 0.24, not jansson's 0.23999999999999999), in
 * jansson's style: always a '.' or an exponent, so a reader keeps it a real,
 * and the exponent without '+' or leading zeros (1e-5, 1e20). Strings go
 * through jansson's own encoder, so there is no hand-written escaping. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_internal.h"

void cli_json_real(char* buf, size_t sz, double x) {
  cli_shortest(buf, sz, x);
  char* e = strchr(buf, 'e');
  if (!e) {
    if (!strchr(buf, '.') && strlen(buf) + 3 <= sz) strcat(buf, ".0");
    return;
  }
  char* to = e + 1; /* where the exponent's digits go: after a '-', over a '+' */
  const char* from = e + 1;
  if (*from == '-') {
    to++;
    from++;
  } else if (*from == '+') {
    from++;
  }
  while (from[0] == '0' && from[1]) from++;
  memmove(to, from, strlen(from) + 1);
}

/* The text is made in memory and written with one fwrite: stdio's calls,
 * one per key, comma and indent, were a sixth of lockplan serve's CPU per
 * answer. */
typedef struct text {
  char* p;
  size_t n, cap;
} text;

/* room for n more bytes; -1 on no memory */
static int room(text* t, size_t n) {
  if (t->n + n <= t->cap) return 0;
  size_t cap = t->cap ? 2 * t->cap : 4096;
  while (cap < t->n + n) cap *= 2;
  char* p = realloc(t->p, cap);
  if (!p) return -1;
  t->p = p;
  t->cap = cap;
  return 0;
}

static int put(text* t, const char* s, size_t n) {
  if (room(t, n) != 0) return -1;
  memcpy(t->p + t->n, s, n);
  t->n += n;
  return 0;
}

static int put_c(text* t, char c) {
  return put(t, &c, 1);
}

static int put_s(text* t, const char* s) {
  return put(t, s, strlen(s));
}

/* jansson's own text of a scalar (strings, integers, true, false, null) */
static int put_json(text* t, const json_t* v) {
  size_t avail = t->cap - t->n;
  size_t need = json_dumpb(v, t->p ? t->p + t->n : NULL, avail, JSON_ENCODE_ANY);
  if (need == 0) return -1;
  if (need > avail) {
    if (room(t, need) != 0) return -1;
    if (json_dumpb(v, t->p + t->n, need, JSON_ENCODE_ANY) != need) return -1;
  }
  t->n += need;
  return 0;
}

/* our own keys are identifiers and need no escaping; any other goes
 * through the encoder */
static int write_key(text* t, const char* key) {
  int plain = 1;
  for (const char* c = key; plain && *c; c++)
    plain = *c == '_' || (*c >= '0' && *c <= '9') || (*c >= 'A' && *c <= 'Z') ||
            (*c >= 'a' && *c <= 'z');
  if (plain) return put_c(t, '"') || put_s(t, key) || put(t, "\": ", 3) ? -1 : 0;
  json_t* k = cli_str(key);
  int rc = !k || put_json(t, k) != 0 ? -1 : 0;
  json_decref(k);
  return rc == 0 && put(t, ": ", 2) == 0 ? 0 : -1;
}

static int write_value(text* t, const json_t* v, int depth, int base);

/* a line break and the indent of depth, base spaces further in */
static int newline(text* t, int depth, int base) {
  size_t n = 1 + (size_t)(2 * depth + base);
  if (room(t, n) != 0) return -1;
  t->p[t->n] = '\n';
  memset(t->p + t->n + 1, ' ', n - 1);
  t->n += n;
  return 0;
}

static int write_object(text* t, const json_t* v, int depth, int base) {
  if (json_object_size(v) == 0) return put(t, "{}", 2);
  const char* key;
  json_t* item;
  size_t i = 0, n = json_object_size(v);
  if (put_c(t, '{')) return -1;
  json_object_foreach((json_t*)v, key, item) {
    if (newline(t, depth + 1, base) || write_key(t, key) || write_value(t, item, depth + 1, base))
      return -1;
    if (++i < n && put_c(t, ',')) return -1;
  }
  if (newline(t, depth, base)) return -1;
  return put_c(t, '}');
}

static int write_array(text* t, const json_t* v, int depth, int base) {
  size_t n = json_array_size(v);
  if (n == 0) return put(t, "[]", 2);
  if (put_c(t, '[')) return -1;
  for (size_t i = 0; i < n; i++) {
    if (newline(t, depth + 1, base) || write_value(t, json_array_get(v, i), depth + 1, base))
      return -1;
    if (i + 1 < n && put_c(t, ',')) return -1;
  }
  if (newline(t, depth, base)) return -1;
  return put_c(t, ']');
}

static int write_value(text* t, const json_t* v, int depth, int base) {
  char buf[40];
  switch (json_typeof(v)) {
    case JSON_OBJECT:
      return write_object(t, v, depth, base);
    case JSON_ARRAY:
      return write_array(t, v, depth, base);
    case JSON_REAL:
      cli_json_real(buf, sizeof buf, json_real_value(v));
      return put_s(t, buf);
    default: /* strings, integers, true, false, null: jansson's own text */
      return put_json(t, v);
  }
}

int cli_json_write_indent(FILE* f, const json_t* v, int indent) {
  text t = {NULL, 0, 0};
  int rc = write_value(&t, v, 0, indent);
  if (rc != 0)
    errno = ENOMEM; /* only memory can fail in there */
  else if (t.n > 0 && fwrite(t.p, 1, t.n, f) != t.n)
    rc = -1; /* errno from the stream */
  free(t.p);
  return rc;
}

int cli_json_write(FILE* f, const json_t* v) {
  return cli_json_write_indent(f, v, 0);
}
