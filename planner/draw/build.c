/* build.c: pass 1, a drawing as view-space items (metres along the view's
 * right and up axes; orthographic, so true proportions).
 *
 * Painting order, back to front: the workspace box, obstacles (filled
 * translucent, so nothing behind them is lost), the base-frame axes, every
 * shape in the drawing's order (a step's faded path shapes, its trail,
 * then the step), each as tendons, disks, backbone, mechanisms, load
 * arrows (forces; moments as double-headed arrows with an arc round the
 * axis), tip, and a reading's measured points over it. The backbone of a shape is the model's
 * curve: o->disk_points samples of eqs. (3)-(4) per subsegment (tdcr_arc_point), one line per run
 * of subsegments that are all free or all locked, so each run has its colour. Earlier steps are
 * mixed towards white (the paper's Fig. 4).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "draw_internal.h"

#define OBSTACLE_RGB 0x8a8a8a
#define OBSTACLE_EDGE_RGB 0x555555
#define DISK_RGB 0x444444
#define AXIS_X_RGB 0xcc2222
#define AXIS_Y_RGB 0x22aa22
#define AXIS_Z_RGB 0x2222cc
#define WORKSPACE_RGB 0x777777
#define CIRCLE_POINTS 32
#define PI 3.14159265358979323846

/* ------------------------------------------------------------ scene */

static void line3(draw_list* l, const double V[9], const double a[3], const double b[3],
                  const char* cls, unsigned rgb, double width, int dash) {
  double xy[4];
  draw_project(V, a, xy);
  draw_project(V, b, xy + 2);
  draw_item* it = draw_push(l, DI_LINE, cls);
  if (!it) return;
  it->stroke = rgb;
  it->width = width;
  it->dash = dash;
  draw_item_points(l, it, xy, 2);
}

static void box_corners(const double lo[3], const double hi[3], double c[8][3]) {
  for (int i = 0; i < 8; i++) {
    c[i][0] = (i & 1) ? hi[0] : lo[0];
    c[i][1] = (i & 2) ? hi[1] : lo[1];
    c[i][2] = (i & 4) ? hi[2] : lo[2];
  }
}

/* the 12 edges: corner pairs that differ in one bit */
static void box_edges(draw_list* l, const double V[9], const double lo[3], const double hi[3],
                      const char* cls, unsigned rgb, int dash, int index) {
  double c[8][3];
  box_corners(lo, hi, c);
  for (int i = 0; i < 8; i++)
    for (int b = 1; b < 8; b <<= 1)
      if (!(i & b)) {
        line3(l, V, c[i], c[i | b], cls, rgb, 1.0, dash);
        if (l->n && !l->oom) l->item[l->n - 1].index = index;
      }
}

static void hull_fill(draw_list* l, double* xy, int n, int index) {
  int k = draw_hull(xy, n);
  draw_item* it = draw_push(l, DI_POLY, "obstacle");
  if (!it) return;
  it->stroke = OBSTACLE_EDGE_RGB;
  it->fill = OBSTACLE_RGB;
  it->fill_a = 0.3;
  it->index = index;
  draw_item_points(l, it, xy, k);
}

/* two unit vectors completing the unit axis a */
static void perp_pair(const double a[3], double ex[3], double ey[3]) {
  double t[3] = {1, 0, 0};
  if (fabs(a[0]) > 0.9) t[0] = 0, t[1] = 1;
  double d = t[0] * a[0] + t[1] * a[1] + t[2] * a[2], n = 0.0;
  for (int i = 0; i < 3; i++) ex[i] = t[i] - d * a[i], n += ex[i] * ex[i];
  for (int i = 0; i < 3; i++) ex[i] /= sqrt(n);
  ey[0] = a[1] * ex[2] - a[2] * ex[1];
  ey[1] = a[2] * ex[0] - a[0] * ex[2];
  ey[2] = a[0] * ex[1] - a[1] * ex[0];
}

static void ellipse_item(draw_list* l, const double V[9], const double c[3], const double ex[3],
                         const double ey[3], double rho, const char* cls) {
  draw_item* it = draw_push(l, DI_ELLIPSE, cls);
  if (!it) return;
  draw_circle_ellipse(V, c, ex, ey, rho, &it->cx, &it->cy, &it->rx, &it->ry, &it->angle);
}

