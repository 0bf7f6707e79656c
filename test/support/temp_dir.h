#pragma once
// A temporary folder of one's own for a test: a unique name made by mkdtemp under
// ::testing::TempDir() (TEST_TMPDIR or /tmp), removed with everything in it when the object goes.
// Tests never share a fixed path, so the suite passes under `ctest -j` and with two clones at once.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace ibis::test {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "ibis_test") {
    std::string templ = (std::filesystem::path(::testing::TempDir()) / (prefix + "_XXXXXX")).string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + templ);
    path_ = templ;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::string str() const { return path_.string(); }
  /// A path inside the folder.
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace ibis::test
