#include "ibis/sweep/sweep.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "ibis/core/format.h"
#include "ibis/core/sensor_registry.h"
#include "ibis/core/stats.h"
#include "ibis/faults/fault_spec.h"
#include "ibis/io/csv.h"
#include "ibis/io/yaml.h"
#include "ibis/world/contact.h"
#include "ibis/experiment/runner.h"

namespace ibis::sweep {
namespace {

// ------------------------------------------------------------------------------ spec loading

std::vector<std::vector<std::string>> expandFailureSets(const io::Node& f,
                                                       const std::map<std::string, std::string>& known) {
  f.allowKeys({"each_of", "subsets_of", "k_subsets_of", "sets", "include_nominal"});
  int forms = 0;
  for (const char* k : {"each_of", "subsets_of", "k_subsets_of", "sets"}) forms += f.has(k) ? 1 : 0;
  if (forms != 1) f.fail("give exactly one of each_of, subsets_of, k_subsets_of, sets");
  auto sensorList = [&known](const io::Node& list) {
    list.expectSequence();
    std::vector<std::string> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string s = list[i].asString();
      if (!known.count(s)) {
        std::string names;
        for (const auto& k : known) names += (names.empty() ? "" : ", ") + k.first;
        list[i].fail("unknown sensor '" + s + "'; known: " + names);
      }
      if (std::find(out.begin(), out.end(), s) != out.end()) list[i].fail("sensor '" + s + "' listed twice");
      out.push_back(s);
    }
    return out;
  };
  std::vector<std::vector<std::string>> sets;
  const bool nominal = f.getBool("include_nominal", true);
  if (const auto each = f.find("each_of")) {
    if (nominal) sets.push_back({});
    for (const auto& s : sensorList(*each)) sets.push_back({s});
  } else if (const auto sub = f.find("subsets_of")) {
    const auto sensors = sensorList(*sub);
    if (sensors.size() > 16) sub->fail("at most 16 sensors (65536 subsets)");
    for (std::uint32_t mask = 0; mask < (1u << sensors.size()); ++mask) {  // ordered by mask
      std::vector<std::string> set;
      for (std::size_t i = 0; i < sensors.size(); ++i)
        if (mask & (1u << i)) set.push_back(sensors[i]);
      sets.push_back(set);
    }
  } else if (const auto ks = f.find("k_subsets_of")) {
    ks->allowKeys({"sensors", "k"});
    const auto sensors = sensorList(ks->at("sensors"));
    const long long k = ks->getInt("k", 1, 1, static_cast<long long>(sensors.size()));
    if (nominal) sets.push_back({});
    std::vector<int> pick(sensors.size(), 0);
    std::fill(pick.begin(), pick.begin() + k, 1);
    do {  // lexicographic by sensor position
      std::vector<std::string> set;
      for (std::size_t i = 0; i < sensors.size(); ++i)
        if (pick[i]) set.push_back(sensors[i]);
      sets.push_back(set);
    } while (std::prev_permutation(pick.begin(), pick.end()));
  } else {
    const io::Node list = f.at("sets");
    list.expectSequence();
    for (std::size_t i = 0; i < list.size(); ++i) sets.push_back(sensorList(list[i]));
  }
  if (sets.empty()) f.fail("the failure sets expand to nothing");
  return sets;
}

std::vector<std::uint64_t> expandSeeds(const io::Node& n) {
  std::vector<std::uint64_t> seeds;
  if (n.isSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      const long long s = n[i].asInt();
      if (s < 0) n[i].fail("seeds must be >= 0");
      seeds.push_back(static_cast<std::uint64_t>(s));
    }
  } else {
    n.allowKeys({"from", "to"});
    const long long from = n.getInt("from", 1, 0), to = n.getInt("to", from, 0);
    if (to < from) n.fail("'to' must be >= 'from'");
    if (to - from >= 1000000) n.fail("at most a million seeds");
    for (long long s = from; s <= to; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
  }
  if (seeds.empty()) n.fail("the seeds expand to nothing");
  return seeds;
}

std::string templateName(const io::Node& t) {
  std::string name = t.getString("type", "?");
  std::string params;
  for (const auto& k : t.keys()) {
    if (k == "type") continue;
    YAML::Emitter em;
    em << YAML::Flow << t.at(k).raw();
    params += (params.empty() ? "" : ",") + k + "=" + em.c_str();
  }
  return params.empty() ? name : name + "(" + params + ")";
}

std::string joinSet(const std::vector<std::string>& set) {
  if (set.empty()) return "none";
  std::string s;
  for (const auto& x : set) s += (s.empty() ? "" : "+") + x;
  return s;
}

}  // namespace

