/* test_draw_meas.c: drawing a measurements file (tdcr_draw_measurements).
 *
 * The readings are made here from the model: each reading's sequence is
 * solved on paper-a (gravity on; the last one with a tip force and moment,
 * one reading on paper-b), and every measured point is the model's disk
 * centre plus a known offset o, written in the measurement frame as
 * R^T (centre + o) for a base rotation R = Rz Ry Rx of (1.5, -2, 3) deg. So
 * the drawing must show each measured point at the projection of
 * centre + o, its error |o|, and the lines from there to the model's disk;
 * and the errors and rotated points must be those `lockplan calibrate`
 * reports with parameters: [] (tdcr_calibrate, params 0), since both
 * evaluate the same solves.
 * - SVG: one diamond per measured point, its centre through the documented
 *   projection; one error line per point from it to the model disk;
 *   data-error-mm; caption RMS and max; byte-identical output.
 * - PNG: the measured colour at a marker's pixel.
 * - a replacement robot (as --robot calibrated.yaml): readings on the
 *   file's robot use it, a reading on another robot gets its E ratio and
 *   its base rotation.
 * - a reading without equilibrium is a note, not a shape; --step of it is
 *   refused; a step the replacement robot cannot take is TDCR_EINVAL.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "draw_fixture.h"

#define DEG (3.14159265358979323846 / 180.0)
#define N_READ 4
#define N_PTS 4

static const double ROT[3] = {1.5 * DEG, -2.0 * DEG, 3.0 * DEG};

/* Rz(g) Ry(b) Rx(a) (CONVENTIONS.md, Measurements), built from the three
 * elementary rotations rather than the closed form the library uses */
static void rot_matrix(const double rot[3], double R[9]) {
  double ca = cos(rot[0]), sa = sin(rot[0]), cb = cos(rot[1]), sb = sin(rot[1]);
  double cg = cos(rot[2]), sg = sin(rot[2]);
  double X[9] = {1, 0, 0, 0, ca, -sa, 0, sa, ca}, Y[9] = {cb, 0, sb, 0, 1, 0, -sb, 0, cb};
  double Z[9] = {cg, -sg, 0, sg, cg, 0, 0, 0, 1}, YX[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      YX[3 * i + j] = 0.0;
      for (int k = 0; k < 3; k++) YX[3 * i + j] += Y[3 * i + k] * X[3 * k + j];
    }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      R[3 * i + j] = 0.0;
      for (int k = 0; k < 3; k++) R[3 * i + j] += Z[3 * i + k] * YX[3 * k + j];
    }
}

static char* meas_yaml(void) {
  char *a = src_path("configs/robots/paper-a.yaml"), *b = src_path("configs/robots/paper-b.yaml");
  const char* pts =
      "    measured:\n"
      "      - {disk: 4, position: [0, 0, 0]}\n"
      "      - {disk: 8, position: [0, 0, 0]}\n"
      "      - {disk: 12, position: [0, 0, 0]}\n"
      "      - {disk: 16, position: [0, 0, 0]}\n";
  char* y = malloc(8192);
  snprintf(y, 8192,
           "name: made-here\nrobot: %s\ngravity: [0, 0, -9.81]\nreadings:\n"
           "  - label: one\n    steps:\n      - {lock: [0], tension: [1.5, 0, 0]}\n%s"
           "  - label: two\n    steps:\n      - {lock: [0], tension: [0, 2.0, 0]}\n"
           "      - {lock: [0, 8], tension: [0, 0, 1.8]}\n%s"
           "  - label: load\n    steps:\n      - {lock: [0], tension: [1.0, 0, 0]}\n"
           "      - {lock: [0, 8], tension: [1.0, 0, 0], loads: [{disk: 16, force: [0, 0, "
           "-0.03], moment: [0, 0.002, 0]}]}\n%s"
           "  - label: on-b\n    robot: %s\n    steps:\n      - {lock: [0, 4], tension: [0, 1.2, "
           "0.6]}\n%s",
           a, pts, pts, pts, b, pts);
  free(a);
  free(b);
  return y;
}

typedef struct meas_fixture {
  tdcr_measurements* m;
  double centre[N_READ][N_PTS][3]; /* the model's disk centres, base frame */
  double offset[N_READ][N_PTS][3];
} meas_fixture;

