// ibis validate FILE...: checks worlds, robots, experiments, controller files, teleop scripts.
#include <iostream>

#include "commands.h"
#include "ibis/core/error.h"
#include "ibis/inputs/validate.h"

namespace ibis::apps {

void addValidateCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("validate", "Check input files (world, robot, experiment, controller, teleop CSV); exit 0 if all are valid, 2 otherwise");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "Files to check (each checked in turn; a bad one does not stop the others)")->required();
  cmd->callback([files, &commands] {
    commands.selected = [files] {
      int rc = 0;
      for (const std::string& f : *files) {
        try {
          const std::string what = inputs::validateFile(f);
          std::cout << f << ": ok: " << what << "\n";
        } catch (const ConfigError& e) {
          std::cerr << "error: " << e.what() << "\n";
          rc = 2;
        }
      }
      return rc;
    };
  });
}

}  // namespace ibis::apps
