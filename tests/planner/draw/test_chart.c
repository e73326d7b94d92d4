/* test_chart.c: line charts and sweep charts (planner/draw/chart.c): the
 * preset Fig. 7 sweep (configs/sweeps/fig7.yaml) drawn as PNG and SVG.
 *
 * The SVG is read back for its structure (the axes: one frame, tick labels
 * on both axes, the axis titles, the y title turned; one <path
 * class="series"> per series; the legend's labels, one per series, with
 * the sweep's case names) and for its numbers: the tick labels give the
 * data-to-pixel map of each axis, and every point of every series must lie
 * at the map of its row's d and log10 CMI6 (0.003 px: the file prints 0.001
 * px, and the map is read from labels printed the same way), the unlocked
 * case as a horizontal line across the plot. The PNG is painted from the
 * same page: the last series' last marker has the series' colour (the
 * stroke its SVG path states) at its centre. An unconverged row is a gap
 * (a second subpath, one marker fewer); a label too long for the page is
 * shortened with "..." to end inside it (measured with cairo's
 * "sans-serif", the painter's font), at a character boundary; a chart
 * without a finite point, or with too many series, is refused; the
 * callback form gives the same bytes as the stream form and reports a
 * failed write. The sweep's numbers are tests/stiffness/test_sweep.c's. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw_fixture.h"

/* the chart of res in fmt, in memory; its length, 0 on failure */
static size_t chart(const tdcr_sweep_result* res, tdcr_cmi_kind kind, tdcr_chart_format fmt,
                    char** buf) {
  size_t len = 0;
  *buf = NULL;
  FILE* f = open_memstream(buf, &len);
  if (!f) return 0;
  tdcr_status st = tdcr_sweep_chart(res, kind, fmt, f);
  fclose(f);
  return st == TDCR_OK ? len : 0;
}

/* a line chart in memory */
static size_t line_chart(const tdcr_chart* c, tdcr_chart_format fmt, char** buf) {
  size_t len = 0;
  *buf = NULL;
  FILE* f = open_memstream(buf, &len);
  if (!f) return 0;
  tdcr_status st = tdcr_chart_write(c, fmt, f);
  fclose(f);
  return st == TDCR_OK ? len : 0;
}

/* the k-th (0-based) element that starts with key, or NULL */
static const char* nth(const char* s, const char* key, int k) {
  const char* p = strstr(s, key);
  for (; p && k > 0; k--) p = strstr(p + 1, key);
  return p;
}

/* the text content of the element at p into out */
static void content_of(const char* p, char* out, size_t n) {
  const char* a = strchr(p, '>');
  const char* b = a ? strchr(a, '<') : NULL;
  size_t len = a && b ? (size_t)(b - a - 1) : 0;
  if (len >= n) len = n - 1;
  memcpy(out, a ? a + 1 : "", len);
  out[len] = '\0';
}

/* A linear map value -> pixel from an axis' tick labels (class cls): the
 * x attribute (x axis) or the y attribute less the 4 px baseline offset
 * (y axis) of the first and last label. Returns the number of labels. */
static int tick_map(const char* svg, const char* cls, int y_axis, double* a, double* b) {
  int n = count_of(svg, cls);
  if (n < 2) return n;
  double v[2], p[2];
  for (int i = 0; i < 2; i++) {
    const char* t = nth(svg, cls, i ? n - 1 : 0);
    char buf[64];
    content_of(t, buf, sizeof buf);
    v[i] = atof(buf);
    p[i] = y_axis ? attr_of(t, "y") - 4.0 : attr_of(t, "x");
  }
  *b = (p[1] - p[0]) / (v[1] - v[0]);
  *a = p[0] - *b * v[0];
  return n;
}

