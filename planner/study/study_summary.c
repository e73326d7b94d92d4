/* study_summary.c: the summary of a study per design.
 *
 * The stiffness range of a design for a target is the ratio of the
 * study's measure (cmi3 or cmi6) between the most compliant and the
 * stiffest plan that reach the target's shape: the range row's ratio, or
 * the max_cmi row's measure over the min_cmi row's when both reached. A
 * target that either plan misses has no range. Quantiles are nearest-rank
 * (index round(q (n - 1)) of the sorted values), so each is one of the
 * measured ratios.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

static int cmp_double(const void* x, const void* y) {
  double a = *(const double*)x, b = *(const double*)y;
  return (a > b) - (a < b);
}

/* v sorted in place; NaN for n = 0 */
static double quantile(double* v, int n, double q) {
  if (n == 0) return (double)NAN;
  int i = (int)floor(q * (n - 1) + 0.5);
  return v[i];
}

static int find_objective(const tdcr_study* s, tdcr_study_objective o) {
  for (int i = 0; i < s->n_objective; i++)
    if (s->objective[i] == o) return i;
  return -1;
}

static double measure_of(const tdcr_study* s, const tdcr_study_result* r) {
  return s->measure == TDCR_MEASURE_CMI3 ? r->cmi3 : r->cmi6;
}

/* The range of design d for target t (NaN: none). */
static double target_range(const tdcr_study* s, const tdcr_study_file* f, int d, int t) {
  long base = ((long)d * s->n_target + t) * s->n_objective;
  int ir = find_objective(s, TDCR_STUDY_RANGE), lo = find_objective(s, TDCR_STUDY_MIN_CMI),
      hi = find_objective(s, TDCR_STUDY_MAX_CMI);
  if (ir >= 0) {
    const tdcr_study_result* r = tdcr_study_file_result(f, base + ir);
    if (r && r->reached && isfinite(r->range)) return r->range;
  }
  if (lo >= 0 && hi >= 0) {
    const tdcr_study_result *a = tdcr_study_file_result(f, base + lo),
                            *b = tdcr_study_file_result(f, base + hi);
    if (a && b && a->reached && b->reached && measure_of(s, a) > 0.0)
      return measure_of(s, b) / measure_of(s, a);
  }
  return (double)NAN;
}

static void one_design(const tdcr_study* s, const tdcr_study_file* f, int d, double* ranges,
                       double* times, tdcr_study_design_summary* o) {
  int n_range = 0, n_time = 0, reached = 0;
  memset(o, 0, sizeof *o);
  o->design = d;
  for (int t = 0; t < s->n_target; t++) {
    double r = target_range(s, f, d, t);
    if (isfinite(r)) ranges[n_range++] = r;
    for (int k = 0; k < s->n_objective; k++) {
      const tdcr_study_result* res =
          tdcr_study_file_result(f, ((long)d * s->n_target + t) * s->n_objective + k);
      if (!res) continue;
      o->n_plan++;
      times[n_time++] = res->time_s;
      if (res->status != TDCR_OK) o->n_failed++;
      if (res->reached) {
        o->n_reached[k]++;
        reached++;
      }
    }
  }
  qsort(ranges, (size_t)n_range, sizeof *ranges, cmp_double);
  qsort(times, (size_t)n_time, sizeof *times, cmp_double);
  o->n_range = n_range;
  for (int q = 0; q < s->n_quantile; q++) o->range_q[q] = quantile(ranges, n_range, s->quantile[q]);
  o->range_median = quantile(ranges, n_range, 0.5);
  o->time_median = quantile(times, n_time, 0.5);
  o->reach_rate = o->n_plan ? (double)reached / o->n_plan : (double)NAN;
}

tdcr_status tdcr_study_summarize(const tdcr_study* s, const tdcr_study_file* f,
                                 tdcr_study_design_summary* out) {
  double* ranges = malloc((size_t)s->n_target * sizeof *ranges);
  double* times = malloc((size_t)s->n_target * (size_t)s->n_objective * sizeof *times);
  if (!ranges || !times) {
    free(ranges);
    free(times);
    return TDCR_ENOMEM;
  }
  for (int d = 0; d < tdcr_study_designs_run(s); d++) one_design(s, f, d, ranges, times, &out[d]);
  free(ranges);
  free(times);
  return TDCR_OK;
}
