/* context.c: the search's context, made and freed here and nowhere else.
 *
 * One tdcr_plan_run owns one planner_search: the runner (runner.c, the
 * model as the state-transition function, with its cache of snapshots),
 * the chain-rule work of the multi-step sensitivities (chain.c, made on
 * first use: it is sized by the robot and most plans of one step never
 * need it) and the record of reach phases (memo.c). The files below take
 * what they need from it and free nothing of it.
 */
#include "search_internal.h"

tdcr_status planner_search_init(planner_search* s, const tdcr_robot* r, const tdcr_goal* g,
                                const tdcr_plan_opts* o) {
  s->chain = NULL;
  s->chain_failed = 0;
  s->memo = NULL;
  tdcr_status st = planner_runner_init(&s->run, r, g, o);
  if (st) return st;
  if (!(s->memo = planner_reach_memo_create())) {
    planner_runner_release(&s->run);
    return TDCR_ENOMEM;
  }
  return TDCR_OK;
}

void planner_search_release(planner_search* s) {
  planner_chain_destroy(s->chain);
  planner_reach_memo_destroy(s->memo);
  planner_runner_release(&s->run);
  s->chain = NULL;
  s->memo = NULL;
}

planner_chain* planner_search_chain(planner_search* s) {
  if (!s->chain && !s->chain_failed && !(s->chain = planner_chain_create(s->run.r)))
    s->chain_failed = 1;
  return s->chain;
}
