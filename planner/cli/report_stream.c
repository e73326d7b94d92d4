/* report_stream.c: a report written while it is produced, so that its
 * size, not the program's memory, grows with the number of steps.
 *
 * `lockplan solve` and `evaluate` used to build the whole report as one
 * jansson tree and render it at the end: a 2,000-step solve peaked at
 * 73 MB, a 10^5-step one at 2.9 GB. Now each step's object is rendered as
 * soon as it is complete and freed; only the containers that are open (the
 * top-level mapping, a run's mapping, its `steps` list) are remembered, as
 * a stack of frames. The renderings are the ones of output.c (YAML block
 * entries and items, jansson's JSON, one CSV row per disk), so a streamed
 * report reads exactly like a rendered tree; the only difference is the key
 * order: what is known only at the end (`converged`, evaluate's summary)
 * comes after the steps.
 *
 * The stream writes into a cli_output (atomic_write.c): the file appears
 * whole when the caller commits, and nothing is left when it aborts or a
 * signal ends the program, as before.
 *
 * Invariant: the frames always describe the containers that are open in
 * the text written so far; a YAML container's "key:" line is written with
 * its first child (an empty one becomes "key: []" or "key: {}" on close),
 * a JSON one's bracket at once.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_internal.h"

enum { MAX_DEPTH = 8 };

typedef struct frame {
  int list;     /* 1: a list, 0: a mapping */
  int n;        /* children written */
  int indent;   /* column of the children (YAML), of the closing bracket (JSON) */
  int pending;  /* YAML: the "key:" line is not written yet */
  char key[64]; /* the key it stands under (none for the top level) */
} frame;

struct cli_stream {
  FILE* f;
  cli_format fmt;
  int depth; /* frames in use; fr[0] is the top-level mapping */
  frame fr[MAX_DEPTH];
  int bad; /* a write or an allocation failed */
};

static frame* top(cli_stream* s) {
  return &s->fr[s->depth - 1];
}

static void spaces(FILE* f, int n) {
  fprintf(f, "%*s", n, "");
}

/* a JSON object key, escaped by jansson */
static int json_key(FILE* f, const char* key) {
  json_t* k = json_string(key);
  int rc = k ? cli_json_value(f, k, 0) : -1;
  json_decref(k);
  fputs(": ", f);
  return rc;
}

/* YAML: write the "key:" lines of every open container not yet shown */
static int yaml_flush(cli_stream* s) {
  for (int i = 1; i < s->depth; i++) {
    frame* p = &s->fr[i];
    if (!p->pending) continue;
    spaces(s->f, s->fr[i - 1].indent);
    if (cli_yaml_key(s->f, p->key) != 0) return -1;
    fputs(":\n", s->f);
    p->pending = 0;
    s->fr[i - 1].n++;
  }
  return 0;
}

/* JSON: the separator and indentation before a new child of the top frame */
static void json_next(cli_stream* s) {
  frame* t = top(s);
  fputs(t->n ? ",\n" : "\n", s->f);
  spaces(s->f, t->indent + 2);
  t->n++;
}

cli_stream* cli_stream_create(FILE* f, cli_format fmt) {
  cli_stream* s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->f = f;
  s->fmt = fmt == CLI_FORMAT_AUTO ? CLI_FORMAT_YAML : fmt;
  s->depth = 1;
  if (s->fmt == CLI_FORMAT_YAML) fputs("---\n", f);
  if (s->fmt == CLI_FORMAT_JSON) fputc('{', f);
  if (s->fmt == CLI_FORMAT_CSV) cli_csv_header(f);
  s->bad = ferror(f) != 0;
  return s;
}

int cli_stream_put(cli_stream* s, const char* key, json_t* v) {
  int rc = -1;
  if (!v || s->bad || top(s)->list) goto done;
  if (s->fmt == CLI_FORMAT_YAML) {
    if (yaml_flush(s) != 0 || cli_yaml_entry(s->f, key, v, top(s)->indent) != 0) goto done;
    top(s)->n++;
  } else if (s->fmt == CLI_FORMAT_JSON) {
    json_next(s);
    if (json_key(s->f, key) != 0 || cli_json_value(s->f, v, top(s)->indent + 2) != 0) goto done;
  }
  rc = ferror(s->f) ? -1 : 0;
done:
  json_decref(v);
  if (rc) s->bad = 1;
  return rc;
}

int cli_stream_put_all(cli_stream* s, json_t* o) {
  int rc = o && json_is_object(o) ? 0 : -1;
  const char* key;
  json_t* v;
  json_object_foreach(o, key, v) {
    if (rc == 0) rc = cli_stream_put(s, key, json_incref(v));
  }
  json_decref(o);
  if (rc) s->bad = 1;
  return rc;
}

int cli_stream_item(cli_stream* s, json_t* v) {
  int rc = -1;
  if (!v || s->bad || !top(s)->list) goto done;
  if (s->fmt == CLI_FORMAT_YAML) {
    if (yaml_flush(s) != 0 || cli_yaml_item(s->f, v, top(s)->indent) != 0) goto done;
    top(s)->n++;
  } else if (s->fmt == CLI_FORMAT_JSON) {
    json_next(s);
    if (cli_json_value(s->f, v, top(s)->indent + 2) != 0) goto done;
  } else if (s->depth == 2 && strcmp(top(s)->key, "steps") == 0) {
    cli_csv_step(s->f, v); /* CSV holds the steps' shapes only */
  }
  rc = ferror(s->f) ? -1 : 0;
done:
  json_decref(v);
  if (rc) s->bad = 1;
  return rc;
}

