/* calib_report.c: the report of `lockplan calibrate` as one jansson tree.
 *
 * Key names are a contract (configs/measurements/README.md): parameters,
 * train, test, statistics, readings, evaluations, solves, nlopt_result,
 * time_s. Errors are in m and in % of the reading's robot length; a
 * reading that did not converge has no errors (null) and counts in the
 * statistics only as `unconverged`. The statistics are per label (in order
 * of first appearance) and per measured disk, as the columns and rows of
 * the paper's Tables I and II.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "calib_cli.h"

#define PI 3.14159265358979323846

/* disk >= 0: a per-disk row of Table I (key disk first, % only) */
static json_t* stats_obj(const double* x, int n, double* scratch, double length, int disk) {
  tdcr_err_stats s;
  int pct_only = disk >= 0;
  tdcr_err_stats_compute(x, n, scratch, &s);
  json_t* o = json_object();
  int bad = !o;
  if (pct_only) bad |= cli_put(o, "disk", json_integer(disk));
  bad |= cli_put(o, "count", json_integer(s.count));
  if (!pct_only) {
    bad |= cli_put(o, "mean_m", cli_num(s.mean));
    bad |= cli_put(o, "median_m", cli_num(s.median));
    bad |= cli_put(o, "min_m", cli_num(s.min));
    bad |= cli_put(o, "max_m", cli_num(s.max));
  }
  bad |= cli_put(o, pct_only ? "average_pct" : "mean_pct", cli_num(100.0 * s.mean / length));
  bad |= cli_put(o, "median_pct", cli_num(100.0 * s.median / length));
  bad |= cli_put(o, pct_only ? "minimum_pct" : "min_pct", cli_num(100.0 * s.min / length));
  bad |= cli_put(o, pct_only ? "maximum_pct" : "max_pct", cli_num(100.0 * s.max / length));
  return cli_done(o, bad);
}

static json_t* params_part(const tdcr_calib_result* res) {
  json_t* a = json_array();
  for (int j = 0; a && j < res->n_param; j++) {
    const tdcr_calib_param* p = &res->param[j];
    json_t* o = json_object();
    int bad = !o;
    bad |= cli_put(o, "name", cli_str(p->name));
    bad |= cli_put(o, "unit", cli_str(p->unit));
    bad |= cli_put(o, "start", cli_num(p->start));
    bad |= cli_put(o, "value", cli_num(p->value));
    bad |= cli_put(o, "std_error", cli_num(p->std_error));
    bad |= cli_put(o, "bounds", cli_vec((double[2]){p->lo, p->hi}, 2));
    if (!(o = cli_done(o, bad)) || json_array_append_new(a, o) != 0) {
      json_decref(a);
      return NULL;
    }
  }
  return a;
}

/* train (set 1) or test (set 0): the readings' objective terms */
static json_t* set_part(const tdcr_measurements* m, const tdcr_calib_result* res, int set,
                        double* x, double* scratch) {
  int n = 0, unconverged = 0;
  for (int i = 0; i < res->n_reading; i++)
    if (res->reading[i].train == set) {
      x[n++] = res->reading[i].objective;
      unconverged += !res->reading[i].converged;
    }
  json_t* o = stats_obj(x, n, scratch, m->robot[0]->length, -1);
  if (o && cli_put(o, "unconverged", json_integer(unconverged))) {
    json_decref(o);
    return NULL;
  }
  return o;
}

/* statistics of one label: per disk measured in any of its readings */
static json_t* label_part(const tdcr_measurements* m, const tdcr_calib_result* res,
                          const char* label, double* x, double* scratch) {
  json_t* disks = json_array();
  int bad = !disks, count = 0, unconverged = 0;
  double length = 0.0;
  for (int i = 0; i < m->n_reading; i++)
    if (!strcmp(m->reading[i].label, label)) {
      count++;
      unconverged += !res->reading[i].converged;
      length = m->robot[m->reading[i].robot]->length;
    }
  for (int disk = 0; !bad && disk <= TDCR_MAX_DISKS; disk++) {
    int n = 0, seen = 0;
    for (int i = 0; i < m->n_reading; i++) {
      if (strcmp(m->reading[i].label, label)) continue;
      for (int k = 0; k < m->reading[i].n_point; k++)
        if (m->reading[i].point[k].disk == disk) {
          x[n++] = res->reading[i].error[k];
          seen = 1;
        }
    }
    if (!seen) continue;
    json_t* d = stats_obj(x, n, scratch, length, disk);
    bad |= !d || json_array_append_new(disks, d) != 0;
  }
  json_t* o = json_object();
  bad |= !o;
  bad |= cli_put(o, "label", cli_str(label));
  bad |= cli_put(o, "readings", json_integer(count));
  bad |= cli_put(o, "unconverged", json_integer(unconverged));
  bad |= cli_put(o, "disks", disks);
  return cli_done(o, bad);
}

static json_t* statistics_part(const tdcr_measurements* m, const tdcr_calib_result* res, double* x,
                               double* scratch) {
  json_t* a = json_array();
  for (int i = 0; a && i < m->n_reading; i++) {
    int first = 1;
    for (int j = 0; j < i; j++) first &= strcmp(m->reading[j].label, m->reading[i].label) != 0;
    if (!first) continue;
    json_t* l = label_part(m, res, m->reading[i].label, x, scratch);
    if (!l || json_array_append_new(a, l) != 0) {
      json_decref(a);
      return NULL;
    }
  }
  return a;
}

