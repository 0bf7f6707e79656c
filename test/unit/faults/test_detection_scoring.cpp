// Detection scoring: classification of faults, latencies, misses and false alarms, by hand-fed
// flags and end to end (injector -> the controller's FailureDetector -> scorer).
#include <gtest/gtest.h>

#include <cmath>

#include "fault_test_suite.h"
#include "ibis/control/failure_detection.h"
#include "ibis/faults/detection_scoring.h"
#include "ibis/faults/fault_injector.h"
#include "ibis/io/yaml.h"

namespace ibis::faults {
namespace {

using test::kFC;
using test::kFR;

std::vector<FaultSpec> parse(const std::string& yaml) {
  return parseFaults(io::Node::loadString(yaml, "faults.yaml"), test::faultSuite());
}

Detectability classOf(const std::string& item) {
  return detectability(parse("[" + item + "]").at(0), test::faultSuite(), DetectorThresholds{});
}

TEST(DetectionScoringTest, Detectability) {
  // Silence limit of a 20 Hz sensor with the defaults: 5 / 20 + 0.02 = 0.27 s.
  EXPECT_EQ(classOf("{sensor: FR, type: comm_error, onset_s: 1}"), Detectability::Detectable);
  EXPECT_EQ(classOf("{sensor: FR, type: off, onset_s: 1}"), Detectability::Detectable);
  EXPECT_EQ(classOf("{sensor: FR, type: off, onset_s: 1, end_s: 1.2}"), Detectability::TooShort);
  EXPECT_EQ(classOf("{sensor: FR, type: intermittent, period_s: 2, duty: 0.5, onset_s: 1}"), Detectability::Detectable);
  EXPECT_EQ(classOf("{sensor: FR, type: intermittent, period_s: 2, duty: 0.1, onset_s: 1}"), Detectability::TooShort);
  EXPECT_EQ(classOf("{sensor: FR, type: slow, rate_factor: 10, onset_s: 1}"), Detectability::Detectable);  // 0.5 s gaps
  EXPECT_EQ(classOf("{sensor: FR, type: slow, rate_factor: 2, onset_s: 1}"), Detectability::UndetectableByDesign);
  for (const char* t : {"{sensor: FR, type: bias, bias_m: 1, onset_s: 1}", "{sensor: FR, type: scale, scale: 2, onset_s: 1}",
                        "{sensor: FR, type: noise, sigma_m: 1, onset_s: 1}", "{sensor: FR, type: stuck, onset_s: 1}",
                        "{sensor: FR, type: spurious, probability: 0.1, onset_s: 1}",
                        "{sensor: FR, type: max_range_glitch, probability: 0.1, onset_s: 1}",
                        "{sensor: FR, type: delayed, delay_s: 1, onset_s: 1}"})
    EXPECT_EQ(classOf(t), Detectability::UndetectableByDesign) << t;
  // Scanner: 31 beams of 101 < 0.5 * 101; 61 beams >= 50.5.
  EXPECT_EQ(classOf("{sensor: scanner, beams_deg: [-50, -20], type: comm_error, onset_s: 1}"),
            Detectability::UndetectableByDesign);
  EXPECT_EQ(classOf("{sensor: scanner, beams_deg: [-50, 10], type: comm_error, onset_s: 1}"), Detectability::Detectable);
  EXPECT_EQ(classOf("{sensor: gps, type: no_fix, onset_s: 1}"), Detectability::Unmonitored);
  EXPECT_EQ(classOf("{sensor: radar_front, type: off, onset_s: 1}"), Detectability::Unmonitored);
}

TEST(DetectionScoringTest, LatenciesMissesAndFalseAlarmsFromHandFedFlags) {
  DetectionScorer sc(parse("[{sensor: FR, type: comm_error, onset_s: 1.0},"
                           " {sensor: scanner, type: off, onset_s: 2.0},"
                           " {sensor: FC, type: bias, bias_m: 1, onset_s: 1.0},"
                           " {sensor: FR, type: off, onset_s: 50.0}]"),  // never comes
                     test::faultSuite(), DetectorThresholds{});
  std::vector<bool> rf(2, false);
  for (int k = 0; k <= 100; ++k) {  // 0 .. 5 s
    const double t = 0.05 * k;
    rf[kFR] = k >= 20;             // flagged at the first faulted step (1.0 s): latency 0
    const bool scanner = k >= 46;  // silence noticed at 2.3 s, 0.3 s after onset
    sc.step(t, scanner, rf);
  }
  const DetectionScore s = sc.finish();
  EXPECT_EQ(s.faults_injected, 3);
  EXPECT_EQ(s.detectable, 2);
  EXPECT_EQ(s.detected, 2);
  EXPECT_EQ(s.missed, 0);
  EXPECT_EQ(s.undetectable_by_design, 1);
  EXPECT_EQ(s.undetectable_flagged, 0);
  EXPECT_EQ(s.false_alarms, 0);
  ASSERT_EQ(s.latencies_s.size(), 2u);
  EXPECT_NEAR(s.latencies_s[0], 0.0, 1e-12);
  EXPECT_NEAR(s.latencies_s[1], 0.3, 1e-9);
  EXPECT_NEAR(s.latency_mean_s, 0.15, 1e-9);
  EXPECT_NEAR(s.latency_max_s, 0.3, 1e-9);
  EXPECT_FALSE(s.faults[3].injected);

  // Nothing flagged: both detectable faults missed. FC flagged with no fault on it: a false alarm.
  DetectionScorer miss(parse("[{sensor: FR, type: comm_error, onset_s: 1.0}, {sensor: FC, type: off, onset_s: 4.0}]"),
                       test::faultSuite(), DetectorThresholds{});
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.05 * k;
    miss.step(t, false, {false, k >= 10 && k < 14});  // FC rises once at 0.5 s (before its fault)
  }
  const DetectionScore m = miss.finish();
  EXPECT_EQ(m.detected, 0);
  EXPECT_EQ(m.missed, 2);
  EXPECT_EQ(m.false_alarms, 1);
  ASSERT_EQ(m.false_alarm_events.size(), 1u);
  EXPECT_EQ(m.false_alarm_events[0].sensor, "FC");
  EXPECT_NEAR(m.false_alarm_events[0].t_s, 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(m.latency_mean_s));
}

/// Injector -> FailureDetector (default detection parameters) -> scorer, 20 Hz, every sensor fresh.
DetectionScore endToEnd(const std::string& yaml, double t_end_s) {
  const SensorSuiteSpec suite = test::faultSuite();
  const GeodeticOrigin origin;
  FaultInjector inj(parse(yaml), suite, origin, Rng(3));
  control::FailureDetector det(control::DetectionParams{}, suite);
  DetectionScorer sc(parse(yaml), suite, DetectorThresholds{});
  SensorFrame out;
  for (int k = 0; 0.05 * k <= t_end_s + 1e-9; ++k) {
    const double t = 0.05 * k;
    inj.apply(test::idealFrame(suite, origin, t), t, out);
    const control::SensorHealth& h = det.update(out, t);
    sc.step(t, h.scanner_failed, h.rangefinder_failed);
  }
  return sc.finish();
}

TEST(DetectionScoringTest, EndToEndDetectableFaultsAreDetected) {
  const DetectionScore s = endToEnd(
      "[{sensor: FR, type: comm_error, onset_s: 1.0}, {sensor: FC, type: off, onset_s: 2.0},"
      " {sensor: scanner, type: bias, bias_m: -1, onset_s: 1.0}]",
      10.0);
  EXPECT_EQ(s.detected, 2);
  EXPECT_EQ(s.missed, 0);
  EXPECT_EQ(s.undetectable_by_design, 1);
  EXPECT_EQ(s.undetectable_flagged, 0);
  EXPECT_EQ(s.false_alarms, 0);
  ASSERT_EQ(s.latencies_s.size(), 2u);
  EXPECT_NEAR(s.latencies_s[0], 0.0, 1e-9);  // the sentinel sample at 1.0 s itself
  // FC: last sample 1.95 s, limit 0.27 s: first step with t - 1.95 > 0.27 is 2.25 s.
  EXPECT_NEAR(s.latencies_s[1], 0.25, 1e-9);
}

TEST(DetectionScoringTest, EndToEndTypeTwoFaultsAreNotDetected) {
  const DetectionScore s = endToEnd(
      "[{sensor: FR, type: noise, sigma_m: 0.3, onset_s: 1}, {sensor: FC, type: stuck, onset_s: 1},"
      " {sensor: scanner, type: spurious, probability: 0.2, onset_s: 1}, {sensor: FR, type: scale, scale: 1.5, onset_s: 1},"
      " {sensor: FC, type: delayed, delay_s: 1.0, onset_s: 1}]",
      20.0);
  EXPECT_EQ(s.undetectable_by_design, 5);
  EXPECT_EQ(s.undetectable_flagged, 0);
  EXPECT_EQ(s.false_alarms, 0);
  EXPECT_EQ(s.detectable, 0);
}

TEST(DetectionScoringTest, EndToEndIntermittentIsDetectedInItsFirstDropout) {
  // period 2 s, duty 0.5: no data in [1, 2): last sample 0.95 s, flagged at 1.25 s.
  const DetectionScore s = endToEnd("[{sensor: FR, type: intermittent, period_s: 2, duty: 0.5, onset_s: 1}]", 5.0);
  EXPECT_EQ(s.detected, 1);
  ASSERT_EQ(s.latencies_s.size(), 1u);
  EXPECT_NEAR(s.latencies_s[0], 0.25, 1e-9);
}

}  // namespace
}  // namespace ibis::faults
