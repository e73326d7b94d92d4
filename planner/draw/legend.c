/* legend.c: the legend column of a page (and of the HTML view): what the
 * colours and marks mean, the disk radius, tendons, each step's locks,
 * tensions and tip (a reading's: its errors per disk), the caption (a
 * measurements drawing's: the RMS and largest error) and notes. Steps that
 * do not fit the page's height are counted, not listed.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw_internal.h"

#define LINE_H 15.0        /* legend line height, px */
#define FONT 12.0          /* legend text size, px */
#define WRAP_INDENT 12.0   /* a wrapped line's continuation, px further in */
#define MIN_WRAP_W 80.0    /* narrower than this, a line is shortened, not wrapped */
#define SVG_FONT_ROOM 1.05 /* a line may be this much wider in an SVG viewer's font */
#define DEG (180.0 / 3.14159265358979323846)

typedef struct legend {
  draw_list* l;
  double x, y, w;
  unsigned flags; /* DRAW_LEGEND_* */
} legend;

/* The next line of s from indent on: its length (wrapped at a space, or
 * shortened when the column is too narrow to wrap into) into *k, the text
 * to show into buf. */
static void lg_line(const legend* g, double indent, const char* s, char* buf, size_t n, size_t* k) {
  double w = (g->w - indent) / SVG_FONT_ROOM;
  if (w < MIN_WRAP_W) {
    draw_fit_text(buf, n, s, FONT, w);
    *k = strlen(s);
    return;
  }
  *k = draw_wrap_text(s, FONT, w);
  snprintf(buf, n, "%.*s", (int)*k, s);
}

/* A line of text from indent px on; one too wide for the column goes on
 * below, indented (no text leaves the page). */
static void lg_text(legend* g, double indent, unsigned rgb, const char* cls, const char* s) {
  for (double in = indent;; in = indent + WRAP_INDENT) {
    char buf[1024];
    size_t k;
    lg_line(g, in, s, buf, sizeof buf, &k);
    draw_push_text(g->l, g->x + in, g->y + 4.0, FONT, rgb, cls, buf);
    g->y += LINE_H;
    for (s += k; *s == ' ';) s++;
    if (!*s) break;
  }
}

/* the lines lg_text takes for s */
static int lg_count(const legend* g, double indent, const char* s) {
  int n = 0;
  for (double in = indent;; in = indent + WRAP_INDENT) {
    char buf[1024];
    size_t k;
    lg_line(g, in, s, buf, sizeof buf, &k);
    n++;
    for (s += k; *s == ' ';) s++;
    if (!*s) return n;
  }
}

