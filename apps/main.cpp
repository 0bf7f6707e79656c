// ibis: one executable, one subcommand per job. Each subcommand lives in its own apps/cmd_*.cpp
// and only parses arguments, calls libibis and maps errors to exit codes:
//   0 success, 1 the job ran but failed (e.g. a run did not reach its goal when asked to), 2 bad input.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "commands.h"
#include "ibis/core/error.h"
#include "ibis/io/files.h"
#include "ibis/sweep/executor.h"

int main(int argc, char** argv) {
  CLI::App app{"ibis: IBIS semiautonomy under sensor failures (simulator, controller, experiments)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(ibis::apps::versionString()));
  ibis::apps::Commands commands;
  commands.command_line = ibis::apps::quotedCommandLine(argc, argv);
  ibis::apps::registerCommands(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    return commands.run();
  } catch (const ibis::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const ibis::io::OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const ibis::sweep::ExecutionError& e) {  // a worker's run failed (its message names it)
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const ibis::RunError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // What writes through std::filesystem without io::createDirectories (an unwritable or looping
    // output path): a write failure, named, not an internal error.
    std::cerr << "error: cannot write " << e.path1().string() << ": " << e.code().message() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
}
