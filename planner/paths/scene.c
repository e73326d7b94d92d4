/* scene.c: the path planner's scene (obstacles, a clearance margin and a
 * tip workspace, read from a goal or sequence file) and the clearance of
 * the robot body.
 *
 * The body is the polyline of disk centres 0..n, each chord a capsule of
 * radius disk_radius + s_j, where s_j = kappa_j l_j^2 / 8 bounds the gap
 * between the chord and the arc of subsegment j (the sagitta
 * (1 - cos(kappa l / 2)) / kappa, written without dividing by kappa). The
 * clearance of a capsule is the distance from its segment to the obstacle
 * minus its radius: exact for a sphere; for a box or a finite cylinder the
 * distance from a point on the segment to the convex solid is a convex
 * function of the point's parameter, minimised by golden-section search.
 * Everything is in the base frame, in metres.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "paths_internal.h"

/* Plausible scene geometry (configs/goals/README.md): within the 10 m of
 * the longest plausible robot, so a scene written in mm is said to be one. */
#define Q_COORD tdcr_yq_position /* a point of the workspace (model/plausible.c) */
static const tdcr_yquantity Q_SIZE = {{0.0, 10.0, TDCR_YOPEN_LO}, "m", 1e-3, "mm"};

static const char* const KIND_KEYS[] = {"sphere", "box", "cylinder", NULL};
static const char* const SPHERE_KEYS[] = {"center", "radius", NULL};
static const char* const BOX_KEYS[] = {"center", "size", NULL};
static const char* const CYLINDER_KEYS[] = {"center", "radius", "length", "axis", NULL};
static const char* const WORKSPACE_KEYS[] = {"min", "max", NULL};

tdcr_scene* tdcr_scene_create(void) {
  return calloc(1, sizeof(tdcr_scene));
}

void tdcr_scene_destroy(tdcr_scene* s) {
  if (!s) return;
  free(s->obstacle);
  free(s);
}

/* ---------------------------------------------------------------- reading */

/* map.key as n numbers of quantity q; absent is an error */
static tdcr_status vec_key(const tdcr_ynode* map, const char* key, int n, const tdcr_yquantity* q,
                           double* out, char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(map, key);
  if (!v) return tdcr_ymap_missing(map, key, err, err_sz);
  return tdcr_ynode_quantities(v, n, n, q, out, NULL, err, err_sz);
}

static tdcr_status num_key(const tdcr_ynode* map, const char* key, double* out, char* err,
                           size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(map, key);
  if (!v) return tdcr_ymap_missing(map, key, err, err_sz);
  return tdcr_ynode_quantity(v, &Q_SIZE, out, err, err_sz);
}

static tdcr_status parse_cylinder(const tdcr_ynode* m, tdcr_obstacle* o, char* err, size_t err_sz) {
  tdcr_status s;
  const tdcr_ynode* ax = tdcr_ynode_get(m, "axis");
  o->axis[2] = 1.0;
  if ((s = num_key(m, "radius", &o->radius, err, err_sz)) ||
      (s = num_key(m, "length", &o->length, err, err_sz)))
    return s;
  if (ax && (s = tdcr_ynode_doubles(ax, 3, 3, NULL, o->axis, NULL, err, err_sz))) return s;
  double n = tdcr_norm3(o->axis);
  if (!(n > 1e-12))
    return tdcr_ynode_error(ax, TDCR_EINVAL, err, err_sz, "%s: the axis must not be zero",
                            tdcr_ynode_path(ax));
  for (int c = 0; c < 3; c++) o->axis[c] /= n;
  return TDCR_OK;
}

