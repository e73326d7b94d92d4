/* tdcr_clock.h: the monotonic clock behind every time limit and timing of
 * lockplan (part of the model library, lockplan::model). */
#ifndef TDCR_CLOCK_H
#define TDCR_CLOCK_H

#ifdef __cplusplus
extern "C" {
#endif

/* Monotonic wall clock, s (CLOCK_MONOTONIC: differences are durations). */
double tdcr_clock_s(void);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_CLOCK_H */
