/* test_draw_layout.c: the page layout's promises (planner/draw/layout.c,
 * legend.c, text.c), on case 3 of the paper (configs/sequences/case3.yaml
 * on paper-b), read back from the SVG:
 * - Steps apart (TDCR_DRAW_STEPS_APART): one panel per step, one scale and
 *   one frame (panel k's origin is panel 0's shifted by k cell widths), each
 *   panel with its own step's 17 disks only and the earlier steps'
 *   backbones; its tip where the documented projection puts the model's tip
 *   (2e-3 px, the file's 0.001 px printing); refused for two drawings or
 *   the grid; HTML as every step.
 * - Framing: a floor box far larger than the robot and a far post do not
 *   change the scale (the same data-scale as without them, exactly): they
 *   are drawn, cut at the panel's edge (a clipPath), and the legend says
 *   so; a ball near the robot is in the frame (the scale shrinks to keep
 *   it inside the panel); without a scene there is no clipPath at all.
 * - No text leaves the page: with a caption line and a note far wider than
 *   the legend column, and long panel titles, every left-aligned text ends
 *   inside the page (and every panel title inside its panel), measured with
 *   cairo's "sans-serif" as the PNG painter sets it; the wrapped note's
 *   lines, joined, give the note back word for word. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw_fixture.h"

typedef struct fixture {
  tdcr_robot* r;
  tdcr_sequence* seq;
  tdcr_data* d;
  tdcr_drawing* dr;
  double tip[3][3]; /* model tips of the three steps, m */
} fixture;

static int fixture_make(fixture* f) {
  char err[1024] = "";
  char *rp = src_path("configs/robots/paper-b.yaml"),
       *sp = src_path("configs/sequences/case3.yaml");
  memset(f, 0, sizeof *f);
  f->r = tdcr_robot_load(rp, err, sizeof err);
  f->seq = f->r ? tdcr_sequence_load(sp, f->r, err, sizeof err) : NULL;
  free(rp);
  free(sp);
  if (!f->seq) {
    fprintf(stderr, "case 3: %s\n", err);
    return -1;
  }
  f->d = tdcr_data_create(f->r);
  for (int k = 0; k < 3; k++) {
    CHECK(tdcr_solve_step(f->r, f->d, &f->seq->step[k]) == TDCR_OK);
    memcpy(f->tip[k], f->d->pos + 3 * 16, sizeof f->tip[k]);
  }
  tdcr_data_reset(f->r, f->d);
  f->dr = tdcr_drawing_create(f->r);
  int failed = 0;
  CHECK(tdcr_draw_replay(f->dr, f->r, f->d, f->seq->step, NULL, 3, 0.05, 3, &failed) == TDCR_OK);
  CHECK(tdcr_drawing_set_title(f->dr, "case3") == TDCR_OK);
  return 0;
}

static void fixture_free(fixture* f) {
  tdcr_drawing_destroy(f->dr);
  tdcr_data_destroy(f->d);
  tdcr_sequence_destroy(f->seq);
  tdcr_robot_destroy(f->r);
}

/* count of key in the part of s from a to b (b NULL: to the end) */
static int count_in(const char* a, const char* b, const char* key) {
  int n = 0;
  for (const char* p = strstr(a, key); p && (!b || p < b); p = strstr(p + 1, key)) n++;
  return n;
}

/* the i-th panel's start, NULL if none */
static const char* panel_at(const char* svg, int i) {
  const char* p = strstr(svg, "<g class=\"panel\"");
  for (; p && i > 0; i--) p = strstr(p + 1, "<g class=\"panel\"");
  return p;
}

