// Plain-text tables of the post-processing outputs (docs/user/case-format.md, "Post-processing outputs").
// Unless a comment says otherwise, each expected value is the one written in the test's own
// input (dictionary text, folder names, arguments) a few lines above it.

#include "dem/caseio/InputError.hpp"
#include "dem/caseio/Table.hpp"

#include "ScratchDirectory.hpp"

#include <gtest/gtest.h>

namespace dem::caseio {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> const energyColumns = {"time", "kineticEnergy", "normalizedKE",
                                                "contacts", "bridges"};

TEST(Table, WritesHeaderAndRowsAtTenDigits)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "profile.dat";
    writeTable(file, {"z", "phi"}, {{0.0, 0.6}, {1.0 / 3.0, 1e-12}, {2.5, -4.0}});
    // %.10g: 1/3 is 0.3333333333, 1e-12 is 1e-12.
    EXPECT_EQ(test::readText(file), "# z phi\n0 0.6\n0.3333333333 1e-12\n2.5 -4\n");
    EXPECT_THROW(writeTable(file, {"z", "phi"}, {{1.0}}), std::invalid_argument);
    EXPECT_EQ(test::readText(file), "# z phi\n0 0.6\n0.3333333333 1e-12\n2.5 -4\n");  // untouched
}

TEST(TableAppender, WritesTheHeaderOnceAndAppendsAcrossRuns)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "postProcessing" / "energy" / "energy.dat";
    {
        TableAppender energy(file, energyColumns);
        energy.append({0.0, 1.5e-3, 0.25, 120, 30});
        // Flushed at once: readable while the run goes on.
        EXPECT_EQ(test::readText(file),
                  "# time kineticEnergy normalizedKE contacts bridges\n0 0.0015 0.25 120 30\n");
    }
    {
        TableAppender energy(file, energyColumns);  // a restarted run
        energy.append({0.01, 2e-3, 0.3, 118, 29});
    }
    EXPECT_EQ(test::readText(file),
              "# time kineticEnergy normalizedKE contacts bridges\n"
              "0 0.0015 0.25 120 30\n"
              "0.01 0.002 0.3 118 29\n");
}

TEST(TableAppender, EmptyFileGetsTheHeader)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "energy.dat";
    test::writeText(file, "");
    TableAppender energy(file, {"time", "e"});
    energy.append({1, 2});
    EXPECT_EQ(test::readText(file), "# time e\n1 2\n");
    EXPECT_THROW(energy.append({1}), std::invalid_argument);
}

TEST(TableAppender, AnotherHeaderIsAnInputError)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "energy.dat";
    test::writeText(file, "# time somethingElse\n0 1\n");
    EXPECT_THROW(TableAppender(file, {"time", "e"}), InputError);
}

TEST(TableAppender, RestartDiscardsRowsBeyondTheRestartTime)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "energy.dat";
    {
        TableAppender energy(file, {"time", "e"});
        for (int step = 0; step <= 4; ++step) {
            energy.append({0.1 * step, static_cast<double>(step)});
        }
    }
    TableAppender energy(file, {"time", "e"});
    energy.discardRowsAfter(0.2);  // restart from time folder 0.2: rows 0.3 and 0.4 go
    energy.append({0.3, 30});
    EXPECT_EQ(test::readText(file), "# time e\n0 0\n0.1 1\n0.2 2\n0.3 30\n");
}

TEST(TableAppender, AnUnfinishedLastRowOfAKilledRunIsDropped)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "energy.dat";
    test::writeText(file, "# time e\n0 1\n0.01 2\n0.02 3.1");  // killed while writing "0.02 3.14"
    TableAppender energy(file, {"time", "e"});
    energy.append({0.02, 3.14});
    EXPECT_EQ(test::readText(file), "# time e\n0 1\n0.01 2\n0.02 3.14\n");
}

TEST(TableAppender, AnUnfinishedHeaderIsRewritten)
{
    test::ScratchDirectory scratch;
    fs::path const file = scratch.path() / "energy.dat";
    test::writeText(file, "# time");  // killed while writing the header "# time e"
    TableAppender energy(file, {"time", "e"});
    energy.append({0, 1});
    EXPECT_EQ(test::readText(file), "# time e\n0 1\n");
}

}  // namespace
}  // namespace dem::caseio
