/* test_input_limits.c: the limits enforced while a YAML file is read
 * (model/yaml_doc.c, model/input_limits.c; issue 23, item 2).
 *
 * Each oversized input is a smaller version of the cases (a
 * sequence of 20,001 steps, 100,000 loads in a step, 20,000 waypoints, 5,000
 * obstacles, a tree beyond its budget, a deadline already past): the error
 * must be the first item past the limit, with its FILE:LINE:COL and key
 * path, and the loader must stop there (the tree budget of 1 MB in the
 * last cases would not hold the whole list).
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "tdcr_clock.h"
#include "tdcr_model.h"
#include "tdcr_yaml.h"

static int has_prefix(const char* err, const char* want) {
  if (strncmp(err, want, strlen(want)) == 0) return 1;
  fprintf(stderr, "  message: %s\n  wanted:  %s...\n", err, want);
  return 0;
}

/* A growing string */
typedef struct buf {
  char* s;
  size_t n, cap;
} buf;

static void put(buf* b, const char* t) {
  size_t k = strlen(t);
  if (b->n + k + 1 > b->cap) {
    b->cap = 2 * (b->n + k + 1);
    b->s = realloc(b->s, b->cap);
    if (!b->s) abort();
  }
  memcpy(b->s + b->n, t, k + 1);
  b->n += k;
}

static const char* ROBOT =
    "robot:\n  length: 0.24\n  disks: 16\n  youngs_modulus: 5.4e10\n  poisson_ratio: 0.3\n"
    "  central_backbone: {radius: 0.0005}\n"
    "  passive_backbones: {radius: 0.0003, pitch_radius: 0.003}\n"
    "  tendons: {pitch_radius: 0.004}\n  locks: {disks: [0, 8, 16]}\n";

/* n steps "  - {lock: [0], tension: [1, 0, 0]}" after "robot: r.yaml\nsteps:\n" */
static char* steps_doc(long n) {
  buf b = {0};
  put(&b, "robot: r.yaml\nsteps:\n");
  for (long k = 0; k < n; k++) put(&b, "  - {lock: [0], tension: [1, 0, 0]}\n");
  return b.s;
}

static void test_steps(const tdcr_robot* r) {
  char err[512] = "";
  char* y = steps_doc(TDCR_DEFAULT_MAX_STEPS + 1);
  /* the first step past the default: line 3 + 10000, column 5 */
  tdcr_sequence* s = tdcr_sequence_load_string(y, "big.yaml", r, err, sizeof err);
  CHECK(s == NULL);
  CHECK(has_prefix(err,
                   "big.yaml:10003:5: steps[10000]: more than 10000 steps (the limit; input "
                   "limit max_steps raises it)"));
  /* exactly at the limit: accepted */
  free(y);
  y = steps_doc(TDCR_DEFAULT_MAX_STEPS);
  s = tdcr_sequence_load_string(y, "big.yaml", r, err, sizeof err);
  CHECK(s != NULL && s->n_step == TDCR_DEFAULT_MAX_STEPS);
  tdcr_sequence_destroy(s);
  free(y);
  /* a raised limit, with the CLI's wording */
  y = steps_doc(40);
  tdcr_input_limits lim;
  tdcr_input_limits_default(&lim);
  lim.max_steps = 25;
  lim.cli = 1;
  FILE* f = fopen("test_input_limits.yaml", "w");
  CHECK(f != NULL);
  if (f) {
    fputs(y, f);
    fclose(f);
  }
  s = tdcr_sequence_load_limited("test_input_limits.yaml", r, &lim, err, sizeof err);
  CHECK(s == NULL);
  CHECK(has_prefix(err,
                   "test_input_limits.yaml:28:5: steps[25]: more than 25 steps (the limit; "
                   "--max-steps raises it)"));
  lim.max_steps = 40;
  s = tdcr_sequence_load_limited("test_input_limits.yaml", r, &lim, err, sizeof err);
  CHECK(s != NULL && s->n_step == 40);
  tdcr_sequence_destroy(s);
  remove("test_input_limits.yaml");
  free(y);
}

static void test_loads_waypoints_obstacles(const tdcr_robot* r) {
  char err[512] = "";
  buf b = {0};
  put(&b, "robot: r.yaml\nsteps:\n  - lock: [0]\n    tension: [1, 0, 0]\n    loads:\n");
  for (int k = 0; k < 100000; k++) put(&b, "      - {disk: 16, force: [0, 0, -0.01]}\n");
  tdcr_sequence* s = tdcr_sequence_load_string(b.s, "loads.yaml", r, err, sizeof err);
  CHECK(s == NULL);
  /* line 6 + 8: the ninth load */
  CHECK(has_prefix(err, "loads.yaml:14:9: steps[0].loads[8]: more than 8 loads in a step"));
  free(b.s);

  b = (buf){0};
  put(&b,
      "robot: r.yaml\nsteps:\n  - {lock: [0], tension: [1, 0, 0]}\n  - lock: [0]\n"
      "    tension: [2, 0, 0]\n    path:\n");
  for (int k = 0; k < 20000; k++) put(&b, "      - {tension: [1.5, 0, 0]}\n");
  s = tdcr_sequence_load_string(b.s, "wp.yaml", r, err, sizeof err);
  CHECK(s == NULL);
  CHECK(has_prefix(err,
                   "wp.yaml:10007:9: steps[1].path[10000]: more than 10000 waypoints in a "
                   "path (the limit; input limit max_waypoints raises it)"));
  free(b.s);

  /* obstacles: in a sequence, and in a scene read from any document */
  b = (buf){0};
  put(&b, "robot: r.yaml\nobstacles:\n");
  for (int k = 0; k < 5000; k++) put(&b, "  - sphere: {center: [0, 0.3, 0.1], radius: 0.001}\n");
  put(&b, "steps:\n  - {lock: [0], tension: [1, 0, 0]}\n");
  s = tdcr_sequence_load_string(b.s, "obs.yaml", r, err, sizeof err);
  CHECK(s == NULL);
  CHECK(has_prefix(err,
                   "obs.yaml:1003:5: obstacles[1000]: more than 1000 obstacles (the limit; "
                   "input limit max_obstacles raises it)"));
  tdcr_ydoc* doc = NULL;
  CHECK(tdcr_ydoc_load_string(b.s, "obs.yaml", &doc, err, sizeof err) == TDCR_EINVAL);
  CHECK(doc == NULL);
  CHECK(has_prefix(err, "obs.yaml:1003:5: obstacles[1000]: more than 1000 obstacles"));
  free(b.s);
}

