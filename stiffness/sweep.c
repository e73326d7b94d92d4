/* sweep.c: running a sweep (stiffness/sweep_file.c reads it) and writing
 * its rows as CSV.
 *
 * Order of the runs: for each grid point of the variables other than d
 * (first variable slowest), for each case in file order, for each d (once
 * for a case that does not use d). Each run builds its own robot from the
 * base robot: grid values applied, and mechanisms placed exactly on the
 * disks the case's steps engage (so that lock masses follow d); then it
 * solves the case from the straight start and computes the compliance and
 * CMI of the final equilibrium. A run that does not converge is a row with
 * converged = 0 and no shape or CMI, never an error of the sweep.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stiffness_internal.h"

#define MAX_D (SWEEP_MAX_VALUES + TDCR_MAX_DISKS)

static int point_disks(const tdcr_sweep* s, const tdcr_robot* base, const double* val) {
  int n = base->n_disk;
  for (int i = 0; i < s->n_var; i++)
    if (s->var[i].kind == SWEEP_DISKS) n = (int)val[i];
  return n;
}

static int case_runs(const tdcr_sweep* s, const sweep_case* c, int n) {
  if (!c->uses_d) return 1;
  int dv[MAX_D];
  int nd = sweep_d_values(s, n, dv, MAX_D);
  return nd < 0 ? 0 : nd;
}

/* Where the grid variable of kind sits (kind < 0 or absent: the grid: key). */
static sweep_pos grid_at(const tdcr_sweep* s, int kind) {
  for (int i = 0; kind >= 0 && i < s->n_var; i++)
    if ((int)s->var[i].kind == kind) return s->var[i].at;
  sweep_pos p = {s->grid_line ? s->grid_line : 1, s->grid_col ? s->grid_col : 1};
  return p;
}

/* Measured (release build, /usr/bin/time -v, one run of a non-planar
 * two-step case on robots of 128 to 512 disks): the model and compliance
 * work of an n-disk run take 640 n^2 bytes beside the program's 13 MB, and a
 * step about 1.5e-6 n^2 s. */
#define BYTES_BASE 13e6
#define BYTES_PER_DISK2 640.0
#define SECONDS_PER_WORK 1.5e-6

tdcr_status tdcr_sweep_estimate(const tdcr_sweep* s, const tdcr_robot* robot, tdcr_sweep_size* z) {
  memset(z, 0, sizeof *z);
  sweep_pos at = grid_at(s, -1);
  z->line = at.line;
  z->col = at.col;
  const tdcr_robot* base = robot ? robot : s->robot;
  if (!base) return TDCR_EINVAL;
  /* the points of the variables other than disks each repeat every value of disks */
  double others = 1.0;
  const sweep_var* disks = NULL;
  for (int i = 0; i < s->n_var; i++) {
    if (s->var[i].kind == SWEEP_DISKS) {
      disks = &s->var[i];
    } else {
      others *= s->var[i].n;
    }
  }
  for (int k = 0; k < (disks ? disks->n : 1); k++) {
    int n = disks ? (int)disks->val[k] : base->n_disk;
    for (int c = 0; c < s->n_case; c++) {
      double runs = others * case_runs(s, s->cases + c, n);
      z->runs += runs;
      z->work += runs * s->cases[c].n_step * (double)n * n;
      if (runs > 0 && n > z->max_disks) z->max_disks = n;
    }
  }
  z->seconds = SECONDS_PER_WORK * z->work;
  z->bytes = BYTES_BASE + z->runs * (double)sizeof(tdcr_sweep_row) +
             BYTES_PER_DISK2 * (double)z->max_disks * z->max_disks;
  return TDCR_OK;
}

int tdcr_sweep_n_run(const tdcr_sweep* s, const tdcr_robot* robot) {
  tdcr_sweep_size z;
  if (tdcr_sweep_estimate(s, robot, &z) != TDCR_OK || z.runs > SWEEP_MAX_RUNS) return -1;
  return (int)z.runs;
}

/* ------------------------------------------------------------ one run */

typedef struct run_ctx {
  const tdcr_sweep* s;
  const sweep_case* c;
  int d, n;
  char* err;
  size_t err_sz;
} run_ctx;

#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
static tdcr_status
run_err(const run_ctx* x, sweep_pos at, tdcr_status st, const char* fmt, ...) {
  char msg[300];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  char where[64] = "";
  if (x->c->uses_d) snprintf(where, sizeof where, " at d = %d", x->d);
  return tdcr_errf(st, x->err, x->err_sz, "%s:%d:%d: case '%s'%s: %s", x->s->path, at.line, at.col,
                   x->c->name, where, msg);
}

