#pragma once
/// The data ibis ships (maps/, experiments/), found independently of the current directory, for
/// the defaults that name a shipped file (the robot file of `ibis plan`/`drive`, the MRPT navigator
/// .ini of the mrpt_reactive baseline).
#include <string>

namespace ibis {

/// `relative_path` (e.g. "experiments/robots/ibis.yaml") inside the first of: $IBIS_DATA_DIR; the
/// installation's share/ibis beside the running executable (bin/../share/ibis); the source tree
/// this library was built from; the installation prefix it was configured for. The result may not
/// exist (the caller's loader reports it with the path).
[[nodiscard]] std::string shippedDataFile(const std::string& relative_path);

}  // namespace ibis
