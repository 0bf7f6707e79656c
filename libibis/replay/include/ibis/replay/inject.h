#pragma once
/// `ibis rawlog inject`: a copy of a rawlog with a fault schedule applied to the observations
/// bound to the robot's sensors (label_map.h). Every other entry (actions, unbound observations,
/// comments) is copied unchanged and in order; a bound observation keeps its class, label, time
/// stamp and geometry, only its values change (a recorded scan of another geometry: the recorded
/// beams of a changed model beam take its delivered value). A sample the schedule withholds
/// (off, intermittent, slow) is left out: from its sensory frame, or as an entry of an
/// observations-only log. The step records of an ibis log are rewritten to match. The output
/// keeps the input's compression and is written atomically. GPS offsets are applied in ENU about
/// `origin` (the log's first fix: logOrigin).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ibis/core/geodetic.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/faults/fault_spec.h"
#include "ibis/replay/label_map.h"

namespace ibis::replay {

struct InjectStats {
  std::size_t entries_in{0}, entries_out{0};
  std::size_t observations_changed{0};   ///< bound observations whose values differ
  std::size_t observations_withheld{0};  ///< left out (the sensor delivered nothing)
  std::string ledger_csv;                ///< the injector's onset/end events
  std::string read_message;              ///< why the read stopped early ("" when complete)
};

[[nodiscard]] InjectStats injectRawlog(const std::string& in_path, const SensorSuiteSpec& sensors,
                                       const LabelMap& labels, const std::vector<faults::FaultSpec>& faults,
                                       const GeodeticOrigin& origin, std::uint64_t seed, const std::string& out_path);

/// The geodetic origin GPS faults are applied about: the log's first fix (else the default).
[[nodiscard]] GeodeticOrigin logOrigin(const struct RecordedLog& log);

}  // namespace ibis::replay
