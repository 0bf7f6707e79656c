#pragma once
/// Streaming reader of MRPT rawlogs, both formats MRPT writes: observations only (a sequence of
/// CObservation objects) and action/sensory-frame pairs (CActionCollection, CSensoryFrame, ...),
/// plain or gzip-compressed. Each top-level serialized object is one entry (numbered from 0, as
/// RawLogViewer counts them); MRPT's own deserialization (CArchive::ReadObject and the class
/// registry) reads it.
///
/// The stream under the archive is zlib's gzread (plain files pass through), with its errors
/// kept, so that the end of the read can be classified: a clean end at an entry boundary, a
/// truncated log (the data stop inside an entry, or a gzip stream without its trailer), or data
/// that cannot be deserialized (an unregistered class, gzip garbage, not a rawlog at all).
#include <cstddef>
#include <memory>
#include <string>

namespace mrpt::serialization {
class CSerializable;
}

namespace ibis::replay {

enum class ReadEnd { Running, Complete, Truncated, Corrupt };
[[nodiscard]] const char* toString(ReadEnd e);

struct RawlogEntry {
  std::size_t index{0};
  std::shared_ptr<mrpt::serialization::CSerializable> object;
  std::string class_name;
};

class RawlogReader {
 public:
  /// Opens `path` (io::checkInputFile: a missing file, a directory or a FIFO is a ConfigError).
  explicit RawlogReader(const std::string& path);
  ~RawlogReader();
  RawlogReader(const RawlogReader&) = delete;
  RawlogReader& operator=(const RawlogReader&) = delete;

  /// The next entry; false at the end of the log or when the read stopped (see end()).
  bool next(RawlogEntry& entry);
  [[nodiscard]] ReadEnd end() const { return end_; }
  /// Why the read stopped early, naming the entry index ("" after a complete read).
  [[nodiscard]] const std::string& message() const { return message_; }
  /// Entries read successfully so far.
  [[nodiscard]] std::size_t entries() const { return entries_; }
  [[nodiscard]] bool gzipped() const { return gzipped_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  ReadEnd end_{ReadEnd::Running};
  std::string message_;
  std::size_t entries_{0};
  bool gzipped_{false};
};

/// An MRPT class name without its namespace ("mrpt::obs::CObservationGPS" -> "CObservationGPS").
[[nodiscard]] std::string shortClassName(const std::string& name);

/// Content sniffing (not the file name): gzip magic, or a serialized MRPT object header (a
/// class-name length byte with the high bit set followed by the class name), after gunzipping.
enum class FileKind { Text, MrptRawlog, GzipOther };
[[nodiscard]] FileKind sniffFile(const std::string& path);

/// The reader's verdict on a log in which nothing could be read: a ConfigError (exit 2) whose
/// message says why ("not an MRPT rawlog", "gzip data is corrupt", "empty").
[[noreturn]] void failUnreadable(const RawlogReader& reader);

}  // namespace ibis::replay
