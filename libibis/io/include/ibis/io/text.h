#pragma once
/// Text checks and number parsing shared by every loader of user files (YAML, teleop CSV).
///  - checkText(): a user file must be UTF-8 text. NUL bytes, invalid UTF-8 and control
///    characters other than tab and line breaks (what a binary or UTF-16 file is made of) are
///    refused at their line and column, before any parser sees them.
///  - parseDecimal() / parseInteger(): numbers are decimal only, as written in the README:
///    [+-] digits [. digits] [e [+-] digits] (or .digits). Hexadecimal (0x1p3, 0x10), octal (0o17,
///    and 017, which YAML 1.1 reads as 15), binary (0b1), digit separators (1_000), .inf and .nan
///    are refused rather than read one way or another.
#include <string>
#include <string_view>

namespace ibis::io {

/// Throws ConfigError("name:line: not a text file: ...") at the first byte that is not text.
void checkText(std::string_view text, const std::string& name);

enum class NumberParse {
  ok,
  not_decimal,   ///< not of the decimal form above
  out_of_range,  ///< decimal, but beyond a double (or a long long)
};

/// The whole of `s` as a finite double.
[[nodiscard]] NumberParse parseDecimal(std::string_view s, double& value);
/// The whole of `s` as a decimal integer ([+-] digits, no leading zeros).
[[nodiscard]] NumberParse parseInteger(std::string_view s, long long& value);

/// The message for a value that parseDecimal/parseInteger did not take (the value quoted, cut):
/// "must be a finite number" for nan/inf spellings, "must be a decimal number (...)" for hexadecimal,
/// octal, binary, leading zeros or digit separators, "number out of range", else "expected a number".
[[nodiscard]] std::string numberMessage(std::string_view s, NumberParse why, bool integer);

}  // namespace ibis::io
