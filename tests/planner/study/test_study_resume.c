/* test_study_resume.c: the fingerprint that every results row carries
 * (planner/study/study_fingerprint.c) and what --resume does with it
 * (study_file.c): a study written with comments, another key order and
 * the default 60 written 6e1 has the same fingerprint; a changed search.max_solves,
 * search.seed, robot file or program version gives another, and resuming
 * rows made under it is refused with a message naming the change; a last
 * line cut without its newline is dropped and said so (the note); a line
 * longer than any row in the middle of the file is refused instead of
 * silently ending the file there.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_study.h"

static char robot_path[1024];

static const char* const BODY =
    "designs: {placements: [[0, 8, 16], [0, 4, 12]]}\n"
    "targets:\n  sample: {count: 1, seed: 3, shapes: [c]}\n"
    "objectives: [min_cmi, max_cmi]\n"
    "search: {seed: 5, max_solves: 3000}\n";

static tdcr_study* load_with(const char* robot, const char* body) {
  char yaml[4096], err[1024] = "";
  snprintf(yaml, sizeof yaml, "robot: %s\n%s", robot, body);
  tdcr_study* s = tdcr_study_load_string(yaml, "inline.yaml", err, sizeof err);
  if (!s) fprintf(stderr, "  load: %s\n", err);
  return s;
}

static tdcr_study* load(const char* body) {
  return load_with(robot_path, body);
}

static tdcr_study_result made(const tdcr_study* s, long index) {
  tdcr_study_result r;
  memset(&r, 0, sizeof r);
  r.index = index;
  tdcr_study_split(s, index, &r.design, &r.target, &r.objective);
  r.status = TDCR_OK;
  r.reached = 1;
  r.worst = 0.5;
  r.disk_error = 1e-3;
  r.cmi6 = 1e-9;
  r.cmi3 = 1e-6 * (1 + index);
  r.cmi_low = r.cmi_high = r.range = (double)NAN;
  snprintf(r.structure, sizeof r.structure, "{0} -> {0,8}");
  r.steps = 2;
  r.solves = 100 + index;
  r.time_s = 0.125;
  return r;
}

/* Write rows 0..n-1 of s to path.part (the run is left unfinished). */
static void write_part(const tdcr_study* s, const char* path, int n) {
  char err[1024] = "";
  tdcr_study_file* f = tdcr_study_file_open(s, path, 0, NULL, err, sizeof err);
  CHECK(f != NULL);
  for (int i = 0; f && i < n; i++) {
    tdcr_study_result r = made(s, i);
    CHECK(tdcr_study_file_add(f, &r, err, sizeof err) == TDCR_OK);
  }
  tdcr_study_file_close(f);
}

/* Resume path with s: expect status want and, unless NULL, text in the message. */
static void resume_expect(const tdcr_study* s, const char* path, tdcr_status want,
                          const char* text) {
  char err[1024] = "";
  tdcr_status st = TDCR_OK;
  tdcr_study_file* f = tdcr_study_file_open(s, path, 1, &st, err, sizeof err);
  CHECK(st == want);
  CHECK((f != NULL) == (want == TDCR_OK));
  if (text && !strstr(err, text)) {
    fprintf(stderr, "  want \"%s\" in \"%s\"\n", text, err);
    CHECK(0);
  }
  tdcr_study_file_close(f);
}

static void test_canonical(void) {
  tdcr_study* a = load(BODY);
  /* comments, flow vs block style, key order, the defaults time_limit_s (as 6e1) and
   * beam_width written out: the same rows, so the same fingerprint */
  tdcr_study* b = load(
      "# a comment\n"
      "objectives: [min_cmi, max_cmi]   # another\n"
      "search:\n  max_solves: 3000\n  time_limit_s: 6e1\n  beam_width: 8\n  seed: 5\n"
      "targets:\n  sample:\n    shapes: [c]\n    seed: 3\n    count: 1\n"
      "designs:\n  placements:\n    - [0, 8, 16]\n    - [0, 4, 12]\n"
      "summary: {quantiles: [0.5]}\nname: other name\n");
  CHECK(a && b);
  if (a && b) {
    CHECK(a->fingerprint && b->fingerprint);
    CHECK(strcmp(a->fingerprint, b->fingerprint) == 0);
    if (strcmp(a->fingerprint, b->fingerprint))
      fprintf(stderr, "  %s\n  %s\n", a->fingerprint, b->fingerprint);
    CHECK(strstr(a->fingerprint, "search.max_solves=3000") != NULL);
    CHECK(strstr(a->fingerprint, "search.seed=5") != NULL);
  }
  tdcr_study_destroy(a);
  tdcr_study_destroy(b);
}

