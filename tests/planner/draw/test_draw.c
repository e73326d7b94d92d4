/* test_draw.c: the drawing library (planner/draw/) and the backbone curve
 * it draws (model/arc_point.c).
 *
 * - tdcr_arc_point is the model's curve: at s = l/n it is disk j's frame
 *   (forward kinematics), at s = 0 disk j-1's; a constant planar curvature
 *   k is the circle ((1 - cos ks)/k, 0, sin(ks)/k); the curve is
 *   inextensible (fine chords sum to the subsegment length); straight at
 *   kappa = 0.
 * - SVG of Case 3: n+1 disk ellipses per step; each disk's ellipse has the
 *   semi-axes of a circle of the disk radius seen orthographically, rho s
 *   and rho s |n . w| (n the disk's normal, w the view direction); the tip
 *   marker at the projected model tip; one scale for the panels of a page;
 *   byte-identical output for the same input.
 * - PNG (decoded with cairo): page size, backbone colour at the tip.
 * - statuses: an unconverged state is never a shape; bad options.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "draw_fixture.h"

/* ------------------------------------------------------------ the curve */

static void test_arc_point(void) {
  tdcr_robot* r = tdcr_robot_create(8, 3, 3, 2);
  CHECK(r && tdcr_robot_finalize(r, NULL, 0) == TDCR_OK);
  tdcr_data* d = tdcr_data_create(r);
  /* a twisted, bent configuration: the curve must meet every disk frame */
  for (int j = 0; j < r->n_disk; j++) {
    d->q[3 * j] = 4.0 + j;
    d->q[3 * j + 1] = -2.0 + 0.5 * j;
    d->q[3 * j + 2] = 1.5 - 0.3 * j;
  }
  tdcr_forward(r, d);
  double worst_p = 0.0, worst_R = 0.0, p[3], R[9];
  for (int j = 1; j <= r->n_disk; j++) {
    tdcr_arc_point(r, d->q, d->pos, d->rot, j, r->seg_length, p, R);
    for (int i = 0; i < 3; i++) worst_p = fmax(worst_p, fabs(p[i] - d->pos[3 * j + i]));
    for (int i = 0; i < 9; i++) worst_R = fmax(worst_R, fabs(R[i] - d->rot[9 * j + i]));
    tdcr_arc_point(r, d->q, d->pos, d->rot, j, 0.0, p, R);
    for (int i = 0; i < 3; i++) worst_p = fmax(worst_p, fabs(p[i] - d->pos[3 * (j - 1) + i]));
  }
  CHECK(worst_p < 1e-15 && worst_R < 1e-14);
  /* inextensible: 200 chords of subsegment 3 fall short of l/n by the chord
     error of an arc of curvature kappa, l kappa^2 h^2 / 24 (twist does not
     move the centre line) */
  double len = 0.0, a[3], b[3];
  tdcr_arc_point(r, d->q, d->pos, d->rot, 3, 0.0, a, NULL);
  for (int i = 1; i <= 200; i++) {
    tdcr_arc_point(r, d->q, d->pos, d->rot, 3, r->seg_length * i / 200, b, NULL);
    len += sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                (b[2] - a[2]) * (b[2] - a[2]));
    memcpy(a, b, sizeof a);
  }
  double kap2 = d->q[6] * d->q[6] + d->q[7] * d->q[7], h = r->seg_length / 200;
  double deficit = r->seg_length * kap2 * h * h / 24.0;
  CHECK_NEAR(r->seg_length - len, deficit, 0.02 * deficit);
  /* constant planar curvature: a circle of radius 1/k, and straight at k = 0 */
  double k = 12.5, kq[3] = {k, 0.0, 0.0}, zero[3] = {0, 0, 0};
  for (double s = 0.0; s <= 0.2; s += 0.05) {
    tdcr_arc_local(kq, s, p, NULL);
    CHECK_NEAR(p[0], (1.0 - cos(k * s)) / k, 1e-15);
    CHECK_NEAR(p[1], 0.0, 1e-15);
    CHECK_NEAR(p[2], sin(k * s) / k, 1e-15);
    tdcr_arc_local(zero, s, p, R);
    CHECK_NEAR(p[0], 0.0, 0.0);
    CHECK_NEAR(p[2], s, 1e-17);
    CHECK_NEAR(R[8], 1.0, 0.0);
  }
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* ------------------------------------------------------------ case 3 */

