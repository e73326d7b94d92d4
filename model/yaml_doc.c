/* yaml_doc.c: a small YAML document tree built from libyaml's event API.
 *
 * Invariants kept by the builder:
 * - every node has its 1-based line:column (libyaml marks are 0-based) and
 *   its key path ("robot.tendons.angles_deg[2]", list items counted from 1);
 * - mapping keys are scalars and unique within their mapping (libyaml
 *   accepts duplicates silently; we report the second one);
 * - no anchors, aliases or tags, so the tree shares no nodes;
 * - every event is deleted right after the data kept from it is copied, on
 *   every path, errors included (parse_node deletes the event it is given);
 * - the limits of tdcr_yopts hold while the tree grows: a limited list is
 *   refused at its first item past the limit, the bytes read (through our
 *   read handler) and the bytes the tree allocates are counted against one
 *   budget each, a mapping has at most TDCR_YDOC_MAX_KEYS keys (its
 *   duplicate check is quadratic) and the deadline is checked every 1024
 *   events and every block read, so any input is refused in bounded time
 *   and memory.
 * Readers of typed values (numbers, integers, booleans) follow the YAML 1.2
 * core schema and accept plain (unquoted) scalars only.
 */
#define _POSIX_C_SOURCE 200809L /* fileno */

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <yaml.h>

#include "tdcr_clock.h"
#include "tdcr_yaml.h"
#include "yaml_internal.h"

#define MAX_DEPTH 64 /* nesting limit: the builder recurses once per level */

struct tdcr_ynode {
  tdcr_ykind kind;
  int line, col;     /* 1-based */
  int plain;         /* scalar written without quotes */
  char* text;        /* scalar text, NUL-terminated; NULL for collections */
  char* path;        /* key path, "" for the root */
  const char* file;  /* document name, owned by the document */
  int n, cap;        /* items or pairs */
  tdcr_ynode** item; /* list items or mapping values (n) */
  tdcr_ynode** key;  /* mapping keys (n); NULL for lists */
};

struct tdcr_ydoc {
  char* name;
  tdcr_ynode* root;
};

enum { STOP_NONE = 0, STOP_BYTES, STOP_TIME, STOP_IO };

typedef struct builder {
  yaml_parser_t parser;
  const char* file;
  char* err;
  size_t err_sz;
  const tdcr_yopts* o;
  FILE* f;         /* input file, or NULL for str */
  const char* str; /* input string */
  size_t str_len, str_pos;
  double read;  /* bytes read so far */
  double bytes; /* bytes the tree holds (estimated malloc sizes) */
  long events;
  int stop;  /* why the read handler stopped (STOP_*) */
  double t0; /* tdcr_clock_s() at the start */
} builder;

#define MALLOC_OVERHEAD 16.0 /* bytes glibc adds to an allocation, about */

/* ------------------------------------------------------------ helpers */

/* "FILE:LINE:COL: message" */
#if defined(__GNUC__)
__attribute__((format(printf, 7, 8)))
#endif
static tdcr_status
fail_at(tdcr_status s, char* err, size_t err_sz, const char* file, int line, int col,
        const char* fmt, ...) {
  if (!err || err_sz == 0) return s;
  int k = snprintf(err, err_sz, "%s:%d:%d: ", file, line, col);
  if (k >= 0 && (size_t)k < err_sz) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err + k, err_sz - (size_t)k, fmt, ap);
    va_end(ap);
  }
  return s;
}

static tdcr_status bfail(builder* b, tdcr_status s, yaml_mark_t m, const char* what) {
  return fail_at(s, b->err, b->err_sz, b->file, (int)m.line + 1, (int)m.column + 1, "%s", what);
}

static void node_free(tdcr_ynode* n) {
  if (!n) return;
  for (int i = 0; i < n->n; i++) {
    node_free(n->item[i]);
    if (n->key) node_free(n->key[i]);
  }
  free(n->item);
  free(n->key);
  free(n->text);
  free(n->path);
  free(n);
}

