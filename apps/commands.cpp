#include "commands.h"

namespace ibis::apps {

const char* versionString() { return "ibis 0.1.0"; }

void registerCommands(CLI::App& app, Commands& commands) {
  addValidateCommand(app, commands);
  addWorldCommand(app, commands);
  addDriveCommand(app, commands);
  addRunCommand(app, commands);
  addPlanCommand(app, commands);
  addSweepCommand(app, commands);
  addCompareCommand(app, commands);
  addCalibrateCommand(app, commands);
  addReplayCommand(app, commands);
  addRawlogCommand(app, commands);
}

}  // namespace ibis::apps
