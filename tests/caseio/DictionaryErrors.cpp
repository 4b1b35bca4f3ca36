// Malformed dictionaries: each must fail with one InputError whose message names the file, the
// line and what was expected (docs/user/case-format.md: "A bad file gets one clear message naming the
// file, the line and what was expected"). The lines quoted in the expectations are the lines of
// the offending entries in the texts below.

#include "dem/caseio/Dictionary.hpp"

#include "ScratchDirectory.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <ostream>

namespace dem::caseio {
namespace {

struct Malformed {
    std::string name;         ///< the ctest name
    std::string displayName;  ///< what the message calls the file
    std::string text;         ///< the dictionary
    /// The lookup that must fail; empty when parsing itself must fail.
    std::function<void(Dictionary const&)> lookUp;
    std::string expected;     ///< a substring the message must contain
};

void PrintTo(Malformed const& c, std::ostream* out)
{
    *out << c.name;
}

std::vector<Malformed> const malformedDictionaries = {
    // ---- Parse errors: the file itself is broken ----
    {"MissingSemicolonBeforeNextEntry", "constant/granularProperties",
     "rho 2600;\nkn 1e6;\nkt 8e5;\ngammaN 0.5;\ngammaT 0.5;\n\n\n\n\n\n\nmu 0.4\nkappa 1;\n", {},
     "constant/granularProperties:12: expected ';' after the value of 'mu'"},
    {"MissingSemicolonAtEndOfFile", "test", "a 1;\nmu 0.4", {},
     "test:2: expected ';' after the value of 'mu'"},
    {"MissingSemicolonBeforeClosingBrace", "test", "sub\n{\n    b 1\n}\n", {},
     "test:3: expected ';' after the value of 'b'"},
    {"UnbalancedClosingBrace", "system/controlDict", "a 1;\nb 2;\nc 3;\n}\n", {},
     "system/controlDict:4: unbalanced '}'"},
    {"UnclosedSubDictionary", "test", "a 1;\ncompaction\n{\n    steps 100;\n", {},
     "test:3: unbalanced '{' of sub-dictionary 'compaction': missing '}'"},
    {"UnterminatedBlockComment", "system/controlDict",
     "a 1;\nb 2;\nc 3;\nd 4;\ne 5;\nf 6;\ng 7;\nh 8;\n/* never closed\ni 9;\n", {},
     "system/controlDict: unterminated comment started at line 9"},
    {"UnterminatedString", "test", "a 1;\ntitle \"wet flow;\nb 2;\n", {},
     "test:2: unterminated string"},
    {"DuplicateKeyword", "constant/granularProperties", "rho 2600;\n\nkn 1e6;\nkt 8e5;\nkn 2e6;\n",
     {}, "constant/granularProperties:5: duplicate keyword 'kn' (first at line 3)"},
    {"DuplicateFoamFileHeader", "test", "FoamFile { version 2.0; }\nFoamFile { version 2.0; }\n",
     {}, "test:2: duplicate 'FoamFile' header"},
    {"UnbalancedOpeningParenthesis", "constant/gravity", "g 9.81;\ndirection (0 0 -1;\n", {},
     "constant/gravity:2: unbalanced '(' in the value of 'direction' (opened at line 2): "
     "expected ')' before ';'"},
    {"UnbalancedClosingParenthesis", "constant/gravity", "direction 0 0 -1);\n", {},
     "constant/gravity:1: unbalanced ')' in the value of 'direction'"},
    {"ParenthesisOpenAtEndOfFile", "test", "a 1;\nperiod (0.1\n 0.2\n", {},
     "test:2: unbalanced '(' in the value of 'period': missing ')'"},
    {"EmptyValue", "test", "a 1;\nkn ;\n", {}, "test:2: empty value for 'kn'"},
    {"KeywordWithoutValueAtEndOfFile", "test", "a 1;\nkn", {},
     "test:2: expected a value and ';' after keyword 'kn'"},
    {"StraySemicolon", "test", "a 1;;\n", {},
     "test:1: unexpected ';' where a keyword was expected"},
    {"ListWhereKeywordExpected", "test", "a 1;\n(1 2 3);\n", {},
     "test:2: expected a keyword, found '('"},
    {"QuotedStringAsKeyword", "test", "\"two\nlines\" 1;\n", {},
     "test:1: expected a keyword, found the quoted string \"two\\nlines\""},  // kept on one line
    {"BraceInsideValue", "test", "a 1 {\n", {}, "test:1: unexpected '{' in the value of 'a'"},
    {"IncludeDirective", "test", "#include \"common\"\n", {},
     "test:1: directive '#include' is not supported"},
    {"BinaryGarbage", "constant/packing/particles.vtp",
     std::string("PK\x03\x04\x00\x00garbage", 12), {},
     "constant/packing/particles.vtp:1: unexpected control character 0x03; is this a binary file?"},
    {"NulByteOnLineThree", "test", std::string("a 1;\nb 2;\nc \0;\n", 15), {},
     "test:3: unexpected control character 0x00"},
    {"InvalidUtf8", "test", "a 1;\nb \xff\xfe;\n", {}, "test:2: invalid UTF-8 byte 0xff"},
    {"TruncatedUtf8Sequence", "test", "a \xc3;\n", {}, "test:1: invalid UTF-8 byte 0xc3"},

    // ---- Lookup errors: the file parses, but a value is not what the application needs ----
    {"WordWhereNumberExpected", "system/controlDict",
     "startFrom latestTime;\nstartTime 0;\nendTime 0.5;\n\n\n\ndeltaT abc;\n",
     [](Dictionary const& d) { d.scalar("deltaT"); },
     "system/controlDict:7: expected a number for 'deltaT', found 'abc'"},
    {"UnknownModel", "constant/capillaryProperties", "// liquid bridges\n\nmodel richfeu;\n",
     [](Dictionary const& d) { d.choice("model", {"none", "richefeu"}); },
     "constant/capillaryProperties:3: unknown model 'richfeu' for 'model'; valid: none, richefeu"},
    {"UnknownChoiceValue", "system/controlDict", "writeFormat xml;\n",
     [](Dictionary const& d) { d.choice("writeFormat", {"binary", "ascii"}); },
     "system/controlDict:1: unknown value 'xml' for 'writeFormat'; valid: binary, ascii"},
    {"MissingKeyword", "system/controlDict", "startTime 0;\ndeltaT 1e-7;\n",
     [](Dictionary const& d) { d.scalar("endTime"); },
     "system/controlDict: missing keyword 'endTime'"},
    {"MissingKeywordInSubDictionary", "system/packGeneratorDict", "a 1;\ncompaction\n{\n}\n",
     [](Dictionary const& d) { d.subDict("compaction").integer("steps"); },
     "system/packGeneratorDict:2: missing keyword 'steps' in sub-dictionary 'compaction'"},
    {"SubDictionaryWhereValueExpected", "constant/gravity", "g { value 9.81; }\n",
     [](Dictionary const& d) { d.scalar("g"); },
     "constant/gravity:1: expected a number for 'g', found a sub-dictionary"},
    {"ValueWhereSubDictionaryExpected", "system/packGeneratorDict", "compaction 3;\n",
     [](Dictionary const& d) { d.subDict("compaction"); },
     "system/packGeneratorDict:1: expected a sub-dictionary 'compaction' { ... }, found the "
     "value '3'"},
    {"VectorWithTwoComponents", "test", "g (0 -9.81);\n",
     [](Dictionary const& d) { d.vector("g"); },
     "test:1: expected a vector (x y z) for 'g', found '(0 -9.81)' with 2 components"},
    {"VectorWithFourComponents", "test", "g (0 0 -9.81 1);\n",
     [](Dictionary const& d) { d.vector("g"); },
     "test:1: expected a vector (x y z) for 'g', found '(0 0 -9.81 1)' with 4 components"},
    {"ScalarWhereVectorExpected", "test", "g 9.81;\n",
     [](Dictionary const& d) { d.vector("g"); },
     "test:1: expected a vector (x y z) for 'g', found '9.81'"},
    {"NonNumericVectorComponent", "test", "g (0 abc 1);\n",
     [](Dictionary const& d) { d.vector("g"); },
     "test:1: expected a number as component 2 of 'g', found 'abc'"},
    {"NonNumericListEntry", "constant/domain", "period (0.0286 x);\n",
     [](Dictionary const& d) { d.scalarList("period"); },
     "constant/domain:1: expected a number as entry 2 of 'period', found 'x'"},
    {"NestedListEntry", "constant/domain", "period (0.0286 (1 2));\n",
     [](Dictionary const& d) { d.scalarList("period"); },
     "constant/domain:1: expected a number as entry 2 of 'period', found a nested list"},
    {"SizedListWithWrongSize", "constant/domain", "period 3(0.0286 0.0286);\n",
     [](Dictionary const& d) { d.scalarList("period"); },
     "constant/domain:1: list 'period' declares 3 entries but holds 2"},
    {"ListWhereNumberExpected", "constant/gravity", "g (0 0 -9.81);\n",
     [](Dictionary const& d) { d.scalar("g"); },
     "constant/gravity:1: expected a number for 'g', found '(0 0 -9.81)'"},
    {"TwoNumbersWhereOneExpected", "test", "kn 1e6 2;\n",
     [](Dictionary const& d) { d.scalar("kn"); },
     "test:1: expected a number for 'kn', found '1e6 2'"},
    {"QuotedStringWhereNumberExpected", "test", "kn \"1e6\";\n",
     [](Dictionary const& d) { d.scalar("kn"); },
     "test:1: expected a number for 'kn', found the quoted string \"1e6\""},
    {"NotANumberWord", "test", "kn nan;\n", [](Dictionary const& d) { d.scalar("kn"); },
     "test:1: expected a number for 'kn', found 'nan'"},
    {"HexadecimalNumber", "test", "kn 0x10;\n", [](Dictionary const& d) { d.scalar("kn"); },
     "test:1: expected a number for 'kn', found '0x10'"},
    {"IntegerGivenAsReal", "system/packGeneratorDict", "nGrains 2.5;\n",
     [](Dictionary const& d) { d.integer("nGrains"); },
     "system/packGeneratorDict:1: expected an integer for 'nGrains', found '2.5'"},
    {"NumberOverflow", "constant/granularProperties", "kn 1e999;\n",
     [](Dictionary const& d) { d.scalar("kn"); },
     "constant/granularProperties:1: number '1e999' for 'kn' is out of range"},
    {"NumberUnderflow", "test", "roughness 1e-400;\n",
     [](Dictionary const& d) { d.scalar("roughness"); },
     "test:1: number '1e-400' for 'roughness' is out of range"},
    {"IntegerOverflow", "test", "seed 99999999999999999999;\n",
     [](Dictionary const& d) { d.integer("seed"); },
     "test:1: integer '99999999999999999999' for 'seed' is out of range"},
    {"NonPositiveStiffness", "constant/granularProperties", "rho 2600;\n\nkn -1e6;\n",
     [](Dictionary const& d) { d.scalar("kn", Range::positive()); },
     "constant/granularProperties:3: 'kn' must be > 0, found -1e6"},
    {"InclinationOutsideClosedOpenRange", "constant/gravity", "g 9.81;\ninclination 90;\n",
     [](Dictionary const& d) { d.scalar("inclination", Range::closedOpen(0, 90)); },
     "constant/gravity:2: 'inclination' must be in [0, 90), found 90"},
    {"IntegerBelowMinimum", "system/packGeneratorDict", "nGrains 0;\n",
     [](Dictionary const& d) { d.integer("nGrains", Range::atLeast(1)); },
     "system/packGeneratorDict:1: 'nGrains' must be >= 1, found 0"},
    {"NegativeDamping", "test", "gammaN -0.5;\n",
     [](Dictionary const& d) { d.scalar("gammaN", Range::nonNegative()); },
     "test:1: 'gammaN' must be >= 0, found -0.5"},
    {"BadSwitch", "system/controlDict", "writeContacts maybe;\n",
     [](Dictionary const& d) { d.boolean("writeContacts"); },
     "system/controlDict:1: expected a switch (yes/no, on/off, true/false) for "
     "'writeContacts', found 'maybe'"},
    {"ListWhereWordExpected", "system/controlDict", "startFrom (a b);\n",
     [](Dictionary const& d) { d.word("startFrom"); },
     "system/controlDict:1: expected a word for 'startFrom', found '(a b)'"},
    {"BadValueInsideSubDictionary", "system/packGeneratorDict",
     "compaction\n{\n    steps abc;\n}\n",
     [](Dictionary const& d) { d.subDict("compaction").integer("steps"); },
     "system/packGeneratorDict:3: expected an integer for 'steps' in 'compaction', found 'abc'"},
};

class DictionaryMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(DictionaryMalformed, FailsWithOneLocatedMessage)
{
    Malformed const& c = GetParam();
    try {
        if (!c.lookUp) {
            Dictionary::parse(c.text, c.displayName);
            FAIL() << "parsing succeeded; expected an InputError containing: " << c.expected;
        }
        Dictionary const d = Dictionary::parse(c.text, c.displayName);  // must parse
        try {
            c.lookUp(d);
        } catch (InputError const& e) {
            EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos)
                << "message: " << e.what() << "\nexpected to contain: " << c.expected;
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
            return;
        }
        FAIL() << "the lookup succeeded; expected an InputError containing: " << c.expected;
    } catch (InputError const& e) {
        ASSERT_FALSE(c.lookUp) << "parsing failed where only the lookup should: " << e.what();
        EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos)
            << "message: " << e.what() << "\nexpected to contain: " << c.expected;
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, DictionaryMalformed, ::testing::ValuesIn(malformedDictionaries),
                         [](::testing::TestParamInfo<Malformed> const& param) {
                             return param.param.name;
                         });

TEST(DictionaryFileErrors, MissingFile)
{
    test::ScratchDirectory scratch;
    try {
        Dictionary::read(scratch.path() / "constant" / "gravity", "constant/gravity");
        FAIL() << "reading a missing file succeeded";
    } catch (InputError const& e) {
        std::string const message = e.what();
        EXPECT_EQ(message.rfind("constant/gravity: cannot read file (no such file)", 0), 0u) << message;
        EXPECT_NE(message.find("no such file"), std::string::npos) << message;
    }
}

TEST(DictionaryFileErrors, FolderInsteadOfFile)
{
    test::ScratchDirectory scratch;
    std::filesystem::create_directories(scratch.path() / "system" / "controlDict");
    try {
        Dictionary::read(scratch.path() / "system" / "controlDict", "system/controlDict");
        FAIL() << "reading a folder succeeded";
    } catch (InputError const& e) {
        std::string const message = e.what();
        EXPECT_EQ(message.rfind("system/controlDict: cannot read file (it is a folder)", 0), 0u) << message;
        EXPECT_NE(message.find("it is a folder"), std::string::npos) << message;
    }
}

TEST(DictionaryFileErrors, RandomBytesNeverCrashTheParser)
{
    // A fixed linear congruential sequence (Knuth's MMIX constants): the same bytes every run.
    std::uint64_t state = 12345;
    for (int trial = 0; trial < 200; ++trial) {
        std::string text;
        for (int i = 0; i < 200; ++i) {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            // Mostly printable syntax characters, sometimes any byte.
            char const alphabet[] = "ab1e.-+ ;{}()\"/*\n";
            auto const pick = static_cast<unsigned>(state >> 33);
            text += pick % 10 == 0 ? static_cast<char>(pick >> 8)
                                   : alphabet[pick % (sizeof alphabet - 1)];
        }
        try {
            Dictionary const d = Dictionary::parse(text, "fuzz");
            for (std::string const& key : d.keys()) {
                try {
                    d.scalar(key);
                } catch (InputError const&) {
                }
            }
        } catch (InputError const& e) {
            EXPECT_EQ(std::string(e.what()).rfind("fuzz", 0), 0u) << e.what();
        }
    }
}

}  // namespace
}  // namespace dem::caseio
