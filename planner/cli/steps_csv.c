/* steps_csv.c: `lockplan solve --steps-csv FILE`: one row per step of a
 * solve report, beside the shape CSV (one row per disk) or any report: what
 * each step asked for and how its solve went, read back out of the report
 * tree (output.c), so the two never disagree.
 *
 * Columns, the unit in each name: step (1-based), index (0-based),
 * converged (1/0), status, iterations, evaluations, residual_Nm (the
 * equilibrium residual), constraint_residual_m (of the locked lengths),
 * solve_time_s (median of the repetitions), repetitions, model, locks (the
 * locked disks, ';'-separated), tension_1_N .. tension_K_N (applied, with
 * pretension), displacement_1_m .. displacement_K_m (each tendon's
 * displacement: path-length change plus stretch, docs/displacement.md),
 * tip_x_m, tip_y_m, tip_z_m (empty when the step did not converge). Numbers are the shortest that
 * read back to the report's. The rows are written while the report streams (cli_report_step), so a
 * long solve keeps neither in memory. */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cli_internal.h"

static void field_num(FILE* f, const json_t* v) {
  fputc(',', f);
  if (json_is_integer(v)) {
    fprintf(f, "%" JSON_INTEGER_FORMAT, json_integer_value(v));
  } else if (json_is_real(v)) {
    char buf[40];
    cli_shortest(buf, sizeof buf, json_real_value(v));
    fputs(buf, f);
  }
}

/* a string field; ours never hold a quote, a comma or a line break, but a
 * message could, so such a field is quoted as RFC 4180 says */
static void field_str(FILE* f, const json_t* v) {
  const char* s = json_is_string(v) ? json_string_value(v) : "";
  fputc(',', f);
  if (!strpbrk(s, ",\"\n\r")) {
    fputs(s, f);
    return;
  }
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"') fputc('"', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

static void row(FILE* f, const json_t* step, int n_tendon) {
  size_t i;
  json_t* v;
  fprintf(f, "%" JSON_INTEGER_FORMAT, json_integer_value(json_object_get(step, "step")));
  field_num(f, json_object_get(step, "index"));
  fprintf(f, ",%d", json_is_true(json_object_get(step, "converged")));
  field_str(f, json_object_get(step, "status"));
  static const char* const nums[] = {"iterations",          "evaluations",  "residual",
                                     "constraint_residual", "solve_time_s", "repetitions"};
  for (i = 0; i < sizeof nums / sizeof nums[0]; i++) field_num(f, json_object_get(step, nums[i]));
  field_str(f, json_object_get(step, "model"));
  fputc(',', f);
  json_array_foreach(json_object_get(step, "locks"), i, v) {
    fprintf(f, "%s%" JSON_INTEGER_FORMAT, i ? ";" : "", json_integer_value(v));
  }
  json_t* t = json_object_get(step, "tensions");
  for (int k = 0; k < n_tendon; k++) field_num(f, json_array_get(t, (size_t)k));
  json_t* dv = json_object_get(step, "displacements");
  for (int k = 0; k < n_tendon; k++) field_num(f, json_array_get(dv, (size_t)k));
  json_t* disks = json_object_get(step, "disks");
  json_t* tip = json_object_get(json_array_get(disks, json_array_size(disks) - 1), "position");
  for (size_t c = 0; c < 3; c++) field_num(f, json_array_get(tip, c));
  fputc('\n', f);
}

void cli_steps_csv_header(FILE* f, int n_tendon) {
  fputs(
      "step,index,converged,status,iterations,evaluations,residual_Nm,constraint_residual_m,"
      "solve_time_s,repetitions,model,locks",
      f);
  for (int k = 1; k <= n_tendon; k++) fprintf(f, ",tension_%d_N", k);
  for (int k = 1; k <= n_tendon; k++) fprintf(f, ",displacement_%d_m", k);
  fputs(",tip_x_m,tip_y_m,tip_z_m\n", f);
}

void cli_steps_csv_row(FILE* f, const json_t* step, int n_tendon) {
  row(f, step, n_tendon);
}
