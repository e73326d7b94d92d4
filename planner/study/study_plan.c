/* study_plan.c: the work list of a study and one plan of it.
 *
 * Plan `index` is (design * n_target + target) * n_objective + objective.
 * Its goal is the target's (terms, tolerances, gravity, loads) with the
 * study's stiffness, limits and search settings, the design's mechanisms,
 * and its own seed: splitmix64 of the study seed and the three indices, so
 * no plan depends on which plans ran before it or beside it. The objective
 * range runs the min_cmi and the max_cmi plan of the same target (with the
 * seed of its index) as one search with the planner's objective range
 * and reports the ratio of their measures (run_range).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "study_internal.h"
#include "tdcr_clock.h"

static const char* const OBJ_NAMES[] = {"none", "min_cmi", "max_cmi", "range"};

const char* tdcr_study_objective_name(tdcr_study_objective o) {
  return (unsigned)o < 4 ? OBJ_NAMES[o] : "none";
}

int tdcr_study_objective_parse(const char* name, tdcr_study_objective* o) {
  for (int i = 0; i < 4; i++)
    if (strcmp(name, OBJ_NAMES[i]) == 0) {
      *o = (tdcr_study_objective)i;
      return 0;
    }
  return -1;
}

void tdcr_study_split(const tdcr_study* s, long index, int* design, int* target, int* objective) {
  *objective = (int)(index % s->n_objective);
  index /= s->n_objective;
  *target = (int)(index % s->n_target);
  *design = (int)(index / s->n_target);
}

/* salt tells the two plans of a range apart */
static unsigned long plan_seed(const tdcr_study* s, int design, int target, int objective,
                               uint64_t salt) {
  uint64_t h = study_mix((uint64_t)s->seed);
  h = study_mix(h ^ (uint64_t)design);
  h = study_mix(h ^ (uint64_t)target);
  h = study_mix(h ^ ((uint64_t)objective | salt << 8));
  unsigned long v = (unsigned long)(h & 0xFFFFFFFFull);
  return v ? v : 1; /* 1..2^32-1, as the planner's goal seed and OMPL want */
}

unsigned long tdcr_study_seed(const tdcr_study* s, int design, int target, int objective) {
  return plan_seed(s, design, target, objective, 0);
}

char* tdcr_study_design_str(const tdcr_study_design* d, char* buf, size_t sz) {
  size_t n = (size_t)snprintf(buf, sz, "[");
  for (int i = 0; i < d->n_lock && n < sz; i++)
    n += (size_t)snprintf(buf + n, sz - n, "%s%d", i ? ", " : "", d->lock[i]);
  if (n < sz) snprintf(buf + n, sz - n, "]");
  return buf;
}

/* The goal of one plan (a shallow copy of the target's: its strings and
 * scene stay the target's, read only). */
static tdcr_status plan_goal(const tdcr_study* s, const tdcr_study_design* de,
                             const tdcr_goal* target, tdcr_objective obj, unsigned long seed,
                             tdcr_goal* g, char* err, size_t err_sz) {
  *g = *target;
  g->objective = obj;
  g->measure = s->measure;
  g->cmi_min = 0.0;
  g->cmi_max = HUGE_VAL;
  g->n_mechanism = 0; /* all of the design's */
  g->max_steps = s->max_steps;
  g->allow_release = 0;
  g->n_tension_max = 0; /* 2 tau_quarter unless the study says */
  if (s->tension_max > 0.0) {
    for (int t = 0; t < de->robot->n_tendon; t++) g->tension_max[t] = s->tension_max;
    g->n_tension_max = de->robot->n_tendon;
  }
  g->seed = seed;
  g->time_limit_s = s->time_limit_s;
  g->beam_width = s->beam_width;
  g->refine = s->refine;
  g->max_solves = s->max_solves;
  return tdcr_goal_check(g, de->robot, err, err_sz);
}

static void clear(tdcr_study_result* res) {
  res->status = TDCR_OK;
  res->reason[0] = '\0';
  res->reached = 0;
  res->worst = res->disk_error = res->cmi6 = res->cmi3 = (double)NAN;
  res->cmi_low = res->cmi_high = res->range = (double)NAN;
  res->structure[0] = '\0';
  res->steps = 0;
  res->solves = 0;
  res->stopped_by = NULL;
  res->time_s = 0.0;
}

/* The fields of a row from plan p's alternative a (its shape and CMIs),
 * and the plan's solves and stop. */
static void row_of(const tdcr_goal* g, const tdcr_plan* p, const tdcr_plan_alt* a,
                   tdcr_study_result* res) {
  res->worst = a->worst;
  res->disk_error = g->n_disk ? a->disk_error : (double)NAN;
  res->cmi6 = a->cmi.cmi6_si;
  res->cmi3 = a->cmi.cmi3_si;
  tdcr_plan_structure_str(a, res->structure, sizeof res->structure);
  res->steps = a->n_step;
  res->solves = p->n_solve;
  res->stopped_by = p->stopped_by;
  if (p->stopped_by) snprintf(res->reason, sizeof res->reason, "stopped by %s", p->stopped_by);
}

