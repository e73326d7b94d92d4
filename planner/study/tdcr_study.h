/* tdcr_study.h: offline strategy evaluation: many plans (tdcr_plan_run)
 * over designs (mechanism placements) x targets (goal files or shapes
 * sampled from the workspace) x objectives, with results that do not
 * depend on how the work is split.
 *
 * A study (read from a study file, configs/studies/README.md) expands into
 * a work list of n_design * n_target * n_objective plans. Plan `index`
 * is (design * n_target + target) * n_objective + objective, and every plan
 * gets its own seed, a splitmix64 hash of the study seed and its three
 * indices, so a plan's result is the same whether it runs first or last,
 * alone or on a thread or rank among many.
 *
 * Thread safety: tdcr_study_plan on separate indices may run concurrently
 * on one const study. Each plan makes its own tdcr_data and its design's
 * robot; a sampled target is made by the first plan that needs it, under
 * the study's mutex (study_lazy.c), and only read after. NLopt's random
 * state (nlopt_srand) is thread-local in Debian's libnlopt (built with
 * thread-local storage), and the algorithms the planner uses (SLSQP,
 * BOBYQA) draw no random numbers. OMPL's seed and console are
 * process-global: the bridge (ompl_bridge.cpp) holds one process mutex
 * around every OMPL run, so tension paths are safe but serialised. GSL's
 * error handler is process-global: the program calls
 * gsl_set_error_handler_off() once, before any thread starts.
 *
 * Units: SI; every CMI names its unit (cmi6 rad^3/N^6, cmi3 m^3/N^3).
 * The library never prints: progress goes to a callback.
 */
#ifndef TDCR_STUDY_H
#define TDCR_STUDY_H

#include <stddef.h>
#include <stdio.h>

#include "tdcr_planner.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ study */

#define TDCR_STUDY_MAX_OBJECTIVES 4
#define TDCR_STUDY_MAX_QUANTILES 8

typedef enum tdcr_study_objective {
  TDCR_STUDY_NONE = 0, /* closest shape (tdcr_plan objective none) */
  TDCR_STUDY_MIN_CMI,  /* stiffest plan */
  TDCR_STUDY_MAX_CMI,  /* most compliant plan */
  TDCR_STUDY_RANGE     /* both, for the same target: one row with max / min */
} tdcr_study_objective;

/* One design: a placement of mechanisms on the study's robot. */
typedef struct tdcr_study_design {
  int n_lock;
  int lock[TDCR_MAX_LOCKS]; /* disks, ascending */
  tdcr_robot* robot;        /* the study's robot with these mechanisms (owned) */
} tdcr_study_design;

/* One target: a goal whose stiffness, limits and search settings the study
 * sets per plan (only its target terms, tolerances, gravity and loads are
 * used). */
typedef struct tdcr_study_target {
  char name[64];   /* goal file name, or "sample-K-s" / "sample-K-c" */
  tdcr_goal* goal; /* owned; mechanisms are set per design */
} tdcr_study_target;

struct tdcr_study_lazy; /* the sampled targets, made when first used (study_lazy.c) */

/* Designs and sampled targets are made when a plan needs them, not when the
 * file is read (issue 23): design i is placement[i] for i < n_placement,
 * then the k-subsets of disks 0..n (k = every) in lexicographic order,
 * without those listed (their ranks in skip); tdcr_study_design_at and
 * tdcr_study_design_robot give one. Targets 0..n_goal-1 are the goal files
 * (target[]), then the sample's, made by tdcr_study_target_at. */