static void test_refused(const char* path) {
  char part[300];
  snprintf(part, sizeof part, "%s.part", path);
  tdcr_study* a = load(BODY);
  CHECK(a != NULL);
  if (!a) return;
  write_part(a, path, 3);
  /* the same study resumes */
  resume_expect(a, path, TDCR_OK, NULL);

  /* max_solves changed */
  char body[2048];
  snprintf(body, sizeof body, "%s", BODY);
  char* p = strstr(body, "3000");
  memcpy(p, "2000", 4);
  tdcr_study* b = load(body);
  CHECK(b && strcmp(a->fingerprint, b->fingerprint) != 0);
  if (b)
    resume_expect(b, path, TDCR_EINVAL,
                  "search.max_solves changed (3000 in the file, 2000 now); --resume would mix");
  tdcr_study_destroy(b);

  /* the seed changed */
  snprintf(body, sizeof body, "%s", BODY);
  p = strstr(body, "seed: 5");
  p[6] = '6';
  b = load(body);
  if (b) resume_expect(b, path, TDCR_EINVAL, "search.seed changed (5 in the file, 6 now)");
  CHECK(b != NULL);
  tdcr_study_destroy(b);

  /* the robot's content changed (a copy with another Young's modulus) */
  char robot2[300];
  snprintf(robot2, sizeof robot2, "%s.robot.yaml", path);
  FILE* in = fopen(robot_path, "r");
  FILE* out = fopen(robot2, "w");
  char line[512];
  while (in && out && fgets(line, sizeof line, in)) {
    if (strstr(line, "youngs_modulus:")) snprintf(line, sizeof line, "  youngs_modulus: 61e9\n");
    fputs(line, out);
  }
  if (in) fclose(in);
  if (out) fclose(out);
  b = load_with(robot2, BODY);
  if (b) resume_expect(b, path, TDCR_EINVAL, "the robot (its file's content) changed");
  CHECK(b != NULL);
  tdcr_study_destroy(b);
  remove(robot2);

  /* the program's version: rows written by another version */
  in = fopen(part, "r");
  char all[16384];
  size_t n = in ? fread(all, 1, sizeof all - 1, in) : 0;
  all[n] = '\0';
  if (in) fclose(in);
  out = fopen(part, "w");
  for (char* q = all; *q; q++) {
    if (strncmp(q, "lockplan=", 9) == 0) {
      fputs("lockplan=0.0.1-old", out);
      q += 9 + strcspn(q + 9, " ") - 1;
    } else {
      fputc(*q, out);
    }
  }
  fclose(out);
  resume_expect(a, path, TDCR_EINVAL, "the program's version changed (0.0.1-old in the file,");
  remove(part);
  tdcr_study_destroy(a);
}

static void test_lines(const char* path) {
  char part[300], err[1024] = "";
  snprintf(part, sizeof part, "%s.part", path);
  tdcr_study* a = load(BODY);
  CHECK(a != NULL);
  if (!a) return;
  /* a last line cut without its newline: dropped, and the note says so */
  write_part(a, path, 2);
  FILE* f = fopen(part, "a");
  fputs("2,1,0 8 garbage", f);
  fclose(f);
  tdcr_status st = TDCR_EIO;
  tdcr_study_file* sf = tdcr_study_file_open(a, path, 1, &st, err, sizeof err);
  CHECK(sf && st == TDCR_OK && tdcr_study_file_count(sf) == 2);
  CHECK(sf && strstr(tdcr_study_file_note(sf), ".part:4: the last line is incomplete (15 bytes"));
  tdcr_study_file_close(sf);
  /* the same file without the cut line has no note */
  sf = tdcr_study_file_open(a, path, 1, &st, err, sizeof err);
  CHECK(sf && tdcr_study_file_note(sf)[0] == '\0');
  tdcr_study_file_close(sf);

  /* a line longer than any row, then more rows: refused at its line (it
   * used to end the file there, the rows after it lost without a word) */
  write_part(a, path, 1);
  f = fopen(part, "a");
  for (int i = 0; i < 3000; i++) fputc('x', f);
  fputc('\n', f);
  fclose(f);
  resume_expect(a, path, TDCR_EPARSE, ".part:3:1: the line is longer than a row");
  /* a complete junk row: refused at its line */
  write_part(a, path, 1);
  f = fopen(part, "a");
  fputs("junk,junk\n", f);
  fclose(f);
  resume_expect(a, path, TDCR_EPARSE, ".part:3:1: the row is not a plan of this study");
  remove(part);
  remove(path);
  tdcr_study_destroy(a);
}

int main(void) {
  gsl_set_error_handler_off();
  const char* src = getenv("TDCR_SOURCE_DIR");
  snprintf(robot_path, sizeof robot_path, "%s/configs/robots/paper-a.yaml", src ? src : ".");
  char path[256];
  snprintf(path, sizeof path, "/tmp/test_study_resume_%d.csv", (int)getpid());
  test_canonical();
  test_refused(path);
  test_lines(path);
  return check_report("test_study_resume");
}