/* One tdcr_plan_run into res (the fields of a single-objective row). */
static void run_one(const tdcr_study* s, const tdcr_study_design* de, const tdcr_goal* target,
                    tdcr_objective obj, unsigned long seed, const tdcr_plan_opts* po,
                    tdcr_study_result* res, double* measure) {
  tdcr_goal g;
  tdcr_plan* p = NULL;
  *measure = (double)NAN;
  res->status = plan_goal(s, de, target, obj, seed, &g, res->reason, sizeof res->reason);
  if (res->status) return;
  res->status = tdcr_plan_run(de->robot, &g, po, &p, res->reason, sizeof res->reason);
  if (res->status) return;
  const tdcr_plan_alt* a = &p->alt[0];
  res->reached = p->reached;
  row_of(&g, p, a, res);
  *measure = a->measure;
  tdcr_plan_destroy(p);
}

/* range: the stiffest and the most compliant plan of the same target, one
 * row, from one search with the planner's objective range (its passes:
 * none, then min_cmi, then max_cmi, each with its polishing; the structure
 * search and the baseline pass are shared instead of made twice). It has
 * the budget of the two plans it stands for (twice the solves and the
 * time). The row's shape fields are the stiffest reached plan's (alt[0]
 * when none reached); range_low and range_high are the measures of the
 * stiffest and the most compliant reached alternatives. */
static void run_range(const tdcr_study* s, const tdcr_study_design* de, const tdcr_goal* target,
                      int di, int ti, int oi, const tdcr_plan_opts* po, tdcr_study_result* res) {
  tdcr_goal g;
  tdcr_plan* p = NULL;
  res->status = plan_goal(s, de, target, TDCR_OBJECTIVE_RANGE, plan_seed(s, di, ti, oi, 1), &g,
                          res->reason, sizeof res->reason);
  if (res->status) return;
  g.max_solves = 2 * s->max_solves;
  g.time_limit_s = 2.0 * s->time_limit_s;
  res->status = tdcr_plan_run(de->robot, &g, po, &p, res->reason, sizeof res->reason);
  if (res->status) return;
  int lo = p->range_min, hi = p->range_max;
  const tdcr_plan_alt* a = &p->alt[lo >= 0 ? lo : 0];
  res->reached = lo >= 0 && hi >= 0;
  row_of(&g, p, a, res);
  if (res->reached) {
    res->cmi_low = p->alt[lo].measure;
    res->cmi_high = p->alt[hi].measure;
    if (res->cmi_low > 0.0) res->range = res->cmi_high / res->cmi_low;
    size_t n = strlen(res->structure);
    snprintf(res->structure + n, sizeof res->structure - n, " | ");
    n = strlen(res->structure);
    tdcr_plan_structure_str(&p->alt[hi], res->structure + n, sizeof res->structure - n);
  }
  tdcr_plan_destroy(p);
}

void tdcr_study_plan(const tdcr_study* s, long index, const tdcr_solve_opts* solve,
                     tdcr_study_result* res) {
  double t0 = tdcr_clock_s();
  int di, ti, oi;
  tdcr_study_split(s, index, &di, &ti, &oi);
  res->index = index;
  res->design = di;
  res->target = ti;
  res->objective = oi;
  clear(res);
  tdcr_plan_opts po;
  tdcr_plan_opts_default(&po);
  if (solve) po.solve = *solve;
  po.stopped_by = &res->stopped_by; /* failures too: a row the time limit emptied runs again */
  /* the design's robot and the target, made now (study_lazy.c) */
  tdcr_study_design design;
  tdcr_study_design* de = &design;
  tdcr_study_design_at(s, di, de);
  de->robot = tdcr_study_design_robot(s, di);
  const tdcr_study_target* tt = tdcr_study_target_at(s, ti, res->reason, sizeof res->reason);
  if (!de->robot || !tt) {
    res->status = !de->robot ? TDCR_ENOMEM : TDCR_ENOCONV;
    if (!de->robot) snprintf(res->reason, sizeof res->reason, "out of memory");
    tdcr_robot_destroy(de->robot);
    res->time_s = tdcr_clock_s() - t0;
    return;
  }
  const tdcr_goal* target = tt->goal;
  tdcr_study_objective o = s->objective[oi];
  double m;
  if (o == TDCR_STUDY_RANGE) {
    run_range(s, de, target, di, ti, oi, &po, res);
  } else {
    tdcr_objective po_obj = o == TDCR_STUDY_MIN_CMI   ? TDCR_OBJECTIVE_MIN_CMI
                            : o == TDCR_STUDY_MAX_CMI ? TDCR_OBJECTIVE_MAX_CMI
                                                      : TDCR_OBJECTIVE_NONE;
    run_one(s, de, target, po_obj, tdcr_study_seed(s, di, ti, oi), &po, res, &m);
  }
  tdcr_robot_destroy(de->robot);
  res->time_s = tdcr_clock_s() - t0;
}
