#pragma once
/// \file NumberFormat.hpp
/// A number for a message or a report line, printf-formatted ("%.4g" by default: 0.0524, 1.39e+04).

#include <cstdio>
#include <string>

namespace dem::caseio {

inline std::string formatNumber(double value, char const* format = "%.4g")
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, value);
    return buffer;
}

}  // namespace dem::caseio
