#include "ibis/planning/ompl_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>

#include "ibis/core/error.h"
#include "ibis/io/files.h"

namespace ibis::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::atomic<bool> g_seeded{false};
std::atomic<bool> g_planner_created{false};

Vec2 toVec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

/// Exact straight-motion check against the inflated obstacles: OMPL's default discrete validator
/// samples the motion every resolution x extent and can clip a rounded corner in between.
class ExactMotionValidator : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, const InflatedObstacles& obs)
      : ob::MotionValidator(si), obs_(obs) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = obs_.segmentFree(toVec(s1), toVec(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const Vec2 a = toVec(s1), b = toVec(s2);
    if (obs_.segmentFree(a, b)) {
      ++valid_;
      return true;
    }
    ++invalid_;
    // "The prefix [a, a + t (b - a)] is free" is monotone in t: bisect for the last free t.
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (obs_.segmentFree(a, a + mid * (b - a)) ? lo : hi) = mid;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    last_valid.second = lo;
    return false;
  }

 private:
  const InflatedObstacles& obs_;
};

/// BIT* without its planner-progress properties. OMPL's Benchmark samples progress properties from
/// a second thread while the planner runs, and BIT*'s (its vertex and sample counts) walk the
/// nearest-neighbour structures the planner is changing: a data race in OMPL 1.5 that crashed
/// `ibis plan --benchmark` with a segmentation fault about once in 30 runs. Without them the
/// benchmark log has no progress rows for BIT*; every per-run property is still recorded.
class BitstarWithoutProgress final : public og::BITstar {
 public:
  explicit BitstarWithoutProgress(const ob::SpaceInformationPtr& si) : og::BITstar(si) {
    plannerProgressProperties_.clear();
  }
};

/// The OMPL planners ibis offers, by name: one row each (name, allocator), in the manner of OMPL's
/// planner allocators. A planner is added here and nowhere else.
struct PlannerRow {
  const char* name;
  ob::PlannerPtr (*allocate)(const ob::SpaceInformationPtr& si, double range_m);
};
const PlannerRow kPlanners[] = {
    {"rrtstar",
     [](const ob::SpaceInformationPtr& si, double range_m) -> ob::PlannerPtr {
       auto r = std::make_shared<og::RRTstar>(si);
       if (range_m > 0.0) r->setRange(range_m);
       return r;
     }},
    {"informed_rrtstar",
     [](const ob::SpaceInformationPtr& si, double range_m) -> ob::PlannerPtr {
       auto r = std::make_shared<og::InformedRRTstar>(si);
       if (range_m > 0.0) r->setRange(range_m);
       return r;
     }},
    {"prmstar", [](const ob::SpaceInformationPtr& si, double) -> ob::PlannerPtr { return std::make_shared<og::PRMstar>(si); }},
    {"bitstar",
     [](const ob::SpaceInformationPtr& si, double) -> ob::PlannerPtr { return std::make_shared<BitstarWithoutProgress>(si); }},
};

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si, double range_m) {
  for (const PlannerRow& row : kPlanners) {
    if (name != row.name) continue;
    ob::PlannerPtr p = row.allocate(si, range_m);
    p->setName(name);  // distinct names in benchmark logs (two RRT* would otherwise collide)
    g_planner_created = true;
    return p;
  }
  IBIS_CHECK(false, "unknown OMPL planner '" + name + "'");
  return nullptr;
}

og::SimpleSetupPtr makeSetup(const InflatedObstacles& obs, const Vec2& start, const Vec2& goal, double resolution) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  const world::Bounds& fb = obs.freeBounds();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, fb.x_min_m);
  bounds.setHigh(0, fb.x_max_m);
  bounds.setLow(1, fb.y_min_m);
  bounds.setHigh(1, fb.y_max_m);
  space->setBounds(bounds);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  ss->setStateValidityChecker([&obs](const ob::State* s) { return obs.pointFree(toVec(s)); });
  si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, obs));
  si->setStateValidityCheckingResolution(resolution);
  ob::ScopedState<> s0(space), s1(space);
  s0[0] = start.x(), s0[1] = start.y();
  s1[0] = goal.x(), s1[1] = goal.y();
  ss->setStartAndGoalStates(s0, s1);
  ss->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  return ss;
}

