/* chart.c: a small line chart drawn with cairo (PNG and SVG), and the
 * chart of a sweep: log10 CMI against the lock disk d, one line per case
 * (and combination of the other grid variables), a case without d as a
 * horizontal line.
 *
 * Layout: title on top, plot area with a light grid, ticks on "nice" steps
 * (1, 2, 5 x 10^k) and their labels, axis labels (the y label rotated),
 * legend to the right of the plot. Non-finite y values (unconverged runs,
 * log10 of a zero CMI) break a line instead of being drawn. Bytes go to a
 * caller's write callback, so a chart can go to a file, a pipe or memory.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo-svg.h>
#include <cairo.h>

#include "tdcr_draw.h"

static const double PALETTE[][3] = {
    {0.122, 0.467, 0.706}, {0.839, 0.153, 0.157}, {0.173, 0.627, 0.173}, {0.580, 0.404, 0.741},
    {1.000, 0.498, 0.055}, {0.549, 0.337, 0.294}, {0.498, 0.498, 0.498}, {0.090, 0.745, 0.812},
};
enum { N_PALETTE = sizeof PALETTE / sizeof PALETTE[0] };

#define FONT_TICK 12.0
#define FONT_LABEL 14.0
#define FONT_TITLE 16.0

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
  double x0, x1, y0, y1; /* plot area in device units (y0 top) */
  axis ax, ay;
} frame;

static double px(const frame* f, double x) {
  return f->x0 + (x - f->ax.lo) / (f->ax.hi - f->ax.lo) * (f->x1 - f->x0);
}

static double py(const frame* f, double y) {
  return f->y1 - (y - f->ay.lo) / (f->ay.hi - f->ay.lo) * (f->y1 - f->y0);
}

static double text_width(cairo_t* cr, const char* s, double size) {
  cairo_text_extents_t e;
  cairo_set_font_size(cr, size);
  cairo_text_extents(cr, s, &e);
  return e.x_advance;
}

/* text with its anchor: ha 0 left, 0.5 centre, 1 right; baseline at y */
static void text_at(cairo_t* cr, const char* s, double size, double x, double y, double ha) {
  cairo_set_font_size(cr, size);
  double w = text_width(cr, s, size);
  cairo_move_to(cr, x - ha * w, y);
  cairo_show_text(cr, s);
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

static void set_style(cairo_t* cr, const tdcr_chart_series* se) {
  const double* rgb = PALETTE[(se->color % N_PALETTE + N_PALETTE) % N_PALETTE];
  static const double dashed[] = {7.0, 4.0}, dotted[] = {2.0, 3.0};
  cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
  cairo_set_line_width(cr, 2.0);
  if (se->dash == 1)
    cairo_set_dash(cr, dashed, 2, 0.0);
  else if (se->dash == 2)
    cairo_set_dash(cr, dotted, 2, 0.0);
  else
    cairo_set_dash(cr, NULL, 0, 0.0);
}

static void marker(cairo_t* cr, int kind, double x, double y) {
  const double r = 3.5;
  cairo_set_dash(cr, NULL, 0, 0.0);
  if (kind == 1) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, x, y, r, 0.0, 2.0 * 3.14159265358979323846);
  } else if (kind == 2) {
    cairo_rectangle(cr, x - r, y - r, 2.0 * r, 2.0 * r);
  } else if (kind == 3) {
    cairo_move_to(cr, x, y - 1.2 * r);
    cairo_line_to(cr, x + 1.1 * r, y + 0.8 * r);
    cairo_line_to(cr, x - 1.1 * r, y + 0.8 * r);
    cairo_close_path(cr);
  } else {
    return;
  }
  cairo_fill(cr);
}

