#include "ibis/planning/plan_report.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ibis/core/error.h"
#include "ibis/io/files.h"

namespace ibis::planning {
namespace {

using Json = nlohmann::ordered_json;

Json finiteOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

void writeCsv(const std::string& path, const std::vector<Vec2>& pts) {
  io::AtomicFile file(path);
  std::ostream& f = file.stream();
  f << std::setprecision(10) << "x_m,y_m\n";
  for (const Vec2& p : pts) f << p.x() << ',' << p.y() << '\n';
  file.commit();
}

void writeOutputs(PlanReport& rep) {
  const PlanRequest& rq = rep.request;
  io::createDirectories(rq.out_dir);
  if (rep.optimum) writeCsv(rq.out_dir + "/optimum.csv", rep.optimum->polyline);
  for (const PlanResult& r : rep.results) writeCsv(rq.out_dir + "/" + r.planner + ".csv", r.path);

  Json j;
  j["world"] = rep.world_name;
  j["world_file"] = rep.world_file;
  j["start"] = {rq.start.x(), rq.start.y()};
  j["goal"] = {rq.goal.x(), rq.goal.y()};
  j["robot_radius_m"] = rq.radius_m;
  j["robot_height_m"] = rq.robot_height_m;
  j["straight_line_m"] = (rq.goal - rq.start).norm();
  j["optimum_length_m"] = rep.optimum ? Json(rep.optimum->length_m) : Json(nullptr);
  j["optimum_provably_optimal"] = rep.optimum ? Json(rep.optimum->provably_optimal) : Json(nullptr);
  j["optimum_time_s"] = rep.optimum_time_s;
  j["seed"] = rq.seed;
  j["time_budget_s"] = std::isfinite(rq.time_budget_s) ? Json(rq.time_budget_s) : Json(nullptr);
  j["optimum_timed_out"] = rep.optimum_timed_out;
  j["iterations"] = rq.options.iterations ? Json(*rq.options.iterations) : Json(nullptr);
  Json planners = Json::object();
  for (const PlanResult& r : rep.results) {
    planners[r.planner] = {{"solved", r.solved},
                           {"length_m", r.solved ? Json(r.length_m) : Json(nullptr)},
                           {"raw_length_m", r.solved ? Json(r.raw_length_m) : Json(nullptr)},
                           {"time_s", r.time_s},
                           {"simplify_time_s", r.simplify_time_s},
                           {"gap_to_optimum", finiteOrNull(gapToOptimum(rep, r))},
                           {"waypoints", r.path.size()}};
  }
  j["planners"] = planners;
  j["benchmark_log"] = rep.benchmark_log.empty() ? Json(nullptr) : Json(rep.benchmark_log);
  io::writeFileAtomically(rq.out_dir + "/plan.json", j.dump(2) + "\n");
}

}  // namespace

double gapToOptimum(const PlanReport& report, const PlanResult& result) {
  if (!report.optimum || !result.solved || report.optimum->length_m <= 0.0)
    return std::numeric_limits<double>::quiet_NaN();
  return result.length_m / report.optimum->length_m - 1.0;
}

PlanReport runPlanComparison(const world::World& world, const PlanRequest& request) {
  for (const std::string& name : request.planners) {
    if (!isOmplPlanner(name)) {
      std::string known;
      for (const auto& n : omplPlannerNames()) known += (known.empty() ? "" : ", ") + n;
      throw ConfigError(Where{"", 0, "--planner"}, "unknown planner '" + name + "'; known planners: " + known);
    }
  }
  PlanReport rep;
  rep.world_name = world.name;
  rep.world_file = world.source_file;
  rep.request = request;
  const InflatedObstacles obs(world, request.radius_m, request.robot_height_m);

  const auto t0 = std::chrono::steady_clock::now();
  auto left_s = [&] {
    return request.time_budget_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  ExactPathOptions eo;
  eo.time_limit_s = request.time_budget_s;
  ExactSearch exact = searchExactShortestPath(obs, request.start, request.goal, eo);
  rep.optimum = std::move(exact.path);
  rep.optimum_timed_out = exact.timed_out;
  rep.optimum_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const bool budgeted = std::isfinite(request.time_budget_s) && !request.options.iterations;
  for (std::size_t k = 0; k < request.planners.size(); ++k) {
    PlannerOptions o = request.options;
    o.planner = request.planners[k];
    // An equal share of what is left; 90 % of it for solve(), the rest for simplification.
    if (budgeted) o.time_s = std::max(0.9 * left_s() / static_cast<double>(request.planners.size() - k), 1e-4);
    rep.results.push_back(planOmpl(obs, request.start, request.goal, o));
  }
  if (request.benchmark_runs > 0 && !request.out_dir.empty() && !request.planners.empty()) {
    io::createDirectories(request.out_dir);
    BenchmarkOptions b;
    b.planners = request.planners;
    b.time_s = std::isfinite(request.time_budget_s) ? request.time_budget_s / static_cast<double>(request.planners.size())
                                                    : request.options.time_s;
    b.runs = request.benchmark_runs;
    b.experiment_name = world.name.empty() ? "ibis" : world.name;
    if (rep.optimum) b.parameters.emplace_back("optimum_length_m", rep.optimum->length_m);
    const std::string log = request.out_dir + "/benchmark.log";
    runOmplBenchmark(obs, request.start, request.goal, b, log);
    rep.benchmark_log = log;
  }
  if (!request.out_dir.empty()) writeOutputs(rep);
  return rep;
}

std::string formatPlanTable(const PlanReport& rep) {
  std::ostringstream s;
  s << "world " << rep.world_name << ": start (" << rep.request.start.x() << ", " << rep.request.start.y() << "), goal ("
    << rep.request.goal.x() << ", " << rep.request.goal.y() << "), straight line " << std::fixed << std::setprecision(3)
    << (rep.request.goal - rep.request.start).norm() << " m, robot disc radius " << rep.request.radius_m << " m\n";
  s << std::left << std::setw(18) << "planner" << std::right << std::setw(8) << "solved" << std::setw(12) << "length_m"
    << std::setw(10) << "gap_%" << std::setw(11) << "time_s" << '\n';
  s << std::left << std::setw(18) << "optimum (exact)" << std::right << std::setw(8)
    << (rep.optimum ? "yes" : rep.optimum_timed_out ? "timeout" : "no");
  if (rep.optimum) {
    s << std::setw(12) << std::setprecision(3) << rep.optimum->length_m << std::setw(10) << std::setprecision(2) << 0.0;
  } else {
    s << std::setw(12) << "-" << std::setw(10) << "-";
  }
  s << std::setw(11) << std::setprecision(4) << rep.optimum_time_s << '\n';
  for (const PlanResult& r : rep.results) {
    s << std::left << std::setw(18) << r.planner << std::right << std::setw(8) << (r.solved ? "yes" : "no");
    if (r.solved) {
      s << std::setw(12) << std::setprecision(3) << r.length_m;
      const double gap = gapToOptimum(rep, r);
      if (std::isfinite(gap)) {
        s << std::setw(10) << std::setprecision(2) << 100.0 * gap;
      } else {
        s << std::setw(10) << "-";
      }
    } else {
      s << std::setw(12) << "-" << std::setw(10) << "-";
    }
    s << std::setw(11) << std::setprecision(4) << r.time_s << '\n';
  }
  if (rep.optimum && !rep.optimum->provably_optimal)
    s << "note: an inflated obstacle reaches the world edge; the exact path is free but not provably optimal\n";
  if (!rep.benchmark_log.empty()) s << "benchmark log: " << rep.benchmark_log << '\n';
  return s.str();
}

}  // namespace ibis::planning
