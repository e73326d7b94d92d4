/* cosserat_data.c: options, the data's lifecycle and its working memory
 * (all allocated here, sized from the robot: a solve never allocates), and
 * the export of a result into a PCC data. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cosserat_internal.h"
#include "tdcr_math.h"

void tdcr_cosserat_opts_default(tdcr_cosserat_opts* o) {
  o->tendons = TDCR_COSSERAT_DISCRETE;
  o->shear_extension = 0;
  o->passive_backbones = 1;
  o->steps_per_subsegment = 2;
  o->tol_residual = 1e-10;
  o->max_iter = 50;
  o->max_halvings = 12;
}

tdcr_status cos_fail(tdcr_cosserat_data* d, tdcr_status s, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(d->errmsg, sizeof d->errmsg, fmt, ap);
  va_end(ap);
  return s;
}

void cos_update_portion_map(const tdcr_robot* r, tdcr_cosserat_data* d) {
  cos_work* wk = d->work;
  for (int j = 0; j <= r->n_disk; j++) wk->portion_of[j] = -1;
  for (int p = 0; p < d->n_portion; p++)
    for (int j = d->portion[p].p + 1; j <= d->portion[p].q; j++) wk->portion_of[j] = p;
}

void cos_portion_scale(const tdcr_robot* r, const tdcr_portion* po, double* sb, double* st) {
  double lp = (po->q - po->p) * r->seg_length;
  *sb = (r->EI_c + r->n_backbone * r->EI_b) / lp;
  *st = r->GJ / lp;
}

int tdcr_cosserat_n_unknown(const tdcr_robot* r, const tdcr_cosserat_data* d) {
  (void)r;
  return 6 + 3 * d->n_portion;
}

void tdcr_cosserat_data_reset(const tdcr_robot* r, tdcr_cosserat_data* d) {
  cos_work* wk = d->work;
  int n = r->n_disk;
  memset(d->z, 0, COS_MAX_Z * sizeof(double));
  d->n_engaged = 0;
  d->n_portion = 0;
  memset(d->tension, 0, sizeof d->tension);
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) {
    d->fric_dir[k] = 1;
    wk->fric_signed[k] = 1.0;
  }
  memset(d->gravity, 0, sizeof d->gravity);
  d->n_load = 0;
  d->has_equilibrium = 1;
  d->converged = 1;
  d->iterations = d->n_eval = 0;
  d->residual = 0.0;
  d->constraint_residual = 0.0;
  memset(d->pos, 0, 3 * (size_t)(n + 1) * sizeof(double));
  memset(d->rot, 0, 9 * (size_t)(n + 1) * sizeof(double));
  for (int j = 0; j <= n; j++) {
    d->pos[3 * j + 2] = j * r->seg_length;
    d->rot[9 * j] = d->rot[9 * j + 4] = d->rot[9 * j + 8] = 1.0;
  }
  memset(wk->cseg, 0, 3 * (size_t)(n + 1) * sizeof(double));
  wk->y_valid = 0;
  d->errmsg[0] = '\0';
  cos_update_portion_map(r, d);
}

tdcr_cosserat_data* tdcr_cosserat_data_create(const tdcr_robot* r, const tdcr_cosserat_opts* o) {
  tdcr_cosserat_data* d = calloc(1, sizeof *d);
  cos_work* wk = calloc(1, sizeof *wk);
  if (!d || !wk) goto fail;
  d->robot = r;
  d->work = wk;
  if (o)
    d->opts = *o;
  else
    tdcr_cosserat_opts_default(&d->opts);
  if (d->opts.steps_per_subsegment < 1 || d->opts.max_iter < 1) goto fail;
  int n = r->n_disk, nt = r->n_tendon, nz = COS_MAX_Z;
  size_t np = TDCR_MAX_LOCKS;
  wk->n = n;
  wk->nz_max = nz;
  d->z = calloc(nz, sizeof(double));
  d->portion = calloc(np, sizeof(tdcr_portion));
  wk->s_portion = calloc(np, sizeof(tdcr_portion));
  d->pos = calloc(3 * (size_t)(n + 1), sizeof(double));
  d->rot = calloc(9 * (size_t)(n + 1), sizeof(double));
  wk->zt = calloc(nz, sizeof(double));
  wk->zsave = calloc(nz, sizeof(double));
  wk->f = calloc(nz, sizeof(double));
  wk->ft = calloc(nz, sizeof(double));
  wk->dz = calloc(nz, sizeof(double));
  wk->J = calloc((size_t)nz * nz, sizeof(double));
  wk->piv = calloc(nz, sizeof(int));
  wk->map = calloc(n + 2, sizeof(cos_map));
  wk->ready = calloc(n + 2, sizeof(int));
  wk->y = calloc(6 * (size_t)(n + 2), sizeof(double));
  wk->T = calloc((size_t)(n + 2) * nt, sizeof(double));
  wk->dP = calloc(3 * (size_t)nz * (n + 1), sizeof(double));
  wk->dR = calloc(9 * (size_t)nz * (n + 1), sizeof(double));
  wk->dT = calloc((size_t)nz * (n + 2) * nt, sizeof(double));
  wk->dy = calloc(6 * (size_t)nz, sizeof(double));
  wk->dy2 = calloc(6 * (size_t)nz, sizeof(double));
  wk->dmo = calloc(COS_NOUT * (size_t)nz, sizeof(double));
  wk->dc = calloc(3 * (size_t)nz * np, sizeof(double));
  wk->c = calloc(3 * np, sizeof(double));
  wk->cseg = calloc(3 * (size_t)(n + 1), sizeof(double));
  wk->portion_of = calloc(n + 2, sizeof(int));
  if (!d->z || !d->portion || !wk->s_portion || !d->pos || !d->rot || !wk->zt || !wk->zsave ||
      !wk->f || !wk->ft || !wk->dz || !wk->J || !wk->piv || !wk->map || !wk->ready || !wk->y ||
      !wk->T || !wk->dP || !wk->dR || !wk->dT || !wk->dy || !wk->dy2 || !wk->dmo || !wk->dc ||
      !wk->c || !wk->cseg || !wk->portion_of)
    goto fail;
  tdcr_cosserat_data_reset(r, d);
  return d;
fail:
  tdcr_cosserat_data_destroy(d);
  if (!d) free(wk);
  return NULL;
}

void tdcr_cosserat_data_destroy(tdcr_cosserat_data* d) {
  if (!d) return;
  cos_work* wk = d->work;
  if (wk) {
    free(wk->zt);
    free(wk->zsave);
    free(wk->f);
    free(wk->ft);
    free(wk->dz);
    free(wk->J);
    free(wk->piv);
    free(wk->map);
    free(wk->ready);
    free(wk->y);
    free(wk->T);
    free(wk->dP);
    free(wk->dR);
    free(wk->dT);
    free(wk->dy);
    free(wk->dy2);
    free(wk->dmo);
    free(wk->dc);
    free(wk->c);
    free(wk->cseg);
    free(wk->portion_of);
    free(wk->s_portion);
    free(wk);
  }
  free(d->z);
  free(d->portion);
  free(d->pos);
  free(d->rot);
  free(d);
}

void tdcr_cosserat_export(const tdcr_cosserat_data* c, tdcr_data* d) {
  const tdcr_robot* r = c->robot;
  size_t n1 = (size_t)r->n_disk + 1;
  memcpy(d->pos, c->pos, 3 * n1 * sizeof(double));
  memcpy(d->rot, c->rot, 9 * n1 * sizeof(double));
  memcpy(d->tension, c->tension, sizeof d->tension);
  d->converged = c->converged;
  d->residual = c->residual;
  d->iterations = c->iterations;
  d->n_eval = c->n_eval;
  d->constraint_residual = c->constraint_residual;
}
