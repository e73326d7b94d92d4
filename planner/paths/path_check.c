/* path_check.c: validity of states and motions of a transition, and the
 * quasi-static replay of a whole path.
 *
 * A transition runs at the later step's lock set, loads and gravity; only
 * the tensions move. The first waypoint (the previous step's tensions) is
 * where new locks engage and released ones let go; from there each straight
 * segment is followed in sub-steps of at most res_tension (inf-norm, N); a
 * sub-step after which the tip moved more than res_tip is retried shorter,
 * sized from the tip's speed (as an ODE step-size control), so the
 * equilibria follow each other as the robot would (tdcr_solve_step sets
 * each tendon's friction direction from its own tension change). Every
 * accepted state is judged: equilibrium, obstacles, holding moment,
 * workspace. The replay is the authority on a path: OMPL's checks only
 * approximate the friction history (transition.c).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "paths_internal.h"

void tdcr_path_opts_default(tdcr_path_opts* o) {
  memset(o, 0, sizeof *o);
  o->planner = "RRTConnect";
  o->time_s = 5.0;
  o->simplify_rounds = 3;
  o->seed = 1;
  o->try_straight = 1;
  o->max_attempts = 3;
  o->res_tension = 0.05;
  o->res_tip = 0.002;
  o->cache_size = 256;
}

const char* tdcr_verdict_str(tdcr_verdict v) {
  switch (v) {
    case TDCR_VALID:
      return "valid";
    case TDCR_INVALID_NOCONV:
      return "no_equilibrium";
    case TDCR_INVALID_COLLISION:
      return "collision";
    case TDCR_INVALID_HOLDING:
      return "holding";
    case TDCR_INVALID_WORKSPACE:
      return "workspace";
    case TDCR_INVALID_JUMP:
      return "jump";
  }
  return "unknown";
}

void paths_check_init(tdcr_path_check* chk) {
  memset(chk, 0, sizeof *chk);
  chk->index = -1;
  chk->disk = -1;
  chk->deepest_index = -1;
  chk->deepest_disk = -1;
  chk->min_clearance = HUGE_VAL;
}

/* "obstacle 2 (box, line 14)", or "obstacle 2" without its line */
static void obstacle_name(char* buf, size_t sz, const tdcr_scene* sc, int i) {
  if (sc && i >= 0 && i < sc->n_obstacle && sc->obstacle[i].line > 0) {
    snprintf(buf, sz, "obstacle %d (%s, line %d)", i + 1,
             paths_obstacle_kind_str(sc->obstacle[i].kind), sc->obstacle[i].line);
  } else {
    snprintf(buf, sz, "obstacle %d", i + 1);
  }
}

static void collision_str(const tdcr_path_check* c, const tdcr_scene* sc, const char* where,
                          char* buf, size_t sz) {
  char first[96], deep[96], margin[64] = "";
  obstacle_name(first, sizeof first, sc, c->index);
  if (sc && sc->clearance > 0)
    snprintf(margin, sizeof margin, " (clearance margin %.3g m)", sc->clearance);
  int n = snprintf(buf, sz, "collision with %s %s: penetration %.3g m at disk %d%s", first, where,
                   c->value, c->disk, margin);
  if (n < 0 || (size_t)n >= sz || c->deepest_index < 0) return;
  obstacle_name(deep, sizeof deep, sc, c->deepest_index);
  snprintf(buf + n, sz - (size_t)n, "; deepest %.3g m on segment %d at %.0f%% (disk %d, %s)",
           c->deepest, c->deepest_segment + 1, 100.0 * c->deepest_at, c->deepest_disk, deep);
}

char* tdcr_path_check_str(const tdcr_path_check* c, const tdcr_scene* sc, char* buf, size_t sz) {
  char where[64] = "";
  if (c->segment == -1) {
    snprintf(where, sizeof where, "at the start state");
  } else if (c->segment >= 0) {
    snprintf(where, sizeof where, "on segment %d at %.0f%%", c->segment + 1, 100.0 * c->at);
  }
  switch (c->verdict) {
    case TDCR_VALID:
      snprintf(buf, sz, "valid (largest locked moment %.3g N*m, smallest clearance %.3g m)",
               c->max_moment, c->min_clearance);
      break;
    case TDCR_INVALID_COLLISION:
      collision_str(c, sc, where, buf, sz);
      break;
    case TDCR_INVALID_HOLDING:
      snprintf(buf, sz, "locked portion %d holds %.4g N*m %s, above the holding moment",
               c->index + 1, c->value, where);
      break;
    case TDCR_INVALID_WORKSPACE:
      snprintf(buf, sz, "tip %.3g m outside the workspace %s", c->value, where);
      break;
    case TDCR_INVALID_JUMP:
      snprintf(buf, sz, "tip jumps %.3g m at the finest step %s (no quasi-static passage)",
               c->value, where);
      break;
    case TDCR_INVALID_NOCONV:
      snprintf(buf, sz, "no equilibrium %s (residual %.3g N*m)", where, c->value);
      break;
  }
  return buf;
}

