/* ops.c: the synchronous requests: solve, compliance, evaluate, path and
 * draw of a sequence document.
 *
 * Each HTTP thread answers its own requests and keeps, per loaded robot, one
 * warm tdcr_data and one compliance work (thread-local, keyed by the robot
 * set's generation and the robot's index), so no request pays for creating
 * them; every request starts from the straight, unloaded state
 * (tdcr_data_reset) and the solver's defaults, as `lockplan solve` does, so
 * the answers are the CLI's. An inline robot gets data of its own for the
 * request.
 *
 * The answer is the CLI's JSON report, made by the CLI's own writers
 * (cli_report_create, cli_step_create, cli_step_add_compliance,
 * cli_path_replay, report_stream.c) into memory: the steps are run here one
 * by one, as cli_run_path_steps runs them with --repeat 1, so that the
 * deadline (--timeout) is checked before each step: a request past it is
 * cut with 504. A step that does not converge is reported as such
 * (converged: false, its message) with status 200, like the CLI's report.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "serve_internal.h"
#include "tdcr_paths.h"
#include "tdcr_draw.h"

/* ---------------------------------------------------------------- warm data */

enum { N_WARM = 32, N_ROW = 256 };

typedef struct warm {
  unsigned long generation; /* 0: empty */
  int index;
  tdcr_data* d;
  tdcr_compliance_work* w;
} warm;

/* one row of slots per thread that has solved (so that the shutdown can
 * free every thread's data: the HTTP threads are gone by then) */
static warm table[N_ROW][N_WARM];
static _Atomic int n_row;
static _Thread_local warm* cache; /* this thread's row, or NULL */

static void warm_free(warm* e) {
  tdcr_data_destroy(e->d);
  tdcr_compliance_work_destroy(e->w);
  memset(e, 0, sizeof *e);
}

void serve_ops_shutdown(void) {
  int n = n_row < N_ROW ? n_row : N_ROW;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < N_WARM; k++) warm_free(&table[i][k]);
}

static tdcr_data* data_for_own(const tdcr_robot* r, tdcr_compliance_work** w) {
  tdcr_data* d = tdcr_data_create(r);
  *w = tdcr_compliance_work_create(r);
  if (!d || !*w) {
    tdcr_data_destroy(d);
    tdcr_compliance_work_destroy(*w);
    *w = NULL;
    return NULL;
  }
  return d;
}

/* The data (and work) for doc's robot: warm for a named robot, new for an
 * inline one (*own set: the caller frees them). NULL on no memory. */
static tdcr_data* data_for(const serve_doc* doc, tdcr_compliance_work** w, int* own) {
  const tdcr_robot* r = doc->robot;
  *own = doc->robot_index < 0;
  if (*own) return data_for_own(r, w);
  if (!cache) {
    int row = n_row++;
    if (row >= N_ROW) { /* more threads than rows: data of its own (not warm) */
      *own = 1;
      return data_for_own(r, w);
    }
    cache = table[row];
  }
  warm* slot = NULL;
  for (int i = 0; i < N_WARM && !slot; i++)
    if (cache[i].generation == doc->set->generation && cache[i].index == doc->robot_index)
      slot = &cache[i];
  if (!slot) {
    /* an empty slot or one of an older set, else the first */
    for (int i = 0; i < N_WARM && !slot; i++)
      if (cache[i].generation != doc->set->generation) slot = &cache[i];
    if (!slot) slot = &cache[0];
    warm_free(slot);
    slot->d = tdcr_data_create(r);
    slot->w = tdcr_compliance_work_create(r);
    if (!slot->d || !slot->w) {
      warm_free(slot);
      return NULL;
    }
    slot->generation = doc->set->generation;
    slot->index = doc->robot_index;
  }
  tdcr_data_reset(r, slot->d);
  *w = slot->w;
  return slot->d;
}

/* ---------------------------------------------------------------- loading */

/* The document's sequence, checked against its robot and the CLI's step
 * limit. NULL with the 400 answer in out. */
