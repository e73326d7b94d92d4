/* test_validity.c: where the model stops being valid (model/validity.c)
 * against closed forms, on configurations set by hand (tdcr_forward):
 *   - a constant-curvature arc kappa: the central backbone's strain is
 *     r_c kappa exactly, passive backbone k's is r_b kappa / (1 - r_bb kappa
 *     cos psi_k) (eq. 12), and the limit of the material flags it or not;
 *   - an arc bent by 1.5 pi curls below its base: the disks with
 *     kappa s_j > pi are below (z = sin(kappa s)/kappa), the count and the
 *     lowest disk as predicted;
 *   - one subsegment bent to radius rho: the planes of disks 0 and 1 meet
 *     at rho from both centres, so their discs (radius R) intersect iff
 *     rho < R: flagged at 0.98 R, not at 1.02 R;
 *   - adjacent disks closer than the disk thickness: the chord
 *     2 sin(theta/2)/kappa below the thickness is flagged, above not;
 *   - the straight robot passes every check;
 *   - the robot file's material: names, a custom limit, a bad name.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "robot_fixture.h"
#include "tdcr_model.h"

#define PI 3.14159265358979323846

static void set_arc(const tdcr_robot* r, tdcr_data* d, double kx, double ky) {
  for (int j = 0; j < r->n_disk; j++) {
    d->q[3 * j] = kx;
    d->q[3 * j + 1] = ky;
    d->q[3 * j + 2] = 0.0;
  }
  tdcr_forward(r, d);
}

static void test_arc_strain(void) {
  tdcr_robot* r = fixture_robot(16, 1e-3, 0.0, "[0, 8, 16]");
  tdcr_data* d = r ? tdcr_data_create(r) : NULL;
  CHECK(d != NULL);
  if (!d) return;
  CHECK(strcmp(r->material, "nitinol") == 0 && r->strain_limit == TDCR_STRAIN_NITINOL);
  tdcr_validity v;
  /* straight: nothing */
  set_arc(r, d, 0.0, 0.0);
  CHECK(tdcr_validity_check(r, d, &v) == TDCR_OK);
  CHECK(v.valid && v.strain_max == 0.0 && v.n_below == 0 && v.n_overlap == 0);
  CHECK(tdcr_validity_warning(r, &v, 0, NULL, 0) == 0);
  /* an arc of a quarter circle towards +x, kappa = (pi/2) / l */
  double kappa = 0.5 * PI / r->length;
  set_arc(r, d, kappa, 0.0);
  CHECK(tdcr_validity_check(r, d, &v) == TDCR_OK);
  CHECK(v.strain_central == r->r_central * kappa); /* exact: hypot(k, 0) = k */
  for (int k = 0; k < r->n_backbone; k++) {
    double want =
        r->r_backbone * kappa / (1.0 - r->pitch_backbone * kappa * cos(r->backbone_angle[k]));
    CHECK_NEAR(v.strain_passive[k], want, 1e-15 * want);
  }
  /* the largest is the central rod (r_c = 2 r_b, and the passive factor is
   * at most 1 / (1 - 4.25e-3 * 6.5) = 1.028) */
  CHECK(v.strain_rod == -1 && v.strain_max == v.strain_central);
  CHECK(v.valid); /* 0.33 % < 4 % */
  /* the same arc in another plane: the strain is r |kappa| */
  set_arc(r, d, kappa * cos(1.0), kappa * sin(1.0));
  CHECK(tdcr_validity_check(r, d, &v) == TDCR_OK);
  CHECK_NEAR(v.strain_central, r->r_central * kappa, 1e-15 * r->r_central * kappa);
  /* past the limit: r_c kappa = 5 % > 4 %; kappa = 100 /m bends by 24 rad,
   * so it also curls below its base, and rho = 10 mm > R = 5.75 mm: no overlap */
  kappa = 0.05 / r->r_central;
  set_arc(r, d, kappa, 0.0);
  CHECK(tdcr_validity_check(r, d, &v) == TDCR_OK);
  CHECK(v.over_strain && !v.valid);
  CHECK_NEAR(v.strain_central, 0.05, 1e-16);
  char w[256];
  int nw = tdcr_validity_warning(r, &v, 0, w, sizeof w);
  CHECK(nw >= 1);
  CHECK(strstr(w, "bending strain 5 % of the central backbone at subsegment 1 ") != NULL);
  CHECK(strstr(w, "exceeds the elastic limit 4 % (material nitinol)") != NULL);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

