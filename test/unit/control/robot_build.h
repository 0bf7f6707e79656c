#pragma once
// A realistic IBIS sensor build for the control tests, written by hand (independent of
// experiments/robots/ibis.yaml): scanner at z 0.70 tilted 4 deg down, seven rangefinders.
#include <cmath>

#include "ibis/core/sensor_specs.h"

namespace ibis::test {

inline RangefinderSpec rangefinder(const char* name, double x, double y, double z, double yaw_deg, double pitch_deg) {
  RangefinderSpec r;
  r.name = name;
  r.mount = MountPose{x, y, z, deg2rad(yaw_deg), deg2rad(pitch_deg), 0.0};
  return r;
}

inline SensorSuiteSpec ibisBuild() {
  SensorSuiteSpec s;
  s.scanner.mount = MountPose{0.55, 0.0, 0.70, 0.0, deg2rad(4.0), 0.0};
  s.scanner.beams = 101;
  s.scanner.fov_rad = deg2rad(100.0);
  s.scanner.range_min_m = 0.05;
  s.scanner.range_max_m = 80.0;
  s.rangefinders = {
      rangefinder("FL", 0.62, 0.30, 0.50, 25.0, 7.0),  rangefinder("FC", 0.62, 0.0, 0.50, 0.0, 7.0),
      rangefinder("FR", 0.62, -0.30, 0.50, -25.0, 7.0), rangefinder("FU", 0.62, 0.0, 0.55, 0.0, -20.0),
      rangefinder("SL", 0.0, 0.42, 0.50, 80.0, 7.0),    rangefinder("SR", 0.0, -0.42, 0.50, -80.0, 7.0),
      rangefinder("B", -0.62, 0.0, 0.50, 180.0, 7.0),
  };
  BumperSpec front;
  front.name = "bumper_front";
  BumperSpec rear;
  rear.name = "bumper_rear";
  rear.front = false;
  s.bumpers = {front, rear};
  return s;
}

enum RangefinderIndex { kFL = 0, kFC, kFR, kFU, kSL, kSR, kB };

/// Flat-ground range of a unit at height h tilted delta down: h / sin(delta) (docs/study.md#45-sub-behaviour-4-braitenberg-map-of-the-rangefinders).
inline double groundRange(double h_m, double delta_deg) { return h_m / std::sin(deg2rad(delta_deg)); }

}  // namespace ibis::test
