/* cos_fixture.h: inline robots of the Cosserat tests. */
#ifndef TDCR_COS_FIXTURE_H
#define TDCR_COS_FIXTURE_H

#include <stdio.h>
#include <string.h>

#include "tdcr_model.h"

/* The paper's geometry (240 mm, 4.25 mm pitch radii) with assumed Nitinol
   rods; disks, disk mass (kg, locks the same), friction and lock disks. */
static inline tdcr_robot* cos_fixture(int disks, double disk_mass, double friction,
                                      const char* locks) {
  char yaml[2048], err[512];
  snprintf(yaml, sizeof yaml,
           "robot:\n"
           "  length: 0.240\n"
           "  disks: %d\n"
           "  disk_mass: %.17g\n"
           "  youngs_modulus: 60.0e9\n"
           "  poisson_ratio: 0.33\n"
           "  central_backbone: {radius: 0.5e-3, inner_radius: 0.0}\n"
           "  passive_backbones: {radius: 0.25e-3, pitch_radius: 4.25e-3, angles_deg: [60, 180, "
           "300]}\n"
           "  tendons: {pitch_radius: 4.25e-3, angles_deg: [0, 120, 240], friction: %.17g}\n"
           "  locks: {disks: %s, mass: %.17g}\n",
           disks, disk_mass, friction, locks, disk_mass);
  tdcr_robot* r = tdcr_robot_load_string(yaml, "cos_fixture", err, sizeof err);
  if (!r) fprintf(stderr, "fixture robot: %s\n", err);
  return r;
}

static inline tdcr_step cos_step(int n_lock, const int* locks, double t1, double t2, double t3) {
  tdcr_step s;
  memset(&s, 0, sizeof s);
  s.n_lock = n_lock;
  for (int i = 0; i < n_lock; i++) s.lock[i] = locks[i];
  s.tension[0] = t1;
  s.tension[1] = t2;
  s.tension[2] = t3;
  return s;
}

#endif
