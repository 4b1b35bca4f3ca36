// layerProfile on hand-made cases, run as a user would run it (issue 5): a simple-cubic lattice
// moving as a plug over a linear shear zone (tests/post/LatticeCase.hpp) gives the contract's
// files and columns, its exact packing fraction pi/6, the boundary at the top of the shear zone,
// averages with standard errors and a time series; bad input is one clear message, a non-zero
// exit, and nothing written.

#include "ApplicationTestSupport.hpp"
#include "LatticeCase.hpp"

#include "dem/caseio/Dictionary.hpp"
#include "dem/post/PlainTable.hpp"

#include <cmath>
#include <numbers>

namespace {

namespace fs = std::filesystem;
using dem::test::LatticeCase;
using dem::test::readText;
using dem::test::runApplication;
using dem::test::TemporaryCase;
using dem::test::writeLatticeCase;

std::string header(fs::path const& table) {
    std::string const text = readText(table);
    return text.substr(0, text.find('\n'));
}

double const unit = std::sqrt(LatticeCase::g * LatticeCase::d);  // sqrt(g <d>), docs/physics.md 5
fs::path const layerProfileDir(fs::path const& root) { return root / "postProcessing" / "layerProfile"; }

TEST(LayerProfile, WritesTheProfileAndRegionsOfTheContract) {
    TemporaryCase run("layerProfileContract");
    writeLatticeCase(run.path());
    auto const r = runApplication("layerProfile", "-case " + run.path().string() + " -latestTime");
    ASSERT_EQ(r.status, 0) << r.output;
    fs::path const folder = layerProfileDir(run.path()) / "0.2";
    EXPECT_FALSE(fs::exists(layerProfileDir(run.path()) / "0.1"));  // -latestTime

    // docs/user/case-format.md: at least `z zByD phi vx vxNorm region`, in that order.
    EXPECT_EQ(header(folder / "profile.dat").rfind("# z zByD phi vx vxNorm region", 0), 0u) << header(folder / "profile.dat");
    auto const table = dem::post::readPlainTable(folder / "profile.dat", "profile.dat");
    ASSERT_EQ(table.rows.size(), 20u);  // nLayers 20
    double const d = LatticeCase::d;
    for (std::size_t k = 0; k < 20; ++k) {
        auto const& row = table.rows[k];
        double const zByD = static_cast<double>(k) + 0.5;  // layers of one spacing on a base with its top at z = d
        EXPECT_NEAR(row[0], d + zByD * d, 1e-9 * d) << k;
        EXPECT_NEAR(row[1], zByD, 1e-9) << k;
        EXPECT_NEAR(row[2], std::numbers::pi / 6, 1e-9) << k;  // the simple-cubic packing fraction
        double const v = LatticeCase::velocity(static_cast<int>(k), 0.6);
        EXPECT_NEAR(row[3], v, 1e-9) << k;
        EXPECT_NEAR(row[4], v / unit, 1e-8) << k;
        EXPECT_EQ(row[5], k >= 6 ? 1.0 : 0.0) << k;  // solid-like from the top of the shear zone up
        EXPECT_FALSE(std::isnan(row[table.column("coordination")])) << k;  // contacts.vtp is there
    }

    auto const regions = dem::caseio::Dictionary::read(folder / "regions", "regions");
    EXPECT_NEAR(regions.scalar("boundaryZ"), d + 6 * d, 1e-9 * d);
    EXPECT_NEAR(regions.scalar("solidFraction"), 14.0 / 20.0, 1e-12);
    EXPECT_NEAR(regions.scalar("surfaceVelocityNorm"), 0.6 / unit, 1e-8);
    EXPECT_NEAR(regions.scalar("baseZ"), d, 1e-12);
    EXPECT_NEAR(regions.scalar("flowHeight"), 20 * d, 1e-9 * d);
    EXPECT_TRUE(regions.boolean("boundaryFound"));
    EXPECT_EQ(regions.integer("nLayers"), 20);
}

TEST(LayerProfile, TheCriterionIsTheDictionarysOrTheCommandLinesOrShearRate) {
    TemporaryCase run("layerProfileCriterion");
    writeLatticeCase(run.path());  // criterion neighbourRatio
    double const d = LatticeCase::d;
    auto const regionsAfter = [&](std::string const& options) {
        auto const r = runApplication("layerProfile", "-case " + run.path().string() + " -latestTime " + options);
        EXPECT_EQ(r.status, 0) << r.output;
        return dem::caseio::Dictionary::read(layerProfileDir(run.path()) / "0.2" / "regions", "regions");
    };
    auto regions = regionsAfter("");
    EXPECT_EQ(regions.word("criterion"), "neighbourRatio");
    EXPECT_NEAR(regions.scalar("boundaryZ"), d + 6 * d, 1e-9 * d);
    // Every criterion's answer on the same profile (a plug over a shear zone of 6 layers).
    EXPECT_NEAR(regions.scalar("solidFractionNeighbourRatio"), 0.70, 1e-12);
    EXPECT_NEAR(regions.scalar("solidFractionPlugVelocity"), 0.70, 1e-12);
    EXPECT_NEAR(regions.scalar("solidFractionShearRate"), 0.65, 1e-12);
    // profile.dat: `region` by the dictionary's criterion, then each criterion's own column.
    auto const profile = dem::post::readPlainTable(layerProfileDir(run.path()) / "0.2" / "profile.dat", "profile.dat");
    ASSERT_EQ(profile.rows.size(), 20u);
    int solid[3] = {0, 0, 0};
    for (auto const& row : profile.rows) {
        EXPECT_EQ(row[profile.column("region")], row[profile.column("regionNeighbourRatio")]);
        solid[0] += static_cast<int>(row[profile.column("regionNeighbourRatio")]);
        solid[1] += static_cast<int>(row[profile.column("regionPlugVelocity")]);
        solid[2] += static_cast<int>(row[profile.column("regionShearRate")]);
    }
    EXPECT_EQ(solid[0], 14);  // 0.70 of 20 layers
    EXPECT_EQ(solid[1], 14);
    EXPECT_EQ(solid[2], 13);  // 0.65
    regions = regionsAfter("-criterion shearRate");  // the command line wins
    EXPECT_EQ(regions.word("criterion"), "shearRate");
    EXPECT_NEAR(regions.scalar("boundaryZ"), d + 7 * d, 1e-9 * d);
    // Without the keyword: shearRate.
    fs::path const dict = run.path() / "system" / "layerProfileDict";
    std::string text = readText(dict);
    text.replace(text.find("criterion neighbourRatio;"), std::string("criterion neighbourRatio;").size(), "");
    dem::test::writeCaseText(dict, text);
    EXPECT_EQ(regionsAfter("").word("criterion"), "shearRate");
    auto const bad = runApplication("layerProfile", "-case " + run.path().string() + " -latestTime -criterion plug");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.output.find("expected one of neighbourRatio, plugVelocity, shearRate"), std::string::npos) << bad.output;
}

