/* search_internal.h: declarations shared by the files of planner/search/
 * (never included from another library or from the CLI).
 *
 * Pieces, one file each, in dependency order (each file uses only the ones
 * above it; the library sits on tdcr_paths, tdcr_stiffness and tdcr_model):
 *   shape.c      target terms: errors, the scaled residual the optimisers
 *                minimise, and its sensitivity to the last step's tensions
 *   surrogate.c  the decoupled model (gravity and friction off) that scores
 *                lock-sequence structures and gives initial tensions
 *   runner.c     the full model as a state-transition function: sequences
 *                solved through a cache of state snapshots, solve counting,
 *                the search budget
 *   structure.c  lock-sequence structures and the beam search over them
 *   chain.c      sensitivities of every step's tensions by the chain rule
 *   memo.c       the record of reach phases
 *   context.c    the search's context: owns the runner, the chain work and
 *                the record (made and freed there only)
 *   refine.c     NLopt on the full model: reach the shape, then the CMI
 *   goal_io.c    goal files
 *   plan.c       the driver: search, refinement, counterparts, ranking, replay
 */
#ifndef TDCR_SEARCH_INTERNAL_H
#define TDCR_SEARCH_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "tdcr_planner.h"
#include "tdcr_math.h"
#include "tdcr_paths.h"
#include "tdcr_yaml.h"
#include "tdcr_clock.h"

/* ------------------------------------------------------------ structures */

/* A lock-sequence structure: the lock set of every step, ascending. */
typedef struct planner_structure {
  int n_step;
  int n_lock[TDCR_PLAN_MAX_STEPS];
  int lock[TDCR_PLAN_MAX_STEPS][TDCR_MAX_LOCKS];
} planner_structure;

/* Steps of a structure with tensions tau (n_step * n_tendon, applied), the
 * goal's gravity on every step and its loads on the last. */
void planner_make_steps(const tdcr_robot* r, const tdcr_goal* g, const planner_structure* s,
                        const double* tau, tdcr_step* steps);

/* The structure of a list of steps. */
void planner_structure_of(const tdcr_step* steps, int n_step, planner_structure* s);

/* Backbone length outside the portions of the last step, m. */
double planner_free_length(const tdcr_robot* r, const planner_structure* s);

/* 1 if the last step locks the whole backbone (disk 0 to the tip). */
int planner_whole_locked(const tdcr_robot* r, const planner_structure* s);

/* 1 if two structures lock the same portions at every step (then the model
 * gives them the same shape and compliance: a lone lock holds no portion). */
int planner_structure_same(const planner_structure* a, const planner_structure* b);

/* ------------------------------------------------------------ shape terms */

/* Scaled residual of the target terms: 3 entries per term (disk terms:
 * (O_i - target) / tolerance; direction terms: (z - z_target) / chord
 * tolerance, with the chord tolerance 2 sin(tol/2)), so a term is within
 * tolerance iff the norm of its three entries is <= 1. */
int planner_n_residual(const tdcr_goal* g);
void planner_residual(const tdcr_goal* g, const double* pos, const double* rot, int n_disk,
                      double* e);
/* Largest term norm of a residual (<= 1: all within). */
double planner_residual_worst(const tdcr_goal* g, const double* e);

/* ------------------------------------------------------------ runner */

typedef struct planner_cache_entry planner_cache_entry;

/* The full model as the search's state-transition function. Sequences are
 * solved from cached snapshots of their longest already-solved prefix, so
 * no prefix is solved twice while it stays in the cache. Every
 * tdcr_solve_step call is counted; when the goal's solve cap or time limit
 * is hit, planner_run refuses to solve (TDCR_ENOPLAN, stopped set). */
typedef struct planner_runner {
  const tdcr_robot* r;
  const tdcr_goal* g;
  tdcr_data* d;
  tdcr_compliance_work* cw;
  tdcr_state* start; /* the straight, unloaded start */
  int n_entry;
  planner_cache_entry* entry;
  uint64_t clock; /* LRU stamps */
  long n_solve;
  long max_solves;
  double t_start, t_limit; /* s */
  int stopped;             /* 0, or why the budget ended */
  int reached_any;         /* set by the driver: some alternative reached the goal already */
  const char* stopped_by;
  tdcr_plan_progress_fn progress;
  void* user;
  /* sensitivity work (shape.c) */
  int n_res, n_unknown_max;
  double *e, *e2, *dedq, *J, *dfdt, *x, *f0, *f1;
  int* piv;
} planner_runner;