static tdcr_sequence* sequence_of(const serve_doc* doc, serve_reply* out) {
  char err[1024] = "";
  tdcr_sequence* seq = tdcr_sequence_load_string(doc->text, "request", doc->robot, err, sizeof err);
  if (!seq) {
    if (strstr(err, "out of memory"))
      serve_reply_error(out, 500, "out of memory");
    else
      serve_reply_located(out, 400, err);
    return NULL;
  }
  char* msg = NULL;
  size_t len = 0;
  FILE* f = open_memstream(&msg, &len);
  if (!f) {
    tdcr_sequence_destroy(seq);
    serve_reply_error(out, 500, "out of memory");
    return NULL;
  }
  int rc = cli_limit_check_steps_to(f, "request", seq, doc->robot);
  fclose(f);
  if (rc != CLI_EXIT_OK) {
    if (len && msg[len - 1] == '\n') msg[len - 1] = '\0';
    serve_reply_located(out, 400, msg);
    tdcr_sequence_destroy(seq);
    seq = NULL;
  }
  free(msg);
  return seq;
}

/* ---------------------------------------------------------------- running */

/* The steps of seq on d into rep (cli_run_path_steps with --repeat 1, the
 * deadline checked before each step). Returns 0, 1 past the deadline, -1
 * on no memory or a failed write. */
static int run_steps(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                     const tdcr_sequence* seq, double deadline, cli_report* rep) {
  for (int k = 0; k < seq->n_step; k++) {
    if (tdcr_clock_s() > deadline) return 1;
    const tdcr_step* s = &seq->step[k];
    cli_step_result res = {TDCR_OK, 0.0, 0, 0};
    json_t* path = NULL;
    if (seq->paths && seq->paths[k].n_point > 0)
      res.status = cli_path_replay(r, d, s, &seq->paths[k], &path);
    if (res.status == TDCR_OK) {
      double t0 = tdcr_clock_s();
      res.status = tdcr_solve_step(r, d, s);
      res.time_s = tdcr_clock_s() - t0;
      res.repeat_done = 1;
    }
    json_t* step = cli_step_create(r, d, s, k, &res);
    if (path && (!step || json_object_set_new(step, "path", path) != 0)) {
      json_decref(step);
      step = NULL;
    }
    tdcr_validity v;
    if (step && res.status == TDCR_OK && cli_step_add_validity(r, d, step, &v) < 0) {
      json_decref(step);
      step = NULL;
    }
    if (step && res.status == TDCR_OK && w) {
      tdcr_status cst;
      if (cli_step_add_compliance(r, d, w, step, &cst) != 0) {
        json_decref(step);
        step = NULL;
      }
    }
    if (!step || cli_report_step(rep, step) != 0) return -1;
    if (res.status != TDCR_OK) break;
  }
  return 0;
}

/* the text of a stream written into memory, as the answer */
static void reply_text(serve_reply* out, char* buf, size_t len) {
  out->status = 200;
  out->type = "application/json";
  out->body = buf;
  out->len = len;
}

static void solve(const serve_config* cfg, const serve_doc* doc, int compliance, serve_reply* out) {
  tdcr_sequence* seq = sequence_of(doc, out);
  if (!seq) return;
  double deadline = tdcr_clock_s() + cfg->timeout_s;
  int own = 0;
  tdcr_compliance_work* w = NULL;
  tdcr_data* d = data_for(doc, &w, &own);
  char* buf = NULL;
  size_t len = 0;
  FILE* f = d ? open_memstream(&buf, &len) : NULL;
  cli_stream* s = f ? cli_stream_create(f, CLI_FORMAT_JSON) : NULL;
  int rc = -1;
  cli_report rep = {0};
  if (s) {
    cli_run_info info = {"request", doc->robot_label, 1};
    if (cli_report_begin(&rep, s, cli_report_create(&info, doc->robot, seq, &d->opts)) == 0) {
      rc = run_steps(doc->robot, d, compliance ? w : NULL, seq, deadline, &rep);
      if (rc == 0 && (cli_report_end(&rep) != 0 || cli_stream_finish(s) != 0)) rc = -1;
    }
  }
  cli_report_release(&rep);
  cli_stream_destroy(s);
  if (f) fclose(f);
  if (rc == 0) {
    reply_text(out, buf, len);
    buf = NULL;
  } else if (rc == 1) {
    char msg[256];
    snprintf(msg, sizeof msg,
             "the request ran longer than %g s (--timeout) and was cut before steps[%d]",
             cfg->timeout_s, rep.n_step);
    serve_reply_error(out, 504, msg);
  } else {
    serve_reply_error(out, 500, "out of memory");
  }
  free(buf);
  if (own) {
    tdcr_data_destroy(d);
    tdcr_compliance_work_destroy(w);
  }
  tdcr_sequence_destroy(seq);
}