static void cylinder(draw_list* l, const double V[9], const tdcr_obstacle* ob, int index) {
  double ex[3], ey[3], ends[2][3], xy[4 * CIRCLE_POINTS];
  perp_pair(ob->axis, ex, ey);
  for (int e = 0; e < 2; e++)
    for (int i = 0; i < 3; i++)
      ends[e][i] = ob->center[i] + (e ? 0.5 : -0.5) * ob->length * ob->axis[i];
  for (int e = 0, k = 0; e < 2; e++)
    for (int m = 0; m < CIRCLE_POINTS; m++, k++) {
      double t = 2.0 * PI * m / CIRCLE_POINTS, p[3];
      for (int i = 0; i < 3; i++)
        p[i] = ends[e][i] + ob->radius * (cos(t) * ex[i] + sin(t) * ey[i]);
      draw_project(V, p, xy + 2 * k);
    }
  hull_fill(l, xy, 2 * CIRCLE_POINTS, index);
  for (int e = 0; e < 2; e++) {
    ellipse_item(l, V, ends[e], ex, ey, ob->radius, "obstacle-edge");
    if (l->oom) return;
    draw_item* it = &l->item[l->n - 1];
    it->stroke = OBSTACLE_EDGE_RGB;
    it->index = index;
  }
}

static void obstacles(const tdcr_drawing* dr, const double V[9], draw_list* l) {
  if (dr->has_workspace) box_edges(l, V, dr->ws_min, dr->ws_max, "workspace", WORKSPACE_RGB, 1, -1);
  for (int i = 0; i < dr->n_obstacle; i++) {
    const tdcr_obstacle* ob = &dr->obstacle[i];
    if (ob->kind == TDCR_OBSTACLE_SPHERE) {
      draw_item* it = draw_push(l, DI_ELLIPSE, "obstacle");
      if (!it) return;
      double uv[2];
      draw_project(V, ob->center, uv);
      it->cx = uv[0];
      it->cy = uv[1];
      it->rx = it->ry = ob->radius; /* a sphere's outline in any orthographic view */
      it->stroke = OBSTACLE_EDGE_RGB;
      it->fill = OBSTACLE_RGB;
      it->fill_a = 0.3;
      it->index = i;
    } else if (ob->kind == TDCR_OBSTACLE_BOX) {
      double lo[3], hi[3], c[8][3], xy[16];
      for (int k = 0; k < 3; k++) {
        lo[k] = ob->center[k] - 0.5 * ob->size[k];
        hi[k] = ob->center[k] + 0.5 * ob->size[k];
      }
      box_corners(lo, hi, c);
      for (int k = 0; k < 8; k++) draw_project(V, c[k], xy + 2 * k);
      hull_fill(l, xy, 8, i);
      box_edges(l, V, lo, hi, "obstacle-edge", OBSTACLE_EDGE_RGB, 0, i);
    } else {
      cylinder(l, V, ob, i);
    }
  }
}

/* base-frame axes at the origin, length La; an axis seen end-on is a dot */
static void axes(const double V[9], double La, draw_list* l) {
  static const unsigned rgb[3] = {AXIS_X_RGB, AXIS_Y_RGB, AXIS_Z_RGB};
  static const char* const name[3] = {"x", "y", "z"};
  double o[3] = {0, 0, 0};
  for (int a = 0; a < 3; a++) {
    double e[3] = {0, 0, 0}, uv[2];
    e[a] = La;
    draw_project(V, e, uv);
    double len = hypot(uv[0], uv[1]);
    draw_item* t;
    if (len < 0.2 * La) {
      draw_item* m = draw_push(l, DI_MARKER, "axis");
      if (!m) return;
      m->shape = 1;
      m->size = 7.0;
      m->stroke = rgb[a];
      m->tendon = a;
      t = draw_push(l, DI_TEXT, "axis-label");
      if (!t) return;
      t->cx = 0.08 * La;
      t->cy = -0.12 * La;
    } else {
      line3(l, V, o, e, "axis", rgb[a], 1.5, 0);
      t = draw_push(l, DI_TEXT, "axis-label");
      if (!t) return;
      t->cx = uv[0] * (1.0 + 0.12 * La / len);
      t->cy = uv[1] * (1.0 + 0.12 * La / len);
    }
    t->size = 12.0;
    t->anchor = 1;
    t->stroke = rgb[a];
    draw_item_text(l, t, "%s", name[a]);
  }
}

/* ------------------------------------------------------------ shapes */

