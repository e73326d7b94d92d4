/* ompl_bridge.cpp: the project's only C++ file: OMPL behind the C interface
 * of ompl_bridge.h.
 *
 * One call builds everything afresh: a RealVectorStateSpace with the
 * problem's bounds, a SpaceInformation whose state validity checker and
 * motion validator call the C callbacks (serialised by one mutex, since OMPL
 * wants thread-safe checkers), a problem definition with a GoalState, the
 * planner chosen by its OMPL class name, and a PathSimplifier. Invariants:
 * - nothing OMPL prints reaches stdout: a local OutputHandler forwards each
 *   message to the problem's log callback while the call runs, and OMPL's
 *   console is switched off (noOutputHandler) before the call returns;
 * - the seed is set once per call, before any OMPL object that owns a random
 *   generator exists, so a call is deterministic on its own. OMPL 1.5
 *   re-seeds its seed generator on every RNG::setSeed but logs "Random number
 *   generation already started" when it was used before; that message is
 *   expected here and dropped;
 * - only an exact solution is returned: OMPL reports an approximate one as
 *   "solved", so the status and the problem definition are both checked;
 * - no exception crosses the boundary.
 */
#include "ompl_bridge.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/* ------------------------------------------------------------ planners by name */

using Alloc = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

struct Entry {
  const char* name;
  Alloc alloc;
};

/* Sorted by name: the geometric planners of OMPL 1.5 that run in the
 * calling thread or (PRM, SPARS) in two. Left out: the parallel ones (pRRT,
 * pSBL, CForest), those needing more than a space (XXL, QRRT, TSRRT, VFRRT,
 * experience planners), and those that leak states in OMPL 1.5.2 at every
 * call (LazyPRM, LazyPRMstar, LazyLBTRRT, SORRTstar, SST: LeakSanitizer
 * reports them). */
const Entry kPlanners[] = {
    {"ABITstar", make<og::ABITstar>},
    {"AITstar", make<og::AITstar>},
    {"BFMT", make<og::BFMT>},
    {"BiEST", make<og::BiEST>},
    {"BiRLRT", make<og::BiRLRT>},
    {"BiTRRT", make<og::BiTRRT>},
    {"BITstar", make<og::BITstar>},
    {"BKPIECE1", make<og::BKPIECE1>},
    {"EST", make<og::EST>},
    {"FMT", make<og::FMT>},
    {"InformedRRTstar", make<og::InformedRRTstar>},
    {"KPIECE1", make<og::KPIECE1>},
    {"LazyRRT", make<og::LazyRRT>},
    {"LBKPIECE1", make<og::LBKPIECE1>},
    {"LBTRRT", make<og::LBTRRT>},
    {"PDST", make<og::PDST>},
    {"PRM", make<og::PRM>},
    {"PRMstar", make<og::PRMstar>},
    {"ProjEST", make<og::ProjEST>},
    {"RLRT", make<og::RLRT>},
    {"RRT", make<og::RRT>},
    {"RRTConnect", make<og::RRTConnect>},
    {"RRTsharp", make<og::RRTsharp>},
    {"RRTstar", make<og::RRTstar>},
    {"RRTXstatic", make<og::RRTXstatic>},
    {"SBL", make<og::SBL>},
    {"SPARS", make<og::SPARS>},
    {"SPARStwo", make<og::SPARStwo>},
    {"STRIDE", make<og::STRIDE>},
    {"TRRT", make<og::TRRT>},
};

const Entry* find_planner(const char* name) {
  if (!name || !*name) name = "RRTConnect";
  for (const Entry& e : kPlanners) {
    if (std::strcmp(e.name, name) == 0) return &e;
  }
  return nullptr;
}

/* ------------------------------------------------------------ console */

/* Forwards OMPL's messages to the C log callback. Registered only while a
 * call runs (it lives on that call's stack). */
class LogBridge : public ompl::msg::OutputHandler {
 public:
  LogBridge(paths_ompl_log_fn fn, void* user) : fn_(fn), user_(user) {}
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    /* the seed is set on purpose at every call (see the file comment) */
    if (text.find("Random number generation already started") != std::string::npos) return;
    if (!fn_) return;
    int lv = PATHS_OMPL_DEBUG;
    if (level == ompl::msg::LOG_INFO) lv = PATHS_OMPL_INFO;
    if (level == ompl::msg::LOG_WARN) lv = PATHS_OMPL_WARN;
    if (level == ompl::msg::LOG_ERROR) lv = PATHS_OMPL_ERROR;
    std::lock_guard<std::mutex> lock(mu_); /* PRM logs from its second thread too */
    fn_(lv, text.c_str(), user_);
  }

 private:
  paths_ompl_log_fn fn_;
  void* user_;
  std::mutex mu_;
};