/* solve reading i on r as calibrate does: from straight, every step */
static void solve_reading(const tdcr_robot* r, const tdcr_measurements* m, int i,
                          double c[N_PTS][3]) {
  tdcr_data* d = tdcr_data_create(r);
  d->opts = m->calib.solve;
  for (int k = 0; k < m->reading[i].n_step; k++)
    CHECK(tdcr_solve_step(r, d, &m->reading[i].step[k]) == TDCR_OK);
  for (int k = 0; k < m->reading[i].n_point; k++)
    memcpy(c[k], d->pos + 3 * m->reading[i].point[k].disk, 3 * sizeof(double));
  tdcr_data_destroy(d);
}

/* the measured points of m: R^T (centre + offset), rotation rot */
static void set_points(meas_fixture* f, const double rot[3]) {
  double R[9];
  rot_matrix(rot, R);
  for (int i = 0; i < N_READ; i++)
    for (int k = 0; k < N_PTS; k++) {
      double p[3], *q = f->m->reading[i].point[k].position;
      for (int a = 0; a < 3; a++) p[a] = f->centre[i][k][a] + f->offset[i][k][a];
      for (int a = 0; a < 3; a++) q[a] = R[a] * p[0] + R[3 + a] * p[1] + R[6 + a] * p[2];
    }
}

static int fixture_make(meas_fixture* f) {
  char err[1024] = "", *y = meas_yaml();
  memset(f, 0, sizeof *f);
  f->m = tdcr_measurements_load_string(y, "made-here.yaml", err, sizeof err);
  free(y);
  if (!f->m) {
    fprintf(stderr, "measurements: %s\n", err);
    return -1;
  }
  CHECK(f->m->n_reading == N_READ && f->m->n_robot == 2);
  memcpy(f->m->robot[0]->base_rotation, ROT, sizeof ROT);
  memcpy(f->m->robot[1]->base_rotation, ROT, sizeof ROT);
  for (int i = 0; i < N_READ; i++) {
    solve_reading(f->m->robot[f->m->reading[i].robot], f->m, i, f->centre[i]);
    for (int k = 0; k < N_PTS; k++) /* 0.2 .. 3.9 mm, different directions */
      for (int a = 0; a < 3; a++)
        f->offset[i][k][a] = 1e-4 * (1 + i + 2 * k) * (a == (i + k) % 3 ? 3.0 : -1.0);
  }
  set_points(f, ROT);
  return 0;
}

