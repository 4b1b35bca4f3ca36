// Reading valid dictionaries: every construct of the syntax (docs/user/case-format.md, "Dictionaries"),
// every typed lookup, defaults, ranges, and the unknown-keyword warning.
// Unless a comment says otherwise, each expected value is the one written in the test's own
// input (dictionary text, folder names, arguments) a few lines above it.

#include "dem/caseio/Dictionary.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace dem::caseio {
namespace {

std::filesystem::path const dataDir = DEM_TEST_DATA_DIR;

TEST(DictionaryRead, SampleFileWithHeaderAndComments)
{
    Dictionary const d = Dictionary::read(dataDir / "granularProperties", "constant/granularProperties");
    EXPECT_EQ(d.name(), "constant/granularProperties");
    // The values of docs/user/case-format.md's granularProperties (the paper's Table 1).
    EXPECT_EQ(d.scalar("rho"), 2600.0);
    EXPECT_EQ(d.scalar("kn"), 1e6);
    EXPECT_EQ(d.scalar("kt"), 8e5);  // written 8e+05 in the file
    EXPECT_EQ(d.scalar("gammaN"), 0.5);
    EXPECT_EQ(d.scalar("mu"), 0.4);
    // The header is skipped for lookups.
    EXPECT_FALSE(d.found("FoamFile"));
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"rho", "kn", "kt", "gammaN", "gammaT", "mu"}));
    // kn is on line 16 of data/granularProperties.
    EXPECT_EQ(d.lineOf("kn"), 16);
}

TEST(DictionaryRead, DisplayNameDefaultsToThePath)
{
    std::filesystem::path const file = dataDir / "granularProperties";
    EXPECT_EQ(Dictionary::read(file).name(), file.string());
}

TEST(DictionaryRead, NumbersInEveryForm)
{
    Dictionary const d = Dictionary::parse(
        "a 1e6; b 8e+05; c 0.5; d -3; e +2.5; f 1.2e-7; g .5; h 5.; i 1E-3; j 0;", "test");
    EXPECT_EQ(d.scalar("a"), 1e6);
    EXPECT_EQ(d.scalar("b"), 8e5);
    EXPECT_EQ(d.scalar("c"), 0.5);
    EXPECT_EQ(d.scalar("d"), -3.0);
    EXPECT_EQ(d.scalar("e"), 2.5);
    EXPECT_EQ(d.scalar("f"), 1.2e-7);  // controlDict's deltaT in docs/user/case-format.md
    EXPECT_EQ(d.scalar("g"), 0.5);
    EXPECT_EQ(d.scalar("h"), 5.0);
    EXPECT_EQ(d.scalar("i"), 1e-3);
    EXPECT_EQ(d.scalar("j"), 0.0);
}

TEST(DictionaryRead, Integers)
{
    Dictionary const d =
        Dictionary::parse("n 2000; big 1e6; neg -3; max 9223372036854775807; two 2.0;", "test");
    EXPECT_EQ(d.integer("n"), 2000);
    EXPECT_EQ(d.integer("big"), 1000000);  // an exact integer in exponent form
    EXPECT_EQ(d.integer("neg"), -3);
    EXPECT_EQ(d.integer("max"), std::numeric_limits<std::int64_t>::max());  // parsed exactly
    EXPECT_EQ(d.integer("two"), 2);
    EXPECT_EQ(d.integer("n", Range::atLeast(1)), 2000);
}

TEST(DictionaryRead, AllSixSwitchWords)
{
    Dictionary const d =
        Dictionary::parse("a yes; b no; c on; d off; e true; f false;", "test");
    EXPECT_TRUE(d.boolean("a"));
    EXPECT_FALSE(d.boolean("b"));
    EXPECT_TRUE(d.boolean("c"));
    EXPECT_FALSE(d.boolean("d"));
    EXPECT_TRUE(d.boolean("e"));
    EXPECT_FALSE(d.boolean("f"));
}

TEST(DictionaryRead, WordsChoicesAndQuotedStrings)
{
    Dictionary const d = Dictionary::parse(
        "startFrom latestTime;\n"
        "model richefeu;\n"
        "title \"wet flow; 25 degrees {run 1}\";\n"
        "escaped \"say \\\"hi\\\" \\\\ done\";\n"
        "path constant/packing/particles.vtp;\n",
        "test");
    EXPECT_EQ(d.word("startFrom"), "latestTime");
    EXPECT_EQ(d.choice("startFrom", {"latestTime", "startTime"}), "latestTime");
    EXPECT_EQ(d.choice("model", {"none", "richefeu"}), "richefeu");
    EXPECT_EQ(d.word("title"), "wet flow; 25 degrees {run 1}");
    EXPECT_EQ(d.word("escaped"), "say \"hi\" \\ done");
    EXPECT_EQ(d.word("path"), "constant/packing/particles.vtp");
}

TEST(DictionaryRead, MultiLineStringsAndLists)
{
    Dictionary const d = Dictionary::parse(
        "notes \"first line\nsecond line\" done;\n"
        "after 1;\n",
        "test");
    EXPECT_EQ(d.valueText("notes"), "\"first line\nsecond line\" done");
    EXPECT_EQ(d.lineOf("after"), 3);  // the string spans lines 1 and 2
}

