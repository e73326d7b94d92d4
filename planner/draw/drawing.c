/* drawing.c: the drawing object: copies of converged equilibria (shapes),
 * tip trails, the scene, title, caption and notes. Everything is copied, so
 * a drawing outlives the data, paths and scene it was made from; only the
 * robot is referenced. A shape is accepted only from a converged
 * equilibrium (CONVENTIONS: a solve that did not converge is never shown
 * as a shape).
 */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "draw_internal.h"

tdcr_drawing* tdcr_drawing_create(const tdcr_robot* r) {
  tdcr_drawing* dr = calloc(1, sizeof *dr);
  if (dr) dr->r = r;
  return dr;
}

static void shape_release(draw_shape* s) {
  free(s->q);
  free(s->pos);
  free(s->rot);
}

void tdcr_drawing_destroy(tdcr_drawing* dr) {
  if (!dr) return;
  for (int i = 0; i < dr->n_shape; i++) shape_release(&dr->shape[i]);
  for (int i = 0; i < dr->n_trail; i++) free(dr->trail[i].p);
  for (int i = 0; i < dr->n_note; i++) free(dr->note[i]);
  for (int i = 0; i < dr->n_own; i++) tdcr_robot_destroy(dr->own[i]);
  free(dr->meas);
  free(dr->shape);
  free(dr->trail);
  free(dr->obstacle);
  free(dr->title);
  free(dr->caption);
  free(dr->note);
  free(dr);
}

/* grow an array of elements of size sz to hold one more; 0 or -1 */
static int grow(void** a, int n, int* cap, size_t sz) {
  if (n < *cap) return 0;
  int nc = *cap ? 2 * *cap : 8;
  void* p = realloc(*a, (size_t)nc * sz);
  if (!p) return -1;
  *a = p;
  *cap = nc;
  return 0;
}

static double* copy_doubles(const double* x, size_t n) {
  double* p = malloc(n * sizeof *p);
  if (p) memcpy(p, x, n * sizeof *p);
  return p;
}

tdcr_status tdcr_drawing_add_shape(tdcr_drawing* dr, const tdcr_data* d, int step,
                                   tdcr_shape_role role) {
  if (d->robot != dr->r) return TDCR_EINVAL;
  return draw_add_shape(dr, d, step, role, 0);
}

tdcr_status draw_add_shape(tdcr_drawing* dr, const tdcr_data* d, int step, tdcr_shape_role role,
                           int point) {
  const tdcr_robot* r = d->robot;
  if (!d->has_equilibrium || !d->converged || step < 1) return TDCR_EINVAL;
  if (grow((void**)&dr->shape, dr->n_shape, &dr->cap_shape, sizeof *dr->shape)) return TDCR_ENOMEM;
  draw_shape* s = &dr->shape[dr->n_shape];
  memset(s, 0, sizeof *s);
  size_t n = (size_t)r->n_disk;
  s->q = copy_doubles(d->q, 3 * n);
  s->pos = copy_doubles(d->pos, 3 * (n + 1));
  s->rot = copy_doubles(d->rot, 9 * (n + 1));
  if (!s->q || !s->pos || !s->rot) {
    shape_release(s);
    return TDCR_ENOMEM;
  }
  s->r = r;
  s->step = step;
  s->role = role;
  s->point = role == TDCR_SHAPE_WAYPOINT ? point : 0;
  s->n_engaged = d->n_engaged;
  memcpy(s->engaged, d->engaged, sizeof s->engaged);
  memcpy(s->tension, d->tension, sizeof s->tension);
  memcpy(s->gravity, d->gravity, sizeof s->gravity);
  s->n_load = d->n_load;
  memcpy(s->load, d->load, sizeof s->load);
  dr->n_shape++;
  return TDCR_OK;
}

tdcr_status tdcr_drawing_add_trail(tdcr_drawing* dr, int step, const double* pts, int n) {
  if (n < 2 || step < 1) return TDCR_EINVAL;
  if (grow((void**)&dr->trail, dr->n_trail, &dr->cap_trail, sizeof *dr->trail)) return TDCR_ENOMEM;
  double* p = copy_doubles(pts, 3 * (size_t)n);
  if (!p) return TDCR_ENOMEM;
  dr->trail[dr->n_trail++] = (draw_trail){step, n, p};
  return TDCR_OK;
}

tdcr_status tdcr_drawing_set_scene(tdcr_drawing* dr, const tdcr_scene* sc) {
  free(dr->obstacle);
  dr->obstacle = NULL;
  dr->n_obstacle = 0;
  dr->has_workspace = 0;
  if (!sc) return TDCR_OK;
  if (sc->n_obstacle > 0) {
    dr->obstacle = malloc((size_t)sc->n_obstacle * sizeof *dr->obstacle);
    if (!dr->obstacle) return TDCR_ENOMEM;
    memcpy(dr->obstacle, sc->obstacle, (size_t)sc->n_obstacle * sizeof *dr->obstacle);
    dr->n_obstacle = sc->n_obstacle;
  }
  dr->has_workspace = sc->has_workspace;
  memcpy(dr->ws_min, sc->workspace_min, sizeof dr->ws_min);
  memcpy(dr->ws_max, sc->workspace_max, sizeof dr->ws_max);
  return TDCR_OK;
}

