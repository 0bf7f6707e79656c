#include "ibis/replay/inject.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/io/zip.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstring>

#include "ibis/core/rng.h"
#include "ibis/faults/fault_injector.h"
#include "ibis/io/files.h"
#include "ibis/replay/recorded_log.h"
#include "observation_codec.h"

namespace ibis::replay {
namespace {

using namespace mrpt::obs;

constexpr double kSameTime_s = 1e-6;

/// The entries of one step, held until its frame is complete.
class Injector {
 public:
  Injector(const SensorSuiteSpec& sensors, const LabelMap& labels, const std::vector<faults::FaultSpec>& faults,
           const GeodeticOrigin& origin, std::uint64_t seed)
      : sensors_(sensors), codec_(sensors, labels), injector_(faults, sensors, origin, Rng(seed).child("replay")) {
    ideal_.scan.range_m.assign(static_cast<std::size_t>(sensors.scanner.beams), sensors.scanner.range_max_m);
    ideal_.scan.valid.assign(ideal_.scan.range_m.size(), 0);
    ideal_.ranges.resize(sensors.rangefinders.size());
    ideal_.radars.resize(sensors.radars.size());
    ideal_.bumpers.resize(sensors.bumpers.size());
    delivered_ = ideal_;
  }
  void add(const RawlogEntry& e);
  void flush();
  std::vector<std::shared_ptr<mrpt::serialization::CSerializable>> out;
  InjectStats stats;
  [[nodiscard]] const faults::FaultInjector& injector() const { return injector_; }

 private:
  void observe(const CObservation& o, double t);
  bool encodeObservation(CObservation& o);
  void rewriteRecord(CObservationRawDAQ& rec, const std::vector<bool>& kept);

