/* compliance_out.c: the `compliance` object of a report (lockplan solve
 * --compliance, lockplan evaluate): the tip compliance matrix of a converged
 * step, its CMI in the unit systems docs/conventions.md asks for, and the
 * principal compliances.
 *
 * Invariants: every number is SI unless its key says otherwise (_mm), and
 * the object's `units` entry names the unit of every other key, so a reader
 * never has to guess. The names `matrix`, `cmi6` and `cmi3` are a contract
 * (scripts read them). A zero CMI has log10 = -inf, written as null (JSON has
 * no infinities). A compliance that cannot be computed is {status, message}
 * and carries no matrix, as a failed solve carries no shape.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <time.h>

#include "cli_internal.h"

/* Row-major rows x cols as a list of rows. */
static json_t* strs(const char* const* s, int n) {
  json_t* a = json_array();
  for (int i = 0; a && i < n; i++) {
    if (json_array_append_new(a, json_string(s[i])) != 0) {
      json_decref(a);
      return NULL;
    }
  }
  return a;
}

/* The unit of every key of the compliance object. */
static json_t* units_part(void) {
  static const char* const rows[] = {"dx (m)",   "dy (m)",   "dz (m)",
                                     "rx (rad)", "ry (rad)", "rz (rad)"};
  static const char* const cols[] = {"fx (N)",   "fy (N)",   "fz (N)",
                                     "mx (N*m)", "my (N*m)", "mz (N*m)"};
  json_t* o = json_object();
  if (!o) return NULL;
  int bad =
      cli_put(o, "matrix",
              json_string("SI; 3x3 blocks [[m/N, m/(N*m)], [rad/N, rad/(N*m)]]: tip wrench in "
                          "the base frame -> tip displacement and rotation vector in the base "
                          "frame"));
  bad |= cli_put(o, "matrix_rows", strs(rows, 6));
  bad |= cli_put(o, "matrix_columns", strs(cols, 6));
  bad |= cli_put(o, "cmi6",
                 json_string("rad^3/N^6 (product of the 6 singular values of matrix, SI); null "
                             "when below its numerical floor or singular"));
  bad |= cli_put(o, "cmi6_mm",
                 json_string("rad^3/N^6 (the same with C in mm, N, N*mm, rad; equals "
                             "cmi6: det C does not depend on the length unit)"));
  bad |= cli_put(o, "cmi3",
                 json_string("m^3/N^3 (product of the 3 singular values of the force->displacement "
                             "block); null when below its numerical floor or singular3"));
  bad |= cli_put(o, "cmi3_mm", json_string("mm^3/N^3"));
  bad |= cli_put(o, "singular",
                 json_string("true: matrix has rank < 6 (singular values below 1e-9 of the "
                             "largest, displacements and moments scaled by the robot's length); "
                             "then det C is 0 to C's accuracy, and cmi6, cmi6_mm and their log10 "
                             "are null, with cmi6_below_floor true"));
  bad |= cli_put(o, "rank", json_string("numerical rank of matrix, 0..6"));
  bad |= cli_put(o, "singular3",
                 json_string("the same for the force->displacement block: then cmi3, cmi3_mm and "
                             "their log10 are null, with cmi3_below_floor true"));
  bad |= cli_put(o, "log10_cmi6", json_string("log10 of cmi6 in rad^3/N^6 (null when cmi6 is)"));
  bad |= cli_put(o, "log10_cmi6_mm", json_string("log10 of cmi6_mm in rad^3/N^6"));
  bad |= cli_put(o, "log10_cmi3", json_string("log10 of cmi3 in m^3/N^3"));
  bad |= cli_put(o, "log10_cmi3_mm", json_string("log10 of cmi3_mm in mm^3/N^3"));
  bad |= cli_put(o, "sv3", json_string("m/N, descending"));
  bad |= cli_put(o, "u3",
                 json_string("unit vectors, base frame; row i is the displacement "
                             "direction of sv3[i]"));
  bad |= cli_put(o, "v3",
                 json_string("unit vectors, base frame; row i is the force direction "
                             "giving it"));
  bad |= cli_put(o, "sv6", json_string("mixed SI (m/N .. rad/(N*m)), descending"));
  bad |= cli_put(o, "u6",
                 json_string("unit 6-vectors (dx, dy, dz in m, rotation in rad mixed); row "
                             "i belongs to sv6[i]"));
  bad |= cli_put(o, "v6", json_string("unit 6-vectors (fx, fy, fz in N, mx, my, mz in N*m mixed)"));
  bad |= cli_put(o, "time_s", json_string("s, wall time of the compliance and CMI"));
  return cli_done(o, bad);
}

static json_t* principal_part(const tdcr_cmi* m) {
  json_t* o = json_object();
  if (!o) return NULL;
  int bad = cli_put(o, "sv3", cli_vec(m->sv3, 3));
  bad |= cli_put(o, "u3", cli_mat(m->u3, 3, 3));
  bad |= cli_put(o, "v3", cli_mat(m->v3, 3, 3));
  bad |= cli_put(o, "sv6", cli_vec(m->sv6, 6));
  bad |= cli_put(o, "u6", cli_mat(m->u6, 6, 6));
  bad |= cli_put(o, "v6", cli_mat(m->v6, 6, 6));
  return cli_done(o, bad);
}

