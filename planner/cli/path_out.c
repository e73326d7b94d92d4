/* path_out.c: tension paths in lockplan's output: the replay of a step's
 * path before the step itself (`lockplan solve`), with its report list, and
 * the `path:` list of a sequence file (`lockplan path`).
 *
 * A path's waypoints are solved in order at the step's lock set, loads and
 * gravity, each from the previous equilibrium, so friction follows each
 * tension's own rise or fall; the step's solve that follows starts at the
 * last waypoint, which has the step's own tensions. Only the model is used
 * here, so `lockplan solve` replays paths in every build.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli_internal.h"

/* one waypoint of the report: tensions (N, pretension included, as the
 * step's own `tensions`), converged, tip (m) when converged */
static json_t* waypoint(const tdcr_robot* r, const tdcr_data* d, const double* applied, int ok) {
  double t[TDCR_MAX_TENDONS];
  for (int k = 0; k < r->n_tendon; k++) t[k] = ok ? d->tension[k] : applied[k] + r->pretension;
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = json_object_set_new(o, "tensions", cli_vec(t, r->n_tendon)) != 0;
  bad |= json_object_set_new(o, "converged", json_boolean(ok)) != 0;
  if (ok) bad |= json_object_set_new(o, "tip", cli_vec(d->pos + 3 * r->n_disk, 3)) != 0;
  if (bad) {
    json_decref(o);
    return NULL;
  }
  return o;
}

tdcr_status cli_path_replay(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s,
                            const tdcr_path* p, json_t** out) {
  tdcr_step w = *s;
  json_t* list = json_array();
  *out = list;
  if (!list) return TDCR_ENOMEM;
  for (int i = 0; i < p->n_point; i++) {
    const double* t = p->tension + (size_t)i * TDCR_MAX_TENDONS;
    memcpy(w.tension, t, sizeof w.tension);
    tdcr_status st = tdcr_solve_step(r, d, &w);
    if (json_array_append_new(list, waypoint(r, d, t, st == TDCR_OK)) != 0) return TDCR_ENOMEM;
    if (st != TDCR_OK) {
      char msg[sizeof d->errmsg];
      snprintf(msg, sizeof msg, "path waypoint %d of %d: %.400s", i + 1, p->n_point, d->errmsg);
      memcpy(d->errmsg, msg, sizeof msg);
      return st;
    }
  }
  return TDCR_OK;
}

json_t* cli_path_list(const tdcr_path* p, int n_tendon) {
  json_t* list = json_array();
  for (int i = 0; list && i < p->n_point; i++) {
    json_t* o = json_object();
    int bad = !o;
    if (o) {
      bad |= json_object_set_new(o, "tension",
                                 cli_vec(p->tension + (size_t)i * TDCR_MAX_TENDONS, n_tendon)) != 0;
      if (p->tip && isfinite(p->tip[3 * i]))
        bad |= json_object_set_new(o, "tip", cli_vec(p->tip + 3 * i, 3)) != 0;
    }
    if (bad || json_array_append_new(list, o) != 0) {
      if (bad) json_decref(o);
      json_decref(list);
      return NULL;
    }
  }
  return list;
}
