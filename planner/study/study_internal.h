/* study_internal.h: declarations shared by the study files of planner/
 * (study_io.c, study_sample.c, study_plan.c, study_csv.c, study_file.c,
 * study_pool.c, study_summary.c); never included from another module. */
#ifndef TDCR_STUDY_INTERNAL_H
#define TDCR_STUDY_INTERNAL_H

#include <stdint.h>

#include "tdcr_clock.h"
#include "tdcr_math.h"
#include "tdcr_planner.h"
#include "tdcr_study.h"
#include "tdcr_yaml.h"

/* splitmix64 of x (one round): the hash that gives targets and plans their
 * own seeds. */
uint64_t study_mix(uint64_t x);

/* targets.sample: of a study file (study_sample.c) */
typedef struct study_sample_spec {
  int count;          /* shapes */
  unsigned long seed; /* sampling seed */
  int n_shape;        /* shapes, in turn: 's' or 'c' */
  char shape[2];
  int disks, portions;     /* terms of each goal: disk positions and/or portion bends */
  int every;               /* every k-th disk (positions) / stretches of k disks (bends) */
  double gravity[3];       /* m/s^2, base frame */
  double tension_fraction; /* tensions up to this fraction of tau_quarter */
  double tolerance;        /* m */
  double tolerance_angle;  /* rad */
  int line, col;           /* position of targets.sample (messages) */
} study_sample_spec;

/* The lazily made targets of a study (study_lazy.c). */
tdcr_status study_lazy_create(tdcr_study* s, const study_sample_spec* sp, int n_sample);
void study_lazy_destroy(struct tdcr_study_lazy* z);

/* A copy of base with its mechanisms on lock[0..n) (ascending). */
tdcr_robot* study_design_robot(const tdcr_robot* base, const int* lock, int n);

/* Read targets.sample (a mapping). Returns TDCR_OK or a parse error. */
tdcr_status study_sample_parse(const tdcr_ynode* v, const tdcr_robot* r, study_sample_spec* sp,
                               char* err, size_t err_sz);

/* Target k of the sample: a random sequence on a random design (each from
 * its own seed, the study's designs made already), solved with the model,
 * taken as a goal. *out is owned by the caller. */
tdcr_status study_sample_target(const tdcr_study* s, const study_sample_spec* sp, int k,
                                tdcr_goal** out, char* name, size_t name_sz, char* err,
                                size_t err_sz);

/* study_fingerprint.c: the 64-bit canonical hash of a YAML tree (comments,
 * layout and key order do not count; numbers count by value). */
uint64_t study_tree_hash(const tdcr_ynode* n);

/* Set s->fingerprint from the study's document (its robot and goal files
 * are read again for their content). Returns TDCR_OK or a load error. */
tdcr_status study_fingerprint(const tdcr_ydoc* doc, tdcr_study* s, char* err, size_t err_sz);

/* What differs between two fingerprints, as a phrase ("search.max_solves
 * changed (3000 in the file, 2000 now)", ...) into out. */
void study_fingerprint_diff(const char* file_fp, const char* now_fp, char* out, size_t sz);

/* study_csv.c: the fingerprint field of a row (its 21st field) into out.
 * Returns 0, or -1 if the line has not the row's fields. */
int study_csv_fingerprint(const char* line, char* out, size_t sz);

#endif /* TDCR_STUDY_INTERNAL_H */
