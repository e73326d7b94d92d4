/* measure_synth.c: synthetic measurements from lockplan's own model, and
 * the writer of measurements files.
 *
 * The paper's measured shapes are not published, so the calibration is
 * shipped and tested with readings made here: random sequences in the
 * style of the paper's cases (2-3 steps, locks engaged one mechanism at a
 * time from the base, tensions of 50-450 g on one tendon per step on top of
 * the robots' pretension; two thirds of the free readings and all weighted
 * ones on the first robot, the rest spread over the others), the model's disk centres at the true
 * E, moved into the measurement frame by the inverse of the true base rotation (so that Rz Ry Rx of
 * the measured point is the model's) and blurred by Gaussian noise from GSL's mt19937 with the
 * given seed. This is not a second model: every shape is tdcr_solve_step's.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "calibrate_internal.h"

#define DEG (TDCR_PI / 180.0)
#define G0 9.80665 /* grams of hanging weight to N */
#define MAX_REDRAW 200

void tdcr_synth_opts_default(tdcr_synth_opts* o) {
  memset(o, 0, sizeof *o);
  o->youngs = 52e9;
  o->rotation[0] = 1.5 * DEG;
  o->rotation[1] = -2.0 * DEG;
  o->rotation[2] = 3.0 * DEG;
  o->noise = 0.3e-3;
  o->seed = 1;
  o->n_free = 40;
  o->n_weight = 20;
  o->measure_every = 4;
}

/* A random sequence on r: step k engages the first k+1 mechanisms (never
 * a lock set that holds the whole robot: a robot locked from base to tip
 * no longer moves), one tendon pulled
 * with 50-450 g per step; weight_g > 0 adds a final step hanging it from
 * the tip. */
static void draw_steps(gsl_rng* g, const tdcr_robot* r, const double gravity[3], double weight_g,
                       tdcr_reading* rd) {
  int n = 2 + (int)gsl_rng_uniform_int(g, 2);
  int prev_tendon = -1;
  rd->n_step = 0;
  for (int k = 0; k < n; k++) {
    tdcr_step* s = &rd->step[rd->n_step++];
    memset(s, 0, sizeof *s);
    int n_lock = k + 1 < r->n_lock ? k + 1 : r->n_lock;
    if (n_lock > 1 && r->lock_disk[0] == 0 && r->lock_disk[n_lock - 1] == r->n_disk) n_lock--;
    s->n_lock = n_lock;
    memcpy(s->lock, r->lock_disk, (size_t)n_lock * sizeof(int));
    int t;
    do t = (int)gsl_rng_uniform_int(g, (unsigned long)r->n_tendon);
    while (t == prev_tendon && r->n_tendon > 1);
    prev_tendon = t;
    s->tension[t] = (50.0 + 400.0 * gsl_rng_uniform(g)) * G0 / 1000.0;
    memcpy(s->gravity, gravity, 3 * sizeof(double));
  }
  if (weight_g > 0.0) {
    tdcr_step* s = &rd->step[rd->n_step];
    *s = rd->step[rd->n_step - 1];
    rd->n_step++;
    s->n_load = 1;
    memset(&s->load[0], 0, sizeof s->load[0]);
    s->load[0].disk = r->n_disk;
    s->load[0].force[2] = -weight_g * G0 / 1000.0;
  }
}

/* Solve rd on r (data d) and measure it; 0 if a step did not converge. */
static int measure(gsl_rng* g, const tdcr_robot* r, tdcr_data* d, const tdcr_synth_opts* o,
                   tdcr_reading* rd) {
  double R[9];
  tdcr_base_rotation_matrix(o->rotation, R);
  tdcr_data_reset(r, d);
  for (int k = 0; k < rd->n_step; k++)
    if (tdcr_solve_step(r, d, &rd->step[k]) != TDCR_OK) return 0;
  rd->n_point = 0;
  for (int disk = o->measure_every; disk <= r->n_disk; disk += o->measure_every) {
    tdcr_meas_point* p = &rd->point[rd->n_point++];
    const double* x = d->pos + 3 * disk;
    p->disk = disk;
    for (int a = 0; a < 3; a++) /* R^T x: the measurement frame */
      p->position[a] = R[a] * x[0] + R[3 + a] * x[1] + R[6 + a] * x[2] +
                       (o->noise > 0.0 ? gsl_ran_gaussian(g, o->noise) : 0.0);
  }
  return 1;
}