typedef struct fixture {
  tdcr_robot* r;
  tdcr_sequence* seq;
  tdcr_data* d;
  tdcr_drawing* dr;
  double tip[3][3]; /* model tips of the three steps, m */
  double normal[3][17][3];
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
  /* the model's own tips, step by step */
  for (int k = 0; k < 3; k++) {
    CHECK(tdcr_solve_step(f->r, f->d, &f->seq->step[k]) == TDCR_OK);
    memcpy(f->tip[k], f->d->pos + 3 * 16, sizeof f->tip[k]);
    for (int j = 0; j <= 16; j++)
      for (int i = 0; i < 3; i++) f->normal[k][j][i] = f->d->rot[9 * j + 3 * i + 2];
  }
  tdcr_data_reset(f->r, f->d);
  f->dr = tdcr_drawing_create(f->r);
  int failed = 0;
  CHECK(tdcr_draw_replay(f->dr, f->r, f->d, f->seq->step, NULL, 3, 0.05, 3, &failed) == TDCR_OK);
  CHECK(failed == -1);
  CHECK(tdcr_drawing_n_step(f->dr) == 3);
  return 0;
}

static void fixture_free(fixture* f) {
  tdcr_drawing_destroy(f->dr);
  tdcr_data_destroy(f->d);
  tdcr_sequence_destroy(f->seq);
  tdcr_robot_destroy(f->r);
}

static void test_svg(const fixture* f, tdcr_view view) {
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = view;
  const tdcr_drawing* drs[1] = {f->dr};
  size_t n1, n2;
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n1);
  char* again = render(drs, 1, &o, TDCR_DRAW_SVG, &n2);
  CHECK(n1 == n2 && memcmp(svg, again, n1) == 0); /* deterministic */
  double V[9], rho = f->r->disk_radius;
  tdcr_draw_view_matrix(view, V);
  panel_map m = panel_of(svg, 0);
  CHECK(isfinite(m.s) && m.s > 0.0);
  int count[4] = {0, 0, 0, 0};
  double worst_a = 0.0, worst_b = 0.0;
  for (const char* p = strstr(svg, "<ellipse class=\"disk\""); p;
       p = strstr(p + 1, "<ellipse class=\"disk\"")) {
    int step, disk;
    double cx, cy, rx, ry;
    if (sscanf(p,
               "<ellipse class=\"disk\" data-step=\"%d\" data-disk=\"%d\" cx=\"%lf\" cy=\"%lf\" "
               "rx=\"%lf\" ry=\"%lf\"",
               &step, &disk, &cx, &cy, &rx, &ry) != 6 ||
        step < 1 || step > 3 || disk < 0 || disk > 16) {
      CHECK(0);
      continue;
    }
    count[step]++;
    /* a circle of radius rho with normal n, seen along w: rho and rho |n . w| */
    const double* n = f->normal[step - 1][disk];
    double nw = fabs(n[0] * V[6] + n[1] * V[7] + n[2] * V[8]);
    worst_a = fmax(worst_a, fabs(rx - rho * m.s));
    worst_b = fmax(worst_b, fabs(ry - rho * m.s * nw));
  }
  CHECK(count[1] == 17 && count[2] == 17 && count[3] == 17);
  CHECK(worst_a < 2e-3 && worst_b < 2e-3); /* px: SVG prints 0.001 px */
  for (int k = 1; k <= 3; k++) {
    char key[64];
    double cx = NAN, cy = NAN, x, y;
    snprintf(key, sizeof key, "<circle class=\"tip\" data-step=\"%d\"", k);
    const char* p = strstr(svg, key);
    CHECK(p != NULL);
    if (p) sscanf(p + strlen(key), " data-disk=\"16\" cx=\"%lf\" cy=\"%lf\"", &cx, &cy);
    px_of(V, m, f->tip[k - 1], &x, &y);
    CHECK_NEAR(cx, x, 2e-3);
    CHECK_NEAR(cy, y, 2e-3);
  }
  free(svg);
  free(again);
}

static void test_png(const fixture* f) {
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = TDCR_VIEW_FRONT;
  o.width = 700;
  o.height = 500;
  const tdcr_drawing* drs[1] = {f->dr};
  size_t n_png, n_svg;
  char* png = render(drs, 1, &o, TDCR_DRAW_PNG, &n_png);
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n_svg);
  cairo_surface_t* img = png_decode(png, n_png);
  CHECK(cairo_surface_status(img) == CAIRO_STATUS_SUCCESS);
  CHECK(cairo_image_surface_get_width(img) == 700 && cairo_image_surface_get_height(img) == 500);
  double V[9], x, y;
  tdcr_draw_view_matrix(TDCR_VIEW_FRONT, V);
  px_of(V, panel_of(svg, 0), f->tip[2], &x, &y);
  /* the tip marker is the free backbone's blue (0x1f4e9c): blue well above red */
  int found = 0, c[3];
  for (int dy = -2; dy <= 2; dy++)
    for (int dx = -2; dx <= 2; dx++) {
      int xi = (int)lround(x) + dx, yi = (int)lround(y) + dy;
      if (xi < 0 || yi < 0 || xi >= 700 || yi >= 500) continue;
      rgb_at(img, xi, yi, c);
      found |= c[2] > c[0] + 60 && c[2] > 100;
    }
  CHECK(found);
  rgb_at(img, 350, 495, c); /* under the panels: background */
  CHECK(c[0] == 255 && c[1] == 255 && c[2] == 255);
  cairo_surface_destroy(img);
  free(png);
  free(svg);
}

