// Candidate readings of the study's unpublished sub-behaviour laws (docs/readings.md). Each is a
// registered variant of one slot; "study" stays the default. They differ from "study" only in how
// a detected sensor failure reaches the law.
#include "sub_behaviours_readings.h"

#include <algorithm>

#include "ibis/control/braitenberg.h"
#include "ibis/control/speed.h"
#include "ibis/control/sub_behaviour.h"

namespace ibis::control {
namespace {

bool anyRangefinderFailed(const SensorHealth& h) {
  return std::any_of(h.rangefinder_failed.begin(), h.rangefinder_failed.end(), [](bool f) { return f; });
}

/// Sub-behaviour 2 as "study", with a hook on what a detected failure does to V.
class ReadingSpeed : public SubBehaviour {
 public:
  explicit ReadingSpeed(const SubBehaviourResources& r) : params_(r.params), build_(r.build) {}
  void prepare(StepContext& ctx) override {
    ctx.speed_mps = adjust(ctx, speedPerception(ctx, params_.speed, build_));
  }
  WheelSpeeds wheels(const StepContext& ctx, ControllerOutput&) override { return speedWheels(ctx.speed_mps, params_.speed); }

 protected:
  /// V from the goal distance, the corridor obstacle and the footprint clearance c_near.
  virtual double adjust(const StepContext& ctx, double c_near_m) const {
    return speedLaw(ctx.goal_distance_m, ctx.nearest_obstacle_m, c_near_m, ctx.v_cap_mps, params_.speed);
  }
  const ControllerParams& params_;
  const SensorSuiteSpec& build_;
};

/// failure_distance(_rf): the failed sensor's delivered value (the 0.01 m sentinel) still reaches
/// the nearest-obstacle distance of the speed law, as its clearance term: V = cap g(e) min(h(d), m + ...)
/// falls to cap g(e) m (m = proximity_speed_min, fitted on Simulation 1). Not the corridor term:
/// h(0.01 m) = 0 would stop the robot, and the study's robot drives on.
class FailureDistanceSpeed final : public ReadingSpeed {
 public:
  FailureDistanceSpeed(const SubBehaviourResources& r, bool scanner_too) : ReadingSpeed(r), scanner_too_(scanner_too) {}

 private:
  double adjust(const StepContext& ctx, double c_near_m) const override {
    if (anyRangefinderFailed(ctx.health) || (scanner_too_ && ctx.health.scanner_failed))
      c_near_m = std::min(c_near_m, params_.detection.sentinel_m);
    return ReadingSpeed::adjust(ctx, c_near_m);
  }
  bool scanner_too_;
};

/// failure_cap(_rf): an explicit reduced top speed while a failure is detected:
/// V = readings.failure_speed_factor x the study's V.
class FailureCapSpeed final : public ReadingSpeed {
 public:
  FailureCapSpeed(const SubBehaviourResources& r, bool scanner_too) : ReadingSpeed(r), scanner_too_(scanner_too) {}

 private:
  double adjust(const StepContext& ctx, double c_near_m) const override {
    const double v = ReadingSpeed::adjust(ctx, c_near_m);
    const bool failed = anyRangefinderFailed(ctx.health) || (scanner_too_ && ctx.health.scanner_failed);
    return failed ? params_.readings.failure_speed_factor * v : v;
  }
  bool scanner_too_;
};

/// failed_max_proximity: sub-behaviour 4 reads a failed rangefinder as an obstacle at the nearest
/// range (proximity readings.failed_proximity, 1 by default) instead of leaving it out: it slows
/// the forward part by its slow weight and turns the robot away from its side.
class FailedMaxProximityBraitenberg final : public SubBehaviour {
 public:
  explicit FailedMaxProximityBraitenberg(const SubBehaviourResources& r) : params_(r.params), b_(r.braitenberg) {}
  WheelSpeeds wheels(const StepContext& ctx, ControllerOutput&) override {
    const BraitenbergParams& bp = params_.braitenberg;
    double slow = 0.0, left = 0.0, right = 0.0;
    for (int k = 0; k < b_.sensors(); ++k) {
      const auto uk = static_cast<std::size_t>(k);
      const bool failed = uk < ctx.health.rangefinder_failed.size() && ctx.health.rangefinder_failed[uk];
      const double p = failed ? params_.readings.failed_proximity : b_.proximity(k);
      slow += b_.slowWeight(k) * p;
      left += b_.leftWeight(k) * p;
      right += b_.rightWeight(k) * p;
    }
    const double v = ctx.avoidSpeed_mps(params_.speed) * std::max(0.0, 1.0 - slow);
    return {v - bp.turn_speed_mps * std::min(1.0, left), v - bp.turn_speed_mps * std::min(1.0, right)};
  }

 private:
  const ControllerParams& params_;
  Braitenberg& b_;  // classified by the controller this step (perceive)
};

}  // namespace

void addReadingVariants(SubBehaviourRegistry& reg) {
  reg.add(Slot::Speed, "failure_distance",
          "a failed rangefinder's or scanner's 0.01 m still reaches the clearance term: V = cap g(e) m",
          factoryOf<FailureDistanceSpeed>(true));
  reg.add(Slot::Speed, "failure_distance_rf",
          "as failure_distance, for failed rangefinders only (the scanner's weight c3 = 0 handles it)",
          factoryOf<FailureDistanceSpeed>(false));
  reg.add(Slot::Speed, "failure_cap", "V x readings.failure_speed_factor while any failure is detected",
          factoryOf<FailureCapSpeed>(true));
  reg.add(Slot::Speed, "failure_cap_rf", "V x readings.failure_speed_factor while a rangefinder failure is detected",
          factoryOf<FailureCapSpeed>(false));
  reg.add(Slot::Braitenberg, "failed_max_proximity",
          "a failed rangefinder is read as proximity readings.failed_proximity (an obstacle at the nearest range)",
          factoryOf<FailedMaxProximityBraitenberg>());
}

}  // namespace ibis::control