/* Registers a LogBridge for the scope; OMPL's console is off afterwards. */
class ConsoleScope {
 public:
  ConsoleScope(paths_ompl_log_fn fn, void* user) : bridge_(fn, user) {
    ompl::msg::useOutputHandler(&bridge_);
    ompl::msg::setLogLevel(fn ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN);
  }
  ~ConsoleScope() {
    ompl::msg::noOutputHandler();
  }
  ConsoleScope(const ConsoleScope&) = delete;
  ConsoleScope& operator=(const ConsoleScope&) = delete;

 private:
  LogBridge bridge_;
};

/* OMPL's seed and console are process-wide: one call at a time. */
std::mutex& process_lock() {
  static std::mutex m;
  return m;
}

/* ------------------------------------------------------------ validity */

const double* values(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

/* What the validity callbacks share: their lock and the count of checks
 * made, which the check budget's termination condition reads (PRM reads it
 * from its second thread, hence atomic). */
struct Calls {
  std::mutex mu;
  std::atomic<long> n{0};
};

class Checker : public ob::StateValidityChecker {
 public:
  Checker(const ob::SpaceInformationPtr& si, const paths_ompl_problem* p, Calls* calls)
      : ob::StateValidityChecker(si), p_(p), calls_(calls) {}
  bool isValid(const ob::State* s) const override {
    std::lock_guard<std::mutex> lock(calls_->mu);
    calls_->n++;
    return p_->valid(values(s), p_->user) != 0;
  }

 private:
  const paths_ompl_problem* p_;
  Calls* calls_;
};

class Motion : public ob::MotionValidator {
 public:
  Motion(const ob::SpaceInformationPtr& si, const paths_ompl_problem* p, Calls* calls)
      : ob::MotionValidator(si), p_(p), calls_(calls) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    double t = 0.0;
    return run(a, b, &t);
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last) const override {
    double t = 0.0;
    bool ok = run(a, b, &t);
    if (!ok) {
      last.second = t;
      if (last.first) si_->getStateSpace()->interpolate(a, b, t, last.first);
    }
    return ok;
  }

 private:
  bool run(const ob::State* a, const ob::State* b, double* t) const {
    std::lock_guard<std::mutex> lock(calls_->mu);
    calls_->n++;
    bool ok = p_->motion(values(a), values(b), t, p_->user) != 0;
    if (ok) {
      valid_++;
    } else {
      invalid_++;
    }
    return ok;
  }
  const paths_ompl_problem* p_;
  Calls* calls_;
};

/* ------------------------------------------------------------ projection */

/* OMPL 1.5.2's default projection of a 1- or 2-dimensional real vector
 * space trips an Eigen assertion (it resizes an Eigen::Ref), which aborts
 * KPIECE1, SBL, PDST and the other projection-based planners. This identity
 * projection replaces it there; 20 cells per dimension. */
class Identity : public ob::ProjectionEvaluator {
 public:
  Identity(const ob::StateSpace* space, const paths_ompl_problem* p)
      : ob::ProjectionEvaluator(space), p_(p) {}
  unsigned int getDimension() const override {
    return static_cast<unsigned int>(p_->dim);
  }
  void defaultCellSizes() override {
    cellSizes_.resize(p_->dim);
    bounds_.resize(p_->dim);
    for (int i = 0; i < p_->dim; i++) {
      cellSizes_[i] = (p_->hi[i] - p_->lo[i]) / 20.0;
      bounds_.setLow(i, p_->lo[i]);
      bounds_.setHigh(i, p_->hi[i]);
    }
  }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> out) const override {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < p_->dim; i++) out[i] = v[i];
  }

 private:
  const paths_ompl_problem* p_;
};

/* ------------------------------------------------------------ the call */

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void say(paths_ompl_result* res, const char* fmt, const char* a = "", const char* b = "") {
  std::snprintf(res->message, sizeof res->message, fmt, a, b);
}

