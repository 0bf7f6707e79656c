#include "ibis/sweep/design.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "ibis/core/error.h"
#include "ibis/core/sensor_registry.h"
#include "ibis/faults/fault_spec.h"
#include "ibis/io/csv.h"
#include "ibis/io/files.h"
#include "ibis/world/contact.h"
#include "ibis/world/world.h"

namespace ibis::sweep {
namespace {

/// One sensor's columns: where its onset is and which other fault keys it has.
struct SensorColumns {
  std::string name;
  std::string kind;
  int onset{-1};
  std::vector<std::pair<std::string, int>> keys;  ///< fault key, column
};

struct Layout {
  std::size_t columns{0};
  int seed{-1}, world{-1};
  std::vector<SensorColumns> sensors;  ///< in the order of their first column
};

Layout readHeader(const std::vector<std::string>& cols, const std::string& file, const experiment::ExperimentSpec& base) {
  const SensorRegistry registry(base.robot.sensors);
  std::map<std::string, std::string> kind_of;
  for (const SensorInfo& s : registry.all()) kind_of[s.name] = toString(s.id.kind);
  Layout l;
  l.columns = cols.size();
  std::map<std::string, std::size_t> slot;
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const std::string& col = cols[c];
    const Where at{file, 1, col};
    const auto twice = [&] { return ConfigError(at, "column '" + col + "' given twice"); };
    if (col == "seed" || col == "world") {
      int& idx = col == "seed" ? l.seed : l.world;
      if (idx >= 0) throw twice();
      idx = static_cast<int>(c);
      continue;
    }
    const auto dot = col.find('.');
    const std::string sensor = col.substr(0, dot), key = dot == std::string::npos ? "" : col.substr(dot + 1);
    if (dot == std::string::npos || !kind_of.count(sensor) || key.empty() || key == "sensor") {
      std::string names;
      for (const auto& k : kind_of) names += (names.empty() ? "" : ", ") + k.first;
      throw ConfigError(at, "unknown column '" + col + "'; columns are seed, world and <sensor>.onset_s, <sensor>.<fault key> for the sensors " + names);
    }
    auto [it, fresh] = slot.emplace(sensor, l.sensors.size());
    if (fresh) l.sensors.push_back(SensorColumns{sensor, kind_of.at(sensor), -1, {}});
    SensorColumns& sc = l.sensors[it->second];
    if (key == "onset_s") {
      if (sc.onset >= 0) throw twice();
      sc.onset = static_cast<int>(c);
    } else {
      for (const auto& kv : sc.keys)
        if (kv.first == key) throw twice();
      sc.keys.emplace_back(key, static_cast<int>(c));
    }
  }
  if (l.seed < 0) throw ConfigError(Where{file, 1, ""}, "the design has no 'seed' column");
  for (const SensorColumns& sc : l.sensors)
    if (sc.onset < 0) throw ConfigError(Where{file, 1, sc.name}, "columns for " + sc.name + " but no " + sc.name + ".onset_s");
  return l;
}

/// The base experiment on another world (the worlds: factor's checks).
experiment::ExperimentSpec onWorld(const experiment::ExperimentSpec& base, const std::string& wf, const Where& at) {
  experiment::ExperimentSpec b = base;
  b.world_file = wf;
  b.world = world::loadWorld(wf);
  if (!b.world.bounds.contains(b.start.position()) ||
      world::ContactChecker(b.world).inContact(b.start, b.robot.platform.footprint()))
    throw ConfigError(at, "the base experiment's start is not free in world " + wf);
  if (!b.world.bounds.contains(b.goal_m) || world::pointInsideObstacle(b.world, b.goal_m))
    throw ConfigError(at, "the base experiment's goal is not free in world " + wf);
  return b;
}

double onsetOf(const std::string& cell, const Where& at, double t_max_s) {
  if (cell.empty() || cell == "none") return std::numeric_limits<double>::quiet_NaN();
  const io::Node n(YAML::Node(cell), std::make_shared<const std::string>(at.file), at.key_path);
  double t = 0.0;
  try {
    t = n.asDouble();
  } catch (const ConfigError& e) {
    throw ConfigError(at, "'" + cell + "': " + e.message());
  }
  if (t < 0.0 || t > t_max_s) throw ConfigError(at, "onset " + cell + " must be in [0, t_max_s = " + std::to_string(t_max_s) + "] (or none)");
  return t;
}

}  // namespace