/* path of a mapping value: parent.key ("key" at the root) */
static char* key_path(const char* parent, const char* key) {
  size_t lp = strlen(parent), lk = strlen(key);
  char* p = malloc(lp + lk + 2);
  if (!p) return NULL;
  if (lp) {
    memcpy(p, parent, lp);
    p[lp++] = '.';
  }
  memcpy(p + lp, key, lk + 1);
  return p;
}

/* path of a list item: parent[i], 0-based like every index in a report */
static char* item_path(const char* parent, int i) {
  size_t len = strlen(parent) + 16;
  char* p = malloc(len);
  if (p) snprintf(p, len, "%s[%d]", parent, i);
  return p;
}

static int add_child(tdcr_ynode* n, tdcr_ynode* key, tdcr_ynode* val) {
  if (n->n == n->cap) {
    int cap = n->cap ? 2 * n->cap : 4;
    tdcr_ynode** item = realloc(n->item, (size_t)cap * sizeof *item);
    if (!item) return -1;
    n->item = item;
    if (n->kind == TDCR_YMAPPING) {
      tdcr_ynode** k = realloc(n->key, (size_t)cap * sizeof *k);
      if (!k) return -1;
      n->key = k;
    }
    n->cap = cap;
  }
  n->item[n->n] = val;
  if (n->kind == TDCR_YMAPPING) n->key[n->n] = key;
  n->n++;
  return 0;
}

/* ------------------------------------------------------------ limits */

static int read_handler(void* data, unsigned char* buf, size_t size, size_t* size_read) {
  builder* b = data;
  size_t n;
  *size_read = 0;
  if (b->o->deadline > 0 && tdcr_clock_s() > b->o->deadline) {
    b->stop = STOP_TIME;
    return 0;
  }
  if (b->f) {
    n = fread(buf, 1, size, b->f);
    if (n == 0 && ferror(b->f)) {
      b->stop = STOP_IO;
      return 0;
    }
  } else {
    n = b->str_len - b->str_pos < size ? b->str_len - b->str_pos : size;
    memcpy(buf, b->str + b->str_pos, n);
    b->str_pos += n;
  }
  b->read += (double)n;
  if (b->read > b->o->max_bytes) {
    b->stop = STOP_BYTES;
    return 0;
  }
  *size_read = n;
  return 1;
}

/* "(the limit; --max-steps raises it)" */
static void raise_text(char* buf, size_t sz, const char* what) {
  if (what)
    snprintf(buf, sz, " (the limit; %s raises it)", what);
  else
    snprintf(buf, sz, " (the limit)");
}

static tdcr_status over_bytes(builder* b, yaml_mark_t m, const char* what) {
  char r[160];
  raise_text(r, sizeof r, b->o->bytes_what);
  return fail_at(TDCR_EINVAL, b->err, b->err_sz, b->file, (int)m.line + 1, (int)m.column + 1,
                 "%s exceeds %.0f MB%s", what, b->o->max_bytes / 1e6, r);
}

static tdcr_status over_time(builder* b, yaml_mark_t m) {
  return fail_at(TDCR_EINVAL, b->err, b->err_sz, b->file, (int)m.line + 1, (int)m.column + 1,
                 "reading stopped here after %.1f s: the time limit%s%s covers reading the input",
                 tdcr_clock_s() - b->t0, b->o->time_what ? " " : "",
                 b->o->time_what ? b->o->time_what : "");
}

/* Count n more bytes of tree at mark m. */
static tdcr_status charge(builder* b, double n, yaml_mark_t m) {
  b->bytes += n + MALLOC_OVERHEAD;
  if (b->bytes > b->o->max_bytes) return over_bytes(b, m, "the file's YAML tree");
  return TDCR_OK;
}

/* pattern "steps[].loads" against path "steps[12].loads" */
static int path_match(const char* pat, const char* path) {
  while (*pat) {
    if (pat[0] == '[' && pat[1] == ']') {
      if (*path++ != '[' || !(*path >= '0' && *path <= '9')) return 0;
      while (*path >= '0' && *path <= '9') path++;
      if (*path++ != ']') return 0;
      pat += 2;
    } else if (*pat++ != *path++) {
      return 0;
    }
  }
  return *path == 0;
}