/* one list item {sphere|box|cylinder: {...}} */
static tdcr_status parse_obstacle(const tdcr_ynode* item, tdcr_obstacle* o, char* err,
                                  size_t err_sz) {
  tdcr_status s;
  if ((s = tdcr_ymap_check_keys(item, KIND_KEYS, err, err_sz))) return s;
  if (tdcr_ynode_size(item) != 1)
    return tdcr_ynode_error(
        item, TDCR_EPARSE, err, err_sz,
        "%s: an obstacle is one of sphere:, box: or cylinder:", tdcr_ynode_path(item));
  const char* kind = tdcr_ynode_text(tdcr_ynode_key(item, 0));
  const tdcr_ynode* m = tdcr_ynode_item(item, 0);
  memset(o, 0, sizeof *o);
  o->line = tdcr_ynode_line(item);
  if ((s = tdcr_ynode_expect(m, TDCR_YMAPPING, err, err_sz)) ||
      (s = vec_key(m, "center", 3, &Q_COORD, o->center, err, err_sz)))
    return s;
  if (strcmp(kind, "sphere") == 0) {
    o->kind = TDCR_OBSTACLE_SPHERE;
    if ((s = tdcr_ymap_check_keys(m, SPHERE_KEYS, err, err_sz))) return s;
    return num_key(m, "radius", &o->radius, err, err_sz);
  }
  if (strcmp(kind, "box") == 0) {
    o->kind = TDCR_OBSTACLE_BOX;
    if ((s = tdcr_ymap_check_keys(m, BOX_KEYS, err, err_sz))) return s;
    return vec_key(m, "size", 3, &Q_SIZE, o->size, err, err_sz);
  }
  o->kind = TDCR_OBSTACLE_CYLINDER;
  if ((s = tdcr_ymap_check_keys(m, CYLINDER_KEYS, err, err_sz))) return s;
  return parse_cylinder(m, o, err, err_sz);
}

static tdcr_status parse_workspace(const tdcr_ynode* w, tdcr_scene* sc, char* err, size_t err_sz) {
  tdcr_status s;
  if ((s = tdcr_ymap_check_keys(w, WORKSPACE_KEYS, err, err_sz)) ||
      (s = vec_key(w, "min", 3, &Q_COORD, sc->workspace_min, err, err_sz)) ||
      (s = vec_key(w, "max", 3, &Q_COORD, sc->workspace_max, err, err_sz)))
    return s;
  for (int c = 0; c < 3; c++)
    if (!(sc->workspace_min[c] < sc->workspace_max[c]))
      return tdcr_ynode_error(tdcr_ynode_get(w, "max"), TDCR_EINVAL, err, err_sz,
                              "workspace: max must exceed min in x, y and z");
  sc->has_workspace = 1;
  return TDCR_OK;
}

tdcr_status tdcr_scene_parse(const tdcr_ynode* root, tdcr_scene** out, char* err, size_t err_sz) {
  tdcr_status s = TDCR_OK;
  tdcr_scene* sc = tdcr_scene_create();
  *out = NULL;
  if (!sc) return tdcr_ynode_error(root, TDCR_ENOMEM, err, err_sz, "out of memory");
  /* the file's own loader checks the other top-level keys */
  const tdcr_ynode* obs = tdcr_ynode_get(root, "obstacles");
  const tdcr_ynode* ws = tdcr_ynode_get(root, "workspace");
  const tdcr_ynode* cl = tdcr_ynode_get(root, "clearance");
  /* a margin beyond 0.1 m is no margin for a robot of this size (most
   * likely a value in mm) */
  static const tdcr_yquantity MARGIN = {{0.0, 0.1, 0}, "m", 1e-3, "mm"};
  if (cl && (s = tdcr_ynode_quantity(cl, &MARGIN, &sc->clearance, err, err_sz))) goto fail;
  if (obs && !tdcr_ynode_is_null(obs)) {
    if ((s = tdcr_ynode_expect(obs, TDCR_YSEQUENCE, err, err_sz))) goto fail;
    int n = tdcr_ynode_size(obs);
    if (n > 0 && !(sc->obstacle = calloc((size_t)n, sizeof *sc->obstacle))) {
      s = tdcr_ynode_error(obs, TDCR_ENOMEM, err, err_sz, "out of memory");
      goto fail;
    }
    for (int i = 0; i < n; i++) {
      if ((s = parse_obstacle(tdcr_ynode_item(obs, i), &sc->obstacle[i], err, err_sz))) goto fail;
      sc->n_obstacle++;
    }
  }
  if (ws && (s = parse_workspace(ws, sc, err, err_sz))) goto fail;
  *out = sc;
  return TDCR_OK;
fail:
  tdcr_scene_destroy(sc);
  return s;
}

tdcr_scene* tdcr_scene_load(const char* path, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_scene* sc = NULL;
  if (tdcr_ydoc_load(path, &doc, err, err_sz) == TDCR_OK)
    tdcr_scene_parse(tdcr_ydoc_root(doc), &sc, err, err_sz);
  tdcr_ydoc_destroy(doc);
  return sc;
}

/* ---------------------------------------------------------------- distances */

