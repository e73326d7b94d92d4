/* gen_measurements.c: write a synthetic measurements file from lockplan's
 * own model (tdcr_measurements_synthesize): random sequences in the style of
 * the paper's cases on the given robots, solved at a known Young's modulus,
 * seen through a known base rotation and blurred by Gaussian noise.
 *
 *   example_gen_measurements -o configs/measurements/synthetic-60.yaml \
 *       configs/robots/paper-a.yaml configs/robots/paper-b.yaml
 *
 * Options: --seed N (1), --noise M (3e-4 m), --youngs PA (52e9),
 * --rotation-deg A,B,G (1.5,-2,3), --free N (40), --weight N (20). The
 * first robot is the file's robot:, the others are named per reading. Robot
 * paths in the file are relative to the file. `make measurements`
 * regenerates the shipped file.
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tdcr_calibrate.h"

#define PI 3.14159265358979323846

/* path of target relative to the directory of file (both made absolute) */
static void relative_to(const char* target, const char* file, char* out, size_t sz) {
  char t[PATH_MAX], d[PATH_MAX], dir[PATH_MAX];
  snprintf(dir, sizeof dir, "%s", file);
  char* slash = strrchr(dir, '/');
  if (slash)
    *slash = '\0';
  else
    snprintf(dir, sizeof dir, ".");
  if (!realpath(target, t) || !realpath(dir, d)) {
    snprintf(out, sz, "%s", target);
    return;
  }
  size_t i = 0, common = 0;
  while (t[i] && t[i] == d[i]) {
    if (t[i] == '/') common = i;
    i++;
  }
  if (!d[i] && t[i] == '/') common = i;
  int ups = d[common] ? 1 : 0;
  for (const char* c = d + common + 1; d[common] && *c; c++) ups += *c == '/';
  out[0] = '\0';
  for (int u = 0; u < ups; u++) strncat(out, "../", sz - strlen(out) - 1);
  strncat(out, t + common + 1, sz - strlen(out) - 1);
}

static int parse(int argc, char** argv, tdcr_synth_opts* o, const char** output, const char** rob,
                 int* n_rob) {
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "-o") && v) {
      *output = v;
    } else if (!strcmp(a, "--seed") && v) {
      o->seed = strtoul(v, NULL, 10);
    } else if (!strcmp(a, "--noise") && v) {
      o->noise = atof(v);
    } else if (!strcmp(a, "--youngs") && v) {
      o->youngs = atof(v);
    } else if (!strcmp(a, "--free") && v) {
      o->n_free = atoi(v);
    } else if (!strcmp(a, "--weight") && v) {
      o->n_weight = atoi(v);
    } else if (!strcmp(a, "--rotation-deg") && v) {
      double r[3];
      if (sscanf(v, "%lf,%lf,%lf", &r[0], &r[1], &r[2]) != 3) return -1;
      for (int k = 0; k < 3; k++) o->rotation[k] = r[k] * PI / 180.0;
    } else if (a[0] != '-' && *n_rob < TDCR_MEAS_MAX_ROBOTS) {
      rob[(*n_rob)++] = a;
      continue;
    } else {
      return -1;
    }
    i++;
  }
  return *output && *n_rob > 0 ? 0 : -1;
}

int main(int argc, char** argv) {
  tdcr_gsl_error_handler_off();
  tdcr_synth_opts o;
  tdcr_synth_opts_default(&o);
  const char *output = NULL, *rob[TDCR_MEAS_MAX_ROBOTS];
  int n_rob = 0, rc = 1;
  if (parse(argc, argv, &o, &output, rob, &n_rob)) {
    fputs(
        "usage: example_gen_measurements -o OUT.yaml ROBOT.yaml [ROBOT.yaml...] [--seed N]\n"
        "       [--noise M] [--youngs PA] [--rotation-deg A,B,G] [--free N] [--weight N]\n",
        stderr);
    return 2;
  }
  char err[512], refs[TDCR_MEAS_MAX_ROBOTS][PATH_MAX];
  const char* ref[TDCR_MEAS_MAX_ROBOTS];
  tdcr_robot* r[TDCR_MEAS_MAX_ROBOTS] = {0};
  tdcr_measurements* m = NULL;
  FILE* f = NULL;
  for (int k = 0; k < n_rob; k++) {
    if (!(r[k] = tdcr_robot_load(rob[k], err, sizeof err))) goto done;
    relative_to(rob[k], output, refs[k], sizeof refs[k]);
    ref[k] = refs[k];
  }
  if (tdcr_measurements_synthesize((const tdcr_robot* const*)r, ref, n_rob, &o, &m, err,
                                   sizeof err))
    goto done;
  char head[1024];
  snprintf(head, sizeof head,
           "# Synthetic measurements made by examples/gen_measurements.c (`make measurements`)\n"
           "# from lockplan's own model: E = %.6g Pa, base rotation (%.4g, %.4g, %.4g) deg,\n"
           "# Gaussian noise %.3g m per coordinate, seed %lu; %d readings in free space and\n"
           "# %d with a 2-5 g tip weight. Not measured data: see README.md here.\n",
           o.youngs, o.rotation[0] * 180 / PI, o.rotation[1] * 180 / PI, o.rotation[2] * 180 / PI,
           o.noise, o.seed, o.n_free, o.n_weight);
  snprintf(err, sizeof err, "%s: cannot write", output);
  if (!(f = fopen(output, "w")) || tdcr_measurements_write(f, m, ref[0], head)) goto done;
  if (fclose(f) != 0) {
    f = NULL;
    goto done;
  }
  f = NULL;
  rc = 0;
done:
  if (rc) fprintf(stderr, "%s\n", err);
  if (f) fclose(f);
  tdcr_measurements_destroy(m);
  for (int k = 0; k < n_rob; k++) tdcr_robot_destroy(r[k]);
  return rc;
}