tdcr_status planner_runner_init(planner_runner* run, const tdcr_robot* r, const tdcr_goal* g,
                                const tdcr_plan_opts* o);
void planner_runner_release(planner_runner* run);

/* Solve steps 0..n-1 (n >= 1) from the straight start; on TDCR_OK the data
 * holds the final equilibrium. A step that does not converge gives its
 * status (the data is then at the last good equilibrium). */
tdcr_status planner_run(planner_runner* run, const tdcr_step* steps, int n);

/* Keep the cached state after steps[0..n-1] (solved, converged) for the
 * rest of the plan: children of a refined structure branch from it. At
 * most half the cache is pinned; beyond that, nothing more is. */
void planner_pin(planner_runner* run, const tdcr_step* steps, int n);

/* 1 when the budget (solves, time) is used up; sets run->stopped. */
int planner_budget_out(planner_runner* run);

/* CMI at the data's equilibrium (right after a successful planner_run). */
tdcr_status planner_cmi(planner_runner* run, tdcr_cmi* cmi);

/* The same at an equilibrium next to one whose CMI (with its floor) is
 * base, e.g. a finite-difference step away: far above base's floor, the
 * floor is not computed (has_floor 0). The goal's measure is then that of
 * planner_cmi bit for bit: above the floor, the floor is the value. */
tdcr_status planner_cmi_near(planner_runner* run, const tdcr_cmi* base, tdcr_cmi* cmi);

/* log10 of the goal's measure in a CMI (-HUGE_VAL for 0). */
double planner_log_measure(const tdcr_goal* g, const tdcr_cmi* c);

/* Scaled residual at the data's equilibrium into run->e; returns the worst
 * term norm. */
double planner_eval_residual(planner_runner* run);

/* Sensitivity of the scaled residual (run->n_res rows) to the tensions of
 * the last step at the data's equilibrium, from the model's linearisation:
 * dx/dtau = -J^-1 dF/dtau (F is affine in the tensions, so dF/dtau is one
 * residual difference per tendon), then the kinematics. S is n_res x
 * n_tendon, row-major. Returns TDCR_OK or TDCR_ENUMERIC (J singular). */
tdcr_status planner_sensitivity(planner_runner* run, double* S);

/* de/dq (run->n_res x 3n, in run->dedq) at run->d's configuration (its
 * frames current), exact from the subsegments' rigid motions (shape.c). */
void planner_kinematic_jacobian(planner_runner* run);

/* The cached state after exactly steps[0..depth-1], solved and converged,
 * or NULL (runner.c). */
const tdcr_state* planner_cached_state(planner_runner* run, const tdcr_step* steps, int depth);

/* Sensitivity of the scaled residual to the tensions of every step of
 * steps[0..n-1] (S: run->n_res x n*n_tendon, row-major, column step*nt +
 * tendon), by the chain rule through the steps (chain.c): needs run->d at
 * the sequence's final equilibrium and every prefix in the cache, as
 * planner_run leaves them. TDCR_ENOPLAN if a prefix was evicted (use
 * differences then), TDCR_ENUMERIC if a Jacobian is singular. */
typedef struct planner_chain planner_chain;
tdcr_status planner_chain_sensitivity(planner_chain* c, planner_runner* run, const tdcr_step* steps,
                                      int n, double* S);
/* chain.c's work for robot r (the context makes it on first use); NULL on
 * no memory. */
planner_chain* planner_chain_create(const tdcr_robot* r);
void planner_chain_destroy(planner_chain* c);

/* ------------------------------------------------------------ reach record (memo.c) */

