#include "ibis/io/text.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "ibis/core/error.h"
#include "ibis/core/format.h"

namespace ibis::io {
namespace {

std::string hexByte(unsigned char b) {
  static const char* kHex = "0123456789abcdef";
  return std::string("0x") + kHex[b >> 4] + kHex[b & 15];
}

/// Length of a run of decimal digits at s[i]; `leading_zero` when it has more than one digit and starts with 0.
std::size_t digits(std::string_view s, std::size_t i, bool& leading_zero) {
  std::size_t n = 0;
  while (i + n < s.size() && s[i + n] >= '0' && s[i + n] <= '9') ++n;
  leading_zero = n > 1 && s[i] == '0';
  return n;
}

/// Whether s is [+-] (digits [. digits?] | . digits) ([eE] [+-] digits)?, without leading zeros.
bool decimalForm(std::string_view s, bool integer_only) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  bool lz = false;
  const std::size_t int_digits = digits(s, i, lz);
  if (lz) return false;
  i += int_digits;
  if (integer_only) return int_digits > 0 && i == s.size();
  std::size_t frac_digits = 0;
  if (i < s.size() && s[i] == '.') {
    frac_digits = digits(s, ++i, lz);
    i += frac_digits;
  }
  if (int_digits + frac_digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t exp_digits = digits(s, i, lz);
    if (exp_digits == 0) return false;
    i += exp_digits;
  }
  return i == s.size();
}

}  // namespace

void checkText(std::string_view text, const std::string& name) {
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b == '\n') {
      ++line;
      line_start = ++i;
      continue;
    }
    if (b == '\t' || b == '\r') {
      ++i;
      continue;
    }
    char32_t cp = 0;
    const std::size_t n = format::utf8Char(text, i, cp);
    const std::string column = " at column " + std::to_string(i - line_start + 1);
    if (n == 0)
      throw ConfigError(Where{name, line, ""}, "not a text file: invalid UTF-8 byte " + hexByte(b) + column +
                                                   " (ibis files are UTF-8 text)");
    if (!format::printableCodePoint(cp) && !(i == 0 && cp == 0xFEFF))
      throw ConfigError(Where{name, line, ""},
                        std::string("not a text file: ") + (b == 0 ? "NUL byte" : "control character " + hexByte(b)) +
                            column + " (ibis files are UTF-8 text)");
    i += n;
  }
}

std::string numberMessage(std::string_view s, NumberParse why, bool integer) {
  const std::string q = format::quoted(s);
  const char* what = integer ? "integer" : "number";
  if (why == NumberParse::out_of_range) return std::string(what) + " out of range: " + q;
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  if (!lower.empty() && lower[0] == '.') lower.erase(0, 1);
  if (lower == "nan" || lower == "inf" || lower == "infinity") return "must be a finite number, got " + q;
  const bool radix = lower.size() > 1 && lower[0] == '0' && std::string_view("xob0123456789").find(lower[1]) != std::string_view::npos;
  const bool digit_first = !lower.empty() && lower[0] >= '0' && lower[0] <= '9';
  if (radix || (digit_first && lower.find('_') != std::string::npos))
    return std::string("must be a decimal ") + what +
           " (no hexadecimal, octal or binary, no leading zeros or digit separators), got " + q;
  return std::string(integer ? "expected an integer" : "expected a number") + ", got " + q;
}

NumberParse parseDecimal(std::string_view s, double& value) {
  if (!decimalForm(s, false)) return NumberParse::not_decimal;
  if (s.front() == '+') s.remove_prefix(1);  // from_chars takes no plus sign
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc::result_out_of_range || !std::isfinite(v)) return NumberParse::out_of_range;
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return NumberParse::not_decimal;
  value = v;
  return NumberParse::ok;
}

NumberParse parseInteger(std::string_view s, long long& value) {
  if (!decimalForm(s, true)) return NumberParse::not_decimal;
  if (s.front() == '+') s.remove_prefix(1);
  long long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc::result_out_of_range) return NumberParse::out_of_range;
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return NumberParse::not_decimal;
  value = v;
  return NumberParse::ok;
}

}  // namespace ibis::io
