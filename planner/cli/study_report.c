/* study_report.c: the summary and the chart of a finished study.
 *
 * Summary (YAML or JSON, one jansson tree rendered by output.c): the study,
 * its plan count and measure, the ranking of the designs by their median
 * stiffness range (cmi_high / cmi_low of the same target, both reached),
 * the rank of every marked design (summary.mark, e.g. the paper's
 * prototypes), and per design: mechanisms, plans, reached per objective,
 * reach rate, failed rows, targets with a range, the range's median and
 * quantiles and the median time per plan.
 * Chart (planner/draw/chart.c through tdcr_chart_write, PNG or SVG): log10 of
 * the median range and of the outer quantiles against the design's rank,
 * the marked designs as separate markers. Both files are written
 * atomically. A design without rows (a --limit subset) is left out.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_internal.h"
#include "study_cli.h"
#include "tdcr_draw.h"

typedef struct ranked {
  int design;
  double median;
} ranked;

static int by_median(const void* x, const void* y) {
  const ranked *a = x, *b = y;
  if (a->median != b->median) return a->median < b->median ? 1 : -1;
  return a->design - b->design;
}

static json_t* locks_json(const tdcr_study_design* d) {
  json_t* a = json_array();
  for (int i = 0; a && i < d->n_lock; i++)
    if (json_array_append_new(a, json_integer(d->lock[i]))) {
      json_decref(a);
      return NULL;
    }
  return a;
}

static json_t* design_json(const tdcr_study* s, const tdcr_study_design_summary* d, int rank) {
  json_t* o = json_object();
  json_t* reached = json_object();
  int bad = !o || !reached;
  tdcr_study_design de;
  tdcr_study_design_at(s, d->design, &de);
  bad |= cli_put(o, "design", json_integer(d->design));
  bad |= cli_put(o, "locks", locks_json(&de));
  bad |= cli_put(o, "rank", rank > 0 ? json_integer(rank) : json_null());
  bad |= cli_put(o, "plans", json_integer(d->n_plan));
  for (int k = 0; reached && k < s->n_objective; k++)
    bad |=
        cli_put(reached, tdcr_study_objective_name(s->objective[k]), json_integer(d->n_reached[k]));
  bad |= cli_put(o, "reached", reached);
  bad |= cli_put(o, "reach_rate", cli_num(d->reach_rate));
  bad |= cli_put(o, "failed", json_integer(d->n_failed));
  bad |= cli_put(o, "targets_with_range", json_integer(d->n_range));
  bad |= cli_put(o, "range_median", cli_num(d->range_median));
  bad |= cli_put(o, "range_quantiles", cli_vec(d->range_q, s->n_quantile));
  bad |= cli_put(o, "time_median_s", cli_num(d->time_median));
  return cli_done(o, bad);
}

/* rank[d]: 1-based rank by median range (0: no range) */
static int rank_designs(const tdcr_study* s, const tdcr_study_design_summary* sum, int* rank,
                        ranked* order) {
  int n = 0;
  for (int d = 0; d < tdcr_study_designs_run(s); d++) {
    rank[d] = 0;
    if (sum[d].n_plan && isfinite(sum[d].range_median))
      order[n++] = (ranked){d, sum[d].range_median};
  }
  qsort(order, (size_t)n, sizeof *order, by_median);
  for (int i = 0; i < n; i++) rank[order[i].design] = i + 1;
  return n;
}