/* the points of a path's d ("M x,y L x,y ... M ..."): count, subpaths */
static int path_points(const char* p, double* xy, int max, int* n_sub) {
  const char* a = strstr(p, " d=\"");
  int k = 0, used;
  char c;
  *n_sub = 0;
  if (!a) return 0;
  a += 4;
  while (k < max && sscanf(a, "%c%lf,%lf%n", &c, &xy[2 * k], &xy[2 * k + 1], &used) == 3 &&
         (c == 'M' || c == 'L')) {
    *n_sub += c == 'M';
    k++;
    a += used;
    if (*a == ' ') a++;
  }
  return k;
}

/* the rows of a series of tdcr_sweep_chart: a run of rows of one case and
 * one combination of the other grid variables; returns the series' count */
static int series_of(const tdcr_sweep_result* res, int* first, int* n, int max) {
  int k = 0;
  for (int i = 0; i < res->n_row && k < max;) {
    int j = i + 1;
    while (j < res->n_row && res->row[j].case_index == res->row[i].case_index &&
           memcmp(res->row[j].var, res->row[i].var, sizeof(double) * (size_t)res->row[i].n_var) ==
               0)
      j++;
    first[k] = i;
    n[k++] = j - i;
    i = j;
  }
  return k;
}

static double cmi6(const tdcr_sweep_row* r) {
  return r->converged && r->status == TDCR_OK ? r->cmi.log10_cmi6_si : (double)NAN;
}

static void test_sweep_svg(const tdcr_sweep_result* res) {
  char* svg;
  size_t len = chart(res, TDCR_CMI6_SI, TDCR_CHART_SVG, &svg);
  CHECK(len > 1000 && strstr(svg, "<svg") != NULL);
  if (!len) return;
  int first[TDCR_CHART_MAX_SERIES], n[TDCR_CHART_MAX_SERIES];
  int n_series = series_of(res, first, n, TDCR_CHART_MAX_SERIES);
  CHECK(n_series == 5); /* C and S in two configurations, and the unlocked robot */
  /* axes */
  CHECK(count_of(svg, "<polygon class=\"frame\"") == 1);
  double ax, bx, ay, by;
  CHECK(tick_map(svg, "<text class=\"tick-label x\"", 0, &ax, &bx) >= 3);
  CHECK(tick_map(svg, "<text class=\"tick-label y\"", 1, &ay, &by) >= 3);
  CHECK(bx > 0.0 && by < 0.0); /* d to the right, CMI up */
  CHECK(count_of(svg, "<polyline class=\"tick x\"") ==
        count_of(svg, "<text class=\"tick-label x\""));
  char buf[512];
  const char* t = strstr(svg, "<text class=\"axis-title x\"");
  CHECK(t != NULL);
  if (t) content_of(t, buf, sizeof buf);
  CHECK(t && strcmp(buf, "lock disk d (disk index, 0 = base)") == 0);
  t = strstr(svg, "<text class=\"axis-title y\"");
  CHECK(t && strstr(t, "transform=\"rotate(-90.000 ") < strchr(t, '>') &&
        strstr(t, "transform=\"rotate(-90.000 ") != NULL);
  t = strstr(svg, "<text class=\"chart-title\"");
  CHECK(t != NULL);
  if (t) content_of(t, buf, sizeof buf);
  CHECK(t && strcmp(buf, "Fig. 7: log10 CMI6 against the middle lock disk d (ideal-16)") == 0);
  /* one path per series, each point where its row's numbers map */
  CHECK(count_of(svg, "<path class=\"series\"") == n_series);
  const char* frame = strstr(svg, "<polygon class=\"frame\"");
  double box[8] = {0};
  CHECK(frame && points_of(frame, box, 4) == 4);
  for (int s = 0; s < n_series; s++) {
    char key[96];
    snprintf(key, sizeof key, "<path class=\"series\" data-index=\"%d\"", s);
    const char* p = strstr(svg, key);
    CHECK(p != NULL);
    if (!p) continue;
    double xy[2 * 64];
    int n_sub, k = path_points(p, xy, 64, &n_sub);
    const tdcr_sweep_row* r = res->row + first[s];
    if (r->d < 0) { /* the unlocked robot: across the plot at its CMI */
      CHECK(k == 2 && n_sub == 1);
      CHECK_NEAR(xy[0], box[0], 1e-9);
      CHECK_NEAR(xy[2], box[2], 1e-9);
      CHECK_NEAR(xy[1], ay + by * cmi6(r), 3e-3);
      CHECK_NEAR(xy[3], ay + by * cmi6(r), 3e-3);
    } else {
      CHECK(k == n[s] && n_sub == 1);
      for (int i = 0; i < k && i < n[s]; i++) {
        CHECK_NEAR(xy[2 * i], ax + bx * r[i].d, 3e-3);
        CHECK_NEAR(xy[2 * i + 1], ay + by * cmi6(r + i), 3e-3);
      }
      snprintf(key, sizeof key, "class=\"series-marker\" data-index=\"%d\"", s);
      CHECK(count_of(svg, key) == n[s]);
    }
    /* its legend: a swatch and the case's name (no other grid variable) */
    snprintf(key, sizeof key, "<text class=\"legend\" data-index=\"%d\"", s);
    t = strstr(svg, key);
    CHECK(t != NULL);
    if (t) content_of(t, buf, sizeof buf);
    CHECK(r->n_var == 0 && t && strcmp(buf, r->case_name) == 0);
    snprintf(key, sizeof key, "class=\"legend-swatch\" data-index=\"%d\"", s);
    CHECK(count_of(svg, key) == 1);
  }
  CHECK(count_of(svg, "<text class=\"legend\"") == n_series);
  free(svg);
}