std::vector<Vec2> toPath(const og::PathGeometric& path) {
  std::vector<Vec2> out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(toVec(path.getState(i)));
  return out;
}

double length(const std::vector<Vec2>& p) {
  double len = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

}  // namespace

const std::vector<std::string>& omplPlannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const PlannerRow& row : kPlanners) v.emplace_back(row.name);
    return v;
  }();
  return names;
}

const std::vector<std::string>& referencePlannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v{kExactPlannerName};
    for (const std::string& n : omplPlannerNames()) v.push_back(n);
    return v;
  }();
  return names;
}

bool isOmplPlanner(const std::string& name) {
  const auto& n = omplPlannerNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

bool seedOmpl(std::uint32_t seed) {
  IBIS_CHECK(seed >= 1, "OMPL seeds must be >= 1");
  if (g_seeded.exchange(true) || g_planner_created) return false;
  ompl::RNG::setSeed(seed);
  return true;
}

PlanResult planOmpl(const InflatedObstacles& obs, const Vec2& start, const Vec2& goal, const PlannerOptions& opt) {
  IBIS_CHECK(isOmplPlanner(opt.planner), "unknown OMPL planner '" + opt.planner + "'");
  PlanResult res;
  res.planner = opt.planner;
  if (!obs.pointFree(start) || !obs.pointFree(goal)) return res;
  auto ss = makeSetup(obs, start, goal, opt.validity_resolution);
  ss->setPlanner(makePlanner(opt.planner, ss->getSpaceInformation(), opt.range_m));
  if (opt.cost_threshold_m)
    ss->getProblemDefinition()->getOptimizationObjective()->setCostThreshold(ob::Cost(*opt.cost_threshold_m));

  const auto t0 = std::chrono::steady_clock::now();
  ob::PlannerStatus status;
  if (opt.iterations) {
    // Planners test the condition once per iteration: counting its calls stops after a fixed
    // amount of work, independent of the machine's speed.
    auto calls = std::make_shared<std::atomic<std::uint64_t>>(0);
    const std::uint64_t limit = *opt.iterations;
    status = ss->solve(ob::PlannerTerminationCondition([calls, limit] { return ++*calls > limit; }));
  } else {
    status = ss->solve(opt.time_s);
  }
  res.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (!res.solved) return res;
  res.raw_length_m = ss->getSolutionPath().length();
  if (opt.simplify) {
    const auto t1 = std::chrono::steady_clock::now();
    ss->simplifySolution();  // no duration: simplifyMax, deterministic
    res.simplify_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  og::PathGeometric& path = ss->getSolutionPath();
  if (opt.interpolate) path.interpolate();
  res.path = toPath(path);
  res.length_m = length(res.path);
  return res;
}

void runOmplBenchmark(const InflatedObstacles& obs, const Vec2& start, const Vec2& goal, const BenchmarkOptions& opt,
                      const std::string& log_path) {
  auto ss = makeSetup(obs, start, goal, 0.002);
  ompl::tools::Benchmark bm(*ss, opt.experiment_name);
  bm.addExperimentParameter("robot_radius_m", "REAL", std::to_string(obs.radius()));
  for (const auto& [name, value] : opt.parameters) bm.addExperimentParameter(name, "REAL", std::to_string(value));
  for (const std::string& name : opt.planners) {
    IBIS_CHECK(isOmplPlanner(name), "unknown OMPL planner '" + name + "'");
    bm.addPlanner(makePlanner(name, ss->getSpaceInformation(), 0.0));
  }
  ompl::tools::Benchmark::Request req(opt.time_s, opt.max_memory_mb, opt.runs);
  req.displayProgress = false;
  req.saveConsoleOutput = false;
  req.simplify = true;
  bm.benchmark(req);
  io::AtomicFile log(log_path);
  if (!bm.saveResultsToStream(log.stream())) throw io::OutputError(log_path, "OMPL could not write the benchmark log");
  log.commit();
}

}  // namespace ibis::planning
