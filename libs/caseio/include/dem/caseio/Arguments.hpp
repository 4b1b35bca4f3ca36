#pragma once
/// \file Arguments.hpp
/// The command line shared by the five applications (docs/user/case-format.md, "Command line"), on
/// Boost.Program_options with OpenFOAM's single-dash long options:
///
///     -case DIR      the case folder (default: the current folder)
///     -help          usage, purpose and every option, then exit (--help works too)
///     -time LIST     post-processing only: values and ranges, "0.1,0.2:0.5"
///     -latestTime    post-processing only: the latest time folder
///
/// An application adds its own options before parsing:
///
///     CommandLine commandLine({"baseGlue", "Glues a rough base and settles the grains"});
///     commandLine.options().add_options()("overwrite", "replace an existing 0/ folder");
///     if (!commandLine.parse(argc, argv, std::cout)) return 0;   // -help was printed
///     CaseDirectory scene(commandLine.caseDir());

#include "dem/caseio/TimeSelection.hpp"

#include <boost/program_options.hpp>

#include <filesystem>
#include <iosfwd>
#include <string>

namespace dem::caseio {

/// What -help says about an application, and whether it takes -time / -latestTime.
struct ApplicationInfo {
    std::string name;     ///< "layerProfile"
    std::string purpose;  ///< one sentence: "Computes depth profiles of ..."
    bool timeSelection = false;  ///< offers -time and -latestTime (the post-processing apps)
    /// The one argument that is not an option, as the usage line names it ("FILE"); empty: none
    /// is taken (any is refused).
    std::string positional = {};
    /// What that argument is, for -help and for the message when it is missing.
    std::string positionalMeaning = {};
};

class CommandLine {
public:
    explicit CommandLine(ApplicationInfo info);

    /// The application's own options; add to them before parse(). Give long names only: they
    /// are written with one dash ("overwrite" is `-overwrite`).
    boost::program_options::options_description& options() { return own_; }

    /// Parses the arguments. Returns false if -help was given (the help is then printed to
    /// `out`), true otherwise. InputError for an unknown option, a missing or extra value, or
    /// an unexpected argument, naming it and pointing to -help.
    bool parse(int argc, char const* const* argv, std::ostream& out);

    /// Prints the usage line, the purpose and every option with its description.
    void printHelp(std::ostream& out) const;

    /// -case DIR, or the current folder (".").
    std::filesystem::path caseDir() const;

    /// -time and -latestTime; everything when neither was given (or the application offers
    /// neither). InputError for a malformed -time list.
    TimeSelection timeSelection() const;

    /// The argument named by ApplicationInfo::positional (parse() refuses a command line without it).
    std::string const& positional() const { return positional_; }

    /// True if option `name` (long name, without the dash) was given on the command line.
    bool has(std::string const& name) const;

    /// Every parsed value, for the application's own options.
    boost::program_options::variables_map const& values() const { return values_; }

    ApplicationInfo const& info() const { return info_; }

private:
    ApplicationInfo info_;
    boost::program_options::options_description common_;
    boost::program_options::options_description own_;
    boost::program_options::variables_map values_;
    std::string positional_;
};

}  // namespace dem::caseio
