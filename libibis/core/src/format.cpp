#include "ibis/core/format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ibis::format {
namespace {

bool special(double v, std::string& out) {
  if (std::isnan(v)) return out = "nan", true;
  if (std::isinf(v)) return out = v > 0 ? "inf" : "-inf", true;
  return false;
}

std::string printf1(const char* f, int p, double v) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, p, v);
  return buf;
}

}  // namespace

std::string general(double v, int significant_digits) {
  std::string s;
  if (special(v, s)) return s;
  return printf1("%.*g", significant_digits, v);
}

std::string fixed(double v, int decimals, bool plus_sign) {
  std::string s;
  if (special(v, s)) return s;
  return printf1(plus_sign ? "%+.*f" : "%.*f", decimals, v);
}

std::string roundTrip(double v) {
  std::string s;
  if (special(v, s)) return s;
  for (int p = 1; p <= 17; ++p) {
    s = printf1("%.*g", p, v);
    if (std::strtod(s.c_str(), nullptr) == v) return s;
  }
  return s;
}

std::string roundTripVia(double v, double (*from_internal)(double), double (*to_internal)(double)) {
  std::string s;
  if (special(v, s)) return s;
  const double shown = from_internal(v);
  for (int p = 1; p <= 17; ++p) {
    s = printf1("%.*g", p, shown);
    if (to_internal(std::strtod(s.c_str(), nullptr)) == v) return s;
  }
  return roundTrip(shown);
}

std::string exact(double v) {
  std::string s;
  if (special(v, s)) return s;
  return printf1("%.*g", 17, v);
}

std::size_t utf8Char(std::string_view s, std::size_t i, char32_t& code_point) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return code_point = b0, 1;
  std::size_t n = 0;
  char32_t cp = 0, min = 0;
  if ((b0 & 0xE0) == 0xC0) n = 2, cp = b0 & 0x1F, min = 0x80;
  else if ((b0 & 0xF0) == 0xE0) n = 3, cp = b0 & 0x0F, min = 0x800;
  else if ((b0 & 0xF8) == 0xF0) n = 4, cp = b0 & 0x07, min = 0x10000;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  code_point = cp;
  return n;
}

bool printableCodePoint(char32_t c) {
  return (c >= 0x20 && c < 0x7F) || (c >= 0xA0 && c != 0xFFFE && c != 0xFFFF);
}

std::string printable(std::string_view s, std::size_t max_bytes) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  std::size_t i = 0;
  while (i < s.size() && out.size() < max_bytes) {
    char32_t cp = 0;
    const std::size_t n = utf8Char(s, i, cp);
    if (n > 0 && printableCodePoint(cp)) {
      out.append(s.substr(i, n));
      i += n;
      continue;
    }
    const auto b = static_cast<unsigned char>(s[i++]);
    out += "\\x";
    out += kHex[b >> 4];
    out += kHex[b & 15];
  }
  if (i < s.size()) out += "... (" + std::to_string(s.size() - i) + " more bytes)";
  return out;
}

std::string quoted(std::string_view s, std::size_t max_bytes) { return "'" + printable(s, max_bytes) + "'"; }

std::string percent(double ratio, int decimals) {
  std::string s;
  if (special(ratio, s)) return s;
  return printf1("%+.*f", decimals, 100.0 * ratio) + "%";
}

}  // namespace ibis::format