SweepSpec loadSweep(const std::string& path) {
  const io::Node root = io::Node::loadFile(path);
  root.allowKeys({"name", "description", "experiment", "factors"});
  SweepSpec spec;
  spec.source_file = path;
  spec.name = root.getString("name", std::filesystem::path(path).stem().string());
  const io::Node exp_node = root.at("experiment");
  const std::string exp_file = exp_node.resolvePath(exp_node.asString());
  if (!std::filesystem::is_regular_file(exp_file)) exp_node.fail("file not found: " + exp_file);
  const experiment::ExperimentSpec base = experiment::loadExperiment(exp_file);

  const io::Node factors = root.at("factors");
  factors.allowKeys({"failed_sensors", "include_nominal", "faults", "onset_s", "seeds", "worlds"});

  // Every sensor of the robot by name, with its kind (for per-kind fault templates such as
  // {type: comm_error, radar: {type: off}}).
  const SensorRegistry registry(base.robot.sensors);
  std::map<std::string, std::string> kind_of;
  for (const SensorInfo& s : registry.all()) kind_of[s.name] = toString(s.id.kind);

  std::vector<std::vector<std::string>> sets{{}};
  if (const auto f = factors.find("failed_sensors")) sets = expandFailureSets(*f, kind_of);

  std::vector<io::Node> templates;
  if (const auto ft = factors.find("faults")) {
    ft->expectSequence();
    if (ft->size() == 0) ft->fail("the fault templates expand to nothing");
    for (std::size_t i = 0; i < ft->size(); ++i) {
      (*ft)[i].expectMap();
      if ((*ft)[i].has("sensor") || (*ft)[i].has("onset_s"))
        (*ft)[i].fail("a fault template names no sensor and no onset_s: they come from failed_sensors and onset_s");
      templates.push_back((*ft)[i]);
      spec.fault_template_names.push_back(templateName((*ft)[i]));
    }
  } else {
    templates.push_back(io::Node::loadString("{type: comm_error}", path));
    spec.fault_template_names.push_back("comm_error");
  }

  std::vector<double> onsets{1.0};
  if (const auto on = factors.find("onset_s")) {
    on->expectSequence();
    onsets.clear();
    for (std::size_t i = 0; i < on->size(); ++i) {
      const double t = (*on)[i].asDouble();
      if (t < 0.0 || t > base.t_max_s) (*on)[i].fail("onset must be in [0, t_max_s]");
      onsets.push_back(t);
    }
    if (onsets.empty()) on->fail("the onset times expand to nothing");
  }
  std::vector<std::uint64_t> seeds{1};
  if (const auto sd = factors.find("seeds")) seeds = expandSeeds(*sd);

  spec.bases.push_back(base);
  spec.world_names.push_back(base.world.name);
  if (const auto ws = factors.find("worlds")) {
    ws->expectSequence();
    if (ws->size() == 0) ws->fail("the worlds expand to nothing");
    spec.bases.clear();
    spec.world_names.clear();
    for (std::size_t i = 0; i < ws->size(); ++i) {
      const std::string wf = (*ws)[i].resolvePath((*ws)[i].asString());
      if (!std::filesystem::is_regular_file(wf)) (*ws)[i].fail("file not found: " + wf);
      experiment::ExperimentSpec b = base;
      b.world_file = wf;
      b.world = world::loadWorld(wf);
      if (!b.world.bounds.contains(b.start.position()) ||
          world::ContactChecker(b.world).inContact(b.start, b.robot.platform.footprint()))
        (*ws)[i].fail("the base experiment's start is not free in this world (the robot's footprint overlaps an obstacle)");
      if (!b.world.bounds.contains(b.goal_m) || world::pointInsideObstacle(b.world, b.goal_m))
        (*ws)[i].fail("the base experiment's goal is not free in this world");
      spec.world_names.push_back(b.world.name);
      spec.bases.push_back(std::move(b));
    }
  }

  // Expand in a fixed order: world, failure set, fault template, onset, seed. Every distinct
  // (set, template, onset) schedule is parsed once here, so bad input stops before any episode.
  std::map<std::tuple<std::size_t, std::size_t, std::size_t>, std::vector<faults::FaultSpec>> schedules;
  for (std::size_t si = 0; si < sets.size(); ++si) {
    for (std::size_t ti = 0; ti < templates.size(); ++ti) {
      for (std::size_t oi = 0; oi < onsets.size(); ++oi) {
        YAML::Node list(YAML::NodeType::Sequence);
        for (const auto& sensor : sets[si]) {
          const io::Node& t = templates[ti];
          const std::string& kind = kind_of.at(sensor);  // expandFailureSets accepts known names only
          YAML::Node f(YAML::NodeType::Map);
          const YAML::Node chosen = t.has(kind) ? t.at(kind).raw() : t.raw();
          for (auto it = chosen.begin(); it != chosen.end(); ++it) {
            const std::string key = it->first.as<std::string>();
            if (!sensorKindFromString(key)) f[key] = YAML::Clone(it->second);
          }
          f["sensor"] = sensor;
          f["onset_s"] = onsets[oi];
          list.push_back(f);
        }
        const io::Node n(list, std::make_shared<const std::string>(path), templates[ti].keyPath());
        try {
          schedules[{si, ti, oi}] = faults::parseFaults(n, base.robot.sensors);
        } catch (const ConfigError& e) {
          // The synthesized list has no lines of its own: report at the template.
          throw ConfigError(templates[ti].where(), e.message() + " (failed sensors " + joinSet(sets[si]) +
                                                       "; give a per-kind template, e.g. {type: comm_error, radar: {type: off}})");
        }
      }
    }
  }
  std::size_t index = 0;
  for (std::size_t wi = 0; wi < spec.bases.size(); ++wi)
    for (std::size_t si = 0; si < sets.size(); ++si)
      for (std::size_t ti = 0; ti < templates.size(); ++ti)
        for (std::size_t oi = 0; oi < onsets.size(); ++oi)
          for (const std::uint64_t seed : seeds) {
            Episode e;
            e.index = index++;
            e.base = wi;
            e.failed_sensors = sets[si];
            e.fault_template = ti;
            e.onset_s = onsets[oi];
            e.run.name = "episode" + std::to_string(e.index);
            e.run.seed = seed;
            e.run.faults = schedules.at({si, ti, oi});
            spec.episodes.push_back(std::move(e));
          }
  if (spec.episodes.empty()) factors.fail("the factors expand to no episode");
  return spec;
}

