/* structure.c: lock-sequence structures and the beam search over them.
 *
 * A structure is the lock set of every step. The locking rules (CONVENTIONS
 * and paper II): step 1 engages exactly one mechanism; every later step
 * engages at least the locks of the previous one plus one or two new ones
 * (new locks engage at the previous equilibrium, so adding several at once
 * freezes them with the same shape), and with allow_release it may also
 * release one lock (the two portions merge). A step that keeps its lock set
 * only changes tensions, which the next step's tensions override, so it is
 * never generated. Two structures that lock the same portions at every step
 * give the model the same equilibria (a lone lock holds no portion), so only
 * one of them is kept: step 1 locks a disk that step 2 keeps, the base if
 * it can, else the tip, so that the reversed-order form of paper VI-B
 * ({0}, {0, a}, ... or {n}, {a, n}, ...) appears whenever it exists.
 *
 * Search: beam over depth (number of steps). Every child is scored with the
 * surrogate fit of its tensions (warm-started from its parent's), which
 * costs no model solve; the best beam_width children of each depth are
 * expanded. All scored structures are then ranked for refinement on the full
 * model: first the ones whose surrogate fit reaches the target (with slack,
 * as the surrogate ignores gravity and friction), ordered for a stiffness
 * objective by the backbone length left unlocked (paper VI-C: compliance
 * grows with it) and without one by simplicity (fewer steps, fewer locks),
 * then the rest by surrogate error.
 */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "search_internal.h"

#define MAX_ADD 2        /* new locks per step */
#define SURROGATE_OK 2.5 /* surrogate worst term norm still worth refining first */

void planner_make_steps(const tdcr_robot* r, const tdcr_goal* g, const planner_structure* s,
                        const double* tau, tdcr_step* steps) {
  int nt = r->n_tendon;
  for (int i = 0; i < s->n_step; i++) {
    tdcr_step* st = &steps[i];
    memset(st, 0, sizeof *st);
    st->n_lock = s->n_lock[i];
    memcpy(st->lock, s->lock[i], (size_t)s->n_lock[i] * sizeof(int));
    for (int k = 0; k < nt; k++) st->tension[k] = tau[i * nt + k];
    memcpy(st->gravity, g->gravity, sizeof st->gravity);
    if (i == s->n_step - 1) {
      st->n_load = g->n_load;
      memcpy(st->load, g->load, (size_t)g->n_load * sizeof(tdcr_load));
    }
  }
}

void planner_structure_of(const tdcr_step* steps, int n_step, planner_structure* s) {
  memset(s, 0, sizeof *s);
  s->n_step = n_step;
  for (int i = 0; i < n_step; i++) {
    s->n_lock[i] = steps[i].n_lock;
    memcpy(s->lock[i], steps[i].lock, (size_t)steps[i].n_lock * sizeof(int));
  }
}

double planner_free_length(const tdcr_robot* r, const planner_structure* s) {
  int k = s->n_step - 1, m = s->n_lock[k];
  if (m < 2) return r->length;
  return (s->lock[k][0] + (r->n_disk - s->lock[k][m - 1])) * r->seg_length;
}

int planner_whole_locked(const tdcr_robot* r, const planner_structure* s) {
  int k = s->n_step - 1, m = s->n_lock[k];
  return m >= 2 && s->lock[k][0] == 0 && s->lock[k][m - 1] == r->n_disk;
}

int planner_structure_same(const planner_structure* a, const planner_structure* b) {
  if (a->n_step != b->n_step) return 0;
  for (int i = 0; i < a->n_step; i++) {
    if (a->n_lock[i] < 2 && b->n_lock[i] < 2) continue;
    if (a->n_lock[i] != b->n_lock[i]) return 0;
    if (memcmp(a->lock[i], b->lock[i], (size_t)a->n_lock[i] * sizeof(int)) != 0) return 0;
  }
  return 1;
}

char* tdcr_plan_structure_str(const tdcr_plan_alt* a, char* buf, size_t sz) {
  size_t n = 0;
  if (sz == 0) return buf;
  buf[0] = '\0';
  for (int i = 0; i < a->n_step && n < sz; i++) {
    n += (size_t)snprintf(buf + n, sz - n, "%s{", i ? " -> " : "");
    for (int j = 0; j < a->step[i].n_lock && n < sz; j++)
      n += (size_t)snprintf(buf + n, sz - n, "%s%d", j ? "," : "", a->step[i].lock[j]);
    if (n < sz) n += (size_t)snprintf(buf + n, sz - n, "}");
  }
  return buf;
}