tdcr_status check_problem(const paths_ompl_problem* p, paths_ompl_result* res) {
  if (!p->valid || !p->motion || !p->lo || !p->hi || !p->start || !p->goal) {
    say(res, "missing bounds, start, goal or validity callbacks");
    return TDCR_EINVAL;
  }
  if (p->dim < 1 || p->dim > TDCR_MAX_TENDONS) {
    say(res, "dimension out of range");
    return TDCR_EINVAL;
  }
  for (int i = 0; i < p->dim; i++) {
    if (!(std::isfinite(p->lo[i]) && std::isfinite(p->hi[i]) && p->lo[i] < p->hi[i])) {
      say(res, "bounds must be finite with lo < hi");
      return TDCR_EINVAL;
    }
    for (const double* x : {p->start, p->goal}) {
      if (!(x[i] >= p->lo[i] && x[i] <= p->hi[i])) {
        say(res, "start or goal outside the bounds");
        return TDCR_EINVAL;
      }
    }
  }
  if (p->max_checks < 0) {
    say(res, "max_checks must be 0 (no budget) or positive");
    return TDCR_EINVAL;
  }
  if (!(p->time_s > 0 && std::isfinite(p->time_s)) ||
      !(p->goal_threshold > 0 && std::isfinite(p->goal_threshold))) {
    say(res, "the time budget and goal_threshold must be finite and positive");
    return TDCR_EINVAL;
  }
  if (p->seed < 1 || p->seed > 4294967295UL) {
    say(res, "seed must be in 1..4294967295 (OMPL cannot use 0)");
    return TDCR_EINVAL;
  }
  if (!find_planner(p->planner)) {
    say(res, "unknown planner '%s' (known: %s)", p->planner, paths_ompl_names());
    return TDCR_EINVAL;
  }
  return TDCR_OK;
}

/* Copy a path's states into a malloc'd array; the last state becomes the
 * goal exactly (it is within goal_threshold of it). */
double* copy_path(const og::PathGeometric& path, const paths_ompl_problem* p, int* n) {
  size_t count = path.getStateCount();
  double* out = static_cast<double*>(std::malloc(count * p->dim * sizeof(double)));
  if (!out) throw std::bad_alloc();
  for (size_t i = 0; i < count; i++) {
    std::memcpy(out + i * p->dim, values(path.getState(i)), p->dim * sizeof(double));
  }
  std::memcpy(out + (count - 1) * p->dim, p->goal, p->dim * sizeof(double));
  *n = static_cast<int>(count);
  return out;
}

/* Shortcut and drop vertices, `rounds` times or until nothing changes.
 * Not OMPL's simplify(): it ends with B-spline smoothing, which adds many
 * states (each another quasi-static waypoint), and it stops on a clock,
 * which would make the path depend on the machine's speed. */
void simplify(const ob::SpaceInformationPtr& si, og::PathGeometric& path, int rounds) {
  og::PathSimplifier ps(si);
  for (int round = 0; round < rounds; round++) {
    bool more = ps.reduceVertices(path);
    more = ps.shortcutPath(path) || more;
    ps.collapseCloseVertices(path);
    if (!more) break;
  }
}