TEST(DictionaryRead, VectorsAndLists)
{
    Dictionary const d = Dictionary::parse(
        "g (0 0 -9.81);\n"
        "period (0.0286 0.0286);\n"
        "empty ();\n"
        "sized 3(1 2 3);\n"
        "multiLine\n(\n    1\n    2e-3\n);\n"
        "tight (1e6 8e+05 0.5);\n",
        "test");
    EXPECT_EQ(d.vector("g"), Eigen::Vector3d(0, 0, -9.81));
    EXPECT_EQ(d.scalarList("period"), (std::vector<double>{0.0286, 0.0286}));  // constant/domain
    EXPECT_TRUE(d.scalarList("empty").empty());
    EXPECT_EQ(d.scalarList("sized"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.scalarList("multiLine"), (std::vector<double>{1, 2e-3}));
    EXPECT_EQ(d.vector("tight"), Eigen::Vector3d(1e6, 8e5, 0.5));
}

TEST(DictionaryRead, NestedSubDictionaries)
{
    Dictionary const d = Dictionary::parse(
        "nGrains 2000;\n"
        "compaction\n"
        "{\n"
        "    steps 100;\n"
        "    walls { stiffness 1e7; normal (0 0 1); }\n"
        "}\n"
        "after 1;\n",
        "system/packGeneratorDict");
    ASSERT_TRUE(d.isSubDict("compaction"));
    EXPECT_FALSE(d.isSubDict("nGrains"));
    EXPECT_FALSE(d.isSubDict("absent"));
    Dictionary const& compaction = d.subDict("compaction");
    EXPECT_EQ(compaction.integer("steps"), 100);
    EXPECT_EQ(compaction.scope(), "compaction");
    EXPECT_EQ(compaction.line(), 2);
    Dictionary const& walls = compaction.subDict("walls");
    EXPECT_EQ(walls.scalar("stiffness"), 1e7);
    EXPECT_EQ(walls.vector("normal"), Eigen::Vector3d(0, 0, 1));
    EXPECT_EQ(walls.scope(), "compaction/walls");
    EXPECT_EQ(walls.name(), "system/packGeneratorDict");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"nGrains", "compaction", "after"}));
    EXPECT_EQ(d.integer("after"), 1);
}

