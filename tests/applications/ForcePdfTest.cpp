// forcePdf on hand-made cases, run as a user would run it (issue 5): the lateral contacts of a
// lattice (tests/post/LatticeCase.hpp) carry prescribed forces, different in the fluid-like shear
// zone and in the solid-like plug, so every bin of the contract's four PDFs is known by hand;
// the regions come from layerProfile's `regions` when it is there; bad input writes nothing.

#include "ApplicationTestSupport.hpp"
#include "LatticeCase.hpp"

#include "dem/caseio/Dictionary.hpp"
#include "dem/post/PlainTable.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

namespace {

namespace fs = std::filesystem;
using dem::caseio::Dictionary;
using dem::post::PlainTable;
using dem::post::readPlainTable;
using dem::test::LatticeCase;
using dem::test::readText;
using dem::test::runApplication;
using dem::test::TemporaryCase;
using dem::test::writeLatticeCase;

fs::path const forcePdfDir(fs::path const& root) { return root / "postProcessing" / "forcePdf"; }

double integral(PlainTable const& t) {
    double sum = 0.0;
    for (auto const& row : t.rows) sum += row[1] * (row[4] - row[3]);  // pdf (fUpper - fLower)
    return sum;
}

/// The row of the bin holding f.
std::vector<double> const& binOf(PlainTable const& t, double f) {
    for (auto const& row : t.rows) {
        if (row[3] <= f && f <= row[4]) return row;
    }
    throw std::runtime_error("no bin holds " + std::to_string(f));
}

// The lattice's pairs: 18 a layer; 6 layers in the shear zone (fluid-like), 14 in the plug.
constexpr double fluidPairs = 6 * LatticeCase::pairsPerLayer, solidPairs = 14 * LatticeCase::pairsPerLayer;

TEST(ForcePdf, WritesTheFourPdfsOfTheContractWithHandCountedBins) {
    TemporaryCase run("forcePdfContract");
    writeLatticeCase(run.path());
    auto const r = runApplication("forcePdf", "-case " + run.path().string() + " -latestTime");
    ASSERT_EQ(r.status, 0) << r.output;
    fs::path const folder = forcePdfDir(run.path()) / "0.2";
    std::map<std::string, PlainTable> pdf;
    for (char const* name : {"normalSolid", "normalFluid", "tangentialSolid", "tangentialFluid"}) {
        std::string const text = readText(folder / (std::string(name) + ".dat"));
        EXPECT_EQ(text.rfind("# f pdf", 0), 0u) << name;  // docs/user/case-format.md: columns `f pdf`
        pdf[name] = readPlainTable(folder / (std::string(name) + ".dat"), name);
        EXPECT_NEAR(integral(pdf[name]), 1.0, 1e-12) << name;
    }
    // system/forcePdfDict: 4 bins a sign over normalRange (-2 4): tensile bins of 0.5, compressive of 1.
    ASSERT_EQ(pdf["normalSolid"].rows.size(), 8u);
    EXPECT_DOUBLE_EQ(pdf["normalSolid"].rows.front()[3], -2.0);
    EXPECT_DOUBLE_EQ(pdf["normalSolid"].rows.back()[4], 4.0);
    // Plug: half the pairs tensile at -1.2 <m> g (bin [-1.5, -1]), half compressive at 3.4 ([3, 4]):
    // pdf = (1/2) / 0.5 and (1/2) / 1.
    auto const& tensile = binOf(pdf["normalSolid"], LatticeCase::solidTensile);
    EXPECT_DOUBLE_EQ(tensile[0], -1.25);
    EXPECT_NEAR(tensile[1], 1.0, 1e-12);
    EXPECT_EQ(tensile[2], solidPairs / 2);
    EXPECT_NEAR(binOf(pdf["normalSolid"], LatticeCase::solidCompressive)[1], 0.5, 1e-12);
    // Shear zone: every pair compressive at 2.4 <m> g, bin [2, 3]: pdf 1 / 1.
    auto const& fluid = binOf(pdf["normalFluid"], LatticeCase::fluidNormal);
    EXPECT_NEAR(fluid[1], 1.0, 1e-12);
    EXPECT_EQ(fluid[2], fluidPairs);
    // Tangential, 4 bins of 0.5 over (0 2): 1.2 in [1, 1.5], 0.7 in [0.5, 1]: pdf 1 / 0.5.
    EXPECT_NEAR(binOf(pdf["tangentialSolid"], LatticeCase::solidTangential)[1], 2.0, 1e-12);
    EXPECT_NEAR(binOf(pdf["tangentialFluid"], LatticeCase::fluidTangential)[1], 2.0, 1e-12);

    auto const summary = Dictionary::read(folder / "summary", "summary");
    EXPECT_EQ(summary.word("boundarySource"), "computed");  // layerProfile has not run
    EXPECT_NEAR(summary.scalar("boundaryZ"), 7 * LatticeCase::d, 1e-9 * LatticeCase::d);
    EXPECT_NEAR(summary.scalar("forceUnit"), LatticeCase::forceUnit(), 1e-12 * LatticeCase::forceUnit());
    auto const& solid = summary.subDict("solid");
    EXPECT_EQ(solid.integer("contacts"), solidPairs);
    EXPECT_EQ(solid.integer("tensile"), solidPairs / 2);
    EXPECT_EQ(solid.integer("bridges"), solidPairs / 2);  // the tensile pairs are bridged
    EXPECT_NEAR(solid.subDict("strongestCompressive").scalar("f"), LatticeCase::solidCompressive, 1e-12);
    EXPECT_NEAR(solid.subDict("strongestTensile").scalar("f"), LatticeCase::solidTensile, 1e-12);
    EXPECT_NEAR(solid.subDict("strongestTangential").scalar("f"), LatticeCase::solidTangential, 1e-12);
    EXPECT_EQ(summary.subDict("fluid").integer("contacts"), fluidPairs);
}

TEST(ForcePdf, TakesTheRegionsFromLayerProfile) {
    TemporaryCase run("forcePdfRegions");
    writeLatticeCase(run.path());
    auto const profile = runApplication("layerProfile", "-case " + run.path().string() + " -latestTime");
    ASSERT_EQ(profile.status, 0) << profile.output;
    auto const r = runApplication("forcePdf", "-case " + run.path().string() + " -latestTime");
    ASSERT_EQ(r.status, 0) << r.output;
    auto const summary = Dictionary::read(forcePdfDir(run.path()) / "0.2" / "summary", "summary");
    EXPECT_EQ(summary.word("boundarySource"), "layerProfile");
    EXPECT_EQ(summary.subDict("solid").integer("contacts"), solidPairs);

    // A `regions` that puts the boundary on the base (no fluid-like layer): every pair solid-like.
    fs::path const regions = run.path() / "postProcessing" / "layerProfile" / "0.2" / "regions";
    dem::test::writeText(regions, dem::test::dictionaryHeader("postProcessing/layerProfile/0.2", "regions") +
                                      "baseZ 0.001;\nboundaryZ 0.001;\n");
    auto const again = runApplication("forcePdf", "-case " + run.path().string() + " -latestTime");
    ASSERT_EQ(again.status, 0) << again.output;
    auto const moved = Dictionary::read(forcePdfDir(run.path()) / "0.2" / "summary", "summary");
    EXPECT_EQ(moved.subDict("solid").integer("contacts"), solidPairs + fluidPairs);
    EXPECT_EQ(moved.subDict("fluid").integer("contacts"), 0);
    EXPECT_NE(again.output.find("no contact in the fluid-like region"), std::string::npos) << again.output;
}

TEST(ForcePdf, PoolsTimeFoldersWithAverage) {
    TemporaryCase run("forcePdfAverage");
    writeLatticeCase(run.path());
    auto const r = runApplication("forcePdf", "-case " + run.path().string() + " -average");
    ASSERT_EQ(r.status, 0) << r.output;
    fs::path const folder = forcePdfDir(run.path()) / "average_0.1_0.2";
    auto const summary = Dictionary::read(folder / "summary", "summary");
    EXPECT_EQ(summary.subDict("solid").integer("contacts"), 2 * solidPairs);  // both folders' pairs
    EXPECT_EQ(summary.integer("frames"), 2);
    EXPECT_NEAR(integral(readPlainTable(folder / "normalSolid.dat", "normalSolid")), 1.0, 1e-12);
}

TEST(ForcePdf, PlotsWithGnuplot) {
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
    TemporaryCase run("forcePdfPlot");
    writeLatticeCase(run.path());
    dem::test::writeText(run.path() / "system" / "forcePdfDict",
                         dem::test::dictionaryHeader("system", "forcePdfDict") + "bins 10;\nbinning logarithmic;\n");
    auto const r = runApplication("forcePdf", "-case " + run.path().string() + " -latestTime -plot");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("-plot:"), std::string::npos) << r.output;
    for (char const* png : {"normalPdf.png", "tangentialPdf.png"}) {
        fs::path const file = forcePdfDir(run.path()) / "0.2" / png;
        EXPECT_TRUE(fs::exists(file) && fs::file_size(file) > 1000) << png << "\n" << r.output;
    }
}

