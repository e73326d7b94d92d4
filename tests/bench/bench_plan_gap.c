/* bench_plan_gap.c: how far the planner's default search is from its
 * exhaustive oracle (search: {exhaustive: true}: every structure within the
 * limits, each refined from several starts), and how its time grows with
 * the number of mechanisms.
 *
 * usage: bench_plan_gap gap [N] [SOURCE_DIR] [PROTO:OBJECTIVE]
 *        bench_plan_gap scale [N] [STEPS] [SOURCE_DIR]
 *
 * gap: for each prototype (paper-a, paper-b, their own three mechanisms)
 * and objective (min_cmi, max_cmi; measure cmi6), N random reachable
 * targets (tests/planner/search/plan_fixture.h: 2-3 random steps, gravity on,
 * disks 4, 8, 12, 16 within 2 mm, at most 3 steps). Each target is planned
 * with objective none, the default search and the oracle. Per configuration
 * it prints: reach rate; the ratio of the default's measure to the
 * oracle's, oriented so that 1 is the oracle and > 1 is worse (min:
 * default / oracle; max: oracle / default), its median, p95 and max, and
 * the share of targets within 5 % (a pair of plans both within 10x of
 * their numerical floors counts as equal: neither measure is resolved;
 * their number is printed); how often both chose the same structure
 * (same locked portions at every step); violations of min <= none <= max;
 * and median time and solves of the default and of the oracle. A measure
 * below the numerical floor otherwise counts as the floor (the planner's
 * rule).
 *
 * scale: paper-a with 3, 5, 8 and 12 mechanisms, N targets each from up to
 * STEPS random steps (default 5), planned with at most STEPS steps,
 * objective min_cmi: median wall and CPU time (clock(): robust on a shared
 * machine) and solves per plan. Environment:
 * BENCH_MECH=8 runs that mechanism count alone, BENCH_VERBOSE=1 prints
 * every plan's structures, refinements and solves, BENCH_LOCK_MODEL=elastic
 * gives the robots elastic locks (locks.model: elastic); for gap,
 * BENCH_LOCKS="[0, 4, 8, 12, 16]" moves the prototypes' mechanisms to those
 * disks (targets and limits follow), and BENCH_DUMP=DIR writes the goal of
 * every target outside 5 % to DIR/PROTO-OBJECTIVE-T.yaml.
 *
 * Exit code 0 (correctness belongs to the tests).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "planner/search/plan_fixture.h"
#include "bench_util.h"

/* the robot file with its mechanisms moved to the disks listed */
static tdcr_robot* bench_robot_text(const char* path, const char* locks, char* err, size_t err_sz);

/* BENCH_LOCK_MODEL=elastic: the robot with elastic locks (locks.model) */
static tdcr_robot* bench_robot(const char* path, const char* locks, char* err, size_t err_sz) {
  tdcr_robot* r = bench_robot_text(path, locks, err, err_sz);
  const char* m = getenv("BENCH_LOCK_MODEL");
  if (r && m && strcmp(m, "elastic") == 0) r->lock_model = TDCR_LOCK_ELASTIC;
  return r;
}

static tdcr_robot* bench_robot_text(const char* path, const char* locks, char* err, size_t err_sz) {
  if (!locks) return tdcr_robot_load(path, err, err_sz);
  char text[8192], yaml[8192];
  FILE* f = fopen(path, "r");
  size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
  if (f) fclose(f);
  text[n] = '\0';
  char* at = strstr(text, "disks: [0, 8, 16]");
  if (!at) {
    snprintf(err, err_sz, "robot file: no 'disks: [0, 8, 16]' to replace");
    return NULL;
  }
  snprintf(yaml, sizeof yaml, "%.*sdisks: %s%s", (int)(at - text), text, locks,
           at + strlen("disks: [0, 8, 16]"));
  return tdcr_robot_load_string(yaml, path, err, err_sz);
}

