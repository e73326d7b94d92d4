/* chart.c: a small line chart, and the chart of a sweep: log10 CMI
 * against the lock disk d, one line per case (and combination of the other
 * grid variables), a case without d as a horizontal line.
 *
 * A chart is a page of the draw library's display list (draw_internal.h),
 * in pixels, painted by the same painters as the pictures of the robot:
 * out_cairo.c for PNG, out_svg.c for SVG (one SVG writer for the library).
 * Layout: title on top, plot area with a light grid, ticks on "nice" steps
 * (1, 2, 5 x 10^k) and their labels, axis labels (the y label turned a
 * quarter), legend to the right of the plot, as wide as its longest label
 * measured with cairo (a label too long for the page is shortened with
 * "...", so no text leaves the page). Every finite point lies inside the
 * axes' ranges, so nothing needs clipping. Non-finite y values
 * (unconverged runs, log10 of a zero CMI) break a line instead of being
 * drawn. The SVG says what each mark is: class chart-title, grid x/y,
 * frame, tick x/y, tick-label x/y, axis-title x/y, series (one <path> per
 * series, data-index its 0-based number), series-marker, legend-box,
 * legend-swatch, legend-marker and legend (the label), the last four with
 * the series' data-index.
 */
#define _POSIX_C_SOURCE 200809L /* open_memstream */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw_internal.h"

/* matplotlib's "tab10" colours */
static const unsigned PALETTE[] = {0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd,
                                   0xff7f0e, 0x8c564b, 0x7f7f7f, 0x17becf};
enum { N_PALETTE = sizeof PALETTE / sizeof PALETTE[0] };

#define FONT_TICK 12.0
#define FONT_LABEL 14.0
#define FONT_TITLE 16.0
#define INK 0x000000u
#define GRID_RGB 0xe0e0e0u
#define LEGEND_EDGE_RGB 0x999999u
#define SVG_FONT_ROOM 1.05 /* a text may be this much wider in an SVG viewer's font */
#define MARKER_PX 7.0      /* circle diameter, square side; triangle of the same size */

typedef struct axis {
  double lo, hi, step; /* range and tick step, in data units */
} axis;

/* ticks on 1, 2, 5 x 10^k, about `target` of them, range widened to ticks */
static void nice_axis(axis* a, double lo, double hi, int target) {
  if (!(hi > lo)) {
    double pad = fabs(lo) > 0.0 ? 0.1 * fabs(lo) : 0.5;
    lo -= pad;
    hi += pad;
  }
  double raw = (hi - lo) / target, mag = pow(10.0, floor(log10(raw))), norm = raw / mag;
  double step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * mag;
  a->step = step;
  a->lo = floor(lo / step + 1e-9) * step;
  a->hi = ceil(hi / step - 1e-9) * step;
  if (!(a->hi > a->lo)) a->hi = a->lo + step;
}

typedef struct frame {
  double x0, x1, y0, y1; /* plot area in pixels (y0 top) */
  axis ax, ay;
} frame;

static double px(const frame* f, double x) {
  return f->x0 + (x - f->ax.lo) / (f->ax.hi - f->ax.lo) * (f->x1 - f->x0);
}

static double py(const frame* f, double y) {
  return f->y1 - (y - f->ay.lo) / (f->ay.hi - f->ay.lo) * (f->y1 - f->y0);
}

static void tick_label(char* buf, size_t n, double v, double step) {
  v = round(v / step) * step;
  if (fabs(v) < 1e-9 * step) v = 0.0; /* no "-0" */
  snprintf(buf, n, "%g", v);
}

static int data_ranges(const tdcr_chart* c, double* xlo, double* xhi, double* ylo, double* yhi) {
  int any = 0;
  *xlo = *ylo = HUGE_VAL;
  *xhi = *yhi = -HUGE_VAL;
  for (int s = 0; s < c->n_series; s++) {
    const tdcr_chart_series* se = c->series + s;
    for (int i = 0; i < (se->hline ? 1 : se->n); i++) {
      double y = se->y[i];
      if (!isfinite(y) || (!se->hline && !isfinite(se->x[i]))) continue;
      any = 1;
      *ylo = fmin(*ylo, y);
      *yhi = fmax(*yhi, y);
      if (se->hline) continue;
      *xlo = fmin(*xlo, se->x[i]);
      *xhi = fmax(*xhi, se->x[i]);
    }
  }
  if (any && !(*xhi >= *xlo)) *xlo = 0.0, *xhi = 1.0; /* only horizontal lines */
  return any;
}

/* ------------------------------------------------------------ items */

static draw_item* label(draw_list* l, double x, double y, double size, int anchor, const char* cls,
                        const char* s) {
  draw_item* it = draw_push_text(l, x, y, size, INK, cls, s);
  if (it) it->anchor = anchor;
  return it;
}

