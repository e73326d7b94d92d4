/* cmd_study.c: `lockplan study`: every plan of a study (designs x targets
 * x objectives, planner/tdcr_study.h) on all cores, or across machines
 * with MPI (study_mpi.c; both show progress with study_progress.c), into one CSV row per plan, a
 * summary per design and a chart.
 *
 * Order of work: arguments, the study file (exit 2 with FILE:LINE:COL and
 * nothing written), the results file (a fresh PATH.part, or with --resume
 * the rows already there), the plans on --jobs threads (progress on stderr
 * when it is a terminal), then the results in index order (atomically),
 * the summary and the chart, and a final summary line. SIGINT and SIGTERM
 * stop handing out plans: the rows so far stay in PATH.part for --resume
 * and the exit code is 128 + the signal (130, 143), as for every command.
 * PATH.part is the resume file: it stays after a signal, a kill or a
 * failed write (a full disk: exit 3), and is removed when RESULTS.csv is
 * written. --resume refuses rows made with another fingerprint (exit 2,
 * saying what changed: docs/studies-resume.md). GSL's handler was switched
 * off in main, before any thread.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli_internal.h"
#include "study_cli.h"

typedef struct study_args {
  const char* study;
  const char* output;
  const char* summary; /* NULL: RESULTS with .summary.yaml */
  const char* chart;   /* NULL: RESULTS with .png */
  int no_chart;
  int jobs; /* 0: the core count (1 per rank under MPI) */
  int resume;
  long limit; /* 0: all plans */
} study_args;

static const char description[] =
    "Run every plan of a study: each design (mechanism placement) against each\n"
    "target shape with each objective (none, min_cmi, max_cmi, range), one CSV row\n"
    "per plan (reached, shape error, cmi6 in rad^3/N^6 and cmi3 in m^3/N^3,\n"
    "structure, steps, solves, time; a failed or stopped plan is a row with its\n"
    "reason). Every plan has its own seed from the study seed and its indices, so\n"
    "the file does not depend on --jobs or on the number of MPI ranks (save the\n"
    "last column, time_s). Rows are appended to RESULTS.csv.part as plans finish;\n"
    "at the end RESULTS.csv is written in index order atomically and the .part is\n"
    "removed. RESULTS.csv.part is the resume file: it is kept, on purpose, after\n"
    "a signal, a kill or a failed write (a full disk), and --resume continues from\n"
    "it. Every row carries the study's fingerprint (the program's version, the\n"
    "robot file's content and every setting that changes a row): --resume refuses\n"
    "rows made with another one, saying what changed. Study format:\n"
    "configs/studies/README.md; resuming: docs/studies-resume.md. Across MPI ranks:\n\n"
    "  mpirun -n K lockplan study STUDY.yaml -o RESULTS.csv ...";

static const cli_option options[] = {
    {"--output", 'o', "RESULTS.csv",
     "results CSV (required; not stdout: RESULTS.csv.part keeps "
     "the rows for --resume)",
     "file csv", NULL, 1},
    {"--jobs", 0, "N", "threads (default:~the core count; 1 per rank under MPI)", NULL, NULL, 0},
    {"--resume", 0, NULL,
     "continue from RESULTS.csv.part (or RESULTS.csv) after a crash, a kill or a full disk: "
     "its complete rows are kept if they were made with this study's fingerprint (else exit 2, "
     "saying what changed); a cut last line is dropped, and said so, and the plans of rows "
     "stopped by the time limit run again (where it falls depends on the machine's load)",
     NULL, NULL, 0},
    {"--limit", 0, "N", "run only the first N plans of the work list (a subset)", NULL, NULL, 0},
    {"--max-plans", 0, "N",
     "refuse a study that would run more than N plans (default:~1000000; --limit runs a subset)",
     NULL, NULL, 0},
    {"--summary", 0, "FILE",
     "per-design summary, YAML or JSON by extension (default:~RESULTS.summary.yaml)",
     "file yaml yml json", NULL, 0},
    {"--chart", 0, "FILE",
     "chart of the stiffness range per design, PNG or SVG (default:~"
     "RESULTS.png)",
     "file png svg", NULL, 0},
    {"--no-chart", 0, NULL, "no chart", NULL, NULL, 0},
    CLI_OPTION_MAX_INPUT_MB,
    {NULL, 0, NULL, NULL, NULL, NULL, 0}};

