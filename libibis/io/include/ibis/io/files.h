#pragma once
/// Files in and out, in one place.
///  - Inputs: readTextFile() refuses what is not a regular, readable file of sane size (a
///    directory, a FIFO, a device: refused at once, never opened, so nothing blocks) with a
///    ConfigError naming the file (exit 2).
///  - Outputs: AtomicFile writes to a temporary name beside the target, checks the stream, syncs
///    it to disk and renames it over the target, so a reader never sees a half-written file and a
///    failed write (disk full, permissions) is an OutputError (exit 1), never a silent truncation.
#include <cstddef>
#include <fstream>
#include <stdexcept>
#include <string>

namespace ibis::io {

/// A result could not be written. Apps report it and exit 1.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& what)
      : std::runtime_error("cannot write " + path + ": " + what), path_(path) {}
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;  ///< 256 MiB

/// Throws ConfigError(Where{path, 0, ""}, ...) when `path` is missing, not a regular file, larger
/// than max_bytes or unreadable. Returns the size in bytes.
std::size_t checkInputFile(const std::string& path, std::size_t max_bytes = kMaxInputBytes);
/// The whole file (after checkInputFile).
[[nodiscard]] std::string readTextFile(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

class AtomicFile {
 public:
  enum class Sync { Durable, Fast };  ///< Durable: fsync the data before the rename
  /// Creates a unique temporary file in the target's directory (which must exist).
  explicit AtomicFile(std::string path, Sync sync = Sync::Durable);
  ~AtomicFile();  ///< not committed: the temporary is removed, the target untouched
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] std::ostream& stream() { return out_; }
  /// Flushes, checks that every byte was written, syncs, renames over the target.
  void commit();
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  Sync sync_;
  std::ofstream out_;
  bool committed_{false};
};

/// The same protocol for a writer that opens files by name (MRPT's gzip streams, OctoMap): write
/// to tmpPath(), close it, then commit(), which checks that it is there, syncs and renames it over
/// the target. Not committed, the temporary is removed and the target untouched.
class AtomicPath {
 public:
  explicit AtomicPath(std::string path, AtomicFile::Sync sync = AtomicFile::Sync::Durable);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;

  [[nodiscard]] const std::string& tmpPath() const { return tmp_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  void commit();

 private:
  std::string path_, tmp_;
  AtomicFile::Sync sync_;
  bool committed_{false};
};

/// Reads the gzip file `file` (the temporary of an AtomicPath) to its end: OutputError naming
/// `target` when it is truncated or corrupt. Writers that compress through a library which does not
/// report the errors of its final flush (MRPT's CFileGZOutputStream ignores gzclose's result) call
/// it before commit(), so a full disk cannot leave a torn rawlog behind an exit code of 0.
void checkGzipFile(const std::string& file, const std::string& target);

/// AtomicFile in one call.
void writeFileAtomically(const std::string& path, const std::string& content,
                         AtomicFile::Sync sync = AtomicFile::Sync::Durable);

/// Creates `dir` and its parents; OutputError when it cannot (naming the directory).
void createDirectories(const std::string& dir);

}  // namespace ibis::io
