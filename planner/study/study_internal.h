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
} study_sample_spec;

/* Read targets.sample (a mapping). Returns TDCR_OK or a parse error. */
tdcr_status study_sample_parse(const tdcr_ynode* v, study_sample_spec* sp, char* err,
                               size_t err_sz);

/* Target k of the sample: a random sequence on a random design (each from
 * its own seed, the study's designs made already), solved with the model,
 * taken as a goal. *out is owned by the caller. */
tdcr_status study_sample_target(const tdcr_study* s, const study_sample_spec* sp, int k,
                                tdcr_goal** out, char* name, size_t name_sz, char* err,
                                size_t err_sz);

#endif /* TDCR_STUDY_INTERNAL_H */