  const SensorSuiteSpec& sensors_;
  ObservationCodec codec_;
  faults::FaultInjector injector_;
  SensorFrame ideal_, delivered_;
  std::vector<std::shared_ptr<mrpt::serialization::CSerializable>> held_;
  std::vector<Update> updates_;
  std::optional<Pose2> truth_;
  std::optional<double> t0_unix_, step_t_;
  double last_t_{0.0};
  bool records_{false};
};

void Injector::add(const RawlogEntry& e) {
  ++stats.entries_in;
  // A step closes when an entry's first observation is at another time (a sensory frame is one step).
  auto one = [&](const CObservation& o, bool first) {
    if (o.sensorLabel == kStepRecordLabel && dynamic_cast<const CObservationRawDAQ*>(&o) != nullptr) {
      records_ = true;
      const auto& rec = dynamic_cast<const CObservationRawDAQ&>(o);
      if (rec.CNTRIN_double.size() >= 2) step_t_ = rec.CNTRIN_double[1];
      return;
    }
    const std::optional<double> u = unixTime(o.timestamp);
    if (u && !t0_unix_) t0_unix_ = *u;
    const double t = u ? *u - *t0_unix_ : last_t_;
    if (first && !records_ && step_t_ && std::abs(t - *step_t_) > kSameTime_s) flush();
    if (!step_t_) step_t_ = t;
    last_t_ = t;
    observe(o, t);
  };
  if (auto o = std::dynamic_pointer_cast<CObservation>(e.object)) {
    one(*o, true);
  } else if (auto sf = std::dynamic_pointer_cast<CSensoryFrame>(e.object)) {
    bool first = true;
    for (const auto& so : *sf) {
      if (!so) continue;
      one(*so, first);
      first = false;
    }
  } else if (auto acts = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(e.object)) {
    (void)acts;  // actions: odometry, which no fault applies to; copied unchanged
  }
  held_.push_back(e.object);
  if (auto o = std::dynamic_pointer_cast<CObservation>(e.object); o && o->sensorLabel == kStepRecordLabel) flush();
}

void Injector::observe(const CObservation& o, double t) { (void)codec_.decode(o, t, updates_, truth_); }

bool Injector::encodeObservation(CObservation& o) {
  if (!codec_.route(o).used_class) return true;
  mrpt::io::CMemoryStream before;
  mrpt::serialization::archiveFrom(before) << o;
  const bool keep = codec_.encode(o, ideal_, delivered_);
  if (!keep) {
    ++stats.observations_withheld;
    return false;
  }
  mrpt::io::CMemoryStream after;
  mrpt::serialization::archiveFrom(after) << o;
  if (before.getTotalBytesCount() != after.getTotalBytesCount() ||
      std::memcmp(before.getRawBufferData(), after.getRawBufferData(), before.getTotalBytesCount()) != 0)
    ++stats.observations_changed;
  return true;
}

void Injector::rewriteRecord(CObservationRawDAQ& rec, const std::vector<bool>& kept) {
  // The record's full-precision values: those of the delivered readings for what changed.
  std::vector<double> times(rec.CNTRIN_double.begin(), rec.CNTRIN_double.begin() + 2), values;
  std::size_t slot = 0, off = 0;
  for (const auto& h : held_) {
    std::vector<std::shared_ptr<CObservation>> obs;
    if (auto o = std::dynamic_pointer_cast<CObservation>(h); o && o.get() != &rec) obs.push_back(o);
    for (const auto& o : obs) {
      const std::size_t n = payloadSize(*o);
      const bool keep = slot < kept.size() && kept[slot];
      if (keep && 2 + slot < rec.CNTRIN_double.size()) times.push_back(rec.CNTRIN_double[2 + slot]);
      if (keep && off + n <= rec.AIN_double.size()) {
        const auto* s = dynamic_cast<const CObservation2DRangeScan*>(o.get());
        for (std::size_t k = 0; k < n; ++k) {
          double v = rec.AIN_double[off + k];
          // Only what the schedule changed: the rest keeps the record's full precision.
          if (s != nullptr && n == delivered_.scan.range_m.size() &&
              delivered_.scan.range_m[k] != ideal_.scan.range_m[k])
            v = delivered_.scan.range_m[k];
          if (const auto* r = dynamic_cast<const CObservationRange*>(o.get())) {
            const std::size_t id = r->sensedData[k].sensorID;
            if (id < delivered_.ranges.size() && delivered_.ranges[id].fresh &&
                delivered_.ranges[id].range_m != ideal_.ranges[id].range_m)
              v = delivered_.ranges[id].range_m;
          }
          values.push_back(v);
        }
      }
      off += keep ? n : 0;
      ++slot;
    }
  }
  rec.CNTRIN_double = times;
  rec.AIN_double = values;
}

void Injector::flush() {
  if (held_.empty()) return;
  for (auto* r : {&ideal_.scan.fresh, &ideal_.gps.fresh, &ideal_.compass.fresh, &ideal_.inclinometer.fresh,
                  &ideal_.imu.fresh, &ideal_.odometry.fresh})
    *r = false;
  for (auto& r : ideal_.ranges) r.fresh = false;
  for (auto& r : ideal_.radars) r.fresh = false;
  for (auto& b : ideal_.bumpers) b.fresh = false;
  for (const Update& u : updates_) applyUpdate(u, ideal_);
  const double t = step_t_.value_or(last_t_);
  ideal_.t_s = t;
  injector_.apply(ideal_, t, delivered_);
  std::vector<bool> kept;
  for (auto& h : held_) {
    if (auto sf = std::dynamic_pointer_cast<CSensoryFrame>(h)) {
      for (std::size_t i = sf->size(); i-- > 0;)
        if (!encodeObservation(*sf->getObservationByIndex(i))) sf->eraseByIndex(i);
      out.push_back(h);
    } else if (auto o = std::dynamic_pointer_cast<CObservation>(h)) {
      if (o->sensorLabel == kStepRecordLabel && std::dynamic_pointer_cast<CObservationRawDAQ>(o)) {
        rewriteRecord(*std::dynamic_pointer_cast<CObservationRawDAQ>(o), kept);
        out.push_back(h);
        continue;
      }
      const bool keep = encodeObservation(*o);
      kept.push_back(keep);
      if (keep) out.push_back(h);
    } else {
      out.push_back(h);
    }
  }
  held_.clear();
  updates_.clear();
  step_t_.reset();
}

}  // namespace

InjectStats injectRawlog(const std::string& in_path, const SensorSuiteSpec& sensors, const LabelMap& labels,
                         const std::vector<faults::FaultSpec>& faults, const GeodeticOrigin& origin, std::uint64_t seed,
                         const std::string& out_path) {
  RawlogReader reader(in_path);
  Injector inj(sensors, labels, faults, origin, seed);
  RawlogEntry e;
  while (reader.next(e)) inj.add(e);
  if (reader.entries() == 0) failUnreadable(reader);
  inj.flush();
  mrpt::io::CMemoryStream mem;
  auto arch = mrpt::serialization::archiveFrom(mem);
  for (const auto& o : inj.out) arch << *o;
  std::vector<std::uint8_t> bytes(static_cast<const std::uint8_t*>(mem.getRawBufferData()),
                                  static_cast<const std::uint8_t*>(mem.getRawBufferData()) + mem.getTotalBytesCount());
  if (reader.gzipped()) {
    std::vector<std::uint8_t> gz;
    if (!mrpt::io::zip::compress_gz_data_block(bytes, gz, 6)) throw io::OutputError(out_path, "gzip compression failed");
    bytes.swap(gz);
  }
  io::writeFileAtomically(out_path, std::string(bytes.begin(), bytes.end()));
  InjectStats s = inj.stats;
  s.entries_out = inj.out.size();
  s.ledger_csv = inj.injector().ledger().toCsv();
  s.read_message = reader.message();
  return s;
}

GeodeticOrigin logOrigin(const RecordedLog& log) {
  if (!log.first_fix) return GeodeticOrigin{};
  return {log.first_fix->latitude_deg, log.first_fix->longitude_deg, log.first_fix->altitude_m};
}

}  // namespace ibis::replay
