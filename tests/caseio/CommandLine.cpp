// The command line of the five applications (docs/user/case-format.md, "Command line") and guardedMain's
// exit statuses.
// Unless a comment says otherwise, each expected value is the one written in the test's own
// input (dictionary text, folder names, arguments) a few lines above it.

#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/caseio/InputError.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace dem::caseio {
namespace {

namespace po = boost::program_options;

ApplicationInfo const layerProfile{"layerProfile", "Computes depth profiles of a flowing layer.",
                                   true};
ApplicationInfo const baseGlue{"baseGlue", "Glues a rough base and settles the grains.", false};

/// Parses `arguments` (after the program name) for `info`; returns whether to go on.
bool parse(CommandLine& commandLine, std::vector<char const*> arguments, std::ostream& out)
{
    arguments.insert(arguments.begin(), commandLine.info().name.c_str());
    return commandLine.parse(static_cast<int>(arguments.size()), arguments.data(), out);
}

std::string errorOf(ApplicationInfo const& info, std::vector<char const*> arguments)
{
    CommandLine commandLine(info);
    std::ostringstream out;
    try {
        parse(commandLine, std::move(arguments), out);
    } catch (InputError const& e) {
        return e.what();
    }
    return "";
}

TEST(CommandLine, Defaults)
{
    CommandLine commandLine(layerProfile);
    std::ostringstream out;
    EXPECT_TRUE(parse(commandLine, {}, out));
    EXPECT_EQ(out.str(), "");
    EXPECT_EQ(commandLine.caseDir(), std::filesystem::path("."));
    EXPECT_TRUE(commandLine.timeSelection().selectsAll());
    EXPECT_FALSE(commandLine.has("case"));
    EXPECT_FALSE(commandLine.has("latestTime"));
    EXPECT_FALSE(commandLine.has("help"));
}

TEST(CommandLine, CaseTimeAndLatestTimeWithOneDash)
{
    CommandLine commandLine(layerProfile);
    std::ostringstream out;
    EXPECT_TRUE(parse(commandLine, {"-case", "tutorials/wetFlow", "-time", "0.1,0.2:0.5", "-latestTime"}, out));
    EXPECT_EQ(commandLine.caseDir(), std::filesystem::path("tutorials/wetFlow"));
    EXPECT_TRUE(commandLine.has("case"));
    TimeSelection const selection = commandLine.timeSelection();
    EXPECT_EQ(selection.text(), "0.1,0.2:0.5");
    EXPECT_TRUE(selection.selectsLatestTime());
}

TEST(CommandLine, LatestTimeAlone)
{
    CommandLine commandLine(layerProfile);
    std::ostringstream out;
    EXPECT_TRUE(parse(commandLine, {"-latestTime"}, out));
    EXPECT_TRUE(commandLine.has("latestTime"));
    EXPECT_TRUE(commandLine.timeSelection().selectsLatestTime());
    EXPECT_TRUE(commandLine.timeSelection().text().empty());
}

TEST(CommandLine, ApplicationOptions)
{
    CommandLine commandLine(baseGlue);
    commandLine.options().add_options()
        ("overwrite", po::bool_switch(), "replace an existing 0/ folder")
        ("test", po::bool_switch(), "a short run for the test suite")
        ("seed", po::value<int>()->default_value(1), "random seed");
    std::ostringstream out;
    EXPECT_TRUE(parse(commandLine, {"-overwrite", "-seed", "7"}, out));
    EXPECT_TRUE(commandLine.has("overwrite"));
    EXPECT_FALSE(commandLine.has("test"));
    EXPECT_TRUE(commandLine.has("seed"));
    EXPECT_EQ(commandLine.values()["seed"].as<int>(), 7);
}

TEST(CommandLine, HelpPrintsUsagePurposeAndEveryOption)
{
    for (char const* help : {"-help", "--help"}) {
        CommandLine commandLine(layerProfile);
        commandLine.options().add_options()("overwrite", po::bool_switch(), "replace old output");
        std::ostringstream out;
        EXPECT_FALSE(parse(commandLine, {"-case", "x", help}, out)) << help;
        std::string const text = out.str();
        EXPECT_EQ(text.rfind("Usage: layerProfile [OPTIONS]\n", 0), 0u) << text;
        for (char const* expected : {"Computes depth profiles of a flowing layer.", "-case DIR",
                                     "the case folder", "-help", "-time LIST", "-latestTime",
                                     "-overwrite", "replace old output"}) {
            EXPECT_NE(text.find(expected), std::string::npos) << expected << " in\n" << text;
        }
        EXPECT_EQ(text.find("--"), std::string::npos) << "options are written with one dash";
    }
}

TEST(CommandLine, SolverHasNoTimeSelection)
{
    CommandLine commandLine(baseGlue);
    std::ostringstream out;
    EXPECT_FALSE(parse(commandLine, {"-help"}, out));
    EXPECT_EQ(out.str().find("-time"), std::string::npos);
    EXPECT_EQ(errorOf(baseGlue, {"-latestTime"}),
              "unknown option '-latestTime'; see 'baseGlue -help'");
}

TEST(CommandLine, ErrorsNameTheOptionAndPointToHelp)
{
    EXPECT_EQ(errorOf(layerProfile, {"-foo"}), "unknown option '-foo'; see 'layerProfile -help'");
    EXPECT_EQ(errorOf(layerProfile, {"-cas", "x"}),
              "unknown option '-cas'; did you mean '-case'?; see 'layerProfile -help'");
    EXPECT_EQ(errorOf(layerProfile, {"-lastestTime"}),
              "unknown option '-lastestTime'; did you mean '-latestTime'?; see 'layerProfile -help'");
    EXPECT_EQ(errorOf(layerProfile, {"-case"}),
              "option '-case' needs a value; see 'layerProfile -help'");
    EXPECT_EQ(errorOf(layerProfile, {"-time", "0.1", "-time", "0.2"}),
              "option '-time' is given twice; see 'layerProfile -help'");
    EXPECT_EQ(errorOf(layerProfile, {"-latestTime=yes"}),
              "option '-latestTime' takes no value; see 'layerProfile -help'");
    EXPECT_EQ(errorOf(layerProfile, {"myCase"}),
              "unexpected argument 'myCase': options start with '-'; see 'layerProfile -help'");
}

TEST(CommandLine, MalformedTimeListIsAnInputError)
{
    CommandLine commandLine(layerProfile);
    std::ostringstream out;
    EXPECT_TRUE(parse(commandLine, {"-time", "0.1,abc"}, out));
    EXPECT_THROW(commandLine.timeSelection(), InputError);
}

// ---- guardedMain --------------------------------------------------------------------------------

TEST(GuardedMain, ReturnsTheBodysStatus)
{
    std::ostringstream errors;
    EXPECT_EQ(guardedMain("forcePdf", [] { return 0; }, errors), 0);
    EXPECT_EQ(guardedMain("forcePdf", [] { return 5; }, errors), 5);
    EXPECT_EQ(errors.str(), "");
}

TEST(GuardedMain, InputErrorIsOneLineAndStatusOne)
{
    std::ostringstream errors;
    int const status = guardedMain("wetFlowSolver", []() -> int {
        throw InputError("system/controlDict: missing keyword 'endTime'");
    }, errors);
    EXPECT_EQ(status, 1);
    EXPECT_EQ(errors.str(), "wetFlowSolver: error: system/controlDict: missing keyword 'endTime'\n");
}

TEST(GuardedMain, OtherExceptionsAreFatalWithStatusTwo)
{
    std::ostringstream errors;
    int const status = guardedMain("wetFlowSolver", []() -> int {
        throw std::runtime_error("time step too large:\nparticles overlap");
    }, errors);
    EXPECT_EQ(status, 2);
    EXPECT_EQ(errors.str(), "wetFlowSolver: fatal: internal error: time step too large: particles overlap\n");
    EXPECT_EQ(guardedMain("x", []() -> int { throw 42; }, errors), 2);
}

TEST(GuardedMain, TheEnvironmentsRefusalsAreTheUsersToFixWithStatusOne)
{
    std::ostringstream errors;
    int const status = guardedMain("wetFlowSolver", []() -> int {
        throw std::filesystem::filesystem_error("cannot create directories", "case/postProcessing/energy",
                                                std::make_error_code(std::errc::not_a_directory));
    }, errors);
    EXPECT_EQ(status, 1);
    EXPECT_EQ(errors.str(), "wetFlowSolver: error: case/postProcessing/energy: Not a directory (cannot create directories)\n");
    std::ostringstream full;
    EXPECT_EQ(guardedMain("x", []() -> int {
        throw std::system_error(ENOSPC, std::generic_category(), "cannot write 'case/0.1/particles.vtp'");
    }, full), 1);
    EXPECT_NE(full.str().find("x: error: cannot write 'case/0.1/particles.vtp'"), std::string::npos) << full.str();
    // A bug's errno (an invalid argument) stays a bug.
    std::ostringstream bug;
    EXPECT_EQ(guardedMain("x", []() -> int { throw std::system_error(EINVAL, std::generic_category(), "x"); }, bug), 2);
    EXPECT_NE(bug.str().find("internal error"), std::string::npos);
}

}  // namespace
}  // namespace dem::caseio
