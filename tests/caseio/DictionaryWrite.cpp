// Writing dictionaries: the FoamFile header, and read(write(d)) reproducing every value exactly.
// Unless a comment says otherwise, each expected value is the one written in the test's own
// input (dictionary text, folder names, arguments) a few lines above it.

#include "dem/caseio/Dictionary.hpp"

#include "ScratchDirectory.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

namespace dem::caseio {
namespace {

/// Doubles that are hard to write: decimal fractions with no exact binary form, the extremes of
/// the range, a subnormal, negative zero.
std::vector<double> const awkwardDoubles = {
    0.1,                                      // not exactly representable
    1.2e-7,                                   // controlDict's deltaT (docs/user/case-format.md)
    1.0 / 3.0,                                // 17 significant digits needed
    0.1 + 0.2,                                // 0.30000000000000004
    1e-300,
    std::numeric_limits<double>::denorm_min(),  // 4.9e-324, subnormal
    2.2250738585072009e-308,                  // the largest subnormal
    std::numeric_limits<double>::max(),
    std::numeric_limits<double>::min(),
    -0.0,
    117.52,                                   // capillaryProperties' cohesionStress
    1.214e-12,                                // bridgeVolume
    6.02214076e23,
};

/// "x0", "x1", ...
std::string keyOf(std::size_t i)
{
    std::string key = "x";
    key += std::to_string(i);
    return key;
}

TEST(DictionaryWrite, EveryDoubleReadsBackBitForBit)
{
    Dictionary d;
    for (std::size_t i = 0; i < awkwardDoubles.size(); ++i) {
        d.set(keyOf(i), awkwardDoubles[i]);
    }
    Dictionary const back = Dictionary::parse(d.toString("test", "constant"), "test");
    for (std::size_t i = 0; i < awkwardDoubles.size(); ++i) {
        double const value = back.scalar(keyOf(i));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(value), std::bit_cast<std::uint64_t>(awkwardDoubles[i]))
            << "x" << i << " = " << awkwardDoubles[i] << " read back as " << value;
    }
}

TEST(DictionaryWrite, EveryKindOfValueRoundTripsThroughAFile)
{
    test::ScratchDirectory scratch;
    Dictionary walls;
    walls.set("stiffness", 1e7).set("normal", Eigen::Vector3d(0, 0, 1));
    Dictionary compaction;
    compaction.set("steps", 100).set("walls", walls);
    Dictionary d;
    d.set("kn", 1e6)
        .set("seed", std::int64_t{-9223372036854775807 - 1})
        .set("nGrains", std::size_t{2000})
        .set("writeContacts", true)
        .set("overwrite", false)
        .set("model", "richefeu")
        .set("title", std::string("wet flow; \"run\" {1} \\ 25 degrees"))
        .set("emptyWord", std::string())
        .set("g", Eigen::Vector3d(0.1, 0.2, -9.81))
        .set("period", std::vector<double>{0.0286, 0.0})
        .set("none", std::vector<double>{})
        .set("compaction", compaction);

    std::filesystem::path const file = scratch.path() / "granularProperties";
    d.write(file, "granularProperties", "constant");
    Dictionary const back = Dictionary::read(file, "constant/granularProperties");

    EXPECT_EQ(back.keys(), d.keys());
    EXPECT_EQ(back.scalar("kn"), 1e6);
    EXPECT_EQ(back.integer("seed"), std::numeric_limits<std::int64_t>::min());
    EXPECT_EQ(back.integer("nGrains"), 2000);
    EXPECT_TRUE(back.boolean("writeContacts"));
    EXPECT_FALSE(back.boolean("overwrite"));
    EXPECT_EQ(back.word("model"), "richefeu");
    EXPECT_EQ(back.word("title"), "wet flow; \"run\" {1} \\ 25 degrees");
    EXPECT_EQ(back.word("emptyWord"), "");
    EXPECT_EQ(back.vector("g"), Eigen::Vector3d(0.1, 0.2, -9.81));
    EXPECT_EQ(back.scalarList("period"), (std::vector<double>{0.0286, 0.0}));
    EXPECT_TRUE(back.scalarList("none").empty());
    Dictionary const& backCompaction = back.subDict("compaction");
    EXPECT_EQ(backCompaction.integer("steps"), 100);
    EXPECT_EQ(backCompaction.subDict("walls").scalar("stiffness"), 1e7);
    EXPECT_EQ(backCompaction.subDict("walls").vector("normal"), Eigen::Vector3d(0, 0, 1));
    EXPECT_EQ(backCompaction.subDict("walls").scope(), "compaction/walls");

    // And writing what was read gives the same file again.
    EXPECT_EQ(back.toString("granularProperties", "constant"),
              d.toString("granularProperties", "constant"));
}

TEST(DictionaryWrite, HeaderAndLayout)
{
    Dictionary d;
    d.set("period", std::vector<double>{0.0286, 0.0286});
    std::string const text = d.toString("domain", "constant");
    EXPECT_NE(text.find("FoamFile\n{\n    version         2.0;\n    format          ascii;\n"
                        "    class           dictionary;\n    location        \"constant\";\n"
                        "    object          domain;\n}\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("\nperiod          (0.0286 0.0286);\n"), std::string::npos) << text;
    // The header is valid syntax and is skipped when read back.
    Dictionary const back = Dictionary::parse(text, "constant/domain");
    EXPECT_EQ(back.keys(), std::vector<std::string>{"period"});
}

TEST(DictionaryWrite, SetReplacesInPlace)
{
    Dictionary d = Dictionary::parse("a 1;\nb 2;\nc 3;\n", "test");
    d.set("b", 20.0).set("d", 4.0);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c", "d"}));
    EXPECT_EQ(d.scalar("b"), 20.0);
    d.set("b", "word");
    EXPECT_EQ(d.word("b"), "word");
}

TEST(DictionaryWrite, RefusesWhatCannotBeReadBack)
{
    Dictionary d;
    EXPECT_THROW(d.set("x", std::numeric_limits<double>::infinity()), std::invalid_argument);
    EXPECT_THROW(d.set("x", std::nan("")), std::invalid_argument);
    EXPECT_THROW(d.set("two words", 1.0), std::invalid_argument);
    EXPECT_THROW(d.set("", 1.0), std::invalid_argument);
    EXPECT_THROW(d.set("x", std::string("a\x01" "b")), std::invalid_argument);
    EXPECT_THROW(d.set("x", std::numeric_limits<std::uint64_t>::max()), std::out_of_range);
}

TEST(DictionaryWrite, WriteIsAtomicAndLeavesNoTemporary)
{
    test::ScratchDirectory scratch;
    Dictionary d;
    d.set("g", 9.81);
    std::filesystem::path const file = scratch.path() / "gravity";
    d.write(file, "gravity", "constant");
    d.set("g", 1.62);
    d.write(file, "gravity", "constant");
    EXPECT_EQ(Dictionary::read(file).scalar("g"), 1.62);
    std::size_t entries = 0;
    for ([[maybe_unused]] auto const& entry : std::filesystem::directory_iterator(scratch.path())) {
        ++entries;
    }
    EXPECT_EQ(entries, 1u);  // no ".gravity.tmp.<pid>" left behind
}

}  // namespace
}  // namespace dem::caseio