/* ------------------------------------------------------------ search */

typedef struct pool {
  planner_candidate* c;
  int n, cap;
} pool;

static int has(const int* v, int n, int x) {
  for (int i = 0; i < n; i++)
    if (v[i] == x) return 1;
  return 0;
}

/* step 1's disk for a structure whose step 2 locks set S (see the top) */
static int first_lock(const tdcr_robot* r, const int* S, int n) {
  if (has(S, n, 0)) return 0;
  if (has(S, n, r->n_disk)) return r->n_disk;
  return S[0];
}

static int seen(const pool* p, const planner_structure* st) {
  for (int i = 0; i < p->n; i++)
    if (planner_structure_same(&p->c[i].st, st)) return 1;
  return 0;
}

static planner_candidate* push(pool* p) {
  if (p->n == p->cap) {
    int cap = p->cap ? 2 * p->cap : 64;
    planner_candidate* c = realloc(p->c, (size_t)cap * sizeof *c);
    if (!c) return NULL;
    p->c = c;
    p->cap = cap;
  }
  return &p->c[p->n++];
}

typedef struct search_ctx {
  const tdcr_robot* r;
  const tdcr_goal* g;
  planner_surrogate* sur;
  tdcr_rng* rng;
  pool all;
} search_ctx;

/* Score the child of parent (NULL: the one-step root) that locks S next. */
static tdcr_status add_child(search_ctx* c, const planner_candidate* parent, const int* S, int n_S,
                             int n_random) {
  planner_structure st;
  int nt = c->r->n_tendon;
  double tau[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS] = {0};
  if (parent) {
    st = parent->st;
    memcpy(tau, parent->tau, (size_t)(st.n_step * nt) * sizeof(double));
    memcpy(tau + st.n_step * nt, parent->tau + (st.n_step - 1) * nt, (size_t)nt * sizeof(double));
    if (st.n_step == 1) st.lock[0][0] = first_lock(c->r, S, n_S);
  } else {
    memset(&st, 0, sizeof st);
  }
  int k = st.n_step++;
  st.n_lock[k] = n_S;
  memcpy(st.lock[k], S, (size_t)n_S * sizeof(int));
  tdcr_sort_ints(st.lock[k], n_S);
  if (seen(&c->all, &st)) return TDCR_OK;
  planner_candidate* cand = push(&c->all);
  if (!cand) return TDCR_ENOMEM;
  cand->st = st;
  memcpy(cand->tau, tau, sizeof cand->tau);
  cand->score = planner_surrogate_fit(c->sur, &st, cand->tau, n_random, c->rng, &cand->worst);
  cand->free_len = planner_free_length(c->r, &st);
  return TDCR_OK;
}

/* Every allowed next lock set of parent (see the top), scored. At step 2
 * the set is any 2..MAX_ADD+1 mechanisms (step 1's disk is chosen from it);
 * later it is the previous set, or with allow_release the previous set
 * minus one lock, plus up to MAX_ADD new mechanisms, with at least two
 * locks and not the previous set itself. */
static tdcr_status expand(search_ctx* c, const planner_candidate* parent) {
  const tdcr_goal* g = c->g;
  const planner_structure* ps = &parent->st;
  int k = ps->n_step - 1, nP = ps->n_lock[k], first = ps->n_step == 1;
  const int* P = ps->lock[k];
  int out[TDCR_MAX_LOCKS], n_out = 0;
  for (int i = 0; i < g->n_mechanism; i++)
    if (first || !has(P, nP, g->mechanism[i])) out[n_out++] = g->mechanism[i];
  int n_drop = (!first && g->allow_release) ? nP : 0, max_add = first ? MAX_ADD + 1 : MAX_ADD;
  for (int drop = -1; drop < n_drop; drop++) {
    int base[TDCR_MAX_LOCKS], nb = 0;
    for (int i = 0; !first && i < nP; i++)
      if (i != drop) base[nb++] = P[i];
    for (int n_add = 0; n_add <= max_add && n_add <= n_out; n_add++) {
      int idx[MAX_ADD + 1];
      for (int i = 0; i < n_add; i++) idx[i] = i;
      for (;;) { /* every n_add-combination of out, in lexicographic order */
        int S[TDCR_MAX_LOCKS], nS = nb;
        memcpy(S, base, (size_t)nb * sizeof(int));
        for (int i = 0; i < n_add; i++) S[nS++] = out[idx[i]];
        if (nS >= 2 && (n_add > 0 || drop >= 0)) {
          /* a child's warm start is its parent's fit; step 2 also gets a random start */
          tdcr_status st = add_child(c, parent, S, nS, first ? 1 : 0);
          if (st) return st;
        }
        int i = n_add - 1;
        while (i >= 0 && idx[i] == n_out - n_add + i) i--;
        if (i < 0) break;
        idx[i]++;
        for (int j = i + 1; j < n_add; j++) idx[j] = idx[j - 1] + 1;
      }
    }
  }
  return TDCR_OK;
}

