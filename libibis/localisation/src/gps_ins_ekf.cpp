#include "ibis/localisation/gps_ins_ekf.h"

#include <mrpt/bayes/CKalmanFilterCapable.h>

#include <algorithm>
#include <cmath>

#include "ibis/core/error.h"
#include "ibis/core/format.h"
#include "ibis/io/field_table.h"
#include "ibis/io/yaml.h"
#include "ibis/sensors/sensor_suite.h"

namespace ibis::localisation {

const char* toString(LocalisationMode m) { return m == LocalisationMode::Ideal ? "ideal" : "ekf"; }

namespace {

using P = LocalisationParams;

void parseMode(const io::Node& n, P& p);
void emitMode(YAML::Emitter& e, const P& p, bool) { e << toString(p.mode); }

const io::FieldTable<P>& localisationTable() {
  using io::Range;
  static const io::FieldTable<P> t({
      io::custom<P>("mode", parseMode, emitMode, nullptr, "", "ekf: the GPS/INS filter; ideal: the true pose (no filter)", {"ideal", "ekf"}),
      io::optionalReal<P>(IBIS_FIELD(P, gps_sigma_m), "m", Range::closed(1e-4, 1e3), "GPS fix noise per axis the filter assumes (default: the robot file's)"),
      io::optionalReal<P>(IBIS_FIELD(P, compass_sigma_deg), "deg", Range::closed(1e-4, 90), "compass noise the filter assumes (default: the robot file's)"),
      io::optionalReal<P>(IBIS_FIELD(P, gyro_noise_std_degps), "deg/s", Range::closed(0, 100), "gyro noise per IMU sample (default: the robot file's)"),
      io::real<P>(IBIS_FIELD(P, odometry_along_std_m_per_sqrt_m), "m/sqrt(m)", Range::closed(0, 10), "encoder travel error along the way, random walk per sqrt(metre)"),
      io::real<P>(IBIS_FIELD(P, odometry_cross_std_m_per_sqrt_m), "m/sqrt(m)", Range::closed(0, 10), "encoder travel error across the way, random walk per sqrt(metre)"),
      io::real<P>(IBIS_FIELD(P, yaw_process_std_rad_per_sqrt_rad), "rad/sqrt(rad)", Range::closed(0, 10), "extra heading noise per sqrt(radian turned)"),
      io::angle<P>("gyro_bias_walk_degps_per_sqrt_s", IBIS_MEMBER(P, gyro_bias_walk_radps_per_sqrt_s), Range::closed(0, 10), "gyro bias random walk", "deg/s/sqrt(s)"),
      io::real<P>(IBIS_FIELD(P, initial_position_std_m), "m", Range::closed(1e-4, 1e4), "start position prior, standard deviation per axis"),
      io::angle<P>("initial_yaw_std_deg", IBIS_MEMBER(P, initial_yaw_std_rad), Range::closed(1e-3, 180), "start heading prior, standard deviation"),
      io::angle<P>("initial_gyro_bias_std_degps", IBIS_MEMBER(P, initial_gyro_bias_std_radps), Range::closed(1e-4, 100), "gyro bias prior, standard deviation", "deg/s"),
      io::real<P>(IBIS_FIELD(P, initial_odometry_scale_std), "", Range::closed(1e-6, 1), "encoder scale error prior (fraction)"),
      io::real<P>(IBIS_FIELD(P, odometry_scale_walk_per_sqrt_m), "1/sqrt(m)", Range::closed(0, 1), "its random walk per sqrt(metre)"),
      io::real<P>(IBIS_FIELD(P, initial_gyro_scale_std), "", Range::closed(1e-6, 1), "gyro scale factor error prior (fraction)"),
      io::real<P>(IBIS_FIELD(P, gyro_scale_walk_per_sqrt_rad), "1/sqrt(rad)", Range::closed(0, 1), "its random walk per sqrt(radian turned)"),
      io::real<P>(IBIS_FIELD(P, gps_gate_chi2), "", Range::closed(0, 1e6), "innovation gate on GPS fixes (squared Mahalanobis, 2 dof; 0 = off, 13.8 = 99.9 %)"),
      io::boolean<P>(IBIS_FIELD(P, use_lever_arm), "model the GPS antenna offset from the robot file"),
      io::nested<P>(IBIS_NESTED(P, integrity, gpsIntegrityTable()), "GPS integrity monitor: when a GPS fault hands over to teleoperation (see integrity)"),
  });
  return t;
}

void parseMode(const io::Node& n, P& p) {
  const std::string mode = io::detail::readText(*localisationTable().find("mode"), n);
  p.mode = mode == "ideal" ? LocalisationMode::Ideal : LocalisationMode::Ekf;
}

}  // namespace

LocalisationParams parseLocalisationParams(const io::Node& n) {
  LocalisationParams p;
  localisationTable().read(n, p);
  return p;
}

std::string localisationMarkdown() {
  return localisationTable().markdown(LocalisationParams{}) + "\n`integrity`:\n\n" +
         gpsIntegrityTable().markdown(GpsIntegrityParams{});
}

namespace {

// State [east_m, north_m, yaw_rad, gyro_bias_radps, odometry_scale, gyro_scale]; action
// [d_m (encoder), gyro_integral_rad, tau_s]; observations of size 2 (GPS [E, N], compass
// [cos, sin]). True travel = d_m * (1 + odometry_scale); true turn = gyro_integral *
// (1 + gyro_scale) - bias * tau. Debian's libmrpt-math instantiates the square fixed matrices
// 2, 3, 4, 6, 7 and 12 only (5x5 does not link), so both scale states share one size.
class Ekf final : public mrpt::bayes::CKalmanFilterCapable<6, 2, 0, 3, double> {
 public:
  enum class Obs { None, Gps, Compass };

