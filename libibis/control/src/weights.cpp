#include "ibis/control/weights.h"

#include <algorithm>
#include <cmath>

namespace ibis::control {

double credibility(int n, const AlphaLaw& law) {
  IBIS_CHECK(n >= 0, "number of failed rangefinders must be >= 0");
  const double x = static_cast<double>(n);
  double a = 1.0;
  switch (law.kind) {
    case AlphaLaw::Kind::Power: a = 1.0 - std::pow(0.13 * x, 0.88); break;
    case AlphaLaw::Kind::Linear: a = 1.0 - 0.13 * x / 0.88; break;
    case AlphaLaw::Kind::PowerN: a = 1.0 - 0.13 * std::pow(x, 0.88); break;
    case AlphaLaw::Kind::Table:
      a = n < static_cast<int>(law.table.size()) ? law.table[static_cast<std::size_t>(n)] : 0.0;
      break;
  }
  return std::clamp(a, 0.0, 1.0);
}

std::array<double, 4> weights(const SensorHealth& health, const WeightSet& w, const AlphaLaw& law) {
  return {w.c1, w.c2, health.scanner_failed ? 0.0 : w.c3, credibility(health.failedRangefinders(), law) * w.c4};
}

std::array<double, 4> weights(const SensorHealth& health, const ControllerParams& p) {
  return weights(health, p.weights, p.alpha);
}

std::array<double, 4> weights(const SensorHealth& health, const ControllerParams& p, Behaviour b) {
  return weights(health, b == Behaviour::GoToGoalAvoid ? p.weights : p.follow.weights, p.alpha);
}

}  // namespace ibis::control
