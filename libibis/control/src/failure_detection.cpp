#include "ibis/control/failure_detection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ibis::control {

const char* toString(FailureCause c) {
  switch (c) {
    case FailureCause::None: return "none";
    case FailureCause::Sentinel: return "sentinel";
    case FailureCause::Silence: return "silence";
    case FailureCause::OutOfEnvelope: return "out_of_envelope";
  }
  return "?";
}

double bodyExitRange(const BodySpec& body, const Vec3& o, const Vec3& d) {
  const double lo[3] = {-0.5 * body.length_m, -0.5 * body.width_m, 0.0};
  const double hi[3] = {0.5 * body.length_m, 0.5 * body.width_m, body.height_m};
  double t_exit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (o[a] < lo[a] || o[a] > hi[a]) return 0.0;  // mounted outside the box: the beam is already out
    if (d[a] > 1e-12) t_exit = std::min(t_exit, (hi[a] - o[a]) / d[a]);
    if (d[a] < -1e-12) t_exit = std::min(t_exit, (lo[a] - o[a]) / d[a]);
  }
  return std::isfinite(t_exit) ? std::max(0.0, t_exit) : 0.0;
}

FailureDetector::FailureDetector(const DetectionParams& params, const SensorSuiteSpec& b)
    : p_(params), build_(b) {
  IBIS_CHECK(b.scanner.beams >= 1, "scanner needs beams");
  const std::size_t n = b.rangefinders.size(), beams = static_cast<std::size_t>(b.scanner.beams);
  health_.rangefinder_failed.assign(n, false);
  excluded_.assign(n, false);
  beam_min_m_.resize(beams);
  beam_dropped_.assign(beams, 0);
  const Eigen::Matrix3d R = b.scanner.mount.rotation();
  for (std::size_t i = 0; i < beams; ++i) {
    const double a = b.scanner.beamAngle(static_cast<int>(i));
    const Vec3 d = R * Vec3(std::cos(a), std::sin(a), 0.0);
    beam_min_m_[i] = std::max(b.scanner.range_min_m, bodyExitRange(b.body, b.scanner.mount.position(), d));
  }
  scan_.timeout_s = p_.silence_timeout_periods / b.scanner.rate_hz + p_.silence_margin_s;
  scan_.range_min_m = b.scanner.range_min_m;
  scan_.range_max_m = b.scanner.range_max_m;
  rf_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const RangefinderSpec& r = b.rangefinders[k];
    Channel& c = rf_[k];
    c.timeout_s = p_.silence_timeout_periods / r.rate_hz + p_.silence_margin_s;
    c.range_min_m = r.range_min_m;
    c.range_max_m = r.range_max_m;
    c.envelope_min_m =
        std::max(r.range_min_m, bodyExitRange(b.body, r.mount.position(), r.mount.rotation() * Vec3::UnitX()));
  }
  filtered_.scan.range_m.assign(beams, b.scanner.range_max_m);
  filtered_.scan.valid.assign(beams, 0);
  filtered_.ranges.resize(n);
  filtered_.radars.resize(b.radars.size());
  filtered_.bumpers.resize(b.bumpers.size());
}

void FailureDetector::reset() {
  auto clear = [](Channel& c) {  // keeps what comes from the build
    Channel fresh;
    fresh.timeout_s = c.timeout_s;
    fresh.envelope_min_m = c.envelope_min_m;
    fresh.range_min_m = c.range_min_m;
    fresh.range_max_m = c.range_max_m;
    c = fresh;
  };
  clear(scan_);
  for (Channel& c : rf_) clear(c);
  health_.scanner_failed = false;
  std::fill(health_.rangefinder_failed.begin(), health_.rangefinder_failed.end(), false);
  std::fill(excluded_.begin(), excluded_.end(), false);
  std::fill(beam_dropped_.begin(), beam_dropped_.end(), 0);
  dropped_beams_ = 0;
  started_ = false;
}


bool FailureDetector::newSample(Channel& c, bool fresh, double stamp_t_s, double t_s) const {
  // Timestamps decide when the frame carries them; hand-made frames without them use `fresh`.
  const bool is_new = stamp_t_s >= 0.0 ? (!c.seen || stamp_t_s != c.last_stamp_t_s) : fresh;
  if (!is_new) return false;
  c.seen = true;
  c.last_stamp_t_s = stamp_t_s;
  c.last_sample_t_s = stamp_t_s >= 0.0 ? stamp_t_s : t_s;
  return true;
}

