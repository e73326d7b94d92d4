/* study_mpi.c: `lockplan study` across the ranks of an MPI job (built only
 * with -DLOCKPLAN_MPI=ON).
 *
 * Rank 0 is the master: it opens the results file (with --resume, the rows
 * already there are skipped), hands out chunks of pending plan indices to
 * whichever rank asks (dynamic: a rank that finishes early asks again), and
 * appends each row it receives to RESULTS.csv.part; at the end it writes
 * RESULTS.csv in index order, the summary and the chart, exactly as a
 * serial run. The other ranks are workers: each runs its chunks on --jobs
 * threads (tdcr_study_pool; default 1, one rank per core) and sends every
 * row back as the CSV text tdcr_study_csv_row makes, which rank 0 parses
 * (rows round-trip exactly, so the file is the serial run's). With one rank,
 * rank 0 runs the plans itself.
 *
 * Messages: worker -> master TAG_ASK (empty): a thread wants work; master
 * -> worker TAG_WORK (long[]: indices, none = no more work); worker ->
 * master TAG_ROW (a CSV row); worker -> master TAG_BYE after its pool has
 * ended. MPI calls of a worker are made with its pool's lock held (the
 * pool's next and done callbacks), so MPI_THREAD_SERIALIZED suffices; with
 * less, a worker runs one thread.
 */
#define _POSIX_C_SOURCE 200809L

#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli_internal.h"
#include "study_cli.h"

enum { TAG_ASK = 1, TAG_WORK, TAG_ROW, TAG_BYE, TAG_START };
enum { CHUNK_MAX = 16, ROW_MAX = 2048 };

int study_mpi_launched(void) {
  return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") || getenv("PMIX_RANK");
}

/* ---------------------------------------------------------------- worker */

typedef struct worker {
  const tdcr_study* s;
  long chunk[CHUNK_MAX];
  int n, at;
  int no_more;
} worker;

static long worker_next(void* user) {
  worker* w = user;
  if (w->at == w->n && !w->no_more) {
    MPI_Status st;
    MPI_Send(NULL, 0, MPI_BYTE, 0, TAG_ASK, MPI_COMM_WORLD);
    MPI_Recv(w->chunk, CHUNK_MAX, MPI_LONG, 0, TAG_WORK, MPI_COMM_WORLD, &st);
    MPI_Get_count(&st, MPI_LONG, &w->n);
    w->at = 0;
    if (w->n == 0) w->no_more = 1;
  }
  return w->at < w->n ? w->chunk[w->at++] : -1;
}

static int worker_done(void* user, const tdcr_study_result* res) {
  worker* w = user;
  char row[ROW_MAX];
  int n = tdcr_study_csv_row(w->s, res, row, sizeof row);
  if (n < 0) return 1;
  MPI_Send(row, n + 1, MPI_CHAR, 0, TAG_ROW, MPI_COMM_WORLD);
  return 0;
}

static void run_worker(const tdcr_study* s, int jobs) {
  worker w;
  memset(&w, 0, sizeof w);
  w.s = s;
  tdcr_study_pool(s, jobs, NULL, worker_next, worker_done, &w);
  MPI_Send(NULL, 0, MPI_BYTE, 0, TAG_BYE, MPI_COMM_WORLD);
}

/* ---------------------------------------------------------------- master */

typedef struct master {
  const tdcr_study* s;
  tdcr_study_file* f;
  long next, total;
  int workers;
  study_progress pr;
} master;

/* the next chunk of pending indices: smaller as the end nears, so the
 * last plans spread over the ranks */
static int next_chunk(master* m, long* out) {
  long left = m->total - tdcr_study_file_count(m->f);
  long want = left / (8L * m->workers);
  int n = 0, cap = want < 1 ? 1 : want > CHUNK_MAX ? CHUNK_MAX : (int)want;
  while (n < cap && m->next < m->total) {
    if (!tdcr_study_file_done(m->f, m->next)) out[n++] = m->next;
    m->next++;
  }
  return n;
}

static int master_row(master* m, const char* row, char* err, size_t err_sz) {
  tdcr_study_result r;
  int di, ti, oi;
  if (tdcr_study_csv_parse(row, &r) || r.index < 0 || r.index >= m->total) {
    snprintf(err, err_sz, "a worker sent a row that is not a plan of this study");
    return -1;
  }
  tdcr_study_split(m->s, r.index, &di, &ti, &oi);
  r.objective = oi;
  if (tdcr_study_file_add(m->f, &r, err, err_sz)) return -1;
  study_progress_show(&m->pr, tdcr_study_file_count(m->f), m->total, 0);
  return 0;
}

