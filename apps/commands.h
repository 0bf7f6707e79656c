#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace ibis::apps {

/// The subcommand chosen on the command line, to be run after parsing.
struct Commands {
  std::function<int()> selected;
  int run() const { return selected ? selected() : 2; }
};

const char* versionString();
void registerCommands(CLI::App& app, Commands& commands);

// One function per subcommand file (apps/cmd_*.cpp).
void addValidateCommand(CLI::App& app, Commands& commands);
void addWorldCommand(CLI::App& app, Commands& commands);
void addDriveCommand(CLI::App& app, Commands& commands);
void addRunCommand(CLI::App& app, Commands& commands);
void addPlanCommand(CLI::App& app, Commands& commands);
void addSweepCommand(CLI::App& app, Commands& commands);
void addCompareCommand(CLI::App& app, Commands& commands);
void addCalibrateCommand(CLI::App& app, Commands& commands);
void addReplayCommand(CLI::App& app, Commands& commands);
void addRawlogCommand(CLI::App& app, Commands& commands);

}  // namespace ibis::apps
