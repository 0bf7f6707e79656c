#pragma once
/// One table per parameter set: each row is a key of the file, the member it fills, its unit,
/// range, default (the value in a default-constructed struct), one line of documentation and
/// whether `ibis calibrate` may fit it. From the table come
///   - the strict loader (unknown keys, types, ranges; `file:line: key.path: message`, exit 2),
///   - the YAML writer (yaml-cpp's emitter, each doc line as a comment),
///   - the Markdown reference (docs/parameters.md) and the calibration's parameter list.
/// Adding a parameter is adding its member and one row; no list elsewhere repeats it.
///
///   using P = SpeedParams;
///   const io::FieldTable<P> table("speed", {
///       io::real<P>(IBIS_FIELD(P, stop_m), "m", io::Range::closed(0, 100), "stop distance"),
///   });
#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/io/yaml.h"

/// `"path", accessor` for a row whose key is the member's path (`speed.stop_m` -> p.speed.stop_m).
#define IBIS_FIELD(T, path) #path, [](T& s_) -> decltype((s_.path)) { return s_.path; }
/// The accessor alone, for rows whose key differs from the member (angles: `_deg` key, `_rad` member).
#define IBIS_MEMBER(T, path) [](T& s_) -> decltype((s_.path)) { return s_.path; }

/// `"path", parse, emit, nullptr` for a Custom row that reads and writes a nested struct with its own
/// table (`table` is an expression giving a FieldTable of the member's type).
#define IBIS_NESTED(T, path, table)                                                  \
  #path, [](const ::ibis::io::Node& n_, T& s_) { (table).read(n_, s_.path); },       \
      [](YAML::Emitter& e_, const T& s_, bool docs_) { (table).write(e_, s_.path, docs_); }

namespace ibis::io {

enum class FieldType {
  Section,       ///< a nested map (its rows follow it)
  Real,          ///< double, written and read as is
  Angle,         ///< double in radians, written and read in degrees (key ends in _deg)
  Int,           ///< int
  Bool,          ///< bool
  Text,          ///< std::string (optionally one of `choices`)
  OptionalReal,  ///< std::optional<double>: written only when set
  Custom         ///< parse/emit functions of its own (lists, enums)
};

/// A numeric range in file units; either end may be excluded.
struct Range {
  double lo{-Node::kInf}, hi{Node::kInf};
  bool lo_open{false}, hi_open{false};
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range above(double lo, double hi) { return {lo, hi, true, false}; }  ///< (lo, hi]
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }    ///< (lo, hi)
  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string str() const;  ///< "[0, 1]", "(0, 100]"
};

/// What a row says, independent of the struct it fills.
struct FieldInfo {
  std::string key;  ///< dotted key path in the file ("speed.goal_slowdown_distance_m")
  FieldType type{FieldType::Real};
  std::string unit;  ///< file units ("m", "m/s", "deg"; "" for ratios)
  Range range;
  std::string doc;  ///< one line
  bool required{false};
  bool block{false};  ///< Custom written as a block map: the doc comment goes after the key
  bool alias{false};  ///< another spelling of a quantity (e.g. in degrees): read, never written
  bool calibratable{false};
  Range calibration;                 ///< bounds of `ibis calibrate` (file units)
  std::vector<std::string> choices;  ///< Text/Custom: the allowed values, for the docs and checks

  [[nodiscard]] std::string leaf() const;    ///< last component of the key
  [[nodiscard]] std::string parent() const;  ///< key without its last component ("" at the top)
};

template <class T>
struct Field : FieldInfo {
  double& (*real)(T&){nullptr};
  int& (*integer)(T&){nullptr};
  bool& (*boolean)(T&){nullptr};
  std::string& (*text)(T&){nullptr};
  std::optional<double>& (*optional_real)(T&){nullptr};
  void (*parse)(const Node&, T&){nullptr};         ///< Custom
  void (*emit)(YAML::Emitter&, const T&, bool docs){nullptr};  ///< Custom: writes the value
  bool (*present)(const T&){nullptr};               ///< Custom: written only when this says so

  Field&& req() && { required = true; return std::move(*this); }
  Field&& aliasOf() && { alias = true; return std::move(*this); }
  Field&& asBlock() && { block = true; return std::move(*this); }
  /// May be fitted by `ibis calibrate` within [lo, hi] (file units).
  Field&& calib(double lo, double hi) && {
    calibratable = true;
    calibration = Range::closed(lo, hi);
    return std::move(*this);
  }
  /// The value in file units (Real, Angle, Int): what the calibration reads and writes.
  [[nodiscard]] double get(const T& s) const;
  void set(T& s, double file_value) const;
};

