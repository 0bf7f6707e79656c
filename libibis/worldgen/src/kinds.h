#pragma once
// Private to the worldgen module: one layout function per kind (generator.h describes them).
#include "builder.h"

namespace ibis::worldgen::detail {
void field(Builder& b, Rng& rng, double D);
void corridor(Builder& b, Rng& rng, double D);
void gapWall(Builder& b, Rng& rng, double D);
void uTrap(Builder& b, Rng& rng, double D);
void longWall(Builder& b, Rng& rng, double D);
void ditch(Builder& b, Rng& rng, double D);
void overhang(Builder& b, Rng& rng, double D);
void reversedStart(Builder& b, Rng& rng, double D);
void thinWallGoal(Builder& b, Rng& rng, double D);
}  // namespace ibis::worldgen::detail
