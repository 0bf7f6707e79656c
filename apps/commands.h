#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "ibis/core/data_files.h"  // shippedDataFile: defaults that name a shipped file

namespace ibis::apps {

/// The subcommand chosen on the command line, to be run after parsing.
struct Commands {
  std::function<int()> selected;
  std::string command_line;  ///< the whole command line, shell-quoted (recorded in provenance files)
  int run() const { return selected ? selected() : 2; }
};

const char* versionString();

/// argv as one shell-quoted line: what provenance files record, so that a run can be repeated.
std::string quotedCommandLine(int argc, const char* const* argv);


/// Validators for command-line values, with the rules of the files (README "Robustness"):
///  - inputFile(): a regular, readable file (io::checkInputFile: a directory, FIFO, device, symlink
///    loop or missing file is refused at once with its reason, never opened);
///  - decimal(): a finite decimal number (no hexadecimal, nan, inf), checked before CLI11 converts it;
///  - unsignedInteger(): decimal digits only, so "-1" is not read as 18446744073709551615.
const CLI::Validator& inputFile();
const CLI::Validator& decimal();
const CLI::Validator& unsignedInteger();
void registerCommands(CLI::App& app, Commands& commands);

// One function per subcommand file (apps/cmd_*.cpp).
void addValidateCommand(CLI::App& app, Commands& commands);
void addWorldCommand(CLI::App& app, Commands& commands);
void addDriveCommand(CLI::App& app, Commands& commands);
void addRunCommand(CLI::App& app, Commands& commands);
void addPlanCommand(CLI::App& app, Commands& commands);
void addSweepCommand(CLI::App& app, Commands& commands);
void addSuiteCommand(CLI::App& app, Commands& commands);
void addCompareCommand(CLI::App& app, Commands& commands);
void addCalibrateCommand(CLI::App& app, Commands& commands);
void addReconstructCommand(CLI::App& app, Commands& commands);
void addReplayCommand(CLI::App& app, Commands& commands);
void addRawlogCommand(CLI::App& app, Commands& commands);
void addDefaultsCommand(CLI::App& app, Commands& commands);
void addSensitivityCommand(CLI::App& app, Commands& commands);

}  // namespace ibis::apps
