/* test_yaml.c: the YAML layer (model/yaml_doc.c, yaml_read.c), the robot
 * reader and lifecycle (robot_io.c) and the sequence reader (sequence_io.c).
 *
 * Loads every file in configs/robots and configs/sequences (from
 * $TDCR_SOURCE_DIR, set by ctest, else "."), checks parsed values with their
 * units converted, and gives one inline input per class of bad input,
 * checking the status and the exact "NAME:LINE:COL: " of the message.
 */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "tdcr_model.h"
#include "tdcr_yaml.h"

#define PI 3.14159265358979323846
#define G0 9.80665

static const char* src_dir(void) {
  const char* d = getenv("TDCR_SOURCE_DIR");
  return d && *d ? d : ".";
}

/* err starts with want; prints both when not */
static int has_prefix(const char* err, const char* want) {
  if (strncmp(err, want, strlen(want)) == 0) return 1;
  fprintf(stderr, "  message: %s\n  wanted:  %s...\n", err, want);
  return 0;
}

/* 1-based column of needle in line */
static int col_of(const char* line, const char* needle) {
  const char* p = strstr(line, needle);
  return p ? (int)(p - line) + 1 : -1;
}

/* lines joined with '\n', line `at` (1-based) replaced by repl (which may
 * hold several lines, or be NULL to drop the line); 0 for no replacement */
static const char* doc_with(const char* const* lines, int at, const char* repl) {
  static char buf[8192];
  size_t len = 0;
  for (int i = 0; lines[i]; i++) {
    const char* l = i + 1 == at ? repl : lines[i];
    if (l) len += (size_t)snprintf(buf + len, sizeof buf - len, "%s\n", l);
  }
  return buf;
}

/* ------------------------------------------------------------ inputs */

static const char* const ROBOT[] = {
    "robot:",
    "  length: 0.240",
    "  disks: 16",
    "  youngs_modulus: 60.0e9",
    "  poisson_ratio: 0.3",
    "  central_backbone: {radius: 0.5e-3, inner_radius: 0.0}",
    "  passive_backbones: {radius: 0.25e-3, pitch_radius: 4.25e-3, angles_deg: [60, 180, 300]}",
    "  tendons: {pitch_radius: 4.25e-3, angles_deg: [0, 120, 240], end_disk: 16, friction: 0.0, "
    "pretension: 0.0}",
    "  locks: {disks: [0, 8, 16], mass: 0.0, holding_moment: 0.5}",
    NULL};

static const char* const SEQ[] = {"robot: r.yaml",
                                  "gravity: [0, 0, -9.81]",
                                  "steps:",
                                  "  - lock: [0]",
                                  "    tension: [2.0, 0, 0]",
                                  "  - lock: [0, 8]",
                                  "    tension_g: [0, 250, 0]",
                                  "    loads: [{disk: 16, force: [0, 0.02, 0], moment: [0, 0, 0]}]",
                                  NULL};

/* robot from ROBOT with line `at` replaced; expects failure with the given
 * "x.yaml:LINE:COL: " prefix */
static void robot_fails(int at, const char* repl, int line, int col, const char* rest) {
  char err[512] = "", want[512];
  tdcr_robot* r = tdcr_robot_load_string(doc_with(ROBOT, at, repl), "x.yaml", err, sizeof err);
  CHECK(r == NULL);
  snprintf(want, sizeof want, "x.yaml:%d:%d: %s", line, col, rest);
  CHECK(has_prefix(err, want));
  tdcr_robot_destroy(r);
}

/* Finite but absurd values are errors naming the plausible range, and a
 * value that fits it in another unit says which (plausible.c) */
static void test_robot_plausible(void) {
  robot_fails(2, "  length: 1e308", 2, 11,
              "robot.length: 1e308 m is outside the plausible range [0.001, 10] m");
  robot_fails(2, "  length: 240", 2, 11,
              "robot.length: 240 m is outside the plausible range [0.001, 10] m; it looks like a "
              "value in mm: 0.24 m?");
  robot_fails(4, "  youngs_modulus: 1e308", 4, 19,
              "robot.youngs_modulus: 1e308 Pa is outside the plausible range [10000, 2e+12] Pa");
  robot_fails(4, "  youngs_modulus: 60", 4, 19,
              "robot.youngs_modulus: 60 Pa is outside the plausible range [10000, 2e+12] Pa; it "
              "looks like a value in GPa: 6e+10 Pa?");
  robot_fails(2, "  length: 0.24\n  disk_radius: 1e308", 3, 16,
              "robot.disk_radius: 1e308 m is outside the plausible range [1e-05, 0.5] m");
  const char* c = "  central_backbone: {radius: 1e-310, inner_radius: 0.0}"; /* denormal */
  robot_fails(6, c, 6, col_of(c, "1e-310"),
              "robot.central_backbone.radius: 1e-310 m is outside the plausible range");
  /* a central rod wider than the pitch radius: one radius in mm */
  c = "  central_backbone: {radius: 0.005, inner_radius: 0.0}";
  robot_fails(6, c, 7, col_of(ROBOT[6], "4.25e-3"),
              "robot.passive_backbones.pitch_radius: the passive rods (radius 0.00025 m at pitch "
              "radius 0.00425 m) overlap the central rod (radius 0.005 m); is one of the radii in "
              "mm?");
}

/* locks.model: rigid (default) or elastic; the elastic keys only with it */
static void test_lock_model(void) {
  char err[512] = "";
  const char* el =
      "  locks: {disks: [0, 8, 16], model: elastic, clamp_stiffness: 2e6, "
      "torsion_rigidity: 1e-3}";
  tdcr_robot* r = tdcr_robot_load_string(doc_with(ROBOT, 9, el), "x.yaml", err, sizeof err);
  CHECK(r && r->lock_model == TDCR_LOCK_ELASTIC);
  if (r) {
    CHECK_NEAR(r->clamp_stiffness, 2e6, 0.0);
    CHECK_NEAR(r->torsion_rigidity, 1e-3, 0.0);
    CHECK_NEAR(r->EA_b / (60e9 * 3.14159265358979323846 * 0.25e-3 * 0.25e-3), 1.0, 1e-15);
  }
  tdcr_robot_destroy(r);
  r = tdcr_robot_load_string(doc_with(ROBOT, 0, NULL), "x.yaml", err, sizeof err);
  CHECK(r && r->lock_model == TDCR_LOCK_RIGID && r->clamp_stiffness == 0.0);
  tdcr_robot_destroy(r);
  const char* bad = "  locks: {disks: [0, 8], model: springy}";
  robot_fails(9, bad, 9, col_of(bad, "springy"), "robot.locks.model: expected rigid or elastic");
  bad = "  locks: {disks: [0, 8], clamp_stiffness: 1e6}";
  robot_fails(9, bad, 9, col_of(bad, "1e6"),
              "robot.locks.clamp_stiffness: only used with locks.model: elastic");
  bad = "  locks: {disks: [0, 8], model: elastic, torsion_rigidity: -1}";
  robot_fails(9, bad, 9, col_of(bad, "-1"),
              "robot.locks.torsion_rigidity: -1 N*m^2 is outside the plausible range [0, 10000]");
}

