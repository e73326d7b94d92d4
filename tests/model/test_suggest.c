/* test_suggest.c: model/suggest.c, the "did you mean" of unknown names, and
 * its use by every YAML loader (tdcr_ymap_check_keys).
 *
 * Distances are checked against hand counts of the optimal-string-alignment
 * Damerau-Levenshtein distance (one edit each: insertion, deletion,
 * substitution, swap of adjacent characters); the suggestion rule (within 2
 * edits and at most half the longer name) on its edge cases.
 */
#include <limits.h>
#include <string.h>

#include "check.h"
#include "tdcr_model.h"
#include "tdcr_yaml.h"

static void test_distance(void) {
  CHECK(tdcr_edit_distance("", "") == 0);
  CHECK(tdcr_edit_distance("solve", "solve") == 0);
  CHECK(tdcr_edit_distance("slove", "solve") == 1);   /* one swap */
  CHECK(tdcr_edit_distance("fromat", "format") == 1); /* one swap */
  CHECK(tdcr_edit_distance("lenght", "length") == 1);
  CHECK(tdcr_edit_distance("solv", "solve") == 1);   /* insertion */
  CHECK(tdcr_edit_distance("solvee", "solve") == 1); /* deletion */
  CHECK(tdcr_edit_distance("salve", "solve") == 1);  /* substitution */
  CHECK(tdcr_edit_distance("Solve", "solve") == 1);  /* case counts */
  CHECK(tdcr_edit_distance("kitten", "sitting") == 3);
  CHECK(tdcr_edit_distance("", "abc") == 3);
  /* OSA, not unrestricted Damerau: "ca" -> "abc" is 3 (no edit of a swapped pair) */
  CHECK(tdcr_edit_distance("ca", "abc") == 3);
  CHECK(tdcr_edit_distance("ab", "ba") == 1);
  /* symmetric */
  CHECK(tdcr_edit_distance("plan", "path") == tdcr_edit_distance("path", "plan"));
  char longer[TDCR_SUGGEST_MAX_LEN + 2];
  memset(longer, 'a', sizeof longer - 1);
  longer[sizeof longer - 1] = '\0';
  CHECK(tdcr_edit_distance(longer, "a") == INT_MAX);
}

static void test_nearest(void) {
  const char* const cmds[] = {"solve", "evaluate",  "sweep", "plan", "path",
                              "draw",  "calibrate", "study", NULL};
  CHECK(tdcr_nearest_word("slove", cmds, -1) == cmds[0]);
  CHECK(tdcr_nearest_word("sovle", cmds, -1) == cmds[0]);
  CHECK(tdcr_nearest_word("calibrat", cmds, -1) == cmds[6]);
  CHECK(tdcr_nearest_word("studdy", cmds, -1) == cmds[7]);
  CHECK(tdcr_nearest_word("evalute", cmds, -1) == cmds[1]);
  /* 3 edits: nothing */
  CHECK(tdcr_edit_distance("sxyze", "solve") == 3);
  CHECK(tdcr_nearest_word("sxyze", cmds, -1) == NULL);
  CHECK(tdcr_nearest_word("frobnicate", cmds, -1) == NULL);
  /* the exact word is not a suggestion of itself */
  CHECK(tdcr_nearest_word("solve", cmds, 1) == NULL);
  /* half the longer name at most: "x" is 1 edit from "d" but not near it */
  const char* const short_keys[] = {"d", "ab", NULL};
  CHECK(tdcr_nearest_word("x", short_keys, -1) == NULL);
  CHECK(tdcr_nearest_word("a", short_keys, -1) == short_keys[1]); /* 1 of 2 */
  /* nearest, then first: "pth" is 1 from "path", 2 from "plan" */
  CHECK(tdcr_nearest_word("pth", cmds, -1) == cmds[4]);
  /* a counted list */
  CHECK(tdcr_nearest_word("plna", cmds, 4) == cmds[3]);
  CHECK(tdcr_nearest_word("drwa", cmds, 4) == NULL); /* draw is past n_words */
}

/* every loader reports unknown keys through tdcr_ymap_check_keys */
static void test_key_messages(void) {
  char err[1024] = "";
  tdcr_robot* r = tdcr_robot_load_string("robot:\n  lenght: 0.2\n", "x.yaml", err, sizeof err);
  CHECK(r == NULL);
  CHECK(strstr(err, "x.yaml:2:3: unknown key 'lenght' in robot (allowed: ") == err);
  CHECK(strstr(err, "; did you mean 'length'?") != NULL);
  r = tdcr_robot_load_string("robto:\n  length: 0.2\n", "y.yaml", err, sizeof err);
  CHECK(r == NULL && strstr(err, "unknown top-level key 'robto'") != NULL);
  CHECK(strstr(err, "did you mean 'robot'?") != NULL);
  /* nothing near: no hint */
  r = tdcr_robot_load_string("robot:\n  frobnicate: 1\n", "z.yaml", err, sizeof err);
  CHECK(r == NULL && strstr(err, "unknown key 'frobnicate'") != NULL);
  CHECK(strstr(err, "did you mean") == NULL);
  /* the reader itself, on a document */
  tdcr_ydoc* doc = NULL;
  CHECK(tdcr_ydoc_load_string("steps: []\nstpes: 1\n", "t.yaml", &doc, err, sizeof err) == TDCR_OK);
  const char* const keys[] = {"robot", "steps", NULL};
  CHECK(tdcr_ymap_check_keys(tdcr_ydoc_root(doc), keys, err, sizeof err) == TDCR_EPARSE);
  CHECK(strcmp(err,
               "t.yaml:2:1: unknown top-level key 'stpes' (allowed: robot, steps); did you "
               "mean 'steps'?") == 0);
  tdcr_ydoc_destroy(doc);
}

int main(void) {
  test_distance();
  test_nearest();
  test_key_messages();
  return check_report("test_suggest");
}
