#include "ibis/calibration/reconstruct.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "ibis/core/format.h"
#include "ibis/io/files.h"
#include "ibis/io/yaml.h"
#include "ibis/sweep/executor.h"

namespace ibis::calibration {
namespace {

bool validName(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

const experiment::RunSpec* findRun(const experiment::ExperimentSpec& spec, const std::string& name) {
  for (const auto& r : spec.runs)
    if (r.name == name) return &r;
  return nullptr;
}

Reading parseReading(const io::Node& n, const control::ControllerParams& base, std::set<std::string>& names) {
  n.expectMap();
  n.allowKeys({"name", "rests_on", "doc", "controller", "params"});
  Reading r;
  r.where = n.where();
  const io::Node name = n.at("name");
  r.name = name.asString();
  if (!validName(r.name)) name.fail("a reading's name is 1-64 characters of [A-Za-z0-9_-] (it names a folder)");
  if (!names.insert(r.name).second) name.fail("reading '" + r.name + "' is named twice");
  r.rests_on = n.at("rests_on").asString();
  if (r.rests_on.empty()) n.at("rests_on").fail("must quote the study's sentence the reading rests on");
  r.doc = n.getString("doc", "");
  r.controller = base;
  if (auto c = n.find("controller")) {
    c->expectMap();
    r.controller = control::parseControllerParams(*c, base);
  }
  if (auto p = n.find("params")) {
    p->expectSequence();
    for (std::size_t i = 0; i < p->size(); ++i) r.params.push_back((*p)[i].asString());
    try {
      (void)selectCalibrationParams(r.params);
    } catch (const ConfigError& e) {
      p->fail(e.message());
    }
  }
  return r;
}

}  // namespace

ReadingsSpec loadReadings(const std::string& path, const experiment::ExperimentSpec& spec) {
  const io::Node root = io::Node::loadFile(path);
  root.expectMap();
  root.allowKeys({"description", "experiment", "base", "calibrate_on", "budget", "readings"});
  if (root.has("experiment")) (void)root.at("experiment").inputFile();  // for ibis validate; the command line's wins
  ReadingsSpec rs;
  rs.source_file = path;
  control::ControllerParams base = spec.controller;
  rs.base_file = spec.controller_file;
  if (root.has("base")) {
    rs.base_file = root.at("base").inputFile();
    base = control::loadControllerParams(rs.base_file);
  }
  if (spec.runs.empty()) root.fail("the experiment has no run");
  rs.calibrate_on = root.getString("calibrate_on", spec.runs.front().name);
  if (findRun(spec, rs.calibrate_on) == nullptr) root.at("calibrate_on").fail("no run named '" + rs.calibrate_on + "' in the experiment");
  if (auto b = root.find("budget")) {
    b->expectMap();
    b->allowKeys({"seeds", "starts", "max_iterations"});
    rs.seeds = static_cast<int>(b->getInt("seeds", rs.seeds, 1, 100));
    rs.starts = static_cast<int>(b->getInt("starts", rs.starts, 1, 100));
    rs.max_iterations = static_cast<int>(b->getInt("max_iterations", rs.max_iterations, 0, 1000));
  }
  const io::Node list = root.at("readings");
  list.expectSequence();
  if (list.size() == 0) list.fail("needs at least one reading");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) rs.readings.push_back(parseReading(list[i], base, names));
  return rs;
}

int countOrderings(const std::vector<std::array<double, 6>>& ours, const std::vector<std::array<double, 6>>& ref,
                   int* pairs) {
  IBIS_CHECK(ours.size() == ref.size(), "orderings: run counts differ");
  int match = 0, n = 0;
  for (std::size_t k = 0; k < 6; ++k)
    for (std::size_t a = 0; a < ours.size(); ++a)
      for (std::size_t b = a + 1; b < ours.size(); ++b) {
        ++n;
        const double oa = ours[a][k], ob = ours[b][k], ta = ref[a][k], tb = ref[b][k];
        match += ((oa > ob) - (oa < ob)) == ((ta > tb) - (ta < tb)) ? 1 : 0;
      }
  if (pairs != nullptr) *pairs = n;
  return match;
}

namespace {

/// Means, spreads and errors of one run's seeds.
void summarise(RunPrediction& p) {
  const double n = static_cast<double>(p.seeds.size());
  p.reached = 0;
  for (const SeedIndices& s : p.seeds) p.reached += s.reached ? 1 : 0;
  p.mare = p.max_error = 0.0;
  for (std::size_t k = 0; k < 6; ++k) {
    double sum = 0.0, sq = 0.0;
    for (const SeedIndices& s : p.seeds) sum += s.v[k];
    p.mean[k] = sum / n;
    for (const SeedIndices& s : p.seeds) sq += (s.v[k] - p.mean[k]) * (s.v[k] - p.mean[k]);
    p.sd[k] = p.seeds.size() > 1 ? std::sqrt(sq / (n - 1.0)) : 0.0;
    const double e = std::fabs(p.mean[k] - p.reference[k]) / p.reference[k];
    p.mare += e / 6.0;
    p.max_error = std::max(p.max_error, e);
  }
}

/// Orderings on the means, their range over the seeds, the errors and the target.
void score(ReadingScore& s) {
  std::vector<std::array<double, 6>> ours, ref;
  for (RunPrediction& p : s.runs) {
    summarise(p);
    ours.push_back(p.mean);
    ref.push_back(p.reference);
  }
  s.orderings = countOrderings(ours, ref, &s.pairs);
  const std::size_t n_seeds = s.runs.empty() ? 0 : s.runs.front().seeds.size();
  s.orderings_min = s.pairs;
  s.orderings_max = 0;
  for (std::size_t i = 0; i < n_seeds; ++i) {
    std::vector<std::array<double, 6>> one;
    for (const RunPrediction& p : s.runs) one.push_back(p.seeds[i].v);
    const int m = countOrderings(one, ref);
    s.orderings_min = std::min(s.orderings_min, m);
    s.orderings_max = std::max(s.orderings_max, m);
  }
  int predicted = 0;
  s.prediction_mare = 0.0;
  for (const RunPrediction& p : s.runs) {
    if (p.calibrated) {
      s.sim1_max_error = p.max_error;
    } else {
      s.prediction_mare += p.mare;
      ++predicted;
    }
  }
  if (predicted > 0) s.prediction_mare /= predicted;
  s.target = s.orderings >= kTargetOrderings && s.sim1_max_error <= kTargetSim1Error;
}

std::vector<const experiment::RunSpec*> scoredRuns(const experiment::ExperimentSpec& spec) {
  std::vector<const experiment::RunSpec*> out;
  for (const auto& r : spec.runs)
    if (r.reference || spec.reference) out.push_back(&r);
  return out;
}

}  // namespace

ReadingScore scoreReading(const experiment::ExperimentSpec& spec_in, const ReadingsSpec& rs, const Reading& reading,
                          std::string* calibrated_yaml) {
  experiment::ExperimentSpec spec = spec_in;
  spec.controller = reading.controller;
  const experiment::RunSpec& cal_run = *findRun(spec, rs.calibrate_on);
  CalibrationOptions o;
  o.params = reading.params;
  for (int i = 0; i < rs.seeds; ++i) o.seeds.push_back(cal_run.seed + static_cast<std::uint64_t>(i));
  o.starts = rs.starts;
  o.max_iterations = rs.max_iterations;
  const CalibrationResult cr = calibrate(spec, cal_run, o);

  ReadingScore s;
  s.name = reading.name;
  s.cost_before = cr.before.cost;
  s.cost_after = cr.after.cost;
  for (const auto& p : cr.params) s.params.push_back(p.name);
  s.fitted = cr.fitted;
  s.simulations = cr.simulations;
  spec.controller = cr.controller;
  for (const experiment::RunSpec* run : scoredRuns(spec)) {
    RunPrediction p;
    p.run = run->name;
    p.calibrated = run->name == rs.calibrate_on;
    const experiment::ReferenceIndices ref = calibrationReference(spec, *run);
    for (std::size_t k = 0; k < 6; ++k) p.reference[k] = ref.values.at(kCalibIndexNames[k]);
    for (int i = 0; i < rs.seeds; ++i) {
      experiment::RunSpec r = *run;
      r.seed = run->seed + static_cast<std::uint64_t>(i);
      p.seeds.push_back(runIndices(spec, r));
    }
    s.runs.push_back(std::move(p));
  }
  score(s);
  if (calibrated_yaml != nullptr) {
    std::ostringstream header;
    header << "Reading '" << reading.name << "' of " << rs.source_file << ", calibrated on " << spec.name << "/"
           << rs.calibrate_on << " (" << cr.reference.source << ").\n"
           << "Rests on: " << reading.rests_on << "\n"
           << "Generated by: ibis reconstruct (seeds " << rs.seeds << ", starts " << rs.starts << ", max iterations "
           << rs.max_iterations << "); base controller: " << rs.base_file << "\n"
           << "The other simulations are predictions of this controller (docs/readings.md).";
    *calibrated_yaml = calibratedControllerYaml(cr, header.str());
  }
  return s;
}

namespace {

// A score travels from the worker to the parent as one line of space-separated tokens (names are
// [A-Za-z0-9_-], numbers %.17g): the summaries are recomputed from the per-seed values.
std::string serialise(const ReadingScore& s) {
  std::ostringstream os;
  os << s.name << ' ' << format::exact(s.cost_before) << ' ' << format::exact(s.cost_after) << ' ' << s.simulations << ' '
     << s.params.size();
  for (std::size_t i = 0; i < s.params.size(); ++i) os << ' ' << s.params[i] << ' ' << format::exact(s.fitted[i]);
  os << ' ' << s.runs.size();
  for (const RunPrediction& p : s.runs) {
    os << ' ' << p.run << ' ' << (p.calibrated ? 1 : 0);
    for (double r : p.reference) os << ' ' << format::exact(r);
    os << ' ' << p.seeds.size();
    for (const SeedIndices& si : p.seeds) {
      os << ' ' << (si.reached ? 1 : 0) << ' ' << (si.collided ? 1 : 0);
      for (double v : si.v) os << ' ' << format::exact(v);
    }
  }
  return os.str();
}

ReadingScore deserialise(const std::string& line) {
  std::istringstream is(line);
  ReadingScore s;
  std::size_t n = 0;
  is >> s.name >> s.cost_before >> s.cost_after >> s.simulations >> n;
  s.params.resize(n);
  s.fitted.resize(n);
  for (std::size_t i = 0; i < n; ++i) is >> s.params[i] >> s.fitted[i];
  is >> n;
  s.runs.resize(n);
  for (RunPrediction& p : s.runs) {
    int cal = 0;
    std::size_t seeds = 0;
    is >> p.run >> cal;
    p.calibrated = cal != 0;
    for (double& r : p.reference) is >> r;
    is >> seeds;
    p.seeds.resize(seeds);
    for (SeedIndices& si : p.seeds) {
      int reached = 0, collided = 0;
      is >> reached >> collided;
      si.reached = reached != 0;
      si.collided = collided != 0;
      for (double& v : si.v) is >> v;
    }
  }
  IBIS_CHECK(!is.fail(), "reconstruct: a worker's row could not be read back");
  score(s);
  return s;
}

bool ranksBefore(const ReadingScore& a, const ReadingScore& b) {
  if (a.target != b.target) return a.target;
  if (a.orderings != b.orderings) return a.orderings > b.orderings;
  if (a.prediction_mare != b.prediction_mare) return a.prediction_mare < b.prediction_mare;
  return a.name < b.name;
}

}  // namespace

std::vector<ReadingScore> reconstruct(const experiment::ExperimentSpec& spec, ReadingsSpec rs, const ReconstructOptions& o,
                                      const std::string& out_dir) {
  if (o.seeds > 0) rs.seeds = o.seeds;
  if (o.starts > 0) rs.starts = o.starts;
  if (o.max_iterations > 0) rs.max_iterations = o.max_iterations;
  if (!o.only.empty()) {
    std::vector<Reading> kept;
    for (const std::string& name : o.only) {
      auto it = std::find_if(rs.readings.begin(), rs.readings.end(), [&](const Reading& r) { return r.name == name; });
      if (it == rs.readings.end()) throw ConfigError(Where{"", 0, "--only"}, "no reading named '" + name + "' in " + rs.source_file);
      kept.push_back(*it);
    }
    rs.readings = kept;
  }
  if (scoredRuns(spec).size() < 2) throw ConfigError(Where{spec.source_file, 0, "runs"}, "needs at least two runs with a reference");
  for (const Reading& r : rs.readings) io::createDirectories(out_dir + "/" + r.name);

  std::vector<std::size_t> tasks(rs.readings.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) tasks[i] = i;
  std::vector<ReadingScore> scores(tasks.size());
  sweep::ExecutorOptions eo;
  eo.jobs = std::max(1, o.jobs);
  (void)sweep::execute(
      tasks,
      [&](std::size_t t) {
        std::string yaml;
        const ReadingScore s = scoreReading(spec, rs, rs.readings[t], &yaml);
        io::writeFileAtomically(out_dir + "/" + rs.readings[t].name + "/controller.yaml", yaml);
        return serialise(s);
      },
      [&](std::size_t t, const std::string& row) { scores[t] = deserialise(row); }, eo);
  std::stable_sort(scores.begin(), scores.end(), ranksBefore);
  return scores;
}

namespace {

std::string pct(double ratio) { return format::fixed(100.0 * ratio, 1) + " %"; }

const Reading* readingNamed(const ReadingsSpec& rs, const std::string& name) {
  for (const Reading& r : rs.readings)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace

std::string reconstructMarkdown(const std::vector<ReadingScore>& sorted, const ReadingsSpec& rs) {
  std::ostringstream os;
  os << "# Candidate readings, calibrated on " << rs.calibrate_on << " and scored on the other runs\n\n"
     << "Readings file: `" << rs.source_file << "`; base controller: `" << rs.base_file << "`; budget: " << rs.seeds
     << " seeds, " << rs.starts << " starts, " << rs.max_iterations << " iterations per start.\n"
     << "Orderings: pairwise orderings of the seed means that match the study's (range over the single seeds).\n"
     << "Errors: |mean - published| / published, averaged over the six indices (MARE), or the largest (max).\n"
     << "Target: >= " << kTargetOrderings << " orderings and " << rs.calibrate_on << " within "
     << pct(kTargetSim1Error) << " on every index.\n\n";
  if (sorted.empty()) return os.str();
  os << "| rank | reading | orderings | seeds | " << rs.calibrate_on << " max | " << rs.calibrate_on << " MARE |";
  for (const RunPrediction& p : sorted.front().runs)
    if (!p.calibrated) os << " " << p.run << " MARE |";
  os << " reached | cost | target |\n|---:|---|---:|---:|---:|---:|";
  for (const RunPrediction& p : sorted.front().runs)
    if (!p.calibrated) os << "---:|";
  os << "---:|---:|:---:|\n";
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const ReadingScore& s = sorted[i];
    int reached = 0, total = 0;
    double cal_mare = 0.0;
    for (const RunPrediction& p : s.runs) {
      reached += p.reached;
      total += static_cast<int>(p.seeds.size());
      if (p.calibrated) cal_mare = p.mare;
    }
    os << "| " << i + 1 << " | " << s.name << " | " << s.orderings << "/" << s.pairs << " | " << s.orderings_min << "–"
       << s.orderings_max << " | " << pct(s.sim1_max_error) << " | " << pct(cal_mare) << " |";
    for (const RunPrediction& p : s.runs)
      if (!p.calibrated) os << " " << pct(p.mare) << " |";
    os << " " << reached << "/" << total << " | " << format::fixed(s.cost_after, 4) << " | " << (s.target ? "yes" : "no")
       << " |\n";
  }
  os << "\n## Seed means (± sample standard deviation) beside the published values\n\n"
     << "| reading | run | E [m²s] | S [m/s] | s [m] | T [s] | vmax [m/s] | v̄ [m/s] |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  const int prec[6] = {0, 3, 1, 1, 2, 3};
  for (const ReadingScore& s : sorted)
    for (const RunPrediction& p : s.runs) {
      os << "| " << s.name << " | " << p.run << (p.calibrated ? " (fitted)" : "") << " |";
      for (std::size_t k = 0; k < 6; ++k)
        os << " " << format::fixed(p.mean[k], prec[k]) << " ± " << format::fixed(p.sd[k], prec[k]) << " |";
      os << "\n";
    }
  for (const RunPrediction& p : sorted.front().runs) {
    os << "| published | " << p.run << " |";
    for (std::size_t k = 0; k < 6; ++k) os << " " << format::fixed(p.reference[k], prec[k]) << " |";
    os << "\n";
  }
  os << "\n## The readings\n\n";
  for (const ReadingScore& s : sorted) {
    const Reading* r = readingNamed(rs, s.name);
    os << "- **" << s.name << "**";
    if (r != nullptr && !r->doc.empty()) os << ": " << r->doc;
    if (r != nullptr) os << " Rests on: “" << r->rests_on << "”";
    os << " Fitted:";
    for (std::size_t i = 0; i < s.params.size(); ++i) os << (i ? "," : "") << " " << s.params[i] << " = " << format::general(s.fitted[i], 4);
    os << ".\n";
  }
  return os.str();
}

std::string reconstructCsv(const std::vector<ReadingScore>& sorted) {
  std::ostringstream os;
  os << "rank,reading,orderings,pairs,orderings_seed_min,orderings_seed_max,sim1_max_error,prediction_mare";
  if (!sorted.empty())
    for (const RunPrediction& p : sorted.front().runs) os << "," << p.run << "_mare," << p.run << "_reached";
  os << ",cost_before,cost_after,simulations,target\n";
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const ReadingScore& s = sorted[i];
    os << i + 1 << "," << s.name << "," << s.orderings << "," << s.pairs << "," << s.orderings_min << "," << s.orderings_max
       << "," << format::general(s.sim1_max_error, 6) << "," << format::general(s.prediction_mare, 6);
    for (const RunPrediction& p : s.runs) os << "," << format::general(p.mare, 6) << "," << p.reached;
    os << "," << format::general(s.cost_before, 6) << "," << format::general(s.cost_after, 6) << "," << s.simulations << ","
       << (s.target ? 1 : 0) << "\n";
  }
  return os.str();
}

std::string predictionsCsv(const std::vector<ReadingScore>& sorted) {
  std::ostringstream os;
  os << "reading,run,calibrated,index,published,mean,sd,min,max\n";
  for (const ReadingScore& s : sorted)
    for (const RunPrediction& p : s.runs)
      for (std::size_t k = 0; k < 6; ++k) {
        double lo = p.seeds.empty() ? 0.0 : p.seeds.front().v[k], hi = lo;
        for (const SeedIndices& si : p.seeds) lo = std::min(lo, si.v[k]), hi = std::max(hi, si.v[k]);
        os << s.name << "," << p.run << "," << (p.calibrated ? 1 : 0) << "," << kCalibIndexNames[k] << ","
           << format::general(p.reference[k], 6) << "," << format::general(p.mean[k], 6) << "," << format::general(p.sd[k], 6)
           << "," << format::general(lo, 6) << "," << format::general(hi, 6) << "\n";
      }
  return os.str();
}

}  // namespace ibis::calibration
