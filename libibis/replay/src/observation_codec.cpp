#include "observation_codec.h"

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationGPS.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/poses/CPosePDF.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "ibis/replay/scan_resample.h"

namespace ibis::replay {
namespace {

using namespace mrpt::obs;

/// CActionRobotMovement2D::hasVelocities as a well-defined read. MRPT 2.5.8 deserializes the flag
/// as a raw byte, and an old log can leave a byte other than 0 or 1 in it (90 in mrpt-common's
/// laser log, found by UndefinedBehaviorSanitizer); loading that as a bool is undefined
/// behaviour. Its object representation is read instead, and only a 1 trusts the velocities.
bool hasVelocities(const CActionRobotMovement2D& a) {
  unsigned char byte = 0;
  static_assert(sizeof(a.hasVelocities) == 1, "a bool of one byte");
  std::memcpy(&byte, &a.hasVelocities, 1);
  return byte == 1;
}

RecordedScan recordedScan(const CObservation2DRangeScan& s) {
  RecordedScan r;
  const std::size_t n = s.getScanSize();
  r.range_m.resize(n);
  r.valid.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    r.range_m[j] = s.getScanRange(j);
    r.valid[j] = s.getScanRangeValidity(j) ? 1 : 0;
  }
  r.aperture_rad = s.aperture;
  r.right_to_left = s.rightToLeft;
  r.yaw_B_rad = s.sensorPose.yaw();
  return r;
}

/// Index of the measurement a binding takes (sensorID == channel, else the first), or -1.
int measurementIndex(const CObservationRange& r, const std::optional<int>& channel) {
  for (std::size_t m = 0; m < r.sensedData.size(); ++m)
    if (!channel || r.sensedData[m].sensorID == *channel) return static_cast<int>(m);
  return -1;
}

template <class T>
const T* as(const CObservation& obs) {
  return dynamic_cast<const T*>(&obs);
}

}  // namespace

std::size_t payloadSize(const CObservation& o) {
  if (const auto* s = dynamic_cast<const CObservation2DRangeScan*>(&o)) return s->getScanSize();
  if (const auto* r = dynamic_cast<const CObservationRange*>(&o)) return r->sensedData.size();
  if (dynamic_cast<const CObservationOdometry*>(&o) != nullptr) return 3;
  return 0;
}

std::optional<double> unixTime(const mrpt::Clock::time_point& t) {
  if (t == INVALID_TIMESTAMP) return std::nullopt;
  return mrpt::Clock::toDouble(t);
}

ObservationCodec::ObservationCodec(const SensorSuiteSpec& sensors, const LabelMap& labels)
    : sensors_(sensors), registry_(sensors), labels_(labels) {}

bool ObservationCodec::usesClass(const std::string& class_name) const {
  for (const Binding& b : labels_.bindings)
    if (b.class_name == class_name) return true;
  return false;
}

Route& ObservationCodec::route(const CObservation& obs) {
  const void* id = obs.GetRuntimeClass();
  for (auto& r : routes_)
    if (r->class_id == id && r->label == obs.sensorLabel) return *r;
  auto r = std::make_unique<Route>();
  r->class_id = id;
  r->label = obs.sensorLabel;
  r->class_name = shortClassName(obs.GetRuntimeClass()->className);
  r->key = r->class_name + " '" + r->label + "'";
  r->used_class = usesClass(r->class_name);
  for (std::size_t i = 0; i < labels_.bindings.size(); ++i)
    if (matches(labels_.bindings[i], r->class_name, r->label)) r->bindings.push_back(i);
  routes_.push_back(std::move(r));
  return *routes_.back();
}

bool ObservationCodec::matches(const Binding& b, const std::string& class_name, const std::string& label) const {
  return b.class_name == class_name && (b.label.empty() || b.label == label);
}

int ObservationCodec::decode(const CObservation& obs, double t_s, std::vector<Update>& out,
                             std::optional<Pose2>& truth) {
  int taken = 0;
  for (std::size_t i : route(obs).bindings) {
    const Binding& b = labels_.bindings[i];
    if (b.ground_truth) {
      if (const auto* p = as<CObservationRobotPose>(obs)) {
        truth = Pose2{p->pose.mean.x(), p->pose.mean.y(), p->pose.mean.yaw()};
        ++taken;
      }
      continue;
    }
    if (decodeOne(b, obs, t_s, out)) ++taken;
  }
  return taken;
}

OdometryReading ObservationCodec::odometryFrom(const Pose2& X_OB, double t_s,
                                               std::optional<std::pair<double, double>> v_omega) {
  OdometryReading r;
  r.t_s = t_s;
  r.fresh = true;
  r.X_OB = X_OB;
  if (v_omega) {
    r.v_mps = v_omega->first;
    r.omega_radps = v_omega->second;
  } else if (last_odometry_ && t_s > last_odometry_->t_s) {  // no velocities logged: differences
    const double dt = t_s - last_odometry_->t_s;
    const Vec2 d_B = last_odometry_->X_OB.inverseTransformPoint(X_OB.position());
    r.v_mps = d_B.x() / dt;
    r.omega_radps = wrapAngle(X_OB.yaw_rad - last_odometry_->X_OB.yaw_rad) / dt;
  }
  r.left_wheel_mps = r.v_mps - 0.5 * sensors_.body.track_m * r.omega_radps;
  r.right_wheel_mps = r.v_mps + 0.5 * sensors_.body.track_m * r.omega_radps;
  last_odometry_ = r;
  return r;
}