static json_t* reading_obj(const tdcr_measurements* m, const tdcr_calib_result* res, int i) {
  const tdcr_reading* rd = &m->reading[i];
  const tdcr_reading_result* rr = &res->reading[i];
  double length = m->robot[rd->robot]->length;
  json_t *o = json_object(), *errs = json_array();
  int bad = !o || !errs;
  bad |= cli_put(o, "label", cli_str(rd->label));
  bad |= cli_put(o, "line", json_integer(rd->line));
  bad |= cli_put(o, "set", cli_str(rr->train ? "train" : "test"));
  bad |= cli_put(o, "converged", json_boolean(rr->converged));
  if (!rr->converged) {
    char msg[160];
    snprintf(msg, sizeof msg, "step %d did not converge: %s (best residual %.3e N*m)",
             rr->failed_step + 1, tdcr_status_str(rr->status), rr->residual);
    bad |= cli_put(o, "message", cli_str(msg));
  }
  bad |= cli_put(o, "objective_m", cli_num(rr->objective));
  for (int k = 0; !bad && k < rd->n_point; k++) {
    json_t* e = json_object();
    bad |= !e;
    bad |= cli_put(e, "disk", json_integer(rd->point[k].disk));
    bad |= cli_put(e, "error_m", cli_num(rr->error[k]));
    bad |= cli_put(e, "error_pct", cli_num(100.0 * rr->error[k] / length));
    bad |= cli_put(e, "measured", cli_vec(rr->measured[k], 3));
    bad |= cli_put(e, "predicted", cli_vec(rr->predicted[k], 3));
    bad |= json_array_append_new(errs, e) != 0;
  }
  bad |= cli_put(o, "disks", errs);
  return cli_done(o, bad);
}

static json_t* readings_part(const tdcr_measurements* m, const tdcr_calib_result* res) {
  json_t* a = json_array();
  for (int i = 0; a && i < m->n_reading; i++) {
    json_t* r = reading_obj(m, res, i);
    if (!r || json_array_append_new(a, r) != 0) {
      json_decref(a);
      return NULL;
    }
  }
  return a;
}

static int head_part(json_t* o, const char* input, const tdcr_measurements* m,
                     const tdcr_calib_opts* opt, const tdcr_calib_result* res) {
  double deg[3];
  for (int k = 0; k < 3; k++) deg[k] = res->rotation[k] * 180.0 / PI;
  int bad = 0;
  bad |= cli_put(o, "tool", cli_str("lockplan calibrate"));
  bad |= cli_put(o, "measurements", cli_str(input));
  bad |= cli_put(o, "robot", cli_str(m->robot_path));
  bad |= cli_put(o, "units", cli_str("SI: m, Pa, N, rad; *_pct: % of the robot's length"));
  bad |= cli_put(o, "algorithm", cli_str(opt->algorithm == TDCR_CAL_LM ? "lm" : "neldermead"));
  bad |= cli_put(o, "objective", cli_str(opt->objective == TDCR_CAL_TIP ? "tip" : "disks"));
  bad |= cli_put(o, "parameters", params_part(res));
  bad |= cli_put(o, "youngs_modulus", cli_num(res->youngs));
  bad |= cli_put(o, "friction", cli_num(res->friction));
  bad |= cli_put(o, "pretension", cli_num(res->pretension));
  bad |= cli_put(o, "base_rotation_deg", cli_vec(deg, 3));
  bad |= cli_put(o, "evaluations", json_integer(res->n_eval));
  bad |= cli_put(o, "solves", json_integer(res->n_solve));
  bad |= cli_put(o, "warm_solves", json_integer(res->n_warm));
  bad |= cli_put(o, "nlopt_result", json_integer(res->nlopt_result));
  bad |= cli_put(o, "gsl_status", json_integer(res->gsl_status));
  bad |= cli_put(o, "stopped", cli_str(res->stopped));
  bad |= cli_put(o, "objective_m", cli_num(res->objective));
  bad |= cli_put(o, "unconverged", json_integer(res->n_unconverged));
  bad |= cli_put(o, "time_s", cli_num(res->time_s));
  return bad;
}

json_t* cli_calib_report(const char* input, const tdcr_measurements* m, const tdcr_calib_opts* opt,
                         const tdcr_calib_result* res) {
  size_t cap = (size_t)m->n_reading * TDCR_MEAS_MAX_POINTS + 1;
  double* x = malloc(cap * sizeof *x);
  double* scratch = malloc(cap * sizeof *scratch);
  json_t* o = x && scratch ? json_object() : NULL;
  int bad = !o;
  if (!bad) {
    bad |= head_part(o, input, m, opt, res);
    bad |= cli_put(o, "train", set_part(m, res, 1, x, scratch));
    bad |= cli_put(o, "test", set_part(m, res, 0, x, scratch));
    bad |= cli_put(o, "statistics", statistics_part(m, res, x, scratch));
    bad |= cli_put(o, "readings", readings_part(m, res));
  }
  free(x);
  free(scratch);
  return cli_done(o, bad);
}