static const tdcr_ylimit* find_limit(const builder* b, const char* path) {
  for (int i = 0; i < b->o->n_limit; i++)
    if (path_match(b->o->limit[i].path, path)) return &b->o->limit[i];
  return NULL;
}

/* ------------------------------------------------------------ builder */

static tdcr_status next_event(builder* b, yaml_event_t* ev) {
  if (yaml_parser_parse(&b->parser, ev)) {
    if ((++b->events & 1023) == 0 && b->o->deadline > 0 && tdcr_clock_s() > b->o->deadline) {
      yaml_mark_t m = ev->start_mark;
      yaml_event_delete(ev);
      return over_time(b, m);
    }
    return TDCR_OK;
  }
  const yaml_parser_t* p = &b->parser;
  if (b->stop == STOP_BYTES) return over_bytes(b, p->mark, "the file");
  if (b->stop == STOP_TIME) return over_time(b, p->mark);
  if (b->stop == STOP_IO)
    return fail_at(TDCR_EIO, b->err, b->err_sz, b->file, (int)p->mark.line + 1,
                   (int)p->mark.column + 1, "read error");
  if (p->error == YAML_MEMORY_ERROR) return bfail(b, TDCR_ENOMEM, p->mark, "out of memory");
  /* a reader error (bad encoding) has no problem mark, only an offset */
  yaml_mark_t m = p->error == YAML_READER_ERROR ? p->mark : p->problem_mark;
  const char* problem = p->problem ? p->problem : "unknown error";
  if (p->context)
    return fail_at(TDCR_EPARSE, b->err, b->err_sz, b->file, (int)m.line + 1, (int)m.column + 1,
                   "syntax error: %s (%s at %d:%d)", problem, p->context,
                   (int)p->context_mark.line + 1, (int)p->context_mark.column + 1);
  return fail_at(TDCR_EPARSE, b->err, b->err_sz, b->file, (int)m.line + 1, (int)m.column + 1,
                 "syntax error: %s", problem);
}

/* What an event brings that we do not support, or NULL. */
static const char* unsupported(const yaml_event_t* ev) {
  const yaml_char_t *anchor = NULL, *tag = NULL;
  switch (ev->type) {
    case YAML_ALIAS_EVENT:
      return "aliases (*name) are not supported";
    case YAML_SCALAR_EVENT:
      anchor = ev->data.scalar.anchor;
      tag = ev->data.scalar.tag;
      break;
    case YAML_SEQUENCE_START_EVENT:
      anchor = ev->data.sequence_start.anchor;
      tag = ev->data.sequence_start.tag;
      break;
    case YAML_MAPPING_START_EVENT:
      anchor = ev->data.mapping_start.anchor;
      tag = ev->data.mapping_start.tag;
      break;
    default:
      return "unexpected YAML event";
  }
  if (anchor) return "anchors (&name) are not supported";
  if (tag) return "tags (!tag) are not supported";
  return NULL;
}

static tdcr_status parse_node(builder* b, yaml_event_t* ev, const char* path, int depth,
                              tdcr_ynode** out);

/* Children of a list or mapping n, up to its end event; lim: n's limit
 * (NULL: none). */
