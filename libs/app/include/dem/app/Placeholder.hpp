#pragma once
/// \file Placeholder.hpp
/// The main of an application whose work is not written yet: it parses the common command line,
/// answers -help, and otherwise says plainly that it does nothing yet (exit status 4).

#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"

#include <iostream>
#include <string>

namespace dem::app {

inline constexpr int exitNotImplemented = 4;

inline int placeholderMain(int argc, char* argv[], caseio::ApplicationInfo info, std::string const& issue) {
    return caseio::guardedMain(info.name, [&] {
        caseio::CommandLine commandLine(info);
        if (!commandLine.parse(argc, argv, std::cout)) return 0;
        std::cerr << info.name << ": not implemented yet (" << issue << "); it does nothing to the case\n";
        return exitNotImplemented;
    });
}

}  // namespace dem::app
