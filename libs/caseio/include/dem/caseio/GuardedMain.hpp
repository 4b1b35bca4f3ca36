#pragma once
/// \file GuardedMain.hpp
/// The body of every application's main(): bad input ends with one clear line and a non-zero
/// exit status, never with an uncaught exception (docs/user/case-format.md, "Command line").
///
///     int main(int argc, char** argv)
///     {
///         return dem::caseio::guardedMain("forcePdf", [&] { return run(argc, argv); });
///     }

#include <functional>
#include <iosfwd>
#include <string>

namespace dem::caseio {

/// Exit status for bad input (an InputError).
inline constexpr int exitInputError = 1;
/// Exit status for any other failure (a numerical failure, a full disk, a bug).
inline constexpr int exitFatalError = 2;

/// Runs `body` and returns its result. An InputError is printed to `errors` as
/// "<application>: error: <message>" on one line and gives exitInputError; any other exception
/// is printed as "<application>: fatal: <what>" and gives exitFatalError.
int guardedMain(std::string const& application, std::function<int()> body);
int guardedMain(std::string const& application, std::function<int()> body, std::ostream& errors);

}  // namespace dem::caseio
