/* robot_param.c: changing the material values of a loaded robot (what a
 * calibration fits) through the same derivation as the loader.
 *
 * Invariant: after a successful call the derived stiffnesses (EI_c, EI_b,
 * GJ) are those tdcr_robot_finalize computes from the new values, exactly
 * as if the file had said them; G keeps its ratio to E, so a file's
 * Poisson ratio (or G/E) is what a fitted E carries over. */
#include "tdcr_model.h"

tdcr_status tdcr_robot_set_material(tdcr_robot* r, double youngs, double friction,
                                    double pretension, char* err, size_t err_sz) {
  tdcr_robot keep = *r; /* scalars only: the arrays are not touched */
  r->shear = r->youngs > 0.0 ? r->shear * (youngs / r->youngs) : r->shear;
  r->youngs = youngs;
  r->friction = friction;
  r->pretension = pretension;
  tdcr_status st = tdcr_robot_finalize(r, err, err_sz);
  if (st) *r = keep;
  return st;
}
