#include "ibis/sweep/analytic.h"

#include <cmath>
#include <memory>
#include <sstream>

#include "ibis/core/error.h"
#include "ibis/core/format.h"
#include "ibis/io/csv.h"
#include "ibis/io/files.h"

namespace ibis::sweep {

std::vector<std::string> analyticKinds() { return {"ishigami"}; }

std::vector<std::string> analyticInputs(const std::string& kind) {
  if (kind == "ishigami") return {"x1", "x2", "x3"};
  return {};
}

double evaluateAnalytic(const std::string& kind, const std::vector<double>& x) {
  IBIS_CHECK(kind == "ishigami" && x.size() == 3, "unknown analytic kind or wrong number of inputs");
  constexpr double a = 7.0, b = 0.1;
  const double s2 = std::sin(x[1]);
  return std::sin(x[0]) + a * s2 * s2 + b * std::pow(x[2], 4) * std::sin(x[0]);
}

std::vector<std::string> analyticColumns(const std::string& kind) {
  std::vector<std::string> cols{"episode"};
  for (const auto& x : analyticInputs(kind)) cols.push_back(x);
  cols.push_back("y");
  return cols;
}

std::string analyticRow(const SweepSpec& spec, const Episode& e) {
  std::ostringstream os;
  os << e.index;
  for (const double v : e.x) os << ',' << format::general(v, 17);
  os << ',' << format::general(evaluateAnalytic(spec.analytic, e.x), 17);
  return os.str();
}

void expandAnalytic(const io::Node& kind, const io::Node& design, SweepSpec& spec) {
  spec.analytic = kind.asString();
  const std::vector<std::string> inputs = analyticInputs(spec.analytic);
  if (inputs.empty()) kind.fail("unknown analytic kind '" + spec.analytic + "'; known: ishigami");
  const std::string file = design.inputFile();
  spec.design_file = file;
  spec.world_names = {spec.analytic};
  spec.fault_template_names = {"none"};
  std::istringstream in(io::readTextFile(file));
  io::CsvReader reader(in);
  std::vector<std::string> f;
  if (!reader.next(f) || f != inputs) {
    std::string want;
    for (const auto& x : inputs) want += (want.empty() ? "" : ",") + x;
    throw ConfigError(Where{file, 1, ""}, "the header of a " + spec.analytic + " design is " + want);
  }
  const auto shared_file = std::make_shared<const std::string>(file);
  while (reader.next(f)) {
    if (f.size() != inputs.size())
      throw ConfigError(Where{file, reader.line(), ""}, std::to_string(f.size()) + " fields; the header has " +
                                                            std::to_string(inputs.size()));
    if (spec.episodes.size() >= SweepSpec::kMaxEpisodes)
      throw ConfigError(Where{file, reader.line(), ""}, "more than " + std::to_string(SweepSpec::kMaxEpisodes) + " rows");
    Episode e;
    e.index = spec.episodes.size();
    for (std::size_t i = 0; i < f.size(); ++i) {
      try {
        e.x.push_back(io::Node(YAML::Node(f[i]), shared_file, inputs[i]).asDouble());
      } catch (const ConfigError& err) {
        throw ConfigError(Where{file, reader.line(), inputs[i]}, "'" + f[i] + "': " + err.message());
      }
    }
    e.run.name = "episode" + std::to_string(e.index);
    spec.episodes.push_back(std::move(e));
  }
  if (spec.episodes.empty()) throw ConfigError(Where{file, 1, ""}, "the design has no rows");
}

}  // namespace ibis::sweep
