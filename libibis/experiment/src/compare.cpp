#include "ibis/experiment/compare.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "ibis/experiment/controllers.h"
#include "ibis/io/files.h"
#include "ibis/planning/clearance.h"
#include "ibis/planning/ompl_planner.h"
#include "ibis/planning/visibility_graph.h"

namespace ibis::experiment {

std::string compareControllerNames() {
  std::string planners;
  for (const std::string& p : planning::referencePlannerNames()) planners += (planners.empty() ? "" : "|") + p;
  std::string out;
  for (const std::string& c : ControllerRegistry::instance().names())
    out += (out.empty() ? "" : ", ") + (c == "path_tracker" ? "path_tracker(" + planners + ")" : c);
  return out;
}

namespace {

/// A controller as compare names it: a registered controller, or "path_tracker(<planner>)".
BaselineSpec baselineFor(const std::string& name, const ExperimentSpec& spec, std::uint64_t iterations) {
  BaselineSpec b = spec.baseline;
  const std::string prefix = "path_tracker(";
  if (name.rfind(prefix, 0) == 0 && name.back() == ')') {
    b.type = "path_tracker";
    b.planner = name.substr(prefix.size(), name.size() - prefix.size() - 1);
    b.plan_iterations = b.planner == planning::kExactPlannerName ? 0 : iterations;
    const auto& planners = planning::referencePlannerNames();
    if (std::find(planners.begin(), planners.end(), b.planner) != planners.end()) return b;
  } else if (name != "path_tracker" && ControllerRegistry::instance().has(name)) {
    b.type = name;
    return b;
  }
  throw ConfigError(Where{"<command line>", 0, "controllers"},
                    "unknown controller '" + name + "'; known: " + compareControllerNames());
}

/// A controller's output folder: its label without parentheses ("path_tracker(optimum)" ->
/// "path_tracker_optimum"), so that the folder can be typed in a shell unquoted.
std::string folderName(const std::string& label) {
  std::string out;
  for (char c : label)
    if (c == '(') out += '_';
    else if (c != ')') out += c;
  return out;
}

std::string cell(double v, int prec) {
  if (std::isnan(v)) return "-";
  if (!std::isfinite(v)) return "inf";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

}  // namespace

std::vector<RunComparison> compareControllers(const ExperimentSpec& spec, const CompareOptions& options) {
  std::vector<BaselineSpec> baselines;
  for (const auto& c : options.controllers) baselines.push_back(baselineFor(c, spec, options.plan_iterations));
  const Footprint fp = spec.robot.platform.footprint();
  const auto optimum = planning::exactShortestPath(spec.world, spec.start.position(), spec.goal_m,
                                                   planning::footprintRadius(fp) + spec.baseline.margin_m, fp.height_m);
  std::vector<RunComparison> out;
  for (const RunSpec& run : spec.runs) {
    RunComparison rc;
    rc.run = run.name;
    // A run ends when e <= goal tolerance, so the optimum it is compared with ends there too: the
    // exact path's last leg is straight, so that is its length minus the tolerance.
    rc.optimum_length_m = optimum ? optimum->length_m - spec.controller.goal_reach_tolerance_m : std::nan("");
    rc.optimum_time_s = rc.optimum_length_m / spec.controller.semiautonomy_speed_max_mps;
    for (const BaselineSpec& b : baselines) {
      ExperimentSpec variant = spec;
      variant.baseline = b;
      RunOutputs o;
      if (!options.out_dir.empty())
        o.dir = options.out_dir + "/" + run.name + "/" + folderName(b.label());
      ComparisonRow row;
      row.result = runOne(variant, run, o);
      row.path_length_ratio = row.result.indices.s_m / rc.optimum_length_m;
      row.time_ratio = row.result.indices.T_s / rc.optimum_time_s;
      rc.rows.push_back(std::move(row));
    }
    out.push_back(std::move(rc));
  }
  if (!options.out_dir.empty()) {
    io::createDirectories(options.out_dir);
    io::writeFileAtomically(options.out_dir + "/compare.md", formatComparisonMarkdown(spec, out));
    io::writeFileAtomically(options.out_dir + "/compare.csv", formatComparisonCsv(out));
  }
  return out;
}

std::string formatComparisonMarkdown(const ExperimentSpec& spec, const std::vector<RunComparison>& cmp) {
  std::ostringstream os;
  for (const RunComparison& rc : cmp) {
    // The optimum ends on the goal circle (a run ends there), so it is `ibis plan`'s optimum, which
    // ends at the goal point, minus the goal tolerance.
    os << "\n### " << spec.name << " / " << rc.run << " (optimum " << cell(rc.optimum_length_m, 2)
       << " m from the start to the goal circle of radius " << cell(spec.controller.goal_reach_tolerance_m, 2) << " m, "
       << cell(rc.optimum_time_s, 1) << " s at the " << cell(spec.controller.semiautonomy_speed_max_mps, 2) << " m/s cap)\n\n";
    os << "| controller | E [m²s] | S [m/s] | s [m] | T [s] | vmax [m/s] | v̄ [m/s] | reached | collisions | min clearance [m] | s / optimum | T / optimum |\n";
    os << "|---|---:|---:|---:|---:|---:|---:|:---:|---:|---:|---:|---:|\n";
    for (const ComparisonRow& r : rc.rows) {
      const auto& q = r.result.indices;
      os << "| " << r.result.controller << (r.result.plan_found ? "" : " (no path)") << " | " << cell(q.E_m2s, 0)
         << " | " << cell(q.S_mps, 3) << " | " << cell(q.s_m, 1) << " | " << cell(q.T_s, 1) << " | "
         << cell(q.vmax_mps, 2) << " | " << cell(q.vmean_mps, 3) << " | " << (q.reached ? "yes" : "no") << " | "
         << r.result.collisions << " | " << cell(r.result.min_clearance_m, 2) << " | " << cell(r.path_length_ratio, 3)
         << " | " << cell(r.time_ratio, 2) << " |\n";
    }
  }
  return os.str();
}

std::string formatComparisonCsv(const std::vector<RunComparison>& cmp) {
  std::ostringstream os;
  os << "run,controller,plan_found,E_m2s,S_mps,s_m,T_s,vmax_mps,vmean_mps,reached,collisions,min_clearance_m,"
        "optimum_length_m,path_length_ratio,time_ratio\n";
  os << std::setprecision(9);
  for (const RunComparison& rc : cmp) {
    for (const ComparisonRow& r : rc.rows) {
      const auto& q = r.result.indices;
      os << rc.run << ',' << r.result.controller << ',' << r.result.plan_found << ',' << q.E_m2s << ',' << q.S_mps << ','
         << q.s_m << ',' << q.T_s << ',' << q.vmax_mps << ',' << q.vmean_mps << ',' << q.reached << ','
         << r.result.collisions << ',' << r.result.min_clearance_m << ',' << rc.optimum_length_m << ','
         << r.path_length_ratio << ',' << r.time_ratio << '\n';
    }
  }
  return os.str();
}

}  // namespace ibis::experiment