static void draw_series(cairo_t* cr, const frame* f, const tdcr_chart_series* se) {
  set_style(cr, se);
  if (se->hline) {
    if (!isfinite(se->y[0])) return;
    cairo_move_to(cr, f->x0, py(f, se->y[0]));
    cairo_line_to(cr, f->x1, py(f, se->y[0]));
    cairo_stroke(cr);
    return;
  }
  int pen = 0;
  for (int i = 0; i < se->n; i++) {
    if (!isfinite(se->x[i]) || !isfinite(se->y[i])) {
      pen = 0;
      continue;
    }
    if (pen)
      cairo_line_to(cr, px(f, se->x[i]), py(f, se->y[i]));
    else
      cairo_move_to(cr, px(f, se->x[i]), py(f, se->y[i]));
    pen = 1;
  }
  cairo_stroke(cr);
  for (int i = 0; i < se->n; i++)
    if (isfinite(se->x[i]) && isfinite(se->y[i]))
      marker(cr, se->marker, px(f, se->x[i]), py(f, se->y[i]));
}

static void draw_axes(cairo_t* cr, const tdcr_chart* c, const frame* f) {
  char buf[64];
  cairo_set_dash(cr, NULL, 0, 0.0);
  /* grid */
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  cairo_set_line_width(cr, 1.0);
  for (double v = f->ax.lo; v <= f->ax.hi + 1e-9 * f->ax.step; v += f->ax.step) {
    cairo_move_to(cr, px(f, v), f->y0);
    cairo_line_to(cr, px(f, v), f->y1);
  }
  for (double v = f->ay.lo; v <= f->ay.hi + 1e-9 * f->ay.step; v += f->ay.step) {
    cairo_move_to(cr, f->x0, py(f, v));
    cairo_line_to(cr, f->x1, py(f, v));
  }
  cairo_stroke(cr);
  /* frame, ticks, tick labels */
  cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
  cairo_rectangle(cr, f->x0, f->y0, f->x1 - f->x0, f->y1 - f->y0);
  for (double v = f->ax.lo; v <= f->ax.hi + 1e-9 * f->ax.step; v += f->ax.step) {
    cairo_move_to(cr, px(f, v), f->y1);
    cairo_line_to(cr, px(f, v), f->y1 + 5.0);
    tick_label(buf, sizeof buf, v, f->ax.step);
    text_at(cr, buf, FONT_TICK, px(f, v), f->y1 + 19.0, 0.5);
  }
  for (double v = f->ay.lo; v <= f->ay.hi + 1e-9 * f->ay.step; v += f->ay.step) {
    cairo_move_to(cr, f->x0 - 5.0, py(f, v));
    cairo_line_to(cr, f->x0, py(f, v));
    tick_label(buf, sizeof buf, v, f->ay.step);
    text_at(cr, buf, FONT_TICK, f->x0 - 8.0, py(f, v) + 4.0, 1.0);
  }
  cairo_stroke(cr);
  if (c->xlabel) text_at(cr, c->xlabel, FONT_LABEL, 0.5 * (f->x0 + f->x1), f->y1 + 42.0, 0.5);
  if (c->ylabel) {
    cairo_save(cr);
    cairo_translate(cr, 22.0, 0.5 * (f->y0 + f->y1));
    cairo_rotate(cr, -0.5 * 3.14159265358979323846);
    text_at(cr, c->ylabel, FONT_LABEL, 0.0, 0.0, 0.5);
    cairo_restore(cr);
  }
  if (c->title) text_at(cr, c->title, FONT_TITLE, 0.5 * (f->x0 + f->x1), 26.0, 0.5);
}

static void draw_legend(cairo_t* cr, const tdcr_chart* c, double x, double y, double w) {
  double row = 20.0, h = row * c->n_series + 10.0;
  cairo_set_dash(cr, NULL, 0, 0.0);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_rectangle(cr, x, y, w, h);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (int s = 0; s < c->n_series; s++) {
    const tdcr_chart_series* se = c->series + s;
    double yy = y + 5.0 + row * (s + 0.5);
    set_style(cr, se);
    cairo_move_to(cr, x + 8.0, yy);
    cairo_line_to(cr, x + 36.0, yy);
    cairo_stroke(cr);
    if (!se->hline) marker(cr, se->marker, x + 22.0, yy);
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    text_at(cr, se->label ? se->label : "", FONT_TICK, x + 44.0, yy + 4.0, 0.0);
  }
}

