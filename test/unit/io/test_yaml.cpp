#include <gtest/gtest.h>

#include "ibis/io/yaml.h"

namespace ibis::io {

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(YamlNode, UnknownKeyNamesFileLineAndKey) {
  const Node n = Node::loadString("a: 1\nb:\n  c: 2\n  typo: 3\n", "test.yaml");
  const std::string msg = errorOf([&] { n.at("b").allowKeys({"c"}); });
  EXPECT_NE(msg.find("test.yaml:4: b.typo: unknown key"), std::string::npos) << msg;
}

TEST(YamlNode, RangeAndTypeErrors) {
  const Node n = Node::loadString("x_m: -1\ny: abc\nz: .nan\nlist: [1, 2]\n", "f.yaml");
  EXPECT_NE(errorOf([&] { (void)n.getPositive("x_m", 1.0); }).find("f.yaml:1: x_m: must be > 0, got -1"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)n.getDouble("y", 0.0); }).find("f.yaml:2: y: expected a number, got 'abc'"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)n.getDouble("z", 0.0); }).find("f.yaml:3: z: must be a finite number"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)n.getDouble("list", 0.0); }).find("list: expected a number"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)n.getDouble("x_m", 0.0, 0.0, 5.0); }).find("must be in [0, 5], got -1"), std::string::npos);
}

TEST(YamlNode, MissingRequiredKeyAndSequencePaths) {
  const Node n = Node::loadString("items:\n  - {a: 1}\n  - {b: 2}\n", "s.yaml");
  const Node items = n.at("items");
  EXPECT_EQ(items.size(), 2u);
  EXPECT_DOUBLE_EQ(items[0].requireDouble("a"), 1.0);
  const std::string msg = errorOf([&] { (void)items[1].requireDouble("a"); });
  EXPECT_NE(msg.find("s.yaml:3: items[1].a: required key is missing"), std::string::npos) << msg;
}

TEST(YamlNode, SyntaxErrorHasLine) {
  const std::string msg = errorOf([] { (void)Node::loadString("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml"); });
  EXPECT_NE(msg.find("bad.yaml:"), std::string::npos);
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
}

TEST(YamlNode, ChoicesDefaultsAndDegrees) {
  const Node n = Node::loadString("mode: fast\nyaw_deg: 90\nflag: true\n", "c.yaml");
  EXPECT_NE(errorOf([&] { (void)n.getChoice("mode", "a", {"slow", "medium"}); }).find("expected one of: slow, medium"),
            std::string::npos);
  EXPECT_EQ(n.getChoice("absent", "slow", {"slow"}), "slow");
  EXPECT_NEAR(n.getAngleDeg("yaw_deg", 0.0), 3.14159265358979 / 2, 1e-12);
  EXPECT_TRUE(n.getBool("flag", false));
  EXPECT_EQ(n.getInt("absent", 7), 7);
}

TEST(YamlNode, ResolvesPathsRelativeToTheFile) {
  const Node n = Node::loadString("world: ../maps/a.yaml\n", "/x/experiments/e.yaml");
  EXPECT_EQ(n.resolvePath(n.at("world").asString()), "/x/maps/a.yaml");
  EXPECT_EQ(n.resolvePath("/abs/p.yaml"), "/abs/p.yaml");
}

}  // namespace ibis::io
