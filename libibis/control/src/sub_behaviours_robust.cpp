// Robust sub-behaviour variants (docs/worlds.md "The robust controller"), chosen by name in a
// controller file (`sub_behaviours:`; experiments/controllers/robust.yaml). The "study" variants
// stay the default: the paper experiments do not change.
//
//  - Heading-aware speed (speed, vfh and braitenberg "heading_aware"): the forward speed each of
//    the three speed-carrying sub-behaviours adds is scaled by
//        f = clip((cos err - cos 60 deg) / (1 - cos 60 deg), 0, 1),  err = target direction - heading,
//    so with the target more than 60 deg off the heading the robot turns on the spot (sub-behaviour
//    1 alone), instead of driving on at full speed while turning at full rate (the study's law
//    ignores the heading error, and the VFH clamps its target to the edge of its 90 deg span).
//    Only while every obstacle point is at least 0.6 m from the footprint: a turn on the spot
//    sweeps the corners out to the half-diagonal, and beside a wall it hits the bumpers.
//  - Corridor entry (braitenberg "heading_aware"): the crossed inhibition must not drive both
//    wheels backwards while the path corridor ahead is clear (the nearest obstacle in it beyond the
//    stop distance): in a passage wider than the robot the door jambs seen by the front-side
//    rangefinders make it brake into reverse and circle outside. Both wheels are raised together
//    until the faster one is at 0, which keeps the turn and drops the reversing.
//  - Goal-aware windows (speed, vfh and braitenberg "goal_aware"): what lies beyond the target
//    does not count. The target is the goal, or with route guidance (robust.route_guidance) the
//    route's carrot (StepContext::target_distance_m): beyond it the route, not the reactive laws,
//    decides which way to go.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ibis/control/braitenberg.h"
#include "ibis/control/speed.h"
#include "ibis/control/sub_behaviour.h"
#include "ibis/control/vfh.h"
#include "sub_behaviours_robust.h"

namespace ibis::control {
namespace {

constexpr double kTurnOnSpotAngle_rad = 60.0 * kPi / 180.0;
/// Turning on the spot sweeps the body's corners out to its half-diagonal: only with this much
/// footprint clearance to every obstacle point (seen or remembered); closer, the study's law.
constexpr double kSpinClearance_m = 0.6;
/// Goal-aware speed: an obstacle this far beyond the front of the robot standing at the goal is ignored.
constexpr double kBeyondGoalMargin_m = 0.25;

/// The heading-aware factor f of the target direction (relative to the heading).
double headingFactor(const StepContext& ctx, const SensorSuiteSpec& build) {
  const double c_near = nearestClearance(ctx.points.data(), ctx.points.size(), build.body.halfLength_m(),
                                         build.body.halfWidth_m());
  if (c_near < kSpinClearance_m) return 1.0;
  const double c0 = std::cos(kTurnOnSpotAngle_rad);
  return std::clamp((std::cos(ctx.target_rad) - c0) / (1.0 - c0), 0.0, 1.0);
}

/// Heading-aware speed: the study's V, its forward share scaled by the heading factor.
/// goal_aware: the obstacle factor ignores an obstacle in the path corridor beyond the target
/// (farther than the target distance + the half-length + kBeyondGoalMargin_m: the front stops short
/// of it at the goal, where the goal factor has already slowed the robot to a crawl). The study's
/// law slows for the end wall of a dead-end corridor behind the goal, and with the goal factor on
/// top the robot crawls to a standstill short of the goal.
class HeadingAwareSpeed final : public SubBehaviour {
 public:
  HeadingAwareSpeed(const SubBehaviourResources& r, bool goal_aware)
      : params_(r.params), build_(r.build), goal_aware_(goal_aware) {}
  void prepare(StepContext& ctx) override {
    // V itself as the study's law computes it (the WaterTank and the other slots read it).
    const double c_near_m = speedPerception(ctx, params_.speed, build_);
    const bool beyond_goal =
        ctx.nearest_obstacle_m > ctx.target_distance_m + build_.body.halfLength_m() + kBeyondGoalMargin_m;
    const double d_m = goal_aware_ && beyond_goal ? std::numeric_limits<double>::infinity() : ctx.nearest_obstacle_m;
    ctx.speed_mps = speedLaw(ctx.goal_distance_m, d_m, c_near_m, ctx.v_cap_mps, params_.speed);
  }
  WheelSpeeds wheels(const StepContext& ctx, ControllerOutput&) override {
    return speedWheels(ctx.speed_mps * headingFactor(ctx, build_), params_.speed);
  }

