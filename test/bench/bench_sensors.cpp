// Sensor sampling speed (the targets): one full sample of every IBIS sensor, in the paper
// world and in the 1000-obstacle field (cost should not grow with the obstacle count), against
// the same 108 rays (101 scanner beams + 7 rangefinders) through Bullet's rayTest and MRPT's
// COpenGLScene::traceRay. Poses cycle along the start->goal route so no cache flatters a pose.
//  - BM_IbisRayCast_108_*: the 108 rays one by one (RayCaster::cast);
//  - BM_IbisRayFan_108_*: as the sensor suite casts them (the scanner's 101 as one fan, castFan);
//  - lower bounds of a sample: BM_IbisRayFan_108_Empty (the same rays over bare ground: one
//    ray-plane intersection each) and BM_ScannerNoise_101 (the 101 Gaussian draws of one scan).
// Run: bench_sensors --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <optional>
#include <string>
#include <vector>

#include "ibis/core/rng.h"
#include "support/bullet_world.h"
#include "ibis/interop/scene.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/sensors/sensor_suite.h"
#include "ibis/world/raycast.h"
#include "ibis/world/world.h"

namespace {

using namespace ibis;

const std::string kSrc = IBIS_SOURCE_DIR;

struct Fixture {
  world::World world;
  sensors::RobotDescription robot;
  std::vector<Pose2> poses;  // along the route, with a small lateral and heading wiggle

  explicit Fixture(const std::string& world_file)
      : world(world::loadWorld(kSrc + "/" + world_file)),
        robot(sensors::loadRobot(kSrc + "/experiments/robots/ibis.yaml")) {
    Rng rng(7);
    const Vec2 a = world.start.position(), b = world.goal_m;
    const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    for (int i = 0; i < 256; ++i) {
      const Vec2 p = a + (0.9 * i / 256.0) * (b - a);
      poses.push_back({p.x(), p.y() + rng.uniform(-0.3, 0.3), heading + rng.uniform(-0.2, 0.2)});
    }
  }
};

Fixture& paper() {
  static Fixture f("maps/paper.yaml");
  return f;
}
Fixture& field1000() {
  static Fixture f("test/data/worlds/field1000.yaml");
  return f;
}

// The 101 scanner beams and 7 rangefinder beams of `spec` at X_WB, in the world frame.
void sensorRays(const SensorSuiteSpec& spec, const Pose2& X_WB, std::vector<Ray3>& rays, std::vector<double>& max_m) {
  rays.clear();
  max_m.clear();
  const Eigen::Isometry3d X_WS = sensorPoseInWorld(X_WB, spec.scanner.mount);
  for (int i = 0; i < spec.scanner.beams; ++i) {
    const double psi = spec.scanner.beamAngle(i);
    rays.push_back({X_WS.translation(), X_WS.linear() * Vec3(std::cos(psi), std::sin(psi), 0.0)});
    max_m.push_back(spec.scanner.range_max_m);
  }
  for (const auto& rf : spec.rangefinders) {
    const Eigen::Isometry3d X_WR = sensorPoseInWorld(X_WB, rf.mount);
    rays.push_back({X_WR.translation(), X_WR.linear() * Vec3::UnitX()});
    max_m.push_back(rf.range_max_m);
  }
}

void sampleAllBench(benchmark::State& state, Fixture& fx) {
  sensors::SensorSuite suite(fx.robot.sensors, fx.world, Rng(1));
  SensorFrame frame = suite.makeFrame();
  robot::PlatformState truth;
  truth.v_mps = 1.0;
  std::size_t i = 0;
  double t = 0.0;
  for (auto _ : state) {
    truth.X_WB = fx.poses[i++ & 255];
    suite.sampleAll(truth, t, frame);
    t += 0.01;
    benchmark::DoNotOptimize(frame.scan.range_m.data());
  }
  state.counters["obstacles"] = static_cast<double>(fx.world.obstacleCount());
}

void BM_SensorSample_Paper(benchmark::State& state) { sampleAllBench(state, paper()); }
void BM_SensorSample_Field1000(benchmark::State& state) { sampleAllBench(state, field1000()); }

// The same 108 rays through three casters. Rays are precomputed per pose (outside the timing).
template <class Caster>
void rays108(benchmark::State& state, Fixture& fx, const Caster& cast) {
  std::vector<std::vector<Ray3>> rays(fx.poses.size());
  std::vector<double> max_m;
  for (std::size_t k = 0; k < fx.poses.size(); ++k) sensorRays(fx.robot.sensors, fx.poses[k], rays[k], max_m);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& rs = rays[i++ & 255];
    double sum = 0.0;
    for (std::size_t j = 0; j < rs.size(); ++j) sum += cast(rs[j], max_m[j]);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["rays"] = static_cast<double>(rays[0].size());
}

void BM_IbisRayCast_108_Paper(benchmark::State& state) {
  const world::RayCaster rc(paper().world);
  rays108(state, paper(), [&](const Ray3& r, double m) { return rc.cast(r, m).range_m; });
}
void BM_IbisRayCast_108_Field1000(benchmark::State& state) {
  const world::RayCaster rc(field1000().world);
  rays108(state, field1000(), [&](const Ray3& r, double m) { return rc.cast(r, m).range_m; });
}
void BM_BulletRayTest_108(benchmark::State& state) {
  const testing::BulletWorld bw(paper().world);
  rays108(state, paper(), [&](const Ray3& r, double m) { return bw.cast(r, m); });
}
void BM_MrptTraceRay_108(benchmark::State& state) {
  const interop::MrptSceneRayCaster mr(paper().world);
  rays108(state, paper(), [&](const Ray3& r, double m) { return mr.cast(r, m); });
}

// The 108 rays as the sensor suite casts them: the 101 scanner beams as one fan, the 7
// rangefinders one by one.
void rayFan108(benchmark::State& state, Fixture& fx) {
  const SensorSuiteSpec& spec = fx.robot.sensors;
  std::vector<Vec3> dirs_B;
  const Eigen::Matrix3d R = spec.scanner.mount.rotation();
  for (int i = 0; i < spec.scanner.beams; ++i) {
    const double psi = spec.scanner.beamAngle(i);
    dirs_B.push_back(R * Vec3(std::cos(psi), std::sin(psi), 0.0));
  }
  const std::optional<world::RayFan> fan = world::RayFan::make(dirs_B);
  if (!fan) {
    state.SkipWithError("the scanner is not a fan");
    return;
  }
  std::vector<std::vector<Ray3>> rays(fx.poses.size());
  std::vector<double> max_m;
  for (std::size_t k = 0; k < fx.poses.size(); ++k) sensorRays(spec, fx.poses[k], rays[k], max_m);
  const world::RayCaster rc(fx.world);
  std::vector<Ray3> scan(dirs_B.size());
  std::vector<world::RayHit> hits;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 255;
    const auto& rs = rays[k];
    std::copy(rs.begin(), rs.begin() + static_cast<long>(scan.size()), scan.begin());
    rc.castFan(*fan, fx.poses[k].yaw_rad, scan, spec.scanner.range_max_m, hits);
    double sum = 0.0;
    for (const auto& h : hits) sum += h.range_m;
    for (std::size_t j = scan.size(); j < rs.size(); ++j) sum += rc.cast(rs[j], max_m[j]).range_m;
    benchmark::DoNotOptimize(sum);
  }
  state.counters["rays"] = static_cast<double>(rays[0].size());
}

