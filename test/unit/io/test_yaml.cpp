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

// Duplicates: yaml-cpp keeps both entries and lookups see the first; ibis refuses the second at its line.
TEST(YamlNode, DuplicateKeyIsAnErrorAtTheDuplicatesLine) {
  const std::string msg = errorOf([] { (void)Node::loadString("a: 1\nb:\n  c: 2\n  d: 3\n  c: 4\n", "dup.yaml"); });
  EXPECT_NE(msg.find("dup.yaml:5: b.c: duplicate key (first given on line 3)"), std::string::npos) << msg;
  const std::string flow = errorOf([] { (void)Node::loadString("x: 1\nlist:\n  - {a: 1, a: 2}\n", "f.yaml"); });
  EXPECT_NE(flow.find("f.yaml:3: list[0].a: duplicate key"), std::string::npos) << flow;
  const std::string top = errorOf([] { (void)Node::loadString("a: 1\nb: 2\na: 3\n", "t.yaml"); });
  EXPECT_NE(top.find("t.yaml:3: a: duplicate key (first given on line 1)"), std::string::npos) << top;
}

TEST(YamlNode, NumbersAreDecimalOnly) {
  const Node n = Node::loadString(
      "hexf: 0x1p3\nhex: 0x10\noct: 0o17\nlead: 017\nbin: 0b101\nsep: 1_000\ninf: .inf\nminf: -.Inf\nnan: .NaN\n"
      "big: 1e400\nint_big: 9223372036854775808\nfrac: 1.5\nexp: -2.5e-3\nplus: +4\ndot: .25\nzero: 0\nnzero: -0.0\n"
      "word: 1.5m\n",
      "n.yaml");
  for (const char* k : {"hexf", "hex", "oct", "lead", "bin", "sep"}) {
    EXPECT_NE(errorOf([&] { (void)n.getDouble(k, 0.0); }).find("must be a decimal number (no hex"), std::string::npos) << k;
    EXPECT_NE(errorOf([&] { (void)n.getInt(k, 0); }).find("must be a decimal integer"), std::string::npos) << k;
  }
  EXPECT_NE(errorOf([&] { (void)n.getDouble("word", 0.0); }).find("expected a number, got '1.5m'"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)n.getInt("frac", 0); }).find("expected an integer, got '1.5'"), std::string::npos);
  for (const char* k : {"inf", "minf", "nan"})
    EXPECT_NE(errorOf([&] { (void)n.getDouble(k, 0.0); }).find("must be a finite number"), std::string::npos) << k;
  EXPECT_NE(errorOf([&] { (void)n.getDouble("big", 0.0); }).find("n.yaml:10: big: number out of range"), std::string::npos);
  EXPECT_NE(errorOf([&] { (void)n.getInt("int_big", 0); }).find("integer out of range"), std::string::npos);
  EXPECT_EQ(n.getDouble("frac", 0.0), 1.5);
  EXPECT_EQ(n.getDouble("exp", 0.0), -0.0025);
  EXPECT_EQ(n.getDouble("plus", 0.0), 4.0);
  EXPECT_EQ(n.getDouble("dot", 0.0), 0.25);
  EXPECT_EQ(n.getInt("plus", 0), 4);
  EXPECT_EQ(n.getInt("zero", 1), 0);
  EXPECT_EQ(n.getDouble("nzero", 1.0), 0.0);
}

// Each bad line is line 21 of a 24-line file whose map starts on line 6 (after a comment header):
// the error must name line 21, not the map's first line.
TEST(YamlNode, SyntaxErrorsNameTheirOwnLine) {
  std::string head = "# 1\n# 2\n# 3\n# 4\n# 5\nname: x\nsection:\n";
  for (int i = 8; i <= 20; ++i) head += "  k" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  const std::string tail = "  after: 1\nlast: 2\nend: 3\n";
  for (const char* bad : {"  q: \"never closed\n", "  q: 'never closed\n", "  q: [1, 2\n  - x\n", "\tq: 1\n",
                          "  q: a: b\n", " q: 1\n", "  q: *undefined\n", "  q: \"bad \\q escape\"\n",
                          "  q: !!int 5\n", "  ? [1, 2]\n  : 3\n", "  k8: again\n", "  q: {a: [1, 2], b: 3\n  - x\n"}) {
    const std::string msg = errorOf([&] { (void)Node::loadString(head + bad + tail, "s.yaml"); });
    EXPECT_NE(msg.find("s.yaml:21:"), std::string::npos) << "input line: " << bad << "message: " << msg;
  }
}

// yaml-cpp would read the first document and drop the rest without a word.
TEST(YamlNode, ASecondDocumentIsRefused) {
  const std::string msg = errorOf([] { (void)Node::loadString("a: 1\nb: 2\n---\nc: 3\n", "two.yaml"); });
  EXPECT_NE(msg.find("two.yaml:3: a second YAML document"), std::string::npos) << msg;
  const std::string end = errorOf([] { (void)Node::loadString("a: 1\n...\nc: 3\n", "end.yaml"); });
  EXPECT_NE(end.find("end.yaml:2: a second YAML document"), std::string::npos) << end;
  EXPECT_EQ(Node::loadString("---\na: 1\n...\n", "one.yaml").getInt("a", 0), 1);
  EXPECT_EQ(Node::loadString("a: 1\n---\n", "trailing.yaml").getInt("a", 0), 1);
}

