// Sweep folders are owned (a lock, the sweep's identity, a size limit) and sweeps split into
// shards merge into the single-machine result byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ibis/sweep/folder.h"
#include "ibis/sweep/merge.h"
#include "ibis/sweep/run.h"
#include "support/temp_dir.h"

namespace ibis::sweep {
namespace {

const std::string kData = std::string(IBIS_SOURCE_DIR) + "/test/data/sweeps/";

std::string slurp(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const std::string& f, const std::string& text) { std::ofstream(f, std::ios::binary) << text; }

/// A one-episode sweep unlike tiny.yaml (another sweep file, hence another hash).
std::string otherSweep(const test::TempDir& dir) {
  const std::string f = dir.file("other.yaml");
  write(f, "name: other\nexperiment: " + std::string(IBIS_SOURCE_DIR) +
               "/experiments/paper/sim1.yaml\nfactors:\n  failed_sensors: {sets: [[]]}\n  seeds: [1]\n");
  return f;
}

SweepOptions opts(const std::string& out, int jobs, bool resume = false, Shard shard = {}) {
  SweepOptions o{out, jobs, resume, false};
  o.shard = shard;
  return o;
}

void expectSameSweep(const std::string& a, const std::string& b) {
  for (const char* f : {"results.csv", "summary.md", "summary.csv", "sweep_id.txt"})
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
  EXPECT_FALSE(slurp(a + "/summary.md").empty());
}

TEST(SweepShards, MergedShardsAreTheSingleMachineSweepByteForByte) {
  const test::TempDir dir("ibis_shards");
  const SweepSpec s = loadSweep(kData + "tiny.yaml");
  runSweep(s, opts(dir.file("whole"), 2));
  const SweepReport r1 = runSweep(s, opts(dir.file("s1"), 1, false, Shard{1, 2}));
  runSweep(s, opts(dir.file("s2"), 1, false, Shard{2, 2}));
  EXPECT_EQ(r1.episodes_total, 3u);  // episodes 0, 2, 4
  const MergeReport m = mergeShards({dir.file("s2"), dir.file("s1")}, dir.file("merged"));
  EXPECT_TRUE(m.missing.empty());
  EXPECT_EQ(m.merged, 6u);
  expectSameSweep(dir.file("whole"), dir.file("merged"));

  // One shard only: the missing episodes are listed, no summary; --resume runs just those.
  const MergeReport part = mergeShards({dir.file("s1")}, dir.file("part"));
  EXPECT_EQ(part.missing, (std::vector<std::size_t>{1, 3, 5}));
  EXPECT_FALSE(std::filesystem::exists(dir.file("part/summary.md")));
  const SweepReport rr = runSweep(s, opts(dir.file("part"), 2, true));
  EXPECT_EQ(rr.episodes_run, 3u);
  EXPECT_EQ(rr.episodes_skipped, 3u);
  expectSameSweep(dir.file("whole"), dir.file("part"));

  // A shard of another sweep is refused, naming it.
  const SweepSpec other = loadSweep(otherSweep(dir));
  runSweep(other, opts(dir.file("foreign"), 1));
  try {
    (void)mergeShards({dir.file("s1"), dir.file("foreign")}, dir.file("bad"));
    ADD_FAILURE() << "a foreign shard was merged";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("another sweep ('other'"), std::string::npos) << e.what();
  }
}

TEST(SweepFolders, ResumeOfAnotherSweepIsRefused) {
  const test::TempDir dir("ibis_folders");
  const SweepSpec other = loadSweep(otherSweep(dir));
  runSweep(other, opts(dir.file("out"), 1));
  const std::string before = slurp(dir.file("out/results.csv"));
  const SweepSpec tiny = loadSweep(kData + "tiny.yaml");
  EXPECT_THROW(runSweep(tiny, opts(dir.file("out"), 1, true)), ConfigError);
  EXPECT_THROW(runSweep(other, opts(dir.file("out"), 1, true, Shard{1, 2})), ConfigError);  // another shard
  EXPECT_EQ(slurp(dir.file("out/results.csv")), before);  // untouched
  // The same sweep resumes (nothing left to run).
  EXPECT_EQ(runSweep(other, opts(dir.file("out"), 1, true)).episodes_run, 0u);
}

TEST(SweepFolders, ASecondSweepIntoALockedFolderIsRefused) {
  const test::TempDir dir("ibis_lock");
  const SweepSpec other = loadSweep(otherSweep(dir));
  std::filesystem::create_directories(dir.file("out"));
  {
    const FolderLock held(dir.file("out"));  // as a running sweep holds it
    try {
      runSweep(other, opts(dir.file("out"), 1));
      ADD_FAILURE() << "ran in a locked folder";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("another ibis sweep is running in this folder"), std::string::npos);
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("out/results.csv")));
  }
  EXPECT_EQ(runSweep(other, opts(dir.file("out"), 1)).episodes_run, 1u);  // released
}

TEST(SweepFolders, AHugeSweepIsRefusedWithItsSizeBeforeExpanding) {
  const test::TempDir dir("ibis_huge");
  const std::string f = dir.file("huge.yaml");
  // 2^11 failure sets x 999,999 seeds = 2,047,997,952 episodes.
  write(f, "name: huge\nexperiment: " + std::string(IBIS_SOURCE_DIR) +
               "/experiments/paper/sim1.yaml\nfactors:\n  failed_sensors:\n    subsets_of: [FL, FC, FR, SL, SR, FU, B, "
               "scanner, radar_front, radar_left, radar_right]\n  seeds: {from: 1, to: 999999}\n");
  try {
    (void)loadSweep(f);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("2047997952 episodes"), std::string::npos) << e.what();
    EXPECT_GT(e.where().line, 0);  // at factors:
  }
}

TEST(SweepShards, ShardTextIsStrict) {
  EXPECT_EQ(parseShard("2/5").index, 2u);
  EXPECT_EQ(parseShard("2/5").count, 5u);
  for (const char* bad : {"0/2", "3/2", "1/0", "1", "/2", "1/", "a/b", "-1/2", "1/2/3", "1.0/2"})
    EXPECT_THROW((void)parseShard(bad), ConfigError) << bad;
}

}  // namespace
}  // namespace ibis::sweep
