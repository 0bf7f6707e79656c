// Rawlog replay: resampling against hand-computed ranges, label maps, the exact round trip of a
// closed-loop run through its rawlog, faulted replays, fault injection into a copy of a log
// (re-read with MRPT), a stock dataset of mrpt-common, and bad logs.
#include <gtest/gtest.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include "ibis/experiment/closed_loop.h"
#include "ibis/experiment/observers.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/csv.h"
#include "ibis/io/yaml.h"
#include "ibis/replay/inject.h"
#include "ibis/replay/replay.h"
#include "ibis/replay/scan_resample.h"

namespace ibis::replay {
namespace {

namespace fs = std::filesystem;

std::string tmpDir(const std::string& name = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string n = info != nullptr ? info->name() : name;
  const fs::path p = fs::path(::testing::TempDir()) / ("ibis_replay_" + n + "_" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p.string();
}

std::string src(const std::string& rel) { return std::string(IBIS_SOURCE_DIR) + "/" + rel; }

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// ------------------------------------------------------------------------------ resampling

RecordedScan scan361() {  // 361 beams over 180 deg (0.5 deg apart), range_j = 1 + 0.01 j
  RecordedScan s;
  for (int j = 0; j < 361; ++j) s.range_m.push_back(1.0 + 0.01 * j);
  s.valid.assign(361, 1);
  s.aperture_rad = M_PI;
  return s;
}

TEST(ScanResample, Scan361Over180DegOntoThe101BeamModel) {
  // Model beam k (1 deg apart, from -50 deg) lies at recorded beam 80 + 2k; its cell
  // [a - 0.5 deg, a + 0.5 deg) also holds recorded beam 79 + 2k (a boundary beam goes to the left
  // cell: 81 + 2k belongs to beam k + 1). The shortest range of the cell: that of beam 79 + 2k.
  RecordedScan s = scan361();
  s.valid[99] = s.valid[100] = 0;  // model beam 10's two recorded beams: no return there
  const ScannerSpec model;
  ScanReading out;
  EXPECT_EQ(resampleScan(s, model, out), 101);
  ASSERT_EQ(out.range_m.size(), 101u);
  for (int k = 0; k <= 100; ++k) {
    if (k == 10) continue;
    EXPECT_NEAR(out.range_m[k], 1.0 + 0.01 * (79 + 2 * k), 1e-12) << k;
    EXPECT_EQ(out.valid[k], 1) << k;
  }
  EXPECT_EQ(out.valid[10], 0);
  EXPECT_EQ(out.range_m[10], model.range_max_m);
}

TEST(ScanResample, LeftToRightScanAndNarrowFieldOfView) {
  RecordedScan s = scan361();
  std::reverse(s.range_m.begin(), s.range_m.end());
  s.right_to_left = false;  // same directions, stored the other way round
  const ScannerSpec model;
  ScanReading out;
  EXPECT_EQ(resampleScan(s, model, out), 101);
  EXPECT_NEAR(out.range_m[50], 1.0 + 0.01 * 179, 1e-12);  // cell of beam 50: recorded 179 and 180
  // 361 beams over 60 deg cover the model beams from -30 to +30 deg only.
  RecordedScan narrow = scan361();
  narrow.aperture_rad = deg2rad(60.0);
  EXPECT_EQ(resampleScan(narrow, model, out), 61);
  EXPECT_EQ(out.valid[0], 0);
  EXPECT_EQ(out.valid[20], 1);
  EXPECT_EQ(out.valid[81], 0);
}

// ------------------------------------------------------------------------------ label maps

TEST(LabelMap, UnknownSensorAndWrongClassAreErrorsWithLine) {
  const std::string d = tmpDir();
  const sensors::RobotDescription robot = sensors::loadRobot(src("experiments/robots/ibis.yaml"));
  writeText(d + "/bad.yaml", "bindings:\n  scanner: {label: LASER}\n  lidar2: {label: X}\n");
  try {
    (void)loadLabelMap(d + "/bad.yaml", robot.sensors);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("bindings.lidar2: unknown sensor 'lidar2'"), std::string::npos) << e.what();
  }
  writeText(d + "/cls.yaml", "bindings:\n  gps: {class: CObservation2DRangeScan}\n");
  EXPECT_THROW((void)loadLabelMap(d + "/cls.yaml", robot.sensors), ConfigError);
  const LabelMap m = loadLabelMap(src("experiments/replay/mrpt_laser_labels.yaml"), robot.sensors);
  ASSERT_EQ(m.bindings.size(), 2u);
  EXPECT_TRUE(m.bindings[0].label.empty());  // by class alone
  EXPECT_EQ(m.bindings[1].class_name, "CActionRobotMovement2D");
}

// ------------------------------------------------------------------------------ round trip

/// Every control step's output of a closed-loop run.
class Capture final : public experiment::LoopObserver {
 public:
  void onControl(const experiment::LoopView&, const control::ControllerOutput& o, double t, double) override {
    out.push_back({t, o.command, o.behaviour, o.mode});
    c3.push_back(o.weights[2]);
  }
  std::vector<CommandSample> out;
  std::vector<double> c3;
};

/// Runs sim1 in closed loop and writes its rawlog; returns the run's commands.
std::vector<CommandSample> recordSim1(const experiment::ExperimentSpec& spec, const std::string& rawlog) {
  experiment::RunResult result;
  experiment::ClosedLoop loop(spec, spec.runs.front(), result);
  Capture cap;
  experiment::RawlogObserver rec(rawlog, "test", spec.robot.sensors);
  loop.addObserver(cap);
  loop.addObserver(rec);
  loop.run();
  return cap.out;
}

struct Sim1 : ::testing::Test {
  static void SetUpTestSuite() {
    dir = new std::string(tmpDir("sim1"));
    spec = new experiment::ExperimentSpec(experiment::loadExperiment(src("experiments/paper/sim1.yaml")));
    log_path = new std::string(*dir + "/sim1.rawlog");
    run = new std::vector<CommandSample>(recordSim1(*spec, *log_path));
  }
  static void TearDownTestSuite() { fs::remove_all(*dir); }
  static std::string* dir;
  static std::string* log_path;
  static experiment::ExperimentSpec* spec;
  static std::vector<CommandSample>* run;
};
std::string* Sim1::dir = nullptr;
std::string* Sim1::log_path = nullptr;
experiment::ExperimentSpec* Sim1::spec = nullptr;
std::vector<CommandSample>* Sim1::run = nullptr;

TEST_F(Sim1, ReplayReproducesTheClosedLoopStepForStep) {
  const ReplaySetup setup = setupFromExperiment(src("experiments/paper/sim1.yaml"));
  const RecordedLog log = readRecordedLog(*log_path, setup.spec.robot.sensors, defaultLabelMap(setup.spec.robot.sensors));
  EXPECT_TRUE(log.exact);
  EXPECT_EQ(log.end, ReadEnd::Complete);
  const ReplayPass p = runReplay(log, setup, false);
  ASSERT_GT(run->size(), 100u);
  ASSERT_EQ(p.commands.size(), run->size());
  for (std::size_t i = 0; i < run->size(); ++i) {
    const CommandSample& a = (*run)[i];
    const CommandSample& b = p.commands[i];
    ASSERT_EQ(a.t_s, b.t_s) << i;
    ASSERT_EQ(a.behaviour, b.behaviour) << i;
    ASSERT_EQ(a.mode, b.mode) << i;
    // The step records make the replay exact: the same doubles, not merely close ones.
    ASSERT_EQ(a.command.left_mps, b.command.left_mps) << i;
    ASSERT_EQ(a.command.right_mps, b.command.right_mps) << i;
  }
  EXPECT_EQ(p.pose_source, "gps_ins_ekf");
  EXPECT_GT(matchedCount(log, setup.spec.robot.sensors, {SensorKind::Scanner, 0}), 500);
}

std::vector<faults::FaultSpec> faultsFrom(const std::string& yaml, const SensorSuiteSpec& s, const RecordedLog& log,
                                          const std::string& dir) {
  writeText(dir + "/faults.yaml", yaml);
  return loadFaultFile(dir + "/faults.yaml", s, log);
}

/// The recorded Simulation 1 set up for a replay with the faults of `yaml` to inject.
struct Faulted {
  Faulted(const std::string& log_path, const std::string& yaml, const std::string& dir)
      : setup(setupFromExperiment(src("experiments/paper/sim1.yaml"))),
        log(readRecordedLog(log_path, setup.spec.robot.sensors, defaultLabelMap(setup.spec.robot.sensors))) {
    setup.injected = faultsFrom(yaml, setup.spec.robot.sensors, log, dir);
  }
  ReplaySetup setup;
  RecordedLog log;
};

TEST_F(Sim1, ScannerFailureZeroesC3FromOnsetAndDiverges) {
  const Faulted f(*log_path, "faults:\n  - {sensor: scanner, type: comm_error, onset_s: 5.0}\n", *dir);
  const ReplayPass nominal = runReplay(f.log, f.setup, false);
  const ReplayPass faulted = runReplay(f.log, f.setup, true, *dir + "/ts.csv");
  const Divergence d = divergence(nominal.commands, faulted.commands);
  EXPECT_GT(d.rms_mps, 0.0);
  ASSERT_TRUE(d.first_s.has_value());
  EXPECT_GE(*d.first_s, 5.0);
  EXPECT_EQ(faulted.result.detection.detected, 1);
  std::ifstream in(*dir + "/ts.csv");
  io::CsvReader csv(in);
  std::vector<std::string> row, header;
  ASSERT_TRUE(csv.next(header));
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t t_col = col("t_s"), c3_col = col("c3");
  ASSERT_LT(c3_col, header.size());
  bool positive_before = false;
  while (csv.next(row)) {
    const double t = std::stod(row[t_col]), c3 = std::stod(row[c3_col]);
    if (t < 5.0) positive_before = positive_before || c3 > 0.0;
    // The first faulted scan is the one after the onset (the simulator's clock reads 5 s a hair
    // early), and its sentinels are detected at once.
    if (t > 5.0 + 1e-9) EXPECT_EQ(c3, 0.0) << "t = " << t;
  }
  EXPECT_TRUE(positive_before);
}

TEST_F(Sim1, PlausibleBiasIsNotDetected) {
  const Faulted f(*log_path, "faults:\n  - {sensor: scanner, type: bias, bias_m: 0.5, onset_s: 5.0}\n", *dir);
  const ReplayPass faulted = runReplay(f.log, f.setup, true);
  EXPECT_EQ(faulted.result.detection.faults_injected, 1);
  EXPECT_EQ(faulted.result.detection.undetectable_by_design, 1);
  EXPECT_EQ(faulted.result.detection.detected, 0);
  EXPECT_EQ(faulted.result.detection.undetectable_flagged, 0);
}

TEST_F(Sim1, FaultOnASensorTheLogLacksIsBadInput) {
  ReplaySetup setup = setupFromExperiment(src("experiments/paper/sim1.yaml"));
  const LabelMap only_scanner = loadLabelMap(src("experiments/replay/mrpt_laser_labels.yaml"), setup.spec.robot.sensors);
  const RecordedLog log = readRecordedLog(*log_path, setup.spec.robot.sensors, only_scanner);
  EXPECT_THROW((void)faultsFrom("faults:\n  - {sensor: FR, type: comm_error, onset_s: 1}\n", setup.spec.robot.sensors,
                                log, *dir),
               ConfigError);
}

std::vector<std::uint8_t> bytesOf(const mrpt::serialization::CSerializable& o) {
  mrpt::io::CMemoryStream m;
  mrpt::serialization::archiveFrom(m) << o;
  const auto* p = static_cast<const std::uint8_t*>(m.getRawBufferData());
  return {p, p + m.getTotalBytesCount()};
}

TEST_F(Sim1, InjectedCopyReadsWithMrptAndChangesOnlyMatchedObservations) {
  const SensorSuiteSpec& s = spec->robot.sensors;
  const LabelMap labels = defaultLabelMap(s);
  const RecordedLog log = readRecordedLog(*log_path, s, labels);
  const auto faults = faultsFrom("faults:\n  - {sensor: FR, type: comm_error, onset_s: 3.0}\n", s, log, *dir);
  const std::string out = *dir + "/faulted.rawlog";
  const InjectStats st = injectRawlog(*log_path, s, labels, faults, spec->world.origin, 1, out);
  EXPECT_GT(st.observations_changed, 0u);
  EXPECT_EQ(st.observations_withheld, 0u);
  mrpt::obs::CRawlog a, b;
  ASSERT_TRUE(a.loadFromRawLogFile(*log_path));
  ASSERT_TRUE(b.loadFromRawLogFile(out));
  ASSERT_EQ(a.size(), b.size());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto oa = a.getAsObservation(i), ob = b.getAsObservation(i);
    ASSERT_EQ(std::string(oa->GetRuntimeClass()->className), ob->GetRuntimeClass()->className) << i;
    ASSERT_EQ(oa->sensorLabel, ob->sensorLabel) << i;
    ASSERT_EQ(oa->timestamp, ob->timestamp) << i;
    if (bytesOf(*oa) == bytesOf(*ob)) continue;
    ++changed;
    const double t = mrpt::Clock::toDouble(oa->timestamp) - interop::kRawlogEpochUnix_s;
    EXPECT_TRUE(oa->sensorLabel == "rangefinders" || oa->sensorLabel == kStepRecordLabel) << i << " " << oa->sensorLabel;
    EXPECT_GE(t, 3.0 - 1e-6) << i;
  }
  EXPECT_GT(changed, st.observations_changed);  // the rangefinder observations and their step records
  // Replaying the copy sees the fault: FR reads the sentinel from 3 s on, and is flagged.
  const ReplaySetup setup = setupFromExperiment(src("experiments/paper/sim1.yaml"));
  const RecordedLog flog = readRecordedLog(out, s, labels);
  const ReplayPass p = runReplay(flog, setup, false);
  EXPECT_NE(p.result.behaviour_switches + static_cast<int>(p.commands.size()), 0);
  bool sentinel = false;
  for (const LogStep& step : flog.steps)
    for (const Update& u : step.updates)
      if (const auto* r = std::get_if<RangeReading>(&u.reading); r && u.id.index == 2 && step.t_s > 3.1)
        sentinel = sentinel || r->range_m == faults::kCommErrorSentinelM;
  EXPECT_TRUE(sentinel);
}

// ------------------------------------------------------------------------------ real data, bad logs

const char* kStockLog = "/usr/share/mrpt/datasets/localization_demo.rawlog";

TEST(StockDataset, LaserLogOfMrptCommonReplays) {
  ASSERT_TRUE(fs::exists(kStockLog)) << "install Debian's mrpt-common (scripts/setup.sh does)";
  const sensors::RobotDescription robot = sensors::loadRobot(src("experiments/robots/ibis.yaml"));
  const LabelMap labels = loadLabelMap(src("experiments/replay/mrpt_laser_labels.yaml"), robot.sensors);
  const RecordedLog log = readRecordedLog(kStockLog, robot.sensors, labels);
  EXPECT_EQ(log.format, "sensory frames");
  EXPECT_EQ(log.entries, 74u);  // 37 action/sensory-frame pairs
  EXPECT_EQ(matchedCount(log, robot.sensors, {SensorKind::Scanner, 0}), 37);
  EXPECT_EQ(matchedCount(log, robot.sensors, {SensorKind::Odometry, 0}), 37);
  EXPECT_EQ(log.scan_beams_recorded, 361);
  EXPECT_DOUBLE_EQ(log.scan_coverage, 1.0);
  ReplaySetup setup = setupFromFiles(src("experiments/robots/ibis.yaml"), "");
  setup.goal = Vec2(20.0, 0.0);
  const ReplayPass p = runReplay(log, setup, false);
  EXPECT_EQ(p.pose_source, "odometry");
  ASSERT_GT(p.commands.size(), 100u);
  for (const auto& c : p.commands) EXPECT_TRUE(std::isfinite(c.command.left_mps) && std::isfinite(c.command.right_mps));
  // No label map: the scans carry no label, so nothing matches ibis's own labels.
  const RecordedLog none = readRecordedLog(kStockLog, robot.sensors, defaultLabelMap(robot.sensors));
  EXPECT_EQ(matchedCount(none, robot.sensors, {SensorKind::Scanner, 0}), 0);
  EXPECT_EQ(none.unmatched.at("CObservation2DRangeScan ''"), 37);
}

TEST(StockDataset, InjectedScannerFailureInASensoryFrameLog) {
  const sensors::RobotDescription robot = sensors::loadRobot(src("experiments/robots/ibis.yaml"));
  const LabelMap labels = loadLabelMap(src("experiments/replay/mrpt_laser_labels.yaml"), robot.sensors);
  const RecordedLog log = readRecordedLog(kStockLog, robot.sensors, labels);
  const std::string d = tmpDir();
  writeText(d + "/f.yaml", "faults:\n  - {sensor: scanner, type: comm_error, onset_s: 4.0}\n");
  const auto faults = loadFaultFile(d + "/f.yaml", robot.sensors, log);
  const InjectStats st = injectRawlog(kStockLog, robot.sensors, labels, faults, GeodeticOrigin{}, 1, d + "/out.rawlog");
  mrpt::obs::CRawlog a, b;
  ASSERT_TRUE(a.loadFromRawLogFile(kStockLog));
  ASSERT_TRUE(b.loadFromRawLogFile(d + "/out.rawlog"));
  ASSERT_EQ(a.size(), b.size());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.getType(i), b.getType(i)) << i;
    if (a.getType(i) != mrpt::obs::CRawlog::etSensoryFrame) {
      EXPECT_EQ(bytesOf(*a.getAsAction(i)), bytesOf(*b.getAsAction(i))) << i;  // odometry untouched
      continue;
    }
    const auto sa = a.getAsObservations(i), sb = b.getAsObservations(i);
    ASSERT_EQ(sa->size(), sb->size()) << i;
    if (bytesOf(*sa) == bytesOf(*sb)) continue;
    ++changed;
    const auto scan = sb->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    ASSERT_TRUE(scan);
    // Every recorded beam inside the model's 100 degrees reads the sentinel; the others are kept.
    const auto orig = sa->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    EXPECT_FLOAT_EQ(scan->getScanRange(180), 0.01f);
    EXPECT_EQ(scan->getScanRange(0), orig->getScanRange(0));
    EXPECT_GE(mrpt::Clock::toDouble(orig->timestamp) - log.t0_unix_s, 4.0 - 1e-6);
  }
  EXPECT_EQ(changed, st.observations_changed);
  EXPECT_GT(changed, 10u);
}

