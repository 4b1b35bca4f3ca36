// packGenerator and baseGlue on a small sample, run as a user runs them (issue 4): the packing is
// reproducible from its seed, has no overlap beyond 1 % of d_min, holds the confining stress, and
// the glued, settled sample is ready for wetFlowSolver.

#include "ApplicationTestSupport.hpp"

#include "dem/caseio/Dictionary.hpp"
#include "dem/core/Box.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <cmath>
#include <numbers>

namespace {

namespace fs = std::filesystem;
using dem::test::readText;
using dem::test::runApplication;
using dem::test::TemporaryCase;
using dem::test::writeText;

constexpr double confiningStress = 1000.0;  // Pa, written in the dictionary below
constexpr double stressTolerance = 0.2;     // a 150-grain box is anisotropic; the paper's sample uses 0.05

void writeCase(fs::path const& root, int seed, std::string const& extra = "") {
    writeText(root / "system" / "packGeneratorDict",
              "nGrains 150;\ndMin 0.8e-3;\ndMax 1.6e-3;\nconfiningStress 1000;\nstressTolerance 0.2;\nseed " +
                  std::to_string(seed) + ";\nmaxTime 0.1;\nkineticEnergyThreshold 1e-4;\n" + extra);
    writeText(root / "system" / "baseGlueDict", "kineticEnergyThreshold 1e-3;\nminSettlingTime 1e-3;\n");
    writeText(root / "constant" / "granularProperties", "rho 2600;\nkn 1e6;\nkt 8e5;\ngammaN 0.5;\ngammaT 0.5;\nmu 0.4;\n");
    writeText(root / "constant" / "capillaryProperties", "model richefeu;\ncohesionStress 117.52;\nviscosity 0.2;\n");
    writeText(root / "constant" / "gravity", "g 9.81;\ninclination 25;\n");
}

/// Largest overlap over d_min among all pairs (brute force, nearest image).
double largestOverlap(dem::ParticleArrays const& p, dem::Box const& box) {
    double worst = -1.0;
    for (dem::Index i = 0; i < p.size(); ++i) {
        for (dem::Index j = i + 1; j < p.size(); ++j) {
            worst = std::max(worst, p.radius[i] + p.radius[j] - box.minimumImage(p.position.col(i) - p.position.col(j)).norm());
        }
    }
    return worst / (2.0 * p.radius.minCoeff());
}

class SamplePreparation : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        run_ = new TemporaryCase("samplePreparation");
        writeCase(run_->path(), 4);
        packResult_ = new dem::test::CommandResult(runApplication("packGenerator", "-case " + run_->path().string() + " -quiet"));
        glueResult_ = new dem::test::CommandResult(runApplication("baseGlue", "-case " + run_->path().string() + " -quiet"));
    }
    static void TearDownTestSuite() {
        delete glueResult_;
        delete packResult_;
        delete run_;
    }
    static TemporaryCase* run_;
    static dem::test::CommandResult* packResult_;
    static dem::test::CommandResult* glueResult_;
};
TemporaryCase* SamplePreparation::run_ = nullptr;
dem::test::CommandResult* SamplePreparation::packResult_ = nullptr;
dem::test::CommandResult* SamplePreparation::glueResult_ = nullptr;

