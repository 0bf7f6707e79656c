#include "ibis/replay/recorded_log.h"

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <cmath>

#include "observation_codec.h"

namespace ibis::replay {
namespace {

using namespace mrpt::obs;

constexpr double kSameTime_s = 1e-6;        ///< observations this close form one step
constexpr double kSyntheticPeriod_s = 0.1;  ///< per entry, for logs without time stamps
constexpr std::size_t kRecordSearchSteps = 1000;  ///< an ibis log has its first step record sooner

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

class Builder {
 public:
  Builder(RecordedLog& log, const SensorSuiteSpec& sensors, const LabelMap& labels)
      : log_(log), sensors_(sensors), codec_(sensors, labels) {
    log_.matched.assign(codec_.registry().all().size(), 0);
  }
  void entry(const RawlogEntry& e);
  void finish();

 private:
  void retime();
  struct Pending {
    std::size_t first_update, updates, payload;
    const CObservation* obs;  ///< valid until the step closes (the entry is kept alive)
  };
  void observation(const CObservation& o, std::size_t entry);
  void action(const CActionRobotMovement2D& a, std::optional<double> t_s);
  double relativeTime(const mrpt::Clock::time_point& stamp, std::size_t entry);
  void openStepAt(double t_s, std::size_t entry);
  void closeStep();
  void stepRecord(const CObservationRawDAQ& rec);
  void patch(LogStep& step, const std::vector<double>& times, const std::vector<double>& values);
  void count(const std::vector<Update>& updates, std::size_t from);

