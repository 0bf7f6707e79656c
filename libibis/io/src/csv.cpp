#include "ibis/io/csv.h"

namespace ibis::io {

std::string csvQuoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string csvField(std::string_view s) {
  return s.find_first_of(",\"\r\n") == std::string_view::npos ? std::string(s) : csvQuoted(s);
}

std::string csvRecord(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csvField(fields[i]);
  }
  return out;
}

std::vector<std::string> splitCsvRecord(std::string_view line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

bool CsvReader::next(std::vector<std::string>& fields) {
  fields.assign(1, std::string());
  record_line_ = line_;
  bool quoted = false, any = false;
  int c;
  while ((c = in_.get()) != std::char_traits<char>::eof()) {
    any = true;
    ++offset_;
    const char ch = static_cast<char>(c);
    if (ch == '\n') ++line_;
    if (quoted) {
      if (ch == '"' && in_.peek() == '"') {
        fields.back() += '"';
        in_.get();
        ++offset_;
      } else if (ch == '"') {
        quoted = false;
      } else {
        fields.back() += ch;
      }
      continue;
    }
    if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      fields.emplace_back();
    } else if (ch == '\n') {
      complete_ = true;
      good_end_ = offset_;
      return true;
    } else if (ch != '\r') {
      fields.back() += ch;
    }
  }
  complete_ = false;  // end of input without a line break: a torn (or unterminated) record
  return any;
}

}  // namespace ibis::io