static tdcr_status check_opts(const tdcr_robot* const* robots, int n_robot,
                              const tdcr_synth_opts* o, char* err, size_t err_sz) {
  if (n_robot < 1 || n_robot > TDCR_MEAS_MAX_ROBOTS)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "synthesize: 1 to %d robots", TDCR_MEAS_MAX_ROBOTS);
  if (o->n_free < 0 || o->n_weight < 0 || o->n_free + o->n_weight < 1)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "synthesize: no readings asked for");
  if (!(o->noise >= 0.0) || !(o->youngs > 0.0))
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "synthesize: bad noise or Young's modulus");
  for (int k = 0; k < n_robot; k++)
    if (o->measure_every < 1 || o->measure_every > robots[k]->n_disk ||
        robots[k]->n_disk / o->measure_every > TDCR_MEAS_MAX_POINTS)
      return tdcr_errf(TDCR_EINVAL, err, err_sz, "synthesize: measure_every must be in 1..%d",
                       robots[k]->n_disk);
  return TDCR_OK;
}

static tdcr_status alloc_set(const tdcr_robot* const* robots, const char* const* paths, int n_robot,
                             int n, tdcr_measurements** out) {
  tdcr_measurements* m = calloc(1, sizeof *m);
  if (!m) return TDCR_ENOMEM;
  *out = m;
  tdcr_calib_opts_default(&m->calib);
  m->gravity[2] = -9.81;
  if (!(m->reading = calloc((size_t)n, sizeof *m->reading))) return TDCR_ENOMEM;
  for (int k = 0; k < n_robot; k++, m->n_robot++) {
    size_t len = strlen(paths[k]) + 1;
    if (!(m->robot[k] = tdcr_robot_copy(robots[k])) || !(m->robot_paths[k] = malloc(len)))
      return TDCR_ENOMEM;
    memcpy(m->robot_paths[k], paths[k], len);
  }
  if (!(m->robot_path = malloc(strlen(paths[0]) + 1))) return TDCR_ENOMEM;
  memcpy(m->robot_path, paths[0], strlen(paths[0]) + 1);
  return TDCR_OK;
}

/* reading i: which robot (weighted ones and a share of the free ones on
 * robot 0, as the paper's tip weights were on its first prototype) */
static int robot_of(int i, const tdcr_synth_opts* o, int n_robot) {
  if (i >= o->n_free || n_robot == 1) return 0;
  int per = o->n_free / (n_robot + 1); /* robot 0 gets two shares: cases 1 and 2 */
  int r = per > 0 ? i / per - 1 : 0;
  return r < 1 ? 0 : r >= n_robot ? n_robot - 1 : r;
}

static tdcr_status synth_readings(const tdcr_synth_opts* o, tdcr_measurements* m,
                                  tdcr_robot* const* truth, tdcr_data** d, gsl_rng* g, char* err,
                                  size_t err_sz) {
  int n = o->n_free + o->n_weight;
  for (int i = 0; i < n; i++) {
    tdcr_reading* rd = &m->reading[i];
    int weighted = i >= o->n_free, ri = robot_of(i, o, m->n_robot), tries = 0;
    const tdcr_robot* r = truth[ri];
    memset(rd, 0, sizeof *rd);
    rd->robot = ri;
    double w = weighted ? 2.0 + 3.0 * gsl_rng_uniform(g) : 0.0;
    do {
      if (++tries > MAX_REDRAW)
        return tdcr_errf(TDCR_EINVAL, err, err_sz, "synthesize: reading %d: no converging sequence",
                         i + 1),
               TDCR_ENOCONV;
      draw_steps(g, r, m->gravity, w, rd);
    } while (!measure(g, r, d[ri], o, rd));
    snprintf(rd->label, sizeof rd->label, "%s-%c", weighted ? "tip" : "free", 'a' + ri);
    m->n_reading++;
  }
  return TDCR_OK;
}

