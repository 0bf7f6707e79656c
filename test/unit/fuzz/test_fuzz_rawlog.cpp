// Seeded mutation fuzzing of the rawlog reader (MRPT's deserializer behind replay::RecordedLog),
// through inputs::validateFile as `ibis validate LOG.rawlog` and `ibis replay` read it. The corpus is
// a stock MRPT dataset of Debian's mrpt-common (gzip), decompressed: the mutants are serialized
// objects with flipped, inserted and deleted bytes, length and count fields set to edge values
// (0, 1, 0x7fffffff, 0xffffffff: what makes a naive reader allocate without bound), cut short,
// and some gzipped again. Acceptable: "valid" or a one-line ConfigError naming the file; anything
// else fails (another exception, a crash, a sanitizer report under scripts/sanitize.sh).
// A third of IBIS_FUZZ_ITERATIONS (default 150, so 50 mutants) is the budget: a mutant costs a
// full MRPT read of the log, some of them large allocations refused by the address-space limit.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "ibis/core/error.h"
#include "ibis/core/format.h"
#include "ibis/inputs/validate.h"
#include "support/fuzz_message.h"
#include "support/memory_limit.h"
#include "support/temp_dir.h"

namespace ibis {
namespace {

namespace fs = std::filesystem;
const char* kStockLog = "/usr/share/mrpt/datasets/localization_demo.rawlog";

std::string gunzip(const std::string& path) {
  std::string out;
  gzFile g = gzopen(path.c_str(), "rb");
  if (g == nullptr) return out;
  char buf[1 << 14];
  for (int n; (n = gzread(g, buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  gzclose(g);
  return out;
}

void writeGzip(const std::string& path, const std::string& data) {
  gzFile g = gzopen(path.c_str(), "wb");
  ASSERT_NE(g, nullptr);
  if (!data.empty()) ASSERT_EQ(gzwrite(g, data.data(), static_cast<unsigned>(data.size())), static_cast<int>(data.size()));
  gzclose(g);
}

std::string mutateBinary(std::string s, std::mt19937_64& rng) {
  const auto pick = [&](std::size_t n) { return n == 0 ? std::size_t{0} : static_cast<std::size_t>(rng() % n); };
  static const std::uint32_t kEdges[] = {0u, 1u, 0x7fffffffu, 0xffffffffu, 0x10000u};
  switch (rng() % 5) {
    case 0:  // flip a bit
      if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << (rng() % 8));
      break;
    case 1:  // insert bytes
      s.insert(pick(s.size() + 1), 1 + pick(4), static_cast<char>(rng()));
      break;
    case 2:  // delete a range
      if (!s.empty()) s.erase(pick(s.size()), 1 + pick(32));
      break;
    case 3: {  // a 32-bit field (a length, a count) set to an edge value
      if (s.size() < 4) break;
      const std::uint32_t v = kEdges[pick(std::size(kEdges))];
      const std::size_t at = pick(s.size() - 3);
      for (int k = 0; k < 4; ++k) s[at + static_cast<std::size_t>(k)] = static_cast<char>((v >> (8 * k)) & 0xffu);
      break;
    }
    default:  // cut short
      s.resize(pick(s.size() + 1));
      break;
  }
  return s;
}

int iterations() {
  const char* e = std::getenv("IBIS_FUZZ_ITERATIONS");
  return std::max(1, (e != nullptr ? std::atoi(e) : 150) / 3);
}

TEST(FuzzRawlog, OnlyValidOrAConfigError) {
  if (!fs::exists(kStockLog)) GTEST_SKIP() << kStockLog << " missing (Debian package mrpt-common)";
  const std::string plain = gunzip(kStockLog);
  ASSERT_GT(plain.size(), 1000u);
  test::limitAddressSpace();
  const test::TempDir tmp("ibis_fuzz_rawlog");
  // The unmutated corpus is valid, plain and gzipped: the mutants, not the reader, make refusals.
  const std::string seed_plain = tmp.file("seed.rawlog");
  std::ofstream(seed_plain, std::ios::binary) << plain;
  EXPECT_NO_THROW((void)inputs::validateFile(seed_plain));
  EXPECT_NO_THROW((void)inputs::validateFile(kStockLog));

  std::mt19937_64 rng(6);
  int valid = 0, refused = 0;
  for (int it = 0; it < iterations(); ++it) {
    std::string m = plain;
    const int n = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < n; ++k) m = mutateBinary(m, rng);
    const std::string path = tmp.file(std::to_string(it) + ".rawlog");
    if (it % 4 == 3) writeGzip(path, m);
    else std::ofstream(path, std::ios::binary) << m;
    try {
      (void)inputs::validateFile(path);
      ++valid;
    } catch (const ConfigError& e) {
      ++refused;
      const std::string what = e.what();
      test::expectOneLineMessage(what, it);
      EXPECT_NE(what.find(path), std::string::npos) << "message does not name the file: " << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "rawlog mutant " << it << ": not a ConfigError: " << e.what();
      if (const char* keep = std::getenv("IBIS_FUZZ_KEEP"))
        fs::copy_file(path, fs::path(keep) / ("rawlog_" + std::to_string(it) + ".rawlog"),
                      fs::copy_options::overwrite_existing);
    }
    fs::remove(path);
  }
  EXPECT_GT(refused, 0);  // the mutations reach the reader's checks
}

}  // namespace
}  // namespace ibis
