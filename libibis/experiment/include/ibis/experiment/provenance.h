#pragma once
/// provenance.json: what produced a run directory: ibis version and git revision, the seed, the
/// input files and the fully resolved configuration (controller parameters as used). It holds no
/// wall-clock time or host name, so the same inputs and seed give the same bytes.
#include <string>

#include "ibis/experiment/experiment_spec.h"

namespace ibis::experiment {

[[nodiscard]] const char* ibisVersion();
[[nodiscard]] const char* ibisGitRevision();
[[nodiscard]] std::string provenanceJson(const ExperimentSpec& spec, const RunSpec& run, const std::string& command_line);

}  // namespace ibis::experiment