static tdcr_status parse_children(builder* b, tdcr_ynode* n, int depth, const tdcr_ylimit* lim) {
  tdcr_status st;
  yaml_event_t ev;
  for (;;) {
    if ((st = next_event(b, &ev))) return st;
    if (ev.type == YAML_SEQUENCE_END_EVENT || ev.type == YAML_MAPPING_END_EVENT) {
      yaml_event_delete(&ev);
      return TDCR_OK;
    }
    tdcr_ynode *key = NULL, *val = NULL;
    char* path = NULL;
    if (lim && n->kind == TDCR_YSEQUENCE && n->n >= lim->max) {
      yaml_mark_t m = ev.start_mark;
      char r[160];
      yaml_event_delete(&ev);
      raise_text(r, sizeof r, lim->raise);
      return fail_at(TDCR_EINVAL, b->err, b->err_sz, b->file, (int)m.line + 1, (int)m.column + 1,
                     "%s[%d]: more than %ld %s%s", n->path, n->n, lim->max, lim->what, r);
    }
    if (n->kind == TDCR_YMAPPING && n->n >= TDCR_YDOC_MAX_KEYS) {
      yaml_mark_t m = ev.start_mark;
      yaml_event_delete(&ev);
      return fail_at(TDCR_EPARSE, b->err, b->err_sz, b->file, (int)m.line + 1, (int)m.column + 1,
                     "more than %d keys in %s", TDCR_YDOC_MAX_KEYS,
                     *n->path ? n->path : "the top-level mapping");
    }
    if (n->kind == TDCR_YSEQUENCE) {
      if (!(path = item_path(n->path, n->n))) {
        yaml_event_delete(&ev);
        return bfail(b, TDCR_ENOMEM, b->parser.mark, "out of memory");
      }
    } else {
      if (ev.type != YAML_SCALAR_EVENT && ev.type != YAML_ALIAS_EVENT) {
        yaml_mark_t m = ev.start_mark;
        yaml_event_delete(&ev);
        return bfail(b, TDCR_EPARSE, m, "mapping keys must be scalars");
      }
      if ((st = parse_node(b, &ev, n->path, depth + 1, &key))) return st;
      for (int i = 0; i < n->n; i++)
        if (strcmp(n->key[i]->text, key->text) == 0) {
          st = fail_at(TDCR_EPARSE, b->err, b->err_sz, b->file, key->line, key->col,
                       "duplicate key '%s' in %s (first at %d:%d)", key->text,
                       *n->path ? n->path : "the top-level mapping", n->key[i]->line,
                       n->key[i]->col);
          goto fail;
        }
      if (!(path = key_path(n->path, key->text))) {
        st = bfail(b, TDCR_ENOMEM, b->parser.mark, "out of memory");
        goto fail;
      }
      free(key->path);
      key->path = tdcr_strdup(path);
      if (!key->path) {
        st = bfail(b, TDCR_ENOMEM, b->parser.mark, "out of memory");
        goto fail;
      }
      if ((st = next_event(b, &ev))) goto fail;
    }
    if ((st = parse_node(b, &ev, path, depth + 1, &val))) goto fail;
    int cap = n->cap;
    if (add_child(n, key, val)) {
      st = bfail(b, TDCR_ENOMEM, b->parser.mark, "out of memory");
      goto fail;
    }
    if (n->cap != cap &&
        (st = charge(b, (double)(n->cap - cap) * sizeof *n->item * (n->key ? 2 : 1),
                     b->parser.mark)))
      return st; /* key and val belong to n now */
    free(path);
    continue;
  fail:
    node_free(key);
    node_free(val);
    free(path);
    return st;
  }
}

/* Build the node that starts with event ev (which this function deletes)
 * and everything below it. */
static tdcr_status parse_node(builder* b, yaml_event_t* ev, const char* path, int depth,
                              tdcr_ynode** out) {
  tdcr_status st = TDCR_OK;
  yaml_mark_t m = ev->start_mark;
  const char* bad = unsupported(ev);
  yaml_event_type_t type = ev->type;
  tdcr_ynode* n = calloc(1, sizeof *n);
  if (n) {
    n->line = (int)m.line + 1;
    n->col = (int)m.column + 1;
    n->file = b->file;
    n->path = tdcr_strdup(path);
  }
  if (n && n->path && !bad && type == YAML_SCALAR_EVENT) {
    n->kind = TDCR_YSCALAR;
    n->plain = ev->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
    size_t len = ev->data.scalar.length;
    if (memchr(ev->data.scalar.value, 0, len)) bad = "NUL characters in scalars are not supported";
    if ((n->text = malloc(len + 1))) {
      memcpy(n->text, ev->data.scalar.value, len);
      n->text[len] = 0;
    }
  }
  yaml_event_delete(ev);
  if (!n || !n->path || (type == YAML_SCALAR_EVENT && !bad && !n->text)) {
    st = bfail(b, TDCR_ENOMEM, m, "out of memory");
    goto fail;
  }
  if (bad) {
    st = bfail(b, TDCR_EPARSE, m, bad);
    goto fail;
  }
  if ((st = charge(b, sizeof *n + strlen(n->path) + 1 + (n->text ? strlen(n->text) + 1 : 0), m)))
    goto fail;
  if (type != YAML_SCALAR_EVENT) {
    if (depth >= MAX_DEPTH) {
      st = bfail(b, TDCR_EPARSE, m, "nesting too deep");
      goto fail;
    }
    n->kind = type == YAML_SEQUENCE_START_EVENT ? TDCR_YSEQUENCE : TDCR_YMAPPING;
    if ((st = parse_children(b, n, depth, n->kind == TDCR_YSEQUENCE ? find_limit(b, path) : NULL)))
      goto fail;
  }
  *out = n;
  return TDCR_OK;
fail:
  node_free(n);
  return st;
}

