#include "ibis/calibration/calibration.h"

#include "ibis/core/format.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <utility>

#include "ibis/core/error.h"
#include "ibis/core/rng.h"
#include "ibis/control/params_table.h"

namespace ibis::calibration {
namespace {

using control::ControllerParams;

[[noreturn]] void optionError(const std::string& what, const std::string& msg) {
  throw ConfigError(Where{"", 0, what}, msg);
}

}  // namespace

double CalibParam::toPhysical(double u) const { return lo + (hi - lo) * std::clamp(u, 0.0, 1.0); }

const std::vector<CalibParam>& calibrationCatalogue() {
  // The calibratable rows of the controller's table, in table order, with their bounds.
  static const std::vector<CalibParam> k = [] {
    std::vector<CalibParam> out;
    for (const auto& f : control::controllerTable().rows()) {
      if (!f.calibratable) continue;
      const io::Field<ControllerParams>* row = &f;
      CalibParam c{f.key, f.calibration.lo, f.calibration.hi, f.unit, f.doc,
                   [row](const ControllerParams& p) { return row->get(p); },
                   [row](ControllerParams& p, double v) { row->set(p, v); }};
      if (f.key == "heading.gain_per_s")
        c.set = [row](ControllerParams& p, double v) {
          row->set(p, v);
          // params.h: K3 = K_psi / c3* so that c1 u1 + c3 u3 steers at the VFH direction with K_psi.
          if (p.weights.c3 > 0.0) p.vfh.heading_gain_per_s = v / p.weights.c3;
        };
      out.push_back(std::move(c));
    }
    return out;
  }();
  return k;
}

std::vector<std::string> defaultCalibrationParams() {
  return {"semiautonomy_speed_max_mps",        "speed.proximity_slowdown_m", "speed.proximity_speed_min",
          "speed.goal_slowdown_distance_m",    "speed.obstacle_slowdown_distance_m",
          "vfh.safety_distance_m",             "heading.gain_per_s"};
}

std::vector<CalibParam> selectCalibrationParams(const std::vector<std::string>& names) {
  if (names.empty()) optionError("params", "no parameter to calibrate");
  std::vector<CalibParam> out;
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (!seen.insert(n).second) optionError("params", "parameter '" + n + "' given twice");
    const auto& cat = calibrationCatalogue();
    const auto it = std::find_if(cat.begin(), cat.end(), [&](const CalibParam& c) { return c.name == n; });
    if (it == cat.end()) {
      std::string known;
      for (const auto& c : cat) known += (known.empty() ? "" : ", ") + c.name;
      optionError("params", "unknown parameter '" + n + "' (known: " + known + ")");
    }
    out.push_back(*it);
  }
  return out;
}

std::vector<double> normalisedFrom(const std::vector<CalibParam>& set, const ControllerParams& p) {
  std::vector<double> u;
  u.reserve(set.size());
  for (const auto& c : set) u.push_back(std::clamp(c.toNormalised(c.get(p)), 0.0, 1.0));
  return u;
}

void applyNormalised(const std::vector<CalibParam>& set, const std::vector<double>& u, ControllerParams& p) {
  IBIS_CHECK(u.size() == set.size(), "parameter vector size");
  for (std::size_t i = 0; i < set.size(); ++i) set[i].set(p, set[i].toPhysical(u[i]));
}

experiment::ReferenceIndices calibrationReference(const experiment::ExperimentSpec& spec, const experiment::RunSpec& run) {
  const auto& ref = run.reference ? run.reference : spec.reference;
  const Where w{spec.source_file, 0, "runs." + run.name + ".reference"};
  if (!ref) throw ConfigError(w, "calibration needs a reference (the run's or the experiment's)");
  for (const char* k : kCalibIndexNames) {
    const auto it = ref->values.find(k);
    if (it == ref->values.end()) throw ConfigError(w, std::string("reference lacks ") + k);
    if (!std::isfinite(it->second) || !(it->second > 0.0))
      throw ConfigError(w, std::string("reference ") + k + " must be a positive finite number");
  }
  return *ref;
}