TEST(LayerProfile, AveragesTimeFoldersWithStandardErrors) {
    TemporaryCase run("layerProfileAverage");
    writeLatticeCase(run.path());
    auto const r = runApplication("layerProfile", "-case " + run.path().string() + " -average");
    ASSERT_EQ(r.status, 0) << r.output;
    fs::path const folder = layerProfileDir(run.path()) / "average_0.1_0.2";
    EXPECT_FALSE(fs::exists(layerProfileDir(run.path()) / "0.1"));  // an average instead of profiles per time
    auto const table = dem::post::readPlainTable(folder / "profile.dat", "profile.dat");
    ASSERT_EQ(table.rows.size(), 20u);
    // The plugs of 0.2 and 0.6 m/s: mean 0.4, standard error |0.6 - 0.2| / 2 (two frames).
    auto const& top = table.rows.back();
    EXPECT_NEAR(top[table.column("vx")], 0.4, 1e-9);
    EXPECT_NEAR(top[table.column("vxErr")], 0.2, 1e-9);
    EXPECT_NEAR(top[table.column("vxNormErr")], 0.2 / unit, 1e-8);
    EXPECT_NEAR(top[table.column("phiErr")], 0.0, 1e-9);
    auto const regions = dem::caseio::Dictionary::read(folder / "regions", "regions");
    EXPECT_NEAR(regions.scalar("solidFraction"), 0.7, 1e-12);
    EXPECT_EQ(regions.integer("frames"), 2);
}

