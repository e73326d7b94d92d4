/* tdcr_paths.h: public API of the planner's tension paths (part of the
 * planner library, lockplan::planner): scenes of obstacles and a tip
 * workspace, the replay of a path and its check, and the OMPL search for a
 * valid path into a step. Kept apart from tdcr_planner.h (goals and the
 * lock-sequence search), which needs none of it.
 */
#ifndef TDCR_PATHS_H
#define TDCR_PATHS_H

#include <stddef.h>

#include "tdcr_model.h"
#include "tdcr_yaml.h"

#ifdef __cplusplus
extern "C" {
#endif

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
 * Scenes: `obstacles:`, `clearance:` and `workspace:` at the top level of a
 * goal or sequence file, base frame, m:
 *   obstacles:
 *     - sphere: {center: [x, y, z], radius: r}
 *     - box: {center: [x, y, z], size: [sx, sy, sz]}       # axis-aligned
 *     - cylinder: {center: [x, y, z], radius: r, length: h, axis: [0, 0, 1]}
 *   clearance: 0.001                                       # margin, m (default 0)
 *   workspace: {min: [x, y, z], max: [x, y, z]}            # tip box
 * With a clearance margin, a state is valid only when every point of the
 * body is at least that far from every obstacle; a collision's penetration
 * is then measured into the margin (margin - clearance).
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
  double clearance; /* margin, m (>= 0, default 0): the body must stay this far from obstacles */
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

/* The same, and *disk gets the disk nearest the closest point of the body
 * (0..n; -1 without obstacles). Nullable: obstacle, disk. */
double tdcr_scene_clearance_at(const tdcr_robot* r, const tdcr_data* d, const tdcr_scene* s,
                               int* obstacle, int* disk);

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
  double value; /* collision: penetration at the first colliding state, m (into the
                   clearance margin: margin - clearance); holding: |M_int|, N*m;
                   workspace: distance outside, m; jump: tip displacement, m; no
                   equilibrium: residual, N*m */
  int disk;     /* collision: the disk nearest the contact (0..n), else -1 */
  /* collision: the deepest penetration along the rest of the failing segment (the
   * replay goes on past the first colliding state, collisions ignored, until the
   * segment ends or another check fails), where it is and against what */
  double deepest;       /* m, >= value */
  int deepest_segment;  /* its segment (0-based; the first one when the start collides) */
  double deepest_at;    /* fraction of that segment, 0..1 */
  int deepest_index;    /* obstacle */
  int deepest_disk;     /* nearest disk */
  long n_probe;         /* model solves of that search (not counted in n_solve) */
  double max_moment;    /* largest |M_int| of a locked portion met, N*m */
  double min_clearance; /* smallest clearance met, m (HUGE_VAL without obstacles) */
  long n_solve;         /* model solves made */
} tdcr_path_check;

/* One line, e.g. "collision with obstacle 1 (sphere, line 12) on segment 1 at
 * 45%: penetration 0.0032 m at disk 9; deepest 0.0081 m at 63% (disk 12,
 * obstacle 1)", into buf (always NUL-terminated). Returns buf.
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

#endif /* TDCR_PATHS_H */
