// summary.md of a suite (sweep/suite.h, suiteSummary).
#include <algorithm>
#include <map>
#include <sstream>

#include "ibis/core/format.h"
#include "ibis/sweep/suite.h"
#include "ibis/worldgen/generator.h"

namespace ibis::sweep {
namespace {

enum Col { kWorld, kKind, kDifficulty, kController, kCondition, kSeed, kReached, kCollisions, kFell, kStuck, kOob,
           kEstop, kT, kOpt, kScore };

struct Tally {
  long n{0}, reached{0}, collided{0}, collisions{0}, fell{0}, stuck{0}, oob{0};
  double score{0.0};
  void add(const std::vector<std::string>& r) {
    ++n;
    reached += r[kReached] == "1";
    const long c = std::stol(r[kCollisions]);
    collided += c > 0;
    collisions += c;
    fell += r[kFell] == "1";
    stuck += r[kStuck] == "1";
    oob += r[kOob] == "1";
    score += std::stod(r[kScore]);
  }
};

/// Difficulty band: easy [0, 1/3), medium [1/3, 2/3), hard [2/3, 1].
std::string band(const std::string& d) {
  const double v = std::stod(d);
  return v < 1.0 / 3.0 ? "easy" : v < 2.0 / 3.0 ? "medium" : "hard";
}

std::string pct(long k, long n) { return n == 0 ? "-" : format::fixed(100.0 * static_cast<double>(k) / n, 1); }

void table(std::ostringstream& os, const std::string& title, const std::vector<std::string>& key_names,
           const std::vector<std::pair<std::vector<std::string>, Tally>>& groups) {
  os << "\n## " << title << "\n\n|";
  for (const auto& k : key_names) os << ' ' << k << " |";
  os << " episodes | success % | collision % | collisions | fall % | stuck % | out of bounds % | mean score |\n|";
  for (std::size_t i = 0; i < key_names.size() + 8; ++i) os << (i < key_names.size() ? "---|" : "---:|");
  os << '\n';
  for (const auto& [keys, t] : groups) {
    os << '|';
    for (const auto& k : keys) os << ' ' << k << " |";
    os << ' ' << t.n << " | " << pct(t.reached, t.n) << " | " << pct(t.collided, t.n) << " | " << t.collisions << " | "
       << pct(t.fell, t.n) << " | " << pct(t.stuck, t.n) << " | " << pct(t.oob, t.n) << " | "
       << (t.n ? format::fixed(t.score / t.n, 3) : "-") << " |\n";
  }
}

/// Tallies grouped by the key columns produced by `key`, in the order given by `order` of the keys.
template <class KeyFn>
std::vector<std::pair<std::vector<std::string>, Tally>> group(const std::vector<std::vector<std::string>>& rows,
                                                              KeyFn key, const std::vector<std::vector<std::string>>& order) {
  std::map<std::vector<std::string>, Tally> m;
  for (const auto& r : rows) m[key(r)].add(r);
  std::vector<std::pair<std::vector<std::string>, Tally>> out;
  for (const auto& k : order)
    if (auto it = m.find(k); it != m.end()) out.emplace_back(k, it->second);
  return out;
}

template <class T>
void pushUnique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

}  // namespace

std::string suiteSummary(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::string> controllers, conditions;
  std::size_t worlds = 0;
  std::vector<std::string> world_names;
  for (const auto& r : rows) {
    pushUnique(controllers, r[kController]);
    pushUnique(conditions, r[kCondition]);
  }
  for (const auto& r : rows) pushUnique(world_names, r[kWorld]);
  worlds = world_names.size();
  const std::vector<std::string> bands = {"easy", "medium", "hard"};
  std::vector<std::vector<std::string>> o1, o2, o3, o4;
  for (const auto& c : controllers)
    for (const auto& k : conditions) {
      o1.push_back({c, k});
      for (const auto& kind : worldgen::kinds()) {
        o2.push_back({c, k, kind});
        for (const auto& b : bands) o4.push_back({c, k, kind, b});
      }
      for (const auto& b : bands) o3.push_back({c, k, b});
    }
  std::ostringstream os;
  os << "# World suite\n\n" << rows.size() << " episodes on " << worlds
     << " generated worlds. Success: the goal reached; collision %: episodes with at least one collision; "
        "score: reached x min(1, optimum time / T) (BARN). Bands of difficulty D: easy < 1/3 <= medium < 2/3 <= hard.\n";
  table(os, "Per controller and condition", {"controller", "condition"},
        group(rows, [](const auto& r) { return std::vector<std::string>{r[kController], r[kCondition]}; }, o1));
  table(os, "Per kind", {"controller", "condition", "kind"},
        group(rows, [](const auto& r) { return std::vector<std::string>{r[kController], r[kCondition], r[kKind]}; }, o2));
  table(os, "Per difficulty band", {"controller", "condition", "band"},
        group(rows, [](const auto& r) { return std::vector<std::string>{r[kController], r[kCondition], band(r[kDifficulty])}; }, o3));
  table(os, "Per kind and difficulty band", {"controller", "condition", "kind", "band"},
        group(rows, [](const auto& r) {
          return std::vector<std::string>{r[kController], r[kCondition], r[kKind], band(r[kDifficulty])};
        }, o4));
  return os.str();
}

}  // namespace ibis::sweep
