#include "ibis/core/error.h"

#include "ibis/core/format.h"

namespace ibis {

std::string Where::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!key_path.empty()) s += ": " + key_path;
  return s;
}

ConfigError::ConfigError(const Where& where, const std::string& message)
    : std::runtime_error(format::printable(where.str() + ": " + message)), where_(where), message_(message) {}

void failCheck(const char* condition, const std::string& message, const char* file, int line) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": check failed: " + condition +
                         ": " + message);
}

}  // namespace ibis