static void test_sweep_png(const tdcr_sweep_result* res) {
  char *png, *svg;
  size_t n_png = chart(res, TDCR_CMI6_SI, TDCR_CHART_PNG, &png);
  CHECK(chart(res, TDCR_CMI6_SI, TDCR_CHART_SVG, &svg) > 1000);
  CHECK(n_png > 1000 && memcmp(png, "\x89PNG\r\n\x1a\n", 8) == 0);
  cairo_surface_t* img = png_decode(png, n_png);
  CHECK(cairo_surface_status(img) == CAIRO_STATUS_SUCCESS);
  CHECK(cairo_image_surface_get_width(img) == 800 && cairo_image_surface_get_height(img) == 520);
  /* the last series with markers: its last marker is painted last of the plot */
  const char* p = NULL;
  int s = TDCR_CHART_MAX_SERIES;
  char key[96];
  while (!p && --s >= 0) {
    snprintf(key, sizeof key, "class=\"series-marker\" data-index=\"%d\"", s);
    p = strstr(svg, key);
  }
  CHECK(p != NULL);
  for (const char* q = p; q; q = strstr(q + 1, key)) p = q;
  snprintf(key, sizeof key, "<path class=\"series\" data-index=\"%d\"", s);
  const char* path = strstr(svg, key);
  const char* stroke = path ? strstr(path, "stroke=\"#") : NULL;
  unsigned rgb = 0;
  CHECK(stroke && sscanf(stroke, "stroke=\"#%6x\"", &rgb) == 1);
  /* the marker is a <rect> (square), <circle> or <polygon> (triangle): its centre */
  double cx = attr_of(p, "cx"), cy = attr_of(p, "cy");
  if (!isfinite(cx)) cx = attr_of(p, "x") + 0.5 * attr_of(p, "width");
  if (!isfinite(cy)) cy = attr_of(p, "y") + 0.5 * attr_of(p, "height");
  CHECK(isfinite(cx) && isfinite(cy));
  if (cairo_surface_status(img) == CAIRO_STATUS_SUCCESS && isfinite(cx) && isfinite(cy)) {
    int c[3];
    rgb_at(img, (int)floor(cx), (int)floor(cy), c); /* a pixel well inside the 7 px mark */
    CHECK(c[0] == (int)(rgb >> 16) && c[1] == (int)((rgb >> 8) & 0xff) &&
          c[2] == (int)(rgb & 0xff));
    rgb_at(img, 5, 515, c); /* the corner: background */
    CHECK(c[0] == 255 && c[1] == 255 && c[2] == 255);
  }
  cairo_surface_destroy(img);
  free(png);
  free(svg);
}