typedef struct tdcr_study {
  char* path; /* study file (owned) */
  char* name; /* name: (owned, nullable) */
  tdcr_robot* robot;
  int n_design;                 /* n_placement + the k-subsets not listed */
  int n_placement;              /* designs.placements, without repeats */
  tdcr_study_design* placement; /* (n_placement); robot NULL */
  int every;                    /* k of designs.every (0: none) */
  int n_skip;
  long* skip; /* (n_skip) ascending ranks of the k-subsets that are listed placements */
  int n_target;
  int n_goal;                   /* targets from goal files */
  tdcr_study_target* target;    /* (n_goal) */
  struct tdcr_study_lazy* lazy; /* sampled targets (owned) */
  int size_line, size_col;      /* where the size is set (designs or targets.sample.count) */
  const char* size_key;         /* its key path (static) */
  int n_objective;
  tdcr_study_objective objective[TDCR_STUDY_MAX_OBJECTIVES];
  tdcr_cmi_measure measure; /* the measure of min/max/range (default cmi3) */
  int max_steps;            /* limits.steps (default 3) */
  double tension_max;       /* limits.tension_max, N (<= 0: 2 tau_quarter) */
  unsigned long seed;       /* study seed */
  double time_limit_s;      /* per plan (default 60; the solve cap is the budget that
                               keeps results deterministic) */
  int beam_width, refine, max_solves;
  int n_quantile;
  double quantile[TDCR_STUDY_MAX_QUANTILES]; /* summary quantiles (default 0.1, 0.5, 0.9) */
  int n_mark;                                /* designs marked in charts (summary.mark) */
  long limit;        /* > 0: the study is its first `limit` plans (a documented subset); 0: all */
  int mark[16];      /* their design indices */
  char* fingerprint; /* what determines a row (owned): version, robot and study settings,
                        one line of "key=value" parts (docs/studies-resume.md); every
                        CSV row carries it and --resume refuses rows with another */
} tdcr_study;

/* Read a study file (format: configs/studies/README.md): load its robot and
 * goal files, make one robot per design and sample the workspace targets
 * (each target from its own seed, so sampling is deterministic). Caller
 * owns the result (tdcr_study_destroy). Returns NULL with
 * "FILE:LINE:COL: PATH: message" in err. Nullable: err. */
tdcr_study* tdcr_study_load(const char* path, char* err, size_t err_sz);

/* Same, from a string; name is used in messages and its directory resolves
 * relative paths. Nullable: name, err. */
tdcr_study* tdcr_study_load_string(const char* yaml, const char* name, char* err, size_t err_sz);

/* Nullable: s. */
void tdcr_study_destroy(tdcr_study* s);

/* n_design * n_target * n_objective, or limit when it is smaller. */
long tdcr_study_size(const tdcr_study* s);

/* Design i (0 <= i < n_design): its mechanisms into *out (robot NULL).
 * Returns TDCR_OK or TDCR_EINVAL (i out of range). */
tdcr_status tdcr_study_design_at(const tdcr_study* s, int i, tdcr_study_design* out);

/* A new robot of design i (the study's robot with the design's mechanisms;
 * caller destroys it), or NULL. */
tdcr_robot* tdcr_study_design_robot(const tdcr_study* s, int i);

/* The index of the design with these mechanisms (ascending), or -1. */
int tdcr_study_design_find(const tdcr_study* s, const int* lock, int n_lock);

/* Designs that the plans of tdcr_study_size (a --limit subset included)
 * cover: the first tdcr_study_designs_run(s) designs. */
int tdcr_study_designs_run(const tdcr_study* s);

/* Target i (0 <= i < n_target), made on first use (a sampled target is a
 * solve; thread-safe, and the same whichever thread makes it). NULL with a
 * located message in err when its sampling fails ("no converged shape").
 * Valid until the study is destroyed. Nullable: err. */
const tdcr_study_target* tdcr_study_target_at(const tdcr_study* s, int i, char* err, size_t err_sz);

/* What a study will cost, counted from the file alone (tdcr_study_estimate). */
typedef struct tdcr_study_cost {
  double plans;    /* n_design * n_target * n_objective (before a --limit) */
  double run;      /* plans that run: tdcr_study_size */
  double seconds;  /* CPU time of run, s: 0.23 s per plan at 16 disks (docs/performance.md,
                      Studies), times (n_disk / 16)^2 */
  double bytes;    /* memory of run: results, targets made, a design robot per plan */
  int line, col;   /* where its size is set */
  const char* key; /* that key path */
} tdcr_study_cost;

void tdcr_study_estimate(const tdcr_study* s, tdcr_study_cost* out);

