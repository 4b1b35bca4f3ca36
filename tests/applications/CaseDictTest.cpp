// caseDict on a hand-written case, as a user's script runs it: one keyword read, set, added or
// removed, the rest of the file byte for byte as it was; what the application would refuse is
// refused with its own message and the file is left untouched.

#include "ApplicationTestSupport.hpp"

namespace {

using dem::test::readText;
using dem::test::runApplication;
using dem::test::TemporaryCase;
using dem::test::writeText;

std::string const capillary = R"(FoamFile
{
    format      ascii;
    class       dictionary;
    object      capillaryProperties;
}
// the paper's liquid
model            richefeu;   // eqs. 3-6
cohesionStress   117.52;     // Pa: kappa = sigma_c <d>
viscosity        0.2;        // Pa s
)";

class CaseDict : public ::testing::Test {
protected:
    void SetUp() override {
        writeText(run.path() / "constant" / "capillaryProperties", capillary);
        writeText(run.path() / "constant" / "gravity", "g 9.81;\ninclination 25;\n");
        writeText(run.path() / "system" / "notes", "free text;\n");
    }
    dem::test::CommandResult caseDict(std::string const& arguments) {
        return runApplication("caseDict", "-case " + run.path().string() + " " + arguments);
    }
    std::string file() const { return readText(run.path() / "constant" / "capillaryProperties"); }
    TemporaryCase run{"caseDict"};
};

TEST_F(CaseDict, PrintsAValueAnEntryAndTheKeywords) {
    auto r = caseDict("constant/capillaryProperties -entry cohesionStress -value");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output, "117.52\n");
    r = caseDict("constant/capillaryProperties -entry viscosity");
    EXPECT_EQ(r.output, "viscosity 0.2;\n");
    r = caseDict("constant/capillaryProperties -keywords");
    EXPECT_EQ(r.output, "model\ncohesionStress\nviscosity\n");
}

TEST_F(CaseDict, SetChangesOnlyTheValue) {
    auto const r = caseDict("constant/capillaryProperties -entry cohesionStress -set 235.04");
    EXPECT_EQ(r.status, 0) << r.output;
    std::string expected = capillary;
    expected.replace(expected.find("117.52"), 6, "235.04");
    EXPECT_EQ(file(), expected);
}

TEST_F(CaseDict, AddAndRemoveKeepTheRest) {
    auto r = caseDict("constant/capillaryProperties -entry roughness -add 1e-4");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(file(), capillary + "roughness        1e-4;\n");
    r = caseDict("constant/capillaryProperties -entry roughness -add 2e-4");
    EXPECT_EQ(r.status, 1) << r.output;
    r = caseDict("constant/capillaryProperties -entry roughness -remove");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(file(), capillary);
}

TEST_F(CaseDict, WhatTheApplicationWouldRefuseIsNotWritten) {
    struct Refusal { char const* arguments; char const* message; };
    for (Refusal const& c : {
             Refusal{"-entry roughnes -set 1e-4", "constant/capillaryProperties:11: unknown keyword 'roughnes'; did you mean 'roughness'?"},
             Refusal{"-entry viscosity -set=-0.2", "constant/capillaryProperties:10: 'viscosity' must be >= 0"},
             Refusal{"-entry model -set richfeu", "unknown model 'richfeu' for 'model'; valid: none, richefeu"},
             Refusal{"-entry viscosity -set '1; model none'", "is not one dictionary value"},
             Refusal{"-entry nothing -remove", "no entry 'nothing'"}}) {
        auto const r = caseDict(std::string("constant/capillaryProperties ") + c.arguments);
        EXPECT_EQ(r.status, 1) << c.arguments << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << ": " << r.output;
        EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line: " << r.output;
        EXPECT_EQ(file(), capillary) << c.arguments;
    }
}

TEST_F(CaseDict, OtherFilesAreParsedAndTheCommandLineIsChecked) {
    auto r = caseDict("system/notes -entry free -set words");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("checked as a dictionary only"), std::string::npos) << r.output;
    EXPECT_EQ(readText(run.path() / "system" / "notes"), "free words;\n");
    r = caseDict("-entry g");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("needs FILE"), std::string::npos) << r.output;
    r = caseDict("../outside -entry g");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("not a file of the case"), std::string::npos) << r.output;
    r = caseDict("constant/gravity -entry g -set 9.81 -remove");
    EXPECT_EQ(r.status, 1);
    r = caseDict("constant/gravity -set 1");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("-entry"), std::string::npos) << r.output;
    r = caseDict("system/notes -entry free -set -remove");  // a forgotten value is not the next option
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("needs a value, found the option '-remove'"), std::string::npos) << r.output;
    EXPECT_EQ(readText(run.path() / "system" / "notes"), "free words;\n");
    r = caseDict("constant/missing -keywords");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("constant/missing"), std::string::npos) << r.output;
}

}  // namespace
