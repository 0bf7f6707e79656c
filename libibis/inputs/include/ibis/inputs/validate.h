#pragma once
/// `ibis validate FILE`: recognises the kind of an ibis input file and runs its full loader.
#include <string>

namespace ibis::inputs {

/// Loads `path` with the validating loader of its kind and returns a one-line description
/// ("world 'paper': 4 obstacles"). Throws ConfigError (file:line: key: message) on bad input,
/// including a file whose kind cannot be recognised.
/// Kinds: world (has `obstacles` or `bounds`), robot (`platform` or `sensors`),
/// experiment (`world` and `robot`), controller parameters (`control_rate_hz`, `weights`, `vfh`, ...), teleoperation script (*.csv),
/// label map (`bindings`), MRPT rawlog (recognised by content: gzip or MRPT's serialization header).
[[nodiscard]] std::string validateFile(const std::string& path);

}  // namespace ibis::inputs
