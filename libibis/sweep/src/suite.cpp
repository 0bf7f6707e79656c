// ibis suite: loading the suite and conditions files, generating the worlds, running the episodes
// through the executor, suite.csv (sweep/suite.h).
#include "ibis/sweep/suite.h"
#include "ibis/sweep/sweep.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "ibis/core/error.h"
#include "ibis/core/format.h"
#include "ibis/experiment/controllers.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/csv.h"
#include "ibis/io/files.h"
#include "ibis/io/yaml.h"
#include "ibis/sweep/executor.h"
#include "ibis/worldgen/generator.h"

namespace ibis::sweep {
namespace {

/// Names that become CSV cells and file names: letters, digits, _ + - . only.
void checkName(const io::Node& n, const std::string& name) {
  if (name.empty()) n.fail("must not be empty");
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '+' || c == '-' || c == '.'))
      n.fail("'" + format::printable(name) + "': use letters, digits, _ + - . only");
}

std::string kindOf(const io::Node& n) {
  const std::string k = n.asString();
  for (const std::string& known : worldgen::kinds())
    if (k == known) return k;
  std::string all;
  for (const std::string& known : worldgen::kinds()) all += (all.empty() ? "" : ", ") + known;
  n.fail("unknown world kind '" + format::printable(k) + "'; known kinds: " + all);
}

double difficultyOf(const io::Node& n) {
  const double d = n.asDouble();
  if (!(d >= 0.0 && d <= 1.0)) n.fail("difficulty must lie in [0, 1], got " + format::general(d));
  return d;
}

void readWorlds(const io::Node& root, SuiteSpec& s) {
  if (const auto g = root.find("grid")) {
    g->allowKeys({"kinds", "difficulties", "seeds"});
    std::vector<std::string> kinds = worldgen::kinds();
    if (const auto k = g->find("kinds")) {
      k->expectSequence();
      kinds.clear();
      for (std::size_t i = 0; i < k->size(); ++i) kinds.push_back(kindOf((*k)[i]));
    }
    const io::Node d = g->at("difficulties");
    d.expectSequence();
    const std::vector<std::uint64_t> seeds = expandSeeds(g->at("seeds"), 100000);
    for (const std::string& kind : kinds)
      for (std::size_t i = 0; i < d.size(); ++i)
        for (const std::uint64_t seed : seeds) s.worlds.push_back(SuiteWorldSpec{kind, seed, difficultyOf(d[i])});
  }
  if (const auto w = root.find("worlds")) {
    w->expectSequence();
    for (std::size_t i = 0; i < w->size(); ++i) {
      const io::Node e = (*w)[i];
      e.allowKeys({"kind", "seed", "difficulty"});
      s.worlds.push_back(SuiteWorldSpec{kindOf(e.at("kind")), static_cast<std::uint64_t>(e.getInt("seed", 1, 0)),
                                        e.has("difficulty") ? difficultyOf(e.at("difficulty")) : 0.5});
    }
  }
  if (s.worlds.empty()) root.fail("the suite has no worlds (give grid: and/or worlds:)");
}

void readControllers(const io::Node& root, SuiteSpec& s) {
  const io::Node cs = root.at("controllers");
  cs.expectMap();
  for (const std::string& name : cs.keys()) {
    const io::Node c = cs.at(name);
    checkName(c, name);
    c.allowKeys({"type", "controller"});
    SuiteController sc;
    sc.name = name;
    sc.type = c.getString("type", "ibis");
    const auto known = experiment::ControllerRegistry::instance().names();
    if (std::find(known.begin(), known.end(), sc.type) == known.end()) c.at("type").fail("unknown controller type '" + sc.type + "'");
    sc.params = s.base.controller;
    if (const auto f = c.find("controller")) sc.params = control::parseControllerParams(io::Node::loadFile(f->inputFile()));
    s.controllers.push_back(sc);
  }
  if (const auto d = root.find("default_controllers")) {
    d->expectSequence();
    for (std::size_t i = 0; i < d->size(); ++i) {
      const std::string n = (*d)[i].asString();
      bool found = false;
      for (const auto& c : s.controllers) found = found || c.name == n;
      if (!found) (*d)[i].fail("no controller '" + format::printable(n) + "' in controllers:");
      s.default_controllers.push_back(n);
    }
  } else {
    for (const auto& c : s.controllers) s.default_controllers.push_back(c.name);
  }
}

}  // namespace

SuiteSpec loadSuite(const std::string& path) {
  const io::Node root = io::Node::loadFile(path);
  root.allowKeys({"name", "description", "experiment", "speed_cap_mps", "t_max", "controllers", "default_controllers",
                  "grid", "worlds"});
  SuiteSpec s;
  s.source_file = path;
  s.name = root.getString("name", std::filesystem::path(path).stem().string());
  checkName(root, s.name);
  s.base = experiment::loadExperiment(root.at("experiment").inputFile());
  s.speed_cap_mps = root.getDouble("speed_cap_mps", s.base.controller.semiautonomy_speed_max_mps, 0.01, 10.0);
  if (const auto t = root.find("t_max")) {
    t->allowKeys({"base_s", "per_optimum_s"});
    s.t_max_base_s = t->getDouble("base_s", s.t_max_base_s, 1.0, 1e4);
    s.t_max_per_optimum = t->getDouble("per_optimum_s", s.t_max_per_optimum, 0.0, 100.0);
  }
  readControllers(root, s);
  readWorlds(root, s);
  return s;
}

std::vector<SuiteCondition> loadConditions(const std::string& path, const SensorSuiteSpec& sensors) {
  const io::Node root = io::Node::loadFile(path);
  root.allowKeys({"description", "conditions"});
  const io::Node list = root.at("conditions");
  list.expectSequence();
  std::vector<SuiteCondition> out;
  std::set<std::string> names{"healthy"};
  for (std::size_t i = 0; i < list.size(); ++i) {
    const io::Node c = list[i];
    c.allowKeys({"name", "faults"});
    SuiteCondition sc;
    sc.name = c.at("name").asString();
    checkName(c.at("name"), sc.name);
    if (!names.insert(sc.name).second) c.at("name").fail("duplicate condition name '" + sc.name + "' (healthy is built in)");
    sc.faults = faults::parseFaults(c.at("faults"), sensors);
    out.push_back(sc);
  }
  if (out.empty()) list.fail("needs at least one condition");
  return out;
}

const std::vector<std::string>& suiteColumns() {
  static const std::vector<std::string> cols = {
      "world", "kind", "difficulty", "controller", "condition", "seed", "reached", "collisions", "fell", "stuck",
      "out_of_bounds", "emergency_stop", "T_s", "optimum_time_s", "score", "min_clearance_m", "final_goal_distance_m"};
  return cols;
}

}  // namespace ibis::sweep
