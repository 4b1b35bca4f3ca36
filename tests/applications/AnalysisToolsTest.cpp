// layerProfile -bagnold and steadyState run as a user would run them (issue 8), on hand-made
// cases: the fit written is the library's fit (tests/post/BagnoldFitTest.cpp checks that one
// against known answers) of the profile written beside it; steadyState finds the window worked
// out by hand; bad input is one clear message, a non-zero exit, and nothing written.

#include "ApplicationTestSupport.hpp"
#include "LatticeCase.hpp"

#include "dem/caseio/Dictionary.hpp"
#include "dem/post/BagnoldFit.hpp"
#include "dem/post/PlainTable.hpp"
#include "dem/post/SteadyState.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using dem::test::LatticeCase;
using dem::test::runApplication;
using dem::test::TemporaryCase;
using dem::test::writeLatticeCase;

TEST(AnalysisTools, LayerProfileBagnoldFitsTheProfileItWrites) {
    TemporaryCase run("bagnoldFit");
    writeLatticeCase(run.path());
    auto const r = runApplication("layerProfile", "-case " + run.path().string() + " -latestTime -bagnold");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Bagnold fit over"), std::string::npos) << r.output;
    fs::path const folder = run.path() / "postProcessing" / "layerProfile" / "0.2";
    auto const profile = dem::post::readPlainTable(folder / "profile.dat", "profile.dat");
    auto const regions = dem::caseio::Dictionary::read(folder / "regions");
    std::vector<double> z, v;
    for (auto const& row : profile.rows) {
        z.push_back(row[profile.column("zByD")]);
        v.push_back(row[profile.column("vxNorm")]);
    }
    auto const expected = dem::post::fitBagnold(z, v, regions.scalar("flowHeightByD"), 2.0);
    auto const fit = dem::caseio::Dictionary::read(folder / "bagnoldFit");
    // 20 layers of 1 <d> over H = 20 <d>: centres 2.5 ... 17.5 are 2 <d> from both ends.
    EXPECT_EQ(fit.integer("points"), 16);
    EXPECT_NEAR(fit.scalar("zFromByD"), 2.5, 1e-6);
    EXPECT_NEAR(fit.scalar("zToByD"), 17.5, 1e-6);
    // profile.dat holds 10 digits, the fit used the doubles: agreement to a few parts in 1e8.
    EXPECT_NEAR(fit.scalar("amplitude"), expected.amplitude, 1e-7 * std::abs(expected.amplitude));
    EXPECT_NEAR(fit.scalar("exponent"), expected.exponent, 1e-5 * expected.exponent);
    auto const curves = dem::post::readPlainTable(folder / "bagnoldFit.dat", "bagnoldFit.dat");
    ASSERT_EQ(curves.rows.size(), 50u);
    EXPECT_NEAR(curves.rows.front()[0], 2.5, 1e-6);
    EXPECT_NEAR(curves.rows.front()[1], expected.fixedAt(curves.rows.front()[0]), 1e-8);
    // With -average the average is fitted.
    auto const a = runApplication("layerProfile", "-case " + run.path().string() + " -average -bagnold -bagnoldExclusion 3");
    ASSERT_EQ(a.status, 0) << a.output;
    auto const averaged = dem::caseio::Dictionary::read(
        run.path() / "postProcessing" / "layerProfile" / "average_0.1_0.2" / "bagnoldFit");
    EXPECT_EQ(averaged.integer("points"), 14);
    EXPECT_DOUBLE_EQ(averaged.scalar("exclusionByD"), 3.0);
}