static void test_apart(const fixture* f) {
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.step = TDCR_DRAW_STEPS_APART;
  const tdcr_drawing* drs[2] = {f->dr, f->dr};
  size_t n;
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n);
  CHECK(count_of(svg, "<g class=\"panel\"") == 3);
  panel_map m0 = panel_of(svg, 0);
  double V[9];
  tdcr_draw_view_matrix(TDCR_VIEW_ISO, V);
  double cell = (o.width - fmin(330.0, 0.36 * o.width)) / 3.0; /* layout.c's legend column */
  for (int k = 0; k < 3; k++) {
    const char *a = panel_at(svg, k), *b = panel_at(svg, k + 1);
    panel_map m = panel_of(svg, k);
    CHECK(m.s == m0.s);                       /* one scale */
    CHECK_NEAR(m.ox - m0.ox, k * cell, 2e-6); /* one frame: data-ox prints 1e-6 px */
    CHECK_NEAR(m.oy, m0.oy, 2e-6);
    for (int j = 1; j <= 3; j++) {
      char key[64];
      snprintf(key, sizeof key, "class=\"disk\" data-step=\"%d\"", j);
      CHECK(count_in(a, b, key) == (j == k + 1 ? 17 : 0));
      snprintf(key, sizeof key, "class=\"backbone-earlier\" data-step=\"%d\"", j);
      CHECK(count_in(a, b, key) == (j <= k ? 1 : 0));
    }
    char key[64];
    snprintf(key, sizeof key, "class=\"tip\" data-step=\"%d\"", k + 1);
    const char* t = a ? strstr(a, key) : NULL;
    CHECK(t && (!b || t < b));
    double x, y;
    px_of(V, m, f->tip[k], &x, &y);
    if (t) {
      CHECK_NEAR(attr_of(t, "cx"), x, 2e-3);
      CHECK_NEAR(attr_of(t, "cy"), y, 2e-3);
    }
  }
  CHECK(strstr(svg, "backbones of the steps before") != NULL);
  free(svg);
  /* refused: two drawings, the grid */
  FILE* fp = tmpfile();
  char err[256] = "";
  CHECK(tdcr_draw_write(drs, 2, &o, TDCR_DRAW_SVG, fp, err, sizeof err) == TDCR_EINVAL);
  CHECK(strstr(err, "steps apart") != NULL);
  o.view = TDCR_VIEW_GRID;
  CHECK(tdcr_draw_write(drs, 1, &o, TDCR_DRAW_PNG, fp, err, sizeof err) == TDCR_EINVAL);
  CHECK(fp && ftell(fp) == 0);
  fclose(fp);
  /* HTML: every step, as with 0 */
  o.view = TDCR_VIEW_ISO;
  char* apart = render(drs, 1, &o, TDCR_DRAW_HTML, &n);
  o.step = 0;
  size_t n0;
  char* all = render(drs, 1, &o, TDCR_DRAW_HTML, &n0);
  CHECK(n == n0 && memcmp(apart, all, n) == 0);
  free(apart);
  free(all);
}

static tdcr_obstacle box(double cx, double cy, double cz, double sx, double sy, double sz) {
  tdcr_obstacle b;
  memset(&b, 0, sizeof b);
  b.kind = TDCR_OBSTACLE_BOX;
  b.center[0] = cx, b.center[1] = cy, b.center[2] = cz;
  b.size[0] = sx, b.size[1] = sy, b.size[2] = sz;
  return b;
}

static tdcr_obstacle sphere(double cx, double cy, double cz, double rad) {
  tdcr_obstacle s;
  memset(&s, 0, sizeof s);
  s.kind = TDCR_OBSTACLE_SPHERE;
  s.center[0] = cx, s.center[1] = cy, s.center[2] = cz;
  s.radius = rad;
  return s;
}

/* the SVG of case 3 (iso, every step) in a scene of n obstacles */
static char* scene_svg(const fixture* f, tdcr_obstacle* ob, int n, int workspace) {
  tdcr_scene sc;
  memset(&sc, 0, sizeof sc);
  sc.n_obstacle = n;
  sc.obstacle = ob;
  sc.has_workspace = workspace;
  for (int i = 0; i < 3; i++) {
    sc.workspace_min[i] = i == 2 ? 0.0 : -0.6;
    sc.workspace_max[i] = 0.6;
  }
  CHECK(tdcr_drawing_set_scene(f->dr, &sc) == TDCR_OK);
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  const tdcr_drawing* drs[1] = {f->dr};
  size_t len;
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &len);
  CHECK(tdcr_drawing_set_scene(f->dr, NULL) == TDCR_OK);
  return svg;
}

static void test_framing(const fixture* f) {
  char* bare = scene_svg(f, NULL, 0, 0);
  CHECK(count_of(bare, "<clipPath") == 0);
  CHECK(strstr(bare, "framed on the robot") == NULL);
  /* a 1.2 m floor under the base, a post 0.5 m away and a wide workspace */
  tdcr_obstacle far[2] = {box(0, 0, -0.05, 1.2, 1.2, 0.08), box(-0.5, -0.5, 0.1, 0.02, 0.02, 0.2)};
  char* floor = scene_svg(f, far, 2, 1);
  CHECK(panel_of(floor, 0).s == panel_of(bare, 0).s); /* the same scale to the bit */
  CHECK(panel_of(floor, 0).ox == panel_of(bare, 0).ox);
  CHECK(count_of(floor, "<clipPath") == 1);
  CHECK(count_of(floor, "<g class=\"framed\" clip-path=\"url(#clip-0)\"") == 1);
  CHECK(count_of(floor, "class=\"obstacle\" data-index=\"0\"") >= 1); /* drawn, as context */
  CHECK(count_of(floor, "class=\"obstacle\" data-index=\"1\"") >= 1);
  CHECK(count_of(floor, "class=\"workspace\"") == 12);
  CHECK(strstr(floor, "framed on the robot") != NULL);
  /* the clip is the panel's cell between its title and scale-bar strips */
  const char* c = strstr(floor, "<clipPath");
  c = c ? strstr(c, "<rect") : NULL;
  CHECK(c && attr_of(c, "x") == 0.0 && attr_of(c, "y") == 24.0 &&
        fabs(attr_of(c, "height") - (750.0 - 24.0 - 34.0)) < 1e-9);
  /* a ball 40 mm above the highest tip (in the view: up is (-x + y + 2z)/sqrt 6)
     is in the frame: the scale shrinks */
  tdcr_obstacle near[1] = {sphere(0.0, 0.0, 0.3, 0.02)};
  char* ball = scene_svg(f, near, 1, 0);
  CHECK(count_of(ball, "<clipPath") == 0);
  CHECK(panel_of(ball, 0).s < panel_of(bare, 0).s);
  /* ... and inside the panel: the ball's outline within the cell */
  const char* e = strstr(ball, "<ellipse class=\"obstacle\" data-index=\"0\"");
  CHECK(e != NULL);
  if (e) {
    double cx = attr_of(e, "cx"), rx = attr_of(e, "rx"), cy = attr_of(e, "cy");
    CHECK(cx + rx <= 670.0 && cx - rx >= 0.0 && cy - rx >= 24.0 && cy + rx <= 716.0);
  }
  free(bare);
  free(floor);
  free(ball);
}

