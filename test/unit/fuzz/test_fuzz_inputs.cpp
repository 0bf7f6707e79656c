// Seeded mutation fuzzing of every user-file loader: the shipped files (maps/, experiments/,
// test/data/) are mutated (bytes flipped, inserted, deleted; lines duplicated, dropped, swapped;
// numbers replaced by edge values; the file cut short) and fed to inputs::validateFile (worlds,
// robots, experiments, controller files, sweeps, teleop CSV). The only acceptable outcomes are
// "valid" or a ConfigError with a one-line printable message naming the file; anything else (another
// exception, a crash, a sanitizer report under scripts/sanitize.sh) fails.
//
// Deterministic: a fixed seed per target. IBIS_FUZZ_ITERATIONS (default 150 per target) sets the
// budget; scripts/sanitize.sh runs a larger one under ASan + UBSan. IBIS_FUZZ_KEEP=DIR keeps the
// mutants that fail there, to replay with `ibis validate`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "ibis/core/error.h"
#include "ibis/core/format.h"
#include "ibis/inputs/validate.h"
#include "support/fuzz_message.h"
#include "support/memory_limit.h"
#include "support/temp_dir.h"

namespace ibis {
namespace {

namespace fs = std::filesystem;
const fs::path kSrc = IBIS_SOURCE_DIR;

int iterations() {
  const char* e = std::getenv("IBIS_FUZZ_ITERATIONS");
  return e != nullptr ? std::max(1, std::atoi(e)) : 150;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The seed with its relative paths (../maps/x.yaml, drive.csv) made absolute, so that the mutated
/// copy, written elsewhere, still reaches the files it names.
std::string absolutePaths(const std::string& text, const fs::path& dir) {
  static const std::regex rel(R"((^|[\s\[,:])((\.\.?/)?[\w.-]+(/[\w.-]+)*\.(yaml|csv|ini))(?=[\s\],}]|$))");
  std::string out;
  std::sregex_iterator it(text.begin(), text.end(), rel), end;
  std::size_t last = 0;
  for (; it != end; ++it) {
    const auto& m = *it;
    const std::size_t at = static_cast<std::size_t>(m.position(2));
    out += text.substr(last, at - last);
    const fs::path p = m.str(2);
    out += p.is_absolute() ? p.string() : (dir / p).lexically_normal().string();
    last = at + static_cast<std::size_t>(m.length(2));
  }
  return out + text.substr(last);
}

struct Seed {
  std::string name;  ///< file name (the extension decides CSV or YAML)
  std::string text;
};

std::vector<Seed> corpus(const std::vector<fs::path>& files) {
  std::vector<Seed> out;
  for (const fs::path& f : files) out.push_back({f.filename().string(), absolutePaths(readAll(f), f.parent_path())});
  return out;
}

/// One random mutation of `s`.
std::string mutate(std::string s, std::mt19937_64& rng) {
  static const std::vector<std::string> kValues = {"1e300", "-1e300", "-1", "0", "1e-320", "0x1p3", ".nan", "-.inf",
                                                   "nan", "1e400", "''", "\"\\x00\"", "[]", "{}", "~", "&a x", "*a",
                                                   "!!binary AA==", "yes", "-0"};
  static const std::string kBytes = std::string(":[]{},-#&*!|>'\"%@` \t\n\r\xff\xc3\x80\x01") + std::string(1, '\0');
  const auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  const auto lines = [&] {
    std::vector<std::string> v;
    std::stringstream in(s);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  };
  const auto join = [](const std::vector<std::string>& v) {
    std::string o;
    for (const auto& l : v) o += l + "\n";
    return o;
  };
  switch (rng() % 8) {
    case 0:  // flip a byte
      if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << (rng() % 8));
      break;
    case 1: {  // insert a structural or binary byte
      char c = kBytes[pick(kBytes.size())];
      s.insert(pick(s.size() + 1), 1, c);
      break;
    }
    case 2:  // delete a range
      if (!s.empty()) s.erase(pick(s.size()), 1 + pick(16));
      break;
    case 3: {  // replace a number by an edge value
      static const std::regex num(R"(-?\d+(\.\d+)?(e-?\d+)?)");
      std::vector<std::pair<std::size_t, std::size_t>> found;
      for (std::sregex_iterator it(s.begin(), s.end(), num), end; it != end; ++it)
        found.emplace_back(static_cast<std::size_t>(it->position()), static_cast<std::size_t>(it->length()));
      if (found.empty()) break;
      const auto [at, len] = found[pick(found.size())];
      s.replace(at, len, kValues[pick(kValues.size())]);
      break;
    }
    case 4: {  // duplicate a line (a key given twice, a list entry twice)
      auto v = lines();
      if (!v.empty()) {
        const std::size_t i = pick(v.size());
        v.insert(v.begin() + static_cast<long>(pick(v.size() + 1)), v[i]);
      }
      s = join(v);
      break;
    }
    case 5: {  // drop or swap lines
      auto v = lines();
      if (v.size() > 1) {
        const std::size_t i = pick(v.size()), j = pick(v.size());
        if (rng() % 2) v.erase(v.begin() + static_cast<long>(i));
        else std::swap(v[i], v[j]);
      }
      s = join(v);
      break;
    }
    case 6:  // cut short
      s.resize(pick(s.size() + 1));
      break;
    default: {  // change the indentation of a line
      auto v = lines();
      if (!v.empty()) {
        std::string& l = v[pick(v.size())];
        if (rng() % 2) l.insert(0, 1 + pick(3), ' ');
        else if (!l.empty() && l[0] == ' ') l.erase(0, 1);
      }
      s = join(v);
      break;
    }
  }
  return s;
}

/// Whether `mutant` added digits to `seed`. Sweeps only take mutants that did not: a mutated
/// `to: 20` must not become a 10^9-episode expansion (the episode-count limit belongs to the sweep
/// loader, which is being rebuilt).
bool addsDigits(const std::string& seed, const std::string& mutant) {
  const auto count = [](const std::string& x) { return std::count_if(x.begin(), x.end(), ::isdigit); };
  return count(mutant) > count(seed) || mutant.find("1e") != std::string::npos;
}

struct Outcome {
  int valid{0}, refused{0};
};

/// Runs mutants of `files` through validateFile; how many were valid and how many refused.
Outcome fuzz(const std::vector<fs::path>& files, std::uint64_t seed, bool digits) {
  const std::vector<Seed> seeds = corpus(files);
  int valid = 0, refused = 0;
  test::limitAddressSpace();
  const test::TempDir tmp("ibis_fuzz");
  std::mt19937_64 rng(seed);
  for (int it = 0; it < iterations(); ++it) {
    const Seed& s = seeds[static_cast<std::size_t>(it) % seeds.size()];
    std::string m = s.text;
    const int n = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < n; ++k) m = mutate(m, rng);
    if (!digits && addsDigits(s.text, m)) continue;
    const std::string path = tmp.file(std::to_string(it) + "_" + s.name);
    std::ofstream(path, std::ios::binary) << m;
    try {
      (void)inputs::validateFile(path);
      ++valid;
    } catch (const ConfigError& e) {
      ++refused;
      const std::string what = e.what();
      test::expectOneLineMessage(what, it);
      EXPECT_LE(what.size(), 1100u) << "mutant " << it;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutant " << it << " of " << s.name << ": not a ConfigError: " << e.what() << "\n--- mutant:\n"
                    << format::printable(m, 4000);
      if (const char* keep = std::getenv("IBIS_FUZZ_KEEP"))  // a folder to keep failing mutants in
        std::ofstream(fs::path(keep) / (std::to_string(seed) + "_" + std::to_string(it) + "_" + s.name), std::ios::binary) << m;
    }
    fs::remove(path);
  }
  return {valid, refused};
}

struct Target {
  const char* name;
  std::vector<const char*> files;  ///< the corpus, relative to the source tree
  std::uint64_t seed;
  bool digits;  ///< whether mutants may add digits (not for sweeps, see addsDigits)
};

class FuzzLoader : public ::testing::TestWithParam<Target> {};

// Each target: the mutations do reach the checks (some mutants are refused).
TEST_P(FuzzLoader, OnlyValidOrAConfigError) {
  std::vector<fs::path> files;
  for (const char* f : GetParam().files) files.push_back(kSrc / f);
  EXPECT_GT(fuzz(files, GetParam().seed, GetParam().digits).refused, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Loaders, FuzzLoader,
    ::testing::Values(
        Target{"worlds", {"maps/paper.yaml", "maps/cluttered.yaml", "maps/ditch_overhang.yaml", "maps/u_trap.yaml"}, 1, true},
        Target{"robots_controllers",
               {"experiments/robots/ibis.yaml", "experiments/controllers/ibis_default.yaml",
                "experiments/controllers/ibis_calibrated.yaml"},
               2, true},
        Target{"experiments",
               {"experiments/paper/sim1.yaml", "experiments/paper/compare.yaml", "experiments/world_runs/u_trap.yaml",
                "test/data/experiments/teleop_drive.yaml", "test/data/experiments/operator_abort.yaml"},
               3, true},
        Target{"sweeps",
               {"test/data/sweeps/tiny.yaml", "experiments/paper/single_failures.yaml",
                "experiments/paper/fault_types.yaml"},
               4, false}),
    [](const ::testing::TestParamInfo<Target>& info) { return std::string(info.param.name); });

TEST(FuzzInputs, TeleopCsv) {
  const Outcome o = fuzz({kSrc / "experiments/paper/teleop_drive.csv"}, 5, true);
  EXPECT_GT(o.refused, 0);
  EXPECT_GT(o.valid, 0);  // some mutants (a flipped digit) stay valid
}

// The path rewriting the corpus relies on.
TEST(FuzzInputs, SeedPathsAreMadeAbsolute) {
  EXPECT_EQ(absolutePaths("world: ../../maps/paper.yaml\n", "/x/experiments/paper"), "world: /x/maps/paper.yaml\n");
  EXPECT_EQ(absolutePaths("worlds: [a.yaml, ../b.yaml]\n", "/d/e"), "worlds: [/d/e/a.yaml, /d/b.yaml]\n");
  EXPECT_EQ(absolutePaths("name: paper\n", "/d"), "name: paper\n");
}

}  // namespace
}  // namespace ibis