static int run_master(master* m, char* err, size_t err_sz) {
  int active = m->workers;
  char row[ROW_MAX];
  long chunk[CHUNK_MAX];
  while (active > 0) {
    MPI_Status st;
    int flag = 0;
    /* poll and sleep rather than block: Open MPI's blocking probe spins,
     * which takes a core from the workers on a machine they share */
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      struct timespec nap = {0, 1000000};
      nanosleep(&nap, NULL);
      continue;
    }
    if (st.MPI_TAG == TAG_ASK) {
      MPI_Recv(NULL, 0, MPI_BYTE, st.MPI_SOURCE, TAG_ASK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      int n = next_chunk(m, chunk);
      MPI_Send(chunk, n, MPI_LONG, st.MPI_SOURCE, TAG_WORK, MPI_COMM_WORLD);
    } else if (st.MPI_TAG == TAG_ROW) {
      int len;
      MPI_Get_count(&st, MPI_CHAR, &len);
      if (len < 1 || len > ROW_MAX) {
        snprintf(err, err_sz, "a worker sent a row of %d bytes", len);
        return -1;
      }
      MPI_Recv(row, len, MPI_CHAR, st.MPI_SOURCE, TAG_ROW, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      row[len - 1] = '\0';
      if (master_row(m, row, err, err_sz)) return -1;
    } else {
      MPI_Recv(NULL, 0, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (st.MPI_TAG == TAG_BYE) active--;
    }
  }
  return 0;
}

/* Rank 0: open, serve (or run alone), finish, report. */
static int rank0(const tdcr_study* s, const char* out, int resume, int jobs, int size,
                 const char* summary, const char* chart) {
  char err[1024] = "";
  master m;
  memset(&m, 0, sizeof m);
  m.s = s;
  m.total = tdcr_study_size(s);
  m.workers = size - 1;
  tdcr_status open_st = TDCR_OK;
  m.f = tdcr_study_file_open(s, out, resume, &open_st, err, sizeof err);
  int ok = m.f != NULL;
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (!ok) {
    fprintf(stderr, "lockplan study: %s\n", err);
    return study_open_exit(open_st);
  }
  if (tdcr_study_file_note(m.f)[0])
    fprintf(stderr, "lockplan study: %s\n", tdcr_study_file_note(m.f));
  m.pr = (study_progress){isatty(2), tdcr_study_file_count(m.f), tdcr_clock_s(), 0.0, 0};
  int rc = CLI_EXIT_OK;
  if (size == 1) {
    if (tdcr_study_run(s, m.f, jobs, NULL, study_progress_cb, &m.pr, NULL, err, sizeof err))
      rc = CLI_EXIT_IO;
  } else if (run_master(&m, err, sizeof err)) {
    rc = CLI_EXIT_IO;
  }
  study_progress_show(&m.pr, tdcr_study_file_count(m.f), m.total, 1);
  if (m.pr.shown) fputc('\n', stderr);
  if (rc) {
    fprintf(stderr, "lockplan study: %s; the rows so far are in %s.part (--resume continues)\n",
            err, out);
    tdcr_study_file_close(m.f);
    MPI_Abort(MPI_COMM_WORLD, CLI_EXIT_IO);
    return rc;
  }
  if (tdcr_study_file_finish(m.f, err, sizeof err)) {
    /* every row is in RESULTS.csv.part, kept: --resume writes RESULTS.csv */
    fprintf(stderr, "lockplan study: %s; all %ld rows are in %s.part (--resume writes the file)\n",
            err, tdcr_study_file_count(m.f), out);
    rc = CLI_EXIT_IO;
  } else {
    rc = study_report(s, m.f, summary, chart, out, tdcr_clock_s() - m.pr.t0, jobs, size,
                      m.pr.resumed);
  }
  tdcr_study_file_close(m.f);
  return rc;
}

int study_mpi_main(const tdcr_study* s, const char* out, int resume, int jobs,
                   const char* summary_path, const char* chart_path) {
  int provided = 0, rank = 0, size = 1;
  if (MPI_Init_thread(NULL, NULL, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
    fputs("lockplan study: MPI_Init_thread failed\n", stderr);
    return CLI_EXIT_IO;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (jobs < 1 || provided < MPI_THREAD_SERIALIZED) jobs = 1;
  int rc = CLI_EXIT_OK;
  if (rank == 0) {
    rc = rank0(s, out, resume, jobs, size, summary_path, chart_path);
  } else {
    int ok = 0;
    MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (ok)
      run_worker(s, jobs);
    else
      rc = CLI_EXIT_IO;
  }
  MPI_Finalize();
  return rc;
}
