/* robot_io.c: the robot description's lifecycle (create, copy, finalize,
 * destroy) and its YAML reader.
 *
 * The reader fills a robot whose arrays live on the stack (struct spec),
 * checking every value at its node so that errors carry FILE:LINE:COL and
 * the key path; only a complete, finalized description is copied to the
 * heap. Units are converted once, here: degrees to radians, grams of hanging
 * weight to newtons. tdcr_robot_finalize repeats the value checks without
 * positions for robots built in code, and derives the stiffnesses.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tdcr_model.h"
#include "yaml_internal.h"

#define DEFAULT_DISK_MARGIN 1.5e-3 /* disk radius beyond the outermost hole, m */

static const tdcr_yrange NONNEG = {0.0, HUGE_VAL, 0};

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
  r->youngs = 60.0e9;
  r->shear = r->youngs / (2.0 * (1.0 + 0.33));
  r->r_central = 0.5e-3;
  r->r_backbone = 0.25e-3;
  r->pitch_backbone = 4.25e-3;
  r->pitch_tendon = 4.25e-3;
  r->disk_radius = 4.25e-3 + DEFAULT_DISK_MARGIN;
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
  if (r->path && !(c->path = model_strdup(r->path))) goto fail;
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
#define BAD(...)                                                                         \
  do {                                                                                   \
    char msg_[256];                                                                      \
    snprintf(msg_, sizeof msg_, __VA_ARGS__);                                            \
    return model_errf(TDCR_EINVAL, err, err_sz, "%s%srobot: %s", r->path ? r->path : "", \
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
  if (!nonneg(r->pretension)) BAD("pretension must be >= 0 N (got %g)", r->pretension);
  if (!nonneg(r->lock_mass)) BAD("locks.mass must be >= 0 kg (got %g)", r->lock_mass);
  if (!isfinite(r->holding_moment))
    BAD("locks.holding_moment must be finite (got %g)", r->holding_moment);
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
  r->disk_mass[0] = 0.0; /* the base does not move; its mass never enters */
  return TDCR_OK;
}

/* --------------------------------------------------------- YAML reader */

/* A robot whose arrays live here, filled by the reader before it is copied
 * to the heap. */
typedef struct spec {
  tdcr_robot r;
  double disk_mass[TDCR_MAX_DISKS + 1];
  double tendon_angle[TDCR_MAX_TENDONS];
  int tendon_end[TDCR_MAX_TENDONS];
  double backbone_angle[TDCR_MAX_BACKBONES];
  int lock_disk[TDCR_MAX_LOCKS];
} spec;

static const char* const TOP_KEYS[] = {"robot", "name", "description", NULL};
static const char* const ROBOT_KEYS[] = {"length",
                                         "disks",
                                         "disk_mass",
                                         "disk_radius",
                                         "youngs_modulus",
                                         "poisson_ratio",
                                         "shear_modulus",
                                         "central_backbone",
                                         "passive_backbones",
                                         "tendons",
                                         "locks",
                                         NULL};
static const char* const CENTRAL_KEYS[] = {"radius", "inner_radius", NULL};
static const char* const BACKBONE_KEYS[] = {"radius", "pitch_radius", "angles_deg", NULL};
static const char* const TENDON_KEYS[] = {"pitch_radius", "angles_deg",   "end_disk", "friction",
                                          "pretension",   "pretension_g", NULL};
static const char* const LOCK_KEYS[] = {"disks", "mass", "holding_moment", NULL};

/* map.key (degrees, optional) into radians; default: n_default angles
 * (degrees) from defaults */
static tdcr_status read_angles(const tdcr_ynode* map, const char* key, int max,
                               const double* defaults, int n_default, double* out, int* n_out,
                               char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(map, key);
  if (v) {
    tdcr_status st = tdcr_ynode_doubles(v, 1, max, NULL, out, n_out, err, err_sz);
    if (st) return st;
  } else {
    memcpy(out, defaults, (size_t)n_default * sizeof *out);
    *n_out = n_default;
  }
  for (int k = 0; k < *n_out; k++) out[k] *= MODEL_PI / 180.0;
  return TDCR_OK;
}

/* top level, robot mapping, length, disks, material */
static tdcr_status parse_main(const tdcr_ynode* root, spec* s, const tdcr_ynode** m, char* err,
                              size_t err_sz) {
  tdcr_robot* r = &s->r;
  tdcr_status st;
  const char* text;
  const tdcr_ynode *v, *nu, *G;
  if ((st = tdcr_ymap_check_keys(root, TOP_KEYS, err, err_sz))) return st;
  if ((v = tdcr_ynode_get(root, "name")) && (st = tdcr_ynode_string(v, &text, err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(root, "description")) && (st = tdcr_ynode_string(v, &text, err, err_sz)))
    return st;
  if ((st = model_ymap_sub(root, "robot", 1, ROBOT_KEYS, m, err, err_sz))) return st;
  if ((st = model_ymap_physical(*m, "length", 1, &MODEL_Q_LENGTH, &r->length, err, err_sz)) ||
      (st = model_ymap_int(*m, "disks", 1, 1, TDCR_MAX_DISKS, &r->n_disk, err, err_sz)) ||
      (st = model_ymap_physical(*m, "youngs_modulus", 1, &MODEL_Q_MODULUS, &r->youngs, err,
                                err_sz)) ||
      (st = model_ymap_one_of(*m, "poisson_ratio", "shear_modulus", 1, &nu, &G, err, err_sz)))
    return st;
  if (nu) {
    static const tdcr_yrange NU = {0.0, 0.5, TDCR_YOPEN_HI};
    double p = 0.0;
    if ((st = tdcr_ynode_double(nu, &NU, &p, err, err_sz))) return st;
    r->shear = r->youngs / (2.0 * (1.0 + p));
  } else if ((st = model_physical(G, &MODEL_Q_MODULUS, &r->shear, err, err_sz))) {
    return st;
  }
  return TDCR_OK;
}

/* central_backbone and passive_backbones */
static tdcr_status parse_backbones(const tdcr_ynode* m, spec* s, char* err, size_t err_sz) {
  static const double DEFAULT_DEG[] = {60.0, 180.0, 300.0};
  tdcr_robot* r = &s->r;
  tdcr_status st;
  const tdcr_ynode *c, *b, *in;
  if ((st = model_ymap_sub(m, "central_backbone", 1, CENTRAL_KEYS, &c, err, err_sz)) ||
      (st = model_ymap_physical(c, "radius", 1, &MODEL_Q_ROD_RADIUS, &r->r_central, err, err_sz)) ||
      (st = model_ymap_physical(c, "inner_radius", 0, &MODEL_Q_INNER_RADIUS, &r->r_central_in, err,
                                err_sz)))
    return st;
  if ((in = tdcr_ynode_get(c, "inner_radius")) && r->r_central_in >= r->r_central)
    return tdcr_ynode_error(in, TDCR_EINVAL, err, err_sz,
                            "%s: expected a number less than radius (%g m), got %s",
                            tdcr_ynode_path(in), r->r_central, tdcr_ynode_text(in));
  if ((st = model_ymap_sub(m, "passive_backbones", 1, BACKBONE_KEYS, &b, err, err_sz)) ||
      (st =
           model_ymap_physical(b, "radius", 1, &MODEL_Q_ROD_RADIUS, &r->r_backbone, err, err_sz)) ||
      (st = model_ymap_physical(b, "pitch_radius", 1, &MODEL_Q_PITCH, &r->pitch_backbone, err,
                                err_sz)))
    return st;
  /* a central rod as wide as the pitch radius: most likely one value in mm */
  if (r->r_central + r->r_backbone >= r->pitch_backbone)
    return tdcr_ynode_error(tdcr_ynode_get(b, "pitch_radius"), TDCR_EINVAL, err, err_sz,
                            "%s: the passive rods (radius %g m at pitch radius %g m) overlap the "
                            "central rod (radius %g m); is one of the radii in mm?",
                            tdcr_ynode_path(tdcr_ynode_get(b, "pitch_radius")), r->r_backbone,
                            r->pitch_backbone, r->r_central);
  return read_angles(b, "angles_deg", TDCR_MAX_BACKBONES, DEFAULT_DEG, 3, r->backbone_angle,
                     &r->n_backbone, err, err_sz);
}

/* tendons: one end_disk for all or one per tendon; pretension in N or g */
static tdcr_status parse_tendons(const tdcr_ynode* m, spec* s, char* err, size_t err_sz) {
  static const double DEFAULT_DEG[] = {0.0, 120.0, 240.0};
  static const tdcr_yrange FRICTION = {0.0, 2.0, 0};
  tdcr_robot* r = &s->r;
  tdcr_status st;
  const tdcr_ynode *t, *end, *pn, *pg;
  if ((st = model_ymap_sub(m, "tendons", 1, TENDON_KEYS, &t, err, err_sz)) ||
      (st = model_ymap_physical(t, "pitch_radius", 1, &MODEL_Q_PITCH, &r->pitch_tendon, err,
                                err_sz)) ||
      (st = read_angles(t, "angles_deg", TDCR_MAX_TENDONS, DEFAULT_DEG, 3, r->tendon_angle,
                        &r->n_tendon, err, err_sz)) ||
      (st = model_ymap_double(t, "friction", 0, &FRICTION, &r->friction, err, err_sz)) ||
      (st = model_ymap_one_of(t, "pretension", "pretension_g", 0, &pn, &pg, err, err_sz)))
    return st;
  if (r->pitch_tendon <= r->r_central)
    return tdcr_ynode_error(tdcr_ynode_get(t, "pitch_radius"), TDCR_EINVAL, err, err_sz,
                            "%s: the tendon holes (pitch radius %g m) lie inside the central rod "
                            "(radius %g m); is one of the radii in mm?",
                            tdcr_ynode_path(tdcr_ynode_get(t, "pitch_radius")), r->pitch_tendon,
                            r->r_central);
  if (pn && (st = model_physical(pn, &MODEL_Q_FORCE, &r->pretension, err, err_sz))) return st;
  if (pg) {
    if ((st = tdcr_ynode_double(pg, &NONNEG, &r->pretension, err, err_sz))) return st;
    r->pretension *= MODEL_G0 / 1000.0;
    if (r->pretension > MODEL_Q_FORCE.range.hi)
      return tdcr_ynode_error(pg, TDCR_EINVAL, err, err_sz,
                              "%s: %s g is outside the plausible range [0, %g] N of a pretension",
                              tdcr_ynode_path(pg), tdcr_ynode_text(pg), MODEL_Q_FORCE.range.hi);
  }
  int n = r->n_disk;
  for (int k = 0; k < r->n_tendon; k++) r->tendon_end[k] = n;
  if (!(end = tdcr_ynode_get(t, "end_disk"))) return TDCR_OK;
  if (tdcr_ynode_kind(end) == TDCR_YSEQUENCE)
    return tdcr_ynode_ints(end, r->n_tendon, r->n_tendon, 1, n, r->tendon_end, NULL, err, err_sz);
  if ((st = tdcr_ynode_int(end, 1, n, &r->tendon_end[0], err, err_sz))) return st;
  for (int k = 1; k < r->n_tendon; k++) r->tendon_end[k] = r->tendon_end[0];
  return TDCR_OK;
}

/* locks: disks strictly ascending in 0..n, mass, holding moment */
static tdcr_status parse_locks(const tdcr_ynode* m, spec* s, char* err, size_t err_sz) {
  tdcr_robot* r = &s->r;
  tdcr_status st;
  const tdcr_ynode *l, *d;
  if ((st = model_ymap_sub(m, "locks", 1, LOCK_KEYS, &l, err, err_sz))) return st;
  if (!(d = tdcr_ynode_get(l, "disks"))) return tdcr_ymap_missing(l, "disks", err, err_sz);
  if ((st = tdcr_ynode_ints(d, 1, TDCR_MAX_LOCKS, 0, r->n_disk, r->lock_disk, &r->n_lock, err,
                            err_sz)))
    return st;
  for (int k = 1; k < r->n_lock; k++) {
    const tdcr_ynode* v = tdcr_ynode_item(d, k);
    if (r->lock_disk[k] == r->lock_disk[k - 1])
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: duplicate lock disk %d",
                              tdcr_ynode_path(v), r->lock_disk[k]);
    if (r->lock_disk[k] < r->lock_disk[k - 1])
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                              "%s: lock disks must be in ascending order (%d after %d)",
                              tdcr_ynode_path(v), r->lock_disk[k], r->lock_disk[k - 1]);
  }
  if ((st = model_ymap_physical(l, "mass", 0, &MODEL_Q_MASS, &r->lock_mass, err, err_sz)) ||
      (st = model_ymap_physical(l, "holding_moment", 0, &MODEL_Q_MOMENT, &r->holding_moment, err,
                                err_sz)))
    return st;
  return TDCR_OK;
}