static unsigned series_rgb(const tdcr_chart_series* se) {
  return PALETTE[(se->color % N_PALETTE + N_PALETTE) % N_PALETTE];
}

/* a series' line style on an item */
static void line_style(draw_item* it, const tdcr_chart_series* se, int index) {
  it->stroke = series_rgb(se);
  it->width = 2.0;
  it->dash = se->dash == 1 || se->dash == 2 ? se->dash : 0;
  it->index = index;
}

/* the chart's marker kinds (1 circle, 2 square, 3 triangle) as the list's shapes */
static void marker(draw_list* l, const tdcr_chart_series* se, int index, double x, double y,
                   const char* cls) {
  static const int shape[4] = {-1, 1, 0, 3};
  if (se->marker < 1 || se->marker > 3) return;
  draw_item* it = draw_push(l, DI_MARKER, cls);
  if (!it) return;
  it->shape = shape[se->marker];
  it->cx = x;
  it->cy = y;
  it->size = MARKER_PX;
  it->fill = series_rgb(se);
  it->fill_a = 1.0;
  it->stroke_a = 0.0;
  it->index = index;
}

static void series(draw_list* l, const frame* f, const tdcr_chart_series* se, int index) {
  draw_item* it = draw_push(l, DI_PATH, "series");
  if (!it) return;
  line_style(it, se, index);
  if (se->hline) {
    double xy[4] = {f->x0, py(f, se->y[0]), f->x1, py(f, se->y[0])};
    if (isfinite(se->y[0])) draw_item_points(l, it, xy, 2);
    return;
  }
  double* xy = malloc(2 * (size_t)(se->n > 0 ? se->n : 1) * sizeof *xy);
  if (!xy) {
    l->oom = 1;
    return;
  }
  for (int i = 0; i < se->n; i++) {
    int ok = isfinite(se->x[i]) && isfinite(se->y[i]);
    xy[2 * i] = ok ? px(f, se->x[i]) : (double)NAN; /* a gap lifts the pen */
    xy[2 * i + 1] = ok ? py(f, se->y[i]) : (double)NAN;
  }
  if (se->n > 0) draw_item_points(l, it, xy, se->n);
  for (int i = 0; i < se->n; i++)
    if (isfinite(xy[2 * i])) marker(l, se, index, xy[2 * i], xy[2 * i + 1], "series-marker");
  free(xy);
}

/* the values of an axis' ticks: lo, lo + step, ... up to hi */
static int n_ticks(const axis* a) {
  return (int)floor((a->hi - a->lo) / a->step + 1e-9) + 1;
}

static void axes(draw_list* l, const tdcr_chart* c, const frame* f) {
  char buf[64];
  int nx = n_ticks(&f->ax), ny = n_ticks(&f->ay);
  for (int i = 0; i < nx; i++) {
    double x = px(f, f->ax.lo + i * f->ax.step);
    draw_push_segment(l, x, f->y0, x, f->y1, GRID_RGB, 1.0, "grid x");
  }
  for (int i = 0; i < ny; i++) {
    double y = py(f, f->ay.lo + i * f->ay.step);
    draw_push_segment(l, f->x0, y, f->x1, y, GRID_RGB, 1.0, "grid y");
  }
  double box[8] = {f->x0, f->y0, f->x1, f->y0, f->x1, f->y1, f->x0, f->y1};
  draw_item* fr = draw_push(l, DI_POLY, "frame");
  if (fr) {
    fr->stroke = INK;
    draw_item_points(l, fr, box, 4);
  }
  for (int i = 0; i < nx; i++) {
    double v = f->ax.lo + i * f->ax.step, x = px(f, v);
    draw_push_segment(l, x, f->y1, x, f->y1 + 5.0, INK, 1.0, "tick x");
    tick_label(buf, sizeof buf, v, f->ax.step);
    label(l, x, f->y1 + 19.0, FONT_TICK, 1, "tick-label x", buf);
  }
  for (int i = 0; i < ny; i++) {
    double v = f->ay.lo + i * f->ay.step, y = py(f, v);
    draw_push_segment(l, f->x0 - 5.0, y, f->x0, y, INK, 1.0, "tick y");
    tick_label(buf, sizeof buf, v, f->ay.step);
    label(l, f->x0 - 8.0, y + 4.0, FONT_TICK, 2, "tick-label y", buf);
  }
  if (c->xlabel)
    label(l, 0.5 * (f->x0 + f->x1), f->y1 + 42.0, FONT_LABEL, 1, "axis-title x", c->xlabel);
  if (c->ylabel) {
    draw_item* it = label(l, 22.0, 0.5 * (f->y0 + f->y1), FONT_LABEL, 1, "axis-title y", c->ylabel);
    if (it) it->angle = -0.5 * 3.14159265358979323846; /* reads upwards */
  }
  if (c->title) label(l, 0.5 * (f->x0 + f->x1), 26.0, FONT_TITLE, 1, "chart-title", c->title);
}