static int cmp_int(const void* a, const void* b) {
  int x = *(const int*)a, y = *(const int*)b;
  return (x > y) - (x < y);
}

/* The evaluated, sorted locks of one step; error on a disk out of range or
 * a repeated one. */
static tdcr_status step_locks(const run_ctx* x, const sweep_step* sp, int* lock) {
  for (int i = 0; i < sp->n_lock; i++) {
    lock[i] = sweep_eval(sp->lock[i], x->d, x->n);
    if (lock[i] < 0 || lock[i] > x->n)
      return run_err(x, sp->lock_at[i], TDCR_EINVAL, "lock disk %d is not in 0..%d", lock[i], x->n);
  }
  qsort(lock, (size_t)sp->n_lock, sizeof(int), cmp_int);
  for (int i = 1; i < sp->n_lock; i++)
    if (lock[i] == lock[i - 1])
      return run_err(x, sp->at, TDCR_EINVAL, "disk %d is locked twice in one step", lock[i]);
  return TDCR_OK;
}

/* Mechanisms of the run's robot: every disk some step engages. */
static tdcr_status case_mechanisms(const run_ctx* x, int* disks, int* n_out) {
  int n = 0, lock[TDCR_MAX_LOCKS];
  for (int k = 0; k < x->c->n_step; k++) {
    tdcr_status st = step_locks(x, x->c->step + k, lock);
    if (st) return st;
    for (int i = 0; i < x->c->step[k].n_lock; i++) {
      int seen = 0;
      for (int j = 0; j < n; j++) seen |= disks[j] == lock[i];
      if (seen) continue;
      if (n == TDCR_MAX_LOCKS)
        return run_err(x, x->c->at, TDCR_EINVAL, "more than %d mechanisms", TDCR_MAX_LOCKS);
      disks[n++] = lock[i];
    }
  }
  qsort(disks, (size_t)n, sizeof(int), cmp_int);
  *n_out = n;
  return TDCR_OK;
}

/* The grid values that are robot parameters (disks is applied at creation). */
static void apply_vars(const tdcr_sweep* s, const double* val, tdcr_robot* r) {
  for (int i = 0; i < s->n_var; i++) {
    switch (s->var[i].kind) {
      case SWEEP_YOUNGS: /* keep Poisson's ratio: G scales with E */
        r->shear *= val[i] / r->youngs;
        r->youngs = val[i];
        break;
      case SWEEP_LENGTH:
        r->length = val[i];
        break;
      case SWEEP_FRICTION:
        r->friction = val[i];
        break;
      case SWEEP_PRETENSION:
        r->pretension = val[i];
        break;
      default:
        break;
    }
  }
}

/* The run's robot: base with the grid values and the case's mechanisms. */
static tdcr_status run_robot(const run_ctx* x, const tdcr_robot* base, const double* val,
                             tdcr_robot** out) {
  int mech[TDCR_MAX_LOCKS], n_mech = 0;
  tdcr_status st = case_mechanisms(x, mech, &n_mech);
  if (st) return st;
  tdcr_robot* r = tdcr_robot_create(x->n, base->n_tendon, base->n_backbone, n_mech);
  if (!r) return run_err(x, x->c->at, TDCR_ENOMEM, "out of memory");
  tdcr_robot own = *r; /* keep the new arrays; copy every scalar of the base */
  *r = *base;
  r->n_disk = own.n_disk;
  r->n_lock = own.n_lock;
  r->disk_mass = own.disk_mass;
  r->tendon_angle = own.tendon_angle;
  r->tendon_end = own.tendon_end;
  r->backbone_angle = own.backbone_angle;
  r->lock_disk = own.lock_disk;
  r->path = NULL;
  memcpy(r->tendon_angle, base->tendon_angle, (size_t)r->n_tendon * sizeof(double));
  memcpy(r->backbone_angle, base->backbone_angle, (size_t)r->n_backbone * sizeof(double));
  memcpy(r->lock_disk, mech, (size_t)n_mech * sizeof(int));
  double mean = 0.0;
  for (int j = 1; j <= base->n_disk; j++) mean += base->disk_mass[j] / base->n_disk;
  for (int j = 0; j <= r->n_disk; j++)
    r->disk_mass[j] = r->n_disk == base->n_disk ? base->disk_mass[j] : mean;
  for (int k = 0; k < r->n_tendon; k++) {
    r->tendon_end[k] = base->tendon_end[k];
    if (r->n_disk == base->n_disk) continue;
    if (base->tendon_end[k] != base->n_disk) {
      tdcr_robot_destroy(r);
      return run_err(x, grid_at(x->s, SWEEP_DISKS), TDCR_EINVAL,
                     "disks can vary only when every tendon ends at the tip (tendon %d ends "
                     "at disk %d)",
                     k + 1, base->tendon_end[k]);
    }
    r->tendon_end[k] = r->n_disk;
  }
  apply_vars(x->s, val, r);
  char msg[256] = "";
  if ((st = tdcr_robot_finalize(r, msg, sizeof msg))) {
    tdcr_robot_destroy(r);
    /* the grid's values made a robot the model refuses */
    return run_err(x, x->s->n_var > 0 ? grid_at(x->s, -1) : x->c->at, st, "%s", msg);
  }
  *out = r;
  return TDCR_OK;
}