static const char notes[] =
    "Progress (done / total, rate, time left) goes to stderr when it is a terminal;\n"
    "a final summary line always does.\n\n"
#ifdef LOCKPLAN_HAVE_MPI
    "MPI: this build runs across the ranks of mpirun (rank 0 writes the files).";
#else
    "MPI: not in this build (configure with -DLOCKPLAN_MPI=ON and libopenmpi-dev).";
#endif

static const cli_exit exits[] = {
    {0, "every plan has a row"},
    {2, "bad arguments or input, or --resume on rows made with another fingerprint"},
    {3,
     "output could not be written (the rows so far stay in RESULTS.csv.part: --resume "
     "continues)"},
    {130, "interrupted by SIGINT (the rows so far stay in RESULTS.csv.part: --resume continues)"},
    {143, "interrupted by SIGTERM (likewise)"},
    {0, NULL}};

/* ---------------------------------------------------------------- arguments */

static int bad(const char* name, const char* value, const char* what) {
  fprintf(stderr, "lockplan study: bad value '%s' for %s (%s)\n", value ? value : "", name, what);
  return -1;
}

static int set_option(void* args, const char* name, const char* value) {
  study_args* a = args;
  char* end = NULL;
  if (!value) {
    fprintf(stderr, "lockplan study: option '%s' needs a value\n", name);
    return -1;
  }
  if (strcmp(name, "-o") == 0 || strcmp(name, "--output") == 0) {
    a->output = value;
  } else if (strcmp(name, "--summary") == 0) {
    a->summary = value;
  } else if (strcmp(name, "--chart") == 0) {
    a->chart = value;
  } else if (strcmp(name, "--jobs") == 0) {
    long v = strtol(value, &end, 10);
    if (end == value || *end || v < 1 || v > 1024) return bad(name, value, "1..1024");
    a->jobs = (int)v;
  } else if (strcmp(name, "--limit") == 0) {
    long v = strtol(value, &end, 10);
    if (end == value || *end || v < 1) return bad(name, value, "a plan count >= 1");
    a->limit = v;
  } else if (strcmp(name, "--max-plans") == 0) {
    return cli_limit_set_plans("study", value);
  } else {
    fprintf(stderr, "lockplan study: unknown option '%s'\n", name);
    return -1;
  }
  return 0;
}

static int flag(void* args, const char* name) {
  study_args* a = args;
  if (strcmp(name, "--resume") == 0) return a->resume = 1;
  if (strcmp(name, "--no-chart") == 0) return a->no_chart = 1;
  return 0;
}

const cli_command cli_study_command = {
    .name = "study",
    .summary = "run a study: designs x targets x objectives on all cores (and MPI ranks)",
    .input = "STUDY.yaml",
    .description = description,
    .options = options,
    .help_column = 22,
    .notes = notes,
    .exits = exits,
    .run = cli_study_main,
    .set_option = set_option,
    .flag = flag};

/* RESULTS.csv -> RESULTS + suffix (malloc'd) */
static char* derived(const char* out, const char* suffix) {
  size_t n = strlen(out);
  if (n > 4 && strcmp(out + n - 4, ".csv") == 0) n -= 4;
  char* p = malloc(n + strlen(suffix) + 1);
  if (!p) return NULL;
  memcpy(p, out, n);
  strcpy(p + n, suffix);
  return p;
}

/* ---------------------------------------------------------------- signals */

static volatile int stop_flag;
static volatile sig_atomic_t stop_signal; /* the first signal that stopped the run */

static void on_signal(int sig) {
  if (!stop_signal) stop_signal = sig;
  stop_flag = 1;
}

