/* ompl_bridge.h: plain C interface to OMPL (planner/ompl_bridge.cpp, the
 * project's only C++ file). Internal to the planner module.
 *
 * One call plans one geometric path in a box of R^dim (a RealVectorStateSpace
 * with the given bounds) from start to goal. Validity is the caller's: a
 * state callback and a motion callback, each with a void* user pointer.
 * Only C crosses the boundary: every entry point catches every exception
 * (ompl::Exception, std::bad_alloc, anything else) and turns it into a
 * status and a message.
 *
 * Process-wide state: OMPL's random seed and its console are global. Each
 * call therefore holds one process-wide lock for its whole duration, sets the
 * seed once, before any OMPL object (planner, sampler, simplifier) exists,
 * and sends OMPL's console output to the problem's log callback (or drops
 * it): nothing from OMPL reaches stdout. The same problem and seed give the
 * same path, whatever ran before in the process, for planners that run in
 * the calling thread (PRM and SPARS search in a second thread, so their
 * results depend on timing). Calls to the validity callbacks are serialised,
 * so they need not be reentrant; they run in the calling thread except for
 * those planners.
 */
#ifndef TDCR_OMPL_BRIDGE_H
#define TDCR_OMPL_BRIDGE_H

#include "tdcr_model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 1 if the state q (dim values) is valid, else 0. */
typedef int (*paths_ompl_valid_fn)(const double* q, void* user);

/* 1 if the straight motion from a to b is valid, else 0; then *last_valid
 * (when non-NULL) gets the fraction in [0, 1) of the motion that was valid. */
typedef int (*paths_ompl_motion_fn)(const double* a, const double* b, double* last_valid,
                                    void* user);

/* Log levels of paths_ompl_log_fn. */
enum { PATHS_OMPL_DEBUG = 0, PATHS_OMPL_INFO, PATHS_OMPL_WARN, PATHS_OMPL_ERROR };

/* One line of OMPL's console output (no trailing newline). */
typedef void (*paths_ompl_log_fn)(int level, const char* msg, void* user);

typedef struct paths_ompl_problem {
  int dim;          /* dimension of the space, 1..TDCR_MAX_TENDONS */
  const double* lo; /* lower bounds (dim) */
  const double* hi; /* upper bounds (dim), hi > lo */
  const double* start;
  const double* goal;
  const char* planner;         /* OMPL's class name, e.g. "RRTConnect"; NULL or "" for RRTConnect */
  double time_s;               /* planning budget, s */
  long max_checks;             /* budget of validity checks (states and motions), 0: none. The
                                  planner stops at whichever of time_s and max_checks comes
                                  first; with a time_s that is never reached, the outcome does
                                  not depend on the machine's speed */
  int simplify_rounds;         /* rounds of shortcutting and vertex reduction; 0: none. A fixed
                                  amount of work, not a time, so a seed gives one path */
  unsigned long seed;          /* OMPL's RNG seed, 1..4294967295 */
  int optimize;                /* 0: stop at the first exact solution; 1: asymptotically optimal
                                  planners use the whole budget to shorten it */
  double goal_threshold;       /* a state this close to goal (Euclidean) reaches it */
  paths_ompl_valid_fn valid;   /* required */
  paths_ompl_motion_fn motion; /* required */
  void* user;                  /* passed to valid and motion */
  paths_ompl_log_fn log;       /* Nullable: OMPL's messages are dropped */
  void* log_user;
} paths_ompl_problem;

/* Caller-owned; paths_ompl_result_release frees the paths. */
typedef struct paths_ompl_result {
  tdcr_status status; /* as returned */
  int exact;          /* 1: OMPL found an exact solution (the only kind returned) */
  int approximate;    /* 1: OMPL found only an approximate one, which was discarded */
  double approx_gap;  /* distance from goal of that approximate solution */
  int n_raw;          /* states of the path as the planner returned it */
  double* raw;        /* (n_raw * dim) */
  int n_point;        /* states of the simplified path (a copy of raw without simplification) */
  double* path;       /* (n_point * dim); starts at start, ends at goal exactly */
  long n_checks;      /* validity checks (states and motions) made while planning */
  double plan_time_s;
  double simplify_time_s; /* time the simplification took */
  char message[512];      /* why it failed, or OMPL's planner status */
} paths_ompl_result;

/* Defaults: RRTConnect, 1 s, no check budget, no simplification, seed 1, no optimisation,
 * goal_threshold 1e-9; sizes, bounds and callbacks are left zero. */
void paths_ompl_problem_default(paths_ompl_problem* p);

/* Plan. Statuses: TDCR_OK (exact solution in res->path), TDCR_ENOPLAN (no
 * exact solution within the budget, or start or goal invalid: res->message
 * says which), TDCR_EINVAL (bad problem, unknown planner, or an exception
 * from OMPL: message), TDCR_ENOMEM. res is always initialised, so
 * paths_ompl_result_release is safe after any return. */
tdcr_status paths_ompl_plan(const paths_ompl_problem* p, paths_ompl_result* res);

/* Free the paths of a result (safe on a zero-filled or released one). */
void paths_ompl_result_release(paths_ompl_result* res);

/* 1 if name is a planner this bridge can make, else 0. */
int paths_ompl_known(const char* name);

/* The planner names, comma-separated (static string). */
const char* paths_ompl_names(void);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_OMPL_BRIDGE_H */
