#include "ibis/core/error.h"

namespace ibis {

std::string Where::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!key_path.empty()) s += ": " + key_path;
  return s;
}

void failCheck(const char* condition, const std::string& message, const char* file, int line) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": check failed: " + condition +
                         ": " + message);
}

}  // namespace ibis
