/* cmi.c: compliance manipulability index (paper VI, after [22]) and the
 * principal compliances of a compliance matrix.
 *
 * CMI = product of the singular values. They come from GSL's one-sided
 * Jacobi SVD (gsl_linalg_SV_decomp_jacobi) on stack arrays: unlike
 * gsl_linalg_SV_decomp, which allocates inside its bidiagonalisation in
 * GSL 2.7, it allocates nothing, and it computes small singular values to
 * high relative accuracy, which matters because the smallest ones (the
 * nearly inextensible directions) dominate the product.
 *
 * The (mm, N, N*mm, rad) matrix is D_out C D_in^-1 with D_out = diag(1e3 I,
 * I) (m -> mm) and D_in = diag(I, 1e3 I) (N*m -> N*mm); its determinant
 * equals det C, so cmi6_mm = cmi6_si up to round-off, while the
 * translational CMI scales by (1e3)^3.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "stiffness_internal.h"

/* SVD of the m x m matrix A (row-major, m <= 6): sv descending, U and V
 * columns written as rows of u, v; signs so that each V column's largest
 * component is positive. Returns a GSL status. */
static int svd(const double* A, int m, double* sv, double* u, double* v) {
  double a[36], vv[36], s[6];
  memcpy(a, A, (size_t)(m * m) * sizeof(double));
  gsl_matrix_view av = gsl_matrix_view_array(a, (size_t)m, (size_t)m);
  gsl_matrix_view vm = gsl_matrix_view_array(vv, (size_t)m, (size_t)m);
  gsl_vector_view sw = gsl_vector_view_array(s, (size_t)m);
  int st = gsl_linalg_SV_decomp_jacobi(&av.matrix, &vm.matrix, &sw.vector);
  if (st) return st;
  int order[6];
  for (int i = 0; i < m; i++) order[i] = i;
  for (int i = 1; i < m; i++) /* descending, whatever order the SVD left */
    for (int k = i; k > 0 && s[order[k]] > s[order[k - 1]]; k--) {
      int t = order[k];
      order[k] = order[k - 1];
      order[k - 1] = t;
    }
  for (int i = 0; i < m; i++) {
    int c = order[i], big = 0;
    for (int k = 1; k < m; k++)
      if (fabs(vv[k * m + c]) > fabs(vv[big * m + c])) big = k;
    double sg = vv[big * m + c] < 0.0 ? -1.0 : 1.0;
    sv[i] = s[c];
    for (int k = 0; k < m; k++) {
      u[i * m + k] = sg * a[k * m + c];
      v[i * m + k] = sg * vv[k * m + c];
    }
  }
  return GSL_SUCCESS;
}

static double product(const double* sv, int m) {
  double p = 1.0;
  for (int i = 0; i < m; i++) p *= sv[i];
  return p;
}

/* log10 of a CMI; 0 gives -HUGE_VAL (documented in the header) */
static double log10_cmi(double x) {
  return x > 0.0 ? log10(x) : -HUGE_VAL;
}

tdcr_status tdcr_cmi_compute(const double C[36], tdcr_cmi* out) {
  for (int i = 0; i < 36; i++)
    if (!isfinite(C[i])) return TDCR_EINVAL;
  memset(out, 0, sizeof *out);
  int st = svd(C, 6, out->sv6, out->u6, out->v6);
  if (st) return stiffness_gsl_status(st);

  double Cmm[36], sv[6], u[36], v[36];
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      Cmm[6 * i + j] = C[6 * i + j] * (i < 3 ? 1e3 : 1.0) * (j < 3 ? 1.0 : 1e-3);
  st = svd(Cmm, 6, sv, u, v);
  if (st) return stiffness_gsl_status(st);
  out->cmi6_si = product(out->sv6, 6);
  out->cmi6_mm = product(sv, 6);

  double Ct[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) Ct[3 * i + j] = C[6 * i + j];
  st = svd(Ct, 3, out->sv3, out->u3, out->v3);
  if (st) return stiffness_gsl_status(st);
  out->cmi3_si = product(out->sv3, 3);
  out->cmi3_mm = out->cmi3_si * 1e9; /* three singular values, each x 1e3 */

  out->log10_cmi6_si = log10_cmi(out->cmi6_si);
  out->log10_cmi6_mm = log10_cmi(out->cmi6_mm);
  out->log10_cmi3_si = log10_cmi(out->cmi3_si);
  out->log10_cmi3_mm = log10_cmi(out->cmi3_mm);
  return TDCR_OK;
}

int tdcr_cmi_kind_parse(const char* name, tdcr_cmi_kind* kind) {
  static const char* const names[] = {"cmi6_si", "cmi6_mm", "cmi3_si", "cmi3_mm"};
  for (int i = 0; i < 4; i++)
    if (strcmp(name, names[i]) == 0) {
      *kind = (tdcr_cmi_kind)i;
      return 0;
    }
  return -1;
}

/* ------------------------------------------------------------ floor */

/* Frobenius norm of the m x m block of the 6x6 M at the top left */
static double frob(const double* M, int m) {
  double s = 0.0;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++) s += M[6 * i + j] * M[6 * i + j];
  return sqrt(s);
}

/* product of sv[0..m-2] times max(sv[m-1], noise) */
static double floor_of(const double* sv, int m, double noise) {
  return product(sv, m - 1) * fmax(sv[m - 1], noise);
}

void tdcr_cmi_set_floor(tdcr_cmi* out, const double dC[36]) {
  out->has_floor = 1;
  out->noise6 = frob(dC, 6) + 6.0 * DBL_EPSILON * out->sv6[0];
  out->noise3 = frob(dC, 3) + 6.0 * DBL_EPSILON * out->sv3[0];
  out->cmi6_floor = floor_of(out->sv6, 6, out->noise6);
  out->cmi3_floor = floor_of(out->sv3, 3, out->noise3);
  out->below_floor6 = !(out->sv6[5] > out->noise6);
  out->below_floor3 = !(out->sv3[2] > out->noise3);
}

tdcr_status tdcr_compliance_cmi(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                                double C[36], tdcr_cmi* out) {
  double dC[36];
  tdcr_status st = stiffness_compliance_and_floor(r, d, w, C, dC);
  if (st == TDCR_OK) st = tdcr_cmi_compute(C, out);
  if (st == TDCR_OK) tdcr_cmi_set_floor(out, dC);
  return st;
}
