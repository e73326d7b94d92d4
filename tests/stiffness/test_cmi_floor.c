/* test_cmi_floor.c: the numerical floor of a CMI (stiffness/cmi.c,
 * tdcr_compliance_floor in stiffness/compliance.c).
 *
 *  - Closed form: for a diagonal C with a known noise matrix, the flag and
 *    the floor follow Weyl's bound exactly (noise = |dC|_F + 6 u sv_max).
 *  - The straight robot is inextensible: its axial compliance is exactly 0,
 *    so the computed smallest singular value is rounding noise and the CMI
 *    is flagged below the floor (the number printed would be meaningless).
 *  - A bent robot, partly locked, has every singular value far above the
 *    noise: not flagged, and the noise is tiny relative to the largest
 *    compliance (the solve is well conditioned: < 1e-9 relative).
 *  - tdcr_compliance_cmi gives the same C and CMI as tdcr_compliance and
 *    tdcr_cmi_compute (the probe does not change the data's equilibrium).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_model.h"
#include "tdcr_stiffness.h"

static tdcr_robot* robot16(void) {
  tdcr_robot* r = tdcr_robot_create(16, 3, 3, 3);
  if (!r) return NULL;
  r->lock_disk[0] = 0;
  r->lock_disk[1] = 8;
  r->lock_disk[2] = 16;
  if (tdcr_robot_finalize(r, NULL, 0)) {
    tdcr_robot_destroy(r);
    return NULL;
  }
  return r;
}

static void test_closed_form(void) {
  double C[36] = {0}, dC[36] = {0};
  const double sv[6] = {2.0, 1.0, 0.5, 0.25, 0.125, 1e-20};
  for (int i = 0; i < 6; i++) C[7 * i] = sv[i];
  dC[0] = 3e-14; /* |dC|_F = 5e-14 */
  dC[7] = 4e-14;
  tdcr_cmi m;
  CHECK(tdcr_cmi_compute(C, &m) == TDCR_OK);
  CHECK(!m.has_floor);
  tdcr_cmi_set_floor(&m, dC);
  double noise = 5e-14 + 6.0 * DBL_EPSILON * 2.0;
  CHECK(m.has_floor);
  CHECK_NEAR(m.noise6, noise, 1e-12 * noise);
  CHECK(m.below_floor6); /* 1e-20 is far inside the noise */
  CHECK_NEAR(m.cmi6_floor, 2.0 * 1.0 * 0.5 * 0.25 * 0.125 * noise, 1e-9 * m.cmi6_floor);
  CHECK(!m.below_floor3); /* the translational block: 2, 1, 0.5 */
  CHECK_NEAR(m.cmi3_floor, m.cmi3_si, 1e-12 * m.cmi3_si);
  /* a resolved smallest value: the floor is the CMI itself */
  C[35] = 1e-3;
  CHECK(tdcr_cmi_compute(C, &m) == TDCR_OK);
  tdcr_cmi_set_floor(&m, dC);
  CHECK(!m.below_floor6);
  CHECK_NEAR(m.cmi6_floor, m.cmi6_si, 1e-12 * m.cmi6_si);
}

static void test_robot(void) {
  tdcr_robot* r = robot16();
  CHECK(r != NULL);
  if (!r) return;
  tdcr_data* d = tdcr_data_create(r);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  double tau = tdcr_tau_quarter(r), C[36], C2[36];
  tdcr_cmi m, m2;
  /* straight: dz/dfz = 0 exactly (inextensible), so cmi3 and cmi6 are 0 in
   * the model and whatever the computation gives is noise */
  tdcr_step s;
  memset(&s, 0, sizeof s);
  s.n_lock = 1;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  CHECK(tdcr_compliance_cmi(r, d, w, C, &m) == TDCR_OK);
  CHECK(m.has_floor && m.below_floor6 && m.below_floor3);
  CHECK(m.sv6[5] <= m.noise6);
  /* bent, then the proximal half locked and the distal half bent back */
  s.tension[0] = 0.6 * tau;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  s.n_lock = 2;
  s.lock[1] = 8;
  s.tension[0] = 0.0;
  s.tension[1] = 0.5 * tau;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  CHECK(tdcr_compliance_cmi(r, d, w, C, &m) == TDCR_OK);
  CHECK(!m.below_floor6 && !m.below_floor3);
  CHECK(m.noise6 < 1e-9 * m.sv6[0]);
  CHECK(m.noise3 < 1e-9 * m.sv3[0]);
  CHECK(m.sv6[5] > 1e3 * m.noise6);
  printf("  bent, half locked: sv6 min %.3e, noise6 %.3e (%.1e of sv6 max)\n", m.sv6[5], m.noise6,
         m.noise6 / m.sv6[0]);
  CHECK(tdcr_compliance(r, d, w, C2) == TDCR_OK);
  CHECK(tdcr_cmi_compute(C2, &m2) == TDCR_OK);
  for (int i = 0; i < 36; i++) CHECK(C[i] == C2[i]);
  CHECK(m.cmi6_si == m2.cmi6_si && m.cmi3_si == m2.cmi3_si);
  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  test_closed_form();
  test_robot();
  return check_report("test_cmi_floor");
}