static tdcr_status set_text(char** dst, const char* text) {
  free(*dst);
  *dst = NULL;
  if (!text) return TDCR_OK;
  size_t n = strlen(text) + 1;
  if (!(*dst = malloc(n))) return TDCR_ENOMEM;
  memcpy(*dst, text, n);
  return TDCR_OK;
}

tdcr_status tdcr_drawing_set_title(tdcr_drawing* dr, const char* text) {
  return set_text(&dr->title, text);
}

tdcr_status tdcr_drawing_set_caption(tdcr_drawing* dr, const char* text) {
  return set_text(&dr->caption, text);
}

tdcr_status tdcr_drawing_add_note(tdcr_drawing* dr, const char* text) {
  char** p = realloc(dr->note, (size_t)(dr->n_note + 1) * sizeof *p);
  if (!p) return TDCR_ENOMEM;
  dr->note = p;
  dr->note[dr->n_note] = NULL;
  if (set_text(&dr->note[dr->n_note], text)) return TDCR_ENOMEM;
  dr->n_note++;
  return TDCR_OK;
}

int tdcr_drawing_n_note(const tdcr_drawing* dr) {
  return dr->n_note;
}

const char* tdcr_drawing_note(const tdcr_drawing* dr, int i) {
  return i >= 0 && i < dr->n_note ? dr->note[i] : NULL;
}

int tdcr_drawing_has_step(const tdcr_drawing* dr, int step) {
  for (int i = 0; i < dr->n_shape; i++)
    if (dr->shape[i].role == TDCR_SHAPE_STEP && dr->shape[i].step == step) return 1;
  return 0;
}

int tdcr_drawing_n_step(const tdcr_drawing* dr) {
  int n = 0;
  for (int i = 0; i < dr->n_shape; i++)
    if (dr->shape[i].role == TDCR_SHAPE_STEP && dr->shape[i].step > n) n = dr->shape[i].step;
  return n;
}

/* ------------------------------------------------------------ queries */

double draw_disk_radius(const tdcr_robot* r) {
  return r->disk_radius > 0.0 ? r->disk_radius : TDCR_DRAW_DEFAULT_DISK_RADIUS;
}

int draw_engaged(const draw_shape* s, int disk) {
  for (int i = 0; i < s->n_engaged; i++)
    if (s->engaged[i] == disk) return 1;
  return 0;
}

/* consecutive engaged disks p < q bound a locked portion (CONVENTIONS) */
int draw_locked(const draw_shape* s, int j) {
  for (int i = 0; i + 1 < s->n_engaged; i++)
    if (s->engaged[i] < j && j <= s->engaged[i + 1]) return 1;
  return 0;
}

int draw_shape_shown(const tdcr_drawing* dr, int i, int step) {
  return step == 0 || dr->shape[i].step == step;
}

double draw_step_light(const tdcr_drawing* dr, int step, int n_step, int shown) {
  if (dr->is_meas || shown != 0 || n_step <= 1) return 0.0;
  return 0.6 * (n_step - step) / (n_step - 1);
}

const draw_meas* draw_meas_of(const tdcr_drawing* dr, int step) {
  for (int i = 0; i < dr->n_meas; i++)
    if (dr->meas[i].step == step) return &dr->meas[i];
  return NULL;
}

int draw_meas_stats(const tdcr_drawing* dr, int shown, double* rms, double* max, int* max_step,
                    int* max_disk) {
  int n = 0;
  double sum = 0.0;
  *max = -1.0;
  *max_step = *max_disk = -1;
  for (int i = 0; i < dr->n_meas; i++) {
    const draw_meas* m = &dr->meas[i];
    if (shown != 0 && m->step != shown) continue;
    for (int k = 0; k < m->n; k++, n++) {
      sum += m->error[k] * m->error[k];
      if (m->error[k] > *max) {
        *max = m->error[k];
        *max_step = m->step;
        *max_disk = m->disk[k];
      }
    }
  }
  *rms = n ? sqrt(sum / n) : (double)NAN;
  if (!n) *max = (double)NAN;
  return n;
}

/* gravity of the last shape drawn */
const double* draw_shown_gravity(const tdcr_drawing* dr, int step) {
  const double* g = NULL;
  for (int i = 0; i < dr->n_shape; i++)
    if (draw_shape_shown(dr, i, step)) g = dr->shape[i].gravity;
  return g;
}

tdcr_status draw_fail(char* err, size_t err_sz, tdcr_status s, const char* fmt, ...) {
  if (err && err_sz) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_sz, fmt, ap);
    va_end(ap);
  }
  return s;
}

unsigned draw_tendon_rgb(int k) {
  static const unsigned rgb[] = {0x9467bd, 0xff7f0e, 0x17becf, 0x8c564b, 0xe377c2, 0x7f7f7f};
  return rgb[k % (int)(sizeof rgb / sizeof rgb[0])];
}
