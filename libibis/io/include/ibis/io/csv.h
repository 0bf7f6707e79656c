#pragma once
/// CSV, in one place (RFC 4180): fields separated by commas; a field that holds a comma, a double
/// quote or a line break is written in double quotes with its quotes doubled. The reader honours
/// that quoting (a quoted field may span lines) and tells whether the last record was complete
/// (ended by a line break), which is how an interrupted writer's torn last row is recognised.
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace ibis::io {

/// The field as written: quoted only when it must be.
[[nodiscard]] std::string csvField(std::string_view s);
/// The field always quoted (columns that hold free text, so that every row looks alike).
[[nodiscard]] std::string csvQuoted(std::string_view s);
/// Fields joined by commas, each through csvField().
[[nodiscard]] std::string csvRecord(const std::vector<std::string>& fields);

/// Splits one record (no line break inside quotes) into its fields, unquoting them.
[[nodiscard]] std::vector<std::string> splitCsvRecord(std::string_view line);

class CsvReader {
 public:
  explicit CsvReader(std::istream& in) : in_(in) {}
  /// The next record into `fields`; false at the end of the input. Blank lines are records with one empty field.
  bool next(std::vector<std::string>& fields);
  /// 1-based line on which the last record returned by next() started.
  [[nodiscard]] int line() const { return record_line_; }
  /// False when the last record ended at the end of the input without a line break (or inside quotes).
  [[nodiscard]] bool complete() const { return complete_; }
  /// Byte offset just past the last complete record (where a torn record begins).
  [[nodiscard]] std::streamoff endOfLastComplete() const { return good_end_; }

 private:
  std::istream& in_;
  int line_{1};
  int record_line_{0};
  bool complete_{true};
  std::streamoff offset_{0};
  std::streamoff good_end_{0};
};

}  // namespace ibis::io