TEST_F(SamplePreparation, PackingHoldsTheConfiningStressWithoutOverlap) {
    ASSERT_EQ(packResult_->status, 0) << packResult_->output;
    fs::path const packing = run_->path() / "constant" / "packing";
    auto const p = dem::vtkio::readParticles(packing / "particles.vtp").particles;
    EXPECT_EQ(p.size(), 150);
    auto const report = dem::caseio::Dictionary::read(packing / "packingReport");
    Eigen::Vector3d const lower = report.vector("boxMin"), upper = report.vector("boxMax");
    EXPECT_LE(largestOverlap(p, dem::Box{}), 0.01);  // issue 4: no overlap beyond 1 % of d_min
    double solid = 0.0;
    for (dem::Index i = 0; i < p.size(); ++i) {
        solid += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
        for (int a = 0; a < 3; ++a) {  // inside the walls, to the overlap tolerance
            EXPECT_GT(p.position(a, i) - p.radius[i], lower[a] - 0.01 * 0.8e-3);
            EXPECT_LT(p.position(a, i) + p.radius[i], upper[a] + 0.01 * 0.8e-3);
        }
    }
    double const phi = report.scalar("packingFraction");
    EXPECT_NEAR(phi, solid / (upper - lower).prod(), 1e-9);
    // Frictionless compaction in a small walled box: between random loose and random close packing.
    EXPECT_GT(phi, 0.50);
    EXPECT_LT(phi, 0.66);
    Eigen::Vector3d const stress = report.vector("wallStress");
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(stress[a], confiningStress, stressTolerance * confiningStress) << a;
    EXPECT_GT(report.scalar("coordinationNumber"), 2.0);
}

TEST_F(SamplePreparation, SameSeedGivesTheSamePacking) {
    ASSERT_EQ(packResult_->status, 0) << packResult_->output;
    TemporaryCase again("samplePreparationAgain");
    writeCase(again.path(), 4);
    auto const r = runApplication("packGenerator", "-case " + again.path().string() + " -quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    auto const a = dem::vtkio::readParticles(run_->path() / "constant" / "packing" / "particles.vtp").particles;
    auto const b = dem::vtkio::readParticles(again.path() / "constant" / "packing" / "particles.vtp").particles;
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.position, b.position);  // bit for bit
}

TEST_F(SamplePreparation, FrictionWhileCompactingGivesALooserPackingWithFewerContacts) {
    ASSERT_EQ(packResult_->status, 0) << packResult_->output;
    TemporaryCase rough("samplePreparationFriction");
    writeCase(rough.path(), 4, "compactionFriction 0.5;\n");
    auto const r = runApplication("packGenerator", "-case " + rough.path().string() + " -quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    auto const smooth = dem::caseio::Dictionary::read(run_->path() / "constant" / "packing" / "packingReport");
    auto const frictional = dem::caseio::Dictionary::read(rough.path() / "constant" / "packing" / "packingReport");
    EXPECT_EQ(frictional.scalar("compactionFriction"), 0.5);
    // Measured with seeds 4 and 5 (150 grains): frictionless 0.549 / 0.560, Z 3.75 / 3.67;
    // mu = 0.5: 0.535 / 0.532, Z 2.64 / 2.68.
    double const phi = frictional.scalar("packingFraction");
    EXPECT_LT(phi, smooth.scalar("packingFraction") - 0.005);
    EXPECT_GT(phi, 0.48);
    EXPECT_LT(frictional.scalar("coordinationNumber"), smooth.scalar("coordinationNumber") - 0.5);
    Eigen::Vector3d const stress = frictional.vector("wallStress");
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(stress[a], confiningStress, stressTolerance * confiningStress) << a;
}

TEST_F(SamplePreparation, AnExistingPackingIsNotOverwrittenUnasked) {
    ASSERT_EQ(packResult_->status, 0) << packResult_->output;
    fs::path const file = run_->path() / "constant" / "packing" / "particles.vtp";
    std::string const before = readText(file);
    auto const r = runApplication("packGenerator", "-case " + run_->path().string() + " -quiet");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("-overwrite"), std::string::npos) << r.output;
    EXPECT_EQ(readText(file), before);
}

