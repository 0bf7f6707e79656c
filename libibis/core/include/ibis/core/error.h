#pragma once
/// Errors. ConfigError is bad user input (a file, an argument): its message is
/// "file:line: key.path: message" and the apps map it to exit code 2.
#include <stdexcept>
#include <string>

namespace ibis {

/// Where a value came from in a user file. line is 1-based; 0 when unknown.
struct Where {
  std::string file;
  int line{0};
  std::string key_path;
  [[nodiscard]] std::string str() const;
};

class ConfigError : public std::runtime_error {
 public:
  /// The whole text (file name, key path, message) is made printable and bounded to one line
  /// (format::printable), since all of it may come from the user's file.
  ConfigError(const Where& where, const std::string& message);
  [[nodiscard]] const Where& where() const { return where_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  Where where_;
  std::string message_;
};

/// A run that cannot go on: its state became non-finite (an estimate, a command). The input was
/// accepted but drives the simulation out of what it can represent; apps report it and exit 1.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Programmer errors (broken invariants): throws std::logic_error with the source location.
[[noreturn]] void failCheck(const char* condition, const std::string& message, const char* file, int line);

}  // namespace ibis

#define IBIS_CHECK(cond, msg)                                         \
  do {                                                                \
    if (!(cond)) ::ibis::failCheck(#cond, (msg), __FILE__, __LINE__); \
  } while (0)
