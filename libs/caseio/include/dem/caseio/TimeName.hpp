#pragma once
/// \file TimeName.hpp
/// The names of time folders (docs/user/case-format.md, "Time folders"): a folder is named by its time
/// value as OpenFOAM's "general" format writes it: 0, 0.01, 0.25, 1e-05, 1.5, 100.

#include <optional>
#include <string>
#include <string_view>

namespace dem::caseio {

/// The folder name of time `t`: printf's %g with `precision` significant digits (6, as OpenFOAM's
/// default timePrecision), so 0.1 + 0.2 is "0.3", 1e-5 is "1e-05" and 100 is "100". -0 is "0".
/// Throws std::invalid_argument for a non-finite `t` or a precision outside [1, 17].
std::string timeName(double t, int precision = 6);

/// The time a folder name stands for, if the whole name is a number ("0", "0.01", "1e-05",
/// "-0.5"); nullopt for anything else ("constant", "0.orig", ".0.01.tmp.42", "1e999").
std::optional<double> parseTimeName(std::string_view name);

}  // namespace dem::caseio