tdcr_status plan(const paths_ompl_problem* p, paths_ompl_result* res) {
  tdcr_status st = check_problem(p, res);
  if (st) return st;
  std::lock_guard<std::mutex> process(process_lock());
  ConsoleScope console(p->log, p->log_user);
  /* before anything that owns a random generator exists */
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(p->seed));

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(p->dim));
  ob::RealVectorBounds bounds(static_cast<unsigned int>(p->dim));
  for (int i = 0; i < p->dim; i++) {
    bounds.setLow(i, p->lo[i]);
    bounds.setHigh(i, p->hi[i]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  Calls calls;
  si->setStateValidityChecker(std::make_shared<Checker>(si, p, &calls));
  si->setMotionValidator(std::make_shared<Motion>(si, p, &calls));
  si->setup();
  if (p->dim <= 2) { /* after setup, which registers OMPL's own */
    auto identity = std::make_shared<Identity>(space.get(), p);
    identity->setup();
    space->registerDefaultProjection(identity);
  }

  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < p->dim; i++) {
    start[i] = p->start[i];
    goal[i] = p->goal[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, p->goal_threshold);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  /* any solution satisfies an infinite threshold: optimising planners stop
   * at their first one, as the others do */
  if (!p->optimize) objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  pdef->setOptimizationObjective(objective);

  /* RRTConnect, among others, keeps sampling for a valid goal until the
   * budget ends instead of saying the goal is invalid */
  const char* bad_end = !si->isValid(start.get()) ? "start" : !si->isValid(goal.get()) ? "goal" : 0;
  if (bad_end) {
    say(res, "the %s state is invalid", bad_end);
    return TDCR_ENOPLAN;
  }
  ob::PlannerPtr planner = find_planner(p->planner)->alloc(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(p->time_s);
  if (!p->optimize) {
    ptc = ob::plannerOrTerminationCondition(ptc, ob::exactSolnPlannerTerminationCondition(pdef));
  }
  if (p->max_checks > 0) {
    /* counted from here: the start and goal checks above are not the search's */
    long first = calls.n, cap = p->max_checks;
    ptc = ob::plannerOrTerminationCondition(
        ptc,
        ob::PlannerTerminationCondition([&calls, first, cap] { return calls.n - first >= cap; }));
  }
  long before = calls.n;
  auto t0 = std::chrono::steady_clock::now();
  ob::PlannerStatus status = planner->solve(ptc);
  res->plan_time_s = seconds_since(t0);
  res->n_checks = calls.n - before;

  bool has = pdef->hasSolution();
  res->approximate = has && pdef->hasApproximateSolution();
  res->approx_gap = res->approximate ? pdef->getSolutionDifference() : 0.0;
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !has || res->approximate) {
    std::string s = status.asString();
    if (status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL) {
      say(res, "%s: %s", find_planner(p->planner)->name, s.c_str());
    } else {
      say(res, "%s: no exact solution within the budget (%s)", find_planner(p->planner)->name,
          s.c_str());
    }
    return TDCR_ENOPLAN;
  }
  res->exact = 1;
  auto path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  res->raw = copy_path(path, p, &res->n_raw);
  if (p->simplify_rounds > 0 && path.getStateCount() > 2) {
    auto t1 = std::chrono::steady_clock::now();
    simplify(si, path, p->simplify_rounds);
    res->simplify_time_s = seconds_since(t1);
  }
  res->path = copy_path(path, p, &res->n_point);
  std::string s = status.asString();
  say(res, "%s: %s", find_planner(p->planner)->name, s.c_str());
  return TDCR_OK;
}

}  // namespace

/* ------------------------------------------------------------ C entry points */

extern "C" {

void paths_ompl_problem_default(paths_ompl_problem* p) {
  std::memset(p, 0, sizeof *p);
  p->planner = "RRTConnect";
  p->time_s = 1.0;
  p->seed = 1;
  p->goal_threshold = 1e-9;
}

tdcr_status paths_ompl_plan(const paths_ompl_problem* p, paths_ompl_result* res) {
  std::memset(res, 0, sizeof *res);
  tdcr_status st;
  try {
    st = plan(p, res);
  } catch (const std::bad_alloc&) {
    say(res, "out of memory");
    st = TDCR_ENOMEM;
  } catch (const ompl::Exception& e) {
    say(res, "OMPL: %s", e.what());
    st = TDCR_EINVAL;
  } catch (const std::exception& e) {
    say(res, "OMPL bridge: %s", e.what());
    st = TDCR_EINVAL;
  } catch (...) {
    say(res, "OMPL bridge: unknown exception");
    st = TDCR_EINVAL;
  }
  if (st != TDCR_OK) {
    std::free(res->raw);
    std::free(res->path);
    res->raw = res->path = nullptr;
    res->n_raw = res->n_point = 0;
    res->exact = 0;
  }
  res->status = st;
  return st;
}

void paths_ompl_result_release(paths_ompl_result* res) {
  if (!res) return;
  std::free(res->raw);
  std::free(res->path);
  res->raw = res->path = nullptr;
  res->n_raw = res->n_point = 0;
}

int paths_ompl_known(const char* name) {
  try {
    return name && *name && find_planner(name) ? 1 : 0;
  } catch (...) {
    return 0;
  }
}

const char* paths_ompl_names(void) {
  return "ABITstar, AITstar, BFMT, BiEST, BiRLRT, BiTRRT, BITstar, BKPIECE1, EST, FMT, "
         "InformedRRTstar, KPIECE1, LazyRRT, LBKPIECE1, LBTRRT, PDST, PRM, PRMstar, ProjEST, RLRT, "
         "RRT, RRTConnect, RRTsharp, RRTstar, RRTXstatic, SBL, SPARS, SPARStwo, STRIDE, TRRT";
}

}  // extern "C"
