#pragma once
/// Descriptions of the IBIS sensors: what they are and where they sit on the body. Plain data,
/// shared by the simulator (which produces readings) and the controller (which knows the robot's
/// build, as the study's envelope filter does). Loaded from the robot file (experiments/robots/*.yaml).
#include <cmath>
#include <string>
#include <vector>

#include "ibis/core/geometry.h"

namespace ibis {

/// 2D laser scanner. Beam i (0 = rightmost) points at angle -fov/2 + i*fov/(beams-1) in the
/// sensor's tilted plane; the beam at angle phi (degrees, positive left) is called L_phi.
struct ScannerSpec {
  std::string name{"scanner"};
  MountPose mount{0.55, 0.0, 0.70, 0.0, deg2rad(4.0), 0.0};  ///< slightly tilted down
  int beams{101};
  double fov_rad{deg2rad(100.0)};
  double range_min_m{0.05};
  double range_max_m{80.0};
  double noise_std_m{0.01};
  double rate_hz{20.0};
  [[nodiscard]] double beamAngle(int i) const { return -0.5 * fov_rad + i * fov_rad / (beams - 1); }
  /// The point at `range_m` along beam i, in the body frame (the fan lies in the tilted plane).
  /// Its z is the height above the ground under the robot: a ground return has z ~ 0.
  [[nodiscard]] Vec3 beamPoint_B(int i, double range_m) const {
    const double a = beamAngle(i);
    return mount.position() + range_m * (mount.rotation() * Vec3(std::cos(a), std::sin(a), 0.0));
  }
};

/// Single-beam laser rangefinder; pitch_rad > 0 tilts it down, < 0 up.
struct RangefinderSpec {
  std::string name;
  MountPose mount;
  double range_min_m{0.5};
  double range_max_m{10.0};
  double noise_std_m{0.01};
  double rate_hz{20.0};
};

/// Radar presence sensor: binary "something within [range_min_m, range_max_m] inside the cone".
struct RadarSpec {
  std::string name;
  MountPose mount;
  double cone_half_angle_rad{deg2rad(15.0)};
  double range_min_m{2.0};
  double range_max_m{15.0};
  double rate_hz{10.0};
};

/// Tactile bumper: a strip of depth_m along the front or the rear face of the body.
struct BumperSpec {
  std::string name;
  bool front{true};
  double depth_m{0.05};
};

struct GpsSpec {
  std::string name{"gps"};
  double rate_hz{5.0};
  double noise_std_m{0.3};       ///< horizontal, per axis
  double noise_vertical_std_m{0.6};
  MountPose antenna;             ///< lever arm
  int satellites{9};
  double hdop{0.9};
};

struct CompassSpec {
  std::string name{"compass"};
  double rate_hz{10.0};
  double noise_std_rad{deg2rad(1.0)};
};

struct InclinometerSpec {
  std::string name{"inclinometer"};
  double rate_hz{10.0};
  double noise_std_rad{deg2rad(0.2)};
};

struct ImuSpec {
  std::string name{"imu"};
  double rate_hz{100.0};
  double gyro_noise_std_radps{deg2rad(0.1)};
  double gyro_bias_radps{deg2rad(0.05)};
  double accel_noise_std_mps2{0.05};
};

struct OdometrySpec {
  std::string name{"odometry"};
  double rate_hz{50.0};
};

/// A rectangle of the body frame's xy plane centred at (x_offset_m, 0), spanning [0, height_m]
/// above the ground: the robot's body for contact and clearance, or a bumper strip.
struct Footprint {
  double length_m{1.3};
  double width_m{0.85};
  double height_m{0.95};
  double x_offset_m{0.0};
  /// Distance from the body origin to the farthest corner: the radius of the smallest disc about
  /// the origin that holds the footprint (planners inflate obstacles by it; a turn of dyaw moves
  /// no footprint point farther than this times dyaw).
  [[nodiscard]] double cornerRadius_m() const { return std::hypot(0.5 * length_m + std::abs(x_offset_m), 0.5 * width_m); }
};

/// The robot's body: a box length x width x height on the ground, centred on the body origin,
/// its left and right wheels track_m apart. The one description of the robot's geometry, read
/// from the robot file's platform section and used by the platform model, the contact checks,
/// the sensors (bumper strips, envelope filter), the controller and the planners. The defaults
/// are the IBIS dimensions.
struct BodySpec {
  double length_m{1.3};
  double width_m{0.85};
  double height_m{0.95};
  double track_m{0.70};  ///< distance between the left and right wheel (track) centres
  [[nodiscard]] double halfLength_m() const { return 0.5 * length_m; }
  [[nodiscard]] double halfWidth_m() const { return 0.5 * width_m; }
  /// Radius of the smallest disc about the body origin that holds the footprint.
  [[nodiscard]] double halfDiagonal_m() const { return std::hypot(0.5 * length_m, 0.5 * width_m); }
  [[nodiscard]] Footprint footprint() const { return {length_m, width_m, height_m, 0.0}; }
};

struct SensorSuiteSpec {
  ScannerSpec scanner;
  std::vector<RangefinderSpec> rangefinders;
  std::vector<RadarSpec> radars;
  std::vector<BumperSpec> bumpers;
  GpsSpec gps;
  CompassSpec compass;
  InclinometerSpec inclinometer;
  ImuSpec imu;
  OdometrySpec odometry;
  BodySpec body;
};

}  // namespace ibis
