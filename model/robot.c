/* robot.c: the robot description's lifecycle (create, copy, finalize,
 * destroy), its one query (tdcr_robot_has_lock) and the names of the status
 * codes. The YAML reader is robot_io.c; it builds on these.
 *
 * tdcr_robot_finalize checks every value without file positions (the
 * reader has already checked them at their nodes, with FILE:LINE:COL) and
 * derives the stiffnesses. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tdcr_model.h"
#include "yaml_internal.h" /* tdcr_strdup, MODEL_PI */

const char* tdcr_status_str(tdcr_status s) {
  switch (s) {
    case TDCR_OK:
      return "success";
    case TDCR_EINVAL:
      return "invalid argument or input value";
    case TDCR_ENOMEM:
      return "out of memory";
    case TDCR_EIO:
      return "input/output error";
    case TDCR_EPARSE:
      return "malformed input file";
    case TDCR_ENOCONV:
      return "solve did not converge";
    case TDCR_ENUMERIC:
      return "numerical failure (NaN, Inf or singular system)";
    case TDCR_ENOPLAN:
      return "no plan found";
  }
  return "unknown status";
}

/* ---------------------------------------------------------- lifecycle */

/* Robot with zeroed arrays of the given sizes (no checks, no defaults). */
static tdcr_robot* robot_alloc(int n_disk, int n_tendon, int n_backbone, int n_lock) {
  tdcr_robot* r = calloc(1, sizeof *r);
  if (!r) return NULL;
  r->n_disk = n_disk;
  r->n_tendon = n_tendon;
  r->n_backbone = n_backbone;
  r->n_lock = n_lock;
  /* calloc(0) may return NULL: keep one element so NULL always means no memory */
  r->disk_mass = calloc((size_t)n_disk + 1, sizeof *r->disk_mass);
  r->tendon_angle = calloc(n_tendon > 0 ? (size_t)n_tendon : 1, sizeof *r->tendon_angle);
  r->tendon_end = calloc(n_tendon > 0 ? (size_t)n_tendon : 1, sizeof *r->tendon_end);
  r->backbone_angle = calloc(n_backbone > 0 ? (size_t)n_backbone : 1, sizeof *r->backbone_angle);
  r->lock_disk = calloc(n_lock > 0 ? (size_t)n_lock : 1, sizeof *r->lock_disk);
  if (!r->disk_mass || !r->tendon_angle || !r->tendon_end || !r->backbone_angle || !r->lock_disk) {
    tdcr_robot_destroy(r);
    return NULL;
  }
  return r;
}

tdcr_robot* tdcr_robot_create(int n_disk, int n_tendon, int n_backbone, int n_lock) {
  if (n_disk < 1 || n_disk > TDCR_MAX_DISKS || n_tendon < 1 || n_tendon > TDCR_MAX_TENDONS ||
      n_backbone < 1 || n_backbone > TDCR_MAX_BACKBONES || n_lock < 1 || n_lock > TDCR_MAX_LOCKS ||
      n_lock > n_disk + 1)
    return NULL;
  tdcr_robot* r = robot_alloc(n_disk, n_tendon, n_backbone, n_lock);
  if (!r) return NULL;
  /* the paper's prototypes (240 mm, 4.25 mm pitch radii) with assumed
   * Nitinol rods, without mass, friction or pretension */
  r->length = 0.240;
  snprintf(r->material, sizeof r->material, "nitinol");
  r->strain_limit = TDCR_STRAIN_NITINOL;
  r->youngs = 60.0e9;
  r->shear = r->youngs / (2.0 * (1.0 + 0.33));
  r->r_central = 0.5e-3;
  r->r_backbone = 0.25e-3;
  r->pitch_backbone = 4.25e-3;
  r->pitch_tendon = 4.25e-3;
  r->disk_radius = 4.25e-3 + MODEL_DISK_MARGIN;
  for (int k = 0; k < n_tendon; k++) {
    r->tendon_angle[k] = 2.0 * MODEL_PI * k / n_tendon;
    r->tendon_end[k] = n_disk;
  }
  for (int k = 0; k < n_backbone; k++)
    r->backbone_angle[k] = 2.0 * MODEL_PI * (k + 0.5) / n_backbone;
  /* locks spread evenly over 0..n; the spacing n/(n_lock-1) >= 1 keeps the
   * rounded disks strictly ascending */
  for (int k = 0; k < n_lock; k++)
    r->lock_disk[k] = n_lock == 1 ? 0 : (int)floor((double)k * n_disk / (n_lock - 1) + 0.5);
  if (tdcr_robot_finalize(r, NULL, 0)) {
    tdcr_robot_destroy(r);
    return NULL;
  }
  return r;
}

