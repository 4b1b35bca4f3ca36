// parameterStudy on a small settled sample, as a user runs it: one case per variant and angle with
// the variant's edits, a base glued again where a variant edits baseGlueDict, a summary row per
// run; a second invocation runs nothing, a later endTime carries every case on from where it
// stopped, and a dictionary changed under made cases or a bad edit is refused before anything runs.

#include "ApplicationTestSupport.hpp"

#include "dem/caseio/Dictionary.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <memory>

namespace {

namespace fs = std::filesystem;
using dem::test::readText;
using dem::test::runApplication;
using dem::test::TemporaryCase;
using dem::test::writeText;

std::string studyDict(std::string const& endTime, std::string const& kappa, std::string const& extra = "") {
    return "sample \"../sample\";\nangles (25 27);\nendTime " + endTime +
           ";\nwriteInterval 1e-4;\njobs 2;\nprogressInterval 0;\nvariants\n{\n    defaults { }\n"
           "    kappaDoubled { constant/capillaryProperties { cohesionStress " + kappa + "; } }\n"
           "    fineBase { system/baseGlueDict { baseDiameter 1.0e-3; } }\n" + extra + "}\n";
}

class ParameterStudy : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        root_ = std::make_unique<TemporaryCase>("parameterStudy");
        fs::path const s = root_->path() / "sample";
        writeText(s / "system" / "packGeneratorDict",
                  "nGrains 80;\ndMin 0.8e-3;\ndMax 1.6e-3;\nconfiningStress 1000;\nstressTolerance 0.2;\nboxShape (1 1 2);\n");
        writeText(s / "system" / "baseGlueDict", "kineticEnergyThreshold 1e-2;\nminSettlingTime 1e-3;\n");
        writeText(s / "system" / "controlDict",
                  "startFrom latestTime;\nendTime 1;\ndeltaT 1e-7;\nwriteControl runTime;\nwriteInterval 1;\n");
        writeText(s / "system" / "layerProfileDict", "nLayers 5;\n");
        writeText(s / "system" / "steadyStateDict", "window 0.5;\n");
        writeText(s / "constant" / "granularProperties", "rho 2600;\nkn 1e6;\nkt 8e5;\ngammaN 0.5;\ngammaT 0.5;\nmu 0.4;\n");
        writeText(s / "constant" / "capillaryProperties", "model richefeu;\ncohesionStress 117.52;\nviscosity 0.2;\n");
        writeText(s / "constant" / "gravity", "g 9.81;\ninclination 0;\n");
        sampleMade_ = runApplication("packGenerator", "-case " + s.string() + " -quiet").status == 0 &&
                      runApplication("baseGlue", "-case " + s.string() + " -quiet").status == 0;
        writeText(root_->path() / "study" / "system" / "parameterStudyDict", studyDict("2e-4", "235.04"));
        first_ = runApplication("parameterStudy", "-case " + (root_->path() / "study").string());
    }
    static void TearDownTestSuite() { root_.reset(); }
    void SetUp() override { ASSERT_TRUE(sampleMade_); }
    static fs::path study() { return root_->path() / "study"; }
    static dem::test::CommandResult again() { return runApplication("parameterStudy", "-case " + study().string()); }

    static std::unique_ptr<TemporaryCase> root_;
    static bool sampleMade_;
    static dem::test::CommandResult first_;
};
std::unique_ptr<TemporaryCase> ParameterStudy::root_;
bool ParameterStudy::sampleMade_ = false;
dem::test::CommandResult ParameterStudy::first_{-1, ""};

