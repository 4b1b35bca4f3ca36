// DictionaryText: entries edited in the file's own text, everything else byte for byte as it was.

#include "dem/caseio/DictionaryText.hpp"
#include "dem/caseio/InputError.hpp"

#include <gtest/gtest.h>

using dem::caseio::DictionaryText;
using dem::caseio::InputError;

namespace {

std::string const file = R"(/* a banner */
FoamFile
{
    format      ascii;
    object      capillaryProperties;
}

model            richefeu;   // eqs. 3-6
cohesionStress   117.52;     // Pa
gravity          (0 0 -9.81);
compaction
{
    walls   yes;
    tolerance 1e-3;
}
empty { }
)";

}  // namespace

TEST(DictionaryEdit, ValuesAndKeywordsAreReadAsWritten)
{
    DictionaryText const t(file, "constant/capillaryProperties");
    EXPECT_EQ(t.value("cohesionStress"), "117.52");
    EXPECT_EQ(t.value("gravity"), "(0 0 -9.81)");
    EXPECT_EQ(t.value("compaction/tolerance"), "1e-3");
    EXPECT_EQ(t.lineOf("compaction/walls"), 13);
    EXPECT_EQ(t.keywords(), (std::vector<std::string>{"model", "cohesionStress", "gravity", "compaction", "empty"}));
    EXPECT_EQ(t.keywords("compaction"), (std::vector<std::string>{"walls", "tolerance"}));
    EXPECT_TRUE(t.isSubDict("compaction"));
    EXPECT_FALSE(t.found("FoamFile"));
    EXPECT_FALSE(t.found("format"));
    EXPECT_THROW((void)t.value("cohesion"), InputError);
}

TEST(DictionaryEdit, SetReplacesOnlyTheValue)
{
    DictionaryText t(file, "f");
    t.set("cohesionStress", "235.04");
    std::string expected = file;
    expected.replace(expected.find("117.52"), 6, "235.04");
    EXPECT_EQ(t.text(), expected);
    t.set("compaction/walls", "no");
    expected.replace(expected.find("walls   yes"), 11, "walls   no");
    EXPECT_EQ(t.text(), expected);
    EXPECT_DOUBLE_EQ(t.dictionary().scalar("cohesionStress"), 235.04);
}

TEST(DictionaryEdit, AddAlignsWithTheLastEntryOfItsScope)
{
    DictionaryText t(file, "f");
    t.add("roughness", "1e-4");
    EXPECT_NE(t.text().find("empty { }\nroughness 1e-4;\n"), std::string::npos) << t.text();
    t.add("compaction/maxTime", "0.2");
    EXPECT_NE(t.text().find("    tolerance 1e-3;\n    maxTime   0.2;\n}"), std::string::npos) << t.text();
    t.add("empty/x", "1");
    EXPECT_NE(t.text().find("empty {  x 1; }"), std::string::npos) << t.text();
    EXPECT_DOUBLE_EQ(t.dictionary().subDict("compaction").scalar("maxTime"), 0.2);
    EXPECT_THROW(t.add("roughness", "2"), InputError);
    EXPECT_THROW(t.add("nowhere/x", "2"), InputError);
}

TEST(DictionaryEdit, AnEntryAfterTheLastValueOfAFileKeepsItsColumn)
{
    DictionaryText t("a  1;   // one\nbcd 2;", "f");
    t.set("e", "3");
    EXPECT_EQ(t.text(), "a  1;   // one\nbcd 2;\ne   3;\n");
}

TEST(DictionaryEdit, RemoveTakesTheLineAndItsComment)
{
    DictionaryText t(file, "f");
    t.remove("cohesionStress");
    std::string expected = file;
    expected.erase(expected.find("cohesionStress"), std::string("cohesionStress   117.52;     // Pa\n").size());
    EXPECT_EQ(t.text(), expected);
    t.remove("compaction");
    EXPECT_EQ(t.keywords(), (std::vector<std::string>{"model", "gravity", "empty"}));
    EXPECT_EQ(t.text().find("tolerance"), std::string::npos);
    EXPECT_THROW(t.remove("compaction"), InputError);
    DictionaryText two("a 1; b 2;\n", "f");
    two.remove("a");
    EXPECT_EQ(two.text(), "b 2;\n");
}

TEST(DictionaryEdit, MalformedValuesAreRefusedAndTheTextIsKept)
{
    DictionaryText t(file, "constant/capillaryProperties");
    for (char const* bad : {"", "1; model none", "(1 2", "{ a 1; }", "1 // c", "}", "\"open"}) {
        EXPECT_THROW(t.set("cohesionStress", bad), InputError) << bad;
    }
    EXPECT_EQ(t.text(), file);
    EXPECT_THROW(t.set("compaction", "1"), InputError);
    EXPECT_THROW(t.set("FoamFile/format", "binary"), InputError);
    try {
        t.set("cohesionStress", "1;");
        FAIL();
    } catch (InputError const& e) {
        EXPECT_NE(std::string(e.what()).find("constant/capillaryProperties: '1;' for 'cohesionStress'"), std::string::npos)
            << e.what();
    }
}

TEST(DictionaryEdit, AFileThatDoesNotParseIsRefused)
{
    EXPECT_THROW(DictionaryText("a 1", "f"), InputError);
    EXPECT_THROW(DictionaryText("a { b 1;", "f"), InputError);
}
