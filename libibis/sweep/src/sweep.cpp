#include "ibis/sweep/sweep.h"


#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ibis/core/format.h"
#include "ibis/core/sensor_registry.h"
#include "ibis/faults/fault_spec.h"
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

/// The size first: a sweep too large to expand is refused before anything is allocated or run.
void refuseHugeSweep(const io::Node& factors, std::initializer_list<std::size_t> sizes) {
  long double n = 1.0L;
  for (const std::size_t k : sizes) n *= static_cast<long double>(k);
  if (n > static_cast<long double>(SweepSpec::kMaxEpisodes))
    factors.fail("the factors expand to " + std::to_string(static_cast<unsigned long long>(std::min(n, 1e19L))) +
                 " episodes; at most " + std::to_string(SweepSpec::kMaxEpisodes) + " (split the study into several sweeps)");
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
  const std::string exp_file = exp_node.resolvePath(exp_node.asString());
  if (!std::filesystem::is_regular_file(exp_file)) exp_node.fail("file not found: " + exp_file);
  const experiment::ExperimentSpec base = experiment::loadExperiment(exp_file);
  if (const auto design = root.find("design")) {  // a design matrix instead of factors (sweep/design.h)
    if (root.has("factors")) design->fail("give either factors or design, not both");
    expandDesign(*design, base, spec);
    return spec;
  }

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

  refuseHugeSweep(factors, {spec.bases.size(), sets.size(), templates.size(), onsets.size(), seeds.size()});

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
          throw ConfigError(templates[ti].where(), e.message() + " (failed sensors " + failureSetName(sets[si]) +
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

std::string failureSetName(const std::vector<std::string>& set) {
  if (set.empty()) return "none";
  std::string s;
  for (const auto& x : set) s += (s.empty() ? "" : "+") + x;
  return s;
}

}  // namespace ibis::sweep
