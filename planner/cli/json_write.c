/* json_write.c: the JSON text of a report tree. The layout is jansson's
 * json_dumpf(JSON_INDENT(2)) byte for byte (tests/planner/cli/cli_json_check.c
 * compares them), but a real is the shortest decimal that reads back to the
 * same double (numfmt.c: 0.24, not jansson's 0.23999999999999999), in
 * jansson's style: always a '.' or an exponent, so a reader keeps it a real,
 * and the exponent without '+' or leading zeros (1e-5, 1e20). Strings go
 * through jansson's own encoder, so there is no hand-written escaping. */
#include <stdio.h>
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

/* our own keys are identifiers and need no escaping; any other goes
 * through the encoder */
static int write_key(FILE* f, const char* key) {
  int plain = 1;
  for (const char* c = key; plain && *c; c++)
    plain = *c == '_' || (*c >= '0' && *c <= '9') || (*c >= 'A' && *c <= 'Z') ||
            (*c >= 'a' && *c <= 'z');
  if (plain) return fputc('"', f) == EOF || fputs(key, f) < 0 || fputs("\": ", f) < 0 ? -1 : 0;
  json_t* k = cli_str(key);
  int rc = !k || json_dumpf(k, f, JSON_ENCODE_ANY) != 0 ? -1 : 0;
  json_decref(k);
  return rc == 0 && fputs(": ", f) >= 0 ? 0 : -1;
}

static int write_value(FILE* f, const json_t* v, int depth, int base);

/* n spaces; fwrite, not fprintf's "%*s" (which was a quarter of lockplan
 * serve's CPU per answer once the numbers were fast) */
static int spaces(FILE* f, int n) {
  static const char sp[] = "                                ";
  while (n > 0) {
    size_t len = n < (int)sizeof sp - 1 ? (size_t)n : sizeof sp - 1;
    if (fwrite(sp, 1, len, f) != len) return -1;
    n -= (int)len;
  }
  return 0;
}

/* a line break and the indent of depth, base spaces further in */
static int newline(FILE* f, int depth, int base) {
  return fputc('\n', f) == EOF || spaces(f, 2 * depth + base) != 0 ? -1 : 0;
}

static int write_object(FILE* f, const json_t* v, int depth, int base) {
  if (json_object_size(v) == 0) return fputs("{}", f) < 0 ? -1 : 0;
  const char* key;
  json_t* item;
  size_t i = 0, n = json_object_size(v);
  if (fputc('{', f) == EOF) return -1;
  json_object_foreach((json_t*)v, key, item) {
    if (newline(f, depth + 1, base) || write_key(f, key) || write_value(f, item, depth + 1, base))
      return -1;
    if (++i < n && fputc(',', f) == EOF) return -1;
  }
  if (newline(f, depth, base)) return -1;
  return fputc('}', f) == EOF ? -1 : 0;
}

static int write_array(FILE* f, const json_t* v, int depth, int base) {
  size_t n = json_array_size(v);
  if (n == 0) return fputs("[]", f) < 0 ? -1 : 0;
  if (fputc('[', f) == EOF) return -1;
  for (size_t i = 0; i < n; i++) {
    if (newline(f, depth + 1, base) || write_value(f, json_array_get(v, i), depth + 1, base))
      return -1;
    if (i + 1 < n && fputc(',', f) == EOF) return -1;
  }
  if (newline(f, depth, base)) return -1;
  return fputc(']', f) == EOF ? -1 : 0;
}

static int write_value(FILE* f, const json_t* v, int depth, int base) {
  char buf[40];
  switch (json_typeof(v)) {
    case JSON_OBJECT:
      return write_object(f, v, depth, base);
    case JSON_ARRAY:
      return write_array(f, v, depth, base);
    case JSON_REAL:
      cli_json_real(buf, sizeof buf, json_real_value(v));
      return fputs(buf, f) < 0 ? -1 : 0;
    default: /* strings, integers, true, false, null: jansson's own text */
      return json_dumpf(v, f, JSON_ENCODE_ANY) != 0 ? -1 : 0;
  }
}

int cli_json_write(FILE* f, const json_t* v) {
  return write_value(f, v, 0, 0);
}

int cli_json_write_indent(FILE* f, const json_t* v, int indent) {
  return write_value(f, v, 0, indent);
}
