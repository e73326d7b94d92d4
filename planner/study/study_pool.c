/* study_pool.c: running the plans of a study on threads (pthreads).
 *
 * n_jobs workers share one mutex. A worker takes the next plan index from
 * the source (under the mutex), runs tdcr_study_plan on it without the
 * mutex (plans share only the const study), and hands the result to the
 * sink (under the mutex again). Which thread runs which plan, and in what
 * order plans complete, does not change any result: every plan has its own
 * seed and its own data. The sink of tdcr_study_run appends to the results
 * file; an MPI worker's sends to rank 0.
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

typedef struct pool {
  const tdcr_study* s;
  const tdcr_solve_opts* solve;
  tdcr_study_next_fn next;
  tdcr_study_done_fn done;
  void* user;
  pthread_mutex_t lock;
  int failed; /* a sink returned nonzero: no more work is handed out */
} pool;

static void* worker(void* arg) {
  pool* p = arg;
  for (;;) {
    pthread_mutex_lock(&p->lock);
    long i = p->failed ? -1 : p->next(p->user);
    pthread_mutex_unlock(&p->lock);
    if (i < 0) return NULL;
    tdcr_study_result res;
    tdcr_study_plan(p->s, i, p->solve, &res);
    pthread_mutex_lock(&p->lock);
    if (!p->failed && p->done(p->user, &res)) p->failed = 1;
    pthread_mutex_unlock(&p->lock);
  }
}

tdcr_status tdcr_study_pool(const tdcr_study* s, int n_jobs, const tdcr_solve_opts* solve,
                            tdcr_study_next_fn next, tdcr_study_done_fn done, void* user) {
  pool p = {s, solve, next, done, user, PTHREAD_MUTEX_INITIALIZER, 0};
  if (n_jobs < 1) n_jobs = 1;
  if (n_jobs == 1) { /* no thread: the same code path, in this one */
    worker(&p);
    return p.failed ? TDCR_EIO : TDCR_OK;
  }
  pthread_t* th = calloc((size_t)n_jobs, sizeof *th);
  if (!th) return TDCR_ENOMEM;
  int started = 0;
  tdcr_status st = TDCR_OK;
  for (; started < n_jobs; started++)
    if (pthread_create(&th[started], NULL, worker, &p)) break;
  if (started == 0) st = TDCR_ENOMEM;
  for (int i = 0; i < started; i++) pthread_join(th[i], NULL);
  free(th);
  pthread_mutex_destroy(&p.lock);
  if (!st && p.failed) st = TDCR_EIO;
  return st;
}

/* ------------------------------------------------------------ tdcr_study_run */

typedef struct run_ctx {
  tdcr_study_file* f;
  long next, total;
  tdcr_study_progress_fn progress;
  void* user;
  volatile int* stop;
  char* err;
  size_t err_sz;
} run_ctx;

static long run_next(void* user) {
  run_ctx* c = user;
  if (c->stop && *c->stop) return -1;
  while (c->next < c->total && tdcr_study_file_done(c->f, c->next)) c->next++;
  return c->next < c->total ? c->next++ : -1;
}

static int run_done(void* user, const tdcr_study_result* res) {
  run_ctx* c = user;
  if (tdcr_study_file_add(c->f, res, c->err, c->err_sz)) return 1;
  if (c->progress) c->progress(c->user, tdcr_study_file_count(c->f), c->total, res);
  return 0;
}

tdcr_status tdcr_study_run(const tdcr_study* s, tdcr_study_file* f, int n_jobs,
                           const tdcr_solve_opts* solve, tdcr_study_progress_fn progress,
                           void* user, volatile int* stop, char* err, size_t err_sz) {
  run_ctx c = {f, 0, tdcr_study_size(s), progress, user, stop, err, err_sz};
  return tdcr_study_pool(s, n_jobs, solve, run_next, run_done, &c);
}