// ------------------------------------------------------------------------------ running

namespace {

const std::vector<std::string>& resultColumns() {
  static const std::vector<std::string> cols = {
      "episode", "world", "failed_sensors", "n_failed", "fault", "onset_s", "seed",
      "reached", "E_m2s", "S_mps", "s_m", "T_s", "vmax_mps", "vmean_mps", "collisions", "min_clearance_m",
      "duration_s", "final_goal_distance_m", "emergency_stop", "aborted", "handovers", "behaviour_switches",
      "faults_injected", "detected", "missed_detections", "false_alarms", "detection_latency_mean_s"};
  return cols;
}

/// A results.csv cell: 9 significant digits, empty for NaN (no value), "inf" for a missed goal.
std::string num(double v) { return std::isnan(v) ? "" : format::general(v, 9); }

std::string resultRow(const SweepSpec& spec, const Episode& e, const experiment::RunResult& r) {
  std::ostringstream os;
  os << e.index << ',' << spec.world_names[e.base] << ',' << joinSet(e.failed_sensors) << ','
     << e.failed_sensors.size() << ',' << '"' << spec.fault_template_names[e.fault_template] << '"' << ','
     << num(e.onset_s) << ',' << e.run.seed << ',' << (r.indices.reached ? 1 : 0) << ',' << num(r.indices.E_m2s)
     << ',' << num(r.indices.S_mps) << ',' << num(r.indices.s_m) << ',' << num(r.indices.T_s) << ','
     << num(r.indices.vmax_mps) << ',' << num(r.indices.vmean_mps) << ',' << r.collisions << ','
     << num(r.min_clearance_m) << ',' << num(r.duration_s) << ',' << num(r.final_goal_distance_m) << ','
     << (r.emergency_stop ? 1 : 0) << ',' << (r.aborted ? 1 : 0) << ',' << r.handovers << ','
     << r.behaviour_switches << ',' << r.detection.faults_injected << ',' << r.detection.detected << ','
     << r.detection.missed << ',' << r.detection.false_alarms << ',' << num(r.detection.latency_mean_s);
  return os.str();
}

std::string header() {
  std::string h;
  for (const auto& c : resultColumns()) h += (h.empty() ? "" : ",") + c;
  return h;
}

/// Number of complete rows already in results.csv; a torn last row (an interrupted write) is cut off.
std::size_t completedRows(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return 0;
  io::CsvReader reader(in);
  std::vector<std::string> fields;
  if (!reader.next(fields) || !reader.complete()) return 0;
  if (fields != resultColumns())
    throw ConfigError(Where{file, 1, ""}, "results.csv has other columns than this version of ibis writes; use another --out");
  std::size_t rows = 0;
  std::streamoff good_end = reader.endOfLastComplete();
  while (reader.next(fields) && reader.complete() && fields.size() == resultColumns().size()) {
    ++rows;
    good_end = reader.endOfLastComplete();
  }
  in.close();
  std::filesystem::resize_file(file, static_cast<std::uintmax_t>(good_end));
  return rows;
}

void drawProgress(std::size_t done, std::size_t total, double elapsed_s, std::size_t done_here) {
  const int width = 30;
  const double frac = total ? static_cast<double>(done) / total : 1.0;
  const int filled = static_cast<int>(frac * width);
  const double rate = elapsed_s > 0 ? done_here / elapsed_s : 0.0;
  const double left = rate > 0 ? (total - done) / rate : 0.0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu episodes, %.1f/s, %dm%02ds left ", std::string(filled, '=').c_str(),
               std::string(width - filled, ' ').c_str(), done, total, rate, static_cast<int>(left) / 60,
               static_cast<int>(left) % 60);
  std::fflush(stderr);
}

}  // namespace

