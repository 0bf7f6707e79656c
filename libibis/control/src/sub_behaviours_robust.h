#pragma once
// Private to the control module: the robust variants (sub_behaviours_robust.cpp), registered by
// SubBehaviourRegistry::instance().
#include "ibis/control/sub_behaviour.h"

namespace ibis::control {
void registerRobustVariants(SubBehaviourRegistry& registry);
}