TEST(DictionaryRead, CommentsOfBothKinds)
{
    Dictionary const d = Dictionary::parse(
        "// a line comment\n"
        "a 1; // after a value\n"
        "/* a block\n   over lines { ; */ b /* inside */ 2;\n"
        "c 3;// no space\n"
        "d (1 /* in a list */ 2 3);\n"
        "e \"// not a comment\";\n",
        "test");
    EXPECT_EQ(d.scalar("a"), 1.0);
    EXPECT_EQ(d.scalar("b"), 2.0);
    EXPECT_EQ(d.lineOf("b"), 4);  // the block comment spans lines 3 and 4
    EXPECT_EQ(d.scalar("c"), 3.0);
    EXPECT_EQ(d.vector("d"), Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(d.word("e"), "// not a comment");
}

TEST(DictionaryRead, WindowsLineEndingsAndByteOrderMark)
{
    Dictionary const d = Dictionary::parse("\xEF\xBB\xBF" "a 1;\r\nb 2;\r\n", "test");
    EXPECT_EQ(d.scalar("a"), 1.0);
    EXPECT_EQ(d.lineOf("b"), 2);
}

TEST(DictionaryRead, EmptyAndCommentOnlyFiles)
{
    EXPECT_TRUE(Dictionary::parse("", "test").keys().empty());
    EXPECT_TRUE(Dictionary::parse("// nothing\n/* at all */\n", "test").keys().empty());
}

TEST(DictionaryRead, DefaultsApplyOnlyToAbsentEntries)
{
    Dictionary const d = Dictionary::parse("present 2; flag off; w ascii; v (1 2 3); l (4);", "test");
    EXPECT_EQ(d.scalarOr("present", 7.0), 2.0);
    EXPECT_EQ(d.scalarOr("absent", 7.0), 7.0);
    EXPECT_EQ(d.integerOr("absent", 20), 20);  // layerProfileDict's nLayers default
    EXPECT_EQ(d.integerOr("present", 20), 2);
    EXPECT_FALSE(d.booleanOr("flag", true));
    EXPECT_TRUE(d.booleanOr("absent", true));
    EXPECT_EQ(d.wordOr("w", "binary"), "ascii");
    EXPECT_EQ(d.wordOr("absent", "binary"), "binary");
    EXPECT_EQ(d.choiceOr("absent", "binary", {"binary", "ascii"}), "binary");
    EXPECT_EQ(d.choiceOr("w", "binary", {"binary", "ascii"}), "ascii");
    EXPECT_EQ(d.vectorOr("v", Eigen::Vector3d::Zero()), Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(d.vectorOr("absent", Eigen::Vector3d(0, 0, 1)), Eigen::Vector3d(0, 0, 1));
    EXPECT_EQ(d.scalarListOr("l", {}), std::vector<double>{4});
    EXPECT_EQ(d.scalarListOr("absent", {5, 6}), (std::vector<double>{5, 6}));
}

TEST(DictionaryRead, RangesAcceptTheirBounds)
{
    Dictionary const d = Dictionary::parse("zero 0; one 1; ninety 90; tiny 1e-300;", "test");
    EXPECT_EQ(d.scalar("zero", Range::nonNegative()), 0.0);
    EXPECT_EQ(d.scalar("tiny", Range::positive()), 1e-300);
    EXPECT_EQ(d.scalar("ninety", Range::closed(0, 90)), 90.0);
    EXPECT_EQ(d.scalar("zero", Range::closedOpen(0, 90)), 0.0);
    EXPECT_EQ(d.scalar("one", Range::atLeast(1)), 1.0);
    EXPECT_EQ(d.scalarOr("absent", -5.0, Range::positive()), -5.0);  // defaults are not checked
}

TEST(DictionaryRead, RangeDescriptions)
{
    EXPECT_EQ(Range::positive().describe(), "> 0");
    EXPECT_EQ(Range::nonNegative().describe(), ">= 0");
    EXPECT_EQ(Range::atLeast(1).describe(), ">= 1");
    EXPECT_EQ(Range::closed(0, 90).describe(), "in [0, 90]");
    EXPECT_EQ(Range::closedOpen(0, 0.5).describe(), "in [0, 0.5)");
    EXPECT_TRUE(Range().isUnbounded());
    EXPECT_FALSE(Range::closedOpen(0, 90).contains(90));
    EXPECT_FALSE(Range::positive().contains(0));
}

TEST(DictionaryRead, ValueTextAndErrorAt)
{
    Dictionary const d = Dictionary::parse("dMin 1e-3;\ndMax 0.5e-3;\ng (0  0 -9.81);", "system/packGeneratorDict");
    EXPECT_EQ(d.valueText("g"), "(0 0 -9.81)");
    InputError const e = d.errorAt("dMax", "'dMax' must be >= 'dMin'");
    EXPECT_STREQ(e.what(), "system/packGeneratorDict:2: 'dMax' must be >= 'dMin'");
}

TEST(DictionaryRead, TheSameKeywordMayAppearInDifferentSubDictionaries)
{
    Dictionary const d = Dictionary::parse("a { k 1; } b { k 2; } k 3;", "test");
    EXPECT_EQ(d.subDict("a").scalar("k"), 1.0);
    EXPECT_EQ(d.subDict("b").scalar("k"), 2.0);
    EXPECT_EQ(d.scalar("k"), 3.0);
}

// ---- Unknown keywords ---------------------------------------------------------------------------

TEST(DictionaryUnknownKeywords, WarnsWithTheNearestKnownKeyword)
{
    Dictionary const d = Dictionary::read(dataDir / "typoGranularProperties", "constant/granularProperties");
    for (char const* key : {"rho", "kt", "gammaN", "gammaT", "mu"}) {
        d.scalar(key);
    }
    EXPECT_FALSE(d.found("kn"));  // the application asks for kn, which is misspelt in the file
    std::ostringstream out;
    EXPECT_EQ(d.warnUnknown(out), 2u);
    // Lines 7 and 9 of data/typoGranularProperties.
    EXPECT_EQ(out.str(),
              "Warning: constant/granularProperties:7: unknown keyword 'kappn'; did you mean 'kn'?\n"
              "Warning: constant/granularProperties:9: unknown keyword 'colour'\n");
}

TEST(DictionaryUnknownKeywords, AlsoKnownKeywordsAreNeitherWarnedNorMissedAsSuggestions)
{
    Dictionary const d = Dictionary::parse("endTime 1;\nwriteIntreval 0.01;\n", "system/controlDict");
    std::ostringstream out;
    EXPECT_EQ(d.warnUnknown(out, {"endTime", "writeInterval"}), 1u);
    EXPECT_EQ(out.str(), "Warning: system/controlDict:2: unknown keyword 'writeIntreval'; did you "
                         "mean 'writeInterval'?\n");
}

TEST(DictionaryUnknownKeywords, RecursesIntoLookedUpSubDictionaries)
{
    Dictionary const d = Dictionary::parse(
        "compaction\n{\n    steps 100;\n    stepz 3;\n}\nunused { a 1; }\n", "system/packGeneratorDict");
    d.subDict("compaction").integer("steps");
    std::ostringstream out;
    EXPECT_EQ(d.warnUnknown(out), 2u);
    EXPECT_EQ(out.str(),
              "Warning: system/packGeneratorDict:4: unknown keyword 'stepz' in 'compaction'; did "
              "you mean 'steps'?\n"
              "Warning: system/packGeneratorDict:6: unknown keyword 'unused'\n");
}

TEST(DictionaryUnknownKeywords, NothingToWarnAbout)
{
    Dictionary const d = Dictionary::parse("a 1; b 2;", "test");
    d.found("a");
    d.scalarOr("b", 0.0);
    std::ostringstream out;
    EXPECT_EQ(d.warnUnknown(out), 0u);
    EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace dem::caseio