/* how much a shape is mixed towards white */
static double lightness(const tdcr_drawing* dr, const draw_shape* s, int n_step, int step) {
  double t = draw_step_light(dr, s->step, n_step, step);
  return s->role == TDCR_SHAPE_PATH ? 0.55 + 0.4 * t : t;
}

static void tendons(const tdcr_robot* r, const draw_shape* s, const double V[9], double light,
                    draw_list* l) {
  double* xy = malloc(2 * (size_t)(r->n_disk + 1) * sizeof *xy);
  if (!xy) {
    l->oom = 1;
    return;
  }
  for (int k = 0; k < r->n_tendon; k++) {
    double ca = cos(r->tendon_angle[k]), sa = sin(r->tendon_angle[k]);
    int end = r->tendon_end[k];
    for (int j = 0; j <= end; j++) {
      const double* R = s->rot + 9 * j;
      double h[3] = {r->pitch_tendon * ca, r->pitch_tendon * sa, 0.0}, p[3];
      for (int i = 0; i < 3; i++)
        p[i] = s->pos[3 * j + i] + R[3 * i] * h[0] + R[3 * i + 1] * h[1] + R[3 * i + 2] * h[2];
      draw_project(V, p, xy + 2 * j);
    }
    draw_item* it = draw_push(l, DI_LINE, "tendon");
    if (!it) break;
    it->stroke = draw_lighten(draw_tendon_rgb(k), light);
    it->width = 0.8;
    it->step = s->step;
    it->tendon = k + 1;
    draw_item_points(l, it, xy, end + 1);
  }
  free(xy);
}

static void disks(const tdcr_robot* r, const draw_shape* s, const double V[9], double light,
                  draw_list* l) {
  double rho = draw_disk_radius(r);
  for (int j = 0; j <= r->n_disk; j++) {
    const double* R = s->rot + 9 * j;
    double ex[3] = {R[0], R[3], R[6]}, ey[3] = {R[1], R[4], R[7]};
    draw_item* it = draw_push(l, DI_ELLIPSE, s->role == TDCR_SHAPE_PATH ? "disk-faded" : "disk");
    if (!it) return;
    draw_circle_ellipse(V, s->pos + 3 * j, ex, ey, rho, &it->cx, &it->cy, &it->rx, &it->ry,
                        &it->angle);
    it->stroke = draw_lighten(DISK_RGB, light);
    it->fill = draw_lighten(0xdddddd, light);
    it->fill_a = 0.35;
    it->width = 0.8;
    it->step = s->step;
    it->disk = j;
  }
}

/* one line per run of subsegments with the same locked state */
static void backbone(const tdcr_robot* r, const draw_shape* s, const double V[9], int m,
                     double light, draw_list* l) {
  int n = r->n_disk;
  double* xy = malloc(2 * (size_t)(n * m + 1) * sizeof *xy);
  if (!xy) {
    l->oom = 1;
    return;
  }
  for (int a = 1; a <= n;) {
    int locked = draw_locked(s, a), b = a;
    while (b < n && draw_locked(s, b + 1) == locked) b++;
    int k = 0;
    draw_project(V, s->pos + 3 * (a - 1), xy + 2 * k++);
    for (int j = a; j <= b; j++)
      for (int i = 1; i <= m; i++) {
        double p[3];
        tdcr_arc_point(r, s->q, s->pos, s->rot, j, r->seg_length * i / m, p, NULL);
        draw_project(V, p, xy + 2 * k++);
      }
    const char* cls = locked ? "backbone locked" : "backbone free";
    if (s->role == TDCR_SHAPE_PATH) cls = locked ? "backbone-faded locked" : "backbone-faded free";
    draw_item* it = draw_push(l, DI_LINE, cls);
    if (!it) break;
    it->stroke = draw_lighten(locked ? TDCR_DRAW_LOCKED_RGB : TDCR_DRAW_FREE_RGB, light);
    it->width = s->role == TDCR_SHAPE_PATH ? 1.5 : 3.0;
    it->step = s->step;
    it->from = a - 1;
    it->to = b;
    draw_item_points(l, it, xy, k);
    a = b + 1;
  }
  free(xy);
}

