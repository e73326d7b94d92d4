/* layout.c: pass 2, the page in pixels.
 *
 * The page is a row of panels (one per drawing; grid: 2 x 2 views of one
 * drawing) and a legend column on the right. Every panel's view-space
 * items are fitted with one scale for the whole page (px/m, the largest
 * that fits every panel), so panels compare in true size, and mapped with
 *   x = ox + scale * u,  y = oy - scale * v
 * (tdcr_draw.h); each panel is a group that states its view, scale and
 * origin. Then the pixel-sized parts: the panel's title, its scale bar (a
 * round number of mm near a quarter of the panel's width), the gravity
 * arrow (g projected into the view; a circle when seen end-on), and the
 * legend: what the colours and marks mean, the disk radius, tendons, each
 * step's locks, tensions and tip (a reading's: its errors per disk), the
 * caption (a measurements drawing's: the RMS and largest error) and notes.
 * Steps that do not fit the page's height are counted, not listed.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw_internal.h"

#define PANEL_TOP 24.0    /* title strip, px */
#define PANEL_BOTTOM 34.0 /* scale bar strip, px */
#define PANEL_PAD 16.0
#define LINE_H 15.0 /* legend line height, px */
#define TEXT_RGB 0x222222
#define DEG (180.0 / 3.14159265358979323846)

typedef struct panel {
  const tdcr_drawing* dr;
  tdcr_view view;
  double V[9];
  double x0, y0, w, h; /* cell, px */
  draw_list items;     /* view space */
  double lo[2], hi[2];
} panel;

typedef struct legend {
  draw_list* l;
  double x, y, w;
} legend;

/* ------------------------------------------------------------ helpers */

static draw_item* text(draw_list* l, double x, double y, double size, unsigned rgb, const char* cls,
                       const char* s) {
  draw_item* it = draw_push(l, DI_TEXT, cls);
  if (!it) return NULL;
  it->cx = x;
  it->cy = y;
  it->size = size;
  it->stroke = rgb;
  draw_item_text(l, it, "%s", s);
  return it;
}

static draw_item* seg(draw_list* l, double x0, double y0, double x1, double y1, unsigned rgb,
                      double width, const char* cls) {
  double xy[4] = {x0, y0, x1, y1};
  draw_item* it = draw_push(l, DI_LINE, cls);
  if (!it) return NULL;
  it->stroke = rgb;
  it->width = width;
  draw_item_points(l, it, xy, 2);
  return it;
}

/* move the item from src into dst mapped to pixels */
static void map_item(draw_list* dst, draw_item* it, double s, double ox, double oy) {
  draw_item* d = draw_push(dst, it->kind, it->cls);
  if (!d) return;
  *d = *it;
  it->xy = NULL; /* ownership moves */
  it->text = NULL;
  for (int k = 0; k < d->n; k++) {
    d->xy[2 * k] = ox + s * d->xy[2 * k];
    d->xy[2 * k + 1] = oy - s * d->xy[2 * k + 1];
  }
  d->cx = ox + s * d->cx;
  d->cy = oy - s * d->cy;
  if (d->kind == DI_ELLIPSE) {
    d->rx *= s;
    d->ry *= s;
    d->angle = -d->angle; /* y flips */
  }
}

/* a round length (1, 2, 5 x 10^k mm) of about target px at scale s */
static double nice_mm(double target_px, double s) {
  double mm = 1e3 * target_px / s, p = pow(10.0, floor(log10(mm))), f = mm / p;
  return (f >= 5.0 ? 5.0 : f >= 2.0 ? 2.0 : 1.0) * p;
}

static void fmt_mm(char* buf, size_t n, double mm) {
  if (mm >= 1.0)
    snprintf(buf, n, "%.0f mm", mm);
  else
    snprintf(buf, n, "%.2g mm", mm);
}

/* gravity of the last shape drawn */
static const double* shown_gravity(const tdcr_drawing* dr, int step) {
  const double* g = NULL;
  for (int i = 0; i < dr->n_shape; i++)
    if (draw_shape_shown(dr, i, step)) g = dr->shape[i].gravity;
  return g;
}

/* ------------------------------------------------------------ panel overlays */

