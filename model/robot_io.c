/* robot_io.c: the robot YAML reader (the description's lifecycle is in
 * robot.c).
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

#include "tdcr_yaml.h"
#include "yaml_internal.h"

static const tdcr_yrange NONNEG = {0.0, HUGE_VAL, 0};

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
                                         "formulation",
                                         "base_rotation_deg",
                                         "material",
                                         "disk_thickness",
                                         NULL};
static const char* const CENTRAL_KEYS[] = {"radius", "inner_radius", NULL};
static const char* const BACKBONE_KEYS[] = {"radius", "pitch_radius", "angles_deg", NULL};
static const char* const TENDON_KEYS[] = {"pitch_radius",    "angles_deg", "end_disk",
                                          "friction",        "pretension", "pretension_g",
                                          "axial_stiffness", NULL};
static const char* const LOCK_KEYS[] = {
    "disks", "mass", "holding_moment", "model", "clamp_stiffness", "torsion_rigidity", NULL};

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

/* robot.formulation: paper (default) | base-cut (tdcr_formulation) */
static tdcr_status parse_formulation(const tdcr_ynode* m, tdcr_robot* r, char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(m, "formulation");
  const char* text;
  tdcr_status st;
  r->formulation = TDCR_FORM_PAPER;
  if (!v) return TDCR_OK;
  if ((st = tdcr_ynode_string(v, &text, err, err_sz))) return st;
  if (!strcmp(text, "paper")) return TDCR_OK;
  if (!strcmp(text, "base-cut")) {
    r->formulation = TDCR_FORM_BASE_CUT;
    return TDCR_OK;
  }
  return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: expected paper or base-cut, got %s",
                          tdcr_ynode_path(v), text);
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
  /* written by `lockplan calibrate -o`; applied to measured data only */
  if ((v = tdcr_ynode_get(*m, "base_rotation_deg"))) {
    static const tdcr_yrange ANGLE = {-180.0, 180.0, 0};
    if ((st = tdcr_ynode_doubles(v, 3, 3, &ANGLE, r->base_rotation, NULL, err, err_sz))) return st;
    for (int k = 0; k < 3; k++) r->base_rotation[k] *= MODEL_PI / 180.0;
  }
  return parse_formulation(*m, r, err, err_sz);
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
      (st = model_ymap_physical(t, "axial_stiffness", 0, &MODEL_Q_TENDON_EA, &r->tendon_stiffness,
                                err, err_sz)) ||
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

/* locks.model: rigid (default) | elastic, and the elastic model's
 * clamp_stiffness and torsion_rigidity (refused with the rigid model, where
 * they would be silently ignored) */
static tdcr_status parse_lock_model(const tdcr_ynode* l, tdcr_robot* r, char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(l, "model");
  const char* text = "rigid";
  tdcr_status st;
  if (v && (st = tdcr_ynode_string(v, &text, err, err_sz))) return st;
  if (!strcmp(text, "elastic"))
    r->lock_model = TDCR_LOCK_ELASTIC;
  else if (strcmp(text, "rigid") != 0)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: expected rigid or elastic, got %s",
                            tdcr_ynode_path(v), text);
  static const char* const ELASTIC_ONLY[] = {"clamp_stiffness", "torsion_rigidity"};
  for (int i = 0; i < 2; i++) {
    const tdcr_ynode* e = tdcr_ynode_get(l, ELASTIC_ONLY[i]);
    if (e && r->lock_model != TDCR_LOCK_ELASTIC)
      return tdcr_ynode_error(e, TDCR_EINVAL, err, err_sz,
                              "%s: only used with locks.model: elastic", tdcr_ynode_path(e));
  }
  if ((st = model_ymap_physical(l, "clamp_stiffness", 0, &MODEL_Q_CLAMP, &r->clamp_stiffness, err,
                                err_sz)) ||
      (st = model_ymap_physical(l, "torsion_rigidity", 0, &MODEL_Q_RIGIDITY, &r->torsion_rigidity,
                                err, err_sz)))
    return st;
  return TDCR_OK;
}

/* locks: disks strictly ascending in 0..n, mass, holding moment, model */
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
  return parse_lock_model(l, r, err, err_sz);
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
  r->disk_radius = pitch + MODEL_DISK_MARGIN;
  if ((st = model_ymap_physical(m, "disk_radius", 0, &MODEL_Q_PITCH, &r->disk_radius, err, err_sz)))
    return st;
  if ((v = tdcr_ynode_get(m, "disk_radius")) && r->disk_radius <= pitch)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                            "%s: expected a number greater than the pitch radii (%g m), got %s",
                            tdcr_ynode_path(v), pitch, tdcr_ynode_text(v));
  return TDCR_OK;
}

/* material: a name (nitinol, spring_steel) or a mapping {name:, strain_limit:}
 * whose limit overrides the named material's (docs/validity.md); and
 * disk_thickness: (m). */
