#include "ibis/faults/fault_injector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "ibis/sensors/sensor_suite.h"

namespace ibis::faults {
namespace {

using T = FaultType;

/// What a channel's value faults need to know about their sensor and the step.
struct Env {
  double range_min_m{0.0};
  double range_max_m{0.0};
  double t_s{0.0};
  const GeodeticOrigin* origin{nullptr};
};

template <class R>
struct FaultRt {
  FaultRt(std::size_t i, const FaultSpec* s, Rng r) : index(i), spec(s), rng(r) {}
  std::size_t index;
  const FaultSpec* spec;
  Rng rng;
  R snapshot{};            // stuck
  bool has_snapshot{false};
  long long slow_seen{0};  // slow: samples that reached it since onset
  long long slow_next{0};  // slow: samples delivered since onset
  std::vector<R> ring;     // delayed: ideal samples, oldest overwritten
  std::size_t head{0}, count{0};
  double last_out_t_s{-std::numeric_limits<double>::infinity()};
  std::vector<std::uint8_t> beams;  // scanner: 1 = beam affected
};

template <class R>
struct Channel {
  std::vector<FaultRt<R>> faults;
  int delayed{-1};  // index into faults of the (single) delayed fault
  R work{};
  R last{};
  bool any_delivered{false};
  Env env;
};

/// Values of src into dst, keeping dst's sample time and freshness.
template <class R>
void copyValues(const R& src, R& dst) {
  const double t = dst.t_s;
  const bool fresh = dst.fresh;
  dst = src;
  dst.t_s = t;
  dst.fresh = fresh;
}

// --- value faults, one overload per reading type

void setBeam(ScanReading& r, std::size_t i, double v, const Env& e) {
  v = std::max(0.0, v);
  if (v > e.range_max_m) {
    r.range_m[i] = e.range_max_m;
    r.valid[i] = 0;
  } else {
    r.range_m[i] = v;
  }
}

void applyValue(FaultRt<ScanReading>& f, ScanReading& r, const Env& e) {
  const FaultSpec& s = *f.spec;
  for (std::size_t i = 0; i < r.range_m.size(); ++i) {
    if (!f.beams[i]) continue;
    switch (s.type) {
      case T::CommError:
        r.range_m[i] = kCommErrorSentinelM;
        r.valid[i] = 1;
        break;
      case T::Noise:
        if (r.valid[i]) setBeam(r, i, r.range_m[i] + f.rng.gaussian(0.0, s.sigma_m), e);
        break;
      case T::Bias:
        if (r.valid[i]) setBeam(r, i, r.range_m[i] + s.bias_m, e);
        break;
      case T::Scale:
        if (r.valid[i]) setBeam(r, i, r.range_m[i] * s.scale, e);
        break;
      case T::MaxRangeGlitch:
        if (f.rng.bernoulli(s.probability)) {
          r.range_m[i] = e.range_max_m;
          r.valid[i] = 0;
        }
        break;
      case T::Spurious:
        if (f.rng.bernoulli(s.probability)) {
          r.range_m[i] = f.rng.uniform(e.range_min_m, e.range_max_m);
          r.valid[i] = 1;
        }
        break;
      default: break;
    }
  }
}

void setRange(RangeReading& r, double v, const Env& e) {
  v = std::max(0.0, v);
  if (v > e.range_max_m) {
    r.range_m = e.range_max_m;
    r.echo = false;
  } else {
    r.range_m = v;
  }
}

void applyValue(FaultRt<RangeReading>& f, RangeReading& r, const Env& e) {
  const FaultSpec& s = *f.spec;
  switch (s.type) {
    case T::CommError:
      r.range_m = kCommErrorSentinelM;
      r.echo = true;
      break;
    case T::Noise:
      if (r.echo) setRange(r, r.range_m + f.rng.gaussian(0.0, s.sigma_m), e);
      break;
    case T::Bias:
      if (r.echo) setRange(r, r.range_m + s.bias_m, e);
      break;
    case T::Scale:
      if (r.echo) setRange(r, r.range_m * s.scale, e);
      break;
    case T::MaxRangeGlitch:
      if (f.rng.bernoulli(s.probability)) {
        r.range_m = e.range_max_m;
        r.echo = false;
      }
      break;
    case T::Spurious:
      if (f.rng.bernoulli(s.probability)) {
        r.range_m = f.rng.uniform(e.range_min_m, e.range_max_m);
        r.echo = true;
      }
      break;
    default: break;
  }
}

void applyValue(FaultRt<RadarReading>& f, RadarReading& r, const Env&) {
  if (f.spec->type == T::Spurious && f.rng.bernoulli(f.spec->probability)) r.presence = !r.presence;
}

void applyValue(FaultRt<BumperReading>&, BumperReading&, const Env&) {}

void shiftFix(GpsReading& g, double east_m, double north_m, const Env& e) {
  Vec3 p = sensors::geodeticToEnu(*e.origin, g.latitude_deg, g.longitude_deg, g.altitude_m);
  p.x() += east_m;
  p.y() += north_m;
  sensors::enuToGeodetic(*e.origin, p, g.latitude_deg, g.longitude_deg, g.altitude_m);
}

void loseFix(GpsReading& g) {
  g.fix_quality = 0;
  g.satellites = 0;
}

void applyValue(FaultRt<GpsReading>& f, GpsReading& g, const Env& e) {
  const FaultSpec& s = *f.spec;
  const double since = e.t_s - s.onset_s;
  switch (s.type) {
    case T::Noise: {
      const double de = f.rng.gaussian(0.0, s.sigma_m), dn = f.rng.gaussian(0.0, s.sigma_m);
      shiftFix(g, de, dn, e);
      break;
    }
    case T::NoFix: loseFix(g); break;
    case T::Jump: shiftFix(g, s.east_m, s.north_m, e); break;
    case T::Drift: shiftFix(g, s.drift_east_mps * since, s.drift_north_mps * since, e); break;
    case T::Jam:
      if (since < s.jam_duration_s) {
        loseFix(g);
      } else {
        if (s.jam_sigma_m > 0.0) {
          const double de = f.rng.gaussian(0.0, s.jam_sigma_m), dn = f.rng.gaussian(0.0, s.jam_sigma_m);
          shiftFix(g, de, dn, e);
        }
        if (f.rng.bernoulli(s.jam_flap_probability)) loseFix(g);
      }
      break;
    default: break;
  }
}

void applyValue(FaultRt<CompassReading>& f, CompassReading& c, const Env&) {
  if (f.spec->type == T::Bias) c.yaw_rad = wrapAngle(c.yaw_rad + f.spec->bias_rad);
  if (f.spec->type == T::Noise) c.yaw_rad = wrapAngle(c.yaw_rad + f.rng.gaussian(0.0, f.spec->sigma_rad));
}

void applyValue(FaultRt<ImuReading>& f, ImuReading& r, const Env&) {
  if (f.spec->type == T::Bias) r.gyro_z_radps += f.spec->bias_radps;
  if (f.spec->type == T::Noise) r.gyro_z_radps += f.rng.gaussian(0.0, f.spec->sigma_radps);
}

/// One sensor through its faults: which sample (if any) is delivered this step, with which values.
template <class R>
void process(Channel<R>& ch, const R& ideal, double t_s) {
  if (ch.faults.empty()) {
    ch.last = ideal;
    return;
  }
  FaultRt<R>* delayed = ch.delayed >= 0 ? &ch.faults[static_cast<std::size_t>(ch.delayed)] : nullptr;
  if (!ideal.fresh && delayed == nullptr) {
    // Nothing to deliver and nothing to buffer: no fault acts (each acts on a delivery only).
    ch.last.fresh = false;
    return;
  }
  ch.env.t_s = t_s;
  bool deliver = ideal.fresh;
  ch.work = ideal;
  if (delayed != nullptr) {
    FaultRt<R>& f = *delayed;
    if (ideal.fresh) {  // buffer every ideal sample, so the delay is in force from onset on
      f.ring[f.head] = ideal;
      f.head = (f.head + 1) % f.ring.size();
      f.count = std::min(f.count + 1, f.ring.size());
    }
    if (f.spec->activeAt(t_s)) {
      deliver = false;
      const double cutoff = t_s - f.spec->delay_s + 1e-9;
      for (std::size_t k = 0; k < f.count; ++k) {  // newest first
        const R& s = f.ring[(f.head + f.ring.size() - 1 - k) % f.ring.size()];
        if (s.t_s > cutoff) continue;
        if (s.t_s > f.last_out_t_s) {
          ch.work = s;
          ch.work.t_s = t_s;  // the interface stamps a sample when it arrives
          f.last_out_t_s = s.t_s;
          deliver = true;
        }
        break;
      }
    }
  }
  for (FaultRt<R>& f : ch.faults) {
    if (&f == delayed) continue;
    const FaultSpec& s = *f.spec;
    if (!s.activeAt(t_s)) continue;
    switch (s.type) {
      case T::Off: deliver = false; break;
      case T::Intermittent:
        // +1e-9: a sample on a phase boundary falls on the later side despite rounding in t_s.
        if (std::fmod(t_s - s.onset_s + 1e-9, s.period_s) < s.duty * s.period_s) deliver = false;
        break;
      case T::Slow:
        if (deliver) {
          const long long i = f.slow_seen++;
          if (static_cast<double>(i) + 1e-9 >= static_cast<double>(f.slow_next) * s.rate_factor) ++f.slow_next;
          else deliver = false;
        }
        break;
      case T::Stuck:
        if (deliver) {
          if (!f.has_snapshot) {
            f.snapshot = ch.any_delivered ? ch.last : ch.work;
            f.has_snapshot = true;
          }
          copyValues(f.snapshot, ch.work);
        }
        break;
      default:
        if (deliver) applyValue(f, ch.work, ch.env);
        break;
    }
  }
  if (deliver) {
    ch.last = ch.work;
    ch.last.fresh = true;
    ch.any_delivered = true;
  } else {
    ch.last.fresh = false;
  }
}

/// The sensor's sample rate (a delayed fault buffers one delay's worth of samples); bumpers are
/// sampled every simulation step.
double rateOf(const FaultSpec& f, const SensorRegistry& registry) {
  const double r = registry.at(f.id).rate_hz;
  return r > 0.0 ? r : 1000.0;
}

}  // namespace

const char* toString(FaultLedger::Event e) { return e == FaultLedger::Event::Onset ? "onset" : "end"; }

std::string FaultLedger::toCsv() const {
  std::ostringstream os;
  os << "t_s,event,fault,sensor,type\n";
  for (const Entry& e : entries)
    os << e.t_s << ',' << toString(e.event) << ',' << e.fault << ',' << e.sensor << ',' << toString(e.type) << '\n';
  return os.str();
}

struct FaultInjector::Impl {
  Channel<ScanReading> scan;
  std::vector<Channel<RangeReading>> ranges;
  std::vector<Channel<RadarReading>> radars;
  std::vector<Channel<BumperReading>> bumpers;
  Channel<GpsReading> gps;
  Channel<CompassReading> compass;
  Channel<ImuReading> imu;
  std::vector<std::uint8_t> was_active;
  std::size_t n_ranges{0}, n_radars{0}, n_bumpers{0};
  GeodeticOrigin origin;
};

namespace {

template <class R>
void addFault(Channel<R>& ch, std::size_t index, const FaultSpec& f, const Rng& run_rng, double rate_hz,
              const R& prototype) {
  // Keyed by sensor and type, not by the fault's place in the list (common random numbers: adding
  // a fault on another sensor does not change this one's draws); a repeat on the same sensor and
  // type gets "#<k>".
  std::size_t repeat = 0;
  for (const FaultRt<R>& other : ch.faults) repeat += other.spec->type == f.type ? 1 : 0;
  const std::string stream = "fault/" + f.sensor + "/" + std::string(toString(f.type)) +
                             (repeat > 0 ? "#" + std::to_string(repeat) : std::string());
  ch.faults.emplace_back(index, &f, run_rng.child(stream));
  FaultRt<R>& rt = ch.faults.back();
  rt.snapshot = prototype;
  if (f.type == T::Delayed) {
    // Samples within one delay plus margin (the sensor's own clock may jitter by a step).
    const auto n = static_cast<std::size_t>(std::ceil(f.delay_s * rate_hz)) + 4;
    rt.ring.assign(n, prototype);
    ch.delayed = static_cast<int>(ch.faults.size()) - 1;
  }
  ch.work = prototype;
  ch.last = prototype;
}

}  // namespace

FaultInjector::FaultInjector(std::vector<FaultSpec> faults, const SensorSuiteSpec& s,
                             const GeodeticOrigin& origin, const Rng& run_rng)
    : faults_(std::move(faults)), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.origin = origin;
  m.n_ranges = s.rangefinders.size();
  m.n_radars = s.radars.size();
  m.n_bumpers = s.bumpers.size();
  m.ranges.resize(m.n_ranges);
  m.radars.resize(m.n_radars);
  m.bumpers.resize(m.n_bumpers);
  m.was_active.assign(faults_.size(), 0);
  ledger_.entries.reserve(2 * faults_.size());

