#pragma once
/// The four sub-behaviours of the IBIS algorithm behind one interface (paper: u_i = sum_j c_j u_ij):
///   slot 1 goal_heading   turn toward the target direction (the goal, or a follow direction)
///   slot 2 speed          the common forward speed V (computed before the WaterTank decides)
///   slot 3 vfh            modified VFH+ on the scanner beams
///   slot 4 braitenberg    crossed inhibition from the rangefinders
/// Each slot holds one registered variant, chosen by name in the controller file
/// (`sub_behaviours: {speed: study, ...}`); "study" is this reconstruction of the study's law. A
/// variant is added with SubBehaviourRegistry::add() and selected by name: IbisController::step
/// does not change. The controller owns the perception (obstacle points, rangefinder hazards, the
/// VFH histogram and the Braitenberg classification) and hands every variant a StepContext.
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ibis/control/controller.h"
#include "ibis/control/params.h"

namespace ibis::control {

class Vfh;
class Braitenberg;

enum class Slot { GoalHeading = 0, Speed = 1, Vfh = 2, Braitenberg = 3 };
inline constexpr std::array<Slot, 4> kSlots{Slot::GoalHeading, Slot::Speed, Slot::Vfh, Slot::Braitenberg};
/// "goal_heading", "speed", "vfh", "braitenberg" (the keys of `sub_behaviours:`).
[[nodiscard]] const char* toString(Slot s);

/// What one control step perceived and decided, shared by the four sub-behaviours.
struct StepContext {
  const ControllerInput& input;
  const SensorFrame* frame;        ///< the readings after the failure detector's filter (nullptr: none)
  const SensorHealth& health;      ///< failure flags in force
  /// Obstacle points in the body frame: [0, n_scan) scanner obstacle beams, [n_scan, n_vfh)
  /// remembered rangefinder hazards (holes, overhangs), [n_vfh, end) this step's convex hazards.
  const std::vector<Vec2>& points;
  std::size_t n_scan{0}, n_vfh{0};
  double dt_s{0.0};
  double goal_distance_m{0.0};
  double goal_bearing_rad{0.0};    ///< goal direction relative to the heading
  bool scanner_ok{true};
  bool routed{false};              ///< goal_* point along a route (robust.route_guidance), not straight
  /// How far the target of sub-behaviours 1 and 3 lies: the goal distance, or with a route the
  /// distance to its carrot (what lies beyond it is the route's business, not the VFH's).
  double target_distance_m{std::numeric_limits<double>::infinity()};  ///< (unset: nothing is beyond it)
  double v_cap_mps{0.0};           ///< semiautonomy speed cap
  double track_eff_m{0.0};         ///< effective (slip-corrected) track
  // Set by the speed sub-behaviour's prepare():
  double speed_mps{0.0};           ///< V
  double nearest_obstacle_m{std::numeric_limits<double>::infinity()};  ///< nearest obstacle in the path corridor
  // Set by the controller once the WaterTank has decided:
  Behaviour behaviour{Behaviour::GoToGoalAvoid};
  double target_rad{0.0};          ///< direction sub-behaviours 1 and 3 steer toward
  /// Forward speed carried by the avoidance sub-behaviours: sigma V.
  [[nodiscard]] double avoidSpeed_mps(const SpeedParams& p) const { return p.avoid_speed_share * speed_mps; }
};

class SubBehaviour {
 public:
  virtual ~SubBehaviour() = default;
  /// Back to the initial state (a new navigation).
  virtual void reset() {}
  /// Before the WaterTank decides. The speed sub-behaviour sets ctx.speed_mps and
  /// ctx.nearest_obstacle_m here; the others usually do nothing.
  virtual void prepare(StepContext& /*ctx*/) {}
  /// u_j of this step, before weighting. May report into `out` (e.g. the VFH direction).
  virtual WheelSpeeds wheels(const StepContext& ctx, ControllerOutput& out) = 0;
};

/// What a variant may use: the parameters, the robot's build and the controller's perception
/// components (shared, so that a variant does not build a second histogram).
struct SubBehaviourResources {
  const ControllerParams& params;
  const SensorSuiteSpec& build;
  Vfh& vfh;
  Braitenberg& braitenberg;
};

/// The speed law's perception, shared by every speed variant: sets ctx.nearest_obstacle_m (the
/// nearest obstacle point in the path corridor, every point) and returns the footprint clearance
/// c_near of the scanner's obstacle beams and the remembered hazards (the first ctx.n_vfh points).
[[nodiscard]] double speedPerception(StepContext& ctx, const SpeedParams& speed, const SensorSuiteSpec& build);
/// The study's V (sub-behaviour 2): speedPerception, then speedLaw at the semiautonomy speed cap.
[[nodiscard]] double studySpeed(StepContext& ctx, const SpeedParams& speed, const SensorSuiteSpec& build);

using SubBehaviourFactory = std::function<std::unique_ptr<SubBehaviour>(const SubBehaviourResources&)>;

/// The factory of variant T, constructed from the resources and any fixed extra arguments
/// (e.g. factoryOf<FailureCapSpeed>(true)).
template <class T, class... Extra>
SubBehaviourFactory factoryOf(Extra... extra) {
  return [extra...](const SubBehaviourResources& r) { return std::make_unique<T>(r, extra...); };
}

class SubBehaviourRegistry {
 public:
  /// The registry with the built-in variants ("study" in every slot, and those of sub_behaviours.cpp).
  static SubBehaviourRegistry& instance();
  void add(Slot slot, const std::string& variant, const std::string& doc, SubBehaviourFactory factory);
  [[nodiscard]] bool has(Slot slot, const std::string& variant) const;
  /// Throws std::invalid_argument naming the known variants when unknown (loaders check has() first).
  [[nodiscard]] std::unique_ptr<SubBehaviour> make(Slot slot, const std::string& variant,
                                                   const SubBehaviourResources& resources) const;
  [[nodiscard]] std::vector<std::string> variants(Slot slot) const;
  [[nodiscard]] std::string doc(Slot slot, const std::string& variant) const;

 private:
  struct Entry {
    Slot slot;
    std::string variant, doc;
    SubBehaviourFactory factory;
  };
  std::vector<Entry> entries_;
};

}  // namespace ibis::control