/* Expect an event of the given type, deleting it. */
static tdcr_status expect_event(builder* b, yaml_event_type_t type, const char* what) {
  yaml_event_t ev;
  tdcr_status st = next_event(b, &ev);
  if (st) return st;
  yaml_mark_t m = ev.start_mark;
  yaml_event_type_t got = ev.type;
  yaml_event_delete(&ev);
  return got == type ? TDCR_OK : bfail(b, TDCR_EPARSE, m, what);
}

/* stream-start, document-start, root, document-end, stream-end */
static tdcr_status build(builder* b, tdcr_ydoc* doc) {
  tdcr_status st;
  yaml_event_t ev;
  if ((st = expect_event(b, YAML_STREAM_START_EVENT, "expected the start of the stream")))
    return st;
  if ((st = next_event(b, &ev))) return st;
  if (ev.type != YAML_DOCUMENT_START_EVENT) {
    yaml_mark_t m = ev.start_mark;
    yaml_event_delete(&ev);
    return bfail(b, TDCR_EPARSE, m, "empty file: expected a YAML document");
  }
  yaml_event_delete(&ev);
  if ((st = next_event(b, &ev))) return st;
  if ((st = parse_node(b, &ev, "", 0, &doc->root))) return st;
  if ((st = expect_event(b, YAML_DOCUMENT_END_EVENT, "expected the end of the document")))
    return st;
  return expect_event(b, YAML_STREAM_END_EVENT, "only one YAML document per file is allowed");
}

/* Common part of the two loaders; input is a string or a FILE*. */
static tdcr_status load(const char* yaml, FILE* f, const char* name, const tdcr_yopts* o,
                        tdcr_ydoc** out, char* err, size_t err_sz) {
  tdcr_status st = TDCR_ENOMEM;
  builder b;
  tdcr_yopts def;
  int parser_ok = 0;
  if (!o) {
    tdcr_yopts_from_limits(NULL, &def);
    o = &def;
  }
  memset(&b, 0, sizeof b);
  tdcr_ydoc* doc = calloc(1, sizeof *doc);
  if (!doc || !(doc->name = tdcr_strdup(name))) goto fail;
  b.file = doc->name;
  b.err = err;
  b.err_sz = err_sz;
  b.o = o;
  b.f = f;
  b.str = yaml;
  b.str_len = yaml ? strlen(yaml) : 0;
  b.t0 = tdcr_clock_s();
  if (!yaml_parser_initialize(&b.parser)) goto fail;
  parser_ok = 1;
  yaml_parser_set_input(&b.parser, read_handler, &b);
  if ((st = build(&b, doc))) goto fail;
  yaml_parser_delete(&b.parser);
  *out = doc;
  return TDCR_OK;
fail:
  if (st == TDCR_ENOMEM && !parser_ok)
    tdcr_errf(st, err, err_sz, "%s: out of memory", name ? name : "(yaml)");
  if (parser_ok) yaml_parser_delete(&b.parser);
  tdcr_ydoc_destroy(doc);
  return st;
}

tdcr_status tdcr_ydoc_load(const char* path, tdcr_ydoc** doc, char* err, size_t err_sz) {
  return tdcr_ydoc_load_opts(path, NULL, doc, err, err_sz);
}

