/* meas.c: a measurements file (tdcr_calibrate.h) as a drawing: per reading
 * the model's shape after its sequence and the measured points against
 * their disks.
 *
 * The evaluation is calibrate's at the robot files' values (`lockplan
 * calibrate` with `parameters: []`): every reading is solved cold from the
 * straight start, step by step, with the file's solve options, and a
 * measured point p is compared with the model's disk centre after
 * Rz(gamma) Ry(beta) Rx(alpha) p, the reading's robot's base rotation. The
 * rotation is written out here rather than borrowed from the calibration's
 * internals, which the shared libraries do not export; the tests compare
 * both.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw_internal.h"
#include "tdcr_math.h"

/* Robot k of the file as the drawing uses it: the drawing's robot for the
 * file's robot:, the file's robot k itself when nothing replaces robot 0,
 * else a copy with what the replacement changed (tdcr_draw.h). */
static tdcr_status reading_robot(tdcr_drawing* dr, const tdcr_measurements* m, int k,
                                 const tdcr_robot** out, char* err, size_t err_sz) {
  const tdcr_robot *r0 = m->robot[0], *rep = dr->r;
  if (k == 0 || rep == r0) {
    *out = k == 0 ? rep : m->robot[k];
    return TDCR_OK;
  }
  tdcr_robot* c = tdcr_robot_copy(m->robot[k]);
  if (!c) return TDCR_ENOMEM;
  dr->own[dr->n_own++] = c; /* at most TDCR_MEAS_MAX_ROBOTS - 1 */
  double E = c->youngs * (rep->youngs / r0->youngs);
  double mu = rep->friction != r0->friction ? rep->friction : c->friction;
  double pre = rep->pretension != r0->pretension ? rep->pretension : c->pretension;
  char msg[512] = "";
  tdcr_status st = tdcr_robot_set_material(c, E, mu, pre, msg, sizeof msg);
  if (st == TDCR_EINVAL)
    draw_fail(err, err_sz, st, "%s with the replacement robot's values: %s", m->robot_paths[k],
              msg);
  if (memcmp(rep->base_rotation, r0->base_rotation, sizeof rep->base_rotation) != 0)
    memcpy(c->base_rotation, rep->base_rotation, sizeof c->base_rotation);
  *out = c;
  return st;
}

static tdcr_status add_meas(tdcr_drawing* dr, const tdcr_reading* rd, int step, const tdcr_robot* r,
                            const tdcr_data* d) {
  if (dr->n_meas == dr->cap_meas) {
    int nc = dr->cap_meas ? 2 * dr->cap_meas : 8;
    draw_meas* p = realloc(dr->meas, (size_t)nc * sizeof *p);
    if (!p) return TDCR_ENOMEM;
    dr->meas = p;
    dr->cap_meas = nc;
  }
  draw_meas* m = &dr->meas[dr->n_meas++];
  memset(m, 0, sizeof *m);
  m->step = step;
  m->line = rd->line;
  snprintf(m->label, sizeof m->label, "%s", rd->label);
  m->n = rd->n_point;
  double R[9];
  tdcr_base_rotation_matrix(r->base_rotation, R);
  for (int k = 0; k < rd->n_point; k++) {
    const double* q = rd->point[k].position;
    const double* c = d->pos + 3 * rd->point[k].disk;
    double e2 = 0.0;
    m->disk[k] = rd->point[k].disk;
    for (int a = 0; a < 3; a++) {
      m->measured[k][a] = R[3 * a] * q[0] + R[3 * a + 1] * q[1] + R[3 * a + 2] * q[2];
      m->predicted[k][a] = c[a];
      e2 += (c[a] - m->measured[k][a]) * (c[a] - m->measured[k][a]);
    }
    m->error[k] = sqrt(e2);
  }
  return TDCR_OK;
}

/* Solve reading i on r with d (reset here). TDCR_OK with *failed -1, or
 * the failed step in *failed and the solve's status. */
static tdcr_status solve_reading(const tdcr_robot* r, tdcr_data* d, const tdcr_reading* rd,
                                 int* failed) {
  tdcr_data_reset(r, d);
  *failed = -1;
  for (int k = 0; k < rd->n_step; k++) {
    tdcr_status st = tdcr_solve_step(r, d, &rd->step[k]);
    if (st != TDCR_OK) {
      *failed = k;
      return st;
    }
  }
  return TDCR_OK;
}

static tdcr_status note_failed(tdcr_drawing* dr, const tdcr_reading* rd, int i, int k,
                               const tdcr_data* d) {
  char note[600];
  snprintf(note, sizeof note,
           "reading %d (%s, line %d) did not converge at step %d (residual %.2e N*m): not drawn",
           i + 1, rd->label, rd->line, k + 1, d->residual);
  return tdcr_drawing_add_note(dr, note);
}

static void summarize(const tdcr_drawing* dr, tdcr_draw_meas_result* res) {
  int step, disk;
  res->n_point = draw_meas_stats(dr, 0, &res->rms, &res->max, &step, &disk);
  res->max_reading = step > 0 ? step - 1 : -1;
  res->max_disk = disk;
}

tdcr_status tdcr_draw_measurements(tdcr_drawing* dr, const tdcr_measurements* m,
                                   tdcr_draw_meas_result* res, char* err, size_t err_sz) {
  tdcr_draw_meas_result local;
  if (!res) res = &local;
  memset(res, 0, sizeof *res);
  res->n_reading = m->n_reading;
  res->first_failed = res->max_reading = -1;
  const tdcr_robot* robots[TDCR_MEAS_MAX_ROBOTS] = {NULL};
  tdcr_data* data[TDCR_MEAS_MAX_ROBOTS] = {NULL};
  tdcr_status st = TDCR_OK;
  dr->is_meas = 1;
  memcpy(dr->meas_rotation, dr->r->base_rotation, sizeof dr->meas_rotation);
  for (int k = 0; k < m->n_robot && st == TDCR_OK; k++) {
    st = reading_robot(dr, m, k, &robots[k], err, err_sz);
    if (st == TDCR_OK && !(data[k] = tdcr_data_create(robots[k]))) st = TDCR_ENOMEM;
    if (st == TDCR_OK) data[k]->opts = m->calib.solve;
  }
  for (int i = 0; i < m->n_reading && st == TDCR_OK; i++) {
    const tdcr_reading* rd = &m->reading[i];
    const tdcr_robot* r = robots[rd->robot];
    tdcr_data* d = data[rd->robot];
    int failed;
    st = solve_reading(r, d, rd, &failed);
    if (st == TDCR_EINVAL) {
      draw_fail(err, err_sz, st, "reading %d (line %d), step %d: %s", i + 1, rd->line, failed + 1,
                d->errmsg);
    } else if (st == TDCR_OK) {
      st = draw_add_shape(dr, d, i + 1, TDCR_SHAPE_STEP, 0);
      if (st == TDCR_OK) st = add_meas(dr, rd, i + 1, r, d);
      res->n_drawn += st == TDCR_OK;
    } else if (st != TDCR_ENOMEM) {
      if (res->first_failed < 0) res->first_failed = i;
      st = note_failed(dr, rd, i, failed, d);
    }
  }
  for (int k = 0; k < m->n_robot; k++) tdcr_data_destroy(data[k]);
  if (st == TDCR_ENOMEM) draw_fail(err, err_sz, st, "draw: out of memory");
  summarize(dr, res);
  return st;
}