int ObservationCodec::decodeAction(const CActionRobotMovement2D& a, double t_s, std::vector<Update>& out) {
  int taken = 0;
  for (const Binding& b : labels_.bindings) {
    if (b.ground_truth || b.id.kind != SensorKind::Odometry || b.class_name != "CActionRobotMovement2D") continue;
    if (!a.poseChange) continue;
    const mrpt::poses::CPose2D d = a.poseChange->getMeanVal();
    action_odometry_ = action_odometry_ * Pose2{d.x(), d.y(), d.phi()};
    std::optional<std::pair<double, double>> vo;
    if (hasVelocities(a)) vo = std::make_pair(a.velocityLocal.vx, a.velocityLocal.omega);
    out.push_back({b.id, odometryFrom(action_odometry_, t_s, vo)});
    ++taken;
  }
  return taken;
}

bool ObservationCodec::decodeOne(const Binding& b, const CObservation& obs, double t_s, std::vector<Update>& out) {
  switch (b.id.kind) {
    case SensorKind::Scanner: {
      const auto* s = as<CObservation2DRangeScan>(obs);
      if (s == nullptr) return false;
      ScanReading r;
      r.t_s = t_s;
      r.fresh = true;
      const RecordedScan rec = recordedScan(*s);
      last_scan_covered_ = resampleScan(rec, sensors_.scanner, r);
      last_scan_beams_ = static_cast<int>(rec.range_m.size());
      out.push_back({b.id, std::move(r)});
      return true;
    }
    case SensorKind::Rangefinder: {
      const auto* s = as<CObservationRange>(obs);
      const int m = s == nullptr ? -1 : measurementIndex(*s, b.channel);
      if (m < 0) return false;
      const double d = s->sensedData[static_cast<std::size_t>(m)].sensedDistance;
      const RangefinderSpec& spec = sensors_.rangefinders[static_cast<std::size_t>(b.id.index)];
      RangeReading r{t_s, true, spec.range_max_m, false};
      if (std::isfinite(d) && d > 0.0) r.range_m = d, r.echo = true;  // 0: no echo (MRPT convention)
      out.push_back({b.id, r});
      return true;
    }
    case SensorKind::Radar:
    case SensorKind::Bumper: {
      const auto* s = as<CObservationRawDAQ>(obs);
      const std::size_t ch = static_cast<std::size_t>(b.channel.value_or(0));
      if (s == nullptr || ch >= s->DIN.size()) return false;
      const bool on = s->DIN[ch] != 0;
      if (b.id.kind == SensorKind::Radar)
        out.push_back({b.id, RadarReading{t_s, true, on}});
      else
        out.push_back({b.id, BumperReading{t_s, true, on}});
      return true;
    }
    case SensorKind::Gps: {
      const auto* s = as<CObservationGPS>(obs);
      if (s == nullptr || !s->hasMsgClass<gnss::Message_NMEA_GGA>()) return false;
      const auto& f = s->getMsgByClass<gnss::Message_NMEA_GGA>().fields;
      GpsReading r;
      r.t_s = t_s;
      r.fresh = true;
      r.fix_quality = f.fix_quality;
      r.latitude_deg = f.latitude_degrees;
      r.longitude_deg = f.longitude_degrees;
      r.altitude_m = f.altitude_meters;
      r.satellites = static_cast<int>(f.satellitesUsed);
      r.hdop = f.HDOP;
      out.push_back({b.id, r});
      return true;
    }
    case SensorKind::Compass: {
      const auto* s = as<CObservationIMU>(obs);
      if (s == nullptr || !s->has(IMU_YAW)) return false;
      out.push_back({b.id, CompassReading{t_s, true, s->get(IMU_YAW)}});
      return true;
    }
    case SensorKind::Inclinometer: {
      const auto* s = as<CObservationIMU>(obs);
      if (s == nullptr || !s->has(IMU_ROLL) || !s->has(IMU_PITCH)) return false;
      out.push_back({b.id, InclinometerReading{t_s, true, s->get(IMU_ROLL), s->get(IMU_PITCH)}});
      return true;
    }
    case SensorKind::Imu: {
      const auto* s = as<CObservationIMU>(obs);
      if (s == nullptr || !s->has(IMU_WZ)) return false;
      ImuReading r{t_s, true, s->get(IMU_WZ), s->has(IMU_X_ACC) ? s->get(IMU_X_ACC) : 0.0,
                   s->has(IMU_Y_ACC) ? s->get(IMU_Y_ACC) : 0.0};
      out.push_back({b.id, r});
      return true;
    }
    case SensorKind::Odometry: {
      const auto* s = as<CObservationOdometry>(obs);
      if (s == nullptr) return false;
      std::optional<std::pair<double, double>> vo;
      if (s->hasVelocities) vo = std::make_pair(s->velocityLocal.vx, s->velocityLocal.omega);
      out.push_back({b.id, odometryFrom({s->odometry.x(), s->odometry.y(), s->odometry.phi()}, t_s, vo)});
      return true;
    }
  }
  return false;
}

