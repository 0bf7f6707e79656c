// ibis readings -> stock MRPT observations.
#include "ibis/interop/observations.h"

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationGPS.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <cmath>

#include "ibis/core/error.h"

namespace ibis::interop {
namespace {

using ::mrpt::poses::CPose3D;

::mrpt::Clock::time_point stamp(double t_s) { return ::mrpt::Clock::fromDouble(kRawlogEpochUnix_s + t_s); }

CPose3D toCPose3D(const MountPose& m) { return CPose3D(m.x_m, m.y_m, m.z_m, m.yaw_rad, m.pitch_rad, m.roll_rad); }

::mrpt::math::TPose3D toTPose3D(const MountPose& m) {
  return {m.x_m, m.y_m, m.z_m, m.yaw_rad, m.pitch_rad, m.roll_rad};
}

float finiteOr(double v, float fallback) { return std::isfinite(v) ? static_cast<float>(v) : fallback; }

}  // namespace

ObservationPtr toScanObservation(const ScanReading& r, const ScannerSpec& spec) {
  IBIS_CHECK(r.range_m.size() == static_cast<std::size_t>(spec.beams) && r.valid.size() == r.range_m.size(),
             "scan reading has " + std::to_string(r.range_m.size()) + " beams, spec '" + spec.name + "' has " +
                 std::to_string(spec.beams));
  auto o = ::mrpt::obs::CObservation2DRangeScan::Create();
  o->sensorLabel = spec.name;
  o->timestamp = stamp(r.t_s);
  o->aperture = static_cast<float>(spec.fov_rad);
  o->rightToLeft = true;
  o->maxRange = static_cast<float>(spec.range_max_m);
  o->stdError = static_cast<float>(spec.noise_std_m);
  o->sensorPose = toCPose3D(spec.mount);
  o->resizeScan(static_cast<std::size_t>(spec.beams));
  for (std::size_t i = 0; i < r.range_m.size(); ++i) {
    const bool ok = r.valid[i] != 0 && std::isfinite(r.range_m[i]);
    o->setScanRange(i, ok ? static_cast<float>(r.range_m[i]) : o->maxRange);
    o->setScanRangeValidity(i, ok);
  }
  return o;
}

namespace detail {
// Shared by toRangeObservation (all rangefinders) and RawlogWriter (fresh ones only).
ObservationPtr makeRangeObservation(const std::vector<RangeReading>& r, const std::vector<RangefinderSpec>& specs,
                                    double t_s, bool only_fresh) {
  IBIS_CHECK(r.size() == specs.size(), "range readings and rangefinder specs differ in size");
  auto o = ::mrpt::obs::CObservationRange::Create();
  o->sensorLabel = "rangefinders";
  o->timestamp = stamp(t_s);
  double rmin = specs.empty() ? 0.0 : specs.front().range_min_m, rmax = 0.0;
  for (const auto& s : specs) {
    rmin = std::min(rmin, s.range_min_m);
    rmax = std::max(rmax, s.range_max_m);
  }
  o->minSensorDistance = static_cast<float>(rmin);
  o->maxSensorDistance = static_cast<float>(rmax);
  o->sensorConeApperture = 0.0f;  // single laser beams
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (only_fresh && !r[k].fresh) continue;
    ::mrpt::obs::CObservationRange::TMeasurement m;
    m.sensorID = static_cast<std::uint16_t>(k);
    m.sensorPose = toTPose3D(specs[k].mount);
    m.sensedDistance = r[k].echo ? finiteOr(r[k].range_m, 0.0f) : 0.0f;  // 0 = no echo (MRPT convention)
    o->sensedData.push_back(m);
  }
  return o;
}

ObservationPtr makeDigitalObservation(const std::string& label, const std::vector<std::uint8_t>& bits, double t_s) {
  auto o = ::mrpt::obs::CObservationRawDAQ::Create();
  o->sensorLabel = label;
  o->timestamp = stamp(t_s);
  o->DIN = bits;  // one byte per sensor, 0 or 1
  return o;
}
}  // namespace detail

ObservationPtr toRangeObservation(const std::vector<RangeReading>& r, const std::vector<RangefinderSpec>& specs,
                                  double t_s) {
  return detail::makeRangeObservation(r, specs, t_s, false);
}