  ScanReading scan_proto;
  scan_proto.range_m.assign(static_cast<std::size_t>(s.scanner.beams), s.scanner.range_max_m);
  scan_proto.valid.assign(static_cast<std::size_t>(s.scanner.beams), 0);
  m.scan.env = Env{s.scanner.range_min_m, s.scanner.range_max_m, 0.0, &m.origin};
  for (std::size_t k = 0; k < m.n_ranges; ++k)
    m.ranges[k].env = Env{s.rangefinders[k].range_min_m, s.rangefinders[k].range_max_m, 0.0, &m.origin};
  m.gps.env = Env{0.0, 0.0, 0.0, &m.origin};

  const SensorRegistry registry(s);
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    IBIS_CHECK(applies(f.type, f.id.kind), "fault type does not apply to the sensor kind: " + describe(f));
    const auto k = static_cast<std::size_t>(f.id.index);
    const double rate = rateOf(f, registry);
    switch (f.id.kind) {
      case SensorKind::Scanner: {
        addFault(m.scan, i, f, run_rng, rate, scan_proto);
        auto& rt = m.scan.faults.back();
        rt.beams.assign(scan_proto.range_m.size(), f.beams_deg ? 0 : 1);
        if (f.beams_deg)
          for (int b = 0; b < s.scanner.beams; ++b) {
            const double a = rad2deg(s.scanner.beamAngle(b));
            if (a >= f.beams_deg->first - 1e-6 && a <= f.beams_deg->second + 1e-6)
              rt.beams[static_cast<std::size_t>(b)] = 1;
          }
        break;
      }
      case SensorKind::Rangefinder:
        IBIS_CHECK(k < m.n_ranges, "fault names a rangefinder index outside the suite");
        addFault(m.ranges[k], i, f, run_rng, rate, RangeReading{});
        break;
      case SensorKind::Radar:
        IBIS_CHECK(k < m.n_radars, "fault names a radar index outside the suite");
        addFault(m.radars[k], i, f, run_rng, rate, RadarReading{});
        break;
      case SensorKind::Bumper:
        IBIS_CHECK(k < m.n_bumpers, "fault names a bumper index outside the suite");
        addFault(m.bumpers[k], i, f, run_rng, rate, BumperReading{});
        break;
      case SensorKind::Gps: addFault(m.gps, i, f, run_rng, rate, GpsReading{}); break;
      case SensorKind::Compass: addFault(m.compass, i, f, run_rng, rate, CompassReading{}); break;
      case SensorKind::Imu: addFault(m.imu, i, f, run_rng, rate, ImuReading{}); break;
      case SensorKind::Inclinometer:
      case SensorKind::Odometry: break;  // no fault types apply (checked above)
    }
  }
  // The pointers in the channels refer to faults_'s elements: faults_ is never resized again.
}