SweepReport runSweep(const SweepSpec& spec, const SweepOptions& opt) {
  namespace fs = std::filesystem;
  fs::create_directories(opt.out_dir);
  const std::string results_file = opt.out_dir + "/results.csv";
  const std::string timings_file = opt.out_dir + "/timings.csv";
  SweepReport report;
  report.episodes_total = spec.episodes.size();
  std::size_t start = 0;
  if (opt.resume) {
    start = completedRows(results_file);
  } else if (fs::exists(results_file)) {
    fs::remove(results_file);
  }
  report.episodes_skipped = start;
  const bool fresh_results = start == 0;
  std::ofstream results(results_file, std::ios::app);
  if (fresh_results) results << header() << '\n' << std::flush;
  std::ofstream timings(timings_file, opt.resume ? std::ios::app : std::ios::trunc);
  if (!opt.resume || fs::file_size(timings_file) == 0) timings << "episode,worker,wall_s\n";

  const auto t0 = std::chrono::steady_clock::now();
  const int jobs = std::max(1, opt.jobs);
  std::vector<int> fds(jobs, -1);
  std::vector<pid_t> pids(jobs, -1);
  for (int w = 0; w < jobs; ++w) {
    int p[2];
    if (pipe(p) != 0) throw std::runtime_error("pipe() failed");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork() failed");
    if (pid == 0) {  // worker: episodes start+w, start+w+jobs, ...
      close(p[0]);
      FILE* out = fdopen(p[1], "w");
      for (std::size_t i = start + w; i < spec.episodes.size(); i += jobs) {
        const Episode& e = spec.episodes[i];
        const auto te = std::chrono::steady_clock::now();
        const experiment::RunResult r = experiment::runOne(spec.bases[e.base], e.run, experiment::RunOutputs{});
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - te).count();
        std::fprintf(out, "%zu %.6f %s\n", i, wall, resultRow(spec, e, r).c_str());
        std::fflush(out);
      }
      std::fclose(out);
      _exit(0);
    }
    close(p[1]);
    fds[w] = p[0];
    pids[w] = pid;
  }

  // Merge the workers' rows in episode order.
  std::map<std::size_t, std::string> pending;
  std::vector<std::string> partial(jobs);
  std::size_t next = start;
  int open_pipes = jobs;
  const bool bar = opt.progress && isatty(STDERR_FILENO);
  while (open_pipes > 0) {
    std::vector<pollfd> pfds;
    std::vector<int> who;
    for (int w = 0; w < jobs; ++w)
      if (fds[w] >= 0) pfds.push_back({fds[w], POLLIN, 0}), who.push_back(w);
    if (poll(pfds.data(), pfds.size(), -1) < 0) continue;
    for (std::size_t k = 0; k < pfds.size(); ++k) {
      if (!(pfds[k].revents & (POLLIN | POLLHUP))) continue;
      const int w = who[k];
      char buf[65536];
      const ssize_t n = read(fds[w], buf, sizeof buf);
      if (n <= 0) {
        close(fds[w]);
        fds[w] = -1;
        --open_pipes;
        continue;
      }
      partial[w].append(buf, static_cast<std::size_t>(n));
      std::size_t nl;
      while ((nl = partial[w].find('\n')) != std::string::npos) {
        const std::string line = partial[w].substr(0, nl);
        partial[w].erase(0, nl + 1);
        std::istringstream is(line);
        std::size_t idx;
        double wall;
        is >> idx >> wall;
        std::string row;
        std::getline(is, row);
        if (!row.empty() && row[0] == ' ') row.erase(0, 1);
        timings << idx << ',' << w << ',' << wall << '\n';
        pending.emplace(idx, std::move(row));
      }
    }
    while (!pending.empty() && pending.begin()->first == next) {
      results << pending.begin()->second << '\n';
      pending.erase(pending.begin());
      ++next;
      ++report.episodes_run;
    }
    results.flush();
    if (bar)
      drawProgress(next, spec.episodes.size(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), report.episodes_run);
  }
  int failed_workers = 0;
  for (const pid_t pid : pids) {
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed_workers;
  }
  if (bar) std::fprintf(stderr, "\n");
  if (failed_workers > 0 || next != spec.episodes.size())
    throw std::runtime_error("a sweep worker failed; results.csv holds the " + std::to_string(next) +
                             " episodes completed in order (rerun with --resume)");
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  results.close();
  std::ofstream(opt.out_dir + "/summary.md") << aggregateResults(results_file, opt.out_dir + "/summary.csv");
  return report;
}

