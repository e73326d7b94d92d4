/* fuzz_inputs.c: a fuzz target over every input file kind of lockplan
 * (issue 23: "keep the campaign repeatable").
 *
 * LLVMFuzzerTestOneInput(data, size): the first byte picks the file kind
 * (robot, sequence with and without a robot, goal with and without one,
 * measurements, sweep, study, scene), the rest is the file's text, handed
 * to the kind's *_load_string loader. Every loader must return a result or
 * NULL with a message, never crash, leak or read out of bounds (the
 * driver runs under AddressSanitizer and UndefinedBehaviorSanitizer in the
 * debug preset), within the limits of docs/limits.md. A result that loads
 * is also destroyed, and a study's first design and target are made, so
 * the lazy paths (study_lazy.c) are fuzzed too.
 *
 * Relative robot: and goal paths resolve against FUZZ_BASE, a file name in
 * configs/KIND/ under $TDCR_SOURCE_DIR (fuzz_base_set), so mutated copies of
 * the shipped files still reach their robots.
 *
 * Built two ways (CMakeLists.txt): with clang, -fsanitize=fuzzer gives a
 * libFuzzer binary (fuzz_inputs_libfuzzer, optional); with any compiler,
 * fuzz_driver.c's main() makes the mutations itself, deterministically,
 * and ctest runs it for a bounded number of cases.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_inputs.h"
#include "tdcr_calibrate.h"
#include "tdcr_paths.h"
#include "tdcr_planner.h"
#include "tdcr_stiffness.h"
#include "tdcr_study.h"
#include "tdcr_yaml.h"

static char base_dir[1024] = ".";
static tdcr_robot* robot; /* paper-a, for the loaders that check against a robot */

const char* const fuzz_kind_dir[FUZZ_KINDS] = {"robots", "sequences", "sequences",
                                               "goals",  "goals",     "measurements",
                                               "sweeps", "studies",   "sequences"};

void fuzz_base_set(const char* src_dir) {
  snprintf(base_dir, sizeof base_dir, "%s", src_dir && *src_dir ? src_dir : ".");
  char path[1200], err[512];
  snprintf(path, sizeof path, "%s/configs/robots/paper-a.yaml", base_dir);
  tdcr_robot_destroy(robot);
  robot = tdcr_robot_load(path, err, sizeof err);
  if (!robot) fprintf(stderr, "fuzz_inputs: %s\n", err);
}

void fuzz_base_clear(void) {
  tdcr_robot_destroy(robot);
  robot = NULL;
}

/* the loader's name: a file in configs/KIND/ (resolves relative paths) */
static void name_of(int kind, char* buf, size_t sz) {
  snprintf(buf, sz, "%s/configs/%s/fuzz.yaml", base_dir, fuzz_kind_dir[kind]);
}

int fuzz_one(int kind, const char* text) {
  char name[1200], err[1024] = "";
  int ok = 0;
  name_of(kind, name, sizeof name);
  switch (kind) {
    case FUZZ_ROBOT: {
      tdcr_robot* r = tdcr_robot_load_string(text, name, err, sizeof err);
      ok = r != NULL;
      tdcr_robot_destroy(r);
      break;
    }
    case FUZZ_SEQUENCE:
    case FUZZ_SEQUENCE_ROBOT: {
      const tdcr_robot* r = kind == FUZZ_SEQUENCE_ROBOT ? robot : NULL;
      tdcr_sequence* s = tdcr_sequence_load_string(text, name, r, err, sizeof err);
      ok = s != NULL;
      if (s && r) ok = tdcr_sequence_check(s, r, err, sizeof err) == TDCR_OK;
      tdcr_sequence_destroy(s);
      break;
    }
    case FUZZ_GOAL:
    case FUZZ_GOAL_ROBOT: {
      const tdcr_robot* r = kind == FUZZ_GOAL_ROBOT ? robot : NULL;
      tdcr_goal* g = tdcr_goal_load_string(text, name, r, err, sizeof err);
      ok = g != NULL;
      tdcr_goal_destroy(g);
      break;
    }
    case FUZZ_MEASUREMENTS: {
      tdcr_measurements* m = tdcr_measurements_load_string(text, name, err, sizeof err);
      ok = m != NULL;
      tdcr_measurements_destroy(m);
      break;
    }
    case FUZZ_SWEEP: {
      tdcr_sweep* s = tdcr_sweep_load_string(text, name, err, sizeof err);
      ok = s != NULL;
      if (s && tdcr_sweep_robot(s)) {
        tdcr_sweep_size z;
        tdcr_sweep_estimate(s, tdcr_sweep_robot(s), &z);
      }
      tdcr_sweep_destroy(s);
      break;
    }
    case FUZZ_STUDY: {
      tdcr_study* s = tdcr_study_load_string(text, name, err, sizeof err);
      ok = s != NULL;
      if (s) {
        tdcr_study_cost z;
        tdcr_study_estimate(s, &z);
        tdcr_study_design d;
        tdcr_study_design_at(s, s->n_design - 1, &d);
        tdcr_robot_destroy(tdcr_study_design_robot(s, 0));
        /* a goal-file target only: a sampled one is a solve (slow under ASan) */
        if (s->n_goal > 0) (void)tdcr_study_target_at(s, 0, err, sizeof err);
      }
      tdcr_study_destroy(s);
      break;
    }
    case FUZZ_SCENE: {
      tdcr_ydoc* doc = NULL;
      tdcr_scene* sc = NULL;
      if (tdcr_ydoc_load_string(text, name, &doc, err, sizeof err) == TDCR_OK)
        ok = tdcr_scene_parse(tdcr_ydoc_root(doc), &sc, err, sizeof err) == TDCR_OK;
      tdcr_scene_destroy(sc);
      tdcr_ydoc_destroy(doc);
      break;
    }
    default:
      break;
  }
  /* a refusal always says why */
  if (!ok && !err[0]) {
    fprintf(stderr, "fuzz_inputs: kind %d refused without a message\n", kind);
    abort();
  }
  return ok;
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static int ready;
  if (!ready) {
    fuzz_base_set(getenv("TDCR_SOURCE_DIR"));
    ready = 1;
  }
  if (size < 1) return 0;
  int kind = data[0] % FUZZ_KINDS;
  char* text = malloc(size);
  if (!text) return 0;
  memcpy(text, data + 1, size - 1);
  text[size - 1] = '\0'; /* the loaders take NUL-terminated text */
  fuzz_one(kind, text);
  free(text);
  return 0;
}