static double norm3(const double v[3]) {
  return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* the start of the element of class cls for (step, disk) in svg, or NULL */
static const char* element(const char* svg, const char* cls, int step, int disk) {
  char key[128];
  snprintf(key, sizeof key, "class=\"%s\" data-step=\"%d\" data-disk=\"%d\"", cls, step, disk);
  const char* p = strstr(svg, key);
  while (p && p > svg && *p != '<') p--;
  return p;
}

static void check_svg(const meas_fixture* f, tdcr_view view) {
  tdcr_drawing* dr = tdcr_drawing_create(f->m->robot[0]);
  tdcr_draw_meas_result res;
  char err[512] = "";
  CHECK(tdcr_draw_measurements(dr, f->m, &res, err, sizeof err) == TDCR_OK);
  CHECK(res.n_reading == N_READ && res.n_drawn == N_READ && res.n_point == N_READ * N_PTS);
  CHECK(res.first_failed == -1 && tdcr_drawing_n_note(dr) == 0);
  /* the errors are the offsets */
  double sum = 0.0, max = 0.0;
  for (int i = 0; i < N_READ; i++)
    for (int k = 0; k < N_PTS; k++) {
      double e = norm3(f->offset[i][k]);
      sum += e * e;
      max = fmax(max, e);
    }
  CHECK_NEAR(res.rms, sqrt(sum / (N_READ * N_PTS)), 1e-15);
  CHECK_NEAR(res.max, max, 1e-15);
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = view;
  const tdcr_drawing* drs[1] = {dr};
  size_t n1, n2;
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n1);
  char* again = render(drs, 1, &o, TDCR_DRAW_SVG, &n2);
  CHECK(n1 == n2 && memcmp(svg, again, n1) == 0);
  CHECK(count_of(svg, "<polygon class=\"measured\"") == N_READ * N_PTS);
  CHECK(count_of(svg, "<polyline class=\"meas-error\"") == N_READ * N_PTS);
  double V[9], worst_m = 0.0, worst_l = 0.0, worst_e = 0.0;
  tdcr_draw_view_matrix(view, V);
  panel_map pm = panel_of(svg, 0);
  for (int i = 0; i < N_READ; i++)
    for (int k = 0; k < N_PTS; k++) {
      int disk = f->m->reading[i].point[k].disk;
      double p[3], mx, my, cx, cy, xy[8];
      for (int a = 0; a < 3; a++) p[a] = f->centre[i][k][a] + f->offset[i][k][a];
      px_of(V, pm, p, &mx, &my);
      px_of(V, pm, f->centre[i][k], &cx, &cy);
      const char* dm = element(svg, "measured", i + 1, disk);
      const char* dl = element(svg, "meas-error", i + 1, disk);
      CHECK(dm && dl);
      if (!dm || !dl) continue;
      CHECK(points_of(dm, xy, 4) == 4);
      double gx = 0.25 * (xy[0] + xy[2] + xy[4] + xy[6]),
             gy = 0.25 * (xy[1] + xy[3] + xy[5] + xy[7]);
      worst_m = fmax(worst_m, hypot(gx - mx, gy - my));
      CHECK(points_of(dl, xy, 2) == 2);
      worst_l = fmax(worst_l, fmax(hypot(xy[0] - mx, xy[1] - my), hypot(xy[2] - cx, xy[3] - cy)));
      worst_e = fmax(worst_e, fabs(attr_of(dl, "data-error-mm") - 1e3 * norm3(f->offset[i][k])));
    }
  CHECK(worst_m < 2e-3 && worst_l < 2e-3); /* px: the SVG prints 0.001 px */
  CHECK(worst_e < 1e-6);                   /* mm: printed with 6 decimals */
  char cap[128];
  snprintf(cap, sizeof cap, "error RMS %.3f mm, max %.3f mm", 1e3 * res.rms, 1e3 * res.max);
  CHECK(strstr(svg, cap) != NULL);
  CHECK(strstr(svg, "(largest: reading ") != NULL);
  CHECK(strstr(svg, "errors (mm): d4 ") != NULL);
  /* the tip moment of reading 3 is drawn */
  CHECK(count_of(svg, "class=\"moment\" data-step=\"3\" data-disk=\"16\"") == 1);
  free(svg);
  free(again);
  tdcr_drawing_destroy(dr);
}

/* the same errors and rotated points as calibrate's evaluation */
static void check_calibrate(const meas_fixture* f) {
  tdcr_calib_opts co = f->m->calib;
  co.params = 0;
  co.train = -1;
  tdcr_calib_result cr;
  char err[512] = "";
  CHECK(tdcr_calibrate(f->m, &co, &cr, err, sizeof err) == TDCR_OK);
  tdcr_drawing* dr = tdcr_drawing_create(f->m->robot[0]);
  CHECK(tdcr_draw_measurements(dr, f->m, NULL, NULL, 0) == TDCR_OK);
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = TDCR_VIEW_TOP;
  const tdcr_drawing* drs[1] = {dr};
  size_t n;
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n);
  double V[9], worst_e = 0.0, worst_p = 0.0;
  tdcr_draw_view_matrix(o.view, V);
  panel_map pm = panel_of(svg, 0);
  for (int i = 0; i < N_READ; i++)
    for (int k = 0; k < N_PTS; k++) {
      const char* dl = element(svg, "meas-error", i + 1, f->m->reading[i].point[k].disk);
      double xy[4], mx, my;
      CHECK(cr.reading[i].converged && dl && points_of(dl, xy, 2) == 2);
      if (!dl) continue;
      worst_e = fmax(worst_e, fabs(attr_of(dl, "data-error-mm") - 1e3 * cr.reading[i].error[k]));
      px_of(V, pm, cr.reading[i].measured[k], &mx, &my);
      worst_p = fmax(worst_p, hypot(xy[0] - mx, xy[1] - my));
    }
  CHECK(worst_e < 1e-6 && worst_p < 2e-3);
  free(svg);
  tdcr_calib_result_release(&cr);
  tdcr_drawing_destroy(dr);
}