static json_t* summary_json(const tdcr_study* s, const tdcr_study_design_summary* sum,
                            const int* rank, const ranked* order, int n_ranked,
                            const char* results) {
  json_t* o = json_object();
  json_t *top = json_array(), *marked = json_array(), *designs = json_array();
  int bad = !o || !top || !marked || !designs;
  bad |= cli_put(o, "tool", cli_str("lockplan study " LOCKPLAN_VERSION));
  bad |= cli_put(o, "study", cli_str(s->name ? s->name : s->path));
  bad |= cli_put(o, "file", cli_str(s->path));
  bad |= cli_put(o, "results", cli_str(results));
  bad |= cli_put(o, "plans", json_integer(tdcr_study_size(s)));
  bad |= cli_put(o, "designs_run", json_integer(0));
  bad |= cli_put(o, "targets", json_integer(s->n_target));
  bad |= cli_put(o, "measure", cli_str(tdcr_measure_name(s->measure)));
  bad |= cli_put(o, "range_unit",
                 cli_str(s->measure == TDCR_MEASURE_CMI3
                             ? "ratio (1) of cmi3 (m^3/N^3): most compliant / stiffest plan"
                             : "ratio (1) of cmi6 (rad^3/N^6): most compliant / stiffest plan"));
  bad |= cli_put(o, "quantiles", cli_vec(s->quantile, s->n_quantile));
  for (int i = 0; top && i < n_ranked && i < 10; i++)
    bad |= json_array_append_new(top, design_json(s, &sum[order[i].design], i + 1)) != 0;
  bad |= cli_put(o, "widest_range", top);
  for (int i = 0; marked && i < s->n_mark; i++) {
    /* a marked design beyond a --limit subset has no rows */
    tdcr_study_design_summary none = {.design = s->mark[i]};
    none.range_median = none.time_median = none.reach_rate = (double)NAN;
    for (int q = 0; q < TDCR_STUDY_MAX_QUANTILES; q++) none.range_q[q] = (double)NAN;
    int in = s->mark[i] < tdcr_study_designs_run(s);
    bad |= json_array_append_new(marked, design_json(s, in ? &sum[s->mark[i]] : &none,
                                                     in ? rank[s->mark[i]] : 0)) != 0;
  }
  bad |= cli_put(o, "marked", marked);
  int run = 0;
  for (int d = 0; designs && d < tdcr_study_designs_run(s); d++) {
    if (!sum[d].n_plan) continue;
    run++;
    bad |= json_array_append_new(designs, design_json(s, &sum[d], rank[d])) != 0;
  }
  bad |= cli_put(o, "designs_run", json_integer(run));
  bad |= cli_put(o, "designs", designs);
  return cli_done(o, bad);
}

/* ---------------------------------------------------------------- chart */

static int write_chart(const tdcr_study* s, const tdcr_study_design_summary* sum,
                       const ranked* order, int n, const int* rank, const char* path) {
  size_t len = strlen(path);
  tdcr_chart_format fmt =
      len > 4 && strcmp(path + len - 4, ".svg") == 0 ? TDCR_CHART_SVG : TDCR_CHART_PNG;
  double* buf = malloc((size_t)(5 * (n > 0 ? n : 1)) * sizeof *buf);
  if (!buf) return CLI_EXIT_IO;
  double *x = buf, *med = buf + n, *lo = buf + 2 * n, *hi = buf + 3 * n, *mk = buf + 4 * n;
  for (int i = 0; i < n; i++) {
    const tdcr_study_design_summary* d = &sum[order[i].design];
    x[i] = i + 1;
    med[i] = log10(d->range_median);
    lo[i] = log10(d->range_q[0]);
    hi[i] = log10(d->range_q[s->n_quantile - 1]);
    mk[i] = (double)NAN;
  }
  for (int m = 0; m < s->n_mark; m++)
    if (s->mark[m] < tdcr_study_designs_run(s) && rank[s->mark[m]] > 0)
      mk[rank[s->mark[m]] - 1] = med[rank[s->mark[m]] - 1];
  char lo_label[64], hi_label[64], title[160];
  snprintf(lo_label, sizeof lo_label, "quantile %.2g", s->quantile[0]);
  snprintf(hi_label, sizeof hi_label, "quantile %.2g", s->quantile[s->n_quantile - 1]);
  snprintf(title, sizeof title, "%s: stiffness range per design (%s)", s->name ? s->name : "study",
           tdcr_measure_name(s->measure));
  tdcr_chart c;
  memset(&c, 0, sizeof c);
  c.title = title;
  c.xlabel = "design, ranked by median range";
  c.ylabel = s->measure == TDCR_MEASURE_CMI3 ? "log10 (cmi3 max / cmi3 min), cmi3 in m^3/N^3"
                                             : "log10 (cmi6 max / cmi6 min), cmi6 in rad^3/N^6";
  c.n_series = 4;
  c.series[0] = (tdcr_chart_series){"median", n, x, med, 0, 0, 0, n <= 60 ? 1 : 0};
  c.series[1] = (tdcr_chart_series){lo_label, n, x, lo, 0, 1, 1, 0};
  c.series[2] = (tdcr_chart_series){hi_label, n, x, hi, 0, 2, 1, 0};
  c.series[3] = (tdcr_chart_series){"marked designs (summary.mark)", n, x, mk, 0, 3, 0, 2};
  if (s->n_mark == 0) c.n_series = 3;
  char err[512] = "";
  cli_output out;
  int rc = CLI_EXIT_OK;
  if (n == 0) {
    fprintf(stderr, "lockplan study: %s: no design has a stiffness range; no chart\n", path);
  } else if (cli_output_open(&out, path, err, sizeof err)) {
    fprintf(stderr, "lockplan study: %s\n", err);
    rc = CLI_EXIT_IO;
  } else if (tdcr_chart_write(&c, fmt, out.f) != TDCR_OK) {
    fprintf(stderr, "lockplan study: %s: chart could not be written\n", path);
    cli_output_abort(&out);
    rc = CLI_EXIT_IO;
  } else if (cli_output_commit(&out, err, sizeof err)) {
    fprintf(stderr, "lockplan study: %s\n", err);
    rc = CLI_EXIT_IO;
  }
  free(buf);
  return rc;
}

