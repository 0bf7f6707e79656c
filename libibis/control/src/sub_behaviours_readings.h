#pragma once
// Registration of the readings' sub-behaviour variants (sub_behaviours_readings.cpp, docs/readings.md).
namespace ibis::control {
class SubBehaviourRegistry;
void addReadingVariants(SubBehaviourRegistry& registry);
}  // namespace ibis::control
