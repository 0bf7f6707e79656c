// MRPT rawlog reader: zlib stream under MRPT's archive, with the end of the read classified.
#include "ibis/replay/rawlog_reader.h"

#include <mrpt/io/CStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>
#include <zlib.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <vector>
#include <limits>
#include <stdexcept>

#include "ibis/core/error.h"
#include "ibis/io/files.h"

namespace ibis::replay {
namespace {

/// Reads a plain or gzip file through zlib (gzread passes plain files through), keeping the
/// stream's error instead of returning it as a byte count as mrpt::io::CFileGZInputStream does.
class ZlibInputStream final : public mrpt::io::CStream {
 public:
  explicit ZlibInputStream(const std::string& path) : f_(gzopen(path.c_str(), "rb")) {
    if (f_ != nullptr) gzbuffer(f_, 1u << 17);
  }
  ~ZlibInputStream() override {
    if (f_ != nullptr) gzclose(f_);
  }
  ZlibInputStream(const ZlibInputStream&) = delete;
  ZlibInputStream& operator=(const ZlibInputStream&) = delete;

  [[nodiscard]] bool isOpen() const { return f_ != nullptr; }
  size_t Read(void* buffer, size_t count) override {
    // MRPT reads field by field: serve them from a block of inflated data (one gzread per block).
    auto* out = static_cast<unsigned char*>(buffer);
    size_t done = 0;
    while (done < count) {
      if (head_ == buf_.size() && !refill()) break;
      const size_t n = std::min(count - done, buf_.size() - head_);
      std::memcpy(out + done, buf_.data() + head_, n);
      head_ += n;
      done += n;
    }
    pos_ += done;
    return done;
  }
  size_t Write(const void*, size_t) override { return 0; }
  uint64_t Seek(int64_t, mrpt::io::CStream::TSeekOrigin) override {
    throw std::logic_error("rawlog input stream is not seekable");
  }
  [[nodiscard]] uint64_t getTotalBytesCount() const override { return 0; }
  [[nodiscard]] uint64_t getPosition() const override { return pos_; }
  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] bool truncatedGzip() const { return truncated_gzip_; }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] bool atEnd() const { return head_ == buf_.size() && (f_ == nullptr || gzeof(f_) != 0); }
  [[nodiscard]] bool isGzip() const { return f_ != nullptr && gzdirect(f_) == 0; }

 private:
  bool refill() {
    if (f_ == nullptr || failed_) return false;
    buf_.resize(kBlock);
    const int got = gzread(f_, buf_.data(), static_cast<unsigned>(kBlock));
    if (got < static_cast<int>(kBlock)) checkError();
    buf_.resize(got > 0 ? static_cast<size_t>(got) : 0);
    head_ = 0;
    return got > 0;
  }
  void checkError() {
    int errnum = Z_OK;
    const char* msg = gzerror(f_, &errnum);
    if (errnum == Z_OK || errnum == Z_STREAM_END) return;
    failed_ = true;
    truncated_gzip_ = errnum == Z_BUF_ERROR;  // "unexpected end of file"
    error_ = msg != nullptr ? msg : "zlib error";
  }

  static constexpr size_t kBlock = 1u << 16;
  gzFile f_;
  std::vector<unsigned char> buf_;
  size_t head_{0};
  std::uint64_t pos_{0};
  bool failed_{false}, truncated_gzip_{false};
  std::string error_;
};

/// The first line of an MRPT exception message that says what went wrong (MRPT stacks the
/// source locations of every frame above it).
std::string mrptReason(const std::exception& e) {
  const std::string what = e.what();
  for (const char* key : {"which is not registered", "end-flag missing", "corrupted binary stream",
                          "Expecting 0x00 00 00", "Class name has"}) {
    const auto at = what.find(key);
    if (at == std::string::npos) continue;
    auto begin = what.rfind('\n', at);
    begin = begin == std::string::npos ? 0 : begin + 1;
    const auto stop = what.find('\n', at);
    std::string line = what.substr(begin, stop == std::string::npos ? std::string::npos : stop - begin);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.erase(0, 1);
    return line;
  }
  return "the data do not deserialize";
}

