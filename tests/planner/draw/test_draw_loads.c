/* test_draw_loads.c: external moments and the waypoints of tension paths
 * in the pictures (planner/draw/).
 *
 * - Moments (paper-a, a tip moment along +y and a moment (2, 0, 1) mN*m on
 *   disk 8): in every view the double arrow starts at the projected disk
 *   centre and ends at the projection of centre + L M / |M|max (L = 0.2 x
 *   the length, the legend's), with two heads unless seen end-on; the arc
 *   round the axis lies on the circle of radius 1.8 x the disk radius
 *   normal to the axis (each point, lifted back into 3D with the normal
 *   condition, is at that radius), and it turns in the moment's sense
 *   (right-hand rule: counter-clockwise when the axis points at the
 *   viewer); the legend gives the largest moment in N*mm.
 * - Waypoints (Case 3 with a path into step 2 through a middle point): one
 *   marker per waypoint on the trail, at the tip of the equilibrium
 *   reached by jumping from waypoint to waypoint (what `lockplan solve`
 *   reports); the HTML view has one frame per waypoint.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "draw_fixture.h"

static const double M16[3] = {0.0, 0.004, 0.0}, M8[3] = {0.002, 0.0, 0.001};

static double dot3(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* two steps of paper-a, the second with the moments (and a tip force) */
static void moment_steps(tdcr_step s[2]) {
  memset(s, 0, 2 * sizeof *s);
  for (int k = 0; k < 2; k++) {
    s[k].tension[0] = 1.0;
    s[k].gravity[2] = -9.81;
    s[k].n_lock = k + 1;
    s[k].lock[1] = 8;
  }
  s[1].n_load = 2;
  s[1].load[0].disk = 16;
  s[1].load[0].force[2] = -0.02;
  memcpy(s[1].load[0].moment, M16, sizeof M16);
  s[1].load[1].disk = 8;
  memcpy(s[1].load[1].moment, M8, sizeof M8);
}

static const char* element(const char* svg, const char* cls, int disk) {
  char key[128];
  snprintf(key, sizeof key, "class=\"%s\" data-step=\"2\" data-disk=\"%d\"", cls, disk);
  const char* p = strstr(svg, key);
  while (p && p > svg && *p != '<') p--;
  return p;
}

/* the arc of the moment M on a disk at c: on the circle, turning in M's sense */
static void check_arc(const char* arc, const double V[9], panel_map pm, const double c[3],
                      const double M[3], double rho) {
  double xy[2 * 25], cx, cy, mn = sqrt(dot3(M, M)), a[3] = {M[0] / mn, M[1] / mn, M[2] / mn};
  CHECK(points_of(arc, xy, 25) == 25);
  px_of(V, pm, c, &cx, &cy);
  double ar = dot3(a, V), au = dot3(a, V + 3), aw = dot3(a, V + 6), worst = 0.0, turn = 0.0;
  for (int k = 0; k < 25; k++) {
    double er = (xy[2 * k] - cx) / (pm.s * rho), eu = -(xy[2 * k + 1] - cy) / (pm.s * rho);
    if (fabs(aw) > 0.3) { /* lift back: e . a = 0 gives e . w */
      double ew = -(ar * er + au * eu) / aw;
      worst = fmax(worst, fabs(sqrt(er * er + eu * eu + ew * ew) - 1.0));
    } else { /* nearly edge-on: e . a = 0 and |e . w| <= 1 bound what the view shows */
      worst = fmax(worst, fmax(fabs(ar * er + au * eu) - fabs(aw), hypot(er, eu) - 1.0));
    }
    if (k) /* page y is down: a counter-clockwise turn in view space is negative here */
      turn += (xy[2 * k - 2] - cx) * (xy[2 * k + 1] - cy) - (xy[2 * k - 1] - cy) * (xy[2 * k] - cx);
  }
  /* 0.001 px printing over s rho (~30 px), divided by |a . w| >= 0.3 */
  CHECK(worst < 1e-3);
  if (fabs(aw) > 0.3) CHECK(turn * aw < 0.0);
}

static void check_moment(const tdcr_drawing* dr, const tdcr_data* d, tdcr_view view) {
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = view;
  o.step = 2;
  const tdcr_drawing* drs[1] = {dr};
  size_t n;
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n);
  double V[9], L = 0.2 * d->robot->length, mmax = sqrt(dot3(M16, M16));
  tdcr_draw_view_matrix(view, V);
  panel_map pm = panel_of(svg, 0);
  for (int i = 0; i < 2; i++) {
    int disk = i ? 8 : 16;
    const double* M = i ? M8 : M16;
    const double* c = d->pos + 3 * disk;
    double e[3], xy[4], ax, ay, bx, by;
    for (int k = 0; k < 3; k++) e[k] = c[k] + L * M[k] / mmax;
    px_of(V, pm, c, &ax, &ay);
    px_of(V, pm, e, &bx, &by);
    const char* arrow = element(svg, "moment", disk);
    CHECK(arrow && points_of(arrow, xy, 2) == 2);
    if (!arrow) continue;
    CHECK(hypot(xy[0] - ax, xy[1] - ay) < 2e-3 && hypot(xy[2] - bx, xy[3] - by) < 2e-3);
    char key[96];
    snprintf(key, sizeof key, "class=\"moment-head\" data-step=\"2\" data-disk=\"%d\"", disk);
    int end_on = hypot(bx - ax, by - ay) < 1e-6;
    CHECK(count_of(svg, key) == (end_on ? 0 : 2));
    const char* arc = element(svg, "moment-arc", disk);
    CHECK(arc != NULL);
    if (arc) check_arc(arc, V, pm, c, M, 1.8 * d->robot->disk_radius);
  }
  CHECK(strstr(svg, "moment: double arrow of 48 mm = 4 N*mm") != NULL);
  CHECK(count_of(svg, "class=\"load\"") == 1); /* the tip force; disk 8 has no force */
  free(svg);
}