/* `lockplan evaluate`: the sequence and its counterpart, no step started
 * past the deadline (--timeout; 504 then, as a solve) */
static void evaluate(const serve_config* cfg, const serve_doc* doc, serve_reply* out) {
  tdcr_sequence* seq = sequence_of(doc, out);
  if (!seq) return;
  double deadline = tdcr_clock_s() + cfg->timeout_s;
  char* buf = NULL;
  size_t len = 0;
  int cut = 0, own = 0;
  tdcr_compliance_work* w = NULL;
  tdcr_data* d = data_for(doc, &w, &own); /* warm for a named robot (reset to the start) */
  FILE* f = d ? open_memstream(&buf, &len) : NULL;
  cli_stream* s = f ? cli_stream_create(f, CLI_FORMAT_JSON) : NULL;
  int rc =
      s ? cli_evaluate_stream(s, "request", doc->robot_label, doc->robot, seq, d, w, deadline, &cut)
        : CLI_EXIT_IO;
  if (own) {
    tdcr_data_destroy(d);
    tdcr_compliance_work_destroy(w);
  }
  if (rc != CLI_EXIT_IO && !cut && cli_stream_finish(s) != 0) rc = CLI_EXIT_IO;
  cli_stream_destroy(s);
  if (f) fclose(f);
  if (rc != CLI_EXIT_IO && cut) {
    char msg[160];
    snprintf(msg, sizeof msg, "the request ran longer than %g s (--timeout) and was cut",
             cfg->timeout_s);
    serve_reply_error(out, 504, msg);
  } else if (rc != CLI_EXIT_IO) {
    reply_text(out, buf, len);
    buf = NULL;
  } else {
    serve_reply_error(out, 500, "out of memory");
  }
  free(buf);
  tdcr_sequence_destroy(seq);
}

/* `lockplan path`: a tension path into every step, avoiding the
 * document's obstacles; the answer is the document with the paths. Each
 * transition's planning budget is cut to what is left of the deadline
 * (--timeout), and a request past it gets 504. */
static void paths(const serve_config* cfg, const serve_doc* doc, serve_reply* out) {
  double deadline = tdcr_clock_s() + cfg->timeout_s;
  tdcr_sequence* seq = sequence_of(doc, out);
  if (!seq) return;
  char err[1024] = "";
  tdcr_scene* sc = NULL;
  tdcr_path* p = NULL;
  int own = 0;
  tdcr_compliance_work* w = NULL;
  tdcr_data* d = NULL;
  if (tdcr_scene_parse(tdcr_ydoc_root(doc->doc), &sc, err, sizeof err) != TDCR_OK) {
    serve_reply_located(out, 400, err);
    goto done;
  }
  d = data_for(doc, &w, &own);
  p = calloc((size_t)seq->n_step, sizeof *p);
  if (!d || !p) {
    serve_reply_error(out, 500, "out of memory");
    goto done;
  }
  tdcr_path_opts o;
  tdcr_path_opts_default(&o);
  for (int k = 0; k < seq->n_step; k++) {
    double left = deadline - tdcr_clock_s();
    if (left <= 0.0) {
      char msg[160];
      snprintf(msg, sizeof msg, "request: cut at steps[%d]: longer than --timeout %g s", k,
               cfg->timeout_s);
      serve_reply_error(out, 504, msg);
      goto done;
    }
    if (o.time_s > left) o.time_s = left;
    tdcr_path_result res;
    tdcr_status st = tdcr_path_plan(doc->robot, d, sc, &seq->step[k], &o, &res);
    if (st == TDCR_OK) {
      p[k] = res.path;
      continue;
    }
    if (tdcr_clock_s() >= deadline) {
      tdcr_path_result_release(&res);
      char msg[160];
      snprintf(msg, sizeof msg, "request: cut at steps[%d]: longer than --timeout %g s", k,
               cfg->timeout_s);
      serve_reply_error(out, 504, msg);
      goto done;
    }
    char msg[1024];
    snprintf(msg, sizeof msg, "request:%d:%d: steps[%d]: no tension path into it: %.900s",
             seq->step[k].line, seq->step[k].col, k, res.message);
    tdcr_path_result_release(&res);
    if (st == TDCR_ENOMEM)
      serve_reply_error(out, 500, "out of memory");
    else
      serve_reply_located(out, st == TDCR_EINVAL ? 400 : 422, msg);
    goto done;
  }
  serve_reply_json(out, 200, cli_path_document(doc->doc, doc->robot_label, doc->robot, p));
done:
  for (int k = 0; p && k < seq->n_step; k++) tdcr_path_release(&p[k]);
  free(p);
  if (own) {
    tdcr_data_destroy(d);
    tdcr_compliance_work_destroy(w);
  }
  tdcr_scene_destroy(sc);
  tdcr_sequence_destroy(seq);
}