/* ---------------------------------------------------------------- context */

/* Applied tensions of d's equilibrium (tension minus pretension, >= 0). */
static void paths_applied(const tdcr_robot* r, const tdcr_data* d, double* t) {
  for (int k = 0; k < TDCR_MAX_TENDONS; k++) {
    double x = k < r->n_tendon ? d->tension[k] - r->pretension : 0.0;
    t[k] = x > 0 ? x : 0.0;
  }
}

static tdcr_status bad(char* msg, size_t msg_sz, const char* text) {
  if (msg && msg_sz) snprintf(msg, msg_sz, "%s", text);
  return TDCR_EINVAL;
}

static tdcr_status check_opts(const tdcr_path_opts* o, char* msg, size_t msg_sz) {
  if (!(o->time_s > 0 && isfinite(o->time_s)))
    return bad(msg, msg_sz, "time budget must be finite and > 0 s");
  if (o->max_checks < 0) return bad(msg, msg_sz, "check budget must be 0 (none) or positive");
  if (o->simplify_rounds < 0) return bad(msg, msg_sz, "simplify_rounds must be >= 0");
  if (!(o->res_tension > 0 && isfinite(o->res_tension)) ||
      !(o->res_tip > 0 && isfinite(o->res_tip)))
    return bad(msg, msg_sz, "resolutions must be finite and > 0");
  if (o->max_attempts < 1) return bad(msg, msg_sz, "max_attempts must be >= 1");
  if (o->cache_size < 2) return bad(msg, msg_sz, "cache_size must be >= 2");
  if (o->seed < 1 || o->seed > 4294967295UL)
    return bad(msg, msg_sz, "seed must be in 1..4294967295");
  for (int k = 0; k < TDCR_MAX_TENDONS; k++)
    if (!isfinite(o->tension_max[k])) return bad(msg, msg_sz, "tension_max must be finite");
  return TDCR_OK;
}

tdcr_status paths_ctx_init(paths_ctx* c, const tdcr_robot* r, const tdcr_data* d,
                           const tdcr_scene* sc, const tdcr_step* to, const tdcr_path_opts* o,
                           char* msg, size_t msg_sz) {
  memset(c, 0, sizeof *c);
  c->r = r;
  c->sc = sc;
  if (o) {
    c->o = *o;
  } else {
    tdcr_path_opts_default(&c->o);
  }
  tdcr_status st = check_opts(&c->o, msg, msg_sz);
  if (st) return st;
  c->n_t = r->n_tendon;
  c->to = to;
  c->step = *to;
  memcpy(c->goal, to->tension, sizeof c->goal);
  paths_applied(r, d, c->start);
  double top = 0.0;
  for (int k = 0; k < c->n_t; k++) {
    if (!(c->goal[k] >= 0 && isfinite(c->goal[k])))
      return bad(msg, msg_sz, "step tensions must be finite and >= 0 N");
    top = fmax(top, fmax(c->start[k], c->goal[k]));
  }
  for (int k = 0; k < c->n_t; k++) {
    c->hi[k] = c->o.tension_max[k] > 0 ? c->o.tension_max[k] : fmax(1.0, 1.5 * top);
    if (c->start[k] > c->hi[k] * (1 + 1e-12) || c->goal[k] > c->hi[k] * (1 + 1e-12)) {
      if (msg && msg_sz)
        snprintf(msg, msg_sz, "tendon %d: tension %.4g N is above tension_max %.4g N", k + 1,
                 fmax(c->start[k], c->goal[k]), c->hi[k]);
      return TDCR_EINVAL;
    }
  }
  c->s_span = 1.0;
  if (!(c->tmp = tdcr_state_create(r))) return TDCR_ENOMEM;
  return TDCR_OK;
}

void paths_ctx_release(paths_ctx* c) {
  tdcr_state_destroy(c->tmp);
  c->tmp = NULL;
}