// --- objective

SeedIndices runIndices(const experiment::ExperimentSpec& spec, const experiment::RunSpec& run) {
  const double d0 = std::max(1e-3, (spec.goal_m - spec.start.position()).norm());
  const experiment::RunResult res = experiment::runOne(spec, run, experiment::RunOutputs{});
  const auto& q = res.indices;
  SeedIndices si;
  si.v = {q.E_m2s, q.S_mps, q.s_m, q.T_s, q.vmax_mps, q.vmean_mps};
  si.reached = q.reached;
  if (!q.reached) {
    // Finite and growing with the goal distance left, so the fit is pushed toward reaching it.
    const double left = std::max(0.0, res.final_goal_distance_m);
    si.v[2] = q.vmean_mps * res.duration_s + left;
    si.v[3] = spec.t_max_s * (1.0 + left / d0);
  }
  for (double& x : si.v)
    if (!std::isfinite(x)) x = 0.0;  // e.g. vmax NaN for a run that never moved
  si.collided = res.collisions > 0;
  return si;
}

CalibrationObjective::CalibrationObjective(experiment::ExperimentSpec spec, experiment::RunSpec run, std::vector<CalibParam> params,
                                           std::vector<std::uint64_t> seeds, experiment::ReferenceIndices reference)
    : spec_(std::move(spec)), run_(std::move(run)), params_(std::move(params)), seeds_(std::move(seeds)) {
  IBIS_CHECK(!seeds_.empty(), "calibration needs at least one seed");
  for (std::size_t k = 0; k < kCalibIndexNames.size(); ++k) ref_[k] = reference.values.at(kCalibIndexNames[k]);
}

const CalibEvaluation& CalibrationObjective::evaluate(const std::vector<double>& u_in) {
  std::vector<double> u(u_in);
  for (double& x : u) x = std::clamp(x, 0.0, 1.0);
  if (auto it = cache_.find(u); it != cache_.end()) return it->second;

  experiment::ExperimentSpec spec = spec_;
  applyNormalised(params_, u, spec.controller);
  CalibEvaluation ev;
  for (const std::uint64_t seed : seeds_) {
    experiment::RunSpec r = run_;
    r.seed = seed;
    const SeedIndices si = runIndices(spec, r);
    if (si.reached) ++ev.reached;
    if (si.collided) ++ev.collided;
    for (std::size_t k = 0; k < 6; ++k) ev.index[k] += si.v[k] / static_cast<double>(seeds_.size());
  }
  for (std::size_t k = 0; k < 6; ++k)
    ev.residual[k] = std::clamp((ev.index[k] - ref_[k]) / ref_[k], -kResidualCap, kResidualCap);
  ev.residual[6] = static_cast<double>(ev.collided) / static_cast<double>(seeds_.size());
  for (const double r : ev.residual) ev.cost += 0.5 * r * r;
  return cache_.emplace(std::move(u), ev).first->second;
}

