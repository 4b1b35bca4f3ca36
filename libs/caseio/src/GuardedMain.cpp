#include "dem/caseio/GuardedMain.hpp"

#include "dem/caseio/InputError.hpp"

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <string_view>
#include <exception>
#include <iostream>

namespace dem::caseio {

namespace {

/// `message` on one line: line breaks become spaces.
std::string oneLine(std::string message)
{
    std::replace(message.begin(), message.end(), '\n', ' ');
    std::replace(message.begin(), message.end(), '\r', ' ');
    return message;
}

/// A filesystem_error's message led by the path it concerns: "<path>: <reason> (cannot <what>)"
/// instead of "filesystem error: cannot <what>: <reason> [<path>]".
std::string environmentMessage(std::system_error const& e)
{
    auto const* fsError = dynamic_cast<std::filesystem::filesystem_error const*>(&e);
    if (!fsError || fsError->path1().empty()) return e.what();
    std::string what = e.what();
    constexpr std::string_view prefix = "filesystem error: ";
    if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
    if (std::size_t const bracket = what.find(" ["); bracket != std::string::npos) what.erase(bracket);
    std::string const reason = e.code().message();
    if (std::size_t const at = what.rfind(": " + reason); at != std::string::npos) what.erase(at);
    std::string message = fsError->path1().string() + ": " + reason + " (" + what;
    if (!fsError->path2().empty()) message += " to " + fsError->path2().string();
    return message + ")";
}

}  // namespace

bool isEnvironmentError(std::error_code const& code)
{
    if (code.category() != std::generic_category() && code.category() != std::system_category()) return false;
    switch (code.value()) {
        case EACCES: case EPERM: case EROFS: case ENOSPC: case EDQUOT: case EEXIST: case ENOTDIR: case EISDIR:
        case ENAMETOOLONG: case ENOENT: case ELOOP: case EMFILE: case ENFILE: case EFBIG: case EBUSY: case ETXTBSY:
        case EXDEV: case EIO: case ENOTEMPTY: case EMLINK:
            return true;
        default:
            return false;
    }
}

int guardedMain(std::string const& application, std::function<int()> body)
{
    return guardedMain(application, std::move(body), std::cerr);
}

int guardedMain(std::string const& application, std::function<int()> body, std::ostream& errors)
{
    try {
        return body();
    } catch (InputError const& e) {
        std::cout.flush();
        errors << application << ": error: " << oneLine(e.what()) << std::endl;
        return exitInputError;
    } catch (std::system_error const& e) {
        std::cout.flush();
        if (isEnvironmentError(e.code())) {
            errors << application << ": error: " << oneLine(environmentMessage(e)) << std::endl;
            return exitInputError;
        }
        errors << application << ": fatal: internal error: " << oneLine(e.what()) << std::endl;
        return exitFatalError;
    } catch (std::exception const& e) {
        std::cout.flush();
        errors << application << ": fatal: internal error: " << oneLine(e.what()) << std::endl;
        return exitFatalError;
    } catch (...) {
        std::cout.flush();
        errors << application << ": fatal: unknown exception" << std::endl;
        return exitFatalError;
    }
}

}  // namespace dem::caseio