Fixture& bareGround() {
  static Fixture f = [] {
    Fixture fx("maps/paper.yaml");
    fx.world.boxes.clear();
    fx.world.cylinders.clear();
    return fx;
  }();
  return f;
}

void BM_IbisRayFan_108_Paper(benchmark::State& state) { rayFan108(state, paper()); }
void BM_IbisRayFan_108_Field1000(benchmark::State& state) { rayFan108(state, field1000()); }
void BM_IbisRayFan_108_Empty(benchmark::State& state) { rayFan108(state, bareGround()); }

// The scanner's noise alone: 101 draws of its N(0, 1 cm) stream (Box-Muller, as SensorSuite).
void BM_ScannerNoise_101(benchmark::State& state) {
  Rng rng = Rng(1).child("sensor/scanner");
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < 101; ++i) sum += rng.gaussian(0.0, 0.01);
    benchmark::DoNotOptimize(sum);
  }
}

BENCHMARK(BM_SensorSample_Paper);
BENCHMARK(BM_SensorSample_Field1000);
BENCHMARK(BM_IbisRayCast_108_Paper);
BENCHMARK(BM_IbisRayCast_108_Field1000);
BENCHMARK(BM_IbisRayFan_108_Paper);
BENCHMARK(BM_IbisRayFan_108_Field1000);
BENCHMARK(BM_IbisRayFan_108_Empty);
BENCHMARK(BM_ScannerNoise_101);
BENCHMARK(BM_BulletRayTest_108);
BENCHMARK(BM_MrptTraceRay_108);

}  // namespace

BENCHMARK_MAIN();
