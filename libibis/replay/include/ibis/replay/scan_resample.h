#pragma once
/// A recorded 2D scan of any geometry onto the robot's scanner model (ScannerSpec: beams evenly
/// over fov, beam 0 rightmost). Angles are compared in the body frame (the recorded sensor's yaw
/// against the model's mount yaw); ranges are kept as measured.
///  - Same geometry (beam count, aperture, direction, yaw): copied beam for beam.
///  - Otherwise each recorded beam falls in the model beam nearest in angle (a beam on a boundary
///    goes to the left one); a model beam takes the shortest valid range of its recorded beams
///    (no valid one: no return). A model beam that no recorded beam falls in takes the nearest
///    recorded beam when that is within half a recorded spacing (a sparser recording), else it is
///    not covered: no return.
/// A valid range beyond the model's range_max_m is no return.
#include <cstdint>
#include <vector>

#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"

namespace ibis::replay {

struct RecordedScan {
  std::vector<double> range_m;
  std::vector<std::uint8_t> valid;
  double aperture_rad{0.0};
  bool right_to_left{true};
  double yaw_B_rad{0.0};  ///< sensor yaw in the body frame (sensorPose)
};

/// Fills out.range_m / out.valid (sized to the model; t_s and fresh untouched). Returns the
/// number of model beams covered by the recorded field of view.
int resampleScan(const RecordedScan& in, const ScannerSpec& model, ScanReading& out);

/// For each recorded beam, the model beam it falls in (-1: outside the model's field of view).
[[nodiscard]] std::vector<int> recordedBeamBins(const RecordedScan& in, const ScannerSpec& model);

}  // namespace ibis::replay
