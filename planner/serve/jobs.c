/* jobs.c: plan jobs (POST /v1/plan): a goal document planned in the
 * background by `lockplan plan`'s search (tdcr_plan_run), its result the
 * document `lockplan plan` writes (cli_plan_document).
 *
 * At most --jobs plans run at once, one worker thread each; at most --queue
 * more wait, first come first served; a submission beyond that is refused
 * with 503 and Retry-After. A job is queued, running, done (the plan,
 * reached or not: plan.reached says), failed (no candidate converged, or
 * the goal does not fit the robot) or cancelled (DELETE, or shutdown). Its
 * progress (phase, items, model solves, best error over tolerance so far)
 * comes from the plan's progress callback, which also stops a cancelled
 * plan. A finished job is kept --keep-s seconds (default 600) and the
 * newest --keep (default 100) of them; older ones are forgotten (404).
 * Every limit of `lockplan plan` applies (search.max_solves, the
 * structures, and the goal's own time limit), checked before the job is
 * queued (400).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "serve_internal.h"
#include "tdcr_planner.h"

typedef enum job_state { QUEUED = 0, RUNNING, DONE, FAILED, CANCELLED } job_state;

static const char* const STATE[] = {"queued", "running", "done", "failed", "cancelled"};

typedef struct job {
  char id[40];
  char robot[160]; /* the request's robot: name, or "inline" */
  job_state state;
  int cancel; /* asked to stop (read by the progress callback) */
  double t_submit, t_start, t_end;
  tdcr_plan_progress progress;
  char phase[32];
  int has_progress;
  long structures; /* lock-sequence structures scored so far */
  serve_doc doc;   /* the goal document and its robot, until the job ends */
  tdcr_goal* goal;
  json_t* result; /* the plan document when done */
  char* error;    /* why it failed */
  struct job* next;
} job;

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t wake = PTHREAD_COND_INITIALIZER;
static job* jobs; /* newest first */
static int n_queued, stopping, n_worker;
static pthread_t* workers;
static const serve_config* config;
static unsigned long counter;
static unsigned int id_salt;

static void job_free(job* j) {
  serve_doc_close(&j->doc);
  tdcr_goal_destroy(j->goal);
  json_decref(j->result);
  free(j->error);
  free(j);
}

/* forget finished jobs past their time or beyond the count (lock held) */
static void expire(void) {
  double now = tdcr_clock_s();
  int kept = 0;
  for (job** p = &jobs; *p;) {
    job* j = *p;
    int finished = j->state >= DONE;
    if (finished && (now - j->t_end > config->keep_s || kept >= config->keep)) {
      *p = j->next;
      job_free(j);
      continue;
    }
    kept += finished;
    p = &j->next;
  }
}

static job* find(const char* id) {
  for (job* j = jobs; j; j = j->next)
    if (strcmp(j->id, id) == 0) return j;
  return NULL;
}

static int on_progress(void* user, const tdcr_plan_progress* p) {
  job* j = user;
  pthread_mutex_lock(&lock);
  j->progress = *p;
  snprintf(j->phase, sizeof j->phase, "%s", p->phase ? p->phase : "");
  j->has_progress = 1;
  if (p->phase && strcmp(p->phase, "structures") == 0) j->structures = p->done;
  int stop = j->cancel || stopping;
  pthread_mutex_unlock(&lock);
  return stop;
}

static void run(job* j) {
  tdcr_plan_opts o;
  tdcr_plan_opts_default(&o);
  o.progress = on_progress;
  o.user = j;
  tdcr_plan* p = NULL;
  char err[1024] = "";
  tdcr_status st = tdcr_plan_run(j->doc.robot, j->goal, &o, &p, err, sizeof err);
  json_t* result = NULL;
  cli_plan_model m; /* a goal's model: cosserat re-solves the plan found */
  if (st == TDCR_OK && (st = cli_plan_model_apply(j->doc.robot, j->goal, p, &m)) != TDCR_OK)
    snprintf(err, sizeof err, "%s", m.message);
  if (st == TDCR_OK)
    result = cli_plan_document("request", j->doc.robot_label, j->doc.robot, j->goal, p, &m);
  pthread_mutex_lock(&lock);
  j->t_end = tdcr_clock_s();
  if (j->cancel || stopping) {
    j->state = CANCELLED;
    json_decref(result);
  } else if (st == TDCR_OK && result) {
    j->state = DONE;
    j->result = result;
    j->progress.n_solve = p->n_solve; /* the plan's own count, replays included */
    j->structures = p->n_structure;
  } else {
    j->state = FAILED;
    json_decref(result);
    j->error = strdup(st == TDCR_OK ? "out of memory" : err[0] ? err : tdcr_status_str(st));
  }
  /* the inputs are no longer needed; the robot set may go on a reload */
  serve_doc_close(&j->doc);
  tdcr_goal_destroy(j->goal);
  j->goal = NULL;
  pthread_mutex_unlock(&lock);
  tdcr_plan_destroy(p);
}