/* two drawings on one page share one scale (true proportions side by side) */
static void test_side_by_side(const fixture* f) {
  tdcr_drawing* one = tdcr_drawing_create(f->r);
  tdcr_data_reset(f->r, f->d);
  CHECK(tdcr_draw_replay(one, f->r, f->d, f->seq->step, NULL, 1, 0.05, 3, NULL) == TDCR_OK);
  const tdcr_drawing* drs[2] = {f->dr, one};
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  size_t n;
  char* svg = render(drs, 2, &o, TDCR_DRAW_SVG, &n);
  panel_map a = panel_of(svg, 0), b = panel_of(svg, 1);
  CHECK(isfinite(a.s) && fabs(a.s - b.s) < 1e-6);
  CHECK(b.ox > a.ox); /* the second panel is to the right */
  free(svg);
  tdcr_drawing_destroy(one);
}

static void test_errors(const fixture* f) {
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  const tdcr_drawing* drs[1] = {f->dr};
  FILE* sink = tmpfile();
  o.step = 4;
  CHECK(tdcr_draw_write(drs, 1, &o, TDCR_DRAW_SVG, sink, NULL, 0) == TDCR_EINVAL);
  o.step = 0;
  o.width = 10;
  CHECK(tdcr_draw_write(drs, 1, &o, TDCR_DRAW_PNG, sink, NULL, 0) == TDCR_EINVAL);
  tdcr_drawing* empty = tdcr_drawing_create(f->r);
  const tdcr_drawing* e[1] = {empty};
  CHECK(tdcr_draw_write(e, 1, NULL, TDCR_DRAW_SVG, sink, NULL, 0) == TDCR_EINVAL);
  /* a state after a failed solve is never a shape */
  tdcr_data* d = tdcr_data_create(f->r);
  d->converged = 0;
  CHECK(tdcr_drawing_add_shape(empty, d, 1, TDCR_SHAPE_STEP) == TDCR_EINVAL);
  CHECK(tdcr_drawing_n_step(empty) == 0);
  tdcr_draw_format fmt;
  CHECK(tdcr_draw_format_from_path("a/b.SVG", &fmt) == 0 && fmt == TDCR_DRAW_SVG);
  CHECK(tdcr_draw_format_from_path("x.html", &fmt) == 0 && fmt == TDCR_DRAW_HTML);
  CHECK(tdcr_draw_format_from_path("x.png.gz", &fmt) == -1);
  tdcr_view v;
  CHECK(tdcr_view_parse("grid", &v) == 0 && v == TDCR_VIEW_GRID);
  CHECK(tdcr_view_parse("persp", &v) == -1);
  tdcr_data_destroy(d);
  tdcr_drawing_destroy(empty);
  fclose(sink);
}

/* the named views are rotations whose third row is where the viewer is */
static void test_views(void) {
  static const double w[4][3] = {{0.57735026918962573, -0.57735026918962573, 0.57735026918962573},
                                 {0, -1, 0},
                                 {1, 0, 0},
                                 {0, 0, 1}};
  for (int v = 0; v < 4; v++) {
    double V[9];
    tdcr_draw_view_matrix((tdcr_view)v, V);
    for (int i = 0; i < 3; i++) CHECK_NEAR(V[6 + i], w[v][i], 1e-15);
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        double dot =
            V[3 * a] * V[3 * b] + V[3 * a + 1] * V[3 * b + 1] + V[3 * a + 2] * V[3 * b + 2];
        CHECK_NEAR(dot, a == b ? 1.0 : 0.0, 1e-15);
      }
    CHECK(V[5] >= 0.0); /* up has no downward z */
  }
}

int main(void) {
  gsl_set_error_handler_off();
  test_arc_point();
  test_views();
  fixture f;
  if (fixture_make(&f) == 0) {
    test_svg(&f, TDCR_VIEW_FRONT);
    test_svg(&f, TDCR_VIEW_ISO);
    test_svg(&f, TDCR_VIEW_TOP);
    test_png(&f);
    test_side_by_side(&f);
    test_errors(&f);
  } else {
    CHECK(0);
  }
  fixture_free(&f);
  return check_report("test_draw");
}
