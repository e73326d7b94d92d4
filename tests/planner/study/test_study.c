/* test_study.c: studies (planner/study_*.c) without running the planner
 * much: the study reader (design enumeration against the binomial count,
 * deduplication, FILE:LINE:COL errors), the work list (index split, seeds
 * that depend only on the indices), sampled targets (deterministic), the CSV rows (exact
 * round trip, quoting), the results file (resume keeps complete rows and
 * drops a partial line, rejects another study's file; the final file is in
 * index order) and the summary's range quantiles on hand-made results.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_study.h"

static char robot_path[1024];

static tdcr_study* load(const char* body, char* err, size_t sz) {
  char yaml[4096];
  snprintf(yaml, sizeof yaml, "robot: %s\n%s", robot_path, body);
  return tdcr_study_load_string(yaml, "inline.yaml", err, sz);
}

static const char* const SAMPLE =
    "targets:\n  sample: {count: 4, seed: 3, shapes: [c, s], terms: [disks, portions],\n"
    "           gravity: [0, 0, -9.81]}\n"
    "objectives: [min_cmi, max_cmi]\n";

static long binomial(int n, int k) {
  long c = 1;
  for (int i = 1; i <= k; i++) c = c * (n - k + i) / i;
  return c;
}

static void test_designs(void) {
  char err[1024] = "", body[2048];
  snprintf(body, sizeof body, "designs: {every: 3}\n%s", SAMPLE);
  tdcr_study* s = load(body, err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  /* every placement of 3 mechanisms on the 17 disks 0..16 */
  CHECK(s->n_design == binomial(17, 3));
  CHECK(s->n_design == 680);
  CHECK(tdcr_study_size(s) == 680L * 4 * 2);
  int ascending = 1, moved = 1;
  /* designs are made from their index (study_lazy.c): in lexicographic
     order, each found back from its mechanisms, each robot with them */
  int prev[3] = {-1, -1, -1}, lex = 1, found = 1;
  for (int d = 0; d < s->n_design; d++) {
    tdcr_study_design dd;
    const tdcr_study_design* de = &dd;
    CHECK(tdcr_study_design_at(s, d, &dd) == TDCR_OK);
    ascending &= de->lock[0] < de->lock[1] && de->lock[1] < de->lock[2];
    int i = 0;
    while (i < 3 && prev[i] == de->lock[i]) i++;
    lex &= d == 0 || (i < 3 && prev[i] < de->lock[i]);
    memcpy(prev, de->lock, sizeof prev);
    found &= tdcr_study_design_find(s, de->lock, 3) == d;
    if (d % 97 == 0) {
      tdcr_robot* r = tdcr_study_design_robot(s, d);
      moved &= r && r->n_lock == 3 && memcmp(r->lock_disk, de->lock, 3 * sizeof(int)) == 0;
      tdcr_robot_destroy(r);
    }
  }
  CHECK(ascending);
  CHECK(lex);
  CHECK(found);
  CHECK(moved);
  tdcr_study_design d0, dl;
  tdcr_study_design_at(s, 0, &d0);
  tdcr_study_design_at(s, 679, &dl);
  CHECK(d0.lock[0] == 0 && d0.lock[2] == 2);
  CHECK(dl.lock[0] == 14 && dl.lock[2] == 16);
  CHECK(tdcr_study_design_at(s, 680, &dl) == TDCR_EINVAL);
  /* the work list: index = (design * n_target + target) * n_objective + objective */
  int d, t, o;
  tdcr_study_split(s, (5L * 4 + 3) * 2 + 1, &d, &t, &o);
  CHECK(d == 5 && t == 3 && o == 1);
  /* seeds: a function of the indices only, distinct for neighbours */
  CHECK(tdcr_study_seed(s, 5, 3, 1) == tdcr_study_seed(s, 5, 3, 1));
  CHECK(tdcr_study_seed(s, 5, 3, 1) != tdcr_study_seed(s, 5, 3, 0));
  CHECK(tdcr_study_seed(s, 5, 3, 1) != tdcr_study_seed(s, 5, 2, 1));
  CHECK(tdcr_study_seed(s, 5, 3, 1) != tdcr_study_seed(s, 4, 3, 1));
  CHECK(tdcr_study_seed(s, 0, 0, 0) >= 1);
  s->limit = 10;
  CHECK(tdcr_study_size(s) == 10);
  tdcr_study_destroy(s);

  /* placements listed twice, and listed and enumerated, count once */
  snprintf(body, sizeof body,
           "designs: {placements: [[0, 8, 16], [0, 8, 16], [0, 1]], every: 2}\n%s", SAMPLE);
  s = load(body, err, sizeof err);
  CHECK(s && s->n_design == 2 + binomial(17, 2) - 1);
  if (s) {
    /* the enumerated ones pass over [0, 1], listed first */
    tdcr_study_design a, b;
    tdcr_study_design_at(s, 1, &a);
    tdcr_study_design_at(s, 2, &b);
    CHECK(a.n_lock == 2 && a.lock[0] == 0 && a.lock[1] == 1);
    CHECK(b.n_lock == 2 && b.lock[0] == 0 && b.lock[1] == 2);
    CHECK(tdcr_study_design_find(s, a.lock, 2) == 1);
    CHECK(tdcr_study_design_find(s, b.lock, 2) == 2);
    int seen = 0;
    for (int k = 2; k < s->n_design; k++) {
      tdcr_study_design x;
      tdcr_study_design_at(s, k, &x);
      seen += x.lock[0] == 0 && x.lock[1] == 1;
    }
    CHECK(seen == 0);
  }
  tdcr_study_destroy(s);
}

