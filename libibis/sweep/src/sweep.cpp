#include "ibis/sweep/sweep.h"


#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "ibis/core/format.h"
#include "ibis/core/sensor_registry.h"
#include "ibis/faults/fault_spec.h"
#include "ibis/io/field_table.h"
#include "ibis/io/yaml.h"
#include "ibis/sweep/analytic.h"
#include "ibis/sweep/design.h"
#include "ibis/world/contact.h"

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


/// The size first: a sweep too large to expand is refused before anything is allocated or run.
void refuseHugeSweep(const io::Node& factors, std::initializer_list<std::size_t> sizes) {
  long double n = 1.0L;
  for (const std::size_t k : sizes) n *= static_cast<long double>(k);
  if (n > static_cast<long double>(SweepSpec::kMaxEpisodes))
    factors.fail("the factors expand to " + std::to_string(static_cast<unsigned long long>(std::min(n, 1e19L))) +
                 " episodes; at most " + std::to_string(SweepSpec::kMaxEpisodes) + " (split the study into several sweeps)");
}

/// The factors of a sweep as they are read: the context (base experiment, sensors by name and
/// kind, the file) and the levels of each factor (absent factors keep these defaults).
struct Factors {
  const experiment::ExperimentSpec* base{nullptr};
  const std::map<std::string, std::string>* kind_of{nullptr};
  std::string path;
  std::vector<std::vector<std::string>> sets{{}};
  std::vector<io::Node> templates;
  std::vector<std::string> template_names;
  std::vector<double> onsets{1.0};
  std::vector<std::uint64_t> seeds{1};
  std::optional<io::Node> worlds;
  bool include_nominal{true};  // accepted for older files; failed_sensors.include_nominal decides
};

void readTemplates(const io::Node& ft, Factors& f) {
  ft.expectSequence();
  if (ft.size() == 0) ft.fail("the fault templates expand to nothing");
  for (std::size_t i = 0; i < ft.size(); ++i) {
    ft[i].expectMap();
    if (ft[i].has("sensor") || ft[i].has("onset_s"))
      ft[i].fail("a fault template names no sensor and no onset_s: they come from failed_sensors and onset_s");
    f.templates.push_back(ft[i]);
    f.template_names.push_back(templateName(ft[i]));
  }
}

void readOnsets(const io::Node& on, Factors& f) {
  on.expectSequence();
  f.onsets.clear();
  for (std::size_t i = 0; i < on.size(); ++i) {
    const double t = on[i].asDouble();
    if (t < 0.0 || t > f.base->t_max_s) on[i].fail("onset must be in [0, t_max_s]");
    f.onsets.push_back(t);
  }
  if (f.onsets.empty()) on.fail("the onset times expand to nothing");
}

/// The sweep's factors: one row each (the loader, the allowed keys and docs/parameters.md).
const io::FieldTable<Factors>& factorTable() {
  using F = Factors;
  const auto none = [](const F&) { return false; };  // never written back
  static const io::FieldTable<F> t({
      io::custom<F>("failed_sensors", [](const io::Node& n, F& f) { f.sets = expandFailureSets(n, *f.kind_of); }, nullptr, none, "",
                    "the failure sets: exactly one of each_of, subsets_of, k_subsets_of {sensors, k}, sets; include_nominal (default true)"),
      io::boolean<F>(IBIS_FIELD(F, include_nominal), "ignored (older files); failed_sensors.include_nominal decides"),
      io::custom<F>("faults", readTemplates, nullptr, none, "",
                    "fault templates without sensor and onset_s (default [{type: comm_error}]); per-kind overrides as {kind: {...}}"),
      io::custom<F>("onset_s", readOnsets, nullptr, none, "s", "fault onset times, each in [0, t_max_s] (default [1])"),
      io::custom<F>("seeds", [](const io::Node& n, F& f) { f.seeds = expandSeeds(n, 1000000); }, nullptr, none, "",
                    "a list of seeds >= 0 or {from, to} (at most a million; default [1])"),
      io::custom<F>("worlds", [](const io::Node& n, F& f) { f.worlds = n; }, nullptr, none, "",
                    "world files to run the base experiment in (default: its own world)"),
  });
  return t;
}

/// The base experiment moved to each world of the `worlds` factor (start and goal must stay free).
void readWorlds(const io::Node& ws, const experiment::ExperimentSpec& base, SweepSpec& spec) {
  ws.expectSequence();
  if (ws.size() == 0) ws.fail("the worlds expand to nothing");
  spec.bases.clear();
  spec.world_names.clear();
  for (std::size_t i = 0; i < ws.size(); ++i) {
    const std::string wf = ws[i].resolvePath(ws[i].asString());
    if (!std::filesystem::is_regular_file(wf)) ws[i].fail("file not found: " + wf);
    experiment::ExperimentSpec b = base;
    b.world_file = wf;
    b.world = world::loadWorld(wf);
    if (!b.world.bounds.contains(b.start.position()) ||
        world::ContactChecker(b.world).inContact(b.start, b.robot.platform.footprint()))
      ws[i].fail("the base experiment's start is not free in this world (the robot's footprint overlaps an obstacle)");
    if (!b.world.bounds.contains(b.goal_m) || world::pointInsideObstacle(b.world, b.goal_m))
      ws[i].fail("the base experiment's goal is not free in this world");
    spec.world_names.push_back(b.world.name);
    spec.bases.push_back(std::move(b));
  }
}

