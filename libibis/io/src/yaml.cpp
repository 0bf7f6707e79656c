#include "ibis/io/yaml.h"
#include "ibis/core/format.h"

#include "ibis/io/files.h"
#include "ibis/io/text.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

namespace ibis::io {
namespace {

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

int lineOf(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

/// The line of the last document marker ("---" or "..." at the start of a line) at or before line
/// `at`, else `at`.
int markerLine(const std::string& text, int at) {
  int line = 1, found = at;
  for (std::size_t i = 0; i < text.size() && line <= at; ++line) {
    if (text.compare(i, 3, "---") == 0 || text.compare(i, 3, "...") == 0) found = line;
    const std::size_t nl = text.find('\n', i);
    if (nl == std::string::npos) break;
    i = nl + 1;
  }
  return found;
}

/// The innermost '[' or '{' still open at byte `end` (outside comments and quoted scalars), as
/// {line, bracket}; {0, 0} when none is. yaml-cpp reports an unclosed flow collection where it gives
/// up (often lines later); the bracket that is never closed is the line to show.
std::pair<int, char> unclosedBracket(const std::string& text, std::size_t end) {
  std::vector<std::pair<int, char>> open;
  int line = 1;
  char prev = '\n';  // last non-blank character (line start counts as a separator)
  for (std::size_t i = 0; i < text.size() && i < end; ++i) {
    const char c = text[i];
    if (c == '\n') ++line, prev = '\n';
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (c != '\n' && prev != '\n') prev = ' ';
      continue;
    }
    const bool starts_token = std::string_view("\n [{,:-?").find(prev) != std::string_view::npos;
    if (c == '#' && (prev == ' ' || prev == '\n')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if ((c == '"' || c == '\'') && starts_token) {
      for (++i; i < text.size() && text[i] != c; ++i) {
        if (text[i] == '\n') ++line;
        if (c == '"' && text[i] == '\\') ++i;
      }
    } else if (c == '[' || c == '{') {
      open.emplace_back(line, c);
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    }
    prev = c;
  }
  return open.empty() ? std::pair<int, char>{0, 0} : open.back();
}

ConfigError syntaxError(const std::string& name, const std::string& text, const YAML::Exception& e) {
  const int line = e.mark.line + 1;
  if (e.msg.find("flow not found") != std::string::npos && e.mark.pos >= 0) {
    const auto [open_line, bracket] = unclosedBracket(text, static_cast<std::size_t>(e.mark.pos));
    if (open_line > 0 && open_line != line)
      return ConfigError(Where{name, open_line, ""}, std::string("YAML syntax error: the '") + bracket +
                                                         "' on this line is never closed (" + e.msg + " at line " +
                                                         std::to_string(line) + ")");
  }
  return ConfigError(Where{name, line, ""}, "YAML syntax error: " + e.msg);
}

/// Whether the events of one document were all null (an empty document), and where it started.
struct DocumentEvents : YAML::EventHandler {
  bool only_null{true};
  int line{0};
  void OnDocumentStart(const YAML::Mark& m) override { line = m.line + 1; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { only_null = false; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override { only_null = false; }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    only_null = false;
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    only_null = false;
  }
  void OnMapEnd() override {}
};

/// YAML::Load reads the first document and ignores the rest; YAML::LoadAll never ends on a stray
/// ',' outside brackets (it yields empty documents without consuming it). So at most three
/// documents are looked at, by their events: a first one that is empty although the text is not,
/// a second one with content, or a third one at all is an error.
void checkDocuments(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentEvents first, second, third;
  if (!parser.HandleNextDocument(first)) return;  // nothing but comments
  if (first.only_null) {
    // The first character that is not blank, a comment or a document marker.
    std::size_t i = 0;
    int line = 1;
    while (i < text.size()) {
      const std::size_t eol = std::min(text.find('\n', i), text.size());
      const std::size_t c = text.find_first_not_of(" \t\r", i);
      const bool marker = text.compare(i, 3, "---") == 0 || text.compare(i, 3, "...") == 0;
      if (c < eol && text[c] != '#' && !marker && std::string_view(",]}").find(text[c]) != std::string_view::npos)
        throw ConfigError(Where{name, line, ""}, std::string("YAML syntax error: unexpected '") + text[c] +
                                                     "' (outside any [ ] or { })");
      i = eol + 1;
      ++line;
    }
  }
  if (!parser.HandleNextDocument(second)) return;
  if (second.only_null && !parser.HandleNextDocument(third)) return;  // a trailing '---' or '...'
  throw ConfigError(Where{name, markerLine(text, second.line), ""},
                    "a second YAML document (after '---' or '...'): one document per file");
}

/// yaml-cpp reads a quoted scalar that is never closed up to the end of the file without complaint
/// (swallowing every key after it). The scalar starts at `pos` (after any &anchor): find its closing quote.
bool quoteIsClosed(const std::string& text, std::size_t pos) {
  while (pos < text.size() && text[pos] == '&') {  // skip an anchor and the blanks after it
    while (pos < text.size() && text[pos] != ' ' && text[pos] != '\t' && text[pos] != '\n') ++pos;
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) ++pos;
  }
  if (pos >= text.size() || (text[pos] != '"' && text[pos] != '\'')) return true;  // plain or block scalar
  const char q = text[pos];
  for (std::size_t i = pos + 1; i < text.size(); ++i) {
    if (q == '"' && text[i] == '\\') ++i;
    else if (q == '\'' && text[i] == '\'' && i + 1 < text.size() && text[i + 1] == '\'') ++i;
    else if (text[i] == q) return true;
  }
  return false;
}

/// A tag as it is written: tag:yaml.org,2002:int is !!int.
std::string shortTag(const std::string& tag) {
  const std::string core = "tag:yaml.org,2002:";
  return tag.compare(0, core.size(), core) == 0 ? "!!" + tag.substr(core.size()) : tag;
}

/// What yaml-cpp accepts and ibis does not: a key given twice (yaml-cpp keeps both, lookups see the
/// first), a key that is not a scalar, an explicit tag (!!int, !foo), an unclosed quote. Each node is
/// visited once (an alias shares its anchor's node and position), so an alias bomb costs nothing.
void checkStructure(const YAML::Node& root, const std::string& text, const std::string& name) {
  std::vector<std::pair<YAML::Node, std::string>> todo{{root, ""}};
  std::set<std::pair<int, int>> seen;  // (position, type) of every map and list already checked
  const auto check = [&](const YAML::Node& n, const std::string& path) {
    const std::string& tag = n.Tag();
    if (!tag.empty() && tag != "?" && tag != "!")
      throw ConfigError(Where{name, lineOf(n), path}, "explicit YAML tags (" + shortTag(tag) + ") are not used in ibis files");
    if (n.IsScalar() && tag == "!" && n.Mark().pos >= 0 && !quoteIsClosed(text, static_cast<std::size_t>(n.Mark().pos)))
      throw ConfigError(Where{name, lineOf(n), path}, "YAML syntax error: quoted string is never closed");
    if ((n.IsMap() || n.IsSequence()) && seen.insert({n.Mark().pos, static_cast<int>(n.Type())}).second)
      todo.emplace_back(n, path);
  };
  check(root, "");
  while (!todo.empty()) {
    const auto [n, path] = todo.back();
    todo.pop_back();
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i) check(n[i], path + "[" + std::to_string(i) + "]");
      continue;
    }
    std::map<std::string, int> first_line;
    for (auto it = n.begin(); it != n.end(); ++it) {
      check(it->first, path);
      if (!it->first.IsScalar())
        throw ConfigError(Where{name, lineOf(it->first), path}, "a key must be a plain string, not a list or a map");
      const std::string key = it->first.Scalar(), child = childPath(path, key);
      const auto [at, fresh] = first_line.emplace(key, lineOf(it->first));
      if (!fresh)
        throw ConfigError(Where{name, lineOf(it->first), child},
                          "duplicate key (first given on line " + std::to_string(at->second) + ")");
      check(it->second, child);
    }
  }
}

}  // namespace

