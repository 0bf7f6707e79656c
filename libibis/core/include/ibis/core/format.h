#pragma once
/// Number formatting, in one place: every table, CSV and YAML ibis writes goes through these, so
/// the same value is always written the same way. printf semantics ("%.*g", "%.*f"), which do not
/// depend on the locale or on stream state.
#include <string>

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
/// A signed percentage of a ratio: percent(0.015, 1) = "+1.5%".
[[nodiscard]] std::string percent(double ratio, int decimals = 1);

}  // namespace ibis::format