// --- row builders (one line per row in the tables)
template <class T>
Field<T> row(std::string key, FieldType type, std::string unit, Range r, std::string doc) {
  Field<T> f;
  f.key = std::move(key), f.type = type, f.unit = std::move(unit), f.range = r, f.doc = std::move(doc);
  return f;
}
template <class T>
Field<T> section(std::string key, std::string doc) {
  return row<T>(std::move(key), FieldType::Section, "", Range{}, std::move(doc));
}
template <class T>
Field<T> real(std::string key, double& (*ref)(T&), std::string unit, Range r, std::string doc) {
  Field<T> f = row<T>(std::move(key), FieldType::Real, std::move(unit), r, std::move(doc));
  f.real = ref;
  return f;
}
/// Radians in the struct, degrees in the file; `r` in degrees.
template <class T>
Field<T> angle(std::string key_deg, double& (*ref_rad)(T&), Range r_deg, std::string doc, std::string unit = "deg") {
  Field<T> f = row<T>(std::move(key_deg), FieldType::Angle, std::move(unit), r_deg, std::move(doc));
  f.real = ref_rad;
  return f;
}
template <class T>
Field<T> integer(std::string key, int& (*ref)(T&), std::string unit, Range r, std::string doc) {
  Field<T> f = row<T>(std::move(key), FieldType::Int, std::move(unit), r, std::move(doc));
  f.integer = ref;
  return f;
}
template <class T>
Field<T> boolean(std::string key, bool& (*ref)(T&), std::string doc) {
  Field<T> f = row<T>(std::move(key), FieldType::Bool, "", Range{}, std::move(doc));
  f.boolean = ref;
  return f;
}
template <class T>
Field<T> text(std::string key, std::string& (*ref)(T&), std::string doc, std::vector<std::string> choices = {}) {
  Field<T> f = row<T>(std::move(key), FieldType::Text, "", Range{}, std::move(doc));
  f.text = ref, f.choices = std::move(choices);
  return f;
}
template <class T>
Field<T> optionalReal(std::string key, std::optional<double>& (*ref)(T&), std::string unit, Range r, std::string doc) {
  Field<T> f = row<T>(std::move(key), FieldType::OptionalReal, std::move(unit), r, std::move(doc));
  f.optional_real = ref;
  return f;
}
template <class T>
Field<T> custom(std::string key, void (*parse)(const Node&, T&), void (*emit)(YAML::Emitter&, const T&, bool),
                bool (*present)(const T&), std::string unit, std::string doc, std::vector<std::string> choices = {}) {
  Field<T> f = row<T>(std::move(key), FieldType::Custom, std::move(unit), Range{}, std::move(doc));
  f.choices = std::move(choices), f.parse = parse, f.emit = emit, f.present = present;
  return f;
}
/// A nested map with its own table (IBIS_NESTED): written as a block, its doc after the key.
template <class T>
Field<T> nested(std::string key, void (*parse)(const Node&, T&), void (*emit)(YAML::Emitter&, const T&, bool),
                std::string doc) {
  Field<T> f = custom<T>(std::move(key), parse, emit, nullptr, "", std::move(doc));
  f.block = true;
  return f;
}

// --- the non-template part (field_table.cpp)
namespace detail {
/// Visits `root` against the rows: unknown keys at any level, a section that is not a map and a
/// missing required key are errors; `apply(i, node)` runs for every present value row, in order.
void readRows(const Node& root, const std::vector<const FieldInfo*>& rows,
              const std::function<void(std::size_t, const Node&)>& apply);
double readReal(const FieldInfo& f, const Node& n);  ///< number within the row's range (file units)
int readInt(const FieldInfo& f, const Node& n);
std::string readText(const FieldInfo& f, const Node& n);
/// Writes the rows as a block map; value(i) gives a row's scalar text (nullopt: row not written);
/// a Custom row is written when present(i), by custom(i, e).
void writeRows(YAML::Emitter& e, const std::vector<const FieldInfo*>& rows, bool docs,
               const std::function<std::optional<std::string>(std::size_t)>& value,
               const std::function<bool(std::size_t)>& present,
               const std::function<void(std::size_t, YAML::Emitter&, bool)>& custom);
std::string comment(const FieldInfo& f);  ///< the doc comment of a row: "doc [unit; range]"
/// The Markdown reference of the rows; value(i) is the default's text ("" when none).
std::string markdown(const std::vector<const FieldInfo*>& rows, const std::function<std::string(std::size_t)>& value);
std::string scalarText(const FieldInfo& f, double file_value);  ///< shortest exact decimal (int for Int)
std::string angleText(double rad);
std::string number(double v);  ///< the shortest decimal that reads back as exactly v ("20", "0.1")  ///< the shortest degrees that read back as exactly `rad`
}  // namespace detail

