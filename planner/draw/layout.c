/* layout.c: pass 2, the page in pixels.
 *
 * The page is a row of panels (one per drawing; grid: 2 x 2 views of one
 * drawing) and a legend column on the right. Every panel's view-space
 * items are fitted with one scale for the whole page (px/m, the largest
 * that fits every panel), so panels compare in true size, and mapped with
 *   x = ox + scale * u,  y = oy - scale * v
 * (tdcr_draw.h); each panel is a group that states its view, scale and
 * origin; the scale fits the robot and what is near it (frame_panel), and
 * a larger scene around it is cut at the panel's edge. Then the pixel-sized
 * parts: the panel's title, its scale bar (a
 * round number of mm near a quarter of the panel's width), the gravity
 * arrow (g projected into the view; a circle when seen end-on), and the
 * legend (legend.c).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw_internal.h"

#define PANEL_TOP 24.0    /* title strip, px */
#define PANEL_BOTTOM 34.0 /* scale bar strip, px */
#define PANEL_PAD 16.0

typedef struct panel {
  const tdcr_drawing* dr;
  tdcr_view view;
  double V[9];
  double x0, y0, w, h; /* cell, px */
  draw_list items;     /* view space */
  double lo[2], hi[2]; /* what the scale fits (the frame), view space */
  int framed;          /* 1: some of the scene lies outside the frame: cut at the edge */
  int step;            /* the steps it draws: the page's (0: all), or its own (steps apart) */
  int apart;           /* 1: one of the page's steps drawn apart */
} panel;

/* ------------------------------------------------------------ helpers */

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

/* ------------------------------------------------------------ panel overlays */

static void scale_bar(draw_list* l, const panel* p, double s) {
  double mm = nice_mm(0.25 * p->w, s), len = 1e-3 * mm * s, x = p->x0 + PANEL_PAD;
  double y = p->y0 + p->h - 14.0;
  char buf[32];
  draw_item* it = draw_push_segment(l, x, y, x + len, y, DRAW_TEXT_RGB, 2.0, "scalebar");
  if (it) it->size = mm;
  draw_push_segment(l, x, y - 4, x, y + 4, DRAW_TEXT_RGB, 1.0, "scalebar-tick");
  draw_push_segment(l, x + len, y - 4, x + len, y + 4, DRAW_TEXT_RGB, 1.0, "scalebar-tick");
  fmt_mm(buf, sizeof buf, mm);
  draw_push_text(l, x + len + 6.0, y + 4.0, 12.0, DRAW_TEXT_RGB, "scalebar-label", buf);
}

static void gravity_arrow(draw_list* l, const panel* p, int step) {
  const double* g = draw_shown_gravity(p->dr, step);
  double gn = g ? sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) : 0.0;
  if (!(gn > 0.0)) return;
  double uv[2], gu[3] = {g[0] / gn, g[1] / gn, g[2] / gn};
  draw_project(p->V, gu, uv);
  double cx = p->x0 + p->w - PANEL_PAD - 20.0, cy = p->y0 + PANEL_TOP + 26.0, L = 20.0;
  double len = hypot(uv[0], uv[1]);
  draw_push_text(l, cx - 24.0, cy + 4.0, 12.0, DRAW_TEXT_RGB, "gravity-label", "g");
  if (len < 0.2) { /* along the line of sight: into (x) or out of (dot) the page */
    draw_item* it = draw_push(l, DI_MARKER, "gravity");
    if (!it) return;
    it->shape = 1;
    it->cx = cx;
    it->cy = cy;
    it->size = 14.0;
    it->stroke = DRAW_TEXT_RGB;
    it->width = 1.5;
    double d = p->V[6] * gu[0] + p->V[7] * gu[1] + p->V[8] * gu[2];
    if (d < 0.0) {
      draw_push_segment(l, cx - 4, cy - 4, cx + 4, cy + 4, DRAW_TEXT_RGB, 1.5, "gravity");
      draw_push_segment(l, cx - 4, cy + 4, cx + 4, cy - 4, DRAW_TEXT_RGB, 1.5, "gravity");
    } else {
      draw_item* dot = draw_push(l, DI_MARKER, "gravity");
      if (!dot) return;
      dot->shape = 1;
      dot->cx = cx;
      dot->cy = cy;
      dot->size = 3.0;
      dot->fill = DRAW_TEXT_RGB;
      dot->fill_a = 1.0;
    }
    return;
  }
  double ux = uv[0] / len, uy = -uv[1] / len; /* page y is down */
  double x0 = cx - 0.5 * L * ux, y0 = cy - 0.5 * L * uy, x1 = cx + 0.5 * L * ux,
         y1 = cy + 0.5 * L * uy;
  draw_push_segment(l, x0, y0, x1, y1, DRAW_TEXT_RGB, 1.5, "gravity");
  double head[6] = {x1,
                    y1,
                    x1 - 7 * ux - 3.5 * uy,
                    y1 - 7 * uy + 3.5 * ux,
                    x1 - 7 * ux + 3.5 * uy,
                    y1 - 7 * uy - 3.5 * ux};
  draw_item* it = draw_push(l, DI_POLY, "gravity");
  if (!it) return;
  it->fill = it->stroke = DRAW_TEXT_RGB;
  it->fill_a = 1.0;
  draw_item_points(l, it, head, 3);
}