/* ---------------------------------------------------------------- states */

static const double* tip(const tdcr_robot* r, const tdcr_data* d) {
  return d->pos + 3 * r->n_disk;
}

/* Record pen (m) at the fraction of the segment being judged when it is
 * the deepest so far. */
static void deepest(const paths_ctx* c, tdcr_path_check* chk, double pen, int which, int disk) {
  if (chk->deepest_index >= 0 && !(pen > chk->deepest)) return;
  chk->deepest = pen;
  chk->deepest_segment = c->seg;
  chk->deepest_at = c->s_now;
  chk->deepest_index = which;
  chk->deepest_disk = disk;
}

/* Judge a converged equilibrium; statistics go into chk either way. The
 * body collides when it comes closer to an obstacle than the scene's
 * clearance margin (0: when it touches); while probing, a collision is
 * only recorded. */
static tdcr_verdict judge(paths_ctx* c, const tdcr_data* d, tdcr_path_check* chk) {
  const tdcr_robot* r = c->r;
  tdcr_verdict v = TDCR_VALID;
  if (c->sc && c->sc->n_obstacle > 0) {
    int which, disk;
    double cl = tdcr_scene_clearance_at(r, d, c->sc, &which, &disk);
    double pen = c->sc->clearance - cl;
    if (cl < chk->min_clearance) chk->min_clearance = cl;
    if (pen > 0) deepest(c, chk, pen, which, disk);
    if (pen > 0 && !c->probing) {
      v = TDCR_INVALID_COLLISION;
      chk->index = which;
      chk->disk = disk;
      chk->value = pen;
    }
  }
  for (int p = 0; p < d->n_portion; p++) {
    double m = tdcr_norm3(d->portion[p].moment);
    if (m > chk->max_moment) chk->max_moment = m;
    if (v == TDCR_VALID && r->holding_moment > 0 && m > r->holding_moment) {
      v = TDCR_INVALID_HOLDING;
      chk->index = p;
      chk->value = m;
    }
  }
  if (v == TDCR_VALID && c->sc && c->sc->has_workspace) {
    double e[3] = {0, 0, 0};
    for (int k = 0; k < 3; k++) {
      double x = tip(r, d)[k];
      if (x < c->sc->workspace_min[k]) e[k] = c->sc->workspace_min[k] - x;
      if (x > c->sc->workspace_max[k]) e[k] = x - c->sc->workspace_max[k];
    }
    if (tdcr_norm3(e) > 0) {
      v = TDCR_INVALID_WORKSPACE;
      chk->value = tdcr_norm3(e);
    }
  }
  return v;
}

/* One solve at t; on failure chk gets the verdict, tensions and value, and d
 * is restored (tdcr_solve_step restores itself when it does not converge). */
static tdcr_verdict solve_judge(paths_ctx* c, tdcr_data* d, const double* t, tdcr_path_check* chk,
                                int restore) {
  memcpy(c->step.tension, t, sizeof c->step.tension);
  if (restore) tdcr_state_save(d, c->tmp);
  tdcr_status st = tdcr_solve_step(c->r, d, &c->step);
  chk->n_solve++;
  tdcr_verdict v = TDCR_INVALID_NOCONV;
  if (st == TDCR_OK) {
    v = judge(c, d, chk);
  } else {
    chk->value = d->residual;
  }
  if (v != TDCR_VALID) {
    chk->verdict = v;
    memcpy(chk->tension, t, sizeof chk->tension);
    if (st == TDCR_OK && restore) tdcr_state_restore(c->r, d, c->tmp);
  }
  return v;
}

tdcr_verdict paths_solve_at(paths_ctx* c, tdcr_data* d, const double* t, tdcr_path_check* chk) {
  return solve_judge(c, d, t, chk, 1);
}