namespace {

/// Recorded beams of a changed model beam take its delivered value (rawlog inject).
void encodeScan(CObservation2DRangeScan& s, const ScannerSpec& model, const ScanReading& ideal,
                const ScanReading& delivered) {
  const std::vector<int> bins = recordedBeamBins(recordedScan(s), model);
  for (std::size_t j = 0; j < bins.size(); ++j) {
    const int k = bins[j];
    if (k < 0) continue;
    const auto kb = static_cast<std::size_t>(k);
    if (ideal.range_m[kb] == delivered.range_m[kb] && ideal.valid[kb] == delivered.valid[kb]) continue;
    const bool ok = delivered.valid[kb] != 0;
    s.setScanRange(j, ok ? static_cast<float>(delivered.range_m[kb]) : s.maxRange);
    s.setScanRangeValidity(j, ok);
  }
}

}  // namespace

bool ObservationCodec::encode(CObservation& obs, const SensorFrame& ideal, const SensorFrame& d) {
  bool any_bound = false, any_delivered = false;
  std::vector<std::size_t> drop_measurements;
  for (std::size_t i : route(obs).bindings) {
    const Binding& b = labels_.bindings[i];
    if (b.ground_truth) continue;
    const auto k = static_cast<std::size_t>(b.id.index);
    switch (b.id.kind) {
      case SensorKind::Scanner:
        if (auto* s = dynamic_cast<CObservation2DRangeScan*>(&obs)) {
          any_bound = true;
          if (!d.scan.fresh) break;
          any_delivered = true;
          encodeScan(*s, sensors_.scanner, ideal.scan, d.scan);
        }
        break;
      case SensorKind::Rangefinder:
        if (auto* s = dynamic_cast<CObservationRange*>(&obs)) {
          const int m = measurementIndex(*s, b.channel);
          if (m < 0) break;
          any_bound = true;
          if (!d.ranges[k].fresh) {
            drop_measurements.push_back(static_cast<std::size_t>(m));
            break;
          }
          any_delivered = true;
          s->sensedData[static_cast<std::size_t>(m)].sensedDistance =
              d.ranges[k].echo ? static_cast<float>(d.ranges[k].range_m) : 0.0f;
        }
        break;
      case SensorKind::Radar:
      case SensorKind::Bumper:
        if (auto* s = dynamic_cast<CObservationRawDAQ*>(&obs)) {
          const std::size_t ch = static_cast<std::size_t>(b.channel.value_or(0));
          if (ch >= s->DIN.size()) break;
          any_bound = any_delivered = true;  // a digital input cannot be withheld alone
          s->DIN[ch] = b.id.kind == SensorKind::Radar ? d.radars[k].presence : d.bumpers[k].contact;
        }
        break;
      case SensorKind::Gps:
        if (auto* s = dynamic_cast<CObservationGPS*>(&obs); s != nullptr && s->hasMsgClass<gnss::Message_NMEA_GGA>()) {
          any_bound = true;
          if (!d.gps.fresh) break;
          any_delivered = true;
          auto& f = s->getMsgByClass<gnss::Message_NMEA_GGA>().fields;
          f.latitude_degrees = d.gps.latitude_deg;
          f.longitude_degrees = d.gps.longitude_deg;
          f.altitude_meters = d.gps.altitude_m;
          f.fix_quality = static_cast<std::uint8_t>(std::clamp(d.gps.fix_quality, 0, 8));
          f.satellitesUsed = static_cast<std::uint32_t>(std::max(d.gps.satellites, 0));
          f.HDOP = static_cast<float>(d.gps.hdop);
        }
        break;
      case SensorKind::Compass:
      case SensorKind::Imu:
        if (auto* s = dynamic_cast<CObservationIMU*>(&obs)) {
          const bool compass = b.id.kind == SensorKind::Compass;
          const TIMUDataIndex field = compass ? IMU_YAW : IMU_WZ;
          if (!s->has(field)) break;
          any_bound = true;
          if (!(compass ? d.compass.fresh : d.imu.fresh)) {
            s->dataIsPresent[field] = false;
            break;
          }
          any_delivered = true;
          s->set(field, compass ? d.compass.yaw_rad : d.imu.gyro_z_radps);
        }
        break;
      case SensorKind::Inclinometer:
      case SensorKind::Odometry:
        any_bound = any_delivered = true;  // no fault applies to these
        break;
    }
  }
  if (auto* s = dynamic_cast<CObservationRange*>(&obs); s != nullptr && !drop_measurements.empty()) {
    std::sort(drop_measurements.rbegin(), drop_measurements.rend());
    for (std::size_t m : drop_measurements) s->sensedData.erase(s->sensedData.begin() + static_cast<long>(m));
  }
  return !any_bound || any_delivered;
}

}  // namespace ibis::replay
