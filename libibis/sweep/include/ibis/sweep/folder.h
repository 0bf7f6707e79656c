#pragma once
/// Sweep output folders are owned. A sweep (or shard) holds an exclusive flock on DIR/.lock while
/// it runs, so a second sweep into the same folder is refused at once instead of interleaving
/// rows; the folder records which sweep it holds (DIR/sweep_id.txt: a hash of the sweep's input
/// files, the ibis version, the episode count and the shard), so `--resume` and `merge` refuse
/// a folder of another sweep.
#include <cstddef>
#include <string>

#include "ibis/sweep/sweep.h"

namespace ibis::sweep {

/// Which part of a sweep a folder holds: episodes i with i % count == index - 1 (index 1..count).
struct Shard {
  std::size_t index{1};
  std::size_t count{1};
  [[nodiscard]] bool holds(std::size_t episode) const { return episode % count == index - 1; }
  [[nodiscard]] std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// "K/N" with 1 <= K <= N; ConfigError (exit 2) otherwise.
[[nodiscard]] Shard parseShard(const std::string& text);

struct SweepIdentity {
  std::string name;
  std::string hash;     ///< of the sweep file, its design file, the base experiments and worlds
  std::string version;  ///< ibis version that ran it
  std::size_t episodes{0};
  Shard shard;
  [[nodiscard]] std::string text() const;  ///< the content of sweep_id.txt
};

[[nodiscard]] SweepIdentity identityOf(const SweepSpec& spec, const Shard& shard);

/// Reads DIR/sweep_id.txt; false when there is none. ConfigError when it is malformed.
bool readIdentity(const std::string& dir, SweepIdentity& out);

/// Holds the folder's lock for its lifetime (and, through inherited descriptors, for the
/// lifetime of forked workers). Refuses (ConfigError, exit 2) when another process holds it.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_{-1};
};

/// Claims `dir` for `id` (the caller holds its lock). Fresh: records the identity (whatever the
/// folder held before is replaced). Resume: the folder must record the same sweep, version and
/// shard, else ConfigError (exit 2) saying what it holds.
void claimFolder(const std::string& dir, const SweepIdentity& id, bool resume);

}  // namespace ibis::sweep