template <class T>
class FieldTable {
 public:
  FieldTable(std::vector<Field<T>> rows) : rows_(std::move(rows)) {
    for (const auto& r : rows_) info_.push_back(&r);
  }
  FieldTable(const FieldTable&) = delete;
  FieldTable& operator=(const FieldTable&) = delete;

  [[nodiscard]] const std::vector<Field<T>>& rows() const { return rows_; }
  /// The row with this key, or nullptr.
  [[nodiscard]] const Field<T>* find(const std::string& key) const {
    for (const auto& r : rows_)
      if (r.key == key) return &r;
    return nullptr;
  }

  /// Strict read of the map `root` into `out` (absent keys keep out's values).
  void read(const Node& root, T& out) const {
    detail::readRows(root, info_, [&](std::size_t i, const Node& n) {
      const Field<T>& f = rows_[i];
      switch (f.type) {
        case FieldType::Real: f.real(out) = detail::readReal(f, n); break;
        case FieldType::Angle: f.real(out) = deg2rad(detail::readReal(f, n)); break;
        case FieldType::Int: f.integer(out) = detail::readInt(f, n); break;
        case FieldType::Bool: f.boolean(out) = n.asBool(); break;
        case FieldType::Text: f.text(out) = detail::readText(f, n); break;
        case FieldType::OptionalReal: f.optional_real(out) = detail::readReal(f, n); break;
        case FieldType::Custom: f.parse(n, out); break;
        case FieldType::Section: break;
      }
    });
  }

  /// Writes `v` as a block map into `e` (docs: each row's doc as a comment).
  void write(YAML::Emitter& e, const T& v, bool docs) const {
    detail::writeRows(
        e, info_, docs, [&](std::size_t i) { return valueText(rows_[i], v); },
        [&](std::size_t i) { return !rows_[i].present || rows_[i].present(v); },
        [&](std::size_t i, YAML::Emitter& out, bool d) { rows_[i].emit(out, v, d); });
  }

  /// The whole file: `header` lines as comments, then the map.
  [[nodiscard]] std::string toYaml(const T& v, const std::vector<std::string>& header, bool docs) const {
    YAML::Emitter e;
    for (const auto& h : header) e << YAML::Comment(h) << YAML::Newline;
    write(e, v, docs);
    return std::string(e.c_str()) + "\n";
  }

  /// Reference table with the defaults taken from `defaults`.
  [[nodiscard]] std::string markdown(const T& defaults) const {
    return detail::markdown(info_, [&](std::size_t i) {
      const Field<T>& f = rows_[i];
      if (f.type == FieldType::Custom) {
        if (f.present && !f.present(defaults)) return std::string();
        YAML::Emitter e;
        e << YAML::Flow;
        f.emit(e, defaults, false);
        return std::string(e.c_str());
      }
      return valueText(f, defaults).value_or("");
    });
  }

 private:
  static std::optional<std::string> valueText(const Field<T>& f, const T& v) {
    T& m = const_cast<T&>(v);  // the accessors are shared by reading and writing
    switch (f.type) {
      case FieldType::Real:
      case FieldType::Int: return detail::scalarText(f, f.get(v));
      case FieldType::Angle: return detail::angleText(f.real(m));
      case FieldType::Bool: return std::string(f.boolean(m) ? "true" : "false");
      case FieldType::Text: return f.text(m);
      case FieldType::OptionalReal: {
        const auto& o = f.optional_real(m);
        if (!o) return std::nullopt;
        return detail::scalarText(f, *o);
      }
      default: return std::nullopt;
    }
  }

  std::vector<Field<T>> rows_;
  std::vector<const FieldInfo*> info_;
};

template <class T>
double Field<T>::get(const T& s) const {
  T& m = const_cast<T&>(s);
  switch (type) {
    case FieldType::Real: return real(m);
    case FieldType::Angle: return rad2deg(real(m));
    case FieldType::Int: return integer(m);
    default: return 0.0;
  }
}

template <class T>
void Field<T>::set(T& s, double file_value) const {
  switch (type) {
    case FieldType::Real: real(s) = file_value; break;
    case FieldType::Angle: real(s) = deg2rad(file_value); break;
    case FieldType::Int: integer(s) = static_cast<int>(file_value); break;
    default: break;
  }
}

}  // namespace ibis::io