/* the PNG shows the measured colour (0xc51b7d) at a marker */
static void check_png(const meas_fixture* f) {
  tdcr_drawing* dr = tdcr_drawing_create(f->m->robot[0]);
  CHECK(tdcr_draw_measurements(dr, f->m, NULL, NULL, 0) == TDCR_OK);
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = TDCR_VIEW_FRONT;
  o.step = 2;
  const tdcr_drawing* drs[1] = {dr};
  size_t n_png, n_svg;
  char* png = render(drs, 1, &o, TDCR_DRAW_PNG, &n_png);
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n_svg);
  CHECK(count_of(svg, "class=\"measured\"") == N_PTS); /* --step 2: reading 2 only */
  cairo_surface_t* img = png_decode(png, n_png);
  CHECK(cairo_surface_status(img) == CAIRO_STATUS_SUCCESS);
  double V[9], p[3], x, y;
  tdcr_draw_view_matrix(o.view, V);
  int found = 0, c[3];
  for (int k = 0; k < N_PTS; k++) {
    for (int a = 0; a < 3; a++) p[a] = f->centre[1][k][a] + f->offset[1][k][a];
    px_of(V, panel_of(svg, 0), p, &x, &y);
    rgb_at(img, (int)lround(x), (int)lround(y), c);
    found += c[0] > 150 && c[1] < 80 && c[2] > 80 && c[2] < 170;
  }
  CHECK(found == N_PTS);
  cairo_surface_destroy(img);
  free(png);
  free(svg);
  tdcr_drawing_destroy(dr);
}

/* a replacement of the file's robot (E x 1.2, another rotation), as
 * `--robot calibrated.yaml`: reading 1 is drawn on it, reading 4 (paper-b)
 * on paper-b with E x 1.2 and the replacement's rotation */
static void check_replacement(const meas_fixture* f) {
  static const double rot2[3] = {-1.0 * DEG, 0.5 * DEG, 2.0 * DEG};
  tdcr_robot* rep = tdcr_robot_copy(f->m->robot[0]);
  tdcr_robot* b = tdcr_robot_copy(f->m->robot[1]);
  CHECK(tdcr_robot_set_material(rep, 1.2 * rep->youngs, rep->friction, rep->pretension, NULL, 0) ==
        TDCR_OK);
  CHECK(tdcr_robot_set_material(b, 1.2 * b->youngs, b->friction, b->pretension, NULL, 0) ==
        TDCR_OK);
  memcpy(rep->base_rotation, rot2, sizeof rot2);
  double c1[N_PTS][3], c4[N_PTS][3], R[9];
  solve_reading(rep, f->m, 0, c1);
  solve_reading(b, f->m, 3, c4);
  rot_matrix(rot2, R);
  tdcr_drawing* dr = tdcr_drawing_create(rep);
  tdcr_draw_meas_result res;
  CHECK(tdcr_draw_measurements(dr, f->m, &res, NULL, 0) == TDCR_OK && res.n_drawn == N_READ);
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = TDCR_VIEW_FRONT;
  const tdcr_drawing* drs[1] = {dr};
  size_t n;
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n);
  double V[9], worst = 0.0, worst_e = 0.0;
  tdcr_draw_view_matrix(o.view, V);
  panel_map pm = panel_of(svg, 0);
  for (int r = 0; r < 2; r++) {
    int i = r ? 3 : 0;
    double(*c)[3] = r ? c4 : c1;
    for (int k = 0; k < N_PTS; k++) {
      const double* q = f->m->reading[i].point[k].position;
      double mp[3], xy[4], mx, my, cx, cy, e2 = 0.0;
      for (int a = 0; a < 3; a++) {
        mp[a] = R[3 * a] * q[0] + R[3 * a + 1] * q[1] + R[3 * a + 2] * q[2];
        e2 += (mp[a] - c[k][a]) * (mp[a] - c[k][a]);
      }
      px_of(V, pm, mp, &mx, &my);
      px_of(V, pm, c[k], &cx, &cy);
      const char* dl = element(svg, "meas-error", i + 1, f->m->reading[i].point[k].disk);
      CHECK(dl && points_of(dl, xy, 2) == 2);
      if (!dl) continue;
      worst = fmax(worst, fmax(hypot(xy[0] - mx, xy[1] - my), hypot(xy[2] - cx, xy[3] - cy)));
      worst_e = fmax(worst_e, fabs(attr_of(dl, "data-error-mm") - 1e3 * sqrt(e2)));
    }
  }
  CHECK(worst < 2e-3 && worst_e < 1e-6);
  free(svg);
  tdcr_drawing_destroy(dr); /* before the robot it refers to */
  tdcr_robot_destroy(rep);
  tdcr_robot_destroy(b);
}