static tdcr_robot* base_robot(void) {
  char err[512] = "";
  tdcr_robot* r = tdcr_robot_load_string(doc_with(ROBOT, 0, NULL), "x.yaml", err, sizeof err);
  if (!r) fprintf(stderr, "base robot: %s\n", err);
  return r;
}

/* sequence from SEQ with line `at` replaced, checked against r (nullable) */
static void seq_fails(const tdcr_robot* r, int at, const char* repl, int line, int col,
                      const char* rest) {
  char err[512] = "", want[512];
  tdcr_sequence* s =
      tdcr_sequence_load_string(doc_with(SEQ, at, repl), "s.yaml", r, err, sizeof err);
  CHECK(s == NULL);
  snprintf(want, sizeof want, "s.yaml:%d:%d: %s", line, col, rest);
  CHECK(has_prefix(err, want));
  tdcr_sequence_destroy(s);
}

/* ------------------------------------------------------ configs/ files */

static tdcr_robot* load_config_robot(const char* name) {
  char path[1024], err[512] = "";
  snprintf(path, sizeof path, "%s/configs/robots/%s", src_dir(), name);
  tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
  if (!r) fprintf(stderr, "%s\n", err);
  CHECK(r != NULL);
  return r;
}

static void test_config_robots(void) {
  tdcr_robot* a = load_config_robot("paper-a.yaml");
  tdcr_robot* b = load_config_robot("paper-b.yaml");
  tdcr_robot* ideal = load_config_robot("ideal-16.yaml");
  if (!a || !b || !ideal) goto done;
  CHECK(a->n_disk == 16 && a->n_tendon == 3 && a->n_backbone == 3 && a->n_lock == 3);
  CHECK(a->lock_disk[0] == 0 && a->lock_disk[1] == 8 && a->lock_disk[2] == 16);
  CHECK(b->lock_disk[0] == 0 && b->lock_disk[1] == 4 && b->lock_disk[2] == 12);
  CHECK(ideal->n_lock == 17 && tdcr_robot_has_lock(ideal, 5));
  CHECK(tdcr_robot_has_lock(a, 8) && !tdcr_robot_has_lock(a, 4) && tdcr_robot_has_lock(b, 4));
  CHECK_NEAR(a->length, 0.240, 1e-15);
  CHECK_NEAR(a->seg_length, 0.015, 1e-15);
  CHECK_NEAR(a->pitch_tendon, 4.25e-3, 1e-15);
  CHECK_NEAR(a->pitch_backbone, 4.25e-3, 1e-15);
  for (int k = 0; k < 3; k++) {
    CHECK_NEAR(a->tendon_angle[k], 2.0 * PI * k / 3.0, 1e-14);
    CHECK_NEAR(a->backbone_angle[k], PI / 3.0 + 2.0 * PI * k / 3.0, 1e-14);
    CHECK(a->tendon_end[k] == 16);
  }
  CHECK_NEAR(a->pretension, 50.0 / 1000.0 * G0, 1e-15); /* pretension_g: 50 */
  CHECK_NEAR(a->friction, 0.1, 1e-15);
  CHECK_NEAR(a->disk_mass[1], 1.0e-3, 1e-18);
  CHECK_NEAR(a->disk_mass[16], 1.0e-3, 1e-18);
  CHECK_NEAR(a->lock_mass, 2.0e-3, 1e-18);
  CHECK_NEAR(a->holding_moment, 0.0, 0.0); /* absent: unlimited */
  CHECK_NEAR(a->shear, 60.0e9 / (2.0 * 1.33), 1.0);
  double Ic = PI / 4.0 * pow(0.5e-3, 4), Ib = PI / 4.0 * pow(0.25e-3, 4);
  CHECK_NEAR(a->EI_c, 60.0e9 * Ic, 1e-15);
  CHECK_NEAR(a->EI_b, 60.0e9 * Ib, 1e-15);
  CHECK_NEAR(a->GJ, 60.0e9 / 2.66 * (2.0 * Ic + 3.0 * 2.0 * Ib), 1e-15);
  CHECK(a->path && strstr(a->path, "configs/robots/paper-a.yaml"));
  CHECK_NEAR(ideal->disk_mass[3] + ideal->lock_mass + ideal->friction + ideal->pretension, 0.0,
             0.0);
done:
  tdcr_robot_destroy(a);
  tdcr_robot_destroy(b);
  tdcr_robot_destroy(ideal);
}

/* Every .yaml in configs/<sub>; returns how many loaded. */
static int load_all(const char* sub, int sequences) {
  char dir[1024];
  snprintf(dir, sizeof dir, "%s/configs/%s", src_dir(), sub);
  DIR* d = opendir(dir);
  CHECK(d != NULL);
  if (!d) return 0;
  int n = 0;
  struct dirent* e;
  while ((e = readdir(d))) {
    size_t len = strlen(e->d_name);
    if (len < 6 || strcmp(e->d_name + len - 5, ".yaml") != 0) continue;
    char path[2048], err[512] = "";
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    if (!sequences) {
      tdcr_robot* r = tdcr_robot_load(path, err, sizeof err);
      if (!r) fprintf(stderr, "%s\n", err);
      CHECK(r != NULL);
      n += r != NULL;
      tdcr_robot_destroy(r);
      continue;
    }
    /* without the robot first (to find it), then checked against it */
    tdcr_sequence* s = tdcr_sequence_load(path, NULL, err, sizeof err);
    tdcr_robot* r = s ? tdcr_robot_load(s->robot_path, err, sizeof err) : NULL;
    tdcr_sequence* s2 = r ? tdcr_sequence_load(path, r, err, sizeof err) : NULL;
    if (!s2) fprintf(stderr, "%s\n", err);
    CHECK(s2 != NULL);
    if (s2) CHECK(tdcr_sequence_check(s2, r, err, sizeof err) == TDCR_OK);
    n += s2 != NULL;
    tdcr_sequence_destroy(s);
    tdcr_sequence_destroy(s2);
    tdcr_robot_destroy(r);
  }
  closedir(d);
  return n;
}