FaultInjector::~FaultInjector() = default;
FaultInjector::FaultInjector(FaultInjector&&) noexcept = default;
FaultInjector& FaultInjector::operator=(FaultInjector&&) noexcept = default;

void FaultInjector::apply(const SensorFrame& ideal, double t_s, SensorFrame& out) {
  Impl& m = *impl_;
  IBIS_CHECK(ideal.ranges.size() == m.n_ranges && ideal.radars.size() == m.n_radars &&
                 ideal.bumpers.size() == m.n_bumpers,
             "the ideal frame does not match the sensor suite the injector was built for");
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const bool a = faults_[i].activeAt(t_s);
    if (a != (m.was_active[i] != 0))
      ledger_.entries.push_back({t_s, a ? FaultLedger::Event::Onset : FaultLedger::Event::End, i, faults_[i].sensor,
                                 faults_[i].type});
    m.was_active[i] = a ? 1 : 0;
  }
  out = ideal;  // no allocation once out has the suite's sizes
  if (!m.scan.faults.empty()) {
    IBIS_CHECK(ideal.scan.range_m.size() == m.scan.work.range_m.size() &&
                   ideal.scan.valid.size() == m.scan.work.range_m.size(),
               "the ideal scan does not match the scanner spec");
    process(m.scan, ideal.scan, t_s);
    out.scan = m.scan.last;
  }
  for (std::size_t k = 0; k < m.n_ranges; ++k)
    if (!m.ranges[k].faults.empty()) {
      process(m.ranges[k], ideal.ranges[k], t_s);
      out.ranges[k] = m.ranges[k].last;
    }
  for (std::size_t k = 0; k < m.n_radars; ++k)
    if (!m.radars[k].faults.empty()) {
      process(m.radars[k], ideal.radars[k], t_s);
      out.radars[k] = m.radars[k].last;
    }
  for (std::size_t k = 0; k < m.n_bumpers; ++k)
    if (!m.bumpers[k].faults.empty()) {
      process(m.bumpers[k], ideal.bumpers[k], t_s);
      out.bumpers[k] = m.bumpers[k].last;
    }
  if (!m.gps.faults.empty()) {
    process(m.gps, ideal.gps, t_s);
    out.gps = m.gps.last;
  }
  if (!m.compass.faults.empty()) {
    process(m.compass, ideal.compass, t_s);
    out.compass = m.compass.last;
  }
  if (!m.imu.faults.empty()) {
    process(m.imu, ideal.imu, t_s);
    out.imu = m.imu.last;
  }
}

