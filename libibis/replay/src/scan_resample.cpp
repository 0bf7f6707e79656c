#include "ibis/replay/scan_resample.h"

#include <cmath>

namespace ibis::replay {
namespace {

constexpr double kTieEps = 1e-9;  ///< boundary ties break the same way despite rounding

/// Angle of recorded beam j in the model's frame.
double recordedAngle(const RecordedScan& in, std::size_t j, double offset_rad) {
  const std::size_t n = in.range_m.size();
  if (n < 2) return offset_rad;
  const double a = -0.5 * in.aperture_rad + static_cast<double>(j) * in.aperture_rad / static_cast<double>(n - 1);
  return offset_rad + (in.right_to_left ? a : -a);
}

bool usable(const RecordedScan& in, std::size_t j, const ScannerSpec& model) {
  return in.valid[j] != 0 && std::isfinite(in.range_m[j]) && in.range_m[j] <= model.range_max_m;
}

bool sameGeometry(const RecordedScan& in, const ScannerSpec& model, double offset) {
  return in.range_m.size() == static_cast<std::size_t>(model.beams) && in.right_to_left &&
         std::abs(in.aperture_rad - model.fov_rad) < 1e-6 && std::abs(offset) < 1e-9;
}

double modelStep(const ScannerSpec& model) {
  return model.beams > 1 ? model.fov_rad / static_cast<double>(model.beams - 1) : model.fov_rad;
}

/// The model beam recorded beam j falls in, or -1.
int binOf(const RecordedScan& in, std::size_t j, const ScannerSpec& model, double offset) {
  const double x = (recordedAngle(in, j, offset) + 0.5 * model.fov_rad) / modelStep(model);
  const double k = std::floor(x + 0.5 + kTieEps);
  return k < 0.0 || k >= static_cast<double>(model.beams) ? -1 : static_cast<int>(k);
}

}  // namespace

std::vector<int> recordedBeamBins(const RecordedScan& in, const ScannerSpec& model) {
  const double offset = wrapAngle(in.yaw_B_rad - model.mount.yaw_rad);
  std::vector<int> bins(in.range_m.size());
  for (std::size_t j = 0; j < bins.size(); ++j)
    bins[j] = sameGeometry(in, model, offset) ? static_cast<int>(j) : binOf(in, j, model, offset);
  return bins;
}

int resampleScan(const RecordedScan& in, const ScannerSpec& model, ScanReading& out) {
  const auto beams = static_cast<std::size_t>(model.beams);
  out.range_m.assign(beams, model.range_max_m);
  out.valid.assign(beams, 0);
  const std::size_t n = in.range_m.size();
  const double offset = wrapAngle(in.yaw_B_rad - model.mount.yaw_rad);
  if (sameGeometry(in, model, offset)) {
    for (std::size_t k = 0; k < beams; ++k) {
      if (!usable(in, k, model)) continue;
      out.range_m[k] = in.range_m[k];
      out.valid[k] = 1;
    }
    return model.beams;
  }
  const double step = modelStep(model);
  std::vector<std::uint8_t> covered(beams, 0);
  for (std::size_t j = 0; j < n; ++j) {
    const int k = binOf(in, j, model, offset);
    if (k < 0) continue;
    const auto kb = static_cast<std::size_t>(k);
    covered[kb] = 1;
    if (!usable(in, j, model)) continue;
    if (!out.valid[kb] || in.range_m[j] < out.range_m[kb]) {
      out.range_m[kb] = in.range_m[j];
      out.valid[kb] = 1;
    }
  }
  int count = 0;
  const double rec_step = n > 1 ? in.aperture_rad / static_cast<double>(n - 1) : 0.0;
  for (std::size_t k = 0; k < beams; ++k) {
    if (covered[k]) {
      ++count;
      continue;
    }
    if (n < 2) continue;
    const double a = -0.5 * model.fov_rad + static_cast<double>(k) * step - offset;  // in the recording's frame
    const double u = ((in.right_to_left ? a : -a) + 0.5 * in.aperture_rad) / rec_step;
    const double j = std::floor(u + 0.5 + kTieEps);
    if (j < 0.0 || j >= static_cast<double>(n) || std::abs(u - j) > 0.5 + kTieEps) continue;
    ++count;
    const auto jb = static_cast<std::size_t>(j);
    if (!usable(in, jb, model)) continue;
    out.range_m[k] = in.range_m[jb];
    out.valid[k] = 1;
  }
  return count;
}

}  // namespace ibis::replay
