#pragma once
// MRPT observations <-> robot sensor updates under a label map (private to the replay module).
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ibis/core/sensor_registry.h"
#include "ibis/replay/label_map.h"
#include "ibis/replay/recorded_log.h"

namespace ibis::replay {

/// Values a step record carries in full precision for an observation (RawlogWriter's layout):
/// a scan's ranges, a CObservationRange's distances, an odometry pose (x, y, yaw); else none.
std::size_t payloadSize(const mrpt::obs::CObservation& o);

/// Unix time of an MRPT time stamp; nullopt for INVALID_TIMESTAMP.
std::optional<double> unixTime(const mrpt::Clock::time_point& t);

/// What the label map does with one (class, label) pair, worked out once per pair.
struct Route {
  const void* class_id{nullptr};
  std::string label, class_name;  ///< class without namespace
  std::string key;                ///< "class 'label'"
  std::vector<std::size_t> bindings;  ///< into LabelMap::bindings
  bool used_class{false};         ///< some binding takes this class
  long seen{0}, skipped{0}, unmatched{0};  ///< counters kept by the caller
};

class ObservationCodec {
 public:
  ObservationCodec(const SensorSuiteSpec& sensors, const LabelMap& labels);
  /// The route of an observation (cached: a log has few distinct class/label pairs).
  Route& route(const mrpt::obs::CObservation& obs);
  [[nodiscard]] const std::vector<std::unique_ptr<Route>>& routes() const { return routes_; }

  /// Whether any binding takes observations of this class.
  [[nodiscard]] bool usesClass(const std::string& class_name) const;
  /// Appends the updates `obs` makes at time t_s (relative); sets `truth` for a ground-truth
  /// observation. Returns the number of bindings that took it.
  int decode(const mrpt::obs::CObservation& obs, double t_s, std::vector<Update>& out, std::optional<Pose2>& truth);
  /// Odometry from a sensory-frame log's movement action (the running sum of its increments).
  int decodeAction(const mrpt::obs::CActionRobotMovement2D& action, double t_s, std::vector<Update>& out);
  /// Writes the delivered readings of the sensors bound to `obs` into it (rawlog inject).
  /// Returns false when every bound sensor withheld its sample (the observation is dropped).
  bool encode(mrpt::obs::CObservation& obs, const SensorFrame& ideal, const SensorFrame& delivered);
  /// Model beams covered by the last decoded scan.
  [[nodiscard]] int lastScanCovered() const { return last_scan_covered_; }
  [[nodiscard]] int lastScanBeams() const { return last_scan_beams_; }
  [[nodiscard]] const SensorRegistry& registry() const { return registry_; }

 private:
  bool matches(const Binding& b, const std::string& class_name, const std::string& label) const;
  std::vector<std::unique_ptr<Route>> routes_;
  bool decodeOne(const Binding& b, const mrpt::obs::CObservation& obs, double t_s, std::vector<Update>& out);
  OdometryReading odometryFrom(const Pose2& X_OB, double t_s, std::optional<std::pair<double, double>> v_omega);

  const SensorSuiteSpec& sensors_;
  SensorRegistry registry_;
  LabelMap labels_;
  int last_scan_covered_{0}, last_scan_beams_{0};
  std::optional<OdometryReading> last_odometry_;
  Pose2 action_odometry_;  ///< running sum of CActionRobotMovement2D increments
};

}  // namespace ibis::replay