static double dot3(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* distance from p to the segment a-b; *at gets the parameter of the closest point */
static double point_segment(const double* p, const double* a, const double* b, double* at) {
  double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double ap[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  double ll = dot3(ab, ab), t = ll > 0 ? dot3(ap, ab) / ll : 0.0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  double d[3] = {ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]};
  *at = t;
  return tdcr_norm3(d);
}

/* distance from p to a convex solid (0 inside) */
static double point_solid(const tdcr_obstacle* o, const double* p) {
  double q[3] = {p[0] - o->center[0], p[1] - o->center[1], p[2] - o->center[2]};
  if (o->kind == TDCR_OBSTACLE_BOX) {
    double e[3];
    for (int c = 0; c < 3; c++) {
      double out = fabs(q[c]) - 0.5 * o->size[c];
      e[c] = out > 0 ? out : 0;
    }
    return tdcr_norm3(e);
  }
  double h = dot3(q, o->axis);
  double rad[3] = {q[0] - h * o->axis[0], q[1] - h * o->axis[1], q[2] - h * o->axis[2]};
  double dh = fabs(h) - 0.5 * o->length, dr = tdcr_norm3(rad) - o->radius;
  dh = dh > 0 ? dh : 0;
  dr = dr > 0 ? dr : 0;
  return sqrt(dh * dh + dr * dr);
}

/* distance from the segment a-b to a box or cylinder: golden-section search
 * on the convex f(t) = point_solid(a + t (b - a)), t in [0, 1]; *at gets
 * the t of the minimum */
static double segment_solid(const tdcr_obstacle* o, const double* a, const double* b, double* at) {
  const double g = 0.6180339887498949;
  double lo = 0.0, hi = 1.0, p[3];
#define AT(t)                                                            \
  (p[0] = a[0] + (t) * (b[0] - a[0]), p[1] = a[1] + (t) * (b[1] - a[1]), \
   p[2] = a[2] + (t) * (b[2] - a[2]), point_solid(o, p))
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = AT(x1), f2 = AT(x2);
  /* 40 steps shrink the bracket to 4e-9 of the segment (a 15 mm chord: 6e-11 m) */
  for (int it = 0; it < 40 && f1 > 0 && f2 > 0; it++) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = AT(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = AT(x2);
    }
  }
  double best = f1 < f2 ? f1 : f2, fa = AT(0.0), fb = AT(1.0);
#undef AT
  *at = f1 < f2 ? x1 : x2;
  if (fa < best) {
    best = fa;
    *at = 0.0;
  }
  if (fb < best) {
    best = fb;
    *at = 1.0;
  }
  return best;
}

/* signed distance of one capsule to one obstacle */
static double capsule_clearance(const tdcr_obstacle* o, const double* a, const double* b,
                                double radius, double* at) {
  if (o->kind == TDCR_OBSTACLE_SPHERE)
    return point_segment(o->center, a, b, at) - o->radius - radius;
  return segment_solid(o, a, b, at) - radius;
}

double tdcr_scene_clearance_at(const tdcr_robot* r, const tdcr_data* d, const tdcr_scene* s,
                               int* obstacle, int* disk) {
  double best = HUGE_VAL;
  int which = -1, near = -1;
  for (int j = 1; s && j <= r->n_disk; j++) {
    const double* q = d->q + 3 * (j - 1);
    double kappa = sqrt(q[0] * q[0] + q[1] * q[1]), l = r->seg_length;
    double radius = r->disk_radius + kappa * l * l / 8.0;
    for (int i = 0; i < s->n_obstacle; i++) {
      double t;
      double c =
          capsule_clearance(&s->obstacle[i], d->pos + 3 * (j - 1), d->pos + 3 * j, radius, &t);
      if (c < best) {
        best = c;
        which = i;
        near = t < 0.5 ? j - 1 : j; /* capsule j runs from disk j - 1 to disk j */
      }
    }
  }
  if (obstacle) *obstacle = which;
  if (disk) *disk = near;
  return best;
}

double tdcr_scene_clearance(const tdcr_robot* r, const tdcr_data* d, const tdcr_scene* s,
                            int* obstacle) {
  return tdcr_scene_clearance_at(r, d, s, obstacle, NULL);
}

const char* paths_obstacle_kind_str(tdcr_obstacle_kind k) {
  switch (k) {
    case TDCR_OBSTACLE_SPHERE:
      return "sphere";
    case TDCR_OBSTACLE_BOX:
      return "box";
    case TDCR_OBSTACLE_CYLINDER:
      return "cylinder";
  }
  return "obstacle";
}
