#include "ibis/core/sensor_registry.h"

#include "ibis/core/error.h"

namespace ibis {

const char* toString(SensorKind k) {
  switch (k) {
    case SensorKind::Scanner: return "scanner";
    case SensorKind::Rangefinder: return "rangefinder";
    case SensorKind::Radar: return "radar";
    case SensorKind::Bumper: return "bumper";
    case SensorKind::Gps: return "gps";
    case SensorKind::Compass: return "compass";
    case SensorKind::Inclinometer: return "inclinometer";
    case SensorKind::Imu: return "imu";
    case SensorKind::Odometry: return "odometry";
  }
  return "?";
}

std::optional<SensorKind> sensorKindFromString(std::string_view name) {
  for (SensorKind k : kSensorKinds)
    if (name == toString(k)) return k;
  return std::nullopt;
}

SensorRegistry::SensorRegistry(const SensorSuiteSpec& s) {
  auto add = [this](SensorKind k, int index, const std::string& name, double rate_hz, const MountPose* mount) {
    const auto slot = static_cast<std::size_t>(k);
    if (count_[slot] == 0) first_[slot] = static_cast<int>(all_.size());
    ++count_[slot];
    all_.push_back({{k, index}, name, rate_hz, mount});
  };
  add(SensorKind::Scanner, 0, s.scanner.name, s.scanner.rate_hz, &s.scanner.mount);
  for (std::size_t i = 0; i < s.rangefinders.size(); ++i)
    add(SensorKind::Rangefinder, static_cast<int>(i), s.rangefinders[i].name, s.rangefinders[i].rate_hz,
        &s.rangefinders[i].mount);
  for (std::size_t i = 0; i < s.radars.size(); ++i)
    add(SensorKind::Radar, static_cast<int>(i), s.radars[i].name, s.radars[i].rate_hz, &s.radars[i].mount);
  for (std::size_t i = 0; i < s.bumpers.size(); ++i) add(SensorKind::Bumper, static_cast<int>(i), s.bumpers[i].name, 0.0, nullptr);
  add(SensorKind::Gps, 0, s.gps.name, s.gps.rate_hz, &s.gps.antenna);
  add(SensorKind::Compass, 0, s.compass.name, s.compass.rate_hz, nullptr);
  add(SensorKind::Inclinometer, 0, s.inclinometer.name, s.inclinometer.rate_hz, nullptr);
  add(SensorKind::Imu, 0, s.imu.name, s.imu.rate_hz, nullptr);
  add(SensorKind::Odometry, 0, s.odometry.name, s.odometry.rate_hz, nullptr);
}

const SensorInfo* SensorRegistry::find(std::string_view name) const {
  for (const SensorInfo& s : all_)
    if (s.name == name) return &s;
  return nullptr;
}

const SensorInfo& SensorRegistry::at(SensorId id) const {
  const auto slot = static_cast<std::size_t>(id.kind);
  IBIS_CHECK(id.index >= 0 && id.index < count_[slot], "no such sensor in the registry");
  return all_[static_cast<std::size_t>(first_[slot] + id.index)];
}

std::vector<SensorInfo> SensorRegistry::ofKind(SensorKind k) const {
  const auto slot = static_cast<std::size_t>(k);
  if (count_[slot] == 0) return {};
  return {all_.begin() + first_[slot], all_.begin() + first_[slot] + count_[slot]};
}

int SensorRegistry::count(SensorKind k) const { return count_[static_cast<std::size_t>(k)]; }

std::string SensorRegistry::namesList(bool (*keep)(SensorKind)) const {
  std::string out;
  for (const SensorInfo& s : all_)
    if (keep == nullptr || keep(s.id.kind)) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

}  // namespace ibis
