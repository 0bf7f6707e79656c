#pragma once
/// The closed loop of one run, stepped by one small function:
///
///   world -> platform -> ideal sensors -> FaultInjector -> delivered frame -> GPS/INS localiser
///         -> (GPS integrity: handover) -> controller (an MRPT navigator behind a Driver)
///         -> wheel commands -> platform
///
/// ClosedLoop::step() advances one physics step dt_s: when a control period is due it runs the
/// GPS integrity check and one navigation step, then it moves the platform, samples the sensors,
/// applies the faults and updates the localiser. Everything a run measures or writes hooks in as
/// a LoopObserver (indices, detection scoring, time series, rawlog, localisation metrics, mode
/// and behaviour counters: experiment/observers.h), so the loop knows nothing of outputs and a
/// recorded log can drive the same observers (LoopView is all they see).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ibis/control/controller.h"
#include "ibis/core/readings.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/robot/platform.h"

namespace ibis::faults {
class FaultInjector;
}
namespace ibis::sim {
class Simulation;
}
namespace ibis::localisation {
class GpsInsLocaliser;
}

namespace ibis::experiment {

struct RunResult;
class Driver;

/// What an observer may read of a running loop (closed loop or recorded log).
class LoopView {
 public:
  virtual ~LoopView() = default;
  [[nodiscard]] virtual double time_s() const = 0;
  /// The frame the controller sees (after fault injection).
  [[nodiscard]] virtual const SensorFrame& delivered() const = 0;
  [[nodiscard]] virtual Pose2 estimate() const = 0;
  [[nodiscard]] virtual Eigen::Matrix3d estimateCovariance() const = 0;
  [[nodiscard]] virtual double estimatedSpeed_mps() const = 0;
  /// Ground truth, when there is one (a simulation; a log's recorded ground truth); else nullptr.
  [[nodiscard]] virtual const robot::PlatformState* truth() const = 0;
  /// Bit i set: fault i of the schedule is in force at t_s.
  [[nodiscard]] virtual std::uint64_t faultsActiveMask(double t_s) const = 0;
  /// The body touches an obstacle (contact episode in progress).
  [[nodiscard]] virtual bool bodyContact() const = 0;
  /// Exact distance from the body to the nearest obstacle, searched within the radius (ground
  /// truth; NaN when unknown, e.g. for a recorded log).
  [[nodiscard]] virtual double bodyClearance_m(double search_radius_m) const = 0;
  [[nodiscard]] virtual const Vec2& goal() const = 0;
};

/// Why a run ended.
/// Fell, OutOfBounds and Stuck come from the experiment's RunChecks (none without `checks:`).
enum class LoopEnd { Running, GoalReached, TimeUp, StoppedAtRest, Fell, OutOfBounds, Stuck };
[[nodiscard]] const char* toString(LoopEnd e);

/// How a run ended: why, after how many of its physics steps.
struct LoopEndInfo {
  LoopEnd why{LoopEnd::Running};
  long steps{0};      ///< physics steps done
  long max_steps{0};  ///< the run's Tmax / dt
  double dt_s{0.0};
};

class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  /// After a control step at t_s that produced an output; period_s: the control period.
  virtual void onControl(const LoopView& /*view*/, const control::ControllerOutput& /*out*/, double /*t_s*/,
                         double /*period_s*/) {}
  /// Before each physics step: view.delivered() is the frame of time t_s.
  virtual void onSample(const LoopView& /*view*/, double /*t_s*/) {}
  /// After each physics step (view.time_s() is the new time).
  virtual void onAdvance(const LoopView& /*view*/) {}
  /// Once, when the run has ended: write this observer's share of the result.
  virtual void onEnd(const LoopView& /*view*/, const LoopEndInfo& /*end*/, RunResult& /*result*/) {}
};

class ClosedLoop final : public LoopView {
 public:
  /// Builds the simulation, the injector for `run.faults`, the localiser and the controller named
  /// by `spec.baseline.type` (ControllerRegistry). `cache_dir`: where a baseline may cache data.
  ClosedLoop(const ExperimentSpec& spec, const RunSpec& run, RunResult& result, const std::string& cache_dir = "");
  ~ClosedLoop() override;
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// Observers are called in the order they were added; they must outlive the loop's run.
  void addObserver(LoopObserver& observer) { observers_.push_back(&observer); }
  /// Starts the navigation (call once, after the observers are added).
  void start();
  /// One physics step (and a control step when due). Returns false once the run has ended.
  bool step();
  /// start(), step() until the end, then the observers' onEnd.
  void run();

  [[nodiscard]] LoopEndInfo end() const { return {end_, k_, max_steps_, spec_.dt_s}; }
  [[nodiscard]] Driver& driver() { return *driver_; }
  [[nodiscard]] const sim::Simulation& simulation() const { return *sim_; }
  [[nodiscard]] const faults::FaultInjector& injector() const { return *injector_; }
  [[nodiscard]] long steps() const { return k_; }
  [[nodiscard]] long maxSteps() const { return max_steps_; }
  [[nodiscard]] double dt_s() const { return spec_.dt_s; }

  // LoopView
  [[nodiscard]] double time_s() const override;
  [[nodiscard]] const SensorFrame& delivered() const override { return delivered_; }
  [[nodiscard]] Pose2 estimate() const override;
  [[nodiscard]] Eigen::Matrix3d estimateCovariance() const override;
  [[nodiscard]] double estimatedSpeed_mps() const override;
  [[nodiscard]] const robot::PlatformState* truth() const override;
  [[nodiscard]] std::uint64_t faultsActiveMask(double t_s) const override;
  [[nodiscard]] bool bodyContact() const override;
  [[nodiscard]] double bodyClearance_m(double search_radius_m) const override;
  [[nodiscard]] const Vec2& goal() const override { return spec_.goal_m; }

 private:
  struct Parts;
  void controlStep(double t_s);
  void updateLocalisation();
  /// The RunChecks verdict after a physics step (Running: none applies).
  LoopEnd checkRun();

  const ExperimentSpec& spec_;
  RunResult& result_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<faults::FaultInjector> injector_;
  std::unique_ptr<localisation::GpsInsLocaliser> localiser_;
  std::unique_ptr<Parts> parts_;  ///< MRPT-facing pieces (robot interface, clock, integrity monitor, operator)
  std::unique_ptr<Driver> driver_;
  SensorFrame delivered_;
  std::vector<LoopObserver*> observers_;
  bool ideal_localisation_{false};
  long control_every_{1};
  long max_steps_{0};
  double best_goal_distance_m_{0.0};  ///< RunChecks stuck rule: best ground-truth goal distance ...
  double best_since_s_{0.0};          ///< ... and when it last improved by stuck_progress_m
  long k_{0};
  bool emergency_stop_{false};  ///< the controller latched an emergency stop
  bool controller_at_goal_{false};  ///< the controller latched GoalReached (by its own estimate)
  LoopEnd end_{LoopEnd::Running};
};

}  // namespace ibis::experiment