  struct Noise {
    double along2_per_m, cross2_per_m, yaw2_per_rad, gyro_arw2_per_s, bias_walk2_per_s, scale_walk2_per_m,
        gyro_scale_walk2_per_rad;
  };

  Ekf(const Pose2& X0, double pos_std, double yaw_std, double bias_std, double scale_std, double gyro_scale_std,
      const Noise& q, double ax, double ay)
      : q_(q), ax_(ax), ay_(ay) {
    m_xkk.resize(6);
    m_xkk[0] = X0.x_m;
    m_xkk[1] = X0.y_m;
    m_xkk[2] = X0.yaw_rad;
    m_xkk[3] = 0.0;
    m_xkk[4] = 0.0;
    m_xkk[5] = 0.0;
    m_pkk.setZero(6, 6);
    m_pkk(0, 0) = m_pkk(1, 1) = pos_std * pos_std;
    m_pkk(2, 2) = yaw_std * yaw_std;
    m_pkk(3, 3) = bias_std * bias_std;
    m_pkk(4, 4) = scale_std * scale_std;
    m_pkk(5, 5) = gyro_scale_std * gyro_scale_std;
    KF_options.method = mrpt::bayes::kfEKFNaive;
    KF_options.enable_profiler = false;
  }

  void predict(double d_m, double gyro_integral_rad, double tau_s) {
    u_[0] = d_m;
    u_[1] = gyro_integral_rad;
    u_[2] = tau_s;
    do_predict_ = true;
    obs_ = Obs::None;
    if (whole_iterations_) runOneKalmanIteration();
    else predictOnly();
  }
  /// Returns false when the gate rejected the fix.
  bool updateGps(double e_m, double n_m, double sigma_m, double gate_chi2) {
    do_predict_ = false;
    obs_ = Obs::Gps;
    z_[0] = e_m;
    z_[1] = n_m;
    r_ = sigma_m * sigma_m;
    gate_chi2_ = gate_chi2;
    gated_out_ = false;
    if (whole_iterations_) runOneKalmanIteration();
    else updateOnly();
    return !gated_out_;
  }
  void updateCompass(double yaw_rad, double sigma_rad) {
    do_predict_ = false;
    obs_ = Obs::Compass;
    z_[0] = std::cos(yaw_rad);
    z_[1] = std::sin(yaw_rad);
    r_ = sigma_rad * sigma_rad;  // small angles: chord ~= arc
    gate_chi2_ = 0.0;
    if (whole_iterations_) runOneKalmanIteration();
    else updateOnly();
  }