/// Runs `application` on a broken case; expects one error line naming `what` and no `output` folder.
void expectCleanFailure(std::string const& application, fs::path const& root, std::string const& arguments,
                        std::string const& what, fs::path const& output) {
    auto const r = runApplication(application, "-case " + root.string() + " " + arguments);
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(application + ": error:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(output)) << r.output;
}

TEST(AnalysisTools, BagnoldBadInputWritesNothing) {
    TemporaryCase run("bagnoldBad");
    writeLatticeCase(run.path());
    fs::path const out = run.path() / "postProcessing" / "layerProfile";
    expectCleanFailure("layerProfile", run.path(), "-latestTime -bagnoldExclusion 1", "-bagnoldExclusion needs -bagnold", out);
    expectCleanFailure("layerProfile", run.path(), "-latestTime -bagnold -bagnoldExclusion -1", "must be >= 0", out);
    // 9.5 <d> from both ends of a 20 <d> flow leaves one layer: too few, and no profile is written either.
    expectCleanFailure("layerProfile", run.path(), "-bagnold -bagnoldExclusion 9.5", "4 points or more", out);
    expectCleanFailure("layerProfile", run.path(), "-timeSeries -bagnold", "-bagnold", out);
}

/// energy.dat of KE = 1 - exp(-x / 0.8) at x = t / tau sampled 1000 times per tau over 10 tau.
void writeRelaxingEnergy(fs::path const& root, double tau) {
    std::string text = "# time kineticEnergy normalizedKE contacts bridges rotationalEnergy\n";
    char line[128];
    for (int i = 0; i <= 10000; ++i) {
        double const x = i / 1000.0;
        std::snprintf(line, sizeof line, "%.12g 0 %.12g 0 0 0\n", x * tau, 1 - std::exp(-x / 0.8));
        text += line;
    }
    dem::test::writeText(root / "postProcessing" / "energy" / "energy.dat", text);
}

TEST(AnalysisTools, SteadyStateFindsTheWindowWorkedOutByHand) {
    // Windows of 1 tau (tau = sqrt(<d> / g), <d> of the lattice): the relaxation with T = 0.8 tau
    // changes its window means by 0.0351 and 0.0097 at windows 3 and 4 (SteadyStateTest), so it
    // is steady from window 4, t = 4 tau. No boundary.dat: the KE alone decides, and it says so.
    TemporaryCase run("steadyState");
    writeLatticeCase(run.path());
    double const tau = std::sqrt(LatticeCase::d / LatticeCase::g);
    writeRelaxingEnergy(run.path(), tau);
    dem::test::writeText(run.path() / "system" / "steadyStateDict",
                         dem::test::dictionaryHeader("system", "steadyStateDict") + "window 1;\n");
    auto const r = runApplication("steadyState", "-case " + run.path().string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("the kinetic energy alone decides"), std::string::npos) << r.output;
    fs::path const folder = run.path() / "postProcessing" / "steadyState";
    auto const report = dem::caseio::Dictionary::read(folder / "report");
    EXPECT_TRUE(report.boolean("steady"));
    EXPECT_EQ(report.integer("steadyWindow"), 4);
    EXPECT_NEAR(report.scalar("steadyTime"), 4 * tau, 1e-12);
    EXPECT_NEAR(report.scalar("averageFrom"), 4 * tau, 1e-12);
    EXPECT_NEAR(report.scalar("tau"), tau, 1e-15);
    auto const windows = dem::post::readPlainTable(folder / "windows.dat", "windows.dat");
    ASSERT_EQ(windows.rows.size(), 10u);
    EXPECT_NEAR(windows.rows[4][windows.column("keChange")], 0.0097, 1e-4);
    EXPECT_EQ(report.word("criterion"), "consecutive");

    // criterion trend: a noise-free exponential's tail is self-similar, so the line from every
    // window drifts by the same 2.5-3 of its standard errors (its residuals are the curvature,
    // which shrinks with the drift): by the trend rule it never stops drifting, where the 2 % rule
    // calls it steady from window 4. Noise ends that in real flows (SteadyStateTest's ramp). The
    // report and the table carry the fits either way.
    dem::test::writeText(run.path() / "system" / "steadyStateDict",
                         dem::test::dictionaryHeader("system", "steadyStateDict") +
                             "window 1;\ncriterion trend;\ntrendWindows 4;\n");
    auto const t = runApplication("steadyState", "-case " + run.path().string());
    ASSERT_EQ(t.status, 0) << t.output;
    EXPECT_NE(t.output.find("criterion trend"), std::string::npos) << t.output;
    auto const trendReport = dem::caseio::Dictionary::read(folder / "report");
    EXPECT_EQ(trendReport.word("criterion"), "trend");
    EXPECT_EQ(trendReport.integer("trendWindows"), 4);
    auto const trendWindows = dem::post::readPlainTable(folder / "windows.dat", "windows.dat");
    std::size_t const trend = trendWindows.column("keTrend");
    std::vector<double> x, y;
    for (std::size_t k = 5; k < 10; ++k) {
        x.push_back(static_cast<double>(k) + 0.5);
        y.push_back(trendWindows.rows[k][trendWindows.column("keMean")]);
    }
    auto const drift = dem::post::lineDrift(x, y);
    EXPECT_NEAR(trendWindows.rows[5][trend], drift.change / drift.mean, 1e-9);
    EXPECT_TRUE(std::isnan(trendWindows.rows[7][trend]));  // the last trendWindows - 1 = 3 rows
    EXPECT_TRUE(std::isfinite(trendReport.scalar("averagedKETrend")));
    EXPECT_FALSE(trendReport.boolean("steady"));
    for (std::size_t k = 0; k < 7; ++k) {
        EXPECT_GT(trendWindows.rows[k][trend], 2 * trendWindows.rows[k][trendWindows.column("keTrendError")]) << k;
    }

    // -plot draws the windows and the line through the averaged ones (gnuplot's own fit).
    if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
        auto const p = runApplication("steadyState", "-case " + run.path().string() + " -plot");
        ASSERT_EQ(p.status, 0) << p.output;
        EXPECT_EQ(p.output.find("-plot:"), std::string::npos) << p.output;
        EXPECT_EQ(p.output.find(".gp\" line"), std::string::npos) << p.output;  // no gnuplot error or warning
        fs::path const png = folder / "steadyState.png";
        EXPECT_TRUE(fs::exists(png) && fs::file_size(png) > 1000) << p.output;
    }
}