static tdcr_sequence* load_config_seq(const char* name) {
  char path[1024], err[512] = "";
  snprintf(path, sizeof path, "%s/configs/sequences/%s", src_dir(), name);
  tdcr_sequence* s = tdcr_sequence_load(path, NULL, err, sizeof err);
  if (!s) fprintf(stderr, "%s\n", err);
  CHECK(s != NULL);
  return s;
}

static void test_config_sequences(void) {
  tdcr_sequence* c1 = load_config_seq("case1.yaml");
  tdcr_sequence* c2 = load_config_seq("case2.yaml");
  tdcr_sequence* c3 = load_config_seq("case3.yaml");
  tdcr_sequence* t1 = load_config_seq("case1-tipload.yaml");
  tdcr_sequence* t2 = load_config_seq("case2-tipload.yaml");
  if (!c1 || !c2 || !c3 || !t1 || !t2) goto done;
  char want[1024];
  snprintf(want, sizeof want, "%s/configs/sequences/../robots/paper-a.yaml", src_dir());
  CHECK(strcmp(c1->robot_path, want) == 0);
  CHECK(strstr(c3->robot_path, "/configs/sequences/../robots/paper-b.yaml") != NULL);
  CHECK(c1->n_step == 2 && c1->step[0].n_lock == 1 && c1->step[0].lock[0] == 0);
  CHECK(c1->step[1].n_lock == 2 && c1->step[1].lock[0] == 0 && c1->step[1].lock[1] == 8);
  CHECK_NEAR(c1->step[0].tension[0], 2.941995, 1e-12);  /* 300 g */
  CHECK_NEAR(c1->step[1].tension[1], 2.4516625, 1e-12); /* 250 g */
  CHECK_NEAR(c1->step[1].tension[0], 0.0, 0.0);
  CHECK_NEAR(c1->gravity[2], -9.81, 1e-15);
  CHECK_NEAR(c1->step[1].gravity[2], -9.81, 1e-15);
  CHECK(c1->step[0].line > 0 && c1->step[1].line > c1->step[0].line);
  CHECK(c2->step[0].n_lock == 1 && c2->step[0].lock[0] == 16);
  CHECK(c2->step[1].n_lock == 2 && c2->step[1].lock[0] == 8 && c2->step[1].lock[1] == 16);
  CHECK(c3->n_step == 3 && c3->step[2].n_lock == 3 && c3->step[2].lock[1] == 4 &&
        c3->step[2].lock[2] == 12);
  const tdcr_step* last = &t1->step[t1->n_step - 1];
  CHECK(last->n_load == 1 && last->load[0].disk == 16);
  CHECK_NEAR(last->load[0].force[2], -0.003 * G0, 1e-9);
  CHECK_NEAR(last->load[0].moment[0], 0.0, 0.0);
  last = &t2->step[t2->n_step - 1];
  CHECK(last->n_load == 1 && last->load[0].disk == 16);
  double m = -last->load[0].force[2] / G0;
  CHECK(m >= 0.002 - 1e-9 && m <= 0.005 + 1e-9); /* the paper's 2-5 g */
  CHECK(c1->step[0].n_load == 0);
done:
  tdcr_sequence_destroy(c1);
  tdcr_sequence_destroy(c2);
  tdcr_sequence_destroy(c3);
  tdcr_sequence_destroy(t1);
  tdcr_sequence_destroy(t2);
  CHECK(load_all("robots", 0) >= 3);
  CHECK(load_all("sequences", 1) >= 5);
}

/* ---------------------------------------------------- robot, inline */

static void test_robot_values(void) {
  char err[512] = "";
  tdcr_robot* r = base_robot();
  CHECK(r != NULL);
  if (r) {
    CHECK(r->path == NULL);
    CHECK_NEAR(r->holding_moment, 0.5, 1e-15);
    CHECK_NEAR(r->shear, 60.0e9 / 2.6, 1e-3);
    CHECK_NEAR(r->disk_radius, 4.25e-3 + 1.5e-3, 1e-15); /* default */
  }
  tdcr_robot_destroy(r);
  /* degrees, grams, one value for all, shear modulus given directly */
  r = tdcr_robot_load_string(
      "robot:\n"
      "  length: 0.1\n"
      "  disks: 4\n"
      "  disk_mass: [1.0e-3, 2.0e-3, 3.0e-3, 4.0e-3]\n"
      "  disk_radius: 8.0e-3\n"
      "  youngs_modulus: 50.0e9\n"
      "  shear_modulus: 20.0e9\n"
      "  central_backbone: {radius: 0.5e-3, inner_radius: 0.25e-3}\n"
      "  passive_backbones: {radius: 0.2e-3, pitch_radius: 5.0e-3, angles_deg: [60, 240]}\n"
      "  tendons: {pitch_radius: 4.0e-3, angles_deg: [0, 90, 180, 270], end_disk: [4, 2, 4, 2],\n"
      "            friction: 0.2, pretension_g: 250}\n"
      "  locks: {disks: [0, 2], mass: 1.5e-3}\n",
      "y.yaml", err, sizeof err);
  if (!r) fprintf(stderr, "%s\n", err);
  CHECK(r != NULL);
  if (r) {
    CHECK(r->n_disk == 4 && r->n_tendon == 4 && r->n_backbone == 2 && r->n_lock == 2);
    CHECK_NEAR(r->backbone_angle[0], PI / 3.0, 1e-15); /* 60 deg */
    CHECK_NEAR(r->tendon_angle[3], 1.5 * PI, 1e-15);
    CHECK(r->tendon_end[0] == 4 && r->tendon_end[1] == 2);
    CHECK_NEAR(r->pretension, 2.4516625, 1e-12); /* 250 g */
    CHECK_NEAR(r->disk_mass[4], 4.0e-3, 1e-18);
    CHECK_NEAR(r->shear, 20.0e9, 1e-6);
    CHECK_NEAR(r->EI_c, 50.0e9 * PI / 4.0 * (pow(0.5e-3, 4) - pow(0.25e-3, 4)), 1e-15);
    CHECK_NEAR(r->GJ, 20.0e9 * PI / 2.0 * (pow(0.5e-3, 4) - pow(0.25e-3, 4) + 2 * pow(0.2e-3, 4)),
               1e-15);
    CHECK_NEAR(r->disk_radius, 8.0e-3, 1e-15);
    CHECK_NEAR(r->lock_mass, 1.5e-3, 1e-18);
  }
  tdcr_robot_destroy(r);
}

