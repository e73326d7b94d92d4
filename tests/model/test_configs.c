/* test_configs.c: every shipped sequence in configs/sequences solves, with
 * both backbone-length methods, and every converged shape is finite. */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_model.h"

static int solve_file(const char* path, tdcr_length_method method) {
  char err[1024];
  tdcr_sequence* s0 = tdcr_sequence_load(path, NULL, err, sizeof err);
  if (!s0) {
    fprintf(stderr, "%s\n", err);
    return 0;
  }
  tdcr_robot* r = tdcr_robot_load(s0->robot_path, err, sizeof err);
  tdcr_sequence* s = r ? tdcr_sequence_load(path, r, err, sizeof err) : NULL;
  int ok = s != NULL;
  if (!ok) fprintf(stderr, "%s\n", err);
  tdcr_data* d = ok ? tdcr_data_create(r) : NULL;
  if (d) d->opts.length_method = method;
  for (int i = 0; ok && i < s->n_step; i++) {
    tdcr_status st = tdcr_solve_step(r, d, s->step + i);
    if (st != TDCR_OK) fprintf(stderr, "%s step %d: %s\n", path, i + 1, d->errmsg);
    ok = st == TDCR_OK && d->converged;
    for (int j = 0; ok && j < 3 * (r->n_disk + 1); j++) ok = isfinite(d->pos[j]);
  }
  if (d)
    printf("%-45s %-10s tip %+.5f %+.5f %+.5f m, %d portions\n", path,
           method == TDCR_LENGTH_CHORD ? "chord" : "quadrature", d->pos[3 * r->n_disk],
           d->pos[3 * r->n_disk + 1], d->pos[3 * r->n_disk + 2], d->n_portion);
  tdcr_data_destroy(d);
  tdcr_sequence_destroy(s);
  tdcr_sequence_destroy(s0);
  tdcr_robot_destroy(r);
  return ok;
}

int main(void) {
  gsl_set_error_handler_off();
  const char* root = getenv("TDCR_SOURCE_DIR");
  char dir[1024];
  snprintf(dir, sizeof dir, "%s/configs/sequences", root ? root : ".");
  DIR* dp = opendir(dir);
  CHECK(dp != NULL);
  int count = 0;
  struct dirent* e;
  while (dp && (e = readdir(dp))) {
    size_t len = strlen(e->d_name);
    if (len < 6 || strcmp(e->d_name + len - 5, ".yaml") != 0) continue;
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    CHECK(solve_file(path, TDCR_LENGTH_QUADRATURE));
    CHECK(solve_file(path, TDCR_LENGTH_CHORD));
    count++;
  }
  if (dp) closedir(dp);
  CHECK(count >= 5);
  return check_report("test_configs");
}
