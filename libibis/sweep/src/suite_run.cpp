// ibis suite: world generation, the episodes in the executor's workers, suite.csv (sweep/suite.h).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ibis/core/error.h"
#include "ibis/core/format.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/csv.h"
#include "ibis/io/files.h"
#include "ibis/sweep/executor.h"
#include "ibis/sweep/suite.h"
#include "ibis/worldgen/generator.h"

namespace ibis::sweep {
namespace {

struct SuiteEpisode {
  std::size_t world{0}, controller{0}, condition{0};
  std::uint64_t seed{1};
};

std::string num(double v) { return std::isnan(v) ? "" : format::general(v, 9); }

/// The base experiment on one generated world with one controller and condition.
experiment::ExperimentSpec episodeSpec(const SuiteSpec& spec, const world::World& w, const SuiteController& c,
                                       double optimum_time_s) {
  experiment::ExperimentSpec e = spec.base;
  e.world = w;
  e.world_file = w.name;
  e.start = w.start;
  e.goal_m = w.goal_m;
  e.t_max_s = spec.t_max_base_s + spec.t_max_per_optimum * optimum_time_s;
  e.controller = c.params;
  e.baseline.type = c.type;
  e.name = spec.name;
  return e;
}

std::string episodeRow(const SuiteSpec& spec, const std::vector<world::World>& worlds,
                       const std::vector<const SuiteController*>& controllers,
                       const std::vector<SuiteCondition>& conditions, const SuiteEpisode& ep) {
  const world::World& w = worlds[ep.world];
  const SuiteController& c = *controllers[ep.controller];
  const SuiteCondition& cond = conditions[ep.condition];
  const double optimum_time_s = w.generated.optimum_length_m / spec.speed_cap_mps;
  const experiment::ExperimentSpec e = episodeSpec(spec, w, c, optimum_time_s);
  experiment::RunSpec run;
  run.name = w.name;  // the same noise streams for every controller and condition on a world
  run.seed = ep.seed;
  run.faults = cond.faults;
  const experiment::RunResult r = experiment::runOne(e, run, experiment::RunOutputs{});
  const bool reached = r.indices.reached;
  const double T_s = r.duration_s;
  const double score = reached && T_s > 0.0 ? std::min(1.0, optimum_time_s / T_s) : 0.0;
  std::ostringstream os;
  os << w.name << ',' << w.generated.kind << ',' << format::fixed(w.generated.difficulty, 3) << ',' << c.name << ','
     << cond.name << ',' << ep.seed << ',' << (reached ? 1 : 0) << ',' << r.collisions << ',' << (r.fell ? 1 : 0) << ','
     << (r.stuck ? 1 : 0) << ',' << (r.out_of_bounds ? 1 : 0) << ',' << (r.emergency_stop ? 1 : 0) << ',' << num(T_s)
     << ',' << num(optimum_time_s) << ',' << num(score) << ',' << num(r.min_clearance_m) << ','
     << num(r.final_goal_distance_m);
  return os.str();
}

std::vector<world::World> generateWorlds(const SuiteSpec& spec, const std::string& dir) {
  io::createDirectories(dir);
  std::vector<world::World> worlds;
  for (const SuiteWorldSpec& ws : spec.worlds) {
    worldgen::GenerateOptions o;
    o.kind = ws.kind;
    o.seed = ws.seed;
    o.difficulty = ws.difficulty;
    o.footprint = spec.base.robot.platform.footprint();
    world::World w = worldgen::generate(o);
    for (const world::World& other : worlds)
      if (other.name == w.name) throw ConfigError(Where{spec.source_file, 0, "worlds"}, "world " + w.name + " is listed twice");
    io::writeFileAtomically(dir + "/" + w.name + ".yaml", worldgen::worldYaml(w), io::AtomicFile::Sync::Fast);
    w.source_file = dir + "/" + w.name + ".yaml";
    worlds.push_back(std::move(w));
  }
  return worlds;
}

std::vector<const SuiteController*> chosenControllers(const SuiteSpec& spec, const SuiteOptions& o) {
  const std::vector<std::string>& names = o.controllers.empty() ? spec.default_controllers : o.controllers;
  std::vector<const SuiteController*> out;
  for (const std::string& n : names) {
    const SuiteController* found = nullptr;
    for (const SuiteController& c : spec.controllers)
      if (c.name == n) found = &c;
    if (found == nullptr) {
      std::string all;
      for (const SuiteController& c : spec.controllers) all += (all.empty() ? "" : ", ") + c.name;
      throw ConfigError(Where{"--controllers", 0, ""}, "no controller '" + format::printable(n) + "' in the suite; it has " + all);
    }
    out.push_back(found);
  }
  return out;
}

}  // namespace

SuiteReport runSuite(const SuiteSpec& spec, const SuiteOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  io::createDirectories(o.out_dir);
  const std::vector<const SuiteController*> controllers = chosenControllers(spec, o);
  const std::vector<world::World> worlds = generateWorlds(spec, o.out_dir + "/worlds");
  SuiteReport report;
  report.worlds = worlds.size();
  report.generate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<SuiteEpisode> episodes;
  for (std::size_t c = 0; c < controllers.size(); ++c)
    for (std::size_t k = 0; k < o.conditions.size(); ++k)
      for (std::size_t w = 0; w < worlds.size(); ++w)
        for (int s = 1; s <= o.seeds; ++s) episodes.push_back(SuiteEpisode{w, c, k, static_cast<std::uint64_t>(s)});
  report.episodes = episodes.size();
  std::vector<std::size_t> tasks(episodes.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) tasks[i] = i;

  const std::string csv_file = o.out_dir + "/suite.csv";
  io::AtomicFile csv(csv_file, io::AtomicFile::Sync::Fast);
  csv.stream() << io::csvRecord(suiteColumns()) << '\n';
  std::vector<std::vector<std::string>> rows;
  const bool bar = o.progress && isatty(STDERR_FILENO);
  const auto row = [&](std::size_t i) { return episodeRow(spec, worlds, controllers, o.conditions, episodes[i]); };
  const auto sink = [&](std::size_t, const std::string& r) {
    csv.stream() << r << '\n';
    rows.push_back(io::splitCsvRecord(r));
    if (bar) std::fprintf(stderr, "\r%zu/%zu episodes ", rows.size(), episodes.size());
  };
  ExecutorOptions eo;
  eo.jobs = std::max(1, o.jobs);
  execute(tasks, row, sink, eo);
  if (bar) std::fprintf(stderr, "\n");
  csv.commit();
  io::writeFileAtomically(o.out_dir + "/summary.md", suiteSummary(rows));
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace ibis::sweep
