/* tdcr_planner.h: public API of the planner: goals (a target shape and a
 * stiffness wish, read from YAML) and the search for lock-and-tension
 * sequences that reach them with a minimum or maximum CMI.
 *
 * The static model (tdcr_model.h) is the state-transition function of a
 * discrete-continuous search. Discrete: the lock set of every step, under
 * the project's locking rules (one mechanism engaged in the first step; new
 * locks engage at the previous equilibrium; releases only when the goal
 * allows them). Continuous: the tension vector of every step, found with
 * NLopt. Every plan is a sequence (tdcr_step list) that tdcr_solve_step
 * replays from the straight start to the reported shape. The reversed-order
 * counterpart of paper VI-B (tdcr_counterpart) of every refined candidate is
 * evaluated as well. How the search works: planner/plan.c.
 *
 * Units are SI (m, N, rad) inside; the goal file's *_deg keys are converted
 * once by the reader. The library never prints: progress goes to a callback.
 * tdcr_plan_run calls nlopt_srand(goal seed) once; NLopt's random state is
 * thread-local in Debian's libnlopt and the algorithms used here draw no
 * random numbers, so plans on separate goals may run on concurrent threads
 * and stay reproducible (tdcr_study.h; tests/planner/study/test_study_threads.c).
 */
#ifndef TDCR_PLANNER_H
#define TDCR_PLANNER_H

#include <stddef.h>

#include "tdcr_model.h"
#include "tdcr_stiffness.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ sizes */

#define TDCR_GOAL_MAX_DISKS 64    /* disk position targets in one goal */
#define TDCR_GOAL_MAX_PORTIONS 16 /* portion bend targets in one goal */
#define TDCR_GOAL_MAX_TERMS (TDCR_GOAL_MAX_DISKS + 1 + TDCR_GOAL_MAX_PORTIONS)
#define TDCR_PLAN_MAX_STEPS 8 /* steps of one plan */

/* ------------------------------------------------------------ goals */

typedef enum tdcr_objective {
  TDCR_OBJECTIVE_NONE = 0, /* closest shape; CMI only reported */
  TDCR_OBJECTIVE_MIN_CMI,  /* stiffest plan within tolerance */
  TDCR_OBJECTIVE_MAX_CMI,  /* most compliant plan within tolerance */
  TDCR_OBJECTIVE_RANGE     /* both: the stiffest (alt[0]) and the most compliant plan of the
                              shape, and their ratio (tdcr_plan.range_*) */
} tdcr_objective;

typedef enum tdcr_cmi_measure {
  TDCR_MEASURE_CMI6 = 0, /* CMI of the 6x6 compliance, rad^3/N^6 */
  TDCR_MEASURE_CMI3      /* CMI of the 3x3 force->displacement block, m^3/N^3 */
} tdcr_cmi_measure;

/* A disk centre that should be at a position. */
typedef struct tdcr_target_disk {
  int disk;           /* 1..n */
  double position[3]; /* m, base frame */
} tdcr_target_disk;

/* A stretch of backbone that should bend by a given angle: the z axis of
 * disk `to`, seen in the frame of disk `from`, has polar angle `bend` and
 * azimuth `plane` (0 = towards that disk's x axis, i.e. tendon 1). */
typedef struct tdcr_target_portion {
  int from, to; /* disks, 0 <= from < to <= n */
  double bend;  /* rad, 0..pi */
  double plane; /* rad */
} tdcr_target_portion;

