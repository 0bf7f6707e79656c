// Failure detection (docs/study.md#48-failure-detection) on hand-made delivered frames, and the weight response through
// IbisController. Expected values by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/control/failure_detection.h"
#include "ibis/control/ibis_controller.h"
#include "ibis/io/yaml.h"
#include "robot_build.h"

namespace ibis::control {
namespace {

using test::kFC;
using test::kFR;
using test::kFU;

/// A clean frame at t: every sensor sampled now, the scanner seeing nothing (no return), each
/// down-tilted rangefinder the flat ground, FU nothing.
SensorFrame cleanFrame(const SensorSuiteSpec& b, double t) {
  SensorFrame f;
  f.t_s = t;
  f.scan.t_s = t;
  f.scan.fresh = true;
  f.scan.range_m.assign(static_cast<std::size_t>(b.scanner.beams), b.scanner.range_max_m);
  f.scan.valid.assign(static_cast<std::size_t>(b.scanner.beams), 0);
  f.ranges.resize(b.rangefinders.size());
  for (std::size_t k = 0; k < b.rangefinders.size(); ++k) {
    const double pitch_deg = rad2deg(b.rangefinders[k].mount.pitch_rad);
    f.ranges[k] = pitch_deg > 0.0 ? RangeReading{t, true, test::groundRange(b.rangefinders[k].mount.z_m, pitch_deg), true}
                                  : RangeReading{t, true, b.rangefinders[k].range_max_m, false};
  }
  f.bumpers.assign(b.bumpers.size(), BumperReading{t, true, false});
  return f;
}

struct Fixture {
  SensorSuiteSpec build = test::ibisBuild();
  DetectionParams params;
};

TEST(FailureDetectionTest, SentinelFlagsARangefinderAtItsFirstSample) {
  Fixture fx;
  FailureDetector det(fx.params, fx.build);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(det.update(cleanFrame(fx.build, 0.05 * k), 0.05 * k).failedRangefinders(), 0);
  SensorFrame f = cleanFrame(fx.build, 1.0);
  f.ranges[kFR].range_m = 0.01;  // the interface's failure flag
  const SensorHealth& h = det.update(f, 1.0);
  EXPECT_TRUE(h.rangefinder_failed[kFR]);
  EXPECT_EQ(h.failedRangefinders(), 1);
  EXPECT_FALSE(h.scanner_failed);
  EXPECT_EQ(det.rangefinderCause(kFR), FailureCause::Sentinel);
  EXPECT_DOUBLE_EQ(det.rangefinderFailedAt(kFR), 1.0);
  EXPECT_TRUE(det.rangefinderExcluded()[kFR]);
  EXPECT_FALSE(det.filtered().ranges[kFR].echo);  // the sentinel never reaches the sub-behaviours
  // Latched: clean samples afterwards change nothing (recovery_valid_samples = 0).
  for (int k = 21; k < 200; ++k) det.update(cleanFrame(fx.build, 0.05 * k), 0.05 * k);
  EXPECT_TRUE(det.health().rangefinder_failed[kFR]);
}

TEST(FailureDetectionTest, ScannerSentinelNeedsTheFractionOfBeams) {
  Fixture fx;  // fraction 0.5: 51 of 101 beams
  FailureDetector det(fx.params, fx.build);
  SensorFrame f = cleanFrame(fx.build, 0.0);
  for (int i = 0; i <= 30; ++i) {  // L-50 .. L-20: 31 beams
    f.scan.range_m[static_cast<std::size_t>(i)] = 0.01;
    f.scan.valid[static_cast<std::size_t>(i)] = 1;
  }
  f.scan.range_m[60] = 7.0;  // a real return stays
  f.scan.valid[60] = 1;
  EXPECT_FALSE(det.update(f, 0.0).scanner_failed);
  EXPECT_EQ(det.droppedBeams(), 31);
  for (int i = 0; i <= 30; ++i) EXPECT_EQ(det.filtered().scan.valid[static_cast<std::size_t>(i)], 0) << i;
  EXPECT_EQ(det.filtered().scan.valid[60], 1);
  EXPECT_DOUBLE_EQ(det.filtered().scan.range_m[60], 7.0);

  SensorFrame g = cleanFrame(fx.build, 0.05);
  for (int i = 0; i <= 50; ++i) {  // 51 beams
    g.scan.range_m[static_cast<std::size_t>(i)] = 0.01;
    g.scan.valid[static_cast<std::size_t>(i)] = 1;
  }
  EXPECT_TRUE(det.update(g, 0.05).scanner_failed);
  EXPECT_EQ(det.scannerCause(), FailureCause::Sentinel);
}

TEST(FailureDetectionTest, SilenceIsNoticedAfterTheTimeout) {
  Fixture fx;
  FailureDetector det(fx.params, fx.build);
  // Limit: 5 periods of 20 Hz + 0.02 s = 0.27 s.
  EXPECT_NEAR(det.rangefinderSilenceTimeout(kFC), 0.27, 1e-12);
  EXPECT_NEAR(det.scannerSilenceTimeout(), 0.27, 1e-12);
  SensorFrame f = cleanFrame(fx.build, 0.0);
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.05 * k;
    if (k < 20) {
      f = cleanFrame(fx.build, t);  // FC's last sample is at 0.95 s
    } else {
      const RangeReading stale = f.ranges[kFC];
      f = cleanFrame(fx.build, t);
      f.ranges[kFC] = stale;
      f.ranges[kFC].fresh = false;
    }
    det.update(f, t);
    // 1.20 - 0.95 = 0.25 <= 0.27; 1.25 - 0.95 = 0.30 > 0.27
    EXPECT_EQ(det.health().rangefinder_failed[kFC], k >= 25) << t;
  }
  EXPECT_EQ(det.rangefinderCause(kFC), FailureCause::Silence);
  EXPECT_NEAR(det.rangefinderFailedAt(kFC), 1.25, 1e-9);
  EXPECT_EQ(det.health().failedRangefinders(), 1);
}

TEST(FailureDetectionTest, ASensorThatNeverReportedIsOnlyFlaggedWithAStartupTimeout) {
  Fixture fx;
  SensorFrame f;  // nothing ever sampled (t_s = -1, fresh = false)
  f.scan.range_m.assign(101, 80.0);
  f.scan.valid.assign(101, 0);
  f.ranges.resize(7);
  FailureDetector quiet(fx.params, fx.build);
  for (int k = 0; k < 100; ++k) quiet.update(f, 0.05 * k);
  EXPECT_FALSE(quiet.health().scanner_failed);
  EXPECT_EQ(quiet.health().failedRangefinders(), 0);

  fx.params.startup_timeout_s = 1.0;
  FailureDetector strict(fx.params, fx.build);
  for (int k = 0; k <= 20; ++k) strict.update(f, 0.05 * k);  // up to 1.0 s: not yet
  EXPECT_FALSE(strict.health().scanner_failed);
  strict.update(f, 1.05);
  EXPECT_TRUE(strict.health().scanner_failed);
  EXPECT_EQ(strict.health().failedRangefinders(), 7);
}

TEST(FailureDetectionTest, OutOfEnvelopeValuesAreDroppedWithoutFlagging) {
  Fixture fx;
  FailureDetector det(fx.params, fx.build);
  EXPECT_DOUBLE_EQ(det.rangefinderEnvelopeMin(kFR), 0.5);  // range_min beats the 3 cm to the body face
  // Scanner at x = 0.55 in a body whose front face is at x = 0.65, tilted 4 deg down: beam L-50
  // (beam 0) leaves through the front face at 0.10 / (cos 4 cos 50) m.
  const double exit0 = 0.10 / (std::cos(deg2rad(4.0)) * std::cos(deg2rad(50.0)));
  EXPECT_NEAR(det.scannerEnvelopeMin(0), exit0, 1e-9);
  EXPECT_NEAR(det.scannerEnvelopeMin(50), 0.10 / std::cos(deg2rad(4.0)), 1e-9);

  SensorFrame f = cleanFrame(fx.build, 0.0);
  f.ranges[kFR].range_m = 0.3;  // below range_min 0.5: impossible
  f.ranges[kFC].range_m = 2.0;  // a plausible obstacle stays
  f.scan.range_m[0] = 0.12;     // above range_min 0.05 but inside the body
  f.scan.valid[0] = 1;
  f.scan.range_m[1] = 0.50;     // fine
  f.scan.valid[1] = 1;
  const SensorHealth& h = det.update(f, 0.0);
  EXPECT_FALSE(h.rangefinder_failed[kFR]);
  EXPECT_FALSE(h.scanner_failed);
  EXPECT_TRUE(det.rangefinderDropped(kFR));
  EXPECT_TRUE(det.rangefinderExcluded()[kFR]);
  EXPECT_FALSE(det.rangefinderExcluded()[kFC]);
  EXPECT_DOUBLE_EQ(det.filtered().ranges[kFC].range_m, 2.0);
  EXPECT_EQ(det.filtered().scan.valid[0], 0);
  EXPECT_EQ(det.filtered().scan.valid[1], 1);
  EXPECT_EQ(det.droppedBeams(), 1);
  // The next in-envelope sample is used again.
  det.update(cleanFrame(fx.build, 0.05), 0.05);
  EXPECT_FALSE(det.rangefinderExcluded()[kFR]);
  EXPECT_EQ(det.droppedBeams(), 0);
}

TEST(FailureDetectionTest, OptionalLatchAfterConsecutiveOutOfEnvelopeSamples) {
  Fixture fx;
  fx.params.latch_after_out_of_envelope = 3;
  FailureDetector det(fx.params, fx.build);
  auto sample = [&](int k, double fr_m) {
    SensorFrame f = cleanFrame(fx.build, 0.05 * k);
    f.ranges[kFR].range_m = fr_m;
    return det.update(f, 0.05 * k).rangefinder_failed[kFR];
  };
  EXPECT_FALSE(sample(0, 0.3));
  EXPECT_FALSE(sample(1, 0.3));
  EXPECT_FALSE(sample(2, 3.0));  // the run is broken
  EXPECT_FALSE(sample(3, 0.3));
  EXPECT_FALSE(sample(4, 12.0));  // above range_max 10
  EXPECT_TRUE(sample(5, 0.2));    // third in a row
  EXPECT_EQ(det.rangefinderCause(kFR), FailureCause::OutOfEnvelope);
}

TEST(FailureDetectionTest, RecoveryAfterValidSamplesWhenConfigured) {
  Fixture fx;
  fx.params.recovery_valid_samples = 4;
  FailureDetector det(fx.params, fx.build);
  SensorFrame f = cleanFrame(fx.build, 0.0);
  f.ranges[kFU].range_m = 0.01;
  f.ranges[kFU].echo = true;
  EXPECT_TRUE(det.update(f, 0.0).rangefinder_failed[kFU]);
  for (int k = 1; k <= 3; ++k) EXPECT_TRUE(det.update(cleanFrame(fx.build, 0.05 * k), 0.05 * k).rangefinder_failed[kFU]);
  EXPECT_FALSE(det.update(cleanFrame(fx.build, 0.2), 0.2).rangefinder_failed[kFU]);  // the 4th valid sample
  EXPECT_EQ(det.rangefinderCause(kFU), FailureCause::None);
}

TEST(FailureDetectionTest, RepeatedStaleFrameIsOneSample) {
  Fixture fx;
  fx.params.recovery_valid_samples = 2;
  FailureDetector det(fx.params, fx.build);
  SensorFrame f = cleanFrame(fx.build, 0.0);
  f.ranges[kFR].range_m = 0.01;
  det.update(f, 0.0);
  const SensorFrame clean = cleanFrame(fx.build, 0.05);
  for (int k = 1; k < 5; ++k) det.update(clean, 0.05 + 0.01 * k);  // one sample seen 4 times (controller faster)
  EXPECT_TRUE(det.health().rangefinder_failed[kFR]);
  det.update(cleanFrame(fx.build, 0.10), 0.10);
  EXPECT_FALSE(det.health().rangefinder_failed[kFR]);
}

// --- through the controller

struct ControllerFixture {
  SensorSuiteSpec build = test::ibisBuild();
  ControllerParams params;
  SensorFrame frame;
  ControllerInput in;
  ControllerFixture() {
    in.goal_W = Vec2(30.0, 0.0);
    in.health.rangefinder_failed.assign(7, false);
  }
  ControllerOutput step(IbisController& c, double t) {
    in.t_s = t;
    in.sensors = &frame;
    return c.step(in);
  }
};

TEST(FailureDetectionTest, ControllerWeightsFollowADetectedRangefinderCommError) {
  ControllerFixture fx;
  IbisController ctrl(fx.params, fx.build);
  fx.frame = cleanFrame(fx.build, 0.0);
  ControllerOutput out = fx.step(ctrl, 0.0);
  EXPECT_DOUBLE_EQ(out.weights[3], 0.4);
  EXPECT_EQ(out.health.failed_rangefinders, 0);
  fx.frame = cleanFrame(fx.build, 0.05);
  fx.frame.ranges[kFR].range_m = 0.01;
  out = fx.step(ctrl, 0.05);
  // alpha(1) = 1 - 0.13^0.88 = 1 - exp(0.88 ln 0.13) = 0.834 (docs/study.md#46-weights-and-the-credibility-coefficient-αn, form A)
  EXPECT_NEAR(out.weights[3], 0.4 * 0.834, 2e-4);
  EXPECT_NEAR(out.weights[3], 0.4 * (1.0 - std::exp(0.88 * std::log(0.13))), 1e-12);
  EXPECT_DOUBLE_EQ(out.weights[2], 0.6);
  EXPECT_EQ(out.health.failed_rangefinders, 1);
  EXPECT_TRUE(out.health.rangefinderFailed(kFR));
  EXPECT_FALSE(out.health.scanner_failed);
  EXPECT_TRUE(ctrl.health().rangefinder_failed[kFR]);
  EXPECT_EQ(ctrl.braitenberg().hazard(kFR).kind, HazardKind::None);  // the failed unit contributes nothing
  // Latched: the next clean frame keeps n = 1.
  fx.frame = cleanFrame(fx.build, 0.10);
  EXPECT_EQ(fx.step(ctrl, 0.10).health.failed_rangefinders, 1);
}

TEST(FailureDetectionTest, ControllerDropsC3OnADetectedScannerCommError) {
  ControllerFixture fx;
  IbisController ctrl(fx.params, fx.build);
  fx.frame = cleanFrame(fx.build, 0.0);
  std::fill(fx.frame.scan.range_m.begin(), fx.frame.scan.range_m.end(), 0.01);
  std::fill(fx.frame.scan.valid.begin(), fx.frame.scan.valid.end(), 1);
  const ControllerOutput out = fx.step(ctrl, 0.0);
  EXPECT_DOUBLE_EQ(out.weights[2], 0.0);
  EXPECT_DOUBLE_EQ(out.weights[3], 0.4);
  EXPECT_TRUE(out.health.scanner_failed);
  // No 0.01 m "obstacles" from the failed scanner; the rangefinders see only flat ground.
  EXPECT_TRUE(ctrl.obstaclePoints().empty());
}

TEST(FailureDetectionTest, ForcedFlagsStillWorkAndDetectionCanBeSwitchedOff) {
  ControllerFixture fx;
  IbisController ctrl(fx.params, fx.build);
  fx.frame = cleanFrame(fx.build, 0.0);
  fx.in.health.scanner_failed = true;  // forced from outside (clean readings)
  ControllerOutput out = fx.step(ctrl, 0.0);
  EXPECT_DOUBLE_EQ(out.weights[2], 0.0);
  EXPECT_TRUE(out.health.scanner_failed);

  ControllerFixture off;
  off.params.detection.enabled = false;
  IbisController blind(off.params, off.build);
  off.frame = cleanFrame(off.build, 0.0);
  off.frame.ranges[kFR].range_m = 0.01;
  out = off.step(blind, 0.0);
  EXPECT_DOUBLE_EQ(out.weights[3], 0.4);
  EXPECT_EQ(out.health.failed_rangefinders, 0);
}

TEST(FailureDetectionTest, DetectionParamsParseAndRoundTrip) {
  const ControllerParams p = parseControllerParams(io::Node::loadString(
      "detection: {scanner_sentinel_fraction: 0.8, silence_timeout_periods: 3, recovery_valid_samples: 10,"
      " latch_after_out_of_envelope: 2, startup_timeout_s: 1.5}\n",
      "c.yaml"));
  EXPECT_DOUBLE_EQ(p.detection.scanner_sentinel_fraction, 0.8);
  EXPECT_DOUBLE_EQ(p.detection.silence_timeout_periods, 3.0);
  EXPECT_EQ(p.detection.recovery_valid_samples, 10);
  EXPECT_EQ(p.detection.latch_after_out_of_envelope, 2);
  EXPECT_DOUBLE_EQ(p.detection.startup_timeout_s, 1.5);
  const ControllerParams q = parseControllerParams(io::Node::loadString(toYaml(p), "back.yaml"));
  EXPECT_DOUBLE_EQ(q.detection.scanner_sentinel_fraction, 0.8);
  EXPECT_EQ(q.detection.recovery_valid_samples, 10);
  try {
    (void)parseControllerParams(io::Node::loadString("detection:\n  scanner_sentinel_fraction: 1.5\n", "c.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml:2: detection.scanner_sentinel_fraction"), std::string::npos) << e.what();
  }
  try {
    (void)parseControllerParams(io::Node::loadString("detection:\n  sentinal_m: 0.01\n", "c.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml:2: detection.sentinal_m: unknown key"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ibis::control
