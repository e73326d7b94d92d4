/* library.c: what every module shares that is not numerics: the version at
 * run time (tdcr_version.h), the clock (tdcr_clock.h), the message
 * formatters (tdcr_errf, and model_fail for a data's errmsg), and the one
 * switch of GSL's process-global state that a program must set
 * (tdcr_model.h). */
#define _POSIX_C_SOURCE 200809L

#include <stdarg.h>
#include <stdio.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "model_internal.h"
#include "tdcr_model.h"
#include "tdcr_version.h"
#include "tdcr_clock.h"

const char* tdcr_version(void) {
  return TDCR_VERSION_STRING;
}

void tdcr_gsl_error_handler_off(void) {
  gsl_set_error_handler_off();
}

double tdcr_clock_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

tdcr_status tdcr_verrf(tdcr_status s, char* err, size_t err_sz, const char* fmt, va_list ap) {
  if (err && err_sz > 0) vsnprintf(err, err_sz, fmt, ap);
  return s;
}

tdcr_status tdcr_errf(tdcr_status s, char* err, size_t err_sz, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  tdcr_verrf(s, err, err_sz, fmt, ap);
  va_end(ap);
  return s;
}

tdcr_status model_fail(tdcr_data* d, tdcr_status s, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(d->errmsg, sizeof d->errmsg, fmt, ap);
  va_end(ap);
  return s;
}
