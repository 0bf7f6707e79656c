#include "ibis/io/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "ibis/core/error.h"

namespace ibis::io {
namespace {

std::string errnoText() { return std::strerror(errno); }

}  // namespace

std::size_t checkInputFile(const std::string& path, std::size_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) throw ConfigError(Where{path, 0, ""}, "file not found");
    if (errno == ELOOP) throw ConfigError(Where{path, 0, ""}, "too many levels of symbolic links");
    throw ConfigError(Where{path, 0, ""}, "cannot open file: " + errnoText());
  }
  if (S_ISDIR(st.st_mode)) throw ConfigError(Where{path, 0, ""}, "is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    throw ConfigError(Where{path, 0, ""}, "is not a regular file (a FIFO, socket or device is not read)");
  if (static_cast<std::size_t>(st.st_size) > max_bytes)
    throw ConfigError(Where{path, 0, ""}, "file is too large (" + std::to_string(st.st_size) + " bytes; at most " +
                                              std::to_string(max_bytes) + ")");
  if (::access(path.c_str(), R_OK) != 0) throw ConfigError(Where{path, 0, ""}, "cannot read file: " + errnoText());
  return static_cast<std::size_t>(st.st_size);
}

std::string readTextFile(const std::string& path, std::size_t max_bytes) {
  checkInputFile(path, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(Where{path, 0, ""}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(Where{path, 0, ""}, "read error");
  return ss.str();
}

namespace {

/// A new, empty file beside `path` with a unique name (".name.tmp-XXXXXX"), mode 0666 & ~umask.
std::string createTempBeside(const std::string& path) {
  const std::filesystem::path target(path);
  std::string templ = (target.parent_path() / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) throw OutputError(path, errnoText());
  const mode_t mask = ::umask(0);  // mkstemp makes 0600; outputs get the usual 0666 & ~umask
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  return buf.data();
}

/// fsync (Durable) and rename tmp over path.
void syncAndRename(const std::string& tmp, const std::string& path, AtomicFile::Sync sync) {
  if (sync == AtomicFile::Sync::Durable) {
    const int fd = ::open(tmp.c_str(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) {
      const std::string e = errnoText();
      if (fd >= 0) ::close(fd);
      throw OutputError(path, "cannot sync to disk: " + e);
    }
    ::close(fd);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw OutputError(path, errnoText());
}

}  // namespace

AtomicFile::AtomicFile(std::string path, Sync sync) : path_(std::move(path)), sync_(sync) {
  tmp_ = createTempBeside(path_);
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    ::unlink(tmp_.c_str());
    throw OutputError(path_, "cannot open a temporary file beside it");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    ::unlink(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) throw OutputError(path_, "write failed (disk full?)");
  syncAndRename(tmp_, path_, sync_);
  committed_ = true;
}

AtomicPath::AtomicPath(std::string path, AtomicFile::Sync sync)
    : path_(std::move(path)), tmp_(createTempBeside(path_)), sync_(sync) {}

AtomicPath::~AtomicPath() {
  if (!committed_) ::unlink(tmp_.c_str());
}

void AtomicPath::commit() {
  struct stat st {};
  if (::stat(tmp_.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) throw OutputError(path_, "the temporary file vanished");
  syncAndRename(tmp_, path_, sync_);
  committed_ = true;
}

void checkGzipFile(const std::string& file, const std::string& target) {
  gzFile f = ::gzopen(file.c_str(), "rb");
  if (f == nullptr) throw OutputError(target, "cannot read back what was written");
  std::vector<char> buf(1 << 16);
  int n = 0;
  while ((n = ::gzread(f, buf.data(), static_cast<unsigned>(buf.size()))) > 0) {
  }
  int err = Z_OK;
  const std::string what = n < 0 ? ::gzerror(f, &err) : "";
  const int closed = ::gzclose_r(f);
  if (n < 0 || closed != Z_OK)
    throw OutputError(target, "the compressed file is incomplete (disk full?)" + (what.empty() ? "" : ": " + what));
}

void writeFileAtomically(const std::string& path, const std::string& content, AtomicFile::Sync sync) {
  AtomicFile f(path, sync);
  f.stream() << content;
  f.commit();
}

void createDirectories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(dir, "cannot create directory: " + ec.message());
}

}  // namespace ibis::io