/* Sort keys of a candidate: refinement order (see the top), or the
 * surrogate score alone; ties keep the search order, so sorting is
 * deterministic whatever qsort does. */
typedef struct ranked {
  planner_candidate c;
  double key[4];
  int order;
} ranked;

static void rank_keys(const tdcr_goal* g, int by_score_only, ranked* t) {
  const planner_candidate* a = &t->c;
  memset(t->key, 0, sizeof t->key);
  t->key[3] = a->score;
  if (by_score_only) return;
  t->key[0] = a->worst <= SURROGATE_OK ? 0.0 : 1.0;
  if (t->key[0] == 0.0 && g->objective != TDCR_OBJECTIVE_NONE) {
    /* stiffer first for min_cmi: less free length, more locks */
    double s = g->objective == TDCR_OBJECTIVE_MAX_CMI ? -1.0 : 1.0;
    t->key[1] = s * a->free_len;
    t->key[2] = -s * a->st.n_lock[a->st.n_step - 1];
  } else if (t->key[0] == 0.0) {
    /* no stiffness wish: the simplest plan first (fewer steps, fewer locks) */
    t->key[1] = a->st.n_step;
    t->key[2] = a->st.n_lock[a->st.n_step - 1];
  }
}

static int by_keys(const void* x, const void* y) {
  const ranked *a = x, *b = y;
  for (int i = 0; i < 4; i++)
    if (fabs(a->key[i] - b->key[i]) > 1e-12 * (1.0 + fabs(a->key[i])))
      return a->key[i] < b->key[i] ? -1 : 1;
  return a->order - b->order;
}

static tdcr_status sort_candidates(const tdcr_goal* g, planner_candidate* c, int n,
                                   int by_score_only) {
  if (n < 2) return TDCR_OK;
  ranked* t = malloc((size_t)n * sizeof *t);
  if (!t) return TDCR_ENOMEM;
  for (int i = 0; i < n; i++) {
    t[i].c = c[i];
    t[i].order = i;
    rank_keys(g, by_score_only, &t[i]);
  }
  qsort(t, (size_t)n, sizeof *t, by_keys);
  for (int i = 0; i < n; i++) c[i] = t[i].c;
  free(t);
  return TDCR_OK;
}

/* best_worst stays unset: surrogate errors are not the model's */
static int report(planner_runner* run, int done, int total) {
  if (!run->progress) return 0;
  tdcr_plan_progress p = {"structures", done, total, run->n_solve, tdcr_clock_s() - run->t_start,
                          HUGE_VAL,     0};
  if (run->progress(run->user, &p)) {
    run->stopped = 1;
    run->stopped_by = "callback";
  }
  return run->stopped;
}

tdcr_status planner_rank_candidates(const tdcr_goal* g, planner_candidate* c, int n) {
  return sort_candidates(g, c, n, 0);
}