typedef struct tdcr_goal {
  char* path;       /* goal file, or NULL */
  char* robot_path; /* robot file resolved relative to the goal file (NULL: no robot: key) */
  int robot_line;   /* 1-based line:column of the robot: value (messages), 0 if none */
  int robot_col;
  tdcr_robot* robot; /* the file's robot, loaded by the loader when the caller gave none
                        (owned; tdcr_goal_take_robot), else NULL */
  char* name;        /* name: (or NULL) */
  char* description; /* description: (or NULL) */
  int model_form;    /* model: tdcr_model_form the found plan is reported with (default
                        TDCR_MODEL_FORM_PCC); the search always runs on the PCC model, and
                        lockplan plan re-solves the plan with the Cosserat model */

  double gravity[3]; /* m/s^2, base frame, on every step (default 0) */
  int n_load;        /* loads of the final scene (on the last step) */
  tdcr_load load[TDCR_MAX_STEP_LOADS];

  /* target: any combination of terms, at least one */
  int n_disk;
  tdcr_target_disk disk[TDCR_GOAL_MAX_DISKS];
  int has_tip_direction;
  double tip_direction[3]; /* unit vector, base frame */
  int n_portion;
  tdcr_target_portion portion[TDCR_GOAL_MAX_PORTIONS];
  double tolerance;       /* m, on the worst listed disk (default 0.002) */
  double tolerance_angle; /* rad, on directions and bends (default 2 deg) */

  /* stiffness */
  tdcr_objective objective; /* default TDCR_OBJECTIVE_NONE */
  tdcr_cmi_measure measure; /* default TDCR_MEASURE_CMI6 */
  double cmi_min, cmi_max;  /* bounds on the measure, SI (0 and HUGE_VAL: none) */

  /* limits */
  int n_mechanism;                      /* mechanisms the plan may use */
  int mechanism[TDCR_MAX_LOCKS];        /* their disks, ascending (default: all) */
  int max_steps;                        /* 1..TDCR_PLAN_MAX_STEPS (default 3) */
  double tension_max[TDCR_MAX_TENDONS]; /* applied tension per tendon, N (the robot's
                                           pretension comes on top); default 2 tau_quarter */
  int n_tension_max;                    /* values given: 0 none yet (default), -1 one for
                                           all tendons, else the list's length */
  int allow_release;                    /* 1: a step may release locks (default 0) */

  /* search */
  unsigned long seed;  /* random starts of the initial-guess fits (default 1) */
  double time_limit_s; /* wall-clock cap, s (default 10) */
  int beam_width;      /* lock-sequence structures kept per depth (default 8) */
  int refine;          /* structures refined with the full model (default 8) */
  int max_solves;      /* cap on model solves (default 20000) */

  /* obstacles: and workspace: of the tension paths between steps (NULL: none;
   * owned). With a scene, or a robot with a holding moment, every verified
   * plan gets a valid tension path into each step or is rejected
   * (tdcr_path_plan, section Tension paths). */
  struct tdcr_scene* scene;

  int full_lock;  /* limits.full_lock: 1 (default) a plan may lock the whole backbone (its
                     alternative then says so, whole_locked); 0 excludes such plans (the
                     paper's compliance study disregards them) */
  int exhaustive; /* search.exhaustive: 1 the oracle: the default search, then every
                     structure within the limits, each refined from `multistart` starts,
                     the best of both (default 0); slow */
  int multistart; /* search.multistart: starts per structure of the oracle (default 4) */

  /* 1-based line:column of what sets the size of the search (messages of a
   * caller that limits it; 1:1 when the file does not say): the value of
   * search.max_solves, and of limits.steps (else search.exhaustive or
   * search.beam_width, else the limits: or search: block) */
  int solves_line, solves_col;
  int size_line, size_col;
  const char* size_key; /* the key there ("limits.steps", ...; static), or "goal" */
} tdcr_goal;

/* Read a goal file (docs/file-formats.md) in one parse. The robot is the
 * caller's r, or, when r is NULL and the file has robot: (resolved
 * relative to the file), the file's own, loaded here and kept in g->robot
 * (a robot file that cannot be loaded is reported at the robot: key).
 * With a robot the goal is checked against it (disks in range, mechanisms
 * on the robot, tendon counts), so that those errors carry FILE:LINE:COL;
 * tension_max then gets its default from it when absent. With neither,
 * the goal is returned unchecked (g->robot NULL): call tdcr_goal_check
 * with a robot before planning. Caller owns the result
 * (tdcr_goal_destroy). Returns NULL with a message "FILE:LINE:COL: PATH:
 * message" in err. Nullable: r, err. */