/* a new container under key in the top mapping */
static int open_container(cli_stream* s, const char* key, int list) {
  if (s->bad || top(s)->list || s->depth == MAX_DEPTH || strlen(key) >= sizeof s->fr[0].key) {
    s->bad = 1;
    errno = EINVAL;
    return -1;
  }
  frame* parent = top(s);
  frame* c = &s->fr[s->depth];
  memset(c, 0, sizeof *c);
  c->list = list;
  strcpy(c->key, key);
  if (s->fmt == CLI_FORMAT_YAML) {
    c->indent = parent->indent + 2;
    c->pending = 1;
  } else if (s->fmt == CLI_FORMAT_JSON) {
    json_next(s);
    if (json_key(s->f, key) != 0) s->bad = 1;
    fputc(list ? '[' : '{', s->f);
    c->indent = parent->indent + 2;
  }
  s->depth++;
  if (ferror(s->f)) s->bad = 1;
  return s->bad ? -1 : 0;
}

int cli_stream_open_map(cli_stream* s, const char* key) {
  return open_container(s, key, 0);
}

int cli_stream_open_list(cli_stream* s, const char* key) {
  return open_container(s, key, 1);
}

int cli_stream_close(cli_stream* s) {
  if (s->depth < 2) {
    s->bad = 1;
    return -1;
  }
  frame* c = top(s);
  const frame* parent = &s->fr[s->depth - 2];
  if (s->fmt == CLI_FORMAT_YAML && c->pending) {
    spaces(s->f, parent->indent);
    if (cli_yaml_key(s->f, c->key) != 0) s->bad = 1;
    fputs(c->list ? ": []\n" : ": {}\n", s->f);
    s->fr[s->depth - 2].n++;
  } else if (s->fmt == CLI_FORMAT_JSON) {
    if (c->n) {
      fputc('\n', s->f);
      spaces(s->f, parent->indent + 2);
    }
    fputc(c->list ? ']' : '}', s->f);
  }
  s->depth--;
  if (ferror(s->f)) s->bad = 1;
  return s->bad ? -1 : 0;
}

int cli_stream_finish(cli_stream* s) {
  while (s->depth > 1 && cli_stream_close(s) == 0) {
  }
  if (s->fmt == CLI_FORMAT_JSON) fputs(s->fr[0].n ? "\n}\n" : "}\n", s->f);
  if (ferror(s->f)) s->bad = 1;
  return s->bad ? -1 : 0;
}

void cli_stream_destroy(cli_stream* s) {
  free(s);
}

/* ---------------------------------------------------------------- a run's report */

int cli_report_begin(cli_report* rep, cli_stream* s, json_t* header) {
  rep->s = s;
  rep->converged = 1;
  rep->n_step = 0;
  rep->last = NULL;
  if (rep->steps_csv) cli_steps_csv_header(rep->steps_csv, rep->n_tendon);
  if (cli_stream_put_all(s, header) != 0) return -1;
  return cli_stream_open_list(s, "steps");
}

int cli_report_step(cli_report* rep, json_t* step) {
  if (!step) return -1;
  if (!json_is_true(json_object_get(step, "converged"))) rep->converged = 0;
  rep->n_step++;
  if (rep->steps_csv) cli_steps_csv_row(rep->steps_csv, step, rep->n_tendon);
  if (rep->keep_last) {
    json_decref(rep->last);
    rep->last = json_incref(step);
  }
  return cli_stream_item(rep->s, step);
}

int cli_report_end(cli_report* rep) {
  if (cli_stream_close(rep->s) != 0) return -1;
  return cli_stream_put(rep->s, "converged", json_boolean(rep->converged));
}

void cli_report_release(cli_report* rep) {
  json_decref(rep->last);
  rep->last = NULL;
}

/* ---------------------------------------------------------------- into a file */

int cli_stream_begin(const char* cmd, const char* path, cli_format fmt, cli_output* out,
                     cli_stream** s) {
  char err[1024] = "";
  *s = NULL;
  if (cli_output_open(out, path, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan %s: %s\n", cmd, err);
    return CLI_EXIT_IO;
  }
  if (!(*s = cli_stream_create(out->f, fmt))) {
    fprintf(stderr, "lockplan %s: out of memory\n", cmd);
    cli_output_abort(out);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

int cli_stream_end(const char* cmd, const char* path, cli_output* out, cli_stream* s, int ok) {
  char err[1024] = "";
  int rc = CLI_EXIT_OK;
  if (!ok) {
    cli_output_abort(out);
    rc = CLI_EXIT_IO;
  } else if (cli_stream_finish(s) != 0) {
    fprintf(stderr, "lockplan %s: %s: write failed: %s\n", cmd, path ? path : "stdout",
            strerror(errno));
    cli_output_abort(out);
    rc = CLI_EXIT_IO;
  } else if (cli_output_commit(out, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan %s: %s\n", cmd, err);
    rc = CLI_EXIT_IO;
  }
  cli_stream_destroy(s);
  return rc;
}
