/* measure_io.c: reading measurements files (configs/measurements/README.md).
 *
 * A file names its robot (relative to the file), an optional gravity, the
 * readings and an optional calibration block. Each reading's steps are read
 * by the model's own step reader (tdcr_steps_read), so they are exactly a
 * sequence file's steps, checked against the reading's robot while the node
 * positions are known; every error is "FILE:LINE:COL: message". A reading
 * may name a robot of its own (robot:, e.g. the paper's second prototype);
 * the calibration fits the same material to every robot. Measured disks
 * are kept in ascending order, each at most once.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calibrate_internal.h"
#include "tdcr_calibrate.h"

static const char* const TOP_KEYS[] = {"name",     "description", "robot", "gravity",
                                       "readings", "calibration", NULL};
static const char* const READING_KEYS[] = {"label", "robot", "steps", "measured", NULL};
static const char* const POINT_KEYS[] = {"disk", "position", NULL};
static const char* const CALIB_KEYS[] = {"parameters", "objective", "train",
                                         "seed",       "algorithm", NULL};

void tdcr_measurements_destroy(tdcr_measurements* m) {
  if (!m) return;
  for (int i = 0; i < m->n_robot; i++) {
    tdcr_robot_destroy(m->robot[i]);
    free(m->robot_paths[i]);
  }
  free(m->reading);
  free(m->robot_path);
  free(m->path);
  free(m);
}

/* ------------------------------------------------------------ robots */

/* The robot named by node v (a path relative to the file), loaded once;
 * *index gets its slot in m->robot. */
static tdcr_status robot_at(const tdcr_ydoc* doc, const tdcr_ynode* v, tdcr_measurements* m,
                            int* index, char* err, size_t err_sz) {
  const char* text;
  char msg[512];
  tdcr_status s = tdcr_ynode_string(v, &text, err, err_sz);
  if (s) return s;
  if (!*text)
    return tdcr_ynode_error(v, TDCR_EPARSE, err, err_sz, "%s: expected a file path",
                            tdcr_ynode_path(v));
  char* path = tdcr_path_resolve(tdcr_ydoc_name(doc), text);
  if (!path) return tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "out of memory");
  for (int i = 0; i < m->n_robot; i++)
    if (strcmp(m->robot_paths[i], path) == 0) {
      free(path);
      *index = i;
      return TDCR_OK;
    }
  if (m->n_robot == TDCR_MEAS_MAX_ROBOTS) {
    free(path);
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: at most %d different robots",
                            tdcr_ynode_path(v), TDCR_MEAS_MAX_ROBOTS);
  }
  tdcr_robot* r = tdcr_robot_load(path, msg, sizeof msg);
  if (!r) {
    free(path);
    return tdcr_ynode_error(v, TDCR_EPARSE, err, err_sz, "%s: %s", tdcr_ynode_path(v), msg);
  }
  m->robot[m->n_robot] = r;
  m->robot_paths[m->n_robot] = path;
  *index = m->n_robot++;
  return TDCR_OK;
}

/* ------------------------------------------------------------ readings */

static tdcr_status parse_points(const tdcr_ynode* v, const tdcr_robot* r, tdcr_reading* rd,
                                char* err, size_t err_sz) {
  tdcr_status s = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz);
  if (s) return s;
  int n = tdcr_ynode_size(v);
  if (n < 1 || n > TDCR_MEAS_MAX_POINTS)
    return tdcr_ynode_error(v, TDCR_EINVAL, err, err_sz, "%s: expected 1 to %d measured disks",
                            tdcr_ynode_path(v), TDCR_MEAS_MAX_POINTS);
  for (int i = 0; i < n; i++) {
    const tdcr_ynode* p = tdcr_ynode_item(v, i);
    const tdcr_ynode* pos;
    tdcr_meas_point pt;
    if ((s = tdcr_ymap_check_keys(p, POINT_KEYS, err, err_sz))) return s;
    const tdcr_ynode* d = tdcr_ynode_get(p, "disk");
    if (!d) return tdcr_ymap_missing(p, "disk", err, err_sz);
    if ((s = tdcr_ynode_int(d, 0, r->n_disk, &pt.disk, err, err_sz))) return s;
    if (!(pos = tdcr_ynode_get(p, "position")))
      return tdcr_ymap_missing(p, "position", err, err_sz);
    if ((s = tdcr_ynode_quantities(pos, 3, 3, &tdcr_yq_position, pt.position, NULL, err, err_sz)))
      return s;
    int j = rd->n_point;
    for (int k = 0; k < rd->n_point; k++)
      if (rd->point[k].disk == pt.disk)
        return tdcr_ynode_error(d, TDCR_EINVAL, err, err_sz, "%s: disk %d is measured twice",
                                tdcr_ynode_path(d), pt.disk);
    while (j > 0 && rd->point[j - 1].disk > pt.disk) { /* keep them ascending */
      rd->point[j] = rd->point[j - 1];
      j--;
    }
    rd->point[j] = pt;
    rd->n_point++;
  }
  return TDCR_OK;
}

