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

std::string percent(double ratio, int decimals) {
  std::string s;
  if (special(ratio, s)) return s;
  return printf1("%+.*f", decimals, 100.0 * ratio) + "%";
}

}  // namespace ibis::format
