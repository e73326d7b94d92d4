/* draw_out.c: pictures in lockplan's commands: the `--draw OUT` option of
 * plan and path and the `draw` command share the writing (atomic, format
 * from the extension) and the caption of a plan.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli_internal.h"

int cli_draw_write(const char* cmd, const char* path, const tdcr_drawing* const* drs, int n,
                   const tdcr_draw_opts* o) {
  tdcr_draw_format fmt;
  char err[1024] = "";
  if (tdcr_draw_format_from_path(path, &fmt) != 0) {
    fprintf(stderr, "lockplan %s: '%s': a picture's name ends in .png, .svg or .html\n", cmd, path);
    return CLI_EXIT_INPUT;
  }
  cli_output out;
  if (cli_output_open(&out, path, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan %s: %s\n", cmd, err);
    return CLI_EXIT_IO;
  }
  tdcr_status st = tdcr_draw_write(drs, n, o, fmt, out.f, err, sizeof err);
  if (st != TDCR_OK) {
    cli_output_abort(&out);
    fprintf(stderr, "lockplan %s: %s: %s\n", cmd, path, err[0] ? err : tdcr_status_str(st));
    return st == TDCR_EINVAL ? CLI_EXIT_INPUT : CLI_EXIT_IO;
  }
  if (cli_output_commit(&out, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan %s: %s\n", cmd, err);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

/* a number or "n/a" */
static void g4(char* buf, size_t n, double x, const char* unit) {
  if (isfinite(x))
    snprintf(buf, n, "%.3g %s", x, unit);
  else
    snprintf(buf, n, "n/a");
}

void cli_plan_caption(char* buf, size_t n, const cli_plan_summary* s) {
  char c3[64], c6[64];
  g4(c3, sizeof c3, s->cmi3, "m^3/N^3");
  g4(c6, sizeof c6, s->cmi6, "rad^3/N^6");
  snprintf(buf, n,
           "plan %s (%s): goal %s\n"
           "worst disk error %.2f mm (%.2f %% of length)\n"
           "CMI3 %s\nCMI6 %s\nobjective: %s on %s",
           s->structure ? s->structure : "?", s->origin ? s->origin : "?",
           s->reached ? "reached" : "NOT reached", 1e3 * s->worst_disk, s->worst_disk_pct, c3, c6,
           s->objective ? s->objective : "none", s->measure ? s->measure : "cmi6");
}