/* the plan of a goal text with its search: line replaced by search */
static tdcr_plan* plan_of(const tdcr_robot* r, const char* yaml, const char* search) {
  char text[8192], err[1024];
  const char* at = strstr(yaml, "search:");
  snprintf(text, sizeof text, "%.*s%s\n", (int)(at - yaml), yaml, search);
  tdcr_goal* g = tdcr_goal_load_string(text, "bench", r, err, sizeof err);
  if (!g) {
    fprintf(stderr, "bench goal: %s\n", err);
    exit(1);
  }
  tdcr_plan* p = NULL;
  if (tdcr_plan_run(r, g, NULL, &p, err, sizeof err)) {
    printf("  plan failed: %s\n", err);
    p = NULL;
  }
  tdcr_goal_destroy(g);
  return p;
}

/* cmi6 of the plan, a value below the floor counting as the floor */
static double measure(const tdcr_plan* p) {
  if (!p || !p->reached) return (double)NAN;
  const tdcr_cmi* c = &p->alt[0].cmi;
  return c->has_floor ? fmax(c->cmi6_si, c->cmi6_floor) : c->cmi6_si;
}

/* 1 if the plan's cmi6 lies within FLOOR_NEAR times its numerical floor
 * (or below it: null in the plan). Two such values count as equal (issue
 * 24): the floor is the rounding noise of the compliance, and a value a few
 * times above it is not resolved either. */
#define FLOOR_NEAR 10.0
static int near_floor(const tdcr_plan* p) {
  if (!p || !p->reached || !p->alt[0].cmi.has_floor) return 0;
  const tdcr_cmi* c = &p->alt[0].cmi;
  /* cmi6_floor is the value with sv6[5] raised to the noise, so the
     distance from the floor is sv6[5] against the noise */
  return c->below_floor6 || c->sv6[5] <= FLOOR_NEAR * c->noise6;
}

/* the locked portions of every step, as text (a lone lock holds none) */
static void portions(const tdcr_plan* p, char* buf, size_t sz) {
  size_t n = (size_t)snprintf(buf, sz, "%d:", p->alt[0].n_step);
  for (int k = 0; k < p->alt[0].n_step && n < sz; k++) {
    const tdcr_step* s = &p->alt[0].step[k];
    if (s->n_lock < 2) continue;
    for (int j = 0; j < s->n_lock && n < sz; j++)
      n += (size_t)snprintf(buf + n, sz - n, "%s%d", j ? "," : "{", s->lock[j]);
    if (n < sz) n += (size_t)snprintf(buf + n, sz - n, "}");
  }
}

/* BENCH_DUMP=DIR: a missed target's goal goes to DIR/PROTO-OBJECTIVE-T.yaml
 * (to re-plan it with lockplan plan --verbose) */
static void dump_goal(const char* proto, const char* objective, int t, const char* yaml) {
  char name[256];
  snprintf(name, sizeof name, "%s-%s-%d.yaml", proto, objective, t);
  FILE* f = bench_dump_open(name);
  if (!f) return;
  fputs(yaml, f);
  fclose(f);
}

