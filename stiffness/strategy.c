/* strategy.c: the reversed-order actuation strategy of paper VI-B, and the
 * runs that evaluate a sequence against its counterpart.
 *
 * Why the counterpart reaches the same shape (no friction, no gravity): a
 * free subsegment's equilibrium depends on the current tensions and on the
 * loads distal to it, and a locked portion holds the bending angles and the
 * twist it had when it formed (model/statics.c). Forward, region
 * [a_i, a_{i+1}] is the distal free part while t_i acts and is then locked;
 * in the counterpart it is the distal end of the free part [e', a_{i+1}]
 * while t_i acts, and is locked next. Both freeze it in the shape t_i gives
 * it; the two differ only through the internal moments of the portions
 * (which redistribute the load between the rods and the free part), so the
 * shapes agree closely but not exactly, and the compliances differ because
 * different portions are locked.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stiffness_internal.h"

#define PI 3.14159265358979323846

double tdcr_tau_quarter(const tdcr_robot* r) {
  /* Euler-Bernoulli: a tendon at r_d with tension tau bends the robot by
   * tau r_d l / EI_eff; pi/2 gives the paper's formula */
  return PI / (2.0 * r->length * r->pitch_tendon) * (r->EI_c + r->n_backbone * r->EI_b);
}

/* ------------------------------------------------------------ counterpart */

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static int
none(tdcr_counterpart_info* info, const char* fmt, ...) {
  info->found = 0;
  char msg[200];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  snprintf(info->reason, sizeof info->reason, "no counterpart: %s", msg);
  return 0;
}

static tdcr_status bad(tdcr_counterpart_info* info, const char* msg, int step) {
  info->found = 0;
  snprintf(info->reason, sizeof info->reason, "steps[%d]: %s", step, msg);
  return TDCR_EINVAL;
}

static tdcr_status check_locks(const tdcr_robot* r, const tdcr_step* fwd, int n_step,
                               tdcr_counterpart_info* info) {
  for (int i = 0; i < n_step; i++) {
    const tdcr_step* s = fwd + i;
    if (s->n_lock < 1 || s->n_lock > TDCR_MAX_LOCKS)
      return bad(info, "a step engages 1 to TDCR_MAX_LOCKS locks", i);
    for (int j = 0; j < s->n_lock; j++) {
      if (s->lock[j] < 0 || s->lock[j] > r->n_disk) return bad(info, "lock disk out of range", i);
      if (j > 0 && s->lock[j] <= s->lock[j - 1])
        return bad(info, "locks must be strictly ascending", i);
    }
    if (s->n_load < 0 || s->n_load > TDCR_MAX_STEP_LOADS)
      return bad(info, "load count out of range", i);
  }
  return TDCR_OK;
}

/* The disk step b adds to step a (-1 if b is not a plus one disk). */
static int added_disk(const tdcr_step* a, const tdcr_step* b) {
  if (b->n_lock != a->n_lock + 1) return -1;
  int i = 0, added = -1;
  for (int j = 0; j < b->n_lock; j++) {
    if (i < a->n_lock && a->lock[i] == b->lock[j]) {
      i++;
    } else if (added < 0) {
      added = b->lock[j];
    } else {
      return -1;
    }
  }
  return i == a->n_lock ? added : -1;
}

static int same_gravity(const double* g, const double* h) {
  for (int c = 0; c < 3; c++)
    if (fabs(g[c] - h[c]) > 1e-12 * (1.0 + fabs(g[c]))) return 0;
  return 1;
}

/* Check the form; fill a[] with the disks in the order they are added.
 * Returns 1 if the form matches (info->reason set otherwise). */
static int match_form(const tdcr_robot* r, const tdcr_step* fwd, int k, int* a,
                      tdcr_counterpart_info* info) {
  int n = r->n_disk;
  if (fwd[0].n_lock != 1)
    return none(info, "steps[0] engages %d locks; the strategy starts with one lock at an end disk",
                fwd[0].n_lock);
  a[0] = fwd[0].lock[0];
  if (a[0] != 0 && a[0] != n)
    return none(info, "steps[0] locks disk %d, not an end disk (0 or %d)", a[0], n);
  int end = n - a[0], dir = a[0] == 0 ? 1 : -1;
  info->start_disk = a[0];
  if (!tdcr_robot_has_lock(r, end))
    return none(info, "the robot has no mechanism at the opposite end disk %d", end);
  for (int i = 1; i < k; i++) {
    a[i] = added_disk(fwd + i - 1, fwd + i);
    if (a[i] < 0)
      return none(info, "steps[%d] does not add exactly one lock to steps[%d]'s", i, i - 1);
    if (dir * (a[i] - a[i - 1]) <= 0)
      return none(info, "steps[%d] adds disk %d, not further inward than disk %d", i, a[i],
                  a[i - 1]);
    if (a[i] == end)
      return none(info, "steps[%d] locks the opposite end disk %d, where the counterpart starts", i,
                  end);
  }
  for (int i = 1; i < k; i++)
    if (!same_gravity(fwd[0].gravity, fwd[i].gravity))
      return none(info, "steps[%d] has another gravity than steps[0]", i);
  for (int i = 0; i + 1 < k; i++)
    if (fwd[i].n_load > 0) return none(info, "steps[%d] carries loads; only the last step may", i);
  return 1;
}

static int cmp_int(const void* x, const void* y) {
  int a = *(const int*)x, b = *(const int*)y;
  return (a > b) - (a < b);
}