static void test_robot_errors(void) {
  /* syntax error */
  robot_fails(3, "  disks: 16: 3", 3, 12, "syntax error: mapping values are not allowed");
  /* unknown keys, top level and nested */
  {
    char err[512] = "";
    tdcr_robot* r = tdcr_robot_load_string("robot: {}\nfoo: 1\n", "x.yaml", err, sizeof err);
    CHECK(r == NULL && has_prefix(err, "x.yaml:2:1: unknown top-level key 'foo' (allowed: "));
  }
  const char* tl = "  tendons: {pitch_radius: 4.25e-3, bogus: 1}";
  robot_fails(8, tl, 8, col_of(tl, "bogus"),
              "unknown key 'bogus' in robot.tendons (allowed: pitch_radius, angles_deg, ");
  robot_fails(5, "  poisson_ratio: 0.3\n  foo: 1", 6, 3, "unknown key 'foo' in robot (allowed: ");
  /* wrong type */
  robot_fails(4, "  youngs_modulus: abc", 4, 19,
              "robot.youngs_modulus: expected a finite number, got \"abc\"");
  robot_fails(3, "  disks: [16]", 3, 10, "robot.disks: expected an integer, got a list");
  robot_fails(3, "  disks: 16.5", 3, 10, "robot.disks: expected an integer, got \"16.5\"");
  robot_fails(2, "  length: '0.24'", 2, 11,
              "robot.length: expected a finite number, got a quoted string \"0.24\"");
  robot_fails(6, "  central_backbone: 0.5e-3", 6, 21,
              "robot.central_backbone: expected a mapping, got \"0.5e-3\"");
  /* missing keys */
  robot_fails(2, NULL, 2, 3, "robot: missing key 'length'");
  robot_fails(6, "  central_backbone: {inner_radius: 0.0}", 6, 21,
              "robot.central_backbone: missing key 'radius'");
  robot_fails(5, NULL, 2, 3, "robot: missing key 'poisson_ratio' (or 'shear_modulus')");
  robot_fails(9, NULL, 2, 3, "robot: missing key 'locks'");
  /* out of range */
  robot_fails(5, "  poisson_ratio: 0.5", 5, 18,
              "robot.poisson_ratio: expected a number in [0, 0.5), got 0.5");
  robot_fails(2, "  length: -0.24", 2, 11,
              "robot.length: -0.24 m is outside the plausible range [0.001, 10] m");
  robot_fails(3, "  disks: 0", 3, 10, "robot.disks: expected an integer in 1..512, got 0");
  robot_fails(3, "  disks: 513", 3, 10, "robot.disks: expected an integer in 1..512, got 513");
  const char* ll = "  locks: {disks: [0, 8, 17]}";
  robot_fails(9, ll, 9, col_of(ll, "17"),
              "robot.locks.disks[2]: expected an integer in 0..16, got 17");
  ll = "  locks: {disks: [0, 16, 8]}";
  robot_fails(9, ll, 9, col_of(ll, "8]"),
              "robot.locks.disks[2]: lock disks must be in ascending order (8 after 16)");
  ll = "  locks: {disks: [0, 8, 8]}";
  robot_fails(9, ll, 9, col_of(ll, "8]"), "robot.locks.disks[2]: duplicate lock disk 8");
  ll = "  locks: {disks: []}";
  robot_fails(9, ll, 9, col_of(ll, "[]"),
              "robot.locks.disks: expected a list of 1 to 64 integers, got an empty list");
  tl = "  tendons: {pitch_radius: 4.25e-3, friction: 2.5}";
  robot_fails(8, tl, 8, col_of(tl, "2.5"),
              "robot.tendons.friction: expected a number in [0, 2], got 2.5");
  tl = "  tendons: {pitch_radius: 4.25e-3, end_disk: 0}";
  robot_fails(8, tl, 8, col_of(tl, "0}"),
              "robot.tendons.end_disk: expected an integer in 1..16, got 0");
  tl = "  tendons: {pitch_radius: 4.25e-3, end_disk: [16, 16]}";
  robot_fails(8, tl, 8, col_of(tl, "[16"),
              "robot.tendons.end_disk: expected a list of 3 integers, got a list of 2");
  tl = "  central_backbone: {radius: 0.5e-3, inner_radius: 0.5e-3}";
  robot_fails(6, tl, 6, col_of(tl, "0.5e-3}"),
              "robot.central_backbone.inner_radius: expected a number less than radius");
  robot_fails(2, "  length: 0.24\n  disk_radius: 4.0e-3", 3, 16,
              "robot.disk_radius: expected a number greater than the pitch radii");
  robot_fails(2, "  length: 0.24\n  disk_mass: -1.0e-3", 3, 14,
              "robot.disk_mass: -1.0e-3 kg is outside the plausible range [0, 10] kg");
  test_robot_plausible();
  test_lock_model();
  tl = "  tendons: {pitch_radius: 4.25e-3, pretension: 0.1, pretension_g: 50}";
  robot_fails(8, tl, 8, col_of(tl, "50"),
              "robot.tendons.pretension_g: give either 'pretension' or 'pretension_g', not both");
  /* non-finite */
  robot_fails(2, "  length: .nan", 2, 11, "robot.length: expected a finite number, got \".nan\"");
  robot_fails(4, "  youngs_modulus: .inf", 4, 19,
              "robot.youngs_modulus: expected a finite number, got \".inf\"");
  robot_fails(4, "  youngs_modulus: 1e999", 4, 19,
              "robot.youngs_modulus: expected a finite number, got \"1e999\"");
  /* duplicate key */
  robot_fails(9, "  locks: {disks: [0, 8, 16]}\n  length: 0.3", 10, 3,
              "duplicate key 'length' in robot (first at 2:3)");
  tl = "  tendons: {pitch_radius: 4.25e-3, friction: 0.1, friction: 0.2}";
  robot_fails(8, tl, 8, col_of(tl, "friction: 0.2"),
              "duplicate key 'friction' in robot.tendons (first at 8:");
  /* unsupported YAML */
  robot_fails(2, "  length: &l 0.24", 2, 11, "anchors (&name) are not supported");
  robot_fails(2, "  length: !!float 0.24", 2, 11, "tags (!tag) are not supported");
}

/* ------------------------------------------------- sequence, inline */