static void test_moments(void) {
  char err[512] = "", *rp = src_path("configs/robots/paper-a.yaml");
  tdcr_robot* r = tdcr_robot_load(rp, err, sizeof err);
  free(rp);
  CHECK(r != NULL);
  if (!r) return;
  tdcr_step s[2];
  moment_steps(s);
  tdcr_data* d = tdcr_data_create(r);
  tdcr_drawing* dr = tdcr_drawing_create(r);
  CHECK(tdcr_draw_replay(dr, r, d, s, NULL, 2, 0.05, 3, NULL) == TDCR_OK);
  check_moment(dr, d, TDCR_VIEW_FRONT); /* the tip moment end-on, disk 8's edge-on */
  check_moment(dr, d, TDCR_VIEW_ISO);
  check_moment(dr, d, TDCR_VIEW_TOP);
  check_moment(dr, d, TDCR_VIEW_SIDE);
  tdcr_drawing_destroy(dr);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* ------------------------------------------------------------ waypoints */

static void test_waypoints(void) {
  char err[512] = "", *rp = src_path("configs/robots/paper-b.yaml"),
       *sp = src_path("configs/sequences/case3.yaml");
  tdcr_robot* r = tdcr_robot_load(rp, err, sizeof err);
  tdcr_sequence* seq = r ? tdcr_sequence_load(sp, r, err, sizeof err) : NULL;
  free(rp);
  free(sp);
  CHECK(seq != NULL);
  if (!seq) {
    tdcr_robot_destroy(r);
    return;
  }
  /* into step 2: from step 1's tensions through a middle point to step 2's */
  double wp[3][TDCR_MAX_TENDONS] = {{0}};
  memcpy(wp[0], seq->step[0].tension, sizeof wp[0]);
  wp[1][0] = 1.2, wp[1][1] = 1.5, wp[1][2] = 0.4;
  memcpy(wp[2], seq->step[1].tension, sizeof wp[2]);
  tdcr_path paths[3] = {{0, NULL, NULL}, {3, &wp[0][0], NULL}, {0, NULL, NULL}};
  double tips[3][3];
  tdcr_data* d = tdcr_data_create(r);
  CHECK(tdcr_solve_step(r, d, &seq->step[0]) == TDCR_OK);
  for (int p = 0; p < 3; p++) { /* as `lockplan solve`: waypoint to waypoint */
    tdcr_step w = seq->step[1];
    memcpy(w.tension, wp[p], sizeof w.tension);
    CHECK(tdcr_solve_step(r, d, &w) == TDCR_OK);
    memcpy(tips[p], d->pos + 3 * r->n_disk, sizeof tips[p]);
  }
  tdcr_data_reset(r, d);
  tdcr_drawing* dr = tdcr_drawing_create(r);
  CHECK(tdcr_draw_replay(dr, r, d, seq->step, paths, 3, 0.05, 3, NULL) == TDCR_OK);
  tdcr_draw_opts o;
  tdcr_draw_opts_default(&o);
  o.view = TDCR_VIEW_FRONT;
  const tdcr_drawing* drs[1] = {dr};
  size_t n;
  char* svg = render(drs, 1, &o, TDCR_DRAW_SVG, &n);
  CHECK(count_of(svg, "class=\"waypoint\"") == 3);
  double V[9], worst = 0.0;
  tdcr_draw_view_matrix(o.view, V);
  panel_map pm = panel_of(svg, 0);
  for (int p = 0; p < 3; p++) {
    char key[96];
    double x, y;
    snprintf(key, sizeof key, "class=\"waypoint\" data-step=\"2\" data-index=\"%d\"", p + 1);
    const char* e = strstr(svg, key);
    CHECK(e != NULL);
    if (!e) continue;
    px_of(V, pm, tips[p], &x, &y);
    worst = fmax(worst, hypot(attr_of(e, "cx") - x, attr_of(e, "cy") - y));
  }
  /* sub-steps of 0.05 N reach the same equilibria as the jumps (each
     tension monotone between waypoints: the same friction directions), to
     the solver's residual tolerance: far below the 0.001 px printed */
  CHECK(worst < 2e-3);
  char* html = render(drs, 1, &o, TDCR_DRAW_HTML, &n);
  CHECK(count_of(html, "\"role\":\"waypoint\"") == 3);
  CHECK(strstr(html, "\"role\":\"waypoint\",\"point\":3") != NULL);
  free(html);
  free(svg);
  tdcr_drawing_destroy(dr);
  tdcr_data_destroy(d);
  tdcr_sequence_destroy(seq);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  test_moments();
  test_waypoints();
  return check_report("test_draw_loads");
}
