/* view.c: the named views (tdcr_draw_view_matrix, tdcr_view_name,
 * tdcr_view_parse), below every pass that uses them.
 *
 * A named view is an azimuth az and elevation el: the viewer looks from
 * w = (sin az cos el, -cos az cos el, sin el) towards the origin, right is
 * (cos az, sin az, 0) and up = w x right. front (0, 0), side (90, 0),
 * top (0, 90) and iso (45, atan(1/sqrt 2) = 35.26 deg, the direction
 * (1, -1, 1)); the HTML viewer starts from the same matrices.
 */
#include <math.h>
#include <string.h>

#include "tdcr_draw.h"

#define PI 3.14159265358979323846

void tdcr_draw_view_matrix(tdcr_view v, double V[9]) {
  double az = 0.0, el = 0.0;
  if (v == TDCR_VIEW_SIDE) az = 0.5 * PI;
  if (v == TDCR_VIEW_TOP) el = 0.5 * PI;
  if (v == TDCR_VIEW_ISO || v == TDCR_VIEW_GRID) az = 0.25 * PI, el = atan(1.0 / sqrt(2.0));
  double w[3] = {sin(az) * cos(el), -cos(az) * cos(el), sin(el)};
  double r[3] = {cos(az), sin(az), 0.0};
  double u[3] = {w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]};
  for (int i = 0; i < 3; i++) {
    V[i] = r[i];
    V[3 + i] = u[i];
    V[6 + i] = w[i];
  }
}

static const char* const VIEW_NAMES[] = {"iso", "front", "side", "top", "grid"};

const char* tdcr_view_name(tdcr_view v) {
  return (int)v >= 0 && (int)v < 5 ? VIEW_NAMES[v] : "?";
}

int tdcr_view_parse(const char* name, tdcr_view* v) {
  for (int i = 0; i < 5; i++)
    if (strcmp(name, VIEW_NAMES[i]) == 0) {
      *v = (tdcr_view)i;
      return 0;
    }
  return -1;
}