/* the `lockplan draw` HTML view of the sequence (the 3D viewer), for the page */
static void draw(const serve_doc* doc, serve_reply* out) {
  tdcr_sequence* seq = sequence_of(doc, out);
  if (!seq) return;
  int own = 0, failed = -1;
  tdcr_compliance_work* w = NULL;
  tdcr_data* d = data_for(doc, &w, &own);
  tdcr_drawing* dr = d ? tdcr_drawing_create(doc->robot) : NULL;
  char* buf = NULL;
  size_t len = 0;
  char err[1024] = "";
  tdcr_status st = TDCR_ENOMEM;
  if (dr) {
    st = tdcr_draw_replay(dr, doc->robot, d, seq->step, seq->paths, seq->n_step,
                          CLI_DRAW_RES_TENSION, CLI_DRAW_FADED_HTML, &failed);
    /* the steps before a failed one are drawn */
    if (st == TDCR_ENOCONV && tdcr_drawing_n_step(dr) > 0) st = TDCR_OK;
    if (st != TDCR_OK) snprintf(err, sizeof err, "%s", d->errmsg);
  }
  if (st == TDCR_OK) {
    FILE* f = open_memstream(&buf, &len);
    tdcr_draw_opts o;
    tdcr_draw_opts_default(&o);
    st = f ? tdcr_draw_write((const tdcr_drawing* const*)&dr, 1, &o, TDCR_DRAW_HTML, f, err,
                             sizeof err)
           : TDCR_ENOMEM;
    if (f) fclose(f);
  }
  if (st == TDCR_OK) {
    out->status = 200;
    out->type = "text/html; charset=utf-8";
    out->body = buf;
    out->len = len;
    buf = NULL;
  } else if (st == TDCR_ENOMEM) {
    serve_reply_error(out, 500, "out of memory");
  } else {
    serve_reply_error(out, 422, err[0] ? err : "nothing to draw");
  }
  free(buf);
  tdcr_drawing_destroy(dr);
  if (own) {
    tdcr_data_destroy(d);
    tdcr_compliance_work_destroy(w);
  }
  tdcr_sequence_destroy(seq);
}

void serve_run_op(const serve_config* cfg, serve_op op, const char* body, size_t len, int json,
                  serve_reply* out) {
  serve_doc doc;
  if (serve_doc_open(&doc, body, len, json, 1, out) != 0) {
    serve_doc_close(&doc);
    return;
  }
  switch (op) {
    case SERVE_OP_SOLVE:
      solve(cfg, &doc, 0, out);
      break;
    case SERVE_OP_COMPLIANCE:
      solve(cfg, &doc, 1, out);
      break;
    case SERVE_OP_EVALUATE:
      evaluate(cfg, &doc, out);
      break;
    case SERVE_OP_PATH:
      paths(cfg, &doc, out);
      break;
    case SERVE_OP_DRAW:
      draw(&doc, out);
      break;
  }
  serve_doc_close(&doc);
}
