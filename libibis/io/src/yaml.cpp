#include "ibis/io/yaml.h"
#include "ibis/core/format.h"

#include "ibis/io/files.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ibis::io {
namespace {

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

}  // namespace

Node Node::loadFile(const std::string& path) { return loadString(readTextFile(path), path); }

Node Node::loadString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  try {
    YAML::Node root = YAML::Load(text);
    if (!root || root.IsNull()) throw ConfigError(Where{name, 1, ""}, "file is empty");
    return Node(root, file, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(Where{name, e.mark.line + 1, ""}, "YAML syntax error: " + e.msg);
  }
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
  const std::string s = node_.Scalar();
  // YAML spells NaN and infinity .nan / .inf (any case, optional sign).
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf")
    fail("must be a finite number, got '" + s + "'");
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    if (used != s.size()) fail("expected a number, got '" + s + "'");
  } catch (const std::invalid_argument&) {
    fail("expected a number, got '" + s + "'");
  } catch (const std::out_of_range&) {
    fail("number out of range: '" + s + "'");
  }
  if (!std::isfinite(v)) fail("must be a finite number, got '" + s + "'");
  return v;
}

long long Node::asInt() const {
  if (!node_.IsScalar()) fail("expected an integer");
  const std::string s = node_.Scalar();
  try {
    std::size_t used = 0;
    const long long v = std::stoll(s, &used);
    if (used != s.size()) fail("expected an integer, got '" + s + "'");
    return v;
  } catch (const std::invalid_argument&) {
    fail("expected an integer, got '" + s + "'");
  } catch (const std::out_of_range&) {
    fail("integer out of range: '" + s + "'");
  }
}

bool Node::asBool() const {
  if (!node_.IsScalar()) fail("expected true or false");
  const std::string s = node_.Scalar();
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  fail("expected true or false, got '" + s + "'");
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
  n.fail("unknown value '" + v + "'; expected one of: " + list);
}

std::string Node::resolvePath(const std::string& relative) const {
  namespace fs = std::filesystem;
  const fs::path p(relative);
  if (p.is_absolute()) return p.string();
  return (fs::path(*file_).parent_path() / p).lexically_normal().string();
}

}  // namespace ibis::io
