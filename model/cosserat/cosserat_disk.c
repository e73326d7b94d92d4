/* cosserat_disk.c: the load of one tendon on one disk, as in the PCC model
 * (statics.c there): the tendon runs straight from hole to hole; at its end
 * disk it pulls with -T_in u_in; at a disk it passes through, the disk feels
 * the in-plane part of the net tendon force plus, with capstan friction
 * across the disk, the tension drop along the hole's axis n:
 *   f = T_out u_out - T_in u_in - s n,
 *   s = T_in (1 - u_in . n) - T_out (1 - u_out . n),
 *   T_out = T_in exp(-mu beta),  beta the wrap angle (smoothed by 1e-8 rad
 * at a straight tendon, as the PCC model). mu carries the friction
 * direction's sign. Derivatives are analytic.
 */
#include <math.h>
#include <string.h>

#include "cosserat_internal.h"

#define WRAP_ETA 1e-8

static double unit_d(double u[3], double P[9], const double a[3]) {
  double L = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (int i = 0; i < 3; i++) u[i] = a[i] / L;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) P[3 * i + j] = ((i == j) - u[i] * u[j]) / L;
  return L;
}

/* out (3 x 3, stride 10, at column c0) = A (3 x 3) P (3 x 3) */
static void put_chain(double* out, int c0, const double A[9], const double P[9]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0.0;
      for (int l = 0; l < 3; l++) s += A[3 * i + l] * P[3 * l + j];
      out[10 * i + c0 + j] = s;
    }
}

void cos_tendon_force(const double a[3], const double b[3], const double nrm[3], double T_in,
                      double mu, int pass, double f[3], double* T_out, double* dF, double* dT) {
  double ui[3], Pa[9];
  unit_d(ui, Pa, a);
  if (!pass) {
    for (int i = 0; i < 3; i++) f[i] = -T_in * ui[i];
    *T_out = 0.0;
    if (dF) {
      memset(dF, 0, 30 * sizeof(double));
      memset(dT, 0, 10 * sizeof(double));
      for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) dF[10 * i + j] = -T_in * Pa[3 * i + j];
        dF[10 * i + 9] = -ui[i];
      }
    }
    return;
  }
  double uo[3], Pb[9];
  unit_d(uo, Pb, b);
  const double eh = 0.5 * WRAP_ETA;
  double dv[3] = {ui[0] - uo[0], ui[1] - uo[1], ui[2] - uo[2]};
  double q = sqrt(0.25 * (dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]) + eh * eh);
  double sg = q - eh;
  double beta = 2.0 * asin(sg > 1.0 ? 1.0 : sg);
  double E = exp(-mu * beta), To = T_in * E;
  double di[3], dd[3], ni2 = 0.0, no2 = 0.0;
  for (int i = 0; i < 3; i++) {
    di[i] = ui[i] - nrm[i];
    dd[i] = uo[i] - nrm[i];
    ni2 += di[i] * di[i];
    no2 += dd[i] * dd[i];
  }
  double s = 0.5 * (T_in * ni2 - To * no2);
  for (int i = 0; i < 3; i++) f[i] = To * uo[i] - T_in * ui[i] - s * nrm[i];
  *T_out = To;
  if (!dF) return;
  double ac = 1.0 / (2.0 * q * sqrt(fmax(1.0 - sg * sg, 1e-300)));
  double dTi[3], dTo[3], dsi[3], dso[3], dsn[3]; /* d/du_in, d/du_out, d/dn */
  for (int i = 0; i < 3; i++) {
    dTi[i] = -mu * To * ac * dv[i];
    dTo[i] = mu * To * ac * dv[i];
    dsi[i] = T_in * di[i] - 0.5 * no2 * dTi[i];
    dso[i] = -To * dd[i] - 0.5 * no2 * dTo[i];
    dsn[i] = -T_in * di[i] + To * dd[i];
  }
  double Fi[9], Fo[9];
  memset(dF, 0, 30 * sizeof(double));
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      Fi[3 * i + j] = -T_in * (i == j) + uo[i] * dTi[j] - nrm[i] * dsi[j];
      Fo[3 * i + j] = To * (i == j) + uo[i] * dTo[j] - nrm[i] * dso[j];
      dF[10 * i + 6 + j] = -s * (i == j) - nrm[i] * dsn[j];
    }
  put_chain(dF, 0, Fi, Pa);
  put_chain(dF, 3, Fo, Pb);
  double dsT = 0.5 * (ni2 - E * no2);
  for (int i = 0; i < 3; i++) dF[10 * i + 9] = uo[i] * E - ui[i] - nrm[i] * dsT;
  memset(dT, 0, 10 * sizeof(double));
  for (int j = 0; j < 3; j++)
    for (int l = 0; l < 3; l++) {
      dT[j] += dTi[l] * Pa[3 * l + j];
      dT[3 + j] += dTo[l] * Pb[3 * l + j];
    }
  dT[9] = E;
}
