/* request.c: a request's document, in memory: the same documents as the
 * files (sequences, goals), in JSON or YAML, and the answers' JSON.
 *
 * A body sent as application/json is checked with jansson first, so a
 * malformed JSON document is reported at jansson's line and column; the
 * text is then read by the YAML layer (model/tdcr_yaml.h; JSON is YAML's
 * flow style), whose messages carry line, column and key path like a
 * file's. Messages name the document "request".
 *
 * robot: is the name of a robot of --robots DIR or an inline mapping
 * holding what a robot file holds (robot:, name, description). Anything
 * that looks like a path (a '/', a '\', a leading '.' or '~', a .yaml or
 * .yml ending) is refused with 400, so a request never makes the server
 * open a file; another unknown name is 404.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "serve_internal.h"

/* ---------------------------------------------------------------- answers */

int serve_reply_json(serve_reply* out, int status, json_t* v) {
  char* buf = NULL;
  size_t len = 0;
  FILE* f = v ? open_memstream(&buf, &len) : NULL;
  int bad = !f;
  if (f) {
    bad = cli_json_write(f, v) != 0 || fputc('\n', f) == EOF;
    bad |= fclose(f) != 0;
  }
  json_decref(v);
  if (bad) {
    free(buf);
    serve_reply_error(out, 500, "out of memory");
    return -1;
  }
  out->status = status;
  out->type = "application/json";
  out->body = buf;
  out->len = len;
  return 0;
}

void serve_reply_error(serve_reply* out, int status, const char* msg) {
  json_t* o = json_object();
  if (o && json_object_set_new(o, "error", json_string(msg ? msg : "error")) == 0 &&
      status != 500) {
    serve_reply_json(out, status, o);
    return;
  }
  json_decref(o);
  static const char OOM[] = "{\n  \"error\": \"out of memory\"\n}\n";
  out->status = 500;
  out->type = "application/json";
  out->body = strdup(OOM);
  out->len = out->body ? sizeof OOM - 1 : 0;
}

void serve_reply_located(serve_reply* out, int status, const char* err) {
  /* "request:LINE:COL: KEY: message" or "request:LINE:COL: message" */
  long line = 0, col = 0;
  const char* rest = err;
  const char* c = strchr(err, ':');
  if (c) {
    char* end;
    line = strtol(c + 1, &end, 10);
    if (end > c + 1 && *end == ':') {
      char* end2;
      col = strtol(end + 1, &end2, 10);
      if (end2 > end + 1 && *end2 == ':') {
        rest = end2 + 1;
      } else {
        col = 0;
        rest = end + 1;
      }
    } else {
      line = 0;
    }
    while (*rest == ' ') rest++;
  }
  char key[256] = "";
  const char* sep = strstr(rest, ": ");
  if (sep && (size_t)(sep - rest) < sizeof key && !memchr(rest, ' ', (size_t)(sep - rest))) {
    memcpy(key, rest, (size_t)(sep - rest));
    key[sep - rest] = '\0';
  }
  /* "unknown key 'X' in PATH": the key is PATH.X */
  const char* uk = strstr(rest, "unknown key '");
  if (!key[0] && uk) {
    const char* q = strchr(uk + 13, '\'');
    const char* in = q ? strstr(q, "' in ") : NULL;
    if (q && in == q) {
      const char* path = in + 5;
      size_t np = strcspn(path, " ("), nk = (size_t)(q - (uk + 13));
      if (np + nk + 2 < sizeof key)
        snprintf(key, sizeof key, "%.*s.%.*s", (int)np, path, (int)nk, uk + 13);
    }
  }
  json_t* o = json_object();
  json_t* where = json_object();
  int bad = !o || !where;
  bad |= cli_put(o, "error", json_string(err));
  bad |= cli_put(where, "line", line > 0 ? json_integer(line) : json_null());
  bad |= cli_put(where, "column", col > 0 ? json_integer(col) : json_null());
  bad |= cli_put(where, "key", key[0] ? json_string(key) : json_null());
  bad |= cli_put(o, "where", where);
  if (bad) {
    json_decref(o);
    serve_reply_error(out, 500, "out of memory");
    return;
  }
  serve_reply_json(out, status, o);
}

/* ---------------------------------------------------------------- documents */

static int looks_like_path(const char* s) {
  size_t n = strlen(s);
  return strchr(s, '/') || strchr(s, '\\') || s[0] == '.' || s[0] == '~' ||
         (n > 5 && strcmp(s + n - 5, ".yaml") == 0) || (n > 4 && strcmp(s + n - 4, ".yml") == 0);
}

