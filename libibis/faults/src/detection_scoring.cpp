#include "ibis/faults/detection_scoring.h"

#include <algorithm>
#include <cmath>

namespace ibis::faults {
namespace {

using T = FaultType;
constexpr double kInf = std::numeric_limits<double>::infinity();

double periodOf(const FaultSpec& f, const SensorSuiteSpec& s) {
  if (f.id.kind == SensorKind::Scanner) return 1.0 / s.scanner.rate_hz;
  return 1.0 / s.rangefinders.at(static_cast<std::size_t>(f.id.index)).rate_hz;
}

double silenceLimit(double period_s, const DetectorThresholds& th) {
  return th.silence_timeout_periods * period_s + th.silence_margin_s;
}

}  // namespace

const char* toString(Detectability d) {
  switch (d) {
    case Detectability::Detectable: return "detectable";
    case Detectability::UndetectableByDesign: return "undetectable_by_design";
    case Detectability::TooShort: return "too_short";
    case Detectability::Unmonitored: return "unmonitored";
  }
  return "?";
}

Detectability detectability(const FaultSpec& f, const SensorSuiteSpec& s, const DetectorThresholds& th) {
  if (f.id.kind != SensorKind::Scanner && f.id.kind != SensorKind::Rangefinder) return Detectability::Unmonitored;
  const double period = periodOf(f, s);
  const double limit = silenceLimit(period, th);
  const double duration = f.end_s ? *f.end_s - f.onset_s : kInf;
  switch (f.type) {
    case T::CommError: {
      if (f.id.kind == SensorKind::Scanner && f.beams_deg) {
        int covered = 0;
        for (int i = 0; i < s.scanner.beams; ++i) {
          const double a = rad2deg(s.scanner.beamAngle(i));
          if (a >= f.beams_deg->first - 1e-6 && a <= f.beams_deg->second + 1e-6) ++covered;
        }
        if (covered < std::max(1.0, th.scanner_sentinel_fraction * s.scanner.beams) - 1e-9)
          return Detectability::UndetectableByDesign;
      }
      return duration >= period ? Detectability::Detectable : Detectability::TooShort;
    }
    case T::Off: return duration > limit ? Detectability::Detectable : Detectability::TooShort;
    case T::Intermittent:
      return std::min(f.duty * f.period_s, duration) > limit ? Detectability::Detectable : Detectability::TooShort;
    case T::Slow:
      if (std::ceil(f.rate_factor - 1e-9) * period <= limit) return Detectability::UndetectableByDesign;
      return duration > limit ? Detectability::Detectable : Detectability::TooShort;
    default: return Detectability::UndetectableByDesign;
  }
}

DetectionScorer::DetectionScorer(std::vector<FaultSpec> faults, const SensorSuiteSpec& s, const DetectorThresholds& th)
    : faults_(std::move(faults)) {
  const std::size_t slots = 1 + s.rangefinders.size();
  prev_flag_.assign(slots, false);
  slot_name_.reserve(slots);
  slot_name_.push_back(s.scanner.name);
  slot_timeout_s_.push_back(silenceLimit(1.0 / s.scanner.rate_hz, th));
  for (const auto& r : s.rangefinders) {
    slot_name_.push_back(r.name);
    slot_timeout_s_.push_back(silenceLimit(1.0 / r.rate_hz, th));
  }
  score_.faults.reserve(faults_.size());
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    FaultScore fs;
    fs.fault = i;
    fs.sensor = f.sensor;
    fs.type = f.type;
    fs.detectability = detectability(f, s, th);
    score_.faults.push_back(fs);
    const int slot = slotOf(f);
    slot_.push_back(slot);
    window_end_s_.push_back(slot < 0 ? -kInf
                                     : (f.end_s ? *f.end_s + slot_timeout_s_[static_cast<std::size_t>(slot)] : kInf));
  }
}

int DetectionScorer::slotOf(const FaultSpec& f) const {
  if (f.id.kind == SensorKind::Scanner) return 0;
  if (f.id.kind == SensorKind::Rangefinder) return 1 + f.id.index;
  return -1;
}

void DetectionScorer::step(double t_s, bool scanner_flagged, const std::vector<bool>& rf_flagged) {
  any_step_ = true;
  last_t_s_ = t_s;
  for (std::size_t slot = 0; slot < prev_flag_.size(); ++slot) {
    const bool flag = slot == 0 ? scanner_flagged : (slot - 1 < rf_flagged.size() && rf_flagged[slot - 1]);
    if (flag && !prev_flag_[slot]) {
      bool fault_in_force = false;
      for (std::size_t i = 0; i < faults_.size(); ++i)
        if (slot_[i] == static_cast<int>(slot) && faults_[i].activeAt(t_s)) fault_in_force = true;
      if (!fault_in_force) score_.false_alarm_events.push_back({slot_name_[slot], t_s});
    }
    prev_flag_[slot] = flag;
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    FaultScore& fs = score_.faults[i];
    if (t_s >= faults_[i].onset_s) fs.injected = true;
    if (fs.flagged || slot_[i] < 0 || t_s < faults_[i].onset_s || t_s > window_end_s_[i]) continue;
    if (prev_flag_[static_cast<std::size_t>(slot_[i])]) {
      fs.flagged = true;
      fs.flagged_at_s = t_s;
      fs.latency_s = t_s - faults_[i].onset_s;
    }
  }
}

DetectionScore DetectionScorer::finish() const {
  DetectionScore r = score_;
  r.false_alarms = static_cast<int>(r.false_alarm_events.size());
  double sum = 0.0;
  for (const FaultScore& f : r.faults) {
    if (!f.injected) continue;
    ++r.faults_injected;
    switch (f.detectability) {
      case Detectability::Detectable:
        ++r.detectable;
        if (f.flagged) {
          ++r.detected;
          r.latencies_s.push_back(f.latency_s);
          sum += f.latency_s;
          r.latency_max_s = std::isnan(r.latency_max_s) ? f.latency_s : std::max(r.latency_max_s, f.latency_s);
        } else {
          ++r.missed;
        }
        break;
      case Detectability::UndetectableByDesign:
        ++r.undetectable_by_design;
        if (f.flagged) ++r.undetectable_flagged;
        break;
      case Detectability::TooShort:
        ++r.too_short;
        if (f.flagged) ++r.undetectable_flagged;
        break;
      case Detectability::Unmonitored: ++r.unmonitored; break;
    }
  }
  if (!r.latencies_s.empty()) r.latency_mean_s = sum / static_cast<double>(r.latencies_s.size());
  return r;
}

}  // namespace ibis::faults
