/* calib_cli.h: what cmd_calibrate.c and calib_report.c share. */
#ifndef LOCKPLAN_CALIB_CLI_H
#define LOCKPLAN_CALIB_CLI_H

#include "cli_internal.h"
#include "tdcr_calibrate.h"

/* The report of a calibration (keys in configs/measurements/README.md):
 * measurements, robot, algorithm, objective, parameters, train, test,
 * statistics (Table I's layout), readings, evaluations, solves,
 * nlopt_result, time_s. Returns a new reference, or NULL on no memory. */
json_t* cli_calib_report(const char* input, const tdcr_measurements* m, const tdcr_calib_opts* o,
                         const tdcr_calib_result* res);

#endif /* LOCKPLAN_CALIB_CLI_H */