namespace {

/// Ceres cost: the objective's residuals; Jacobian by central differences with a fixed step in
/// normalised coordinates, the stencil clipped to [0, 1] (one-sided at a bound).
class CalibCost final : public ceres::CostFunction {
 public:
  CalibCost(CalibrationObjective& obj, double h) : obj_(obj), h_(h) {
    set_num_residuals(kCalibResiduals);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(obj.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::size_t n = obj_.size();
    std::vector<double> u(parameters[0], parameters[0] + n);
    const CalibEvaluation& ev = obj_.evaluate(u);
    std::copy(ev.residual.begin(), ev.residual.end(), residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> up = u, um = u;
      up[j] = std::min(1.0, u[j] + h_);
      um[j] = std::max(0.0, u[j] - h_);
      const auto rp = obj_.evaluate(up).residual;
      const auto rm = obj_.evaluate(um).residual;
      const double du = up[j] - um[j];
      for (int i = 0; i < kCalibResiduals; ++i)
        jacobians[0][static_cast<std::size_t>(i) * n + j] = du > 0.0 ? (rp[i] - rm[i]) / du : 0.0;
    }
    return true;
  }

 private:
  CalibrationObjective& obj_;
  double h_;
};

class LogCallback final : public ceres::IterationCallback {
 public:
  LogCallback(const std::function<void(const std::string&)>& log, int start) : log_(log), start_(start) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (log_) {
      std::ostringstream os;
      os << "  start " << start_ << " iteration " << s.iteration << ": cost " << format::fixed(s.cost, 5)
         << (s.step_is_successful ? "" : " (step rejected)");
      log_(os.str());
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<void(const std::string&)>& log_;
  int start_;
};

}  // namespace

CalibrationResult calibrate(const experiment::ExperimentSpec& spec, const experiment::RunSpec& run, const CalibrationOptions& o) {
  if (o.starts < 1) optionError("starts", "must be >= 1");
  if (o.max_iterations < 0) optionError("max_iterations", "must be >= 0");
  if (!(o.diff_step > 0.0 && o.diff_step <= 0.5)) optionError("diff_step", "must be in (0, 0.5]");
  CalibrationResult result;
  result.params = selectCalibrationParams(o.params.empty() ? defaultCalibrationParams() : o.params);
  result.seeds = o.seeds;
  if (result.seeds.empty()) result.seeds = {run.seed, run.seed + 1, run.seed + 2};
  result.reference = calibrationReference(spec, run);

  CalibrationObjective obj(spec, run, result.params, result.seeds, result.reference);
  const std::size_t n = result.params.size();
  const std::vector<double> u_base = normalisedFrom(result.params, spec.controller);
  for (const auto& c : result.params) result.initial.push_back(c.get(spec.controller));
  result.before = obj.evaluate(u_base);

  const Rng rng(o.start_seed);
  for (int k = 0; k < o.starts; ++k) {
    CalibStart st;
    st.u0 = u_base;
    if (k > 0) {
      Rng r = rng.child("calibration/start/" + std::to_string(k));
      for (double& x : st.u0) x = r.uniform(0.05, 0.95);  // away from the corners of the box
    }
    std::vector<double> x = st.u0;
    st.cost0 = obj.evaluate(x).cost;

    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    problem.AddResidualBlock(new CalibCost(obj, o.diff_step), nullptr, x.data());
    for (std::size_t j = 0; j < n; ++j) {
      problem.SetParameterLowerBound(x.data(), static_cast<int>(j), 0.0);
      problem.SetParameterUpperBound(x.data(), static_cast<int>(j), 1.0);
    }
    ceres::Solver::Options so;
    so.minimizer_type = ceres::TRUST_REGION;
    so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    so.linear_solver_type = ceres::DENSE_QR;
    so.num_threads = 1;  // the objective is not thread-safe (memo) and must stay deterministic
    so.max_num_iterations = o.max_iterations;
    so.initial_trust_region_radius = 1.0;  // the box is [0, 1]^p: start with steps of its size
    so.function_tolerance = 1e-5;
    so.gradient_tolerance = 1e-8;
    so.parameter_tolerance = 1e-4;  // below the difference step the objective is a staircase
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    LogCallback cb(o.log, k);
    so.callbacks.push_back(&cb);
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);

    for (double& v : x) v = std::clamp(v, 0.0, 1.0);
    st.u = x;
    st.cost = obj.evaluate(x).cost;
    st.iterations = static_cast<int>(summary.iterations.size()) - 1;
    st.termination = summary.message;
    if (o.log)
      o.log("start " + std::to_string(k) + ": cost " + format::fixed(st.cost0, 5) + " -> " + format::fixed(st.cost, 5) + " in " +
            std::to_string(st.iterations) + " iterations (" + summary.message + ")");
    result.starts.push_back(std::move(st));
    if (result.starts.back().cost < result.starts[static_cast<std::size_t>(result.best_start)].cost)
      result.best_start = k;
  }