// A ',' outside any brackets made yaml-cpp's LoadAll yield empty documents forever (memory without
// bound); found by the mutation fuzzer (test/unit/fuzz). Each is a syntax error at its line.
TEST(YamlNode, AStrayCommaIsASyntaxErrorNotAnEndlessLoop) {
  const std::string top = errorOf([] { (void)Node::loadString("# c\n, over 4 seeds\n", "c.yaml"); });
  EXPECT_NE(top.find("c.yaml:2: YAML syntax error: unexpected ','"), std::string::npos) << top;
  const std::string after = errorOf([] { (void)Node::loadString("[a]\n, b\n", "d.yaml"); });
  EXPECT_NE(after.find("d.yaml:2: a second YAML document"), std::string::npos) << after;
  const std::string later = errorOf([] { (void)Node::loadString("a: 1\n---\n, b\n", "e.yaml"); });
  EXPECT_NE(later.find("e.yaml:2: a second YAML document"), std::string::npos) << later;
}

TEST(YamlNode, AcceptsWhatIsFine) {
  const Node n = Node::loadString("\xEF\xBB\xBF# bom\na: \"x # y\"\nb: 'it''s'\nc: &v {d: 1}\ne: *v\nf: \"\\\"q\\\"\"\n...\n",
                                  "ok.yaml");
  EXPECT_EQ(n.getString("a", ""), "x # y");
  EXPECT_EQ(n.getString("b", ""), "it's");
  EXPECT_EQ(n.at("e").getInt("d", 0), 1);
  EXPECT_EQ(n.getString("f", ""), "\"q\"");
  EXPECT_EQ(n.at("a").where().line, 2);  // the byte order mark does not shift lines
}

TEST(YamlNode, BinaryInputIsRefusedAtItsLine) {
  const std::string nul = errorOf([] { (void)Node::loadString(std::string("a: 1\nb: x\0y\n", 11), "n.yaml"); });
  EXPECT_NE(nul.find("n.yaml:2: not a text file: NUL byte at column 5"), std::string::npos) << nul;
  const std::string utf8 = errorOf([] { (void)Node::loadString("a: 1\n\nb: caf\xC3\n", "u.yaml"); });
  EXPECT_NE(utf8.find("u.yaml:3: not a text file: invalid UTF-8 byte 0xc3 at column 7"), std::string::npos) << utf8;
  const std::string ctl = errorOf([] { (void)Node::loadString("a: \x1b[31m\n", "c.yaml"); });
  EXPECT_NE(ctl.find("c.yaml:1: not a text file: control character 0x1b"), std::string::npos) << ctl;
  // UTF-16 (as an editor may save it) is mostly NUL bytes.
  const std::string utf16 = errorOf([] { (void)Node::loadString(std::string("\xFF\xFE" "a\0:\0", 6), "w.yaml"); });
  EXPECT_NE(utf16.find("w.yaml:1: not a text file"), std::string::npos) << utf16;
  EXPECT_EQ(Node::loadString("name: Łódź 52°N\n", "pl.yaml").getString("name", ""), "Łódź 52°N");
}

// Values echoed in messages are escaped and cut; the whole message is one bounded line.
TEST(YamlNode, MessagesArePrintableAndBounded) {
  const std::string long_value(2'000'000, '7');
  const std::string big = errorOf([&] { (void)Node::loadString("x: " + long_value + "z\n", "l.yaml").getDouble("x", 0); });
  EXPECT_NE(big.find("l.yaml:1: x: expected a number, got '7777"), std::string::npos) << big.substr(0, 200);
  EXPECT_LT(big.size(), 300u);
  const std::string esc = errorOf([] { (void)Node::loadString("x: \"a\\x07b\\nc\"\n", "e.yaml").getDouble("x", 0); });
  EXPECT_NE(esc.find("got 'a\\x07b\\x0ac'"), std::string::npos) << esc;
  const std::string key(5000, 'k');
  const std::string unknown = errorOf([&] { Node::loadString(key + ": 1\n", "k.yaml").allowKeys({"a"}); });
  EXPECT_LE(unknown.size(), 1100u);
  EXPECT_EQ(unknown.find('\n'), std::string::npos);
}

// An alias bomb (each level doubles the one before) is checked in linear time: shared nodes once.
TEST(YamlNode, AliasBombIsCheckedOnce) {
  std::string text = "a0: &a0 [x, x]\n";
  for (int i = 1; i < 40; ++i)
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) + ", *a" +
            std::to_string(i - 1) + "]\n";
  const Node n = Node::loadString(text, "bomb.yaml");
  EXPECT_TRUE(n.at("a39").isSequence());
  EXPECT_NE(errorOf([&] { n.allowKeys({"a0"}); }).find("bomb.yaml:2: a1: unknown key"), std::string::npos);
}

}  // namespace ibis::io
