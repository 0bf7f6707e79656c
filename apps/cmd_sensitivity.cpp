// ibis sensitivity SPEC.yaml --out DIR [--jobs J]: variance-based sensitivity analysis (Sobol,
// Morris) with SALib. The sampling and the analysis are Python (scripts/sensitivity.py, run
// with the project's venv); the episodes run through `ibis sweep` on a design matrix.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "ibis/core/error.h"

#ifndef IBIS_SOURCE_DIR
#define IBIS_SOURCE_DIR "."
#endif

namespace ibis::apps {

namespace {

namespace fs = std::filesystem;

std::string selfPath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("ibis") : p.string();
}

/// The driver: $IBIS_SENSITIVITY_SCRIPT, else scripts/sensitivity.py of the source tree.
std::string driverScript() {
  if (const char* s = std::getenv("IBIS_SENSITIVITY_SCRIPT")) return s;
  return std::string(IBIS_SOURCE_DIR) + "/scripts/sensitivity.py";
}

/// The interpreter: $IBIS_PYTHON, else the source tree's .venv (scripts/setup.sh), else python3.
std::string python() {
  if (const char* p = std::getenv("IBIS_PYTHON")) return p;
  const std::string venv = std::string(IBIS_SOURCE_DIR) + "/.venv/bin/python";
  return fs::exists(venv) ? venv : "python3";
}

int runDriver(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) throw RunError("fork() failed");
  if (pid == 0) {
    ::execvp(argv[0], argv.data());
    std::perror(("ibis sensitivity: cannot run " + args[0]).c_str());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status) == 127 ? 1 : WEXITSTATUS(status);
  return 1;
}

}  // namespace

void addSensitivityCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("sensitivity", "Variance-based sensitivity analysis (Sobol, Morris; SALib) through sweeps");
  struct Args {
    std::string spec, out;
    int jobs{0};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("spec", a->spec, "Sensitivity file (experiments/paper/sobol_sensors.yaml)")->required()->check(inputFile());
  cmd->add_option("--out", a->out, "Output directory (default results/<spec name>)");
  cmd->add_option("--jobs,-j", a->jobs, "Worker processes (default: all cores)")->check(unsignedInteger())->check(CLI::Range(0, 1024));
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      const std::string script = driverScript();
      if (!fs::exists(script))
        throw ConfigError(Where{script, 0, ""}, "the sensitivity driver is missing (set IBIS_SENSITIVITY_SCRIPT)");
      std::vector<std::string> args{python(), script, a->spec, "--ibis", selfPath()};
      if (!a->out.empty()) args.insert(args.end(), {"--out", a->out});
      if (a->jobs > 0) args.insert(args.end(), {"--jobs", std::to_string(a->jobs)});
      return runDriver(args);
    };
  });
}

}  // namespace ibis::apps
