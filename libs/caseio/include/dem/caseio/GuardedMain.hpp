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
#include <system_error>

namespace dem::caseio {

/// Exit status for anything the user can fix in the case or its environment: bad input (an
/// InputError), and a file system that refuses (a read-only case, no permission, a full disk, a
/// file where a folder goes or a folder where a file goes).
inline constexpr int exitInputError = 1;
/// Exit status for a bug: any other exception.
inline constexpr int exitFatalError = 2;
/// Exit status for a numerical failure (wetFlowSolver: a run that became unstable).
inline constexpr int exitNumericalFailure = 3;

/// Whether a failed system call's error is the environment's (a permission, a full disk, a name
/// in the way), which the user can fix, rather than a bug.
bool isEnvironmentError(std::error_code const& code);

/// Runs `body` and returns its result. An InputError, or a std::system_error (a filesystem_error
/// included) of the environment (isEnvironmentError), is printed to `errors` as
/// "<application>: error: <message>" on one line and gives exitInputError; any other exception
/// is printed as "<application>: fatal: internal error: <what>" and gives exitFatalError.
int guardedMain(std::string const& application, std::function<int()> body);
int guardedMain(std::string const& application, std::function<int()> body, std::ostream& errors);

}  // namespace dem::caseio
