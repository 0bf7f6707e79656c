#include "ibis/experiment/provenance.h"

#include <nlohmann/json.hpp>

#include "ibis/core/geometry.h"

#ifndef IBIS_VERSION
#define IBIS_VERSION "0.1.0"
#endif
#ifndef IBIS_GIT_REVISION
#define IBIS_GIT_REVISION "unknown"
#endif

namespace ibis::experiment {

const char* ibisVersion() { return IBIS_VERSION; }
const char* ibisGitRevision() { return IBIS_GIT_REVISION; }

std::string provenanceJson(const ExperimentSpec& spec, const RunSpec& run, const std::string& command_line) {
  nlohmann::ordered_json j;
  j["ibis_version"] = ibisVersion();
  j["git_revision"] = ibisGitRevision();
  j["command_line"] = command_line;
  j["experiment"] = spec.name;
  j["experiment_file"] = spec.source_file;
  j["run"] = run.name;
  j["seed"] = run.seed;
  j["world_file"] = spec.world_file;
  j["world"] = spec.world.name;
  j["robot_file"] = spec.robot_file;
  j["robot"] = spec.robot.name;
  j["controller_file"] = spec.controller_file;
  j["controller"] = control::toYaml(spec.controller);
  j["start"] = {{"x_m", spec.start.x_m}, {"y_m", spec.start.y_m}, {"yaw_deg", rad2deg(spec.start.yaw_rad)}};
  j["goal"] = {{"x_m", spec.goal_m.x()}, {"y_m", spec.goal_m.y()}};
  j["t_max_s"] = spec.t_max_s;
  j["dt_s"] = spec.dt_s;
  j["failure_t_s"] = spec.failure_t_s ? nlohmann::ordered_json(*spec.failure_t_s) : nlohmann::ordered_json(nullptr);
  j["faults"] = faults::toYaml(run.faults);
  static const char* kOperatorNames[] = {"stop", "script", "drive_on"};
  j["localisation"] = localisation::toString(spec.localisation.mode);
  j["indices_source"] = toString(spec.index_source);
  j["operator"] = {{"start_mode", spec.op.start_mode},
                   {"model", kOperatorNames[static_cast<int>(spec.op.model.kind)]},
                   {"teleop_file", spec.op.model.teleop_file},
                   {"abort_t_s", spec.op.abort_t_s ? nlohmann::ordered_json(*spec.op.abort_t_s) : nlohmann::ordered_json(nullptr)}};
  return j.dump(2);
}

}  // namespace ibis::experiment
