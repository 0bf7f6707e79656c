// Replay throughput: log-seconds replayed per wall second for a recorded Simulation 1 (reading
// and deserializing the rawlog included), against the closed-loop run that recorded it.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "ibis/experiment/closed_loop.h"
#include "ibis/experiment/observers.h"
#include "ibis/experiment/runner.h"
#include "ibis/replay/replay.h"

namespace {

using namespace ibis;

const experiment::ExperimentSpec& sim1() {
  static const experiment::ExperimentSpec s =
      experiment::loadExperiment(std::string(IBIS_SOURCE_DIR) + "/experiments/paper/sim1.yaml");
  return s;
}

const std::string& recordedSim1() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() / ("ibis_bench_sim1_" + std::to_string(::getpid()) + ".rawlog")).string();
    experiment::RunResult r;
    experiment::ClosedLoop loop(sim1(), sim1().runs.front(), r);
    experiment::RawlogObserver rec(p, "bench", sim1().robot.sensors);
    loop.addObserver(rec);
    loop.run();
    return p;
  }();
  return path;
}

void BM_ClosedLoopSim1(benchmark::State& state) {  // the baseline: the run that writes the log
  double sim_s = 0.0;
  for (auto _ : state) {
    const auto r = experiment::runOne(sim1(), sim1().runs.front(), {});
    sim_s += r.duration_s;
  }
  state.counters["log_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopSim1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReplaySim1(benchmark::State& state) {
  const std::string& path = recordedSim1();
  replay::ReplaySetup setup = replay::setupFromExperiment(std::string(IBIS_SOURCE_DIR) + "/experiments/paper/sim1.yaml");
  double log_s = 0.0;
  for (auto _ : state) {
    const replay::RecordedLog log =
        replay::readRecordedLog(path, setup.spec.robot.sensors, replay::defaultLabelMap(setup.spec.robot.sensors));
    const replay::ReplayPass p = replay::runReplay(log, setup, false);
    benchmark::DoNotOptimize(p.commands.data());
    log_s += log.duration_s;
  }
  state.counters["log_s_per_wall_s"] = benchmark::Counter(log_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReplaySim1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadSim1Only(benchmark::State& state) {  // deserialization and mapping alone
  const std::string& path = recordedSim1();
  const auto& s = sim1().robot.sensors;
  for (auto _ : state) benchmark::DoNotOptimize(replay::readRecordedLog(path, s, replay::defaultLabelMap(s)).steps.size());
}
BENCHMARK(BM_ReadSim1Only)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
