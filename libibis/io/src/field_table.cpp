#include "ibis/io/field_table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "ibis/core/format.h"

namespace ibis::io {

bool Range::contains(double v) const {
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Range::str() const {
  return std::string(lo_open ? "(" : "[") + format::general(lo) + ", " + format::general(hi) + (hi_open ? ")" : "]");
}

std::string FieldInfo::leaf() const {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string FieldInfo::parent() const {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

namespace detail {

void readRows(const Node& root, const std::vector<const FieldInfo*>& rows,
              const std::function<void(std::size_t, const Node&)>& apply) {
  std::map<std::string, std::vector<std::string>> children;  // section -> its keys, in table order
  for (const FieldInfo* r : rows) children[r->parent()].push_back(r->leaf());
  std::map<std::string, std::optional<Node>> sections{{"", root}};
  root.allowKeys(children[""]);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const FieldInfo& r = *rows[i];
    const auto p = sections.find(r.parent());
    if (p == sections.end() || !p->second) continue;  // the section is absent: its defaults stay
    const Node& parent = *p->second;
    const bool present = parent.has(r.leaf());
    if (!present && r.required) (void)parent.at(r.leaf());  // "required key is missing"
    if (r.type == FieldType::Section) {
      std::optional<Node> s;
      if (present) {
        s = parent.at(r.leaf());
        s->allowKeys(children[r.key]);
      }
      sections[r.key] = s;
    } else if (present) {
      apply(i, parent.at(r.leaf()));
    }
  }
}

double readReal(const FieldInfo& f, const Node& n) {
  const double v = n.asDouble();
  if (!f.range.contains(v)) n.fail("must be in " + f.range.str() + ", got " + format::general(v));
  return v;
}

int readInt(const FieldInfo& f, const Node& n) {
  const long long v = n.asInt();
  if (!f.range.contains(static_cast<double>(v))) n.fail("must be in " + f.range.str() + ", got " + std::to_string(v));
  return static_cast<int>(v);
}

std::string readText(const FieldInfo& f, const Node& n) {
  const std::string v = n.asString();
  if (f.choices.empty()) return v;
  std::string list;
  for (const auto& c : f.choices) {
    if (v == c) return v;
    list += (list.empty() ? "" : ", ") + c;
  }
  n.fail("unknown value " + format::quoted(v) + "; expected one of: " + list);
}

namespace {
/// A whole number as one ("20", not the shortest %g "2e+01"); it reads back as the same double.
std::string plain(std::string s) {
  const double v = std::strtod(s.c_str(), nullptr);
  if (s.find('e') != std::string::npos && v == std::floor(v) && std::fabs(v) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  return s;
}
}  // namespace

std::string number(double v) { return plain(format::roundTrip(v)); }

std::string scalarText(const FieldInfo& f, double file_value) {
  if (f.type == FieldType::Int) return std::to_string(static_cast<long long>(file_value));
  return plain(format::roundTrip(file_value));
}

std::string angleText(double rad) { return plain(format::roundTripVia(rad, rad2deg, deg2rad)); }

std::string comment(const FieldInfo& f) {
  std::string c = f.doc;
  const bool numeric = f.type == FieldType::Real || f.type == FieldType::Angle || f.type == FieldType::Int ||
                       f.type == FieldType::OptionalReal;
  if (numeric) c += "; " + (f.unit.empty() ? std::string() : f.unit + " ") + "in " + f.range.str();
  if (!f.choices.empty()) {
    c += "; one of: ";
    for (std::size_t i = 0; i < f.choices.size(); ++i) c += (i ? ", " : "") + f.choices[i];
  }
  return c;
}

void writeRows(YAML::Emitter& e, const std::vector<const FieldInfo*>& rows, bool docs,
               const std::function<std::optional<std::string>(std::size_t)>& value,
               const std::function<bool(std::size_t)>& present,
               const std::function<void(std::size_t, YAML::Emitter&, bool)>& custom) {
  std::vector<std::string> open;  // the sections being written, outermost first
  e << YAML::BeginMap;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const FieldInfo& r = *rows[i];
    while (!open.empty() && open.back() != r.parent()) {
      e << YAML::EndMap;
      open.pop_back();
    }
    if (r.type == FieldType::Section) {
      e << YAML::Key << r.leaf();
      if (docs && !r.doc.empty()) e << YAML::Comment(r.doc);
      e << YAML::Value << YAML::BeginMap;
      open.push_back(r.key);
      continue;
    }
    if (r.alias) continue;
    if (r.type == FieldType::Custom && r.block) {
      e << YAML::Key << r.leaf();
      if (docs && !r.doc.empty()) e << YAML::Comment(r.doc);
      e << YAML::Value;
      custom(i, e, docs);
      continue;
    }
    if (r.type == FieldType::Custom) {
      if (!present(i)) continue;
      e << YAML::Key << r.leaf() << YAML::Value;
      custom(i, e, false);
    } else {
      const std::optional<std::string> v = value(i);
      if (!v) continue;
      e << YAML::Key << r.leaf() << YAML::Value << *v;
    }
    if (docs) e << YAML::Comment(comment(r));
  }
  for (std::size_t k = 0; k < open.size(); ++k) e << YAML::EndMap;
  e << YAML::EndMap;
}

namespace {
std::string cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}
}  // namespace

std::string markdown(const std::vector<const FieldInfo*>& rows, const std::function<std::string(std::size_t)>& value) {
  std::string md = "| key | unit | default | range | calibration | meaning |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const FieldInfo& r = *rows[i];
    if (r.type == FieldType::Section) {
      md += "| **`" + r.key + "`** | | | | | " + cell(r.doc) + " |\n";
      continue;
    }
    const bool numeric = r.type == FieldType::Real || r.type == FieldType::Angle || r.type == FieldType::Int ||
                         r.type == FieldType::OptionalReal;
    std::string range = numeric ? r.range.str() : "";
    if (!r.choices.empty()) {
      for (std::size_t k = 0; k < r.choices.size(); ++k) range += (k ? ", " : "") + r.choices[k];
    }
    if (r.type == FieldType::Bool) range = "true, false";
    const std::string def = value(i);
    md += "| `" + r.key + "` | " + cell(r.unit) + " | " + (r.required ? "required" : def.empty() ? "—" : "`" + cell(def) + "`") +
          " | " + cell(range) + " | " + (r.calibratable ? r.calibration.str() : "") + " | " + cell(r.doc) + " |\n";
  }
  return md;
}

}  // namespace detail
}  // namespace ibis::io
