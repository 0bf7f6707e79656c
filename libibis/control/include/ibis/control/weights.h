#pragma once
/// Weights of the sub-behaviours and their failure handling (docs/study.md#46-weights-and-the-credibility-coefficient-αn, Eq. 2-4):
///   c1 = c1*, c2 = c2*, c3 = 0 if the scanner has failed else c3*, c4 = alpha(n) c4*,
/// n = number of failed rangefinders. Not renormalised: a failure lowers c3 + c4 below 1 and so
/// the robot's speed (the study's design choice).
#include <array>

#include "ibis/control/controller.h"
#include "ibis/control/params.h"

namespace ibis::control {

/// alpha(n), clipped to [0, 1]. n >= 0.
[[nodiscard]] double credibility(int n, const AlphaLaw& law);

/// c1..c4 of the weight set `nominal` under `health`.
[[nodiscard]] std::array<double, 4> weights(const SensorHealth& health, const WeightSet& nominal,
                                            const AlphaLaw& law);
/// c1..c4 of "go to goal and avoid obstacles" (params.weights).
[[nodiscard]] std::array<double, 4> weights(const SensorHealth& health, const ControllerParams& params);
/// c1..c4 of the given composite behaviour (follow behaviours use params.follow.weights).
[[nodiscard]] std::array<double, 4> weights(const SensorHealth& health, const ControllerParams& params,
                                            Behaviour behaviour);

}  // namespace ibis::control
