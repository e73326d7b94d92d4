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
 * NLopt keeps its random seed in process-global state: tdcr_plan_run calls
 * nlopt_srand(goal seed) once, so do not run two plans at the same time in
 * one process if you need them to be reproducible.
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
  TDCR_OBJECTIVE_MAX_CMI   /* most compliant plan within tolerance */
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
  char* robot_path; /* robot file resolved relative to the goal file */
  int robot_line;   /* 1-based line:column of the robot: value (messages), 0 if none */
  int robot_col;
  char* name;        /* name: (or NULL) */
  char* description; /* description: (or NULL) */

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
} tdcr_goal;

/* Read a goal file (format: configs/goals/README.md). The robot path is
 * resolved relative to the file. If r is non-NULL, the goal is also checked
 * against it (disks in range, mechanisms on the robot, tendon counts), so
 * that those errors carry FILE:LINE:COL; tension_max then gets its default
 * from r when absent. Without r, call tdcr_goal_check before planning.
 * Caller owns the result (tdcr_goal_destroy). Returns NULL with a message
 * "FILE:LINE:COL: PATH: message" in err. Nullable: r, err. */
tdcr_goal* tdcr_goal_load(const char* path, const tdcr_robot* r, char* err, size_t err_sz);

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

/* "none", "min_cmi", "max_cmi" and "cmi6", "cmi3" (static strings). */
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
  int pair;           /* index of its reversed-order partner in tdcr_plan.alt, or -1 */
  tdcr_status status; /* TDCR_OK, or why the replay failed (then no shape or CMI) */
  int converged;      /* every step converged */
  int shape_ok;       /* every term within tolerance */
  int cmi_ok;         /* the measure within [cmi_min, cmi_max] */
  int reached;        /* shape_ok && cmi_ok */
  double worst;       /* largest term error / tolerance (HUGE_VAL when not converged) */
  double disk_error;  /* worst disk distance, m (0 without disk terms) */
  int n_term;
  tdcr_term_error term[TDCR_GOAL_MAX_TERMS];
  tdcr_cmi cmi;        /* at the final equilibrium (NaN when not converged) */
  double measure;      /* the goal's measure, SI */
  double tip[3];       /* tip position, m */
  double free_len;     /* backbone length outside locked portions at the end, m */
  char optimizer[160]; /* how the search's NLopt runs for it ended ("reach: XTOL_REACHED;
                          cmi: FTOL_REACHED"), so a failed optimisation shows */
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

/* A structure as text, e.g. "{0} -> {0,8} -> {0,8,16}", into buf (always
 * NUL-terminated). Returns buf. */
char* tdcr_plan_structure_str(const tdcr_plan_alt* a, char* buf, size_t sz);

/* ------------------------------------------------------------ Tension paths
 *
 * Continuous tension paths between the steps of a sequence
 * (planner/scene.c, path_check.c, transition.c; OMPL through
 * ompl_bridge.cpp). Between two steps, and from the straight start to the
 * first step, the lock set is the later step's and the applied tensions move
 * continuously; the robot passes quasi-statically through every equilibrium
 * on the way. A path (tdcr_path, model/tdcr_model.h) lists waypoint
 * tensions, straight lines between them. It is valid when, replayed from the
 * previous equilibrium in its order (friction makes each equilibrium depend
 * on whether a tension rose or fell), at every checked state: the model
 * converges; the robot body (the polyline of disk centres, inflated by the
 * disk radius plus each subsegment's arc sagitta) clears every obstacle of
 * the scene; every locked portion's internal moment |M_int| (Euclidean norm
 * of its three components) is within the robot's locks.holding_moment
 * (unlimited when absent); the tip is inside the scene's workspace box, when
 * it has one; and between checked states the tension changes by at most
 * res_tension and the tip moves by at most res_tip (a tip that still jumps
 * further at the finest step is a jump: no quasi-static passage).
 *
 * Scenes: `obstacles:` and `workspace:` at the top level of a goal or
 * sequence file, base frame, m:
 *   obstacles:
 *     - sphere: {center: [x, y, z], radius: r}
 *     - box: {center: [x, y, z], size: [sx, sy, sz]}       # axis-aligned
 *     - cylinder: {center: [x, y, z], radius: r, length: h, axis: [0, 0, 1]}
 *   workspace: {min: [x, y, z], max: [x, y, z]}            # tip box
 */
typedef enum tdcr_obstacle_kind {
  TDCR_OBSTACLE_SPHERE = 0,
  TDCR_OBSTACLE_BOX,
  TDCR_OBSTACLE_CYLINDER
} tdcr_obstacle_kind;

typedef struct tdcr_obstacle {
  tdcr_obstacle_kind kind;
  double center[3]; /* m, base frame */
  double radius;    /* sphere, cylinder: m */
  double size[3];   /* box: edge lengths along the base frame's x, y, z, m */
  double axis[3];   /* cylinder: unit axis (default z) */
  double length;    /* cylinder: length along the axis, m */
  int line;         /* 1-based line in its file (messages), 0 if none */
} tdcr_obstacle;