static void scale_bar(draw_list* l, const panel* p, double s) {
  double mm = nice_mm(0.25 * p->w, s), len = 1e-3 * mm * s, x = p->x0 + PANEL_PAD;
  double y = p->y0 + p->h - 14.0;
  char buf[32];
  draw_item* it = seg(l, x, y, x + len, y, TEXT_RGB, 2.0, "scalebar");
  if (it) it->size = mm;
  seg(l, x, y - 4, x, y + 4, TEXT_RGB, 1.0, "scalebar-tick");
  seg(l, x + len, y - 4, x + len, y + 4, TEXT_RGB, 1.0, "scalebar-tick");
  fmt_mm(buf, sizeof buf, mm);
  text(l, x + len + 6.0, y + 4.0, 12.0, TEXT_RGB, "scalebar-label", buf);
}

static void gravity_arrow(draw_list* l, const panel* p, int step) {
  const double* g = shown_gravity(p->dr, step);
  double gn = g ? sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) : 0.0;
  if (!(gn > 0.0)) return;
  double uv[2], gu[3] = {g[0] / gn, g[1] / gn, g[2] / gn};
  draw_project(p->V, gu, uv);
  double cx = p->x0 + p->w - PANEL_PAD - 20.0, cy = p->y0 + PANEL_TOP + 26.0, L = 20.0;
  double len = hypot(uv[0], uv[1]);
  text(l, cx - 24.0, cy + 4.0, 12.0, TEXT_RGB, "gravity-label", "g");
  if (len < 0.2) { /* along the line of sight: into (x) or out of (dot) the page */
    draw_item* it = draw_push(l, DI_MARKER, "gravity");
    if (!it) return;
    it->shape = 1;
    it->cx = cx;
    it->cy = cy;
    it->size = 14.0;
    it->stroke = TEXT_RGB;
    it->width = 1.5;
    double d = p->V[6] * gu[0] + p->V[7] * gu[1] + p->V[8] * gu[2];
    if (d < 0.0) {
      seg(l, cx - 4, cy - 4, cx + 4, cy + 4, TEXT_RGB, 1.5, "gravity");
      seg(l, cx - 4, cy + 4, cx + 4, cy - 4, TEXT_RGB, 1.5, "gravity");
    } else {
      draw_item* dot = draw_push(l, DI_MARKER, "gravity");
      if (!dot) return;
      dot->shape = 1;
      dot->cx = cx;
      dot->cy = cy;
      dot->size = 3.0;
      dot->fill = TEXT_RGB;
      dot->fill_a = 1.0;
    }
    return;
  }
  double ux = uv[0] / len, uy = -uv[1] / len; /* page y is down */
  double x0 = cx - 0.5 * L * ux, y0 = cy - 0.5 * L * uy, x1 = cx + 0.5 * L * ux,
         y1 = cy + 0.5 * L * uy;
  seg(l, x0, y0, x1, y1, TEXT_RGB, 1.5, "gravity");
  double head[6] = {x1,
                    y1,
                    x1 - 7 * ux - 3.5 * uy,
                    y1 - 7 * uy + 3.5 * ux,
                    x1 - 7 * ux + 3.5 * uy,
                    y1 - 7 * uy - 3.5 * ux};
  draw_item* it = draw_push(l, DI_POLY, "gravity");
  if (!it) return;
  it->fill = it->stroke = TEXT_RGB;
  it->fill_a = 1.0;
  draw_item_points(l, it, head, 3);
}

static void panel_title(draw_list* l, const panel* p, int n_panel) {
  char buf[300];
  const char* t = p->dr->title;
  if (t && (p->view == TDCR_VIEW_GRID || n_panel == 1))
    snprintf(buf, sizeof buf, "%s view", tdcr_view_name(p->view));
  else
    snprintf(buf, sizeof buf, "%.240s%s%s view", t ? t : "", t ? ", " : "",
             tdcr_view_name(p->view));
  draw_item* it = text(l, p->x0 + PANEL_PAD, p->y0 + 17.0, 13.0, TEXT_RGB, "panel-title", buf);
  if (it) it->anchor = 0;
}

/* ------------------------------------------------------------ legend */

static void lg_text(legend* g, double indent, unsigned rgb, const char* cls, const char* s) {
  text(g->l, g->x + indent, g->y + 4.0, 12.0, rgb, cls, s);
  g->y += LINE_H;
}