/* Numerical rank of C in units where every entry is in 1/N: displacements
 * divided by the robot's length L and moments by L (a moment of F L is as
 * large as a force F). In those units a singular value below RANK_TOL times
 * the largest is zero to the accuracy of C (about 1e-8 relative,
 * docs/stiffness.md). In SI or mm the same smallest singular value can
 * come out as exactly 0 in one and 1e-17 in the other, which is how cmi6
 * and cmi6_mm once disagreed for a rank-deficient C. */
#define RANK_TOL 1e-9

static int rank_of(const double* sv, int n) {
  int k = 0;
  while (k < n && sv[k] > RANK_TOL * sv[0]) k++;
  return sv[0] > 0.0 ? k : 0;
}

void cli_compliance_rank(const double C[36], double length, int* rank6, int* rank3) {
  double Cn[36];
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      Cn[6 * i + j] = C[6 * i + j] * (i < 3 ? 1.0 / length : 1.0) * (j < 3 ? 1.0 : length);
  tdcr_cmi mn;
  *rank6 = *rank3 = -1;
  if (tdcr_cmi_compute(Cn, &mn) != TDCR_OK) return;
  *rank6 = rank_of(mn.sv6, 6);
  *rank3 = rank_of(mn.sv3, 3);
}

json_t* cli_compliance_part(const double C[36], const tdcr_cmi* m, double time_s, double length) {
  json_t* o = json_object();
  if (!o) return NULL;
  int rank6, rank3;
  cli_compliance_rank(C, length, &rank6, &rank3);
  /* a singular C has det 0 in every unit system: both say so */
  int sing6 = rank6 >= 0 && rank6 < 6, sing3 = rank3 >= 0 && rank3 < 3;
  int bad = cli_put(o, "status", json_string(tdcr_status_str(TDCR_OK)));
  bad |= cli_put(o, "units", units_part());
  bad |= cli_put(o, "matrix", cli_mat(C, 6, 6));
  /* one mechanism for both: a singular compliance (rank < 6 or 3) is below
     the numerical floor, so its CMI is null in every unit, and flagged */
  bad |= cli_put(o, "singular", json_boolean(sing6));
  bad |= cli_put(o, "rank", json_integer(rank6));
  bad |= cli_put(o, "singular3", json_boolean(sing3));
  tdcr_cmi fl = *m; /* the flags as printed */
  fl.below_floor6 |= sing6;
  fl.below_floor3 |= sing3;
  int low6 = fl.below_floor6, low3 = fl.below_floor3;
  bad |= cli_put(o, "cmi6", cli_cmi_num(m->cmi6_si, low6));
  bad |= cli_put(o, "cmi3", cli_cmi_num(m->cmi3_si, low3));
  bad |= cli_put(o, "cmi6_mm", cli_cmi_num(m->cmi6_mm, low6));
  bad |= cli_put(o, "cmi3_mm", cli_cmi_num(m->cmi3_mm, low3));
  bad |= cli_put(o, "log10_cmi6", cli_cmi_num(m->log10_cmi6_si, low6));
  bad |= cli_put(o, "log10_cmi6_mm", cli_cmi_num(m->log10_cmi6_mm, low6));
  bad |= cli_put(o, "log10_cmi3", cli_cmi_num(m->log10_cmi3_si, low3));
  bad |= cli_put(o, "log10_cmi3_mm", cli_cmi_num(m->log10_cmi3_mm, low3));
  bad |= cli_put_cmi_floor(o, &fl);
  bad |= cli_put(o, "principal", principal_part(m));
  bad |= cli_put(o, "time_s", cli_num(time_s));
  return cli_done(o, bad);
}

/* step.compliance from C and m (status OK) or the failure */
static int put_compliance(const tdcr_robot* r, json_t* step, tdcr_status st, const double C[36],
                          const tdcr_cmi* m, double t, const char* errmsg) {
  json_t* o;
  if (st == TDCR_OK) {
    o = cli_compliance_part(C, m, t, r->length);
  } else {
    o = json_object();
    int bad = !o;
    if (o) {
      bad |= cli_put(o, "status", json_string(tdcr_status_str(st)));
      bad |= cli_put(o, "message", json_string(errmsg[0] ? errmsg : tdcr_status_str(st)));
    }
    o = cli_done(o, bad);
  }
  if (!o) return -1;
  return json_object_set_new(step, "compliance", o) != 0 ? -1 : 0;
}

int cli_step_add_cosserat_compliance(const tdcr_robot* r, tdcr_cosserat_data* cd, json_t* step,
                                     tdcr_status* st) {
  double C[36], dC[36];
  tdcr_cmi m;
  cd->errmsg[0] = '\0';
  double t0 = tdcr_clock_s();
  *st = tdcr_cosserat_compliance(r, cd, C, dC);
  if (*st == TDCR_OK && (*st = tdcr_cmi_compute(C, &m)) == TDCR_OK) tdcr_cmi_set_floor(&m, dC);
  return put_compliance(r, step, *st, C, &m, tdcr_clock_s() - t0, cd->errmsg);
}

int cli_step_add_compliance(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                            json_t* step, tdcr_status* st) {
  double C[36];
  tdcr_cmi m;
  d->errmsg[0] = '\0';
  double t0 = tdcr_clock_s();
  *st = tdcr_compliance_cmi(r, d, w, C, &m);
  double t = tdcr_clock_s() - t0;
  return put_compliance(r, step, *st, C, &m, t, d->errmsg);
}
