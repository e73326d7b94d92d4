/* validity_out.c: the model's validity checks (model/validity.c) in the
 * reports: each converged step of solve/evaluate gets steps[i].validity
 * (the largest bending strain of each backbone against the material's
 * limit, the lowest disk, the overlapping disk pairs) and steps[i].warnings
 * (a list of one-line texts, empty when the step is inside the model); each
 * warning also goes to stderr with its figure, and with a hint when the
 * tensions are implausibly large for the robot (grams written as newtons).
 * With --strict a warning is an error (exit 2). docs/validity.md.
 */
#include <math.h>
#include <stdio.h>

#include "cli_internal.h"

json_t* cli_validity_warnings(const tdcr_robot* r, const tdcr_validity* v) {
  json_t* list = json_array();
  char w[320];
  int n = tdcr_validity_warning(r, v, 0, NULL, 0);
  for (int k = 0; list && k < n; k++) {
    tdcr_validity_warning(r, v, k, w, sizeof w);
    if (json_array_append_new(list, json_string(w)) != 0) {
      json_decref(list);
      list = NULL;
    }
  }
  return list;
}

json_t* cli_validity_json(const tdcr_robot* r, const tdcr_validity* v) {
  json_t *o = json_object(), *strain = json_object();
  if (!o || !strain) {
    json_decref(o);
    json_decref(strain);
    return NULL;
  }
  int bad = cli_put(strain, "central", cli_num(v->strain_central));
  bad |= cli_put(strain, "passive", cli_vec(v->strain_passive, r->n_backbone));
  bad |= cli_put(strain, "max", cli_num(v->strain_max));
  bad |= cli_put(strain, "limit", v->strain_limit > 0 ? cli_num(v->strain_limit) : json_null());
  bad |= cli_put(strain, "material", json_string(r->material));
  bad |= cli_put(o, "bending_strain", cli_done(strain, 0));
  bad |= cli_put(o, "lowest_disk", json_integer(v->lowest));
  bad |= cli_put(o, "lowest_z", cli_num(v->z_min));
  bad |= cli_put(o, "disks_below_base", json_integer(v->n_below));
  bad |= cli_put(o, "overlapping_pairs", json_integer(v->n_overlap));
  bad |= cli_put(o, "valid", json_boolean(v->valid));
  return cli_done(o, bad);
}

void cli_validity_hint(const tdcr_robot* r, const tdcr_step* s, char* buf, size_t sz) {
  double tmax = 0.0, tq = tdcr_tau_quarter(r);
  buf[0] = '\0';
  for (int k = 0; k < r->n_tendon; k++) tmax = fmax(tmax, s->tension[k]);
  /* ten times the tension that bends the robot by 90 degrees is no longer a
   * bend the model was made for; in grams it would be tmax / 9.81e-3 g */
  if (tq > 0 && tmax > 10.0 * tq)
    snprintf(buf, sz,
             "%.4g N per tendon is %.0f times the tension that bends this robot by 90 degrees "
             "(%.3g N): tensions in grams? use tension_g",
             tmax, tmax / tq, tq);
}

void cli_step_where(const cli_run_opts* o, const tdcr_step* s) {
  if (!o->path) {
    fprintf(stderr, "lockplan %s: %s: ", o->cmd, o->label ? o->label : "sequence");
  } else if (s->line > 0 && s->col > 0) {
    fprintf(stderr, "%s:%d:%d: ", o->path, s->line, s->col);
  } else if (s->line > 0) {
    fprintf(stderr, "%s:%d: ", o->path, s->line);
  } else {
    fprintf(stderr, "%s: ", o->path);
  }
}

int cli_step_add_validity(const tdcr_robot* r, const tdcr_data* d, json_t* step, tdcr_validity* v) {
  if (tdcr_validity_check(r, d, v) != TDCR_OK) return 0; /* not finite: the solve says so */
  if (cli_put(step, "validity", cli_validity_json(r, v)) ||
      cli_put(step, "warnings", cli_validity_warnings(r, v)))
    return -1;
  return tdcr_validity_warning(r, v, 0, NULL, 0);
}

int cli_step_validity(const cli_run_opts* o, const tdcr_robot* r, const tdcr_data* d,
                      const tdcr_step* s, int k, json_t* step) {
  tdcr_validity v;
  int n = cli_step_add_validity(r, d, step, &v);
  if (n <= 0) return n;
  char w[320], hint[256];
  cli_validity_hint(r, s, hint, sizeof hint);
  for (int i = 0; i < n; i++) {
    tdcr_validity_warning(r, &v, i, w, sizeof w);
    cli_step_where(o, s);
    fprintf(stderr, "steps[%d]: %s: %s\n", k, o->strict ? "error" : "warning", w);
  }
  if (n && hint[0]) {
    cli_step_where(o, s);
    fprintf(stderr, "steps[%d]: hint: %s\n", k, hint);
  }
  return n;
}