static void legend(draw_list* l, const tdcr_chart* c, double x, double y, double w) {
  double row = 20.0, h = row * c->n_series + 10.0;
  double box[8] = {x, y, x + w, y, x + w, y + h, x, y + h};
  draw_item* it = draw_push(l, DI_POLY, "legend-box");
  if (it) {
    it->stroke = LEGEND_EDGE_RGB;
    it->fill = 0xffffff;
    it->fill_a = 1.0;
    draw_item_points(l, it, box, 4);
  }
  for (int s = 0; s < c->n_series; s++) {
    const tdcr_chart_series* se = c->series + s;
    double yy = y + 5.0 + row * (s + 0.5);
    char buf[512];
    it = draw_push_segment(l, x + 8.0, yy, x + 36.0, yy, 0, 2.0, "legend-swatch");
    if (it) line_style(it, se, s);
    if (!se->hline) marker(l, se, s, x + 22.0, yy, "legend-marker");
    draw_fit_text(buf, sizeof buf, se->label ? se->label : "", FONT_TICK,
                  (w - 54.0) / SVG_FONT_ROOM);
    it = label(l, x + 44.0, yy + 4.0, FONT_TICK, 0, "legend", buf);
    if (it) it->index = s;
  }
}

static void layout(draw_list* l, const tdcr_chart* c, double W, double H, double xlo, double xhi,
                   double ylo, double yhi) {
  frame f;
  f.x0 = 78.0;
  f.y0 = c->title ? 46.0 : 20.0;
  f.y1 = H - 58.0;
  /* the legend as wide as its longest label, but leaving the plot 100 px */
  double legend_w = 0.0, legend_max = W - 24.0 - (f.x0 + 100.0);
  for (int s = 0; s < c->n_series; s++)
    legend_w =
        fmax(legend_w, draw_text_width(c->series[s].label ? c->series[s].label : "", FONT_TICK));
  legend_w = fmin(SVG_FONT_ROOM * legend_w + 54.0, fmax(legend_max, 54.0));
  f.x1 = W - legend_w - 24.0;
  nice_axis(&f.ax, xlo, xhi, 8);
  nice_axis(&f.ay, ylo, yhi, 6);
  axes(l, c, &f);
  for (int s = 0; s < c->n_series; s++) series(l, &f, c->series + s, s);
  legend(l, c, f.x1 + 12.0, f.y0, legend_w);
}

/* ------------------------------------------------------------ output */

/* the chart's page and size, px; TDCR_OK, TDCR_EINVAL or TDCR_ENOMEM */
static tdcr_status build(const tdcr_chart* c, draw_list* page, int* w, int* h) {
  double xlo, xhi, ylo, yhi;
  if (c->n_series < 0 || c->n_series > TDCR_CHART_MAX_SERIES) return TDCR_EINVAL;
  if (!data_ranges(c, &xlo, &xhi, &ylo, &yhi)) return TDCR_EINVAL;
  double W = c->width > 0.0 ? c->width : 800.0, H = c->height > 0.0 ? c->height : 520.0;
  if (!(W <= 8000.0 && H <= 8000.0)) return TDCR_EINVAL;
  *w = (int)W;
  *h = (int)H;
  layout(page, c, *w, *h, xlo, xhi, ylo, yhi);
  return page->oom ? TDCR_ENOMEM : TDCR_OK;
}

static tdcr_status paint(const draw_list* page, int w, int h, tdcr_chart_format fmt, FILE* f) {
  return fmt == TDCR_CHART_SVG ? draw_out_svg(page, w, h, f) : draw_out_png(page, w, h, f);
}

tdcr_status tdcr_chart_write(const tdcr_chart* c, tdcr_chart_format fmt, FILE* f) {
  draw_list page = {0};
  int w, h;
  tdcr_status st = build(c, &page, &w, &h);
  if (st == TDCR_OK) st = paint(&page, w, h, fmt, f);
  if (st == TDCR_OK && (fflush(f) != 0 || ferror(f))) st = TDCR_EIO;
  draw_list_release(&page);
  return st;
}

tdcr_status tdcr_chart_render(const tdcr_chart* c, tdcr_chart_format fmt, tdcr_write_fn write,
                              void* user) {
  char* buf = NULL;
  size_t len = 0;
  FILE* m = open_memstream(&buf, &len);
  if (!m) return TDCR_ENOMEM;
  tdcr_status st = tdcr_chart_write(c, fmt, m);
  if (fclose(m) != 0 && st == TDCR_OK) st = TDCR_ENOMEM;
  if (st == TDCR_EIO) st = TDCR_ENOMEM; /* a memory stream fails only for memory */
  if (st == TDCR_OK && write(user, (const unsigned char*)buf, len) != 0) st = TDCR_EIO;
  free(buf);
  return st;
}

