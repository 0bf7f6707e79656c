// Each fault type's effect on hand-made ideal frames; expected values by hand.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "fault_test_suite.h"
#include "ibis/control/failure_detection.h"
#include "ibis/faults/fault_injector.h"
#include "ibis/io/yaml.h"

// Counts heap allocations while g_count_allocs is set (apply() and the detector must not allocate).
namespace {
std::atomic<long> g_allocs{0};
std::atomic<bool> g_count_allocs{false};
}  // namespace
void* operator new(std::size_t n) {
  if (g_count_allocs) ++g_allocs;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace ibis::faults {
namespace {

using test::kFC;
using test::kFR;

const GeodeticOrigin kOrigin{};

std::vector<FaultSpec> parse(const std::string& yaml, const SensorSuiteSpec& s) {
  return parseFaults(io::Node::loadString(yaml, "faults.yaml"), s);
}

struct Harness {
  SensorSuiteSpec suite = test::faultSuite();
  FaultInjector inj;
  SensorFrame out;
  explicit Harness(const std::string& yaml, std::uint64_t seed = 7)
      : inj(parse(yaml, test::faultSuite()), test::faultSuite(), kOrigin, Rng(seed)) {}
  /// Steps t = 0.05 k for k = 0..k_step (all sensors fresh every step) and returns the last frame.
  const SensorFrame& at(int k) {
    for (; next_k <= k; ++next_k) {
      const double t = 0.05 * next_k;
      inj.apply(test::idealFrame(suite, kOrigin, t), t, out);
    }
    return out;
  }
  int next_k{0};
};

TEST(FaultInjectorTest, CommErrorDeliversExactlyTheSentinelFromOnset) {
  Harness h("[{sensor: FR, type: comm_error, onset_s: 1.0}]");
  const SensorFrame& before = h.at(19);  // t = 0.95
  EXPECT_DOUBLE_EQ(before.ranges[kFR].range_m, test::frRange(0.95));
  const SensorFrame& f = h.at(20);       // t = 1.0: the first faulted sample
  EXPECT_EQ(f.ranges[kFR].range_m, 0.01);
  EXPECT_TRUE(f.ranges[kFR].echo);
  EXPECT_TRUE(f.ranges[kFR].fresh);
  EXPECT_DOUBLE_EQ(f.ranges[kFR].t_s, 1.0);
  EXPECT_DOUBLE_EQ(f.ranges[kFC].range_m, test::fcRange(1.0));  // the other rangefinder is untouched
  EXPECT_EQ(h.at(100).ranges[kFR].range_m, 0.01);                // and it stays (no end_s)
}

TEST(FaultInjectorTest, ScannerCommErrorOnABeamRange) {
  Harness h("[{sensor: scanner, beams_deg: [-50, -20], type: comm_error, onset_s: 0}]");
  const SensorFrame& f = h.at(0);
  // Beam i points at -50 + i deg: [-50, -20] are beams 0..30 (31 beams).
  for (int i = 0; i < 101; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (i <= 30) {
      EXPECT_EQ(f.scan.range_m[u], 0.01) << i;
      EXPECT_EQ(f.scan.valid[u], 1) << i;
    } else {
      EXPECT_DOUBLE_EQ(f.scan.range_m[u], test::beamRange(i, 0.0)) << i;
    }
  }
  Harness all("[{sensor: scanner, type: comm_error, onset_s: 0}]");
  for (double r : all.at(3).scan.range_m) EXPECT_EQ(r, 0.01);
}

TEST(FaultInjectorTest, OnsetAndEndAreRespected) {
  Harness h("[{sensor: FR, type: bias, bias_m: -1.0, onset_s: 1.0, end_s: 2.0}]");
  EXPECT_DOUBLE_EQ(h.at(19).ranges[kFR].range_m, test::frRange(0.95));
  EXPECT_DOUBLE_EQ(h.at(20).ranges[kFR].range_m, test::frRange(1.0) - 1.0);
  EXPECT_DOUBLE_EQ(h.at(39).ranges[kFR].range_m, test::frRange(1.95) - 1.0);
  EXPECT_DOUBLE_EQ(h.at(40).ranges[kFR].range_m, test::frRange(2.0));  // end_s is exclusive
  EXPECT_TRUE(h.inj.isActive(0, 1.5));
  EXPECT_FALSE(h.inj.isActive(0, 2.0));
  ASSERT_EQ(h.inj.ledger().entries.size(), 2u);
  EXPECT_DOUBLE_EQ(h.inj.ledger().entries[0].t_s, 1.0);
  EXPECT_EQ(h.inj.ledger().entries[0].event, FaultLedger::Event::Onset);
  EXPECT_DOUBLE_EQ(h.inj.ledger().entries[1].t_s, 2.0);
  EXPECT_EQ(h.inj.ledger().entries[1].event, FaultLedger::Event::End);
  EXPECT_NE(h.inj.ledger().toCsv().find("2,end,0,FR,bias"), std::string::npos);
}

TEST(FaultInjectorTest, StuckRepeatsTheValueAtOnsetWhileSamplesKeepComing) {
  Harness h("[{sensor: FR, type: stuck, onset_s: 1.0}, {sensor: compass, type: stuck, onset_s: 1.0}]");
  const double frozen = test::frRange(0.95), frozen_yaw = 0.3 + 0.01 * 0.95;
  for (int k : {20, 21, 40, 80}) {
    const SensorFrame& f = h.at(k);
    EXPECT_DOUBLE_EQ(f.ranges[kFR].range_m, frozen) << k;
    EXPECT_TRUE(f.ranges[kFR].fresh);
    EXPECT_DOUBLE_EQ(f.ranges[kFR].t_s, 0.05 * k);  // still sampled, still stamped
    EXPECT_DOUBLE_EQ(f.compass.yaw_rad, frozen_yaw);
  }
}

TEST(FaultInjectorTest, BiasAddsAndScaleMultiplies) {
  Harness h("[{sensor: FR, type: scale, scale: 0.6, onset_s: 0}, {sensor: FC, type: bias, bias_m: 0.7, onset_s: 0},"
            " {sensor: scanner, beams_deg: [0, 0], type: bias, bias_m: 2.5, onset_s: 0}]");
  const SensorFrame& f = h.at(10);  // t = 0.5
  EXPECT_DOUBLE_EQ(f.ranges[kFR].range_m, 0.6 * test::frRange(0.5));
  EXPECT_DOUBLE_EQ(f.ranges[kFC].range_m, test::fcRange(0.5) + 0.7);
  EXPECT_DOUBLE_EQ(f.scan.range_m[50], test::beamRange(50, 0.5) + 2.5);  // L0 = beam 50
  EXPECT_DOUBLE_EQ(f.scan.range_m[49], test::beamRange(49, 0.5));
  // Beyond range_max a rangefinder reports no echo, as the real one does.
  Harness far("[{sensor: FR, type: bias, bias_m: 20, onset_s: 0}]");
  EXPECT_FALSE(far.at(0).ranges[kFR].echo);
  EXPECT_DOUBLE_EQ(far.at(0).ranges[kFR].range_m, 10.0);
}

TEST(FaultInjectorTest, NoiseHasTheGivenStandardDeviation) {
  Harness h("[{sensor: FC, type: noise, sigma_m: 0.5, onset_s: 0}]");
  const int n = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double e = h.at(k).ranges[kFC].range_m - test::fcRange(0.05 * k);
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.5 / std::sqrt(n));  // 4 standard errors
  EXPECT_NEAR(sd, 0.5, 0.5 * 0.03);
}

TEST(FaultInjectorTest, MaxRangeGlitchAndSpuriousOccurWithTheirProbability) {
  Harness h("[{sensor: FR, type: max_range_glitch, probability: 0.3, onset_s: 0},"
            " {sensor: FC, type: spurious, probability: 0.2, onset_s: 0},"
            " {sensor: radar_front, type: spurious, probability: 0.1, onset_s: 0},"
            " {sensor: scanner, type: max_range_glitch, probability: 0.05, onset_s: 0}]");
  const int n = 20000;
  int glitches = 0, phantoms = 0, flips = 0;
  long beam_glitches = 0;
  double phantom_sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const SensorFrame& f = h.at(k);
    if (!f.ranges[kFR].echo) {
      ++glitches;
      EXPECT_DOUBLE_EQ(f.ranges[kFR].range_m, 10.0);
    }
    if (f.ranges[kFC].range_m != test::fcRange(0.05 * k)) {
      ++phantoms;
      phantom_sum += f.ranges[kFC].range_m;
      EXPECT_TRUE(f.ranges[kFC].echo);
      EXPECT_GE(f.ranges[kFC].range_m, 0.5);
      EXPECT_LE(f.ranges[kFC].range_m, 10.0);
    }
    flips += f.radars[0].presence ? 1 : 0;  // ideal presence is false
    for (std::uint8_t v : f.scan.valid) beam_glitches += v ? 0 : 1;
  }
  auto tol = [](double p, double m) { return 4.0 * std::sqrt(p * (1 - p) / m); };
  EXPECT_NEAR(glitches / double(n), 0.3, tol(0.3, n));
  EXPECT_NEAR(phantoms / double(n), 0.2, tol(0.2, n));
  EXPECT_NEAR(phantom_sum / phantoms, 0.5 * (0.5 + 10.0), 4.0 * 9.5 / std::sqrt(12.0 * phantoms));  // uniform mean
  EXPECT_NEAR(flips / double(n), 0.1, tol(0.1, n));
  EXPECT_NEAR(beam_glitches / (101.0 * n), 0.05, tol(0.05, 101.0 * n));
}

TEST(FaultInjectorTest, IntermittentFollowsItsDutyCycle) {
  // period 2 s, duty 0.25: from onset 1 s, in each period the first 0.5 s (10 of 40 samples) deliver nothing.
  Harness h("[{sensor: FR, type: intermittent, period_s: 2.0, duty: 0.25, onset_s: 1.0}]");
  int delivered = 0;
  for (int k = 20; k < 20 + 400; ++k) {
    const SensorFrame& f = h.at(k);
    const int phase = (k - 20) % 40;
    EXPECT_EQ(f.ranges[kFR].fresh, phase >= 10) << k;
    if (!f.ranges[kFR].fresh) {
      // the last delivered value stays (the one of the sample before the dropout)
      const int last = k - phase - 1;
      EXPECT_DOUBLE_EQ(f.ranges[kFR].range_m, test::frRange(0.05 * last)) << k;
      EXPECT_DOUBLE_EQ(f.ranges[kFR].t_s, 0.05 * last) << k;
    }
    delivered += f.ranges[kFR].fresh ? 1 : 0;
  }
  EXPECT_EQ(delivered, 300);  // 75 % of 400
}

TEST(FaultInjectorTest, OffDeliversNothingAndKeepsTheLastValue) {
  Harness h("[{sensor: FR, type: off, onset_s: 1.0, end_s: 3.0}, {sensor: bumper_front, type: off, onset_s: 2.0}]");
  for (int k : {20, 30, 59}) {
    const SensorFrame& f = h.at(k);
    EXPECT_FALSE(f.ranges[kFR].fresh);
    EXPECT_DOUBLE_EQ(f.ranges[kFR].t_s, 0.95);
    EXPECT_DOUBLE_EQ(f.ranges[kFR].range_m, test::frRange(0.95));
  }
  EXPECT_TRUE(h.at(60).ranges[kFR].fresh);  // back at end_s
  EXPECT_FALSE(h.at(70).bumpers[0].contact);  // the ideal bumper touches from 3 s: the dead one never reports it
}

TEST(FaultInjectorTest, DelayedReturnsTheReadingFromDelayAgo) {
  Harness h("[{sensor: FR, type: delayed, delay_s: 0.5, onset_s: 2.0}]");
  EXPECT_DOUBLE_EQ(h.at(39).ranges[kFR].range_m, test::frRange(1.95));
  for (int k : {40, 41, 60, 100}) {
    const SensorFrame& f = h.at(k);
    EXPECT_NEAR(f.ranges[kFR].range_m, test::frRange(0.05 * k - 0.5), 1e-12) << k;
    EXPECT_TRUE(f.ranges[kFR].fresh);
    EXPECT_DOUBLE_EQ(f.ranges[kFR].t_s, 0.05 * k);  // stamped on arrival
  }
}

TEST(FaultInjectorTest, SlowDeliversEveryKthSample) {
  Harness h("[{sensor: FC, type: slow, rate_factor: 4, onset_s: 1.0}]");
  for (int k = 20; k < 60; ++k) {
    const SensorFrame& f = h.at(k);
    const int since = k - 20;
    EXPECT_EQ(f.ranges[kFC].fresh, since % 4 == 0) << k;
    EXPECT_DOUBLE_EQ(f.ranges[kFC].range_m, test::fcRange(0.05 * (k - since % 4))) << k;
  }
}

Vec3 enuOf(const GpsReading& g) { return sensors::geodeticToEnu(kOrigin, g.latitude_deg, g.longitude_deg, g.altitude_m); }

TEST(FaultInjectorTest, GpsJumpAndDriftOffsetTheFixInMetres) {
  Harness jump("[{sensor: gps, type: jump, east_m: 11, north_m: -3, onset_s: 5}]");
  Vec3 p = enuOf(jump.at(99).gps);  // t = 4.95: no offset
  EXPECT_NEAR(p.x(), test::gpsEnu(4.95).x(), 1e-3);
  p = enuOf(jump.at(120).gps);  // t = 6
  EXPECT_NEAR(p.x(), test::gpsEnu(6.0).x() + 11.0, 1e-3);
  EXPECT_NEAR(p.y(), 20.0 - 3.0, 1e-3);
  EXPECT_NEAR(p.z(), 1.0, 1e-3);
  EXPECT_EQ(jump.at(120).gps.fix_quality, 1);

  Harness drift("[{sensor: gps, type: drift, drift_east_mps: 0.1, drift_north_mps: 0.2, onset_s: 2}]");
  p = enuOf(drift.at(240).gps);  // t = 12: 10 s of drift = (1, 2) m
  EXPECT_NEAR(p.x(), test::gpsEnu(12.0).x() + 1.0, 1e-3);
  EXPECT_NEAR(p.y(), 20.0 + 2.0, 1e-3);
}

TEST(FaultInjectorTest, GpsNoFixAndJamPhases) {
  Harness nofix("[{sensor: gps, type: no_fix, onset_s: 1}]");
  EXPECT_EQ(nofix.at(19).gps.fix_quality, 1);
  EXPECT_EQ(nofix.at(20).gps.fix_quality, 0);
  EXPECT_EQ(nofix.at(20).gps.satellites, 0);

  Harness jam("[{sensor: gps, type: jam, jam_duration_s: 2, jam_sigma_m: 3, jam_flap_probability: 0.5, onset_s: 1}]");
  for (int k = 20; k < 60; ++k) EXPECT_EQ(jam.at(k).gps.fix_quality, 0) << k;  // [1, 3): total loss
  int no_fix = 0, fixes = 0;
  double sum2 = 0.0;
  const int n = 8000;
  for (int k = 60; k < 60 + n; ++k) {
    const GpsReading& g = jam.at(k).gps;
    if (g.fix_quality == 0) {
      ++no_fix;
      continue;
    }
    ++fixes;
    const double de = enuOf(g).x() - test::gpsEnu(0.05 * k).x();
    sum2 += de * de;
  }
  EXPECT_NEAR(no_fix / double(n), 0.5, 4.0 * std::sqrt(0.25 / n));
  EXPECT_NEAR(std::sqrt(sum2 / fixes), 3.0, 3.0 * 0.05);
}

TEST(FaultInjectorTest, CompassAndImuBias) {
  Harness h("[{sensor: compass, type: bias, bias_deg: 180, onset_s: 0}, {sensor: imu, type: bias, bias_radps: 0.05, onset_s: 0}]");
  const SensorFrame& f = h.at(0);
  EXPECT_NEAR(f.compass.yaw_rad, 0.3 - M_PI, 1e-12);  // wrapped into (-pi, pi]
  EXPECT_DOUBLE_EQ(f.imu.gyro_z_radps, 0.15);
}

TEST(FaultInjectorTest, SameSeedSameFramesOtherSeedOtherFrames) {
  const std::string yaml =
      "[{sensor: scanner, type: noise, sigma_m: 0.2, onset_s: 0}, {sensor: FR, type: spurious, probability: 0.5, onset_s: 0}]";
  Harness a(yaml, 42), b(yaml, 42), c(yaml, 43);
  bool differs = false;
  for (int k = 0; k < 50; ++k) {
    const SensorFrame &fa = a.at(k), &fb = b.at(k), &fc = c.at(k);
    EXPECT_EQ(fa.scan.range_m, fb.scan.range_m);
    EXPECT_EQ(fa.ranges[kFR].range_m, fb.ranges[kFR].range_m);
    differs = differs || fa.scan.range_m != fc.scan.range_m;
  }
  EXPECT_TRUE(differs);
}

TEST(FaultInjectorTest, DeliveredFrameKeepsTheShapeOfANormalFrame) {
  Harness h("[{sensor: FR, type: off, onset_s: 0}, {sensor: scanner, type: comm_error, onset_s: 0}]");
  const SensorSuiteSpec s = test::faultSuite();
  const SensorFrame ideal = test::idealFrame(s, kOrigin, 0.0);
  const SensorFrame& f = h.at(0);
  EXPECT_EQ(f.scan.range_m.size(), ideal.scan.range_m.size());
  EXPECT_EQ(f.scan.valid.size(), ideal.scan.valid.size());
  EXPECT_EQ(f.ranges.size(), ideal.ranges.size());
  EXPECT_EQ(f.radars.size(), ideal.radars.size());
  EXPECT_EQ(f.bumpers.size(), ideal.bumpers.size());
  EXPECT_TRUE(f.scan.fresh);
  // Never delivered: the reading is the initial "nothing yet" one.
  EXPECT_FALSE(f.ranges[kFR].fresh);
  EXPECT_LT(f.ranges[kFR].t_s, 0.0);
}

TEST(FaultInjectorTest, ActiveFaultsAreTheGroundTruth) {
  Harness h("[{sensor: FR, type: comm_error, onset_s: 1}, {sensor: FC, type: off, onset_s: 2, end_s: 4}]");
  EXPECT_TRUE(h.inj.active(0.5).empty());
  const auto a = h.inj.active(3.0);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].index, 1u);
  EXPECT_EQ(a[1].spec->sensor, "FC");
  EXPECT_EQ(h.inj.activeMask(1.5), 1u);
  EXPECT_EQ(h.inj.activeMask(3.0), 3u);
  EXPECT_EQ(h.inj.activeMask(4.0), 1u);
}