/* The tree's budget, the bytes read and the deadline, with options of our own. */
static void test_budget(void) {
  char err[512] = "";
  tdcr_ydoc* doc = NULL;
  tdcr_yopts o;
  tdcr_input_limits lim;
  tdcr_input_limits_default(&lim);
  lim.max_input_mb = 1.0;
  lim.cli = 1;
  tdcr_yopts_from_limits(&lim, &o);
  /* 200,000 numbers in an unknown key: no list limit, but about 5 MB of tree */
  buf b = {0};
  put(&b, "name: x\nnoise: [");
  for (int k = 0; k < 200000; k++) put(&b, "1, ");
  put(&b, "1]\n");
  CHECK(tdcr_ydoc_load_string_opts(b.s, "t.yaml", &o, &doc, err, sizeof err) == TDCR_EINVAL);
  CHECK(doc == NULL);
  CHECK(has_prefix(err, "t.yaml:2:"));
  CHECK(strstr(err, "the file's YAML tree exceeds 1 MB (the limit; --max-input-mb raises it)"));
  /* within a budget of 64 MB it is read */
  lim.max_input_mb = 64.0;
  tdcr_yopts_from_limits(&lim, &o);
  CHECK(tdcr_ydoc_load_string_opts(b.s, "t.yaml", &o, &doc, err, sizeof err) == TDCR_OK);
  CHECK(doc && tdcr_ynode_size(tdcr_ynode_get(tdcr_ydoc_root(doc), "noise")) == 200001);
  tdcr_ydoc_destroy(doc);
  /* a file larger than the budget is refused while it is read, even as one
     scalar (which no tree budget would see before libyaml had it all) */
  free(b.s);
  b = (buf){0};
  put(&b, "name: \"");
  for (int k = 0; k < 300000; k++) put(&b, "abcdefgh");
  put(&b, "\"\n");
  lim.max_input_mb = 1.0;
  tdcr_yopts_from_limits(&lim, &o);
  CHECK(tdcr_ydoc_load_string_opts(b.s, "s.yaml", &o, &doc, err, sizeof err) == TDCR_EINVAL);
  CHECK(strstr(err, "the file exceeds 1 MB (the limit; --max-input-mb raises it)") != NULL);
  free(b.s);
  /* a deadline already past stops the reading */
  tdcr_input_limits_default(&lim);
  lim.deadline = tdcr_clock_s() - 1.0;
  lim.time_what = "--time-limit 5";
  tdcr_yopts_from_limits(&lim, &o);
  CHECK(tdcr_ydoc_load_string_opts("a: 1\n", "d.yaml", &o, &doc, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "d.yaml:1:1: reading stopped here after "));
  CHECK(strstr(err, "the time limit --time-limit 5 covers reading the input") != NULL);
  /* a mapping of more than TDCR_YDOC_MAX_KEYS keys (quadratic duplicate check) */
  b = (buf){0};
  char line[64];
  for (int k = 0; k < 5000; k++) {
    snprintf(line, sizeof line, "k%d: 1\n", k);
    put(&b, line);
  }
  CHECK(tdcr_ydoc_load_string(b.s, "m.yaml", &doc, err, sizeof err) == TDCR_EPARSE);
  CHECK(has_prefix(err, "m.yaml:1025:1: more than 1024 keys in the top-level mapping"));
  free(b.s);
  /* the defaults */
  tdcr_input_limits_default(&lim);
  CHECK(lim.max_steps == 10000 && lim.max_waypoints == 10000 && lim.max_obstacles == 1000 &&
        lim.max_readings == 1000 && lim.max_input_mb == 64.0 && lim.deadline == 0.0);
}

int main(void) {
  char err[512] = "";
  tdcr_robot* r = tdcr_robot_load_string(ROBOT, "r.yaml", err, sizeof err);
  CHECK(r != NULL);
  if (!r) {
    fprintf(stderr, "%s\n", err);
    return check_report("test_input_limits");
  }
  test_steps(r);
  test_loads_waypoints_obstacles(r);
  test_budget();
  tdcr_robot_destroy(r);
  return check_report("test_input_limits");
}