 private:
  const ControllerParams& params_;
  const SensorSuiteSpec& build_;
  bool goal_aware_;
};

/// Heading-aware VFH+: the study's histogram and choice, its forward share scaled by the heading
/// factor. goal_aware: the histogram leaves out points farther from the robot than the target
/// distance plus the enlargement radius (they cannot be met on the way to the target): the study's
/// window (d_max, 6 m) puts the end wall of a dead-end corridor 1.2 m behind the goal into the goal
/// direction, and the robot steers into the side walls instead of driving on.
class HeadingAwareVfh final : public SubBehaviour {
 public:
  HeadingAwareVfh(const SubBehaviourResources& r, bool goal_aware)
      : params_(r.params), build_(r.build), vfh_(r.vfh), goal_aware_(goal_aware) {
    if (goal_aware_) near_.reserve(static_cast<std::size_t>(build_.scanner.beams) + 1024);
  }
  WheelSpeeds wheels(const StepContext& ctx, ControllerOutput& out) override {
    if (!ctx.scanner_ok) return {};
    const Vec2* points = ctx.points.data();
    std::size_t n = ctx.n_vfh;
    if (goal_aware_) {
      const double window_m = ctx.target_distance_m + params_.vfh.robot_radius_m + params_.vfh.safety_distance_m;
      near_.clear();
      for (std::size_t i = 0; i < ctx.n_vfh; ++i)
        if (ctx.points[i].squaredNorm() <= window_m * window_m) near_.push_back(ctx.points[i]);
      points = near_.data();
      n = near_.size();
    }
    const VfhResult& r = vfh_.updatePoints(points, n, ctx.target_rad, ctx.input.X_WB_estimate.yaw_rad);
    out.vfh_direction_rad = r.direction_rad;
    out.vfh_blocked = r.blocked;
    return vfhWheels(r, ctx.avoidSpeed_mps(params_.speed) * headingFactor(ctx, build_), ctx.track_eff_m);
  }

 private:
  const ControllerParams& params_;
  const SensorSuiteSpec& build_;
  Vfh& vfh_;
  bool goal_aware_;
  std::vector<Vec2> near_;  ///< goal_aware: the points inside the goal window (reserved: no allocation per step)
};

/// goal_aware: convex hazards farther (horizontally, from their rangefinder) than the target distance
/// + kBeyondGoalMargin_m cannot be met on the way to the goal and do not count: the study's map
/// brakes with a fixed turn speed on every wall within 10 m, which stops a slow robot short of a
/// goal between two walls.
class HeadingAwareBraitenberg final : public SubBehaviour {
 public:
  HeadingAwareBraitenberg(const SubBehaviourResources& r, bool goal_aware)
      : params_(r.params), build_(r.build), braitenberg_(r.braitenberg), goal_aware_(goal_aware) {}
  WheelSpeeds wheels(const StepContext& ctx, ControllerOutput&) override {
    const double v_share = ctx.avoidSpeed_mps(params_.speed) * headingFactor(ctx, build_);
    WheelSpeeds u = goal_aware_ ? braitenberg_.wheelsWithin(v_share, ctx.target_distance_m + kBeyondGoalMargin_m)
                                : braitenberg_.wheels(v_share).u;
    const bool corridor_clear = ctx.nearest_obstacle_m > params_.speed.obstacle_stop_distance_m;
    if (corridor_clear && u.left_mps < 0.0 && u.right_mps < 0.0) {
      const double lift = -std::max(u.left_mps, u.right_mps);
      u.left_mps += lift;
      u.right_mps += lift;
    }
    return u;
  }

 private:
  const ControllerParams& params_;
  const SensorSuiteSpec& build_;
  Braitenberg& braitenberg_;
  bool goal_aware_;
};

}  // namespace

void registerRobustVariants(SubBehaviourRegistry& reg) {
  reg.add(Slot::Speed, "heading_aware", "study V; its forward share scaled to 0 as the target goes 60 deg off the heading",
          factoryOf<HeadingAwareSpeed>(false));
  reg.add(Slot::Speed, "goal_aware", "heading_aware V whose obstacle factor ignores an obstacle beyond the target (the goal, or the route's carrot)",
          factoryOf<HeadingAwareSpeed>(true));
  reg.add(Slot::Vfh, "heading_aware", "study VFH+; forward share scaled to 0 as the target goes 60 deg off the heading",
          factoryOf<HeadingAwareVfh>(false));
  reg.add(Slot::Vfh, "goal_aware", "heading_aware VFH+ whose histogram ignores points beyond the target distance + enlargement",
          factoryOf<HeadingAwareVfh>(true));
  reg.add(Slot::Braitenberg, "heading_aware",
          "study map; forward share heading-aware, never both wheels backwards while the path corridor is clear",
          factoryOf<HeadingAwareBraitenberg>(false));
  reg.add(Slot::Braitenberg, "goal_aware", "heading_aware map without the convex hazards beyond the target distance",
          factoryOf<HeadingAwareBraitenberg>(true));
}

}  // namespace ibis::control