void expandDesign(const io::Node& design, const experiment::ExperimentSpec& base, SweepSpec& spec) {
  const std::string file = design.inputFile();
  spec.design_file = file;
  std::istringstream in(io::readTextFile(file));
  io::CsvReader reader(in);
  std::vector<std::string> f;
  if (!reader.next(f)) throw ConfigError(Where{file, 1, ""}, "empty design (a header line and one row per episode)");
  const Layout l = readHeader(f, file, base);
  spec.bases = {base};
  spec.world_names = {base.world.name};
  spec.fault_template_names = {"design"};
  std::map<std::string, std::size_t> world_index{{"", 0}};
  const auto shared_file = std::make_shared<const std::string>(file);
  while (reader.next(f)) {
    const int line = reader.line();
    if (f.size() != l.columns)
      throw ConfigError(Where{file, line, ""}, std::to_string(f.size()) + " fields; the header has " + std::to_string(l.columns));
    if (spec.episodes.size() >= SweepSpec::kMaxEpisodes)
      throw ConfigError(Where{file, line, ""}, "more than " + std::to_string(SweepSpec::kMaxEpisodes) + " rows");
    Episode e;
    e.index = spec.episodes.size();
    e.onset_s = std::numeric_limits<double>::quiet_NaN();
    const io::Node seed(YAML::Node(f.at(static_cast<std::size_t>(l.seed))), shared_file, "seed");
    try {
      const long long s = seed.asInt();
      if (s < 0) seed.fail("must be >= 0");
      e.run.seed = static_cast<std::uint64_t>(s);
    } catch (const ConfigError& err) {
      throw ConfigError(Where{file, line, "seed"}, "'" + f[static_cast<std::size_t>(l.seed)] + "': " + err.message());
    }
    const std::string world = l.world >= 0 ? f.at(static_cast<std::size_t>(l.world)) : "";
    auto w = world_index.find(world);
    if (w == world_index.end()) {
      const std::string wf = (std::filesystem::path(file).parent_path() / world).lexically_normal().string();
      try {
        io::checkInputFile(wf);
      } catch (const ConfigError& err) {
        throw ConfigError(Where{file, line, "world"}, err.message());
      }
      spec.bases.push_back(onWorld(base, wf, Where{file, line, "world"}));
      spec.world_names.push_back(spec.bases.back().world.name);
      w = world_index.emplace(world, spec.bases.size() - 1).first;
    }
    e.base = w->second;
    YAML::Node list(YAML::NodeType::Sequence);
    for (const SensorColumns& sc : l.sensors) {
      const double t = onsetOf(f[static_cast<std::size_t>(sc.onset)], Where{file, line, sc.name + ".onset_s"}, base.t_max_s);
      if (std::isnan(t)) continue;
      YAML::Node fault(YAML::NodeType::Map);
      fault["sensor"] = sc.name;
      fault["type"] = sc.kind == "radar" ? "off" : "comm_error";
      for (const auto& [key, col] : sc.keys)
        if (!f[static_cast<std::size_t>(col)].empty()) fault[key] = f[static_cast<std::size_t>(col)];
      fault["onset_s"] = f[static_cast<std::size_t>(sc.onset)];
      list.push_back(fault);
      e.failed_sensors.push_back(sc.name);
      e.onset_s = std::isnan(e.onset_s) ? t : std::min(e.onset_s, t);
    }
    try {
      e.run.faults = faults::parseFaults(io::Node(list, shared_file, "faults"), spec.bases[e.base].robot.sensors);
    } catch (const ConfigError& err) {
      throw ConfigError(Where{file, line, err.where().key_path}, err.message());
    }
    e.run.name = "episode" + std::to_string(e.index);
    spec.episodes.push_back(std::move(e));
  }
  if (spec.episodes.empty()) throw ConfigError(Where{file, 1, ""}, "the design has no rows");
}

}  // namespace ibis::sweep
