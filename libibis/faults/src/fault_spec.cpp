#include "ibis/faults/fault_spec.h"
#include "ibis/core/format.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ibis/io/yaml.h"

namespace ibis::faults {
namespace {

using T = FaultType;

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// The parameter keys of a type for a sensor kind (beyond sensor, type, onset_s, end_s, beams_deg).
std::vector<std::string> paramKeys(T t, SensorKind k) {
  switch (t) {
    case T::Noise:
      if (k == SensorKind::Compass) return {"sigma_rad", "sigma_deg"};
      if (k == SensorKind::Imu) return {"sigma_radps", "sigma_degps"};
      return {"sigma_m"};
    case T::Bias:
      if (k == SensorKind::Compass) return {"bias_rad", "bias_deg"};
      if (k == SensorKind::Imu) return {"bias_radps", "bias_degps"};
      return {"bias_m"};
    case T::Scale: return {"scale"};
    case T::MaxRangeGlitch:
    case T::Spurious: return {"probability"};
    case T::Intermittent: return {"period_s", "duty"};
    case T::Delayed: return {"delay_s"};
    case T::Slow: return {"rate_factor"};
    case T::Jump: return {"east_m", "north_m"};
    case T::Drift: return {"drift_east_mps", "drift_north_mps"};
    case T::Jam: return {"jam_duration_s", "jam_sigma_m", "jam_flap_probability"};
    default: return {};
  }
}

bool beamWise(T t) {
  return t == T::CommError || t == T::Noise || t == T::Bias || t == T::Scale || t == T::MaxRangeGlitch ||
         t == T::Spurious;
}

/// Exactly one of key_rad / key_deg (an angle or an angular rate), returned in rad (/s).
double angleParam(const io::Node& n, const std::string& key_rad, const std::string& key_deg, bool positive) {
  const bool r = n.has(key_rad), d = n.has(key_deg);
  if (r == d) n.fail("give exactly one of " + key_rad + ", " + key_deg);
  const std::string key = r ? key_rad : key_deg;
  const double lim = r ? 2.0 * M_PI : 360.0;
  const double v = n.requireDouble(key, positive ? 0.0 : -lim, lim);
  if (positive && !(v > 0.0)) n.at(key).fail("must be > 0, got " + format::exact(v));
  return r ? v : deg2rad(v);
}

bool takesFaults(SensorKind k) { return !applicableTypes(k).empty(); }

FaultSpec parseOne(const io::Node& n, const SensorSuiteSpec& s, const SensorRegistry& registry) {
  n.expectMap();
  FaultSpec f;
  f.where = n.where();

  // --- which sensor
  const io::Node sn = n.at("sensor");
  f.sensor = sn.asString();
  const SensorInfo* sensor = registry.find(f.sensor);
  if (sensor == nullptr || !takesFaults(sensor->id.kind))
    sn.fail("unknown sensor '" + f.sensor + "'; sensors that take faults: " + registry.namesList(takesFaults));
  f.id = sensor->id;

  // --- which type
  const io::Node tn = n.at("type");
  const std::string type = tn.asString();
  bool found = false;
  for (T t : allFaultTypes())
    if (type == toString(t)) {
      f.type = t;
      found = true;
    }
  if (!found) {
    std::vector<std::string> names;
    for (T t : allFaultTypes()) names.push_back(toString(t));
    tn.fail("unknown fault type '" + type + "'; known types: " + joined(names));
  }
  if (!applies(f.type, f.id.kind)) {
    std::vector<std::string> names;
    for (T t : applicableTypes(f.id.kind)) names.push_back(toString(t));
    tn.fail("fault type '" + type + "' does not apply to " + toString(f.id.kind) + " '" + f.sensor +
            "'; types for a " + toString(f.id.kind) + ": " + joined(names));
  }

  // --- keys: common + the type's parameters
  std::vector<std::string> allowed{"sensor", "type", "onset_s", "end_s"};
  if (f.id.kind == SensorKind::Scanner && beamWise(f.type)) allowed.push_back("beams_deg");
  for (const auto& k : paramKeys(f.type, f.id.kind)) allowed.push_back(k);
  n.allowKeys(allowed);

  f.onset_s = n.requireDouble("onset_s", 0.0);
  if (n.has("end_s")) {
    const double e = n.requireDouble("end_s", 0.0);
    if (!(e > f.onset_s)) n.at("end_s").fail("must be > onset_s (" + format::exact(f.onset_s) + "), got " + format::exact(e));
    f.end_s = e;
  }

  if (const auto b = n.find("beams_deg")) {
    const std::vector<double> v = b->asDoubles();
    if (v.size() != 2) b->fail("needs [from_deg, to_deg], got " + std::to_string(v.size()) + " values");
    const double half = rad2deg(0.5 * s.scanner.fov_rad) + 1e-9;
    for (std::size_t i = 0; i < 2; ++i)
      if (std::fabs(v[i]) > half)
        (*b)[i].fail("beam angle " + format::exact(v[i]) + " deg lies outside the scanner's field of view [-" +
                     format::exact(half - 1e-9) + ", " + format::exact(half - 1e-9) + "] deg");
    if (v[0] > v[1]) b->fail("from_deg must be <= to_deg, got [" + format::exact(v[0]) + ", " + format::exact(v[1]) + "]");
    int covered = 0;
    for (int i = 0; i < s.scanner.beams; ++i) {
      const double a = rad2deg(s.scanner.beamAngle(i));
      if (a >= v[0] - 1e-6 && a <= v[1] + 1e-6) ++covered;
    }
    if (covered == 0) b->fail("no scanner beam lies within [" + format::exact(v[0]) + ", " + format::exact(v[1]) + "] deg");
    f.beams_deg = std::make_pair(v[0], v[1]);
  }

  const double inf = io::Node::kInf;
  switch (f.type) {
    case T::Noise:
      if (f.id.kind == SensorKind::Compass) f.sigma_rad = angleParam(n, "sigma_rad", "sigma_deg", true);
      else if (f.id.kind == SensorKind::Imu) f.sigma_radps = angleParam(n, "sigma_radps", "sigma_degps", true);
      else {
        f.sigma_m = n.requireDouble("sigma_m", 0.0, 1000.0);
        if (!(f.sigma_m > 0.0)) n.at("sigma_m").fail("must be > 0, got " + format::exact(f.sigma_m));
      }
      break;
    case T::Bias:
      if (f.id.kind == SensorKind::Compass) f.bias_rad = angleParam(n, "bias_rad", "bias_deg", false);
      else if (f.id.kind == SensorKind::Imu) f.bias_radps = angleParam(n, "bias_radps", "bias_degps", false);
      else f.bias_m = n.requireDouble("bias_m", -1000.0, 1000.0);
      break;
    case T::Scale:
      f.scale = n.requireDouble("scale", 0.0, 100.0);
      if (!(f.scale > 0.0)) n.at("scale").fail("must be > 0, got " + format::exact(f.scale));
      break;
    case T::MaxRangeGlitch:
    case T::Spurious: f.probability = n.requireDouble("probability", 0.0, 1.0); break;
    case T::Intermittent:
      f.period_s = n.requireDouble("period_s", 0.0, inf);
      if (!(f.period_s > 0.0)) n.at("period_s").fail("must be > 0, got " + format::exact(f.period_s));
      f.duty = n.requireDouble("duty", 0.0, 1.0);
      if (!(f.duty > 0.0)) n.at("duty").fail("must be in (0, 1] (the fraction of each period with no data), got 0");
      break;
    case T::Delayed:
      f.delay_s = n.requireDouble("delay_s", 0.0, 60.0);
      if (!(f.delay_s > 0.0)) n.at("delay_s").fail("must be > 0, got " + format::exact(f.delay_s));
      break;
    case T::Slow: f.rate_factor = n.requireDouble("rate_factor", 1.0, 1e6); break;
    case T::Jump:
      f.east_m = n.getDouble("east_m", 0.0, -1e5, 1e5);
      f.north_m = n.getDouble("north_m", 0.0, -1e5, 1e5);
      if (f.east_m == 0.0 && f.north_m == 0.0) n.fail("a jump needs a non-zero east_m or north_m");
      break;
    case T::Drift:
      f.drift_east_mps = n.getDouble("drift_east_mps", 0.0, -100.0, 100.0);
      f.drift_north_mps = n.getDouble("drift_north_mps", 0.0, -100.0, 100.0);
      if (f.drift_east_mps == 0.0 && f.drift_north_mps == 0.0)
        n.fail("a drift needs a non-zero drift_east_mps or drift_north_mps");
      break;
    case T::Jam:
      f.jam_duration_s = n.requireDouble("jam_duration_s", 0.0, inf);
      f.jam_sigma_m = n.getDouble("jam_sigma_m", 0.0, 0.0, 1000.0);
      f.jam_flap_probability = n.getDouble("jam_flap_probability", 0.0, 0.0, 1.0);
      break;
    default: break;
  }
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
  static const std::vector<FaultType> ranging{T::CommError,      T::Off,      T::Stuck,        T::Noise,
                                              T::Bias,           T::Scale,    T::MaxRangeGlitch, T::Spurious,
                                              T::Intermittent,   T::Delayed,  T::Slow};
  static const std::vector<FaultType> radar{T::Off, T::Stuck, T::Spurious};
  static const std::vector<FaultType> bumper{T::Off, T::Stuck};
  static const std::vector<FaultType> gps{T::NoFix, T::Jump,         T::Drift,   T::Jam, T::Delayed,
                                          T::Off,   T::Stuck,        T::Noise,   T::Intermittent, T::Slow};
  static const std::vector<FaultType> heading{T::Bias, T::Noise, T::Stuck, T::Off};
  switch (k) {
    case SensorKind::Scanner:
    case SensorKind::Rangefinder: return ranging;
    case SensorKind::Radar: return radar;
    case SensorKind::Bumper: return bumper;
    case SensorKind::Gps: return gps;
    case SensorKind::Compass:
    case SensorKind::Imu: return heading;
    case SensorKind::Inclinometer:
    case SensorKind::Odometry: break;
  }
  static const std::vector<FaultType> none;
  return none;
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
  std::ostringstream os;
  for (const FaultSpec& f : faults) {
    os << "- {sensor: \"" << f.sensor << "\", type: " << toString(f.type) << ", onset_s: " << format::exact(f.onset_s);
    if (f.end_s) os << ", end_s: " << format::exact(*f.end_s);
    if (f.beams_deg) os << ", beams_deg: [" << format::exact(f.beams_deg->first) << ", " << format::exact(f.beams_deg->second) << "]";
    switch (f.type) {
      case T::Noise:
        if (f.id.kind == SensorKind::Compass) os << ", sigma_rad: " << format::exact(f.sigma_rad);
        else if (f.id.kind == SensorKind::Imu) os << ", sigma_radps: " << format::exact(f.sigma_radps);
        else os << ", sigma_m: " << format::exact(f.sigma_m);
        break;
      case T::Bias:
        if (f.id.kind == SensorKind::Compass) os << ", bias_rad: " << format::exact(f.bias_rad);
        else if (f.id.kind == SensorKind::Imu) os << ", bias_radps: " << format::exact(f.bias_radps);
        else os << ", bias_m: " << format::exact(f.bias_m);
        break;
      case T::Scale: os << ", scale: " << format::exact(f.scale); break;
      case T::MaxRangeGlitch:
      case T::Spurious: os << ", probability: " << format::exact(f.probability); break;
      case T::Intermittent: os << ", period_s: " << format::exact(f.period_s) << ", duty: " << format::exact(f.duty); break;
      case T::Delayed: os << ", delay_s: " << format::exact(f.delay_s); break;
      case T::Slow: os << ", rate_factor: " << format::exact(f.rate_factor); break;
      case T::Jump: os << ", east_m: " << format::exact(f.east_m) << ", north_m: " << format::exact(f.north_m); break;
      case T::Drift:
        os << ", drift_east_mps: " << format::exact(f.drift_east_mps) << ", drift_north_mps: " << format::exact(f.drift_north_mps);
        break;
      case T::Jam:
        os << ", jam_duration_s: " << format::exact(f.jam_duration_s) << ", jam_sigma_m: " << format::exact(f.jam_sigma_m)
           << ", jam_flap_probability: " << format::exact(f.jam_flap_probability);
        break;
      default: break;
    }
    os << "}\n";
  }
  return os.str();
}

}  // namespace ibis::faults
