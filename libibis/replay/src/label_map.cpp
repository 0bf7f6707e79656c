#include "ibis/replay/label_map.h"

#include "ibis/io/yaml.h"

namespace ibis::replay {
namespace {

const std::vector<std::string> kGroundTruthClasses{"CObservationRobotPose"};

bool contains(const std::vector<std::string>& v, const std::string& s) {
  for (const auto& x : v)
    if (x == s) return true;
  return false;
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
  return out;
}

/// One `bindings:` entry; `registry` null: structure only (classes of any kind accepted).
Binding parseBinding(const io::Node& n, const std::string& name, const SensorRegistry* registry) {
  n.expectMap();
  n.allowKeys({"label", "class", "sensor_id"});
  Binding b;
  b.sensor = name;
  b.where = n.where();
  b.ground_truth = name == kGroundTruth;
  const std::vector<std::string>* classes = b.ground_truth ? &kGroundTruthClasses : nullptr;
  if (!b.ground_truth && registry != nullptr) {
    const SensorInfo* s = registry->find(name);
    if (s == nullptr)
      n.fail("unknown sensor '" + name + "'; the robot has: " + registry->namesList() + " (and " + kGroundTruth + ")");
    b.id = s->id;
    classes = &classesOf(s->id.kind);
  }
  b.label = n.getString("label", "");
  if (b.label.empty() && !n.has("class")) n.fail("give a label, a class or both");
  if (classes != nullptr) {
    b.class_name = n.getString("class", classes->front());
    if (!contains(*classes, b.class_name))
      n.at("class").fail("class '" + b.class_name + "' cannot feed this sensor; expected one of: " + joined(*classes));
  } else {
    b.class_name = n.getString("class", "");
  }
  if (n.has("sensor_id")) b.channel = static_cast<int>(n.getInt("sensor_id", 0, 0, 65535));
  return b;
}

LabelMap parseMap(const io::Node& root, const SensorRegistry* registry) {
  root.expectMap();
  root.allowKeys({"robot", "bindings"});
  const io::Node list = root.at("bindings");
  list.expectMap();
  LabelMap m;
  m.source = root.file();
  for (const std::string& name : list.keys()) m.bindings.push_back(parseBinding(list.at(name), name, registry));
  if (m.bindings.empty()) list.fail("binds no sensor");
  return m;
}

}  // namespace

const std::vector<std::string>& classesOf(SensorKind kind) {
  static const std::vector<std::string> scan{"CObservation2DRangeScan"}, range{"CObservationRange"},
      daq{"CObservationRawDAQ"}, gps{"CObservationGPS"}, imu{"CObservationIMU"},
      odo{"CObservationOdometry", "CActionRobotMovement2D"};
  switch (kind) {
    case SensorKind::Scanner: return scan;
    case SensorKind::Rangefinder: return range;
    case SensorKind::Radar:
    case SensorKind::Bumper: return daq;
    case SensorKind::Gps: return gps;
    case SensorKind::Compass:
    case SensorKind::Inclinometer:
    case SensorKind::Imu: return imu;
    case SensorKind::Odometry: return odo;
  }
  return scan;
}

LabelMap defaultLabelMap(const SensorSuiteSpec& sensors) {
  LabelMap m;
  m.source = "ibis labels";
  const SensorRegistry reg(sensors);
  for (const SensorInfo& s : reg.all()) {
    Binding b;
    b.sensor = s.name;
    b.id = s.id;
    b.class_name = classesOf(s.id.kind).front();
    b.label = s.name;
    // RawlogWriter groups these in one observation each, indexed by the sensor's position.
    if (s.id.kind == SensorKind::Rangefinder) b.label = "rangefinders";
    if (s.id.kind == SensorKind::Radar) b.label = "radars";
    if (s.id.kind == SensorKind::Bumper) b.label = "bumpers";
    if (b.label != s.name) b.channel = s.id.index;
    m.bindings.push_back(b);
  }
  Binding gt;
  gt.sensor = kGroundTruth;
  gt.ground_truth = true;
  gt.label = "GT_POSE";
  gt.class_name = kGroundTruthClasses.front();
  m.bindings.push_back(gt);
  return m;
}

LabelMap loadLabelMap(const std::string& path, const SensorSuiteSpec& sensors) {
  const SensorRegistry reg(sensors);
  return parseMap(io::Node::loadFile(path), &reg);
}

std::size_t checkLabelMapSyntax(const std::string& path) {
  return parseMap(io::Node::loadFile(path), nullptr).bindings.size();
}

}  // namespace ibis::replay
