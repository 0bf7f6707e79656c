#pragma once
/// The fault vocabulary (docs/faults.md, docs/study.md#48-failure-detection): what can go wrong with
/// one sensor, from when to when, with which parameters. Parsed from an experiment's `faults:`
/// list, e.g.
///   faults:
///     - {sensor: FR, type: comm_error, onset_s: 1.0}
///     - {sensor: scanner, beams_deg: [-50, -20], type: noise, sigma_m: 0.5, onset_s: 2, end_s: 10}
///     - {sensor: gps, type: jump, east_m: 11, north_m: 0, onset_s: 5}
/// A fault acts on samples: it changes (or withholds) the samples the sensor produces while
/// onset_s <= t < end_s. Several faults on one sensor are applied in list order (at most one
/// `delayed` per sensor; it always acts first, since it changes which sample is delivered).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ibis/core/error.h"
#include "ibis/core/sensor_registry.h"
#include "ibis/core/sensor_specs.h"

namespace ibis::io {
class Node;
}

namespace ibis::faults {

/// The value the IBIS sensor interface sends in place of a reading when a sensor cannot be
/// contacted or reports an error (docs/study.md#48-failure-detection, type 1).
constexpr double kCommErrorSentinelM = 0.01;

enum class FaultType {
  CommError,       ///< "comm_error": paper type 1, the interface delivers the sentinel 0.01 m
  Off,             ///< "off": no fresh samples; the last delivered value stays
  Stuck,           ///< "stuck": the value delivered at onset repeats (samples keep coming)
  Noise,           ///< "noise": extra zero-mean Gaussian noise
  Bias,            ///< "bias": constant offset (paper type 2: plausible but wrong)
  Scale,           ///< "scale": values multiplied (paper type 2)
  MaxRangeGlitch,  ///< "max_range_glitch": each sample reads max range / no echo with probability p
  Spurious,        ///< "spurious": phantom return at U(range_min, range_max) with p (radar: presence flips)
  Intermittent,    ///< "intermittent": in each period_s the first duty * period_s deliver nothing
  Delayed,         ///< "delayed": correct values delay_s late
  Slow,            ///< "slow": only every rate_factor-th sample is delivered
  NoFix,           ///< "no_fix": GPS fix_quality 0
  Jump,            ///< "jump": GPS constant offset (east_m, north_m) from onset
  Drift,           ///< "drift": GPS offset growing at (drift_east_mps, drift_north_mps)
  Jam,             ///< "jam": GPS lost for jam_duration_s, then a degraded, flapping fix
};
[[nodiscard]] const char* toString(FaultType t);
/// Every type, in declaration order.
[[nodiscard]] const std::vector<FaultType>& allFaultTypes();

/// The fault types that make sense for a sensor kind (none for the inclinometer and odometry).
[[nodiscard]] const std::vector<FaultType>& applicableTypes(SensorKind k);
[[nodiscard]] bool applies(FaultType t, SensorKind k);

struct FaultSpec {
  std::string sensor;                  ///< sensor name from the robot file
  SensorId id{SensorKind::Rangefinder, 0};  ///< which sensor: kind and index among its kind
  /// Scanner only: the beams L_phi with phi in [first, second] degrees (positive left); all when unset.
  std::optional<std::pair<double, double>> beams_deg;
  FaultType type{FaultType::CommError};
  double onset_s{0.0};
  std::optional<double> end_s;

  // Parameters (only those of `type` are read; the rest keep these neutral values).
  double sigma_m{0.0};          ///< noise (scanner, rangefinder: range; GPS: per horizontal axis)
  double bias_m{0.0};           ///< bias (range)
  double scale{1.0};            ///< scale (range)
  double probability{0.0};      ///< max_range_glitch, spurious: per sample (scanner: per beam sample)
  double period_s{0.0};         ///< intermittent
  double duty{0.0};             ///< intermittent: fraction of each period with no data
  double delay_s{0.0};          ///< delayed
  double rate_factor{1.0};      ///< slow: rate divided by this (>= 1)
  double east_m{0.0}, north_m{0.0};                 ///< GPS jump
  double drift_east_mps{0.0}, drift_north_mps{0.0};  ///< GPS drift
  double jam_duration_s{0.0};       ///< GPS jam: total loss for this long after onset
  double jam_sigma_m{0.0};          ///< then extra noise per horizontal axis
  double jam_flap_probability{0.0}; ///< and each sample loses its fix with this probability
  double bias_rad{0.0}, sigma_rad{0.0};      ///< compass bias / noise (yaw)
  double bias_radps{0.0}, sigma_radps{0.0};  ///< IMU bias / noise (gyro z)

  Where where;  ///< for messages

  [[nodiscard]] bool activeAt(double t_s) const { return t_s >= onset_s && (!end_s || t_s < *end_s); }
};

/// Parses and validates a fault list against the robot's sensors. ConfigError ("file:line:
/// key.path: message") for: unknown sensors (the known ones are listed), unknown types (listed),
/// a type that does not apply to the sensor's kind, negative times, end_s <= onset_s, parameters
/// out of range, missing required parameters, beams_deg outside the scanner's field of view or
/// on a sensor other than the scanner, two `delayed` faults on one sensor, unknown keys.
[[nodiscard]] std::vector<FaultSpec> parseFaults(const io::Node& list, const SensorSuiteSpec& sensors);

/// One line, e.g. "FR comm_error from 1 s" (logs, ledgers).
[[nodiscard]] std::string describe(const FaultSpec& f);
/// The list as a YAML sequence that parseFaults reads back (provenance).
[[nodiscard]] std::string toYaml(const std::vector<FaultSpec>& faults);
/// The reference of the fault vocabulary (docs/parameters.md): the keys of every fault, then one
/// table per fault type (its parameters, the sensor kinds it applies to, how it acts).
[[nodiscard]] std::string faultCommonMarkdown();
[[nodiscard]] std::string faultTypesMarkdown();

}  // namespace ibis::faults
