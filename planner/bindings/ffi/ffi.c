/* ffi.c: the flat API of tdcr_ffi.h. Each function reads or writes plain
 * arrays and forwards to the public API; it keeps no state. Bounds of the
 * fixed-size arrays of tdcr_step are checked here, because a foreign
 * caller cannot see them; what a step means (locks on mechanisms, one lock
 * at least) is checked by tdcr_solve_step as for any caller.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tdcr_ffi.h"
#include "tdcr_math.h"

/* ------------------------------------------------------------ robots */

void tdcr_ffi_robot_sizes(const tdcr_robot* r, int sizes[4]) {
  sizes[0] = r->n_disk;
  sizes[1] = r->n_tendon;
  sizes[2] = r->n_backbone;
  sizes[3] = r->n_lock;
}

double tdcr_ffi_robot_length(const tdcr_robot* r) {
  return r->length;
}

void tdcr_ffi_robot_locks(const tdcr_robot* r, int* out) {
  memcpy(out, r->lock_disk, (size_t)r->n_lock * sizeof(int));
}

const char* tdcr_ffi_robot_path(const tdcr_robot* r) {
  return r->path;
}

/* ------------------------------------------------------------ steps */

tdcr_step* tdcr_ffi_steps_create(int n) {
  return n < 1 ? NULL : calloc((size_t)n, sizeof(tdcr_step));
}

void tdcr_ffi_steps_destroy(tdcr_step* s) {
  free(s);
}

tdcr_step* tdcr_ffi_step_at(tdcr_step* steps, int i) {
  return steps + i;
}

tdcr_status tdcr_ffi_step_set(const tdcr_robot* r, tdcr_step* s, int n_lock, const int* lock,
                              int n_tension, const double* tension, const double gravity[3],
                              char* err, size_t err_sz) {
  if (n_lock < 1 || n_lock > TDCR_MAX_LOCKS)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "a step engages 1..%d locks, got %d", TDCR_MAX_LOCKS,
                     n_lock);
  if (n_tension != r->n_tendon)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "the robot has %d tendons, got %d tensions",
                     r->n_tendon, n_tension);
  memset(s, 0, sizeof *s);
  s->n_lock = n_lock;
  memcpy(s->lock, lock, (size_t)n_lock * sizeof(int));
  memcpy(s->tension, tension, (size_t)n_tension * sizeof(double));
  memcpy(s->gravity, gravity, 3 * sizeof(double));
  return TDCR_OK;
}

tdcr_status tdcr_ffi_step_set_displacement(const tdcr_robot* r, tdcr_step* s, int n,
                                           const double* disp, const int* fric, char* err,
                                           size_t err_sz) {
  if (n != r->n_tendon)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "the robot has %d tendons, got %d displacements",
                     r->n_tendon, n);
  for (int k = 0; k < n; k++) {
    if (!isfinite(disp[k]) || fabs(disp[k]) > r->length)
      return tdcr_errf(TDCR_EINVAL, err, err_sz,
                       "displacement of tendon %d must be finite and within the robot's length "
                       "%g m (got %g)",
                       k + 1, r->length, disp[k]);
    if (fric && (fric[k] < -1 || fric[k] > 1))
      return tdcr_errf(TDCR_EINVAL, err, err_sz,
                       "friction direction of tendon %d must be -1, 0 or 1 (got %d)", k + 1,
                       fric[k]);
  }
  s->input = TDCR_INPUT_DISPLACEMENT;
  memset(s->tension, 0, sizeof s->tension);
  memcpy(s->displacement, disp, (size_t)n * sizeof(double));
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) s->friction_dir[k] = fric && k < n ? fric[k] : 0;
  return TDCR_OK;
}

int tdcr_ffi_step_displacement(const tdcr_step* s, double* disp, int* fric) {
  if (s->input != TDCR_INPUT_DISPLACEMENT) return 0;
  if (disp) memcpy(disp, s->displacement, sizeof s->displacement);
  if (fric) memcpy(fric, s->friction_dir, sizeof s->friction_dir);
  return 1;
}