/* an unconverged row is a gap: the chart is still drawn, its series in two pieces */
static void test_gap(tdcr_sweep_result* res) {
  int first[TDCR_CHART_MAX_SERIES], n[TDCR_CHART_MAX_SERIES];
  series_of(res, first, n, TDCR_CHART_MAX_SERIES);
  CHECK(first[0] == 0 && n[0] > 5); /* row 3 inside series 0 */
  int conv = res->row[3].converged;
  tdcr_status status = res->row[3].status;
  res->row[3].converged = 0;
  res->row[3].status = TDCR_ENOCONV;
  char* svg;
  size_t len = chart(res, TDCR_CMI3_MM, TDCR_CHART_SVG, &svg);
  CHECK(len > 1000);
  if (len) {
    const char* p = strstr(svg, "<path class=\"series\" data-index=\"0\"");
    double xy[2 * 64];
    int n_sub, k = p ? path_points(p, xy, 64, &n_sub) : 0;
    CHECK(p && k == n[0] - 1 && n_sub == 2);
    CHECK(count_of(svg, "class=\"series-marker\" data-index=\"0\"") == n[0] - 1);
    free(svg);
  }
  res->row[3].converged = conv;
  res->row[3].status = status;
}

static void test_sweep_charts(const char* src) {
  char path[1200], err[1024];
  snprintf(path, sizeof path, "%s/configs/sweeps/fig7.yaml", src);
  tdcr_sweep* s = tdcr_sweep_load(path, err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  tdcr_sweep_result* res = NULL;
  CHECK(tdcr_sweep_run(s, NULL, NULL, NULL, &res, err, sizeof err) == TDCR_OK && res);
  if (!res) {
    tdcr_sweep_destroy(s);
    return;
  }
  test_sweep_svg(res);
  test_sweep_png(res);
  test_gap(res);
  tdcr_sweep_result_destroy(res);
  tdcr_sweep_destroy(s);
}

/* 1 if s is well-formed UTF-8 */
static int utf8_ok(const char* s) {
  for (const unsigned char* p = (const unsigned char*)s; *p;) {
    int k = *p < 0x80 ? 0 : (*p & 0xe0) == 0xc0 ? 1 : (*p & 0xf0) == 0xe0 ? 2 : -1;
    if (k < 0) return 0;
    p++;
    for (; k > 0; k--, p++)
      if ((*p & 0xc0) != 0x80) return 0;
  }
  return 1;
}

/* a label far wider than the page ends inside it, shortened with "..." */
static void test_long_label(void) {
  static const double x[3] = {0, 1, 2}, y[3] = {1, 3, 2};
  char longest[900] = "";                                                /* 100 x 8 bytes */
  for (int i = 0; i < 100; i++) strcat(longest, "\xc3\xa9l\xc3\xa8ve "); /* "élève " */
  tdcr_chart c;
  memset(&c, 0, sizeof c);
  c.xlabel = "x";
  c.ylabel = "y";
  c.n_series = 2;
  c.series[0] = (tdcr_chart_series){"short", 3, x, y, 0, 0, 0, 1};
  c.series[1] = (tdcr_chart_series){longest, 3, x, y, 0, 1, 1, 3};
  char* svg;
  size_t len = line_chart(&c, TDCR_CHART_SVG, &svg);
  CHECK(len > 500);
  if (!len) return;
  const char* t = strstr(svg, "<text class=\"legend\" data-index=\"1\"");
  char buf[1024] = "";
  CHECK(t != NULL);
  if (t) content_of(t, buf, sizeof buf);
  size_t n = strlen(buf);
  CHECK(n > 3 && n < strlen(longest) && strcmp(buf + n - 3, "...") == 0 && utf8_ok(buf));
  /* its width in the painter's font: inside the 800 px page */
  cairo_surface_t* sf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(sf);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, attr_of(t, "font-size"));
  cairo_text_extents_t e;
  cairo_text_extents(cr, buf, &e);
  CHECK(t && attr_of(t, "x") + e.x_advance <= 800.0);
  CHECK(t && attr_of(t, "x") + e.x_advance > 700.0); /* shortened no more than needed */
  cairo_destroy(cr);
  cairo_surface_destroy(sf);
  /* the plot keeps 100 px of width */
  double box[8] = {0};
  const char* fr = strstr(svg, "<polygon class=\"frame\"");
  CHECK(fr && points_of(fr, box, 4) == 4 && box[2] - box[0] >= 100.0 - 1e-9);
  /* the short label is whole */
  t = strstr(svg, "<text class=\"legend\" data-index=\"0\"");
  if (t) content_of(t, buf, sizeof buf);
  CHECK(t && strcmp(buf, "short") == 0);
  CHECK(count_of(svg, "<polygon class=\"series-marker\" data-index=\"1\"") == 3); /* triangles */
  free(svg);
}