tdcr_verdict paths_march(paths_ctx* c, tdcr_data* d, const double* a, const double* b,
                         tdcr_path_check* chk, double* at) {
  const tdcr_robot* r = c->r;
  double span = 0.0, t[TDCR_MAX_TENDONS] = {0}, tip0[3];
  for (int k = 0; k < c->n_t; k++) span = fmax(span, fabs(b[k] - a[k]));
  int m = (int)ceil(span / c->o.res_tension - 1e-9);
  double base = 1.0 / (m > 1 ? m : 1), hmin = base / 32, h = base, s = 0.0;
  memcpy(tip0, tip(r, d), sizeof tip0);
  tdcr_verdict v = TDCR_VALID;
  while (s < 1.0) {
    double ss = s + h > 1.0 - 1e-12 ? 1.0 : s + h;
    for (int k = 0; k < c->n_t; k++) t[k] = a[k] + ss * (b[k] - a[k]);
    c->s_now = c->s_from + c->s_span * ss;
    tdcr_path_check trial = *chk;
    int dir[TDCR_MAX_TENDONS];
    memcpy(dir, d->fric_dir, sizeof dir);
    v = solve_judge(c, d, t, &trial, 1);
    int finest = h <= hmin * (1 + 1e-9);
    double jump = 0.0;
    /* A tendon whose tension turns from rising to falling (or back) flips its
     * capstan friction at once in the model, and the equilibrium jumps with
     * it however small the sub-step: that jump is the friction model's, not
     * a missing quasi-static passage, so it is not measured. */
    if (v == TDCR_VALID && memcmp(dir, d->fric_dir, sizeof dir) == 0) {
      double dx[3];
      for (int k = 0; k < 3; k++) dx[k] = tip(r, d)[k] - tip0[k];
      jump = tdcr_norm3(dx);
    }
    if (v == TDCR_VALID && jump > c->o.res_tip) {
      tdcr_state_restore(r, d, c->tmp);
      if (finest) {
        v = trial.verdict = TDCR_INVALID_JUMP;
        trial.value = jump;
        memcpy(trial.tension, t, sizeof trial.tension);
      }
    }
    /* too far or no equilibrium: try a shorter sub-step before giving up,
     * sized from the tip's speed so far (0.9 res_tip / jump, at least a
     * quarter), down to 1/32 of the base sub-step */
    if ((jump > c->o.res_tip || v == TDCR_INVALID_NOCONV) && !finest) {
      chk->n_solve = trial.n_solve;
      h = fmax(hmin, h * (jump > c->o.res_tip ? fmax(0.25, 0.9 * c->o.res_tip / jump) : 0.5));
      continue;
    }
    *chk = trial;
    if (v != TDCR_VALID) break;
    s = ss;
    memcpy(tip0, tip(r, d), sizeof tip0);
    double grow = jump > 0 ? fmin(2.0, 0.9 * c->o.res_tip / jump) : 2.0;
    h = fmin(base, fmax(hmin, h * grow));
  }
  *at = s;
  return v;
}

/* ---------------------------------------------------------------- replay */

static int same(const double* a, const double* b, int n) {
  for (int k = 0; k < n; k++)
    if (fabs(a[k] - b[k]) > 1e-9 * (1.0 + fabs(b[k]))) return 0;
  return 1;
}

/* After a collision on segment seg (-1: at the start state) whose last
 * valid state d holds, at fraction `at`: go on to the segment's end with
 * collisions recorded but not failed, so chk says where the body goes
 * deepest, not only where it first touches. The solves are counted apart
 * (n_probe): the budgets and the outcome of planning do not change. d is
 * left anywhere (the caller restores it). */
static void probe_deepest(paths_ctx* c, tdcr_data* d, const double* w, int n, int seg, double at,
                          tdcr_path_check* chk) {
  tdcr_path_check p = *chk;
  p.n_solve = 0;
  p.verdict = TDCR_VALID;
  c->probing = 1;
  c->seg = seg < 0 ? 0 : seg;
  c->s_now = seg < 0 ? 0.0 : at;
  if (seg < 0) /* the start state collides: judge it again, then its first segment */
    solve_judge(c, d, w, &p, 0);
  if (n >= 2 && p.verdict == TDCR_VALID) {
    const double* a = w + (size_t)c->seg * TDCR_MAX_TENDONS;
    const double* b = a + TDCR_MAX_TENDONS;
    double from[TDCR_MAX_TENDONS] = {0}, reached;
    for (int k = 0; k < c->n_t; k++) from[k] = a[k] + c->s_now * (b[k] - a[k]);
    c->s_from = c->s_now;
    c->s_span = 1.0 - c->s_now;
    paths_march(c, d, from, b, &p, &reached);
  }
  c->probing = 0;
  c->s_from = 0.0;
  c->s_span = 1.0;
  chk->deepest = p.deepest;
  chk->deepest_segment = p.deepest_segment;
  chk->deepest_at = p.deepest_at;
  chk->deepest_index = p.deepest_index;
  chk->deepest_disk = p.deepest_disk;
  chk->n_probe += p.n_solve;
}

