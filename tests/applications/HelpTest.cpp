// Each of the executables answers -help with its purpose and options (issue 2, "Done when"),
// and an unknown option is one clear error with a non-zero exit.

#include "ApplicationTestSupport.hpp"

namespace {

using dem::test::runApplication;

class Help : public ::testing::TestWithParam<char const*> {};

TEST_P(Help, AnswersHelpWithPurposeAndOptions) {
    auto const r = runApplication(GetParam(), "-help");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(GetParam()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("-case"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("-help"), std::string::npos) << r.output;
}

TEST_P(Help, RejectsAnUnknownOption) {
    auto const r = runApplication(GetParam(), "-nonsenseOption");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("nonsenseOption"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(TenApplications, Help,
                         ::testing::Values("packGenerator", "baseGlue", "wetFlowSolver", "layerProfile", "forcePdf",
                                           "steadyState", "decomposeCase", "reconstructCase", "caseDict", "parameterStudy"));

TEST(Help, PostProcessingApplicationsOfferTimeSelection) {
    for (char const* app : {"layerProfile", "forcePdf"}) {
        auto const r = runApplication(app, "-help");
        EXPECT_NE(r.output.find("-time"), std::string::npos) << app << ": " << r.output;
        EXPECT_NE(r.output.find("-latestTime"), std::string::npos) << app << ": " << r.output;
    }
}

}  // namespace