TEST(AnalysisTools, SteadyStateBadInputWritesNothing) {
    TemporaryCase run("steadyStateBad");
    writeLatticeCase(run.path());
    fs::path const out = run.path() / "postProcessing" / "steadyState";
    expectCleanFailure("steadyState", run.path(), "", "postProcessing/energy/energy.dat", out);
    writeRelaxingEnergy(run.path(), 0.01);
    fs::path const dict = run.path() / "system" / "steadyStateDict";
    dem::test::writeText(dict, dem::test::dictionaryHeader("system", "steadyStateDict") + "window 0;\n");
    expectCleanFailure("steadyState", run.path(), "", "'window' must be", out);
    dem::test::writeText(dict, dem::test::dictionaryHeader("system", "steadyStateDict") + "boundaryWindows 0;\n");
    expectCleanFailure("steadyState", run.path(), "", "boundaryWindows", out);
    dem::test::writeText(dict, dem::test::dictionaryHeader("system", "steadyStateDict") + "criterion sometimes;\n");
    expectCleanFailure("steadyState", run.path(), "", "valid: consecutive, trend", out);
    dem::test::writeText(dict, dem::test::dictionaryHeader("system", "steadyStateDict") + "trendWindows 2;\n");
    expectCleanFailure("steadyState", run.path(), "", "trendWindows", out);
    fs::remove(dict);
    dem::test::writeText(run.path() / "postProcessing" / "energy" / "energy.dat", "# time kineticEnergy\n0 1\n");
    expectCleanFailure("steadyState", run.path(), "", "normalizedKE", out);
}

}  // namespace