static void test_sequence_values(void) {
  char err[512] = "";
  tdcr_robot* r = base_robot();
  tdcr_sequence* s =
      tdcr_sequence_load_string(doc_with(SEQ, 0, NULL), "dir/sub/s.yaml", r, err, sizeof err);
  if (!s) fprintf(stderr, "%s\n", err);
  CHECK(s != NULL);
  if (s) {
    CHECK(s->path == NULL);
    CHECK(strcmp(s->robot_path, "dir/sub/r.yaml") == 0);
    CHECK(s->n_step == 2 && s->step[0].line == 4 && s->step[1].line == 6);
    CHECK_NEAR(s->step[0].tension[0], 2.0, 0.0);
    CHECK_NEAR(s->step[1].tension[1], 2.4516625, 1e-12);
    CHECK_NEAR(s->step[0].gravity[2], -9.81, 1e-15);
    CHECK(s->step[1].n_load == 1 && s->step[1].load[0].disk == 16);
    CHECK_NEAR(s->step[1].load[0].force[1], 0.02, 1e-15);
    CHECK(tdcr_sequence_check(s, r, err, sizeof err) == TDCR_OK);
  }
  tdcr_sequence_destroy(s);
  /* locks in any order are sorted; no gravity means zeros; absolute path kept;
   * the robot key may be left out when the caller gives the robot */
  s = tdcr_sequence_load_string(
      "robot: /abs/r.yaml\nsteps:\n  - {lock: [16, 0, 8], tension: [0, 0, 1]}\n", "d/s.yaml", r,
      err, sizeof err);
  CHECK(s != NULL);
  if (s) {
    CHECK(strcmp(s->robot_path, "/abs/r.yaml") == 0);
    CHECK(s->step[0].n_lock == 3 && s->step[0].lock[0] == 0 && s->step[0].lock[1] == 8 &&
          s->step[0].lock[2] == 16);
    CHECK_NEAR(s->step[0].gravity[2], 0.0, 0.0);
  }
  tdcr_sequence_destroy(s);
  s = tdcr_sequence_load_string(doc_with(SEQ, 1, NULL), "s.yaml", r, err, sizeof err);
  CHECK(s != NULL && s->robot_path == NULL);
  tdcr_sequence_destroy(s);
  tdcr_robot_destroy(r);
}

static void test_sequence_errors(void) {
  tdcr_robot* r = base_robot();
  CHECK(r != NULL);
  if (!r) return;
  /* lock on a disk with no mechanism */
  const char* l = "  - lock: [0, 5]";
  seq_fails(r, 6, l, 6, col_of(l, "5"),
            "steps[1]: disk 5 has no locking mechanism (mechanisms on disks 0, 8, 16)");
  /* a step with no lock */
  seq_fails(r, 6, "  - lock: []", 6, 11, "steps[1]: at least one lock must be engaged");
  seq_fails(r, 4, "  -", 5, 5, "steps[0]: at least one lock must be engaged (no 'lock' key)");
  /* a disk locked twice */
  l = "  - lock: [8, 0, 8]";
  seq_fails(r, 6, l, 6, col_of(l, "8]"), "steps[1]: disk 8 is locked twice");
  /* negative, non-finite tension */
  l = "    tension: [2.0, -1, 0]";
  seq_fails(r, 5, l, 5, col_of(l, "-1"),
            "steps[0].tension[1]: -1 N is outside the plausible range [0, 10000] N");
  l = "    tension_g: [0, .nan, 0]";
  seq_fails(r, 7, l, 7, col_of(l, ".nan"),
            "steps[1].tension_g[1]: expected a finite number, got \".nan\"");
  /* wrong tension count: against the robot, or against step 1 without one */
  seq_fails(r, 5, "    tension: [2.0, 0]", 5, 14,
            "steps[0].tension: expected a list of 3 numbers, got a list of 2");
  seq_fails(r, 7, "    tension_g: [0, 250]", 7, 16,
            "steps[1].tension_g: expected a list of 3 numbers, got a list of 2");
  seq_fails(r, 5, "    tension: [2.0, 0, 0]\n    tension_g: [1, 0, 0]", 6, 16,
            "steps[0].tension_g: give either 'tension' or 'tension_g', not both");
  seq_fails(r, 5, NULL, 4, 5, "steps[0]: missing key 'tension' (or 'tension_g')");
  /* loads */
  l = "    loads: [{disk: 17}]";
  seq_fails(r, 8, l, 8, col_of(l, "17"),
            "steps[1].loads[0].disk: expected an integer in 1..16, got 17");
  l = "    loads: [{disk: 1}, {disk: 1}, {disk: 1}, {disk: 1}, {disk: 1}, {disk: 1}, "
      "{disk: 1}, {disk: 1}, {disk: 1}]";
  /* refused while reading, at the first load past the limit (issue 23) */
  seq_fails(r, 8, l, 8, 13 + 8 * 11, "steps[1].loads[8]: more than 8 loads in a step (the limit)");
  l = "    loads: [{disk: 16, force: [0, 1]}]";
  seq_fails(r, 8, l, 8, col_of(l, "[0, 1]"),
            "steps[1].loads[0].force: expected a list of 3 numbers, got a list of 2");
  /* robot key needed when no robot is given */
  seq_fails(NULL, 1, NULL, 1, 1, "missing top-level key 'robot'");
  /* other shapes */
  seq_fails(r, 4, "  - lock: [0]\n    tensions: [1, 0, 0]", 5, 5,
            "unknown key 'tensions' in steps[0] (allowed: lock, tension, tension_g, displacement, "
            "displacement_mm, friction_direction, loads, path)");
  seq_fails(r, 2, "gravity: [0, 0]", 2, 10, "gravity: expected a list of 3 numbers");
  {
    char err[512] = "";
    tdcr_sequence* s =
        tdcr_sequence_load_string("robot: r.yaml\nsteps: {}\n", "s.yaml", r, err, sizeof err);
    CHECK(s == NULL && has_prefix(err, "s.yaml:2:8: steps: expected a list, got a mapping"));
    s = tdcr_sequence_load_string("robot: r.yaml\nsteps: []\n", "s.yaml", r, err, sizeof err);
    CHECK(s == NULL && has_prefix(err, "s.yaml:2:8: steps: expected at least one step"));
  }
  tdcr_robot_destroy(r);
}

