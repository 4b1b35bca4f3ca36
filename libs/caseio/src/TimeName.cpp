#include "dem/caseio/TimeName.hpp"

#include "NumberText.hpp"

#include <cmath>
#include <stdexcept>

namespace dem::caseio {

std::string timeName(double t, int precision)
{
    if (!std::isfinite(t)) {
        throw std::invalid_argument("timeName: the time " + std::to_string(t) + " is not finite");
    }
    if (precision < 1 || precision > 17) {
        throw std::invalid_argument("timeName: precision " + std::to_string(precision) +
                                    " is outside [1, 17]");
    }
    std::string name = detail::generalText(t, precision);
    return name == "-0" ? "0" : name;
}

std::optional<double> parseTimeName(std::string_view name)
{
    // Only the forms %g writes: no leading '+', no leading '.', nothing but the number.
    if (name.empty() || name.front() == '+' || name.front() == '.') {
        return std::nullopt;
    }
    detail::ParsedReal const parsed = detail::parseReal(name);
    if (parsed.status != detail::NumberStatus::ok) {
        return std::nullopt;
    }
    return parsed.value;
}

}  // namespace dem::caseio
