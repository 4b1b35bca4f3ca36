#include "dem/caseio/Range.hpp"

#include "NumberText.hpp"

#include <cmath>

namespace dem::caseio {

bool Range::contains(double value) const
{
    bool const aboveMin = minIncluded ? value >= min : value > min;
    bool const belowMax = maxIncluded ? value <= max : value < max;
    return aboveMin && belowMax;
}

bool Range::isUnbounded() const
{
    return std::isinf(min) && min < 0 && std::isinf(max) && max > 0;
}

std::string Range::describe() const
{
    bool const hasMin = std::isfinite(min);
    bool const hasMax = std::isfinite(max);
    if (hasMin && hasMax) {
        return std::string("in ") + (minIncluded ? "[" : "(") + detail::shortestText(min) + ", " +
               detail::shortestText(max) + (maxIncluded ? "]" : ")");
    }
    if (hasMin) {
        return std::string(minIncluded ? ">= " : "> ") + detail::shortestText(min);
    }
    if (hasMax) {
        return std::string(maxIncluded ? "<= " : "< ") + detail::shortestText(max);
    }
    return "any number";
}

}  // namespace dem::caseio