static void catch_signals(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

/* ---------------------------------------------------------------- serial / threads */

static int default_jobs(void) {
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 && n <= 1024 ? (int)n : 1;
}

static int run_local(const tdcr_study* s, const study_args* a, const char* summary,
                     const char* chart) {
  char err[1024] = "";
  int jobs = a->jobs ? a->jobs : default_jobs();
  tdcr_status open_st = TDCR_OK;
  tdcr_study_file* f = tdcr_study_file_open(s, a->output, a->resume, &open_st, err, sizeof err);
  if (!f) {
    fprintf(stderr, "lockplan study: %s\n", err);
    return study_open_exit(open_st);
  }
  if (tdcr_study_file_note(f)[0]) fprintf(stderr, "lockplan study: %s\n", tdcr_study_file_note(f));
  study_progress pr = {isatty(2), tdcr_study_file_count(f), tdcr_clock_s(), 0.0, 0};
  catch_signals();
  tdcr_status st =
      tdcr_study_run(s, f, jobs, NULL, study_progress_cb, &pr, &stop_flag, err, sizeof err);
  study_progress_show(&pr, tdcr_study_file_count(f), tdcr_study_size(s), 1);
  if (pr.shown) fputc('\n', stderr);
  int rc = CLI_EXIT_OK;
  if (st || stop_flag) {
    fprintf(stderr, "lockplan study: %s; %ld of %ld rows are in %s.part (--resume continues)\n",
            st                       ? err
            : stop_signal == SIGTERM ? "interrupted by SIGTERM"
                                     : "interrupted by SIGINT",
            tdcr_study_file_count(f), tdcr_study_size(s), a->output);
    /* a write failure is exit 3; a signal, 128 + the signal as for every command */
    rc = st ? CLI_EXIT_IO : 128 + (stop_signal ? (int)stop_signal : SIGINT);
  } else if (tdcr_study_file_finish(f, err, sizeof err)) {
    /* every row is in RESULTS.csv.part, kept: --resume writes RESULTS.csv */
    fprintf(stderr, "lockplan study: %s; all %ld rows are in %s.part (--resume writes the file)\n",
            err, tdcr_study_file_count(f), a->output);
    rc = CLI_EXIT_IO;
  } else {
    rc = study_report(s, f, summary, chart, a->output, tdcr_clock_s() - pr.t0, jobs, 1, pr.resumed);
  }
  tdcr_study_file_close(f);
  return rc;
}

int cli_study_main(int argc, char** argv) {
  study_args a;
  memset(&a, 0, sizeof a);
  int rc = cli_parse_args(&cli_study_command, argc, argv, &a, &a.study);
  if (rc == 1) {
    cli_help(stdout, &cli_study_command);
    return CLI_EXIT_OK;
  }
  if (rc == 0 && !a.output) {
    fputs("lockplan study: missing -o RESULTS.csv\n", stderr);
    rc = -1;
  }
  if (rc == 0 && strcmp(a.output, "-") == 0) {
    fputs("lockplan study: -o -: the results need a file (RESULTS.csv.part for --resume)\n",
          stderr);
    rc = -1;
  }
  if (rc) {
    cli_usage(stderr, &cli_study_command);
    return CLI_EXIT_INPUT;
  }
  char err[1024] = "";
  tdcr_study* s = tdcr_study_load(a.study, err, sizeof err);
  if (!s) {
    cli_load_error("study", a.study, err);
    return CLI_EXIT_INPUT;
  }
  s->limit = a.limit;
  /* the work is counted before any design or target is made */
  if (cli_limit_check_study(a.study, s) != CLI_EXIT_OK) {
    tdcr_study_destroy(s);
    return CLI_EXIT_INPUT;
  }
  char* summary = a.summary ? NULL : derived(a.output, ".summary.yaml");
  char* chart = a.chart || a.no_chart ? NULL : derived(a.output, ".png");
  const char* sum_path = a.summary ? a.summary : summary;
  const char* chart_path = a.no_chart ? NULL : a.chart ? a.chart : chart;
  if (cli_output_check("study", "-o", a.output) != CLI_EXIT_OK ||
      cli_output_check("study", "--summary", sum_path) != CLI_EXIT_OK ||
      cli_output_check("study", "--chart", chart_path) != CLI_EXIT_OK) {
    free(summary);
    free(chart);
    tdcr_study_destroy(s);
    return CLI_EXIT_IO;
  }
#ifdef LOCKPLAN_HAVE_MPI
  if (study_mpi_launched())
    rc = study_mpi_main(s, a.output, a.resume, a.jobs, sum_path, chart_path);
  else
#endif
    rc = run_local(s, &a, sum_path, chart_path);
  free(summary);
  free(chart);
  tdcr_study_destroy(s);
  return rc;
}
