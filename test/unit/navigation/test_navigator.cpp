// The IBIS navigator is an MRPT CWaypointsNavigator: it must drive MRPT's own simulator interface
// (CRobot2NavInterfaceForSimulator_DiffDriven on CVehicleSimul_DiffDriven) to a goal around an
// obstacle, using only senseObstacles() (no raw IBIS sensors), and follow MRPT's state machine.
#include <gtest/gtest.h>

#include <mrpt/kinematics/CVehicleSimul_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CRobot2NavInterfaceForSimulator.h>

#include <cmath>
#include <vector>

#include "ibis/control/params.h"
#include "ibis/navigation/ibis_navigator.h"

namespace ibis {
namespace {

struct Circle {
  double x, y, r;
};

/// MRPT's stock simulator interface plus a senseObstacles() over circles (exact 2D rays, 1° steps).
class MrptSimRobot : public mrpt::nav::CRobot2NavInterfaceForSimulator_DiffDriven {
 public:
  MrptSimRobot(mrpt::kinematics::CVehicleSimul_DiffDriven& sim, std::vector<Circle> world)
      : CRobot2NavInterfaceForSimulator_DiffDriven(sim), sim_(sim), world_(std::move(world)) {}
  bool senseObstacles(mrpt::maps::CSimplePointsMap& pts, mrpt::system::TTimeStamp& ts) override {
    pts.clear();
    const auto p = sim_.getCurrentGTPose();
    for (int deg = -60; deg <= 60; ++deg) {
      const double a = p.phi + deg2rad(deg);
      const double dx = std::cos(a), dy = std::sin(a);
      double best = 30.0;
      for (const auto& c : world_) {
        const double fx = p.x - c.x, fy = p.y - c.y;
        const double b = fx * dx + fy * dy, disc = b * b - (fx * fx + fy * fy - c.r * c.r);
        if (disc < 0) continue;
        const double t = -b - std::sqrt(disc);
        if (t > 0 && t < best) best = t;
      }
      if (best < 30.0) pts.insertPoint(best * std::cos(deg2rad(deg)), best * std::sin(deg2rad(deg)), 0.0f);
    }
    ts = mrpt::Clock::now();
    return true;
  }
  void sendNavigationEndEvent() override { ++end_events; }
  int end_events{0};

 private:
  mrpt::kinematics::CVehicleSimul_DiffDriven& sim_;
  std::vector<Circle> world_;
};

SensorSuiteSpec buildWithoutRangefinderReturns() {
  SensorSuiteSpec s;
  s.scanner.mount = MountPose{0.0, 0.0, 0.5, 0.0, 0.0, 0.0};  // level: points are planar
  for (const char* n : {"FL", "FC", "FR", "FU", "SL", "SR", "B"}) {
    RangefinderSpec r;
    r.name = n;
    s.rangefinders.push_back(r);
  }
  return s;
}

double distanceToCircle(double x, double y, const Circle& c) { return std::hypot(x - c.x, y - c.y) - c.r; }

TEST(IbisNavigator, DrivesMrptsOwnSimulatorAroundAnObstacle) {
  navigation::SimulatedClock clock(0.0);
  mrpt::kinematics::CVehicleSimul_DiffDriven sim;
  const std::vector<Circle> world = {{6.0, 0.1, 0.6}};
  MrptSimRobot robot(sim, world);
  const control::ControllerParams params;  // documented defaults
  navigation::IbisNavigator nav(robot, nullptr, params, buildWithoutRangefinderReturns());
  nav.initialize();
  nav.navigateTo(Vec2(12.0, 0.0), 0.5);

  const double dt = 0.05;
  double min_clearance = 1e9;
  int steps = 0;
  for (; steps < 1200; ++steps) {
    clock.set(steps * dt);
    nav.navigationStep();
    sim.simulateOneTimeStep(dt);
    const auto p = sim.getCurrentGTPose();
    min_clearance = std::min(min_clearance, distanceToCircle(p.x, p.y, world[0]));
    if (nav.getCurrentState() == mrpt::nav::CAbstractNavigator::IDLE && steps > 0) break;
  }
  const auto p = sim.getCurrentGTPose();
  EXPECT_LT(std::hypot(p.x - 12.0, p.y), 0.6) << "final pose " << p.x << ", " << p.y;
  EXPECT_EQ(nav.getCurrentState(), mrpt::nav::CAbstractNavigator::IDLE);
  EXPECT_EQ(robot.end_events, 1);
  EXPECT_GT(min_clearance, 0.3) << "the robot (radius ~0.4 m) must keep clear of the obstacle";
  // Without rangefinders the study's rule lowers c4: all 7 count as failed.
  ASSERT_TRUE(nav.hasOutput());
  EXPECT_LT(nav.lastOutput().weights[3], 0.4 * 0.1);
  EXPECT_DOUBLE_EQ(nav.lastOutput().weights[2], 0.6);
}

TEST(IbisNavigator, SimulatedClockDrivesMrptTime) {
  navigation::SimulatedClock clock(5.0);
  const double now = mrpt::Clock::toDouble(mrpt::Clock::now());
  EXPECT_NEAR(now - navigation::SimulatedClock::epoch_s(), 5.0, 1e-6);
  clock.set(12.5);
  EXPECT_NEAR(mrpt::Clock::toDouble(mrpt::Clock::now()) - navigation::SimulatedClock::epoch_s(), 12.5, 1e-6);
}

}  // namespace
}  // namespace ibis