typedef struct sink {
  char* buf;
  size_t n;
  int calls, fail;
} sink;

static int sink_write(void* user, const unsigned char* data, size_t n) {
  sink* s = user;
  s->calls++;
  if (s->fail) return -1;
  char* p = realloc(s->buf, s->n + n);
  if (!p) return -1;
  memcpy(p + s->n, data, n);
  s->buf = p;
  s->n += n;
  return 0;
}

static void test_render_callback(void) {
  static const double x[2] = {0, 1}, y[2] = {0, 1};
  tdcr_chart c;
  memset(&c, 0, sizeof c);
  c.title = "t";
  c.n_series = 1;
  c.series[0] = (tdcr_chart_series){"a", 2, x, y, 0, 0, 0, 2};
  for (int fmt = 0; fmt < 2; fmt++) {
    char* direct;
    size_t n = line_chart(&c, (tdcr_chart_format)fmt, &direct);
    sink s = {NULL, 0, 0, 0};
    CHECK(tdcr_chart_render(&c, (tdcr_chart_format)fmt, sink_write, &s) == TDCR_OK);
    CHECK(n > 100 && s.n == n && s.buf && memcmp(s.buf, direct, n) == 0);
    free(s.buf);
    free(direct);
    sink bad = {NULL, 0, 0, 1};
    CHECK(tdcr_chart_render(&c, (tdcr_chart_format)fmt, sink_write, &bad) == TDCR_EIO);
    CHECK(bad.calls == 1);
  }
}

static void test_refused(void) {
  tdcr_chart c;
  memset(&c, 0, sizeof c);
  double x = 1.0, y = NAN;
  c.n_series = 1;
  c.series[0].n = 1;
  c.series[0].x = &x;
  c.series[0].y = &y;
  FILE* f = tmpfile();
  CHECK(f && tdcr_chart_write(&c, TDCR_CHART_SVG, f) == TDCR_EINVAL);
  y = 1.0;
  c.n_series = TDCR_CHART_MAX_SERIES + 1;
  CHECK(f && tdcr_chart_write(&c, TDCR_CHART_SVG, f) == TDCR_EINVAL);
  c.n_series = 1;
  c.width = 9000.0;
  CHECK(f && tdcr_chart_write(&c, TDCR_CHART_PNG, f) == TDCR_EINVAL);
  CHECK(f && ftell(f) == 0); /* nothing written */
  if (f) fclose(f);
}

int main(void) {
  tdcr_gsl_error_handler_off();
  const char* src = getenv("TDCR_SOURCE_DIR");
  if (!src) src = ".";
  test_sweep_charts(src);
  test_long_label();
  test_render_callback();
  test_refused();
  return check_report("test_chart");
}
