#pragma once
/// \file NumberText.hpp
/// Numbers as text that reads back exactly (messages and .pvd time steps).

#include <charconv>
#include <string>

namespace dem::vtkio::detail {

/// The shortest decimal form of x that parses back to the same double ("0.01", "1e-05", "nan").
inline std::string shortestText(double x) {
    char buffer[64];
    auto const result = std::to_chars(buffer, buffer + sizeof buffer, x);
    return std::string(buffer, result.ptr);
}

}  // namespace dem::vtkio::detail
