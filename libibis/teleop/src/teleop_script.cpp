#include "ibis/teleop/teleop_script.h"

#include "ibis/core/format.h"
#include "ibis/io/files.h"
#include "ibis/io/text.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ibis::teleop {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

double parseNumber(const std::string& field, const Where& w) {
  const std::string f = trim(field);
  if (f.empty()) throw ConfigError(w, "expected a number, got an empty field");
  double v = 0.0;
  const io::NumberParse r = io::parseDecimal(f, v);
  if (r != io::NumberParse::ok) throw ConfigError(w, io::numberMessage(f, r, false));
  return v;
}

}  // namespace

TeleopScript TeleopScript::loadFile(const std::string& path) { return parseString(io::readTextFile(path), path); }

TeleopScript TeleopScript::parseString(const std::string& text, const std::string& name) {
  static const char* kColumns[3] = {"t_s", "left_mps", "right_mps"};
  io::checkText(text, name);
  TeleopScript s;
  s.source_ = name;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ls(t);
    std::string f;
    while (std::getline(ls, f, ',')) fields.push_back(f);
    if (!t.empty() && t.back() == ',') fields.emplace_back();
    if (!header) {
      if (fields.size() != 3 || trim(fields[0]) != "t_s" || trim(fields[1]) != "left_mps" ||
          trim(fields[2]) != "right_mps")
        throw ConfigError(Where{name, line_no, ""}, "expected the header 't_s,left_mps,right_mps', got " + format::quoted(t));
      header = true;
      continue;
    }
    if (fields.size() != 3)
      throw ConfigError(Where{name, line_no, ""},
                        "expected 3 fields (t_s,left_mps,right_mps), got " + std::to_string(fields.size()));
    double v[3];
    for (int c = 0; c < 3; ++c) v[c] = parseNumber(fields[static_cast<std::size_t>(c)], Where{name, line_no, kColumns[c]});
    if (v[0] < 0.0) throw ConfigError(Where{name, line_no, "t_s"}, "must be >= 0");
    if (!s.t_s_.empty() && v[0] < s.t_s_.back())
      throw ConfigError(Where{name, line_no, "t_s"}, "times must be non-decreasing (previous row has t_s = " +
                                                         std::to_string(s.t_s_.back()) + ")");
    for (int c = 1; c < 3; ++c)
      if (std::fabs(v[c]) > kMaxSpeedMps)
        throw ConfigError(Where{name, line_no, kColumns[c]}, "|speed| must be <= 3 m/s");
    s.t_s_.push_back(v[0]);
    s.cmd_.push_back({v[1], v[2]});
  }
  if (!header) throw ConfigError(Where{name, line_no > 0 ? 1 : 0, ""}, "empty file: expected the header 't_s,left_mps,right_mps'");
  if (s.t_s_.empty()) throw ConfigError(Where{name, line_no, ""}, "no command rows after the header");
  return s;
}

WheelSpeeds TeleopScript::commandAt(double t_s) const {
  // A row counts from its time on; 1 ns of slack so that a simulation clock accumulated in steps
  // (9.9999999999 for 10 s) does not hold the previous command for one more control period.
  constexpr double kTimeSlack_s = 1e-9;
  const auto it = std::upper_bound(t_s_.begin(), t_s_.end(), t_s + kTimeSlack_s);  // first row with t > t_s
  if (it == t_s_.begin()) return {};
  return cmd_[static_cast<std::size_t>(it - t_s_.begin() - 1)];
}

}  // namespace ibis::teleop
