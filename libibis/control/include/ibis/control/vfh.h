#pragma once
/// Sub-behaviour 3: modified VFH+ on the raw scanner beams (docs/study.md#44-sub-behaviour-3-modified-vfh-on-the-101-beams), without a
/// certainty grid: each obstacle beam, as a body-frame point at distance d from the body origin
/// (d < d_max), adds m = max(0, a - b d^2) to every sector whose centre lies within
/// +-gamma = asin(min(1, r_rs / d)) of its direction (enlargement by robot radius + safety).
/// The polar histogram covers body directions [-span, +span] (the 100 deg field of view plus
/// what the enlargement spreads beyond it; sectors nothing reaches are free). A binary histogram
/// with hysteresis (blocked above threshold_high, free below threshold_low, else the previous
/// state: this object holds state) gives the free valleys; candidates are the centre of a narrow
/// valley, or in a wide one (> s_max) the directions s_max/2 inside each border (a border at the
/// span limit is not an obstacle edge and gets no offset) plus the target if it lies between them; the cost g = mu1 |c - target| + mu2 |c - heading| + mu3 |c - previous|
/// picks one.
///
/// Beams that meet the flat ground at their expected range (the scanner is tilted down) are not
/// obstacles (ScannerGeometry::isObstacle).
///
/// Output convention (ibis_controller.h): a steering correction omega_3 = K3 wrap(direction -
/// target) relative to the target (zero in the open, so c1 u_1 + c3 u_3 steers at the VFH
/// direction when K3 = K_psi / c3*), and a speed factor f_3 = (1 - min(h_ahead, h_m) / h_m),
/// times narrow_speed_factor in a narrow valley. When every sector is blocked: f_3 = 0 and
/// omega_3 = +-omega_max toward the target's side when it is more than one sector off the
/// heading, else toward the side with the lower polar density (turn in place).
/// Wheels: u_L3 = sigma V f_3 - omega_3 B/2, u_R3 = sigma V f_3 + omega_3 B/2.
#include <cstdint>
#include <utility>
#include <vector>

#include "ibis/control/controller.h"
#include "ibis/control/params.h"
#include "ibis/control/sensor_geometry.h"

namespace ibis::control {

struct VfhResult {
  bool blocked{false};       ///< no free valley
  bool narrow{false};        ///< chosen valley is narrow
  double target_rad{0.0};    ///< target clipped to the span (body frame)
  double direction_rad{0.0}; ///< chosen steering direction (body frame, positive left)
  double speed_factor{1.0};  ///< f_3 in [0, 1]
  double omega_radps{0.0};   ///< omega_3
  double density_ahead{0.0}; ///< polar density around the heading
  int valleys{0};
};

class Vfh {
 public:
  Vfh(const VfhParams& params, const ScannerSpec& scanner);

  /// Builds the histogram from the scan (ground returns removed) and chooses a direction.
  /// target_rad: body-frame target direction; yaw_rad: current heading (keeps the previous
  /// direction fixed in W while the robot turns). An empty scan counts as "nothing seen".
  const VfhResult& update(const ScanReading& scan, double target_rad, double yaw_rad);
  /// Same from body-frame obstacle points.
  const VfhResult& updatePoints(const Vec2* points_B, std::size_t n, double target_rad, double yaw_rad);
  /// Forgets the hysteresis state and the previous direction.
  void reset();

  [[nodiscard]] const VfhResult& result() const { return result_; }
  [[nodiscard]] int sectors() const { return static_cast<int>(primary_.size()); }
  [[nodiscard]] double sectorCentre(int k) const;
  /// Sector containing the direction (clamped to the span).
  [[nodiscard]] int sectorOf(double angle_rad) const;
  [[nodiscard]] const std::vector<double>& primary() const { return primary_; }
  [[nodiscard]] const std::vector<std::uint8_t>& binary() const { return binary_; }
  /// Binary histogram free at this direction (false outside the span).
  [[nodiscard]] bool isFree(double angle_rad) const;
  [[nodiscard]] const ScannerGeometry& geometry() const { return geometry_; }
  /// Obstacle points of the last update() (body frame).
  [[nodiscard]] const std::vector<Vec2>& points() const { return points_; }
  [[nodiscard]] const VfhParams& params() const { return params_; }

 private:
  void choose(double target_rad, double yaw_rad);

  VfhParams params_;
  ScannerGeometry geometry_;
  double r_rs_m_;
  std::vector<double> primary_;
  std::vector<std::uint8_t> binary_;
  std::vector<std::pair<int, int>> valleys_;
  std::vector<Vec2> points_;
  bool has_prev_{false};
  double prev_dir_W_rad_{0.0};
  VfhResult result_;
};

/// u_L3, u_R3 from a VFH result and the forward speed sigma V.
[[nodiscard]] WheelSpeeds vfhWheels(const VfhResult& r, double v_share_mps, double track_eff_m);

}  // namespace ibis::control
