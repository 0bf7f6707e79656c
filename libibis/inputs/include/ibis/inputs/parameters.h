#pragma once
/// The parameter reference (docs/parameters.md), generated from the field tables of every
/// parameter set: `ibis defaults --markdown` prints it; a test checks the checked-in page.
#include <string>

namespace ibis::inputs {

[[nodiscard]] std::string parameterReference();

}  // namespace ibis::inputs
