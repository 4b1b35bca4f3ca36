#pragma once
/// \file NumberText.hpp
/// Numbers as text, in both directions: strict parsing of a whole token ("1e6", "8e+05", "-3")
/// and writing doubles so that they read back bit for bit. Internal to dem_caseio.

#include <cstdint>
#include <string>
#include <string_view>

namespace dem::caseio::detail {

/// What became of an attempt to read a token as a number.
enum class NumberStatus {
    ok,            ///< the whole token is a finite number (for integers: an exact integer)
    notANumber,    ///< not a number at all ("abc", "1e", "0x10", "nan", "inf")
    notAnInteger,  ///< a number, but with a fractional part ("2.5")
    outOfRange,    ///< a number whose magnitude a double / int64 cannot hold ("1e999", "1e-400")
};

struct ParsedReal {
    NumberStatus status = NumberStatus::notANumber;
    double value = 0.0;
};

struct ParsedInteger {
    NumberStatus status = NumberStatus::notANumber;
    std::int64_t value = 0;
};

/// Reads the whole of `text` as a decimal floating-point number. Accepts an optional sign
/// (leading '+' included), digits, one '.', and an exponent; rejects hexadecimal, "inf", "nan"
/// and anything with trailing characters.
ParsedReal parseReal(std::string_view text);

/// Reads the whole of `text` as a 64-bit integer: plain digits ("42", "-3"), or a real number
/// with an exactly integral value ("1e6", "2.0"); "2.5" is notAnInteger.
ParsedInteger parseInteger(std::string_view text);

/// The shortest text that reads back (with parseReal) as exactly `value` ("0.1", "1e-300",
/// "0.3333333333333333", "5e-324"). `value` must be finite.
std::string shortestText(double value);

/// `value` as printf's %g writes it with `precision` significant digits ("0.01", "1e-05").
std::string generalText(double value, int precision);

}  // namespace dem::caseio::detail