static void lg_swatch(legend* g, unsigned rgb, double width, int dash, const char* s) {
  draw_item* it =
      draw_push_segment(g->l, g->x, g->y, g->x + 22.0, g->y, rgb, width, "legend-swatch");
  if (it) it->dash = dash;
  lg_text(g, 30.0, DRAW_TEXT_RGB, "legend", s);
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
  lg_text(g, 30.0, DRAW_TEXT_RGB, "legend", s);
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
    lg_text(g, 30.0, DRAW_TEXT_RGB, "legend", "(along its axis; the arc turns as it does)");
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
    lg_text(g, 30.0, DRAW_TEXT_RGB, "legend", buf);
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
  if (h.trail) lg_text(g, 30.0, DRAW_TEXT_RGB, "legend", "(open circles: its waypoints;");
  if (h.trail) lg_text(g, 30.0, DRAW_TEXT_RGB, "legend", "pale: shapes on the path)");
  if (h.obst) lg_marker(g, 1, 1, 0x8a8a8a, "obstacle");
  if (h.ws) lg_swatch(g, 0x777777, 1.0, 1, "workspace box (tip)");
  legend_loads(g, drs[0], &h);
  if (h.meas) legend_meas_keys(g, drs[0]);
  const double* gr = draw_shown_gravity(drs[0], o->step);
  if (gr && (gr[0] != 0.0 || gr[1] != 0.0 || gr[2] != 0.0)) {
    snprintf(buf, sizeof buf, "gravity %.2f m/s^2 (arrow g)",
             sqrt(gr[0] * gr[0] + gr[1] * gr[1] + gr[2] * gr[2]));
    lg_text(g, 0.0, DRAW_TEXT_RGB, "legend", buf);
  }
  lg_text(g, 0.0, DRAW_TEXT_RGB, "legend", "axes: base frame x, y, z");
  if (g->flags & DRAW_LEGEND_APART)
    lg_swatch(g, DRAW_EARLIER_RGB, 2.5, 0, "backbones of the steps before");
  if (g->flags & DRAW_LEGEND_FRAMED)
    lg_text(g, 0.0, DRAW_TEXT_RGB, "legend",
            "framed on the robot: farther or larger obstacles and the workspace are cut at "
            "the edge");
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
    /* apart, every step has its full colour in its own panel */
    double light =
        g->flags & DRAW_LEGEND_APART ? 0.0 : draw_step_light(dr, s->step, n_step, o->step);
    unsigned rgb = draw_lighten(TDCR_DRAW_FREE_RGB, light);
    legend_step(g, dr, s, rgb);
  }
  if (left) {
    char buf[128];
    snprintf(buf, sizeof buf, "... %d more %s (--step K draws one)", left,
             dr->is_meas ? "readings" : "steps");
    lg_text(g, 0.0, DRAW_TEXT_RGB, "legend", buf);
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
  lg_text(g, 0.0, DRAW_TEXT_RGB, "caption", buf);
  snprintf(buf, sizeof buf, "error RMS %.3f mm, max %.3f mm", 1e3 * rms, 1e3 * max);
  lg_text(g, 0.0, DRAW_TEXT_RGB, "caption", buf);
  snprintf(buf, sizeof buf, "(largest: reading %d, disk %d)", step, disk);
  lg_text(g, 0.0, DRAW_TEXT_RGB, "caption", buf);
}

/* Lines of a text of '\n'-separated lines: drawn (g->l set) or counted. */
static int legend_block(legend* g, const char* s, const char* cls, int draw) {
  int lines = 0;
  while (s && *s) {
    const char* e = strchr(s, '\n');
    size_t n = e ? (size_t)(e - s) : strlen(s);
    char buf[512];
    snprintf(buf, sizeof buf, "%.*s", (int)(n < 500 ? n : 500), s);
    if (draw)
      lg_text(g, 0.0, DRAW_TEXT_RGB, cls, buf);
    else
      lines += lg_count(g, 0.0, buf);
    s = e ? e + 1 : NULL;
  }
  return lines;
}

static void legend_lines(legend* g, const char* s, const char* cls) {
  legend_block(g, s, cls, 1);
}

/* lines below the steps of drawing i and of every drawing after it */
static int tail_lines(legend* g, const tdcr_drawing* const* drs, int i, int n) {
  int t = 0;
  for (int k = i; k < n; k++) {
    t += legend_block(g, drs[k]->caption, NULL, 0) + (drs[k]->n_meas ? 3 : 0) + 1;
    for (int j = 0; j < drs[k]->n_note; j++) t += legend_block(g, drs[k]->note[j], NULL, 0);
    if (k > i) t += legend_block(g, drs[k]->title, NULL, 0) + 4; /* and a few of its steps */
  }
  return t;
}

double draw_legend(draw_list* l, const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                   double x, double w, double max_y, unsigned flags) {
  legend g = {l, x, 20.0, w, flags};
  legend_keys(&g, drs, n, o);
  for (int i = 0; i < n; i++) {
    g.y += 6.0;
    if (drs[i]->title) legend_lines(&g, drs[i]->title, "legend-title");
    legend_steps(&g, drs[i], o, max_y - tail_lines(&g, drs, i, n) * LINE_H);
    legend_lines(&g, drs[i]->caption, "caption");
    legend_meas_caption(&g, drs[i], o->step);
    for (int k = 0; k < drs[i]->n_note; k++) legend_lines(&g, drs[i]->note[k], "note");
  }
  return g.y;
}
