#pragma once
/// Sensor readings as the hot loop sees them (plain structs, no allocation per step). The same
/// readings are converted to stock MRPT observations for logging (ibis/interop/observations.h).
/// `fresh` is true on the step where the sensor produced a new sample; `t_s` is that sample's time.
#include <cstdint>
#include <vector>

#include "ibis/core/geometry.h"

namespace ibis {

struct ScanReading {
  double t_s{-1.0};
  bool fresh{false};
  std::vector<double> range_m;   ///< one per beam, right to left; range_max_m when no return
  std::vector<std::uint8_t> valid;  ///< 0 = no return within range
};

struct RangeReading {
  double t_s{-1.0};
  bool fresh{false};
  double range_m{0.0};  ///< meaningful when echo
  bool echo{false};     ///< false: nothing within [range_min, range_max]
};

struct RadarReading {
  double t_s{-1.0};
  bool fresh{false};
  bool presence{false};
};

struct BumperReading {
  double t_s{-1.0};
  bool fresh{false};
  bool contact{false};
};

struct GpsReading {
  double t_s{-1.0};
  bool fresh{false};
  int fix_quality{1};  ///< NMEA GGA: 0 invalid, 1 GPS fix, 2 DGPS
  double latitude_deg{0.0};
  double longitude_deg{0.0};
  double altitude_m{0.0};  ///< ellipsoidal height
  int satellites{0};
  double hdop{0.0};
};

struct CompassReading {
  double t_s{-1.0};
  bool fresh{false};
  double yaw_rad{0.0};  ///< heading in W (counter-clockwise from east), tilt compensated
};

struct InclinometerReading {
  double t_s{-1.0};
  bool fresh{false};
  double roll_rad{0.0};
  double pitch_rad{0.0};
};

struct ImuReading {
  double t_s{-1.0};
  bool fresh{false};
  double gyro_z_radps{0.0};
  double accel_x_mps2{0.0};  ///< body frame, gravity removed
  double accel_y_mps2{0.0};
};

struct OdometryReading {
  double t_s{-1.0};
  bool fresh{false};
  Pose2 X_OB;  ///< encoder-integrated pose in the odometry frame O
  double v_mps{0.0};
  double omega_radps{0.0};
  double left_wheel_mps{0.0};
  double right_wheel_mps{0.0};
};

/// Everything the sensors deliver at one step.
struct SensorFrame {
  double t_s{0.0};
  ScanReading scan;
  std::vector<RangeReading> ranges;  ///< in SensorSuiteSpec::rangefinders order
  std::vector<RadarReading> radars;
  std::vector<BumperReading> bumpers;
  GpsReading gps;
  CompassReading compass;
  InclinometerReading inclinometer;
  ImuReading imu;
  OdometryReading odometry;
};

}  // namespace ibis
