/* plan_model.c: a goal's `model: cosserat` (configs/goals/README.md). The
 * search runs on the PCC model (thousands of solves); the plan it found is
 * then re-solved step by step from the straight start with the Cosserat
 * model, and the best alternative's shape errors, tip, reach and CMI become
 * the Cosserat model's. The search model's verdict is kept beside them
 * (plan.pcc), so a plan that reached under PCC but misses under the
 * Cosserat model says so: reached false, and `lockplan plan` exits 4.
 *
 * What stays the PCC model's: the ranking and every other row of the
 * alternatives table (each row is the search's), the tendon displacements
 * (the PCC model's displacement solve), and the model-validity verdict
 * (model_ok: bending strain, disks below the base, overlaps), which reads
 * the PCC configuration. Goals with obstacles or a holding moment (their
 * steps are reached through tension paths) are refused before the search.
 */
#include <math.h>
#include <string.h>

#include "cli_internal.h"
#include "tdcr_planner.h"

_Static_assert(sizeof((cli_plan_model*)0)->step / sizeof(cli_plan_model_step) ==
                   TDCR_PLAN_MAX_STEPS,
               "cli_plan_model.step holds a plan's steps");

int cli_plan_model_check(const tdcr_robot* r, const tdcr_goal* g, char* err, size_t err_sz) {
  if (g->model_form != TDCR_MODEL_FORM_COSSERAT) return 0;
  if (g->scene || r->holding_moment > 0) {
    snprintf(err, err_sz,
             "model: cosserat: the Cosserat model takes no tension paths, which a goal with %s "
             "needs",
             g->scene ? "obstacles" : "a holding moment");
    return -1;
  }
  return 0;
}

tdcr_status cli_plan_model_apply(const tdcr_robot* r, const tdcr_goal* g, tdcr_plan* p,
                                 cli_plan_model* m) {
  memset(m, 0, sizeof *m);
  m->form = g->model_form;
  if (g->model_form != TDCR_MODEL_FORM_COSSERAT || p->n_alt < 1) return TDCR_OK;
  if (cli_plan_model_check(r, g, m->message, sizeof m->message) != 0) return TDCR_EINVAL;
  tdcr_plan_alt* a = &p->alt[0];
  /* the search model's verdict */
  m->pcc_reached = a->reached;
  m->pcc_converged = a->converged;
  m->pcc_worst = a->worst;
  m->pcc_disk_error = a->disk_error;
  m->pcc_cmi = a->cmi;
  memcpy(m->pcc_tip, a->tip, sizeof m->pcc_tip);
  m->n_step = a->n_step;
  tdcr_cosserat_data* cd = tdcr_cosserat_data_create(r, NULL);
  tdcr_data* d = tdcr_data_create(r);
  tdcr_status st = TDCR_ENOMEM;
  if (!cd || !d) goto done;
  st = TDCR_OK;
  if (!a->converged) goto done; /* nothing to re-solve: the search's failure stands */
  a->converged = a->shape_ok = a->cmi_ok = a->reached = 0;
  a->worst = HUGE_VAL;
  for (int k = 0; k < a->n_step; k++) {
    cli_plan_model_step* ms = &m->step[k];
    tdcr_status s = tdcr_cosserat_solve_step(r, cd, &a->step[k]);
    ms->status = s;
    ms->converged = cd->converged;
    ms->iterations = cd->iterations;
    ms->residual = cd->residual;
    if (s) {
      a->status = s;
      snprintf(m->message, sizeof m->message, "step %d: %s", k, cd->errmsg);
      goto done;
    }
    memcpy(ms->tip, cd->pos + 3 * r->n_disk, sizeof ms->tip);
  }
  tdcr_cosserat_export(cd, d); /* the solve's frames (the compliance re-shoots) */
  double C[36], dC[36];
  tdcr_status cs = tdcr_cosserat_compliance(r, cd, C, dC);
  if (cs == TDCR_OK) cs = tdcr_cmi_compute(C, &a->cmi);
  if (cs != TDCR_OK) {
    a->status = cs;
    snprintf(m->message, sizeof m->message, "compliance: %s", cd->errmsg);
    goto done;
  }
  tdcr_cmi_set_floor(&a->cmi, dC);
  tdcr_plan_alt_score(r, g, d, a);
done:
  p->reached = a->reached;
  tdcr_data_destroy(d);
  tdcr_cosserat_data_destroy(cd);
  return st;
}
