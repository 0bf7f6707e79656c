#include "ibis/io/files.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "ibis/core/error.h"

namespace ibis::io {
namespace {

namespace fs = std::filesystem;

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string templ = (fs::path(::testing::TempDir()) / "ibis_files_XXXXXX").string();
    ASSERT_NE(::mkdtemp(templ.data()), nullptr);
    dir_ = templ;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

void expectConfigError(const std::string& path, const std::string& fragment) {
  try {
    (void)readTextFile(path);
    FAIL() << "no error for " << path;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST_F(Files, ReadsARegularFile) {
  std::ofstream(dir_ / "a.yaml") << "x: 1\n";
  EXPECT_EQ(readTextFile((dir_ / "a.yaml").string()), "x: 1\n");
}

TEST_F(Files, RefusesWhatIsNotARegularFile) {
  expectConfigError((dir_ / "missing.yaml").string(), "not found");
  expectConfigError(dir_.string(), "directory");
  const std::string fifo = (dir_ / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectConfigError(fifo, "not a regular file");  // returns at once: a FIFO is never opened
  expectConfigError("/dev/null", "not a regular file");
  std::ofstream(dir_ / "big") << std::string(2000, 'x');
  try {
    (void)readTextFile((dir_ / "big").string(), 1000);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos);
  }
}

TEST_F(Files, AtomicFileReplacesOnlyOnCommit) {
  const std::string target = (dir_ / "summary.json").string();
  writeFileAtomically(target, "old\n");
  {
    AtomicFile f(target);
    f.stream() << "new, not committed\n";
  }  // destroyed without commit: the target keeps its content, no temporary is left
  EXPECT_EQ(readTextFile(target), "old\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
  AtomicFile g(target, AtomicFile::Sync::Fast);
  g.stream() << "new\n";
  g.commit();
  EXPECT_EQ(readTextFile(target), "new\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(Files, WriteErrorsAreOutputErrors) {
  EXPECT_THROW(writeFileAtomically((dir_ / "no_such_dir" / "x.csv").string(), "x"), OutputError);
  // A write that fails half way (as on a full disk): here the file-size limit makes write()
  // fail with EFBIG after 1000 bytes. commit() must throw and leave the old target in place.
  const std::string target = (dir_ / "results.csv").string();
  writeFileAtomically(target, "complete old content\n");
  struct rlimit old {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    AtomicFile f(target);
    f.stream() << std::string(100000, 'x');
    f.commit();
  } catch (const OutputError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("results.csv"), std::string::npos);
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(readTextFile(target), "complete old content\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);  // no temporary left
}

}  // namespace
}  // namespace ibis::io