static tdcr_status run_steps(const run_ctx* x, const tdcr_robot* r, double unit, tdcr_step* steps) {
  for (int k = 0; k < x->c->n_step; k++) {
    const sweep_step* sp = x->c->step + k;
    tdcr_step* s = steps + k;
    memset(s, 0, sizeof *s);
    tdcr_status st = step_locks(x, sp, s->lock);
    if (st) return st;
    s->n_lock = sp->n_lock;
    if (sp->n_tension != r->n_tendon)
      return run_err(x, sp->tension_at, TDCR_EINVAL, "%d tensions for a robot with %d tendons",
                     sp->n_tension, r->n_tendon);
    for (int t = 0; t < sp->n_tension; t++) s->tension[t] = sp->tension[t] * unit;
    memcpy(s->gravity, x->s->gravity, sizeof s->gravity);
    s->n_load = sp->n_load;
    for (int l = 0; l < sp->n_load; l++) {
      s->load[l].disk = sweep_eval(sp->load[l].disk, x->d, x->n);
      if (s->load[l].disk < 1 || s->load[l].disk > x->n)
        return run_err(x, sp->load[l].at, TDCR_EINVAL, "load on disk %d: disks are 1..%d",
                       s->load[l].disk, x->n);
      memcpy(s->load[l].force, sp->load[l].force, sizeof s->load[l].force);
      memcpy(s->load[l].moment, sp->load[l].moment, sizeof s->load[l].moment);
    }
    s->line = sp->line;
  }
  return TDCR_OK;
}

/* One row: build the robot, solve, compliance. */
static tdcr_status run_one(const run_ctx* x, const tdcr_robot* base, const double* val,
                           tdcr_sweep_row* row) {
  double t0 = tdcr_clock_s();
  tdcr_robot* r = NULL;
  tdcr_data* d = NULL;
  tdcr_compliance_work* w = NULL;
  tdcr_step* steps = calloc((size_t)x->c->n_step, sizeof *steps);
  tdcr_status st = steps ? run_robot(x, base, val, &r) : TDCR_ENOMEM;
  if (st) goto done;
  double scale = 1.0;
  for (int i = 0; i < x->s->n_var; i++)
    if (x->s->var[i].kind == SWEEP_TENSION_SCALE) scale = val[i];
  row->tau = x->s->tension_tau ? tdcr_tau_quarter(r) : 1.0;
  row->n_disk = r->n_disk;
  row->length = r->length;
  if ((st = run_steps(x, r, row->tau * scale, steps))) goto done;
  d = tdcr_data_create(r);
  w = tdcr_compliance_work_create(r);
  if (!d || !w) {
    st = run_err(x, x->c->at, TDCR_ENOMEM, "out of memory");
    goto done;
  }
  tdcr_run_result res;
  row->status = tdcr_run_sequence(r, d, w, steps, x->c->n_step, &res);
  row->converged = res.converged;
  row->failed_step = res.failed_step;
  row->residual = res.residual;
  memcpy(row->C, res.C, sizeof row->C);
  row->cmi = res.cmi;
  memcpy(row->tip, res.tip, sizeof row->tip);
done:
  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
  free(steps);
  row->time_s = tdcr_clock_s() - t0;
  return st;
}