/* What a reach phase ended with (refine.c's phase 1 and its restarts). */
typedef struct planner_reach {
  double best_f, best_worst;
  double best_tau[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
  int done;
  tdcr_status fail;
  int last_reach; /* the nlopt_result of its last run */
} planner_reach;

typedef struct planner_reach_memo planner_reach_memo;
planner_reach_memo* planner_reach_memo_create(void);
void planner_reach_memo_destroy(planner_reach_memo* m);

/* The recorded reach phase of structure st from start (n_tau tensions),
 * usable when restarts are limited as given (reached_any), or NULL. */
const planner_reach* planner_reach_find(const planner_reach_memo* m, const planner_structure* st,
                                        const double* start, int n_tau, int reached_any);

/* Record one (copied); out of memory only skips the record. Nullable: m. */
void planner_reach_add(planner_reach_memo* m, const planner_structure* st, const double* start,
                       int n_tau, int limited, const planner_reach* result);

/* ------------------------------------------------------------ the search's context */

/* What one plan's search owns (context.c): made by planner_search_init
 * and freed by planner_search_release, and by nothing else. */
typedef struct planner_search {
  planner_runner run;       /* the model as the state-transition function */
  planner_chain* chain;     /* chain-rule work, made on first use (planner_search_chain) */
  int chain_failed;         /* its allocation failed: not tried again */
  planner_reach_memo* memo; /* the record of reach phases */
} planner_search;

tdcr_status planner_search_init(planner_search* s, const tdcr_robot* r, const tdcr_goal* g,
                                const tdcr_plan_opts* o);
void planner_search_release(planner_search* s);

/* The chain-rule work, made on first use; NULL when it could not be made
 * (the caller falls back to differences). */
planner_chain* planner_search_chain(planner_search* s);

/* ------------------------------------------------------------ surrogate */

/* Scratch for the decoupled model of one robot and goal. */
typedef struct planner_surrogate planner_surrogate;

planner_surrogate* planner_surrogate_create(const tdcr_robot* r, const tdcr_goal* g);
void planner_surrogate_destroy(planner_surrogate* s);

/* Fit the tensions of structure st on the decoupled model with NLopt
 * (bounded BOBYQA from tau, in place, plus n_random seeded starts).
 * Returns the objective (sum of squared scaled residuals) and sets *worst
 * to the worst term norm. */
double planner_surrogate_fit(planner_surrogate* s, const planner_structure* st, double* tau,
                             int n_random, tdcr_rng* rng, double* worst);

/* ------------------------------------------------------------ structure search */

/* One scored structure. */
typedef struct planner_candidate {
  planner_structure st;
  double tau[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS]; /* surrogate tensions */
  double score;                                       /* surrogate objective */
  double worst;                                       /* surrogate worst term norm */
  double free_len;                                    /* m */
} planner_candidate;

/* Beam search over structures with the surrogate: *out (malloc'd, caller
 * frees) gets every scored structure, *n_out their count, ranked for
 * refinement (objective-aware). Returns TDCR_OK or TDCR_ENOMEM. */
tdcr_status planner_search_structures(const tdcr_robot* r, const tdcr_goal* g,
                                      planner_surrogate* sur, tdcr_rng* rng, planner_runner* run,
                                      planner_candidate** out, int* n_out);

/* Sort candidates in place for refinement under g's objective (as
 * planner_search_structures leaves them). Returns TDCR_OK or TDCR_ENOMEM. */
tdcr_status planner_rank_candidates(const tdcr_goal* g, planner_candidate* c, int n);

/* ------------------------------------------------------------ refinement */

/* Result of refining one candidate on the full model. */
typedef struct planner_refined {
  tdcr_status status;
  double tau[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
  double tau_reach[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS]; /* end of phase 1 (its state is
                                                               pinned in the runner's cache) */
  double worst;   /* worst scaled term norm (HUGE_VAL: no converged run) */
  double measure; /* log10 of the goal's measure (NaN when not computed) */
  int cmi_ok;
  char optimizer[160]; /* how the NLopt runs ended, e.g. "reach: XTOL_REACHED; cmi: ..." */
} planner_refined;

/* Reach the shape: NLopt (SLSQP, bounded) on all tensions of st, starting
 * from tau, minimising the squared scaled residual; the last step's
 * gradient from planner_sensitivity, earlier ones by differences of
 * re-solves from snapshots. Then, for a stiffness objective, NLopt with
 * constraints (every term within tolerance with a margin, CMI bounds) on
 * the last step's tensions. out->tau is the best point found. */
void planner_refine(planner_search* s, const planner_structure* st, const double* tau,
                    planner_refined* out);

#endif /* TDCR_SEARCH_INTERNAL_H */
