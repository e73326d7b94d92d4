/* replay.c: solve a sequence (with its tension paths) into a drawing.
 *
 * Every step is solved with tdcr_solve_step from the previous equilibrium,
 * as `lockplan solve` does. A step with a path first passes through its
 * waypoints in order at the step's lock set, loads and gravity; between two
 * waypoints each tension moves monotonically, so sub-steps of at most
 * res_tension keep every tendon's friction direction what the direct jump
 * gives (the friction law depends only on whether a tension rose or fell)
 * and end at the same equilibrium, while the tip's trail becomes a smooth
 * curve instead of a few chords. The equilibrium at every waypoint is kept
 * too (TDCR_SHAPE_WAYPOINT): the HTML view steps through them, and
 * `lockplan solve`, which jumps from waypoint to waypoint, reports the same
 * tips.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw_internal.h"

/* sub-steps of segment i of path p: the largest tension change over res */
static int n_sub(const tdcr_robot* r, const tdcr_path* p, int i, double res) {
  const double* a = p->tension + (size_t)i * TDCR_MAX_TENDONS;
  const double* b = a + TDCR_MAX_TENDONS;
  double m = 0.0;
  for (int k = 0; k < r->n_tendon; k++) m = fmax(m, fabs(b[k] - a[k]));
  int n = (int)ceil(m / res);
  return n < 1 ? 1 : (n > 1000 ? 1000 : n);
}

/* the path into step s: trail and faded shapes. TDCR_OK or a solve's status */
static tdcr_status replay_path(tdcr_drawing* dr, const tdcr_robot* r, tdcr_data* d,
                               const tdcr_step* s, int step, const tdcr_path* p, double res,
                               int n_faded) {
  int total = 0;
  for (int i = 0; i + 1 < p->n_point; i++) total += n_sub(r, p, i, res);
  double* trail = malloc(3 * (size_t)(total + 2) * sizeof *trail);
  if (!trail) return TDCR_ENOMEM;
  tdcr_step w = *s;
  int n = 0, done = 0, next_faded = 1;
  tdcr_status st = TDCR_OK;
  /* the first waypoint is the previous step's tensions at the new lock set */
  memcpy(w.tension, p->tension, sizeof w.tension);
  if ((st = tdcr_solve_step(r, d, &w)) != TDCR_OK) goto out;
  if ((st = draw_add_shape(dr, d, step, TDCR_SHAPE_WAYPOINT, 1)) != TDCR_OK) goto out;
  memcpy(trail, d->pos + 3 * r->n_disk, 3 * sizeof *trail);
  n = 1;
  for (int i = 0; i + 1 < p->n_point; i++) {
    const double* a = p->tension + (size_t)i * TDCR_MAX_TENDONS;
    const double* b = a + TDCR_MAX_TENDONS;
    int m = n_sub(r, p, i, res);
    for (int k = 1; k <= m; k++) {
      double t = (double)k / m;
      for (int c = 0; c < r->n_tendon; c++) w.tension[c] = a[c] + t * (b[c] - a[c]);
      if ((st = tdcr_solve_step(r, d, &w)) != TDCR_OK) goto out;
      memcpy(trail + 3 * n++, d->pos + 3 * r->n_disk, 3 * sizeof *trail);
      done++;
      /* faded shapes evenly along the path, not at its ends */
      if (next_faded <= n_faded && done * (n_faded + 1) >= next_faded * total && done < total) {
        if ((st = tdcr_drawing_add_shape(dr, d, step, TDCR_SHAPE_PATH)) != TDCR_OK) goto out;
        next_faded++;
      }
    }
    if ((st = draw_add_shape(dr, d, step, TDCR_SHAPE_WAYPOINT, i + 2)) != TDCR_OK) goto out;
  }
  st = tdcr_drawing_add_trail(dr, step, trail, n);
out:
  if (st != TDCR_OK && st != TDCR_ENOMEM && st != TDCR_EINVAL) {
    char msg[sizeof d->errmsg];
    snprintf(msg, sizeof msg, "tension path: %.460s", d->errmsg);
    memcpy(d->errmsg, msg, sizeof msg);
  }
  free(trail);
  return st;
}

tdcr_status tdcr_draw_replay(tdcr_drawing* dr, const tdcr_robot* r, tdcr_data* d,
                             const tdcr_step* steps, const tdcr_path* paths, int n_step,
                             double res_tension, int n_faded, int* failed) {
  if (failed) *failed = -1;
  if (!(res_tension > 0.0) || dr->r != r) return TDCR_EINVAL;
  for (int k = 0; k < n_step; k++) {
    tdcr_status st = TDCR_OK;
    if (paths && paths[k].n_point >= 2)
      st = replay_path(dr, r, d, &steps[k], k + 1, &paths[k], res_tension, n_faded);
    if (st == TDCR_OK) st = tdcr_solve_step(r, d, &steps[k]);
    if (st == TDCR_OK) st = tdcr_drawing_add_shape(dr, d, k + 1, TDCR_SHAPE_STEP);
    if (st != TDCR_OK) {
      if (failed) *failed = k;
      if (st != TDCR_ENOMEM) {
        char msg[sizeof d->errmsg];
        snprintf(msg, sizeof msg, "step %d: %.480s", k + 1, d->errmsg);
        memcpy(d->errmsg, msg, sizeof msg);
      }
      return st;
    }
  }
  return TDCR_OK;
}
