#pragma once
// Cross-field limits of a world file, checked by loadWorld() after the per-key ranges.
#include "ibis/io/yaml.h"
#include "ibis/world/world.h"

namespace ibis::world::detail {

/// ConfigError at the offending key when `w` (loaded from `root`) exceeds a WorldLimits value.
void checkWorldLimits(const io::Node& root, const World& w);

}  // namespace ibis::world::detail