static void lg_swatch(legend* g, unsigned rgb, double width, int dash, const char* s) {
  draw_item* it = seg(g->l, g->x, g->y, g->x + 22.0, g->y, rgb, width, "legend-swatch");
  if (it) it->dash = dash;
  lg_text(g, 30.0, TEXT_RGB, "legend", s);
}

static void lg_marker(legend* g, int filled, int shape, unsigned rgb, const char* s) {
  draw_item* it = draw_push(g->l, DI_MARKER, "legend-swatch");
  if (it) {
    it->cx = g->x + 11.0;
    it->cy = g->y;
    it->size = shape == 1 ? 12.0 : shape == 2 ? 9.0 : 8.0;
    it->shape = shape;
    it->stroke = rgb;
    it->fill = shape == 1 ? 0xdddddd : rgb;
    it->fill_a = filled ? 1.0 : 0.0;
    it->width = 1.5;
  }
  lg_text(g, 30.0, TEXT_RGB, "legend", s);
}

static int any_trail(const tdcr_drawing* dr, int step) {
  for (int t = 0; t < dr->n_trail; t++)
    if (step == 0 || dr->trail[t].step == step) return 1;
  return 0;
}

/* what the page's drawings have, for the keys */
typedef struct page_has {
  int trail, obst, ws, meas;
  double fm, mm; /* largest force (N) and moment (N*m) */
} page_has;

static page_has what_is_drawn(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o) {
  page_has h = {0, 0, 0, 0, 0.0, 0.0};
  for (int i = 0; i < n; i++) {
    h.trail |= any_trail(drs[i], o->step);
    h.obst |= drs[i]->n_obstacle > 0;
    h.ws |= drs[i]->has_workspace;
    h.meas |= drs[i]->n_meas > 0;
    h.fm = fmax(h.fm, draw_force_max(drs[i], o->step));
    h.mm = fmax(h.mm, draw_moment_max(drs[i], o->step));
  }
  return h;
}

static void legend_loads(legend* g, const tdcr_drawing* dr, const page_has* h) {
  char buf[256];
  double L = 1e3 * draw_force_arrow(dr);
  if (h->fm > 0.0) {
    snprintf(buf, sizeof buf, "force: arrow of %.0f mm = %.3g N", L, h->fm);
    lg_swatch(g, TDCR_DRAW_LOAD_RGB, 2.0, 0, buf);
  }
  if (h->mm > 0.0) {
    snprintf(buf, sizeof buf, "moment: double arrow of %.0f mm = %.3g N*mm", L, 1e3 * h->mm);
    lg_swatch(g, TDCR_DRAW_MOMENT_RGB, 2.0, 0, buf);
    lg_text(g, 30.0, TEXT_RGB, "legend", "(along its axis; the arc turns as it does)");
  }
}

static void legend_meas_keys(legend* g, const tdcr_drawing* dr) {
  char buf[256];
  const double* a = dr->meas_rotation;
  lg_marker(g, 1, 2, TDCR_DRAW_MEASURED_RGB, "measured disk centre");
  lg_swatch(g, TDCR_DRAW_MEASURED_RGB, 1.0, 0, "its error: line to the model's disk");
  if (a[0] != 0.0 || a[1] != 0.0 || a[2] != 0.0) {
    snprintf(buf, sizeof buf, "(rotated (%.3g, %.3g, %.3g) deg, x first)", a[0] * DEG, a[1] * DEG,
             a[2] * DEG);
    lg_text(g, 30.0, TEXT_RGB, "legend", buf);
  }
}