/* unescape the SVG's entities into out */
static void unescape(const char* s, char* out, size_t n) {
  static const char* ent[4][2] = {{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}, {"&quot;", "\""}};
  size_t k = 0;
  while (*s && k + 1 < n) {
    int done = 0;
    for (int i = 0; i < 4 && !done; i++)
      if (strncmp(s, ent[i][0], strlen(ent[i][0])) == 0) {
        out[k++] = ent[i][1][0];
        s += strlen(ent[i][0]);
        done = 1;
      }
    if (!done) out[k++] = *s++;
  }
  out[k] = '\0';
}

/* the content of the text element at p, unescaped */
static void text_of(const char* p, char* out, size_t n) {
  const char* a = strchr(p, '>');
  const char* b = a ? strstr(a, "</text>") : NULL;
  char raw[2048] = "";
  if (a && b && (size_t)(b - a - 1) < sizeof raw) {
    memcpy(raw, a + 1, (size_t)(b - a - 1));
    raw[b - a - 1] = '\0';
  }
  unescape(raw, out, n);
}

static double width_of(cairo_t* cr, const char* s, double size) {
  cairo_text_extents_t e;
  cairo_set_font_size(cr, size);
  cairo_text_extents(cr, s, &e);
  return e.x_advance;
}

static void test_text_inside(const fixture* f) {
  static const char* note =
      "the plan's tensions reversed (rank 12) miss the shape by 43.2 mm; shown: {16} -> {8,16} "
      "refined, the best that reaches it (rank 4), and this note goes on well past the column";
  tdcr_drawing* two = tdcr_drawing_create(f->r);
  tdcr_data_reset(f->r, f->d);
  CHECK(tdcr_draw_replay(two, f->r, f->d, f->seq->step, NULL, 3, 0.05, 3, NULL) == TDCR_OK);
  CHECK(tdcr_drawing_set_title(two, "a title far too long to fit into the panel of its drawing") ==
        TDCR_OK);
  CHECK(tdcr_drawing_set_caption(
            two, "plan {16} -> {8,16} (counterpart): goal NOT reached, with more words after it") ==
        TDCR_OK);
  CHECK(tdcr_drawing_add_note(two, note) == TDCR_OK);
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = TDCR_VIEW_FRONT;
  const tdcr_drawing* drs[2] = {f->dr, two};
  size_t n;
  char* svg = render(drs, 2, &o, TDCR_DRAW_SVG, &n);
  cairo_surface_t* sf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(sf);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  int n_text = 0, n_title = 0, inside = 1, in_panel = 1;
  double cell = (o.width - fmin(330.0, 0.36 * o.width)) / 2.0;
  char joined[4096] = "", buf[2048];
  for (const char* p = strstr(svg, "<text"); p; p = strstr(p + 1, "<text")) {
    const char* end = strchr(p, '>');
    if (strstr(p, "text-anchor") && strstr(p, "text-anchor") < end) continue; /* centred */
    text_of(p, buf, sizeof buf);
    double x = attr_of(p, "x"), w = width_of(cr, buf, attr_of(p, "font-size"));
    n_text++;
    if (x + w > o.width) {
      inside = 0;
      fprintf(stderr, "text beyond the page: %.1f + %.1f: %s\n", x, w, buf);
    }
    if (strncmp(p, "<text class=\"panel-title\"", 25) == 0) {
      n_title++;
      double x0 = floor(x / cell) * cell; /* its cell */
      if (x + w > x0 + cell) in_panel = 0;
    }
    if (strncmp(p, "<text class=\"note\"", 18) == 0) {
      if (joined[0]) strcat(joined, " ");
      strcat(joined, buf);
    }
  }
  CHECK(n_text > 30 && inside);
  CHECK(n_title == 2 && in_panel);
  CHECK(strcmp(joined, note) == 0); /* wrapped, word for word */
  CHECK(count_of(svg, "<text class=\"note\"") >= 3);
  cairo_destroy(cr);
  cairo_surface_destroy(sf);
  tdcr_drawing_destroy(two);
  free(svg);
}

int main(void) {
  tdcr_gsl_error_handler_off();
  fixture f;
  if (fixture_make(&f) == 0) {
    test_apart(&f);
    test_framing(&f);
    test_text_inside(&f);
  }
  fixture_free(&f);
  return check_report("test_draw_layout");
}
