/* items.c: the display list (draw_list) and the small geometry it needs:
 * orthographic projection, the ellipse a circle makes in a view, convex
 * hulls (boxes and cylinders are drawn as the hull of their outline) and
 * bounds. An item owns its points and text; a failed allocation marks the
 * list (oom) instead of failing each caller, and the layout reports it.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw_internal.h"

void draw_list_release(draw_list* l) {
  for (int i = 0; i < l->n; i++) {
    free(l->item[i].xy);
    free(l->item[i].text);
  }
  free(l->item);
  memset(l, 0, sizeof *l);
}

draw_item* draw_push(draw_list* l, draw_kind kind, const char* cls) {
  if (l->n == l->cap) {
    int nc = l->cap ? 2 * l->cap : 64;
    draw_item* p = realloc(l->item, (size_t)nc * sizeof *p);
    if (!p) {
      l->oom = 1;
      return NULL;
    }
    l->item = p;
    l->cap = nc;
  }
  draw_item* it = &l->item[l->n++];
  memset(it, 0, sizeof *it);
  it->kind = kind;
  it->cls = cls;
  it->step = it->disk = it->from = it->to = it->tendon = it->index = -1;
  it->stroke_a = 1.0;
  it->width = 1.0;
  it->error_mm = -1.0;
  return it;
}

int draw_item_points(draw_list* l, draw_item* it, const double* xy, int n) {
  it->xy = malloc(2 * (size_t)n * sizeof *xy);
  if (!it->xy) {
    l->oom = 1;
    return -1;
  }
  memcpy(it->xy, xy, 2 * (size_t)n * sizeof *xy);
  it->n = n;
  return 0;
}

int draw_item_text(draw_list* l, draw_item* it, const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  size_t n = strlen(buf) + 1;
  if (!(it->text = malloc(n))) {
    l->oom = 1;
    return -1;
  }
  memcpy(it->text, buf, n);
  return 0;
}

draw_item* draw_push_text(draw_list* l, double x, double y, double size, unsigned rgb,
                          const char* cls, const char* s) {
  draw_item* it = draw_push(l, DI_TEXT, cls);
  if (!it) return NULL;
  it->cx = x;
  it->cy = y;
  it->size = size;
  it->stroke = rgb;
  draw_item_text(l, it, "%s", s);
  return it;
}

draw_item* draw_push_segment(draw_list* l, double x0, double y0, double x1, double y1, unsigned rgb,
                             double width, const char* cls) {
  double xy[4] = {x0, y0, x1, y1};
  draw_item* it = draw_push(l, DI_LINE, cls);
  if (!it) return NULL;
  it->stroke = rgb;
  it->width = width;
  draw_item_points(l, it, xy, 2);
  return it;
}

unsigned draw_lighten(unsigned rgb, double t) {
  unsigned out = 0;
  for (int s = 16; s >= 0; s -= 8) {
    double c = (double)((rgb >> s) & 0xffu);
    c += t * (255.0 - c);
    out |= (unsigned)lround(c) << s;
  }
  return out;
}

void draw_project(const double V[9], const double p[3], double uv[2]) {
  uv[0] = V[0] * p[0] + V[1] * p[1] + V[2] * p[2];
  uv[1] = V[3] * p[0] + V[4] * p[1] + V[5] * p[2];
}

void draw_circle_ellipse(const double V[9], const double c[3], const double ex[3],
                         const double ey[3], double rho, double* cu, double* cv, double* ra,
                         double* rb, double* angle) {
  double uv[2], a[2], b[2];
  draw_project(V, c, uv);
  draw_project(V, ex, a);
  draw_project(V, ey, b);
  /* the image c + rho (a cos t + b sin t): semi-axes are the singular values
     of rho [a b], from the eigenvalues of M M^T */
  double p = a[0] * a[0] + b[0] * b[0], q = a[0] * a[1] + b[0] * b[1],
         r = a[1] * a[1] + b[1] * b[1];
  double m = 0.5 * (p + r), d = sqrt(0.25 * (p - r) * (p - r) + q * q);
  *cu = uv[0];
  *cv = uv[1];
  *ra = rho * sqrt(m + d);
  *rb = rho * sqrt(fmax(m - d, 0.0));
  *angle = 0.5 * atan2(2.0 * q, p - r);
}

static int cmp_pt(const void* x, const void* y) {
  const double *a = x, *b = y;
  if (a[0] != b[0]) return a[0] < b[0] ? -1 : 1;
  if (a[1] != b[1]) return a[1] < b[1] ? -1 : 1;
  return 0;
}

static double turn(const double* o, const double* a, const double* b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/* Andrew's monotone chain, counter-clockwise */
int draw_hull(double* xy, int n) {
  if (n < 3) return n;
  qsort(xy, (size_t)n, 2 * sizeof *xy, cmp_pt);
  double* h = malloc(2 * (size_t)(2 * n) * sizeof *h);
  if (!h) return n; /* the unsorted outline still draws */
  int k = 0;
  for (int i = 0; i < n; i++) {
    while (k >= 2 && turn(h + 2 * (k - 2), h + 2 * (k - 1), xy + 2 * i) <= 0.0) k--;
    memcpy(h + 2 * k++, xy + 2 * i, 2 * sizeof *h);
  }
  for (int i = n - 2, lo = k + 1; i >= 0; i--) {
    while (k >= lo && turn(h + 2 * (k - 2), h + 2 * (k - 1), xy + 2 * i) <= 0.0) k--;
    memcpy(h + 2 * k++, xy + 2 * i, 2 * sizeof *h);
  }
  k--; /* the last point is the first */
  memcpy(xy, h, 2 * (size_t)k * sizeof *h);
  free(h);
  return k;
}

static void grow_bounds(double lo[2], double hi[2], double x, double y) {
  lo[0] = fmin(lo[0], x);
  lo[1] = fmin(lo[1], y);
  hi[0] = fmax(hi[0], x);
  hi[1] = fmax(hi[1], y);
}

int draw_item_bounds(const draw_item* it, double lo[2], double hi[2]) {
  int any = 0;
  if (it->kind == DI_LINE || it->kind == DI_POLY || it->kind == DI_PATH) {
    for (int k = 0; k < it->n; k++)
      if (isfinite(it->xy[2 * k]) && isfinite(it->xy[2 * k + 1])) {
        grow_bounds(lo, hi, it->xy[2 * k], it->xy[2 * k + 1]);
        any = 1;
      }
  } else if (it->kind == DI_ELLIPSE) {
    double c = cos(it->angle), s = sin(it->angle);
    double hx = sqrt(it->rx * it->rx * c * c + it->ry * it->ry * s * s);
    double hy = sqrt(it->rx * it->rx * s * s + it->ry * it->ry * c * c);
    grow_bounds(lo, hi, it->cx - hx, it->cy - hy);
    grow_bounds(lo, hi, it->cx + hx, it->cy + hy);
    any = 1;
  } else if (it->kind == DI_MARKER || it->kind == DI_TEXT) {
    grow_bounds(lo, hi, it->cx, it->cy);
    any = 1;
  }
  return any;
}

int draw_list_bounds(const draw_list* l, double lo[2], double hi[2]) {
  lo[0] = lo[1] = HUGE_VAL;
  hi[0] = hi[1] = -HUGE_VAL;
  int any = 0;
  for (int i = 0; i < l->n; i++) any |= draw_item_bounds(&l->item[i], lo, hi);
  return any;
}