/* what the marks mean: once per page, from the first drawing */
static void legend_keys(legend* g, const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o) {
  const tdcr_robot* r = drs[0]->r;
  char buf[256];
  page_has h = what_is_drawn(drs, n, o);
  lg_swatch(g, TDCR_DRAW_FREE_RGB, 3.0, 0, "free backbone (model's arcs)");
  lg_swatch(g, TDCR_DRAW_LOCKED_RGB, 3.0, 0, "locked portion");
  lg_marker(g, 1, 0, TDCR_DRAW_MECH_RGB, "engaged mechanism");
  lg_marker(g, 0, 0, TDCR_DRAW_MECH_RGB, "mechanism, not engaged");
  snprintf(buf, sizeof buf, "disk, radius %.1f mm%s", 1e3 * draw_disk_radius(r),
           r->disk_radius > 0.0 ? "" : " (default: none given)");
  lg_marker(g, 1, 1, 0x444444, buf);
  if (o->tendons)
    for (int k = 0; k < r->n_tendon; k++) {
      snprintf(buf, sizeof buf, "tendon %d (%.0f deg)", k + 1, r->tendon_angle[k] * DEG);
      lg_swatch(g, draw_tendon_rgb(k), 1.5, 0, buf);
    }
  if (h.trail) lg_swatch(g, TDCR_DRAW_TRAIL_RGB, 2.0, 0, "tip trail of the tension path");
  if (h.trail) lg_text(g, 30.0, TEXT_RGB, "legend", "(open circles: its waypoints;");
  if (h.trail) lg_text(g, 30.0, TEXT_RGB, "legend", "pale: shapes on the path)");
  if (h.obst) lg_marker(g, 1, 1, 0x8a8a8a, "obstacle");
  if (h.ws) lg_swatch(g, 0x777777, 1.0, 1, "workspace box (tip)");
  legend_loads(g, drs[0], &h);
  if (h.meas) legend_meas_keys(g, drs[0]);
  const double* gr = shown_gravity(drs[0], o->step);
  if (gr && (gr[0] != 0.0 || gr[1] != 0.0 || gr[2] != 0.0)) {
    snprintf(buf, sizeof buf, "gravity %.2f m/s^2 (arrow g)",
             sqrt(gr[0] * gr[0] + gr[1] * gr[1] + gr[2] * gr[2]));
    lg_text(g, 0.0, TEXT_RGB, "legend", buf);
  }
  lg_text(g, 0.0, TEXT_RGB, "legend", "axes: base frame x, y, z");
}

static void lock_list(char* buf, size_t n, const draw_shape* s) {
  size_t k = (size_t)snprintf(buf, n, "{");
  for (int i = 0; i < s->n_engaged && k < n; i++)
    k += (size_t)snprintf(buf + k, n - k, "%s%d", i ? ", " : "", s->engaged[i]);
  if (k < n) snprintf(buf + k, n - k, "}");
}

/* a reading's errors, three disks a line */
static void legend_errors(legend* g, const draw_meas* m, unsigned rgb) {
  char buf[512];
  for (int k0 = 0; k0 < m->n; k0 += 3) {
    size_t k = (size_t)snprintf(buf, sizeof buf, "%s", k0 ? "   " : "errors (mm):");
    for (int j = k0; j < m->n && j < k0 + 3 && k < sizeof buf; j++)
      k += (size_t)snprintf(buf + k, sizeof buf - k, " d%d %.2f%s", m->disk[j], 1e3 * m->error[j],
                            j + 1 < m->n ? "," : "");
    lg_text(g, 12.0, rgb, "legend-error", buf);
  }
}

/* the lines of one step (or reading) */
static void legend_step(legend* g, const tdcr_drawing* dr, const draw_shape* s, unsigned rgb) {
  const tdcr_robot* r = s->r;
  char buf[512], locks[256];
  const draw_meas* m = draw_meas_of(dr, s->step);
  lock_list(locks, sizeof locks, s);
  if (m)
    snprintf(buf, sizeof buf, "reading %d (%.40s): locks %s", s->step, m->label, locks);
  else
    snprintf(buf, sizeof buf, "step %d: locks %s", s->step, locks);
  lg_text(g, 0.0, rgb, "legend-step", buf);
  size_t k = (size_t)snprintf(buf, sizeof buf, "tensions");
  for (int c = 0; c < r->n_tendon && k < sizeof buf; c++)
    k += (size_t)snprintf(buf + k, sizeof buf - k, "%s %.3g", c ? "," : "", s->tension[c]);
  if (k < sizeof buf) snprintf(buf + k, sizeof buf - k, " N");
  lg_text(g, 12.0, rgb, "legend", buf);
  if (m) {
    legend_errors(g, m, rgb);
    return;
  }
  const double* p = s->pos + 3 * r->n_disk;
  snprintf(buf, sizeof buf, "tip (%.1f, %.1f, %.1f) mm", 1e3 * p[0], 1e3 * p[1], 1e3 * p[2]);
  lg_text(g, 12.0, rgb, "legend", buf);
}

