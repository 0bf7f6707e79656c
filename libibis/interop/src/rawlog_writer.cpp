// Observations-only rawlog writer (MRPT format #2).
#include "ibis/interop/rawlog_writer.h"

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/serialization/CArchive.h>

#include <exception>
#include <iostream>
#include <stdexcept>

#include "ibis/io/files.h"

namespace ibis::interop {

namespace detail {
ObservationPtr makeRangeObservation(const std::vector<RangeReading>& r, const std::vector<RangefinderSpec>& specs,
                                    double t_s, bool only_fresh);
}

struct RawlogWriter::Impl {
  explicit Impl(const std::string& path) : file(path) {}
  io::AtomicPath file;  // written under a temporary name, renamed by close()
  ::mrpt::io::CFileGZOutputStream out;
  std::unique_ptr<::mrpt::serialization::CArchive> arch;
  int exceptions_at_open{std::uncaught_exceptions()};
};

RawlogWriter::RawlogWriter(const std::string& path, const std::string& comment)
    : impl_(std::make_unique<Impl>(path)) {
  if (!impl_->out.open(impl_->file.tmpPath())) throw io::OutputError(path, "cannot open a temporary file beside it");
  impl_->arch = ::mrpt::serialization::archiveUniquePtrFrom(impl_->out);
  ::mrpt::obs::CObservationComment c;
  c.text = comment;
  c.timestamp = ::mrpt::Clock::fromDouble(kRawlogEpochUnix_s);
  *impl_->arch << c;
}

RawlogWriter::~RawlogWriter() {
  // Unwinding from an error: the partial rawlog is dropped. Otherwise it is committed; a failure
  // here can only be reported, so callers that care call close() themselves.
  if (!impl_ || !impl_->arch || std::uncaught_exceptions() > impl_->exceptions_at_open) return;
  try {
    close();
  } catch (const io::OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
}

void RawlogWriter::close() {
  if (!impl_ || !impl_->arch) return;
  impl_->arch.reset();
  impl_->out.close();
  io::checkGzipFile(impl_->file.tmpPath(), impl_->file.path());
  impl_->file.commit();
}

void RawlogWriter::write(const ObservationPtr& obs) {
  if (!impl_->arch) throw std::logic_error("RawlogWriter::write after close()");
  if (!obs) throw std::invalid_argument("RawlogWriter::write: null observation");
  try {
    *impl_->arch << *obs;
  } catch (const std::exception& e) {  // MRPT throws a plain exception when the stream refuses bytes
    throw io::OutputError(impl_->file.path(), std::string("write failed (disk full?): ") + e.what());
  }
  ++count_;
}

void RawlogWriter::writeFrame(const SensorFrame& f, const SensorSuiteSpec& spec, const Pose2& X_WB_truth, double t_s) {
  // The step record (kStepRecordLabel) keeps what the stock classes round: the time of every
  // observation of the frame and, in its order, the scan's and the rangefinders' ranges and the
  // odometry pose in double precision.
  auto rec = ::mrpt::obs::CObservationRawDAQ::Create();
  rec->sensorLabel = kStepRecordLabel;
  rec->timestamp = ::mrpt::Clock::fromDouble(kRawlogEpochUnix_s + t_s);
  auto& times = rec->CNTRIN_double;
  auto& values = rec->AIN_double;
  times = {t_s, f.t_s};
  auto put = [&](const ObservationPtr& o, double sample_t_s) {
    write(o);
    times.push_back(sample_t_s);
  };
  if (f.scan.fresh) {
    put(toScanObservation(f.scan, spec.scanner), f.scan.t_s);
    values.insert(values.end(), f.scan.range_m.begin(), f.scan.range_m.end());
  }
  bool any_range = false;
  for (const auto& r : f.ranges) any_range = any_range || r.fresh;
  if (any_range) {
    put(detail::makeRangeObservation(f.ranges, spec.rangefinders, t_s, true), t_s);
    for (const auto& r : f.ranges)
      if (r.fresh) values.push_back(r.range_m);
  }
  bool any_radar = false;
  for (const auto& r : f.radars) any_radar = any_radar || r.fresh;
  if (any_radar) put(toRadarObservation(f.radars, spec.radars, t_s), t_s);
  bool any_bumper = false;
  for (const auto& b : f.bumpers) any_bumper = any_bumper || b.fresh;
  if (any_bumper) put(toBumperObservation(f.bumpers, spec.bumpers, t_s), t_s);
  if (f.gps.fresh) put(toGpsObservation(f.gps, spec.gps), f.gps.t_s);
  if (f.compass.fresh) put(toCompassObservation(f.compass, spec.compass), f.compass.t_s);
  if (f.inclinometer.fresh) put(toInclinometerObservation(f.inclinometer, spec.inclinometer), f.inclinometer.t_s);
  if (f.imu.fresh) put(toImuObservation(f.imu, spec.imu), f.imu.t_s);
  if (f.odometry.fresh) {
    put(toOdometryObservation(f.odometry, spec.odometry), f.odometry.t_s);
    values.insert(values.end(), {f.odometry.X_OB.x_m, f.odometry.X_OB.y_m, f.odometry.X_OB.yaw_rad});
  }
  put(toGroundTruthObservation(X_WB_truth, t_s), t_s);
  write(rec);
}

}  // namespace ibis::interop
