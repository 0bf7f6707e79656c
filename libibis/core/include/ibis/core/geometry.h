#pragma once
/// Planar and spatial geometry helpers. SI units; angles in radians, normalised to (-pi, pi].
/// Frames (monogram notation, see README "Conventions"): W world (x east, y north, z up),
/// B robot body (x forward, y left, z up), S sensor mount. X_AB is the pose of B in A.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace ibis {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg2rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad2deg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a_rad) {
  a_rad = std::fmod(a_rad + kPi, 2.0 * kPi);
  if (a_rad <= 0.0) a_rad += 2.0 * kPi;
  return a_rad - kPi;
}

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// SE(2) pose: position (x_m, y_m) and heading yaw_rad.
struct Pose2 {
  double x_m{0.0};
  double y_m{0.0};
  double yaw_rad{0.0};

  [[nodiscard]] Vec2 position() const { return {x_m, y_m}; }
  /// this * other (X_AB * X_BC = X_AC).
  [[nodiscard]] Pose2 operator*(const Pose2& X_BC) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {x_m + c * X_BC.x_m - s * X_BC.y_m, y_m + s * X_BC.x_m + c * X_BC.y_m,
            wrapAngle(yaw_rad + X_BC.yaw_rad)};
  }
  /// Maps a point expressed in this pose's child frame into the parent frame.
  [[nodiscard]] Vec2 transformPoint(const Vec2& p_B) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {x_m + c * p_B.x() - s * p_B.y(), y_m + s * p_B.x() + c * p_B.y()};
  }
  /// Maps a parent-frame point into this pose's child frame.
  [[nodiscard]] Vec2 inverseTransformPoint(const Vec2& p_W) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    const double dx = p_W.x() - x_m, dy = p_W.y() - y_m;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  [[nodiscard]] Pose2 inverse() const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {-c * x_m - s * y_m, s * x_m - c * y_m, wrapAngle(-yaw_rad)};
  }
};

/// Mounting pose of a sensor on the body: position p_BS and yaw/pitch/roll (ZYX, intrinsic).
/// Positive pitch_rad points the sensor's x axis DOWN (as MRPT's CPose3D pitch).
struct MountPose {
  double x_m{0.0}, y_m{0.0}, z_m{0.0};
  double yaw_rad{0.0}, pitch_rad{0.0}, roll_rad{0.0};

  /// Rotation R_BS of the mount (columns: sensor axes expressed in B).
  [[nodiscard]] Eigen::Matrix3d rotation() const {
    return (Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Vec3::UnitY()) *
            Eigen::AngleAxisd(roll_rad, Vec3::UnitX()))
        .toRotationMatrix();
  }
  [[nodiscard]] Vec3 position() const { return {x_m, y_m, z_m}; }
};

/// A ray in the world frame: origin and unit direction.
struct Ray3 {
  Vec3 origin_W;
  Vec3 dir_W;  ///< unit length
};

/// World-frame origin and rotation of a body-mounted sensor for a planar robot pose X_WB
/// (the robot stays on flat ground: roll = pitch = 0 for the body).
inline Eigen::Isometry3d sensorPoseInWorld(const Pose2& X_WB, const MountPose& X_BS) {
  Eigen::Isometry3d X_WB3 = Eigen::Isometry3d::Identity();
  X_WB3.linear() = Eigen::AngleAxisd(X_WB.yaw_rad, Vec3::UnitZ()).toRotationMatrix();
  X_WB3.translation() = Vec3(X_WB.x_m, X_WB.y_m, 0.0);
  Eigen::Isometry3d X_BS3 = Eigen::Isometry3d::Identity();
  X_BS3.linear() = X_BS.rotation();
  X_BS3.translation() = X_BS.position();
  return X_WB3 * X_BS3;
}

}  // namespace ibis
