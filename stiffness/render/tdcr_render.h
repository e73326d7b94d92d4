/* tdcr_render.h: public API of the render library (lockplan::render): line
 * charts drawn with cairo as PNG or SVG, and the chart of a sweep's rows
 * (log10 CMI against the lock disk d). It is a library of its own so that
 * the model, stiffness and planner libraries do not depend on cairo and
 * fontconfig; only programs that draw link it.
 */
#ifndef TDCR_RENDER_H
#define TDCR_RENDER_H

#include <stddef.h>
#include <stdio.h>

#include "tdcr_stiffness.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ charts */

typedef enum tdcr_chart_format { TDCR_CHART_PNG = 0, TDCR_CHART_SVG = 1 } tdcr_chart_format;

/* Where chart bytes go: return 0 on success, nonzero on a write error. */
typedef int (*tdcr_write_fn)(void* user, const unsigned char* data, size_t n);

#define TDCR_CHART_MAX_SERIES 32

/* One line of a chart. Points with a non-finite y are gaps. */
typedef struct tdcr_chart_series {
  const char* label; /* legend text (not owned) */
  int n;             /* points */
  const double* x;   /* (n), not owned */
  const double* y;   /* (n), not owned */
  int hline;         /* 1: draw y[0] as a horizontal line across the plot; x unused */
  int color;         /* palette index */
  int dash;          /* 0 solid, 1 dashed, 2 dotted */
  int marker;        /* 0 none, 1 circle, 2 square, 3 triangle */
} tdcr_chart_series;

typedef struct tdcr_chart {
  const char* title;  /* nullable */
  const char* xlabel; /* axis labels, with units, e.g. "lock disk d" */
  const char* ylabel;
  double width, height; /* pixels (PNG) or points (SVG); <= 0: 800 x 520 */
  int n_series;
  tdcr_chart_series series[TDCR_CHART_MAX_SERIES];
} tdcr_chart;

/* Render a line chart (axes with ticks and labels, legend) with cairo to a
 * write callback. Returns TDCR_OK, TDCR_EINVAL (no finite point), TDCR_EIO
 * (a write failed) or TDCR_ENOMEM (cairo failed). */
tdcr_status tdcr_chart_render(const tdcr_chart* c, tdcr_chart_format fmt, tdcr_write_fn write,
                              void* user);

/* Same, to a stdio stream (a file, or a buffer from open_memstream). */
tdcr_status tdcr_chart_write(const tdcr_chart* c, tdcr_chart_format fmt, FILE* f);

/* Chart of log10 CMI against d for a sweep's rows: one line per case and
 * combination of the other grid variables; a case without d (the unlocked
 * robot) is a horizontal line. Unconverged rows are gaps. */
tdcr_status tdcr_sweep_chart(const tdcr_sweep_result* res, tdcr_cmi_kind kind,
                             tdcr_chart_format fmt, FILE* f);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_RENDER_H */
