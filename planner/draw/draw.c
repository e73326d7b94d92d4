/* draw.c: the entry point tdcr_draw_write, its options and the output
 * format of a file name. It is the top of the library's passes: it checks
 * the options, then has the page laid out (layout.c) and painted
 * (out_cairo.c, out_svg.c), or the HTML view written (out_html.c); the
 * views are view.c's.
 */
#include <ctype.h>
#include <string.h>

#include "draw_internal.h"

void tdcr_draw_opts_default(tdcr_draw_opts* o) {
  memset(o, 0, sizeof *o);
  o->view = TDCR_VIEW_ISO;
  o->width = 1000;
  o->height = 750;
  o->step = 0;
  o->tendons = 1;
  o->disk_points = 8;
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
  if (o->step == TDCR_DRAW_STEPS_APART) {
    int n_apart = 0;
    for (int k = 1; k <= tdcr_drawing_n_step(drs[0]); k++)
      n_apart += tdcr_drawing_has_step(drs[0], k);
    if (n != 1 || o->view == TDCR_VIEW_GRID)
      return draw_fail(err, err_sz, TDCR_EINVAL,
                       "draw: steps apart: one drawing in one view (not %d, %s)", n,
                       tdcr_view_name(o->view));
    if (n_apart > 8)
      return draw_fail(err, err_sz, TDCR_EINVAL,
                       "draw: steps apart: %d steps, at most 8 panels (--step K draws one)",
                       n_apart);
  }
  for (int i = 0; i < n; i++) {
    int n_step = tdcr_drawing_n_step(drs[i]);
    if (n_step == 0) return draw_fail(err, err_sz, TDCR_EINVAL, "draw: no converged step to draw");
    if (o->step == TDCR_DRAW_STEPS_APART) continue;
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
    tdcr_draw_opts all = *o; /* the viewer steps through them */
    if (all.step == TDCR_DRAW_STEPS_APART) all.step = 0;
    st = draw_out_html(drs, n, &all, f);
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
