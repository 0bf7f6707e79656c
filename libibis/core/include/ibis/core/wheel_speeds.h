#pragma once
/// Left and right wheel (track) surface speeds: what a controller commands, what an operator
/// sends, what the platform's wheels do. One type for all of them.
namespace ibis {

struct WheelSpeeds {
  double left_mps{0.0};
  double right_mps{0.0};
};

}  // namespace ibis
