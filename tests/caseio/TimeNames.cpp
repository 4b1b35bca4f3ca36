// Time folder names (OpenFOAM's "general" format, docs/user/case-format.md "Time folders") and the
// -time / -latestTime selection (docs/user/case-format.md "Command line").
// Unless a comment says otherwise, each expected value is the one written in the test's own
// input (dictionary text, folder names, arguments) a few lines above it.

#include "dem/caseio/InputError.hpp"
#include "dem/caseio/TimeName.hpp"
#include "dem/caseio/TimeSelection.hpp"

#include <gtest/gtest.h>

namespace dem::caseio {
namespace {

TEST(TimeName, GeneralFormatWithSixDigits)
{
    // The examples of docs/user/case-format.md, and printf("%g") for the others.
    EXPECT_EQ(timeName(0.0), "0");
    EXPECT_EQ(timeName(-0.0), "0");
    EXPECT_EQ(timeName(0.01), "0.01");
    EXPECT_EQ(timeName(0.25), "0.25");
    EXPECT_EQ(timeName(1e-5), "1e-05");
    EXPECT_EQ(timeName(1.2e-7), "1.2e-07");   // one step of deltaT = 1.2e-7
    EXPECT_EQ(timeName(1.5), "1.5");
    EXPECT_EQ(timeName(100.0), "100");
    EXPECT_EQ(timeName(0.1 + 0.2), "0.3");    // 0.30000000000000004 at 6 digits
    EXPECT_EQ(timeName(0.5 - 1e-12), "0.5");  // accumulated round-off is hidden
    EXPECT_EQ(timeName(1e6), "1e+06");
    EXPECT_EQ(timeName(123456.7), "123457");
}

TEST(TimeName, Precision)
{
    EXPECT_EQ(timeName(0.123456789, 3), "0.123");
    EXPECT_EQ(timeName(0.123456789, 9), "0.123456789");
    EXPECT_THROW(timeName(1.0, 0), std::invalid_argument);
    EXPECT_THROW(timeName(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(TimeName, ParsesOnlyNumbers)
{
    EXPECT_EQ(parseTimeName("0"), 0.0);
    EXPECT_EQ(parseTimeName("0.01"), 0.01);
    EXPECT_EQ(parseTimeName("1e-05"), 1e-5);
    EXPECT_EQ(parseTimeName("1.2e-07"), 1.2e-7);
    EXPECT_EQ(parseTimeName("100"), 100.0);
    EXPECT_EQ(parseTimeName("-0.5"), -0.5);
    for (char const* notATime : {"", "constant", "system", "0.orig", "postProcessing", ".0.01.tmp.42",
                                 ".5", "+1", "1e", "1e999", "nan", "inf", "0x10", "1 ", "0,5"}) {
        EXPECT_FALSE(parseTimeName(notATime).has_value()) << "'" << notATime << "'";
    }
}

TEST(TimeName, NamesReadBackAsTheirTimes)
{
    for (double t : {0.0, 0.01, 0.25, 1e-5, 1.2e-7, 1.5, 100.0, 0.1 + 0.2}) {
        std::string const name = timeName(t);
        ASSERT_TRUE(parseTimeName(name).has_value()) << name;
        EXPECT_EQ(timeName(*parseTimeName(name)), name);
    }
}

// ---- Selection ----------------------------------------------------------------------------------

std::vector<TimeFolder> folders(std::vector<std::string> const& names)
{
    std::vector<TimeFolder> out;
    for (std::string const& name : names) {
        out.push_back({*parseTimeName(name), name, name});
    }
    return out;
}

std::vector<std::string> names(std::vector<TimeFolder> const& selected)
{
    std::vector<std::string> out;
    for (TimeFolder const& folder : selected) {
        out.push_back(folder.name);
    }
    return out;
}

using Names = std::vector<std::string>;

Names const available = {"0", "0.01", "0.02", "0.1", "0.2", "0.3", "0.5", "1"};

Names select(std::string const& list, bool latest = false)
{
    return names(TimeSelection::parse(list, latest).apply(folders(available)));
}

TEST(TimeSelection, EverythingByDefault)
{
    EXPECT_EQ(names(TimeSelection().apply(folders(available))), available);
    EXPECT_EQ(names(TimeSelection::all().apply(folders({"1", "0", "0.5"}))),
              (Names{"0", "0.5", "1"}));  // sorted by time
    EXPECT_TRUE(TimeSelection().selectsAll());
}

TEST(TimeSelection, Values)
{
    EXPECT_EQ(select("0.1"), Names{"0.1"});
    EXPECT_EQ(select("0.3,0.01"), (Names{"0.01", "0.3"}));
    EXPECT_EQ(select("0.1,0.1"), Names{"0.1"});  // each folder once
    EXPECT_EQ(select("1e-2"), Names{"0.01"});     // the same time written differently
    EXPECT_EQ(select(" 0.2 , 1 "), (Names{"0.2", "1"}));
    // Within a relative 1e-9: 0.1 + 1e-12 is the folder 0.1; 0.1 + 1e-6 is not.
    EXPECT_EQ(select("0.100000000001"), Names{"0.1"});
    EXPECT_THROW(select("0.100001"), InputError);
}

TEST(TimeSelection, Ranges)
{
    EXPECT_EQ(select("0.02:0.2"), (Names{"0.02", "0.1", "0.2"}));  // inclusive at both ends
    EXPECT_EQ(select(":0.02"), (Names{"0", "0.01", "0.02"}));
    EXPECT_EQ(select("0.5:"), (Names{"0.5", "1"}));
    EXPECT_EQ(select(":"), available);
    EXPECT_EQ(select("0.15:0.25"), Names{"0.2"});  // ends need not be folders
    EXPECT_EQ(select("0.01,0.2:0.5"), (Names{"0.01", "0.2", "0.3", "0.5"}));  // docs/user/case-format.md's form
    EXPECT_EQ(select("0.2:0.5,0.3:1"), (Names{"0.2", "0.3", "0.5", "1"}));    // overlaps once
}

TEST(TimeSelection, LatestTime)
{
    EXPECT_EQ(names(TimeSelection::latest().apply(folders(available))), Names{"1"});
    EXPECT_EQ(select("0.1", true), (Names{"0.1", "1"}));
    EXPECT_EQ(select("1", true), Names{"1"});
    EXPECT_TRUE(TimeSelection::latest().selectsLatestTime());
    EXPECT_FALSE(TimeSelection::latest().selectsAll());
}

/// The message of the InputError that `run` throws ("" if none).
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

TEST(TimeSelection, MalformedListsNameTheBadItem)
{
    EXPECT_EQ(errorOf([] { TimeSelection::parse("0.1,abc"); }),
              "-time '0.1,abc': 'abc' is not a time value or range (expected e.g. 0.1, 0.2:0.5, "
              ":0.3 or 0.5:)");
    EXPECT_NE(errorOf([] { TimeSelection::parse("0.1:0.2:0.3"); }).find("'0.1:0.2:0.3' is not"),
              std::string::npos);
    EXPECT_NE(errorOf([] { TimeSelection::parse("0.1,,0.2"); }).find("empty item"),
              std::string::npos);
    EXPECT_NE(errorOf([] { TimeSelection::parse(""); }).find("no values or ranges"),
              std::string::npos);
    EXPECT_NE(errorOf([] { TimeSelection::parse("0.5:0.2"); })
                  .find("the range '0.5:0.2' is empty"),
              std::string::npos);
    EXPECT_NE(errorOf([] { TimeSelection::parse("a:1"); }).find("'a:1' is not"), std::string::npos);
}

TEST(TimeSelection, SelectingNothingIsAnError)
{
    std::vector<TimeFolder> const three = folders({"0", "0.01", "0.02"});
    EXPECT_EQ(errorOf([&] { TimeSelection::parse("0.15").apply(three); }),
              "-time '0.15': no time folder 0.15; available: 0, 0.01, 0.02");
    EXPECT_EQ(errorOf([&] { TimeSelection::parse("0.7:0.9").apply(three); }),
              "-time '0.7:0.9' selects no time folder; available: 0, 0.01, 0.02");
    EXPECT_NE(errorOf([] { TimeSelection().apply({}); }).find("no time folders"),
              std::string::npos);
    EXPECT_NE(errorOf([] { TimeSelection::latest().apply({}); }).find("no time folders"),
              std::string::npos);
}

TEST(TimeSelection, LongListsOfAvailableFoldersAreShortened)
{
    std::vector<TimeFolder> many;
    for (int i = 0; i <= 50; ++i) {
        many.push_back({i * 0.01, timeName(i * 0.01), ""});
    }
    EXPECT_EQ(errorOf([&] { TimeSelection::parse("7").apply(many); }),
              "-time '7': no time folder 7; available: 0, 0.01, 0.02, 0.03, 0.04, ..., 0.46, 0.47, 0.48, "
              "0.49, 0.5 (51 folders)");
}

}  // namespace
}  // namespace dem::caseio