TEST_F(ParameterStudy, MakesOneCasePerVariantAndAngleWithItsEdits) {
    ASSERT_EQ(first_.status, 0) << first_.output;
    for (std::string const v : {"defaults", "kappaDoubled", "fineBase"}) {
        for (std::string const a : {"25", "27"}) {
            fs::path const c = study() / v / ("alpha" + a);
            auto const gravity = dem::caseio::Dictionary::read(c / "constant" / "gravity");
            EXPECT_EQ(gravity.scalar("inclination"), std::stod(a)) << c;
            auto const capillary = dem::caseio::Dictionary::read(c / "constant" / "capillaryProperties");
            EXPECT_EQ(capillary.scalar("cohesionStress"), v == "kappaDoubled" ? 235.04 : 117.52) << c;
            EXPECT_TRUE(fs::is_directory(c / "0.0002")) << c;
            EXPECT_TRUE(fs::exists(c / "postProcessing" / "layerProfile" / "timeSeries" / "boundary.dat")) << c;
        }
    }
    // The fine base: glued again from the sample's packing, of 1.0 mm grains.
    auto const glued = dem::vtkio::readParticles(study() / "fineBase" / "sample" / "0" / "particles.vtp").particles;
    auto const original = dem::vtkio::readParticles(root_->path() / "sample" / "0" / "particles.vtp").particles;
    int base = 0;
    for (Eigen::Index i = 0; i < glued.size(); ++i) {
        if (glued.fixed[i] == 0) continue;
        ++base;
        EXPECT_NEAR(glued.radius[i], 0.5e-3, 1e-12);
    }
    EXPECT_GT(base, 0);
    for (Eigen::Index i = 0; i < original.size(); ++i) {
        if (original.fixed[i] != 0) {
            EXPECT_GT(original.radius[i], 0.6e-3);  // baseGlue's default: the largest grain
        }
    }
    // Every run's fine-base case starts from the re-glued sample.
    EXPECT_EQ(dem::vtkio::readParticles(study() / "fineBase" / "alpha25" / "0" / "particles.vtp").particles.size(), glued.size());
}

TEST_F(ParameterStudy, SummarisesEveryRun) {
    ASSERT_EQ(first_.status, 0) << first_.output;
    std::string const summary = readText(study() / "summary.dat");
    EXPECT_EQ(summary.rfind("# variant angle vs vsErr vsGDropped solidFractionNeighbourRatio", 0), 0u) << summary;
    int rows = 0;
    for (std::size_t at = summary.find('\n'); at != std::string::npos && at + 1 < summary.size(); at = summary.find('\n', at + 1)) ++rows;
    EXPECT_EQ(rows, 6) << summary;
    EXPECT_EQ(readText(study() / "variants"), "0 defaults\n1 kappaDoubled\n2 fineBase\n");
    EXPECT_NE(readText(study() / "summary.txt").find("kappaDoubled"), std::string::npos);
    EXPECT_TRUE(fs::exists(study() / "plots.gp"));
}

TEST_F(ParameterStudy, ResumesAndCarriesOnToALaterEndTime) {
    ASSERT_EQ(first_.status, 0) << first_.output;
    std::string const summary = readText(study() / "summary.dat");
    auto r = again();
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("6 done, 0 to run"), std::string::npos) << r.output;
    EXPECT_EQ(readText(study() / "summary.dat"), summary);
    writeText(study() / "system" / "parameterStudyDict", studyDict("3e-4", "235.04"));
    r = again();
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("0 done, 6 to run"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("started kappaDoubled/alpha27 from t = 0.0002 s"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_directory(study() / "kappaDoubled" / "alpha27" / "0.0003"));
    EXPECT_NE(readText(study() / "summary.dat"), summary);
}

TEST_F(ParameterStudy, RefusesSettingsChangedUnderMadeCasesAndBadEdits) {
    ASSERT_EQ(first_.status, 0) << first_.output;
    fs::path const dict = study() / "system" / "parameterStudyDict";
    std::string const kept = readText(dict);
    writeText(dict, studyDict("3e-4", "300"));
    auto r = again();
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("kappaDoubled/alpha25 was made with other settings"), std::string::npos) << r.output;
    writeText(dict, studyDict("3e-4", "235.04", "    typo { constant/capillaryProperties { roughnes 1e-4; } }\n"));
    r = again();
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("variant 'typo'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("unknown keyword 'roughnes'; did you mean 'roughness'?"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(study() / "typo"));
    writeText(dict, studyDict("3e-4", "235.04", "    tilt { constant/gravity { inclination 30; } }\n"));
    r = again();
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("which a study does not vary"), std::string::npos) << r.output;
    writeText(dict, kept);
}

}  // namespace