std::vector<FaultInjector::Replaced> FaultInjector::valuesReplacedForGood() const {
  const Impl& m = *impl_;
  std::vector<Replaced> out;
  // The earliest onset among the channel's faults that replace every value for good.
  auto add = [&out](SensorKind kind, std::size_t index, const auto& channel, auto replaces) {
    std::optional<double> from;
    for (const auto& f : channel.faults)
      if (!f.spec->end_s && replaces(f)) from = std::min(from.value_or(f.spec->onset_s), f.spec->onset_s);
    if (from) out.push_back({SensorId{kind, static_cast<int>(index)}, *from});
  };
  const auto off = [](const auto& f) { return f.spec->type == T::Off; };
  const auto off_or_comm = [](const auto& f) { return f.spec->type == T::Off || f.spec->type == T::CommError; };
  add(SensorKind::Scanner, 0, m.scan, [](const FaultRt<ScanReading>& f) {
    const bool every_beam = std::all_of(f.beams.begin(), f.beams.end(), [](std::uint8_t b) { return b != 0; });
    return f.spec->type == T::Off || (f.spec->type == T::CommError && every_beam);
  });
  for (std::size_t k = 0; k < m.n_ranges; ++k) add(SensorKind::Rangefinder, k, m.ranges[k], off_or_comm);
  for (std::size_t k = 0; k < m.n_radars; ++k) add(SensorKind::Radar, k, m.radars[k], off);
  for (std::size_t k = 0; k < m.n_bumpers; ++k) add(SensorKind::Bumper, k, m.bumpers[k], off);
  return out;
}

std::vector<ActiveFault> FaultInjector::active(double t_s) const {
  std::vector<ActiveFault> out;
  active(t_s, out);
  return out;
}

void FaultInjector::active(double t_s, std::vector<ActiveFault>& out) const {
  out.clear();
  for (std::size_t i = 0; i < faults_.size(); ++i)
    if (faults_[i].activeAt(t_s)) out.push_back({i, &faults_[i]});
}

std::uint64_t FaultInjector::activeMask(double t_s) const {
  std::uint64_t m = 0;
  for (std::size_t i = 0; i < faults_.size() && i < 64; ++i)
    if (faults_[i].activeAt(t_s)) m |= std::uint64_t{1} << i;
  return m;
}

}  // namespace ibis::faults
