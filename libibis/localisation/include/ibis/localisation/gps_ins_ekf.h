#pragma once
/// GPS/INS localisation of the position controller (docs/study.md#2-the-robot-and-its-sensors: "Kalman filter of GPS position
/// and inertial navigation"). An EKF on mrpt::bayes::CKalmanFilterCapable (kept out of this header)
/// with state x = [east_m, north_m, yaw_rad, gyro_bias_radps, odometry_scale, gyro_scale] in W (ENU of
/// the world's geodetic origin; true travel = encoder travel * (1 + odometry_scale), true turn =
/// gyro angle * (1 + gyro_scale) - bias * dt):
///   prediction  encoder translation increments (odometry), rotated by the IMU gyro minus the
///               estimated bias (the encoder heading is useless on a skid-steer: slip);
///   updates     GPS GGA lat/lon -> ENU (sensors::geodeticToEnu), antenna lever arm modelled;
///               tilt-compensated compass as z = [cos psi, sin psi] (no wrap-around).
/// Each sensor is used only when its reading is new (time stamp later than the last one used), at
/// its own rate.
/// Mode "ideal" bypasses the filter: the caller feeds ground truth through updateIdeal().
#include <memory>
#include <optional>
#include <string>

#include "ibis/core/geometry.h"
#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/localisation/gps_integrity.h"
#include "ibis/robot/platform.h"
#include "ibis/core/geodetic.h"

namespace ibis::io {
class Node;
}

namespace ibis::localisation {

enum class LocalisationMode { Ideal, Ekf };
const char* toString(LocalisationMode m);

/// Filter tuning. Unset optionals default to the robot file's sensor specs (resolved by the
/// localiser's constructor), so a robot with a noisier GPS is filtered accordingly.
struct LocalisationParams {
  LocalisationMode mode{LocalisationMode::Ekf};
  std::optional<double> gps_sigma_m;             ///< per horizontal axis; default GpsSpec::noise_std_m
  std::optional<double> compass_sigma_deg;       ///< default CompassSpec::noise_std_rad (in degrees here, as in the file)
  std::optional<double> gyro_noise_std_degps;    ///< per IMU sample; default ImuSpec::gyro_noise_std_radps (deg/s here)
  /// Encoder travel errors as random walks in distance (variance grows linearly with the metres
  /// travelled, so the tuning does not depend on the odometry rate). The systematic scale error
  /// is a state of its own (a random walk cannot stand for a constant bias: NEES).
  /// The defaults suit the simulated IBIS (whose encoders and gyro have no other random error
  /// than the gyro's white noise); raise them for a real robot (terrain, wheel slip).
  double odometry_along_std_m_per_sqrt_m{0.001};
  double odometry_cross_std_m_per_sqrt_m{0.001};
  double yaw_process_std_rad_per_sqrt_rad{0.001};  ///< extra heading noise per sqrt(radian turned)
  double gyro_bias_walk_radps_per_sqrt_s{1e-5};  ///< bias random walk
  double initial_position_std_m{0.1};
  double initial_yaw_std_rad{deg2rad(2.0)};
  double initial_gyro_bias_std_radps{deg2rad(0.2)};
  double initial_odometry_scale_std{0.02};        ///< encoder scale error prior (fraction)
  double odometry_scale_walk_per_sqrt_m{1e-4};    ///< its random walk per sqrt(metre)
  double initial_gyro_scale_std{0.01};            ///< gyro scale factor error prior (fraction)
  double gyro_scale_walk_per_sqrt_rad{1e-4};      ///< its random walk per sqrt(radian turned)
  /// Innovation gate on GPS fixes (squared Mahalanobis distance, 2 dof); 0 = accept every fix.
  double gps_gate_chi2{0.0};
  bool use_lever_arm{true};                      ///< model the GPS antenna offset (GpsSpec::antenna)
  GpsIntegrityParams integrity;                  ///< `integrity:` sub-map
};

/// Parses a `localisation:` map (strict: every key optional, unknown keys and out-of-range values
/// are ConfigErrors) through the field table of gps_ins_ekf.cpp; `ibis defaults --markdown` lists
/// its keys, units, ranges and defaults (docs/parameters.md#localisation).
[[nodiscard]] LocalisationParams parseLocalisationParams(const io::Node& node);
/// The reference tables of `localisation:` and its `integrity:` map (docs/parameters.md).
[[nodiscard]] std::string localisationMarkdown();

class GpsInsLocaliser {
 public:
  /// X_WB0: the start pose (known, as the robot is set down at the start). Throws ConfigError-free
  /// std::logic_error (IBIS_CHECK) on non-positive resolved sigmas.
  GpsInsLocaliser(const LocalisationParams& params, const SensorSuiteSpec& sensors,
                  const GeodeticOrigin& origin, const Pose2& X_WB0);
  ~GpsInsLocaliser();
  GpsInsLocaliser(GpsInsLocaliser&&) noexcept;
  GpsInsLocaliser& operator=(GpsInsLocaliser&&) noexcept;

  /// Consumes the new readings of one delivered frame. Call it with every frame the simulation
  /// delivers (every physics step) so no IMU sample is missed; calling it less often (e.g. at the
  /// control rate) works, with the latest gyro rate held over the gap and only the latest sample
  /// of each other sensor used. Mode ideal: only the speed is taken.
  void update(const SensorFrame& delivered, double t_s);
  /// Mode ideal: the estimate is the given ground truth (zero covariance).
  void updateIdeal(const robot::PlatformState& truth);

  [[nodiscard]] Pose2 estimate() const;
  /// Covariance of [x, y, yaw] (m^2, m rad, rad^2).
  [[nodiscard]] Eigen::Matrix3d covariance() const;
  /// Forward speed measured by the encoders (latest odometry reading).
  [[nodiscard]] double speed_mps() const;
  [[nodiscard]] double gyroBias_radps() const;
  /// Estimated encoder scale correction s (true travel = encoder travel * (1 + s)).
  [[nodiscard]] double odometryScale() const;
  /// Estimated gyro scale correction g (true turn = gyro turn * (1 + g) - bias * dt).
  [[nodiscard]] double gyroScale() const;
  [[nodiscard]] LocalisationMode mode() const;
  [[nodiscard]] const LocalisationParams& params() const;

  struct Counters {
    long predictions{0};
    long gps_updates{0};
    long gps_rejected{0};    ///< by the innovation gate
    long gps_invalid{0};     ///< fresh readings with fix_quality 0 (not used)
    long compass_updates{0};
  };
  [[nodiscard]] const Counters& counters() const;

  /// Verification: every prediction and update through MRPT's whole
  /// CKalmanFilterCapable::runOneKalmanIteration() instead of the filter's own prediction-only
  /// and observation-only stages (which skip the per-iteration debug formatting MRPT does at any
  /// log level). Both give the same estimates bit for bit; tests compare them.
  void useWholeMrptIterations(bool on);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ibis::localisation