tdcr_status tdcr_counterpart(const tdcr_robot* r, const tdcr_step* fwd, int n_step, tdcr_step* out,
                             tdcr_counterpart_info* info) {
  memset(info, 0, sizeof *info);
  if (n_step < 1 || n_step > TDCR_MAX_LOCKS) {
    snprintf(info->reason, sizeof info->reason, "counterpart: %d steps (1..%d)", n_step,
             TDCR_MAX_LOCKS);
    return TDCR_EINVAL;
  }
  tdcr_status st = check_locks(r, fwd, n_step, info);
  if (st) return st;
  /* the strategy moves each step's tensions to another step; a
     displacement-driven step has none of its own (docs/displacement.md) */
  for (int j = 0; j < n_step; j++)
    if (fwd[j].input == TDCR_INPUT_DISPLACEMENT) {
      none(info, "steps[%d] is driven by displacements; the counterpart carries tensions", j);
      return TDCR_OK;
    }
  int k = n_step, a[TDCR_MAX_LOCKS];
  if (!match_form(r, fwd, k, a, info)) return TDCR_OK;
  int end = r->n_disk - a[0];
  for (int j = 0; j < k; j++) {
    const tdcr_step* src = fwd + (k - 1 - j); /* the tension this step carries */
    tdcr_step* s = out + j;
    memset(s, 0, sizeof *s);
    s->n_lock = 0;
    for (int i = k - j; i < k; i++) s->lock[s->n_lock++] = a[i];
    s->lock[s->n_lock++] = end;
    qsort(s->lock, (size_t)s->n_lock, sizeof(int), cmp_int);
    memcpy(s->tension, src->tension, sizeof s->tension);
    memcpy(s->gravity, fwd[k - 1].gravity, sizeof s->gravity);
    s->line = src->line;
  }
  /* loads of the final scene stay on the final step */
  out[k - 1].n_load = fwd[k - 1].n_load;
  memcpy(out[k - 1].load, fwd[k - 1].load, (size_t)fwd[k - 1].n_load * sizeof(tdcr_load));
  info->found = 1;
  return TDCR_OK;
}

/* ------------------------------------------------------------ runs */

static void run_invalid(tdcr_run_result* res) {
  double nan = (double)NAN;
  for (int i = 0; i < 36; i++) res->C[i] = nan;
  res->cmi.cmi6_si = res->cmi.cmi6_mm = res->cmi.cmi3_si = res->cmi.cmi3_mm = nan;
  res->cmi.log10_cmi6_si = res->cmi.log10_cmi6_mm = nan;
  res->cmi.log10_cmi3_si = res->cmi.log10_cmi3_mm = nan;
  for (int c = 0; c < 3; c++) res->tip[c] = nan;
}

tdcr_status tdcr_run_sequence(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                              const tdcr_step* steps, int n_step, tdcr_run_result* res) {
  memset(res, 0, sizeof *res);
  res->failed_step = -1;
  run_invalid(res);
  tdcr_data_reset(r, d);
  double t0 = tdcr_clock_s();
  for (int i = 0; i < n_step; i++) {
    tdcr_status st = tdcr_solve_step(r, d, steps + i);
    res->residual = d->residual;
    if (st) {
      res->status = st;
      res->failed_step = i;
      res->time_solve_s = tdcr_clock_s() - t0;
      return st;
    }
  }
  double t1 = tdcr_clock_s();
  res->time_solve_s = t1 - t0;
  res->converged = 1;
  memcpy(res->tip, d->pos + 3 * r->n_disk, sizeof res->tip);
  tdcr_status st = tdcr_compliance_cmi(r, d, w, res->C, &res->cmi);
  if (st) {
    run_invalid(res);
    memcpy(res->tip, d->pos + 3 * r->n_disk, sizeof res->tip);
  }
  res->time_compliance_s = tdcr_clock_s() - t1;
  res->status = st;
  return st;
}

tdcr_status tdcr_evaluate_pair(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                               const tdcr_step* fwd, int n_step, tdcr_pair_result* res) {
  memset(res, 0, sizeof *res);
  res->max_disk_diff = res->max_disk_diff_pct = (double)NAN;
  res->max_disk = -1;
  run_invalid(&res->rev);
  res->rev.failed_step = -1;
  tdcr_step* rev = calloc(n_step > 0 ? (size_t)n_step : 1, sizeof *rev);
  if (!rev) return TDCR_ENOMEM;
  tdcr_status st = tdcr_counterpart(r, fwd, n_step, rev, &res->info);
  if (st) goto done;
  st = tdcr_run_sequence(r, d, w, fwd, n_step, &res->fwd);
  if (st) goto done;
  if (!res->info.found) {
    st = TDCR_EINVAL;
    goto done;
  }
  memcpy(w->pos, d->pos, 3 * (size_t)(r->n_disk + 1) * sizeof(double));
  st = tdcr_run_sequence(r, d, w, rev, n_step, &res->rev);
  if (st) goto done;
  res->max_disk_diff = 0.0;
  for (int i = 0; i <= r->n_disk; i++) {
    double e = 0.0;
    for (int c = 0; c < 3; c++) e += pow(d->pos[3 * i + c] - w->pos[3 * i + c], 2);
    e = sqrt(e);
    if (e >= res->max_disk_diff) {
      res->max_disk_diff = e;
      res->max_disk = i;
    }
  }
  res->max_disk_diff_pct = 100.0 * res->max_disk_diff / r->length;
done:
  free(rev);
  return st;
}
