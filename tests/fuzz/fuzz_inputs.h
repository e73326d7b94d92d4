/* fuzz_inputs.h: the fuzz target's file kinds and entry points, shared by
 * fuzz_inputs.c (the target) and fuzz_driver.c (the deterministic driver). */
#ifndef TDCR_FUZZ_INPUTS_H
#define TDCR_FUZZ_INPUTS_H

#include <stddef.h>
#include <stdint.h>

enum {
  FUZZ_ROBOT = 0,
  FUZZ_SEQUENCE,
  FUZZ_SEQUENCE_ROBOT,
  FUZZ_GOAL,
  FUZZ_GOAL_ROBOT,
  FUZZ_MEASUREMENTS,
  FUZZ_SWEEP,
  FUZZ_STUDY,
  FUZZ_SCENE,
  FUZZ_KINDS
};

/* configs/ folder of each kind (its files are the driver's seeds) */
extern const char* const fuzz_kind_dir[FUZZ_KINDS];

/* Where configs/ is (robot paths resolve there); loads paper-a. */
void fuzz_base_set(const char* src_dir);
void fuzz_base_clear(void);

/* One input of a kind; returns 1 if it loaded, 0 if refused (with a message). */
int fuzz_one(int kind, const char* text);

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

#endif