/* "none", "min_cmi", "max_cmi", "range"; parse returns 0 or -1. */
const char* tdcr_study_objective_name(tdcr_study_objective o);
int tdcr_study_objective_parse(const char* name, tdcr_study_objective* o);

/* Design, target and objective of a plan index. */
void tdcr_study_split(const tdcr_study* s, long index, int* design, int* target, int* objective);

/* The seed of a plan: splitmix64 of the study seed and the three indices,
 * in 1..2^32-1. */
unsigned long tdcr_study_seed(const tdcr_study* s, int design, int target, int objective);

/* ------------------------------------------------------------ results */

/* The outcome of one plan of the work list (a CSV row). */
typedef struct tdcr_study_result {
  long index;
  int design, target, objective;
  tdcr_status status; /* TDCR_OK, or why no plan came out (reason) */
  char reason[160];   /* empty when status is TDCR_OK and no stop */
  int reached;
  double worst;           /* largest term error / tolerance (NaN: none) */
  double disk_error;      /* m (NaN: none) */
  double cmi6, cmi3;      /* rad^3/N^6, m^3/N^3 (NaN: none) */
  double cmi_low;         /* range: the measure of the min_cmi plan, SI (NaN otherwise) */
  double cmi_high;        /* range: the measure of the max_cmi plan, SI */
  double range;           /* range: cmi_high / cmi_low when both reached (NaN otherwise) */
  char structure[192];    /* "{0} -> {0,8}" (range: "MIN | MAX") */
  int steps;              /* steps of the plan */
  long solves;            /* model solves */
  const char* stopped_by; /* static string or NULL; a plan cut by "time_limit" may
                             differ between runs */
  double time_s;          /* wall time, s (the one column a comparison ignores) */
} tdcr_study_result;

/* Run plan `index` of s (0 <= index < tdcr_study_size) and fill res. A plan
 * that fails is a result with its status and reason, never missing.
 * Thread-safe on one const study. Nullable: solve (default options). */
void tdcr_study_plan(const tdcr_study* s, long index, const tdcr_solve_opts* solve,
                     tdcr_study_result* res);

/* The CSV header line (with '\n'; static string). The last column is
 * time_s, the only one that differs between runs of the same study. */
const char* tdcr_study_csv_header(void);

/* One CSV row of res into buf (with '\n', always NUL-terminated). Returns
 * its length, or -1 if buf is too small. */
int tdcr_study_csv_row(const tdcr_study* s, const tdcr_study_result* res, char* buf, size_t sz);

/* Parse a row made by tdcr_study_csv_row (with or without '\n') back into
 * res (structure and reason included). Returns 0, or -1 if it is not a
 * complete row. */
int tdcr_study_csv_parse(const char* line, tdcr_study_result* res);

/* ------------------------------------------------------------ results file */

/* A results file written incrementally: one row per completed plan,
 * flushed, in completion order; tdcr_study_file_finish rewrites it in index
 * order atomically, so the final file equals an uninterrupted serial run's
 * (save the time_s column). */
typedef struct tdcr_study_file tdcr_study_file;

/* Open path for s. resume = 0: start afresh (an existing file is replaced
 * only when the run finishes; until then rows go to PATH.part). resume = 1:
 * read PATH.part (or PATH) if it exists, check its header, keep every
 * complete row of this study and continue after them. A row made with
 * another fingerprint (s->fingerprint: the version, the robot or a setting
 * that changes rows differs) is refused, TDCR_EINVAL with what changed in
 * err; a row that is not a plan of s, TDCR_EPARSE; a last line without
 * its newline (a run cut while writing it) is dropped and said so in
 * tdcr_study_file_note. Returns NULL with the status in *status (TDCR_EIO:
 * a file could not be read or written, TDCR_ENOMEM) and a message in err.
 * Nullable: status, err. */
tdcr_study_file* tdcr_study_file_open(const tdcr_study* s, const char* path, int resume,
                                      tdcr_status* status, char* err, size_t err_sz);

/* What opening with resume dropped, as a message ("" if nothing): owned by
 * f, valid while it is open. */