tdcr_goal* tdcr_goal_load(const char* path, const tdcr_robot* r, char* err, size_t err_sz);

/* tdcr_goal_load with limits on what the file holds (NULL: the defaults,
 * docs/limits.md). */
tdcr_goal* tdcr_goal_load_limited(const char* path, const tdcr_robot* r,
                                  const tdcr_input_limits* lim, char* err, size_t err_sz);
/* A goal for a caller that brings its own robot and checks the goal
 * against it itself (a study: its designs replace the goal's robot and
 * limits): the file's robot: is read but not loaded, nothing is checked.
 * Otherwise as tdcr_goal_load. Nullable: err. */
tdcr_goal* tdcr_goal_load_unchecked(const char* path, char* err, size_t err_sz);
/* Same, from a string (name as for tdcr_goal_load_string). */
tdcr_goal* tdcr_goal_load_unchecked_string(const char* yaml, const char* name, char* err,
                                           size_t err_sz);

/* The robot the loader loaded (g->robot), now owned by the caller, or
 * NULL when the caller had given one or the file named none. */
tdcr_robot* tdcr_goal_take_robot(tdcr_goal* g);

/* Same, from a string; name is used in messages and its directory resolves
 * the robot path. Nullable: name, r, err. */
tdcr_goal* tdcr_goal_load_string(const char* yaml, const char* name, const tdcr_robot* r, char* err,
                                 size_t err_sz);

/* Check a goal against a robot (as the loader does when given r) and fill
 * the defaults that depend on it: mechanisms (all the robot's) and
 * tension_max (2 tau_quarter). Returns TDCR_OK or TDCR_EINVAL with a
 * message. Nullable: err. */
tdcr_status tdcr_goal_check(tdcr_goal* g, const tdcr_robot* r, char* err, size_t err_sz);

/* Nullable: g. */
void tdcr_goal_destroy(tdcr_goal* g);

/* "none", "min_cmi", "max_cmi", "range" and "cmi6", "cmi3" (static strings). */
const char* tdcr_objective_name(tdcr_objective o);
const char* tdcr_measure_name(tdcr_cmi_measure m);

/* ------------------------------------------------------------ shape errors */

typedef enum tdcr_term_kind {
  TDCR_TERM_DISK = 0,      /* distance of a disk centre, m */
  TDCR_TERM_TIP_DIRECTION, /* angle of the tip's z axis, rad */
  TDCR_TERM_PORTION        /* angle of disk `to`'s z axis in disk `from`'s frame, rad */
} tdcr_term_kind;

/* The error of one target term at an equilibrium. */
typedef struct tdcr_term_error {
  tdcr_term_kind kind;
  int index;        /* index in the goal's disk or portion list (0 for the tip) */
  double error;     /* m (disk) or rad (directions, bends) */
  double tolerance; /* m or rad */
  int within;       /* error <= tolerance */
  double actual[3]; /* disk: position (m); directions: unit vector; portion: bend,
                       plane (rad) and 0 */
} tdcr_term_error;

/* Errors of every target term of g at the disk frames of d (d->pos,
 * d->rot; the caller makes sure they belong to a converged equilibrium).
 * terms has room for TDCR_GOAL_MAX_TERMS. Returns the number of terms and
 * sets *worst to the largest error / tolerance (<= 1: within tolerance).
 * Nullable: worst. */
int tdcr_goal_errors(const tdcr_goal* g, const tdcr_data* d, tdcr_term_error* terms, double* worst);

/* ------------------------------------------------------------ plans */

typedef enum tdcr_plan_origin {
  TDCR_ORIGIN_SEARCH = 0,     /* found by the search */
  TDCR_ORIGIN_COUNTERPART = 1 /* reversed-order counterpart of another alternative */
} tdcr_plan_origin;

/* One evaluated lock-and-tension sequence. All numbers are from a replay of
 * the steps from the straight start with the full model (gravity, friction
 * and the goal's loads on). */