tdcr_status planner_search_structures(const tdcr_robot* r, const tdcr_goal* g,
                                      planner_surrogate* sur, tdcr_rng* rng, planner_runner* run,
                                      planner_candidate** out, int* n_out) {
  search_ctx c = {r, g, sur, rng, {NULL, 0, 0}};
  tdcr_status st = TDCR_OK;
  int root[1] = {first_lock(r, g->mechanism, g->n_mechanism)};
  int lo = 0; /* candidates of the current depth are c.all.c[lo .. c.all.n) */
  if ((st = add_child(&c, NULL, root, 1, 2))) goto fail;
  for (int depth = 2; depth <= g->max_steps; depth++) {
    /* the oracle (search.exhaustive) expands every structure of every depth */
    int width = g->exhaustive ? INT_MAX : g->beam_width;
    int hi = c.all.n, n_beam = hi - lo < width ? hi - lo : width;
    if ((st = sort_candidates(g, c.all.c + lo, hi - lo, 1))) goto fail;
    for (int b = 0; b < n_beam; b++) {
      planner_candidate parent = c.all.c[lo + b]; /* copy: push may move the pool */
      if ((st = expand(&c, &parent))) goto fail;
      if (report(run, b + 1, n_beam) || planner_budget_out(run)) break;
    }
    if (run->stopped || c.all.n == hi) break;
    lo = hi;
  }
  if ((st = sort_candidates(g, c.all.c, c.all.n, 0))) goto fail;
  *out = c.all.c;
  *n_out = c.all.n;
  return TDCR_OK;
fail:
  free(c.all.c);
  return st;
}

/* ---------------------------------------------------------------- size */

static double choose(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double c = 1.0;
  for (int i = 1; i <= k; i++) c = c * (n - k + i) / i;
  return c;
}

/* Children of a parent whose last set has s of the m mechanisms, by the
 * size of their set (expand's rules): keep it and add 1..MAX_ADD, or with
 * release drop one of its s and add 0..MAX_ADD, never fewer than two. */
static void children_by_size(int m, int s, int release, double* out /* (m + 1) */) {
  for (int k = 0; k <= m; k++) out[k] = 0.0;
  for (int a = 1; a <= MAX_ADD && s + a <= m; a++) out[s + a] += choose(m - s, a);
  for (int a = 0; release && a <= MAX_ADD && s - 1 + a <= m; a++)
    if (s - 1 + a >= 2) out[s - 1 + a] += s * choose(m - s, a);
}

/* Structures of each depth counted by the size of their last set: a child
 * extends one parent, so distinct parents give distinct children and the
 * count is exact; the beam expands at most beam_width parents per depth. */
void tdcr_plan_estimate(const tdcr_robot* r, const tdcr_goal* g, tdcr_plan_size* out) {
  (void)r;
  int m = g->n_mechanism;
  double by[TDCR_MAX_LOCKS + 1] = {0}, next[TDCR_MAX_LOCKS + 1], kids[TDCR_MAX_LOCKS + 1];
  double total = 1.0; /* the one-step root */
  /* step 2: any 2..MAX_ADD+1 of the mechanisms (step 1's disk is one of them) */
  for (int k = 2; k <= MAX_ADD + 1 && k <= m; k++) by[k] = choose(m, k);
  for (int depth = 2; depth <= g->max_steps; depth++) {
    double n = 0.0, most = 0.0; /* structures of this depth; children of the richest parent */
    for (int k = 0; k <= m; k++) n += by[k];
    total += n;
    if (depth == g->max_steps || n == 0.0) break;
    memset(next, 0, sizeof next);
    for (int s = 2; s <= m; s++) {
      if (by[s] == 0.0) continue;
      children_by_size(m, s, g->allow_release, kids);
      double c = 0.0;
      for (int k = 0; k <= m; k++) {
        next[k] += by[s] * kids[k];
        c += kids[k];
      }
      if (c > most) most = c;
    }
    memcpy(by, next, sizeof by);
    double all = 0.0;
    for (int k = 0; k <= m; k++) all += by[k];
    /* the beam: at most beam_width parents, each with at most `most` children */
    double cap = g->exhaustive ? HUGE_VAL : (double)g->beam_width * most;
    if (all > cap)
      for (int k = 0; k <= m; k++) by[k] *= cap / all;
  }
  out->structures = total;
  /* each kept, copied for the refinement order and sorted through a copy;
   * the oracle refines every one into an alternative (and its counterpart),
   * ranked through a copy, the beam only `refine` of them */
  double alts = g->exhaustive ? 2.0 * total : 2.0 * g->refine;
  out->bytes = 3.0 * total * sizeof(planner_candidate) + 2.0 * alts * sizeof(tdcr_plan_alt);
}
