#include "ibis/faults/fault_spec.h"
#include "ibis/core/format.h"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "ibis/io/field_table.h"
#include "ibis/io/yaml.h"

namespace ibis::faults {
namespace {

using T = FaultType;

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

using F = FaultSpec;
using io::Range;
using K = SensorKind;
const std::vector<K> kRanging{K::Scanner, K::Rangefinder};
constexpr double kMaxTimeS = 1e6;  // generous upper bound of fault times

/// A parameter of a fault type: its row, the sensor kinds it is for (empty: every kind of the type)
/// and, for angles, the key of the same quantity in the other unit (exactly one of the two is given).
struct Param {
  Param(io::Field<F> f, std::vector<K> o = {}, const char* one = nullptr) : field(std::move(f)), only(std::move(o)), one_of(one) {}
  io::Field<F> field;
  std::vector<K> only;
  const char* one_of;
};

/// One table per fault type: its name, the sensor kinds it applies to, whether it may be limited to
/// some scanner beams (beams_deg), how it acts, and its parameters.
struct FaultTypeRow {
  T type;
  std::vector<K> kinds;
  bool beam_wise;
  const char* acts;
  std::vector<Param> params;
};

/// An angle (or rate) kept in radians, given either as `key_rad` or as `key_deg`.
std::vector<Param> anglePair(const char* key_rad, const char* key_deg, double& (*ref)(F&), const char* unit_rad,
                             const char* unit_deg, bool positive, K kind, const char* doc) {
  const Range rad = positive ? Range::above(0, 2.0 * M_PI) : Range::closed(-2.0 * M_PI, 2.0 * M_PI);
  const Range deg = positive ? Range::above(0, 360) : Range::closed(-360, 360);
  return {Param{io::real<F>(key_rad, ref, unit_rad, rad, doc), {kind}, key_deg},
          Param{io::angle<F>(key_deg, ref, deg, std::string(doc) + " (in degrees)", unit_deg).aliasOf(), {kind}, key_rad}};
}

std::vector<Param> noiseParams() {
  std::vector<Param> p{{io::real<F>(IBIS_FIELD(F, sigma_m), "m", Range::above(0, 1000), "standard deviation of the added noise (GPS: per horizontal axis)").req(),
                        {K::Scanner, K::Rangefinder, K::Gps}}};
  for (auto& x : anglePair("sigma_rad", "sigma_deg", IBIS_MEMBER(F, sigma_rad), "rad", "deg", true, K::Compass, "yaw noise"))
    p.push_back(x);
  for (auto& x : anglePair("sigma_radps", "sigma_degps", IBIS_MEMBER(F, sigma_radps), "rad/s", "deg/s", true, K::Imu, "gyro z noise"))
    p.push_back(x);
  return p;
}

std::vector<Param> biasParams() {
  std::vector<Param> p{{io::real<F>(IBIS_FIELD(F, bias_m), "m", Range::closed(-1000, 1000), "offset added to every range").req(), kRanging}};
  for (auto& x : anglePair("bias_rad", "bias_deg", IBIS_MEMBER(F, bias_rad), "rad", "deg", false, K::Compass, "yaw offset"))
    p.push_back(x);
  for (auto& x : anglePair("bias_radps", "bias_degps", IBIS_MEMBER(F, bias_radps), "rad/s", "deg/s", false, K::Imu, "gyro z offset"))
    p.push_back(x);
  return p;
}

const std::vector<FaultTypeRow>& faultTypeRows() {
  static const std::vector<FaultTypeRow> rows = {
      {T::CommError, kRanging, true, "the interface delivers the sentinel 0.01 m in place of each range (paper type 1)", {}},
      {T::Off, {K::Scanner, K::Rangefinder, K::Radar, K::Bumper, K::Gps, K::Compass, K::Imu}, false,
       "no fresh samples; the last delivered value stays", {}},
      {T::Stuck, {K::Scanner, K::Rangefinder, K::Radar, K::Bumper, K::Gps, K::Compass, K::Imu}, false,
       "the value delivered at onset repeats while samples keep coming", {}},
      {T::Noise, {K::Scanner, K::Rangefinder, K::Gps, K::Compass, K::Imu}, true, "extra zero-mean Gaussian noise on each value", noiseParams()},
      {T::Bias, {K::Scanner, K::Rangefinder, K::Compass, K::Imu}, true, "a constant offset on each value (paper type 2: plausible but wrong)", biasParams()},
      {T::Scale, kRanging, true, "each range multiplied by scale (paper type 2)",
       {{io::real<F>(IBIS_FIELD(F, scale), "", Range::above(0, 100), "factor on every range").req()}}},
      {T::MaxRangeGlitch, kRanging, true, "each sample reads max range (no echo) with the probability",
       {{io::real<F>(IBIS_FIELD(F, probability), "", Range::closed(0, 1), "per sample (scanner: per beam sample)").req()}}},
      {T::Spurious, {K::Scanner, K::Rangefinder, K::Radar}, true, "a phantom return at U(range_min, range_max) with the probability (radar: presence flips)",
       {{io::real<F>(IBIS_FIELD(F, probability), "", Range::closed(0, 1), "per sample (scanner: per beam sample)").req()}}},
      {T::Intermittent, {K::Scanner, K::Rangefinder, K::Gps}, false, "in each period_s the first duty * period_s deliver nothing",
       {{io::real<F>(IBIS_FIELD(F, period_s), "s", Range::above(0, kMaxTimeS), "length of one on/off cycle").req()},
        {io::real<F>(IBIS_FIELD(F, duty), "", Range::above(0, 1), "fraction of each period with no data").req()}}},
      {T::Delayed, {K::Scanner, K::Rangefinder, K::Gps}, false, "correct values delivered delay_s late (at most one per sensor; acts first)",
       {{io::real<F>(IBIS_FIELD(F, delay_s), "s", Range::above(0, 60), "the delay").req()}}},
      {T::Slow, {K::Scanner, K::Rangefinder, K::Gps}, false, "only every rate_factor-th sample is delivered",
       {{io::real<F>(IBIS_FIELD(F, rate_factor), "", Range::closed(1, 1e6), "the rate is divided by this").req()}}},
      {T::NoFix, {K::Gps}, false, "the GPS reports fix quality 0 (no position)", {}},
      {T::Jump, {K::Gps}, false, "a constant offset (east_m, north_m) of the GPS position from onset (not both 0)",
       {{io::real<F>(IBIS_FIELD(F, east_m), "m", Range::closed(-1e5, 1e5), "offset east")},
        {io::real<F>(IBIS_FIELD(F, north_m), "m", Range::closed(-1e5, 1e5), "offset north")}}},
      {T::Drift, {K::Gps}, false, "a GPS offset growing at (drift_east_mps, drift_north_mps) from onset (not both 0)",
       {{io::real<F>(IBIS_FIELD(F, drift_east_mps), "m/s", Range::closed(-100, 100), "drift east")},
        {io::real<F>(IBIS_FIELD(F, drift_north_mps), "m/s", Range::closed(-100, 100), "drift north")}}},
      {T::Jam, {K::Gps}, false, "GPS lost for jam_duration_s, then a degraded, flapping fix",
       {{io::real<F>(IBIS_FIELD(F, jam_duration_s), "s", Range::closed(0, kMaxTimeS), "total loss for this long after onset").req()},
        {io::real<F>(IBIS_FIELD(F, jam_sigma_m), "m", Range::closed(0, 1000), "then extra noise per horizontal axis")},
        {io::real<F>(IBIS_FIELD(F, jam_flap_probability), "", Range::closed(0, 1), "and each sample loses its fix with this probability")}}},
  };
  return rows;
}

const FaultTypeRow& rowOf(T t) {
  for (const auto& r : faultTypeRows())
    if (r.type == t) return r;
  throw std::logic_error("fault type without a table row");
}

void noParse(const io::Node&, F&) {}
void parseBeams(const io::Node& b, F& f) {
  const std::vector<double> v = b.asDoubles();
  if (v.size() != 2) b.fail("needs [from_deg, to_deg], got " + std::to_string(v.size()) + " values");
  f.beams_deg = std::make_pair(v[0], v[1]);
}
void emitBeams(YAML::Emitter& e, const F& f, bool) {
  e << YAML::Flow << YAML::BeginSeq << io::detail::number(f.beams_deg->first) << io::detail::number(f.beams_deg->second) << YAML::EndSeq;
}

/// The keys every fault has (sensor and type are read first: they choose the table).
std::vector<io::Field<F>> commonRows(bool beams) {
  std::vector<io::Field<F>> r{
      io::custom<F>("sensor", noParse, [](YAML::Emitter& e, const F& f, bool) { e << YAML::DoubleQuoted << f.sensor; }, nullptr, "",
                    "sensor name from the robot file").req(),
      io::custom<F>("type", noParse, [](YAML::Emitter& e, const F& f, bool) { e << toString(f.type); }, nullptr, "", "the fault type").req(),
      io::real<F>(IBIS_FIELD(F, onset_s), "s", Range::closed(0, kMaxTimeS), "the fault acts from this time").req(),
      io::optionalReal<F>(IBIS_FIELD(F, end_s), "s", Range::closed(0, kMaxTimeS), "... until this time (> onset_s; absent: to the end)"),
  };
  if (beams)
    r.push_back(io::custom<F>("beams_deg", parseBeams, emitBeams, [](const F& f) { return f.beams_deg.has_value(); }, "deg",
                              "scanner only: the beams with angles in [from, to] (positive left); absent: all"));
  return r;
}

/// The rows of one fault type on one sensor kind.
std::vector<io::Field<F>> rowsFor(const FaultTypeRow& row, K k) {
  std::vector<io::Field<F>> rows = commonRows(row.beam_wise && k == K::Scanner);
  for (const Param& p : row.params) {
    if (!p.only.empty() && std::find(p.only.begin(), p.only.end(), k) == p.only.end()) continue;
    rows.push_back(p.field);
    if (p.one_of) rows.back().required = false;  // exactly one of the pair: checked after reading
  }
  return rows;
}

/// The table of one fault type on one sensor kind (all built once, on first use).
const io::FieldTable<F>& tableFor(T t, K k) {
  using Tables = std::map<std::pair<T, K>, std::unique_ptr<io::FieldTable<F>>>;
  static const Tables tables = [] {
    Tables m;
    for (const auto& row : faultTypeRows())
      for (K k : row.kinds) m[{row.type, k}] = std::make_unique<io::FieldTable<F>>(rowsFor(row, k));
    return m;
  }();
  return *tables.at({t, k});
}

bool takesFaults(K k) { return !applicableTypes(k).empty(); }

std::string typeNames(const std::vector<T>& types) {
  std::vector<std::string> names;
  for (T t : types) names.push_back(toString(t));
  return joined(names);
}

/// The sensor and the type choose the table of the other keys.
void parseSensorAndType(const io::Node& n, const SensorRegistry& registry, F& f) {
  const io::Node sn = n.at("sensor");
  f.sensor = sn.asString();
  const SensorInfo* sensor = registry.find(f.sensor);
  if (sensor == nullptr || !takesFaults(sensor->id.kind))
    sn.fail("unknown sensor '" + f.sensor + "'; sensors that take faults: " + registry.namesList(takesFaults));
  f.id = sensor->id;
  const io::Node tn = n.at("type");
  const std::string type = tn.asString();
  const auto& all = allFaultTypes();
  const auto it = std::find_if(all.begin(), all.end(), [&](T t) { return type == toString(t); });
  if (it == all.end()) tn.fail("unknown fault type '" + type + "'; known types: " + typeNames(all));
  f.type = *it;
  if (!applies(f.type, f.id.kind))
    tn.fail("fault type '" + type + "' does not apply to " + toString(f.id.kind) + " '" + f.sensor + "'; types for a " +
            toString(f.id.kind) + ": " + typeNames(applicableTypes(f.id.kind)));
}

void checkBeams(const io::Node& b, const SensorSuiteSpec& s, const std::pair<double, double>& v) {
  const double half = rad2deg(0.5 * s.scanner.fov_rad) + 1e-9;
  for (std::size_t i = 0; i < 2; ++i) {
    const double a = i == 0 ? v.first : v.second;
    if (std::fabs(a) > half)
      b[i].fail("beam angle " + format::exact(a) + " deg lies outside the scanner's field of view [-" +
                format::exact(half - 1e-9) + ", " + format::exact(half - 1e-9) + "] deg");
  }
  const std::string range = "[" + format::exact(v.first) + ", " + format::exact(v.second) + "]";
  if (v.first > v.second) b.fail("from_deg must be <= to_deg, got " + range);
  int covered = 0;
  for (int i = 0; i < s.scanner.beams; ++i) {
    const double a = rad2deg(s.scanner.beamAngle(i));
    if (a >= v.first - 1e-6 && a <= v.second + 1e-6) ++covered;
  }
  if (covered == 0) b.fail("no scanner beam lies within " + range + " deg");
}

/// What one row cannot say: the order of onset and end, the beams, one key of an angle pair,
/// a jump or drift that moves.
void checkFault(const io::Node& n, const SensorSuiteSpec& s, const FaultTypeRow& row, const F& f) {
  if (f.end_s && !(*f.end_s > f.onset_s))
    n.at("end_s").fail("must be > onset_s (" + format::exact(f.onset_s) + "), got " + format::exact(*f.end_s));
  if (f.beams_deg) checkBeams(n.at("beams_deg"), s, *f.beams_deg);
  for (const Param& p : row.params)
    if (p.one_of && !p.field.alias && (p.only.empty() || p.only.front() == f.id.kind) && n.has(p.field.key) == n.has(p.one_of))
      n.fail("give exactly one of " + p.field.key + ", " + p.one_of);
  if (f.type == T::Jump && f.east_m == 0.0 && f.north_m == 0.0) n.fail("a jump needs a non-zero east_m or north_m");
  if (f.type == T::Drift && f.drift_east_mps == 0.0 && f.drift_north_mps == 0.0)
    n.fail("a drift needs a non-zero drift_east_mps or drift_north_mps");
}

FaultSpec parseOne(const io::Node& n, const SensorSuiteSpec& s, const SensorRegistry& registry) {
  n.expectMap();
  FaultSpec f;
  f.where = n.where();
  parseSensorAndType(n, registry, f);
  tableFor(f.type, f.id.kind).read(n, f);
  checkFault(n, s, rowOf(f.type), f);
  return f;
}

}  // namespace

const char* toString(FaultType t) {
  switch (t) {
    case T::CommError: return "comm_error";
    case T::Off: return "off";
    case T::Stuck: return "stuck";
    case T::Noise: return "noise";
    case T::Bias: return "bias";
    case T::Scale: return "scale";
    case T::MaxRangeGlitch: return "max_range_glitch";
    case T::Spurious: return "spurious";
    case T::Intermittent: return "intermittent";
    case T::Delayed: return "delayed";
    case T::Slow: return "slow";
    case T::NoFix: return "no_fix";
    case T::Jump: return "jump";
    case T::Drift: return "drift";
    case T::Jam: return "jam";
  }
  return "?";
}

const std::vector<FaultType>& allFaultTypes() {
  static const std::vector<FaultType> all{T::CommError, T::Off,      T::Stuck,   T::Noise,
                                          T::Bias,      T::Scale,    T::MaxRangeGlitch, T::Spurious,
                                          T::Intermittent, T::Delayed, T::Slow,  T::NoFix,
                                          T::Jump,      T::Drift,    T::Jam};
  return all;
}

const std::vector<FaultType>& applicableTypes(SensorKind k) {
  // From the fault-type table, in declaration order.
  static const std::map<SensorKind, std::vector<FaultType>> by_kind = [] {
    std::map<SensorKind, std::vector<FaultType>> m;
    for (const auto& row : faultTypeRows())
      for (SensorKind kind : row.kinds) m[kind].push_back(row.type);
    return m;
  }();
  static const std::vector<FaultType> none;
  const auto it = by_kind.find(k);
  return it == by_kind.end() ? none : it->second;
}

bool applies(FaultType t, SensorKind k) {
  for (FaultType a : applicableTypes(k))
    if (a == t) return true;
  return false;
}

std::vector<FaultSpec> parseFaults(const io::Node& list, const SensorSuiteSpec& sensors) {
  std::vector<FaultSpec> out;
  if (list.isNull()) return out;
  list.expectSequence();
  out.reserve(list.size());
  const SensorRegistry registry(sensors);
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(parseOne(list[i], sensors, registry));
    if (out.back().type == T::Delayed)
      for (std::size_t j = 0; j + 1 < out.size(); ++j)
        if (out[j].type == T::Delayed && out[j].sensor == out.back().sensor)
          list[i].at("type").fail("sensor '" + out.back().sensor + "' already has a delayed fault (fault " +
                                  std::to_string(j) + "); at most one per sensor");
  }
  return out;
}

