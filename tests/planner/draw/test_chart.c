/* test_chart.c: line charts and sweep charts (planner/draw/chart.c): the
 * preset Fig. 7 sweep (configs/sweeps/fig7.yaml) drawn as PNG and SVG, an
 * unconverged row drawn as a gap, and a chart without a finite point
 * refused. The sweep's numbers are tests/stiffness/test_sweep.c's. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "tdcr_draw.h"

/* cairo's fonts come from fontconfig, which keeps process-wide caches that
 * LeakSanitizer would report at exit; they are not leaks of this code. */
const char* __lsan_default_suppressions(void);
const char* __lsan_default_suppressions(void) {
  return "leak:libfontconfig\n";
}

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
  char* buf;
  size_t len = chart(res, TDCR_CMI6_SI, TDCR_CHART_PNG, &buf);
  CHECK(len > 1000 && memcmp(buf, "\x89PNG\r\n\x1a\n", 8) == 0);
  free(buf);
  len = chart(res, TDCR_CMI6_SI, TDCR_CHART_SVG, &buf);
  CHECK(len > 1000 && strstr(buf, "<svg") != NULL);
  free(buf);
  /* an unconverged row is a gap: the chart is still drawn */
  res->row[3].converged = 0;
  res->row[3].status = TDCR_ENOCONV;
  len = chart(res, TDCR_CMI3_MM, TDCR_CHART_SVG, &buf);
  CHECK(len > 1000);
  free(buf);
  tdcr_sweep_result_destroy(res);
  tdcr_sweep_destroy(s);
}

static void test_no_finite_point(void) {
  tdcr_chart c;
  memset(&c, 0, sizeof c);
  double x = 1.0, y = NAN;
  c.n_series = 1;
  c.series[0].n = 1;
  c.series[0].x = &x;
  c.series[0].y = &y;
  FILE* f = tmpfile();
  CHECK(f && tdcr_chart_write(&c, TDCR_CHART_SVG, f) == TDCR_EINVAL);
  if (f) fclose(f);
}

int main(void) {
  tdcr_gsl_error_handler_off();
  const char* src = getenv("TDCR_SOURCE_DIR");
  if (!src) src = ".";
  test_sweep_charts(src);
  test_no_finite_point();
  return check_report("test_chart");
}
