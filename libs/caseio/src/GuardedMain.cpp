#include "dem/caseio/GuardedMain.hpp"

#include "dem/caseio/InputError.hpp"

#include <algorithm>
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

}  // namespace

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
    } catch (std::exception const& e) {
        std::cout.flush();
        errors << application << ": fatal: " << oneLine(e.what()) << std::endl;
        return exitFatalError;
    } catch (...) {
        std::cout.flush();
        errors << application << ": fatal: unknown exception" << std::endl;
        return exitFatalError;
    }
}

}  // namespace dem::caseio