std::string describe(const FaultSpec& f) {
  std::ostringstream os;
  os << f.sensor;
  if (f.beams_deg) os << "[" << f.beams_deg->first << ".." << f.beams_deg->second << " deg]";
  os << ' ' << toString(f.type) << " from " << f.onset_s << " s";
  if (f.end_s) os << " to " << *f.end_s << " s";
  return os.str();
}

std::string toYaml(const std::vector<FaultSpec>& faults) {
  if (faults.empty()) return "[]\n";
  YAML::Emitter e;
  e << YAML::BeginSeq;
  for (const FaultSpec& f : faults) {
    e << YAML::Flow;
    tableFor(f.type, f.id.kind).write(e, f, false);
  }
  e << YAML::EndSeq;
  return std::string(e.c_str()) + "\n";
}

std::string faultTypesMarkdown() {
  std::string md;
  for (const auto& row : faultTypeRows()) {
    md += "### `" + std::string(toString(row.type)) + "`\n\nHow it acts: " + row.acts + ".\n\nApplies to: ";
    for (std::size_t i = 0; i < row.kinds.size(); ++i) md += std::string(i ? ", " : "") + toString(row.kinds[i]);
    md += row.beam_wise ? " (scanner: optionally only the beams of `beams_deg`).\n\n" : ".\n\n";
    if (row.params.empty()) {
      md += "No parameters beyond `sensor`, `type`, `onset_s`, `end_s`.\n\n";
      continue;
    }
    std::vector<io::Field<F>> rows;
    for (const Param& p : row.params) {
      io::Field<F> f = p.field;
      if (!p.only.empty()) {
        f.doc += " (";
        for (std::size_t i = 0; i < p.only.size(); ++i) f.doc += std::string(i ? ", " : "") + toString(p.only[i]);
        f.doc += ")";
      }
      if (p.one_of) f.doc += std::string("; give exactly one of this and `") + p.one_of + "`";
      rows.push_back(std::move(f));
    }
    md += io::FieldTable<F>(std::move(rows)).markdown(FaultSpec{}) + "\n";
  }
  return md;
}

std::string faultCommonMarkdown() { return io::FieldTable<F>(commonRows(true)).markdown(FaultSpec{}); }

}  // namespace ibis::faults