void FailureDetector::fail(Channel& c, FailureCause cause, double t_s) const {
  if (!c.failed) {
    c.failed = true;
    c.cause = cause;
    c.failed_at_s = t_s;
  }
  c.valid_run = 0;
}

void FailureDetector::sampleVerdict(Channel& c, bool valid, bool out_of_envelope, double t_s) const {
  c.valid_run = valid ? c.valid_run + 1 : 0;
  c.oob_run = out_of_envelope ? c.oob_run + 1 : 0;
  if (p_.latch_after_out_of_envelope > 0 && c.oob_run >= p_.latch_after_out_of_envelope)
    fail(c, FailureCause::OutOfEnvelope, t_s);
  if (c.failed && p_.recovery_valid_samples > 0 && c.valid_run >= p_.recovery_valid_samples) {
    c.failed = false;
    c.cause = FailureCause::None;
    c.failed_at_s = -1.0;
    c.oob_run = 0;
  }
}

void FailureDetector::checkSilence(Channel& c, double t_s) const {
  if (c.failed) return;
  if (c.seen) {
    if (t_s - c.last_sample_t_s > c.timeout_s) fail(c, FailureCause::Silence, t_s);
  } else if (p_.startup_timeout_s > 0.0 && t_s - start_t_s_ > p_.startup_timeout_s) {
    fail(c, FailureCause::Silence, t_s);
  }
}

const SensorHealth& FailureDetector::update(const SensorFrame& f, double t_s) {
  if (!started_) {
    started_ = true;
    start_t_s_ = t_s;
  }
  filtered_ = f;  // no allocation once the sizes match

  // --- scanner
  const ScanReading& s = f.scan;
  const std::size_t beams = beam_min_m_.size();
  if (!s.range_m.empty()) {
    IBIS_CHECK(s.range_m.size() == beams && s.valid.size() == beams, "scan size does not match the scanner spec");
    if (newSample(scan_, s.fresh, s.t_s, t_s)) {
      int n_sentinel = 0, n_out = 0;
      const double range_max_m = scan_.range_max_m;
      for (std::size_t i = 0; i < beams; ++i) {
        const double r = s.range_m[i];
        bool drop = false;
        if (s.valid[i]) {
          if (isSentinel(r)) {
            ++n_sentinel;
            drop = true;
          } else if (!std::isfinite(r) || r < beam_min_m_[i] || r > range_max_m) {
            drop = true;
          }
        }
        beam_dropped_[i] = drop ? 1 : 0;
        n_out += drop ? 1 : 0;
      }
      dropped_beams_ = n_out;
      const double need = std::max(1.0, p_.scanner_sentinel_fraction * static_cast<double>(beams)) - 1e-9;
      if (n_sentinel >= need) fail(scan_, FailureCause::Sentinel, t_s);
      sampleVerdict(scan_, n_sentinel < need && n_out < need, n_out >= need && n_sentinel < need, t_s);
    }
    if (dropped_beams_ > 0)  // the marks of the last sample apply to the frame's copy of it
      for (std::size_t i = 0; i < beams; ++i)
        if (beam_dropped_[i]) {
          filtered_.scan.range_m[i] = scan_.range_max_m;
          filtered_.scan.valid[i] = 0;
        }
  }
  checkSilence(scan_, t_s);
  health_.scanner_failed = scan_.failed;

  // --- rangefinders
  IBIS_CHECK(f.ranges.empty() || f.ranges.size() == rf_.size(),
             "rangefinder readings do not match the robot's rangefinders");
  for (std::size_t k = 0; k < rf_.size(); ++k) {
    Channel& c = rf_[k];
    if (!f.ranges.empty()) {
      const RangeReading& r = f.ranges[k];
      if (newSample(c, r.fresh, r.t_s, t_s)) {
        const bool sentinel = r.echo && isSentinel(r.range_m);
        const bool out = r.echo && !sentinel &&
                         (!std::isfinite(r.range_m) || r.range_m < c.envelope_min_m || r.range_m > c.range_max_m);
        c.dropped = sentinel || out;
        if (sentinel) fail(c, FailureCause::Sentinel, t_s);
        sampleVerdict(c, !c.dropped, out, t_s);
      }
      if (c.dropped) {
        filtered_.ranges[k].echo = false;
        filtered_.ranges[k].range_m = c.range_max_m;
      }
    }
    checkSilence(c, t_s);
    health_.rangefinder_failed[k] = c.failed;
    excluded_[k] = c.failed || c.dropped;
  }
  return health_;
}

}  // namespace ibis::control
