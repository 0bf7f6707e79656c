#pragma once
/// Applies a fault schedule between the ideal sensors and the controller:
///   SensorSuite::sample(truth, t, ideal);  injector.apply(ideal, t, delivered);  controller sees `delivered`.
/// The delivered frame has exactly the shape and flags of a normal frame (sizes, `fresh`, `t_s`,
/// `valid`/`echo`, the sensors' own clamping), so the controller cannot tell a simulated fault
/// from a real one. How each type acts (on samples, i.e. when the ideal reading is fresh):
///  - comm_error: scanner beams (all, or beams_deg) read 0.01 m with valid = 1; a rangefinder reads
///    0.01 m with echo = true; samples keep their rate;
///  - off: nothing is delivered (fresh = false, t_s and the values stay those of the last delivery);
///  - stuck: samples keep coming (fresh, t_s advance) but carry the values of the last delivery
///    before onset (or of the first sample when nothing was delivered before);
///  - noise / bias / scale: range += N(0, sigma) / += bias / *= scale on returns (valid beams,
///    echo = true); compass yaw and IMU gyro z likewise; GPS noise moves the fix east/north;
///    a result above range_max becomes "no return", one below 0 is 0; values below range_min stay
///    (the controller's envelope filter is what must catch them);
///  - max_range_glitch: each (beam) sample with probability p reads range_max with no return;
///  - spurious: each (beam) sample with probability p is a return at U(range_min, range_max);
///    a radar's presence flips with probability p;
///  - intermittent: in each period_s (counted from onset) the first duty * period_s deliver nothing;
///  - delayed: the delivered sample is the newest ideal sample at least delay_s old, stamped with
///    its arrival time (ideal samples are buffered from construction, so the delay starts at onset);
///  - slow: only samples 0, k, 2k, ... (k = rate_factor, counted from onset) are delivered;
///  - GPS no_fix: fix_quality 0, 0 satellites; jump: the fix moves by (east_m, north_m); drift: by
///    (drift_east_mps, drift_north_mps) * (t - onset); jam: no fix for jam_duration_s, then noise
///    jam_sigma_m per axis and each sample without fix with probability jam_flap_probability.
///    Offsets are applied in ENU about the world's geodetic origin (sensors::geodeticToEnu /
///    enuToGeodetic, WGS-84).
/// Randomness: one stream per fault, run_rng.child("fault/<sensor>/<type>") (a repeat of the same
/// sensor and type: "fault/<sensor>/<type>#<k>"), independent of the fault's place in the list.
/// apply() does not allocate after construction (buffers are sized from the sensor specs), except
/// for the ledger's onset/end events.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ibis/core/readings.h"
#include "ibis/core/rng.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/faults/fault_spec.h"
#include "ibis/core/geodetic.h"

namespace ibis::faults {

/// Ground truth of one fault in force.
struct ActiveFault {
  std::size_t index{0};             ///< into FaultInjector::faults()
  const FaultSpec* spec{nullptr};
};

/// What failed when, as the injector saw it happen (for the runner's logs).
struct FaultLedger {
  enum class Event { Onset, End };
  struct Entry {
    double t_s{0.0};       ///< the step at which the change took effect
    Event event{Event::Onset};
    std::size_t fault{0};  ///< index into the schedule
    std::string sensor;
    FaultType type{FaultType::CommError};
  };
  std::vector<Entry> entries;
  /// "t_s,event,fault,sensor,type\n" then one line per entry.
  [[nodiscard]] std::string toCsv() const;
};
[[nodiscard]] const char* toString(FaultLedger::Event e);

class FaultInjector {
 public:
  FaultInjector(std::vector<FaultSpec> faults, const SensorSuiteSpec& sensors, const GeodeticOrigin& origin,
                const Rng& run_rng);
  ~FaultInjector();
  FaultInjector(FaultInjector&&) noexcept;
  FaultInjector& operator=(FaultInjector&&) noexcept;

  /// `ideal`: this step's ideal frame (SensorSuite::sample); `delivered` receives what the
  /// controller sees. Call once per simulation step with increasing t_s.
  void apply(const SensorFrame& ideal, double t_s, SensorFrame& delivered);

  [[nodiscard]] const std::vector<FaultSpec>& faults() const { return faults_; }
  [[nodiscard]] bool isActive(std::size_t fault, double t_s) const { return faults_.at(fault).activeAt(t_s); }
  /// Faults in force at t_s (onset_s <= t_s < end_s). The second form fills `out` without allocating
  /// once its capacity suffices.
  [[nodiscard]] std::vector<ActiveFault> active(double t_s) const;
  void active(double t_s, std::vector<ActiveFault>& out) const;
  /// Bit i set: fault i in force (faults 0..63).
  [[nodiscard]] std::uint64_t activeMask(double t_s) const;
  [[nodiscard]] const FaultLedger& ledger() const { return ledger_; }

  /// A sensor whose delivered values stop depending on its ideal values for good at `from_s`:
  /// the onset of a permanent `off`, or of a permanent `comm_error` on every beam of the scanner
  /// or on a rangefinder (whatever else acts on the channel: later faults see only the sentinel,
  /// earlier ones are overwritten). From then on apply() reads only the ideal sample's time stamp
  /// and freshness, so the simulation need not compute its values
  /// (sensors::SensorSuite::skipValuesFrom). Scanner, rangefinders, radars and bumpers.
  struct Replaced {
    SensorId sensor;
    double from_s{0.0};
  };
  [[nodiscard]] std::vector<Replaced> valuesReplacedForGood() const;

 private:
  struct Impl;
  std::vector<FaultSpec> faults_;
  FaultLedger ledger_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ibis::faults
