#pragma once
// Fuzz targets: what every refusal of a mutant must look like to a user (one printable line).
#include <gtest/gtest.h>

#include <string>

#include "ibis/core/format.h"

namespace ibis::test {

/// The ConfigError message of mutant `mutant` is a single printable line, not empty.
inline void expectOneLineMessage(const std::string& what, int mutant) {
  EXPECT_FALSE(what.empty()) << "empty message for mutant " << mutant;
  EXPECT_EQ(what.find('\n'), std::string::npos) << "multi-line message for mutant " << mutant;
  EXPECT_EQ(format::printable(what, what.size() + 1), what) << "unprintable message for mutant " << mutant;
}

}  // namespace ibis::test