/* tdcr_sequence_check on sequences built in code */
static void test_sequence_check(void) {
  char err[512] = "";
  tdcr_robot* r = tdcr_robot_create(16, 3, 3, 3); /* locks at 0, 8, 16 */
  CHECK(r != NULL);
  if (!r) return;
  tdcr_step st[2];
  memset(st, 0, sizeof st);
  st[0].n_lock = 1;
  st[1].n_lock = 2;
  st[1].lock[1] = 8;
  st[1].tension[0] = 1.0;
  st[1].line = 7;
  tdcr_sequence s = {.n_step = 2, .step = st};
  CHECK(tdcr_sequence_check(&s, r, err, sizeof err) == TDCR_OK);
  st[1].lock[1] = 5;
  CHECK(tdcr_sequence_check(&s, r, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "line 7: steps[1]: disk 5 has no locking mechanism"));
  s.path = "s.yaml";
  CHECK(tdcr_sequence_check(&s, r, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "s.yaml:7: steps[1]: disk 5"));
  st[1].lock[1] = 8;
  st[0].n_lock = 0;
  CHECK(tdcr_sequence_check(&s, r, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "steps[0]: at least one lock must be engaged"));
  st[0].n_lock = 1;
  st[1].tension[2] = -0.5;
  CHECK(tdcr_sequence_check(&s, r, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "s.yaml:7: steps[1]: tension of tendon 3 must be finite and >= 0"));
  st[1].tension[2] = 0.0;
  st[1].tension[3] = 1.0; /* a fourth tendon on a three-tendon robot */
  CHECK(tdcr_sequence_check(&s, r, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "s.yaml:7: steps[1]: tension given for tendon 4"));
  st[1].tension[3] = 0.0;
  st[1].lock[0] = 8;
  st[1].lock[1] = 0;
  CHECK(tdcr_sequence_check(&s, r, err, sizeof err) == TDCR_EINVAL);
  st[1].lock[0] = 0;
  st[1].lock[1] = 8;
  st[1].n_load = 1;
  st[1].load[0].disk = 0;
  CHECK(tdcr_sequence_check(&s, r, err, sizeof err) == TDCR_EINVAL);
  st[1].load[0].disk = 16;
  CHECK(tdcr_sequence_check(&s, r, err, sizeof err) == TDCR_OK);
  tdcr_robot_destroy(r);
}

/* ------------------------------------------------- YAML tree, readers */

static void test_ydoc_tree(void) {
  char err[512] = "";
  tdcr_ydoc* doc = NULL;
  tdcr_status st = tdcr_ydoc_load_string(
      "a:\n"
      "  b: [1, 2.5, -3e-1]\n"
      "  c: {d: true, e: \"x y\"}\n"
      "f: ~\n"
      "g: 'true'\n",
      "t.yaml", &doc, err, sizeof err);
  CHECK(st == TDCR_OK && doc != NULL);
  if (!doc) return;
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  CHECK(strcmp(tdcr_ydoc_name(doc), "t.yaml") == 0);
  CHECK(tdcr_ynode_kind(root) == TDCR_YMAPPING && tdcr_ynode_size(root) == 3);
  CHECK(tdcr_ynode_line(root) == 1 && tdcr_ynode_col(root) == 1 && !*tdcr_ynode_path(root));
  CHECK(strcmp(tdcr_ynode_text(tdcr_ynode_key(root, 1)), "f") == 0);
  const tdcr_ynode* a = tdcr_ynode_get(root, "a");
  CHECK(a && tdcr_ynode_line(a) == 2 && tdcr_ynode_col(a) == 3);
  const tdcr_ynode* b = tdcr_ynode_get(a, "b");
  CHECK(b && tdcr_ynode_kind(b) == TDCR_YSEQUENCE && tdcr_ynode_size(b) == 3);
  CHECK(b && strcmp(tdcr_ynode_path(b), "a.b") == 0);
  const tdcr_ynode* b2 = tdcr_ynode_item(b, 2);
  CHECK(b2 && tdcr_ynode_line(b2) == 2 && tdcr_ynode_col(b2) == 15);
  CHECK(b2 && strcmp(tdcr_ynode_path(b2), "a.b[2]") == 0 && !tdcr_ynode_quoted(b2));
  CHECK(tdcr_ynode_item(b, 3) == NULL && tdcr_ynode_key(b, 0) == NULL);
  CHECK(tdcr_ynode_get(b, "x") == NULL && tdcr_ynode_get(a, "zz") == NULL);
  double v[3] = {0, 0, 0};
  int n = 0;
  CHECK(tdcr_ynode_doubles(b, 1, 3, NULL, v, &n, err, sizeof err) == TDCR_OK && n == 3);
  CHECK_NEAR(v[2], -0.3, 1e-16);
  int ints[3];
  CHECK(tdcr_ynode_ints(b, 3, 3, 0, 9, ints, NULL, err, sizeof err) == TDCR_EPARSE);
  CHECK(has_prefix(err, "t.yaml:2:10: a.b[1]: expected an integer, got \"2.5\""));
  const tdcr_ynode* c = tdcr_ynode_get(a, "c");
  int flag = 0;
  const char* text = NULL;
  CHECK(tdcr_ynode_bool(tdcr_ynode_get(c, "d"), &flag, err, sizeof err) == TDCR_OK && flag == 1);
  CHECK(tdcr_ynode_string(tdcr_ynode_get(c, "e"), &text, err, sizeof err) == TDCR_OK);
  CHECK(text && strcmp(text, "x y") == 0 && tdcr_ynode_quoted(tdcr_ynode_get(c, "e")));
  const tdcr_ynode* f = tdcr_ynode_get(root, "f");
  CHECK(f && tdcr_ynode_is_null(f));
  CHECK(tdcr_ynode_string(f, &text, err, sizeof err) == TDCR_EPARSE);
  CHECK(has_prefix(err, "t.yaml:4:4: f: expected a string, got null"));
  /* a quoted 'true' is a string, not a boolean */
  CHECK(tdcr_ynode_bool(tdcr_ynode_get(root, "g"), &flag, err, sizeof err) == TDCR_EPARSE);
  CHECK(tdcr_ynode_expect(a, TDCR_YSEQUENCE, err, sizeof err) == TDCR_EPARSE);
  CHECK(has_prefix(err, "t.yaml:2:3: a: expected a list, got a mapping"));
  static const char* const keys[] = {"a", "f", NULL};
  CHECK(tdcr_ymap_check_keys(root, keys, err, sizeof err) == TDCR_EPARSE);
  CHECK(has_prefix(err, "t.yaml:5:1: unknown top-level key 'g' (allowed: a, f)"));
  CHECK(tdcr_ymap_missing(c, "q", err, sizeof err) == TDCR_EPARSE);
  CHECK(has_prefix(err, "t.yaml:3:6: a.c: missing key 'q'"));
  CHECK(tdcr_ynode_error(b2, TDCR_EINVAL, err, sizeof err, "custom %d", 7) == TDCR_EINVAL);
  CHECK(strcmp(err, "t.yaml:2:15: custom 7") == 0);
  CHECK(tdcr_ynode_error(b2, TDCR_EINVAL, NULL, 0, "no buffer") == TDCR_EINVAL);
  tdcr_ydoc_destroy(doc);
  tdcr_ydoc_destroy(NULL);
}

