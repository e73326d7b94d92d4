/* study_cli.h: declarations shared by the files of `lockplan study`
 * (cmd_study.c, study_progress.c, study_report.c, study_mpi.c); nothing
 * else includes it. */
#ifndef LOCKPLAN_STUDY_CLI_H
#define LOCKPLAN_STUDY_CLI_H

#include <stdio.h>

#include "tdcr_study.h"

/* Progress on a terminal: done / total, rate, time left (progress.c-like,
 * stderr, at most every 0.2 s). */
typedef struct study_progress {
  int on;       /* stderr is a terminal */
  long resumed; /* rows there were at the start */
  double t0;    /* s, monotonic */
  double last;  /* s, last line shown */
  int shown;    /* a line is on screen */
} study_progress;

void study_progress_show(study_progress* p, long done, long total, int force);
/* tdcr_study_progress_fn that calls study_progress_show */
void study_progress_cb(void* user, long done, long total, const tdcr_study_result* last);

/* The summary (YAML or JSON by the file's extension) and the chart (PNG or
 * SVG) of a finished study, written atomically. The final summary line goes
 * to stderr. Returns a CLI exit code. Nullable: summary_path, chart_path
 * (not written). */
int study_report(const tdcr_study* s, const tdcr_study_file* f, const char* summary_path,
                 const char* chart_path, const char* results_path, double elapsed_s, int jobs,
                 int ranks, long resumed);

/* The exit code of a results file that tdcr_study_file_open refused with
 * status st: 2 for rows that are not this study's (EINVAL, EPARSE), else 3. */
int study_open_exit(tdcr_status st);

#ifdef LOCKPLAN_HAVE_MPI
/* 1 if this process was started by mpirun (Open MPI or a PMI launcher). */
int study_mpi_launched(void);

/* Run the study across the ranks of MPI_COMM_WORLD: rank 0 opens the
 * results file (resume as asked) and hands out chunks of plan indices; the
 * other ranks run them on `jobs` threads each and send their rows back.
 * Rank 0 then writes the same file, summary and chart as a serial run.
 * Returns the process's exit code. */
int study_mpi_main(const tdcr_study* s, const char* out, int resume, int jobs,
                   const char* summary_path, const char* chart_path);
#endif

#endif /* LOCKPLAN_STUDY_CLI_H */