  /// A prediction-only iteration: the prediction stage of runOneKalmanIteration() (kfEKFNaive,
  /// analytic transition Jacobian, no landmarks: the same expressions in the same order, so the
  /// same bits), without its observation stage. With nothing to observe that stage changes no
  /// state, but it predicts the observation and its covariance and formats a debug line
  /// (MRPT_LOG_DEBUG(mrpt::format(...)), unconditional): most of the cost of a prediction.
  void predictOnly() {
    KFArray_ACT u;
    OnGetAction(u);
    KFArray_VEH xv(&m_xkk[0]);
    bool skip = false;
    OnTransitionModel(u, xv, skip);
    KFMatrix_VxV dfv_dxv;
    OnTransitionJacobian(dfv_dxv);
    KFMatrix_VxV Q;
    OnTransitionNoise(Q);
    m_pkk.asEigen().template block<6, 6>(0, 0) =
        Q.asEigen() + dfv_dxv.asEigen() * m_pkk.template block<6, 6>(0, 0) * dfv_dxv.asEigen().transpose();
    for (std::size_t i = 0; i < 6; i++) m_xkk[i] = xv[i];
    OnNormalizeStateVector();  // runOneKalmanIteration normalises after the prediction stage
    OnNormalizeStateVector();  // and again at the end of the iteration (wrapAngle is not idempotent in bits)
  }

