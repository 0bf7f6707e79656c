// Observations-only rawlog writer (MRPT format #2).
#include "ibis/interop/rawlog_writer.h"

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/serialization/CArchive.h>

#include <stdexcept>

namespace ibis::interop {

namespace detail {
ObservationPtr makeRangeObservation(const std::vector<RangeReading>& r, const std::vector<RangefinderSpec>& specs,
                                    double t_s, bool only_fresh);
}

struct RawlogWriter::Impl {
  ::mrpt::io::CFileGZOutputStream out;
  std::unique_ptr<::mrpt::serialization::CArchive> arch;
};

RawlogWriter::RawlogWriter(const std::string& path, const std::string& comment) : impl_(std::make_unique<Impl>()) {
  if (!impl_->out.open(path)) throw std::runtime_error("cannot write rawlog '" + path + "'");
  impl_->arch = ::mrpt::serialization::archiveUniquePtrFrom(impl_->out);
  ::mrpt::obs::CObservationComment c;
  c.text = comment;
  c.timestamp = ::mrpt::Clock::fromDouble(kRawlogEpochUnix_s);
  *impl_->arch << c;
}

RawlogWriter::~RawlogWriter() { close(); }

void RawlogWriter::close() {
  if (!impl_ || !impl_->arch) return;
  impl_->arch.reset();
  impl_->out.close();
}

void RawlogWriter::write(const ObservationPtr& obs) {
  if (!impl_->arch) throw std::logic_error("RawlogWriter::write after close()");
  if (!obs) throw std::invalid_argument("RawlogWriter::write: null observation");
  *impl_->arch << *obs;
  ++count_;
}

void RawlogWriter::writeFrame(const SensorFrame& f, const SensorSuiteSpec& spec, const Pose2& X_WB_truth, double t_s) {
  if (f.scan.fresh) write(toScanObservation(f.scan, spec.scanner));
  bool any_range = false;
  for (const auto& r : f.ranges) any_range = any_range || r.fresh;
  if (any_range) write(detail::makeRangeObservation(f.ranges, spec.rangefinders, t_s, true));
  bool any_radar = false;
  for (const auto& r : f.radars) any_radar = any_radar || r.fresh;
  if (any_radar) write(toRadarObservation(f.radars, spec.radars, t_s));
  bool any_bumper = false;
  for (const auto& b : f.bumpers) any_bumper = any_bumper || b.fresh;
  if (any_bumper) write(toBumperObservation(f.bumpers, spec.bumpers, t_s));
  if (f.gps.fresh) write(toGpsObservation(f.gps, spec.gps));
  if (f.compass.fresh) write(toCompassObservation(f.compass, spec.compass));
  if (f.inclinometer.fresh) write(toInclinometerObservation(f.inclinometer, spec.inclinometer));
  if (f.imu.fresh) write(toImuObservation(f.imu, spec.imu));
  if (f.odometry.fresh) write(toOdometryObservation(f.odometry, spec.odometry));
  write(toGroundTruthObservation(X_WB_truth, t_s));
}

}  // namespace ibis::interop