tdcr_status tdcr_ydoc_load_opts(const char* path, const tdcr_yopts* o, tdcr_ydoc** doc, char* err,
                                size_t err_sz) {
  *doc = NULL;
  FILE* f = fopen(path, "rb");
  if (!f) return tdcr_errf(TDCR_EIO, err, err_sz, "%s: cannot open: %s", path, strerror(errno));
  /* fopen opens a directory for reading on Linux; libyaml's read then fails
   * as a bare "input error" */
  struct stat sb;
  if (fstat(fileno(f), &sb) == 0 && S_ISDIR(sb.st_mode)) {
    fclose(f);
    return tdcr_errf(TDCR_EIO, err, err_sz, "%s: cannot open: Is a directory", path);
  }
  tdcr_status st = load(NULL, f, path, o, doc, err, err_sz);
  if (!st && ferror(f)) {
    st = tdcr_errf(TDCR_EIO, err, err_sz, "%s: read error", path);
    tdcr_ydoc_destroy(*doc);
    *doc = NULL;
  }
  fclose(f);
  return st;
}

tdcr_status tdcr_ydoc_load_string(const char* yaml, const char* name, tdcr_ydoc** doc, char* err,
                                  size_t err_sz) {
  return tdcr_ydoc_load_string_opts(yaml, name, NULL, doc, err, err_sz);
}

tdcr_status tdcr_ydoc_load_string_opts(const char* yaml, const char* name, const tdcr_yopts* o,
                                       tdcr_ydoc** doc, char* err, size_t err_sz) {
  *doc = NULL;
  return load(yaml, NULL, name ? name : "<string>", o, doc, err, err_sz);
}

void tdcr_ydoc_destroy(tdcr_ydoc* doc) {
  if (!doc) return;
  node_free(doc->root);
  free(doc->name);
  free(doc);
}

const tdcr_ynode* tdcr_ydoc_root(const tdcr_ydoc* doc) {
  return doc->root;
}

const char* tdcr_ydoc_name(const tdcr_ydoc* doc) {
  return doc->name;
}

/* ---------------------------------------------------------- accessors */

tdcr_ykind tdcr_ynode_kind(const tdcr_ynode* n) {
  return n->kind;
}

int tdcr_ynode_line(const tdcr_ynode* n) {
  return n->line;
}

int tdcr_ynode_col(const tdcr_ynode* n) {
  return n->col;
}

const char* tdcr_ynode_path(const tdcr_ynode* n) {
  return n->path;
}

const char* tdcr_ynode_text(const tdcr_ynode* n) {
  return n->text;
}

int tdcr_ynode_size(const tdcr_ynode* n) {
  return n->n;
}

const tdcr_ynode* tdcr_ynode_item(const tdcr_ynode* n, int i) {
  return n->kind != TDCR_YSCALAR && i >= 0 && i < n->n ? n->item[i] : NULL;
}

const tdcr_ynode* tdcr_ynode_key(const tdcr_ynode* n, int i) {
  return n->kind == TDCR_YMAPPING && i >= 0 && i < n->n ? n->key[i] : NULL;
}

const tdcr_ynode* tdcr_ynode_get(const tdcr_ynode* map, const char* key) {
  if (!map || map->kind != TDCR_YMAPPING) return NULL;
  for (int i = 0; i < map->n; i++)
    if (strcmp(map->key[i]->text, key) == 0) return map->item[i];
  return NULL;
}

int tdcr_ynode_is_null(const tdcr_ynode* n) {
  if (n->kind != TDCR_YSCALAR || !n->plain) return 0;
  const char* t = n->text;
  return !*t || !strcmp(t, "~") || !strcmp(t, "null") || !strcmp(t, "Null") || !strcmp(t, "NULL");
}

int tdcr_ynode_quoted(const tdcr_ynode* n) {
  return n->kind == TDCR_YSCALAR && !n->plain;
}

tdcr_status tdcr_ynode_error(const tdcr_ynode* n, tdcr_status s, char* err, size_t err_sz,
                             const char* fmt, ...) {
  if (!err || err_sz == 0) return s;
  int k = snprintf(err, err_sz, "%s:%d:%d: ", n->file, n->line, n->col);
  if (k >= 0 && (size_t)k < err_sz) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err + k, err_sz - (size_t)k, fmt, ap);
    va_end(ap);
  }
  return s;
}