static void panel_title(draw_list* l, const panel* p, int n_panel) {
  char buf[300];
  const char* t = p->dr->title;
  if (p->apart)
    snprintf(buf, sizeof buf, "step %d, %s view", p->step, tdcr_view_name(p->view));
  else if (t && (p->view == TDCR_VIEW_GRID || n_panel == 1))
    snprintf(buf, sizeof buf, "%s view", tdcr_view_name(p->view));
  else
    snprintf(buf, sizeof buf, "%.240s%s%s view", t ? t : "", t ? ", " : "",
             tdcr_view_name(p->view));
  char fit[300];
  draw_fit_text(fit, sizeof fit, buf, 13.0, p->w - 2.0 * PANEL_PAD); /* inside its panel */
  draw_item* it =
      draw_push_text(l, p->x0 + PANEL_PAD, p->y0 + 17.0, 13.0, DRAW_TEXT_RGB, "panel-title", fit);
  if (it) it->anchor = 0;
}

/* ------------------------------------------------------------ the page */

/* cells of a page: grid 2 x 2, up to 4 panels in a row, 5 to 8 in two rows */
static void place_panels(panel* p, int n_panel, const tdcr_draw_opts* o, double area_w) {
  int cols = o->view == TDCR_VIEW_GRID ? 2 : n_panel, rows = o->view == TDCR_VIEW_GRID ? 2 : 1;
  if (o->view != TDCR_VIEW_GRID && n_panel > 4) cols = (n_panel + 1) / 2, rows = 2;
  for (int i = 0; i < n_panel; i++) {
    p[i].w = area_w / cols;
    p[i].h = (double)o->height / rows;
    p[i].x0 = (i % cols) * p[i].w;
    p[i].y0 = (double)(i / cols) * p[i].h;
  }
}

/* an item of the scene (obstacles, the workspace box): its group, else -1 */
static int scene_group(const draw_item* it, int n_obstacle) {
  if (!it->cls) return -1;
  if (strcmp(it->cls, "workspace") == 0) return n_obstacle;
  if (strncmp(it->cls, "obstacle", 8) == 0 && it->index >= 0) return it->index;
  return -1;
}

/* The panel's frame, what the scale fits: everything but the scene (the
 * robot, its trails and waypoints, the axes, loads, measured points), and
 * every obstacle and the workspace box that lies within half the frame's
 * size of it. A larger or farther one (a floor, a wall, a wide workspace)
 * is context: still drawn (its fill half as opaque), but cut at the
 * panel's edge (p->framed), so that it cannot shrink the robot to a
 * corner of the picture. Returns 0
 * when the panel has nothing to draw. */
