// ibis defaults [controller|robot] [--markdown]: the default parameter files and the parameter
// reference, written from the field tables.
#include <iostream>

#include "commands.h"
#include "ibis/control/params.h"
#include "ibis/inputs/parameters.h"
#include "ibis/sensors/robot_file.h"

namespace ibis::apps {

void addDefaultsCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand(
      "defaults", "Print the default controller or robot file, or (--markdown) the parameter reference (docs/parameters.md)");
  auto kind = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  cmd->add_option("kind", *kind, "controller | robot (with --markdown and no kind: every parameter set)")
      ->check(CLI::IsMember({"controller", "robot"}));
  cmd->add_flag("--markdown", *markdown, "The reference tables (key, unit, default, range, calibration bounds, meaning)");
  cmd->callback([kind, markdown, &commands] {
    if (kind->empty() && !*markdown) throw CLI::ValidationError("kind", "give controller or robot (or --markdown)");
    commands.selected = [kind, markdown] {
      if (*markdown)
        std::cout << (kind->empty() ? inputs::parameterReference()
                      : *kind == "controller" ? control::controllerMarkdown()
                                              : sensors::robotMarkdown());
      else
        std::cout << (*kind == "controller" ? control::toYaml(control::ControllerParams{}, true)
                                            : sensors::toYaml(sensors::defaultRobot(), true));
      std::cout.flush();
      if (!std::cout) {
        std::cerr << "error: could not write the output\n";
        return 1;
      }
      return 0;
    };
  });
}

}  // namespace ibis::apps