/* A study that must fail with a message starting with want. */
static void bad(const char* body, const char* want) {
  char err[1024] = "";
  tdcr_study* s = load(body, err, sizeof err);
  CHECK(s == NULL);
  if (strncmp(err, want, strlen(want)) != 0) {
    fprintf(stderr, "  want \"%s...\", got \"%s\"\n", want, err);
    CHECK(0);
  }
  tdcr_study_destroy(s);
}

static void test_errors(void) {
  /* line 1 is robot:, so the body's first line is line 2 */
  bad("designs: {placements: [[0, 8, 16]]}\nbogus: 1\n",
      "inline.yaml:3:1: unknown top-level key 'bogus'");
  bad("designs: {placements: [[8, 0]]}\ntargets: {sample: {count: 1}}\nobjectives: [none]\n",
      "inline.yaml:2:24: designs.placements[0]: disks must be strictly ascending");
  bad("designs: {placements: [[0, 17]]}\ntargets: {sample: {count: 1}}\nobjectives: [none]\n",
      "inline.yaml:2:");
  bad("designs: {every: 2}\ntargets: {sample: {count: 1}}\nobjectives: [min_cmi, fastest]\n",
      "inline.yaml:4:23: objectives[1]: expected none, min_cmi, max_cmi or range");
  bad("designs: {every: 2}\ntargets: {sample: {count: 1, shapes: [z]}}\nobjectives: [none]\n",
      "inline.yaml:3:");
  bad("targets: {sample: {count: 1}}\nobjectives: [none]\n",
      "inline.yaml:1:1: missing top-level key 'designs'");
  bad("designs: {every: 2}\ntargets: {goals: [no-such-goal.yaml]}\nobjectives: [none]\n",
      "no-such-goal.yaml");
  bad("designs: {every: 2}\ntargets: {sample: {count: 1}}\nobjectives: [none]\n"
      "summary: {mark: [[0, 5, 9]]}\n",
      "inline.yaml:5:18: summary.mark[0]: not one of the study's designs");
}

/* Sampled targets are the same on every load (each from its own seed), with
 * the terms asked for, and bent. */
static void test_sample(void) {
  char err[1024] = "", body[2048];
  snprintf(body, sizeof body, "designs: {placements: [[0, 8, 16], [0, 4, 12]]}\n%s", SAMPLE);
  tdcr_study *a = load(body, err, sizeof err), *b = load(body, err, sizeof err);
  CHECK(a && b);
  if (!a || !b) {
    fprintf(stderr, "%s\n", err);
    tdcr_study_destroy(a);
    tdcr_study_destroy(b);
    return;
  }
  CHECK(a->n_target == 4);
  for (int t = 0; t < a->n_target; t++) {
    const tdcr_study_target *ta = tdcr_study_target_at(a, t, err, sizeof err),
                            *tb = tdcr_study_target_at(b, t, err, sizeof err);
    CHECK(ta && tb);
    if (!ta || !tb) continue;
    const tdcr_goal *ga = ta->goal, *gb = tb->goal;
    CHECK(strcmp(ta->name, tb->name) == 0);
    CHECK(ga->n_disk == 4 && ga->n_portion == 4); /* disks 4..16, stretches of 4 */
    CHECK(memcmp(ga->disk, gb->disk, sizeof ga->disk) == 0);
    CHECK(memcmp(ga->portion, gb->portion, sizeof ga->portion) == 0);
    CHECK(ga->gravity[2] == -9.81);
    /* a sampled shape is bent: the tip is off the straight axis */
    CHECK(hypot(ga->disk[3].position[0], ga->disk[3].position[1]) > 1e-3);
  }
  const char* n0 = tdcr_study_target_at(a, 0, NULL, 0)->name;
  const char* n1 = tdcr_study_target_at(a, 1, NULL, 0)->name;
  CHECK(n0[strlen(n0) - 1] == 'c');
  CHECK(n1[strlen(n1) - 1] == 's');
  tdcr_study_destroy(a);
  tdcr_study_destroy(b);
}