TEST(LayerProfile, TimeSeriesOfTheBoundaryAndTheKineticEnergy) {
    TemporaryCase run("layerProfileSeries");
    writeLatticeCase(run.path());
    dem::test::writeText(run.path() / "postProcessing" / "energy" / "energy.dat",
                         "# time kineticEnergy normalizedKE contacts bridges rotationalEnergy\n"
                         "0 0 0 0 0 0\n0.1 1e-6 0.5 10 5 0\n0.15 2e-6 1 10 5 0\n0.2 3e-6 1.5 10 5 0\n0.3 4e-6 2 10 5 0\n");
    auto const r = runApplication("layerProfile", "-case " + run.path().string() + " -timeSeries");
    ASSERT_EQ(r.status, 0) << r.output;
    fs::path const folder = layerProfileDir(run.path()) / "timeSeries";
    auto const boundary = dem::post::readPlainTable(folder / "boundary.dat", "boundary.dat");
    ASSERT_EQ(boundary.rows.size(), 2u);
    EXPECT_DOUBLE_EQ(boundary.rows[0][0], 0.1);
    EXPECT_NEAR(boundary.rows[1][boundary.column("boundaryHeightByD")], 6.0, 1e-9);
    EXPECT_NEAR(boundary.rows[1][boundary.column("solidFraction")], 0.7, 1e-12);
    // The frame's own kinetic energy: every mobile grain of layer k moves at v_k (equal masses),
    // so <E> / (<m> g <d> / 2) = mean(v_k^2) / (g d).
    double meanSquare = 0.0;
    for (int k = 0; k < 20; ++k) meanSquare += std::pow(LatticeCase::velocity(k, 0.6), 2) / 20;
    double const normalizedKE = meanSquare / (LatticeCase::g * LatticeCase::d);
    EXPECT_NEAR(boundary.rows[1][boundary.column("normalizedKE")], normalizedKE, 1e-9 * normalizedKE);  // %.10g tables
    // energy.dat's rows within the selected times, 0.1 to 0.2.
    auto const ke = dem::post::readPlainTable(folder / "kineticEnergy.dat", "kineticEnergy.dat");
    ASSERT_EQ(ke.rows.size(), 3u);
    EXPECT_EQ(ke.rows[2], (std::vector<double>{0.2, 1.5, 3e-6}));
}

TEST(LayerProfile, PlotsWithGnuplotOrSaysWhyNot) {
    TemporaryCase run("layerProfilePlot");
    writeLatticeCase(run.path());
    // Without gnuplot on PATH: one line saying so, the tables still written, exit 0.
    auto const bare = runApplication("layerProfile", "-case " + run.path().string() + " -latestTime -plot");
    auto const noGnuplot = std::system(("PATH=/nonexistent " + std::string(DEM_BIN_DIR) + "/layerProfile -case " +
                                        run.path().string() + " -time 0.1 -plot > " + run.path().string() +
                                        "/log.noGnuplot 2>&1")
                                           .c_str());
    EXPECT_EQ(noGnuplot, 0);
    EXPECT_NE(readText(run.path() / "log.noGnuplot").find("gnuplot is not on PATH"), std::string::npos)
        << readText(run.path() / "log.noGnuplot");
    EXPECT_TRUE(fs::exists(layerProfileDir(run.path()) / "0.1" / "profile.dat"));
    EXPECT_FALSE(fs::exists(layerProfileDir(run.path()) / "0.1" / "velocityProfile.png"));
    ASSERT_EQ(bare.status, 0) << bare.output;
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
    for (char const* png : {"velocityProfile.png", "packingProfile.png", "profiles.png"}) {
        fs::path const file = layerProfileDir(run.path()) / "0.2" / png;
        EXPECT_TRUE(fs::exists(file) && fs::file_size(file) > 1000) << png << "\n" << bare.output;
    }
    EXPECT_EQ(bare.output.find("-plot:"), std::string::npos) << bare.output;  // no complaint

    // The averaged profile (with error bars) and the time series (Fig. 3a).
    dem::test::writeText(run.path() / "postProcessing" / "energy" / "energy.dat",
                         "# time kineticEnergy normalizedKE contacts bridges rotationalEnergy\n0.1 1e-6 0.5 1 1 0\n"
                         "0.2 2e-6 1 1 1 0\n");
    auto const more = runApplication("layerProfile", "-case " + run.path().string() + " -average -timeSeries -plot");
    ASSERT_EQ(more.status, 0) << more.output;
    EXPECT_EQ(more.output.find("-plot:"), std::string::npos) << more.output;
    for (fs::path const& png : {fs::path("average_0.1_0.2") / "velocityProfile.png", fs::path("average_0.1_0.2") / "profiles.png",
                               fs::path("timeSeries") / "kineticEnergy.png", fs::path("timeSeries") / "boundary.png"}) {
        fs::path const file = layerProfileDir(run.path()) / png;
        EXPECT_TRUE(fs::exists(file) && fs::file_size(file) > 1000) << png << "\n" << more.output;
    }
}

