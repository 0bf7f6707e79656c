// Observations and rawlogs: what RawlogWriter writes must read back through MRPT's own readers
// (CRawlog::loadFromRawLogFile and the streaming reader) with the classes, labels, poses and
// values that were put in.
#include <gtest/gtest.h>

#include <cstdint>

#include "support/temp_dir.h"
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationGPS.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ibis/interop/observations.h"
#include "ibis/interop/rawlog_writer.h"

namespace ibis::interop {
namespace {

using ::mrpt::obs::CObservation;

SensorSuiteSpec makeSpec() {
  SensorSuiteSpec s;
  for (int k = 0; k < 7; ++k) {
    RangefinderSpec rf;
    rf.name = "rf" + std::to_string(k);
    // distinct poses: yaw -60..60 deg, pitch 10 deg down, the last one tilted 20 deg up
    rf.mount = {0.6, -0.3 + 0.1 * k, 0.4 + 0.01 * k, deg2rad(-60.0 + 20.0 * k), deg2rad(k == 6 ? -20.0 : 10.0),
                deg2rad(0.5 * k)};
    rf.range_min_m = 0.5;
    rf.range_max_m = 10.0;
    s.rangefinders.push_back(rf);
  }
  s.radars.resize(2);
  s.radars[0].name = "radar_front";
  s.radars[1].name = "radar_rear";
  s.bumpers.resize(2);
  s.bumpers[0].name = "bumper_front";
  s.bumpers[1].name = "bumper_rear";
  s.gps.antenna = {-0.2, 0.0, 1.1, 0.0, 0.0, 0.0};
  return s;
}

SensorFrame makeFrame(const SensorSuiteSpec& spec, double t) {
  SensorFrame f;
  f.t_s = t;
  f.scan.t_s = t;
  f.scan.fresh = true;
  for (int i = 0; i < spec.scanner.beams; ++i) {
    const bool valid = i % 10 != 0;
    f.scan.range_m.push_back(valid ? 1.0 + 0.1 * i + t : spec.scanner.range_max_m);
    f.scan.valid.push_back(valid ? 1 : 0);
  }
  for (int k = 0; k < 7; ++k) {
    RangeReading r;
    r.t_s = t;
    r.fresh = true;
    r.echo = k != 3;
    r.range_m = r.echo ? 0.5 + k : 10.0;
    f.ranges.push_back(r);
  }
  f.radars = {RadarReading{t, true, true}, RadarReading{t, true, false}};
  f.bumpers = {BumperReading{t, true, false}, BumperReading{t, true, true}};
  f.gps = {t, true, 1, 52.2297 + 1e-6 * t, 21.0122 - 2e-6 * t, 100.5, 9, 0.9};
  f.compass = {t, true, 0.3};
  f.inclinometer = {t, true, 0.01, -0.02};
  f.imu = {t, true, 0.05, 0.2, -0.1};
  f.odometry.t_s = t;
  f.odometry.fresh = true;
  f.odometry.X_OB = {1.0 + t, 2.0, 0.1};
  f.odometry.v_mps = 0.8;
  f.odometry.omega_radps = -0.2;
  return f;
}

// Everything a written frame should contain, checked against the values makeFrame put in.
void checkObservation(const CObservation& o, const SensorSuiteSpec& spec, double t) {
  const double t_read = ::mrpt::Clock::toDouble(o.timestamp) - kRawlogEpochUnix_s;
  EXPECT_NEAR(t_read, t, 1e-6) << o.sensorLabel;
  if (const auto* s = dynamic_cast<const ::mrpt::obs::CObservation2DRangeScan*>(&o)) {
    EXPECT_EQ(s->sensorLabel, "scanner");
    ASSERT_EQ(s->getScanSize(), 101u);
    EXPECT_TRUE(s->rightToLeft);
    EXPECT_NEAR(s->aperture, deg2rad(100.0), 1e-6);
    EXPECT_FLOAT_EQ(s->maxRange, 80.0f);
    // the MRPT beam angle of beam i must be the spec's beam angle (1 deg steps, rightmost first)
    EXPECT_NEAR(s->getScanAngle(0), deg2rad(-50.0), 1e-6);
    EXPECT_NEAR(s->getScanAngle(37), deg2rad(-13.0), 1e-6);
    EXPECT_NEAR(s->sensorPose.z(), 0.70, 1e-12);
    EXPECT_NEAR(s->sensorPose.pitch(), deg2rad(4.0), 1e-12);
    for (int i = 0; i < 101; ++i) {
      const bool valid = i % 10 != 0;
      EXPECT_EQ(s->getScanRangeValidity(i), valid) << i;
      EXPECT_NEAR(s->getScanRange(i), valid ? 1.0 + 0.1 * i + t : 80.0, 1e-4) << i;
      EXPECT_TRUE(std::isfinite(s->getScanRange(i)));
    }
  } else if (const auto* r = dynamic_cast<const ::mrpt::obs::CObservationRange*>(&o)) {
    EXPECT_EQ(r->sensorLabel, "rangefinders");
    ASSERT_EQ(r->sensedData.size(), 7u);
    EXPECT_FLOAT_EQ(r->minSensorDistance, 0.5f);
    EXPECT_FLOAT_EQ(r->maxSensorDistance, 10.0f);
    for (int k = 0; k < 7; ++k) {
      const auto& m = r->sensedData[k];
      const auto& mp = spec.rangefinders[k].mount;
      EXPECT_EQ(m.sensorID, k);
      EXPECT_NEAR(m.sensorPose.x, mp.x_m, 1e-12);
      EXPECT_NEAR(m.sensorPose.y, mp.y_m, 1e-12);
      EXPECT_NEAR(m.sensorPose.z, mp.z_m, 1e-12);
      EXPECT_NEAR(m.sensorPose.yaw, deg2rad(-60.0 + 20.0 * k), 1e-12);
      EXPECT_NEAR(m.sensorPose.pitch, deg2rad(k == 6 ? -20.0 : 10.0), 1e-12);
      EXPECT_NEAR(m.sensorPose.roll, deg2rad(0.5 * k), 1e-12);
      EXPECT_NEAR(m.sensedDistance, k == 3 ? 0.0 : 0.5 + k, 1e-6) << k;  // 0 = no echo
    }
  } else if (const auto* g = dynamic_cast<const ::mrpt::obs::CObservationGPS*>(&o)) {
    EXPECT_EQ(g->sensorLabel, "gps");
    ASSERT_TRUE(g->has_GGA_datum());
    const auto& f = g->getMsgByClass<::mrpt::obs::gnss::Message_NMEA_GGA>().fields;
    EXPECT_DOUBLE_EQ(f.latitude_degrees, 52.2297 + 1e-6 * t);
    EXPECT_DOUBLE_EQ(f.longitude_degrees, 21.0122 - 2e-6 * t);
    EXPECT_DOUBLE_EQ(f.altitude_meters, 100.5);
    EXPECT_EQ(f.fix_quality, 1);
    const std::uint32_t satellites = f.satellitesUsed;  // a packed field: no reference to it (misaligned)
    EXPECT_EQ(satellites, 9u);
    EXPECT_TRUE(f.thereis_HDOP);
    EXPECT_FLOAT_EQ(f.HDOP, 0.9f);
    // t = 3725.25 s after the UTC-midnight epoch is 01:02:05.25
    const double tod = 3600.0 * f.UTCTime.hour + 60.0 * f.UTCTime.minute + f.UTCTime.sec;
    EXPECT_NEAR(tod, t, 1e-9);
    EXPECT_NEAR(g->sensorPose.z(), 1.1, 1e-12);
  } else if (const auto* imu = dynamic_cast<const ::mrpt::obs::CObservationIMU*>(&o)) {
    using namespace ::mrpt::obs;
    if (imu->sensorLabel == "compass") {
      EXPECT_TRUE(imu->has(IMU_YAW));
      EXPECT_FALSE(imu->has(IMU_WZ));
      EXPECT_DOUBLE_EQ(imu->get(IMU_YAW), 0.3);
    } else if (imu->sensorLabel == "inclinometer") {
      EXPECT_DOUBLE_EQ(imu->get(IMU_ROLL), 0.01);
      EXPECT_DOUBLE_EQ(imu->get(IMU_PITCH), -0.02);
      EXPECT_FALSE(imu->has(IMU_YAW));
    } else {
      EXPECT_EQ(imu->sensorLabel, "imu");
      EXPECT_DOUBLE_EQ(imu->get(IMU_WZ), 0.05);
      EXPECT_DOUBLE_EQ(imu->get(IMU_X_ACC), 0.2);
      EXPECT_DOUBLE_EQ(imu->get(IMU_Y_ACC), -0.1);
      EXPECT_FALSE(imu->has(IMU_YAW));
    }
  } else if (const auto* od = dynamic_cast<const ::mrpt::obs::CObservationOdometry*>(&o)) {
    EXPECT_EQ(od->sensorLabel, "odometry");
    EXPECT_NEAR(od->odometry.x(), 1.0 + t, 1e-12);
    EXPECT_NEAR(od->odometry.y(), 2.0, 1e-12);
    EXPECT_NEAR(od->odometry.phi(), 0.1, 1e-12);
    EXPECT_TRUE(od->hasVelocities);
    EXPECT_DOUBLE_EQ(od->velocityLocal.vx, 0.8);
    EXPECT_DOUBLE_EQ(od->velocityLocal.omega, -0.2);
  } else if (const auto* rec = dynamic_cast<const ::mrpt::obs::CObservationRawDAQ*>(&o);
             rec != nullptr && rec->sensorLabel == kStepRecordLabel) {
    // [step time, frame clock, then the 10 observations' sample times]; values: 101 scan ranges,
    // 7 rangefinder ranges, odometry x, y, yaw, all in double precision.
    ASSERT_EQ(rec->CNTRIN_double.size(), 12u);
    EXPECT_EQ(rec->CNTRIN_double[0], t);
    for (std::size_t i = 1; i < rec->CNTRIN_double.size(); ++i) EXPECT_EQ(rec->CNTRIN_double[i], t) << i;
    ASSERT_EQ(rec->AIN_double.size(), 101u + 7u + 3u);
    EXPECT_EQ(rec->AIN_double[0], makeFrame(spec, t).scan.range_m[0]);
    EXPECT_EQ(rec->AIN_double[101 + 7], 1.0 + t);
    EXPECT_EQ(rec->AIN_double[101 + 7 + 2], 0.1);
  } else if (const auto* daq = dynamic_cast<const ::mrpt::obs::CObservationRawDAQ*>(&o)) {
    ASSERT_EQ(daq->DIN.size(), 2u);
    if (daq->sensorLabel == "radars") {
      EXPECT_EQ(daq->DIN[0], 1);
      EXPECT_EQ(daq->DIN[1], 0);
    } else {
      EXPECT_EQ(daq->sensorLabel, "bumpers");
      EXPECT_EQ(daq->DIN[0], 0);
      EXPECT_EQ(daq->DIN[1], 1);
    }
  } else if (const auto* gt = dynamic_cast<const ::mrpt::obs::CObservationRobotPose*>(&o)) {
    EXPECT_EQ(gt->sensorLabel, "GT_POSE");
    EXPECT_NEAR(gt->pose.mean.x(), 5.0 + t, 1e-12);
    EXPECT_NEAR(gt->pose.mean.y(), -1.0, 1e-12);
    EXPECT_NEAR(gt->pose.mean.yaw(), 0.7, 1e-12);
  } else {
    ADD_FAILURE() << "unexpected class " << o.GetRuntimeClass()->className;
  }
}

const std::vector<std::string> kFrameClasses = {
    "CObservation2DRangeScan", "CObservationRange", "CObservationRawDAQ",   "CObservationRawDAQ",
    "CObservationGPS",         "CObservationIMU",   "CObservationIMU",      "CObservationIMU",
    "CObservationOdometry",    "CObservationRobotPose", "CObservationRawDAQ"};
const std::vector<std::string> kFrameLabels = {"scanner", "rangefinders", "radars",   "bumpers",  "gps",
                                               "compass", "inclinometer", "imu",      "odometry", "GT_POSE",
                                               kStepRecordLabel};
const std::vector<double> kTimes = {0.0, 0.05, 3725.25};

TEST(Rawlog, WrittenFramesReadBackWithCRawlog) {
  const test::TempDir tmp;
  const auto spec = makeSpec();
  const std::string path = tmp.file("frames.rawlog");
  {
    RawlogWriter w(path, "[ibis]\nseed=7\n");
    for (double t : kTimes) w.writeFrame(makeFrame(spec, t), spec, Pose2{5.0 + t, -1.0, 0.7}, t);
    EXPECT_EQ(w.count(), kTimes.size() * kFrameClasses.size());
  }
  ::mrpt::obs::CRawlog rl;
  ASSERT_TRUE(rl.loadFromRawLogFile(path));
  EXPECT_NE(rl.getCommentText().find("seed=7"), std::string::npos);
  ASSERT_EQ(rl.size(), kTimes.size() * kFrameClasses.size());
  for (std::size_t i = 0; i < rl.size(); ++i) {
    ASSERT_EQ(rl.getType(i), ::mrpt::obs::CRawlog::etObservation);
    const auto o = rl.getAsObservation(i);
    const std::size_t j = i % kFrameClasses.size();
    EXPECT_EQ(std::string(o->GetRuntimeClass()->className), "mrpt::obs::" + kFrameClasses[j]) << i;
    EXPECT_EQ(o->sensorLabel, kFrameLabels[j]) << i;
    checkObservation(*o, spec, kTimes[i / kFrameClasses.size()]);
  }
  std::filesystem::remove(path);
}

TEST(Rawlog, StreamingReaderSeesCommentThenObservations) {
  const test::TempDir tmp;
  const auto spec = makeSpec();
  const std::string path = tmp.file("stream.rawlog");
  {
    RawlogWriter w(path, "streamed");
    for (double t : kTimes) w.writeFrame(makeFrame(spec, t), spec, Pose2{5.0 + t, -1.0, 0.7}, t);
  }
  ::mrpt::io::CFileGZInputStream in(path);
  auto arch = ::mrpt::serialization::archiveFrom(in);
  ::mrpt::obs::CActionCollection::Ptr acts;
  ::mrpt::obs::CSensoryFrame::Ptr sf;
  ::mrpt::obs::CObservation::Ptr obs;
  std::size_t entry = 0, n = 0;
  bool first = true;
  std::map<std::string, int> per_label;
  while (::mrpt::obs::CRawlog::getActionObservationPairOrObservation(arch, acts, sf, obs, entry)) {
    ASSERT_TRUE(obs) << "observations-only log must not yield actions/sensory frames";
    if (first) {
      // the streaming reader returns the leading comment as an observation (docs/library-notes.md#rawlog)
      const auto* c = dynamic_cast<const ::mrpt::obs::CObservationComment*>(obs.get());
      ASSERT_NE(c, nullptr);
      EXPECT_EQ(c->text, "streamed");
      first = false;
      continue;
    }
    checkObservation(*obs, spec, kTimes[n / kFrameClasses.size()]);
    ++per_label[obs->sensorLabel];
    ++n;
  }
  EXPECT_EQ(n, kTimes.size() * kFrameClasses.size());
  for (const auto& l : kFrameLabels) EXPECT_EQ(per_label[l], 3) << l;
  std::filesystem::remove(path);
}

TEST(Rawlog, OnlyFreshReadingsAreWritten) {
  const test::TempDir tmp;
  const auto spec = makeSpec();
  auto f = makeFrame(spec, 1.0);
  f.scan.fresh = false;
  f.gps.fresh = false;
  f.radars[0].fresh = f.radars[1].fresh = false;
  for (std::size_t k = 0; k < f.ranges.size(); ++k) f.ranges[k].fresh = (k == 2 || k == 5);
  const std::string path = tmp.file("fresh.rawlog");
  {
    RawlogWriter w(path, "");
    w.writeFrame(f, spec, Pose2{}, 1.0);
    EXPECT_EQ(w.count(), 8u);  // range, bumpers, compass, inclinometer, imu, odometry, GT, step record
  }
  ::mrpt::obs::CRawlog rl;
  ASSERT_TRUE(rl.loadFromRawLogFile(path));
  ASSERT_EQ(rl.size(), 8u);
  const auto r = std::dynamic_pointer_cast<::mrpt::obs::CObservationRange>(rl.getAsObservation(0));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->sensedData.size(), 2u);
  EXPECT_EQ(r->sensedData[0].sensorID, 2);  // ids stay the index in the spec
  EXPECT_EQ(r->sensedData[1].sensorID, 5);
  EXPECT_NEAR(r->sensedData[1].sensedDistance, 5.5, 1e-6);
  for (std::size_t i = 0; i < rl.size(); ++i)
    EXPECT_FALSE(IS_CLASS(*rl.getAsObservation(i), ::mrpt::obs::CObservationGPS));
  std::filesystem::remove(path);
}

TEST(Rawlog, UnwritablePathThrows) {
  EXPECT_THROW(RawlogWriter("/nonexistent_dir_ibis/x.rawlog", ""), std::runtime_error);
}

TEST(Observations, ScanWithWrongBeamCountIsRejected) {
  ScannerSpec spec;
  ScanReading r;
  r.range_m.assign(50, 1.0);
  r.valid.assign(50, 1);
  EXPECT_THROW((void)toScanObservation(r, spec), std::logic_error);
}

TEST(Observations, NonFiniteScanRangeBecomesInvalidMaxRange) {
  ScannerSpec spec;
  ScanReading r;
  r.range_m.assign(101, 2.0);
  r.valid.assign(101, 1);
  r.range_m[7] = std::nan("");
  const auto o = toScanObservation(r, spec);
  const auto& s = dynamic_cast<const ::mrpt::obs::CObservation2DRangeScan&>(*o);
  EXPECT_FALSE(s.getScanRangeValidity(7));
  EXPECT_FLOAT_EQ(s.getScanRange(7), 80.0f);
  EXPECT_TRUE(s.getScanRangeValidity(8));
}

}  // namespace
}  // namespace ibis::interop