bool looksLikeMrptHeader(const unsigned char* p, std::size_t n) {
  if (n < 3 || (p[0] & 0x80) == 0) return false;
  const std::size_t len = p[0] & 0x7f;
  if (len < 2 || len > 120 || n < 1 + len) return false;
  for (std::size_t i = 1; i <= len; ++i)
    if (!(std::isalnum(p[i]) != 0 || p[i] == '_' || p[i] == ':')) return false;
  return std::isalpha(p[1]) != 0;
}

}  // namespace

const char* toString(ReadEnd e) {
  switch (e) {
    case ReadEnd::Running: return "running";
    case ReadEnd::Complete: return "complete";
    case ReadEnd::Truncated: return "truncated";
    case ReadEnd::Corrupt: return "corrupt";
  }
  return "?";
}

struct RawlogReader::Impl {
  explicit Impl(const std::string& path) : stream(path), archive(static_cast<mrpt::io::CStream&>(stream)) {}
  ZlibInputStream stream;
  mrpt::serialization::CArchiveStreamBase<mrpt::io::CStream> archive;
};

RawlogReader::RawlogReader(const std::string& path) : path_(path) {
  (void)io::checkInputFile(path, std::numeric_limits<std::size_t>::max());
  impl_ = std::make_unique<Impl>(path);
  if (!impl_->stream.isOpen()) throw ConfigError(Where{path, 0, ""}, "cannot open the rawlog");
  gzipped_ = impl_->stream.isGzip();
}

RawlogReader::~RawlogReader() = default;

bool RawlogReader::next(RawlogEntry& entry) {
  if (end_ != ReadEnd::Running) return false;
  ZlibInputStream& s = impl_->stream;
  const std::uint64_t before = s.getPosition();
  const std::string at = "entry " + std::to_string(entries_);
  try {
    entry.object = impl_->archive.ReadObject();
  } catch (const std::exception& e) {
    if (s.failed()) {
      end_ = s.truncatedGzip() ? ReadEnd::Truncated : ReadEnd::Corrupt;
      message_ = at + ": " + (s.truncatedGzip() ? "the gzip stream is truncated" : "gzip data corrupt (" + s.error() + ")");
    } else if (s.getPosition() == before && s.atEnd()) {
      end_ = ReadEnd::Complete;
    } else if (s.atEnd()) {
      end_ = ReadEnd::Truncated;
      message_ = at + ": the log ends inside this entry (truncated)";
    } else {
      end_ = ReadEnd::Corrupt;
      message_ = at + ": cannot deserialize: " + mrptReason(e);
    }
    return false;
  }
  if (!entry.object) {  // a serialized "nullptr": MRPT writes none in rawlogs
    end_ = ReadEnd::Corrupt;
    message_ = at + ": a null object";
    return false;
  }
  entry.index = entries_++;
  entry.class_name = shortClassName(entry.object->GetRuntimeClass()->className);
  return true;
}

std::string shortClassName(const std::string& name) {
  const auto at = name.rfind("::");
  return at == std::string::npos ? name : name.substr(at + 2);
}

FileKind sniffFile(const std::string& path) {
  (void)io::checkInputFile(path, std::numeric_limits<std::size_t>::max());
  std::array<unsigned char, 2> magic{};
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    const std::size_t n = std::fread(magic.data(), 1, magic.size(), f);
    std::fclose(f);
    if (n < 2) return FileKind::Text;
  }
  const bool gz = magic[0] == 0x1f && magic[1] == 0x8b;
  std::array<unsigned char, 128> head{};
  int n = 0;
  if (gzFile g = gzopen(path.c_str(), "rb")) {
    n = gzread(g, head.data(), static_cast<unsigned>(head.size()));
    gzclose(g);
  }
  if (n > 0 && looksLikeMrptHeader(head.data(), static_cast<std::size_t>(n))) return FileKind::MrptRawlog;
  return gz ? FileKind::GzipOther : FileKind::Text;
}

void failUnreadable(const RawlogReader& r) {
  std::string why;
  if (r.end() == ReadEnd::Complete)
    why = "empty: no entry could be read, not an MRPT rawlog";
  else if (r.gzipped() && r.message().find("gzip") != std::string::npos)
    why = "not a readable rawlog: " + r.message();
  else
    why = "not an MRPT rawlog (" + r.message() + ")";
  throw ConfigError(Where{r.path(), 0, ""}, why);
}

}  // namespace ibis::replay