typedef struct tdcr_scene {
  int n_obstacle;
  tdcr_obstacle* obstacle; /* (n_obstacle) */
  int has_workspace;       /* 1: the tip must stay inside [workspace_min, workspace_max] */
  double workspace_min[3]; /* m, base frame */
  double workspace_max[3];
} tdcr_scene;

/* The scene of a goal or sequence file: its top-level obstacles: and
 * workspace: (other keys are left to the file's own loader; a file with
 * neither gives an empty scene). Caller owns the result
 * (tdcr_scene_destroy). Returns NULL with "FILE:LINE:COL: PATH: message" in
 * err. Nullable: err. */
tdcr_scene* tdcr_scene_load(const char* path, char* err, size_t err_sz);

/* Same, from the root mapping of a document already parsed (a goal loader
 * reads its scene this way). On TDCR_OK *out is a new scene owned by the
 * caller. Returns TDCR_OK, TDCR_EPARSE, TDCR_EINVAL or TDCR_ENOMEM. */
tdcr_status tdcr_scene_parse(const tdcr_ynode* root, tdcr_scene** out, char* err, size_t err_sz);

/* A scene with no obstacles and no workspace (caller owns). NULL on no memory. */
tdcr_scene* tdcr_scene_create(void);

/* Nullable: s. */
void tdcr_scene_destroy(tdcr_scene* s);

/* Smallest signed distance between the robot body at d's disk frames and
 * the scene's obstacles, m (negative: penetration depth); HUGE_VAL without
 * obstacles. *obstacle gets the nearest obstacle's index (-1 without).
 * Nullable: obstacle. */
double tdcr_scene_clearance(const tdcr_robot* r, const tdcr_data* d, const tdcr_scene* s,
                            int* obstacle);

/* Why a state or a path is invalid. */
typedef enum tdcr_verdict {
  TDCR_VALID = 0,
  TDCR_INVALID_NOCONV,    /* the model has no equilibrium there */
  TDCR_INVALID_COLLISION, /* the body hits an obstacle */
  TDCR_INVALID_HOLDING,   /* a locked portion's moment exceeds the holding capacity */
  TDCR_INVALID_WORKSPACE, /* the tip leaves the workspace box */
  TDCR_INVALID_JUMP       /* the tip jumps more than res_tip at the finest step */
} tdcr_verdict;

/* "valid", "no_equilibrium", "collision", "holding", "workspace", "jump". */
const char* tdcr_verdict_str(tdcr_verdict v);

/* How a path fared when replayed. */
typedef struct tdcr_path_check {
  tdcr_verdict verdict;
  int segment; /* failing segment k (waypoint k to k+1), -1 the start state, -2 none */
  double at;   /* fraction of that segment that was valid, 0..1 */
  double tension[TDCR_MAX_TENDONS]; /* applied tensions of the failing state, N */
  int index;                        /* collision: obstacle index; holding: portion index; else -1 */
  double value;         /* collision: penetration, m; holding: |M_int|, N*m; workspace: distance
                           outside, m; jump: tip displacement, m; no equilibrium: residual, N*m */
  double max_moment;    /* largest |M_int| of a locked portion met, N*m */
  double min_clearance; /* smallest clearance met, m (HUGE_VAL without obstacles) */
  long n_solve;         /* model solves made */
} tdcr_path_check;

/* One line, e.g. "collision with obstacle 1 (sphere, line 12) at segment 1,
 * 45%: penetration 3.2 mm", into buf (always NUL-terminated). Returns buf.
 * Nullable: sc (no obstacle details). */
char* tdcr_path_check_str(const tdcr_path_check* c, const tdcr_scene* sc, char* buf, size_t sz);

/* Logging callback (OMPL's console goes here; levels 0 debug .. 3 error). */
typedef void (*tdcr_path_log_fn)(int level, const char* msg, void* user);

typedef struct tdcr_path_opts {
  const char* planner; /* OMPL planner class name (default "RRTConnect") */
  double time_s;       /* planning budget of one transition, s, all its OMPL runs (default 5) */
  long max_checks;     /* budget of OMPL validity checks (states and motions) of one transition,
                          all its runs (default 0: none). Planning stops at whichever of time_s
                          and max_checks comes first; a check budget with an ample time_s
                          makes the outcome independent of the machine's speed */
  int simplify_rounds; /* rounds of OMPL's shortcutting and vertex reduction per path
                          (default 3; 0: none): a fixed amount of work, not a time, so that
                          a seed gives one path on any machine */
  unsigned long seed;  /* OMPL's seed, 1..2^32-1 (default 1); a re-run uses seed + attempt */
  int optimize;        /* 1: optimising planners use the whole budget (default 0: stop at the
                          first exact solution, deterministic) */
  int try_straight;    /* 1: a valid straight interpolation is the path (default 1) */
  int max_attempts;    /* OMPL runs per transition (default 3): a path whose replay fails is
                          replaced by a re-run with the next seed */
  double res_tension;  /* N: largest tension change (inf-norm) between checked states
                          (default 0.05) */
  double res_tip;      /* m: largest tip displacement between checked states (default 0.002) */
  double tension_max[TDCR_MAX_TENDONS]; /* bounds of the applied tensions, [0, tension_max], N;
                                           a value <= 0 (the default) means automatic:
                                           max(1 N, 1.5 x the largest start or goal tension) */
  int cache_size;       /* validated equilibria kept for warm starts (default 256) */
  tdcr_path_log_fn log; /* Nullable: OMPL's messages are dropped */
  void* log_user;
} tdcr_path_opts;