TEST_F(Sim1, TruncatedAndCorruptLogs) {
  const SensorSuiteSpec& s = spec->robot.sensors;
  std::ifstream in(*log_path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  writeText(*dir + "/cut.rawlog", bytes.substr(0, bytes.size() / 2));
  const RecordedLog cut = readRecordedLog(*dir + "/cut.rawlog", s, defaultLabelMap(s));
  EXPECT_EQ(cut.end, ReadEnd::Truncated);
  EXPECT_NE(cut.end_message.find("entry " + std::to_string(cut.entries)), std::string::npos) << cut.end_message;
  EXPECT_GT(cut.steps.size(), 10u);
  std::string garbage = bytes.substr(0, 10);
  std::mt19937 g(3);
  for (int i = 0; i < 5000; ++i) garbage.push_back(static_cast<char>(g()));
  writeText(*dir + "/garbage.rawlog", garbage);
  EXPECT_THROW((void)readRecordedLog(*dir + "/garbage.rawlog", s, defaultLabelMap(s)), ConfigError);
  writeText(*dir + "/text.rawlog", "name: not a rawlog\n");
  EXPECT_THROW((void)readRecordedLog(*dir + "/text.rawlog", s, defaultLabelMap(s)), ConfigError);
  EXPECT_EQ(sniffFile(*log_path), FileKind::MrptRawlog);
  EXPECT_EQ(sniffFile(kStockLog), FileKind::MrptRawlog);
  EXPECT_EQ(sniffFile(*dir + "/text.rawlog"), FileKind::Text);
}

}  // namespace
}  // namespace ibis::replay
