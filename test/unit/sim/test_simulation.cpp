// Simulation: body contact (no penetration, one collision per contact episode, the front bumper
// feels the obstacle before the body hits) and sensor scheduling inside Simulation::step.
// Expected values come from the geometry of a box straight ahead and from the robot file's rates.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ibis/core/rng.h"
#include "ibis/sim/simulation.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/world/contact.h"
#include "ibis/world/world.h"

namespace {

using namespace ibis;

constexpr double kDt = 0.01;

const sensors::RobotDescription& robotFile() {
  static const sensors::RobotDescription r = sensors::loadRobot(std::string(IBIS_SOURCE_DIR) + "/experiments/robots/ibis.yaml");
  return r;
}

// Open ground with one 1 x 2 m box whose near face is at x = 4.5, straight ahead of a robot at the
// origin heading east. The box spans y in [-1, 1], wider than the body (+-0.425), so driving
// straight the body meets the face squarely: contact when x + length/2 reaches 4.5.
world::World boxAhead() {
  world::World w;
  w.name = "box_ahead";
  w.bounds = {-10.0, 20.0, -10.0, 10.0};
  w.start = {0.0, 0.0, 0.0};
  w.goal_m = Vec2(15.0, 0.0);
  world::Box b;
  b.name = "wall";
  b.centre_m = Vec2(5.0, 0.0);
  b.size_m = Vec2(1.0, 2.0);
  b.height_m = 1.0;
  w.boxes.push_back(b);
  return w;
}
constexpr double kBoxFaceX_m = 4.5;

int bumperIndex(const std::string& name) {
  const auto& b = robotFile().sensors.bumpers;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no bumper " << name;
  return 0;
}

TEST(Simulation, DrivingIntoABoxStopsAtTheFaceWithoutPenetration) {
  const world::World w = boxAhead();
  const sensors::RobotDescription& robot = robotFile();
  sim::Simulation sim(w, robot, w.start, Rng(1).child("run/0"));
  const world::ContactChecker oracle(w);
  const Footprint fp = robot.platform.footprint();
  const double x_contact = kBoxFaceX_m - 0.5 * robot.platform.body.length_m;  // 3.85 m

  // 10 s at 1 m/s: the face is reached after ~4.5 s, then the robot keeps pushing for ~5 s.
  for (int k = 0; k < 1000; ++k) {
    sim.step({1.0, 1.0}, kDt);
    const Pose2& X = sim.truth().X_WB;
    ASSERT_FALSE(oracle.inContact(X, fp)) << "penetration at t=" << sim.time_s();
    ASSERT_LT(X.x_m, x_contact) << "body front past the face at t=" << sim.time_s();
  }
  const Pose2& X = sim.truth().X_WB;
  // Stopped against the face: within one step's travel (<= 1 m/s * 10 ms) of touching it.
  EXPECT_GT(X.x_m, x_contact - 1.0 * kDt - 1e-9);
  EXPECT_NEAR(X.y_m, 0.0, 1e-9);
  EXPECT_NEAR(X.yaw_rad, 0.0, 1e-9);
  EXPECT_LT(sim.clearance_m(), 1.0 * kDt + 1e-9);
  EXPECT_NEAR(sim.time_s(), 1000 * kDt, 1e-6);
  // Ten seconds of driving would have carried a free robot ~9.5 m: it is blocked, not slowed.
  EXPECT_LT(X.x_m, 4.0);
}

TEST(Simulation, OneCollisionPerContactEpisode) {
  const world::World w = boxAhead();
  sim::Simulation sim(w, robotFile(), w.start, Rng(1).child("run/0"));
  EXPECT_EQ(sim.collisions(), 0);
  // Episode 1: drive into the face and keep pushing for several seconds.
  for (int k = 0; k < 800; ++k) sim.step({1.0, 1.0}, kDt);
  EXPECT_EQ(sim.collisions(), 1) << "a sustained push against one obstacle is one collision";
  // Back off 1.5 s at 0.5 m/s: clear of the box.
  for (int k = 0; k < 150; ++k) sim.step({-0.5, -0.5}, kDt);
  EXPECT_FALSE(sim.inContact());
  EXPECT_GT(sim.clearance_m(), 0.3);
  EXPECT_EQ(sim.collisions(), 1);
  // Episode 2: hit it again.
  for (int k = 0; k < 400; ++k) sim.step({1.0, 1.0}, kDt);
  EXPECT_EQ(sim.collisions(), 2);
}

TEST(Simulation, FrontBumperFeelsTheBoxBeforeTheBodyHits) {
  const world::World w = boxAhead();
  const sensors::RobotDescription& robot = robotFile();
  sim::Simulation sim(w, robot, w.start, Rng(1).child("run/0"));
  const int front = bumperIndex("bumper_front");
  const int rear = bumperIndex("bumper_rear");
  const double depth_m = robot.sensors.bumpers[front].depth_m;  // 0.05: the strip reaches this far ahead of the face
  const double x_contact = kBoxFaceX_m - 0.5 * robot.platform.body.length_m;

  double t_bumper = -1.0, gap_at_bumper = -1.0, t_body = -1.0;
  for (int k = 0; k < 800 && t_body < 0.0; ++k) {
    sim.step({1.0, 1.0}, kDt);
    const SensorFrame& f = sim.sensors();
    ASSERT_TRUE(f.bumpers[front].fresh);  // bumpers are switches, read every step
    EXPECT_FALSE(f.bumpers[rear].contact);
    if (t_bumper < 0.0 && f.bumpers[front].contact) {
      t_bumper = sim.time_s();
      gap_at_bumper = x_contact - sim.truth().X_WB.x_m;
    }
    if (sim.collisions() > 0) t_body = sim.time_s();
  }
  ASSERT_GT(t_bumper, 0.0) << "front bumper never closed";
  ASSERT_GT(t_body, 0.0) << "body never reached the box";
  EXPECT_LT(t_bumper, t_body);
  // The switch closes when the gap first drops to the strip depth (steps are <= 1 cm at <= 1 m/s).
  EXPECT_LE(gap_at_bumper, depth_m + 1e-9);
  EXPECT_GT(gap_at_bumper, depth_m - 1.0 * kDt - 1e-9);
  // At ~1 m/s the 5 cm strip gives ~50 ms of warning.
  EXPECT_NEAR(t_body - t_bumper, depth_m / 1.0, 0.02);
}

// Counts the fresh samples of every sensor over `steps` steps (plus the one taken at t = 0) and
// checks that each fresh sample is stamped at k / rate.
TEST(Simulation, SensorsAreSampledAtTheirRatesDuringStep) {
  const world::World w = boxAhead();
  const sensors::RobotDescription& robot = robotFile();
  const SensorSuiteSpec& spec = robot.sensors;
  sim::Simulation sim(w, robot, Pose2{-5.0, 5.0, 0.0}, Rng(3).child("run/0"));

  struct Count {
    double rate_hz;
    long n{0};
    double last_t{-1.0};
    bool stamps_ok{true};
    void add(bool fresh, double t_s) {
      if (!fresh) return;
      ++n;
      const double k = t_s * rate_hz;
      if (std::abs(k - std::round(k)) > 1e-6) stamps_ok = false;
      if (last_t >= 0.0 && std::abs((t_s - last_t) - 1.0 / rate_hz) > 1e-6) stamps_ok = false;
      last_t = t_s;
    }
  };
  Count scan{spec.scanner.rate_hz}, gps{spec.gps.rate_hz}, compass{spec.compass.rate_hz},
      incl{spec.inclinometer.rate_hz}, imu{spec.imu.rate_hz}, odo{spec.odometry.rate_hz};
  std::vector<Count> rf, radar;
  for (const auto& r : spec.rangefinders) rf.push_back({r.rate_hz});
  for (const auto& r : spec.radars) radar.push_back({r.rate_hz});
  std::vector<long> bumper(spec.bumpers.size(), 0);

  auto tally = [&](const SensorFrame& f) {
    scan.add(f.scan.fresh, f.scan.t_s);
    gps.add(f.gps.fresh, f.gps.t_s);
    compass.add(f.compass.fresh, f.compass.t_s);
    incl.add(f.inclinometer.fresh, f.inclinometer.t_s);
    imu.add(f.imu.fresh, f.imu.t_s);
    odo.add(f.odometry.fresh, f.odometry.t_s);
    for (std::size_t i = 0; i < rf.size(); ++i) rf[i].add(f.ranges[i].fresh, f.ranges[i].t_s);
    for (std::size_t i = 0; i < radar.size(); ++i) radar[i].add(f.radars[i].fresh, f.radars[i].t_s);
    for (std::size_t i = 0; i < bumper.size(); ++i) bumper[i] += f.bumpers[i].fresh ? 1 : 0;
  };

  constexpr int kSteps = 300;  // 3 s, a gentle left turn in open ground
  tally(sim.sensors());
  for (int k = 0; k < kSteps; ++k) {
    sim.step({0.6, 0.8}, kDt);
    tally(sim.sensors());
  }
  const double T = kSteps * kDt;
  auto expect = [&](const Count& c, const std::string& what) {
    EXPECT_EQ(c.n, std::lround(T * c.rate_hz) + 1) << what << " at " << c.rate_hz << " Hz";
    EXPECT_TRUE(c.stamps_ok) << what << ": a sample not stamped at k/rate";
  };
  expect(scan, "scanner");
  expect(gps, "gps");
  expect(compass, "compass");
  expect(incl, "inclinometer");
  expect(imu, "imu");
  expect(odo, "odometry");
  for (std::size_t i = 0; i < rf.size(); ++i) expect(rf[i], spec.rangefinders[i].name);
  for (std::size_t i = 0; i < radar.size(); ++i) expect(radar[i], spec.radars[i].name);
  for (std::size_t i = 0; i < bumper.size(); ++i) EXPECT_EQ(bumper[i], kSteps + 1) << spec.bumpers[i].name;
  // The rates really differ (the counts above are not all one number).
  EXPECT_EQ(scan.n, 61);
  EXPECT_EQ(gps.n, 16);
  EXPECT_EQ(imu.n, 301);
}

}  // namespace