void tdcr_path_opts_default(tdcr_path_opts* o);

/* Replay path into step `to` from d's equilibrium (the previous step's, or
 * d's straight start before the first step): the waypoints in order at
 * to's lock set, loads and gravity, each segment checked at the resolution.
 * The tip at each waypoint is written into path->tip. On a valid path d ends
 * at to's equilibrium; on an invalid one d is back where it was. chk says
 * which. Returns TDCR_OK (see chk->verdict), TDCR_EINVAL (the path does not
 * start at d's tensions or end at to's, a tension is out of range, bad
 * options; message in d->errmsg) or TDCR_ENOMEM. Nullable: sc (no scene),
 * o (defaults). */
tdcr_status tdcr_path_replay(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc,
                             const tdcr_step* to, const tdcr_path_opts* o, tdcr_path* path,
                             tdcr_path_check* chk);

/* The same check for the straight interpolation of the tensions from d's
 * equilibrium to to's. */
tdcr_status tdcr_path_straight(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc,
                               const tdcr_step* to, const tdcr_path_opts* o, tdcr_path_check* chk);

/* The outcome of planning one transition (caller-owned;
 * tdcr_path_result_release frees the path). */
typedef struct tdcr_path_result {
  tdcr_path path;                 /* the transition's path with its tips (n_point 0: none) */
  int straight;                   /* 1: the straight interpolation is valid */
  tdcr_path_check straight_check; /* its replay */
  tdcr_path_check check;          /* the replay of the returned path */
  int planned;                    /* 1: OMPL was run */
  int exact;                      /* 1: the path is an exact OMPL solution */
  int attempts;                   /* OMPL runs */
  int n_raw;                      /* states of OMPL's last path before simplification */
  long n_check;                   /* validity checks (model solves) of the OMPL runs */
  double plan_time_s;             /* inside OMPL's planners, s */
  double time_s;                  /* the whole transition, s */
  char message[512];              /* why there is no path, or how it was found */
} tdcr_path_result;

/* Plan the transition from d's equilibrium into step `to`: the straight
 * interpolation when it is valid (and o->try_straight), else OMPL in the
 * tension box, its path simplified and then replayed from d's equilibrium;
 * a path that fails the replay is tried unsimplified, then re-planned. The
 * validity checks run on their own tdcr_data (made from r, d's options),
 * warm-started from the nearest validated equilibrium. On TDCR_OK res->path
 * is valid and d is at to's equilibrium, reached through it. On
 * TDCR_ENOPLAN (no valid path within the budget, or start or goal invalid:
 * res->message) d is unchanged; an approximate OMPL solution never counts.
 * Also TDCR_EINVAL (bad step or options), TDCR_ENOMEM. res is always
 * initialised. Nullable: sc, o. */
tdcr_status tdcr_path_plan(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc,
                           const tdcr_step* to, const tdcr_path_opts* o, tdcr_path_result* res);

/* Nullable: res. */
void tdcr_path_result_release(tdcr_path_result* res);

/* The OMPL planners tdcr_path_opts.planner may name, comma-separated
 * (static string), and whether name is one of them. */
const char* tdcr_path_planner_names(void);
int tdcr_path_planner_known(const char* name);

/* Connect every transition of steps[0..n_step-1] from the straight start
 * (d is reset first): for a planner checking a candidate sequence.
 * paths (n_step, zero-filled by the caller) gets each step's path; the
 * caller releases each with tdcr_path_release, also on failure. On
 * TDCR_ENOPLAN *failed is the step whose incoming transition has no path
 * and err says why. d ends at the last equilibrium reached.
 * Returns TDCR_OK, TDCR_ENOPLAN, TDCR_EINVAL, TDCR_ENOMEM.
 * Nullable: sc, o, failed, err. */
tdcr_status tdcr_paths_connect(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc,
                               const tdcr_step* steps, int n_step, const tdcr_path_opts* o,
                               tdcr_path* paths, int* failed, char* err, size_t err_sz);

/* ------------------------------------------------------------ end of Tension paths */

#ifdef __cplusplus
}
#endif

#endif /* TDCR_PLANNER_H */