// ------------------------------------------------------------------------------ aggregation

std::string aggregateResults(const std::string& results_csv, const std::string& summary_csv) {
  std::ifstream in(results_csv);
  std::string line;
  if (!std::getline(in, line)) return "";
  const auto cols = io::splitCsvRecord(line);
  auto col = [&cols](const std::string& name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  const std::vector<std::string> factors = {"world", "failed_sensors", "n_failed", "fault", "onset_s"};
  const std::vector<std::string> metrics = {"E_m2s", "S_mps", "s_m", "T_s", "vmax_mps", "vmean_mps", "min_clearance_m",
                                           "handovers", "detected", "false_alarms"};
  // factor -> level -> (episodes, reached, collisions, metric accumulators); levels keep first-seen order
  struct Level {
    long episodes{0}, reached{0}, collisions{0};
    std::vector<stats::MeanCi> m;
  };
  std::map<std::string, std::vector<std::pair<std::string, Level>>> table;
  while (std::getline(in, line)) {
    const auto f = io::splitCsvRecord(line);
    if (f.size() != cols.size()) continue;
    for (const auto& factor : factors) {
      auto& levels = table[factor];
      const std::string& value = f[col(factor)];
      auto it = std::find_if(levels.begin(), levels.end(), [&](const auto& l) { return l.first == value; });
      if (it == levels.end()) {
        levels.push_back({value, Level{0, 0, 0, std::vector<stats::MeanCi>(metrics.size())}});
        it = levels.end() - 1;
      }
      Level& L = it->second;
      ++L.episodes;
      L.reached += f[col("reached")] == "1";
      L.collisions += std::stol(f[col("collisions")]) > 0;
      for (std::size_t k = 0; k < metrics.size(); ++k) {
        const std::string& v = f[col(metrics[k])];
        if (v.empty() || v == "inf") continue;  // s and T are infinite when the goal is missed
        L.m[k].add(std::stod(v));
      }
    }
  }
  std::ostringstream md;
  std::ofstream csv(summary_csv);
  csv << "factor,level,episodes,reached_fraction,collision_fraction";
  for (const auto& m : metrics) csv << ',' << m << "_mean," << m << "_ci95";
  csv << '\n';
  for (const auto& factor : factors) {
    const auto& levels = table[factor];
    if (levels.size() < 2 && factor != "failed_sensors") continue;  // a constant factor says nothing
    md << "\n### by " << factor << "\n\n| " << factor << " | episodes | reached | collided |";
    for (const auto& m : metrics) md << ' ' << m << " |";
    md << "\n|---|---:|---:|---:|";
    for (std::size_t k = 0; k < metrics.size(); ++k) md << "---:|";
    md << '\n';
    for (const auto& [value, L] : levels) {
      md << "| " << value << " | " << L.episodes << " | " << std::fixed << std::setprecision(3)
         << static_cast<double>(L.reached) / L.episodes << " | " << static_cast<double>(L.collisions) / L.episodes << " |";
      csv << factor << ",\"" << value << "\"," << L.episodes << ',' << num(static_cast<double>(L.reached) / L.episodes)
          << ',' << num(static_cast<double>(L.collisions) / L.episodes);
      for (const auto& acc : L.m) {
        const double ci = acc.ci95();
        if (acc.n() == 0)
          md << " inf";  // no finite value: s and T of runs that all missed the goal
        else
          md << ' ' << std::setprecision(3) << acc.mean();
        if (std::isfinite(ci)) md << " ± " << ci;
        md << " |";
        csv << ',' << num(acc.mean()) << ',' << num(ci);
      }
      md << '\n';
      csv << '\n';
    }
  }
  return md.str();
}

}  // namespace ibis::sweep