ObservationPtr toGpsObservation(const GpsReading& r, const GpsSpec& spec) {
  auto o = ::mrpt::obs::CObservationGPS::Create();
  o->sensorLabel = spec.name;
  o->timestamp = stamp(r.t_s);
  o->sensorPose = toCPose3D(spec.antenna);
  ::mrpt::obs::gnss::Message_NMEA_GGA gga;
  auto& f = gga.fields;
  f.latitude_degrees = r.latitude_deg;
  f.longitude_degrees = r.longitude_deg;
  f.altitude_meters = r.altitude_m;
  f.fix_quality = static_cast<std::uint8_t>(std::clamp(r.fix_quality, 0, 8));
  f.satellitesUsed = static_cast<std::uint32_t>(std::max(r.satellites, 0));
  f.thereis_HDOP = true;
  f.HDOP = static_cast<float>(r.hdop);
  // The epoch is a UTC midnight, so the time of day is t mod 1 day.
  const double tod_s = std::fmod(std::max(r.t_s, 0.0), 86400.0);
  f.UTCTime.hour = static_cast<std::uint8_t>(tod_s / 3600.0);
  f.UTCTime.minute = static_cast<std::uint8_t>((tod_s - 3600.0 * f.UTCTime.hour) / 60.0);
  f.UTCTime.sec = tod_s - 3600.0 * f.UTCTime.hour - 60.0 * f.UTCTime.minute;
  o->setMsg(gga);
  return o;
}

ObservationPtr toImuObservation(const ImuReading& r, const ImuSpec& spec) {
  auto o = ::mrpt::obs::CObservationIMU::Create();
  o->sensorLabel = spec.name;
  o->timestamp = stamp(r.t_s);
  o->set(::mrpt::obs::IMU_WZ, r.gyro_z_radps);
  o->set(::mrpt::obs::IMU_X_ACC, r.accel_x_mps2);
  o->set(::mrpt::obs::IMU_Y_ACC, r.accel_y_mps2);
  return o;
}

ObservationPtr toCompassObservation(const CompassReading& r, const CompassSpec& spec) {
  auto o = ::mrpt::obs::CObservationIMU::Create();
  o->sensorLabel = spec.name;
  o->timestamp = stamp(r.t_s);
  o->set(::mrpt::obs::IMU_YAW, r.yaw_rad);
  return o;
}

ObservationPtr toInclinometerObservation(const InclinometerReading& r, const InclinometerSpec& spec) {
  auto o = ::mrpt::obs::CObservationIMU::Create();
  o->sensorLabel = spec.name;
  o->timestamp = stamp(r.t_s);
  o->set(::mrpt::obs::IMU_ROLL, r.roll_rad);
  o->set(::mrpt::obs::IMU_PITCH, r.pitch_rad);
  return o;
}

ObservationPtr toOdometryObservation(const OdometryReading& r, const OdometrySpec& spec) {
  auto o = ::mrpt::obs::CObservationOdometry::Create();
  o->sensorLabel = spec.name;
  o->timestamp = stamp(r.t_s);
  o->odometry = ::mrpt::poses::CPose2D(r.X_OB.x_m, r.X_OB.y_m, r.X_OB.yaw_rad);
  o->hasVelocities = true;
  o->velocityLocal = ::mrpt::math::TTwist2D(r.v_mps, 0.0, r.omega_radps);
  return o;
}

ObservationPtr toRadarObservation(const std::vector<RadarReading>& r, const std::vector<RadarSpec>& specs,
                                  double t_s) {
  IBIS_CHECK(r.size() == specs.size(), "radar readings and radar specs differ in size");
  std::vector<std::uint8_t> bits(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) bits[k] = r[k].presence ? 1 : 0;
  return detail::makeDigitalObservation("radars", bits, t_s);
}

ObservationPtr toBumperObservation(const std::vector<BumperReading>& r, const std::vector<BumperSpec>& specs,
                                   double t_s) {
  IBIS_CHECK(r.size() == specs.size(), "bumper readings and bumper specs differ in size");
  std::vector<std::uint8_t> bits(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) bits[k] = r[k].contact ? 1 : 0;
  return detail::makeDigitalObservation("bumpers", bits, t_s);
}

ObservationPtr toGroundTruthObservation(const Pose2& X_WB, double t_s) {
  auto o = ::mrpt::obs::CObservationRobotPose::Create();
  o->sensorLabel = "GT_POSE";
  o->timestamp = stamp(t_s);
  o->pose.mean = CPose3D(X_WB.x_m, X_WB.y_m, 0.0, X_WB.yaw_rad, 0.0, 0.0);
  o->pose.cov.setZero();
  return o;
}

}  // namespace ibis::interop
