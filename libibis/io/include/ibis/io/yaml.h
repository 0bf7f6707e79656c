#pragma once
/// Strict YAML access for every user file (worlds, robots, experiments, fault schedules).
/// Each Node remembers its file, line and key path, so every error reads
///   maps/paper.yaml:14: obstacles[2].size_m: must be > 0, got -1
/// Unknown keys are errors (Node::allowKeys); numbers must be finite; nothing is fixed silently.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ibis/core/error.h"

namespace ibis::io {

class Node {
 public:
  /// Parses a file; a YAML syntax error becomes a ConfigError with its line.
  static Node loadFile(const std::string& path);
  /// Parses text (used by tests and by embedded defaults); `name` stands in for the file name.
  static Node loadString(const std::string& text, const std::string& name);

  Node(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path);

  [[nodiscard]] bool isMap() const { return node_.IsMap(); }
  [[nodiscard]] bool isSequence() const { return node_.IsSequence(); }
  [[nodiscard]] bool isScalar() const { return node_.IsScalar(); }
  [[nodiscard]] bool isNull() const { return !node_ || node_.IsNull(); }
  [[nodiscard]] bool has(const std::string& key) const;
  /// Required child; a missing key is an error at this node.
  [[nodiscard]] Node at(const std::string& key) const;
  [[nodiscard]] std::optional<Node> find(const std::string& key) const;
  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] Node operator[](std::size_t index) const;
  [[nodiscard]] std::vector<std::string> keys() const;

  /// Errors for any key not in `allowed` (naming the offending key and listing the allowed ones).
  void allowKeys(std::initializer_list<const char*> allowed) const;
  void allowKeys(const std::vector<std::string>& allowed) const;
  /// Errors unless this node is a map / a sequence.
  void expectMap() const;
  void expectSequence() const;

  [[nodiscard]] double asDouble() const;  ///< finite number
  [[nodiscard]] long long asInt() const;
  [[nodiscard]] bool asBool() const;
  [[nodiscard]] std::string asString() const;
  [[nodiscard]] std::vector<double> asDoubles() const;

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  /// Optional number within [lo, hi] (default when the key is absent).
  [[nodiscard]] double getDouble(const std::string& key, double default_value, double lo = -kInf,
                                 double hi = kInf) const;
  /// Required number within [lo, hi].
  [[nodiscard]] double requireDouble(const std::string& key, double lo = -kInf, double hi = kInf) const;
  /// Optional strictly positive number.
  [[nodiscard]] double getPositive(const std::string& key, double default_value) const;
  /// Optional angle given in degrees under `key_deg`, returned in radians, within [lo_deg, hi_deg].
  [[nodiscard]] double getAngleDeg(const std::string& key_deg, double default_rad, double lo_deg = -360.0,
                                   double hi_deg = 360.0) const;
  [[nodiscard]] long long getInt(const std::string& key, long long default_value,
                                 long long lo = std::numeric_limits<long long>::min(),
                                 long long hi = std::numeric_limits<long long>::max()) const;
  [[nodiscard]] bool getBool(const std::string& key, bool default_value) const;
  [[nodiscard]] std::string getString(const std::string& key, const std::string& default_value) const;
  /// Optional string that must be one of `choices`.
  [[nodiscard]] std::string getChoice(const std::string& key, const std::string& default_value,
                                      std::initializer_list<const char*> choices) const;

  [[nodiscard]] Where where() const;
  [[nodiscard]] const std::string& file() const { return *file_; }
  [[nodiscard]] const std::string& keyPath() const { return key_path_; }
  /// A path written in this file, resolved relative to the file's directory.
  [[nodiscard]] std::string resolvePath(const std::string& relative) const;
  /// This scalar as the path of an input file (resolvePath), checked with io::checkInputFile: a
  /// missing file, a directory, a FIFO, a device or a symlink loop is an error at this node.
  [[nodiscard]] std::string inputFile() const;
  [[noreturn]] void fail(const std::string& message) const;
  [[nodiscard]] const YAML::Node& raw() const { return node_; }

 private:
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string key_path_;
};

}  // namespace ibis::io
