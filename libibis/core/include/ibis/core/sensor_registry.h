#pragma once
/// The sensors of a robot, by kind, index and name: the one place that knows which kinds of
/// sensor there are. Loaders, the fault vocabulary and injector, sweeps, drive summaries, time
/// series and rawlog writers enumerate sensors through it, so adding a kind (or a sensor to a
/// robot file) is one change here, not one per module.
///
///   const SensorRegistry reg(robot.sensors);
///   const SensorInfo* s = reg.find("FR");          // {Rangefinder, 2}, "FR", 20 Hz
///   for (const SensorInfo& r : reg.ofKind(SensorKind::Rangefinder)) ...
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ibis/core/sensor_specs.h"

namespace ibis {

enum class SensorKind { Scanner, Rangefinder, Radar, Bumper, Gps, Compass, Inclinometer, Imu, Odometry };
/// Every kind, in registry order.
inline constexpr std::array<SensorKind, 9> kSensorKinds{
    SensorKind::Scanner, SensorKind::Rangefinder,  SensorKind::Radar, SensorKind::Bumper,  SensorKind::Gps,
    SensorKind::Compass, SensorKind::Inclinometer, SensorKind::Imu,   SensorKind::Odometry};
/// "scanner", "rangefinder", "radar", "bumper", "gps", "compass", "inclinometer", "imu", "odometry".
[[nodiscard]] const char* toString(SensorKind k);
[[nodiscard]] std::optional<SensorKind> sensorKindFromString(std::string_view name);
/// The environmental sensors: what the study's failure analysis is about (scanner, rangefinders, radars).
[[nodiscard]] constexpr bool isEnvironmental(SensorKind k) {
  return k == SensorKind::Scanner || k == SensorKind::Rangefinder || k == SensorKind::Radar;
}

/// A sensor of a robot: its kind and its index among the sensors of that kind (robot-file order).
struct SensorId {
  SensorKind kind{SensorKind::Scanner};
  int index{0};
  friend bool operator==(const SensorId& a, const SensorId& b) { return a.kind == b.kind && a.index == b.index; }
  friend bool operator!=(const SensorId& a, const SensorId& b) { return !(a == b); }
};

struct SensorInfo {
  SensorId id;
  std::string name;
  double rate_hz{0.0};  ///< 0: sampled every simulation step (bumpers)
  const MountPose* mount{nullptr};  ///< nullptr for sensors without a mount (bumpers, compass, imu, ...)
};

class SensorRegistry {
 public:
  /// `suite` must outlive the registry (SensorInfo::mount points into it).
  explicit SensorRegistry(const SensorSuiteSpec& suite);

  /// Every sensor, in kSensorKinds order: the scanner, the rangefinders, radars and bumpers in
  /// robot-file order, then the GPS, compass, inclinometer, IMU and odometry.
  [[nodiscard]] const std::vector<SensorInfo>& all() const { return all_; }
  [[nodiscard]] const SensorInfo* find(std::string_view name) const;
  [[nodiscard]] const SensorInfo& at(SensorId id) const;
  [[nodiscard]] const std::string& name(SensorId id) const { return at(id).name; }
  /// The sensors of one kind, in index order.
  [[nodiscard]] std::vector<SensorInfo> ofKind(SensorKind k) const;
  [[nodiscard]] int count(SensorKind k) const;
  /// Names of all sensors (optionally only those for which keep(kind) holds), comma separated.
  [[nodiscard]] std::string namesList(bool (*keep)(SensorKind) = nullptr) const;

 private:
  std::vector<SensorInfo> all_;
  std::array<int, kSensorKinds.size()> first_{};  ///< index into all_ of each kind's first sensor
  std::array<int, kSensorKinds.size()> count_{};
};

}  // namespace ibis