static tdcr_study_result made(const tdcr_study* s, long index, double cmi3, int reached) {
  tdcr_study_result r;
  memset(&r, 0, sizeof r);
  r.index = index;
  tdcr_study_split(s, index, &r.design, &r.target, &r.objective);
  r.status = TDCR_OK;
  r.reached = reached;
  r.worst = 0.25 + index;
  r.disk_error = 1e-3 / 3.0;
  r.cmi6 = 1e-9 * index;
  r.cmi3 = cmi3;
  r.cmi_low = r.cmi_high = r.range = (double)NAN;
  snprintf(r.structure, sizeof r.structure, "{0} -> {0,8}");
  snprintf(r.reason, sizeof r.reason, "a \"quoted\", reason\nwith a newline");
  r.steps = 2;
  r.solves = 100 + index;
  r.time_s = 0.125;
  return r;
}

static void test_csv(const tdcr_study* s) {
  char row[2048], again[2048];
  tdcr_study_result r = made(s, 3, 1.0 / 7.0, 1), p;
  r.stopped_by = "time_limit";
  CHECK(tdcr_study_csv_row(s, &r, row, sizeof row) > 0);
  CHECK(row[strlen(row) - 1] == '\n');
  CHECK(tdcr_study_csv_parse(row, &p) == 0);
  CHECK(p.index == 3 && p.design == r.design && p.target == r.target);
  CHECK(p.cmi3 == r.cmi3 && p.worst == r.worst && p.disk_error == r.disk_error); /* exact */
  CHECK(isnan(p.range));
  CHECK(strcmp(p.structure, r.structure) == 0);
  CHECK(strcmp(p.reason, "a \"quoted\", reason with a newline") == 0);
  CHECK(p.stopped_by && strcmp(p.stopped_by, "time_limit") == 0);
  p.objective = r.objective;
  CHECK(tdcr_study_csv_row(s, &p, again, sizeof again) > 0 && strcmp(row, again) == 0);
  /* a row cut short is not a row */
  row[strlen(row) / 2] = '\0';
  CHECK(tdcr_study_csv_parse(row, &p) != 0);
  /* the header has as many columns as a row */
  int commas = 0;
  for (const char* c = tdcr_study_csv_header(); *c; c++) commas += *c == ',';
  CHECK(commas == 21); /* 22 columns: ..., reason, fingerprint, time_s */
}

static int count_lines(const char* path) {
  FILE* f = fopen(path, "r");
  int n = 0, c;
  while (f && (c = fgetc(f)) != EOF) n += c == '\n';
  if (f) fclose(f);
  return n;
}