  RecordedLog& log_;
  const SensorSuiteSpec& sensors_;
  ObservationCodec codec_;
  std::optional<LogStep> open_;
  std::vector<Pending> pending_;
  std::vector<std::shared_ptr<mrpt::serialization::CSerializable>> alive_;  ///< entries of the open step
  std::vector<std::pair<CActionRobotMovement2D::Ptr, std::size_t>> deferred_actions_;
  std::optional<double> t0_unix_;
  double last_t_s_{0.0}, min_t_s_{0.0}, max_t_s_{0.0}, scan_coverage_sum_{0.0};
  long scans_{0};
  bool seen_record_{false};
  bool foreign_{false};  ///< no step record in the first steps: a log not written by ibis
  std::size_t steps_since_record_{0};
};

double Builder::relativeTime(const mrpt::Clock::time_point& stamp, std::size_t entry) {
  const std::optional<double> t = unixTime(stamp);
  if (!t0_unix_) {
    log_.synthetic_time = !t.has_value();
    t0_unix_ = t.value_or(0.0);
    log_.t0_unix_s = *t0_unix_;
  }
  if (log_.synthetic_time) return static_cast<double>(entry) * kSyntheticPeriod_s;
  if (!t) return last_t_s_;  // an observation without a stamp: the latest time
  min_t_s_ = std::min(min_t_s_, *t - *t0_unix_);
  max_t_s_ = std::max(max_t_s_, *t - *t0_unix_);
  return *t - *t0_unix_;
}

void Builder::entry(const RawlogEntry& e) {
  if (auto o = std::dynamic_pointer_cast<CObservation>(e.object)) {
    log_.format = log_.format.empty() || log_.format == "observations" ? "observations" : "mixed";
    if (!foreign_) alive_.push_back(e.object);
    observation(*o, e.index);
  } else if (auto sf = std::dynamic_pointer_cast<CSensoryFrame>(e.object)) {
    log_.format = log_.format.empty() || log_.format == "sensory frames" ? "sensory frames" : "mixed";
    if (!foreign_) alive_.push_back(e.object);
    for (const auto& so : *sf)
      if (so) observation(*so, e.index);
  } else if (auto acts = std::dynamic_pointer_cast<CActionCollection>(e.object)) {
    for (std::size_t i = 0; i < acts->size(); ++i) {
      auto a = std::dynamic_pointer_cast<CActionRobotMovement2D>(acts->get(i));
      if (!a) {
        ++log_.skipped[shortClassName(acts->get(i)->GetRuntimeClass()->className)];
        continue;
      }
      const std::optional<double> t = unixTime(a->timestamp);
      if (t && t0_unix_ && !log_.synthetic_time)
        action(*a, *t - *t0_unix_);
      else
        deferred_actions_.emplace_back(a, e.index);  // placed at the next observation's time
    }
  } else {
    ++log_.skipped[e.class_name];
  }
}

void Builder::action(const CActionRobotMovement2D& a, std::optional<double> t_s) {
  const double t = t_s.value_or(last_t_s_);
  if (!open_ || (!seen_record_ && std::abs(t - open_->t_s) > kSameTime_s)) openStepAt(t, 0);
  const std::size_t from = open_->updates.size();
  if (codec_.decodeAction(a, t, open_->updates) == 0) ++log_.skipped["CActionRobotMovement2D"];
  count(open_->updates, from);
  if (!foreign_) pending_.push_back({from, open_->updates.size() - from, 0, nullptr});
}

void Builder::openStepAt(double t_s, std::size_t entry) {
  closeStep();
  open_ = LogStep{};
  open_->t_s = open_->frame_t_s = t_s;
  open_->entry = entry;
  last_t_s_ = std::max(last_t_s_, t_s);
}

void Builder::closeStep() {
  if (!open_) return;
  if (!seen_record_) {  // time-grouped steps stay "open" in pending_ until a record could claim them
    log_.steps.push_back(std::move(*open_));
    ++steps_since_record_;
  }
  open_.reset();
}

void Builder::observation(const CObservation& o, std::size_t entry) {
  Route& route = codec_.route(o);
  if (o.sensorLabel == kStepRecordLabel) {
    if (const auto* rec = dynamic_cast<const CObservationRawDAQ*>(&o)) return stepRecord(*rec);
  }
  ++route.seen;
  const double t = relativeTime(o.timestamp, entry);
  for (auto& [a, e] : deferred_actions_) action(*a, t);
  deferred_actions_.clear();
  if (!route.used_class) {
    ++route.skipped;
    return;
  }
  if (!open_ || (!seen_record_ && std::abs(t - open_->t_s) > kSameTime_s)) {
    if (!seen_record_ && steps_since_record_ > kRecordSearchSteps) {  // no ibis records: stop tracking
      foreign_ = true;
      pending_.clear();
      alive_.clear();
    }
    openStepAt(t, entry);
  }
  last_t_s_ = std::max(last_t_s_, t);
  const std::size_t from = open_->updates.size();
  const int taken = codec_.decode(o, t, open_->updates, open_->truth);
  if (taken == 0) ++route.unmatched;
  if (dynamic_cast<const CObservationRobotPose*>(&o) != nullptr && taken > 0) ++log_.truth_matched;
  if (dynamic_cast<const CObservation2DRangeScan*>(&o) != nullptr && from < open_->updates.size()) {
    scan_coverage_sum_ += static_cast<double>(codec_.lastScanCovered()) / sensors_.scanner.beams;
    log_.scan_beams_recorded = codec_.lastScanBeams();
    ++scans_;
  }
  count(open_->updates, from);
  if (!foreign_) pending_.push_back({from, open_->updates.size() - from, payloadSize(o), &o});
}

void Builder::count(const std::vector<Update>& updates, std::size_t from) {
  const auto& all = codec_.registry().all();
  for (std::size_t i = from; i < updates.size(); ++i) {
    const SensorInfo& s = codec_.registry().at(updates[i].id);
    ++log_.matched[static_cast<std::size_t>(&s - all.data())];
    if (const auto* g = std::get_if<GpsReading>(&updates[i].reading); g && g->fix_quality > 0 && !log_.first_fix)
      log_.first_fix = *g;
  }
}

void Builder::stepRecord(const CObservationRawDAQ& rec) {
  if (foreign_) return;
  if (!seen_record_) {
    // The first record: the time-grouped steps since the log's start are this one step.
    LogStep merged;
    bool first = true;
    for (std::size_t i = log_.steps.size() - steps_since_record_; i < log_.steps.size(); ++i) {
      LogStep& s = log_.steps[i];
      if (first) merged.entry = s.entry, first = false;
      for (auto& u : s.updates) merged.updates.push_back(std::move(u));
      if (s.truth) merged.truth = s.truth;
    }
    log_.steps.resize(log_.steps.size() - steps_since_record_);
    if (open_) {
      if (first) merged.entry = open_->entry;
      for (auto& u : open_->updates) merged.updates.push_back(std::move(u));
      if (open_->truth) merged.truth = open_->truth;
    }
    open_ = std::move(merged);
    // pending_ indexes were relative to each step: rebuild them over the merged updates.
    std::size_t at = 0;
    for (auto& p : pending_) p.first_update = at, at += p.updates;
    seen_record_ = true;
    log_.exact = true;
  }
  if (!open_) open_ = LogStep{};
  patch(*open_, rec.CNTRIN_double, rec.AIN_double);
  log_.steps.push_back(std::move(*open_));
  open_.reset();
  pending_.clear();
  alive_.clear();
  steps_since_record_ = 0;
}

void Builder::patch(LogStep& step, const std::vector<double>& times, const std::vector<double>& values) {
  if (times.size() < 2 + pending_.size()) return;  // not a record of this layout: keep the stamps
  step.t_s = times[0];
  step.frame_t_s = times[1];
  last_t_s_ = std::max(last_t_s_, step.t_s);
  std::size_t off = 0;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const Pending& p = pending_[i];
    const double* v = off + p.payload <= values.size() ? values.data() + off : nullptr;
    for (std::size_t u = p.first_update; u < p.first_update + p.updates; ++u) {
      std::visit(Overloaded{[&](auto& r) { r.t_s = times[2 + i]; }}, step.updates[u].reading);
      if (v == nullptr || p.obs == nullptr) continue;
      if (auto* s = std::get_if<ScanReading>(&step.updates[u].reading); s && s->range_m.size() == p.payload)
        for (std::size_t k = 0; k < p.payload; ++k) s->range_m[k] = v[k];
      if (auto* r = std::get_if<RangeReading>(&step.updates[u].reading)) {
        const auto* ro = dynamic_cast<const CObservationRange*>(p.obs);
        const int idx = step.updates[u].id.index;
        for (std::size_t m = 0; ro != nullptr && m < ro->sensedData.size(); ++m)
          if (ro->sensedData[m].sensorID == idx) r->range_m = v[m];
      }
      if (auto* o = std::get_if<OdometryReading>(&step.updates[u].reading); o && p.payload == 3)
        o->X_OB = Pose2{v[0], v[1], v[2]};
    }
    off += p.payload;
  }
}

void Builder::retime() {
  if (log_.exact || log_.steps.empty()) return;
  // Simulated datasets stamp their frames with the wall clock of a tight loop (micro-seconds
  // apart): such a log has no usable time, so its steps are 0.1 s apart.
  const double span = log_.steps.back().t_s - log_.steps.front().t_s;
  const bool bogus = log_.steps.size() > 10 && span < 1e-3 * static_cast<double>(log_.steps.size());
  if (bogus) log_.synthetic_time = true;
  // Times from the first time stamp of the replayed observations (they may be stored out of
  // order; a comment or an unused sensor may carry a stamp of another epoch).
  double t_min = log_.steps.front().t_s;
  for (const LogStep& st : log_.steps) t_min = std::min(t_min, st.t_s);
  for (std::size_t i = 0; i < log_.steps.size(); ++i) {
    LogStep& st = log_.steps[i];
    const double t = bogus ? static_cast<double>(i) * kSyntheticPeriod_s : st.t_s - t_min;
    for (Update& u : st.updates) std::visit([&](auto& r) { r.t_s = t + (r.t_s - st.t_s); }, u.reading);
    if (bogus)
      for (Update& u : st.updates) std::visit([&](auto& r) { r.t_s = t; }, u.reading);
    st.t_s = st.frame_t_s = t;
  }
  if (!bogus) log_.t0_unix_s += t_min;
}

void Builder::finish() {
  for (const auto& r : codec_.routes()) {
    if (r->seen > 0) log_.found[r->key] += r->seen;
    if (r->skipped > 0) log_.skipped[r->class_name] += r->skipped;
    if (r->unmatched > 0) log_.unmatched[r->key] += r->unmatched;
  }
  for (auto& [a, e] : deferred_actions_) action(*a, std::nullopt);
  deferred_actions_.clear();
  if (seen_record_ && open_ && !open_->updates.empty()) log_.steps.push_back(std::move(*open_));  // a cut-off last step
  open_.reset();
  closeStep();
  log_.scan_coverage = scans_ > 0 ? scan_coverage_sum_ / static_cast<double>(scans_) : 0.0;
  retime();
  double t_last = 0.0;
  for (const LogStep& st : log_.steps) t_last = std::max(t_last, st.t_s);
  log_.duration_s = log_.steps.empty() ? max_t_s_ - min_t_s_ : t_last - log_.steps.front().t_s;
  if (log_.format.empty()) log_.format = "observations";
}

}  // namespace