/* Replay n waypoints (rows of TDCR_MAX_TENDONS) from d; tips (3n,
 * nullable) get the tip at each. d ends at the last valid state, or after a
 * collision anywhere on its segment. */
static void replay_points(paths_ctx* c, tdcr_data* d, const double* w, int n, double* tips,
                          tdcr_path_check* chk) {
  const tdcr_robot* r = c->r;
  chk->segment = -1;
  c->seg = 0;
  c->s_now = 0.0;
  /* the first waypoint engages the step's lock set at the previous tensions */
  if (paths_solve_at(c, d, w, chk) != TDCR_VALID) {
    if (chk->verdict == TDCR_INVALID_COLLISION) probe_deepest(c, d, w, n, -1, 0.0, chk);
    return;
  }
  if (tips) memcpy(tips, tip(r, d), 3 * sizeof(double));
  for (int i = 0; i + 1 < n; i++) {
    double at;
    chk->segment = i;
    c->seg = i;
    if (paths_march(c, d, w + (size_t)i * TDCR_MAX_TENDONS, w + (size_t)(i + 1) * TDCR_MAX_TENDONS,
                    chk, &at) != TDCR_VALID) {
      chk->at = at;
      if (chk->verdict == TDCR_INVALID_COLLISION) probe_deepest(c, d, w, n, i, at, chk);
      return;
    }
    if (tips) memcpy(tips + 3 * (i + 1), tip(r, d), 3 * sizeof(double));
  }
  chk->segment = n - 2;
  chk->at = 1.0;
}

/* Replay from d; d is restored unless the path is valid. */
static tdcr_status replay(paths_ctx* c, tdcr_data* d, const double* w, int n, double* tips,
                          tdcr_path_check* chk) {
  tdcr_state* before = tdcr_state_create(c->r);
  if (!before) return TDCR_ENOMEM;
  tdcr_state_save(d, before);
  paths_check_init(chk);
  replay_points(c, d, w, n, tips, chk);
  if (chk->verdict != TDCR_VALID) tdcr_state_restore(c->r, d, before);
  tdcr_state_destroy(before);
  return TDCR_OK;
}

tdcr_status tdcr_path_replay(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc,
                             const tdcr_step* to, const tdcr_path_opts* o, tdcr_path* path,
                             tdcr_path_check* chk) {
  paths_ctx c;
  paths_check_init(chk);
  tdcr_status st = paths_ctx_init(&c, r, d, sc, to, o, d->errmsg, sizeof d->errmsg);
  if (st == TDCR_OK && path->n_point < 2) {
    st = bad(d->errmsg, sizeof d->errmsg, "a path has at least two waypoints");
  }
  for (int i = 0; st == TDCR_OK && i < path->n_point; i++)
    for (int k = 0; k < c.n_t; k++) {
      double x = path->tension[(size_t)i * TDCR_MAX_TENDONS + k];
      if (!(x >= 0 && isfinite(x)))
        st = bad(d->errmsg, sizeof d->errmsg,
                 "path tensions must "
                 "be finite and >= 0");
    }
  if (st == TDCR_OK && !same(path->tension, c.start, c.n_t))
    st = bad(d->errmsg, sizeof d->errmsg, "the path does not start at the current tensions");
  if (st == TDCR_OK &&
      !same(path->tension + (size_t)(path->n_point - 1) * TDCR_MAX_TENDONS, c.goal, c.n_t))
    st = bad(d->errmsg, sizeof d->errmsg, "the path does not end at the step's tensions");
  if (st == TDCR_OK) st = replay(&c, d, path->tension, path->n_point, path->tip, chk);
  paths_ctx_release(&c);
  return st;
}

tdcr_status tdcr_path_straight(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc,
                               const tdcr_step* to, const tdcr_path_opts* o, tdcr_path_check* chk) {
  paths_ctx c;
  paths_check_init(chk);
  tdcr_status st = paths_ctx_init(&c, r, d, sc, to, o, d->errmsg, sizeof d->errmsg);
  if (st == TDCR_OK) {
    double w[2 * TDCR_MAX_TENDONS];
    memcpy(w, c.start, sizeof c.start);
    memcpy(w + TDCR_MAX_TENDONS, c.goal, sizeof c.goal);
    st = replay(&c, d, w, 2, NULL, chk);
  }
  paths_ctx_release(&c);
  return st;
}