tdcr_status tdcr_measurements_synthesize(const tdcr_robot* const* robots, const char* const* paths,
                                         int n_robot, const tdcr_synth_opts* o,
                                         tdcr_measurements** out, char* err, size_t err_sz) {
  tdcr_robot* truth[TDCR_MEAS_MAX_ROBOTS] = {0};
  tdcr_data* d[TDCR_MEAS_MAX_ROBOTS] = {0};
  gsl_rng* g = NULL;
  tdcr_measurements* m = NULL;
  *out = NULL;
  tdcr_status st = check_opts(robots, n_robot, o, err, err_sz);
  if (st) return st;
  if ((st = alloc_set(robots, paths, n_robot, o->n_free + o->n_weight, &m))) goto fail;
  st = TDCR_ENOMEM;
  if (!(g = gsl_rng_alloc(gsl_rng_mt19937))) goto fail;
  gsl_rng_set(g, o->seed);
  for (int k = 0; k < n_robot; k++) {
    /* the truth solves; the set keeps the robots as given (their assumed E) */
    if (!(truth[k] = tdcr_robot_copy(robots[k]))) goto fail;
    if ((st = tdcr_robot_set_material(truth[k], o->youngs, truth[k]->friction, truth[k]->pretension,
                                      err, err_sz)))
      goto fail;
    st = TDCR_ENOMEM;
    if (!(d[k] = tdcr_data_create(truth[k]))) goto fail;
  }
  if ((st = synth_readings(o, m, truth, d, g, err, err_sz))) goto fail;
fail:
  if (st == TDCR_ENOMEM) tdcr_errf(TDCR_EINVAL, err, err_sz, "synthesize: out of memory");
  for (int k = 0; k < n_robot; k++) {
    tdcr_data_destroy(d[k]);
    tdcr_robot_destroy(truth[k]);
  }
  gsl_rng_free(g);
  if (st == TDCR_OK)
    *out = m;
  else
    tdcr_measurements_destroy(m);
  return st;
}

/* ------------------------------------------------------------ writer */

static void write_step(FILE* f, const tdcr_robot* r, const tdcr_step* s) {
  fprintf(f, "      - {lock: [");
  for (int i = 0; i < s->n_lock; i++) fprintf(f, "%s%d", i ? ", " : "", s->lock[i]);
  fprintf(f, "], tension_g: [");
  for (int t = 0; t < r->n_tendon; t++)
    fprintf(f, "%s%.10g", t ? ", " : "", s->tension[t] * 1000.0 / G0);
  fprintf(f, "]");
  for (int l = 0; l < s->n_load; l++) {
    const tdcr_load* ld = &s->load[l];
    fprintf(f, "%s{disk: %d, force: [%.10g, %.10g, %.10g], moment: [%.10g, %.10g, %.10g]}",
            l ? ", " : ", loads: [", ld->disk, ld->force[0], ld->force[1], ld->force[2],
            ld->moment[0], ld->moment[1], ld->moment[2]);
  }
  fprintf(f, "%s}\n", s->n_load ? "]" : "");
}

static void write_calibration(FILE* f, const tdcr_calib_opts* c) {
  static const char* const NAMES[] = {"youngs_modulus", "base_rotation", "friction", "pretension"};
  fprintf(f, "calibration:\n  parameters: [");
  for (int k = 0, first = 1; k < 4; k++)
    if (c->params & (1 << k)) {
      fprintf(f, "%s%s", first ? "" : ", ", NAMES[k]);
      first = 0;
    }
  fprintf(f, "]\n  objective: %s\n", c->objective == TDCR_CAL_TIP ? "tip" : "disks");
  if (c->train < 0)
    fprintf(f, "  train: all\n");
  else
    fprintf(f, "  train: %d\n", c->train);
  fprintf(f, "  seed: %lu\n  algorithm: %s\n", c->seed,
          c->algorithm == TDCR_CAL_LM ? "lm" : "neldermead");
}

tdcr_status tdcr_measurements_write(FILE* f, const tdcr_measurements* m, const char* robot_ref,
                                    const char* comment) {
  if (comment) fprintf(f, "%s", comment);
  fprintf(f, "robot: %s\ngravity: [%.10g, %.10g, %.10g]\nreadings:\n", robot_ref, m->gravity[0],
          m->gravity[1], m->gravity[2]);
  for (int i = 0; i < m->n_reading; i++) {
    const tdcr_reading* rd = &m->reading[i];
    const tdcr_robot* r = m->robot[rd->robot];
    fprintf(f, "  - label: %s\n", rd->label);
    if (rd->robot != 0) fprintf(f, "    robot: %s\n", m->robot_paths[rd->robot]);
    fprintf(f, "    steps:\n");
    for (int k = 0; k < rd->n_step; k++) write_step(f, r, &rd->step[k]);
    fprintf(f, "    measured:\n");
    for (int k = 0; k < rd->n_point; k++)
      fprintf(f, "      - {disk: %d, position: [%.9f, %.9f, %.9f]}\n", rd->point[k].disk,
              rd->point[k].position[0], rd->point[k].position[1], rd->point[k].position[2]);
  }
  write_calibration(f, &m->calib);
  return ferror(f) ? TDCR_EIO : TDCR_OK;
}
