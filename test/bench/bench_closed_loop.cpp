// Closed-loop speed on the paper scenario (start (0, 0) east, goal (25.5, 0)), in simulated seconds
// per wall second:
//  - BM_IbisClosedLoop_Paper: the full ibis run of Simulation 1 (platform, every sensor, the IBIS
//    navigator) through experiment::runOne, no output files.
//  - BM_MrptReactiveNav_Paper: the baseline the README compares against, MRPT's own
//    CReactiveNavigationSystem (PTG-based, experiments/baselines/reactive2d-ibis.ini) driving MRPT's
//    CVehicleSimul_DiffDriven at 100 Hz, its obstacles a 101-beam horizontal scan of the same world.
// Run: bench_closed_loop --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleSimul_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CReactiveNavigationSystem.h>
#include <mrpt/nav/reactive/CRobot2NavInterfaceForSimulator.h>
#include <mrpt/system/COutputLogger.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"
#include "ibis/navigation/baselines.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/world/contact.h"
#include "ibis/world/raycast.h"
#include "ibis/world/world.h"

namespace {

using namespace ibis;

const std::string kSrc = IBIS_SOURCE_DIR;

// ------------------------------------------------------------------------------------------ ibis

void BM_IbisClosedLoop_Paper(benchmark::State& state) {
  const experiment::ExperimentSpec spec = experiment::loadExperiment(kSrc + "/experiments/paper/sim1.yaml");
  const experiment::RunSpec& run = spec.runs.front();
  double sim_s = 0.0;
  long steps = 0;
  experiment::RunResult last;
  for (auto _ : state) {
    last = experiment::runOne(spec, run, experiment::RunOutputs{});
    sim_s += last.duration_s;
    steps += last.control_steps;
    benchmark::DoNotOptimize(last.indices);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["control_steps"] = static_cast<double>(last.control_steps);
  state.counters["sim_s"] = last.duration_s;
  state.counters["collisions"] = last.collisions;
  state.counters["goal_dist_m"] = last.final_goal_distance_m;
}
BENCHMARK(BM_IbisClosedLoop_Paper)->Unit(benchmark::kMillisecond)->UseRealTime();

// ----------------------------------------------------------------------------- MRPT baseline

// MRPT's simulator interface, with its obstacles sensed as a horizontal 101-beam scan of the ibis
// world from the scanner's mount (the ibis scanner is tilted 4 deg down; the PTG navigator wants
// obstacle points, so its rays stay level at the mount height and never meet the ground).
class PaperWorldRobot : public mrpt::nav::CRobot2NavInterfaceForSimulator_DiffDriven {
 public:
  PaperWorldRobot(mrpt::kinematics::CVehicleSimul_DiffDriven& sim, const world::World& world, const ScannerSpec& scanner)
      : CRobot2NavInterfaceForSimulator_DiffDriven(sim), sim_(sim), caster_(world), scanner_(scanner) {
    for (int i = 0; i < scanner_.beams; ++i) {
      const double a = scanner_.beamAngle(i);
      beam_cos_.push_back(std::cos(a));
      beam_sin_.push_back(std::sin(a));
    }
    xs_.reserve(scanner_.beams);
    ys_.reserve(scanner_.beams);
    zs_.reserve(scanner_.beams);
  }

  // The stock interface stamps poses with now(): in Simulated clock mode that is the sim time.
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override {
    const mrpt::math::TPose2D P = sim_.getCurrentGTPose();
    const Pose2 X_WB{P.x, P.y, P.phi};
    const Vec2 o_W = X_WB.transformPoint(Vec2(scanner_.mount.x_m, scanner_.mount.y_m));
    const double c = std::cos(P.phi + scanner_.mount.yaw_rad), s = std::sin(P.phi + scanner_.mount.yaw_rad);
    xs_.clear();
    ys_.clear();
    zs_.clear();
    for (int i = 0; i < scanner_.beams; ++i) {
      // Beam direction in W: sensor yaw, then the beam angle; horizontal.
      const double dx = c * beam_cos_[i] - s * beam_sin_[i], dy = s * beam_cos_[i] + c * beam_sin_[i];
      const world::RayHit h = caster_.cast({Vec3(o_W.x(), o_W.y(), scanner_.mount.z_m), Vec3(dx, dy, 0.0)},
                                           scanner_.range_max_m);
      if (!h.hit() || h.range_m < scanner_.range_min_m) continue;
      // Robot frame: mount position + range along the beam (sensor yaw + beam angle).
      const double a = scanner_.mount.yaw_rad;
      const double bx = std::cos(a) * beam_cos_[i] - std::sin(a) * beam_sin_[i];
      const double by = std::sin(a) * beam_cos_[i] + std::cos(a) * beam_sin_[i];
      xs_.push_back(static_cast<float>(scanner_.mount.x_m + h.range_m * bx));
      ys_.push_back(static_cast<float>(scanner_.mount.y_m + h.range_m * by));
      zs_.push_back(static_cast<float>(scanner_.mount.z_m));
    }
    obstacles.setAllPoints(xs_, ys_, zs_);
    timestamp = mrpt::Clock::now();
    ++scans;
    return true;
  }

  long scans{0};

 private:
  mrpt::kinematics::CVehicleSimul_DiffDriven& sim_;
  world::RayCaster caster_;
  ScannerSpec scanner_;
  std::vector<double> beam_cos_, beam_sin_;
  std::vector<float> xs_, ys_, zs_;
};

struct MrptRunResult {
  double sim_s{0.0};
  long steps{0};
  bool reached{false};
  int collisions{0};
  double goal_dist_m{0.0};
};

MrptRunResult runMrptReactive(const world::World& world, const sensors::RobotDescription& robot,
                              const std::string& cache_dir, const world::ContactChecker& contact,
                              benchmark::State& state) {
  constexpr double kTmax_s = 100.0;
  constexpr double kStep_s = 0.01;          // 100 Hz: navigationStep + simulateOneTimeStep
  constexpr double kTargetAllowed_m = 0.5;  // the study's goal tolerance e <= 0.5 m
  const double t0_s = 1.0e9;                // mrpt epoch of sim time 0
  auto setClock = [&](double t) { mrpt::Clock::setSimulatedTime(mrpt::Clock::fromDouble(t0_s + t)); };

  state.PauseTiming();  // construction and PTG initialisation are not part of the loop
  setClock(0.0);
  mrpt::kinematics::CVehicleSimul_DiffDriven sim;
  sim.setDelayModelParams(robot.platform.wheel_lag_tau_s, 0.0);
  sim.setCurrentGTPose(mrpt::math::TPose2D(world.start.x_m, world.start.y_m, world.start.yaw_rad));
  PaperWorldRobot iface(sim, world, robot.sensors.scanner);
  // The same factory the experiment runner uses for its mrpt_reactive baseline: the IBIS speed
  // cap (1.4 m/s), 60 deg/s, the 1.3 x 0.85 m body.
  const auto nav_owner = navigation::makeMrptReactiveNavigator(
      iface, robot.platform, 1.4, 60.0, kSrc + "/experiments/baselines/reactive2d-ibis.ini", cache_dir);
  mrpt::nav::CAbstractNavigator& nav = *nav_owner;
  mrpt::nav::CAbstractNavigator::TNavigationParams np;
  np.target.target_coords = mrpt::math::TPose2D(world.goal_m.x(), world.goal_m.y(), 0.0);
  np.target.targetAllowedDistance = kTargetAllowed_m;
  nav.navigate(&np);
  state.ResumeTiming();

  MrptRunResult r;
  const Footprint fp = robot.platform.footprint();
  bool in_contact = false;
  const long max_steps = std::lround(kTmax_s / kStep_s);
  for (long k = 0; k < max_steps; ++k) {
    setClock(sim.getTime());
    nav.navigationStep();
    ++r.steps;
    if (nav.getCurrentState() != mrpt::nav::CAbstractNavigator::NAVIGATING) break;
    sim.simulateOneTimeStep(kStep_s);
    const mrpt::math::TPose2D P = sim.getCurrentGTPose();
    const bool c = contact.inContact({P.x, P.y, P.phi}, fp);
    if (c && !in_contact) ++r.collisions;
    in_contact = c;
  }
  const mrpt::math::TPose2D P = sim.getCurrentGTPose();
  r.sim_s = sim.getTime();
  r.goal_dist_m = std::hypot(P.x - world.goal_m.x(), P.y - world.goal_m.y());
  r.reached = nav.getCurrentState() == mrpt::nav::CAbstractNavigator::IDLE && r.goal_dist_m <= kTargetAllowed_m + 0.1;
  return r;
}

void BM_MrptReactiveNav_Paper(benchmark::State& state) {
  const world::World world = world::loadWorld(kSrc + "/maps/paper.yaml");
  const sensors::RobotDescription robot = sensors::loadRobot(kSrc + "/experiments/robots/ibis.yaml");
  const world::ContactChecker contact(world);
  const std::filesystem::path cache = navigation::defaultPtgCacheDir();

  const int previous_clock = static_cast<int>(mrpt::Clock::getActiveClock());
  mrpt::Clock::setActiveClock(mrpt::Clock::Simulated);
  double sim_s = 0.0;
  MrptRunResult last;
  for (auto _ : state) {
    last = runMrptReactive(world, robot, cache.string(), contact, state);
    sim_s += last.sim_s;
  }
  mrpt::Clock::setActiveClock(static_cast<mrpt::Clock::Source>(previous_clock));
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["control_steps"] = static_cast<double>(last.steps);
  state.counters["sim_s"] = last.sim_s;
  state.counters["reached_goal"] = last.reached ? 1.0 : 0.0;
  state.counters["collisions"] = last.collisions;
  state.counters["goal_dist_m"] = last.goal_dist_m;
}
BENCHMARK(BM_MrptReactiveNav_Paper)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