/* a reading without equilibrium, and a step the replacement cannot take */
static void check_unconverged(const meas_fixture* f) {
  char *rp = src_path("tests/fixtures/noconv-robot.yaml"), y[2048], err[512] = "";
  snprintf(y, sizeof y,
           "robot: %s\nreadings:\n"
           "  - steps: [{lock: [7], tension: [7.2692, 0.0, 7.4041]}]\n"
           "    measured: [{disk: 16, position: [0.1, 0, 0.2]}]\n"
           "  - steps:\n      - {lock: [7], tension: [7.2692, 0.0, 7.4041]}\n"
           "      - {lock: [7, 11, 12], tension: [6.7964, 0.0, 6.7517], loads: [{disk: 16, "
           "force: [0.0074, -0.0295, 0.0250]}]}\n"
           "    measured: [{disk: 16, position: [0.1, 0, 0.2]}]\n",
           rp);
  free(rp);
  tdcr_measurements* m = tdcr_measurements_load_string(y, "noconv-meas.yaml", err, sizeof err);
  CHECK(m != NULL);
  if (m) {
    tdcr_drawing* dr = tdcr_drawing_create(m->robot[0]);
    tdcr_draw_meas_result res;
    CHECK(tdcr_draw_measurements(dr, m, &res, NULL, 0) == TDCR_OK);
    CHECK(res.n_drawn == 1 && res.first_failed == 1 && res.n_point == 1);
    CHECK(tdcr_drawing_has_step(dr, 1) && !tdcr_drawing_has_step(dr, 2));
    const char* note = tdcr_drawing_note(dr, 0);
    CHECK(tdcr_drawing_n_note(dr) == 1 && note && strstr(note, "reading 2 (reading2, line ") &&
          strstr(note, "did not converge at step 2"));
    tdcr_draw_opts o;
    tdcr_draw_opts_default(&o);
    o.step = 2;
    const tdcr_drawing* drs[1] = {dr};
    FILE* sink = tmpfile();
    CHECK(tdcr_draw_write(drs, 1, &o, TDCR_DRAW_SVG, sink, err, sizeof err) == TDCR_EINVAL);
    fclose(sink);
    o.step = 0;
    size_t n;
    char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n);
    CHECK(strstr(svg, "data-step=\"2\"") == NULL && strstr(svg, "class=\"note\"") != NULL);
    free(svg);
    tdcr_drawing_destroy(dr);
  }
  tdcr_measurements_destroy(m);
  /* paper-b has no mechanism on disk 8, which reading 2 locks */
  tdcr_robot* b = tdcr_robot_copy(f->m->robot[1]);
  tdcr_drawing* dr = tdcr_drawing_create(b);
  err[0] = '\0';
  CHECK(tdcr_draw_measurements(dr, f->m, NULL, err, sizeof err) == TDCR_EINVAL);
  CHECK(strstr(err, "reading 2 (line ") && strstr(err, "step 2"));
  tdcr_drawing_destroy(dr);
  tdcr_robot_destroy(b);
}

int main(void) {
  gsl_set_error_handler_off();
  meas_fixture f;
  if (fixture_make(&f) == 0) {
    check_svg(&f, TDCR_VIEW_FRONT);
    check_svg(&f, TDCR_VIEW_ISO);
    check_calibrate(&f);
    check_png(&f);
    check_replacement(&f);
    check_unconverged(&f);
  } else {
    CHECK(0);
  }
  tdcr_measurements_destroy(f.m);
  return check_report("test_draw_meas");
}