  const CalibStart& best = result.starts[static_cast<std::size_t>(result.best_start)];
  result.controller = spec.controller;
  applyNormalised(result.params, best.u, result.controller);
  for (const auto& c : result.params) result.fitted.push_back(c.get(result.controller));
  result.after = obj.evaluate(best.u);
  result.evaluations = obj.evaluations();
  result.simulations = obj.simulations();
  return result;
}

// --- output

std::string calibratedControllerYaml(const CalibrationResult& r, const std::string& header) {
  std::ostringstream os;
  std::istringstream hs(header);
  for (std::string line; std::getline(hs, line);) os << "# " << line << "\n";
  os << "#\n# seeds (each index averaged over them):";
  for (const auto s : r.seeds) os << " " << s;
  os << "\n# reference: " << r.reference.source << "\n";
  os << "# fitted parameters: value [bounds] (base value)\n";
  for (std::size_t i = 0; i < r.params.size(); ++i)
    os << "#   " << r.params[i].name << ": " << format::general(r.fitted[i], 6) << " [" << format::general(r.params[i].lo) << ", "
       << format::general(r.params[i].hi) << "] (" << format::general(r.initial[i], 6) << ")\n";
  os << "# residuals (relative error of the seed mean; collisions: share of seeds): base -> fitted\n";
  for (int k = 0; k < kCalibResiduals; ++k) {
    const std::string name = k < 6 ? kCalibIndexNames[static_cast<std::size_t>(k)] : "collisions";
    os << "#   " << name << ": " << format::fixed(r.before.residual[static_cast<std::size_t>(k)], 4, true) << " -> "
       << format::fixed(r.after.residual[static_cast<std::size_t>(k)], 4, true) << "\n";
  }
  os << "# cost 0.5 sum r^2: " << format::fixed(r.before.cost, 6) << " -> " << format::fixed(r.after.cost, 6) << " (best of "
     << r.starts.size() << " starts: start " << r.best_start << "; " << r.simulations << " closed-loop runs)\n";
  os << "# every other value is the base controller's.\n";
  os << control::toYaml(r.controller);
  return os.str();
}

std::string formatCalibrationTable(const CalibrationResult& r) {
  std::ostringstream os;
  os << "parameter                              base       fitted     bounds\n";
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%-36s %9.4g  %9.4g     [%g, %g] %s\n", r.params[i].name.c_str(), r.initial[i],
                  r.fitted[i], r.params[i].lo, r.params[i].hi, r.params[i].unit.c_str());
    os << buf;
  }
  os << "\nindex (mean of " << r.seeds.size() << " seeds)   reference       base   (rel.err)     fitted   (rel.err)\n";
  for (std::size_t k = 0; k < 6; ++k) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%-24s %11.4g %10.4g  (%+7.1f%%) %10.4g  (%+7.1f%%)\n", kCalibIndexNames[k],
                  r.reference.values.at(kCalibIndexNames[k]), r.before.index[k], 100.0 * r.before.residual[k],
                  r.after.index[k], 100.0 * r.after.residual[k]);
    os << buf;
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "%-24s %11s %7d/%zu %12s %7d/%zu\n", "reached goal", "", r.before.reached,
                r.seeds.size(), "", r.after.reached, r.seeds.size());
  os << buf;
  std::snprintf(buf, sizeof buf, "%-24s %11s %7d/%zu %12s %7d/%zu\n", "collided", "", r.before.collided, r.seeds.size(),
                "", r.after.collided, r.seeds.size());
  os << buf;
  os << "cost 0.5 sum r^2: " << format::fixed(r.before.cost, 5) << " -> " << format::fixed(r.after.cost, 5) << "\n";
  return os.str();
}

}  // namespace ibis::calibration