static void test_file(const tdcr_study* s) {
  char path[256], part[300], err[1024] = "";
  snprintf(path, sizeof path, "/tmp/test_study_%d.csv", (int)getpid());
  snprintf(part, sizeof part, "%s.part", path);
  long n = tdcr_study_size(s);
  tdcr_study_file* f = tdcr_study_file_open(s, path, 0, NULL, err, sizeof err);
  CHECK(f != NULL);
  if (!f) return;
  /* rows in a scrambled order: 3, 0, 5 */
  long order[3] = {3, 0, 5};
  for (int i = 0; i < 3; i++) {
    tdcr_study_result r = made(s, order[i], 1e-6 * (1 + order[i]), order[i] % 3 != 0);
    CHECK(tdcr_study_file_add(f, &r, err, sizeof err) == TDCR_OK);
  }
  CHECK(tdcr_study_file_finish(f, err, sizeof err) == TDCR_EINVAL); /* rows missing */
  tdcr_study_file_close(f);
  CHECK(count_lines(part) == 4);
  /* a kill in the middle of a row: a partial line at the end */
  FILE* a = fopen(part, "a");
  fputs("7,1,0 8", a);
  fclose(a);
  f = tdcr_study_file_open(s, path, 1, NULL, err, sizeof err);
  CHECK(f && tdcr_study_file_count(f) == 3);
  CHECK(f && tdcr_study_file_done(f, 3) && tdcr_study_file_done(f, 5) &&
        !tdcr_study_file_done(f, 7));
  CHECK(f && tdcr_study_file_result(f, 5)->cmi3 == 1e-6 * 6);
  for (long i = 0; f && i < n; i++) {
    if (tdcr_study_file_done(f, i)) continue;
    tdcr_study_result r = made(s, i, 1e-6 * (1 + i), i % 3 != 0);
    CHECK(tdcr_study_file_add(f, &r, err, sizeof err) == TDCR_OK);
  }
  CHECK(f && tdcr_study_file_finish(f, err, sizeof err) == TDCR_OK);
  CHECK(access(part, F_OK) != 0);
  CHECK(count_lines(path) == n + 1);
  /* in index order */
  FILE* in = fopen(path, "r");
  char line[2048];
  long expect = -1, ordered = 1;
  while (in && fgets(line, sizeof line, in)) {
    if (expect >= 0) ordered &= atol(line) == expect;
    expect++;
  }
  if (in) fclose(in);
  CHECK(ordered);

  /* summary: range = max_cmi cmi3 / min_cmi cmi3 when both reached; with
   * cmi3 = 1e-6 (1 + index) and objectives [min_cmi, max_cmi] the range of
   * target t of design d is (2 + i) / (1 + i), i = 2 (d n_target + t) */
  tdcr_study_design_summary* sum = calloc((size_t)s->n_design, sizeof *sum);
  CHECK(f && tdcr_study_summarize(s, f, sum) == TDCR_OK);
  double r[8];
  int nr = 0;
  for (int t = 0; t < s->n_target; t++) {
    long i = 2L * t; /* design 0 */
    if (i % 3 != 0 && (i + 1) % 3 != 0)
      r[nr++] = (1e-6 * (2.0 + (double)i)) / (1e-6 * (1.0 + (double)i));
  }
  CHECK(nr >= 1);
  CHECK(sum[0].n_range == nr);
  CHECK(sum[0].n_plan == 2 * s->n_target);
  /* nearest-rank median of the sorted ranges */
  for (int x = 1; x < nr; x++)
    for (int y = x; y > 0 && r[y - 1] > r[y]; y--) {
      double tmp = r[y];
      r[y] = r[y - 1];
      r[y - 1] = tmp;
    }
  if (nr) CHECK(sum[0].range_median == r[(int)floor(0.5 * (nr - 1) + 0.5)]);
  CHECK(sum[0].time_median == 0.125);
  free(sum);
  tdcr_study_file_close(f);

  /* a file of another study (another header) is refused */
  FILE* o = fopen(part, "w");
  fputs("index,something,else\n", o);
  fclose(o);
  CHECK(tdcr_study_file_open(s, path, 1, NULL, err, sizeof err) == NULL);
  CHECK(strstr(err, ":1:1: not a study results file") != NULL);
  remove(part);
  remove(path);
}

/* Goal files as targets; and a plan cut short by its clock is a row with its
 * reason, not a missing row. */
static void test_goals_and_timeout(void) {
  char err[1024] = "", body[2048];
  const char* src = getenv("TDCR_SOURCE_DIR");
  snprintf(body, sizeof body,
           "designs: {placements: [[0, 8, 16]]}\n"
           "targets: {goals: [%s/configs/goals/s-shape-stiff.yaml]}\n"
           "objectives: [min_cmi]\nsearch: {time_limit_s: 1e-9}\n",
           src ? src : ".");
  tdcr_study* s = load(body, err, sizeof err);
  CHECK(s != NULL);
  if (!s) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  CHECK(s->n_target == 1 && strcmp(s->target[0].name, "s-shape-stiff.yaml") == 0);
  CHECK(s->target[0].goal->n_disk == 4); /* the goal's disks 4, 8, 12, 16 */
  tdcr_study_result r;
  tdcr_study_plan(s, 0, NULL, &r);
  CHECK(r.index == 0);
  /* either the search stopped before any candidate (no plan) or it returned
   * the best so far; both say the clock stopped it */
  CHECK(strstr(r.reason, "time_limit") != NULL);
  CHECK(r.status == TDCR_ENOPLAN || (r.status == TDCR_OK && r.stopped_by != NULL));
  char row[2048];
  CHECK(tdcr_study_csv_row(s, &r, row, sizeof row) > 0 && strstr(row, "time_limit") != NULL);
  tdcr_study_destroy(s);
}

int main(void) {
  gsl_set_error_handler_off();
  const char* src = getenv("TDCR_SOURCE_DIR");
  snprintf(robot_path, sizeof robot_path, "%s/configs/robots/paper-a.yaml", src ? src : ".");
  test_designs();
  test_errors();
  test_sample();
  test_goals_and_timeout();
  char err[1024] = "", body[2048];
  snprintf(body, sizeof body, "designs: {placements: [[0, 8, 16], [0, 4, 12]]}\n%s", SAMPLE);
  tdcr_study* s = load(body, err, sizeof err);
  CHECK(s != NULL);
  if (s) {
    test_csv(s);
    test_file(s);
  }
  tdcr_study_destroy(s);
  return check_report("test_study");
}