/* 404 {error, robots: [names]} */
static void unknown_robot(serve_reply* out, const serve_robots* set, const char* name) {
  char msg[512];
  snprintf(msg, sizeof msg, "unknown robot '%.200s' (GET /v1/robots lists them)", name);
  json_t* o = json_object();
  json_t* names = json_array();
  int bad = !o || !names;
  for (int i = 0; !bad && set && i < set->n; i++)
    bad |= json_array_append_new(names, json_string(set->name[i])) != 0;
  bad |= cli_put(o, "error", json_string(msg));
  bad |= cli_put(o, "robots", names);
  if (bad) {
    json_decref(o);
    serve_reply_error(out, 500, "out of memory");
    return;
  }
  serve_reply_json(out, 404, o);
}

static int robot_of(serve_doc* d, int need_robot, serve_reply* out) {
  char err[1024] = "";
  const tdcr_ynode* root = tdcr_ydoc_root(d->doc);
  if (tdcr_ynode_expect(root, TDCR_YMAPPING, err, sizeof err)) {
    serve_reply_located(out, 400, err);
    return -1;
  }
  const tdcr_ynode* v = tdcr_ynode_get(root, "robot");
  if (!v) {
    if (!need_robot) return 0;
    tdcr_ymap_missing(root, "robot", err, sizeof err);
    serve_reply_located(out, 400, err);
    return -1;
  }
  if (tdcr_ynode_kind(v) == TDCR_YMAPPING) {
    if (!(d->inline_bot = tdcr_robot_from_ynode(v, "request", err, sizeof err))) {
      serve_reply_located(out, 400, err);
      return -1;
    }
    d->robot = d->inline_bot;
    snprintf(d->robot_label, sizeof d->robot_label, "inline");
    return 0;
  }
  const char* name = NULL;
  if (tdcr_ynode_string(v, &name, err, sizeof err)) {
    serve_reply_located(out, 400, err);
    return -1;
  }
  if (looks_like_path(name)) {
    tdcr_ynode_error(v, TDCR_EPARSE, err, sizeof err,
                     "robot: '%.200s' looks like a path: the server reads no file; give the name "
                     "of a loaded robot (GET /v1/robots) or an inline robot mapping",
                     name);
    serve_reply_located(out, 400, err);
    return -1;
  }
  d->set = serve_robots_get();
  d->robot_index = serve_robots_find(d->set, name);
  if (d->robot_index < 0) {
    unknown_robot(out, d->set, name);
    return -1;
  }
  d->robot = d->set->robot[d->robot_index];
  snprintf(d->robot_label, sizeof d->robot_label, "%s", name);
  return 0;
}

int serve_doc_open(serve_doc* d, const char* body, size_t len, int json, int need_robot,
                   serve_reply* out) {
  memset(d, 0, sizeof *d);
  d->robot_index = -1;
  if (len == 0) {
    serve_reply_error(out, 400, "empty request body: send a document (JSON or YAML)");
    return -1;
  }
  if (memchr(body, '\0', len)) {
    serve_reply_error(out, 400, "the request body holds a NUL byte");
    return -1;
  }
  if (json) {
    json_error_t je;
    json_t* v = json_loadb(body, len, JSON_REJECT_DUPLICATES, &je);
    if (!v) {
      char err[512];
      snprintf(err, sizeof err, "request:%d:%d: %s", je.line > 0 ? je.line : 1,
               je.column > 0 ? je.column : 1, je.text);
      serve_reply_located(out, 400, err);
      return -1;
    }
    json_decref(v);
  }
  if (!(d->text = malloc(len + 1))) {
    serve_reply_error(out, 500, "out of memory");
    return -1;
  }
  memcpy(d->text, body, len);
  d->text[len] = '\0';
  char err[1024] = "";
  tdcr_status st = tdcr_ydoc_load_string(d->text, "request", &d->doc, err, sizeof err);
  if (st == TDCR_ENOMEM) {
    serve_reply_error(out, 500, "out of memory");
    return -1;
  }
  if (st != TDCR_OK) {
    serve_reply_located(out, 400, err);
    return -1;
  }
  return robot_of(d, need_robot, out);
}

void serve_doc_close(serve_doc* d) {
  tdcr_ydoc_destroy(d->doc);
  tdcr_robot_destroy(d->inline_bot);
  serve_robots_release(d->set);
  free(d->text);
  memset(d, 0, sizeof *d);
}
