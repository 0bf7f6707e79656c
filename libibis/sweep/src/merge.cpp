#include "ibis/sweep/merge.h"

#include <filesystem>
#include <fstream>
#include <map>

#include "ibis/core/error.h"
#include "ibis/io/csv.h"
#include "ibis/io/files.h"
#include "ibis/sweep/aggregate.h"
#include "ibis/sweep/folder.h"
#include "ibis/sweep/run.h"

namespace ibis::sweep {

MergeReport mergeShards(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw ConfigError(Where{"merge", 0, ""}, "give at least one shard folder");
  SweepIdentity first;
  std::map<std::size_t, std::string> rows;
  std::vector<std::string> columns;  // the first folder's header: every other one must have it
  for (std::size_t d = 0; d < dirs.size(); ++d) {
    SweepIdentity id;
    if (!readIdentity(dirs[d], id))
      throw ConfigError(Where{dirs[d], 0, ""}, "not a sweep folder (no sweep_id.txt)");
    if (d == 0) first = id;
    if (id.hash != first.hash || id.version != first.version || id.episodes != first.episodes)
      throw ConfigError(Where{dirs[d] + "/sweep_id.txt", 0, ""},
                        "a shard of another sweep ('" + id.name + "', hash " + id.hash.substr(0, 12) + ", ibis " +
                            id.version + ", " + std::to_string(id.episodes) + " episodes) than " + dirs[0] + " ('" +
                            first.name + "', hash " + first.hash.substr(0, 12) + ", ibis " + first.version + ")");
    if (d == 0) {
      std::ifstream in(dirs[0] + "/results.csv");
      std::string line;
      std::getline(in, line);
      columns = io::splitCsvRecord(line);
      if (columns.empty() || columns[0] != "episode")
        throw ConfigError(Where{dirs[0] + "/results.csv", 1, ""}, "not a results.csv of ibis sweep");
    }
    for (auto& [k, line] : readResultRows(dirs[d] + "/results.csv", id.episodes, false, columns)) {
      const auto [it, fresh] = rows.emplace(k, line);
      if (!fresh && it->second != line)
        throw ConfigError(Where{dirs[d] + "/results.csv", 0, ""},
                          "episode " + std::to_string(k) + " differs from the same episode in another folder");
    }
  }
  MergeReport report{first.name, first.episodes, rows.size(), {}};
  for (std::size_t k = 0; k < first.episodes; ++k)
    if (!rows.count(k)) report.missing.push_back(k);

  io::createDirectories(out_dir);
  const FolderLock lock(out_dir);
  SweepIdentity merged = first;
  merged.shard = Shard{};
  io::writeFileAtomically(out_dir + "/sweep_id.txt", merged.text());
  const std::string results = out_dir + "/results.csv";
  writeResultRows(results, rows, columns);
  std::filesystem::remove(out_dir + "/summary.md");
  std::filesystem::remove(out_dir + "/summary.csv");
  std::filesystem::remove(out_dir + "/summary_two_factor.csv");
  if (report.missing.empty() && columns == resultColumns())  // analytic sweeps have no summary
    io::writeFileAtomically(out_dir + "/summary.md", aggregateResults(results, out_dir + "/summary.csv"));
  return report;
}

std::string listEpisodes(const std::vector<std::size_t>& episodes, std::size_t shown) {
  std::string s;
  for (std::size_t i = 0; i < episodes.size() && i < shown; ++i) s += (i ? ", " : "") + std::to_string(episodes[i]);
  if (episodes.size() > shown) s += ", ... (" + std::to_string(episodes.size()) + " in all)";
  return s;
}

}  // namespace ibis::sweep