/* statuses of the YAML layer, one per class of bad input */
static void test_ydoc_statuses(void) {
  char err[512] = "";
  tdcr_ydoc* doc = (tdcr_ydoc*)&err; /* must be reset to NULL on failure */
  CHECK(tdcr_ydoc_load_string("a: [1\n", "t.yaml", &doc, err, sizeof err) == TDCR_EPARSE);
  CHECK(doc == NULL && has_prefix(err, "t.yaml:2:1: syntax error: "));
  CHECK(tdcr_ydoc_load_string("a: 1\na: 2\n", "t.yaml", &doc, err, sizeof err) == TDCR_EPARSE);
  CHECK(doc == NULL && has_prefix(err, "t.yaml:2:1: duplicate key 'a' in the top-level mapping"));
  CHECK(tdcr_ydoc_load_string("a: &x 1\nb: *x\n", "t.yaml", &doc, err, sizeof err) == TDCR_EPARSE);
  CHECK(tdcr_ydoc_load_string("# only a comment\n", "t.yaml", &doc, err, sizeof err) ==
        TDCR_EPARSE);
  CHECK(has_prefix(err, "t.yaml:"));
  CHECK(tdcr_ydoc_load_string("[a, b]: 1\n", "t.yaml", &doc, err, sizeof err) == TDCR_EPARSE);
  CHECK(has_prefix(err, "t.yaml:1:1: mapping keys must be scalars"));
  CHECK(tdcr_ydoc_load("/nonexistent/x.yaml", &doc, err, sizeof err) == TDCR_EIO);
  CHECK(doc == NULL && has_prefix(err, "/nonexistent/x.yaml: cannot open"));
  /* deep nesting is refused, not a stack overflow */
  char deep[400];
  memset(deep, '[', 300);
  deep[300] = 0;
  CHECK(tdcr_ydoc_load_string(deep, "t.yaml", &doc, err, sizeof err) == TDCR_EPARSE);
  CHECK(tdcr_ydoc_load_string("x: abc\ny: .nan\nz: -1\nw: 1.5\nv: yes\n", NULL, &doc, err,
                              sizeof err) == TDCR_OK);
  if (!doc) return;
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  static const tdcr_yrange pos = {0.0, HUGE_VAL, TDCR_YOPEN_LO};
  double d = 42.0;
  int i = 42;
  CHECK(tdcr_ynode_double(tdcr_ynode_get(root, "x"), NULL, &d, err, sizeof err) == TDCR_EPARSE);
  CHECK(has_prefix(err, "<string>:1:4: x: expected a finite number, got \"abc\""));
  CHECK(tdcr_ynode_double(tdcr_ynode_get(root, "y"), NULL, &d, err, sizeof err) == TDCR_EINVAL);
  CHECK(tdcr_ynode_double(tdcr_ynode_get(root, "z"), &pos, &d, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "<string>:3:4: z: expected a number > 0, got -1"));
  CHECK_NEAR(d, 42.0, 0.0); /* untouched on failure */
  CHECK(tdcr_ynode_int(tdcr_ynode_get(root, "w"), 0, 9, &i, err, sizeof err) == TDCR_EPARSE);
  CHECK(tdcr_ynode_int(tdcr_ynode_get(root, "z"), 0, INT_MAX, &i, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "<string>:3:4: z: expected an integer >= 0, got -1"));
  CHECK(i == 42);
  CHECK(tdcr_ynode_bool(tdcr_ynode_get(root, "v"), &i, err, sizeof err) == TDCR_EPARSE);
  CHECK(has_prefix(err, "<string>:5:4: v: expected true or false, got \"yes\""));
  tdcr_ydoc_destroy(doc);
}

/* numbers are read the same whatever LC_NUMERIC a program sets */
static void test_locale(void) {
  const char* names[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "C.UTF-8", NULL};
  int set = 0;
  for (int k = 0; names[k] && !set; k++) set = setlocale(LC_NUMERIC, names[k]) != NULL;
  char err[512] = "";
  tdcr_ydoc* doc = NULL;
  double d = 0.0;
  CHECK(tdcr_ydoc_load_string("x: 0.25\n", NULL, &doc, err, sizeof err) == TDCR_OK);
  if (doc)
    CHECK(tdcr_ynode_double(tdcr_ynode_get(tdcr_ydoc_root(doc), "x"), NULL, &d, err, sizeof err) ==
          TDCR_OK);
  CHECK_NEAR(d, 0.25, 0.0);
  tdcr_ydoc_destroy(doc);
  setlocale(LC_NUMERIC, "C");
}

/* ---------------------------------------------------------- lifecycle */

static void test_lifecycle(void) {
  char err[512] = "";
  tdcr_robot_destroy(NULL);
  tdcr_sequence_destroy(NULL);
  CHECK(tdcr_robot_create(0, 3, 3, 2) == NULL);
  CHECK(tdcr_robot_create(16, 0, 3, 2) == NULL);
  CHECK(tdcr_robot_create(16, 3, 3, 0) == NULL);
  CHECK(tdcr_robot_create(2, 3, 3, 4) == NULL); /* more locks than disks 0..2 */
  CHECK(tdcr_robot_create(TDCR_MAX_DISKS + 1, 3, 3, 2) == NULL);
  tdcr_robot* r = tdcr_robot_create(16, 3, 3, 3);
  CHECK(r != NULL);
  if (!r) return;
  CHECK(r->lock_disk[0] == 0 && r->lock_disk[1] == 8 && r->lock_disk[2] == 16);
  CHECK(tdcr_robot_has_lock(r, 16) && !tdcr_robot_has_lock(r, 15));
  CHECK_NEAR(r->tendon_angle[1], 2.0 * PI / 3.0, 1e-15);
  CHECK_NEAR(r->backbone_angle[0], PI / 3.0, 1e-15);
  CHECK(r->tendon_end[2] == 16 && r->path == NULL);
  CHECK_NEAR(r->seg_length, r->length / 16.0, 1e-18);
  CHECK(r->EI_c > 0.0 && r->EI_b > 0.0 && r->GJ > 0.0);
  tdcr_robot* c = tdcr_robot_copy(r);
  CHECK(c != NULL);
  if (c) {
    CHECK(c->disk_mass != r->disk_mass && c->lock_disk != r->lock_disk);
    CHECK(c->lock_disk[1] == 8 && c->n_lock == 3);
    CHECK_NEAR(c->GJ, r->GJ, 0.0);
    c->lock_disk[1] = 4;
    CHECK(r->lock_disk[1] == 8);
  }
  tdcr_robot_destroy(c);
  tdcr_robot* one = tdcr_robot_create(16, 3, 3, 1);
  CHECK(one && one->lock_disk[0] == 0);
  tdcr_robot_destroy(one);
  /* finalize: derived values follow edits; bad values are refused */
  r->r_central = 1.0e-3;
  CHECK(tdcr_robot_finalize(r, err, sizeof err) == TDCR_OK);
  CHECK_NEAR(r->EI_c, r->youngs * PI / 4.0 * 1.0e-12, 1e-15);
  r->length = -1.0;
  CHECK(tdcr_robot_finalize(r, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "robot: length must be > 0"));
  r->length = 0.24;
  r->lock_disk[2] = 8;
  CHECK(tdcr_robot_finalize(r, err, sizeof err) == TDCR_EINVAL);
  CHECK(has_prefix(err, "robot: lock disks must be strictly ascending"));
  r->lock_disk[2] = 16;
  r->friction = nan("");
  CHECK(tdcr_robot_finalize(r, NULL, 0) == TDCR_EINVAL);
  tdcr_robot_destroy(r);
  /* status names */
  for (int s = TDCR_OK; s <= TDCR_ENOPLAN; s++) {
    const char* name = tdcr_status_str((tdcr_status)s);
    CHECK(name != NULL && *name);
    for (int t = TDCR_OK; t < s; t++) CHECK(strcmp(name, tdcr_status_str((tdcr_status)t)) != 0);
  }
  CHECK(tdcr_status_str((tdcr_status)99) != NULL);
  /* file-level failures of the loaders */
  CHECK(tdcr_robot_load("/nonexistent/r.yaml", err, sizeof err) == NULL);
  CHECK(has_prefix(err, "/nonexistent/r.yaml: cannot open"));
  CHECK(tdcr_sequence_load("/nonexistent/s.yaml", NULL, err, sizeof err) == NULL);
  CHECK(tdcr_robot_load_string("robot: [1", "x.yaml", NULL, 0) == NULL); /* err nullable */
}

