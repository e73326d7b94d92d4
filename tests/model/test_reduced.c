/* test_reduced.c: the reduced models (newton.c). On scenes where the planar
 * model is chosen automatically, its result equals the full model's to 1e-9
 * of the length; scenes that are not planar use the full model. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "robot_fixture.h"

/* Run the same steps with --model auto and --model full; return the worst
 * disk distance after every step and the models auto used. */
static double compare(const tdcr_robot* r, const tdcr_step* s, int n, tdcr_model_kind* used) {
  tdcr_data* a = tdcr_data_create(r);
  tdcr_data* f = tdcr_data_create(r);
  f->opts.model = TDCR_MODEL_FULL;
  double worst = 0.0;
  for (int i = 0; i < n; i++) {
    CHECK(tdcr_solve_step(r, a, s + i) == TDCR_OK);
    CHECK(tdcr_solve_step(r, f, s + i) == TDCR_OK);
    CHECK(f->model_used == TDCR_MODEL_FULL);
    used[i] = a->model_used;
    for (int j = 0; j <= r->n_disk; j++) {
      double e = 0.0;
      for (int c = 0; c < 3; c++) e += pow(a->pos[3 * j + c] - f->pos[3 * j + c], 2);
      worst = fmax(worst, sqrt(e));
    }
  }
  tdcr_data_destroy(a);
  tdcr_data_destroy(f);
  return worst;
}

int main(void) {
  gsl_set_error_handler_off();
  tdcr_robot* r = fixture_robot(16, 0.002, 0.15, "[0, 4, 8, 12, 16]");
  if (!r) return 1;
  double L = r->length;
  tdcr_model_kind used[4];
  int l0[1] = {0}, l08[2] = {0, 8}, l0816[3] = {0, 8, 16};

  /* tendon 1 with gravity in the x-z plane, then a locked portion, then
     unloading (friction reverses) and a tip force in the plane */
  tdcr_step s[3] = {fixture_step(1, l0, 3.0, 0, 0), fixture_step(2, l08, 1.0, 0, 0),
                    fixture_step(3, l0816, 0.5, 0, 0)};
  for (int i = 0; i < 3; i++) s[i].gravity[0] = 3.0, s[i].gravity[2] = -9.0;
  s[2].n_load = 1;
  s[2].load[0] = (tdcr_load){16, {0.05, 0.0, -0.02}, {0.0, 0.003, 0.0}};
  double e = compare(r, s, 3, used);
  printf("planar x-z scene: auto vs full %.2e m (%.1e of length), models %s %s %s\n", e, e / L,
         tdcr_model_kind_str(used[0]), tdcr_model_kind_str(used[1]), tdcr_model_kind_str(used[2]));
  CHECK(e <= 1e-9 * L);
  for (int i = 0; i < 3; i++) CHECK(used[i] == TDCR_MODEL_PLANAR);

  /* equal tension on tendons 2 and 3: a plane at 180 degrees */
  tdcr_step t[2] = {fixture_step(1, l0, 0, 2.0, 2.0), fixture_step(2, l08, 0.5, 0.2, 0.2)};
  e = compare(r, t, 2, used);
  printf("plane at 180 deg: auto vs full %.2e m, models %s %s\n", e, tdcr_model_kind_str(used[0]),
         tdcr_model_kind_str(used[1]));
  CHECK(e <= 1e-9 * L);
  CHECK(used[0] == TDCR_MODEL_PLANAR && used[1] == TDCR_MODEL_PLANAR);

  /* tendon 2 alone: the plane at 120 degrees */
  tdcr_step u[1] = {fixture_step(1, l0, 0, 2.5, 0)};
  e = compare(r, u, 1, used);
  CHECK(e <= 1e-9 * L);
  CHECK(used[0] == TDCR_MODEL_PLANAR);

  /* unequal tensions on two tendons, with friction: still planar (every
     tendon wraps each disk by the same angle, so the out-of-plane moments
     cancel), in the plane of the tension resultant */
  tdcr_step w[1] = {fixture_step(1, l0, 2.0, 0.7, 0)};
  e = compare(r, w, 1, used);
  printf("tensions 2.0 and 0.7 N: auto vs full %.2e m, model %s\n", e,
         tdcr_model_kind_str(used[0]));
  CHECK(e <= 1e-9 * L);
  CHECK(used[0] == TDCR_MODEL_PLANAR);

  /* 3D scenes: a portion locked in one plane, then bending in another; an
     out-of-plane tip force */
  tdcr_step v[3] = {fixture_step(1, l0, 2.0, 0, 0), fixture_step(2, l08, 0, 2.5, 0),
                    fixture_step(2, l08, 0, 2.5, 0)};
  v[2].n_load = 1;
  v[2].load[0] = (tdcr_load){16, {0.0, 0.03, 0.0}, {0, 0, 0}};
  e = compare(r, v, 3, used);
  printf("3D scenes: auto vs full %.2e m, models %s %s %s\n", e, tdcr_model_kind_str(used[0]),
         tdcr_model_kind_str(used[1]), tdcr_model_kind_str(used[2]));
  CHECK(used[0] == TDCR_MODEL_PLANAR && used[1] == TDCR_MODEL_FULL && used[2] == TDCR_MODEL_FULL);
  CHECK(e <= 1e-9 * L);
  tdcr_robot_destroy(r);
  return check_report("test_reduced");
}