const char* tdcr_study_file_note(const tdcr_study_file* f);

/* 1 if plan index already has a row. */
int tdcr_study_file_done(const tdcr_study_file* f, long index);

/* Completed plans (rows). */
long tdcr_study_file_count(const tdcr_study_file* f);

/* Append res's row and flush. Returns TDCR_OK or TDCR_EIO (message in err). */
tdcr_status tdcr_study_file_add(tdcr_study_file* f, const tdcr_study_result* res, char* err,
                                size_t err_sz);

/* The results held (index order; NULL where none yet). */
const tdcr_study_result* tdcr_study_file_result(const tdcr_study_file* f, long index);

/* Write every row in index order to PATH atomically (fsync, rename) and
 * remove PATH.part. Returns TDCR_OK, TDCR_EIO or TDCR_EINVAL (rows are
 * missing; message in err). The file stays open (results readable). */
tdcr_status tdcr_study_file_finish(tdcr_study_file* f, char* err, size_t err_sz);

/* Nullable: f. Closes without finishing (PATH.part stays for --resume). */
void tdcr_study_file_close(tdcr_study_file* f);

/* ------------------------------------------------------------ running */

/* Progress after each completed plan (called with the pool's lock held:
 * keep it short). */
typedef void (*tdcr_study_progress_fn)(void* user, long done, long total,
                                       const tdcr_study_result* last);

/* Run every plan of s that f does not have yet on n_jobs threads (>= 1),
 * each row added to f as it completes. Returns TDCR_OK, TDCR_EIO (a write
 * failed: the rows so far are in the file) or TDCR_ENOMEM. Stops early
 * (TDCR_OK, fewer rows) when *stop becomes nonzero. Nullable: solve,
 * progress, stop, err. */
tdcr_status tdcr_study_run(const tdcr_study* s, tdcr_study_file* f, int n_jobs,
                           const tdcr_solve_opts* solve, tdcr_study_progress_fn progress,
                           void* user, volatile int* stop, char* err, size_t err_sz);

/* A generic pool: n_jobs threads each take the next index from next()
 * (called with the pool's lock held; returns -1 when there is no more
 * work), run tdcr_study_plan, and hand the result to done() (lock held;
 * nonzero stops the pool). Used by tdcr_study_run and by MPI workers.
 * Returns TDCR_OK, TDCR_ENOMEM, or the first nonzero done() return as
 * TDCR_EIO. */
typedef long (*tdcr_study_next_fn)(void* user);
typedef int (*tdcr_study_done_fn)(void* user, const tdcr_study_result* res);
tdcr_status tdcr_study_pool(const tdcr_study* s, int n_jobs, const tdcr_solve_opts* solve,
                            tdcr_study_next_fn next, tdcr_study_done_fn done, void* user);

/* ------------------------------------------------------------ summary */

/* Per design: reach rate per objective, the stiffness range (max / min of
 * the measure for targets where both the min_cmi and the max_cmi plan, or
 * the range plan, reached) and time. */
typedef struct tdcr_study_design_summary {
  int design;
  int n_plan;                               /* rows of this design */
  int n_reached[TDCR_STUDY_MAX_OBJECTIVES]; /* per objective */
  int n_failed;                             /* rows with a status other than OK */
  int n_range;                              /* targets with a range */
  double range_q[TDCR_STUDY_MAX_QUANTILES]; /* quantiles of the range (NaN: none) */
  double range_median;                      /* NaN: none */
  double time_median;                       /* s per plan */
  double reach_rate;                        /* reached rows / rows */
} tdcr_study_design_summary;

/* Summaries of the designs run from f's results (out has
 * tdcr_study_designs_run entries).
 * Returns TDCR_OK or TDCR_ENOMEM. */
tdcr_status tdcr_study_summarize(const tdcr_study* s, const tdcr_study_file* f,
                                 tdcr_study_design_summary* out);

/* A design as text: "[0, 8, 16]" into buf. Returns buf. */
char* tdcr_study_design_str(const tdcr_study_design* d, char* buf, size_t sz);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_STUDY_H */