static void test_below_base(void) {
  tdcr_robot* r = fixture_robot(16, 1e-3, 0.0, "[0, 8, 16]");
  tdcr_data* d = r ? tdcr_data_create(r) : NULL;
  CHECK(d != NULL);
  if (!d) return;
  double kappa = 1.5 * PI / r->length, s = r->seg_length;
  set_arc(r, d, kappa, 0.0);
  tdcr_validity v;
  CHECK(tdcr_validity_check(r, d, &v) == TDCR_OK);
  int below = 0, lowest = 1;
  double zmin = HUGE_VAL;
  for (int j = 1; j <= r->n_disk; j++) {
    double z = sin(kappa * s * j) / kappa;
    CHECK_NEAR(d->pos[3 * j + 2], z, 1e-15);
    below += kappa * s * j > PI;
    if (z < zmin) {
      zmin = z;
      lowest = j;
    }
  }
  /* kappa s = 1.5 pi / 16: disks 11..16 are past pi */
  CHECK(below == 6);
  CHECK(v.n_below == below && v.lowest == lowest && lowest == 16);
  CHECK_NEAR(v.z_min, zmin, 1e-15);
  CHECK(!v.valid && !v.over_strain); /* 1 % strain: only below its base */
  CHECK(v.n_overlap == 0);           /* rho = 51 mm */
  char w[256];
  CHECK(tdcr_validity_warning(r, &v, 0, w, sizeof w) == 1);
  CHECK(strstr(w, "6 disks are below the base plane: disk 16 at z = -50.9") != NULL);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* a 64-disk robot with disks of radius 5 mm and 3.75 mm spacing */
static tdcr_robot* dense_robot(double thickness) {
  char yaml[1024], err[512];
  snprintf(yaml, sizeof yaml,
           "robot:\n  length: 0.240\n  disks: 64\n  disk_radius: 5e-3\n"
           "  disk_thickness: %.17g\n"
           "  youngs_modulus: 60e9\n  poisson_ratio: 0.33\n"
           "  central_backbone: {radius: 0.5e-3}\n"
           "  passive_backbones: {radius: 0.25e-3, pitch_radius: 3e-3}\n"
           "  tendons: {pitch_radius: 3e-3}\n  locks: {disks: [0, 64]}\n"
           "  material: {strain_limit: 0.2}\n",
           thickness);
  tdcr_robot* r = tdcr_robot_load_string(yaml, "dense", err, sizeof err);
  if (!r) fprintf(stderr, "dense robot: %s\n", err);
  return r;
}

static void test_overlap(void) {
  tdcr_robot* r = dense_robot(1e-3);
  tdcr_data* d = r ? tdcr_data_create(r) : NULL;
  CHECK(d != NULL);
  if (!d) return;
  CHECK(strcmp(r->material, "custom") == 0 && r->strain_limit == 0.2);
  tdcr_validity v;
  const double R = r->disk_radius;
  for (int side = 0; side < 2; side++) {
    double rho = side ? 1.02 * R : 0.98 * R;
    set_arc(r, d, 0.0, 0.0);
    d->q[0] = 1.0 / rho; /* subsegment 1 only */
    tdcr_forward(r, d);
    CHECK(tdcr_validity_check(r, d, &v) == TDCR_OK);
    if (side == 0) {
      CHECK(v.n_overlap == 1 && v.overlap_i == 0 && v.overlap_j == 1);
      /* the chord of the bent subsegment */
      double chord = 2.0 * rho * sin(0.5 * r->seg_length / rho);
      CHECK_NEAR(v.overlap_distance, chord, 1e-15);
      CHECK(!v.valid);
    } else {
      CHECK(v.n_overlap == 0);
      CHECK(v.valid);
    }
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);

  /* thickness 3.7 mm of a 3.75 mm spacing: the chord 2 sin(theta/2)/kappa
   * of subsegment 1 falls below it at theta = 0.6 rad (chord/s = 0.98507:
   * 3.694 mm), not at theta = 0.4 (0.99335: 3.725 mm); rho = 6.25 mm > R */
  r = dense_robot(3.7e-3);
  d = r ? tdcr_data_create(r) : NULL;
  CHECK(d != NULL);
  if (!d) return;
  for (int side = 0; side < 2; side++) {
    double theta = side ? 0.4 : 0.6;
    set_arc(r, d, 0.0, 0.0);
    d->q[1] = theta / r->seg_length; /* towards y this time */
    tdcr_forward(r, d);
    CHECK(tdcr_validity_check(r, d, &v) == TDCR_OK);
    double chord = 2.0 * sin(0.5 * theta) / (theta / r->seg_length);
    CHECK((chord < 3.7e-3) == (side == 0));
    CHECK(v.n_overlap == (side == 0 ? 1 : 0));
    if (side == 0) {
      CHECK(v.overlap_i == 0 && v.overlap_j == 1);
      CHECK_NEAR(v.overlap_distance, chord, 1e-15);
      char w[256];
      CHECK(tdcr_validity_warning(r, &v, 0, w, sizeof w) == 1);
      CHECK(strstr(w, "1 disk pair overlaps: disks 0 and 1, centres 3.694 mm apart") != NULL);
    }
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

static void test_material_keys(void) {
  const char* base =
      "robot:\n  length: 0.2\n  disks: 8\n  youngs_modulus: 200e9\n  poisson_ratio: 0.3\n"
      "  central_backbone: {radius: 0.4e-3}\n"
      "  passive_backbones: {radius: 0.2e-3, pitch_radius: 3e-3}\n"
      "  tendons: {pitch_radius: 3e-3}\n  locks: {disks: [0, 8]}\n";
  char yaml[1024], err[512];
  snprintf(yaml, sizeof yaml, "%s  material: spring_steel\n", base);
  tdcr_robot* r = tdcr_robot_load_string(yaml, "m", err, sizeof err);
  CHECK(r && strcmp(r->material, "spring_steel") == 0 &&
        r->strain_limit == TDCR_STRAIN_SPRING_STEEL);
  tdcr_robot_destroy(r);
  snprintf(yaml, sizeof yaml, "%s  material: {name: spring_steel, strain_limit: 0.008}\n", base);
  r = tdcr_robot_load_string(yaml, "m", err, sizeof err);
  CHECK(r && strcmp(r->material, "spring_steel") == 0 && r->strain_limit == 0.008);
  tdcr_robot_destroy(r);
  snprintf(yaml, sizeof yaml, "%s  material: steel\n", base);
  r = tdcr_robot_load_string(yaml, "m", err, sizeof err);
  CHECK(r == NULL && strstr(err, "m:10:13: robot.material: expected nitinol or spring_steel"));
  if (r == NULL && !strstr(err, "m:10:13:")) fprintf(stderr, "  %s\n", err);
  snprintf(yaml, sizeof yaml, "%s  material: {strain_limit: 4}\n", base);
  r = tdcr_robot_load_string(yaml, "m", err, sizeof err);
  CHECK(r == NULL); /* 400 %: out of range */
  snprintf(yaml, sizeof yaml, "%s  disk_thickness: 0.03\n", base);
  r = tdcr_robot_load_string(yaml, "m", err, sizeof err);
  CHECK(r == NULL && strstr(err, "disk spacing")); /* 30 mm >= 25 mm */
}

int main(void) {
  gsl_set_error_handler_off();
  test_arc_strain();
  test_below_base();
  test_overlap();
  test_material_keys();
  return check_report("test_validity");
}