void expectCleanFailure(fs::path const& root, std::string const& arguments, std::string const& what) {
    auto const r = runApplication("forcePdf", "-case " + root.string() + " " + arguments);
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("forcePdf: error:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(root / "postProcessing" / "forcePdf")) << r.output;
}

TEST(ForcePdf, BadInputIsOneClearMessageAndWritesNothing) {
    TemporaryCase run("forcePdfBad");
    writeLatticeCase(run.path());
    dem::test::writeLatticeTimeFolder(run.path(), "0.3", 0.3, 0.6, false);  // no contacts.vtp
    expectCleanFailure(run.path(), "", "0.3/contacts.vtp: missing");
    expectCleanFailure(run.path(), "-latestTime", "0.3/contacts.vtp: missing");
    fs::remove_all(run.path() / "0.3");
    fs::path const dict = run.path() / "system" / "forcePdfDict";
    auto const head = dem::test::dictionaryHeader("system", "forcePdfDict");
    dem::test::writeText(dict, head + "bins 0;\n");
    expectCleanFailure(run.path(), "", "'bins' must be");
    dem::test::writeText(dict, head + "binning cubic;\n");
    expectCleanFailure(run.path(), "", "valid: linear, logarithmic");
    dem::test::writeText(dict, head + "normalRange (1 5);\n");
    expectCleanFailure(run.path(), "", "'normalRange' must hold 0");
    fs::remove(dict);
    expectCleanFailure(run.path(), "", "system/forcePdfDict");
}

}  // namespace
