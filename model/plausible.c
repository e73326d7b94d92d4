/* plausible.c: the plausible range of every physical quantity in the input
 * files, and the hint given when a value outside it looks like one in the
 * wrong unit.
 *
 * A finite but absurd value (a 1e308 m robot, a denormal rod radius) would
 * otherwise "converge" to a meaningless shape. The ranges are wide enough
 * for any tendon-driven continuum robot from a catheter (1 mm long, rods of
 * a few micrometres) to a metre-scale arm, and narrow enough that a length
 * in millimetres or a modulus in GPa falls outside them. They are listed in
 * docs/file-formats.md ("Plausible values") and in each message.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "yaml_internal.h"

const tdcr_yquantity tdcr_yq_length = {{1e-3, 10.0, 0}, "m", 1e-3, "mm"};
const model_quantity MODEL_Q_ROD_RADIUS = {{1e-6, 0.05, 0}, "m", 1e-3, "mm"};
const model_quantity MODEL_Q_INNER_RADIUS = {{0.0, 0.05, 0}, "m", 1e-3, "mm"};
const model_quantity MODEL_Q_PITCH = {{1e-5, 0.5, 0}, "m", 1e-3, "mm"};
const tdcr_yquantity tdcr_yq_modulus = {{1e4, 2e12, 0}, "Pa", 1e9, "GPa"};
const model_quantity MODEL_Q_MASS = {{0.0, 10.0, 0}, "kg", 1e-3, "g"};
const tdcr_yquantity tdcr_yq_force = {{0.0, 1e4, 0}, "N", 0.0, NULL};
const model_quantity MODEL_Q_MOMENT = {{0.0, 1e3, TDCR_YOPEN_LO}, "N*m", 1e-3, "N*mm"};
const tdcr_yquantity tdcr_yq_load_force = {{-1e4, 1e4, 0}, "N", 0.0, NULL};
const tdcr_yquantity tdcr_yq_load_moment = {{-1e3, 1e3, 0}, "N*m", 1e-3, "N*mm"};
const tdcr_yquantity tdcr_yq_gravity = {{-100.0, 100.0, 0}, "m/s^2", 0.0, NULL};
const tdcr_yquantity tdcr_yq_position = {{-10.0, 10.0, 0}, "m", 1e-3, "mm"};
const tdcr_yquantity tdcr_yq_tolerance = {{1e-6, 1.0, 0}, "m", 1e-3, "mm"};
const tdcr_yquantity tdcr_yq_tolerance_deg = {{0.0, 90.0, TDCR_YOPEN_LO}, "deg", 0.0, NULL};
/* 1e4 N (tdcr_yq_force) in grams of hanging weight: 1e7 / 9.80665 */
const tdcr_yquantity tdcr_yq_force_g = {{0.0, 1.0197162e6, 0}, "g", 0.0, NULL};
/* a week: a time limit beyond it is no limit */
const tdcr_yquantity tdcr_yq_time = {{0.0, 604800.0, TDCR_YOPEN_LO}, "s", 0.0, NULL};
const model_quantity MODEL_Q_CLAMP = {{1.0, 1e12, 0}, "N/m", 0.0, NULL};
const model_quantity MODEL_Q_RIGIDITY = {{0.0, 1e4, 0}, "N*m^2", 0.0, NULL};
const model_quantity MODEL_Q_DISPLACEMENT = {{-1.0, 1.0, 0}, "m", 1e-3, "mm"};
const model_quantity MODEL_Q_TENDON_EA = {{1.0, 1e9, 0}, "N", 0.0, NULL};

static int inside(double x, const tdcr_yrange* r) {
  int lo_ok = (r->open & TDCR_YOPEN_LO) ? x > r->lo : x >= r->lo;
  int hi_ok = (r->open & TDCR_YOPEN_HI) ? x < r->hi : x <= r->hi;
  return lo_ok && hi_ok;
}

tdcr_status model_physical(const tdcr_ynode* n, const model_quantity* q, double* out, char* err,
                           size_t err_sz) {
  double x;
  tdcr_status st = tdcr_ynode_double(n, NULL, &x, err, err_sz);
  if (st) return st;
  if (inside(x, &q->range)) {
    *out = x;
    return TDCR_OK;
  }
  char hint[128] = "";
  if (q->slip > 0.0 && x != 0.0 && inside(x * q->slip, &q->range))
    snprintf(hint, sizeof hint, "; it looks like a value in %s: %g %s?", q->slip_unit, x * q->slip,
             q->unit);
  return tdcr_ynode_error(
      n, TDCR_EINVAL, err, err_sz, "%s: %s %s is outside the plausible range %c%g, %g%c %s%s",
      tdcr_ynode_path(n), tdcr_ynode_text(n), q->unit, (q->range.open & TDCR_YOPEN_LO) ? '(' : '[',
      q->range.lo, q->range.hi, (q->range.open & TDCR_YOPEN_HI) ? ')' : ']', q->unit, hint);
}

tdcr_status model_ymap_physical(const tdcr_ynode* map, const char* key, int required,
                                const model_quantity* q, double* out, char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(map, key);
  if (!v) return required ? tdcr_ymap_missing(map, key, err, err_sz) : TDCR_OK;
  return model_physical(v, q, out, err, err_sz);
}

tdcr_status model_physicals(const tdcr_ynode* n, int n_min, int n_max, const model_quantity* q,
                            double* out, int* n_out, char* err, size_t err_sz) {
  tdcr_status st = tdcr_ynode_doubles(n, n_min, n_max, NULL, out, n_out, err, err_sz);
  if (st) return st;
  for (int i = 0; i < tdcr_ynode_size(n); i++)
    if ((st = model_physical(tdcr_ynode_item(n, i), q, &out[i], err, err_sz))) return st;
  return TDCR_OK;
}

tdcr_status tdcr_ynode_quantity(const tdcr_ynode* n, const tdcr_yquantity* q, double* out,
                                char* err, size_t err_sz) {
  return model_physical(n, q, out, err, err_sz);
}

tdcr_status tdcr_ynode_quantities(const tdcr_ynode* n, int n_min, int n_max,
                                  const tdcr_yquantity* q, double* out, int* n_out, char* err,
                                  size_t err_sz) {
  return model_physicals(n, n_min, n_max, q, out, n_out, err, err_sz);
}