/* disk_mass (one value or one per disk 1..n) and disk_radius */
static tdcr_status parse_disks(const tdcr_ynode* m, spec* s, char* err, size_t err_sz) {
  tdcr_robot* r = &s->r;
  tdcr_status st;
  const tdcr_ynode* v;
  int n = r->n_disk;
  if ((v = tdcr_ynode_get(m, "disk_mass"))) {
    if (tdcr_ynode_kind(v) == TDCR_YSEQUENCE) {
      if ((st = model_physicals(v, n, n, &MODEL_Q_MASS, &s->disk_mass[1], NULL, err, err_sz)))
        return st;
    } else {
      if ((st = model_physical(v, &MODEL_Q_MASS, &s->disk_mass[1], err, err_sz))) return st;
      for (int j = 2; j <= n; j++) s->disk_mass[j] = s->disk_mass[1];
    }
  }
  double pitch = fmax(r->pitch_tendon, r->pitch_backbone);
  r->disk_radius = pitch + DEFAULT_DISK_MARGIN;
  if ((st = model_ymap_physical(m, "disk_radius", 0, &MODEL_Q_PITCH, &r->disk_radius, err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(m, "disk_radius")) && r->disk_radius <= pitch)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                            "%s: expected a number greater than the pitch radii (%g m), got %s",
                            tdcr_ynode_path(v), pitch, tdcr_ynode_text(v));
  return TDCR_OK;
}