/* ---------------------------------------------------------------- report */

static void final_line(const tdcr_study* s, const tdcr_study_file* f,
                       const tdcr_study_design_summary* sum, const ranked* order, int n_ranked,
                       double elapsed, int jobs, int ranks, long resumed) {
  long n = tdcr_study_size(s), reached = 0, failed = 0, timed = 0;
  for (long i = 0; i < n; i++) {
    const tdcr_study_result* r = tdcr_study_file_result(f, i);
    reached += r && r->reached;
    failed += r && r->status != TDCR_OK;
    timed += r && r->stopped_by && strcmp(r->stopped_by, "max_solves") != 0;
  }
  /* a wall-clock stop falls where the machine's load puts it: such rows
     are not the study's, and --resume runs them again */
  char cut[160] = "";
  if (timed)
    snprintf(cut, sizeof cut,
             "; %ld plan%s cut short by the time limit (rows that depend on the machine's load: "
             "--resume runs them again)",
             timed, timed == 1 ? "" : "s");
  char best[128] = "no design has a stiffness range";
  if (n_ranked) {
    char locks[96];
    tdcr_study_design de;
    tdcr_study_design_at(s, order[0].design, &de);
    tdcr_study_design_str(&de, locks, sizeof locks);
    snprintf(best, sizeof best, "widest median range %s x%.3g", locks,
             sum[order[0].design].range_median);
  }
  fprintf(stderr,
          "lockplan study: %ld plans (%ld resumed) in %.1f s on %d rank%s x %d thread%s "
          "(%.2f plans/s): %ld reached (%.1f %%), %ld failed; %s%s\n",
          n, resumed, elapsed, ranks, ranks == 1 ? "" : "s", jobs, jobs == 1 ? "" : "s",
          elapsed > 0 ? (double)(n - resumed) / elapsed : 0.0, reached,
          n ? 100.0 * (double)reached / (double)n : 0.0, failed, best, cut);
}

int study_report(const tdcr_study* s, const tdcr_study_file* f, const char* summary_path,
                 const char* chart_path, const char* results_path, double elapsed_s, int jobs,
                 int ranks, long resumed) {
  int nd = tdcr_study_designs_run(s), rc = CLI_EXIT_OK;
  if (nd < 1) nd = 1;
  tdcr_study_design_summary* sum = calloc((size_t)nd, sizeof *sum);
  int* rank = calloc((size_t)nd, sizeof *rank);
  ranked* order = calloc((size_t)nd, sizeof *order);
  if (!sum || !rank || !order || tdcr_study_summarize(s, f, sum)) {
    fputs("lockplan study: out of memory\n", stderr);
    rc = CLI_EXIT_IO;
    goto done;
  }
  int n_ranked = rank_designs(s, sum, rank, order);
  if (summary_path) {
    size_t len = strlen(summary_path);
    cli_format fmt =
        len > 5 && strcmp(summary_path + len - 5, ".json") == 0 ? CLI_FORMAT_JSON : CLI_FORMAT_YAML;
    json_t* tree = summary_json(s, sum, rank, order, n_ranked, results_path);
    if (!tree) {
      fputs("lockplan study: out of memory\n", stderr);
      rc = CLI_EXIT_IO;
    } else {
      rc = cli_write_report("study", summary_path, tree, fmt);
      json_decref(tree);
    }
  }
  if (!rc && chart_path) rc = write_chart(s, sum, order, n_ranked, rank, chart_path);
  final_line(s, f, sum, order, n_ranked, elapsed_s, jobs, ranks, resumed);
done:
  free(sum);
  free(rank);
  free(order);
  return rc;
}
