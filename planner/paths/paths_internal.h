/* paths_internal.h: declarations shared by the tension-path files of
 * planner/. Never included from another module or from the CLI.
 *
 * File order (each uses only the ones above it):
 *   scene.c           scenes and clearances
 *   ompl_bridge.cpp   the only C++: OMPL behind a C interface (ompl_bridge.h)
 *   path_check.c      replaying and checking a path
 *   transition.c      planning a path into a step (straight try, OMPL, replay)
 */
#ifndef TDCR_PATHS_INTERNAL_H
#define TDCR_PATHS_INTERNAL_H

#include "tdcr_math.h"
#include "tdcr_paths.h"
#include "tdcr_yaml.h"

/* "sphere", "box", "cylinder" (static). */
const char* paths_obstacle_kind_str(tdcr_obstacle_kind k);

/* What every state of one transition shares. Made by paths_ctx_init,
 * freed by paths_ctx_release. */
typedef struct paths_ctx {
  const tdcr_robot* r;
  const tdcr_scene* sc;           /* nullable */
  tdcr_path_opts o;               /* options, automatic bounds resolved */
  const tdcr_step* to;            /* the target step */
  tdcr_step step;                 /* a copy of it; tension overwritten per state */
  double goal[TDCR_MAX_TENDONS];  /* the target step's tensions, N */
  double start[TDCR_MAX_TENDONS]; /* applied tensions of the previous equilibrium, N */
  double hi[TDCR_MAX_TENDONS];    /* upper bounds of the applied tensions, N (lower: 0) */
  int n_t;                        /* tendons */
  tdcr_state* tmp;                /* the state before a trial sub-step */
  /* the search for the deepest penetration after a collision: collisions
   * are recorded, not failed; s_from + s_span * (march fraction) is the
   * fraction of segment `seg` being judged */
  int probing;
  int seg;
  double s_from, s_span, s_now;
} paths_ctx;

/* Check options and the step, resolve the automatic bounds from d's
 * equilibrium and the step's tensions. Returns TDCR_OK, TDCR_EINVAL (message
 * in msg) or TDCR_ENOMEM. Nullable: sc, o (defaults). */
tdcr_status paths_ctx_init(paths_ctx* c, const tdcr_robot* r, const tdcr_data* d,
                           const tdcr_scene* sc, const tdcr_step* to, const tdcr_path_opts* o,
                           char* msg, size_t msg_sz);
void paths_ctx_release(paths_ctx* c);

/* Solve d at applied tensions t with the step's locks, loads and gravity
 * (one tdcr_solve_step: friction follows each tension's change from d's
 * state) and judge the result. chk accumulates n_solve, max_moment and
 * min_clearance, and gets the failure. On an invalid state d is back where
 * it was. */
tdcr_verdict paths_solve_at(paths_ctx* c, tdcr_data* d, const double* t, tdcr_path_check* chk);

/* Move d quasi-statically from its equilibrium at applied tensions a to b:
 * sub-steps of at most res_tension, shortened (down to 1/32) while the tip
 * moves more than res_tip; every state judged. On TDCR_VALID d is at
 * b; otherwise d is at the last valid state and *at is the fraction of the
 * motion reached. */
tdcr_verdict paths_march(paths_ctx* c, tdcr_data* d, const double* a, const double* b,
                         tdcr_path_check* chk, double* at);

/* An empty check (valid, no failure, min_clearance HUGE_VAL). */
void paths_check_init(tdcr_path_check* chk);

#endif /* TDCR_PATHS_INTERNAL_H */