/* per-step tension paths and the planner's top-level scene keys */
static void test_sequence_paths(void) {
  tdcr_robot* r = tdcr_robot_create(16, 3, 3, 3);
  CHECK(r != NULL);
  if (!r) return;
  const char* head =
      "robot: r.yaml\n"
      "obstacles: [{sphere: {center: [0, 0, 0.3], radius: 0.01}}]\n"
      "workspace: {min: [-1, -1, -1], max: [1, 1, 1]}\n"
      "steps:\n"
      "  - lock: [0]\n"
      "    tension: [1, 0, 0]\n";
  char yaml[2048], err[512] = "";
  snprintf(yaml, sizeof yaml,
           "%s"
           "    path: [{tension: [0, 0, 0], tip: [0, 0, 0.24]}, {tension: [1, 0, 0]}]\n"
           "  - lock: [0, 8]\n"
           "    tension: [0, 2, 0]\n"
           "    path:\n"
           "      - {tension: [1, 0, 0]}\n"
           "      - {tension: [1.5, 1, 0], tip: [0.01, 0.02, 0.2]}\n"
           "      - {tension: [0, 2, 0]}\n",
           head);
  tdcr_sequence* s = tdcr_sequence_load_string(yaml, "s.yaml", r, err, sizeof err);
  CHECK(s != NULL);
  if (s) {
    CHECK(s->paths != NULL && s->paths[0].n_point == 2 && s->paths[1].n_point == 3);
    CHECK_NEAR(s->paths[0].tip[2], 0.24, 0.0);
    CHECK(isnan(s->paths[0].tip[3]));
    CHECK_NEAR(s->paths[1].tension[1 * TDCR_MAX_TENDONS + 0], 1.5, 0.0);
    CHECK_NEAR(s->paths[1].tension[1 * TDCR_MAX_TENDONS + 1], 1.0, 0.0);
    CHECK_NEAR(s->paths[1].tip[3 + 1], 0.02, 0.0);
    tdcr_sequence_destroy(s);
  }
  /* no path: n_point 0 */
  snprintf(yaml, sizeof yaml, "%s", head);
  s = tdcr_sequence_load_string(yaml, "s.yaml", r, err, sizeof err);
  CHECK(s != NULL && s->paths && s->paths[0].n_point == 0);
  tdcr_sequence_destroy(s);
  /* a path must start where the previous step ended (zero before the first) */
  snprintf(yaml, sizeof yaml, "%s    path: [{tension: [0.5, 0, 0]}, {tension: [1, 0, 0]}]\n", head);
  CHECK(tdcr_sequence_load_string(yaml, "s.yaml", r, err, sizeof err) == NULL);
  CHECK(has_prefix(err, "s.yaml:7:12: steps[0]: a path starts at the straight start's"));
  /* and end at the step's tensions */
  snprintf(yaml, sizeof yaml, "%s    path: [{tension: [0, 0, 0]}, {tension: [1, 0.1, 0]}]\n", head);
  CHECK(tdcr_sequence_load_string(yaml, "s.yaml", r, err, sizeof err) == NULL);
  CHECK(has_prefix(err, "s.yaml:7:34: steps[0]: a path ends at the step's own tensions"));
  snprintf(yaml, sizeof yaml, "%s    path: [{tension: [1, 0, 0]}]\n", head);
  CHECK(tdcr_sequence_load_string(yaml, "s.yaml", r, err, sizeof err) == NULL);
  CHECK(has_prefix(err, "s.yaml:7:11: steps[0]: a path has at least two waypoints (got 1)"));
  snprintf(yaml, sizeof yaml, "%s    path: [{tension: [0, 0]}, {tension: [1, 0, 0]}]\n", head);
  CHECK(tdcr_sequence_load_string(yaml, "s.yaml", r, err, sizeof err) == NULL);
  CHECK(has_prefix(err, "s.yaml:7:22: steps[0].path[0].tension: expected a list of 3 numbers"));
  snprintf(yaml, sizeof yaml, "%s    path: [{tension: [0, 0, 0], tips: [0, 0, 0]}, {}]\n", head);
  CHECK(tdcr_sequence_load_string(yaml, "s.yaml", r, err, sizeof err) == NULL);
  CHECK(has_prefix(err, "s.yaml:7:33: unknown key 'tips' in steps[0].path[0]"));
  tdcr_robot_destroy(r);
}

int main(void) {
  test_config_robots();
  test_config_sequences();
  test_robot_values();
  test_robot_errors();
  test_sequence_values();
  test_sequence_errors();
  test_sequence_check();
  test_sequence_paths();
  test_ydoc_tree();
  test_ydoc_statuses();
  test_locale();
  test_lifecycle();
  return check_report("test_yaml");
}
