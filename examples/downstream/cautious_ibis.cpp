// A downstream use of ibis: register a sub-behaviour variant of your own and run the study's
// paper world closed loop with it, through the installed library only.
//
// The variant, "cautious", replaces the speed sub-behaviour (slot 2): the study's speed law,
// capped at a fraction of the semiautonomy cap. It is selected by name, exactly as a controller
// file would select it (`sub_behaviours: {speed: cautious}`).
//
//   cautious_ibis [EXPERIMENT.yaml] [fraction]     (defaults: the installed sim1.yaml, 0.6)
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "ibis/control/speed.h"
#include "ibis/control/sub_behaviour.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"

namespace {

class CautiousSpeed final : public ibis::control::SubBehaviour {
 public:
  CautiousSpeed(const ibis::control::SubBehaviourResources& r, double fraction)
      : params_(r.params), build_(r.build), fraction_(fraction) {}
  void prepare(ibis::control::StepContext& ctx) override {
    const auto& sp = params_.speed;
    ctx.nearest_obstacle_m = ibis::control::nearestInCorridor(ctx.points.data(), ctx.points.size(), sp.corridor_half_width_m);
    const double clearance_m = ibis::control::nearestClearance(ctx.points.data(), ctx.n_vfh, build_.body.halfLength_m(),
                                                               build_.body.halfWidth_m());
    ctx.speed_mps = std::min(fraction_ * ctx.v_cap_mps,
                             ibis::control::speedLaw(ctx.goal_distance_m, ctx.nearest_obstacle_m, clearance_m,
                                                     ctx.v_cap_mps, sp));
  }
  ibis::WheelSpeeds wheels(const ibis::control::StepContext& ctx, ibis::control::ControllerOutput&) override {
    return ibis::control::speedWheels(ctx.speed_mps, params_.speed);
  }

 private:
  const ibis::control::ControllerParams& params_;
  const ibis::SensorSuiteSpec& build_;
  double fraction_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string experiment = argc > 1 ? argv[1] : std::string(IBIS_DATA_DIR) + "/experiments/paper/sim1.yaml";
  const double fraction = argc > 2 ? std::atof(argv[2]) : 0.6;
  try {
    ibis::control::SubBehaviourRegistry::instance().add(
        ibis::control::Slot::Speed, "cautious", "the study's speed law capped at a fraction of the cap",
        [fraction](const ibis::control::SubBehaviourResources& r) { return std::make_unique<CautiousSpeed>(r, fraction); });

    ibis::experiment::ExperimentSpec spec = ibis::experiment::loadExperiment(experiment);
    const ibis::experiment::RunResult study = ibis::experiment::runOne(spec, spec.runs.at(0), {});
    spec.controller.sub_behaviours[static_cast<std::size_t>(ibis::control::Slot::Speed)] = "cautious";
    const ibis::experiment::RunResult cautious = ibis::experiment::runOne(spec, spec.runs.at(0), {});

    std::cout << "world " << spec.world.name << ", run " << spec.runs.at(0).name << "\n"
              << "  study    speed: reached " << study.indices.reached << ", T " << study.indices.T_s << " s, vmax "
              << study.indices.vmax_mps << " m/s\n"
              << "  cautious speed: reached " << cautious.indices.reached << ", T " << cautious.indices.T_s << " s, vmax "
              << cautious.indices.vmax_mps << " m/s (cap " << fraction * spec.controller.semiautonomy_speed_max_mps
              << " m/s)\n";
    // The run must reach the goal and the variant must really be in charge of the speed.
    const bool ok = study.indices.reached && cautious.indices.reached &&
                    cautious.indices.vmax_mps <= fraction * spec.controller.semiautonomy_speed_max_mps + 0.05 &&
                    cautious.indices.T_s > study.indices.T_s;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
