/* draw.c: options, views and the entry point tdcr_draw_write.
 *
 * A named view is an azimuth az and elevation el: the viewer looks from
 * w = (sin az cos el, -cos az cos el, sin el) towards the origin, right is
 * (cos az, sin az, 0) and up = w x right. front (0, 0), side (90, 0),
 * top (0, 90) and iso (45, atan(1/sqrt 2) = 35.26 deg, the direction
 * (1, -1, 1)); the HTML viewer starts from the same matrices.
 */
#include <ctype.h>
#include <math.h>
#include <string.h>

#include "draw_internal.h"

#define PI 3.14159265358979323846

void tdcr_draw_opts_default(tdcr_draw_opts* o) {
  memset(o, 0, sizeof *o);
  o->view = TDCR_VIEW_ISO;
  o->width = 1000;
  o->height = 750;
  o->step = 0;
  o->tendons = 1;
  o->disk_points = 8;
}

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

/* 1 if path ends in ext (any case) */
static int ends_with(const char* path, const char* ext) {
  size_t n = strlen(path), m = strlen(ext);
  if (n <= m) return 0;
  for (size_t i = 0; i < m; i++)
    if (tolower((unsigned char)path[n - m + i]) != ext[i]) return 0;
  return 1;
}

int tdcr_draw_format_from_path(const char* path, tdcr_draw_format* fmt) {
  if (ends_with(path, ".png"))
    *fmt = TDCR_DRAW_PNG;
  else if (ends_with(path, ".svg"))
    *fmt = TDCR_DRAW_SVG;
  else if (ends_with(path, ".html") || ends_with(path, ".htm"))
    *fmt = TDCR_DRAW_HTML;
  else
    return -1;
  return 0;
}

static tdcr_status check(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o, char* err,
                         size_t err_sz) {
  if (o->width < 200 || o->width > 8000 || o->height < 150 || o->height > 8000)
    return draw_fail(err, err_sz, TDCR_EINVAL, "draw: page size %dx%d px (200..8000 x 150..8000)",
                     o->width, o->height);
  if (o->disk_points < 1 || o->disk_points > 64)
    return draw_fail(err, err_sz, TDCR_EINVAL, "draw: %d points per subsegment (1..64)",
                     o->disk_points);
  if (n < 1 || n > 8) return draw_fail(err, err_sz, TDCR_EINVAL, "draw: %d drawings (1..8)", n);
  for (int i = 0; i < n; i++) {
    int n_step = tdcr_drawing_n_step(drs[i]);
    if (n_step == 0) return draw_fail(err, err_sz, TDCR_EINVAL, "draw: no converged step to draw");
    if (o->step < 0 || o->step > n_step)
      return draw_fail(err, err_sz, TDCR_EINVAL, "draw: step %d out of range (1..%d)", o->step,
                       n_step);
    if (o->step > 0 && !tdcr_drawing_has_step(drs[i], o->step))
      return draw_fail(err, err_sz, TDCR_EINVAL, "draw: step %d has no shape (not converged)",
                       o->step);
  }
  return TDCR_OK;
}

tdcr_status tdcr_draw_write(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                            tdcr_draw_format fmt, FILE* f, char* err, size_t err_sz) {
  tdcr_draw_opts def;
  if (!o) {
    tdcr_draw_opts_default(&def);
    o = &def;
  }
  tdcr_status st = check(drs, n, o, err, err_sz);
  if (st != TDCR_OK) return st;
  if (fmt == TDCR_DRAW_HTML) {
    st = draw_out_html(drs, n, o, f);
  } else {
    draw_list page = {0};
    st = draw_layout_page(drs, n, o, &page, err, err_sz);
    if (st == TDCR_OK)
      st = fmt == TDCR_DRAW_PNG ? draw_out_png(&page, o->width, o->height, f)
                                : draw_out_svg(&page, o->width, o->height, f);
    draw_list_release(&page);
  }
  if (st == TDCR_EIO) return draw_fail(err, err_sz, st, "draw: write failed");
  if (st == TDCR_ENOMEM) return draw_fail(err, err_sz, st, "draw: out of memory");
  return st;
}