static int frame_panel(panel* p) {
  int n_group = p->dr->n_obstacle + 1, any = 0;
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  for (int i = 0; i < p->items.n; i++)
    if (scene_group(&p->items.item[i], p->dr->n_obstacle) < 0)
      any |= draw_item_bounds(&p->items.item[i], lo, hi);
  if (!any) return draw_list_bounds(&p->items, p->lo, p->hi); /* only a scene */
  double m = 0.5 * fmax(hi[0] - lo[0], hi[1] - lo[1]);
  memcpy(p->lo, lo, sizeof lo);
  memcpy(p->hi, hi, sizeof hi);
  for (int k = 0; k < n_group; k++) {
    double glo[2] = {HUGE_VAL, HUGE_VAL}, ghi[2] = {-HUGE_VAL, -HUGE_VAL};
    int has = 0;
    for (int i = 0; i < p->items.n; i++)
      if (scene_group(&p->items.item[i], p->dr->n_obstacle) == k)
        has |= draw_item_bounds(&p->items.item[i], glo, ghi);
    if (!has) continue;
    if (glo[0] >= lo[0] - m && glo[1] >= lo[1] - m && ghi[0] <= hi[0] + m && ghi[1] <= hi[1] + m)
      for (int a = 0; a < 2; a++) {
        p->lo[a] = fmin(p->lo[a], glo[a]);
        p->hi[a] = fmax(p->hi[a], ghi[a]);
      }
    else { /* context: lighter, under the robot */
      p->framed = 1;
      for (int i = 0; i < p->items.n; i++)
        if (scene_group(&p->items.item[i], p->dr->n_obstacle) == k) p->items.item[i].fill_a *= 0.5;
    }
  }
  return 1;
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

static void emit_panel(draw_list* page, panel* p, int index, double s, int n_panel) {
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
  if (p->framed) { /* cut between the title and the scale bar strips */
    double r[4] = {p->x0, p->y0 + PANEL_TOP, p->x0 + p->w, p->y0 + p->h - PANEL_BOTTOM};
    draw_item* c = draw_push(page, DI_CLIP, "framed");
    if (!c) return;
    c->index = index;
    draw_item_points(page, c, r, 2);
  }
  for (int i = 0; i < p->items.n; i++) map_item(page, &p->items.item[i], s, ox, oy);
  if (p->framed) draw_push(page, DI_END, NULL);
  panel_title(page, p, n_panel);
  scale_bar(page, p, s);
  gravity_arrow(page, p, p->step);
  draw_push(page, DI_END, NULL);
}

tdcr_status draw_layout_page(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                             draw_list* page, char* err, size_t err_sz) {
  static const tdcr_view grid[4] = {TDCR_VIEW_FRONT, TDCR_VIEW_SIDE, TDCR_VIEW_TOP, TDCR_VIEW_ISO};
  panel p[8];
  int apart = o->step == TDCR_DRAW_STEPS_APART, n_panel = o->view == TDCR_VIEW_GRID ? 4 : n;
  int steps[8];
  if (apart && n == 1 && o->view != TDCR_VIEW_GRID) { /* a panel per step with a shape */
    n_panel = 0;
    for (int k = 1; k <= tdcr_drawing_n_step(drs[0]); k++)
      if (tdcr_drawing_has_step(drs[0], k)) {
        if (n_panel == 8)
          return draw_fail(err, err_sz, TDCR_EINVAL, "draw: more than 8 steps apart");
        steps[n_panel++] = k;
      }
  } else if (apart) {
    return draw_fail(err, err_sz, TDCR_EINVAL, "draw: steps apart: one drawing in one view");
  }
  if (n < 1 || n_panel > 8 || (o->view == TDCR_VIEW_GRID && n != 1))
    return draw_fail(err, err_sz, TDCR_EINVAL, "draw: %d drawings on one page (1..8; grid: 1)", n);
  double legend_w = fmin(330.0, 0.36 * o->width), area_w = o->width - legend_w;
  memset(p, 0, sizeof p);
  place_panels(p, n_panel, o, area_w);
  tdcr_status st = TDCR_OK;
  tdcr_draw_opts all = *o; /* what the legend lists: every step */
  if (apart) all.step = 0;
  for (int i = 0; i < n_panel; i++) {
    tdcr_draw_opts po = *o;
    p[i].dr = drs[o->view == TDCR_VIEW_GRID || apart ? 0 : i];
    p[i].view = o->view == TDCR_VIEW_GRID ? grid[i] : o->view;
    p[i].apart = apart;
    p[i].step = po.step = apart ? steps[i] : o->step;
    tdcr_draw_view_matrix(p[i].view, p[i].V);
    if (apart) draw_build_earlier(p[i].dr, p[i].step, p[i].V, o->disk_points, &p[i].items);
    draw_build_panel(p[i].dr, &po, p[i].V, &p[i].items);
    if (p[i].items.oom) st = TDCR_ENOMEM;
    if (!frame_panel(&p[i])) st = draw_fail(err, err_sz, TDCR_EINVAL, "draw: nothing to draw");
  }
  if (st == TDCR_OK && apart) /* one frame for all: the base stays put from panel to panel */
    for (int i = 1; i < n_panel; i++)
      for (int a = 0; a < 2; a++) {
        p[0].lo[a] = fmin(p[0].lo[a], p[i].lo[a]);
        p[0].hi[a] = fmax(p[0].hi[a], p[i].hi[a]);
      }
  for (int i = 1; apart && st == TDCR_OK && i < n_panel; i++) {
    memcpy(p[i].lo, p[0].lo, sizeof p[0].lo);
    memcpy(p[i].hi, p[0].hi, sizeof p[0].hi);
  }
  if (st == TDCR_OK) {
    double s = fit_scale(p, n_panel);
    unsigned flags = 0;
    for (int i = 0; i < n_panel; i++) {
      emit_panel(page, &p[i], i, s, n_panel);
      if (p[i].framed) flags |= DRAW_LEGEND_FRAMED;
    }
    if (apart) flags |= DRAW_LEGEND_APART;
    draw_legend(page, drs, n, &all, area_w + 8.0, legend_w - 8.0, o->height, flags);
    if (page->oom) st = TDCR_ENOMEM;
  }
  for (int i = 0; i < n_panel; i++) draw_list_release(&p[i].items);
  return st;
}