static tdcr_status parse_reading(const tdcr_ydoc* doc, const tdcr_ynode* v, int k,
                                 tdcr_measurements* m, char* err, size_t err_sz) {
  tdcr_reading* rd = &m->reading[k];
  const tdcr_ynode *w, *steps, *meas;
  const char* text;
  tdcr_status s;
  memset(rd, 0, sizeof *rd);
  rd->line = tdcr_ynode_line(v);
  if ((s = tdcr_ymap_check_keys(v, READING_KEYS, err, err_sz))) return s;
  snprintf(rd->label, sizeof rd->label, "reading%d", k + 1);
  if ((w = tdcr_ynode_get(v, "label"))) {
    if ((s = tdcr_ynode_string(w, &text, err, err_sz))) return s;
    if (!*text || strlen(text) >= sizeof rd->label)
      return tdcr_ynode_error(w, TDCR_EINVAL, err, err_sz, "%s: expected 1 to %d characters",
                              tdcr_ynode_path(w), (int)sizeof rd->label - 1);
    memcpy(rd->label, text, strlen(text) + 1);
  }
  if ((w = tdcr_ynode_get(v, "robot")) && (s = robot_at(doc, w, m, &rd->robot, err, err_sz)))
    return s;
  const tdcr_robot* r = m->robot[rd->robot];
  if (!(steps = tdcr_ynode_get(v, "steps"))) return tdcr_ymap_missing(v, "steps", err, err_sz);
  if ((s = tdcr_steps_read(steps, r, m->gravity, rd->step, TDCR_MEAS_MAX_STEPS, &rd->n_step, err,
                           err_sz)))
    return s;
  if (!(meas = tdcr_ynode_get(v, "measured"))) return tdcr_ymap_missing(v, "measured", err, err_sz);
  return parse_points(meas, r, rd, err, err_sz);
}

/* ------------------------------------------------------------ calibration */

static tdcr_status parse_params(const tdcr_ynode* v, int* params, char* err, size_t err_sz) {
  static const char* const NAMES[] = {"youngs_modulus", "base_rotation", "friction", "pretension"};
  static const int BITS[] = {TDCR_CAL_YOUNGS, TDCR_CAL_ROTATION, TDCR_CAL_FRICTION,
                             TDCR_CAL_PRETENSION};
  tdcr_status s = tdcr_ynode_expect(v, TDCR_YSEQUENCE, err, err_sz);
  if (s) return s;
  *params = 0;
  for (int i = 0; i < tdcr_ynode_size(v); i++) {
    const tdcr_ynode* p = tdcr_ynode_item(v, i);
    const char* text;
    int bit = 0;
    if ((s = tdcr_ynode_string(p, &text, err, err_sz))) return s;
    for (int k = 0; k < 4; k++)
      if (strcmp(text, NAMES[k]) == 0) bit = BITS[k];
    if (!bit)
      return tdcr_ynode_error(p, TDCR_EPARSE, err, err_sz,
                              "%s: unknown parameter '%s' (allowed: youngs_modulus, "
                              "base_rotation, friction, pretension)",
                              tdcr_ynode_path(p), text);
    if (*params & bit)
      return tdcr_ynode_error(p, TDCR_EPARSE, err, err_sz, "%s: '%s' is given twice",
                              tdcr_ynode_path(p), text);
    *params |= bit;
  }
  return TDCR_OK;
}

/* value of v among names[0..n-1]: its index into *out */
static tdcr_status parse_choice(const tdcr_ynode* v, const char* const* names, int n, int* out,
                                char* err, size_t err_sz) {
  const char* text;
  tdcr_status s = tdcr_ynode_string(v, &text, err, err_sz);
  if (s) return s;
  for (int k = 0; k < n; k++)
    if (strcmp(text, names[k]) == 0) {
      *out = k;
      return TDCR_OK;
    }
  return tdcr_ynode_error(v, TDCR_EPARSE, err, err_sz, "%s: expected %s or %s, got \"%s\"",
                          tdcr_ynode_path(v), names[0], names[1], text);
}