typedef struct tdcr_plan_alt {
  int n_step;
  tdcr_step step[TDCR_PLAN_MAX_STEPS]; /* replayable steps (loads of the goal on the last) */
  tdcr_path path[TDCR_PLAN_MAX_STEPS]; /* tension path into each step (n_point 0: none, the
                                          tensions apply at once); the search leaves them
                                          empty for the path planner; owned by the plan */
  tdcr_plan_origin origin;
  int pair;               /* index of its reversed-order partner in tdcr_plan.alt, or -1 */
  tdcr_status status;     /* TDCR_OK, or why the replay failed (then no shape or CMI) */
  int converged;          /* every step converged */
  int shape_ok;           /* every term within tolerance */
  int cmi_ok;             /* the measure within [cmi_min, cmi_max] */
  int reached;            /* shape_ok && cmi_ok && model_ok */
  int model_ok;           /* no step breaks the model's assumptions (tdcr_validity_check:
                             bending strain within the material's limit, no disk below the base
                             plane, no disks overlapping); a plan never proposes one that does */
  int violation_step;     /* the first step that breaks them, or -1 */
  tdcr_validity validity; /* of that step (of the last step when none does) */
  double worst;           /* largest term error / tolerance (HUGE_VAL when not converged) */
  double disk_error;      /* worst disk distance, m (0 without disk terms) */
  int n_term;
  tdcr_term_error term[TDCR_GOAL_MAX_TERMS];
  tdcr_cmi cmi;   /* at the final equilibrium (NaN when not converged) */
  double measure; /* the goal's measure, SI */
  double tip[3];  /* tip position, m */
  double displacement[TDCR_PLAN_MAX_STEPS][TDCR_MAX_TENDONS]; /* each step's tendon
                               displacements at its equilibrium, m (tdcr_data.displacement;
                               NaN from the first step that failed) */
  double free_len;          /* backbone length outside locked portions at the end, m */
  char optimizer[160];      /* how the search's NLopt runs for it ended ("reach: XTOL_REACHED;
                               cmi: FTOL_REACHED"), so a failed optimisation shows */
  tdcr_objective found_for; /* the objective its refinement optimised: none for the baseline
                               pass (the plan objective none returns), which a stiffness
                               objective's plan is then never worse than; the first of
                               found_for_set */
  unsigned found_for_set;   /* bit 1 << objective of every pass that found these same steps
                               (identical alternatives are one row of the table) */
  int whole_locked;         /* 1: the last step locks the whole backbone (portions from disk 0 to
                               the tip; free_len 0): the paper's compliance study excludes such
                               shapes (goal limits.full_lock: false) */
} tdcr_plan_alt;

/* Progress of a running plan, for a callback. */
typedef struct tdcr_plan_progress {
  const char* phase; /* "structures", "refine", "verify" (static strings) */
  int done, total;   /* items of this phase */
  long n_solve;      /* model solves so far */
  double elapsed_s;  /* wall time so far, s */
  double best_worst; /* best error / tolerance so far (HUGE_VAL: none yet) */
  int best_reached;  /* 1 once some candidate reached the goal */
} tdcr_plan_progress;

/* Return nonzero to stop the plan early (it then returns what it has). */
typedef int (*tdcr_plan_progress_fn)(void* user, const tdcr_plan_progress* p);

typedef struct tdcr_plan_opts {
  tdcr_solve_opts solve;          /* model solve options (tdcr_solve_opts_default) */
  tdcr_plan_progress_fn progress; /* nullable */
  void* user;                     /* passed to progress */
  /* nullable out: why the search's budget ended ("time_limit", "max_solves",
   * "callback"; static) or NULL, set on every return of tdcr_plan_run,
   * failures included: a plan that found nothing because its time ran out
   * failed where the machine's load put it (a study runs it again) */
  const char** stopped_by;
} tdcr_plan_opts;

void tdcr_plan_opts_default(tdcr_plan_opts* o);