TEST(LayerProfile, CompareCasesGathersTheKineticEnergyAgainstTheInclination) {
    // etc/plot/compareCases over two cases at 23 and 27 degrees whose energy.dat ends on a plateau:
    // the mean normalizedKE over the last 20 % of the time span (t >= 0.8 of 0..1: 0.8, 0.9, 1).
    TemporaryCase root("compareCases");
    for (int alpha : {27, 23}) {
        fs::path const c = root.path() / ("alpha" + std::to_string(alpha));
        writeLatticeCase(c);
        dem::test::writeText(c / "constant" / "gravity", dem::test::dictionaryHeader("constant", "gravity") +
                                                             "g 9.81;\ninclination " + std::to_string(alpha) + ";\n");
        double const plateau = alpha == 23 ? 2.0 : 8.0;
        std::string energy = "# time kineticEnergy normalizedKE contacts bridges rotationalEnergy\n";
        for (int k = 0; k <= 10; ++k) {
            double const ke = k >= 8 ? plateau + (k - 9) : 0.1 * k;  // 8, 9, 10 -> plateau -1, 0, +1
            energy += std::to_string(0.1 * k) + " 0 " + std::to_string(ke) + " 0 0 0\n";
        }
        dem::test::writeText(c / "postProcessing" / "energy" / "energy.dat", energy);
        ASSERT_EQ(runApplication("layerProfile", "-case " + c.string() + " -latestTime").status, 0);
        ASSERT_EQ(runApplication("forcePdf", "-case " + c.string() + " -latestTime").status, 0);
    }
    fs::path const out = root.path() / "compared";
    std::string const command = std::string(DEM_SOURCE_DIR) + "/etc/plot/compareCases -o " + out.string() + " " +
                                (root.path() / "alpha27").string() + " " + (root.path() / "alpha23").string() + " > " +
                                root.path().string() + "/log.compareCases 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << readText(root.path() / "log.compareCases");
    auto const table = dem::post::readPlainTable(out / "keVsInclination.dat", "keVsInclination.dat");
    ASSERT_EQ(table.rows.size(), 2u);
    EXPECT_EQ(table.rows[0], (std::vector<double>{23, 2.0, 3}));  // sorted by inclination
    EXPECT_EQ(table.rows[1], (std::vector<double>{27, 8.0, 3}));
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
    for (char const* png : {"keVsInclination.png", "velocityProfiles.png", "normalPdf.png", "tangentialPdf.png"}) {
        EXPECT_TRUE(fs::exists(out / png)) << png << "\n" << readText(root.path() / "log.compareCases");
    }
}

/// Runs layerProfile on a broken case; expects one error line naming `what` and nothing written.
void expectCleanFailure(fs::path const& root, std::string const& arguments, std::string const& what) {
    auto const r = runApplication("layerProfile", "-case " + root.string() + " " + arguments);
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("layerProfile: error:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(root / "postProcessing" / "layerProfile")) << r.output;
}

TEST(LayerProfile, BadInputIsOneClearMessageAndWritesNothing) {
    TemporaryCase run("layerProfileBad");
    writeLatticeCase(run.path());
    fs::path const dict = run.path() / "system" / "layerProfileDict";
    auto const head = dem::test::dictionaryHeader("system", "layerProfileDict");
    dem::test::writeText(dict, head + "nLayers 0;\nthreshold 0.05;\n");
    expectCleanFailure(run.path(), "", "'nLayers' must be");
    dem::test::writeText(dict, head + "nLayers 20;\nthreshold 1.5;\n");
    expectCleanFailure(run.path(), "", "'threshold' must be in (0, 1)");
    dem::test::writeText(dict, head + "nLayers 20;\nthreshold 0;\n");
    expectCleanFailure(run.path(), "", "'threshold' must be in (0, 1)");
    fs::remove(dict);
    expectCleanFailure(run.path(), "", "system/layerProfileDict");
    dem::test::writeText(dict, head + "nLayers 20;\nthreshold 0.05;\n");
    expectCleanFailure(run.path(), "-time 0.15", "no time folder 0.15");
    expectCleanFailure(run.path(), "-latestTime -average", "-average needs two time folders");
    // A corrupt particles.vtp in the second folder: the first is not written either.
    dem::test::writeText(run.path() / "0.2" / "particles.vtp", "not a VTK file");
    expectCleanFailure(run.path(), "", "0.2/particles.vtp");
    fs::remove_all(run.path() / "0.1");
    fs::remove_all(run.path() / "0.2");
    expectCleanFailure(run.path(), "", "time folder");
}

}  // namespace
