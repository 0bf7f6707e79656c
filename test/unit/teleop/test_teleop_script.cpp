#include <gtest/gtest.h>

#include "support/temp_dir.h"

#include <cstdio>
#include <fstream>

#include "ibis/teleop/teleop_script.h"

using namespace ibis;
using namespace ibis::teleop;

namespace {
std::string errorOf(const std::string& text) {
  try {
    (void)TeleopScript::parseString(text, "op.csv");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}
}  // namespace

TEST(TeleopScriptTest, PiecewiseConstantLookup) {
  const TeleopScript s = TeleopScript::parseString(
      "t_s,left_mps,right_mps\n"
      "# start slowly\n"
      "1.0,0.5,0.5\n"
      "\n"
      "4.0,0.3,0.6\n"
      "4.0,-0.2,0.2\n"
      "10.0,0,0\n",
      "op.csv");
  EXPECT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s.commandAt(0.5).left_mps, 0.0);  // before the first row: stopped
  EXPECT_DOUBLE_EQ(s.commandAt(1.0).left_mps, 0.5);  // a row holds from its own time
  EXPECT_DOUBLE_EQ(s.commandAt(3.999).right_mps, 0.5);
  EXPECT_DOUBLE_EQ(s.commandAt(4.0).left_mps, -0.2);  // equal times: the last one wins
  EXPECT_DOUBLE_EQ(s.commandAt(7.0).right_mps, 0.2);
  EXPECT_DOUBLE_EQ(s.commandAt(1e6).left_mps, 0.0);
}

TEST(TeleopScriptTest, LoadsFromAFile) {
  const test::TempDir tmp;
  const std::string path = tmp.file("script.csv");
  {
    std::ofstream f(path);
    f << "t_s,left_mps,right_mps\r\n0,0.4,0.4\r\n2.5,0.1,0.9\r\n";
  }
  const TeleopScript s = TeleopScript::loadFile(path);
  EXPECT_EQ(s.source(), path);
  EXPECT_DOUBLE_EQ(s.commandAt(3.0).right_mps, 0.9);
  std::remove(path.c_str());
  EXPECT_THROW((void)TeleopScript::loadFile(path), ConfigError);
}

TEST(TeleopScriptTest, BadFilesGiveTheLineNumber) {
  EXPECT_NE(errorOf("time,left,right\n0,0,0\n").find("op.csv:1: expected the header"), std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0,0,0\n2,0.1,0.1\n1,0.2,0.2\n").find("op.csv:4: t_s: times must be non-decreasing"),
            std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0,nan,0\n").find("op.csv:2: left_mps: must be a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0,0.1,abc\n").find("op.csv:2: right_mps: expected a number"),
            std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0,0.1\n").find("op.csv:2: expected 3 fields"), std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0,0.1,0.1,\n").find("op.csv:2: expected 3 fields"), std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0,3.5,0\n").find("op.csv:2: left_mps: |speed| must be <= 3"),
            std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n-1,0,0\n").find("op.csv:2: t_s: must be >= 0"), std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n").find("no command rows"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty file"), std::string::npos);
}

// Decimal only, as in the YAML files; binary content refused at its line.
TEST(TeleopScriptTest, NumbersAreDecimalAndTheFileIsText) {
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0x1p1,0,0\n").find("op.csv:2: t_s: must be a decimal number"),
            std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0,0,1e999\n").find("op.csv:2: right_mps: number out of range"),
            std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0,inf,0\n").find("left_mps: must be a finite number"), std::string::npos);
  EXPECT_NE(errorOf(std::string("t_s,left_mps,right_mps\n0,0,0\n1,\0,0\n", 35)).find("op.csv:3: not a text file: NUL byte"),
            std::string::npos);
  EXPECT_NE(errorOf("t_s,left_mps,right_mps\n0,0,0\xff\n").find("op.csv:2: not a text file: invalid UTF-8"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(TeleopScript::parseString("t_s,left_mps,right_mps\n0,+.5,-2.5e-1\n", "ok.csv").commandAt(0).right_mps,
                   -0.25);
}
