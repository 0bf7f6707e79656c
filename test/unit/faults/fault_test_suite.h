#pragma once
// A small sensor suite and hand-made ideal frames for the fault tests (written by hand,
// independent of experiments/robots/ibis.yaml).
#include <cmath>

#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/sensors/sensor_suite.h"
#include "ibis/world/world.h"

namespace ibis::test {

inline SensorSuiteSpec faultSuite() {
  SensorSuiteSpec s;
  s.scanner.name = "scanner";
  s.scanner.beams = 101;
  s.scanner.fov_rad = deg2rad(100.0);
  s.scanner.range_min_m = 0.05;
  s.scanner.range_max_m = 80.0;
  s.scanner.rate_hz = 20.0;
  RangefinderSpec fr;
  fr.name = "FR";
  fr.mount = MountPose{0.62, -0.30, 0.50, deg2rad(-25.0), deg2rad(8.0), 0.0};
  fr.range_min_m = 0.5;
  fr.range_max_m = 10.0;
  fr.rate_hz = 20.0;
  RangefinderSpec fc = fr;
  fc.name = "FC";
  fc.mount = MountPose{0.62, 0.0, 0.50, 0.0, deg2rad(6.0), 0.0};
  s.rangefinders = {fr, fc};
  RadarSpec radar;
  radar.name = "radar_front";
  s.radars = {radar};
  BumperSpec bumper;
  bumper.name = "bumper_front";
  s.bumpers = {bumper};
  s.gps.name = "gps";
  s.gps.rate_hz = 5.0;
  s.compass.name = "compass";
  s.imu.name = "imu";
  return s;
}

constexpr int kFR = 0, kFC = 1;

/// Value of beam i of the ideal scan at time t (distinct per beam, changing with time).
inline double beamRange(int i, double t) { return 5.0 + 0.01 * i + std::sin(0.3 * t); }
/// Ideal FR / FC ranges at time t (bounded, so long runs stay within range).
inline double frRange(double t) { return 3.0 + 0.5 * std::sin(0.2 * t); }
inline double fcRange(double t) { return 4.5 - 0.4 * std::sin(0.1 * t); }
/// Ideal GPS antenna position (ENU, m) at time t.
inline Vec3 gpsEnu(double t) { return Vec3(10.0 + 0.5 * t, 20.0, 1.0); }

/// An ideal frame at t in which every sensor has a fresh sample (all at the same instant).
inline SensorFrame idealFrame(const SensorSuiteSpec& s, const GeodeticOrigin& o, double t) {
  SensorFrame f;
  f.t_s = t;
  f.scan.t_s = t;
  f.scan.fresh = true;
  f.scan.range_m.resize(static_cast<std::size_t>(s.scanner.beams));
  f.scan.valid.assign(static_cast<std::size_t>(s.scanner.beams), 1);
  for (int i = 0; i < s.scanner.beams; ++i) f.scan.range_m[static_cast<std::size_t>(i)] = beamRange(i, t);
  f.ranges.resize(2);
  f.ranges[kFR] = RangeReading{t, true, frRange(t), true};
  f.ranges[kFC] = RangeReading{t, true, fcRange(t), true};
  f.radars = {RadarReading{t, true, false}};
  f.bumpers = {BumperReading{t, true, t >= 3.0}};
  f.gps.t_s = t;
  f.gps.fresh = true;
  f.gps.fix_quality = 1;
  f.gps.satellites = 9;
  f.gps.hdop = 0.9;
  sensors::enuToGeodetic(o, gpsEnu(t), f.gps.latitude_deg, f.gps.longitude_deg, f.gps.altitude_m);
  f.compass = CompassReading{t, true, 0.3 + 0.01 * t};
  f.imu.t_s = t;
  f.imu.fresh = true;
  f.imu.gyro_z_radps = 0.1;
  return f;
}

}  // namespace ibis::test