/* ------------------------------------------------------------ sweep chart */

static double metric(const tdcr_sweep_row* r, tdcr_cmi_kind kind) {
  if (!r->converged || r->status != TDCR_OK) return (double)NAN;
  switch (kind) {
    case TDCR_CMI6_MM:
      return r->cmi.log10_cmi6_mm;
    case TDCR_CMI3_SI:
      return r->cmi.log10_cmi3_si;
    case TDCR_CMI3_MM:
      return r->cmi.log10_cmi3_mm;
    default:
      return r->cmi.log10_cmi6_si;
  }
}

static const char* ylabel(tdcr_cmi_kind kind) {
  switch (kind) {
    case TDCR_CMI6_MM:
      return "log10 CMI6, CMI6 in rad^3/N^6 (C in mm, N, N*mm, rad)";
    case TDCR_CMI3_SI:
      return "log10 CMI3 (translational), CMI3 in m^3/N^3";
    case TDCR_CMI3_MM:
      return "log10 CMI3 (translational), CMI3 in mm^3/N^3";
    default:
      return "log10 CMI6, CMI6 in rad^3/N^6 (C in SI)";
  }
}

/* index of label among the first n labels seen, adding it if new */
static int label_index(const char** seen, int* n, const char* label) {
  for (int i = 0; i < *n; i++)
    if (strcmp(seen[i], label) == 0) return i;
  seen[*n] = label;
  return (*n)++;
}

static int same_point(const tdcr_sweep_row* a, const tdcr_sweep_row* b) {
  if (a->case_index != b->case_index) return 0;
  for (int k = 0; k < a->n_var; k++)
    if (a->var[k] != b->var[k]) return 0; /* exact: copies of the same grid value */
  return 1;
}

tdcr_status tdcr_sweep_chart(const tdcr_sweep_result* res, tdcr_cmi_kind kind,
                             tdcr_chart_format fmt, FILE* f) {
  const tdcr_sweep* s = res->sweep;
  tdcr_chart c;
  memset(&c, 0, sizeof c);
  const char* title = tdcr_sweep_chart_title(s);
  c.title = title ? title : "log10 CMI against the lock disk d";
  c.xlabel = "lock disk d (disk index, 0 = base)";
  c.ylabel = ylabel(kind);
  double* xs = malloc(((size_t)res->n_row + 1) * sizeof(double));
  double* ys = malloc(((size_t)res->n_row + 1) * sizeof(double));
  char(*labels)[200] = calloc(TDCR_CHART_MAX_SERIES, sizeof *labels);
  tdcr_status st = TDCR_ENOMEM;
  if (!xs || !ys || !labels) goto done;
  const char *configs[TDCR_CHART_MAX_SERIES * 2], *shapes[TDCR_CHART_MAX_SERIES * 2];
  int n_config = 0, n_shape = 0,
      multi = tdcr_sweep_n_point(s) > 1 && res->n_row > 0 && res->row[0].n_var > 0;
  st = TDCR_EINVAL;
  for (int i = 0; i < res->n_row;) {
    int j = i;
    while (j < res->n_row && same_point(res->row + i, res->row + j)) j++;
    if (c.n_series == TDCR_CHART_MAX_SERIES) goto done;
    const tdcr_sweep_row* r = res->row + i;
    tdcr_chart_series* se = c.series + c.n_series;
    se->x = xs + i;
    se->y = ys + i;
    se->n = j - i;
    se->hline = r->d < 0;
    for (int k = i; k < j; k++) {
      xs[k] = res->row[k].d;
      ys[k] = metric(res->row + k, kind);
    }
    int ci = label_index(configs, &n_config, r->configuration);
    int si = label_index(shapes, &n_shape, r->shape);
    se->color = multi ? c.n_series : ci;
    se->dash = se->hline ? 2 : si % 2;
    se->marker = 1 + si % 3;
    int len = snprintf(labels[c.n_series], sizeof labels[0], "%s", r->case_name);
    for (int k = 0; multi && k < r->n_var && len < (int)sizeof labels[0]; k++)
      len += snprintf(labels[c.n_series] + len, sizeof labels[0] - (size_t)len, "%s%s=%g",
                      k ? ", " : " (", tdcr_sweep_var_name(s, k), r->var[k]);
    if (multi && len < (int)sizeof labels[0])
      snprintf(labels[c.n_series] + len, sizeof labels[0] - (size_t)len, ")");
    se->label = labels[c.n_series];
    c.n_series++;
    i = j;
  }
  st = tdcr_chart_write(&c, fmt, f);
done:
  free(labels);
  free(ys);
  free(xs);
  return st;
}
