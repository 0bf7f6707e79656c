// Observations-only rawlog writer (MRPT format #2).
#include "ibis/interop/rawlog_writer.h"

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationRawDAQ.h>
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