Node Node::loadFile(const std::string& path) { return loadString(readTextFile(path), path); }

Node Node::loadString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  checkText(text, name);
  // A UTF-8 byte order mark is allowed; yaml-cpp would not count it in its positions.
  const std::string_view bom = "\xEF\xBB\xBF";
  const std::string body = text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text;
  YAML::Node root;
  try {
    root = YAML::Load(body);
    checkDocuments(body, name);
  } catch (const YAML::Exception& e) {
    throw syntaxError(name, body, e);
  }
  if (!root || root.IsNull()) throw ConfigError(Where{name, 1, ""}, "file is empty");
  checkStructure(root, body, name);
  return Node(root, file, "");
}

Node::Node(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

Where Node::where() const {
  int line = 0;
  if (node_) {
    const YAML::Mark m = node_.Mark();
    if (m.line >= 0) line = m.line + 1;
  }
  return Where{*file_, line, key_path_};
}

void Node::fail(const std::string& message) const { throw ConfigError(where(), message); }

void Node::expectMap() const {
  if (!node_.IsMap()) fail("expected a map (key: value entries)");
}
void Node::expectSequence() const {
  if (!node_.IsSequence()) fail("expected a list");
}

bool Node::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

Node Node::at(const std::string& key) const {
  expectMap();
  YAML::Node child = node_[key];
  if (!child) throw ConfigError(Where{*file_, where().line, childPath(key_path_, key)}, "required key is missing");
  return Node(child, file_, childPath(key_path_, key));
}

std::optional<Node> Node::find(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

std::size_t Node::size() const { return node_.size(); }

Node Node::operator[](std::size_t index) const {
  expectSequence();
  return Node(node_[index], file_, key_path_ + "[" + std::to_string(index) + "]");
}

std::vector<std::string> Node::keys() const {
  expectMap();
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.as<std::string>());
  return out;
}

void Node::allowKeys(std::initializer_list<const char*> allowed) const {
  allowKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void Node::allowKeys(const std::vector<std::string>& allowed) const {
  expectMap();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || (k == a);
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw ConfigError(Where{*file_, it->first.Mark().line + 1, childPath(key_path_, k)},
                        "unknown key; allowed keys here: " + list);
    }
  }
}