static void mechanisms(const tdcr_robot* r, const draw_shape* s, const double V[9], double light,
                       draw_list* l) {
  for (int i = 0; i < r->n_lock; i++) {
    int disk = r->lock_disk[i], on = draw_engaged(s, disk);
    double uv[2];
    draw_project(V, s->pos + 3 * disk, uv);
    draw_item* it = draw_push(l, DI_MARKER, on ? "mechanism engaged" : "mechanism");
    if (!it) return;
    it->cx = uv[0];
    it->cy = uv[1];
    it->size = 8.0;
    it->stroke = draw_lighten(TDCR_DRAW_MECH_RGB, light);
    it->fill = it->stroke;
    it->fill_a = on ? 1.0 : 0.0;
    it->width = 1.5;
    it->step = s->step;
    it->disk = disk;
  }
}

int draw_disk_load(const draw_shape* s, int disk, int moment, double v[3]) {
  int any = 0;
  v[0] = v[1] = v[2] = 0.0;
  for (int k = 0; k < s->n_load; k++)
    if (s->load[k].disk == disk) {
      const double* x = moment ? s->load[k].moment : s->load[k].force;
      for (int i = 0; i < 3; i++) v[i] += x[i];
      any = 1;
    }
  return any;
}

static double norm3(const double v[3]) {
  return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* an arrow head (filled triangle) of length h with its point at b (view
 * space), pointing along the unit (ux, uy) */
static void head(draw_list* l, const double b[2], double ux, double uy, double h, unsigned rgb,
                 const char* cls, int step, int disk) {
  double xy[6] = {b[0],
                  b[1],
                  b[0] - h * ux - 0.5 * h * uy,
                  b[1] - h * uy + 0.5 * h * ux,
                  b[0] - h * ux + 0.5 * h * uy,
                  b[1] - h * uy - 0.5 * h * ux};
  draw_item* it = draw_push(l, DI_POLY, cls);
  if (!it) return;
  it->stroke = it->fill = rgb;
  it->fill_a = 1.0;
  it->step = step;
  it->disk = disk;
  draw_item_points(l, it, xy, 3);
}

/* A straight arrow from p along v (m) in view V: the line, and `heads`
 * heads stacked at its end (2: a moment's double head). Returns the
 * projected length (0: seen end-on, no head). */
static double arrow(draw_list* l, const double V[9], const double p[3], const double v[3], double L,
                    int heads, unsigned rgb, const char* cls, const char* head_cls, int step,
                    int disk) {
  double e[3] = {p[0] + v[0], p[1] + v[1], p[2] + v[2]}, a[2], b[2];
  draw_project(V, p, a);
  draw_project(V, e, b);
  double dx = b[0] - a[0], dy = b[1] - a[1], len = hypot(dx, dy);
  draw_item* it = draw_push(l, DI_LINE, cls);
  if (!it) return 0.0;
  double xy[4] = {a[0], a[1], b[0], b[1]};
  it->stroke = rgb;
  it->width = 2.0;
  it->step = step;
  it->disk = disk;
  draw_item_points(l, it, xy, 2);
  if (len < 1e-9) return 0.0; /* seen end-on */
  double h = fmin(0.35 * len / heads, 0.1 * L), ux = dx / len, uy = dy / len;
  for (int k = 0; k < heads; k++) {
    double at[2] = {b[0] - 0.8 * k * h * ux, b[1] - 0.8 * k * h * uy};
    head(l, at, ux, uy, h, rgb, head_cls, step, disk);
  }
  return len;
}

/* A moment M on a disk at c: the double-headed arrow along its axis (the
 * right-hand rule's vector, L * M / mmax long) and, round the axis, an arc
 * of 270 deg in the plane normal to it, turning in M's sense, with a head
 * at its end: the arc shows the sense where the axis is seen end-on. */
static void moment(const draw_shape* s, int disk, const double M[3], double mmax, double L,
                   const double V[9], double light, draw_list* l) {
  double mn = norm3(M), v[3], axis[3], ex[3], ey[3], xy[2 * 25];
  const double* c = s->pos + 3 * disk;
  unsigned rgb = draw_lighten(TDCR_DRAW_MOMENT_RGB, light);
  for (int i = 0; i < 3; i++) v[i] = L * M[i] / mmax, axis[i] = M[i] / mn;
  arrow(l, V, c, v, L, 2, rgb, "moment", "moment-head", s->step, disk);
  perp_pair(axis, ex, ey); /* ex x ey = axis: t rises in M's sense */
  double rho = 1.8 * draw_disk_radius(s->r);
  for (int k = 0; k <= 24; k++) {
    double t = 1.5 * PI * k / 24, p[3];
    for (int i = 0; i < 3; i++) p[i] = c[i] + rho * (cos(t) * ex[i] + sin(t) * ey[i]);
    draw_project(V, p, xy + 2 * k);
  }
  draw_item* it = draw_push(l, DI_LINE, "moment-arc");
  if (!it) return;
  it->stroke = rgb;
  it->width = 1.5;
  it->step = s->step;
  it->disk = disk;
  draw_item_points(l, it, xy, 25);
  double u[2]; /* the tangent at t = 3 pi / 2 is ex */
  draw_project(V, ex, u);
  double ul = hypot(u[0], u[1]);
  if (ul > 0.2)
    head(l, xy + 48, u[0] / ul, u[1] / ul, 0.4 * rho, rgb, "moment-arc-head", s->step, disk);
}

/* arrows of the loads' forces and moments, summed per disk */
static void loads(const tdcr_drawing* dr, const draw_shape* s, const double V[9], double fmax,
                  double mmax, double light, draw_list* l) {
  double L = draw_force_arrow(dr);
  for (int disk = 1; disk <= s->r->n_disk; disk++) {
    double f[3], M[3];
    if (!draw_disk_load(s, disk, 0, f)) continue;
    draw_disk_load(s, disk, 1, M);
    if (fmax > 0.0 && norm3(f) > 0.0) {
      double v[3] = {L * f[0] / fmax, L * f[1] / fmax, L * f[2] / fmax};
      arrow(l, V, s->pos + 3 * disk, v, L, 1, draw_lighten(TDCR_DRAW_LOAD_RGB, light), "load",
            "load-head", s->step, disk);
    }
    if (mmax > 0.0 && norm3(M) > 0.0) moment(s, disk, M, mmax, L, V, light, l);
  }
}

/* measured points (diamonds) and a thin line from each to its model disk */
static void measured(const draw_meas* m, const double V[9], draw_list* l) {
  for (int pass = 0; pass < 2; pass++)
    for (int k = 0; k < m->n; k++) {
      double a[2], b[2];
      draw_project(V, m->measured[k], a);
      draw_project(V, m->predicted[k], b);
      draw_item* it = draw_push(l, pass ? DI_MARKER : DI_LINE, pass ? "measured" : "meas-error");
      if (!it) return;
      it->stroke = TDCR_DRAW_MEASURED_RGB;
      it->step = m->step;
      it->disk = m->disk[k];
      it->error_mm = 1e3 * m->error[k];
      if (pass) {
        it->shape = 2;
        it->cx = a[0];
        it->cy = a[1];
        it->size = 9.0;
        it->fill = TDCR_DRAW_MEASURED_RGB;
        it->fill_a = 1.0;
      } else {
        double xy[4] = {a[0], a[1], b[0], b[1]};
        it->width = 1.0;
        draw_item_points(l, it, xy, 2);
      }
    }
}

static void tip(const tdcr_robot* r, const draw_shape* s, const double V[9], double light,
                draw_list* l) {
  double uv[2];
  draw_project(V, s->pos + 3 * r->n_disk, uv);
  draw_item* it = draw_push(l, DI_MARKER, s->role == TDCR_SHAPE_PATH ? "tip-faded" : "tip");
  if (!it) return;
  it->shape = 1;
  it->cx = uv[0];
  it->cy = uv[1];
  it->size = 5.0;
  it->stroke = it->fill = draw_lighten(TDCR_DRAW_FREE_RGB, light);
  it->fill_a = 1.0;
  it->step = s->step;
  it->disk = r->n_disk;
}

static void trail(const draw_trail* t, const double V[9], draw_list* l) {
  double* xy = malloc(2 * (size_t)t->n * sizeof *xy);
  if (!xy) {
    l->oom = 1;
    return;
  }
  for (int i = 0; i < t->n; i++) draw_project(V, t->p + 3 * i, xy + 2 * i);
  draw_item* it = draw_push(l, DI_LINE, "trail");
  if (it) {
    it->stroke = TDCR_DRAW_TRAIL_RGB;
    it->width = 2.0;
    it->dash = 0;
    it->step = t->step;
    draw_item_points(l, it, xy, t->n);
  }
  free(xy);
}

/* the largest per-disk sum of forces (moment 0) or moments (1) drawn */
static double load_max(const tdcr_drawing* dr, int step, int moment) {
  double m = 0.0, v[3];
  for (int i = 0; i < dr->n_shape; i++) {
    const draw_shape* s = &dr->shape[i];
    if (!draw_shape_shown(dr, i, step)) continue;
    for (int disk = 1; disk <= s->r->n_disk; disk++)
      if (draw_disk_load(s, disk, moment, v)) m = fmax(m, norm3(v));
  }
  return m;
}

double draw_force_max(const tdcr_drawing* dr, int step) {
  return load_max(dr, step, 0);
}

double draw_moment_max(const tdcr_drawing* dr, int step) {
  return load_max(dr, step, 1);
}

double draw_force_arrow(const tdcr_drawing* dr) {
  return 0.2 * dr->r->length;
}

/* the tips of the waypoints of step's path, on its trail */
static void waypoints(const tdcr_drawing* dr, int step, const double V[9], draw_list* l) {
  for (int i = 0; i < dr->n_shape; i++) {
    const draw_shape* s = &dr->shape[i];
    if (s->role != TDCR_SHAPE_WAYPOINT || s->step != step) continue;
    double uv[2];
    draw_project(V, s->pos + 3 * s->r->n_disk, uv);
    draw_item* it = draw_push(l, DI_MARKER, "waypoint");
    if (!it) return;
    it->shape = 1;
    it->cx = uv[0];
    it->cy = uv[1];
    it->size = 6.0;
    it->stroke = TDCR_DRAW_TRAIL_RGB;
    it->fill = 0xffffff;
    it->fill_a = 1.0;
    it->width = 1.5;
    it->step = step;
    it->index = s->point;
  }
}

void draw_build_earlier(const tdcr_drawing* dr, int step, const double V[9], int m, draw_list* l) {
  for (int i = 0; i < dr->n_shape; i++) {
    const draw_shape* s = &dr->shape[i];
    const tdcr_robot* r = s->r;
    if (s->role != TDCR_SHAPE_STEP || s->step >= step) continue;
    double* xy = malloc(2 * (size_t)(r->n_disk * m + 1) * sizeof *xy);
    if (!xy) {
      l->oom = 1;
      return;
    }
    int k = 0;
    draw_project(V, s->pos, xy + 2 * k++);
    for (int j = 1; j <= r->n_disk; j++)
      for (int a = 1; a <= m; a++) {
        double p[3];
        tdcr_arc_point(r, s->q, s->pos, s->rot, j, r->seg_length * a / m, p, NULL);
        draw_project(V, p, xy + 2 * k++);
      }
    draw_item* it = draw_push(l, DI_LINE, "backbone-earlier");
    if (it) {
      it->stroke = DRAW_EARLIER_RGB;
      it->width = 2.5;
      it->step = s->step;
      draw_item_points(l, it, xy, k);
    }
    free(xy);
  }
}

void draw_build_panel(const tdcr_drawing* dr, const tdcr_draw_opts* o, const double V[9],
                      draw_list* l) {
  int n_step = tdcr_drawing_n_step(dr);
  double fm = draw_force_max(dr, o->step), mm = draw_moment_max(dr, o->step);
  obstacles(dr, V, l);
  axes(V, 0.15 * dr->r->length, l);
  for (int i = 0; i < dr->n_shape; i++) {
    const draw_shape* s = &dr->shape[i];
    const tdcr_robot* r = s->r;
    if (!draw_shape_shown(dr, i, o->step) || s->role == TDCR_SHAPE_WAYPOINT) continue;
    /* a step's trail goes under the step's own shape, over its faded ones */
    if (s->role == TDCR_SHAPE_STEP) {
      for (int t = 0; t < dr->n_trail; t++)
        if (dr->trail[t].step == s->step) trail(&dr->trail[t], V, l);
      waypoints(dr, s->step, V, l);
    }
    double light = lightness(dr, s, n_step, o->step);
    if (o->tendons && s->role == TDCR_SHAPE_STEP) tendons(r, s, V, light, l);
    disks(r, s, V, light, l);
    backbone(r, s, V, o->disk_points, light, l);
    if (s->role == TDCR_SHAPE_STEP) {
      mechanisms(r, s, V, light, l);
      loads(dr, s, V, fm, mm, light, l);
    }
    tip(r, s, V, light, l);
    const draw_meas* m = s->role == TDCR_SHAPE_STEP ? draw_meas_of(dr, s->step) : NULL;
    if (m) measured(m, V, l);
  }
}
