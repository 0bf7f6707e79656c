#pragma once
/// Merging shards: `ibis sweep merge DIR... --out DIR` joins the results.csv of shard folders
/// (`ibis sweep SWEEP --shard K/N`) into the results.csv and summaries the single-machine sweep
/// writes, byte for byte (rows are independent of the shard: common random numbers).
#include <cstddef>
#include <string>
#include <vector>

namespace ibis::sweep {

struct MergeReport {
  std::string name;
  std::size_t episodes{0};           ///< of the whole sweep
  std::size_t merged{0};             ///< rows written
  std::vector<std::size_t> missing;  ///< episodes no shard holds (then no summary is written)
};

/// Refuses (ConfigError, exit 2) a folder that is not a sweep folder, or holds another sweep (its
/// hash, ibis version or episode count differ from the first folder's), or an episode two folders
/// hold with different rows. With episodes missing, out_dir gets the rows there are and its
/// sweep_id.txt, so `ibis sweep SWEEP --resume --out out_dir` runs just the missing ones.
MergeReport mergeShards(const std::vector<std::string>& dirs, const std::string& out_dir);

/// "3, 7, 11, ... (N in all)": at most `shown` numbers.
[[nodiscard]] std::string listEpisodes(const std::vector<std::size_t>& episodes, std::size_t shown = 20);

}  // namespace ibis::sweep