static tdcr_status parse_material(const tdcr_ynode* m, spec* s, char* err, size_t err_sz) {
  static const char* const KEYS[] = {"name", "strain_limit", NULL};
  static const tdcr_yrange STRAIN = {0.0, 0.2, TDCR_YOPEN_LO};
  tdcr_robot* r = &s->r;
  tdcr_status st;
  const tdcr_ynode *v = tdcr_ynode_get(m, "material"), *name = v, *limit = NULL;
  snprintf(r->material, sizeof r->material, "nitinol");
  r->strain_limit = TDCR_STRAIN_NITINOL;
  if (v && tdcr_ynode_kind(v) == TDCR_YMAPPING) {
    if ((st = tdcr_ymap_check_keys(v, KEYS, err, err_sz))) return st;
    name = tdcr_ynode_get(v, "name");
    limit = tdcr_ynode_get(v, "strain_limit");
    if (!name && !limit)
      return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                              "%s: expected name: and/or strain_limit:", tdcr_ynode_path(v));
    if (!name) snprintf(r->material, sizeof r->material, "custom");
  }
  if (name) {
    const char* text;
    if ((st = tdcr_ynode_string(name, &text, err, err_sz))) return st;
    if (!strcmp(text, "nitinol")) {
      r->strain_limit = TDCR_STRAIN_NITINOL;
    } else if (!strcmp(text, "spring_steel")) {
      r->strain_limit = TDCR_STRAIN_SPRING_STEEL;
    } else {
      return tdcr_ynode_error(name, TDCR_EINVAL, err, err_sz,
                              "%s: expected nitinol or spring_steel (or {strain_limit: X}), got %s",
                              tdcr_ynode_path(name), text);
    }
    snprintf(r->material, sizeof r->material, "%s", text);
  }
  if (limit && (st = tdcr_ynode_double(limit, &STRAIN, &r->strain_limit, err, err_sz))) return st;
  if ((st = model_ymap_physical(m, "disk_thickness", 0, &MODEL_Q_PITCH, &r->disk_thickness, err,
                                err_sz)))
    return st;
  if ((v = tdcr_ynode_get(m, "disk_thickness")) && r->disk_thickness >= r->length / r->n_disk)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz,
                            "%s: expected less than the disk spacing length/disks (%g m), got %s",
                            tdcr_ynode_path(v), r->length / r->n_disk, tdcr_ynode_text(v));
  return TDCR_OK;
}

/* The robot of a document, finalized, on the heap; NULL with a message. */
/* root: a robot file's mapping (robot:, name, description); name: the
 * document's, for messages without a node */
static tdcr_robot* robot_from_node(const tdcr_ynode* root, const char* name, char* err,
                                   size_t err_sz) {
  spec* s = calloc(1, sizeof *s);
  tdcr_robot* r = NULL;
  const tdcr_ynode* m;
  char msg[512];
  if (!s) {
    tdcr_errf(TDCR_ENOMEM, err, err_sz, "%s: out of memory", name);
    goto fail;
  }
  s->r.disk_mass = s->disk_mass;
  s->r.tendon_angle = s->tendon_angle;
  s->r.tendon_end = s->tendon_end;
  s->r.backbone_angle = s->backbone_angle;
  s->r.lock_disk = s->lock_disk;
  if (parse_main(root, s, &m, err, err_sz) || parse_backbones(m, s, err, err_sz) ||
      parse_tendons(m, s, err, err_sz) || parse_locks(m, s, err, err_sz) ||
      parse_disks(m, s, err, err_sz) || parse_material(m, s, err, err_sz))
    goto fail;
  /* every value was checked at its node: this only derives the stiffnesses */
  if (tdcr_robot_finalize(&s->r, msg, sizeof msg)) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: %s", name, msg);
    goto fail;
  }
  if (!(r = tdcr_robot_copy(&s->r))) {
    tdcr_errf(TDCR_ENOMEM, err, err_sz, "%s: out of memory", name);
    goto fail;
  }
  free(s);
  return r;
fail:
  free(s);
  return NULL;
}

static tdcr_robot* robot_from_doc(const tdcr_ydoc* doc, char* err, size_t err_sz) {
  return robot_from_node(tdcr_ydoc_root(doc), tdcr_ydoc_name(doc), err, err_sz);
}

tdcr_robot* tdcr_robot_from_ynode(const tdcr_ynode* root, const char* name, char* err,
                                  size_t err_sz) {
  if (tdcr_ynode_expect(root, TDCR_YMAPPING, err, err_sz)) return NULL;
  return robot_from_node(root, name ? name : "<string>", err, err_sz);
}

tdcr_robot* tdcr_robot_load(const char* path, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_robot* r = NULL;
  if (tdcr_ydoc_load(path, &doc, err, err_sz)) goto fail;
  if (!(r = robot_from_doc(doc, err, err_sz))) goto fail;
  if (!(r->path = tdcr_strdup(path))) {
    tdcr_errf(TDCR_ENOMEM, err, err_sz, "%s: out of memory", path);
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
