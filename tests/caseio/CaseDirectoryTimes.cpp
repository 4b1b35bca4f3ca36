// A case directory: its dictionaries, its time folders listed and selected, postProcessing/.
// Unless a comment says otherwise, each expected value is the one written in the test's own
// input (dictionary text, folder names, arguments) a few lines above it.

#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/InputError.hpp"

#include "ScratchDirectory.hpp"

#include <gtest/gtest.h>

namespace dem::caseio {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names(std::vector<TimeFolder> const& folders)
{
    std::vector<std::string> out;
    for (TimeFolder const& folder : folders) {
        out.push_back(folder.name);
    }
    return out;
}

template <typename Function>
std::string errorOf(Function run)
{
    try {
        run();
    } catch (InputError const& e) {
        return e.what();
    }
    return "";
}

TEST(CaseDirectory, RootMustBeAnExistingFolder)
{
    test::ScratchDirectory scratch;
    fs::path const missing = scratch.path() / "noSuchCase";
    EXPECT_EQ(errorOf([&] { CaseDirectory{missing}; })
                  .rfind("case '" + missing.string() + "' is not a directory", 0),
              0u);
    test::writeText(scratch.path() / "aFile", "x");
    EXPECT_EQ(errorOf([&] { CaseDirectory{scratch.path() / "aFile"}; })
                  .rfind("case '" + (scratch.path() / "aFile").string() + "' is not a directory", 0),
              0u);
    EXPECT_NO_THROW(CaseDirectory{scratch.path()});
}

TEST(CaseDirectory, ListsTimeFoldersNumericallyIgnoringEverythingElse)
{
    test::ScratchDirectory scratch;
    for (char const* folder : {"10", "0", "1", "0.5", "1e-05", "constant", "system", "0.orig",
                               "postProcessing", ".0.2.tmp.123", ".0.3", "abc"}) {
        fs::create_directory(scratch.path() / folder);
    }
    test::writeText(scratch.path() / "2", "a file named like a time is not a time folder");
    CaseDirectory const scene(scratch.path());
    std::vector<TimeFolder> const times = scene.times();
    // Numerically, not as text (as text "10" would come before "1e-05" and "5").
    EXPECT_EQ(names(times), (std::vector<std::string>{"0", "1e-05", "0.5", "1", "10"}));
    EXPECT_EQ(times[1].value, 1e-5);
    EXPECT_EQ(times[4].path, scratch.path() / "10");
    ASSERT_TRUE(scene.latestTime().has_value());
    EXPECT_EQ(scene.latestTime()->name, "10");
    EXPECT_EQ(names(scene.select(TimeSelection::parse("0.5:"))),
              (std::vector<std::string>{"0.5", "1", "10"}));
    EXPECT_EQ(names(scene.select(TimeSelection::latest())), std::vector<std::string>{"10"});
    EXPECT_EQ(names(scene.select(TimeSelection::parse("0,1"))),
              (std::vector<std::string>{"0", "1"}));
    EXPECT_EQ(errorOf([&] { scene.select(TimeSelection::parse("0.15")); }),
              "-time '0.15': no time folder 0.15; available: 0, 1e-05, 0.5, 1, 10");
}

TEST(CaseDirectory, EmptyCaseHasNoLatestTime)
{
    test::ScratchDirectory scratch;
    CaseDirectory const scene(scratch.path());
    EXPECT_TRUE(scene.times().empty());
    EXPECT_FALSE(scene.latestTime().has_value());
    EXPECT_THROW(scene.select(TimeSelection()), InputError);
}

TEST(CaseDirectory, TimePathsUseTimeNames)
{
    test::ScratchDirectory scratch;
    CaseDirectory const scene(scratch.path());
    EXPECT_EQ(scene.timePath(0.01), scratch.path() / "0.01");
    EXPECT_EQ(scene.timePath(1e-5), scratch.path() / "1e-05");
    EXPECT_EQ(scene.timePath(0.1 + 0.2), scratch.path() / "0.3");
    EXPECT_EQ(scene.timePath(0.123456789, 9), scratch.path() / "0.123456789");
}

TEST(CaseDirectory, ReadsDictionariesWithCaseRelativeNames)
{
    test::ScratchDirectory scratch;
    test::writeText(scratch.path() / "system" / "controlDict", "endTime 0.5;\ndeltaT abc;\n");
    test::writeText(scratch.path() / "constant" / "gravity", "g 9.81;\ninclination 25;\n");
    CaseDirectory const scene(scratch.path());
    EXPECT_EQ(scene.systemDir(), scratch.path() / "system");
    EXPECT_EQ(scene.constantDir(), scratch.path() / "constant");
    EXPECT_TRUE(scene.hasSystemDict("controlDict"));
    EXPECT_FALSE(scene.hasSystemDict("forcePdfDict"));
    EXPECT_TRUE(scene.hasConstantDict("gravity"));
    EXPECT_FALSE(scene.hasConstantDict("domain"));

    Dictionary const control = scene.systemDict("controlDict");
    EXPECT_EQ(control.name(), "system/controlDict");
    EXPECT_EQ(control.scalar("endTime"), 0.5);
    EXPECT_EQ(errorOf([&] { control.scalar("deltaT"); }),
              "system/controlDict:2: expected a number for 'deltaT', found 'abc'");
    EXPECT_EQ(scene.constantDict("gravity").scalar("inclination", Range::closedOpen(0, 90)), 25.0);
    EXPECT_EQ(errorOf([&] { scene.constantDict("domain"); }).rfind("constant/domain: cannot read file", 0),
              0u);
}

TEST(CaseDirectory, PostProcessingFoldersAreCreated)
{
    test::ScratchDirectory scratch;
    CaseDirectory const scene(scratch.path());
    fs::path const profile = scene.postProcessingDir("layerProfile", "0.5");
    EXPECT_EQ(profile, scratch.path() / "postProcessing" / "layerProfile" / "0.5");
    EXPECT_TRUE(fs::is_directory(profile));
    fs::path const energy = scene.postProcessingDir("energy", "");
    EXPECT_EQ(energy, scratch.path() / "postProcessing" / "energy");
    EXPECT_TRUE(fs::is_directory(energy));
    EXPECT_EQ(scene.postProcessingDir("layerProfile", "0.5"), profile);  // again: no error
}

}  // namespace
}  // namespace dem::caseio