static tdcr_status parse_calibration(const tdcr_ynode* root, tdcr_measurements* m, char* err,
                                     size_t err_sz) {
  static const char* const OBJECTIVES[] = {"tip", "disks"};
  static const char* const ALGORITHMS[] = {"neldermead", "lm"};
  tdcr_calib_opts* o = &m->calib;
  const tdcr_ynode *c = tdcr_ynode_get(root, "calibration"), *v;
  tdcr_status s;
  int k;
  if (!c) return TDCR_OK;
  if ((s = tdcr_ymap_check_keys(c, CALIB_KEYS, err, err_sz))) return s;
  if ((v = tdcr_ynode_get(c, "parameters")) && (s = parse_params(v, &o->params, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(c, "objective"))) {
    if ((s = parse_choice(v, OBJECTIVES, 2, &k, err, err_sz))) return s;
    o->objective = (tdcr_cal_objective)k;
  }
  if ((v = tdcr_ynode_get(c, "algorithm"))) {
    if ((s = parse_choice(v, ALGORITHMS, 2, &k, err, err_sz))) return s;
    o->algorithm = (tdcr_cal_algorithm)k;
  }
  if ((v = tdcr_ynode_get(c, "seed"))) {
    if ((s = tdcr_ynode_int(v, 0, INT_MAX, &k, err, err_sz))) return s;
    o->seed = (unsigned long)k;
  }
  if ((v = tdcr_ynode_get(c, "train"))) {
    const char* t = tdcr_ynode_text(v);
    if (t && !tdcr_ynode_quoted(v) && strcmp(t, "all") == 0) {
      o->train = -1;
    } else {
      if ((s = tdcr_ynode_int(v, 1, m->n_reading, &o->train, err, err_sz))) return s;
    }
  }
  return TDCR_OK;
}

/* ------------------------------------------------------------ document */

static tdcr_status parse_doc(const tdcr_ydoc* doc, tdcr_measurements* m, char* err, size_t err_sz) {
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  const tdcr_ynode *v, *list;
  const char* text;
  tdcr_status s;
  int index;
  if ((s = tdcr_ymap_check_keys(root, TOP_KEYS, err, err_sz))) return s;
  if ((v = tdcr_ynode_get(root, "name")) && (s = tdcr_ynode_string(v, &text, err, err_sz)))
    return s;
  if ((v = tdcr_ynode_get(root, "description")) && (s = tdcr_ynode_string(v, &text, err, err_sz)))
    return s;
  if (!(v = tdcr_ynode_get(root, "robot"))) return tdcr_ymap_missing(root, "robot", err, err_sz);
  m->robot_line = tdcr_ynode_line(v);
  m->robot_col = tdcr_ynode_col(v);
  if ((s = robot_at(doc, v, m, &index, err, err_sz))) return s;
  if (!(m->robot_path = tdcr_strdup(m->robot_paths[0])))
    return tdcr_ynode_error(v, TDCR_ENOMEM, err, err_sz, "out of memory");
  if ((v = tdcr_ynode_get(root, "gravity")) &&
      (s = tdcr_ynode_quantities(v, 3, 3, &tdcr_yq_gravity, m->gravity, NULL, err, err_sz)))
    return s;
  if (!(list = tdcr_ynode_get(root, "readings")))
    return tdcr_ymap_missing(root, "readings", err, err_sz);
  if ((s = tdcr_ynode_expect(list, TDCR_YSEQUENCE, err, err_sz))) return s;
  if (tdcr_ynode_size(list) == 0)
    return tdcr_ynode_error(list, TDCR_EINVAL, err, err_sz, "readings: expected at least one");
  if (!(m->reading = calloc((size_t)tdcr_ynode_size(list), sizeof *m->reading)))
    return tdcr_ynode_error(list, TDCR_ENOMEM, err, err_sz, "out of memory");
  for (int k = 0; k < tdcr_ynode_size(list); k++) {
    if ((s = parse_reading(doc, tdcr_ynode_item(list, k), k, m, err, err_sz))) return s;
    m->n_reading++;
  }
  return parse_calibration(root, m, err, err_sz);
}

static tdcr_measurements* from_doc(const tdcr_ydoc* doc, char* err, size_t err_sz) {
  tdcr_measurements* m = calloc(1, sizeof *m);
  if (!m) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: out of memory", tdcr_ydoc_name(doc));
    return NULL;
  }
  tdcr_calib_opts_default(&m->calib);
  if (parse_doc(doc, m, err, err_sz)) {
    tdcr_measurements_destroy(m);
    return NULL;
  }
  return m;
}

tdcr_measurements* tdcr_measurements_load(const char* path, char* err, size_t err_sz) {
  return tdcr_measurements_load_limited(path, NULL, err, err_sz);
}

tdcr_measurements* tdcr_measurements_load_limited(const char* path, const tdcr_input_limits* lim,
                                                  char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_measurements* m = NULL;
  tdcr_yopts o;
  tdcr_yopts_from_limits(lim, &o);
  if (tdcr_ydoc_load_opts(path, &o, &doc, err, err_sz)) goto fail;
  if (!(m = from_doc(doc, err, err_sz))) goto fail;
  if (!(m->path = tdcr_strdup(path))) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: out of memory", path);
    goto fail;
  }
  tdcr_ydoc_destroy(doc);
  return m;
fail:
  tdcr_measurements_destroy(m);
  tdcr_ydoc_destroy(doc);
  return NULL;
}

tdcr_measurements* tdcr_measurements_load_string(const char* yaml, const char* name, char* err,
                                                 size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_measurements* m = NULL;
  if (!tdcr_ydoc_load_string(yaml, name, &doc, err, err_sz)) m = from_doc(doc, err, err_sz);
  tdcr_ydoc_destroy(doc);
  return m;
}