RecordedLog readRecordedLog(const std::string& path, const SensorSuiteSpec& sensors, const LabelMap& labels) {
  RecordedLog log;
  log.path = path;
  log.label_source = labels.source;
  RawlogReader reader(path);
  Builder b(log, sensors, labels);
  RawlogEntry e;
  while (reader.next(e)) b.entry(e);
  if (reader.entries() == 0) failUnreadable(reader);
  b.finish();
  log.entries = reader.entries();
  log.end = reader.end();
  log.end_message = reader.message();
  return log;
}

long matchedCount(const RecordedLog& log, const SensorSuiteSpec& sensors, SensorId id) {
  const SensorRegistry reg(sensors);
  const SensorInfo& s = reg.at(id);
  const auto i = static_cast<std::size_t>(&s - reg.all().data());
  return i < log.matched.size() ? log.matched[i] : 0;
}

void applyUpdate(const Update& u, SensorFrame& f) {
  const auto k = static_cast<std::size_t>(u.id.index);
  std::visit(Overloaded{[&](const ScanReading& r) { f.scan = r; },
                        [&](const RangeReading& r) { f.ranges[k] = r; },
                        [&](const RadarReading& r) { f.radars[k] = r; },
                        [&](const BumperReading& r) { f.bumpers[k] = r; },
                        [&](const GpsReading& r) { f.gps = r; },
                        [&](const CompassReading& r) { f.compass = r; },
                        [&](const InclinometerReading& r) { f.inclinometer = r; },
                        [&](const ImuReading& r) { f.imu = r; },
                        [&](const OdometryReading& r) { f.odometry = r; }},
             u.reading);
}

}  // namespace ibis::replay