  /// An observation-only iteration: what runOneKalmanIteration() does for this filter when the
  /// transition model skips the prediction (kfEKFNaive, analytic Jacobian, one observation, no
  /// landmarks), computed on fixed arrays in the order MRPT's dynamic matrices compute it (each
  /// product coefficient a sequential sum a0 b0 + a1 b1 + ..., as Eigen evaluates products this
  /// small; S^-1 as Eigen's LLT solve does it), so the same bits: without the debug line MRPT
  /// formats every iteration at any log level, its heap matrices and its size checks (together
  /// 13,000 instructions an update against about 1,000 here). GpsInsLocaliser's
  /// useWholeMrptIterations runs MRPT's iteration instead; a test compares the two bit for bit.
  void updateOnly() {
    static const std::vector<size_t> kNoLandmarks, kWholeState{0};
    KFMatrix_OxO R;
    OnGetObservationNoise(R);
    OnObservationModel(kNoLandmarks, predictions_);
    KFMatrix_OxF Hy;
    KFMatrix_OxV Hx;
    OnObservationJacobians(0, Hx, Hy);
    double P[6][6], H[2][6];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) P[i][j] = m_pkk(i, j);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 6; ++j) H[i][j] = Hx(i, j);
    // S = (H P) H' + R
    double HP[2][6];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 6; ++j) {
        double t = H[i][0] * P[0][j];
        for (int k = 1; k < 6; ++k) t += H[i][k] * P[k][j];
        HP[i][j] = t;
      }
    S_.setSize(2, 2);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        double t = HP[i][0] * H[j][0];
        for (int k = 1; k < 6; ++k) t += HP[i][k] * H[j][k];
        S_(i, j) = t + R(i, j);
      }
    std::vector<int> data_association;
    OnGetObservationsAndDataAssociation(Z_, data_association, predictions_, S_, kWholeState, R);
    if (!Z_.empty()) {
      KFArray_OBS y = Z_[0];
      OnSubstractObservationVectors(y, predictions_[0]);
      // S^-1 from S's lower triangle: L L' = S, then L^-1 I forward (times 1/L_ii), then L'^-1.
      const double L00 = std::sqrt(S_(0, 0)), L10 = S_(1, 0) / L00;
      const double L11 = std::sqrt(S_(1, 1) - L10 * L10);
      const double a0 = 1.0 / L00, a1 = 1.0 / L11;
      const double z00 = 1.0 * a0, z01 = 0.0 * a0;
      const double z10 = (0.0 - L10 * z00) * a1, z11 = (1.0 - L10 * z01) * a1;
      double Si[2][2];
      Si[1][0] = z10 * a1;
      Si[1][1] = z11 * a1;
      Si[0][0] = (z00 - Si[1][0] * L10) * a0;
      Si[0][1] = (z01 - Si[1][1] * L10) * a0;
      // K = (P H') S^-1
      double K[6][2];
      for (int i = 0; i < 6; ++i) {
        double PHt[2];
        for (int j = 0; j < 2; ++j) {
          double t = P[i][0] * H[j][0];
          for (int k = 1; k < 6; ++k) t += P[i][k] * H[j][k];
          PHt[j] = t;
        }
        for (int j = 0; j < 2; ++j) K[i][j] = PHt[0] * Si[0][j] + PHt[1] * Si[1][j];
      }
      for (int i = 0; i < 6; ++i) m_xkk[i] += K[i][0] * y[0] + K[i][1] * y[1];
      // P = (I - K H) P
      double A[6][6];
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          const double kh = K[i][0] * H[0][j] + K[i][1] * H[1][j];
          A[i][j] = i == j ? -kh + 1.0 : -kh;
        }
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          double t = A[i][0] * P[0][j];
          for (int k = 1; k < 6; ++k) t += A[i][k] * P[k][j];
          m_pkk(i, j) = t;
        }
    }
    OnNormalizeStateVector();
    OnPostIteration();
  }

  void useWholeIterations(bool on) { whole_iterations_ = on; }
  [[nodiscard]] double x(int i) const { return m_xkk[i]; }
  [[nodiscard]] double P(int i, int j) const { return m_pkk(i, j); }

 protected:
  void OnGetAction(KFArray_ACT& u) const override { u = u_; }

  void OnTransitionModel(const KFArray_ACT& u, KFArray_VEH& x, bool& skip) const override {
    if (!do_predict_) {
      skip = true;
      return;
    }
    const double dpsi = u[1] * (1.0 + x[5]) - x[3] * u[2];
    const double mid = x[2] + 0.5 * dpsi;  // chord of the arc points at the mid heading
    const double d = u[0] * (1.0 + x[4]);
    x[0] += d * std::cos(mid);
    x[1] += d * std::sin(mid);
    x[2] = wrapAngle(x[2] + dpsi);
  }

  void OnTransitionJacobian(KFMatrix_VxV& F) const override {
    const double d_enc = u_[0], d = d_enc * (1.0 + m_xkk[4]), tau = u_[2];
    const double theta = u_[1];
    const double mid = m_xkk[2] + 0.5 * (theta * (1.0 + m_xkk[5]) - m_xkk[3] * tau);
    const double c = std::cos(mid), s = std::sin(mid);
    F.setIdentity();
    F(0, 5) = -0.5 * d * s * theta;
    F(1, 5) = 0.5 * d * c * theta;
    F(2, 5) = theta;
    F(0, 4) = d_enc * c;
    F(1, 4) = d_enc * s;
    F(0, 2) = -d * s;
    F(1, 2) = d * c;
    F(0, 3) = 0.5 * d * s * tau;
    F(1, 3) = -0.5 * d * c * tau;
    F(2, 3) = -tau;
  }

  void OnTransitionNoise(KFMatrix_VxV& Q) const override {
    const double d = std::abs(u_[0]), tau = u_[2];
    const double dpsi = u_[1] * (1.0 + m_xkk[5]) - m_xkk[3] * tau;
    const double mid = m_xkk[2] + 0.5 * dpsi;
    const double c = std::cos(mid), s = std::sin(mid);
    const double va = q_.along2_per_m * d, vc = q_.cross2_per_m * d;
    Q.setZero();
    // Along/cross-track encoder errors rotated into W.
    Q(0, 0) = c * c * va + s * s * vc + 1e-12;
    Q(1, 1) = s * s * va + c * c * vc + 1e-12;
    Q(0, 1) = Q(1, 0) = c * s * (va - vc);
    Q(2, 2) = q_.gyro_arw2_per_s * tau + q_.yaw2_per_rad * std::abs(dpsi) + 1e-12;
    Q(3, 3) = q_.bias_walk2_per_s * tau + 1e-16;
    Q(4, 4) = q_.scale_walk2_per_m * d + 1e-16;
    Q(5, 5) = q_.gyro_scale_walk2_per_rad * std::abs(u_[1]) + 1e-16;
  }

  void OnGetObservationNoise(KFMatrix_OxO& R) const override {
    R.setZero();
    R(0, 0) = R(1, 1) = r_;
  }

  void OnGetObservationsAndDataAssociation(vector_KFArray_OBS& z, std::vector<int>& da,
                                           const vector_KFArray_OBS& pred, const KFMatrix& S,
                                           const std::vector<size_t>&, const KFMatrix_OxO&) override {
    z.clear();
    da.clear();  // unused without features
    if (obs_ == Obs::None) return;  // prediction only
    if (obs_ == Obs::Gps && gate_chi2_ > 0.0) {
      const Eigen::Vector2d nu(z_[0] - pred[0][0], z_[1] - pred[0][1]);
      const Eigen::Matrix2d S2 = S.asEigen().block<2, 2>(0, 0);
      if (nu.dot(S2.ldlt().solve(nu)) > gate_chi2_) {
        gated_out_ = true;
        return;  // empty z: no update
      }
    }
    z.push_back(z_);
  }

  void OnObservationModel(const std::vector<size_t>&, vector_KFArray_OBS& pred) const override {
    pred.resize(1);
    const double c = std::cos(m_xkk[2]), s = std::sin(m_xkk[2]);
    if (obs_ == Obs::Compass) {
      pred[0][0] = c;
      pred[0][1] = s;
    } else {  // GPS antenna = body origin + R(yaw) * lever arm
      pred[0][0] = m_xkk[0] + c * ax_ - s * ay_;
      pred[0][1] = m_xkk[1] + s * ax_ + c * ay_;
    }
  }

  void OnObservationJacobians(size_t, KFMatrix_OxV& Hx, KFMatrix_OxF&) const override {
    const double c = std::cos(m_xkk[2]), s = std::sin(m_xkk[2]);
    Hx.setZero();
    if (obs_ == Obs::Compass) {
      Hx(0, 2) = -s;
      Hx(1, 2) = c;
    } else {
      Hx(0, 0) = 1.0;
      Hx(1, 1) = 1.0;
      Hx(0, 2) = -s * ax_ - c * ay_;
      Hx(1, 2) = c * ax_ - s * ay_;
    }
  }

  void OnNormalizeStateVector() override { m_xkk[2] = wrapAngle(m_xkk[2]); }

 private:
  static double square(double v) { return v * v; }

  Noise q_;
  double ax_, ay_;  // GPS lever arm in B
  KFArray_ACT u_;
  bool do_predict_{false};
  Obs obs_{Obs::None};
  KFArray_OBS z_;
  double r_{1.0};
  double gate_chi2_{0.0};
  mutable bool gated_out_{false};
  bool whole_iterations_{false};  ///< GpsInsLocaliser::useWholeMrptIterations
  // updateOnly()'s work space (kept, to reuse its storage).
  vector_KFArray_OBS predictions_, Z_;
  KFMatrix S_;
};

}  // namespace