/* The robot of a document, finalized, on the heap; NULL with a message. */
static tdcr_robot* robot_from_doc(const tdcr_ydoc* doc, char* err, size_t err_sz) {
  spec* s = calloc(1, sizeof *s);
  tdcr_robot* r = NULL;
  const tdcr_ynode* m;
  char msg[512];
  if (!s) {
    model_errf(TDCR_ENOMEM, err, err_sz, "%s: out of memory", tdcr_ydoc_name(doc));
    goto fail;
  }
  s->r.disk_mass = s->disk_mass;
  s->r.tendon_angle = s->tendon_angle;
  s->r.tendon_end = s->tendon_end;
  s->r.backbone_angle = s->backbone_angle;
  s->r.lock_disk = s->lock_disk;
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  if (parse_main(root, s, &m, err, err_sz) || parse_backbones(m, s, err, err_sz) ||
      parse_tendons(m, s, err, err_sz) || parse_locks(m, s, err, err_sz) ||
      parse_disks(m, s, err, err_sz))
    goto fail;
  /* every value was checked at its node: this only derives the stiffnesses */
  if (tdcr_robot_finalize(&s->r, msg, sizeof msg)) {
    model_errf(TDCR_EINVAL, err, err_sz, "%s: %s", tdcr_ydoc_name(doc), msg);
    goto fail;
  }
  if (!(r = tdcr_robot_copy(&s->r))) {
    model_errf(TDCR_ENOMEM, err, err_sz, "%s: out of memory", tdcr_ydoc_name(doc));
    goto fail;
  }
  free(s);
  return r;
fail:
  free(s);
  return NULL;
}

tdcr_robot* tdcr_robot_load(const char* path, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_robot* r = NULL;
  if (tdcr_ydoc_load(path, &doc, err, err_sz)) goto fail;
  if (!(r = robot_from_doc(doc, err, err_sz))) goto fail;
  if (!(r->path = model_strdup(path))) {
    model_errf(TDCR_ENOMEM, err, err_sz, "%s: out of memory", path);
    goto fail;
  }
  tdcr_ydoc_destroy(doc);
  return r;
fail:
  tdcr_robot_destroy(r);
  tdcr_ydoc_destroy(doc);
  return NULL;
}

tdcr_robot* tdcr_robot_load_string(const char* yaml, const char* name, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_robot* r = NULL;
  if (!tdcr_ydoc_load_string(yaml, name, &doc, err, err_sz)) r = robot_from_doc(doc, err, err_sz);
  tdcr_ydoc_destroy(doc);
  return r;
}
