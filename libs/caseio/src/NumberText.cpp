#include "NumberText.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace dem::caseio::detail {

namespace {

/// True if `text` only holds the characters a decimal number may hold; rules out "inf", "nan"
/// and "0x1p3", which std::from_chars would otherwise accept.
bool hasOnlyDecimalCharacters(std::string_view text)
{
    for (char c : text) {
        bool const digit = c >= '0' && c <= '9';
        if (!digit && c != '.' && c != '-' && c != '+' && c != 'e' && c != 'E') {
            return false;
        }
    }
    return true;
}

bool hasDigit(std::string_view text)
{
    for (char c : text) {
        if (c >= '0' && c <= '9') {
            return true;
        }
    }
    return false;
}

/// Drops one leading '+' (std::from_chars does not accept it), but not "+-3" or "++3".
std::string_view withoutPlusSign(std::string_view text)
{
    if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
        text.remove_prefix(1);
    }
    return text;
}

}  // namespace

ParsedReal parseReal(std::string_view text)
{
    text = withoutPlusSign(text);
    if (text.empty() || !hasOnlyDecimalCharacters(text) || !hasDigit(text)) {
        return {};
    }
    double value = 0.0;
    char const* const end = text.data() + text.size();
    auto const [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
    if (ptr != end) {
        return {};
    }
    if (ec == std::errc::result_out_of_range) {
        return {NumberStatus::outOfRange, 0.0};
    }
    if (ec != std::errc() || !std::isfinite(value)) {
        return {};
    }
    return {NumberStatus::ok, value};
}

ParsedInteger parseInteger(std::string_view text)
{
    std::string_view const digits = withoutPlusSign(text);
    std::int64_t value = 0;
    char const* const end = digits.data() + digits.size();
    auto const [ptr, ec] = std::from_chars(digits.data(), end, value);
    if (ptr == end && !digits.empty()) {
        if (ec == std::errc::result_out_of_range) {
            return {NumberStatus::outOfRange, 0};
        }
        if (ec == std::errc()) {
            return {NumberStatus::ok, value};
        }
    }
    ParsedReal const real = parseReal(text);
    if (real.status != NumberStatus::ok) {
        return {real.status, 0};
    }
    if (real.value != std::trunc(real.value)) {
        return {NumberStatus::notAnInteger, 0};
    }
    // 2^63 is exactly representable; the int64 range is [-2^63, 2^63).
    constexpr double twoToThe63 = 9223372036854775808.0;
    if (real.value < -twoToThe63 || real.value >= twoToThe63) {
        return {NumberStatus::outOfRange, 0};
    }
    return {NumberStatus::ok, static_cast<std::int64_t>(real.value)};
}

std::string shortestText(double value)
{
    if (!std::isfinite(value)) {
        throw std::invalid_argument("cannot write the non-finite number " + std::to_string(value));
    }
    char buffer[64];
    auto const [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    if (ec != std::errc()) {
        throw std::logic_error("std::to_chars failed on a finite double");
    }
    return std::string(buffer, ptr);
}

std::string generalText(double value, int precision)
{
    char buffer[64];
    int const n = std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (n < 0 || static_cast<std::size_t>(n) >= sizeof buffer) {
        throw std::logic_error("snprintf failed to format a number");
    }
    return std::string(buffer, static_cast<std::size_t>(n));
}

}  // namespace dem::caseio::detail