/* lines a step takes in the legend */
static int step_lines(const tdcr_drawing* dr, int step) {
  const draw_meas* m = draw_meas_of(dr, step);
  return m ? 2 + (m->n + 2) / 3 : 3;
}

/* the steps' lines while they fit above max_y, then how many did not */
static void legend_steps(legend* g, const tdcr_drawing* dr, const tdcr_draw_opts* o, double max_y) {
  int n_step = tdcr_drawing_n_step(dr), left = 0;
  for (int i = 0; i < dr->n_shape; i++) {
    const draw_shape* s = &dr->shape[i];
    if (s->role != TDCR_SHAPE_STEP || !draw_shape_shown(dr, i, o->step)) continue;
    if (left || g->y + (step_lines(dr, s->step) + 1) * LINE_H > max_y) {
      left++;
      continue;
    }
    unsigned rgb = draw_lighten(TDCR_DRAW_FREE_RGB, draw_step_light(dr, s->step, n_step, o->step));
    legend_step(g, dr, s, rgb);
  }
  if (left) {
    char buf[128];
    snprintf(buf, sizeof buf, "... %d more %s (--step K draws one)", left,
             dr->is_meas ? "readings" : "steps");
    lg_text(g, 0.0, TEXT_RGB, "legend", buf);
  }
}

/* the error of the measured points drawn: the caption of a measurements drawing */
static void legend_meas_caption(legend* g, const tdcr_drawing* dr, int shown) {
  double rms, max;
  int step, disk, readings = 0;
  int n = draw_meas_stats(dr, shown, &rms, &max, &step, &disk);
  char buf[256];
  if (!n) return;
  for (int i = 0; i < dr->n_meas; i++) readings += shown == 0 || dr->meas[i].step == shown;
  snprintf(buf, sizeof buf, "measured vs model: %d points, %d reading%s", n, readings,
           readings == 1 ? "" : "s");
  lg_text(g, 0.0, TEXT_RGB, "caption", buf);
  snprintf(buf, sizeof buf, "error RMS %.3f mm, max %.3f mm", 1e3 * rms, 1e3 * max);
  lg_text(g, 0.0, TEXT_RGB, "caption", buf);
  snprintf(buf, sizeof buf, "(largest: reading %d, disk %d)", step, disk);
  lg_text(g, 0.0, TEXT_RGB, "caption", buf);
}

static int count_lines(const char* s) {
  int n = s && *s ? 1 : 0;
  for (; s && *s; s++) n += *s == '\n' && s[1];
  return n;
}

static void legend_lines(legend* g, const char* s, const char* cls) {
  while (s && *s) {
    const char* e = strchr(s, '\n');
    size_t n = e ? (size_t)(e - s) : strlen(s);
    char buf[512];
    snprintf(buf, sizeof buf, "%.*s", (int)(n < 500 ? n : 500), s);
    lg_text(g, 0.0, TEXT_RGB, cls, buf);
    s = e ? e + 1 : NULL;
  }
}

/* lines below the steps of drawing i and of every drawing after it */
static int tail_lines(const tdcr_drawing* const* drs, int i, int n) {
  int t = 0;
  for (int k = i; k < n; k++) {
    t += count_lines(drs[k]->caption) + drs[k]->n_note + (drs[k]->n_meas ? 3 : 0) + 1;
    if (k > i) t += count_lines(drs[k]->title) + 4; /* and a few of its steps */
  }
  return t;
}

double draw_legend(draw_list* l, const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                   double x, double w, double max_y) {
  legend g = {l, x, 20.0, w};
  legend_keys(&g, drs, n, o);
  for (int i = 0; i < n; i++) {
    g.y += 6.0;
    if (drs[i]->title) legend_lines(&g, drs[i]->title, "legend-title");
    legend_steps(&g, drs[i], o, max_y - tail_lines(drs, i, n) * LINE_H);
    legend_lines(&g, drs[i]->caption, "caption");
    legend_meas_caption(&g, drs[i], o->step);
    for (int k = 0; k < drs[i]->n_note; k++) legend_lines(&g, drs[i]->note[k], "note");
  }
  return g.y;
}