static void* worker(void* arg) {
  (void)arg;
  pthread_mutex_lock(&lock);
  for (;;) {
    while (!stopping && n_queued == 0) pthread_cond_wait(&wake, &lock);
    if (stopping) break;
    job* pick = NULL;
    for (job* j = jobs; j; j = j->next) /* the oldest queued */
      if (j->state == QUEUED) pick = j;
    n_queued--;
    pick->state = RUNNING;
    pick->t_start = tdcr_clock_s();
    pthread_mutex_unlock(&lock);
    run(pick);
    pthread_mutex_lock(&lock);
  }
  pthread_mutex_unlock(&lock);
  return NULL;
}

int serve_jobs_start(const serve_config* cfg) {
  config = cfg;
  int fd = open("/dev/urandom", O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    if (read(fd, &id_salt, sizeof id_salt) != (ssize_t)sizeof id_salt) id_salt = 0;
    close(fd);
  }
  if (!id_salt) id_salt = (unsigned int)getpid() ^ (unsigned int)(tdcr_clock_s() * 1e6);
  workers = calloc((size_t)cfg->jobs, sizeof *workers);
  if (!workers) return -1;
  for (int i = 0; i < cfg->jobs; i++) {
    if (pthread_create(&workers[i], NULL, worker, NULL) != 0) return -1;
    n_worker++;
  }
  return 0;
}

void serve_jobs_stop(void) {
  pthread_mutex_lock(&lock);
  stopping = 1;
  for (job* j = jobs; j; j = j->next) {
    if (j->state == QUEUED) {
      j->state = CANCELLED;
      j->t_end = tdcr_clock_s();
    }
    if (j->state == RUNNING) j->cancel = 1;
  }
  n_queued = 0;
  pthread_cond_broadcast(&wake);
  pthread_mutex_unlock(&lock);
  for (int i = 0; i < n_worker; i++) pthread_join(workers[i], NULL);
  free(workers);
  workers = NULL;
  n_worker = 0;
  /* under the lock: the HTTP threads still answer (GET /v1/jobs/ID finds
   * nothing now, a new plan gets 503) until serve_http_stop */
  pthread_mutex_lock(&lock);
  while (jobs) {
    job* j = jobs;
    jobs = j->next;
    job_free(j);
  }
  pthread_mutex_unlock(&lock);
}

/* ---------------------------------------------------------------- requests */

/* The goal of the document, with the CLI's plan limits; NULL with the
 * answer in out. */
static tdcr_goal* goal_of(const serve_doc* doc, serve_reply* out) {
  char err[1024] = "";
  tdcr_goal* g = tdcr_goal_load_string(doc->text, "request", doc->robot, err, sizeof err);
  if (!g) {
    serve_reply_located(out, 400, err);
    return NULL;
  }
  char* msg = NULL;
  size_t len = 0;
  FILE* f = open_memstream(&msg, &len);
  if (!f) {
    tdcr_goal_destroy(g);
    serve_reply_error(out, 500, "out of memory");
    return NULL;
  }
  int rc = cli_limit_check_plan_to(f, "request", doc->robot, g);
  fclose(f);
  if (rc != CLI_EXIT_OK) {
    if (len && msg[len - 1] == '\n') msg[len - 1] = '\0';
    serve_reply_located(out, 400, msg);
    tdcr_goal_destroy(g);
    g = NULL;
  }
  free(msg);
  return g;
}

