#include "commands.h"

#include <charconv>
#include <cstdint>
#include <filesystem>

#include "ibis/core/error.h"
#include "ibis/io/files.h"
#include "ibis/io/text.h"

namespace ibis::apps {

const char* versionString() { return "ibis 0.1.0"; }

std::string quotedCommandLine(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    std::string arg = i == 0 ? std::filesystem::path(argv[0]).filename().string() : std::string(argv[i]);
    const bool plain = !arg.empty() && arg.find_first_not_of(
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%") == std::string::npos;
    if (!plain) {  // single quotes; a quote inside becomes '\''
      std::string q = "'";
      for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      arg = q + "'";
    }
    line += (i ? " " : "") + arg;
  }
  return line;
}

const CLI::Validator& inputFile() {
  static const CLI::Validator v(
      [](std::string& path) -> std::string {
        try {
          (void)io::checkInputFile(path);
        } catch (const ConfigError& e) {
          return e.what();
        }
        return "";
      },
      "FILE");
  return v;
}

const CLI::Validator& decimal() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        double x = 0.0;
        const io::NumberParse r = io::parseDecimal(s, x);
        return r == io::NumberParse::ok ? "" : io::numberMessage(s, r, false);
      },
      "NUMBER");
  return v;
}

const CLI::Validator& unsignedInteger() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        if (!s.empty() && s.front() == '-') return "must be >= 0, got " + s;
        long long x = 0;
        const io::NumberParse r = io::parseInteger(s, x);
        if (r != io::NumberParse::out_of_range) return r == io::NumberParse::ok ? "" : io::numberMessage(s, r, true);
        // Beyond long long: still a valid unsigned 64-bit value? (CLI11 would take 2^64 - 1 for anything larger.)
        std::uint64_t u = 0;
        const char* b = s.data() + (s.front() == '+' ? 1 : 0);
        const auto [end, ec] = std::from_chars(b, s.data() + s.size(), u);
        return ec == std::errc() && end == s.data() + s.size() ? "" : "integer out of range: " + s;
      },
      "UINT");
  return v;
}

void registerCommands(CLI::App& app, Commands& commands) {
  addValidateCommand(app, commands);
  addWorldCommand(app, commands);
  addDriveCommand(app, commands);
  addRunCommand(app, commands);
  addPlanCommand(app, commands);
  addSweepCommand(app, commands);
  addSuiteCommand(app, commands);
  addSensitivityCommand(app, commands);
  addCompareCommand(app, commands);
  addCalibrateCommand(app, commands);
  addReconstructCommand(app, commands);
  addReplayCommand(app, commands);
  addRawlogCommand(app, commands);
  addDefaultsCommand(app, commands);
}

}  // namespace ibis::apps
