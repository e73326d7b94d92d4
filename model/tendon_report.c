/* tendon_report.c: each tendon's displacement at an equilibrium (the
 * output of every step, CONVENTIONS.md "Tendon inputs"), from the disk
 * frames: the path-length change L0 - L of the chain of straight pieces
 * between its holes (L0 = e l/n, the straight robot) plus its stretch
 * sum_i T c_i l_i / EA, the capstan factors c_i as statics.c computes them
 * (tendon_length.c has the same in the residual's form). */
#include <math.h>
#include <string.h>

#include "model_internal.h"
#include "series.h"

void model_tendon_path(const tdcr_robot* r, const tdcr_data* d, const double* pos,
                       const double* rot, int k, double* L, double* cl) {
  const model_work* wk = d->work;
  double mu = r->friction * wk->fric_signed[k];
  double cx = r->pitch_tendon * wk->ct[k], sx = r->pitch_tendon * wk->st[k];
  double hp[3], up[3] = {0.0, 0.0, 1.0}, cf = 1.0;
  *L = *cl = 0.0;
  for (int i = 0; i < 3; i++) hp[i] = pos[i] + cx * rot[3 * i] + sx * rot[3 * i + 1];
  for (int j = 1; j <= r->tendon_end[k]; j++) {
    const double* R = rot + 9 * j;
    double h[3], u[3];
    for (int i = 0; i < 3; i++) {
      h[i] = pos[3 * j + i] + cx * R[3 * i] + sx * R[3 * i + 1];
      u[i] = h[i] - hp[i];
    }
    double l = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (int i = 0; i < 3; i++) u[i] /= l;
    /* the capstan drop across disk j-1, as tendon_forces in statics.c */
    if (j >= 2 && mu != 0.0) cf *= series_exp(-mu * model_wrap_angle(up, u, NULL, NULL));
    *L += l;
    *cl += cf * l;
    memcpy(hp, h, sizeof hp);
    memcpy(up, u, sizeof up);
  }
}

void model_tendon_report(const tdcr_robot* r, tdcr_data* d) {
  double ea = r->tendon_stiffness;
  for (int k = 0; k < r->n_tendon; k++) {
    double L, cl;
    model_tendon_path(r, d, d->pos, d->rot, k, &L, &cl);
    d->displacement[k] =
        r->tendon_end[k] * r->seg_length - L + (ea > 0.0 ? d->tension[k] * cl / ea : 0.0);
  }
}