/* {id, state, progress, ...} of j (lock held) */
static json_t* job_json(const job* j, int with_result) {
  json_t* o = json_object();
  json_t* pr = json_object();
  int bad = !o || !pr;
  double now = tdcr_clock_s();
  bad |= cli_put(o, "id", json_string(j->id));
  bad |= cli_put(o, "state", json_string(STATE[j->state]));
  bad |= cli_put(o, "robot", json_string(j->robot));
  double t1 = j->state >= DONE ? j->t_end : now;
  bad |= cli_put(o, "elapsed_s", cli_num(j->state == QUEUED ? 0.0 : t1 - j->t_start));
  bad |= cli_put(pr, "phase", j->has_progress ? json_string(j->phase) : json_null());
  bad |= cli_put(pr, "done", json_integer(j->progress.done));
  bad |= cli_put(pr, "total", json_integer(j->progress.total));
  bad |= cli_put(pr, "solves", json_integer(j->progress.n_solve));
  bad |= cli_put(pr, "structures", json_integer(j->structures));
  bad |=
      cli_put(pr, "best_worst",
              j->has_progress && isfinite(j->progress.best_worst) ? cli_num(j->progress.best_worst)
                                                                  : json_null());
  bad |= cli_put(pr, "best_reached", json_boolean(j->progress.best_reached));
  bad |= cli_put(o, "progress", pr);
  if (j->state >= DONE)
    bad |= cli_put(o, "expires_in_s", cli_num(config->keep_s - (now - j->t_end)));
  if (j->state == FAILED) bad |= cli_put(o, "error", cli_str(j->error));
  /* a copy, made under the lock: the answer is written after it is released,
   * and a shared tree would be freed by whichever thread drops it last
   * (jansson's json_decref has no acquire before json_delete, so the other
   * thread's reads are not ordered before the free: ThreadSanitizer) */
  if (with_result && j->state == DONE) bad |= cli_put(o, "result", json_deep_copy(j->result));
  return cli_done(o, bad);
}

void serve_jobs_submit(const char* body, size_t len, int json, serve_reply* out) {
  job* j = calloc(1, sizeof *j);
  if (!j) {
    serve_reply_error(out, 500, "out of memory");
    return;
  }
  if (serve_doc_open(&j->doc, body, len, json, 1, out) != 0 || !(j->goal = goal_of(&j->doc, out))) {
    job_free(j);
    return;
  }
  pthread_mutex_lock(&lock);
  expire();
  if (stopping || n_queued >= config->queue) {
    int stop = stopping; /* read under the lock (ThreadSanitizer) */
    pthread_mutex_unlock(&lock);
    job_free(j);
    serve_reply_error(
        out, 503,
        stop ? "the server is shutting down" : "the plan queue is full (--queue): try again later");
    out->retry_after = stop ? 0 : 5;
    return;
  }
  snprintf(j->id, sizeof j->id, "%08x%06lx", id_salt, ++counter);
  snprintf(j->robot, sizeof j->robot, "%s", j->doc.robot_label);
  j->state = QUEUED;
  j->t_submit = tdcr_clock_s();
  j->next = jobs;
  jobs = j;
  n_queued++;
  pthread_cond_signal(&wake);
  json_t* o = job_json(j, 0);
  pthread_mutex_unlock(&lock);
  serve_reply_json(out, 202, o);
}

void serve_jobs_get(const char* id, serve_reply* out) {
  pthread_mutex_lock(&lock);
  expire();
  job* j = find(id);
  json_t* o = j ? job_json(j, 1) : NULL;
  pthread_mutex_unlock(&lock);
  if (!j) {
    serve_reply_error(out, 404, "no such job (finished jobs are kept --keep-s seconds)");
    return;
  }
  serve_reply_json(out, 200, o);
}

void serve_jobs_cancel(const char* id, serve_reply* out) {
  pthread_mutex_lock(&lock);
  expire();
  job* j = find(id);
  if (j && j->state == QUEUED) {
    j->state = CANCELLED;
    j->t_end = tdcr_clock_s();
    n_queued--;
  } else if (j && j->state == RUNNING) {
    j->cancel = 1; /* the worker marks it cancelled when the plan returns */
  }
  json_t* o = j ? job_json(j, 0) : NULL;
  pthread_mutex_unlock(&lock);
  if (!j) {
    serve_reply_error(out, 404, "no such job");
    return;
  }
  serve_reply_json(out, 200, o);
}

void serve_jobs_list(serve_reply* out) {
  json_t* a = json_array();
  int bad = !a;
  pthread_mutex_lock(&lock);
  expire();
  for (job* j = jobs; !bad && j; j = j->next) bad |= json_array_append_new(a, job_json(j, 0)) != 0;
  pthread_mutex_unlock(&lock);
  json_t* o = json_object();
  bad |= !o || cli_put(o, "jobs", a);
  if (bad) {
    json_decref(o);
    serve_reply_error(out, 500, "out of memory");
    return;
  }
  serve_reply_json(out, 200, o);
}