/// The fault list of one failure set under one template at one onset, parsed like an experiment's.
std::vector<faults::FaultSpec> schedule(const Factors& f, const std::vector<std::string>& set, const io::Node& t,
                                        double onset) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& sensor : set) {
    const std::string& kind = f.kind_of->at(sensor);  // expandFailureSets accepts known names only
    YAML::Node item(YAML::NodeType::Map);
    const YAML::Node chosen = t.has(kind) ? t.at(kind).raw() : t.raw();
    for (auto it = chosen.begin(); it != chosen.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (!sensorKindFromString(key)) item[key] = YAML::Clone(it->second);
    }
    item["sensor"] = sensor;
    item["onset_s"] = onset;
    list.push_back(item);
  }
  const io::Node n(list, std::make_shared<const std::string>(f.path), t.keyPath());
  try {
    return faults::parseFaults(n, f.base->robot.sensors);
  } catch (const ConfigError& e) {
    // The synthesized list has no lines of its own: report at the template.
    throw ConfigError(t.where(), e.message() + " (failed sensors " + failureSetName(set) +
                                     "; give a per-kind template, e.g. {type: comm_error, radar: {type: off}})");
  }
}

/// Expands in a fixed order: world, failure set, fault template, onset, seed. Every distinct
/// (set, template, onset) schedule is parsed once, so bad input stops before any episode.
void expandEpisodes(const Factors& f, SweepSpec& spec) {
  std::map<std::tuple<std::size_t, std::size_t, std::size_t>, std::vector<faults::FaultSpec>> schedules;
  for (std::size_t si = 0; si < f.sets.size(); ++si)
    for (std::size_t ti = 0; ti < f.templates.size(); ++ti)
      for (std::size_t oi = 0; oi < f.onsets.size(); ++oi)
        schedules[{si, ti, oi}] = schedule(f, f.sets[si], f.templates[ti], f.onsets[oi]);
  std::size_t index = 0;
  for (std::size_t wi = 0; wi < spec.bases.size(); ++wi)
    for (std::size_t si = 0; si < f.sets.size(); ++si)
      for (std::size_t ti = 0; ti < f.templates.size(); ++ti)
        for (std::size_t oi = 0; oi < f.onsets.size(); ++oi)
          for (const std::uint64_t seed : f.seeds) {
            Episode e;
            e.index = index++;
            e.base = wi;
            e.failed_sensors = f.sets[si];
            e.fault_template = ti;
            e.onset_s = f.onsets[oi];
            e.run.name = "episode" + std::to_string(e.index);
            e.run.seed = seed;
            e.run.faults = schedules.at({si, ti, oi});
            spec.episodes.push_back(std::move(e));
          }
}

}  // namespace

SweepSpec loadSweep(const std::string& path) {
  const io::Node root = io::Node::loadFile(path);
  root.allowKeys({"name", "description", "experiment", "factors", "design", "analytic"});
  SweepSpec spec;
  spec.source_file = path;
  spec.name = root.getString("name", std::filesystem::path(path).stem().string());
  if (const auto kind = root.find("analytic")) {  // a function with known indices (sweep/analytic.h)
    if (root.has("experiment") || root.has("factors")) kind->fail("an analytic sweep has a design, no experiment and no factors");
    expandAnalytic(*kind, root.at("design"), spec);
    return spec;
  }
  const io::Node exp_node = root.at("experiment");
  const std::string exp_file = exp_node.inputFile();
  const experiment::ExperimentSpec base = experiment::loadExperiment(exp_file);
  if (const auto design = root.find("design")) {  // a design matrix instead of factors (sweep/design.h)
    if (root.has("factors")) design->fail("give either factors or design, not both");
    expandDesign(*design, base, spec);
    return spec;
  }

  // Every sensor of the robot by name, with its kind (for per-kind fault templates such as
  // {type: comm_error, radar: {type: off}}).
  const SensorRegistry registry(base.robot.sensors);
  std::map<std::string, std::string> kind_of;
  for (const SensorInfo& s : registry.all()) kind_of[s.name] = toString(s.id.kind);

  Factors f;
  f.base = &base, f.kind_of = &kind_of, f.path = path;
  const io::Node factors = root.at("factors");
  factorTable().read(factors, f);
  if (f.templates.empty()) {
    f.templates.push_back(io::Node::loadString("{type: comm_error}", path));
    f.template_names.push_back("comm_error");
  }
  spec.fault_template_names = f.template_names;
  spec.bases.push_back(base);
  spec.world_names.push_back(base.world.name);
  if (f.worlds) readWorlds(*f.worlds, base, spec);
  refuseHugeSweep(factors, {spec.bases.size(), f.sets.size(), f.templates.size(), f.onsets.size(), f.seeds.size()});
  expandEpisodes(f, spec);
  if (spec.episodes.empty()) factors.fail("the factors expand to no episode");
  return spec;
}

std::string sweepFactorsMarkdown() { return factorTable().markdown(Factors{}); }

std::vector<std::uint64_t> expandSeeds(const io::Node& n, long long max_seeds) {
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
    if (to - from >= max_seeds) n.fail("at most " + std::to_string(max_seeds) + " seeds");
    for (long long s = from; s <= to; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
  }
  if (seeds.empty()) n.fail("the seeds expand to nothing");
  return seeds;
}

std::string failureSetName(const std::vector<std::string>& set) {
  if (set.empty()) return "none";
  std::string s;
  for (const auto& x : set) s += (s.empty() ? "" : "+") + x;
  return s;
}

}  // namespace ibis::sweep