/* ------------------------------------------------------------ the page */

static void place_panels(panel* p, int n_panel, const tdcr_draw_opts* o, double area_w) {
  int cols = o->view == TDCR_VIEW_GRID ? 2 : n_panel, rows = o->view == TDCR_VIEW_GRID ? 2 : 1;
  for (int i = 0; i < n_panel; i++) {
    p[i].w = area_w / cols;
    p[i].h = (double)o->height / rows;
    p[i].x0 = (i % cols) * p[i].w;
    p[i].y0 = (double)(i / cols) * p[i].h;
  }
}

/* the largest scale at which every panel's content fits its cell */
static double fit_scale(const panel* p, int n_panel) {
  double s = HUGE_VAL;
  for (int i = 0; i < n_panel; i++) {
    double bw = fmax(p[i].hi[0] - p[i].lo[0], 1e-3), bh = fmax(p[i].hi[1] - p[i].lo[1], 1e-3);
    double aw = p[i].w - 2.0 * PANEL_PAD, ah = p[i].h - PANEL_TOP - PANEL_BOTTOM - 2.0 * PANEL_PAD;
    s = fmin(s, fmin(aw / bw, ah / bh));
  }
  return s > 0.0 ? s : 1.0;
}

static void emit_panel(draw_list* page, panel* p, double s, int n_panel, int step) {
  double cx = p->x0 + 0.5 * p->w;
  double cy =
      p->y0 + PANEL_TOP + PANEL_PAD + 0.5 * (p->h - PANEL_TOP - PANEL_BOTTOM - 2 * PANEL_PAD);
  double ox = cx - s * 0.5 * (p->lo[0] + p->hi[0]), oy = cy + s * 0.5 * (p->lo[1] + p->hi[1]);
  draw_item* g = draw_push(page, DI_GROUP, "panel");
  if (!g) return;
  g->cx = ox;
  g->cy = oy;
  g->rx = s;
  draw_item_text(page, g, "%s", tdcr_view_name(p->view));
  for (int i = 0; i < p->items.n; i++) map_item(page, &p->items.item[i], s, ox, oy);
  panel_title(page, p, n_panel);
  scale_bar(page, p, s);
  gravity_arrow(page, p, step);
  draw_push(page, DI_END, NULL);
}

tdcr_status draw_layout_page(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                             draw_list* page, char* err, size_t err_sz) {
  static const tdcr_view grid[4] = {TDCR_VIEW_FRONT, TDCR_VIEW_SIDE, TDCR_VIEW_TOP, TDCR_VIEW_ISO};
  panel p[8];
  int n_panel = o->view == TDCR_VIEW_GRID ? 4 : n;
  if (n < 1 || n_panel > 8 || (o->view == TDCR_VIEW_GRID && n != 1))
    return draw_fail(err, err_sz, TDCR_EINVAL, "draw: %d drawings on one page (1..8; grid: 1)", n);
  double legend_w = fmin(330.0, 0.36 * o->width), area_w = o->width - legend_w;
  memset(p, 0, sizeof p);
  place_panels(p, n_panel, o, area_w);
  tdcr_status st = TDCR_OK;
  for (int i = 0; i < n_panel; i++) {
    p[i].dr = drs[o->view == TDCR_VIEW_GRID ? 0 : i];
    p[i].view = o->view == TDCR_VIEW_GRID ? grid[i] : o->view;
    tdcr_draw_view_matrix(p[i].view, p[i].V);
    draw_build_panel(p[i].dr, o, p[i].V, &p[i].items);
    if (p[i].items.oom) st = TDCR_ENOMEM;
    if (!draw_list_bounds(&p[i].items, p[i].lo, p[i].hi))
      st = draw_fail(err, err_sz, TDCR_EINVAL, "draw: nothing to draw");
  }
  if (st == TDCR_OK) {
    double s = fit_scale(p, n_panel);
    for (int i = 0; i < n_panel; i++) emit_panel(page, &p[i], s, n_panel, o->step);
    draw_legend(page, drs, n, o, area_w + 8.0, legend_w - 8.0, o->height);
    if (page->oom) st = TDCR_ENOMEM;
  }
  for (int i = 0; i < n_panel; i++) draw_list_release(&p[i].items);
  return st;
}