tdcr_robot* tdcr_robot_copy(const tdcr_robot* r) {
  tdcr_robot* c = robot_alloc(r->n_disk, r->n_tendon, r->n_backbone, r->n_lock);
  if (!c) return NULL;
  tdcr_robot arrays = *c; /* keep the new arrays while copying the scalars */
  *c = *r;
  c->disk_mass = arrays.disk_mass;
  c->tendon_angle = arrays.tendon_angle;
  c->tendon_end = arrays.tendon_end;
  c->backbone_angle = arrays.backbone_angle;
  c->lock_disk = arrays.lock_disk;
  c->path = NULL;
  memcpy(c->disk_mass, r->disk_mass, ((size_t)r->n_disk + 1) * sizeof *c->disk_mass);
  memcpy(c->tendon_angle, r->tendon_angle, (size_t)r->n_tendon * sizeof *c->tendon_angle);
  memcpy(c->tendon_end, r->tendon_end, (size_t)r->n_tendon * sizeof *c->tendon_end);
  memcpy(c->backbone_angle, r->backbone_angle, (size_t)r->n_backbone * sizeof *c->backbone_angle);
  memcpy(c->lock_disk, r->lock_disk, (size_t)r->n_lock * sizeof *c->lock_disk);
  if (r->path && !(c->path = tdcr_strdup(r->path))) goto fail;
  return c;
fail:
  tdcr_robot_destroy(c);
  return NULL;
}

void tdcr_robot_destroy(tdcr_robot* r) {
  if (!r) return;
  free(r->disk_mass);
  free(r->tendon_angle);
  free(r->tendon_end);
  free(r->backbone_angle);
  free(r->lock_disk);
  free(r->path);
  free(r);
}

int tdcr_robot_has_lock(const tdcr_robot* r, int disk) {
  for (int k = 0; k < r->n_lock; k++)
    if (r->lock_disk[k] == disk) return 1;
  return 0;
}

/* ----------------------------------------------------------- finalize */

static int positive(double x) {
  return x > 0.0 && isfinite(x);
}

static int nonneg(double x) {
  return x >= 0.0 && isfinite(x);
}