TEST_F(SamplePreparation, GluedSampleIsPeriodicSettledAndOnARoughBase) {
    ASSERT_EQ(glueResult_->status, 0) << glueResult_->output;
    auto const domain = dem::caseio::Dictionary::read(run_->path() / "constant" / "domain");
    auto const period = domain.scalarList("period");
    ASSERT_EQ(period.size(), 2u);
    auto const report = dem::caseio::Dictionary::read(run_->path() / "constant" / "packing" / "packingReport");
    Eigen::Vector3d const box = report.vector("boxMax") - report.vector("boxMin");
    EXPECT_DOUBLE_EQ(period[0], box.x());  // the lateral walls became periodic with the box's lengths
    EXPECT_DOUBLE_EQ(period[1], box.y());
    auto const frame = dem::vtkio::readParticles(run_->path() / "0" / "particles.vtp");
    auto const& p = frame.particles;
    EXPECT_EQ(frame.info.time, 0.0);
    EXPECT_EQ(frame.info.step, 0);
    dem::Box const periodic{period[0], period[1]};
    EXPECT_LE(largestOverlap(p, periodic), 0.01);  // the seam included
    dem::Index fixedCount = 0;
    double baseTop = 0.0, kinetic = 0.0, mass = 0.0, diameter = 0.0;
    for (dem::Index i = 0; i < p.size(); ++i) {
        double const m = 2600.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
        if (p.fixed[static_cast<std::size_t>(i)] != 0) {
            ++fixedCount;
            EXPECT_DOUBLE_EQ(p.radius[i], p.radius.maxCoeff());  // monodisperse, of the largest diameter
            baseTop = std::max(baseTop, p.position(2, i) + p.radius[i]);
            continue;
        }
        kinetic += 0.5 * m * p.velocity.col(i).squaredNorm();
        mass += m;
        diameter += 2.0 * p.radius[i];
    }
    dem::Index const mobile = p.size() - fixedCount;
    EXPECT_EQ(mobile, 150);
    EXPECT_GT(fixedCount, 0);
    for (dem::Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] == 0) {
            EXPECT_GT(p.position(2, i), p.radius.maxCoeff()) << i;  // above the base
        }
    }
    // Settled: KE per grain below the threshold times <m> g <d> / 2 (baseGlueDict: 1e-3).
    auto const grains = static_cast<double>(mobile);
    double const unit = 0.5 * (mass / grains) * 9.81 * (diameter / grains);
    EXPECT_LT(kinetic / grains / unit, 1e-3);
    // Contacts and liquid bridges are ready for the flow.
    auto const contacts = dem::vtkio::readContacts(run_->path() / "0" / "contacts.vtp");
    EXPECT_GT(contacts.size(), 150);
    int bridges = 0;
    for (auto b : contacts.bridge) bridges += b;
    EXPECT_GT(bridges, 150);
}

TEST_F(SamplePreparation, BadDictionariesGiveOneClearMessage) {
    TemporaryCase bad("samplePreparationBad");
    writeCase(bad.path(), 1);
    std::string dict = readText(bad.path() / "system" / "packGeneratorDict");
    writeText(bad.path() / "system" / "packGeneratorDict", dict.replace(dict.find("dMax 1.6e-3;"), 12, "dMax 0.5e-3;"));
    auto const r = runApplication("packGenerator", "-case " + bad.path().string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("system/packGeneratorDict:3"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'dMax' must be >= 'dMin'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(bad.path() / "constant" / "packing"));
    auto const g = runApplication("baseGlue", "-case " + bad.path().string());
    EXPECT_EQ(g.status, 1) << g.output;
    EXPECT_NE(g.output.find("run packGenerator first"), std::string::npos) << g.output;
}

TEST(SamplePreparationFailure, ANumericalFailureNamesTheDictionaryThatSetsDeltaT) {
    TemporaryCase bad("packGeneratorUnstable");
    // 1e-4 s is some 40 times the grains' collision time: the compaction blows up at once.
    writeCase(bad.path(), 1, "deltaT 1e-4;\n");
    auto const r = runApplication("packGenerator", "-case " + bad.path().string() + " -quiet");
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("numerical failure"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("reduce deltaT in system/packGeneratorDict"), std::string::npos) << r.output;
    // packGenerator reads neither controlDict nor the limits' keywords.
    EXPECT_EQ(r.output.find("controlDict"), std::string::npos) << r.output;
    for (char const* keyword : {"maxOverlap", "maxStepTravel", "maxEnergyGain"}) {
        EXPECT_EQ(r.output.find(keyword), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(bad.path() / "constant" / "packing"));
}

}  // namespace