static void gap_config(const char* src, const char* proto, const char* objective, int n_target) {
  char path[1024], err[1024], yaml[8192];
  snprintf(path, sizeof path, "%s/configs/robots/%s.yaml", src, proto);
  tdcr_robot* r = bench_robot(path, getenv("BENCH_LOCKS"), err, sizeof err);
  if (!r) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  tdcr_data* d = tdcr_data_create(r);
  fixture_rng g = {0x9E3779B97F4A7C15ull ^ (unsigned long long)(proto[6] * 131 + objective[1])};
  int is_max = strcmp(objective, "max_cmi") == 0;
  double *ratio = calloc((size_t)n_target, sizeof(double)), *t_def = calloc((size_t)n_target, 8),
         *t_orc = calloc((size_t)n_target, 8), *s_def = calloc((size_t)n_target, 8),
         *s_orc = calloc((size_t)n_target, 8);
  int n_ok = 0, reached = 0, oracle_reached = 0, same = 0, within5 = 0, order_bad = 0, n_both = 0,
      floor_ties = 0;
  for (int t = 0; t < n_target; t++) {
    tdcr_step s[TDCR_PLAN_MAX_STEPS];
    while (fixture_random_sequence(r, d, r->lock_disk, r->n_lock, 3, -9.81, 0.6, &g, s) == 0) {
    }
    fixture_goal_yaml(yaml, sizeof yaml, path, r, d, r->lock_disk, r->n_lock, -9.81, 0.002,
                      objective, "cmi6", 3, 1);
    char yn[8192];
    const char* at = strstr(yaml, objective);
    snprintf(yn, sizeof yn, "%.*snone%s", (int)(at - yaml), yaml, at + strlen(objective));
    tdcr_plan* pn = plan_of(r, yn, "search: {seed: 1}");
    tdcr_plan* pd = plan_of(r, yaml, "search: {seed: 1}");
    tdcr_plan* po = plan_of(r, yaml,
                            "search: {seed: 1, exhaustive: true, time_limit_s: 600, "
                            "max_solves: 2000000}");
    if (pd && po) {
      t_def[n_ok] = pd->time_s;
      s_def[n_ok] = (double)pd->n_solve;
      t_orc[n_ok] = po->time_s;
      s_orc[n_ok] = (double)po->n_solve;
      n_ok++;
    }
    reached += pd && pd->reached;
    oracle_reached += po && po->reached;
    double md = measure(pd), mo = measure(po), mn = measure(pn);
    if (isfinite(md) && isfinite(mo)) {
      /* both within 10x of their floors: neither value is resolved, so
         neither plan is stiffer (the planner's tie-break by the floor is not
         a measure) */
      int tie = near_floor(pd) && near_floor(po);
      double q = tie ? 1.0 : is_max ? mo / md : md / mo;
      floor_ties += tie;
      ratio[n_both++] = q;
      within5 += q <= 1.05;
      char a[256], b[256];
      portions(pd, a, sizeof a);
      portions(po, b, sizeof b);
      same += strcmp(a, b) == 0;
      if (q > 1.05) {
        char sa[256], sb[256];
        printf("  %s %s target %d: default %.4g %s, oracle %.4g %s: ratio %.4g\n", proto, objective,
               t, md, tdcr_plan_structure_str(&pd->alt[0], sa, sizeof sa), mo,
               tdcr_plan_structure_str(&po->alt[0], sb, sizeof sb), q);
        dump_goal(proto, objective, t, yaml);
      }
    }
    if (isfinite(md) && isfinite(mn) && (is_max ? md < mn : md > mn)) {
      order_bad++;
      printf("  %s %s target %d: default %.4g worse than none %.4g\n", proto, objective, t, md, mn);
    }
    tdcr_plan_destroy(pn);
    tdcr_plan_destroy(pd);
    tdcr_plan_destroy(po);
  }
  double rmed = bench_quantile(ratio, n_both, 0.5), r95 = bench_quantile(ratio, n_both, 0.95);
  double rmax = bench_quantile(ratio, n_both, 1.0);
  printf(
      "bench_plan_gap: %s %s: reached %d/%d (oracle %d/%d); ratio to the oracle median %.4f, "
      "p95 %.4f, max %.4f; within 5 %%: %d/%d (%.1f %%; both within 10x of the floor, counted as "
      "equal: "
      "%d); same structure %d/%d; worse than none "
      "%d; time median default %.3f s, oracle %.3f s (%.1fx); solves median default %.0f, oracle "
      "%.0f (%.1fx)\n",
      proto, objective, reached, n_target, oracle_reached, n_target, rmed, r95, rmax, within5,
      n_both, n_both ? 100.0 * within5 / n_both : 0.0, floor_ties, same, n_both, order_bad,
      bench_quantile(t_def, n_ok, 0.5), bench_quantile(t_orc, n_ok, 0.5),
      bench_quantile(t_orc, n_ok, 0.5) / bench_quantile(t_def, n_ok, 0.5),
      bench_quantile(s_def, n_ok, 0.5), bench_quantile(s_orc, n_ok, 0.5),
      bench_quantile(s_orc, n_ok, 0.5) / bench_quantile(s_def, n_ok, 0.5));
  fflush(stdout);
  free(ratio);
  free(t_def);
  free(t_orc);
  free(s_def);
  free(s_orc);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

static void scale_config(const char* src, const char* locks, int n_mech, int n_target, int steps) {
  char path[1024], err[1024], yaml[8192];
  const char* only = getenv("BENCH_MECH"); /* e.g. 8: that mechanism count alone */
  if (only && atoi(only) != n_mech) return;
  snprintf(path, sizeof path, "%s/configs/robots/paper-a.yaml", src);
  tdcr_robot* r = bench_robot(path, locks, err, sizeof err);
  if (!r) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  tdcr_data* d = tdcr_data_create(r);
  fixture_rng g = {0x2545F4914F6CDD1Dull ^ (unsigned long long)(n_mech * 7919)};
  double *tm = calloc((size_t)n_target, 8), *sv = calloc((size_t)n_target, 8),
         *cpu = calloc((size_t)n_target, 8);
  int n_ok = 0, reached = 0;
  for (int t = 0; t < n_target; t++) {
    tdcr_step s[TDCR_PLAN_MAX_STEPS];
    while (fixture_random_sequence(r, d, r->lock_disk, r->n_lock, steps, -9.81, 0.6, &g, s) == 0) {
    }
    fixture_goal_yaml(yaml, sizeof yaml, path, r, d, r->lock_disk, r->n_lock, -9.81, 0.002,
                      "min_cmi", "cmi6", steps, 1);
    clock_t c0 = clock();
    tdcr_plan* p = plan_of(r, yaml, "search: {seed: 1, time_limit_s: 3600}");
    cpu[t] = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (p && getenv("BENCH_VERBOSE"))
      printf(
          "  %d mechanisms target %d: %d structures scored, %d refined, %ld solves, %.3f s%s%s\n",
          n_mech, t, p->n_structure, p->n_refined, p->n_solve, p->time_s,
          p->stopped ? ", stopped by " : "", p->stopped ? p->stopped_by : "");
    if (p) {
      tm[n_ok] = p->time_s;
      sv[n_ok++] = (double)p->n_solve;
      reached += p->reached;
    }
    tdcr_plan_destroy(p);
  }
  printf(
      "bench_plan_gap: scale paper-a %2d mechanisms, <= %d steps, min_cmi: reached %d/%d; time "
      "per plan median %.3f s, max %.3f s (CPU median %.3f s); solves per plan median %.0f, "
      "max %.0f\n",
      n_mech, steps, reached, n_target, bench_quantile(tm, n_ok, 0.5),
      bench_quantile(tm, n_ok, 1.0), bench_quantile(cpu, n_target, 0.5),
      bench_quantile(sv, n_ok, 0.5), bench_quantile(sv, n_ok, 1.0));
  fflush(stdout);
  free(tm);
  free(sv);
  free(cpu);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  const char* mode = argc > 1 ? argv[1] : "gap";
  int n = argc > 2 ? atoi(argv[2]) : 50;
  if (n < 1) n = 1;
  if (strcmp(mode, "scale") == 0) {
    int steps = argc > 3 ? atoi(argv[3]) : 5;
    const char* src = argc > 4 ? argv[4] : getenv("TDCR_SOURCE_DIR");
    if (!src) src = ".";
    if (steps < 2 || steps > TDCR_PLAN_MAX_STEPS) steps = 5;
    scale_config(src, "[0, 8, 16]", 3, n, steps);
    scale_config(src, "[0, 4, 8, 12, 16]", 5, n, steps);
    scale_config(src, "[0, 2, 5, 7, 9, 11, 14, 16]", 8, n, steps);
    scale_config(src, "[0, 1, 3, 4, 6, 7, 9, 10, 12, 13, 15, 16]", 12, n, steps);
    return 0;
  }
  const char* src = argc > 3 ? argv[3] : getenv("TDCR_SOURCE_DIR");
  if (!src) src = ".";
  const char* protos[2] = {"paper-a", "paper-b"};
  const char* objs[2] = {"min_cmi", "max_cmi"};
  const char* only = argc > 4 ? argv[4] : NULL; /* e.g. "paper-a:min_cmi" */
  for (int p = 0; p < 2; p++)
    for (int o = 0; o < 2; o++) {
      char name[64];
      snprintf(name, sizeof name, "%s:%s", protos[p], objs[o]);
      if (!only || strcmp(only, name) == 0) gap_config(src, protos[p], objs[o], n);
    }
  return 0;
}
