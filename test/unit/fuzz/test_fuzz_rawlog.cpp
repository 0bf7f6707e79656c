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
#include <cstring>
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

#if defined(__SANITIZE_ADDRESS__)
#include <sys/wait.h>
#include <unistd.h>
#endif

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

/// What reading one mutant gave.
struct Outcome {
  enum Kind { Valid, Refused, OutOfMemory, Failed } kind{Failed};
  std::string what;  ///< the ConfigError's message, or what failed
};

Outcome readInThisProcess(const std::string& path) {
  try {
    (void)inputs::validateFile(path);
    return {Outcome::Valid, ""};
  } catch (const ConfigError& e) {
    return {Outcome::Refused, e.what()};
  } catch (const std::exception& e) {
    return {Outcome::Failed, std::string("not a ConfigError: ") + e.what()};
  }
}

#if defined(__SANITIZE_ADDRESS__)
/// Under AddressSanitizer a failed allocation aborts the process (its operator new does not throw
/// bad_alloc) and no address-space limit can be set (it reserves terabytes of shadow memory). Each
/// mutant is read in a forked child instead; scripts/sanitize.sh caps single allocations
/// (max_allocation_size_mb). A child ended by AddressSanitizer's out-of-memory report is what
/// bad_alloc is in the normal build, a refusal of the log; any other report, signal or exit fails.
Outcome readIsolated(const std::string& path, const std::string& report_path) {
  int fds[2];
  if (::pipe(fds) != 0) return {Outcome::Failed, "pipe failed"};
  const pid_t pid = ::fork();
  if (pid < 0) return {Outcome::Failed, "fork failed"};
  if (pid == 0) {
    ::close(fds[0]);
    if (std::freopen(report_path.c_str(), "w", stderr) == nullptr) ::_exit(3);
    ::alarm(300);  // a reader that never ends
    const Outcome o = readInThisProcess(path);
    const std::string msg = std::string(1, static_cast<char>('0' + o.kind)) + o.what;
    ssize_t ignored = ::write(fds[1], msg.data(), msg.size());
    (void)ignored;
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string msg;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) msg.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !msg.empty())
    return {static_cast<Outcome::Kind>(msg[0] - '0'), msg.substr(1)};
  std::ifstream in(report_path);
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* oom : {"allocation-size-too-big", "out-of-memory", "rss-limit-exceeded"})
    if (report.find(std::string("SUMMARY: AddressSanitizer: ") + oom) != std::string::npos)
      return {Outcome::OutOfMemory, oom};
  return {Outcome::Failed, "the reader died (status " + std::to_string(status) + "):\n" + report.substr(0, 4000)};
}
#endif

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
#if defined(__SANITIZE_ADDRESS__)
    const Outcome o = readIsolated(path, tmp.file("report.txt"));
#else
    const Outcome o = readInThisProcess(path);
#endif
    switch (o.kind) {
      case Outcome::Valid: ++valid; break;
      case Outcome::OutOfMemory: ++refused; break;
      case Outcome::Refused:
        ++refused;
        test::expectOneLineMessage(o.what, it);
        EXPECT_NE(o.what.find(path), std::string::npos) << "message does not name the file: " << o.what;
        break;
      case Outcome::Failed:
        ADD_FAILURE() << "rawlog mutant " << it << ": " << o.what;
        if (const char* keep = std::getenv("IBIS_FUZZ_KEEP"))
          fs::copy_file(path, fs::path(keep) / ("rawlog_" + std::to_string(it) + ".rawlog"),
                        fs::copy_options::overwrite_existing);
        break;
    }
    fs::remove(path);
  }
  EXPECT_GT(refused, 0);  // the mutations reach the reader's checks
}

}  // namespace
}  // namespace ibis
