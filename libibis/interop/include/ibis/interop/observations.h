#pragma once
/// Conversions from ibis readings (core/readings.h) and sensor specs to stock MRPT observations,
/// for rawlogs that MRPT tools (RawLogViewer, rawlog-edit) can read. Only stock classes are used.
/// MRPT headers stay in the .cpp: include the MRPT header of the class you downcast to.
///
/// Conventions:
///  - timestamp = mrpt::Clock::fromDouble(kRawlogEpochUnix_s + t_s): simulation time 0 is
///    2024-01-01T00:00:00Z, so a log is the same bytes on every run (no wall clock).
///  - sensorLabel = the spec's name; sensorPose = CPose3D(x, y, z, yaw, pitch, roll) of the mount
///    (MRPT and MountPose share the ZYX convention and "positive pitch points x down").
#include <memory>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"

namespace mrpt::obs {
class CObservation;
}

namespace ibis::interop {

using ObservationPtr = std::shared_ptr<mrpt::obs::CObservation>;

/// Unix time (s) of simulation time t = 0: 2024-01-01T00:00:00Z.
constexpr double kRawlogEpochUnix_s = 1704067200.0;

/// CObservation2DRangeScan: aperture = fov, rightToLeft, one range per beam (invalid beams keep
/// the reading's range, i.e. range_max_m), maxRange, stdError = noise_std_m.
[[nodiscard]] ObservationPtr toScanObservation(const ScanReading& r, const ScannerSpec& spec);
/// One CObservationRange (label "rangefinders") for all rangefinders: TMeasurement k has
/// sensorID k, the k-th mount as sensorPose and sensedDistance (0 = no echo).
/// min/maxSensorDistance are the smallest range_min_m / largest range_max_m of the set.
[[nodiscard]] ObservationPtr toRangeObservation(const std::vector<RangeReading>& r,
                                                const std::vector<RangefinderSpec>& specs, double t_s);
/// CObservationGPS with a Message_NMEA_GGA (UTC time of day from t_s, epoch midnight).
[[nodiscard]] ObservationPtr toGpsObservation(const GpsReading& r, const GpsSpec& spec);
/// CObservationIMU with IMU_WZ, IMU_X_ACC, IMU_Y_ACC.
[[nodiscard]] ObservationPtr toImuObservation(const ImuReading& r, const ImuSpec& spec);
/// CObservationIMU with only IMU_YAW (the tilt-compensated compass heading, CCW from east).
[[nodiscard]] ObservationPtr toCompassObservation(const CompassReading& r, const CompassSpec& spec);
/// CObservationIMU with IMU_ROLL and IMU_PITCH.
[[nodiscard]] ObservationPtr toInclinometerObservation(const InclinometerReading& r, const InclinometerSpec& spec);
/// CObservationOdometry: encoder pose X_OB, hasVelocities with (v, 0, omega) in the body frame.
[[nodiscard]] ObservationPtr toOdometryObservation(const OdometryReading& r, const OdometrySpec& spec);
/// CObservationRawDAQ (label "radars"): DIN[k] = 1 when radar k reports presence, else 0.
[[nodiscard]] ObservationPtr toRadarObservation(const std::vector<RadarReading>& r,
                                                const std::vector<RadarSpec>& specs, double t_s);
/// CObservationRawDAQ (label "bumpers"): DIN[k] = 1 when bumper k is in contact, else 0.
[[nodiscard]] ObservationPtr toBumperObservation(const std::vector<BumperReading>& r,
                                                 const std::vector<BumperSpec>& specs, double t_s);
/// CObservationRobotPose (label "GT_POSE"): the ground-truth pose X_WB (z = 0, zero covariance).
[[nodiscard]] ObservationPtr toGroundTruthObservation(const Pose2& X_WB, double t_s);

}  // namespace ibis::interop
