/* test_cosserat_cases.c: the Cosserat model on the paper's Cases 1-3
 * (configs/sequences/case*.yaml, with their locked portions, friction,
 * gravity and, for the tip-load variants, a tip force) converges at every
 * step and keeps each locked portion's held values; its tips are compared
 * with the PCC model's. And the PCC model's limit: with many disks and small
 * loads the two models describe the same rod, so their tips must meet. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "cos_fixture.h"
#include "tdcr_cosserat.h"

static double dist3(const double* a, const double* b) {
  double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return sqrt(dx * dx + dy * dy + dz * dz);
}

static void run_case(const char* name) {
  const char* src = getenv("TDCR_SOURCE_DIR");
  char path[1024], err[512];
  snprintf(path, sizeof path, "%s/configs/sequences/%s.yaml", src ? src : ".", name);
  tdcr_sequence* seq = tdcr_sequence_load(path, NULL, err, sizeof err);
  CHECK(seq != NULL);
  if (!seq) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  tdcr_robot* r = tdcr_robot_load(seq->robot_path, err, sizeof err);
  CHECK(r != NULL);
  if (!r) {
    tdcr_sequence_destroy(seq);
    return;
  }
  tdcr_data* p = tdcr_data_create(r);
  tdcr_cosserat_data* c = tdcr_cosserat_data_create(r, NULL);
  for (int k = 0; k < seq->n_step; k++) {
    CHECK(tdcr_solve_step(r, p, seq->step + k) == TDCR_OK);
    tdcr_status st = tdcr_cosserat_solve_step(r, c, seq->step + k);
    CHECK(st == TDCR_OK);
    CHECK(c->converged);
    CHECK(c->residual <= 1e-10);
    /* held values: a constraint row meets tol_residual (N*m) at scale
       EI_ref / L_portion per rad, i.e. the bending angle within
       tol L_p / EI_ref rad, a length within that times r_bb */
    double bound = 0.0, ei_ref = r->EI_c + r->n_backbone * r->EI_b;
    for (int p2 = 0; p2 < c->n_portion; p2++) {
      double lp = (c->portion[p2].q - c->portion[p2].p) * r->seg_length;
      bound = fmax(bound, c->opts.tol_residual * lp / ei_ref * r->pitch_backbone);
    }
    CHECK(c->constraint_residual <= bound);
    double dtip = dist3(p->pos + 3 * r->n_disk, c->pos + 3 * r->n_disk), worst = 0.0;
    for (int j = 1; j <= r->n_disk; j++) worst = fmax(worst, dist3(p->pos + 3 * j, c->pos + 3 * j));
    printf(
        "%s step %d: Cosserat %d it, residual %.1e; tip PCC-Cosserat %.3f mm (%.2f %% of "
        "length), worst disk %.3f mm\n",
        name, k, c->iterations, c->residual, 1e3 * dtip, 100 * dtip / r->length, 1e3 * worst);
    /* the two models of one robot: a difference above 5 % of the length
       would be a bug, not a model-form error (the paper's own error to
       measurement is 3.6 %) */
    CHECK(dtip < 0.05 * r->length);
  }
  tdcr_cosserat_data_destroy(c);
  tdcr_data_destroy(p);
  tdcr_robot_destroy(r);
  tdcr_sequence_destroy(seq);
}

/* Tip deflection of PCC and Cosserat (tendons through the disks, no
 * friction, weightless) under one small tension, for n disks. */
static double limit_gap(int n, double tension, double* defl) {
  tdcr_robot* r = cos_fixture(n, 0.0, 0.0, "[0]");
  tdcr_data* p = tdcr_data_create(r);
  tdcr_cosserat_data* c = tdcr_cosserat_data_create(r, NULL);
  int l0[1] = {0};
  tdcr_step s = cos_step(1, l0, tension, 0.0, 0.0);
  CHECK(tdcr_solve_step(r, p, &s) == TDCR_OK);
  CHECK(tdcr_cosserat_solve_step(r, c, &s) == TDCR_OK);
  double g = dist3(p->pos + 3 * n, c->pos + 3 * n);
  *defl = c->pos[3 * n];
  tdcr_cosserat_data_destroy(c);
  tdcr_data_destroy(p);
  tdcr_robot_destroy(r);
  return g;
}

static void test_pcc_limit(void) {
  double d16, d64, d128;
  double g16 = limit_gap(16, 0.02, &d16);
  double g64 = limit_gap(64, 0.02, &d64);
  double g128 = limit_gap(128, 0.02, &d128);
  printf(
      "PCC limit, 0.02 N: tip gap %.3e m (16 disks), %.3e (64), %.3e (128); deflection "
      "%.3e m\n",
      g16, g64, g128, d128);
  /* the gap shrinks with the disk count (the PCC model's subsegment
     discretisation converges to the rod) and is small against the
     deflection */
  CHECK(g64 < 0.5 * g16);
  CHECK(g128 < 0.7 * g64);
  CHECK(g128 < 0.01 * fabs(d128));
}

int main(void) {
  gsl_set_error_handler_off();
  run_case("case1");
  run_case("case2");
  run_case("case3");
  run_case("case1-tipload");
  run_case("case2-tipload");
  test_pcc_limit();
  return check_report("test_cosserat_cases");
}