double Node::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number");
  double v = 0.0;
  const NumberParse r = parseDecimal(node_.Scalar(), v);
  if (r != NumberParse::ok) fail(numberMessage(node_.Scalar(), r, false));
  return v;
}

long long Node::asInt() const {
  if (!node_.IsScalar()) fail("expected an integer");
  long long v = 0;
  const NumberParse r = parseInteger(node_.Scalar(), v);
  if (r != NumberParse::ok) fail(numberMessage(node_.Scalar(), r, true));
  return v;
}

bool Node::asBool() const {
  if (!node_.IsScalar()) fail("expected true or false");
  const std::string s = node_.Scalar();
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  fail("expected true or false, got " + format::quoted(s));
}

std::string Node::asString() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<double> Node::asDoubles() const {
  expectSequence();
  std::vector<double> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back((*this)[i].asDouble());
  return out;
}

double Node::getDouble(const std::string& key, double default_value, double lo, double hi) const {
  if (!has(key)) return default_value;
  const Node n = at(key);
  const double v = n.asDouble();
  if (v < lo || v > hi) {
    if (hi == kInf) n.fail("must be >= " + format::general(lo) + ", got " + format::general(v));
    if (lo == -kInf) n.fail("must be <= " + format::general(hi) + ", got " + format::general(v));
    n.fail("must be in [" + format::general(lo) + ", " + format::general(hi) + "], got " + format::general(v));
  }
  return v;
}

double Node::requireDouble(const std::string& key, double lo, double hi) const {
  (void)at(key);  // errors when missing
  return getDouble(key, 0.0, lo, hi);
}

double Node::getPositive(const std::string& key, double default_value) const {
  if (!has(key)) return default_value;
  const Node n = at(key);
  const double v = n.asDouble();
  if (!(v > 0.0)) n.fail("must be > 0, got " + format::general(v));
  return v;
}

double Node::getAngleDeg(const std::string& key_deg, double default_rad, double lo_deg, double hi_deg) const {
  if (!has(key_deg)) return default_rad;
  return getDouble(key_deg, 0.0, lo_deg, hi_deg) * 3.14159265358979323846 / 180.0;
}

long long Node::getInt(const std::string& key, long long default_value, long long lo, long long hi) const {
  if (!has(key)) return default_value;
  const Node n = at(key);
  const long long v = n.asInt();
  if (v < lo || v > hi)
    n.fail("must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
  return v;
}

bool Node::getBool(const std::string& key, bool default_value) const {
  return has(key) ? at(key).asBool() : default_value;
}

std::string Node::getString(const std::string& key, const std::string& default_value) const {
  return has(key) ? at(key).asString() : default_value;
}

std::string Node::getChoice(const std::string& key, const std::string& default_value,
                            std::initializer_list<const char*> choices) const {
  if (!has(key)) return default_value;
  const Node n = at(key);
  const std::string v = n.asString();
  std::string list;
  for (const char* c : choices) {
    if (v == c) return v;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  n.fail("unknown value " + format::quoted(v) + "; expected one of: " + list);
}

std::string Node::resolvePath(const std::string& relative) const {
  namespace fs = std::filesystem;
  const fs::path p(relative);
  if (p.is_absolute()) return p.string();
  return (fs::path(*file_).parent_path() / p).lexically_normal().string();
}

std::string Node::inputFile() const {
  const std::string p = resolvePath(asString());
  try {
    (void)checkInputFile(p);
  } catch (const ConfigError& e) {
    fail(p + ": " + e.message());
  }
  return p;
}

}  // namespace ibis::io