typedef struct tdcr_plan {
  int reached;            /* alt[0] reached the goal */
  int n_alt;              /* alternatives, ranked: alt[0] is the plan */
  tdcr_plan_alt* alt;     /* (n_alt) */
  long n_solve;           /* model solves (tdcr_solve_step calls), search and replays */
  double time_s;          /* wall time, s */
  int n_structure;        /* lock-sequence structures scored */
  int n_refined;          /* structures refined with the full model */
  int stopped;            /* 1: the time limit, the solve cap or the callback ended the search */
  const char* stopped_by; /* "time_limit", "max_solves", "callback" or NULL (static) */
  /* objective range: the stiffest and the most compliant reached alternatives of the
   * shape (indices into alt; -1 when none reached) and measure(max) / measure(min) (NaN
   * without both; a measure below its floor counts as the floor, so the ratio is then a
   * lower bound). Other objectives fill them too, over the alternatives evaluated. */
  int range_min, range_max;
  double range_ratio;
  int range_ratio_bound; /* 1: range_min's measure is below its floor (ratio >= range_ratio) */
} tdcr_plan;

/* Plan: search lock-and-tension sequences of g on robot r (the robot g
 * names, loaded by the caller; g checked with tdcr_goal_check or loaded
 * with r). On TDCR_OK, *out is a new plan owned by the caller
 * (tdcr_plan_destroy) whose alt[0] is the best alternative; it may not
 * reach the goal (out->reached = 0): then alt[0] is the closest one.
 * Deterministic for a given goal (seed included) unless the time limit or
 * the callback stops the search (out->stopped says so).
 * Returns TDCR_OK, TDCR_ENOPLAN (no candidate converged; message in err),
 * TDCR_EINVAL (goal does not fit the robot), TDCR_ENOMEM.
 * Nullable: o (defaults), err. */
tdcr_status tdcr_plan_run(const tdcr_robot* r, const tdcr_goal* g, const tdcr_plan_opts* o,
                          tdcr_plan** out, char* err, size_t err_sz);

/* Nullable: p. */
void tdcr_plan_destroy(tdcr_plan* p);

/* Score alternative a at the converged final equilibrium of d (its disk
 * frames) with a->cmi and a->model_ok already set: converged, the term
 * errors, worst, disk_error, shape_ok, measure, cmi_ok, reached and tip, as
 * the plan's own replay does. For a caller that re-solves a plan with
 * another model (lockplan plan's model: cosserat). */
void tdcr_plan_alt_score(const tdcr_robot* r, const tdcr_goal* g, const tdcr_data* d,
                         tdcr_plan_alt* a);

/* The size of the search of g on r, known before it runs, so that a caller
 * can refuse one that is too big. The search scores lock-sequence
 * structures with the surrogate before any model solve, and keeps every
 * one: their number grows with the mechanisms m and limits.steps K (of the order of
 * C(m, 3) (m^2 / 2)^(K - 2) for the oracle), while search.max_solves and
 * time_limit_s bound only what follows. */
typedef struct tdcr_plan_size {
  double structures; /* structures the search may score: exact for search.exhaustive
                        (every distinct sequence of lock sets of 1..K steps), an upper
                        bound for the beam (beam_width parents per depth) */
  double bytes;      /* estimated peak memory of them: each kept, copied to be ranked
                        and, for the oracle, refined into an alternative and its
                        counterpart */
} tdcr_plan_size;

/* g checked (tdcr_goal_check, or loaded with r). */
void tdcr_plan_estimate(const tdcr_robot* r, const tdcr_goal* g, tdcr_plan_size* out);

/* A structure as text, e.g. "{0} -> {0,8} -> {0,8,16}", into buf (always
 * NUL-terminated). Returns buf. */
char* tdcr_plan_structure_str(const tdcr_plan_alt* a, char* buf, size_t sz);

/* Tension paths between the steps (scenes, replay, OMPL) are in
 * tdcr_paths.h. */

#ifdef __cplusplus
}
#endif

#endif /* TDCR_PLANNER_H */
