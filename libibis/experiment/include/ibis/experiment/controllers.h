#pragma once
/// The controllers a run can be driven by, chosen by name from a registry (in the manner of
/// OMPL's planner allocators and MRPT's holonomic-method factory): "ibis" (the study's algorithm),
/// "path_tracker" (a tracker on a planned reference path) and "mrpt_reactive" (MRPT's own
/// CReactiveNavigationSystem). Each is an MRPT navigator on the same CRobot2NavInterface behind a
/// Driver, so the closed loop, the fault schedules and the observers are the same for all.
/// A new controller is one ControllerRegistry::add() call.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ibis/control/controller.h"
#include "ibis/experiment/experiment_spec.h"

namespace mrpt::nav {
class CRobot2NavInterface;
}
namespace ibis::navigation {
class IbisSensorSource;
}

namespace ibis::experiment {

struct RunResult;

/// A controller driving the robot, as the closed loop sees it.
class Driver {
 public:
  virtual ~Driver() = default;
  /// Starts navigating to the goal.
  virtual void start(const Vec2& goal_W, double tolerance_m) = 0;
  /// One control step; the output in the IBIS format (weights and sub-behaviours zero for a
  /// baseline), or nullptr when the controller produced none this step.
  virtual const control::ControllerOutput* step() = 0;
  /// Whether the controller can hand over to an operator (GPS integrity, scripted teleoperation).
  [[nodiscard]] virtual bool canHandOver() const { return false; }
  virtual void requestTeleoperation(const std::string& /*reason*/) {}
  virtual void requestSemiautonomy() {}
  /// Writes an MRPT navlog (one CLogFileRecord per control step); false when not supported.
  virtual bool enableNavlog(const std::string& /*path*/) { return false; }
  /// Finishes the navlog (io::OutputError when it cannot be written whole).
  virtual void closeNavlog() {}
};

/// What a controller factory may use.
struct DriverContext {
  const ExperimentSpec& spec;
  mrpt::nav::CRobot2NavInterface& robot;     ///< the simulated robot through MRPT's interface
  navigation::IbisSensorSource& sensors;    ///< its raw IBIS sensors (delivered, after faults)
  const WheelSpeeds& commanded;             ///< the last wheel command the robot interface received
  double control_period_s;
  std::string cache_dir;                    ///< where a controller may cache data (MRPT's PTG grids)
  RunResult& result;                        ///< e.g. a path tracker records the plan it drives
};

using DriverFactory = std::function<std::unique_ptr<Driver>(const DriverContext&)>;

class ControllerRegistry {
 public:
  /// The registry with the built-in controllers (ibis, path_tracker, mrpt_reactive).
  static ControllerRegistry& instance();
  void add(const std::string& name, const std::string& doc, DriverFactory factory);
  /// The controller `name`; ConfigError (key `baseline.type`) naming the known ones when unknown.
  [[nodiscard]] std::unique_ptr<Driver> make(const std::string& name, const DriverContext& context) const;
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> names() const;
  [[nodiscard]] std::string doc(const std::string& name) const;

 private:
  struct Entry {
    std::string name, doc;
    DriverFactory factory;
  };
  std::vector<Entry> entries_;
};

}  // namespace ibis::experiment