/* "PATH: robot: message" (the path only when the robot has one) */
#define BAD(...)                                                                        \
  do {                                                                                  \
    char msg_[256];                                                                     \
    snprintf(msg_, sizeof msg_, __VA_ARGS__);                                           \
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s%srobot: %s", r->path ? r->path : "", \
                     r->path ? ": " : "", msg_);                                        \
  } while (0)

static tdcr_status check_sizes(const tdcr_robot* r, char* err, size_t err_sz) {
  if (r->n_disk < 1 || r->n_disk > TDCR_MAX_DISKS)
    BAD("disks must be in 1..%d (got %d)", TDCR_MAX_DISKS, r->n_disk);
  if (r->n_tendon < 1 || r->n_tendon > TDCR_MAX_TENDONS)
    BAD("tendon count must be in 1..%d (got %d)", TDCR_MAX_TENDONS, r->n_tendon);
  if (r->n_backbone < 1 || r->n_backbone > TDCR_MAX_BACKBONES)
    BAD("passive backbone count must be in 1..%d (got %d)", TDCR_MAX_BACKBONES, r->n_backbone);
  if (r->n_lock < 1 || r->n_lock > TDCR_MAX_LOCKS)
    BAD("lock count must be in 1..%d (got %d)", TDCR_MAX_LOCKS, r->n_lock);
  if (!r->disk_mass || !r->tendon_angle || !r->tendon_end || !r->backbone_angle || !r->lock_disk)
    BAD("arrays not allocated");
  return TDCR_OK;
}

static tdcr_status check_values(const tdcr_robot* r, char* err, size_t err_sz) {
  if (!positive(r->length)) BAD("length must be > 0 m (got %g)", r->length);
  if (!positive(r->youngs)) BAD("youngs_modulus must be > 0 Pa (got %g)", r->youngs);
  if (!positive(r->shear)) BAD("shear modulus must be > 0 Pa (got %g)", r->shear);
  if (!positive(r->r_central)) BAD("central_backbone.radius must be > 0 m (got %g)", r->r_central);
  if (!nonneg(r->r_central_in) || r->r_central_in >= r->r_central)
    BAD("central_backbone.inner_radius must be in [0, radius) (got %g)", r->r_central_in);
  if (!positive(r->r_backbone))
    BAD("passive_backbones.radius must be > 0 m (got %g)", r->r_backbone);
  if (!positive(r->pitch_backbone))
    BAD("passive_backbones.pitch_radius must be > 0 m (got %g)", r->pitch_backbone);
  if (!positive(r->pitch_tendon))
    BAD("tendons.pitch_radius must be > 0 m (got %g)", r->pitch_tendon);
  if (!isfinite(r->disk_radius) || r->disk_radius <= fmax(r->pitch_tendon, r->pitch_backbone))
    BAD("disk_radius must exceed the pitch radii (got %g)", r->disk_radius);
  if (!nonneg(r->friction) || r->friction > 2.0)
    BAD("tendons.friction must be in [0, 2] (got %g)", r->friction);
  if (!nonneg(r->tendon_stiffness))
    BAD("tendons.axial_stiffness must be >= 0 N (0: inextensible; got %g)", r->tendon_stiffness);
  if (!nonneg(r->pretension)) BAD("pretension must be >= 0 N (got %g)", r->pretension);
  if (!nonneg(r->lock_mass)) BAD("locks.mass must be >= 0 kg (got %g)", r->lock_mass);
  if (!isfinite(r->holding_moment))
    BAD("locks.holding_moment must be finite (got %g)", r->holding_moment);
  if (r->lock_model != TDCR_LOCK_RIGID && r->lock_model != TDCR_LOCK_ELASTIC)
    BAD("locks.model must be rigid or elastic (got %d)", r->lock_model);
  if (!isfinite(r->clamp_stiffness))
    BAD("locks.clamp_stiffness must be finite (got %g)", r->clamp_stiffness);
  if (!nonneg(r->torsion_rigidity))
    BAD("locks.torsion_rigidity must be >= 0 N*m^2 (got %g)", r->torsion_rigidity);
  if (isnan(r->strain_limit))
    BAD("material.strain_limit must be a number (got %g)", r->strain_limit);
  if (!nonneg(r->disk_thickness) || r->disk_thickness >= r->length / r->n_disk)
    BAD("disk_thickness must be in [0, length/disks) (got %g)", r->disk_thickness);
  return TDCR_OK;
}

static tdcr_status check_arrays(const tdcr_robot* r, char* err, size_t err_sz) {
  for (int j = 1; j <= r->n_disk; j++)
    if (!nonneg(r->disk_mass[j])) BAD("disk_mass of disk %d must be >= 0 kg", j);
  for (int k = 0; k < r->n_tendon; k++) {
    if (!isfinite(r->tendon_angle[k])) BAD("angle of tendon %d is not finite", k + 1);
    if (r->tendon_end[k] < 1 || r->tendon_end[k] > r->n_disk)
      BAD("end_disk of tendon %d must be in 1..%d (got %d)", k + 1, r->n_disk, r->tendon_end[k]);
  }
  for (int k = 0; k < r->n_backbone; k++)
    if (!isfinite(r->backbone_angle[k])) BAD("angle of passive backbone %d is not finite", k + 1);
  for (int k = 0; k < r->n_lock; k++) {
    int d = r->lock_disk[k];
    if (d < 0 || d > r->n_disk) BAD("lock disk %d is not in 0..%d", d, r->n_disk);
    if (k > 0 && d <= r->lock_disk[k - 1]) BAD("lock disks must be strictly ascending");
  }
  return TDCR_OK;
}

#undef BAD

tdcr_status tdcr_robot_finalize(tdcr_robot* r, char* err, size_t err_sz) {
  tdcr_status st;
  if ((st = check_sizes(r, err, err_sz)) || (st = check_values(r, err, err_sz)) ||
      (st = check_arrays(r, err, err_sz)))
    return st;
  double rc2 = r->r_central * r->r_central, ri2 = r->r_central_in * r->r_central_in;
  double rb2 = r->r_backbone * r->r_backbone;
  double I_c = MODEL_PI / 4.0 * (rc2 * rc2 - ri2 * ri2); /* second moment of area, m^4 */
  double I_b = MODEL_PI / 4.0 * rb2 * rb2;
  r->seg_length = r->length / r->n_disk;
  r->EI_c = r->youngs * I_c;
  r->EI_b = r->youngs * I_b;
  r->GJ = r->shear * (2.0 * I_c + r->n_backbone * 2.0 * I_b); /* J = 2 I for round sections */
  r->EA_b = r->youngs * MODEL_PI * rb2;
  r->disk_mass[0] = 0.0; /* the base does not move; its mass never enters */
  return TDCR_OK;
}