tdcr_status tdcr_sweep_run(const tdcr_sweep* s, const tdcr_robot* robot,
                           tdcr_sweep_progress progress, void* user, tdcr_sweep_result** out,
                           char* err, size_t err_sz) {
  *out = NULL;
  const tdcr_robot* base = robot ? robot : s->robot;
  if (!base)
    return tdcr_errf(TDCR_EINVAL, err, err_sz,
                     "%s:1:1: robot: missing: the sweep names no robot (give robot: or "
                     "--robot)",
                     s->path);
  tdcr_sweep_size z;
  tdcr_sweep_estimate(s, base, &z);
  if (z.runs > SWEEP_MAX_RUNS)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s:%d:%d: grid: %.0f runs, more than %d", s->path,
                     z.line, z.col, z.runs, SWEEP_MAX_RUNS);
  long total = (long)z.runs;
  tdcr_sweep_result* res = calloc(1, sizeof *res);
  if (res) res->row = calloc(total > 0 ? (size_t)total : 1, sizeof *res->row);
  if (!res || !res->row) {
    tdcr_sweep_result_destroy(res);
    return tdcr_errf(TDCR_ENOMEM, err, err_sz, "out of memory");
  }
  res->sweep = s;
  double t0 = tdcr_clock_s(), val[TDCR_SWEEP_MAX_VARS];
  int np = sweep_n_points(s), dv[MAX_D], stop = 0;
  tdcr_status st = TDCR_OK;
  for (int k = 0; k < np && !stop && !st; k++) {
    sweep_point(s, k, val);
    int n = point_disks(s, base, val);
    int nd = sweep_d_values(s, n, dv, MAX_D);
    for (int c = 0; c < s->n_case && !stop && !st; c++) {
      const sweep_case* sc = s->cases + c;
      for (int j = 0; j < (sc->uses_d ? nd : 1) && !stop && !st; j++) {
        tdcr_sweep_row* row = res->row + res->n_row;
        memset(row, 0, sizeof *row);
        row->index = res->n_row;
        row->case_index = c;
        row->case_name = sc->name;
        row->configuration = sc->configuration;
        row->shape = sc->shape;
        row->d = sc->uses_d ? dv[j] : -1;
        row->n_var = s->n_var;
        memcpy(row->var, val, sizeof row->var);
        run_ctx x = {s, sc, sc->uses_d ? dv[j] : 0, n, err, err_sz};
        st = run_one(&x, base, val, row);
        if (st) break;
        res->n_row++;
        if (!row->converged || row->status) res->n_failed++;
        if (progress && progress(user, res->n_row, (int)total, row)) stop = 1;
      }
    }
  }
  res->time_s = tdcr_clock_s() - t0;
  if (st) {
    tdcr_sweep_result_destroy(res);
    return st;
  }
  *out = res;
  return TDCR_OK;
}

void tdcr_sweep_result_destroy(tdcr_sweep_result* res) {
  if (!res) return;
  free(res->row);
  free(res);
}

/* ------------------------------------------------------------ CSV */

/* RFC 4180: quote a field holding a comma, quote or line break */
static void csv_string(FILE* f, const char* s) {
  if (!strpbrk(s, ",\"\r\n")) {
    fputs(s, f);
    return;
  }
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"') fputc('"', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

/* a number; NaN (no value) is an empty field, -inf is written as such */
static void csv_num(FILE* f, double x) {
  if (isnan(x)) return;
  if (isinf(x))
    fputs(x < 0 ? "-inf" : "inf", f);
  else
    fprintf(f, "%.10g", x);
}

tdcr_status tdcr_sweep_write_csv(const tdcr_sweep_result* res, FILE* f) {
  const tdcr_sweep* s = res->sweep;
  fputs(
      "d,configuration,shape,cmi6_si,cmi6_mm,cmi3_si,cmi3_mm,log10_cmi6_si,log10_cmi6_mm,"
      "log10_cmi3_si,log10_cmi3_mm,tip_x_m,tip_y_m,tip_z_m,converged,case,tau_N",
      f);
  for (int i = 0; i < s->n_var; i++) fprintf(f, ",%s", s->var[i].name);
  fputs(",status,residual_Nm\n", f);
  for (int i = 0; i < res->n_row; i++) {
    const tdcr_sweep_row* r = res->row + i;
    const tdcr_cmi* m = &r->cmi;
    int ok = r->converged && r->status == TDCR_OK;
    double nan = (double)NAN;
    if (r->d >= 0) fprintf(f, "%d", r->d);
    fputc(',', f);
    csv_string(f, r->configuration);
    fputc(',', f);
    csv_string(f, r->shape);
    double v[11] = {m->cmi6_si,       m->cmi6_mm,       m->cmi3_si,       m->cmi3_mm,
                    m->log10_cmi6_si, m->log10_cmi6_mm, m->log10_cmi3_si, m->log10_cmi3_mm,
                    r->tip[0],        r->tip[1],        r->tip[2]};
    for (int k = 0; k < 11; k++) {
      fputc(',', f);
      csv_num(f, ok || (k >= 8 && r->converged) ? v[k] : nan);
    }
    fprintf(f, ",%d,", r->converged);
    csv_string(f, r->case_name);
    fputc(',', f);
    csv_num(f, r->tau);
    for (int k = 0; k < r->n_var; k++) {
      fputc(',', f);
      csv_num(f, r->var[k]);
    }
    fputc(',', f);
    csv_string(f, r->status == TDCR_OK ? "ok" : tdcr_status_str(r->status));
    fputc(',', f);
    csv_num(f, r->residual);
    fputc('\n', f);
  }
  return ferror(f) ? TDCR_EIO : TDCR_OK;
}