struct GpsInsLocaliser::Impl {
  LocalisationParams params;
  GeodeticOrigin origin;
  double gps_sigma_m{0.3}, compass_sigma_rad{0.02};
  std::unique_ptr<Ekf> ekf;
  Counters counters;

  // Ideal mode / speed.
  Pose2 ideal_pose;
  double speed_mps{0.0};

  // Pending motion since the last prediction.
  bool have_odo{false};
  Pose2 last_X_OB;
  double pending_d_m{0.0};
  bool have_imu{false};
  double last_imu_t_s{0.0};
  double pending_gyro_rad{0.0};
  double pending_tau_s{0.0};
  bool pending_motion{false};
  double last_gps_t_s{-1.0}, last_compass_t_s{-1.0}, last_odo_t_s{-1.0}, last_imu_seen_t_s{-1.0};

  void flushPrediction() {
    if (!pending_motion) return;
    ekf->predict(pending_d_m, pending_gyro_rad, pending_tau_s);
    ++counters.predictions;
    pending_d_m = pending_gyro_rad = pending_tau_s = 0.0;
    pending_motion = false;
  }
};

GpsInsLocaliser::GpsInsLocaliser(const LocalisationParams& params, const SensorSuiteSpec& sensors,
                                 const GeodeticOrigin& origin, const Pose2& X_WB0)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.params = params;
  im.origin = origin;
  im.ideal_pose = X_WB0;
  im.gps_sigma_m = params.gps_sigma_m.value_or(sensors.gps.noise_std_m);
  im.compass_sigma_rad = params.compass_sigma_deg ? deg2rad(*params.compass_sigma_deg) : sensors.compass.noise_std_rad;
  const double gyro_std = params.gyro_noise_std_degps ? deg2rad(*params.gyro_noise_std_degps) : sensors.imu.gyro_noise_std_radps;
  // A noise-free sensor would make R singular: floor the sigmas (1 mm, 0.01 deg).
  im.gps_sigma_m = std::max(im.gps_sigma_m, 1e-3);
  im.compass_sigma_rad = std::max(im.compass_sigma_rad, deg2rad(0.01));
  IBIS_CHECK(sensors.imu.rate_hz > 0.0, "IMU rate must be > 0");
  Ekf::Noise q{};
  auto sq = [](double v) { return v * v; };
  q.along2_per_m = sq(params.odometry_along_std_m_per_sqrt_m);
  q.cross2_per_m = sq(params.odometry_cross_std_m_per_sqrt_m);
  q.yaw2_per_rad = sq(params.yaw_process_std_rad_per_sqrt_rad);
  // White rate noise of std sigma per sample at rate f: the angle random walk grows as sigma^2/f per second.
  q.gyro_arw2_per_s = gyro_std * gyro_std / sensors.imu.rate_hz;
  q.bias_walk2_per_s = sq(params.gyro_bias_walk_radps_per_sqrt_s);
  q.scale_walk2_per_m = sq(params.odometry_scale_walk_per_sqrt_m);
  q.gyro_scale_walk2_per_rad = sq(params.gyro_scale_walk_per_sqrt_rad);
  const double ax = params.use_lever_arm ? sensors.gps.antenna.x_m : 0.0;
  const double ay = params.use_lever_arm ? sensors.gps.antenna.y_m : 0.0;
  im.ekf = std::make_unique<Ekf>(X_WB0, params.initial_position_std_m, params.initial_yaw_std_rad,
                                 params.initial_gyro_bias_std_radps, params.initial_odometry_scale_std,
                                 params.initial_gyro_scale_std, q, ax, ay);
}