tdcr_status tdcr_ffi_step_add_load(const tdcr_robot* r, tdcr_step* s, int disk,
                                   const double force[3], const double moment[3], char* err,
                                   size_t err_sz) {
  if (disk < 1 || disk > r->n_disk)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "load disk %d is not in 1..%d", disk, r->n_disk);
  if (s->n_load == TDCR_MAX_STEP_LOADS)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "at most %d loads per step", TDCR_MAX_STEP_LOADS);
  tdcr_load* l = s->load + s->n_load++;
  l->disk = disk;
  memcpy(l->force, force, 3 * sizeof(double));
  memcpy(l->moment, moment, 3 * sizeof(double));
  return TDCR_OK;
}

void tdcr_ffi_step_get(const tdcr_step* s, int* n_lock, int* lock, double* tension, double* gravity,
                       int* n_load, int* line) {
  if (n_lock) *n_lock = s->n_lock;
  if (lock) memcpy(lock, s->lock, sizeof s->lock);
  if (tension) memcpy(tension, s->tension, sizeof s->tension);
  if (gravity) memcpy(gravity, s->gravity, sizeof s->gravity);
  if (n_load) *n_load = s->n_load;
  if (line) *line = s->line;
}

tdcr_status tdcr_ffi_step_load(const tdcr_step* s, int i, int* disk, double* force,
                               double* moment) {
  if (i < 0 || i >= s->n_load) return TDCR_EINVAL;
  *disk = s->load[i].disk;
  memcpy(force, s->load[i].force, 3 * sizeof(double));
  memcpy(moment, s->load[i].moment, 3 * sizeof(double));
  return TDCR_OK;
}

/* ------------------------------------------------------------ sequences */

int tdcr_ffi_sequence_n_step(const tdcr_sequence* q) {
  return q->n_step;
}

tdcr_step* tdcr_ffi_sequence_steps(const tdcr_sequence* q) {
  return q->step;
}

const char* tdcr_ffi_sequence_robot_path(const tdcr_sequence* q) {
  return q->robot_path;
}

/* ------------------------------------------------------------ solves */

void tdcr_ffi_data_tendons(const tdcr_robot* r, const tdcr_data* d, double* tension,
                           double* displacement, int* fric_dir, int* n_active) {
  size_t n = (size_t)r->n_tendon;
  if (tension) memcpy(tension, d->tension, n * sizeof(double));
  if (displacement) memcpy(displacement, d->displacement, n * sizeof(double));
  if (fric_dir) memcpy(fric_dir, d->fric_dir, n * sizeof(int));
  if (n_active) *n_active = d->n_active;
}

const char* tdcr_ffi_data_errmsg(const tdcr_data* d) {
  return d->errmsg;
}

static void fill_nan(double* v, size_t n) {
  for (size_t i = 0; v && i < n; i++) v[i] = (double)NAN;
}

tdcr_status tdcr_ffi_solve_step(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s, double* pos,
                                double* rot, int* info, double* residual) {
  if (d->robot != r) {
    snprintf(d->errmsg, sizeof d->errmsg, "data made from another robot");
    return TDCR_EINVAL;
  }
  tdcr_status st = tdcr_solve_step(r, d, s);
  size_t nd = (size_t)r->n_disk + 1;
  int ok = st == TDCR_OK && d->converged;
  if (ok) {
    if (pos) memcpy(pos, d->pos, 3 * nd * sizeof(double));
    if (rot) memcpy(rot, d->rot, 9 * nd * sizeof(double));
  } else {
    fill_nan(pos, 3 * nd);
    fill_nan(rot, 9 * nd);
  }
  if (info) {
    info[0] = ok;
    info[1] = d->iterations;
    info[2] = d->n_portion;
    info[3] = (int)d->model_used;
  }
  if (residual) *residual = d->residual;
  return st;
}

