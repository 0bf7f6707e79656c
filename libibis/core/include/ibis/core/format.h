#pragma once
/// Number formatting, in one place: every table, CSV and YAML ibis writes goes through these, so
/// the same value is always written the same way. printf semantics ("%.*g", "%.*f"), which do not
/// depend on the locale or on stream state.
#include <cstddef>
#include <string>
#include <string_view>

namespace ibis::format {

/// "%.<digits>g" (digits = 6 is what `std::ostream << double` writes). NaN "nan", +-inf "inf"/"-inf".
[[nodiscard]] std::string general(double v, int significant_digits = 6);
/// "%.<decimals>f" ("%+.<decimals>f" with plus_sign); NaN and infinities as general().
[[nodiscard]] std::string fixed(double v, int decimals, bool plus_sign = false);
/// The shortest decimal that reads back as exactly `v` ("0.6", not "0.59999999999999998").
[[nodiscard]] std::string roundTrip(double v);
/// The shortest decimal d such that to_internal(d) reads back as exactly `v`, for values kept in
/// one unit and written in another (radians kept, degrees written: "5", not "5.0000000000000009").
[[nodiscard]] std::string roundTripVia(double v, double (*from_internal)(double), double (*to_internal)(double));
/// "%.17g": every bit, as older provenance files have it.
[[nodiscard]] std::string exact(double v);
/// Decodes the UTF-8 character at s[i]: its length in bytes (1 to 4) and code point, or 0 when
/// the bytes there are not valid UTF-8 (overlong, surrogate, truncated, beyond U+10FFFF).
[[nodiscard]] std::size_t utf8Char(std::string_view s, std::size_t i, char32_t& code_point);
/// Whether a code point is printable text: not a C0 or C1 control character, DEL, U+FFFE or U+FFFF
/// (YAML's printable set, without tab and line breaks).
[[nodiscard]] bool printableCodePoint(char32_t c);
/// `s` made safe to print on one line: printable ASCII and valid UTF-8 stay, every other byte
/// (NUL, control characters, line breaks, invalid UTF-8) becomes \xNN; longer than max_bytes, it
/// is cut at a character boundary and ends in "... (N more bytes)".
[[nodiscard]] std::string printable(std::string_view s, std::size_t max_bytes = 1000);
/// A value echoed from a user file in a message: printable(), at most max_bytes, in single quotes.
[[nodiscard]] std::string quoted(std::string_view s, std::size_t max_bytes = 80);
/// A signed percentage of a ratio: percent(0.015, 1) = "+1.5%".
[[nodiscard]] std::string percent(double ratio, int decimals = 1);

}  // namespace ibis::format