GpsInsLocaliser::~GpsInsLocaliser() = default;
GpsInsLocaliser::GpsInsLocaliser(GpsInsLocaliser&&) noexcept = default;
GpsInsLocaliser& GpsInsLocaliser::operator=(GpsInsLocaliser&&) noexcept = default;

void GpsInsLocaliser::update(const SensorFrame& f, double t_s) {
  // Every reading carries its own sample time; t_s only names the moment in messages.
  Impl& im = *impl_;
  // New = sampled after the last one used (by its time stamp, not the `fresh` flag, so a caller
  // that skips frames still gets a reading sampled in between; the same frame twice counts once).
  auto fresh = [](const auto& r, double& last_t) {
    if (r.t_s < 0.0 || r.t_s <= last_t) return false;
    last_t = r.t_s;
    return true;
  };
  const bool odo_fresh = fresh(f.odometry, im.last_odo_t_s);
  if (odo_fresh) im.speed_mps = f.odometry.v_mps;
  if (im.params.mode == LocalisationMode::Ideal) return;

  if (fresh(f.imu, im.last_imu_seen_t_s)) {
    // The rate sampled at t describes the interval ending at t (zero-order hold backwards).
    if (im.have_imu) {
      const double dt = f.imu.t_s - im.last_imu_t_s;
      im.pending_gyro_rad += f.imu.gyro_z_radps * dt;
      im.pending_tau_s += dt;
      im.pending_motion = true;
    }
    im.have_imu = true;
    im.last_imu_t_s = f.imu.t_s;
  }
  if (odo_fresh) {
    const Pose2& X = f.odometry.X_OB;
    if (im.have_odo) {
      // Encoder travel: the chord between successive encoder poses, signed by the forward part
      // (its heading is not used: skid-steer slip makes the encoder yaw wrong).
      const Vec2 d_B = im.last_X_OB.inverseTransformPoint(X.position());
      const double chord = d_B.norm();
      im.pending_d_m += d_B.x() >= 0.0 ? chord : -chord;
      im.pending_motion = true;
    }
    im.have_odo = true;
    im.last_X_OB = X;
  }

  const bool gps_fresh = fresh(f.gps, im.last_gps_t_s);
  const bool compass_fresh = fresh(f.compass, im.last_compass_t_s);
  // Predict at the odometry rate, and before any measurement so it meets the state of its time.
  if (odo_fresh || gps_fresh || compass_fresh) im.flushPrediction();

  if (gps_fresh) {
    if (f.gps.fix_quality <= 0) {
      ++im.counters.gps_invalid;
    } else {
      const Vec3 enu = sensors::geodeticToEnu(im.origin, f.gps.latitude_deg, f.gps.longitude_deg, f.gps.altitude_m);
      if (im.ekf->updateGps(enu.x(), enu.y(), im.gps_sigma_m, im.params.gps_gate_chi2))
        ++im.counters.gps_updates;
      else
        ++im.counters.gps_rejected;
    }
  }
  if (compass_fresh) {
    im.ekf->updateCompass(f.compass.yaw_rad, im.compass_sigma_rad);
    ++im.counters.compass_updates;
  }
  // A non-finite estimate would reach the wheel commands: stop the run instead.
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(im.ekf->x(i)))
      throw RunError("localisation: the GPS/INS estimate became non-finite at t = " + format::general(t_s) +
                     " s (state " + std::to_string(i) + "); check the world origin and the sensor noise settings");
}

