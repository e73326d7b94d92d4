/* data_sync.c: the parts of a tdcr_data's work that follow its state: the
 * map from subsegments to locked portions (after the engaged locks
 * changed) and the signed friction directions the residual reads. Every
 * pipeline file (data.c, solve.c, statics.c, linearize.c) calls these after
 * changing the state; they call nothing of the model back. */
#include "model_internal.h"

void model_update_portion_map(const tdcr_robot* r, tdcr_data* d) {
  model_work* wk = d->work;
  for (int j = 0; j <= r->n_disk; j++) wk->portion_of[j] = -1;
  for (int p = 0; p < d->n_portion; p++)
    for (int j = d->portion[p].p + 1; j <= d->portion[p].q; j++) wk->portion_of[j] = p;
}

void model_sync_friction(const tdcr_robot* r, tdcr_data* d) {
  model_work* wk = d->work;
  for (int k = 0; k < r->n_tendon; k++) wk->fric_signed[k] = d->fric_dir[k];
}