static void draw(cairo_t* cr, const tdcr_chart* c, double W, double H, double xlo, double xhi,
                 double ylo, double yhi) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  double legend_w = 0.0;
  for (int s = 0; s < c->n_series; s++)
    legend_w =
        fmax(legend_w, text_width(cr, c->series[s].label ? c->series[s].label : "", FONT_TICK));
  legend_w += 54.0;
  frame f;
  f.x0 = 78.0;
  f.y0 = c->title ? 46.0 : 20.0;
  f.x1 = W - legend_w - 24.0;
  f.y1 = H - 58.0;
  if (f.x1 < f.x0 + 100.0) f.x1 = f.x0 + 100.0; /* a long legend overflows, the plot stays */
  nice_axis(&f.ax, xlo, xhi, 8);
  nice_axis(&f.ay, ylo, yhi, 6);
  draw_axes(cr, c, &f);
  cairo_save(cr);
  cairo_rectangle(cr, f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
  cairo_clip(cr);
  for (int s = 0; s < c->n_series; s++) draw_series(cr, &f, c->series + s);
  cairo_restore(cr);
  draw_legend(cr, c, f.x1 + 12.0, f.y0, legend_w);
}

/* ------------------------------------------------------------ output */

typedef struct sink {
  tdcr_write_fn write;
  void* user;
  int failed;
} sink;

static cairo_status_t sink_write(void* closure, const unsigned char* data, unsigned int n) {
  sink* s = closure;
  if (s->failed || s->write(s->user, data, n)) {
    s->failed = 1;
    return CAIRO_STATUS_WRITE_ERROR;
  }
  return CAIRO_STATUS_SUCCESS;
}

tdcr_status tdcr_chart_render(const tdcr_chart* c, tdcr_chart_format fmt, tdcr_write_fn write,
                              void* user) {
  double xlo, xhi, ylo, yhi;
  if (c->n_series < 0 || c->n_series > TDCR_CHART_MAX_SERIES) return TDCR_EINVAL;
  if (!data_ranges(c, &xlo, &xhi, &ylo, &yhi)) return TDCR_EINVAL;
  double W = c->width > 0.0 ? c->width : 800.0, H = c->height > 0.0 ? c->height : 520.0;
  sink sk = {write, user, 0};
  cairo_surface_t* surf = fmt == TDCR_CHART_SVG
                              ? cairo_svg_surface_create_for_stream(sink_write, &sk, W, H)
                              : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, (int)W, (int)H);
  if (cairo_surface_status(surf) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surf);
    return TDCR_ENOMEM;
  }
  cairo_t* cr = cairo_create(surf);
  draw(cr, c, W, H, xlo, xhi, ylo, yhi);
  cairo_status_t cs = cairo_status(cr);
  cairo_destroy(cr);
  if (cs == CAIRO_STATUS_SUCCESS) {
    if (fmt == TDCR_CHART_SVG) {
      cairo_surface_finish(surf);
      cs = cairo_surface_status(surf);
    } else {
      cs = cairo_surface_write_to_png_stream(surf, sink_write, &sk);
    }
  }
  cairo_surface_destroy(surf);
  if (sk.failed || cs == CAIRO_STATUS_WRITE_ERROR) return TDCR_EIO;
  return cs == CAIRO_STATUS_SUCCESS ? TDCR_OK : TDCR_ENOMEM;
}

static int file_write(void* user, const unsigned char* data, size_t n) {
  return fwrite(data, 1, n, (FILE*)user) == n ? 0 : -1;
}

tdcr_status tdcr_chart_write(const tdcr_chart* c, tdcr_chart_format fmt, FILE* f) {
  tdcr_status st = tdcr_chart_render(c, fmt, file_write, f);
  if (st == TDCR_OK && (fflush(f) != 0 || ferror(f))) st = TDCR_EIO;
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