void GpsInsLocaliser::updateIdeal(const robot::PlatformState& truth) {
  impl_->ideal_pose = truth.X_WB;
  impl_->speed_mps = truth.v_mps;
}

Pose2 GpsInsLocaliser::estimate() const {
  const Impl& im = *impl_;
  if (im.params.mode == LocalisationMode::Ideal) return im.ideal_pose;
  return {im.ekf->x(0), im.ekf->x(1), wrapAngle(im.ekf->x(2))};
}

Eigen::Matrix3d GpsInsLocaliser::covariance() const {
  const Impl& im = *impl_;
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  if (im.params.mode == LocalisationMode::Ideal) return P;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P(i, j) = im.ekf->P(i, j);
  return P;
}

double GpsInsLocaliser::speed_mps() const { return impl_->speed_mps; }
double GpsInsLocaliser::gyroBias_radps() const {
  return impl_->params.mode == LocalisationMode::Ideal ? 0.0 : impl_->ekf->x(3);
}
double GpsInsLocaliser::odometryScale() const {
  return impl_->params.mode == LocalisationMode::Ideal ? 0.0 : impl_->ekf->x(4);
}
double GpsInsLocaliser::gyroScale() const {
  return impl_->params.mode == LocalisationMode::Ideal ? 0.0 : impl_->ekf->x(5);
}
LocalisationMode GpsInsLocaliser::mode() const { return impl_->params.mode; }
const LocalisationParams& GpsInsLocaliser::params() const { return impl_->params; }
const GpsInsLocaliser::Counters& GpsInsLocaliser::counters() const { return impl_->counters; }
void GpsInsLocaliser::useWholeMrptIterations(bool on) {
  if (impl_->ekf) impl_->ekf->useWholeIterations(on);
}

}  // namespace ibis::localisation
