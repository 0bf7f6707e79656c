#include "ibis/sweep/folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>

#include "ibis/core/error.h"
#include "ibis/core/rng.h"
#include "ibis/experiment/provenance.h"
#include "ibis/io/files.h"

namespace ibis::sweep {
namespace {

std::string hex64(std::uint64_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = digits[v & 15u];
  return s;
}

/// 128 bits from two FNV-1a passes with different prefixes: an identity check, not a secret.
std::string contentHash(const std::string& content) {
  return hex64(fnv1a64("ibis-sweep-a\n" + content)) + hex64(fnv1a64("ibis-sweep-b\n" + content));
}

}  // namespace

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const auto bad = [&text]() {
    return ConfigError(Where{"--shard", 0, ""}, "'" + text + "': give K/N with 1 <= K <= N, e.g. 1/4");
  };
  if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size()) throw bad();
  const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
  for (const std::string& part : {k, n})
    if (part.size() > 6 || part.find_first_not_of("0123456789") != std::string::npos) throw bad();
  Shard s{std::stoul(k), std::stoul(n)};
  if (s.count < 1 || s.index < 1 || s.index > s.count) throw bad();
  return s;
}

std::string SweepIdentity::text() const {
  std::ostringstream os;
  os << "sweep " << name << "\nhash " << hash << "\nibis " << version << "\nepisodes " << episodes << "\nshard "
     << shard.str() << "\n";
  return os.str();
}

SweepIdentity identityOf(const SweepSpec& spec, const Shard& shard) {
  // The inputs that decide the episodes: the sweep file, its design, each base experiment, world,
  // robot and controller file.
  std::string all;
  std::set<std::string> seen;
  auto add = [&](const std::string& file) {
    if (file.empty() || !seen.insert(file).second) return;
    const std::string c = io::readTextFile(file);
    all += std::to_string(c.size()) + "\n" + c;
  };
  add(spec.source_file);
  add(spec.design_file);
  for (const auto& b : spec.bases) {
    add(b.source_file);
    add(b.world_file);
    add(b.robot_file);
    add(b.controller_file);
  }
  return SweepIdentity{spec.name, contentHash(all), experiment::ibisVersion(), spec.episodes.size(), shard};
}

bool readIdentity(const std::string& dir, SweepIdentity& out) {
  const std::string file = dir + "/sweep_id.txt";
  if (!std::filesystem::exists(file)) return false;
  std::istringstream in(io::readTextFile(file));
  std::string key, shard;
  int line = 0;
  const auto expect = [&](const char* k) {
    ++line;
    if (!(in >> key) || key != k) throw ConfigError(Where{file, line, ""}, std::string("expected '") + k + "'; not a sweep folder of ibis");
  };
  expect("sweep");
  in >> out.name;
  expect("hash");
  in >> out.hash;
  expect("ibis");
  in >> out.version;
  expect("episodes");
  in >> out.episodes;
  expect("shard");
  in >> shard;
  if (!in) throw ConfigError(Where{file, line, ""}, "malformed");
  out.shard = parseShard(shard);
  return true;
}

FolderLock::FolderLock(const std::string& dir) {
  const std::string file = dir + "/.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw io::OutputError(file, std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw ConfigError(Where{dir, 0, ""}, "another ibis sweep is running in this folder (it holds " + file +
                                             "); wait for it or use another --out");
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

void claimFolder(const std::string& dir, const SweepIdentity& id, bool resume) {
  SweepIdentity held;
  const bool has = readIdentity(dir, held);
  if (resume) {
    if (!has && std::filesystem::exists(dir + "/results.csv"))
      throw ConfigError(Where{dir, 0, ""}, "--resume: the folder records no sweep (no sweep_id.txt); run without --resume");
    if (has && (held.hash != id.hash || held.version != id.version || held.episodes != id.episodes))
      throw ConfigError(Where{dir + "/sweep_id.txt", 0, ""},
                        "--resume: the folder holds another sweep ('" + held.name + "', hash " + held.hash.substr(0, 12) +
                            ", ibis " + held.version + ", " + std::to_string(held.episodes) + " episodes) than '" + id.name +
                            "' (hash " + id.hash.substr(0, 12) + ", ibis " + id.version + "); use another --out");
    if (has && held.shard.str() != id.shard.str())
      throw ConfigError(Where{dir + "/sweep_id.txt", 0, ""},
                        "--resume: the folder holds shard " + held.shard.str() + ", not " + id.shard.str());
  }
  io::writeFileAtomically(dir + "/sweep_id.txt", id.text());
}

}  // namespace ibis::sweep
