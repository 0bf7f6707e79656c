// GPS integrity monitor (paper §3.5): hand-built GGA sequences, control at 10 Hz, GPS at 5 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "ibis/core/error.h"
#include "ibis/io/yaml.h"
#include "ibis/localisation/gps_integrity.h"
#include "ibis/sensors/sensor_suite.h"

namespace ibis::localisation {
namespace {

const GeodeticOrigin kOrigin{};
constexpr double kControlDt = 0.1;

GpsReading gga(const Vec2& p_W, double t_s, bool fresh = true, int fix_quality = 1) {
  GpsReading r;
  r.t_s = t_s;
  r.fresh = fresh;
  r.fix_quality = fix_quality;
  r.satellites = 9;
  r.hdop = 0.9;
  sensors::enuToGeodetic(kOrigin, Vec3(p_W.x(), p_W.y(), 1.1), r.latitude_deg, r.longitude_deg, r.altitude_m);
  return r;
}

// Drives the monitor through k_end control iterations: the robot moves east at 0.5 m/s, a fix
// arrives every other iteration (5 Hz); `offset(t)` is added to the fix (a fault); the delivered
// reading is held between fixes (fresh = false), as SensorSuite does.
template <typename Offset>
void drive(GpsIntegrityMonitor& m, int k_begin, int k_end, const Vec2& goal, Offset offset,
           const std::function<void(int, const GpsIntegrityStatus&)>& each) {
  GpsReading held;
  for (int k = k_begin; k < k_end; ++k) {
    const double t = k * kControlDt;
    if (k % 2 == 0) {
      held = gga(Vec2(0.5 * t, 0.0) + offset(t), t);
    } else {
      held.fresh = false;
    }
    each(k, m.check(held, t, goal));
  }
}

const Vec2 kGoal{100.0, 0.0};

TEST(GpsIntegrity, HealthyFixesNeverHandOver) {
  GpsIntegrityMonitor m(GpsIntegrityParams{}, kOrigin);
  drive(m, 0, 600, kGoal, [](double) { return Vec2(0, 0); },
        [](int, const GpsIntegrityStatus& s) { ASSERT_FALSE(s.teleoperation); });
  EXPECT_EQ(m.handovers(), 0);
  EXPECT_NEAR(m.status().p_W.x(), 0.5 * 59.8, 1e-3);  // last fix, through WGS-84 and back
}

// A step of `jump_m` (north, so the goal distance to (100, 0) changes by < 1 m) at t = 10 s.
GpsIntegrityMonitor stepJump(double jump_m) {
  GpsIntegrityMonitor m(GpsIntegrityParams{}, kOrigin);
  drive(m, 0, 200, kGoal, [&](double t) { return t >= 10.0 - 1e-9 ? Vec2(0.0, jump_m) : Vec2(0.0, 0.0); },
        [](int, const GpsIntegrityStatus&) {});
  return m;
}

TEST(GpsIntegrity, NineMetreJumpDoesNotHandOver) {
  const GpsIntegrityMonitor m = stepJump(9.0);
  EXPECT_FALSE(m.status().teleoperation);
  EXPECT_EQ(m.handovers(), 0);
}

TEST(GpsIntegrity, ElevenMetreJumpHandsOverWithinOneControlPeriod) {
  const GpsIntegrityMonitor m = stepJump(11.0);
  EXPECT_TRUE(m.status().teleoperation);
  EXPECT_EQ(m.handovers(), 1);
  EXPECT_EQ(m.status().handover_reason, GpsFault::PositionJump);
  // The jumped fix arrives at t = 10.0 s; the same iteration hands over.
  EXPECT_GE(m.status().handover_t_s, 10.0 - 1e-9);
  EXPECT_LE(m.status().handover_t_s, 10.0 + kControlDt + 1e-9);
  // Latched (the study): later consistent fixes do not give control back.
  EXPECT_STREQ(toString(m.status().handover_reason), "position_jump");
}

TEST(GpsIntegrity, JumpIsMeasuredBetweenConsecutiveFixes) {
  // 9.5 m per fix, every fix: a runaway drift the paper's check cannot see (each step < 10 m).
  GpsIntegrityParams p;
  p.goal_jump_threshold_m = 1e6;  // isolate the position check
  GpsIntegrityMonitor m2(p, kOrigin);
  drive(m2, 0, 40, kGoal, [](double t) { return Vec2(0.0, 9.5 * std::round(t / 0.2)); },
        [](int, const GpsIntegrityStatus& s) { ASSERT_FALSE(s.teleoperation); });
  EXPECT_NEAR(m2.status().jump_m, std::hypot(9.5, 0.1), 1e-3);
}

TEST(GpsIntegrity, GoalDistanceJumpHandsOver) {
  // Position steady at (1, 2), but the goal moves 12 m farther east between two iterations: the
  // goal distance changes by 11.99 m, the second check of §3.5.
  GpsIntegrityMonitor m(GpsIntegrityParams{}, kOrigin);
  for (int k = 0; k < 50; ++k) {
    const double t = k * kControlDt;
    const Vec2 goal = k < 30 ? Vec2(50.0, 0.0) : Vec2(62.0, 0.0);
    const GpsIntegrityStatus& s = m.check(gga(Vec2(1.0, 2.0), t, true), t, goal);
    if (k < 30) ASSERT_FALSE(s.teleoperation) << k;
    if (k == 30) {
      EXPECT_TRUE(s.handover_now);
      EXPECT_EQ(s.handover_reason, GpsFault::GoalDistanceJump);
      EXPECT_NEAR(s.goal_jump_m, std::hypot(61.0, 2.0) - std::hypot(49.0, 2.0), 1e-3);  // 11.992 m
    }
  }
  EXPECT_EQ(m.handovers(), 1);
}

TEST(GpsIntegrity, LostFixHandsOverAtOnce) {
  GpsIntegrityMonitor m(GpsIntegrityParams{}, kOrigin);
  for (int k = 0; k < 20; ++k) {
    const double t = k * kControlDt;
    const GpsIntegrityStatus& s = m.check(gga(Vec2(0.5 * t, 0.0), t, true, k >= 12 ? 0 : 1), t, kGoal);
    if (k < 12) ASSERT_FALSE(s.teleoperation) << k;
    if (k == 12) {
      EXPECT_TRUE(s.handover_now);
      EXPECT_EQ(s.fault, GpsFault::NoFix);
      EXPECT_DOUBLE_EQ(s.handover_t_s, 1.2);
    }
  }
}

TEST(GpsIntegrity, StaleFixHandsOverAfterTheTimeout) {
  GpsIntegrityParams p;
  p.fix_timeout_s = 1.0;
  GpsIntegrityMonitor m(p, kOrigin);
  GpsReading held;
  for (int k = 0; k < 60; ++k) {
    const double t = k * kControlDt;
    if (k <= 20 && k % 2 == 0)
      held = gga(Vec2(0.5 * t, 0.0), t);  // last fix at t = 2.0 s, then the receiver goes silent
    else
      held.fresh = false;
    const GpsIntegrityStatus& s = m.check(held, t, kGoal);
    if (t < 2.95) ASSERT_FALSE(s.teleoperation) << t;
  }
  EXPECT_TRUE(m.status().teleoperation);
  EXPECT_EQ(m.status().handover_reason, GpsFault::StaleFix);
  EXPECT_GT(m.status().handover_t_s, 2.0 + 1.0 - 1e-9);
  EXPECT_LE(m.status().handover_t_s, 2.0 + 1.0 + kControlDt + 1e-9);
}

TEST(GpsIntegrity, NoReadingEverIsStaleAfterTheTimeoutFromTheFirstCheck) {
  GpsIntegrityMonitor m(GpsIntegrityParams{}, kOrigin);
  const GpsReading none;  // t_s = -1: nothing delivered yet
  EXPECT_FALSE(m.check(none, 5.0, kGoal).teleoperation);
  EXPECT_FALSE(m.check(none, 5.9, kGoal).teleoperation);
  EXPECT_TRUE(m.check(none, 6.2, kGoal).teleoperation);
  EXPECT_EQ(m.status().handover_reason, GpsFault::StaleFix);
}

TEST(GpsIntegrity, ResumesAfterRecoveryOnlyWhenConfigured) {
  for (const bool resume : {false, true}) {
    GpsIntegrityParams p;
    p.resume_semiautonomy_on_recovery = resume;
    p.recovery_time_s = 1.95;
    GpsIntegrityMonitor m(p, kOrigin);
    double resumed_t = -1.0;
    for (int k = 0; k < 100; ++k) {
      const double t = k * kControlDt;
      // Outage 3.0-4.0 s while the operator drives 15 m on: the first fix after it is 15 m from
      // the last one before, which is not a jump (the reference restarts after an outage).
      const bool outage = t > 2.95 && t < 4.05;
      const Vec2 p_W(t < 3.0 ? 0.5 * t : 15.0 + 0.5 * t, 0.0);
      const GpsIntegrityStatus& s = m.check(gga(p_W, t, true, outage ? 0 : 1), t, kGoal);
      if (s.resumed_now) resumed_t = t;
    }
    EXPECT_EQ(m.handovers(), 1) << resume;
    if (resume) {
      EXPECT_FALSE(m.status().teleoperation);
      // Healthy from t = 4.1 s; the first iteration >= 1.95 s later is t = 6.1 s.
      EXPECT_NEAR(resumed_t, 6.1, 1e-6);
    } else {
      EXPECT_TRUE(m.status().teleoperation);
      EXPECT_LT(resumed_t, 0.0);
    }
  }
}

TEST(GpsIntegrity, DisabledMonitorNeverHandsOver) {
  GpsIntegrityParams p;
  p.enabled = false;
  GpsIntegrityMonitor m(p, kOrigin);
  EXPECT_FALSE(m.check(gga(Vec2(0, 0), 0.0, true, 0), 0.0, kGoal).teleoperation);
  EXPECT_FALSE(m.check(gga(Vec2(50, 0), 0.2), 0.2, kGoal).teleoperation);
}

TEST(GpsIntegrity, ThresholdsAreConfigurable) {
  const io::Node n = io::Node::loadString("jump_threshold_m: 5\nfix_timeout_s: 0.5\n", "i.yaml");
  GpsIntegrityMonitor m(parseGpsIntegrityParams(n), kOrigin);
  EXPECT_FALSE(m.check(gga(Vec2(0, 0), 0.0), 0.0, kGoal).teleoperation);
  EXPECT_TRUE(m.check(gga(Vec2(0, 6), 0.2), 0.2, kGoal).teleoperation);  // 6 m > 5 m
  EXPECT_THROW((void)parseGpsIntegrityParams(io::Node::loadString("jump_threshold: 5\n", "i.yaml")), ConfigError);
  EXPECT_THROW((void)parseGpsIntegrityParams(io::Node::loadString("jump_threshold_m: -5\n", "i.yaml")), ConfigError);
}

}  // namespace
}  // namespace ibis::localisation