tdcr_status tdcr_ffi_solve_sequence(const tdcr_robot* r, tdcr_data* d, const tdcr_step* steps,
                                    int n_step, double* pos, double* rot, int* converged,
                                    double* residual, int* iterations, int* failed) {
  if (failed) *failed = -1;
  if (d->robot != r) {
    snprintf(d->errmsg, sizeof d->errmsg, "data made from another robot");
    return TDCR_EINVAL;
  }
  tdcr_data_reset(r, d);
  size_t nd = (size_t)r->n_disk + 1;
  tdcr_status first = TDCR_OK;
  for (int k = 0; k < n_step; k++) {
    double* pk = pos ? pos + 3 * nd * (size_t)k : NULL;
    double* rk = rot ? rot + 9 * nd * (size_t)k : NULL;
    int info[4] = {0, 0, 0, 0};
    double res = (double)NAN;
    if (first == TDCR_OK) {
      first = tdcr_ffi_solve_step(r, d, steps + k, pk, rk, info, &res);
      if (first != TDCR_OK && failed) *failed = k;
    } else {
      fill_nan(pk, 3 * nd);
      fill_nan(rk, 9 * nd);
    }
    if (converged) converged[k] = info[0];
    if (residual) residual[k] = res;
    if (iterations) iterations[k] = info[1];
  }
  return first;
}

/* ------------------------------------------------------------ stiffness */

tdcr_status tdcr_ffi_cmi(const double C[36], double vals[8], double* sv6, double* sv3) {
  tdcr_cmi c;
  tdcr_status st = tdcr_cmi_compute(C, &c);
  if (st != TDCR_OK) return st;
  double v[8] = {c.cmi6_si,       c.cmi6_mm,       c.cmi3_si,       c.cmi3_mm,
                 c.log10_cmi6_si, c.log10_cmi6_mm, c.log10_cmi3_si, c.log10_cmi3_mm};
  memcpy(vals, v, sizeof v);
  if (sv6) memcpy(sv6, c.sv6, sizeof c.sv6);
  if (sv3) memcpy(sv3, c.sv3, sizeof c.sv3);
  return TDCR_OK;
}

tdcr_status tdcr_ffi_counterpart(const tdcr_robot* r, const tdcr_step* fwd, int n_step,
                                 tdcr_step* out, int* found, char* reason, size_t reason_sz) {
  tdcr_counterpart_info info;
  memset(&info, 0, sizeof info);
  tdcr_status st = tdcr_counterpart(r, fwd, n_step, out, &info);
  *found = st == TDCR_OK && info.found;
  if (reason && reason_sz) snprintf(reason, reason_sz, "%s", info.reason);
  return st;
}

/* ------------------------------------------------------------ plans */

const char* tdcr_ffi_goal_robot_path(const tdcr_goal* g) {
  return g->robot_path;
}

tdcr_status tdcr_ffi_goal_set_search(tdcr_goal* g, int set_seed, unsigned long seed,
                                     double time_limit_s, char* err, size_t err_sz) {
  if (set_seed && seed > TDCR_FFI_SEED_MAX)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "seed %lu is outside 0..%lu", seed,
                     (unsigned long)TDCR_FFI_SEED_MAX);
  if (!(isfinite(time_limit_s) && time_limit_s >= 0.0))
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "time limit %g s is not a finite number > 0",
                     time_limit_s);
  if (set_seed) g->seed = seed;
  if (time_limit_s > 0.0) g->time_limit_s = time_limit_s;
  return TDCR_OK;
}

void tdcr_ffi_plan_summary(const tdcr_plan* p, int ival[5], double dval[2]) {
  ival[0] = p->reached;
  ival[1] = p->n_alt;
  ival[2] = p->n_structure;
  ival[3] = p->n_refined;
  ival[4] = p->stopped;
  dval[0] = (double)p->n_solve;
  dval[1] = p->time_s;
}

