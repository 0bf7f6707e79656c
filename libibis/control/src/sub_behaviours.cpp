// The registered sub-behaviour variants. "study" in each slot is the reconstruction documented
// in goal_heading.h, speed.h, vfh.h and braitenberg.h.
#include <limits>
#include <stdexcept>

#include "ibis/control/braitenberg.h"
#include "ibis/control/goal_heading.h"
#include "ibis/control/speed.h"
#include "ibis/control/sub_behaviour.h"
#include "ibis/control/vfh.h"
#include "sub_behaviours_robust.h"
#include "sub_behaviours_readings.h"

namespace ibis::control {
namespace {

/// Sub-behaviour 1: turn toward the target direction at K_psi times the heading error.
class StudyGoalHeading final : public SubBehaviour {
 public:
  explicit StudyGoalHeading(const SubBehaviourResources& r) : params_(r.params) {}
  WheelSpeeds wheels(const StepContext& ctx, ControllerOutput&) override {
    return goalHeadingWheels(ctx.target_rad, params_.heading, ctx.track_eff_m);
  }

 private:
  const ControllerParams& params_;
};

/// Sub-behaviour 2: V(goal distance, nearest corridor obstacle, footprint clearance); (1 - sigma) V
/// to both wheels.
class StudySpeed final : public SubBehaviour {
 public:
  explicit StudySpeed(const SubBehaviourResources& r) : params_(r.params), build_(r.build) {}
  void prepare(StepContext& ctx) override {
    ctx.speed_mps = studySpeed(ctx, params_.speed, build_);
  }
  WheelSpeeds wheels(const StepContext& ctx, ControllerOutput&) override { return speedWheels(ctx.speed_mps, params_.speed); }

 private:
  const ControllerParams& params_;
  const SensorSuiteSpec& build_;
};

/// Sub-behaviour 3: VFH+ on the scanner's obstacle beams and the remembered hazards; nothing
/// when the scanner has failed (its weight c3 is then 0 as well).
class StudyVfh final : public SubBehaviour {
 public:
  explicit StudyVfh(const SubBehaviourResources& r) : params_(r.params), vfh_(r.vfh) {}
  WheelSpeeds wheels(const StepContext& ctx, ControllerOutput& out) override {
    if (!ctx.scanner_ok) return {};
    // The histogram takes the scanner's obstacle beams and the remembered holes and overhangs
    // (the scanner does not see those), a small certainty grid as in the original VFH.
    const VfhResult& r = vfh_.updatePoints(ctx.points.data(), ctx.n_vfh, ctx.target_rad, ctx.input.X_WB_estimate.yaw_rad);
    out.vfh_direction_rad = r.direction_rad;
    out.vfh_blocked = r.blocked;
    return vfhWheels(r, ctx.avoidSpeed_mps(params_.speed), ctx.track_eff_m);
  }

 private:
  const ControllerParams& params_;
  Vfh& vfh_;  // the controller resets it with the navigation
};

/// Sub-behaviour 4: the Braitenberg map of the classified rangefinder readings.
class StudyBraitenberg final : public SubBehaviour {
 public:
  explicit StudyBraitenberg(const SubBehaviourResources& r) : params_(r.params), braitenberg_(r.braitenberg) {}
  WheelSpeeds wheels(const StepContext& ctx, ControllerOutput&) override {
    return braitenberg_.wheels(ctx.avoidSpeed_mps(params_.speed)).u;
  }

 private:
  const ControllerParams& params_;
  Braitenberg& braitenberg_;
};

}  // namespace

double speedPerception(StepContext& ctx, const SpeedParams& speed, const SensorSuiteSpec& build) {
  ctx.nearest_obstacle_m = nearestInCorridor(ctx.points.data(), ctx.points.size(), speed.corridorHalfWidth_m(ctx.scanner_ok));
  // Proximity from the scanner and the remembered holes/overhangs: the live rangefinder echoes
  // already slow the robot through sub-behaviour 4's own factor f_4 (counting them twice made the
  // rangefinder-only robot, scanner failed, crawl and turn into obstacles at a tight radius).
  const double hl = build.body.halfLength_m(), hw = build.body.halfWidth_m();
  if (speed.passage_side_gap_m > 0.0 && inPassage(ctx.points.data(), ctx.n_vfh, hl, hw, speed.passage_side_gap_m))
    return std::numeric_limits<double>::infinity();
  return nearestClearance(ctx.points.data(), ctx.n_vfh, hl, hw);
}

double studySpeed(StepContext& ctx, const SpeedParams& speed, const SensorSuiteSpec& build) {
  const double c_near_m = speedPerception(ctx, speed, build);
  return speedLaw(ctx.goal_distance_m, ctx.nearest_obstacle_m, c_near_m, ctx.v_cap_mps, speed);
}

const char* toString(Slot s) {
  switch (s) {
    case Slot::GoalHeading: return "goal_heading";
    case Slot::Speed: return "speed";
    case Slot::Vfh: return "vfh";
    case Slot::Braitenberg: return "braitenberg";
  }
  return "?";
}

SubBehaviourRegistry& SubBehaviourRegistry::instance() {
  static SubBehaviourRegistry r = [] {
    SubBehaviourRegistry reg;
    reg.add(Slot::GoalHeading, "study", "omega = sat(K_psi * target error); turning only", factoryOf<StudyGoalHeading>());
    reg.add(Slot::Speed, "study", "V = cap x goal ramp x min(corridor obstacle ramp, footprint proximity factor)",
            factoryOf<StudySpeed>());
    reg.add(Slot::Vfh, "study", "VFH+ on the 101 beams (ground returns rejected) and remembered hazards",
            factoryOf<StudyVfh>());
    reg.add(Slot::Braitenberg, "study", "Braitenberg 3b explorer (crossed inhibition) on geometry-classified readings",
            factoryOf<StudyBraitenberg>());
    registerRobustVariants(reg);  // sub_behaviours_robust.cpp
    addReadingVariants(reg);  // the candidate readings of docs/readings.md
    return reg;
  }();
  return r;
}

void SubBehaviourRegistry::add(Slot slot, const std::string& variant, const std::string& doc,
                               SubBehaviourFactory factory) {
  IBIS_CHECK(!has(slot, variant), std::string("sub-behaviour variant registered twice: ") + toString(slot) + "/" + variant);
  entries_.push_back({slot, variant, doc, std::move(factory)});
}

bool SubBehaviourRegistry::has(Slot slot, const std::string& variant) const {
  for (const Entry& e : entries_)
    if (e.slot == slot && e.variant == variant) return true;
  return false;
}

std::vector<std::string> SubBehaviourRegistry::variants(Slot slot) const {
  std::vector<std::string> out;
  for (const Entry& e : entries_)
    if (e.slot == slot) out.push_back(e.variant);
  return out;
}

std::string SubBehaviourRegistry::doc(Slot slot, const std::string& variant) const {
  for (const Entry& e : entries_)
    if (e.slot == slot && e.variant == variant) return e.doc;
  return "";
}

std::unique_ptr<SubBehaviour> SubBehaviourRegistry::make(Slot slot, const std::string& variant,
                                                         const SubBehaviourResources& resources) const {
  for (const Entry& e : entries_)
    if (e.slot == slot && e.variant == variant) return e.factory(resources);
  std::string known;
  for (const std::string& v : variants(slot)) known += (known.empty() ? "" : ", ") + v;
  throw std::invalid_argument(std::string("unknown ") + toString(slot) + " variant '" + variant + "'; known: " + known);
}

}  // namespace ibis::control