TEST(FaultInjectorTest, ApplyAndDetectionDoNotAllocatePerStep) {
  const SensorSuiteSpec s = test::faultSuite();
  FaultInjector inj(parse("[{sensor: scanner, beams_deg: [-20, 20], type: noise, sigma_m: 0.1, onset_s: 0},"
                          " {sensor: scanner, type: max_range_glitch, probability: 0.1, onset_s: 0},"
                          " {sensor: FR, type: delayed, delay_s: 0.3, onset_s: 0.5},"
                          " {sensor: FR, type: stuck, onset_s: 1.0},"
                          " {sensor: FC, type: intermittent, period_s: 1, duty: 0.5, onset_s: 0},"
                          " {sensor: FC, type: slow, rate_factor: 2, onset_s: 0},"
                          " {sensor: radar_front, type: spurious, probability: 0.5, onset_s: 0},"
                          " {sensor: bumper_front, type: stuck, onset_s: 0},"
                          " {sensor: gps, type: drift, drift_east_mps: 0.1, onset_s: 0},"
                          " {sensor: gps, type: jam, jam_duration_s: 0.5, jam_sigma_m: 1, onset_s: 0},"
                          " {sensor: compass, type: noise, sigma_rad: 0.1, onset_s: 0},"
                          " {sensor: imu, type: bias, bias_radps: 0.1, onset_s: 0}]",
                          s),
                    s, kOrigin, Rng(1));
  control::FailureDetector det(control::DetectionParams{}, s);
  std::vector<SensorFrame> ideal;
  for (int k = 0; k < 200; ++k) ideal.push_back(test::idealFrame(s, kOrigin, 0.05 * k));
  SensorFrame out;
  for (int k = 0; k < 10; ++k) {  // warm-up: sizes the output frame, records the onsets
    inj.apply(ideal[static_cast<std::size_t>(k)], 0.05 * k, out);
    det.update(out, 0.05 * k);
  }
  g_allocs = 0;
  g_count_allocs = true;
  for (int k = 10; k < 200; ++k) {  // FR's stuck onset at 1.0 s falls in here: its ledger entry is reserved
    inj.apply(ideal[static_cast<std::size_t>(k)], 0.05 * k, out);
    det.update(out, 0.05 * k);
  }
  g_count_allocs = false;
  EXPECT_EQ(g_allocs.load(), 0);
}

}  // namespace
}  // namespace ibis::faults