const tdcr_step* tdcr_ffi_plan_alt(const tdcr_plan* p, int i, int ival[8], double dval[7]) {
  if (i < 0 || i >= p->n_alt) return NULL;
  const tdcr_plan_alt* a = p->alt + i;
  if (ival) {
    int v[8] = {a->n_step,  a->converged,   a->shape_ok, a->cmi_ok,
                a->reached, (int)a->origin, a->pair,     (int)a->status};
    memcpy(ival, v, sizeof v);
  }
  if (dval) {
    double v[7] = {a->worst,  a->disk_error, a->measure, a->free_len,
                   a->tip[0], a->tip[1],     a->tip[2]};
    memcpy(dval, v, sizeof v);
  }
  return a->step;
}

void tdcr_ffi_plan_alt_structure(const tdcr_plan* p, int i, char* buf, size_t sz) {
  if (i < 0 || i >= p->n_alt) {
    if (sz) buf[0] = '\0';
    return;
  }
  tdcr_plan_structure_str(p->alt + i, buf, sz);
}

/* ------------------------------------------------------------ calibration */

struct tdcr_ffi_calib {
  tdcr_measurements* m;
  tdcr_calib_result res;
};

tdcr_ffi_calib* tdcr_ffi_calibrate(const char* path, int algorithm, char* err, size_t err_sz) {
  tdcr_ffi_calib* c = calloc(1, sizeof *c);
  if (!c) {
    tdcr_errf(TDCR_ENOMEM, err, err_sz, "calibrate: out of memory");
    return NULL;
  }
  if (!(c->m = tdcr_measurements_load(path, err, err_sz))) {
    free(c);
    return NULL;
  }
  tdcr_calib_opts o = c->m->calib;
  if (algorithm >= 0) o.algorithm = (tdcr_cal_algorithm)algorithm;
  o.progress = NULL;
  if (tdcr_calibrate(c->m, &o, &c->res, err, err_sz) != TDCR_OK) {
    tdcr_ffi_calib_destroy(c);
    return NULL;
  }
  return c;
}

void tdcr_ffi_calib_destroy(tdcr_ffi_calib* c) {
  if (!c) return;
  tdcr_calib_result_release(&c->res);
  tdcr_measurements_destroy(c->m);
  free(c);
}

void tdcr_ffi_calib_summary(const tdcr_ffi_calib* c, int ival[5], double dval[9]) {
  const tdcr_calib_result* r = &c->res;
  int iv[5] = {r->n_param, r->n_reading, r->n_eval, r->n_solve, r->n_unconverged};
  double dv[9] = {r->youngs,      r->friction,    r->pretension,
                  r->rotation[0], r->rotation[1], r->rotation[2],
                  r->objective,   r->time_s,      c->m->robot[0]->length};
  memcpy(ival, iv, sizeof iv);
  memcpy(dval, dv, sizeof dv);
}

const char* tdcr_ffi_calib_param(const tdcr_ffi_calib* c, int i, double dval[5]) {
  if (i < 0 || i >= c->res.n_param) return NULL;
  const tdcr_calib_param* p = &c->res.param[i];
  double dv[5] = {p->start, p->value, p->std_error, p->lo, p->hi};
  memcpy(dval, dv, sizeof dv);
  return p->name;
}

const char* tdcr_ffi_calib_reading(const tdcr_ffi_calib* c, int i, int ival[3], int* disks,
                                   double* error) {
  if (i < 0 || i >= c->res.n_reading) return NULL;
  const tdcr_reading* rd = &c->m->reading[i];
  const tdcr_reading_result* rr = &c->res.reading[i];
  ival[0] = rr->train;
  ival[1] = rr->converged;
  ival[2] = rd->n_point;
  for (int k = 0; k < rd->n_point; k++) {
    disks[k] = rd->point[k].disk;
    error[k] = rr->error[k];
  }
  return rd->label;
}
